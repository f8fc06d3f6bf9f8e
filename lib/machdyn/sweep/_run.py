"""Run a sweep: skip the finished points, run the others, keep the table on disk current."""
from __future__ import annotations

import time
from dataclasses import dataclass
from pathlib import Path

import pandas as pd

from machdyn.errors import MachdynInputError

from ._executors import run_dask, run_processes, run_serial
from ._seeds import point_seed
from ._spec import SweepSpec, load_sweep_file
from ._store import SweepStore

__all__ = ["SweepOutcome", "run_sweep"]


@dataclass
class SweepOutcome:
    """What a sweep run gave.

    Attributes
    ----------
    table : pandas.DataFrame
        Every point's row (also written to ``path``).
    path : Path
        The results table.
    computed : int
        Points run by this call.
    skipped : int
        Points found finished and not run again.
    failed : int
        Points whose row has ``status == "error"``.
    """

    table: pd.DataFrame
    path: Path
    computed: int
    skipped: int
    failed: int


def run_sweep(spec: SweepSpec | str | Path, *, scheduler: str | None = None,
              jobs: int | None = None, restart: bool | str = False, progress: bool = True,
              flush_seconds: float = 5.0) -> SweepOutcome:
    """Run (or resume) a sweep.

    Parameters
    ----------
    spec : SweepSpec or path
        The sweep, or its run file (:func:`machdyn.sweep.load_sweep_file`).
    scheduler : str, optional
        Address of a Dask distributed scheduler (``"tcp://host:8786"``); the points then
        run on that cluster. Default: local processes.
    jobs : int, optional
        Local worker processes (default: all cores; 1 runs in this process). Not used
        with ``scheduler`` (the cluster's workers decide).
    restart : bool or "stale"
        ``True``: discard earlier results of this sweep's output instead of resuming.
        ``"stale"``: discard them only when they were made for a different sweep (changed
        grid, constants, seed, function, signature or the code of its package), else
        resume; for outputs that are a cache (the notebooks under ``make reproduce``).
    progress : bool
        Show a tqdm progress bar (stderr).
    flush_seconds : float
        Rewrite the results table at most this often during the run (always at the end;
        the row record is written after every point regardless).

    Returns
    -------
    SweepOutcome

    Raises
    ------
    MachdynInputError
        Bad run file; earlier results of a different sweep at the output (unless
        ``restart``); ``jobs`` together with ``scheduler``; ``jobs < 1``.
    """
    if not isinstance(spec, SweepSpec):
        spec = load_sweep_file(spec)
    if jobs is not None and (isinstance(jobs, bool) or not isinstance(jobs, int) or jobs < 1):
        raise MachdynInputError(f"jobs must be a positive integer, got {jobs!r}",
                                field="--jobs", fix="give --jobs N with N >= 1")
    if scheduler is not None and jobs is not None:
        raise MachdynInputError("--jobs and --scheduler together", field="--jobs",
                                fix="drop --jobs: on a Dask cluster its workers set the "
                                    "parallelism")
    store = SweepStore(spec)
    rows = store.finished(restart=restart)
    done = {i for i, r in rows.items() if r.get("status") == "ok"}
    tasks = [(spec.function, i, dict(p), dict(spec.constants), point_seed(spec.seed, p),
              spec.passes_seed) for i, p in enumerate(spec.points) if i not in done]
    skipped = len(done)
    store.begin()
    bar = None
    if progress:
        from tqdm.auto import tqdm

        bar = tqdm(total=len(spec.points), initial=skipped, desc=spec.sweep_id,
                   unit="point", dynamic_ncols=True)
    computed = 0
    last_flush = time.monotonic()
    try:
        if not tasks:
            stream = iter(())
        elif scheduler is not None:
            stream = run_dask(tasks, scheduler)
        elif jobs == 1 or len(tasks) == 1:
            stream = run_serial(tasks)
        else:
            stream = run_processes(tasks, jobs)
        for index, row in stream:
            store.record(row)
            rows[index] = row
            computed += 1
            if bar is not None:
                bar.update(1)
            if time.monotonic() - last_flush >= flush_seconds:
                store.write_table(rows)
                last_flush = time.monotonic()
    finally:
        store.close()
        if bar is not None:
            bar.close()
        if rows:
            store.write_table(rows)
    table = store.table(rows)
    failed = int((table["status"] == "error").sum())
    return SweepOutcome(table=table, path=store.table_path, computed=computed,
                        skipped=skipped, failed=failed)
