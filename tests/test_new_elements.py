"""The impact, belt and nonlinear_spring elements against analytic values.

Impact (drop tests of a mass on a one-sided contact): contact duration pi sqrt(m/k) and an
elastic rebound for e = 1; the Hertz impact time 2.9432 delta_max/v0 for e = 3/2; the
rebound of a no-tension Kelvin-Voigt contact from its closed-form solution; never adhesive.
Belt: net pull 2 k s taut, T0 + k|s| past slack (the stiffness halves), torque balance,
energy. Cubic spring: the Duffing frequency shift (Lindstedt-Poincare, first order).
FD kernel vs the solve_ivp reference on each.
"""
from __future__ import annotations

import textwrap

import numpy as np
import pytest
from scipy.integrate import quad
from scipy.optimize import brentq

from machdyn.elements.belt import belt_force, belt_potential
from machdyn.elements.impact import impact_element_force
from machdyn.elements.nonlinear_spring import duffing_frequency_shift, polynomial_spring
from machdyn.errors import MachdynInputError
from machdyn.models import load_model, simulate, stable_time_step
from machdyn.models.laws import ConstantLaw
from machdyn.models.model import Dof, Element, Input, Model


def _drop(m=0.1, v0=1.0, **params):
    """A mass flying at -v0 onto an impact element at the ground (side negative)."""
    p = {"side": -1.0, "stiffness": 1.0e6}
    p.update(params)
    return Model("drop", (Dof("x", "translational", m, 1e-4, -v0),),
                 elements=(Element("seat", "impact", "ground", "x", p),))


def _bounce(r):
    """(contact duration, velocity after the bounce) of a drop run."""
    st = r.state("seat")
    inside = np.flatnonzero(st != 0)
    dt = r.time_s[1] - r.time_s[0]
    return inside.size * dt, r.coordinate("x", "velocity")[-1]


# ----------------------------------------------------------------------------- impact law
def test_impact_law_values():
    f, en, pd = impact_element_force(2e-6, 0.5, 1e9, 1.0, 400.0, 4e-6, 0.0)
    c = 400.0 * 0.5 ** 2 * (3 - 2 * 0.5)            # STEP(2e-6, 0, 0, 4e-6, 400)
    assert f == pytest.approx(1e9 * 2e-6 + c * 0.5, rel=1e-14)
    assert en == pytest.approx(0.5 * 1e9 * 4e-12, rel=1e-14)
    assert pd == pytest.approx(c * 0.25, rel=1e-14)
    # separating fast: clipped at 0, never pulls; the elastic force given up is dissipated
    f, en, pd = impact_element_force(1e-6, -100.0, 1e9, 1.0, 400.0, 1e-6, 0.0)
    assert f == 0.0 and pd == pytest.approx(1e9 * 1e-6 * 100.0)
    assert impact_element_force(-1e-9, 1.0, 1e9, 1.0, 400.0, 1e-6, 0.0) == (0.0, 0.0, 0.0)
    # q damping on the tangent stiffness e k delta^(e-1)
    f, _, _ = impact_element_force(1e-6, 0.1, 1e10, 1.5, 0.0, 0.0, 1e-5)
    assert f == pytest.approx(1e10 * 1e-9 + 1e-5 * 1.5 * 1e10 * 1e-3 * 0.1, rel=1e-12)


def test_elastic_drop_contact_duration_and_rebound():
    m, k, v0 = 0.1, 1.0e6, 1.0
    model = _drop(m, v0, stiffness=k)
    lim = stable_time_step(model)
    assert lim.dt_stiffness_s == pytest.approx(0.31 / np.sqrt(k / m), rel=1e-12)
    dt = 2e-7
    r = simulate(model, 1.6e-3, dt_s=dt)
    tc, v_after = _bounce(r)
    assert tc == pytest.approx(np.pi * np.sqrt(m / k), abs=2 * dt)
    assert v_after == pytest.approx(v0, rel=1e-4)
    assert np.all(r.force("seat") >= 0.0)          # pushes b (x) up only
    assert np.max(np.abs(r.energy_residual())) < 1e-4 * 0.5 * m * v0 ** 2


