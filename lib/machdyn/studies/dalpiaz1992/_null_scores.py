"""Stored, keyed scores of the null suite (issue 13 section 5), paper 1's mechanism — SYNTHETIC.

The suite is ``params/suites/diagnose_nulls_paper1.yaml`` (registered before any null was
run); the recordings are made by :mod:`machdyn.studies.dalpiaz1992._null_suite`. Two score
files, under :data:`SCORE_DIR`:

* ``nulls_v<version>.json`` — the detection stage (``diagnose(..., max_steps=0)``) on the
  registered nulls, one row per null (verdict, false alarm, draws, seconds);
* ``base_off_v<version>.json`` — the full diagnosis (full vocabulary, default settings,
  ``jobs=1``, the suite's seed) of the §5b base-off cases, with the registered outcome.

Both carry a **cache key**: :func:`machdyn.studies.dalpiaz1992._oos_scores.files_digest`
over the diagnoser's sources (``lib/machdyn/diagnose/**/*.py``), the generator
(``_null_suite.py`` and the bench helpers it reuses), the model file and its params tables
and the suite file. A row is kept on resume only under the key of the tree now, so an
interrupted run continues and a changed diagnoser is re-scored.

``python -m machdyn.studies.dalpiaz1992._null_scores --what nulls --jobs 2`` (or
``--what base_off``) scores and writes.
"""
from __future__ import annotations

import json
import sys
import time
from pathlib import Path

__all__ = ["SCORE_DIR", "null_scores_key", "null_score_file", "load_null_scores",
           "score_nulls", "score_base_off", "classify_base_off", "BASE_OFF_OUTCOMES"]

#: where the null suite's scores are stored (committed)
SCORE_DIR = "data/synthetic/nulls_paper1/scores"

_GENERATOR_FILES = ("lib/machdyn/studies/dalpiaz1992/_null_suite.py",
                    "lib/machdyn/bench/_oos_truth.py", "lib/machdyn/bench/_acquisition.py")

BASE_OFF_OUTCOMES = ("correct", "ambiguous_ok", "unexplained", "wrong", "failed")


def null_scores_key(suite) -> str:
    """sha256 over the diagnoser, the generator, the model (+ its tables) and the suite file."""
    from machdyn.paths import resolve
    from ._oos_scores import _model_values, diagnoser_files, files_digest
    root = Path(resolve(".")).resolve()
    suite_rel = Path(suite.path).resolve().relative_to(root).as_posix()
    return files_digest(diagnoser_files() + list(_GENERATOR_FILES) + [suite.model_file]
                        + _model_values(suite) + [suite_rel])


def null_score_file(suite, what: str) -> Path:
    from machdyn.paths import resolve
    if what not in ("nulls", "base_off"):
        raise ValueError(what)
    return Path(resolve(SCORE_DIR)) / f"{what}_v{suite.version}.json"


def load_null_scores(suite, what: str, *, require_key: bool = True):
    """The stored scores (``"nulls"`` or ``"base_off"``), or None if absent, incomplete or stale."""
    f = null_score_file(suite, what)
    if not f.exists():
        return None
    d = json.loads(f.read_text())
    if not d.get("complete"):
        return None
    if require_key and d.get("cache_key") != null_scores_key(suite):
        return None
    return d


def _header(suite, what):
    from machdyn.studies._score_store import git_output as _git
    return {"suite": Path(suite.path).name, "version": suite.version, "what": what,
            "evidence": "out_of_sample",
            "diagnoser_commit": _git("rev-parse", "HEAD"),
            "diagnoser_dirty": bool(_git("status", "--porcelain", "--", "lib/machdyn/diagnose")),
            "scored_utc": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
            "cache_key": null_scores_key(suite), "complete": False}


def _kept(suite, what, resume):
    f = null_score_file(suite, what)
    if not (resume and f.exists()):
        return []
    d = json.loads(f.read_text())
    return d.get("rows", []) if d.get("cache_key") == null_scores_key(suite) else []


def score_nulls(suite, *, jobs: int = 1, chunk: int = 10, resume: bool = True, write: bool = True,
                log=print) -> dict:
    """Run the detection stage on every registered null, writing after each chunk."""
    from machdyn.io.atomic import atomic_write_text
    from ._null_suite import null_rate_summary, run_nulls
    from machdyn.studies._score_store import json_clean as _clean
    out = _header(suite, "nulls")
    out["diagnose_kwargs"] = {"max_steps": 0, "seed": suite.diagnose_seed,
                              "false_alarm_rate": suite.alpha}
    rows = {r["k"]: r for r in _kept(suite, "nulls", resume)}
    todo = [k for k in range(suite.count) if k not in rows]
    t0 = time.perf_counter()
    for i in range(0, len(todo), chunk):
        for r in run_nulls(suite, todo[i:i + chunk], jobs=jobs, progress=False):
            rows[r["k"]] = _clean(r)
        out["rows"] = [rows[k] for k in sorted(rows)]
        fa = sum(r["false_alarm"] for r in out["rows"])
        log(f"nulls {len(rows)}/{suite.count}: {fa} false alarms "
            f"({time.perf_counter() - t0:.0f} s)", flush=True)
        if write:
            atomic_write_text(null_score_file(suite, "nulls"), json.dumps(out, indent=1))
    out["rows"] = [rows[k] for k in sorted(rows)]
    out["complete"] = len(rows) == suite.count
    out["summary"] = _clean(null_rate_summary(suite, out["rows"]))
    if write:
        atomic_write_text(null_score_file(suite, "nulls"), json.dumps(out, indent=1))
    return out


