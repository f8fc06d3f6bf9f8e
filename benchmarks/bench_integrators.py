"""Benchmark of the model core: specialised and generic FD kernels, a hand-written yardstick,
``simulate()`` end to end, solve_ivp, compile and cache-load times.

Prints a table of RATIOS (absolute times depend on the machine; they are printed for
context only). Run: ``.venv/bin/python benchmarks/bench_integrators.py`` (or ``make bench``);
``--smoke`` runs every measurement at a tiny size, without the compile subprocesses (what
``tests/test_benchmarks_smoke.py`` runs). Not a test: nothing is asserted about times; the
agreement of the hand-written and the library kernels IS checked (RuntimeError if not).

Measured on paper 1's reduced 3-dof model (params/models/dalpiaz1992_3dof.yaml), 500 rpm
(one revolution = 120 ms), 20 kHz output:

1. per step: the kernel specialised to the model's structure / a numba kernel of the same
   model written by hand (``benchmarks/handwritten_dalpiaz1992.py``), same step and output
   rate; target <= 1.5 (and the generic kernel / hand-written, for context); CPU time of
   this process, best of 7 interleaved rounds (wall time on a shared machine is mostly
   waiting for a core);
2. ``simulate(model, 1.2, output_rate_hz=20000)`` end to end (input sampling, kernel,
   decimation and reading the y3 acceleration) per revolution / 1 ms target;
3. equal accuracy: max|d y3''|/max|y3''| < 1 % against a tight reference (solve_ivp,
   rtol 1e-10), 20 kHz output through the same decimation; the FD step is halved until it
   gets there, solve_ivp's rtol is loosened as far as it still gets there; ratio of wall
   times, target >= 100;
4. cold compile of a new structure (fresh kernel and numba caches, separate process) /
   20 s target; a new process that finds the cache: import to first simulation result /
   2 s target; the generic kernel's cold compile for context;
5. 100 edited variants (cam-roller backlash 25.5 -> 106 um, the diagnosis' edit) back to
   back: no recompilation (every kernel keeps one signature), total time.
"""
from __future__ import annotations

import argparse
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(Path(__file__).resolve().parent))
MODEL = ROOT / "params" / "models" / "dalpiaz1992_3dof.yaml"
REV_S = 0.12
FS_OUT = 20000.0

_FIRST_RUN_SNIPPET = f"""
import time, sys
t0 = time.perf_counter()
from machdyn.models import load_model, simulate
m = load_model({str(MODEL)!r})
t1 = time.perf_counter()
r = simulate(m, 0.002, kernel=sys.argv[1])
r.acceleration
t2 = time.perf_counter()
print(t1 - t0, t2 - t1, r.info["kernel"])
"""


def _subprocess_first_run(kernel, kernel_cache, numba_cache, expect=None):
    """(import + load [s], first simulation [s]) in a new process with these caches; the
    kernel that ran must be ``expect`` (default: ``kernel``)."""
    env = dict(os.environ, MACHDYN_KERNEL_CACHE=str(kernel_cache),
               NUMBA_CACHE_DIR=str(numba_cache))
    env["PYTHONPATH"] = os.pathsep.join([str(ROOT / "lib"), env.get("PYTHONPATH", "")])
    res = subprocess.run([sys.executable, "-c", _FIRST_RUN_SNIPPET, kernel], env=env,
                         capture_output=True, text=True, check=True)
    a, b, used = res.stdout.split()
    if used != (expect or kernel):
        raise RuntimeError(f"the new process ran the {used} kernel, not {expect or kernel}")
    return float(a), float(b)


def _err(a, ref):
    n = min(a.size, ref.size)
    scale = np.max(np.abs(ref[:n]))
    return float(np.max(np.abs(a[:n] - ref[:n])) / scale) if scale > 0 else 0.0