def test_hertz_drop_contact_duration():
    m, k, v0, e = 0.1, 1.0e10, 0.5, 1.5
    model = _drop(m, v0, stiffness=k, exponent=e, penetration_depth=1e-5)
    d_max = (5 * m * v0 ** 2 / (4 * k)) ** 0.4      # max penetration of F = k d^1.5
    const = 2 * quad(lambda x: 1 / np.sqrt(1 - x ** 2.5), 0, 1)[0]   # = 2.9432
    assert const == pytest.approx(2.9432, abs=1e-4)
    dt = 2e-8
    r = simulate(model, 2.2e-4 + 1e-4 / v0, dt_s=dt)
    tc, v_after = _bounce(r)
    assert tc == pytest.approx(const * d_max / v0, rel=2e-3)
    assert v_after == pytest.approx(v0, rel=1e-3)


def test_kelvin_voigt_rebound_vs_closed_form_and_no_adhesion():
    """c = q k (damping_q, e = 1): penetration d(t) = v0/wd exp(-z wn t) sin(wd t) until the
    contact force k d + c d' reaches 0 (then it separates: no tension)."""
    m, k, v0, q = 0.1, 1.0e6, 1.0, 2e-5
    c = q * k
    wn = np.sqrt(k / m)
    z = c / (2 * np.sqrt(k * m))
    wd = wn * np.sqrt(1 - z * z)

    def d(t):
        return v0 / wd * np.exp(-z * wn * t) * np.sin(wd * t)

    def dd(t):
        return v0 * np.exp(-z * wn * t) * (np.cos(wd * t) - z * wn / wd * np.sin(wd * t))

    t_sep = brentq(lambda t: k * d(t) + c * dd(t), 0.5 * np.pi / wd, np.pi / wd)
    model = _drop(m, v0, stiffness=k, damping_q=q)
    r = simulate(model, 1.6e-3, dt_s=1e-7)
    tc, v_after = _bounce(r)
    assert v_after == pytest.approx(-dd(t_sep), rel=2e-3)
    assert v_after < 0.97 * v0
    assert np.all(r.force("seat") >= 0.0)
    ref = simulate(model, 1.6e-3, dt_s=1e-6, method="reference", rtol=1e-10)
    assert ref.coordinate("x", "velocity")[-1] == pytest.approx(-dd(t_sep), rel=1e-4)


def test_adams_damping_drop_fd_vs_reference():
    m, k, v0 = 0.1, 1.0e6, 1.0
    model = _drop(m, v0, stiffness=k, damping=40.0, penetration_depth=2e-4)
    fd = simulate(model, 1.6e-3, dt_s=1e-7, output_rate_hz=1e6)
    ref = simulate(model, 1.6e-3, dt_s=1e-7, output_rate_hz=1e6, method="reference",
                   rtol=1e-10)
    v_fd = fd.coordinate("x", "velocity")[-20]
    v_ref = ref.coordinate("x", "velocity")[-20]
    assert 0.5 * v0 < v_ref < 0.99 * v0
    assert v_fd == pytest.approx(v_ref, rel=2e-3)
    res = fd.energy_residual()
    assert np.max(np.abs(res)) < 1e-3 * 0.5 * m * v0 ** 2
    assert fd.energy["dissipated"][-1] == pytest.approx(0.5 * m * (v0 ** 2 - v_ref ** 2),
                                                        rel=1e-2)


# ----------------------------------------------------------------------------- belt
def test_belt_law_stiffness_halves_past_slack():
    k, T0 = 2e5, 300.0
    s0 = T0 / k
    for s in (-0.5 * s0, 0.3 * s0, 0.99 * s0):
        net, _, _, st = belt_force(s, 0.0, T0, k, 0.0)
        assert net == pytest.approx(2 * k * s, rel=1e-12) and st == 0.0
    for s in (1.5 * s0, 4 * s0):
        net, _, _, st = belt_force(s, 0.0, T0, k, 0.0)
        assert net == pytest.approx(T0 + k * s, rel=1e-12) and st == 1.0
        assert belt_force(-s, 0.0, T0, k, 0.0)[0] == pytest.approx(-(T0 + k * s))
    h = 1e-9
    kt_taut = (belt_force(0.5 * s0 + h, 0, T0, k, 0)[0] - belt_force(0.5 * s0 - h, 0, T0, k, 0)[0]) / (2 * h)
    kt_slack = (belt_force(2 * s0 + h, 0, T0, k, 0)[0] - belt_force(2 * s0 - h, 0, T0, k, 0)[0]) / (2 * h)
    assert kt_taut == pytest.approx(2 * k, rel=1e-6)
    assert kt_slack == pytest.approx(k, rel=1e-6)
    # the potential is the integral of the elastic net pull
    for s in (0.7 * s0, 3 * s0, -2.5 * s0):
        num = quad(lambda x: belt_force(x, 0.0, T0, k, 0.0)[0], 0, s, points=[s0, -s0])[0]
        assert belt_potential(s, T0, k) == pytest.approx(num, rel=1e-9)


