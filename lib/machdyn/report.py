"""The reproduction report: rows, verdicts, schema validation, Markdown rendering.

A notebook ends by building rows — one per (paper, item, quantity) — and calling
:func:`write_rows`; the runner (:mod:`machdyn.runner`) adds provenance and merges them into
``figures/report.json``, which is validated against ``docs/report.schema.json`` and
rendered to ``figures/REPORT.md``.

Verdicts
--------
``reproduced``      our value lies within the tolerance of the paper's value (or, for rows
                    without a paper value, the notebook's own correctness check passed);
``partly``          part of a range agrees, or the shape agrees but not the number;
``not_reproduced``  an honest miss, with the reason;
``failed``          the notebook did not run to the end.
"""
from __future__ import annotations

import datetime as _dt
import hashlib
import json
import math
import os
import subprocess
from importlib import metadata
from pathlib import Path
from typing import Any, Iterable, Mapping, Sequence

from .errors import MachdynInputError
from .io.atomic import atomic_write_text
from .paths import repo_root

__all__ = ["PAPERS", "VERDICTS", "make_row", "judge", "write_rows", "read_rows",
           "validate_report", "render_markdown", "write_report", "load_report",
           "merge_rows", "provenance_packages", "git_commit", "sha256_file"]

PAPERS = ("dalpiaz1992", "rivola2002", "adams-gear", "machdyn")
VERDICTS = ("reproduced", "partly", "not_reproduced", "failed")
ROWS_FILE = "rows.json"
_PACKAGES = ("machdyn", "numpy", "scipy", "numba", "pywavelets", "matplotlib", "pandas",
             "papermill")
_ROW_KEYS = ("paper", "item", "quantity", "paper_value", "reproduced_value", "unit",
             "tolerance", "verdict", "reason", "figure")


def _as_value(v: Any, name: str):
    if v is None:
        return None
    if isinstance(v, (list, tuple)):
        if len(v) != 2:
            raise MachdynInputError(f"{name} has {len(v)} entries", field=name,
                                    fix="give a number, a [low, high] pair or None")
        lo, hi = (_as_value(x, name) for x in v)
        return [lo, hi]
    x = float(v)
    if not math.isfinite(x):
        raise MachdynInputError(f"{name} is {x}", field=name,
                                fix="report None for a missing value and say why in reason")
    return x


def judge(paper_value, reproduced_value, tolerance: Mapping[str, float] | None) -> str:
    """Verdict of a reproduced value against a paper value with a tolerance.

    Parameters
    ----------
    paper_value : float or (float, float)
        The paper's number or its [low, high] range.
    reproduced_value : float or (float, float)
        Our number or range.
    tolerance : {"rel": r} or {"abs": a}
        Allowed deviation; relative to the paper value (for a range: the range is widened
        by the tolerance at each end).

    Returns
    -------
    str
        ``"reproduced"`` when every reproduced number lies in the widened paper interval;
        ``"partly"`` when a reproduced range overlaps it without lying inside;
        ``"not_reproduced"`` otherwise.
    """
    if paper_value is None or reproduced_value is None or tolerance is None:
        raise ValueError("judge needs a paper value, a reproduced value and a tolerance")
    lo, hi = (paper_value if isinstance(paper_value, (list, tuple))
              else (paper_value, paper_value))
    lo, hi = min(lo, hi), max(lo, hi)
    if "rel" in tolerance:
        r = float(tolerance["rel"])
        lo_w, hi_w = lo - r * abs(lo), hi + r * abs(hi)
    else:
        a = float(tolerance["abs"])
        lo_w, hi_w = lo - a, hi + a
    ours = (reproduced_value if isinstance(reproduced_value, (list, tuple))
            else (reproduced_value, reproduced_value))
    inside = [lo_w <= float(x) <= hi_w for x in ours]
    if all(inside):
        return "reproduced"
    o_lo, o_hi = min(ours), max(ours)
    if o_lo <= hi_w and o_hi >= lo_w:
        return "partly"
    return "not_reproduced"


