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
   implicit in the FD step) on 2 workers and on 1; wall times and their ratio; and FD vs
   solve_ivp on a short window of the trial-17 model (K 1e3 N/mm, C 1e5 N s/mm, implicit).

Run: ``.venv/bin/python benchmarks/bench_adams_gear.py`` (``--smoke``: tiny windows, 2 sweep
points, jobs 1 only, for tests/test_benchmarks_smoke.py; ``--doe``: item 3 only, minutes).
"""
from __future__ import annotations

import argparse
import dataclasses
import math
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


def doe_wall(jobs: int, workdir) -> float:
    """Wall time of the full 49-point Table 2 DOE (5 s each) on ``jobs`` local workers."""
    from machdyn.sweep import load_sweep_file, run_sweep
    spec = load_sweep_file(ROOT / "params" / "sweeps" / "adams_gear_table2_doe.yaml")
    sp = dataclasses.replace(spec, output=Path(workdir) / f"doe_jobs{jobs}.csv")
    t0 = time.perf_counter()
    res = run_sweep(sp, jobs=jobs, restart=True, progress=False)
    wall = time.perf_counter() - t0
    assert len(res.table) == 49 and not res.failed
    return wall


def main(argv=None, out=print):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--smoke", action="store_true", help="tiny sizes for the smoke test")
    ap.add_argument("--doe", action="store_true", help="the 49-point Table 2 DOE on 2 and 1 workers")
    args = ap.parse_args(argv)
    rows = []
    if args.doe:
        fr = fd_vs_reference(5e-3, bushings=(1.0e6, 1.0e8))
        rows.append(("trial 17 model: FD wall (5 ms)", fr["t_fd_s"], f"dt = {fr['dt_s']:.3g} s"))
        rows.append(("trial 17 model: solve_ivp wall", fr["t_ref_s"], f"ratio reference / FD = {fr['ratio']:.1f}"))
        for k in ("delta.position max diff / range", "theta2.velocity max diff / range"):
            rows.append((k, fr[k], "accuracy FD vs reference"))
        with tempfile.TemporaryDirectory() as tmp:
            w2 = doe_wall(2, tmp)
            w1 = doe_wall(1, tmp)
        rows += [("Table 2 DOE (49 x 5 s), jobs=2", w2, "s"), ("Table 2 DOE (49 x 5 s), jobs=1", w1, "s"),
                 ("DOE speed-up 1 -> 2 workers", w1 / w2, "ratio")]
        for name, val, note in rows:
            out(f"{name:45s} {val:12.4g}  {note}")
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
