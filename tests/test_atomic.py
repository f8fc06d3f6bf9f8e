"""Atomic writes: an interrupted write leaves the old file intact and no temp file."""
import os

import pytest

from machdyn.io.atomic import atomic_path, atomic_write_text


def test_interrupted_write_keeps_old_content(tmp_path):
    target = tmp_path / "fig.png"
    atomic_write_text(target, "old")
    with pytest.raises(KeyboardInterrupt):
        with atomic_path(target) as tmp:
            tmp.write_text("half-writ")
            raise KeyboardInterrupt  # e.g. Ctrl-C in the middle of savefig
    assert target.read_text() == "old"
    assert sorted(os.listdir(tmp_path)) == ["fig.png"]  # temp file removed


def test_temp_keeps_suffix_and_rename(tmp_path):
    target = tmp_path / "sub" / "out.svg"
    with atomic_path(target) as tmp:
        assert tmp.suffix == ".svg" and tmp.parent == target.parent
        assert not target.exists()
        tmp.write_text("<svg/>")
    assert target.read_text() == "<svg/>"
