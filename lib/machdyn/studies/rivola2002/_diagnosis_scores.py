"""Stored full-diagnosis scores of paper 2's registered suite (issue 11), keyed.

The full diagnosis of the registered suite (``params/suites/diagnose_rivola2002.yaml``:
the Fig. 9 story, the Fig. 12/13 what-ifs as concealed cases, the nulls; Rivola, Carlini &
Dalpiaz c. 2002) takes about an hour on two cores, too long for ``make reproduce``. So it
is run by ``python -m machdyn.studies.rivola2002._diagnosis_scores`` (one case after the
other, written after each, resumable) and stored in :data:`SCORE_DIR` with the git commit
it was scored at and a **cache key**: the sha256 (:func:`machdyn.studies._score_store.files_digest`)
of every file that decides the result (:func:`key_files`):

* the diagnoser ``lib/machdyn/diagnose/**``,
* the study modules the diagnosis runs (:data:`STUDY_MODULES`: models, bench, recordings,
  orchestration; not the figure modules nor this one, which only stores and reads) and the
  shared scoring rule ``lib/machdyn/studies/_diagnosis_scoring.py``,
* what the models, the recordings and the signal processing run on (unlike the paper-1
  score files, whose key predates this): ``lib/machdyn/{integrators,elements,models,
  kinematics,signal,io}/**``, the sensors ``lib/machdyn/bench/*.py``, ``params.py``,
  ``units.py``,
* the paper-2 params and model files ``params/rivola2002_*.yaml``,
  ``params/models/rivola2002_*.yaml`` and the suite file.

The notebook ``rivola2002_diagnosis`` reports the stored rows only when the key equals the
key of the tree now (:func:`load_suite_scores`); otherwise it says the stored score is stale
and reports the detection stage it runs itself.
"""
from __future__ import annotations

import dataclasses
import json
import sys
import time
from pathlib import Path

from machdyn.studies._score_store import (diagnoser_files, files_digest, git_output, json_clean,
                                          repo_files)

__all__ = ["SCORE_DIR", "STUDY_MODULES", "key_files", "suite_scores_key", "suite_score_file",
           "load_suite_scores", "score_suite", "table_from_scores", "refresh_key"]

#: where the stored scores live (committed)
SCORE_DIR = "data/synthetic/rivola2002_diagnosis/scores"

#: the study modules the diagnosis runs: ``_diagnosis`` and what it imports, transitively, and
#: the modules of the model files' hooks (``derive:``, ``function:``); checked against the
#: import graph by tests/test_rivola2002_diagnosis_scores.py
STUDY_MODULES = ("_bench", "_constant_stiffness", "_diagnosis", "_drive", "_forces", "_model",
                 "_params")
_STUDY_FILES = tuple(f"lib/machdyn/studies/rivola2002/{m}.py" for m in STUDY_MODULES) + (
    "lib/machdyn/studies/_diagnosis_scoring.py",)
_NUMERICS_FILES = ("lib/machdyn/integrators/**/*.py", "lib/machdyn/elements/**/*.py",
                   "lib/machdyn/models/**/*.py", "lib/machdyn/kinematics/**/*.py",
                   "lib/machdyn/signal/**/*.py", "lib/machdyn/io/**/*.py",
                   "lib/machdyn/bench/*.py", "lib/machdyn/params.py", "lib/machdyn/units.py")
_PARAMS_FILES = ("params/rivola2002_*.yaml", "params/models/rivola2002_*.yaml")


def key_files(suite: dict) -> list:
    """The repository-relative files whose bytes make the key (see the module docstring)."""
    from machdyn.paths import resolve
    root = Path(resolve(".")).resolve()
    suite_rel = Path(suite["path"]).resolve().relative_to(root).as_posix()
    files = diagnoser_files() + repo_files(*_STUDY_FILES, *_NUMERICS_FILES, *_PARAMS_FILES)
    return files + [suite_rel]


def suite_scores_key(suite: dict) -> str:
    """sha256 (hex) of :func:`key_files`."""
    return files_digest(key_files(suite))


def suite_score_file(suite: dict) -> Path:
    """``<SCORE_DIR>/suite_v<version>.json``."""
    from machdyn.paths import resolve
    return Path(resolve(SCORE_DIR)) / f"suite_v{int(suite.get('version', 1))}.json"