def _belt_model(amplitude, q=0.0):
    ra, rb, k, T0, J = 0.03, 0.06, 2e5, 300.0, 2e-3
    p = {"radius_a": ra, "radius_b": rb, "span_stiffness": k, "preload": T0}
    if q:
        p["damping_q"] = q
    return Model("belt", (Dof("pulley", "rotational", J, amplitude),),
                 inputs=(Input("motor", "rotational", ConstantLaw(0.0)),),
                 elements=(Element("belt", "belt", "motor", "pulley", p),)), (ra, rb, k, T0, J)


def test_belt_small_oscillation_frequency_torque_balance_and_slack_energy():
    model, (ra, rb, k, T0, J) = _belt_model(0.2 * 300.0 / 2e5 / 0.06)
    om = np.sqrt(2 * k * rb ** 2 / J)
    r = simulate(model, 0.05, dt_s=2e-6)
    th = r.coordinate("pulley")
    np.testing.assert_allclose(th, th[0] * np.cos(om * r.time_s), atol=2e-3 * th[0])
    # torque balance: the pulley gets -r_b N (the element force), the motor +r_a N, so the
    # drive's reaction torque (minus the element torques on it) is -r_a N
    np.testing.assert_allclose(r.reaction("motor") / ra, r.force("belt") / rb, rtol=1e-12,
                               atol=1e-9)
    assert np.max(np.abs(r.force("belt"))) == pytest.approx(2 * k * rb * th[0] * rb, rel=1e-9)
    # large amplitude: a span goes slack (state != 0), energy still balances, FD = reference
    big, _ = _belt_model(4 * 300.0 / 2e5 / 0.06, q=5e-5)
    fd = simulate(big, 0.03, dt_s=2e-6, output_rate_hz=50000)
    assert np.any(fd.state("belt") != 0) and np.any(fd.state("belt") == 0)
    e0 = fd.energy["potential"][0]
    assert np.max(np.abs(fd.energy_residual())) < 2e-3 * e0
    ref = simulate(big, 0.03, dt_s=2e-6, output_rate_hz=50000, method="reference")
    a, b = fd.coordinate("pulley")[20:-20], ref.coordinate("pulley")[20:-20]
    assert np.max(np.abs(a - b)) < 2e-3 * np.max(np.abs(b))


# ----------------------------------------------------------------------------- cubic spring
def test_polynomial_spring_law():
    f, kt, en = polynomial_spring(2e-3, 1e4, 3e5, 2e9)
    assert f == pytest.approx(1e4 * 2e-3 + 3e5 * 4e-6 + 2e9 * 8e-9)
    assert kt == pytest.approx(1e4 + 2 * 3e5 * 2e-3 + 3 * 2e9 * 4e-6)
    assert en == pytest.approx(quad(lambda d: polynomial_spring(d, 1e4, 3e5, 2e9)[0], 0, 2e-3)[0],
                               rel=1e-12)


def _zero_crossing_frequency(t, x):
    i = np.flatnonzero((x[:-1] > 0) & (x[1:] <= 0))
    tc = t[i] - x[i] * (t[i + 1] - t[i]) / (x[i + 1] - x[i])
    return 2 * np.pi * (tc.size - 1) / (tc[-1] - tc[0])


