"""Scores of the diagnosis on the registered out-of-sample suite (issue 13), stored and keyed.

The suite (``params/suites/diagnose_oos_paper1.yaml``) is paper 1's mechanism (Dalpiaz &
Maggiore 1992) with concealed effects; its recordings are made by
:mod:`machdyn.bench._oos_truth` from the committed reference-path truths
(``data/synthetic/oos_paper1``, SYNTHETIC) and scored by
:func:`machdyn.diagnose._oos_suite.run_oos_case` with the registered rule.

A split's score is expensive (minutes per case), so it is stored in
``data/synthetic/oos_paper1/scores/<split>_v<version>.json`` together with the git commit
it was scored at and a **cache key**: the sha256 of

* every file of the diagnoser's source tree ``lib/machdyn/diagnose/**`` (``*.py``),
* the recording generator (``lib/machdyn/bench/_oos_truth.py``, ``_acquisition.py``),
* the model file the diagnosis and the truths start from (the suite's ``model``) and the
  params tables it reads (its ``values:``),
* the suite file itself, and
* the stored truths of the split's cases (``<case id>-*.npy`` of the truth store).

A stored score is used only when its key equals the key of the tree now; on a key miss the
split is scored again (:func:`score_split`). ``python -m machdyn.studies.dalpiaz1992._oos_scores
--split test`` scores a split and writes the file (one process; progress per case).
"""
from __future__ import annotations

import json
import sys
import time
from pathlib import Path

from machdyn.studies._score_store import diagnoser_files, files_digest
from machdyn.studies._score_store import git_output as _git
from machdyn.studies._score_store import json_clean as _clean

__all__ = ["SCORE_DIR", "scores_cache_key", "diagnoser_files", "files_digest", "score_file", "load_scores", "score_split",
           "key_files", "clopper_pearson", "confusion_counts", "truth_effect"]

#: where the split scores are stored (committed)
SCORE_DIR = "data/synthetic/oos_paper1/scores"

_GENERATOR_FILES = ("lib/machdyn/bench/_oos_truth.py", "lib/machdyn/bench/_acquisition.py")


def key_files(suite, split: str, case_ids=None) -> list:
    """The files whose bytes make a split's cache key (repository-relative, sorted per group).

    The truths are those of the split's cases (``<case id>-<key>.npy``), or of ``case_ids``.
    """
    from machdyn.bench._oos_truth import TRUTH_STORE
    from machdyn.paths import resolve
    root = Path(resolve("."))
    diag = diagnoser_files()
    ids = {c.id for c in suite.split(split)} if case_ids is None else set(case_ids)
    truths = sorted(p.relative_to(root).as_posix() for p in (root / TRUTH_STORE).glob("*.npy")
                    if p.name.rsplit("-", 1)[0] in ids)
    suite_rel = Path(suite.path).resolve().relative_to(root.resolve()).as_posix()
    return diag + list(_GENERATOR_FILES) + [suite.model_file] + _model_values(suite) + [suite_rel] + truths


def _model_values(suite) -> list:
    """The params tables the model file reads (its ``values:`` list), repository-relative."""
    from machdyn.params import load_yaml
    from machdyn.paths import resolve
    root = Path(resolve(".")).resolve()
    mf = Path(resolve(suite.model_file)).resolve()
    vals = load_yaml(mf).get("values") or []
    return [(mf.parent / v).resolve().relative_to(root).as_posix() for v in vals]


def scores_cache_key(suite, split: str, case_ids=None) -> str:
    """sha256 (hex) over the names and bytes of :func:`key_files` of a split (or of some
    of its cases: the key of one case's stored score is ``case_ids=[case.id]``)."""
    return files_digest(key_files(suite, split, case_ids))


def score_file(suite, split: str) -> Path:
    from machdyn.paths import resolve
    return Path(resolve(SCORE_DIR)) / f"{split}_v{suite.version}.json"


def _score_from_dict(d):
    from machdyn.diagnose._oos_suite import OosScore
    fields = OosScore.__dataclass_fields__
    kw = {k: d[k] for k in fields if k in d}
    for k in ("heldout_nrmse_before", "heldout_nrmse_after", "improvement", "runtime_s"):
        if kw.get(k) is None:
            kw[k] = float("nan")
    kw["accept"], kw["tied"] = tuple(kw.get("accept") or ()), tuple(kw.get("tied") or ())
    return OosScore(**kw)


def load_scores(suite, split: str, *, require_key: bool = True):
    """The stored scores of a split, or None if absent, incomplete or (``require_key``) stale."""
    f = score_file(suite, split)
    if not f.exists():
        return None
    d = json.loads(f.read_text())
    if not d.get("complete"):
        return None
    if require_key and d.get("cache_key") != scores_cache_key(suite, split):
        return None
    return d


