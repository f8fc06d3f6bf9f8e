"""Executors of a sweep: in-process, local processes, or a Dask distributed cluster.

All three run the same task, :func:`run_point`, which imports the sweep function by its
dotted path in the worker (so nothing but texts and numbers crosses a process boundary)
and turns any exception into an ``error`` row. Each executor yields ``(index, row)`` as
points finish, in completion order. No distribution layer of machdyn's own: the local
executor is :class:`concurrent.futures.ProcessPoolExecutor`, the cluster one is
``dask.distributed.Client(address)``.
"""
from __future__ import annotations

import numbers
import os
import time
import traceback
from typing import Iterator

from ._spec import RESERVED_COLUMNS, resolve_function

__all__ = ["run_point", "run_serial", "run_processes", "run_dask"]


def _check_results(out, parameters) -> dict:
    if not isinstance(out, dict):
        raise TypeError(f"the sweep function returned a {type(out).__name__}, not a dict "
                        "of results")
    clean = {}
    for key, value in out.items():
        if not isinstance(key, str) or not key.isidentifier():
            raise TypeError(f"result name {key!r} is not an identifier")
        if key in RESERVED_COLUMNS or key in parameters:
            raise TypeError(f"result name '{key}' clashes with a parameter or a reserved "
                            f"column ({', '.join(RESERVED_COLUMNS)})")
        if isinstance(value, bool) or isinstance(value, str):
            clean[key] = value
        elif isinstance(value, numbers.Integral):
            clean[key] = int(value)
        elif isinstance(value, numbers.Real):
            clean[key] = float(value)
        else:
            raise TypeError(f"result '{key}' is a {type(value).__name__}, not a scalar "
                            "(number, bool or text)")
    return clean


def run_point(function: str, index: int, point: dict, constants: dict, seed: int,
              passes_seed: bool) -> tuple[int, dict]:
    """Run one point; never raises for an error of the sweep function.

    Returns
    -------
    (int, dict)
        The point index and its row: parameters, results, ``seed``, ``wall_time_s``,
        ``status`` (``ok``/``error``) and ``error`` (the exception, last traceback line).
    """
    t0 = time.perf_counter()
    row = {"point": index, **point}
    try:
        fn, _ = resolve_function(function)
        kwargs = {**point, **constants}
        if passes_seed:
            kwargs["seed"] = seed
        row.update(_check_results(fn(**kwargs), point))
        row.update(status="ok", error="")
    except Exception as exc:  # noqa: BLE001 - recorded in the row, the sweep goes on
        tb = traceback.extract_tb(exc.__traceback__)
        where = f" ({tb[-1].filename}:{tb[-1].lineno})" if tb else ""
        row.update(status="error", error=f"{type(exc).__name__}: {exc}{where}")
    row["seed"] = seed
    row["wall_time_s"] = time.perf_counter() - t0
    return index, row


def _module_of(function: str) -> str:
    """The module of a dotted function path (``pkg.mod:fn`` or ``pkg.mod.fn``)."""
    return function.split(":")[0] if ":" in function else function.rpartition(".")[0]


def run_serial(tasks) -> Iterator[tuple[int, dict]]:
    """Run the tasks one after the other in this process."""
    for task in tasks:
        yield run_point(*task)


def run_processes(tasks, jobs: int | None) -> Iterator[tuple[int, dict]]:
    """Run the tasks on ``jobs`` local worker processes (default: all cores).

    On an interruption (Ctrl-C, an exception in the consumer) the queued points are
    cancelled; only the points in flight are lost.
    """
    import multiprocessing
    from concurrent.futures import ProcessPoolExecutor, as_completed

    workers = jobs or os.cpu_count() or 1
    # workers start from a clean server process (not a fork of this one, which may hold
    # threads: a progress bar, a Dask client, numba's) and import the function themselves
    method = "forkserver" if "forkserver" in multiprocessing.get_all_start_methods() else "spawn"
    ctx = multiprocessing.get_context(method)
    if method == "forkserver" and tasks:
        # the server imports the sweep function's module once (numpy, scipy, numba, the
        # library) and every worker forks from it with the imports done, instead of each
        # worker importing them again (seconds per worker); takes effect when this process
        # starts its server, i.e. at its first local sweep; an import error is left to the
        # worker, where run_point records it
        ctx.set_forkserver_preload(["__main__", _module_of(tasks[0][0])])
    pool = ProcessPoolExecutor(max_workers=min(workers, max(1, len(tasks))), mp_context=ctx)
    try:
        futures = [pool.submit(run_point, *task) for task in tasks]
        for fut in as_completed(futures):
            yield fut.result()
    finally:
        pool.shutdown(wait=True, cancel_futures=True)


def run_dask(tasks, address: str) -> Iterator[tuple[int, dict]]:
    """Run the tasks on the Dask distributed cluster whose scheduler is at ``address``.

    The workers need machdyn and the sweep function's module importable (same
    environment). On an interruption the pending futures are cancelled.
    """
    from dask.distributed import Client, as_completed

    with Client(address) as client:
        futures = [client.submit(run_point, *task, pure=False, key=f"sweep-point-{task[1]}-"
                                 f"{time.time_ns()}") for task in tasks]
        try:
            for fut in as_completed(futures):
                yield fut.result()
        finally:
            client.cancel([f for f in futures if not f.done()])


def default_jobs() -> int:
    """All cores of this machine."""
    return os.cpu_count() or 1


