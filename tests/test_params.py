"""machdyn.params: table files, run files and the strict YAML loader.

Numbers used here are from Dalpiaz & Maggiore 1992 Table 1 style entries and the Adams
gear paper (contact stiffness 1e7 N/mm); conversions are exact decimal factors, so
values compare with rel=1e-15 (float rounding only).
"""
import hashlib
import textwrap

import numpy as np
import pytest

from machdyn.errors import MachdynInputError
from machdyn.params import Tabulated, load_run_file, load_table, load_yaml

EXACT = 1e-15

GOOD = """\
table: dalpiaz1992_table1
paper: dalpiaz1992
title: "Table 1 - Values of the model parameters and natural frequencies"
citation: "G. Dalpiaz, A. Maggiore, Monitoring automatic machines, MSSP 6(6) 1992, 517-534"
values:
  m1p:
    value: 0.501
    unit: kg
    source: "Table 1, Dalpiaz & Maggiore 1992"
    description: lower lever + rollers mass
  k3:
    value: [6.5e6, 11.1e6]
    unit: N/m
    source: "Table 1"
  g1p:
    value: 30
    unit: um
    source: "section 2.1"
  q:
    value: 5e-5
    unit: s
    source: "reconstructed - the OCR lost the exponent; 5e-5 s gives the damping ratio of Fig. 5"
  kc:
    value: 1e7
    unit: N/mm
    source: "Adams gear paper, contact stiffness"
  T:
    value: {x: [0, 90, 180], y: [1.0, 1.5, 1.2]}
    x_unit: deg
    unit: "1"
    source: "reconstructed - coupling ratio read from Fig. 3"
"""


def write(tmp_path, text, name="t.yaml"):
    p = tmp_path / name
    p.write_text(textwrap.dedent(text), encoding="utf-8")
    return p


def test_good_table_values_in_si(tmp_path):
    p = write(tmp_path, GOOD)
    t = load_table(p)
    assert t["m1p"] == 0.501
    assert t["k3"] == (6.5e6, 11.1e6)
    assert t["g1p"] == pytest.approx(30e-6, rel=EXACT)
    # YAML 1.1 would read 5e-5 and 1e7 as *strings*; the strict loader reads YAML 1.2 floats
    assert t["q"] == pytest.approx(5e-5, rel=EXACT)
    assert t["kc"] == pytest.approx(1e10, rel=EXACT)   # 1e7 N/mm = 1e10 N/m
    assert isinstance(t["T"], Tabulated)
    np.testing.assert_allclose(t["T"].x, [0, np.pi / 2, np.pi], rtol=EXACT)
    assert t.unit_si("k3") == "N/m" and t.unit_si("g1p") == "m" and t.unit_si("q") == "s"
    assert t.unit_file("g1p") == "um"
    assert t.source("m1p").startswith("Table 1")
    assert t.is_reconstructed("q") and not t.is_reconstructed("k3")
    assert t.entry("m1p")["description"] == "lower lever + rollers mass"
    assert t.sha256 == hashlib.sha256(p.read_bytes()).hexdigest()
    assert t.table_id == "dalpiaz1992_table1" and t.paper == "dalpiaz1992"
    assert list(t) == ["m1p", "k3", "g1p", "q", "kc", "T"] and len(t) == 6


def test_expected_dimensions_ok_and_mismatch(tmp_path):
    p = write(tmp_path, GOOD)
    dims = {"m1p": "mass", "k3": "stiffness", "g1p": "length", "q": "time_constant",
            "kc": "stiffness", "T": "dimensionless"}
    assert load_table(p, expected=dims)["k3"] == (6.5e6, 11.1e6)
    with pytest.raises(MachdynInputError) as exc:
        load_table(p, expected={**dims, "g1p": "stiffness"})
    assert exc.value.field == "values.g1p.value"
    assert "expected stiffness, got 'um' (length)" in str(exc.value)


