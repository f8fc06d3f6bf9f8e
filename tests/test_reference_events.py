"""Event handling of the solve_ivp reference path (``integrators/reference.py``).

Two failures of issue 13's out-of-sample truths, each reproduced on a one-dof model cheap
enough for the fast suite and checked against its closed form:

* a gap contact that changes state a rounding error before an output sample time: the
  sample fell inside the hair step past the event and was lost ("reference produced 1600
  of 1601 samples"; seen on ``dev_k3_slope`` and on a one-sided ``gap_contact`` drop);
* an event function a rounding error from zero at a step end: solve_ivp saw the sign
  change between its two states, but its dense output (LSODA) had one sign on the whole
  step, and scipy's brentq raised "f(a) and f(b) must have different signs" (seen on
  ``dev_k3_slope`` at g = 9e-18 m and on ``test_null_damping_off``).
"""
from __future__ import annotations

import numpy as np
import pytest
from scipy.optimize import brentq

from machdyn.models import simulate
from machdyn.models.model import Dof, Element, Model

M, K, V0, Q = 0.1, 1.0e6, 1.0, 1e-4           # kg, N/m, m/s, s (c = q k, zeta 0.16)
X0 = 1e-4                                     # m: touches the seat at t = X0 / V0 = 100 us


def _drop():
    p = {"side": -1.0, "clearance": 0.0, "stiffness": K, "damping_q": Q,
         "compressive_only": True}
    return Model("gap_drop", (Dof("x", "translational", M, X0, -V0),),
                 elements=(Element("seat", "gap_contact", "ground", "x", p),))


def _closed_form():
    """Kelvin-Voigt bounce: separation time [s] after touch and the leaving speed [m/s]."""
    wn = np.sqrt(K / M)
    z = Q * K / (2 * np.sqrt(K * M))
    wd = wn * np.sqrt(1 - z * z)

    def d(t):
        return V0 / wd * np.exp(-z * wn * t) * np.sin(wd * t)

    def dd(t):
        return V0 * np.exp(-z * wn * t) * (np.cos(wd * t) - z * wn / wd * np.sin(wd * t))

    t_sep = brentq(lambda t: K * d(t) + Q * K * dd(t), 0.5 * np.pi / wd, np.pi / wd)
    return t_sep, -dd(t_sep)


def test_gap_event_on_a_sample_time_keeps_every_sample():
    """The contact closes exactly on the 1 MHz grid (sample 100); the event root is located
    a rounding error before it, the restart a hair after: every sample is still there, and
    the bounce matches its closed form."""
    r = simulate(_drop(), 1.6e-3, dt_s=1e-6, method="reference", rtol=1e-10)
    assert r.time_s.size == 1601
    x = r.coordinate("x")
    v = r.coordinate("x", "velocity")
    t_sep, v_out = _closed_form()
    # free flight to the seat: x = X0 - V0 t, to round-off, the touch sample included
    free = r.time_s <= X0 / V0 + 1e-12
    np.testing.assert_allclose(x[free], X0 - V0 * r.time_s[free], atol=1e-12)
    assert x[100] == pytest.approx(0.0, abs=1e-12)
    assert v[-1] == pytest.approx(v_out, rel=1e-6)
    # it leaves the seat where the clipped contact force vanishes
    gone = r.time_s > X0 / V0 + t_sep + 2e-6
    np.testing.assert_allclose(r.force("seat")[gone], 0.0, atol=0.0)


@pytest.mark.parametrize("after_touch_s", [0.0, 1e-13, 5e-13])
def test_gap_event_inside_the_hair_before_the_last_sample(after_touch_s):
    """The last sample lies within the hair step past the touch (the restart time is after
    the end): it is recorded on the hair's straight line, not lost."""
    from machdyn.integrators.reference import integrate_reference
    times = np.array([0.0, 0.5 * X0 / V0, X0 / V0 + after_touch_s])
    out = integrate_reference(_drop().compile(), times, rtol=1e-10)
    np.testing.assert_allclose(out["positions"][:, 0], X0 - V0 * times, atol=1e-12)
    np.testing.assert_allclose(out["velocities"][:, 0], -V0, rtol=1e-9)


def _biased_dense_output_case():
    """A step [t_old, t] whose dense output is lifted by 1e-17 (as LSODA's, which does not
    pass exactly through the step's states): the event g = y crosses zero at t_old
    between the states (g(y_old) = -1e-17) but not on the dense output."""
    t_old, t = 3.7143406209389855, 3.7143406209390175
    slope = 1.752429852706211e-15 / (t - t_old)

    def sol(tt):
        return np.array([9.158120225713495e-18 + slope * (tt - t_old)])

    def event(tt, y):
        return y[0]
    return event, sol, t_old, t


def test_event_root_without_a_sign_change_on_the_dense_output():
    import scipy.integrate._ivp.ivp as ivp
    from machdyn.integrators.reference import _event_root, _robust_event_roots
    event, sol, t_old, t = _biased_dense_output_case()
    with pytest.raises(ValueError, match="different signs"):     # scipy alone
        ivp.solve_event_equation(event, sol, t_old, t)
    # the crossing is at the end where g is a rounding error (t_old), not the other one
    assert _event_root(ivp.solve_event_equation, event, sol, t_old, t) == t_old
    flipped = (lambda tt, y: -event(tt, y))
    assert _event_root(ivp.solve_event_equation, flipped, sol, t_old, t) == t_old
    # with a sign change: scipy's own root, unchanged
    def shifted(tt):
        return sol(tt) - 0.5 * sol(t)
    root = _event_root(ivp.solve_event_equation, event, shifted, t_old, t)
    assert root == ivp.solve_event_equation(event, shifted, t_old, t)
    assert t_old < root < t
    # the replacement is scoped to the reference path's solve_ivp calls
    original = ivp.solve_event_equation
    with _robust_event_roots():
        assert ivp.solve_event_equation(event, sol, t_old, t) == t_old
    assert ivp.solve_event_equation is original
