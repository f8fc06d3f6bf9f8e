"""Where things live: the repository root and repo-relative paths.

Notebooks run with their working directory set to ``notebooks/`` (papermill and nbval
alike), library code runs from anywhere; both name files relative to the repository
root (``figures/...``, ``params/...``) and resolve them here.
"""
from __future__ import annotations

import os
from pathlib import Path

__all__ = ["repo_root", "resolve"]

_MARKERS = ("pyproject.toml", "environment.txt")


def repo_root() -> Path:
    """The machdyn repository root.

    Found, in order, from the ``MACHDYN_ROOT`` environment variable, from the current
    working directory and its parents, and from this file's location (the editable
    install points into ``lib/machdyn``). A folder counts as the root when it holds
    ``pyproject.toml`` and ``environment.txt``.

    Returns
    -------
    Path
        Absolute path of the root.

    Raises
    ------
    FileNotFoundError
        When no candidate folder holds the markers.
    """
    env = os.environ.get("MACHDYN_ROOT")
    candidates = [Path(env)] if env else []
    cwd = Path.cwd().resolve()
    candidates += [cwd, *cwd.parents]
    here = Path(__file__).resolve()
    candidates += list(here.parents)
    for folder in candidates:
        if all((folder / m).is_file() for m in _MARKERS):
            return folder
    raise FileNotFoundError(
        "machdyn repository root not found (looked for pyproject.toml + environment.txt "
        f"from {cwd} upwards and from {here}); set MACHDYN_ROOT to the clone's folder")


def resolve(path: str | os.PathLike) -> Path:
    """Resolve a repo-relative path (absolute paths are returned unchanged)."""
    p = Path(path)
    return p if p.is_absolute() else repo_root() / p
