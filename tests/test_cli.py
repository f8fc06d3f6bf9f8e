"""The command line follows `python -m machdyn <command> --help` conventions."""
import subprocess
import sys

import pytest

from machdyn.cli import main


def _run(*args):
    return subprocess.run([sys.executable, "-m", "machdyn", *args], capture_output=True,
                          text=True)


def test_help_lists_commands():
    out = _run("--help")
    assert out.returncode == 0
    for cmd in ("reproduce", "report", "check", "diagnose"):
        assert cmd in out.stdout


@pytest.mark.parametrize("cmd,words", [("reproduce", ["--only", "--fast", "--jobs", "GLOB"]),
                                       ("report", ["--validate-only"]),
                                       ("check", ["recording"]),
                                       ("diagnose", ["--model", "--recording", "--channel", "--effects", "--jobs", "--out"])])
def test_subcommand_help(cmd, words):
    out = _run(cmd, "--help")
    assert out.returncode == 0
    for w in words:
        assert w in out.stdout


def test_bad_input_exit_code_and_message(tmp_path, capsys):
    bad = tmp_path / "bad.yaml"
    bad.write_text("table: t\npaper: machdyn\ncitation: none\nvalues:\n  a: {value: 1, unit: furlong, source: x}\n")
    assert main(["check", str(bad)]) == 2
    err = capsys.readouterr().err
    assert "bad.yaml" in err and "furlong" in err and "Fix:" in err


def test_reproduce_only_no_match(capsys):
    assert main(["reproduce", "--only", "no_such_notebook*", "--list"]) == 2
    assert "matches no notebook" in capsys.readouterr().err


def test_help_does_not_import_the_diagnosis():
    # `python -m machdyn --help` (and every command but diagnose) must not pay the ~2 s import
    # of machdyn.diagnose (numba, scipy.optimize, the hypothesis library): the parser lists
    # the command from a stub and main() builds its options only when the command is used
    code = ("import sys; from machdyn.cli import build_parser; p = build_parser(); "
            "h = p.format_help(); print('machdyn.diagnose' in sys.modules, 'diagnose' in h)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    assert out.stdout.split() == ["False", "True"]
    # ... and the diagnose sub-command still gets its full options (test_subcommand_help)


@pytest.mark.parametrize("model_file", ["params/models/dalpiaz1992_3dof.yaml",
                                        "params/models/adams_gear_pair.yaml",
                                        "params/models/rivola2002_12dof.yaml"])
def test_check_reads_a_model_file_as_a_model(model_file, capsys):
    """README: `python -m machdyn check params/models/<file>.yaml` validates a model (a model
    file with `values:` paper tables must not be taken for a params table)."""
    from machdyn.paths import resolve
    assert main(["check", str(resolve(model_file))]) == 0
    out = capsys.readouterr().out
    assert ": model '" in out
