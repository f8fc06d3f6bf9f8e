"""Fig. 9 of Rivola, Carlini & Dalpiaz (c. 2002): the constant-rocker-stiffness variant and
the phase-period estimator (references: an exact sine, Table 1's printed range ends)."""
from __future__ import annotations

import numpy as np
import pytest

from machdyn.errors import MachdynInputError
from machdyn.models import PositionTable
from machdyn.studies import (CONSTANT_STIFFNESS_POSITIONS, load_rivola2002_table1,
                             oscillation_period_deg, rivola2002_12dof,
                             with_constant_rocker_stiffness)


def test_period_of_an_exact_sine_with_offset_and_noise_free():
    a = np.linspace(0.0, 360.0, 72001)
    y = 3.0 + np.sin(2 * np.pi * a / 20.7 + 0.4)
    assert oscillation_period_deg(a, y, (165.0, 245.0)) == pytest.approx(20.7, rel=1e-5)
    # a chirp's mean period lies between its ends
    ch = np.sin(2 * np.pi * (a / 20.0 + 0.5 * (a - 165) ** 2 / 20.0 / 800.0))
    p = oscillation_period_deg(a, ch, (165.0, 245.0))
    assert 20.0 / (1 + 80 / 800) < p < 20.0
    with pytest.raises(MachdynInputError):
        oscillation_period_deg(a, y, (165.0, 170.0))          # less than one period


def test_constant_stiffness_takes_table1_range_ends():
    t1 = load_rivola2002_table1()
    nominal = rivola2002_12dof(6500.0)
    const = with_constant_rocker_stiffness(nominal)
    ends = {"k4s_fem": t1["k4s"][1], "k4ps_fem": t1["k4ps"][1], "k6ps_fem": t1["k6ps"][1],
            "k6s_fem": t1["k6s"][1]}
    for joint, (sym, _where) in CONSTANT_STIFFNESS_POSITIONS.items():
        for eid in (joint, joint + "_b"):
            assert isinstance(nominal.element(eid).params["stiffness"], PositionTable)
            assert const.element(eid).params["stiffness"] == pytest.approx(ends[sym], rel=1e-12)
    # nothing else changes
    assert const.element("seat").params == nominal.element("seat").params
