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

Evidence classes
----------------
A verdict says whether a number agrees; the row's ``evidence`` says what the agreement is
worth. Every row names one class (when in doubt, the weaker one):

``independent``       a prediction of a number the paper prints, nothing tuned to it;
``qualitative``       the paper gives no number and the threshold was chosen here
                      (``criterion_commit`` names the commit that fixed it);
``calibrated``        the number (or the model behind it) was adjusted to meet it;
``by_construction``   the number follows from how the model or bench was built;
``self_consistency``  model vs a virtual bench built from the same model;
``configuration``     an echo of a set-up value (averages, resolution);
``method_check``      a signal or numerics check against an exact answer;
``in_sample``         a score on the cases the method was developed on;
``out_of_sample``     a score on cases committed before the method was changed.

``criterion_fixed`` says whether the threshold/tolerance was fixed ``before_result`` or
``after_result`` (changed after seeing a result).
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

__all__ = ["PAPERS", "VERDICTS", "EVIDENCE", "CRITERION_FIXED", "SCHEMA_VERSION", "make_row", "judge", "write_rows", "read_rows",
           "validate_report", "render_markdown", "write_report", "load_report",
           "merge_rows", "evidence_counts", "provenance_packages", "git_commit", "sha256_file"]

PAPERS = ("dalpiaz1992", "rivola2002", "adams-gear", "machdyn")
VERDICTS = ("reproduced", "partly", "not_reproduced", "failed")
EVIDENCE = ("independent", "qualitative", "calibrated", "by_construction", "self_consistency",
            "configuration", "method_check", "in_sample", "out_of_sample")
CRITERION_FIXED = ("before_result", "after_result")
SCHEMA_VERSION = 2
#: ``criterion_commit`` of a qualitative row whose criterion is not committed yet; refused in
#: a committed report (tests/test_report_provenance.py).
PENDING_COMMIT = "pending"
_COMMIT_RE = __import__("re").compile(r"^[0-9a-f]{7,40}$")
ROWS_FILE = "rows.json"
_PACKAGES = ("machdyn", "numpy", "scipy", "numba", "pywavelets", "matplotlib", "pandas",
             "papermill")
_ROW_KEYS = ("paper", "item", "quantity", "paper_value", "reproduced_value", "unit",
             "tolerance", "verdict", "reason", "figure", "evidence", "criterion_fixed",
             "criterion_commit")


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
             reason: str = "", figure: str | os.PathLike | None = None,
             evidence: str | None = None, criterion_fixed: str | None = None,
             criterion_commit: str | None = None) -> dict:
    """Build one report row, checking its fields.

    When ``verdict`` is omitted it is computed with :func:`judge` (which needs a paper
    value, our value and a tolerance). Rows without a paper value (``paper="machdyn"``
    demonstrations) must give ``verdict`` explicitly — the result of the notebook's own
    correctness check.

    Parameters
    ----------
    evidence : str
        Required: one of :data:`EVIDENCE` (see the module docstring). When in doubt, the
        weaker class.
    criterion_fixed : {"before_result", "after_result"}
        Required: was the threshold/tolerance fixed before the result was seen?
    criterion_commit : str, optional
        Required for ``evidence="qualitative"``: the git commit (7–40 hex digits) at which the
        criterion was fixed, or ``"pending"`` while it is not committed yet.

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
    where = f"row '{item}: {quantity}'"
    if evidence not in EVIDENCE:
        raise MachdynInputError(f"{where} has evidence {evidence!r}", field="evidence",
                                fix=f"say what kind of evidence the row is: one of "
                                    f"{', '.join(EVIDENCE)} (when in doubt, the weaker)")
    if criterion_fixed not in CRITERION_FIXED:
        raise MachdynInputError(f"{where} has criterion_fixed {criterion_fixed!r}",
                                field="criterion_fixed",
                                fix="say whether the threshold was fixed 'before_result' or "
                                    "'after_result' (changed after a result was seen)")
    if criterion_commit is not None:
        criterion_commit = str(criterion_commit)
        if criterion_commit != PENDING_COMMIT and not _COMMIT_RE.match(criterion_commit):
            raise MachdynInputError(f"{where} has criterion_commit {criterion_commit!r}",
                                    field="criterion_commit",
                                    fix="give the git hash (7-40 hex digits) of the commit that "
                                        f"fixed the criterion, or '{PENDING_COMMIT}'")
    elif evidence == "qualitative":
        raise MachdynInputError(f"{where} is qualitative without criterion_commit",
                                field="criterion_commit",
                                fix="name the commit at which the threshold was fixed "
                                    f"(git log -S '<threshold>'), or '{PENDING_COMMIT}'")
    return {"paper": paper, "item": item, "quantity": quantity, "paper_value": pv,
            "reproduced_value": rv, "unit": unit, "tolerance": tolerance,
            "verdict": verdict, "reason": reason,
            "figure": None if figure is None else _repo_relative(figure),
            "evidence": evidence, "criterion_fixed": criterion_fixed,
            "criterion_commit": criterion_commit}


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
        Params/model files the notebook used; their sha256 goes into the provenance. A
        relative path is taken from the repository root (a notebook runs in ``notebooks/``).

    Returns
    -------
    Path
        The written file.
    """
    checked = [make_row(**{k: r.get(k) for k in _ROW_KEYS if k in r}) for r in rows]
    from .paths import resolve
    files = [resolve(p) for p in params_files]
    hashes = {_repo_relative(p): sha256_file(p) for p in files}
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
    """HEAD commit of the clone (``-dirty`` appended when tracked files changed), or None.

    Changes under ``figures/`` do not count: that is where the report and the figures are
    being written, so a run of several notebooks stays traceable to one commit.
    """
    root = Path(root) if root else repo_root()
    try:
        head = subprocess.run(["git", "rev-parse", "HEAD"], cwd=root, capture_output=True,
                              text=True, check=True).stdout.strip()
        dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no", "--",
                                ".", ":(exclude)figures"],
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
_TITLES = {"dalpiaz1992": "Dalpiaz & Maggiore 1992 — Monitoring automatic machines",
           "rivola2002": "Rivola, Carlini & Dalpiaz — desmodromic valve train",
           "adams-gear": "MSC.ADAMS spur gear pair",
           "machdyn": "machdyn checks without a paper value (signal layer, core, diagnosis)"}
