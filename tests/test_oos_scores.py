"""The out-of-sample score store (machdyn.studies.dalpiaz1992._oos_scores): interval, key,
confusion counts. Reference values: closed forms of the Clopper-Pearson bound."""
from __future__ import annotations

import json
import math

import pytest

from machdyn.bench._oos_truth import load_oos_suite
from machdyn.studies.dalpiaz1992 import _oos_scores as S


def test_clopper_pearson_closed_forms():
    # k = 0: upper = 1 - (a/2)^(1/n); k = n: lower = (a/2)^(1/n)
    lo, hi = S.clopper_pearson(0, 300)
    assert lo == 0.0 and hi == pytest.approx(1 - 0.025 ** (1 / 300), rel=1e-9)
    assert hi == pytest.approx(0.01222, abs=1e-5)
    lo, hi = S.clopper_pearson(12, 12)
    assert hi == 1.0 and lo == pytest.approx(0.025 ** (1 / 12), rel=1e-9)
    # k = 1, n = 2: lower solves 1 - (1-p)^2 = a/2, upper solves p^2 = 1 - a/2
    lo, hi = S.clopper_pearson(1, 2)
    assert lo == pytest.approx(1 - math.sqrt(1 - 0.025), rel=1e-9)
    assert hi == pytest.approx(math.sqrt(0.975), rel=1e-9)
    with pytest.raises(ValueError):
        S.clopper_pearson(3, 2)


def test_cache_key_follows_the_diagnoser_source(tmp_path, monkeypatch):
    suite = load_oos_suite()
    k1 = S.scores_cache_key(suite, "test")
    assert k1 == S.scores_cache_key(suite, "test")
    files = S.key_files(suite, "test")
    assert "lib/machdyn/diagnose/_decide.py" in files and suite.model_file in files
    assert "params/dalpiaz1992_table1.yaml" in files
    assert not any(f.startswith("data/") and "/dev_" in f for f in files)
    # a changed byte in a diagnoser file changes the key (read through a patched reader)
    from pathlib import Path
    real = Path.read_bytes

    def patched(self):
        b = real(self)
        return b + b"#" if self.name == "_decide.py" else b
    monkeypatch.setattr(Path, "read_bytes", patched)
    assert S.scores_cache_key(suite, "test") != k1


def test_confusion_counts_of_the_stored_partial_score():
    suite = load_oos_suite()
    d = json.loads((S.score_file(suite, "test").parent / "test_v1_first_score.json").read_text())
    rows, cols, counts = S.confusion_counts(suite, d["cases"])
    assert sum(map(sum, counts)) == len(d["cases"])
    for c in d["cases"]:
        r = S.truth_effect(suite.case(c["case"]))
        if c["verdict"] == "missing_physics":
            assert counts[rows.index(r)][cols.index(c["named"])] >= 1


def test_interrupted_split_resumes_and_keeps_finished_cases(tmp_path, monkeypatch):
    """A case whose stored case_key matches is kept; the others are scored (and only them)."""
    import machdyn.diagnose._oos_suite as O
    suite = load_oos_suite()
    f = tmp_path / "test_v1.json"
    monkeypatch.setattr(S, "score_file", lambda suite, split: f)
    ids = [c.id for c in suite.split("test")][:3]
    calls = []

    def fake(case, suite, **kw):
        calls.append(case.id)
        return O.OosScore(case.id, case.split, case.family, case.accept, "no_significant_mismatch",
                          None, None, (), O.classify(case, "no_significant_mismatch", None), None)
    monkeypatch.setattr(O, "run_oos_case", fake)
    d = S.score_split(suite, "test", case_ids=ids, progress=False)
    assert calls == ids and [c["case"] for c in d["cases"]] == ids
    calls.clear()
    stale = json.loads(f.read_text())
    stale["cases"][1]["case_key"] = "0" * 64          # as if its truth or the diagnoser changed
    f.write_text(json.dumps(stale))
    d = S.score_split(suite, "test", case_ids=ids, progress=False)
    assert calls == [ids[1]]
    assert d["summary"]["n"] == 3 and d["summary"]["missed"] >= 1


def test_confusion_matrix_figure_shows_the_counts(tmp_path):
    from machdyn.plotting import save_figure
    from machdyn.plotting.diagnose import plot_confusion_matrix
    rows, cols = ["backlash", "hertz_contact"], ["backlash", "stiffness_change"]
    fig = plot_confusion_matrix(rows, cols, [[1, 0], [0, 2]], title="machdyn: test", synthetic=True)
    ax = fig.axes[0]
    texts = sorted(t.get_text() for t in ax.texts)
    assert texts == ["1", "2"]
    assert "synthetic" in ax.get_title()
    assert [t.get_text() for t in ax.get_yticklabels()] == rows
    out = save_figure(fig, tmp_path, "confusion")
    assert out.exists() and (tmp_path / "confusion.svg").exists()


def test_confusion_counts_contrast_with_their_cells():
    """A count on a light cell is black, on a dark cell white (the gear figure of session 6
    had white '1's on near-white cells next to a count of 10)."""
    from matplotlib.colors import to_rgb

    from machdyn.plotting import new_figure
    from machdyn.plotting.diagnose import draw_confusion
    fig, ax = new_figure()
    draw_confusion(ax, ["a", "null"], ["a", "none"], [[1, 0], [0, 10]])
    colour = {t.get_text(): to_rgb(t.get_color()) for t in ax.texts}
    assert colour["1"] == (0.0, 0.0, 0.0) and colour["10"] == (1.0, 1.0, 1.0)