def score_split(suite, split: str = "test", *, case_ids=None, write: bool = True,
                progress: bool = True, log=print, resume: bool = True) -> dict:
    """Score every case of a split (one process, ``jobs=1``), writing after each case.

    The diagnoser is run exactly as committed: the git commit and whether
    ``lib/machdyn/diagnose`` had uncommitted changes are recorded with the scores. Each
    case's score carries its own key (``case_key``: the key files with that case's truth,
    taken after its truth exists); with ``resume`` a case already in the score file with
    the key of the tree now is kept, not re-scored, so an interrupted run continues. Wall
    and CPU seconds of each case are stored (``runtime_s``, ``cpu_s``).
    """
    from machdyn.diagnose._oos_suite import oos_summary, run_oos_case
    from machdyn.io.atomic import atomic_write_text
    cases = [c for c in suite.split(split) if case_ids is None or c.id in case_ids]
    head = _git("rev-parse", "HEAD")
    dirty = bool(_git("status", "--porcelain", "--", "lib/machdyn/diagnose"))
    out = {"suite": Path(suite.path).name, "version": suite.version, "split": split,
           "evidence": "out_of_sample" if split == "test" else "in_sample",
           "diagnoser_commit": head, "diagnoser_dirty": dirty,
           "scored_utc": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
           "diagnose_kwargs": {"jobs": 1, "seed": 0}, "complete": False, "cases": []}
    scores = []
    kept = {}
    f_old = score_file(suite, split)
    if resume and f_old.exists():
        kept = {d["case"]: d for d in json.loads(f_old.read_text()).get("cases", ())
                if d.get("case_key")}
    from tqdm.auto import tqdm
    for i, c in enumerate(tqdm(cases, disable=not progress, desc=f"out-of-sample {split}",
                               unit="case")):
        t0, c0 = time.perf_counter(), time.process_time()
        old = kept.get(c.id)
        if old is not None and old["case_key"] == scores_cache_key(suite, split, [c.id]):
            out["cases"].append(old)
            scores.append(_score_from_dict(old))
            if progress:
                log(f"[{i + 1}/{len(cases)}] {c.id}: kept ({old['outcome']})", flush=True)
            continue
        s = run_oos_case(c, suite, jobs=1, seed=0, progress=False)
        scores.append(s)
        row = _clean(s.to_dict())
        row["cpu_s"] = time.process_time() - c0
        row["case_key"] = scores_cache_key(suite, split, [c.id])
        out["cases"].append(row)
        if progress:
            log(f"[{i + 1}/{len(cases)}] {c.id}: {s.outcome} ({s.verdict}, named {s.named}) "
                f"{time.perf_counter() - t0:.0f} s", flush=True)
        if write:
            atomic_write_text(score_file(suite, split), json.dumps(out, indent=1))
    out["summary"] = _clean(oos_summary(scores))
    out["complete"] = case_ids is None
    # the key is taken after the run: the truths made during it are part of it
    out["cache_key"] = scores_cache_key(suite, split)
    if write:
        atomic_write_text(score_file(suite, split), json.dumps(out, indent=1))
    return out


def clopper_pearson(k: int, n: int, confidence: float = 0.95) -> tuple:
    """Exact (Clopper-Pearson) two-sided interval of a binomial rate ``k / n``.

    ``lower = Beta^-1(a/2; k, n-k+1)``, ``upper = Beta^-1(1-a/2; k+1, n-k)`` (Clopper &
    Pearson 1934, Biometrika 26, 404), with ``lower = 0`` for ``k = 0`` and ``upper = 1``
    for ``k = n``. E.g. 0 false alarms in 300 nulls: upper bound 1.22 %.
    """
    from scipy.stats import beta
    if not (0 <= k <= n and n > 0):
        raise ValueError(f"need 0 <= k <= n, n > 0 (got k={k}, n={n})")
    a = 1.0 - confidence
    lo = 0.0 if k == 0 else float(beta.ppf(a / 2, k, n - k + 1))
    hi = 1.0 if k == n else float(beta.ppf(1 - a / 2, k + 1, n - k))
    return lo, hi


def truth_effect(case) -> str:
    """Row label of a case in the confusion matrix: its accepted names, or ``none`` (nulls)."""
    if case.is_null and not case.accept:
        return "none"
    return "+".join(case.accept) if case.accept else "none"


def confusion_counts(suite, cases_scored) -> tuple:
    """Counts of (truth effect, named effect) over scored cases (dicts of a score file).

    The named label is the effect named (``missing_physics``), ``ambiguous(a|b)``,
    ``no mismatch``, or the outcome for cases without an answer (``not_generated``,
    ``failed``). Returns ``(rows, cols, counts)`` with ``counts[i][j]`` an int.
    """
    pairs = []
    for d in cases_scored:
        c = suite.case(d["case"])
        if d["verdict"] == "missing_physics":
            named = d["named"]
        elif d["verdict"] == "ambiguous":
            named = "ambiguous(" + "|".join(d.get("tied") or ()) + ")"
        elif d["verdict"] == "no_significant_mismatch":
            named = "no mismatch"
        else:
            named = d["outcome"] if d["outcome"] in ("not_generated", "failed") else d["verdict"]
        pairs.append((truth_effect(c), named))
    rows = sorted({r for r, _ in pairs})
    cols = sorted({c for _, c in pairs})
    counts = [[sum(p == (r, c) for p in pairs) for c in cols] for r in rows]
    return rows, cols, counts


def _main(argv=None) -> int:
    import argparse
    from machdyn.bench._oos_truth import load_oos_suite
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--split", default="test", choices=("test", "dev"))
    ap.add_argument("--case", action="append", help="only these case ids (not a complete score)")
    a = ap.parse_args(argv)
    suite = load_oos_suite()
    d = score_split(suite, a.split, case_ids=a.case)
    print(json.dumps(d.get("summary"), indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(_main())