def make_row(*, paper: str, item: str, quantity: str, paper_value=None,
             reproduced_value=None, unit: str = "", tolerance=None, verdict: str | None = None,
             reason: str = "", figure: str | os.PathLike | None = None) -> dict:
    """Build one report row, checking its fields.

    When ``verdict`` is omitted it is computed with :func:`judge` (which needs a paper
    value, our value and a tolerance). Rows without a paper value (``paper="machdyn"``
    demonstrations) must give ``verdict`` explicitly — the result of the notebook's own
    correctness check.

    Returns
    -------
    dict
        A row with the keys of ``docs/report.schema.json`` except the runner-added
        ``notebook`` and ``provenance``.
    """
    if paper not in PAPERS:
        raise MachdynInputError(f"unknown paper '{paper}'", field="paper",
                                fix=f"use one of {', '.join(PAPERS)}")
    pv = _as_value(paper_value, "paper_value")
    rv = _as_value(reproduced_value, "reproduced_value")
    if tolerance is not None:
        if not (isinstance(tolerance, Mapping) and len(tolerance) == 1
                and set(tolerance) <= {"rel", "abs"}):
            raise MachdynInputError(f"tolerance {tolerance!r}", field="tolerance",
                                    fix='use {"rel": 0.1} or {"abs": 5.0}')
        tolerance = {k: float(v) for k, v in tolerance.items()}
    if verdict is None:
        verdict = judge(pv, rv, tolerance)
    if verdict not in VERDICTS:
        raise MachdynInputError(f"unknown verdict '{verdict}'", field="verdict",
                                fix=f"use one of {', '.join(VERDICTS)}")
    if verdict != "reproduced" and not reason:
        raise MachdynInputError(f"verdict '{verdict}' without a reason", field="reason",
                                fix="say why the item is not (fully) reproduced")
    return {"paper": paper, "item": item, "quantity": quantity, "paper_value": pv,
            "reproduced_value": rv, "unit": unit, "tolerance": tolerance,
            "verdict": verdict, "reason": reason,
            "figure": None if figure is None else _repo_relative(figure)}


def _repo_relative(p: str | os.PathLike) -> str:
    """Absolute paths under the repo become repo-relative; relative paths already are."""
    path = Path(p)
    if not path.is_absolute():
        return path.as_posix()
    try:
        return path.resolve().relative_to(repo_root()).as_posix()
    except ValueError:
        return path.as_posix()


def sha256_file(path: str | os.PathLike) -> str:
    """Hex sha256 of a file's bytes."""
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def write_rows(output_dir: str | os.PathLike, rows: Sequence[Mapping], *,
               seed: int | None = None, params_files: Iterable[str | os.PathLike] = ()) -> Path:
    """Write a notebook's report rows to ``<output_dir>/rows.json`` (atomically).

    Parameters
    ----------
    output_dir : path-like
        The notebook's output folder.
    rows : sequence of dict
        Rows from :func:`make_row` (plain dicts with the same keys are checked the same way).
    seed : int, optional
        The run's random seed (provenance).
    params_files : iterable of path-like
        Params/model files the notebook used; their sha256 goes into the provenance.

    Returns
    -------
    Path
        The written file.
    """
    checked = [make_row(**{k: r.get(k) for k in _ROW_KEYS if k in r}) for r in rows]
    hashes = {_repo_relative(p): sha256_file(p) for p in params_files}
    payload = {"rows": checked, "seed": seed, "params_sha256": hashes}
    out = Path(output_dir) / ROWS_FILE
    atomic_write_text(out, json.dumps(payload, indent=1) + "\n")
    return out


def read_rows(output_dir: str | os.PathLike) -> dict:
    """Read what :func:`write_rows` wrote (``{"rows", "seed", "params_sha256"}``)."""
    path = Path(output_dir) / ROWS_FILE
    if not path.is_file():
        raise MachdynInputError("the notebook wrote no report rows", file=path,
                                fix="end the notebook with machdyn.report.write_rows(...)")
    return json.loads(path.read_text())


def git_commit(root: str | os.PathLike | None = None) -> str | None:
    """HEAD commit of the clone (``-dirty`` appended when tracked files changed), or None."""
    root = Path(root) if root else repo_root()
    try:
        head = subprocess.run(["git", "rev-parse", "HEAD"], cwd=root, capture_output=True,
                              text=True, check=True).stdout.strip()
        dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"],
                               cwd=root, capture_output=True, text=True,
                               check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return None
    return head + ("-dirty" if dirty else "")


def provenance_packages() -> dict:
    """Versions of the packages that shape the numbers."""
    out = {}
    for name in _PACKAGES:
        try:
            out[name] = metadata.version(name)
        except metadata.PackageNotFoundError:
            out[name] = "not installed"
    return out


def merge_rows(existing: Sequence[Mapping], new: Sequence[Mapping],
               notebooks: Iterable[str]) -> list[dict]:
    """Replace the rows of ``notebooks`` in ``existing`` by ``new``; keep all others.

    Order: existing rows keep their place; the re-run notebooks' rows take the place of
    their first old row (appended at the end when the notebook is new).
    """
    rerun = set(notebooks)
    out: list[dict] = []
    placed = set()
    by_nb: dict[str, list] = {}
    for r in new:
        by_nb.setdefault(r["notebook"], []).append(dict(r))
    for r in existing:
        nb = r["notebook"]
        if nb in rerun:
            if nb not in placed:
                out.extend(by_nb.get(nb, []))
                placed.add(nb)
            continue
        out.append(dict(r))
    for nb, rows in by_nb.items():
        if nb not in placed:
            out.extend(rows)
    return out