def test_unknown_symbol_suggests_closest(tmp_path):
    p = write(tmp_path, GOOD)
    with pytest.raises(MachdynInputError) as exc:
        load_table(p, expected={"m1p", "k3", "g1", "q", "kc", "T"})
    assert "unexpected symbol 'g1p'" in str(exc.value)
    assert "did you mean 'g1'" in exc.value.fix
    assert exc.value.file == str(p)


def test_missing_expected_symbol(tmp_path):
    p = write(tmp_path, GOOD)
    with pytest.raises(MachdynInputError, match="missing symbol.*k4"):
        load_table(p, expected={"m1p", "k3", "g1p", "q", "kc", "T", "k4"})


def test_file_missing(tmp_path):
    with pytest.raises(MachdynInputError, match="does not exist"):
        load_table(tmp_path / "nope.yaml")


def test_not_yaml_gives_line(tmp_path):
    p = write(tmp_path, "table: x\npaper: machdyn\nvalues:\n  k1: {value: 1, unit: N/m\n")
    with pytest.raises(MachdynInputError) as exc:
        load_table(p)
    assert "not valid YAML at line" in str(exc.value)
    assert exc.value.file == str(p)


def test_duplicate_key_rejected_with_both_lines(tmp_path):
    text = GOOD + "  k3:\n    value: 1.0\n    unit: N/m\n    source: dup\n"
    p = write(tmp_path, text)
    with pytest.raises(MachdynInputError) as exc:
        load_table(p)
    assert "duplicate key 'k3'" in str(exc.value)
    first = GOOD.splitlines().index("  k3:") + 1       # 1-based line of the first 'k3:'
    second = len(GOOD.splitlines()) + 1                # the appended one
    assert f"duplicate key 'k3' at line {second} (first defined at line {first})" in str(exc.value)
    with pytest.raises(MachdynInputError, match="duplicate key 'a' at line 2"):
        load_yaml(write(tmp_path, "a: 1\na: 2\n", "d.yaml"))


def test_unknown_top_level_key(tmp_path):
    p = write(tmp_path, GOOD.replace("title:", "titel:"))
    with pytest.raises(MachdynInputError) as exc:
        load_table(p)
    assert "unknown top-level key 'titel'" in str(exc.value)
    assert "did you mean 'title'" in exc.value.fix


@pytest.mark.parametrize("drop", ["value", "unit", "source"])
def test_entry_missing_required_key(tmp_path, drop):
    entry = {"value": "1.0", "unit": "N/m", "source": "'Table 1'"}
    entry.pop(drop)
    body = "\n".join(f"    {k}: {v}" for k, v in entry.items())
    p = write(tmp_path, f"table: t\npaper: machdyn\ncitation: c\nvalues:\n  k1:\n{body}\n")
    with pytest.raises(MachdynInputError) as exc:
        load_table(p)
    assert f"missing required entry key '{drop}'" in str(exc.value)
    assert exc.value.field == f"values.k1.{drop}"


def test_entry_key_typo(tmp_path):
    p = write(tmp_path, "table: t\npaper: machdyn\ncitation: c\nvalues:\n"
                        "  k1: {value: 1.0, unit: N/m, source: s, sorce: x}\n")
    with pytest.raises(MachdynInputError, match="unknown entry key 'sorce'"):
        load_table(p)


def test_unknown_unit_in_table(tmp_path):
    p = write(tmp_path, "table: t\npaper: machdyn\ncitation: c\nvalues:\n"
                        "  k1: {value: 1.0, unit: MN/mm, source: s}\n")
    with pytest.raises(MachdynInputError) as exc:
        load_table(p)
    assert exc.value.field == "values.k1.value" and "unknown unit 'MN/mm'" in str(exc.value)


