"""Run every benchmark of machdyn (``make bench``); each prints its own table of ratios.

``--smoke``: every benchmark at tiny sizes (what tests/test_benchmarks_smoke.py checks).
"""
from __future__ import annotations

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

import bench_integrators  # noqa: E402
import bench_adams_gear  # noqa: E402
import bench_rivola2002  # noqa: E402
import diagnose_runtime  # noqa: E402
import step_convergence  # noqa: E402


def main(argv=None):
    argv = sys.argv[1:] if argv is None else list(argv)
    smoke = ["--smoke"] if "--smoke" in argv else []
    print("== bench_integrators: specialised / generic / hand-written kernels, simulate(), "
          "solve_ivp, compile ==")
    bench_integrators.main(smoke)
    print("== bench_rivola2002: paper 2's 12-dof model, one revolution at 6500 rpm, ratio to "
          "solve_ivp ==")
    bench_rivola2002.main(smoke)
    print("== bench_adams_gear: paper 3's gear pair, FD vs solve_ivp, sweep 1 vs 2 workers ==")
    bench_adams_gear.main(smoke)
    print("== step_convergence: accuracy of the FD step on paper 1's model, per band, vs "
          "solve_ivp ==")
    step_convergence.main(smoke)
    print("== diagnose_runtime: paper-1 diagnosis, today vs now, warm vs cold start, "
          "jobs 1 vs 2 ==")
    diagnose_runtime.main(smoke or ["--quick", "--specialised"])


if __name__ == "__main__":
    main()