def load_suite_scores(suite: dict, *, require_key: bool = True):
    """``(scores, status)``: the stored score dict (or None) and why.

    ``status`` is ``"current"`` (complete, key of the tree now), ``"missing"``,
    ``"incomplete"`` or ``"stale"`` (scored with other code or params; the dict is then
    returned only with ``require_key=False``).
    """
    f = suite_score_file(suite)
    if not f.exists():
        return None, "missing"
    d = json.loads(f.read_text())
    if not d.get("complete"):
        return None, "incomplete"
    if d.get("cache_key") != suite_scores_key(suite):
        return (None if require_key else d), "stale"
    return d, "current"


def _case_from_dict(d: dict):
    from machdyn.diagnose._suite import CaseScore
    kw = {k: d[k] for k in CaseScore.__dataclass_fields__ if k in d}
    for k in ("single_cycle_snr", "heldout_nrmse_before", "heldout_nrmse_after", "improvement",
              "runtime_s"):
        if kw.get(k) is None:
            kw[k] = float("nan")
    return CaseScore(**kw)


def _nulls_from_dict(d):
    from machdyn.diagnose._suite import NullScore
    if d is None:
        return None
    kw = {k: d[k] for k in NullScore.__dataclass_fields__ if k in d}
    kw["interval"] = tuple(kw["interval"])
    return NullScore(**kw)


def table_from_scores(d: dict):
    """The :class:`machdyn.diagnose._suite.SuiteTable` of a stored score dict."""
    from machdyn.diagnose._suite import SuiteTable
    return SuiteTable([_case_from_dict(c) for c in d["cases"]], _nulls_from_dict(d.get("nulls")),
                      float(d["false_alarm_rate"]), float(d.get("runtime_s") or 0.0))


def score_suite(suite: dict | None = None, *, jobs: int = 2, max_steps: int = 2,
                resume: bool = True, write: bool = True, log=print) -> dict:
    """Run the registered suite's full diagnosis case by case and store it.

    Each case (and the nulls) is written as soon as it is scored, with the key of the tree;
    with ``resume`` a stored case with the key of the tree now is kept, so an interrupted
    run continues. The file is ``complete`` once every case and the nulls are in.

    Parameters
    ----------
    suite : dict, optional
        The loaded suite (default: :func:`load_rivola2002_suite` of the registered file).
    jobs : int
        Worker processes of each diagnosis.
    max_steps : int
        Diagnosis steps (effects named one after the other; 0 = detection only).
    resume : bool
        Keep the cases already stored with the same key and settings.
    write : bool
        Write the file (atomically) after each case.
    log : callable
        One line per case.

    Returns
    -------
    dict
        What is stored: ``commit``, ``dirty``, ``cache_key``, ``cases`` (one
        :class:`machdyn.diagnose._suite.CaseScore` as a dict each, with ``cpu_s``), ``nulls``,
        ``runtime_s`` [s], ``complete``.
    """
    from machdyn.io.atomic import atomic_write_text

    from ._diagnosis import load_rivola2002_suite, run_rivola2002_case, run_rivola2002_nulls
    suite = load_rivola2002_suite() if suite is None else suite
    key = suite_scores_key(suite)
    dirty = bool(git_output("status", "--porcelain", "--", *key_files(suite)))
    out = {"suite": Path(suite["path"]).name, "version": int(suite.get("version", 1)),
           "commit": git_output("rev-parse", "HEAD"), "dirty": dirty, "cache_key": key,
           "scored_utc": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
           "diagnose_kwargs": {"jobs": int(jobs), "max_steps": int(max_steps)},
           "false_alarm_rate": float(suite["false_alarm_rate"]), "complete": False,
           "cases": [], "nulls": None}
    old = {}
    f = suite_score_file(suite)
    if resume and f.exists():
        prev = json.loads(f.read_text())
        if prev.get("cache_key") == key and prev.get("diagnose_kwargs") == out["diagnose_kwargs"]:
            old = {c["name"]: c for c in prev.get("cases", ())}
            out["nulls"] = prev.get("nulls")
    t0 = time.perf_counter()

    def save():
        if write:
            atomic_write_text(f, json.dumps(out, indent=1))

    from tqdm.auto import tqdm
    for case in tqdm(suite["cases"], desc="rivola2002 diagnosis", unit="case"):
        if case["id"] in old:
            out["cases"].append(old[case["id"]])
            log(f"{case['id']}: kept")
            continue
        c0 = time.process_time()
        sc, _ = run_rivola2002_case(suite, case, jobs=jobs, max_steps=max_steps)
        row = json_clean(dataclasses.asdict(sc))
        row["cpu_s"] = time.process_time() - c0
        out["cases"].append(row)
        log(f"{sc.name}: {'PASS' if sc.passed else 'FAIL'} {sc.verdict} {sc.named_effect}@"
            f"{sc.named_place} {sc.heldout_nrmse_before:.4f} -> {sc.heldout_nrmse_after:.4f} "
            f"({sc.runtime_s:.0f} s)")
        save()
    if out["nulls"] is None:
        nl = run_rivola2002_nulls(suite, jobs=jobs, max_steps=max_steps)
        out["nulls"] = json_clean(dataclasses.asdict(nl))
        log(f"nulls: {nl.named}/{nl.n} named, verdicts {nl.verdicts} ({nl.runtime_s:.0f} s)")
    out["runtime_s"] = time.perf_counter() - t0
    out["complete"] = True
    save()
    return out