@pytest.mark.parametrize("bad", [".nan", ".inf", "[1.0, .nan]"])
def test_nan_rejected(tmp_path, bad):
    p = write(tmp_path, f"table: t\npaper: machdyn\ncitation: c\nvalues:\n"
                        f"  k1: {{value: {bad}, unit: N/m, source: s}}\n")
    with pytest.raises(MachdynInputError, match="not finite"):
        load_table(p)


def test_quoted_number_rejected(tmp_path):
    p = write(tmp_path, "table: t\npaper: machdyn\ncitation: c\nvalues:\n"
                        "  k1: {value: '5e6', unit: N/m, source: s}\n")
    with pytest.raises(MachdynInputError, match="not a number"):
        load_table(p)


def test_bad_range_and_unknown_paper(tmp_path):
    p = write(tmp_path, "table: t\npaper: machdyn\ncitation: c\nvalues:\n"
                        "  k1: {value: [3.0, 1.0], unit: N/m, source: s}\n")
    with pytest.raises(MachdynInputError, match="low 3.0 > high 1.0"):
        load_table(p)
    p = write(tmp_path, "table: t\npaper: dalpiaz1993\ncitation: c\nvalues:\n"
                        "  k1: {value: 1.0, unit: N/m, source: s}\n")
    with pytest.raises(MachdynInputError, match="unknown paper id 'dalpiaz1993'"):
        load_table(p)


def test_tabulated_x_must_increase(tmp_path):
    p = write(tmp_path, "table: t\npaper: machdyn\ncitation: c\nvalues:\n"
                        "  T: {value: {x: [0, 2, 1], y: [1, 2, 3]}, x_unit: deg, unit: '1', "
                        "source: s}\n")
    with pytest.raises(MachdynInputError, match="not strictly increasing at index 2"):
        load_table(p)


def test_yaml_1_2_scalars(tmp_path):
    doc = load_yaml(write(tmp_path, "a: 1e7\nb: 5.0e-3\nc: on\nd: no\ne: true\nf: 12\n"
                                    "g: 1:30\nh: 017\ni: -6.5E+6\nj: 0x1F\n"))
    assert doc == {"a": 1e7, "b": 5e-3, "c": "on", "d": "no", "e": True, "f": 12,
                   "g": "1:30", "h": 17, "i": -6.5e6, "j": 31}
    assert type(doc["f"]) is int and type(doc["a"]) is float
    import yaml
    assert yaml.safe_load("a: 1e7") == {"a": "1e7"}   # global SafeLoader left untouched


def test_run_file(tmp_path):
    runs = tmp_path / "runs"
    runs.mkdir()
    p = runs / "machdyn_sig01_psd.yaml"
    p.write_text("notebook: machdyn_sig01_psd.ipynb\ndescription: PSD demo\n"
                 "parameters:\n  fast: false\n  seed: 0\n  output_dir: figures/x\n")
    run = load_run_file(p)
    assert run == {"notebook": "machdyn_sig01_psd.ipynb", "description": "PSD demo",
                   "paper": None, "item": None, "parameters": {"fast": False, "seed": 0, "output_dir": "figures/x"}}


@pytest.mark.parametrize("text, message", [
    ("description: x\nparameters: {}\n", "missing required top-level key 'notebook'"),
    ("notebook: machdyn_sig01_psd.ipynb\n", "missing required top-level key 'parameters'"),
    ("notebook: machdyn_sig01_psd.ipynb\nparameters: {}\nparamters: {}\n",
     "unknown top-level key 'paramters'"),
    ("notebook: other.ipynb\nparameters: {}\n", "does not match the run file name"),
    ("notebook: machdyn_sig01_psd.ipynb\nparameters: [1, 2]\n", "must be a mapping"),
])
def test_run_file_errors(tmp_path, text, message):
    p = tmp_path / "machdyn_sig01_psd.yaml"
    p.write_text(text)
    with pytest.raises(MachdynInputError, match=message) as exc:
        load_run_file(p)
    assert exc.value.file == str(p)