def test_duffing_frequency_shift(tmp_path):
    m, f0, A, eps = 1.0, 10.0, 1e-3, 0.02
    om0 = 2 * np.pi * f0
    k1 = m * om0 ** 2
    k3 = eps * 8 * k1 / (3 * A ** 2)                 # 3 k3 A^2 / (8 k1) = eps
    text = textwrap.dedent(f"""\
        model: duffing
        dofs:
          - {{id: x, mass: {{value: {m}, unit: kg}}, position: {{value: {A * 1e3}, unit: mm}}}}
        elements:
          - id: spring
            type: nonlinear_spring
            between: [ground, x]
            coefficients: {{values: [{k1 * 1e-3}, 0, {k3 * 1e-9}], force_unit: N, length_unit: mm}}
            stability_deflection: {{value: {A * 1e3}, unit: mm}}
        """)
    (tmp_path / "duffing.yaml").write_text(text)
    model = load_model(tmp_path / "duffing.yaml")
    assert model.element("spring").params["coefficients"][2] == pytest.approx(k3, rel=1e-12)
    lim = stable_time_step(model)
    assert lim.omega_max_rad_s == pytest.approx(np.sqrt((k1 + 3 * k3 * A ** 2) / m), rel=1e-12)
    r = simulate(model, 1.0, dt_s=2e-5)
    om = _zero_crossing_frequency(r.time_s, r.coordinate("x"))
    assert om == pytest.approx(duffing_frequency_shift(om0, m, k3, A), rel=1e-3)
    assert om / om0 - 1 == pytest.approx(eps, rel=0.1)
    assert np.max(np.abs(r.energy_residual())) < 1e-5 * r.energy["potential"][0]
    # the same spring as a force-deflection table of the linear part only: om0
    lin = text.replace(f"coefficients: {{values: [{k1 * 1e-3}, 0, {k3 * 1e-9}], force_unit: N, "
                       f"length_unit: mm}}",
                       f"force_deflection: {{deflection: {{values: [-10, 10], unit: mm}}, "
                       f"force: {{values: [{-k1 * 1e-2}, {k1 * 1e-2}], unit: N}}}}")
    assert lin != text
    (tmp_path / "lin.yaml").write_text(lin)
    r2 = simulate(load_model(tmp_path / "lin.yaml"), 1.0, dt_s=2e-5)
    assert _zero_crossing_frequency(r2.time_s, r2.coordinate("x")) == pytest.approx(om0,
                                                                                     rel=1e-4)


# ----------------------------------------------------------------------------- bad input
BAD_BASE = """
model: bad
dofs:
  - {id: x, mass: {value: 1, unit: kg}}
  - {id: th, kind: rotational, inertia: {value: 1, unit: kg*m^2}}
elements:
"""


@pytest.mark.parametrize("element, field", [
    ("{id: s, type: impact, between: [ground, x], side: up, stiffness: {value: 1, unit: N/m}}",
     "elements[0].side"),
    ("{id: s, type: impact, between: [ground, x], side: negative, stiffness: {value: 1, unit: N/m},"
     " damping: {value: 1, unit: N*s/m}}", "elements[0].penetration_depth"),
    ("{id: s, type: impact, between: [ground, x], side: negative, stiffness: {value: 1, unit: N/m},"
     " exponent: 1.5}", "elements[0].stability_force"),
    ("{id: s, type: impact, between: [ground, x], side: negative, stiffness: {value: 1, unit: kg}}",
     "elements[0].stiffness"),
    ("{id: s, type: belt, between: [x, th], radius_a: {value: 1, unit: mm}, radius_b: {value: 1, "
     "unit: mm}, span_stiffness: {value: 1, unit: N/m}, preload: {value: 1, unit: N}}",
     "elements[0].between"),
    ("{id: s, type: nonlinear_spring, between: [ground, x]}", "elements[0].coefficients"),
])
def test_bad_new_elements_name_the_field(tmp_path, element, field):
    p = tmp_path / "bad.yaml"
    p.write_text(BAD_BASE + "  - " + element + "\n")
    with pytest.raises(MachdynInputError) as exc:
        load_model(p)
    assert field in str(exc.value) and "bad.yaml" in str(exc.value), str(exc.value)