def refresh_key(suite: dict | None = None, *, reviewed: dict | None = None,
                write: bool = True) -> dict:
    """Re-key a stored score whose keyed files are those of its scored commit.

    For when the key's *definition* (:func:`key_files`) changes, or when a keyed file
    changed in a way that was reviewed not to touch the diagnosis: every file of
    :func:`key_files` must equal its version at the score's ``commit`` (``git diff`` of that
    commit against the working tree), except the files of ``reviewed``, each with the
    reason it does not move the result; none may be untracked. Then the key of the tree now
    is stored with a ``rekeyed`` note listing the reviewed files, their ``git diff
    --numstat`` and reasons (the notebook prints it next to the rows). Otherwise
    :class:`MachdynInputError`.

    Parameters
    ----------
    suite : dict, optional
        The loaded suite (default the registered file).
    reviewed : dict, optional
        ``{repository-relative path: reason}`` of keyed files allowed to differ.
    write : bool
        Write the re-keyed file (atomically).
    """
    from machdyn.errors import MachdynInputError
    from machdyn.io.atomic import atomic_write_text

    from ._diagnosis import load_rivola2002_suite
    suite = load_rivola2002_suite() if suite is None else suite
    reviewed = dict(reviewed or {})
    f = suite_score_file(suite)
    d = json.loads(f.read_text())
    files = key_files(suite)
    changed = [x for x in git_output("diff", "--name-only", d["commit"], "--", *files).split("\n") if x]
    untracked = git_output("ls-files", "--others", "--exclude-standard", "--", *files)
    unreviewed = sorted(set(changed) - set(reviewed))
    if untracked or unreviewed or "unknown" in changed:
        raise MachdynInputError(f"keyed files differ from the scored commit {d['commit'][:7]}: "
                                f"{unreviewed or untracked or 'git unavailable'}",
                                file=str(f), field="cache_key",
                                fix="score again: python -m machdyn.studies.rivola2002._diagnosis_scores")
    notes = []
    for path in changed:
        stat = git_output("diff", "--numstat", d["commit"], "--", path).split("\t")
        notes.append(f"{path} (+{stat[0]} -{stat[1]}: {reviewed[path]})")
    d["cache_key"] = suite_scores_key(suite)
    d["rekeyed"] = (f"key recomputed at {git_output('rev-parse', 'HEAD')[:7]}; its {len(files)} files "
                    f"are those of {d['commit'][:7]}"
                    + (f" except, reviewed: {'; '.join(notes)}" if notes else ""))
    if write:
        atomic_write_text(f, json.dumps(d, indent=1))
    return d


def _main(argv=None) -> int:
    import argparse
    ap = argparse.ArgumentParser(prog="python -m machdyn.studies.rivola2002._diagnosis_scores",
                                 description="Run and store the full diagnosis of paper 2's "
                                             "registered suite (about an hour on 2 cores).")
    ap.add_argument("--jobs", type=int, default=2, help="diagnosis worker processes (default 2)")
    ap.add_argument("--max-steps", type=int, default=2, help="diagnosis steps (default 2)")
    ap.add_argument("--no-resume", action="store_true", help="score every case again")
    ap.add_argument("--refresh-key", action="store_true",
                    help="only re-key the stored score (its keyed files unchanged since it was scored)")
    ap.add_argument("--reviewed", nargs=2, action="append", metavar=("PATH", "REASON"), default=[],
                    help="with --refresh-key: a keyed file allowed to differ, and why it does not "
                         "move the result")
    a = ap.parse_args(argv)
    if a.refresh_key:
        print(refresh_key(reviewed=dict(a.reviewed))["rekeyed"])
        return 0
    d = score_suite(jobs=a.jobs, max_steps=a.max_steps, resume=not a.no_resume)
    print(f"{SCORE_DIR}/suite_v{d['version']}.json: complete {d['complete']}")
    return 0


if __name__ == "__main__":
    sys.exit(_main())
