"""Figs. 4-6 helpers of Rivola et al. (c. 2002): normalisation and phase peaks."""
from __future__ import annotations

import numpy as np
import pytest

from machdyn.errors import MachdynInputError
from machdyn.studies import phase_peaks, rivola2002_cam_pair, theoretical_max_acceleration


def test_theoretical_maximum_scales_with_speed_squared_and_matches_the_law():
    # the lift law's own peak: +35.5 km/s^2 at 6500 rpm (docs/reconstruction-rivola2002.md, Sect. 4)
    assert theoretical_max_acceleration(6500.0) == pytest.approx(35.5e3, rel=0.01)
    r = theoretical_max_acceleration(2500.0) / theoretical_max_acceleration(6500.0)
    assert r == pytest.approx((2500.0 / 6500.0) ** 2, rel=1e-9)
    # independent: second difference of the lift itself
    lift = rivola2002_cam_pair().positive
    th = np.linspace(0, 2 * np.pi, 72001)
    x = lift.evaluate(th)[0]
    w = 6500.0 * np.pi / 30.0
    acc = np.diff(x, 2) / (th[1] - th[0]) ** 2 * w * w
    assert np.max(acc) == pytest.approx(theoretical_max_acceleration(6500.0), rel=1e-4)


def test_phase_peaks_take_the_phase_sign():
    a = np.linspace(0, 360, 3601)
    y = np.sin(np.radians(a))
    p = phase_peaks(a, y, {"up": (0, 180, 1), "down": (180, 360, -1)})
    assert p["up"] == pytest.approx(1.0) and p["down"] == pytest.approx(-1.0)
    with pytest.raises(MachdynInputError):
        phase_peaks(a, y, {"bad": (0, 180, 0)})
    with pytest.raises(MachdynInputError):
        phase_peaks(a, y, {"empty": (400, 500, 1)})