# ----------------------------------------------------------------------------- one-sided gap
def test_one_sided_gap_contact_closes_on_its_side_only():
    m, k, v0, c0 = 0.1, 1.0e6, 1.0, 50e-6

    def model(side):
        return Model("gap1", (Dof("x", "translational", m, 0.0, -v0),),
                     elements=(Element("seat", "gap_contact", "ground", "x",
                                       {"side": side, "clearance": c0, "stiffness": k}),))

    r = simulate(model(-1.0), 1.6e-3, dt_s=2e-7)
    tc, v_after = _bounce(r)
    assert tc == pytest.approx(np.pi * np.sqrt(m / k), abs=4e-7)
    assert v_after == pytest.approx(v0, rel=1e-4)
    assert set(np.unique(r.state("seat"))) == {-1.0, 0.0}
    # deepest point: the clearance plus the elastic penetration v0 sqrt(m/k)
    assert r.coordinate("x").min() == pytest.approx(-c0 - v0 * np.sqrt(m / k), rel=1e-4)
    # the other side never closes: free flight through -clearance
    free = simulate(model(1.0), 1.6e-3, dt_s=2e-7)
    assert np.all(free.state("seat") == 0.0)
    np.testing.assert_allclose(free.coordinate("x"), -v0 * free.time_s, rtol=1e-9, atol=1e-12)


def test_gap_contact_compressive_only_separates_where_the_force_vanishes():
    """gap_contact with c = q k: without the option the damper pulls on the separating mass
    (a tensile contact force) until the geometric contact opens; with ``compressive_only``
    the force is clipped at 0 and the mass leaves where k d + c d' = 0 (Kelvin-Voigt
    closed form, as the impact element), with the energy balance closed."""
    m, k, v0, q = 0.1, 1.0e6, 1.0, 1e-4                 # zeta 0.16
    c = q * k
    wn = np.sqrt(k / m)
    z = c / (2 * np.sqrt(k * m))
    wd = wn * np.sqrt(1 - z * z)

    def d(t):
        return v0 / wd * np.exp(-z * wn * t) * np.sin(wd * t)

    def dd(t):
        return v0 * np.exp(-z * wn * t) * (np.cos(wd * t) - z * wn / wd * np.sin(wd * t))

    t_sep = brentq(lambda t: k * d(t) + c * dd(t), 0.5 * np.pi / wd, np.pi / wd)

    def model(no_pull):
        p = {"side": -1.0, "clearance": 0.0, "stiffness": k, "damping_q": q}
        if no_pull is not None:
            p["compressive_only"] = no_pull
        return Model("gap_drop", (Dof("x", "translational", m, 1e-4, -v0),),
                     elements=(Element("seat", "gap_contact", "ground", "x", p),))

    clipped = simulate(model(True), 1.6e-3, dt_s=1e-7)
    assert clipped.coordinate("x", "velocity")[-1] == pytest.approx(-dd(t_sep), rel=2e-3)
    assert np.all(clipped.force("seat") >= 0.0)                 # never pulls
    # energy: what the clip gives up is dissipated (the residual after the bounce; the first
    # touch has the one-sample damper jump of any gap_contact with c > 0, with or without)
    v_after = clipped.coordinate("x", "velocity")[-1]
    assert abs(clipped.energy_residual()[-1]) < 1e-4 * 0.5 * m * v0 ** 2
    assert clipped.energy["dissipated"][-1] == pytest.approx(0.5 * m * (v0 ** 2 - v_after ** 2),
                                                             rel=1e-3)
    # (the reference path's "1600 of 1601 samples" on such a drop is fixed and tested against
    # the closed-form bounce in tests/test_reference_events.py)
    # the default (and compressive_only: false) keeps Eq. (3): the damper pulls at the end
    for pulls in (simulate(model(None), 1.6e-3, dt_s=1e-7),
                  simulate(model(False), 1.6e-3, dt_s=1e-7)):
        assert pulls.force("seat").min() < -0.1 * c * v0
        # the pull slows the separation: it leaves slower than the closed form's -dd(t_sep)
        assert pulls.coordinate("x", "velocity")[-1] < 0.98 * -dd(t_sep)


def test_gap_contact_compressive_only_from_a_file(tmp_path):
    base = ("model: g\ndofs:\n  - {id: x, mass: {value: 0.1, unit: kg}}\nelements:\n"
            "  - id: seat\n    type: gap_contact\n    between: [ground, x]\n    side: negative\n"
            "    stiffness: {value: 1.0e6, unit: N/m}\n")
    (tmp_path / "ok.yaml").write_text(base + "    compressive_only: true\n")
    assert load_model(tmp_path / "ok.yaml").element("seat").params["compressive_only"] is True
    (tmp_path / "bad.yaml").write_text(base + "    compressive_only: yes please\n")
    with pytest.raises(MachdynInputError) as exc:
        load_model(tmp_path / "bad.yaml")
    assert "compressive_only" in str(exc.value) and "bad.yaml" in str(exc.value)


