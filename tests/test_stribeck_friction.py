"""Stribeck option of the coulomb_friction element (issue 13: a friction law outside the
diagnoser's fitted Coulomb family, for the out-of-sample suite's truths).

Reference values, independent of the integrators:
* a mass pushed by a constant force P over ground slides at the terminal speed v* with
  ``Fc (1 + (r - 1) exp(-(v*/v_s)^2)) + c_v v* = P`` (root of a scalar equation, brentq);
  P is chosen so that v* = 0.5, 1 and 2 v_s, where the Stribeck part matters;
* a push above the kinetic level but below the static level ``r Fc`` never breaks away
  (plain Coulomb friction would slide);
* the FD kernel and the reference path (solve_ivp with exact stick/slip switching) agree
  on a stick-slip oscillator with the Stribeck curve.
"""
from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.optimize import brentq

from machdyn.errors import MachdynInputError
from machdyn.models import load_model, simulate

MU, N0, FLS = 0.2, 20.0, 1.0          # kinetic level Fc = mu N + Fls = 5 N
FC = MU * N0 + FLS
R_STATIC, VS, CV = 2.0, 0.02, 400.0   # c_v > max Stribeck slope (0.86 Fc (r-1)/v_s = 214)


def _model(tmp_path, force_law: str, *, stribeck=True, spring=0.0, name="m"):
    st = (f"    stribeck: {{static_over_kinetic: {R_STATIC}, velocity: {{value: {VS * 1e3}, "
          f"unit: mm/s}}, viscous: {{value: {CV}, unit: N*s/m}}}}\n") if stribeck else ""
    spr = (f"  - {{id: k, type: spring_damper, between: [ground, x], "
           f"stiffness: {{value: {spring}, unit: N/m}}}}\n") if spring else ""
    text = f"""model: stribeck_test
description: one mass on ground with Stribeck friction, pushed by an external force
dofs:
  - {{id: x, kind: translational, mass: {{value: 1.0, unit: kg}}}}
elements:
  - id: slide
    type: coulomb_friction
    between: [ground, x]
    mu: {MU}
    normal_force: {{value: {N0}, unit: N}}
    seal_force: {{value: {FLS}, unit: N}}
{st}  - id: push
    type: external_force
    on: x
    law: {force_law}
{spr}"""
    f = tmp_path / f"{name}.yaml"
    f.write_text(text)
    return load_model(f)


def _curve(v):
    return FC * (1.0 + (R_STATIC - 1.0) * math.exp(-(v / VS) ** 2)) + CV * v


@pytest.mark.parametrize("v_star", [0.5 * VS, VS, 2.0 * VS])
def test_terminal_speed_on_the_stribeck_curve(tmp_path, v_star):
    push = _curve(v_star)                       # the force that gives v* (exact)
    assert push > R_STATIC * FC                 # breaks away from rest
    m = _model(tmp_path, f"{{law: constant, value: {{value: {push!r}, unit: N}}}}")
    # the root of the balance, solved independently of the line above
    root = brentq(lambda v: _curve(v) - push, 1e-6, 1.0)
    assert root == pytest.approx(v_star, rel=1e-9)
    for method, kw in (("fd", {}), ("reference", {"rtol": 1e-9})):
        res = simulate(m, 0.08, method=method, dt_s=1e-5, output_rate_hz=5000.0, **kw)
        v_end = res.coordinate("x", "velocity")[-20:]
        # time constant m / c_v = 2.5 ms: settled after 80 ms; 2e-4 of v* (without the
        # Stribeck term v* would be 10-25 % higher)
        np.testing.assert_allclose(v_end, v_star, rtol=2e-4,
                                   err_msg=method)


def test_push_between_kinetic_and_static_level_stays_stuck(tmp_path):
    push = 0.5 * (FC + R_STATIC * FC)           # 7.5 N: > Fc, < r Fc
    law = f"{{law: constant, value: {{value: {push}, unit: N}}}}"
    st = simulate(_model(tmp_path, law, name="a"), 0.05, dt_s=1e-5, output_rate_hz=2000.0)
    assert np.max(np.abs(st.coordinate("x", "position"))) < 1e-12
    co = simulate(_model(tmp_path, law, stribeck=False, name="b"), 0.05, dt_s=1e-5,
                  output_rate_hz=2000.0)
    # plain Coulomb (static = kinetic = Fc) slides: a = (P - Fc) / m = 2.5 m/s^2
    np.testing.assert_allclose(co.coordinate("x", "velocity")[-1], (push - FC) * co.time_s[-1],
                               rtol=1e-3)


def test_fd_and_reference_agree_on_stribeck_stick_slip(tmp_path):
    # a spring-held mass under a 5 Hz push of 14 N: sticks near the turning points,
    # breaks away at r Fc = 10 N and slides on the falling curve
    m = _model(tmp_path, "{law: harmonic, amplitude: {value: 14, unit: N}, "
                         "frequency: {value: 5, unit: Hz}}", spring=2000.0)
    fd = simulate(m, 0.4, dt_s=2e-6, output_rate_hz=2000.0)
    ref = simulate(m, 0.4, method="reference", dt_s=2e-6, output_rate_hz=2000.0, rtol=1e-9)
    x_fd, x_ref = fd.coordinate("x", "position"), ref.coordinate("x", "position")
    assert np.max(np.abs(x_ref)) > 1e-4                  # it moves (0.4 mm)
    stuck = np.mean(np.abs(ref.coordinate("x", "velocity")) < 1e-9)
    assert 0.05 < stuck < 0.9                            # and it sticks part of the time
    np.testing.assert_allclose(x_fd, x_ref, rtol=0, atol=1e-2 * np.max(np.abs(x_ref)))


@pytest.mark.parametrize("bad", ["static_over_kinetic: 0.5, velocity: {value: 1, unit: mm/s}",
                                 "static_over_kinetic: 1.5, velocity: {value: 0, unit: mm/s}",
                                 "static_over_kinetic: 1.5"])
def test_bad_stribeck_curve_is_refused(tmp_path, bad):
    f = tmp_path / "bad.yaml"
    f.write_text(f"""model: bad
dofs:
  - {{id: x, kind: translational, mass: {{value: 1.0, unit: kg}}}}
elements:
  - id: slide
    type: coulomb_friction
    between: [ground, x]
    mu: 0.2
    normal_force: {{value: 20, unit: N}}
    stribeck: {{{bad}}}
""")
    with pytest.raises(MachdynInputError, match="stribeck|Stribeck") as e:
        load_model(f)
    assert "stribeck" in str(e.value.field)