def _timed(fn, repeat=3, cpu=None):
    """Best wall time of ``repeat`` calls (and the result); with a list ``cpu``, the best
    CPU time of this process (``time.process_time``) is appended to it: on a machine shared
    with other jobs the wall time includes waiting for a core, the CPU time does not."""
    best = best_cpu = np.inf
    res = None
    for _ in range(repeat):
        t0, c0 = time.perf_counter(), time.process_time()
        res = fn()
        best = min(best, time.perf_counter() - t0)
        best_cpu = min(best_cpu, time.process_time() - c0)
    if cpu is not None:
        cpu.append(best_cpu)
    return best, res


def _interleaved_cpu(fns, repeat):
    """Best CPU time of this process (``time.process_time``) per function over ``repeat``
    rounds, the functions called in turn within each round (so a change of the machine's
    load hits all of them alike), and each one's last result: ``({name: s}, {name: result})``.
    """
    best = {k: np.inf for k in fns}
    res = {}
    for _ in range(repeat):
        for k, fn in fns.items():
            c0 = time.process_time()
            res[k] = fn()
            best[k] = min(best[k], time.process_time() - c0)
    return best, res


def main(argv=None, out=print):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--smoke", action="store_true",
                    help="tiny sizes, no compile subprocesses (CI smoke test)")
    ap.add_argument("--no-compile", action="store_true",
                    help="skip the cold-compile subprocesses (minutes on a loaded machine)")
    args = ap.parse_args([] if argv is None else argv)
    smoke = args.smoke
    from handwritten_dalpiaz1992 import hertz_nodes, run_handwritten

    from machdyn.integrators.fd_kernel import channel_count, fd_kernel, work_buffer
    from machdyn.integrators.specialise import max_kernel_signatures, specialised_kernel
    from machdyn.integrators.decimation import auto_time_step, decimation_plan
    from machdyn.models import load_model, simulate, stable_time_step
    from machdyn.models.simulate import SAFETY, _sample_inputs

    rows = []
    model = load_model(MODEL)
    cm = model.compile()
    lim = stable_time_step(cm)
    t_run = 0.006 if smoke else 10 * REV_S
    # 1. per step: specialised vs hand-written (and generic), same dt, same output rate
    dt = auto_time_step(lim.dt_max_s, FS_OUT, SAFETY)   # simulate()'s automatic step
    n = int(round(t_run / dt)) + 1
    block, fir = decimation_plan(dt, FS_OUT)
    block *= fir
    xin, vin, _ = _sample_inputs(cm, 0.0, dt, n + 1)
    fext = np.zeros((0, n + 1))
    nch = channel_count(cm.mass.size, cm.n_couplings, cm.el_type.size, 1)
    spec = specialised_kernel(cm)

    def kernel_run(kern):
        buf = np.zeros((n // block, nch))
        wk = work_buffer(cm.mass.size, cm.n_couplings, cm.el_type.size, 1, 0)
        kern(dt, n, block, cm.mass, cm.w_init, cm.v_init, xin, vin, np.zeros_like(xin), fext,
             *cm.fd_arrays, np.zeros((0, 0)), buf, wk)
        return buf

    def hand_run(nodes=None):
        buf = np.zeros((n // block, nch))
        run_handwritten(cm, dt, n, block, xin, vin, buf, hertz_nodes=nodes)
        return buf

    reps = 2 if smoke else 5
    nodes = hertz_nodes(cm)     # the yardstick solves the Hertz contact as the library does
    for fn in (lambda: hand_run(nodes), hand_run, lambda: kernel_run(spec),
               lambda: kernel_run(fd_kernel)):
        fn()                    # compiled before any timing
    # CPU time of this process, best of N interleaved rounds (the machine is shared: wall
    # time includes waiting for a core, and the four kernels must see the same load)
    t_k, o_k = _interleaved_cpu({"hand": lambda: hand_run(nodes), "spec": lambda: kernel_run(spec),
                                 "gen": lambda: kernel_run(fd_kernel), "scratch": hand_run},
                                2 if smoke else 7)
    t_hand, t_spec, t_gen, t_scr = t_k["hand"], t_k["spec"], t_k["gen"], t_k["scratch"]
    o_hand, o_spec, o_gen, o_scr = o_k["hand"], o_k["spec"], o_k["gen"], o_k["scratch"]
    scale = np.max(np.abs(o_gen), axis=0)
    scale[scale == 0] = 1.0
    agree = float(np.max(np.abs(o_hand - o_spec) / scale))
    agree_gen = float(np.max(np.abs(o_spec - o_gen) / scale))
    if not (agree < 1e-9 and agree_gen == 0.0):
        raise RuntimeError(f"kernels disagree: hand-written vs specialised {agree:.3g}, "
                           f"specialised vs generic {agree_gen:.3g} (max rel, all channels)")
    steps_rev = REV_S / dt
    rows.append(("per step (CPU): specialised kernel / hand-written numba kernel (<= 1.5)",
                 t_spec / t_hand, f"{t_spec / n * 1e9:.0f} vs {t_hand / n * 1e9:.0f} ns/step, "
                 f"{n} steps of {dt * 1e6:.1f} us (the automatic step); outputs agree to "
                 f"{agree:.1g} (all 28 channels)"))
    rows.append(("per step (CPU): generic kernel / hand-written numba kernel", t_gen / t_hand,
                 f"{t_gen / n * 1e9:.0f} ns/step; specialised == generic bit for bit"))
    # what the Hertz solve from the root-node table saves: the hand-written kernel without it
    agree_scr = float(np.max(np.abs(o_hand - o_scr) / scale))
    rows.append(("per step (CPU): hand-written, Hertz from root-node table / scratch",
                 t_hand / t_scr, f"{t_scr / n * 1e9:.0f} ns/step from scratch, "
                 f"{t_hand / n * steps_rev * 1e3:.2f} vs {t_scr / n * steps_rev * 1e3:.2f} "
                 f"ms/rev; outputs agree to {agree_scr:.1g} (round-off, grown by the contacts)"))

    # 2. simulate() end to end per revolution
    def sim_run(kernel):
        r = simulate(model, t_run, output_rate_hz=FS_OUT, kernel=kernel)
        return r.coordinate("y3", "acceleration")

    from machdyn.models.simulate import _INPUT_CACHE
    _INPUT_CACHE.clear()
    t_first, _ = _timed(lambda: sim_run("specialised"), 1)   # inputs sampled (cache empty)
    cpu = []
    t_e2e, _ = _timed(lambda: sim_run("specialised"), reps, cpu)
    t_e2e_gen, _ = _timed(lambda: sim_run("generic"), reps)
    t_all, _ = _timed(lambda: simulate(model, t_run, output_rate_hz=FS_OUT).to_dataframe(), 2)
    n_rev = t_run / REV_S
    rows.append(("simulate() per 500-rpm revolution, end to end / 1 ms target",
                 t_e2e / n_rev / 1e-3,
                 f"{t_e2e / n_rev * 1e3:.2f} ms/rev (y3'' read, inputs cached; first call, "
                 f"inputs sampled {t_first / n_rev * 1e3:.2f}; every history + DataFrame "
                 f"{t_all / n_rev * 1e3:.2f}; generic kernel {t_e2e_gen / n_rev * 1e3:.2f}; "
                 f"hand-written kernel alone {t_hand / n * steps_rev * 1e3:.2f} ms/rev)"))
    rows.append(("simulate() per revolution, CPU time of this process / 1 ms target",
                 cpu[0] / n_rev / 1e-3,
                 f"{cpu[0] / n_rev * 1e3:.2f} ms/rev (the row above without the time spent "
                 f"waiting for a core; load average {os.getloadavg()[0]:.1f} on "
                 f"{os.cpu_count()} cpus)"))

    # 3. equal accuracy
    t_acc = 0.01 if smoke else REV_S
    dt_ref = 1.0 / (FS_OUT * 8)
    t_tight, tight = _timed(lambda: simulate(cm, t_acc, dt_s=dt_ref, output_rate_hz=FS_OUT,
                                             method="reference", rtol=1e-10, stability=lim), 1)
    a_ref = tight.coordinate("y3", "acceleration")
    fd_pick = None
    for m_div in (2, 4, 8, 16, 32):
        dt_fd = 1.0 / (FS_OUT * m_div)
        if dt_fd > lim.dt_max_s:
            continue
        t_fd, r = _timed(lambda: simulate(cm, t_acc, dt_s=dt_fd, output_rate_hz=FS_OUT,
                                          stability=lim), 5)
        e = _err(r.coordinate("y3", "acceleration"), a_ref)
        out(f"  FD dt = {dt_fd * 1e6:.3f} us: error {e * 100:.3f} %, {t_fd * 1e3:.2f} ms")
        if e < 0.01:
            fd_pick = (dt_fd, e, t_fd)
            break
    ref_pick = None
    for rtol in (1e-2, 3e-3, 1e-3, 3e-4, 1e-4, 3e-5, 1e-5, 1e-6):
        try:
            t_r, r = _timed(lambda: simulate(cm, t_acc, dt_s=dt_ref, output_rate_hz=FS_OUT,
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
        rows.append(("equal accuracy (<1 % y3''): solve_ivp loosest / compiled FD (>= 100)",
                     ref_pick[2] / fd_pick[2],
                     f"FD dt {fd_pick[0] * 1e6:.2f} us ({fd_pick[1] * 100:.2f} %) "
                     f"{fd_pick[2] * 1e3:.2f} ms; LSODA rtol {ref_pick[0]:g} "
                     f"({ref_pick[1] * 100:.2f} %) {ref_pick[2]:.2f} s; tight reference "
                     f"{t_tight:.1f} s"))

    # 4. cold compile and cache load, in new processes
    if not (smoke or args.no_compile):
        with tempfile.TemporaryDirectory() as kc, tempfile.TemporaryDirectory() as nc:
            imp, cold = _subprocess_first_run("specialised", kc, nc)
            imp2, warm = _subprocess_first_run("auto", kc, nc, expect="specialised")
        rows.append(("cold compile of a new structure / 20 s target", cold / 20.0,
                     f"{cold:.1f} s (first simulate() of a new structure, fresh caches)"))
        rows.append(("new process with the cache: first simulation / 2 s target", warm / 2.0,
                     f"{warm:.2f} s load + first simulate(); imports + model load "
                     f"{imp2:.2f} s before it"))
        with tempfile.TemporaryDirectory() as kc, tempfile.TemporaryDirectory() as nc:
            _, cold_gen = _subprocess_first_run("generic", kc, nc)
        rows.append(("generic kernel cold compile / specialised cold compile", cold_gen / cold,
                     f"generic {cold_gen:.1f} s (compiled once per install, then cached)"))

    # 5. edited variants: nothing recompiles
    n_var = 3 if smoke else 100
    sig_before = max_kernel_signatures()
    gaps = np.linspace(25.5e-6, 106.25e-6, n_var)
    t0 = time.perf_counter()
    for g in gaps:
        simulate(model.with_params("cam_roller", clearance_total=float(g)), REV_S,
                 output_rate_hz=FS_OUT).coordinate("y3", "acceleration")
    t_var = time.perf_counter() - t0
    rows.append((f"{n_var} edited variants (g1 25.5-106 um): total / one tight reference run",
                 t_var / t_tight, f"{t_var:.2f} s total; most signatures of any kernel "
                 f"{sig_before} -> {max_kernel_signatures()}"))
    out("")
    out(f"{'measurement':<72} {'ratio':>10}  context")
    out("-" * 130)
    for name, ratio, ctx in rows:
        out(f"{name:<72} {ratio:>10.3g}  {ctx}")
    return rows


if __name__ == "__main__":
    main(sys.argv[1:])
