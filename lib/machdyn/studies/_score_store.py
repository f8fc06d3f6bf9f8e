"""Helpers of the stored, keyed score files (shared by the papers' score modules).

An expensive diagnosis score (minutes to an hour per case) is stored as JSON with the git
commit it was scored at and a **cache key**: the sha256 over the names and bytes of the
files that decide the result (:func:`files_digest`). A reader uses a stored score only when
its key equals the key of the tree now. Used by
:mod:`machdyn.studies.dalpiaz1992._oos_scores`, :mod:`machdyn.studies.dalpiaz1992._null_scores`
and :mod:`machdyn.studies.rivola2002._diagnosis_scores`.
"""
from __future__ import annotations

import hashlib
import math
import subprocess
from pathlib import Path

__all__ = ["files_digest", "diagnoser_files", "repo_files", "git_output", "json_clean"]


def files_digest(rels) -> str:
    """sha256 (hex) over the names and bytes of repository-relative files, in the given order."""
    from machdyn.paths import resolve
    h = hashlib.sha256()
    for rel in rels:
        h.update(rel.encode() + b"\0")
        h.update(Path(resolve(rel)).read_bytes())
    return h.hexdigest()


def repo_files(*patterns: str) -> list:
    """Repository-relative files matching glob ``patterns`` (``**`` recurses), sorted per pattern,
    each file once."""
    from machdyn.paths import resolve
    root = Path(resolve("."))
    out = []
    for pat in patterns:
        for p in sorted(root.glob(pat)):
            rel = p.relative_to(root).as_posix()
            if p.is_file() and rel not in out:
                out.append(rel)
    return out


def diagnoser_files() -> list:
    """The diagnoser's source files ``lib/machdyn/diagnose/**/*.py``, repository-relative, sorted."""
    from machdyn.paths import resolve
    root = Path(resolve("."))
    return sorted(p.relative_to(root).as_posix() for p in (root / "lib/machdyn/diagnose").rglob("*.py"))


def git_output(*args) -> str:
    """``git <args>`` run in the repository, stripped stdout; ``"unknown"`` without git."""
    from machdyn.paths import resolve
    try:
        return subprocess.run(["git", *args], cwd=resolve("."), capture_output=True, text=True,
                              check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


def json_clean(x):
    """``x`` with numpy scalars as Python numbers, tuples as lists and non-finite floats as
    None (JSON has no NaN)."""
    if isinstance(x, float) and not math.isfinite(x):
        return None
    if isinstance(x, dict):
        return {str(k): json_clean(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [json_clean(v) for v in x]
    if hasattr(x, "item") and not isinstance(x, (str, bytes)):
        return json_clean(x.item())
    return x