_EVIDENCE_NOTE = {
    "independent": "a prediction of a number the paper prints, nothing tuned to it",
    "qualitative": "no number in the paper; threshold chosen here (commit given)",
    "calibrated": "adjusted to meet the number (or the model was revised while it missed)",
    "by_construction": "follows from how the model or bench was built",
    "self_consistency": "model vs a virtual bench built from the same model",
    "configuration": "an echo of a set-up value",
    "method_check": "signal/numerics check against an exact answer",
    "in_sample": "score on the cases the method was developed on",
    "out_of_sample": "score on cases committed before the method was changed",
}


def evidence_counts(rows: Sequence[Mapping], paper: str | None = None) -> dict:
    """``{evidence: {verdict: n}}`` over the rows (of one paper, or all)."""
    out = {e: {v: 0 for v in VERDICTS} for e in EVIDENCE}
    for r in rows:
        if paper is None or r["paper"] == paper:
            out[r["evidence"]][r["verdict"]] += 1
    return out


def _headline(rows: Sequence[Mapping]) -> list[str]:
    """The report's first sentences: independent reproductions of printed numbers first."""
    ind = [r for r in rows if r["evidence"] == "independent"]
    n_ind = sum(r["verdict"] == "reproduced" for r in ind)
    per = ", ".join(f"{p} {sum(r['verdict'] == 'reproduced' for r in ind if r['paper'] == p)}"
                    f"/{sum(r['paper'] == p for r in ind)}" for p in PAPERS
                    if any(r["paper"] == p for r in ind))
    oos = [r for r in rows if r["evidence"] == "out_of_sample"]
    lines = [f"**Independent reproductions of printed numbers: {n_ind} of {len(ind)} "
             f"independent rows** ({per or 'none'}). "
             f"All other rows are weaker evidence (calibrated, by construction, "
             f"self-consistency with a virtual bench, configuration echoes, qualitative claims "
             f"with thresholds chosen here, method checks, in-sample scores); "
             f"{len(rows)} rows in all."]
    if oos:
        lines.append(f"Out-of-sample rows: {sum(r['verdict'] == 'reproduced' for r in oos)} "
                     f"of {len(oos)} pass.")
    return lines


