"""Runtime of a paper-1 diagnosis with the full hypothesis vocabulary (issue 5: "under 2
minutes on 2 cores (--jobs) ... no recompilation per candidate").

Prints a table of wall times and RATIOS. Run: ``.venv/bin/python benchmarks/diagnose_runtime.py``
(``--quick`` for a 24-cycle record and one step; ``make bench`` runs the quick variant via
run_all.py; ``--smoke``: a 17-cycle record, 2 candidates, jobs=1 only, for
tests/test_benchmarks_smoke.py). Not a test: nothing here asserts about times (the tests in
tests/test_diagnose_*.py check the diagnosis).

**Today vs now** (``--baseline REF``, default :data:`BASELINE`, main e235ce5: the library
before the two-stage fit of issue 13 section 6; ``--baseline none`` skips it): the friction case with jobs=2 runs
twice in fresh processes of this run, once with this tree's library and once with the
library of commit REF (``git archive``), the ratio of their wall times and whether the
verdict and the accepted sequence are the same are printed.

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
#: the library before issue 13 section 6 (main e235ce5: the screen, the shared base settle)
BASELINE = "e235ce5"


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


def _signatures():
    try:
        from machdyn.integrators.specialise import max_kernel_signatures
        return max_kernel_signatures()
    except ImportError:  # the baseline library: one generic kernel
        from machdyn.integrators.fd_kernel import fd_kernel
        return len(fd_kernel.signatures)


def run_case(model, rec, *, jobs, warm=True, max_steps=2, max_candidates=60):
    """One diagnose(); returns a dict of wall time, verdict, counts."""
    from machdyn.diagnose import diagnose
    import resource
    sig0 = _signatures()

    def cpu():      # this process + its finished children (the fork workers of each step)
        s, c = resource.getrusage(resource.RUSAGE_SELF), resource.getrusage(resource.RUSAGE_CHILDREN)
        return s.ru_utime + s.ru_stime + c.ru_utime + c.ru_stime

    c0, t0 = cpu(), time.perf_counter()
    res = diagnose(model, rec, jobs=jobs, seed=0, max_steps=max_steps, progress=False,
                   warm_start=warm, max_candidates=max_candidates, figures=False)
    wall, cpu_s = time.perf_counter() - t0, cpu() - c0
    fits = [f for s in res.steps for f in s.fits]
    nfev = sum(f.nfev for f in fits)
    cycles = sum(f.cycles_simulated for f in fits)
    return {"wall_s": wall, "cpu_s": cpu_s, "verdict": res.verdict,
            "best": None if res.best is None else res.best.label,
            "sequence": [s.decision.best.label for s in res.steps if s.decision.best],
            "candidates": len(fits), "nfev": nfev, "cycles": cycles,
            "cycles_per_eval": cycles / max(nfev, 1),
            "signatures": (sig0, res.kernel_signatures)}


_WORKER = """
import json, sys
sys.path.insert(0, {bench!r})
import diagnose_runtime as D
from machdyn.models import load_model, simulate
simulate(load_model(D.ROOT / "params" / "models" / "dalpiaz1992_3dof.yaml"), 0.01)
m, r = D.friction_case({n_cycles})
res = D.run_case(m, r, jobs=2, max_steps={steps})
print("RESULT " + json.dumps(res))
"""


def _in_process(lib, n_cycles, steps, **env_extra):
    """The friction case (jobs=2) in a fresh process with the library ``lib``."""
    import json
    import subprocess
    env = dict(os.environ, PYTHONPATH=str(lib), MACHDYN_ROOT=str(ROOT), **env_extra)
    code = _WORKER.format(bench=str(Path(__file__).resolve().parent), n_cycles=n_cycles,
                          steps=steps)
    res = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True,
                         text=True, check=True, cwd=str(ROOT))
    line = [ln for ln in res.stdout.splitlines() if ln.startswith("RESULT ")][-1]
    return json.loads(line[len("RESULT "):])


def today_vs_now(ref, n_cycles, steps, specialised=False):
    """Friction-case results (jobs=2, fresh processes): ``now`` (this tree, default kernel
    choice), ``today`` (commit ``ref``'s library) and, with ``specialised``, this tree with
    ``MACHDYN_KERNEL=specialised`` on an empty kernel cache (``spec_first``: compiles every
    new structure) and again on the filled cache (``spec_cached``)."""
    import subprocess
    import tempfile
    out = {}
    with tempfile.TemporaryDirectory() as tmp:
        arch = subprocess.run(["git", "-C", str(ROOT), "archive", ref, "lib"],
                              capture_output=True, check=True).stdout
        subprocess.run(["tar", "-x", "-C", tmp], input=arch, check=True)
        out["today"] = _in_process(Path(tmp) / "lib", n_cycles, steps)
    out["now"] = _in_process(ROOT / "lib", n_cycles, steps)
    if specialised:
        with tempfile.TemporaryDirectory() as kc:
            for name in ("spec_first", "spec_cached"):
                out[name] = _in_process(ROOT / "lib", n_cycles, steps,
                                        MACHDYN_KERNEL="specialised", MACHDYN_KERNEL_CACHE=kc)
    return out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="24-cycle friction record, one step")
    ap.add_argument("--smoke", action="store_true",
                    help="17-cycle record, 2 candidates, jobs=1, no cold/baseline (CI)")
    ap.add_argument("--no-cold", action="store_true", help="skip the cold-start reference")
    ap.add_argument("--specialised", action="store_true",
                    help="also run the friction case with MACHDYN_KERNEL=specialised, on an "
                         "empty kernel cache and again on the filled one")
    ap.add_argument("--profile", action="store_true",
                    help="only the friction case, jobs=1, under cProfile (top 40 cumulative)")
    ap.add_argument("--baseline", default=BASELINE,
                    help=f"git ref of the 'today' library (default {BASELINE}; 'none' skips)")
    args = ap.parse_args(argv)
    from machdyn.models import load_model, simulate
    # warm the kernel (numba cache) so no row pays the compile/load
    simulate(load_model(ROOT / "params" / "models" / "dalpiaz1992_3dof.yaml"), 0.01)
    n_cyc, steps = (24, 1) if args.quick else (40, 2)
    if args.profile:
        import cProfile
        import pstats
        m, r = friction_case(n_cyc)
        prof = cProfile.Profile()
        row = prof.runcall(run_case, m, r, jobs=1, max_steps=steps)
        print(f"friction jobs=1 (cProfile on): {row}")
        pstats.Stats(prof).sort_stats("cumulative").print_stats(40)
        return {("friction", 1, True): row}
    n_cand, jobs_list = 60, (1, 2)
    if args.smoke:
        n_cyc, steps, n_cand, jobs_list = 17, 1, 2, (1,)
        args.no_cold, args.baseline = True, "none"
    cases = {"friction": friction_case(n_cyc),
             "null": null_case(17 if args.smoke else 24)}
    rows = {}
    for name, (m, r) in cases.items():
        for jobs in jobs_list:
            rows[(name, jobs, True)] = run_case(m, r, jobs=jobs, max_steps=steps,
                                                max_candidates=n_cand)
            print(f"{name:9s} jobs={jobs} warm: {rows[(name, jobs, True)]}", flush=True)
    if args.smoke:
        return rows
    if args.baseline != "none":
        tvn = rows["today_vs_now"] = today_vs_now(args.baseline, n_cyc, steps,
                                                  specialised=args.specialised)
        for name, res in tvn.items():
            print(f"friction  jobs=2 {name} ({args.baseline if name == 'today' else 'this tree'})"
                  f": {res}", flush=True)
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
    if "today_vs_now" in rows:
        tvn = rows["today_vs_now"]
        today = tvn["today"]
        labels = {"now": "now (kernel auto)", "spec_first": "now, specialised, empty cache",
                  "spec_cached": "now, specialised, cached"}
        for name, res in tvn.items():
            if name == "today":
                continue
            same = res["verdict"] == today["verdict"] and res["sequence"] == today["sequence"]
            print(f"{'friction: wall today / ' + labels[name]:<58} "
                  f"{today['wall_s'] / res['wall_s']:>10.2f}  today ({args.baseline}) "
                  f"{today['wall_s']:.1f} s, now {res['wall_s']:.1f} s; verdicts "
                  f"{'the same' if same else 'DIFFER'}: {res['verdict']} {res['sequence']}"
                  + ("" if same else f" vs {today['verdict']} {today['sequence']}"))
            if "cpu_s" in today and "cpu_s" in res:
                print(f"{'friction: CPU time today / ' + labels[name]:<58} "
                      f"{today['cpu_s'] / res['cpu_s']:>10.2f}  today {today['cpu_s']:.1f} s, "
                      f"now {res['cpu_s']:.1f} s (process + fork workers: robust to the load)")
            print(f"{'friction: simulated cycles today / ' + labels[name]:<58} "
                  f"{today['cycles'] / max(res['cycles'], 1):>10.2f}  today {today['cycles']} "
                  f"in {today['nfev']} evaluations, now {res['cycles']} in {res['nfev']}")
    if ("friction", 2, False) in rows:
        c, w = rows[("friction", 2, False)], rows[("friction", 2, True)]
        print(f"{'friction: wall cold start / warm start (jobs=2)':<58} "
              f"{c['wall_s'] / w['wall_s']:>10.2f}  cold {c['wall_s']:.1f} s, "
              f"{c['cycles_per_eval']:.2f} cycles/evaluation, sequence {c['sequence']}")
    return rows


if __name__ == "__main__":
    sys.exit(0 if main() is not None else 1)
