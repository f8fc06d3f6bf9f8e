"""Benchmark of the model core: compiled FD kernel vs the solve_ivp reference.

Prints a table of RATIOS (absolute times depend on the machine; they are printed for
context only). Run: ``.venv/bin/python benchmarks/bench_integrators.py`` (or
``make bench``). Not a test: nothing here asserts.

Measured on paper 1's reduced 3-dof model (params/models/dalpiaz1992_3dof.yaml), one
revolution at 500 rpm (120 ms):

1. compile time of the generic kernel (fresh numba cache dir, separate process) vs a
   cached start;
2. one revolution at the paper's step rule dt = 0.31/Omega_max (kernel only), target
   < 1 ms;
3. equal accuracy: max|d y3''|/max|y3''| < 1 % against a tight reference (solve_ivp,
   rtol 1e-10), 20 kHz output through the same decimation; the FD step is halved until it
   gets there, solve_ivp's rtol is loosened as far as it still gets there; ratio of wall
   times, target >= 100;
4. 100 edited variants (cam-roller backlash 25.5 -> 106 um, the diagnosis' edit) back to
   back: no recompilation (dispatcher signatures stay 1), total time.
"""
from __future__ import annotations

import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
MODEL = ROOT / "params" / "models" / "dalpiaz1992_3dof.yaml"
REV_S = 0.12
FS_OUT = 20000.0

_COMPILE_SNIPPET = f"""
import time
t0 = time.perf_counter()
from machdyn.models import load_model, simulate
m = load_model({str(MODEL)!r})
t1 = time.perf_counter()
simulate(m, 0.002)
t2 = time.perf_counter()
r = simulate(m, 0.002)
print(t1 - t0, t2 - t1, r.info["run_s"])
"""


def _compile_times():
    env = dict(os.environ)
    with tempfile.TemporaryDirectory() as tmp:
        env["NUMBA_CACHE_DIR"] = tmp
        out = []
        for _ in range(2):  # first: cold cache (compiles), second: warm cache (loads)
            res = subprocess.run([sys.executable, "-c", _COMPILE_SNIPPET], env=env,
                                 capture_output=True, text=True, check=True)
            out.append([float(x) for x in res.stdout.split()])
    return out


def _err(a, ref):
    n = min(a.size, ref.size)
    return float(np.max(np.abs(a[:n] - ref[:n])) / np.max(np.abs(ref[:n])))


def _timed(fn, repeat=3):
    best = np.inf
    res = None
    for _ in range(repeat):
        t0 = time.perf_counter()
        res = fn()
        best = min(best, time.perf_counter() - t0)
    return best, res


