"""Multi-coordinate couplings, periodic tables, rotating inputs (docs/model-format.md).

Reference values: closed forms (a lever's modal frequency, a constant-torque rotor, the
ADAMS STEP integral), an independent evaluation of periodic tables (numpy wrap + trapezoid),
and the solve_ivp reference path for the FD kernel.
"""
from __future__ import annotations

import textwrap

import numpy as np
import pytest

from machdyn.elements._tables import PERIODIC, build_tables, table_integral, table_lookup
from machdyn.errors import MachdynInputError
from machdyn.models import load_model, modal_analysis, simulate
from machdyn.models.laws import ConstantSpeedLaw, SpeedRampLaw
from machdyn.models.model import Coupling, CouplingTerm, Dof, Element, Input, Model
from machdyn.paths import resolve

DEMO = "params/models/demo_cam_rotating_2dof.yaml"


# ----------------------------------------------------------------------------- tables
def _periodic_table():
    x = np.linspace(0.0, 2 * np.pi, 5)
    y = np.array([1.0, 2.0, 1.0, 0.5, 1.0])   # mean != 0: every period adds its integral
    return x, y, build_tables([(x, y, PERIODIC)])


def test_periodic_table_wraps_and_integrates_whole_periods():
    x, y, tabs = _periodic_table()
    off, ln, tx, ty, tz, tm = tabs
    period = x[-1] - x[0]
    # independent: numpy wrap + interp, cumulative trapezoid on a grid holding every node
    n_per = 23
    grid = np.linspace(-3 * period, (n_per - 3) * period, 4 * 64 * n_per + 1)
    ref_T = np.interp(np.mod(grid, period), x, y)
    ref_Z = np.concatenate([[0.0], np.cumsum(0.5 * (ref_T[1:] + ref_T[:-1]) * np.diff(grid))])
    T = np.array([table_lookup.py_func(0, g, off, ln, tx, ty, tm)[0] for g in grid])
    Z = np.array([table_integral.py_func(0, g, off, ln, tx, ty, tz, tm) for g in grid])
    np.testing.assert_allclose(T, ref_T, rtol=0, atol=1e-12)
    # ref_Z starts at grid[0]: compare increments
    np.testing.assert_allclose(Z - Z[0], ref_Z, rtol=0, atol=1e-9 * n_per * period)
    # the compiled lookups agree with the interpreted ones
    g = 17.3 * period + 0.4
    assert table_integral(0, g, off, ln, tx, ty, tz, tm) == pytest.approx(
        table_integral.py_func(0, g, off, ln, tx, ty, tz, tm), rel=1e-15)


# ----------------------------------------------------------------------------- lever
def _lever(a=2.0, b=0.5, m1=1.0, m2=2.0, k=1.0e4, x10=1e-3):
    one = np.array([0.0, 1.0])
    cp = Coupling("y", "x1", one, np.array([a, a]),
                  extra_terms=(CouplingTerm("x2", one, np.array([b, b])),))
    return Model("lever", (Dof("x1", "translational", m1, x10), Dof("x2", "translational", m2)),
                 couplings=(cp,),
                 elements=(Element("k", "spring_damper", "ground", "y", {"stiffness": k}),))


def test_two_term_linear_coupling_is_a_lever():
    a, b, m1, m2, k = 2.0, 0.5, 1.0, 2.0, 1.0e4
    model = _lever(a, b, m1, m2, k)
    om = np.sqrt(k * (a * a / m1 + b * b / m2))   # y'' = -(d.M^-1.d) k y, d = (a, b)
    f = modal_analysis(model).frequencies_hz
    assert f[0] == pytest.approx(0.0, abs=1e-6)
    assert f[1] == pytest.approx(om / (2 * np.pi), rel=1e-12)
    r = simulate(model, 0.05, dt_s=2e-6)
    t = r.time_s
    y = r.coordinate("y")
    np.testing.assert_allclose(y, a * 1e-3 * np.cos(om * t), rtol=0, atol=2e-3 * a * 1e-3)
    # y = a x1 + b x2 and y'' = a x1'' + b x2'' sample by sample
    np.testing.assert_allclose(y, a * r.coordinate("x1") + b * r.coordinate("x2"), atol=1e-15)
    np.testing.assert_allclose(r.coordinate("y", "acceleration"),
                               a * r.coordinate("x1", "acceleration")
                               + b * r.coordinate("x2", "acceleration"), rtol=1e-12, atol=1e-9)
    # the force on y acts on both masters by virtual work: x2 moves only through b
    assert np.max(np.abs(r.coordinate("x2"))) > 0.1 * b / a * 1e-3
    res = r.energy_residual()
    e0 = 0.5 * k * (a * 1e-3) ** 2
    assert np.max(np.abs(res)) < 1e-4 * e0


