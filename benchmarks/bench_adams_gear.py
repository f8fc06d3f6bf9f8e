"""adams-gear gear pair: compiled FD kernel vs solve_ivp, and the design-study sweep on 1 vs 2 workers.

Issue 12: "benchmarks/ reports the ratio to a solve_ivp run of the same model and accuracy, and
the sweep's scaling from 1 to 2 workers". Prints a table; asserts nothing about times.

1. **FD vs reference**: ``params/models/adams_gear_pair.yaml`` at 1500 rpm held constant (the
   ConstantSpeedLaw edit of tests/test_adams_gear_pair_model.py), a short window from the
   kinematic state; wall time of ``simulate(method="fd")`` (specialised kernel, compiled
   before timing) and of ``method="reference"`` (LSODA), their ratio, and the accuracy: the
   largest difference of the line-of-action displacement and of omega2 at the common output
   samples, relative to their range.
2. **Sweep scaling**: 4 points of the Table 1 design study (``design_point``, shortened run),
   ``run_sweep`` with ``jobs=1`` and ``jobs=2``; wall times and their ratio.

3. **Table 2 DOE** (``--doe``): the full 49-point K x C sweep
   (``params/sweeps/adams_gear_table2_doe.yaml``, 5 s simulated per point, bushing dampers
   implicit in the FD step, step limit with one flank closed) on 2 workers and on 1, each in
   a fresh Python process (imports and worker start-up included, as in a notebook); the
   same 49 points with the baseline's code on 2 workers in the same run (``--baseline-root
   DIR``: another checkout, its ``lib/`` and its run file, e.g. the main tree; default: this
   tree with ``exclusive_flanks: false``, the step of both flanks closed); the ratio, the
   largest differences of the two tables, the load average; and FD vs solve_ivp on a short
   window of the trial-17 model (K 1e3 N/mm, C 1e5 N s/mm, implicit).

Run: ``.venv/bin/python benchmarks/bench_adams_gear.py`` (``--smoke``: tiny windows, 2 sweep
points, jobs 1 only, for tests/test_benchmarks_smoke.py; ``--doe``: item 3 only, minutes).
"""
from __future__ import annotations

import argparse
import dataclasses
import json
import math
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]


def _constant_speed_model():
    from machdyn.models import load_model
    from machdyn.models.laws import ConstantSpeedLaw
    from machdyn.studies.adams_gear import GEAR_PAIR_MODEL, pair_values
    v = pair_values()
    w1 = 2 * math.pi * 25.0
    m = load_model(ROOT / GEAR_PAIR_MODEL).with_input("theta1", ConstantSpeedLaw(w1))
    return m.with_params("theta2", velocity=w1 * v["rb1"] / v["rb2"])


def fd_vs_reference(t_end_s: float, output_rate_hz: float = 100000.0, bushings=None) -> dict:
    """Wall times and agreement of the FD kernel and solve_ivp on the same window.

    ``bushings``: optional ``(K, C)`` per bushing [N/m, N s/m], dampers implicit in the FD
    step (the Table 2 DOE's model)."""
    from machdyn.models import simulate
    m = _constant_speed_model()
    if bushings is not None:
        from machdyn.studies.adams_gear import bushing_variant
        m = bushing_variant(m, bushings[0], bushings[1], implicit_damping=True)
    simulate(m, 1e-3, output_rate_hz=output_rate_hz)                 # compile / load the kernel
    t0 = time.perf_counter()
    fd = simulate(m, t_end_s, output_rate_hz=output_rate_hz)
    t_fd = time.perf_counter() - t0
    t0 = time.perf_counter()
    ref = simulate(m, t_end_s, output_rate_hz=output_rate_hz, method="reference")
    t_ref = time.perf_counter() - t0
    a, b = fd.to_dataframe(), ref.to_dataframe()
    n = min(len(a), len(b))
    out = dict(t_fd_s=t_fd, t_ref_s=t_ref, ratio=t_ref / t_fd, dt_s=fd.info["dt_s"])
    for col in ("delta.position", "theta2.velocity"):
        x, y = a[col].to_numpy()[5:n - 5], b[col].to_numpy()[5:n - 5]
        out[f"{col} max diff / range"] = float(np.max(np.abs(x - y)) / max(np.ptp(y), 1e-300))
    return out


