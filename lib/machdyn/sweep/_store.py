"""Where a sweep's results live on disk, and how a re-run finds the finished points.

Three files, side by side:

* ``<output>.csv`` -- the results table (one row per point: ``point``, the parameters,
  the results, ``seed``, ``wall_time_s``, ``status``, ``error``), always rewritten
  atomically (:func:`machdyn.io.atomic.atomic_path`), so a reader never sees half a table;
* ``<output>.csv.sweep.json`` -- what the results were computed for (function, its
  signature, points, constants, seed) and its SHA-256 fingerprint, written atomically
  before the first point runs;
* ``<output>.csv.rows.jsonl`` -- the append-only record: one JSON line per finished point,
  flushed and fsynced as soon as the point returns. A run killed at any instant leaves
  every returned point on disk (at worst a torn last line, which is ignored), so it
  loses only the points in flight. JSON keeps ints, floats (shortest repr, exact) and
  texts as they were, so the table rebuilt from it is bit-identical.

A re-run reads the record, refuses a record made for a different sweep (naming what
changed) unless told to restart, and runs only the points without an ``ok`` row
(failed points are tried again).
"""
from __future__ import annotations

import contextlib
import json
import os
from pathlib import Path

import pandas as pd

from machdyn.errors import MachdynInputError
from machdyn.io.atomic import atomic_path, atomic_write_text

from ._spec import RESERVED_COLUMNS, SweepSpec

__all__ = ["SweepStore", "load_results"]


def load_results(path: str | Path) -> pd.DataFrame:
    """Read a sweep results table (floats exactly as written).

    Parameters
    ----------
    path : str or Path
        The ``.csv`` table a sweep wrote.

    Returns
    -------
    pandas.DataFrame
        One row per point; ``error`` is ``""`` for points that ran.
    """
    path = Path(path)
    if not path.is_file():
        raise MachdynInputError("no sweep results table", file=path,
                                fix="run the sweep first: python -m machdyn sweep RUNFILE")
    # pandas >= 3 parses floats round-trip by default; the error text stays a text
    table = pd.read_csv(path)
    if "error" in table:
        table["error"] = ["" if pd.isna(v) else str(v) for v in table["error"]]
    return table


