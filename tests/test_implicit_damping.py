"""Implicit (central-velocity) linear viscous damping in the FD step.

References: the exact solutions of the linear 1-dof (overdamped creep, base-excited
oscillator), the explicit scheme itself (same model, ``implicit_damping`` off) and the
solve_ivp reference on a 3-dof model with dampers to ground, between dofs and to an input.
"""
from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from machdyn.errors import MachdynInputError
from machdyn.models import load_model, simulate, stable_time_step
from machdyn.models.model import Dof, Element, Model
from machdyn.paths import resolve

DEMO = resolve("params/models/demo_implicit_damping_3dof.yaml")
OSC = resolve("params/models/demo_oscillator_1dof.yaml")


def one_dof(m, k, c, x0, implicit=True):
    """A mass on a spring-damper to ground, released from x0 at rest."""
    params = {"stiffness": k, "damping": c}
    if implicit:
        params["implicit_damping"] = True
    return Model(name="creep", dofs=(Dof("x1", "translational", m, x0, 0.0),),
                 elements=(Element("mount", "spring_damper", "ground", "x1", params),))


def overdamped_exact(t, m, k, c, x0, v0=0.0):
    """x(t) of m x'' + c x' + k x = 0 with c^2 > 4 m k (two real exponents)."""
    disc = np.sqrt(c * c - 4.0 * m * k)
    l2 = (-c - disc) / (2.0 * m)
    l1 = -2.0 * k / (c + disc)    # = (-c + disc)/(2m) without the cancellation (c^2 >> 4mk)
    b = (v0 - l1 * x0) / (l2 - l1)
    return (x0 - b) * np.exp(l1 * t) + b * np.exp(l2 * t)


def test_heavily_overdamped_mass_creeps_with_tau_c_over_k_at_the_stiffness_step():
    # c/m = 1e6 1/s, k/m = 1 1/s^2: the explicit damping rule would need dt < 0.25 m/c =
    # 2.5e-7 s; with the damper implicit the step is set by the stiffness alone (0.31 s)
    m, k, c, x0 = 1.0, 1.0, 1.0e6, 1.0e-3
    model = one_dof(m, k, c, x0)
    lim = stable_time_step(model)
    assert lim.dt_damping_s == np.inf
    assert lim.dt_max_s == pytest.approx(0.31 / np.sqrt(k / m), rel=1e-12)
    explicit = stable_time_step(one_dof(m, k, c, x0, implicit=False))
    assert explicit.dt_max_s == pytest.approx(0.25 * m / c, rel=1e-12)
    tau = c / k
    r = simulate(model, 2.0 * tau, output_rate_hz=1.0e-3)
    assert r.info["dt_s"] > 0.2   # ~1e6 x the explicit limit
    x = r.coordinate("x1")
    exact = overdamped_exact(r.time_s, m, k, c, x0)
    keep = slice(10, -10)          # away from the FIR edges of the output decimation
    # the creep: x(tau) = x0/e; the slow exponent is resolved with lambda dt = 2.5e-7
    # (measured 3.5e-7 x0, 8e-8 x0 at dt/2: second order)
    assert np.max(np.abs(x[keep] - exact[keep])) < 1e-6 * x0
    # velocity of the creep -k x / c (a Nyquist-rate parasitic is removed by the block mean)
    v = r.coordinate("x1", "velocity")
    assert np.max(np.abs(v[keep] - (-k / c) * exact[keep])) < 1e-4 * k / c * x0
    # energy: what the damper dissipated is what the spring lost (exact: 1/2 k (x0^2 - x^2))
    e = r.energy
    lost = 0.5 * k * (x0 ** 2 - exact ** 2)
    # (W_diss starts at 0 at t = 0; row 0 feels the FIR edge, so it is not subtracted)
    assert np.max(np.abs(e["dissipated"][keep] - lost[keep])) < 1e-4 * lost[-1]
    assert np.max(np.abs(r.energy_residual()[keep])) < 1e-4 * lost[-1]


def _base_excited(implicit, c=100.0):
    model = load_model(OSC).with_params("base_spring", damping=c)
    if implicit:
        model = model.with_params("base_spring", implicit_damping=True)
    return model


