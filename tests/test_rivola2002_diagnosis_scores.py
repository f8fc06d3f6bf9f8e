"""The stored full-diagnosis scores of paper 2's suite: what the key covers, when a stored
score is used, and that a stored score reads back as the score it was."""
import dataclasses
import json

import pytest

from machdyn.diagnose._suite import CaseScore, NullScore
from machdyn.studies._score_store import json_clean
from machdyn.studies.rivola2002 import _diagnosis_scores as S
from machdyn.studies.rivola2002._diagnosis import load_rivola2002_suite


@pytest.fixture(scope="module")
def suite():
    return load_rivola2002_suite()


def test_key_covers_diagnoser_study_numerics_params_and_suite_but_not_the_store(suite):
    files = S.key_files(suite)
    for must in ("lib/machdyn/diagnose/_diagnose.py", "lib/machdyn/studies/rivola2002/_diagnosis.py",
                 "lib/machdyn/studies/rivola2002/_bench.py", "lib/machdyn/studies/_diagnosis_scoring.py",
                 "lib/machdyn/integrators/fd_kernel.py", "lib/machdyn/elements/gap.py",
                 "lib/machdyn/models/simulate.py", "lib/machdyn/signal/_tsa.py",
                 "params/rivola2002_table1.yaml", "params/models/rivola2002_12dof.yaml",
                 "params/suites/diagnose_rivola2002.yaml"):
        assert must in files, must
    assert "lib/machdyn/studies/rivola2002/_diagnosis_scores.py" not in files
    assert "lib/machdyn/studies/rivola2002/_wavelet_map.py" not in files     # a figure module
    assert len(files) == len(set(files))


def _rivola_imports(module: str) -> set:
    import ast

    from machdyn.paths import resolve
    tree = ast.parse(resolve(f"lib/machdyn/studies/rivola2002/{module}.py").read_text())
    out = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom):
            mod = node.module or ""
            if node.level == 1 and mod:
                out.add(mod)
            elif mod.startswith("machdyn.studies.rivola2002._"):
                out.add(mod.rsplit(".", 1)[1])
            elif mod == "machdyn.studies.rivola2002":
                out |= {a.name for a in node.names if a.name.startswith("_")}
    return out


def test_the_keyed_study_modules_are_what_the_diagnosis_imports_and_the_model_hooks():
    # the closure of _diagnosis's imports within the package, plus the modules defining the
    # hooks the paper-2 model files name (derive:, function:)
    import re

    import machdyn.studies.rivola2002 as pkg
    from machdyn.paths import resolve
    todo, seen = ["_diagnosis"], set()
    for f in sorted(resolve("params/models").glob("rivola2002_*.yaml")):
        for name in re.findall(r"machdyn\.studies\.rivola2002:(\w+)", f.read_text()):
            todo.append(getattr(pkg, name).__module__.rsplit(".", 1)[1])
    while todo:
        m = todo.pop()
        if m not in seen:
            seen.add(m)
            todo += sorted(_rivola_imports(m))
    assert seen == set(S.STUDY_MODULES)


def _case(name, passed):
    return CaseScore(name, "backlash", "joint4", "snr", 1.0, "missing_physics",
                     "backlash" if passed else "damping_change", "joint4", passed, True,
                     0.06, 0.02 if passed else 0.05, 0.0, passed, 12.5,
                     params={"g": (1e-4, 1e-6, "m")}, runner_up="x", sequence=["a"],
                     info={"windows_deg": [[0.0, 360.0]], "base_heldout_nrmse": 0.06})


def _stored(suite, key):
    nl = NullScore(2, 0.01, 0, 0, (0.0, 0.84), 0, 3.0, ["no_significant_mismatch"] * 2)
    cases = [_case("a", True), _case("b", False)]
    cases[0].improvement, cases[1].improvement = 1 - 0.02 / 0.06, 1 - 0.05 / 0.06
    return {"version": 1, "commit": "abc1234", "cache_key": key, "complete": True,
            "scored_utc": "2026-12-17T12:00:00Z", "diagnose_kwargs": {"jobs": 2, "max_steps": 2},
            "false_alarm_rate": 0.01,
            "cases": [json_clean(dataclasses.asdict(c)) for c in cases],
            "nulls": json_clean(dataclasses.asdict(nl))}, cases, nl