def main(out=print):
    from machdyn.integrators.fd_kernel import channel_count, fd_kernel, work_buffer
    from machdyn.models import load_model, simulate, stable_time_step
    from machdyn.models.simulate import _sample_inputs

    rows = []
    (imp_cold, first_cold, _), (imp_warm, first_warm, run_warm) = _compile_times()
    rows.append(("kernel compile (cold cache) / cached first call", first_cold / first_warm,
                 f"{first_cold:.1f} s vs {first_warm * 1e3:.0f} ms"))

    model = load_model(MODEL)
    cm = model.compile()
    lim = stable_time_step(cm)
    # 2. one revolution at the paper's rule, kernel only
    dt = lim.dt_stiffness_s if lim.dt_stiffness_s <= lim.dt_damping_s else lim.dt_damping_s
    n = int(round(REV_S / dt)) + 1
    t = np.arange(n + 1) * dt
    xin, vin, _ = _sample_inputs(cm, t)
    fext = np.zeros((0, n + 1))
    nch = channel_count(cm.mass.size, cm.cp_master.size, cm.el_type.size, 1)
    buf = np.zeros((n, nch))
    wk = work_buffer(cm.mass.size, cm.cp_master.size, cm.el_type.size, 1, 0)

    def kernel_run():
        return fd_kernel(dt, n, 1, cm.mass, cm.w_init, cm.v_init, xin, vin, fext, *cm.arrays,
                         buf, wk)

    kernel_run()
    t_kernel, _ = _timed(kernel_run, 7)
    t_sim, _ = _timed(lambda: simulate(cm, REV_S, dt_s=dt, stability=lim), 3)
    rows.append(("one revolution at dt = 0.31/Omega_max: kernel time / 1 ms target",
                 t_kernel / 1e-3, f"{t_kernel * 1e3:.3f} ms, {n} steps, "
                 f"{t_kernel / n * 1e9:.0f} ns/step; simulate() incl. input sampling "
                 f"{t_sim * 1e3:.2f} ms"))

    # 3. equal accuracy
    dt_ref = 1.0 / (FS_OUT * 8)
    t_tight, tight = _timed(lambda: simulate(cm, REV_S, dt_s=dt_ref, output_rate_hz=FS_OUT,
                                             method="reference", rtol=1e-10, stability=lim), 1)
    a_ref = tight.coordinate("y3", "acceleration")
    fd_pick = None
    for m_div in (2, 4, 8, 16, 32):
        dt_fd = 1.0 / (FS_OUT * m_div)
        if dt_fd > lim.dt_max_s:
            continue
        t_fd, r = _timed(lambda: simulate(cm, REV_S, dt_s=dt_fd, output_rate_hz=FS_OUT,
                                          stability=lim), 5)
        e = _err(r.coordinate("y3", "acceleration"), a_ref)
        out(f"  FD dt = {dt_fd * 1e6:.3f} us: error {e * 100:.3f} %, {t_fd * 1e3:.2f} ms")
        if e < 0.01:
            fd_pick = (dt_fd, e, t_fd)
            break
    ref_pick = None
    for rtol in (1e-2, 3e-3, 1e-3, 3e-4, 1e-4, 3e-5, 1e-5, 1e-6):
        try:
            t_r, r = _timed(lambda: simulate(cm, REV_S, dt_s=dt_ref, output_rate_hz=FS_OUT,
                                             method="reference", rtol=rtol, stability=lim), 1)
        except RuntimeError as exc:  # too loose to even finish
            out(f"  solve_ivp rtol {rtol:g}: failed ({exc})")
            continue
        e = _err(r.coordinate("y3", "acceleration"), a_ref)
        out(f"  solve_ivp LSODA rtol {rtol:g}: error {e * 100:.3f} %, {t_r:.2f} s, "
            f"{r.info['n_rhs']} rhs")
        if e < 0.01:
            ref_pick = (rtol, e, t_r)
            break
    if fd_pick and ref_pick:
        rows.append(("equal accuracy (<1 % y3''): solve_ivp loosest / compiled FD",
                     ref_pick[2] / fd_pick[2],
                     f"FD dt {fd_pick[0] * 1e6:.2f} us ({fd_pick[1] * 100:.2f} %) "
                     f"{fd_pick[2] * 1e3:.2f} ms; LSODA rtol {ref_pick[0]:g} "
                     f"({ref_pick[1] * 100:.2f} %) {ref_pick[2]:.2f} s; tight reference "
                     f"{t_tight:.1f} s"))
    # 4. 100 edited variants
    sig_before = len(fd_kernel.signatures)
    gaps = np.linspace(25.5e-6, 106.25e-6, 100)
    t0 = time.perf_counter()
    for g in gaps:
        simulate(model.with_params("cam_roller", clearance_total=float(g)), REV_S,
                 output_rate_hz=FS_OUT)
    t_var = time.perf_counter() - t0
    t0 = time.perf_counter()
    for g in gaps:
        simulate(model.with_params("cam_roller", clearance_total=float(g)), REV_S,
                 output_rate_hz=FS_OUT, stability=lim)
    t_var_nostab = time.perf_counter() - t0
    rows.append(("100 edited variants (g1 25.5-106 um): total / one tight reference run",
                 t_var / t_tight, f"{t_var:.2f} s total ({t_var_nostab:.2f} s reusing the "
                 f"stability sweep), signatures {sig_before} -> {len(fd_kernel.signatures)}"))
    out("")
    out(f"{'measurement':<72} {'ratio':>10}  context")
    out("-" * 130)
    for name, ratio, ctx in rows:
        out(f"{name:<72} {ratio:>10.3g}  {ctx}")
    return rows


if __name__ == "__main__":
    main()