class SweepStore:
    """The on-disk state of one sweep (see the module docstring).

    Parameters
    ----------
    spec : SweepSpec
        The sweep.
    """

    def __init__(self, spec: SweepSpec):
        self.spec = spec
        self.table_path = Path(spec.output)
        self.meta_path = self.table_path.with_name(self.table_path.name + ".sweep.json")
        self.rows_path = self.table_path.with_name(self.table_path.name + ".rows.jsonl")
        self._fh = None

    # -- reading -------------------------------------------------------------------------
    def _read_rows(self) -> list[dict]:
        rows = []
        if not self.rows_path.is_file():
            return rows
        with open(self.rows_path, encoding="utf-8") as fh:
            for line in fh:
                line = line.strip()
                if not line:
                    continue
                try:
                    rows.append(json.loads(line))
                except json.JSONDecodeError:
                    # a torn last line of a killed run: that point was in flight
                    continue
        return rows

    def _refuse(self, what: str):
        n = sum(r.get("status") == "ok" for r in self._read_rows())
        raise MachdynInputError(
            what, file=self.spec.path, field="output",
            fix=f"rerun with --restart (restart=True) to discard {self.table_path} and its "
                f"{n} finished point(s), restore the run file, or set another output:")

    def finished(self, *, restart: bool | str = False) -> dict[int, dict]:
        """Rows already computed for this very sweep, point index -> row.

        Parameters
        ----------
        restart : bool or "stale"
            ``True``: discard every earlier result of this output instead of resuming.
            ``"stale"``: discard them only if they belong to a different sweep (or have no
            record), else resume -- for outputs that are a cache (``build/``), such as
            the notebooks' sweeps under ``make reproduce``.

        Raises
        ------
        MachdynInputError
            Earlier results exist for a different sweep (changed points, constants,
            seed, function, its signature or its package's code) or without a record,
            and ``restart`` is False.
        """
        if restart not in (True, False, "stale"):
            raise MachdynInputError(f"restart must be True, False or 'stale', got {restart!r}",
                                    field="restart", fix="pass restart=True, False or 'stale'")
        if restart == "stale" and self._is_stale():
            restart = True
        if restart is True:
            for p in (self.table_path, self.meta_path, self.rows_path):
                with contextlib.suppress(FileNotFoundError):
                    p.unlink()
            return {}
        if self.meta_path.is_file():
            try:
                meta = json.loads(self.meta_path.read_text(encoding="utf-8"))
            except json.JSONDecodeError:
                self._refuse(f"the sweep record {self.meta_path} is not valid JSON")
            if meta.get("fingerprint") != self.spec.fingerprint:
                old = meta.get("identity", {})
                new = self.spec.identity()
                labels = {"points": "grid/points", "parameters": "parameter names",
                          "constants": "constants", "seed": "seed", "function": "function",
                          "signature": "function signature",
                          "code": "source code of the function's package"}
                changed = [labels[k] for k in labels if old.get(k) != new.get(k)] or ["?"]
                self._refuse(f"{self.table_path} holds results of a different sweep "
                             f"(changed: {', '.join(changed)})")
        elif self.table_path.exists() or self.rows_path.exists():
            self._refuse(f"{self.table_path} exists but has no sweep record "
                         f"({self.meta_path.name}); machdyn cannot tell what it holds")
        done: dict[int, dict] = {}
        for row in self._read_rows():
            i = row.get("point")
            if not isinstance(i, int) or not 0 <= i < len(self.spec.points):
                continue
            if any(row.get(k) != v for k, v in self.spec.points[i].items()):
                continue
            done[i] = row  # the last record of a point wins (a retried failure)
        return {i: r for i, r in done.items()}

    def _is_stale(self) -> bool:
        """Earlier results at the output that :meth:`finished` would refuse to resume."""
        if self.meta_path.is_file():
            try:
                meta = json.loads(self.meta_path.read_text(encoding="utf-8"))
            except json.JSONDecodeError:
                return True
            return meta.get("fingerprint") != self.spec.fingerprint
        return self.table_path.exists() or self.rows_path.exists()

    # -- writing -------------------------------------------------------------------------
    def begin(self):
        """Write the sweep record (atomically) and open the row record for appending."""
        self.table_path.parent.mkdir(parents=True, exist_ok=True)
        meta = {"sweep": self.spec.sweep_id, "fingerprint": self.spec.fingerprint,
                "run_file": None if self.spec.path is None else str(self.spec.path),
                "identity": self.spec.identity()}
        atomic_write_text(self.meta_path, json.dumps(meta, indent=1, sort_keys=True,
                                                     default=repr) + "\n")
        torn = False
        if self.rows_path.is_file() and self.rows_path.stat().st_size:
            with open(self.rows_path, "rb") as fh:
                fh.seek(-1, os.SEEK_END)
                torn = fh.read(1) != b"\n"
        self._fh = open(self.rows_path, "a", encoding="utf-8")
        if torn:  # end the torn line of a killed run so the next record starts clean
            self._fh.write("\n")

    def record(self, row: dict):
        """Append one finished point to the record; on disk when this returns."""
        self._fh.write(json.dumps(row, default=repr) + "\n")
        self._fh.flush()
        os.fsync(self._fh.fileno())

    def close(self):
        """Close the row record."""
        if self._fh is not None:
            self._fh.close()
            self._fh = None

    def table(self, rows: dict[int, dict]) -> pd.DataFrame:
        """The results table of ``rows`` (point index -> row), sorted by point."""
        params = list(self.spec.parameters)
        results: list[str] = []
        for i in sorted(rows):
            for key in rows[i]:
                if key not in RESERVED_COLUMNS and key not in params and key not in results:
                    results.append(key)
        columns = ["point", *params, *results, "seed", "wall_time_s", "status", "error"]
        records = [{c: rows[i].get(c) for c in columns} for i in sorted(rows)]
        frame = pd.DataFrame.from_records(records, columns=columns)
        frame["error"] = frame["error"].fillna("").astype(str)
        return frame

    def write_table(self, rows: dict[int, dict]) -> pd.DataFrame:
        """Rewrite the results table atomically; returns it."""
        frame = self.table(rows)
        with atomic_path(self.table_path) as tmp:
            frame.to_csv(tmp, index=False)
        return frame
