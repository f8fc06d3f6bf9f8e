"""Run every benchmark of machdyn (``make bench``); each prints its own table of ratios."""
from __future__ import annotations

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

import bench_integrators  # noqa: E402
import diagnose_runtime  # noqa: E402


def main():
    print("== bench_integrators: compiled FD kernel vs solve_ivp reference ==")
    bench_integrators.main()
    print("== diagnose_runtime: paper-1 diagnosis, warm vs cold start, jobs 1 vs 2 ==")
    diagnose_runtime.main(["--quick"])


if __name__ == "__main__":
    main()