# ----------------------------------------------------------------------------- cam kinematics
def test_periodic_cam_coupling_over_many_revolutions_matches_the_closed_form():
    h = 8e-3                                # lift L = h/2 (1 - cos theta)
    th = np.linspace(0.0, 2 * np.pi, 721)
    T = 0.5 * h * np.sin(th)
    T[-1] = T[0]
    om, th0 = 100.0, 0.3
    cp = Coupling("lift", "cam", th, T, periodic=True, reference=0.0)
    model = Model("cam", (Dof("x", "translational", 0.1),),
                  inputs=(Input("cam", "rotational", ConstantSpeedLaw(om, th0)),),
                  couplings=(cp,),
                  elements=(Element("k", "spring_damper", "lift", "x", {"stiffness": 1e4}),))
    t_end = 30 * 2 * np.pi / om              # 30 revolutions
    r = simulate(model, t_end, dt_s=1e-4)
    theta = th0 + om * r.time_s
    assert theta[-1] > 2 * np.pi * 29
    L = r.coordinate("lift")
    np.testing.assert_allclose(L, 0.5 * h * (1 - np.cos(theta)), rtol=0, atol=1e-5 * h)
    np.testing.assert_allclose(r.coordinate("lift", "velocity"),
                               0.5 * h * np.sin(theta) * om, rtol=0, atol=1e-5 * h * om)
    # y'' = T'(theta) om^2: the slope of the piecewise-linear T, within a node spacing
    np.testing.assert_allclose(r.coordinate("lift", "acceleration"),
                               0.5 * h * np.cos(theta) * om ** 2, rtol=0,
                               atol=(th[1] - th[0]) * 0.5 * h * om ** 2)
    # the reaction torque of the input is the virtual work of the force on the lift
    F_on_lift = -r.force("k")
    np.testing.assert_allclose(r.reaction("cam"),
                               -np.interp(np.mod(theta, 2 * np.pi), th, T) * F_on_lift,
                               rtol=1e-9, atol=1e-12)


# ----------------------------------------------------------------------------- demo model
def test_rotating_cam_demo_energy_balance_and_reference_agreement():
    model = load_model(resolve(DEMO))
    fd = simulate(model, 0.08, output_rate_hz=20000)
    res = fd.energy_residual()
    w_in = np.max(np.abs(fd.energy["input_work"]))
    assert w_in > 0.01
    assert np.max(np.abs(res)) < 1e-2 * w_in
    # the disc turns ~0.8 rev; the follower rides the cam
    assert fd.coordinate("theta")[-1] > 4.0
    assert np.ptp(fd.coordinate("x")) > 3e-3
    ref = simulate(model, 0.08, dt_s=fd.info["dt_s"], output_rate_hz=20000, method="reference")
    for cid, scale in (("x", np.ptp(fd.coordinate("x"))), ("theta", 1.0)):
        err = np.max(np.abs(fd.coordinate(cid)[20:-20] - ref.coordinate(cid)[20:-20]))
        assert err < 2e-3 * scale, (cid, err)
    # the frame is a master with ratio 1: its reaction is the follower force on the lift
    np.testing.assert_allclose(fd.reaction("frame"), fd.force("follower_contact"),
                               rtol=1e-9, atol=1e-9)


# ----------------------------------------------------------------------------- speed inputs
def test_speed_ramp_is_the_adams_step_and_its_exact_integral():
    law = SpeedRampLaw(0.0, 157.0, 0.0, 1.0)        # paper 3: STEP(time, 0, 0, 1, 157)
    t = np.array([0.0, 0.25, 0.5, 0.9, 1.0, 1.7])
    th, om, al = law.evaluate(t)
    tin = np.minimum(t, 1.0)
    np.testing.assert_allclose(th, np.where(t <= 1, 157 * (tin ** 3 - tin ** 4 / 2),
                                            157 * (t - 0.5)), rtol=1e-14, atol=1e-14)
    np.testing.assert_allclose(om, np.where(t <= 1, 157 * (3 * tin ** 2 - 2 * tin ** 3), 157),
                               rtol=1e-14)
    np.testing.assert_allclose(al, np.where(t < 1, 157 * (6 * tin - 6 * tin ** 2), 0.0),
                               atol=1e-12)
    # a ramp that starts later, from a non-zero speed, with a start angle
    law2 = SpeedRampLaw(10.0, 30.0, 0.2, 0.6, 1.0)
    tt = np.linspace(0, 1, 20001)
    th2, om2, _ = law2.evaluate(tt)
    num = 1.0 + np.concatenate([[0], np.cumsum(0.5 * (om2[1:] + om2[:-1]) * np.diff(tt))])
    np.testing.assert_allclose(th2, num, atol=1e-7)
    th3, om3, al3 = ConstantSpeedLaw(5.0, 0.5).evaluate(np.array([0.0, 2.0]))
    assert list(th3) == [0.5, 10.5] and list(om3) == [5.0, 5.0] and list(al3) == [0.0, 0.0]


