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
