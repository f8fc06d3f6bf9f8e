"""The reproduction report: verdict rules, row checks, merge, schema, rendering."""
import json
from pathlib import Path

import jsonschema
import pytest

from machdyn import report
from machdyn.errors import MachdynInputError
from machdyn.paths import repo_root


EV = {"evidence": "method_check", "criterion_fixed": "before_result"}


def _prov():
    return {"git_commit": "abc", "params_sha256": {"params/x.yaml": "0" * 64}, "seed": 3,
            "packages": {"numpy": "2"}, "fast": True, "run_file": None,
            "executed_notebook": None}


def _row(nb="nb_a", quantity="q", verdict="reproduced", **kw):
    r = report.make_row(paper="dalpiaz1992", item="Fig. 3", quantity=quantity,
                        paper_value=kw.pop("paper_value", 0.27),
                        reproduced_value=kw.pop("reproduced_value", 0.27), unit="(m/s²)²/Hz",
                        tolerance={"rel": 0.3}, verdict=verdict, reason=kw.pop("reason", "x"),
                        evidence=kw.pop("evidence", "independent"),
                        criterion_fixed=kw.pop("criterion_fixed", "before_result"),
                        criterion_commit=kw.pop("criterion_commit", None))
    return dict(r, notebook=nb, provenance=_prov())


@pytest.mark.parametrize("paper,ours,tol,expected", [
    (0.27, 0.27 * 1.29, {"rel": 0.3}, "reproduced"),      # inside +30 %
    (0.27, 0.27 * 1.31, {"rel": 0.3}, "not_reproduced"),  # just outside +30 %
    (0.27, 0.27 * 0.71, {"rel": 0.3}, "reproduced"),      # inside -30 %
    ([135.0, 145.0], 150.0, {"rel": 0.1}, "reproduced"),  # range widened to 121.5-159.5
    ([135.0, 145.0], 160.0, {"rel": 0.1}, "not_reproduced"),
    ([135.0, 145.0], [150.0, 170.0], {"rel": 0.1}, "partly"),  # overlaps, not inside
    (10.0, 12.5, {"abs": 2.0}, "not_reproduced"),
    (10.0, 11.5, {"abs": 2.0}, "reproduced"),
])
def test_judge_boundaries(paper, ours, tol, expected):
    assert report.judge(paper, ours, tol) == expected


def test_make_row_rejects_bad_fields():
    with pytest.raises(MachdynInputError, match="unknown paper 'dalpiaz'") as e:
        report.make_row(paper="dalpiaz", item="x", quantity="q", verdict="reproduced", **EV)
    assert "Fix: use one of dalpiaz1992" in str(e.value)
    with pytest.raises(MachdynInputError, match="without a reason"):
        report.make_row(paper="machdyn", item="x", quantity="q", verdict="partly", **EV)
    with pytest.raises(MachdynInputError, match="reproduced_value is nan"):
        report.make_row(paper="machdyn", item="x", quantity="q", reproduced_value=float("nan"),
                        verdict="reproduced", **EV)
    with pytest.raises(MachdynInputError, match="tolerance"):
        report.make_row(paper="machdyn", item="x", quantity="q", verdict="reproduced",
                        tolerance={"percent": 3}, **EV)


def test_merge_keeps_other_notebooks_and_order():
    old = [_row("a", "1"), _row("b", "2"), _row("a", "3"), _row("c", "4")]
    new = [_row("a", "new")]
    merged = report.merge_rows(old, new, ["a"])
    assert [(r["notebook"], r["quantity"]) for r in merged] == [("a", "new"), ("b", "2"),
                                                                 ("c", "4")]
    appended = report.merge_rows(old, [_row("d", "5")], ["d"])
    assert appended[-1]["notebook"] == "d" and len(appended) == 5


def test_schema_is_valid_and_enforced(tmp_path):
    schema = json.loads((repo_root() / "docs" / "report.schema.json").read_text())
    jsonschema.Draft202012Validator.check_schema(schema)
    rep = report.write_report([_row()], tmp_path)
    assert (tmp_path / "REPORT.md").read_text().count("✅ reproduced") >= 1
    report.validate_report(json.loads((tmp_path / "report.json").read_text()))
    bad = dict(rep)
    bad["rows"] = [dict(rep["rows"][0], verdict="maybe")]
    with pytest.raises(MachdynInputError, match="rows/0/verdict"):
        report.validate_report(bad)
    bad["rows"] = [dict(rep["rows"][0], paper_value=[1.0, 2.0, 3.0])]
    with pytest.raises(MachdynInputError, match="rows/0/paper_value"):
        report.validate_report(bad)
    missing = dict(rep["rows"][0])
    del missing["provenance"]
    with pytest.raises(MachdynInputError, match="provenance"):
        report.validate_report(dict(rep, rows=[missing]))


def test_write_rows_round_trip_and_hashes(tmp_path):
    params = tmp_path / "p.yaml"
    params.write_text("a: 1\n")
    rows = [report.make_row(paper="machdyn", item="demo", quantity="q", verdict="reproduced", **EV)]
    report.write_rows(tmp_path, rows, seed=7, params_files=[params])
    got = report.read_rows(tmp_path)
    import hashlib
    assert got["seed"] == 7
    assert list(got["params_sha256"].values()) == [hashlib.sha256(b"a: 1\n").hexdigest()]
    with pytest.raises(MachdynInputError, match="wrote no report rows"):
        report.read_rows(tmp_path / "nothing")