def sweep_scaling(n_points: int, t_end_s: float, jobs_list=(1, 2)) -> dict:
    """Wall time of a shortened Table 1 sweep on 1 and 2 local workers."""
    from machdyn.sweep import load_sweep_file, run_sweep
    spec = load_sweep_file(ROOT / "params" / "sweeps" / "adams_gear_table1_ds.yaml")
    ks = [p["K_n_per_m"] for p in spec.points][-n_points:]
    out = {}
    with tempfile.TemporaryDirectory() as tmp:
        for jobs in jobs_list:
            sp = dataclasses.replace(spec, points=tuple({"K_n_per_m": k} for k in ks),
                                     constants=dict(spec.constants, t_end_s=t_end_s,
                                                    t_stable_s=0.8 * t_end_s),
                                     output=Path(tmp) / f"bench_jobs{jobs}.csv")
            t0 = time.perf_counter()
            run_sweep(sp, jobs=jobs, restart=True, progress=False)
            out[jobs] = time.perf_counter() - t0
    return out


#: the child process of :func:`doe_run`: one DOE sweep, timed from a fresh interpreter
_DOE_CHILD = r"""
import dataclasses, json, os, sys, time
t0 = time.perf_counter()
from pathlib import Path
from machdyn.sweep import load_sweep_file, run_sweep
root, out, jobs, exclusive = Path(sys.argv[1]), Path(sys.argv[2]), int(sys.argv[3]), sys.argv[4]
spec = load_sweep_file(root / "params" / "sweeps" / "adams_gear_table2_doe.yaml")
constants = dict(spec.constants)
if exclusive != "asis":
    constants["exclusive_flanks"] = exclusive == "true"
spec = dataclasses.replace(spec, output=out, constants=constants)
t1 = time.perf_counter()
res = run_sweep(spec, jobs=jobs, restart=True, progress=False)
t2 = time.perf_counter()
assert len(res.table) == 49 and not res.failed, res.table.error.tolist()
print(json.dumps(dict(wall_s=t2 - t0, import_s=t1 - t0, busy_s=float(res.table.wall_time_s.sum()),
                      sim_s=float(res.table.wall_time_sim_s.sum()), load=os.getloadavg())))
"""


def doe_run(root, jobs: int, workdir, exclusive="asis") -> dict:
    """The 49-point Table 2 DOE of the checkout ``root`` (its ``lib/``, its run file) on
    ``jobs`` local workers, in a fresh interpreter.

    ``exclusive``: ``"asis"`` (the run file's constants), ``"true"``/``"false"`` (set the
    constant ``exclusive_flanks``). Returns ``wall_s`` (interpreter start to end, imports and
    worker start-up included), ``import_s``, ``busy_s`` (sum of the points' wall times),
    ``sim_s`` (of their ``simulate`` calls), ``load`` (1/5/15-min load average at the end)
    and ``table`` (the results, pandas).
    """
    import pandas as pd
    root = Path(root).resolve()
    out = Path(workdir) / f"doe_{root.name}_{jobs}_{exclusive}.csv"
    env = dict(os.environ, PYTHONPATH=str(root / "lib"), MACHDYN_ROOT=str(root))
    t0 = time.perf_counter()
    proc = subprocess.run([sys.executable, "-c", _DOE_CHILD, str(root), str(out), str(jobs), exclusive],
                          env=env, capture_output=True, text=True, check=False)
    wall = time.perf_counter() - t0
    if proc.returncode:
        raise RuntimeError(f"DOE run of {root} failed:\n{proc.stderr[-3000:]}")
    res = json.loads(proc.stdout.strip().splitlines()[-1])
    res["wall_s"] = wall
    res["table"] = pd.read_csv(out).sort_values("point").reset_index(drop=True)
    return res