def _schema() -> dict:
    return json.loads((repo_root() / "docs" / "report.schema.json").read_text())


def validate_report(report: Mapping, *, source: str | os.PathLike = "report") -> None:
    """Validate a report against ``docs/report.schema.json``.

    Raises
    ------
    MachdynInputError
        Naming the JSON path of the first violation.
    """
    import jsonschema

    validator = jsonschema.Draft202012Validator(
        _schema(), format_checker=jsonschema.Draft202012Validator.FORMAT_CHECKER)
    errors = sorted(validator.iter_errors(report), key=lambda e: list(e.path))
    if errors:
        e = errors[0]
        path = "/".join(str(p) for p in e.path) or "(top level)"
        raise MachdynInputError(f"report does not match docs/report.schema.json: {e.message}",
                                file=source, field=path,
                                fix="build rows with machdyn.report.make_row")


def _fmt(v) -> str:
    if v is None:
        return "—"
    if isinstance(v, list):
        return f"{_fmt(v[0])} – {_fmt(v[1])}"
    if v == 0:
        return "0"
    a = abs(v)
    return f"{v:.3g}" if 1e-3 <= a < 1e5 else f"{v:.3e}"


def _fmt_tol(t) -> str:
    if not t:
        return "—"
    return f"±{t['rel'] * 100:g} %" if "rel" in t else f"±{t['abs']:g}"


_ICON = {"reproduced": "✅ reproduced", "partly": "🟡 partly",
         "not_reproduced": "❌ not reproduced", "failed": "💥 failed"}


def render_markdown(report: Mapping) -> str:
    """Render the report as Markdown: a summary, then one table per paper."""
    rows = report["rows"]
    lines = ["# machdyn reproduction report", "",
             f"Generated {report['generated_utc']} by machdyn {report['machdyn_version']}. "
             "Regenerate with `make reproduce`; schema: `docs/report.schema.json`.", ""]
    counts = {v: sum(r["verdict"] == v for r in rows) for v in VERDICTS}
    lines.append("| verdict | rows |")
    lines.append("|---|---|")
    lines += [f"| {_ICON[v]} | {counts[v]} |" for v in VERDICTS]
    lines.append("")
    titles = {"dalpiaz1992": "Dalpiaz & Maggiore 1992 — Monitoring automatic machines",
              "rivola2002": "Rivola, Carlini & Dalpiaz — desmodromic valve train",
              "adams-gear": "MSC.ADAMS spur gear pair",
              "machdyn": "machdyn checks without a paper value (signal layer, core)"}
    for paper in PAPERS:
        prow = [r for r in rows if r["paper"] == paper]
        if not prow:
            continue
        lines += [f"## {titles[paper]}", "",
                  "| item | quantity | paper | ours | unit | tolerance | verdict | reason | figure |",
                  "|---|---|---|---|---|---|---|---|---|"]
        for r in prow:
            fig = f"[png]({Path(r['figure']).relative_to('figures').as_posix()})" if (
                r["figure"] and r["figure"].startswith("figures/")) else (r["figure"] or "—")
            reason = r["reason"].replace("|", "\\|").replace("\n", " ")
            lines.append(f"| {r['item']} | {r['quantity']} | {_fmt(r['paper_value'])} | "
                         f"{_fmt(r['reproduced_value'])} | {r['unit']} | "
                         f"{_fmt_tol(r['tolerance'])} | {_ICON[r['verdict']]} | {reason} | {fig} |")
        lines.append("")
    prov = rows[0]["provenance"] if rows else None
    if prov:
        lines += ["## Provenance", "",
                  f"- git commit: `{prov['git_commit']}`",
                  "- packages: " + ", ".join(f"{k} {v}" for k, v in prov["packages"].items()),
                  "- each row of `report.json` carries its own commit, params-file hashes, "
                  "seed and `fast` flag.", ""]
    return "\n".join(lines)


def load_report(path: str | os.PathLike) -> dict | None:
    """Read an existing report (None when there is none)."""
    p = Path(path)
    if not p.is_file():
        return None
    report = json.loads(p.read_text())
    validate_report(report, source=p)
    return report


def write_report(rows: Sequence[Mapping], figures_dir: str | os.PathLike) -> dict:
    """Validate and write ``report.json`` and ``REPORT.md`` into ``figures_dir`` atomically."""
    from . import __version__

    report = {"schema_version": 1,
              "generated_utc": _dt.datetime.now(_dt.timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ"),
              "machdyn_version": __version__, "rows": [dict(r) for r in rows]}
    validate_report(report)
    figures_dir = Path(figures_dir)
    atomic_write_text(figures_dir / "report.json", json.dumps(report, indent=1) + "\n")
    atomic_write_text(figures_dir / "REPORT.md", render_markdown(report))
    return report