def _matrix(rows: Sequence[Mapping], paper: str) -> list[str]:
    counts = evidence_counts(rows, paper)
    lines = ["| evidence | " + " | ".join(_ICON[v] for v in VERDICTS) + " | rows |",
             "|---|" + "---|" * (len(VERDICTS) + 1)]
    for e in EVIDENCE:
        n = sum(counts[e].values())
        if n:
            lines.append(f"| `{e}` | " + " | ".join(str(counts[e][v]) for v in VERDICTS)
                         + f" | {n} |")
    return lines


def _anchor(title: str) -> str:
    keep = "".join(c for c in title.lower() if c.isalnum() or c in " -")
    return keep.replace(" ", "-")


def render_markdown(report: Mapping) -> str:
    """Render the report: headline, verdict × evidence per paper, one table per paper."""
    rows = report["rows"]
    lines = ["# machdyn reproduction report", ""]
    if report.get("uncommitted_changes"):
        lines += ["> **⚠ UNCOMMITTED CHANGES.** This report was written from a working tree "
                  "with uncommitted changes: its rows cannot be traced to a commit. Commit, "
                  "then regenerate with `make reproduce`.", ""]
    lines += [f"Generated {report['generated_utc']} by machdyn {report['machdyn_version']}. "
              "Regenerate with `make reproduce`; schema: `docs/report.schema.json`.", ""]
    lines += _headline(rows) + [""]
    lines += ["## Verdict × evidence, per paper", ""]
    for paper in PAPERS:
        if any(r["paper"] == paper for r in rows):
            lines += [f"**[{_TITLES[paper]}](#{_anchor(_TITLES[paper])})**", ""]
            lines += _matrix(rows, paper) + [""]
    lines += ["Evidence classes: " + "; ".join(f"`{k}` — {v}" for k, v in
                                               _EVIDENCE_NOTE.items()) + ". "
              "`criterion` says whether the threshold was fixed before or after the result "
              "was seen (a qualitative row also names the commit that fixed it).", ""]
    for paper in PAPERS:
        prow = [r for r in rows if r["paper"] == paper]
        if not prow:
            continue
        lines += [f"## {_TITLES[paper]}", "",
                  "| item | quantity | paper | ours | unit | tolerance | verdict | evidence "
                  "| criterion | reason | figure |",
                  "|---|---|---|---|---|---|---|---|---|---|---|"]
        for r in prow:
            fig = f"[png]({Path(r['figure']).relative_to('figures').as_posix()})" if (
                r["figure"] and r["figure"].startswith("figures/")) else (r["figure"] or "—")
            reason = r["reason"].replace("|", "\\|").replace("\n", " ")
            crit = r["criterion_fixed"].replace("_result", "")
            if r.get("criterion_commit"):
                crit += f" (`{r['criterion_commit'][:9]}`)"
            lines.append(f"| {r['item']} | {r['quantity']} | {_fmt(r['paper_value'])} | "
                         f"{_fmt(r['reproduced_value'])} | {r['unit']} | "
                         f"{_fmt_tol(r['tolerance'])} | {_ICON[r['verdict']]} | "
                         f"`{r['evidence']}` | {crit} | {reason} | {fig} |")
        lines.append("")
    commits = sorted({r["provenance"]["git_commit"] or "unknown" for r in rows})
    prov = rows[0]["provenance"] if rows else None
    if prov:
        lines += ["## Provenance", "",
                  "- git commit: " + ", ".join(f"`{c}`" for c in commits)
                  + ("" if len(commits) == 1 else " (rows from several commits)"),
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
    """Validate and write ``report.json`` and ``REPORT.md`` into ``figures_dir`` atomically.

    A row whose commit carries ``-dirty`` marks the whole report ``uncommitted_changes``
    (a banner opens REPORT.md).
    """
    from . import __version__

    rows = [dict(r) for r in rows]
    dirty = any(str(r["provenance"].get("git_commit") or "").endswith("-dirty") for r in rows)
    report = {"schema_version": SCHEMA_VERSION,
              "generated_utc": _dt.datetime.now(_dt.timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ"),
              "machdyn_version": __version__, "uncommitted_changes": dirty, "rows": rows}
    validate_report(report)
    figures_dir = Path(figures_dir)
    atomic_write_text(figures_dir / "report.json", json.dumps(report, indent=1) + "\n")
    atomic_write_text(figures_dir / "REPORT.md", render_markdown(report))
    return report
