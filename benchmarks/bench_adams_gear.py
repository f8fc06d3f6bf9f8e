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

Run: ``.venv/bin/python benchmarks/bench_adams_gear.py`` (``--smoke``: tiny windows, 2 sweep
points, jobs 1 only, for tests/test_benchmarks_smoke.py).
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


def fd_vs_reference(t_end_s: float, output_rate_hz: float = 100000.0) -> dict:
    """Wall times and agreement of the FD kernel and solve_ivp on the same window."""
    from machdyn.models import simulate
    m = _constant_speed_model()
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


def main(argv=None, out=print):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--smoke", action="store_true", help="tiny sizes for the smoke test")
    args = ap.parse_args(argv)
    rows = []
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
