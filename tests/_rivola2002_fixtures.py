"""Shared fixtures of the rivola2002 tests (Rivola, Carlini & Dalpiaz, c. 2002).

Imported by name into each ``tests/test_rivola2002_*.py`` module that uses them
(``from _rivola2002_fixtures import table1, values``), so they stay local to paper 2's tests
and do not shadow other papers' fixtures of the same name.
"""
from __future__ import annotations

import pytest

from machdyn.params import load_table
from machdyn.paths import resolve
from machdyn.studies import derive_12dof, load_rivola2002_bench, load_rivola2002_table1

#: the model values described but not printed (docs/reconstruction-rivola2002.md §9)
RIVOLA2002_MODEL_VALUES_FILE = "params/rivola2002_model.yaml"


@pytest.fixture(scope="module")
def table1():
    """Table 1 + Sect. 3.2 model numbers (``params/rivola2002_table1.yaml``), SI."""
    return load_rivola2002_table1()


@pytest.fixture(scope="module")
def values():
    """The model values described but not printed (``params/rivola2002_model.yaml``), SI."""
    return load_table(resolve(RIVOLA2002_MODEL_VALUES_FILE))


@pytest.fixture(scope="module")
def bench():
    """Speeds, bench and acquisition values (``params/rivola2002_bench.yaml``), SI."""
    return load_rivola2002_bench()


@pytest.fixture(scope="module")
def derived(table1, values):
    """The 12-dof model's derived quantities (:func:`machdyn.studies.derive_12dof`)."""
    return derive_12dof(table1, values)
