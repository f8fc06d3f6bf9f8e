"""Benchmark of paper 2's model: one camshaft revolution of the 12-dof desmodromic valve
train at 6500 rpm (issue 11: < 10 ms end to end with the compiled kernel) and the ratio to
solve_ivp on the same model at equal accuracy.

Run: ``.venv/bin/python benchmarks/bench_rivola2002.py`` (``--smoke``: tiny windows, what
``tests/test_benchmarks_smoke.py`` runs). Not a test: times are printed, not asserted.

1. ``simulate(model, one revolution, output_rate_hz=100 kHz)`` + reading the head
   acceleration, the model with the second valve (16 dofs: the paper's 12 + the copy),
   median of 7 runs after a warm-up (the kernel compiled and cached);
2. equal accuracy on a window through the positive backlash take-up (118-132 deg): the
   reference is solve_ivp (Radau, rtol 1e-10); the FD kernel at its automatic step is
   compared with it on the head velocity (max error / max |v|); solve_ivp (LSODA) is
   loosened (rtol 1e-3 ... 1e-7) to the loosest tolerance that is at least as accurate, and
   the ratio of the wall times is printed.
"""
from __future__ import annotations

import argparse
import sys
import time

import numpy as np


def _median_time(fn, n):
    times = []
    for _ in range(n):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return float(np.median(times))


def main(argv=None, out=print):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--smoke", action="store_true", help="tiny windows (test mode)")
    args = ap.parse_args(argv)
    from machdyn.models import simulate
    from machdyn.studies import rivola2002_12dof

    rpm = 6500.0
    period = 60.0 / rpm
    model = rivola2002_12dof(rpm)
    rows = []
    t_rev = period * (0.05 if args.smoke else 1.0)
    for kernel in ("generic", "auto"):
        simulate(model, t_rev, output_rate_hz=100000,
                 kernel=kernel).coordinate("x5", "acceleration")       # warm-up

        def one_rev():
            simulate(model, t_rev, output_rate_hz=100000,
                     kernel=kernel).coordinate("x5", "acceleration")
        t_e2e = _median_time(one_rev, 2 if args.smoke else 7)
        used = simulate(model, 1e-4, kernel=kernel).info["kernel"]
        rows.append((f"simulate() one revolution at 6500 rpm [ms], {used}", t_e2e * 1e3,
                     "target < 10 ms" if not args.smoke else "smoke: 18 deg"))

    # equal accuracy on a short window from a settled state
    t0 = (1.0 + 118.0 / 360.0) * period if not args.smoke else 118.0 / 360.0 * period
    win = (14.0 if not args.smoke else 2.0) / 360.0 * period
    warm = simulate(model, t0 + 1e-4, output_rate_hz=100000, state_times_s=[t0])
    state = warm.info["states"][0]
    t1 = t0 + win

    def run(**kw):
        return simulate(model, t1, output_rate_hz=400000, initial_state=state, **kw)
    tight = run(method="reference", reference_method="Radau", rtol=1e-10)
    t_fd = _median_time(lambda: run(), 3)
    fd = run()
    t = fd.time_s[10:-10]

    def err(res):
        a = np.interp(t, res.time_s, res.coordinate("x5", "velocity"))
        b = np.interp(t, tight.time_s, tight.coordinate("x5", "velocity"))
        return float(np.max(np.abs(a - b)) / max(np.max(np.abs(b)), 1e-30))
    e_fd = err(fd)
    for rtol in (1e-3, 1e-4, 1e-5, 1e-6, 1e-7):
        ivp = run(method="reference", rtol=rtol)
        if err(ivp) <= e_fd:
            break
    t_ivp = _median_time(lambda: run(method="reference", rtol=rtol), 1)
    rows.append(("FD window 14 deg [ms], head-velocity error", t_fd * 1e3, f"{e_fd:.2e}"))
    rows.append((f"solve_ivp rtol {rtol:g} window [ms], error", t_ivp * 1e3, f"{err(ivp):.2e}"))
    rows.append(("ratio solve_ivp / FD (same window)", t_ivp / t_fd, "ratio"))
    for name, val, note in rows:
        out(f"{name:<48s} {val:12.3f}  {note}")
    return rows


if __name__ == "__main__":
    main(sys.argv[1:])