def test_write_rows_takes_relative_params_paths_from_the_repo_root(tmp_path, monkeypatch):
    """A notebook runs in notebooks/: a params path relative to the repo must still hash."""
    import hashlib
    monkeypatch.chdir(tmp_path)                      # not the repository root
    rows = [report.make_row(paper="machdyn", item="demo", quantity="q", verdict="reproduced", **EV)]
    report.write_rows(tmp_path, rows, params_files=["params/dalpiaz1992_table1.yaml"])
    got = report.read_rows(tmp_path)
    want = hashlib.sha256((repo_root() / "params/dalpiaz1992_table1.yaml").read_bytes()).hexdigest()
    assert got["params_sha256"] == {"params/dalpiaz1992_table1.yaml": want}


def test_markdown_renders_ranges_and_failed():
    rows = [_row(paper_value=[135.0, 145.0], reproduced_value=[130.0, 150.0]),
            _row("b", verdict="failed", reason="notebook b failed in cell 4")]
    md = report.render_markdown({"generated_utc": "2026-01-01T00:00:00Z",
                                 "machdyn_version": "0", "rows": rows})
    assert "135 – 145" in md and "130 – 150" in md
    assert "💥 failed" in md and "cell 4" in md


def test_figure_paths_are_repo_relative_and_idempotent(tmp_path, monkeypatch):
    # Notebooks run with cwd=notebooks/: a row built twice must keep 'figures/...'.
    root = repo_root()
    monkeypatch.chdir(root / "notebooks")
    row = report.make_row(paper="machdyn", item="d", quantity="q", verdict="reproduced",
                          figure=root / "figures" / "x" / "a.png", **EV)
    assert row["figure"] == "figures/x/a.png"
    again = report.make_row(**{k: row[k] for k in report._ROW_KEYS})
    assert again["figure"] == "figures/x/a.png"


def test_make_row_refuses_a_row_without_its_evidence_class():
    base = dict(paper="machdyn", item="demo", quantity="q", verdict="reproduced")
    with pytest.raises(MachdynInputError, match="evidence None") as e:
        report.make_row(**base, criterion_fixed="before_result")
    assert e.value.field == "evidence" and "independent" in e.value.fix
    with pytest.raises(MachdynInputError, match="evidence 'strong'"):
        report.make_row(**base, evidence="strong", criterion_fixed="before_result")
    with pytest.raises(MachdynInputError, match="criterion_fixed None"):
        report.make_row(**base, evidence="method_check")
    with pytest.raises(MachdynInputError, match="qualitative without criterion_commit"):
        report.make_row(**base, evidence="qualitative", criterion_fixed="after_result")
    with pytest.raises(MachdynInputError, match="criterion_commit 'HEAD'"):
        report.make_row(**base, evidence="qualitative", criterion_fixed="after_result",
                        criterion_commit="HEAD")
    ok = report.make_row(**base, evidence="qualitative", criterion_fixed="after_result",
                         criterion_commit="86e8a31")
    assert ok["criterion_commit"] == "86e8a31"
    # write_rows checks plain dicts the same way: a dict without the class is refused
    with pytest.raises(MachdynInputError, match="evidence"):
        report.write_rows(Path(".") / "never-written", [dict(base)])


def test_schema_requires_evidence_and_commit_of_qualitative_rows(tmp_path):
    rep = report.write_report([_row()], tmp_path)
    assert rep["schema_version"] == report.SCHEMA_VERSION == 2
    for key in ("evidence", "criterion_fixed", "criterion_commit"):
        bad = dict(rep["rows"][0])
        del bad[key]
        with pytest.raises(MachdynInputError, match=key):
            report.validate_report(dict(rep, rows=[bad]))
    qual = dict(rep["rows"][0], evidence="qualitative", criterion_commit=None)
    with pytest.raises(MachdynInputError, match="criterion_commit"):
        report.validate_report(dict(rep, rows=[qual]))


def test_markdown_opens_with_verdict_by_evidence_and_the_independent_headline():
    rows = [_row("a", "1"), _row("a", "2", evidence="calibrated"),
            _row("b", "3", verdict="not_reproduced", reason="miss"),
            _row("c", "4", evidence="qualitative", criterion_commit="abc1234",
                 criterion_fixed="after_result")]
    md = report.render_markdown({"generated_utc": "2026-01-01T00:00:00Z",
                                 "machdyn_version": "0", "rows": rows})
    head = md.split("## Dalpiaz")[0]
    # 1 of the 2 independent rows reproduced; the matrix per paper comes before the row tables
    assert "Independent reproductions of printed numbers: 1 of 2 independent rows" in head
    assert "| `independent` | 1 | 0 | 1 | 0 | 2 |" in head
    assert "| `calibrated` | 1 | 0 | 0 | 0 | 1 |" in head
    assert "after (`abc1234`)" in md
    assert "UNCOMMITTED" not in md
    counts = report.evidence_counts(rows, "dalpiaz1992")
    assert counts["qualitative"]["reproduced"] == 1 and counts["in_sample"]["reproduced"] == 0


def test_dirty_rows_mark_the_whole_report(tmp_path):
    dirty = dict(_row(), provenance=dict(_prov(), git_commit="abc-dirty"))
    rep = report.write_report([_row("a"), dirty], tmp_path)
    assert rep["uncommitted_changes"] is True
    assert "UNCOMMITTED CHANGES" in (tmp_path / "REPORT.md").read_text()
    clean = report.write_report([_row("a")], tmp_path)
    assert clean["uncommitted_changes"] is False