def classify_base_off(case, verdict: str, named: str | None, named_element: str | None,
                      tied=(), tied_elements=()) -> str:
    """The registered outcome of a §5b case (the suite file's header).

    Parameters
    ----------
    case : BaseOffCase
    verdict : str
    named, named_element : str or None
        First effect added and the element it sits at (``missing_physics``).
    tied, tied_elements : sequences of str
        Effect names and their elements of an ``ambiguous`` verdict.
    """
    where = case.place.get("element")
    if verdict == "no_significant_mismatch":
        return "correct"
    if verdict == "missing_physics":
        return "correct" if named in case.accept and (where is None or named_element == where) else "wrong"
    if verdict == "ambiguous":
        ok = any(n in case.accept and (where is None or e == where)
                 for n, e in zip(tied, tied_elements))
        return "ambiguous_ok" if ok and len(tied) <= 3 else "wrong"
    if verdict == "unexplained_mismatch":
        return "unexplained"
    return "wrong"


def _element_of(label: str):
    """``"stiffness_change@lever"`` -> ``"lever"`` (None if the label has no element)."""
    s = str(label)
    if "@" not in s:
        return None
    return s.split("@", 1)[1].strip("()").split()[0].split("+")[0].split(",")[0]


def run_base_off_case(suite, case) -> dict:
    """Full diagnosis (full vocabulary, defaults, ``jobs=1``) of one §5b case; its row."""
    from machdyn.diagnose import diagnose
    from machdyn.diagnose._oos_suite import _names
    from ._null_suite import base_off_recording
    t0, c0 = time.perf_counter(), time.process_time()
    base, rec, info = base_off_recording(suite, case)
    try:
        res = diagnose(base, rec, jobs=1, seed=suite.diagnose_seed, false_alarm_rate=suite.alpha,
                       progress=False, figures=False)
    except Exception as exc:  # noqa: BLE001 - an honest failed row
        return {"case": case.id, "target": case.target, "factor": case.factor,
                "outcome": "failed", "verdict": None, "error": f"{type(exc).__name__}: {exc}",
                "runtime_s": time.perf_counter() - t0, "cpu_s": time.process_time() - c0}
    best = res.best
    labels = list(res.report.get("tied") or ())
    tied = _names(labels)
    tied_el = tuple(_element_of(lb) for lb in labels)
    named = None if best is None else best.effect
    named_el = None if best is None else best.where.element
    before = after = None
    if best is not None:
        before, after = float(best.heldout_nrmse_before), float(best.heldout_nrmse_after)
    return {"case": case.id, "target": case.target, "factor": case.factor,
            "accept": list(case.accept), "place": case.place, "verdict": res.verdict,
            "named": named, "named_place": None if best is None else best.where.label,
            "named_element": named_el, "tied": list(labels),
            "outcome": classify_base_off(case, res.verdict, named, named_el, tied, tied_el),
            "p_value": (res.report.get("mismatch") or {}).get("p_value"),
            "heldout_nrmse_before": before, "heldout_nrmse_after": after,
            "candidates": [{"effect": c.get("effect"), "where": c.get("where"),
                            "heldout_nrmse_after": c.get("heldout_nrmse_after"),
                            "bic_delta": c.get("bic_delta")}
                           for c in (res.report.get("candidates") or ())[:5]],
            "info": {k: v for k, v in info.items()},
            "runtime_s": time.perf_counter() - t0, "cpu_s": time.process_time() - c0}


def score_base_off(suite, *, case_ids=None, resume: bool = True, write: bool = True,
                   log=print) -> dict:
    """Full diagnosis of every §5b case (one process), writing after each case."""
    from machdyn.io.atomic import atomic_write_text
    from machdyn.studies._score_store import json_clean as _clean
    out = _header(suite, "base_off")
    out["diagnose_kwargs"] = {"jobs": 1, "seed": suite.diagnose_seed,
                              "false_alarm_rate": suite.alpha, "effects": "all"}
    kept = {r["case"]: r for r in _kept(suite, "base_off", resume)}
    cases = [c for c in suite.base_off if case_ids is None or c.id in case_ids]
    rows = []
    for i, c in enumerate(cases):
        if c.id in kept:
            rows.append(kept[c.id])
            log(f"[{i + 1}/{len(cases)}] {c.id}: kept ({kept[c.id]['outcome']})", flush=True)
            continue
        r = _clean(run_base_off_case(suite, c))
        rows.append(r)
        log(f"[{i + 1}/{len(cases)}] {c.id}: {r['outcome']} ({r['verdict']}, named "
            f"{r.get('named_place')}, tied {r.get('tied')}) {r['runtime_s']:.0f} s", flush=True)
        out["rows"] = rows + [kept[cid] for cid in kept if cid not in {x["case"] for x in rows}]
        if write:
            atomic_write_text(null_score_file(suite, "base_off"), json.dumps(out, indent=1))
    out["rows"] = rows
    out["complete"] = case_ids is None
    out["summary"] = {o: sum(r["outcome"] == o for r in rows) for o in BASE_OFF_OUTCOMES}
    if write:
        atomic_write_text(null_score_file(suite, "base_off"), json.dumps(out, indent=1))
    return out


def _main(argv=None) -> int:
    import argparse
    from ._null_suite import load_null_suite
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--what", choices=("nulls", "base_off"), required=True)
    ap.add_argument("--jobs", type=int, default=1)
    a = ap.parse_args(argv)
    suite = load_null_suite()
    if a.what == "nulls":
        d = score_nulls(suite, jobs=a.jobs)
    else:
        d = score_base_off(suite)
    print(json.dumps(d.get("summary"), indent=1, default=str))
    return 0


if __name__ == "__main__":
    sys.exit(_main())