def table_differences(new, old) -> dict:
    """Largest relative differences of the DOE's paper-facing quantities between two tables
    of the same 49 points (omega2 RMS, mean, standard deviation; the largest separation)."""
    out = {}
    for col in ("omega2_rms_deg_s", "omega2_mean_deg_s", "omega2_std_deg_s", "max_separation_mm"):
        a, b = new[col].to_numpy(), old[col].to_numpy()
        out[col] = float(np.max(np.abs(a - b) / np.abs(b)))
    out["omega2_rms_deg_s abs"] = float(np.max(np.abs(new.omega2_rms_deg_s - old.omega2_rms_deg_s)))
    return out


def main(argv=None, out=print):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--smoke", action="store_true", help="tiny sizes for the smoke test")
    ap.add_argument("--doe", action="store_true", help="the 49-point Table 2 DOE on 2 and 1 workers")
    ap.add_argument("--baseline-root", help="with --doe: the checkout whose code and run file are the "
                                            "baseline (e.g. the main tree); default this tree with the old step")
    args = ap.parse_args(argv)
    rows = []
    if args.doe:
        fr = fd_vs_reference(5e-3, bushings=(1.0e6, 1.0e8))
        rows.append(("trial 17 model: FD wall (5 ms)", fr["t_fd_s"], f"dt = {fr['dt_s']:.3g} s"))
        rows.append(("trial 17 model: solve_ivp wall", fr["t_ref_s"], f"ratio reference / FD = {fr['ratio']:.1f}"))
        for k in ("delta.position max diff / range", "theta2.velocity max diff / range"):
            rows.append((k, fr[k], "accuracy FD vs reference"))
        base = args.baseline_root or ROOT
        base_mode = "asis" if args.baseline_root else "false"
        label = f"baseline {Path(base).resolve()}" + ("" if args.baseline_root else " (exclusive_flanks false)")
        with tempfile.TemporaryDirectory() as tmp:
            new2 = doe_run(ROOT, 2, tmp)
            old2 = doe_run(base, 2, tmp, base_mode)
            new1 = doe_run(ROOT, 1, tmp)
        for name, r in (("this tree, jobs=2", new2), (label + ", jobs=2", old2), ("this tree, jobs=1", new1)):
            rows.append((f"Table 2 DOE (49 x 5 s), {name}", r["wall_s"],
                         f"s; imports {r['import_s']:.1f} s, points busy {r['busy_s']:.1f} s (simulate {r['sim_s']:.1f} s), "
                         f"load {r['load'][0]:.1f}/{r['load'][1]:.1f}"))
        rows += [("DOE speed-up baseline -> this tree (2 workers)", old2["wall_s"] / new2["wall_s"], "ratio"),
                 ("DOE busy time baseline / this tree", old2["busy_s"] / new2["busy_s"], "ratio (sum of point walls)"),
                 ("DOE speed-up 1 -> 2 workers", new1["wall_s"] / new2["wall_s"], "ratio")]
        for k, v in table_differences(new2["table"], old2["table"]).items():
            rows.append((f"this tree vs baseline, max rel diff {k}", v, "over the 49 points"))
        for name, val, note in rows:
            out(f"{name:60s} {val:12.4g}  {note}")
        return rows
    fr = fd_vs_reference(5e-4 if args.smoke else 5e-3)
    rows.append(("FD (specialised) wall", fr["t_fd_s"], f"dt = {fr['dt_s']:.3g} s"))
    rows.append(("solve_ivp (LSODA) wall", fr["t_ref_s"], f"ratio reference / FD = {fr['ratio']:.1f}"))
    for k in ("delta.position max diff / range", "theta2.velocity max diff / range"):
        rows.append((k, fr[k], "accuracy FD vs reference"))
    sw = sweep_scaling(2 if args.smoke else 4, 0.02 if args.smoke else 0.3, (1,) if args.smoke else (1, 2))
    for jobs, wall in sw.items():
        rows.append((f"Table 1 sweep, jobs={jobs}", wall, ""))
    if 2 in sw:
        rows.append(("sweep speed-up 1 -> 2 workers", sw[1] / sw[2], "ratio"))
    for name, val, note in rows:
        out(f"{name:45s} {val:12.4g}  {note}")
    return rows


if __name__ == "__main__":
    main()
