"""Runtime of a paper-1 diagnosis with the full hypothesis vocabulary (issue 5: "under 2
minutes on 2 cores (--jobs) ... no recompilation per candidate").

Prints a table of wall times and RATIOS. Run: ``.venv/bin/python benchmarks/diagnose_runtime.py``
(``--quick`` for a 24-cycle record and one step; ``make bench`` runs the quick variant via
run_all.py). Not a test: nothing here asserts (the tests in tests/test_diagnose_*.py do).

Cases (synthetic recordings of paper 1's reduced 3-dof model at 500 rpm,
params/models/dalpiaz1992_3dof.yaml, the same as tests/test_diagnose_end_to_end.py):

* **friction**: the base model lacks the guide's Coulomb friction; the "recording" is the
  full model + white noise of 1.5 x the effect's RMS (single-cycle SNR < 1), 40 cycles,
  two steps (``max_steps=2``);
* **null**: the recording is the model itself + noise (30 m/s^2), 24 cycles.

Rows: wall time with ``jobs=1`` and ``jobs=2`` (warm start), the cold start (every
simulation from rest, ``diagnose(..., warm_start=False)``) with ``jobs=2``, the ratios
cold / warm and jobs=1 / jobs=2, simulated cycles per least-squares evaluation, and the
compiled specialisations of the FD kernel before and after (1 -> 1: no recompilation, in
the workers too).
"""
from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
F_CYCLE = 500 / 60


def friction_case(n_cycles=40):
    """(base model, recording) of the hidden guide friction (see the module docstring)."""
    from machdyn.diagnose import simulated_recording
    from machdyn.models import load_model, simulate
    truth = load_model(ROOT / "params" / "models" / "dalpiaz1992_3dof.yaml")
    base = truth.without_element("guide_friction")
    t = 40 / F_CYCLE
    a = simulate(truth, t, output_rate_hz=10000).coordinate("y3", "acceleration")
    b = simulate(base, t, output_rate_hz=10000).coordinate("y3", "acceleration")
    noise = 1.5 * float(np.sqrt(np.mean((a - b)[a.size // 4:] ** 2)))
    rec = simulated_recording(truth, channel_dof="y3", n_cycles=n_cycles,
                              cycle_frequency_hz=F_CYCLE, noise_sigma=noise, seed=11)
    return base, rec


def null_case(n_cycles=24):
    """(model, recording) where the recording is the model + 30 m/s^2 noise."""
    from machdyn.diagnose import simulated_recording
    from machdyn.models import load_model
    model = load_model(ROOT / "params" / "models" / "dalpiaz1992_3dof.yaml")
    rec = simulated_recording(model, channel_dof="y3", n_cycles=n_cycles,
                              cycle_frequency_hz=F_CYCLE, noise_sigma=30.0, seed=3)
    return model, rec


def run_case(model, rec, *, jobs, warm=True, max_steps=2):
    """One diagnose(); returns a dict of wall time, verdict, counts."""
    from machdyn.diagnose import diagnose
    from machdyn.integrators.fd_kernel import fd_kernel
    sig0 = len(fd_kernel.signatures)
    t0 = time.perf_counter()
    res = diagnose(model, rec, jobs=jobs, seed=0, max_steps=max_steps, progress=False,
                   warm_start=warm)
    wall = time.perf_counter() - t0
    fits = [f for s in res.steps for f in s.fits]
    nfev = sum(f.nfev for f in fits)
    cycles = sum(f.cycles_simulated for f in fits)
    return {"wall_s": wall, "verdict": res.verdict,
            "best": None if res.best is None else res.best.label,
            "sequence": [s.decision.best.label for s in res.steps if s.decision.best],
            "candidates": len(fits), "nfev": nfev, "cycles": cycles,
            "cycles_per_eval": cycles / max(nfev, 1),
            "signatures": (sig0, res.kernel_signatures)}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="24-cycle friction record, one step")
    ap.add_argument("--no-cold", action="store_true", help="skip the cold-start reference")
    args = ap.parse_args(argv)
    from machdyn.models import load_model, simulate
    # warm the kernel (numba cache) so no row pays the compile/load
    simulate(load_model(ROOT / "params" / "models" / "dalpiaz1992_3dof.yaml"), 0.01)
    n_cyc, steps = (24, 1) if args.quick else (40, 2)
    cases = {"friction": friction_case(n_cyc), "null": null_case()}
    rows = {}
    for name, (m, r) in cases.items():
        for jobs in (1, 2):
            rows[(name, jobs, True)] = run_case(m, r, jobs=jobs, max_steps=steps)
            print(f"{name:9s} jobs={jobs} warm: {rows[(name, jobs, True)]}", flush=True)
    if not args.no_cold:
        m, r = cases["friction"]
        rows[("friction", 2, False)] = run_case(m, r, jobs=2, warm=False, max_steps=steps)
        print(f"friction  jobs=2 cold: {rows[('friction', 2, False)]}", flush=True)
    print("")
    print(f"paper-1 diagnosis, full vocabulary ({os.cpu_count()} cpus; "
          f"friction {n_cyc} cycles, {steps} step(s))")
    print(f"{'measurement':<58} {'value':>10}  context")
    print("-" * 120)
    for name in cases:
        w1, w2 = rows[(name, 1, True)], rows[(name, 2, True)]
        print(f"{name + ': wall, jobs=2 (warm) [s]':<58} {w2['wall_s']:>10.1f}  "
              f"verdict {w2['verdict']}, sequence {w2['sequence']}, {w2['candidates']} fits")
        print(f"{name + ': wall jobs=1 / jobs=2':<58} {w1['wall_s'] / w2['wall_s']:>10.2f}  "
              f"jobs=1 {w1['wall_s']:.1f} s")
        print(f"{name + ': cycles per evaluation (warm)':<58} {w2['cycles_per_eval']:>10.2f}  "
              f"{w2['cycles']} cycles, {w2['nfev']} evaluations")
        print(f"{name + ': kernel signatures before -> after':<58} "
              f"{'%d -> %d' % w2['signatures']:>10}  jobs=2 (fork workers included)")
    if ("friction", 2, False) in rows:
        c, w = rows[("friction", 2, False)], rows[("friction", 2, True)]
        print(f"{'friction: wall cold start / warm start (jobs=2)':<58} "
              f"{c['wall_s'] / w['wall_s']:>10.2f}  cold {c['wall_s']:.1f} s, "
              f"{c['cycles_per_eval']:.2f} cycles/evaluation, sequence {c['sequence']}")
    return rows


if __name__ == "__main__":
    sys.exit(0 if main() is not None else 1)
