"""Sweep functions for tests/test_sweep.py (importable as ``sweep_functions:<name>``
with tests/ on PYTHONPATH; not collected by pytest)."""
import os
import time

import numpy as np


def analytic(a, b, scale=1.0, seed=None):
    """f = scale (a^2 + 3 b), g = a b, u = the first uniform draw of the point's seed."""
    return {"f": scale * (a * a + 3.0 * b), "g": a * b,
            "u": float(np.random.default_rng(seed).uniform())}


def counted(a, b, calls_dir, delay_s=0.0):
    """Leave one marker file per call in ``calls_dir`` (names the point), then sleep."""
    marker = os.path.join(calls_dir, f"a{a}_b{b}_{os.getpid()}_{time.time_ns()}")
    with open(marker, "w") as fh:
        fh.write("called\n")
    time.sleep(delay_s)
    return {"f": a + 10.0 * b}


def failing(a):
    """Raises for a == 2."""
    if a == 2:
        raise ValueError("a == 2 is not allowed")
    return {"twice": 2 * a}


#: the process that imported this module (the fork server when the pool preloads it)
IMPORT_PID = os.getpid()


def import_process(a):
    """``imported_here`` = 1 if this module was imported by the calling process itself, 0 if
    it came with the process (imported by the fork server before the worker forked)."""
    return {"imported_here": int(IMPORT_PID == os.getpid()), "pid": os.getpid()}
