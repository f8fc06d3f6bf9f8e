"""Eccentric pinion as a coupling edit: delta gains e (sin(theta1 + phi) - sin phi)."""
from __future__ import annotations

import numpy as np
import pytest

from machdyn.elements.assembly import endpoint_coupled
from machdyn.errors import MachdynInputError
from machdyn.models import load_model
from machdyn.paths import resolve
from machdyn.studies.adams_gear import GEAR_PAIR_MODEL
from machdyn.studies.adams_gear._faults import with_eccentricity


def _delta(model, theta1):
    cm = model.compile()
    j = [c.id for c in model.couplings].index("delta")
    n_in = len(model.inputs)
    w = np.zeros(cm.mass.size)
    xin = np.zeros(max(n_in, 1))
    xin[[i.id for i in model.inputs].index("theta1")] = theta1
    return endpoint_coupled.py_func(j, w, w, xin, xin, cm.cp_master, cm.cp_table, cm.cp_c0,
                                    *cm.tables)[0]


@pytest.mark.parametrize("phase", [0.0, 0.7])
def test_eccentricity_adds_a_once_per_revolution_term_to_the_line_of_action(phase):
    healthy = load_model(resolve(GEAR_PAIR_MODEL))
    e = 20e-6
    ecc = with_eccentricity(healthy, e, phase_rad=phase)
    for th in (0.0, 0.3, 1.9, 2 * np.pi + 0.3, 17 * np.pi + 0.05, -2.2):
        extra = _delta(ecc, th) - _delta(healthy, th)
        exact = e * (np.sin(th + phase) - np.sin(phase))
        # piecewise-linear ratio on 1656 nodes: error <= e (2 pi / 1656)^2 / 8 = 3.6e-11 m
        assert abs(extra - exact) < 5e-11, (th, extra, exact)
    # whole revolutions add nothing (periodic)
    assert _delta(ecc, 0.4 + 6 * np.pi) - _delta(healthy, 0.4 + 6 * np.pi) == \
        pytest.approx(_delta(ecc, 0.4) - _delta(healthy, 0.4), abs=1e-12)


def test_negative_eccentricity_is_refused():
    with pytest.raises(MachdynInputError) as ei:
        with_eccentricity(load_model(resolve(GEAR_PAIR_MODEL)), -1e-6)
    assert ei.value.field == "eccentricity_m"
