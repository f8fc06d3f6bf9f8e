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


class _FakeRun:
    """A run-like record: the head lifts, lands at 260 deg, bounces twice, stays closed."""

    def __init__(self, period):
        self.time_s = np.arange(0.0, 2.0 * period, period / 3600.0)
        ang = (self.time_s / period * 360.0) % 360.0
        x = np.where((ang > 120) & (ang < 260), 1e-3 * np.sin(np.pi * (ang - 120) / 140), 0.0)
        for lo, hi, h in ((270, 280, 2e-4), (290, 294, 5e-5)):
            sel = (ang > lo) & (ang < hi)
            x[sel] = h * np.sin(np.pi * (ang[sel] - lo) / (hi - lo))
        self._x = x
        self._closed = np.where((ang >= 260) | (ang <= 120), 1.0, 0.0) * (x <= 0)

    def state(self, _):
        return self._closed

    def coordinate(self, _):
        return self._x


def test_closure_events_on_a_known_record():
    from machdyn.studies import closure_events
    period = 0.01
    ev = closure_events(_FakeRun(period), period, revolution=0)
    assert ev.first_impact_deg == pytest.approx(260.0, abs=0.2)
    assert len(ev.bounces) == 2
    assert ev.bounces[0][0] == pytest.approx(270.0, abs=0.2)
    assert ev.bounces[1][1] == pytest.approx(294.0, abs=0.2)
    assert ev.final_closure_deg == pytest.approx(294.0, abs=0.3)
    assert ev.max_separation_m == pytest.approx(2e-4, rel=1e-3)


def test_closure_events_off_seat_angle_and_closed_at_end():
    from machdyn.studies import closure_events
    period = 0.01
    ev = closure_events(_FakeRun(period), period, revolution=0)
    # the two bounces 270-280 and 290-294 deg, nothing else off the seat after 260 deg
    assert ev.off_seat_deg == pytest.approx(14.0, abs=0.3)
    assert ev.closed_at_end
    # a valve that lifts off at 300 deg and floats up to the end of the revolution (the broken
    # return spring of Fig. 13): never closed for good, off the seat from 300 to 460 deg
    run = _FakeRun(period)
    t_deg = run.time_s / period * 360.0
    float_ = (t_deg >= 300.0) & (t_deg < 460.0)
    run._x = np.where(float_, 2e-5, run._x)
    run._closed = np.where(float_, 0.0, run._closed)
    ev = closure_events(run, period, revolution=0)
    assert not ev.closed_at_end
    assert ev.off_seat_deg == pytest.approx(14.0 + 160.0, abs=0.5)
    assert ev.final_closure_deg == pytest.approx(460.0, abs=0.3)   # the window's end: a bound