def test_implicit_damping_is_second_order_and_agrees_with_the_explicit_scheme():
    from tests.test_integrators import exact_base_excited
    # m = 1 kg, k = 1e4 N/m, c = 100 N s/m (zeta = 0.5), base 1 mm at 7.3 Hz: stable
    # explicitly, so both schemes run at the same dt
    imp, exp_ = _base_excited(True), _base_excited(False)
    dt0 = stable_time_step(exp_).dt_max_s
    err_i, diff = [], []
    for dt in (dt0 / 4, dt0 / 8, dt0 / 16):
        ri = simulate(imp, 1.0, dt_s=dt)
        re = simulate(exp_, 1.0, dt_s=dt)
        exact = exact_base_excited(ri.time_s, 1.0, 1e4, 100.0, 1e-3, 7.3)
        err_i.append(np.max(np.abs(ri.coordinate("x1") - exact)))
        diff.append(np.max(np.abs(ri.coordinate("x1") - re.coordinate("x1"))))
    order = np.log2(np.array(err_i[:-1]) / np.array(err_i[1:]))
    assert np.all(np.abs(order - 2.0) < 0.2), order
    order_diff = np.log2(np.array(diff[:-1]) / np.array(diff[1:]))
    assert np.all(np.abs(order_diff - 2.0) < 0.3), order_diff
    assert diff[-1] > 0.0          # they are different schemes


def test_three_dof_dampers_to_ground_between_dofs_and_to_an_input_match_solve_ivp():
    model = load_model(DEMO).with_params("x1", velocity=0.05)
    lim = stable_time_step(model)
    # the explicit damping rule would be ~60x tighter than the stiffness rule
    expl = dataclasses.replace(model, elements=tuple(
        e.__class__(e.id, e.type, e.a, e.b, {k: v for k, v in e.params.items()
                                            if k != "implicit_damping"})
        for e in model.elements))
    assert stable_time_step(expl).dt_damping_s < lim.dt_max_s / 10
    ref = simulate(model, 0.3, dt_s=1e-4, output_rate_hz=2000, method="reference", rtol=1e-11)
    r = simulate(model, 0.3, dt_s=1.25e-4, output_rate_hz=2000)
    n = min(len(r.time_s), len(ref.time_s))
    keep = slice(20, n - 10)
    for dof in ("x1", "x2", "x3"):
        a, b = r.coordinate(dof)[keep], ref.coordinate(dof)[keep]
        # measured 0.28 %, 0.22 %, 0.28 % of the peak-to-peak
        assert np.max(np.abs(a - b)) < 0.006 * np.ptp(b), dof
    # the damper forces: element force = spring + damper at the central velocity
    fa, fb = r.force("coupler")[keep], ref.force("coupler")[keep]
    assert np.max(np.abs(fa - fb)) < 0.02 * np.ptp(fb)
    # FD energy balance: measured 0.22 % of the dissipated energy, all of it in the first
    # step (the start from v1 = 0.05 m/s with c dt / m = 0.44); constant afterwards
    res = r.energy_residual()
    assert np.max(np.abs(res)) < 5e-3 * np.max(r.energy["dissipated"])
    assert np.ptp(res[5:]) < 1e-4 * np.max(r.energy["dissipated"])


@pytest.mark.parametrize("edit,field", [
    (lambda m: m.with_element(Element("bad", "spring_damper", "x1", "x2",
                                      {"stiffness": 1.0, "implicit_damping": True})),
     "damping"),
])
def test_implicit_damping_without_a_damping_is_refused(edit, field):
    with pytest.raises(MachdynInputError) as ei:
        edit(load_model(DEMO))
    assert field in ei.value.field


def test_implicit_damping_on_a_coupled_coordinate_or_a_friction_dof_is_refused(tmp_path):
    text = DEMO.read_text()
    bad = text.replace("""  - {id: explicit_link, type: spring_damper, between: [x2, x3],""",
                       """  - {id: stiction, type: coulomb_friction, between: [ground, x1], mu: 0.1,
     normal_force: {value: 10, unit: N}}
  - {id: explicit_link, type: spring_damper, between: [x2, x3],""")
    p = tmp_path / "bad.yaml"
    p.write_text(bad)
    with pytest.raises(MachdynInputError) as ei:
        load_model(p)
    assert "friction" in str(ei.value) and ei.value.field.endswith("implicit_damping")
    p.write_text(text.replace("implicit_damping: true}", "implicit_damping: 1}", 1))
    with pytest.raises(MachdynInputError) as ei:
        load_model(p)
    assert ei.value.field.endswith("implicit_damping")