def test_gap_contact_tension_limit_holds_the_pull_at_the_limit():
    """gap_contact with ``tension_limit`` T (an oil film that holds tension up to cavitation):
    on the separating mass the damper pulls at most T. Against an independent integration of
    the clipped Kelvin-Voigt law (solve_ivp, F = max(k d + c d', -T) while d > 0), the exit
    velocity; the force never pulls harder than T; T = 0 is compressive_only; the energy
    balance closes (the clipped power is dissipated)."""
    from scipy.integrate import solve_ivp
    m, k, v0, q = 0.1, 1.0e6, 1.0, 1e-4
    c = q * k
    tension = 30.0                                     # N, < the free pull c v0 ~ 100 N

    def model(params):
        p = {"side": -1.0, "clearance": 0.0, "stiffness": k, "damping_q": q, **params}
        return Model("gap_drop", (Dof("x", "translational", m, 1e-4, -v0),),
                     elements=(Element("seat", "gap_contact", "ground", "x", p),))

    def rhs(t, y):                                     # y = (d, d'), d = penetration = -x
        f_out = max(k * y[0] + c * y[1], -tension)     # on the mass, outwards (+x)
        return [y[1], -f_out / m]

    def leaves(t, y):
        return y[0]
    leaves.terminal, leaves.direction = True, -1
    # contact starts at x = 0 moving down at v0 (the FD run starts 0.1 mm above: free flight)
    ref = solve_ivp(rhs, (0.0, 1e-2), [0.0, v0], events=leaves, rtol=1e-11, atol=1e-14,
                    max_step=1e-6)
    v_exit = -ref.y_events[0][0][1]                    # upward velocity on leaving, m/s
    limited = simulate(model({"tension_limit": tension}), 1.6e-3, dt_s=1e-7)
    assert limited.coordinate("x", "velocity")[-1] == pytest.approx(v_exit, rel=2e-3)
    assert limited.force("seat").min() >= -tension * (1 + 1e-9)
    assert limited.force("seat").min() < -0.99 * tension     # it did pull, up to the limit
    v_after = limited.coordinate("x", "velocity")[-1]
    assert abs(limited.energy_residual()[-1]) < 1e-4 * 0.5 * m * v0 ** 2
    assert limited.energy["dissipated"][-1] == pytest.approx(0.5 * m * (v0 ** 2 - v_after ** 2),
                                                             rel=1e-3)
    # between the two ends: no pull (compressive_only) leaves fastest, the free damper slowest
    v_free = simulate(model({}), 1.6e-3, dt_s=1e-7).coordinate("x", "velocity")[-1]
    v_none = simulate(model({"compressive_only": True}), 1.6e-3, dt_s=1e-7).coordinate(
        "x", "velocity")[-1]
    assert v_free < v_after < v_none
    v_zero = simulate(model({"tension_limit": 0.0}), 1.6e-3, dt_s=1e-7).coordinate(
        "x", "velocity")[-1]
    assert v_zero == pytest.approx(v_none, rel=1e-12)


def test_gap_contact_tension_limit_from_a_file(tmp_path):
    base = ("model: g\ndofs:\n  - {id: x, mass: {value: 0.1, unit: kg}}\nelements:\n"
            "  - id: seat\n    type: gap_contact\n    between: [ground, x]\n    side: negative\n"
            "    stiffness: {value: 1.0e6, unit: N/m}\n")
    (tmp_path / "ok.yaml").write_text(base + "    tension_limit: {value: 0.03, unit: kN}\n")
    assert load_model(tmp_path / "ok.yaml").element("seat").params["tension_limit"] == \
        pytest.approx(30.0)
    for bad, what in (("    tension_limit: {value: -1, unit: N}\n", ">= 0"),
                      ("    tension_limit: {value: 1, unit: N}\n    compressive_only: true\n",
                       "exclude")):
        (tmp_path / "bad.yaml").write_text(base + bad)
        with pytest.raises(MachdynInputError) as exc:
            load_model(tmp_path / "bad.yaml")
        assert what in str(exc.value) and "tension_limit" in str(exc.value)