def _write(tmp_path, text, name="m.yaml"):
    p = tmp_path / name
    p.write_text(textwrap.dedent(text))
    return p


ROTOR = """
model: rotor
dofs:
  - {id: th, kind: rotational, inertia: {value: 0.01, unit: kg*m^2}, velocity: {value: 2, unit: rad/s}}
inputs:
  - id: motor
    kind: rotational
    motion: {law: speed_ramp, speed_start: {value: 0, unit: rpm}, speed_end: {value: 1500, unit: rpm}, t_start: {value: 0, unit: s}, t_end: {value: 1, unit: s}}
elements:
  - id: load
    type: external_force
    on: th
    law: {law: constant, value: {value: 0.5, unit: N*m}}
"""


def test_constant_torque_on_a_rotor_and_speed_ramp_from_yaml(tmp_path):
    model = load_model(_write(tmp_path, ROTOR))
    law = model.inputs[0].law
    assert isinstance(law, SpeedRampLaw)
    assert law.speed_end_rad_s == pytest.approx(1500 * 2 * np.pi / 60)
    r = simulate(model, 1.0, dt_s=1e-3)
    t = r.time_s
    # constant acceleration: the central difference is exact
    np.testing.assert_allclose(r.coordinate("th"), 2 * t + 0.5 * 0.5 / 0.01 * t ** 2,
                               rtol=1e-10, atol=1e-12)
    np.testing.assert_allclose(r.coordinate("motor"), law.evaluate(t)[0], rtol=1e-12)


@pytest.mark.parametrize("edit, field", [
    # ends of a periodic table differ
    (("[0, 2.8284271, 4.0, 2.8284271, 0, -2.8284271, -4.0, -2.8284271, 0]",
      "[0, 2.8284271, 4.0, 2.8284271, 0, -2.8284271, -4.0, -2.8284271, 1]"),
     "couplings[0].terms[0].ratio.periodic"),
    # a term over an unknown master
    (("{master: frame, ratio: 1}", "{master: frame2, ratio: 1}"),
     "couplings[0].terms[1].master"),
    # a ratio of the wrong dimension (a lift per angle given in N/m)
    (("unit: mm/rad}", "unit: N/m}"), "couplings[0].terms[0].ratio.table.y"),
    # constant_speed drives an angle, not a length
    (("kind: translational\n    motion: {law: harmonic",
      "kind: translational\n    motion: {law: constant_speed, speed: {value: 1, unit: rad/s}}\n"
      "    notes: {law: harmonic"), "inputs[1].motion.law"),
])
def test_bad_coupling_inputs_name_the_field(tmp_path, edit, field):
    text = resolve(DEMO).read_text()
    assert edit[0] in text
    p = tmp_path / "bad.yaml"
    p.write_text(text.replace(edit[0], edit[1], 1))
    with pytest.raises(MachdynInputError) as exc:
        load_model(p)
    msg = str(exc.value)
    assert field in msg and "bad.yaml" in msg, msg


def test_bad_speed_ramp_and_periodic_stiffness_table(tmp_path):
    bad = ROTOR.replace("t_end: {value: 1, unit: s}", "t_end: {value: 0, unit: s}")
    with pytest.raises(MachdynInputError, match=r"inputs\[0\]\.motion\.t_end"):
        load_model(_write(tmp_path, bad))
    text = ROTOR + (
        "  - id: shaft\n"
        "    type: spring_damper\n"
        "    between: [motor, th]\n"
        "    stiffness:\n"
        "      over: th\n"
        "      periodic: true\n"
        "      table: {x: {values: [0, 180, 360], unit: deg}, "
        "y: {values: [10, 12, 11], unit: N*m/rad}}\n")
    with pytest.raises(MachdynInputError, match=r"elements\[1\]\.stiffness\.periodic"):
        load_model(_write(tmp_path, text, "k.yaml"))
    # equal ends: accepted, and the stiffness repeats every revolution
    ok = load_model(_write(tmp_path, text.replace("[10, 12, 11]", "[10, 12, 10]"), "ok.yaml"))
    assert ok.element("shaft").params["stiffness"].periodic