def test_a_stored_score_is_used_only_with_the_key_of_the_tree(suite, tmp_path, monkeypatch):
    f = tmp_path / "suite_v1.json"
    monkeypatch.setattr(S, "suite_score_file", lambda s: f)
    assert S.load_suite_scores(suite) == (None, "missing")
    d, _, _ = _stored(suite, S.suite_scores_key(suite))
    f.write_text(json.dumps(dict(d, complete=False)))
    assert S.load_suite_scores(suite) == (None, "incomplete")
    f.write_text(json.dumps(d))
    got, status = S.load_suite_scores(suite)
    assert status == "current" and got["commit"] == "abc1234"
    f.write_text(json.dumps(dict(d, cache_key="0" * 64)))     # scored with other code
    assert S.load_suite_scores(suite) == (None, "stale")
    assert S.load_suite_scores(suite, require_key=False)[1] == "stale"


def test_a_stored_table_reads_back_as_the_scores_it_was(suite):
    d, cases, nl = _stored(suite, "k")
    t = S.table_from_scores(json.loads(json.dumps(d)))
    assert [c.passed for c in t.cases] == [True, False] == [c.passed for c in cases]
    assert t.cases[0].improvement == pytest.approx(cases[0].improvement)
    assert t.cases[1].info["windows_deg"] == [[0.0, 360.0]]
    assert t.nulls.interval == nl.interval and t.nulls.passed and t.alpha == 0.01
    d["cases"][0]["heldout_nrmse_after"] = None                 # NaN stored as null
    assert S.table_from_scores(d).cases[0].heldout_nrmse_after != S.table_from_scores(d).cases[0].heldout_nrmse_after


def test_the_key_moves_when_one_keyed_byte_changes(tmp_path, monkeypatch):
    # a copy of two keyed files under a scratch root: one byte edited moves the digest
    from machdyn.studies._score_store import files_digest
    for rel in ("environment.txt", "pyproject.toml"):
        (tmp_path / rel).write_text("x")
    (tmp_path / "lib").mkdir()
    (tmp_path / "lib/a.py").write_text("k = 1\n")
    (tmp_path / "lib/b.py").write_text("k = 2\n")
    monkeypatch.setenv("MACHDYN_ROOT", str(tmp_path))
    k0 = files_digest(["lib/a.py", "lib/b.py"])
    assert files_digest(["lib/a.py", "lib/b.py"]) == k0
    (tmp_path / "lib/b.py").write_text("k = 3\n")
    assert files_digest(["lib/a.py", "lib/b.py"]) != k0
    assert files_digest(["lib/b.py", "lib/a.py"]) != files_digest(["lib/a.py", "lib/b.py"])


def test_refresh_key_rekeys_only_when_the_keyed_files_equal_the_scored_commit(suite, tmp_path,
                                                                                monkeypatch):
    from machdyn.errors import MachdynInputError
    from machdyn.studies._score_store import git_output
    head = git_output("rev-parse", "HEAD")
    first = git_output("rev-list", "--max-parents=0", "HEAD").split("\n")[0]
    if head == "unknown" or not first or first == "unknown":
        pytest.skip("not a git clone with history")
    f = tmp_path / "suite_v1.json"
    monkeypatch.setattr(S, "suite_score_file", lambda s: f)
    d, _, _ = _stored(suite, "0" * 64)
    f.write_text(json.dumps(dict(d, commit=first)))       # the keyed files differ from then
    with pytest.raises(MachdynInputError) as e:
        S.refresh_key(suite)
    assert e.value.field == "cache_key" and json.loads(f.read_text())["cache_key"] == "0" * 64
    with pytest.raises(MachdynInputError):                 # one reviewed file is not enough
        S.refresh_key(suite, reviewed={"lib/machdyn/integrators/stability.py": "r"})
    dirty = git_output("status", "--porcelain", "--", *S.key_files(suite))
    if dirty:
        pytest.skip("keyed files have uncommitted edits in this tree")
    f.write_text(json.dumps(dict(d, commit=head)))
    out = S.refresh_key(suite)
    assert out["cache_key"] == S.suite_scores_key(suite) and "are those of" in out["rekeyed"] and "reviewed" not in out["rekeyed"]
    assert S.load_suite_scores(suite)[1] == "current"
