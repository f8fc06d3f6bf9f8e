"""The 12-dof model of Rivola, Carlini & Dalpiaz (c. 2002): driveline + camshaft + valve train.

``params/models/rivola2002_12dof.yaml`` on the shared element library. References: the
stiffness and mass matrices assembled by hand from Table 1 (modes, with the cam couplings
linearised at a cam angle), the rigid-camshaft valve-train model at low speed, the energy
balance, solve_ivp on a short window, and the speed target of issue 11.
"""
from __future__ import annotations

import numpy as np
import pytest
from scipy import linalg

from machdyn.models import load_model, modal_analysis, simulate
from machdyn.paths import resolve
from machdyn.studies import (rivola2002_12dof, rivola2002_12dof_at_speed,
                             rivola2002_cam_pair, rivola2002_valvetrain_at_speed)
from _rivola2002_fixtures import table1, values  # noqa: F401 (pytest fixtures)

MODEL = "params/models/rivola2002_12dof.yaml"
ORDER = ("phi1", "phi2", "phi3", "theta1", "theta2", "theta3", "x7", "x8", "x4", "x6", "x1",
         "x5")


@pytest.fixture(scope="module")
def model():
    return load_model(resolve(MODEL))


def _hand_matrices(t, v, theta_deg):
    """K, M of the 12 dofs, every joint closed, Hertz rigid, lift 0 for the rocker tables,
    the cam contacts linearised at the cam angle (tau of the lift law)."""
    idx = {d: i for i, d in enumerate(ORDER)}
    K = np.zeros((12, 12))

    def link(k, **coef):                          # energy 1/2 k (sum c_i q_i)^2
        vec = np.zeros(12)
        for d, c in coef.items():
            vec[idx[d]] = c
        K[:] += k * np.outer(vec, vec)
    tau = float(rivola2002_cam_pair().positive.evaluate(np.radians(theta_deg))[1])
    link(t["kb1"], phi1=1.0)
    link(t["ks1"], phi1=-1.0, phi2=1.0)
    link(t["ks2"], phi2=-1.0, phi3=1.0)
    link(t["kb2"], theta1=1.0, phi3=-t["tau2"])
    link(t["k1"], theta1=-1.0, theta2=1.0)
    link(t["k2"], theta2=-1.0, theta3=1.0)
    link(t["k7"], x7=1.0)
    link(t["k8"], x8=1.0)
    link(float(t["k4s_fem"].y[0]), x4=1.0, theta2=-tau, x7=-v["tau7"], x8=-v["tau8"])
    link(float(t["k4ps_fem"].y[0]), x1=1.0, x4=-1.0)
    link(float(t["k6ps_fem"].y[0]), x6=1.0, x1=-1.0)
    link(float(t["k6s_fem"].y[0]), x6=1.0, theta3=-tau, x7=-v["tau7p"], x8=-v["tau8p"])
    link(t["k5"], x5=1.0, x1=-1.0)
    link(t["k5p"], x5=1.0)
    link(t["k6pp"], x6=1.0)
    M = np.diag([t[s] for s in ("Js1", "Js2", "Js3", "J1", "J2", "J3", "m7", "m8", "m4", "m6",
                                "m1", "m5")])
    return K, M


@pytest.mark.parametrize("theta_deg", [0.0, 150.0, 240.0])
def test_modes_equal_the_hand_assembled_matrices(model, table1, values, theta_deg):
    # at 0 deg (dwell) tau = 0: the torsional chain decouples from the valve train; at 150
    # and 240 deg the cam couplings tie the discs to the rockers through tau(theta)
    K, M = _hand_matrices(table1, values, theta_deg)
    f_hand = np.sort(np.sqrt(np.clip(linalg.eigh(K, M, eigvals_only=True), 0, None))
                     / (2 * np.pi))
    th = np.radians(theta_deg)
    at = {d: 0.0 for d in ORDER} | {"theta2": th, "theta3": th}
    res = modal_analysis(model, at=at)
    np.testing.assert_allclose(np.sort(res.frequencies_hz), f_hand, rtol=1e-8)
    if theta_deg == 0.0:
        # the driveline modes of Table 1's readings (tests/test_rivola2002_params.py):
        # flywheel ~40 Hz, camshaft on the belt ~423 Hz
        assert f_hand[0] == pytest.approx(40.1, rel=0.02)
        assert np.any(np.abs(f_hand - 423.0) < 10.0)


def test_low_speed_valve_motion_is_the_rigid_camshaft_less_the_driveline_windup(table1,
                                                                              values):
    # at 250 rpm everything is quasi-static (the 40 Hz flywheel mode is 10x the cam
    # frequency): the head follows the rigid-camshaft valve train, lowered by the compliance
    # between the motor and the cam contact under the joint-4 force F4 (spring + inertia):
    # the cam disc lags by tau F4 C (C: belts, intermediate shaft, camshaft k1 in series on the
    # camshaft axis) and the camshaft bends by tau7 F4 / k7 -- statics by hand, first order
    # (neglected: the negative cam's bending load near the ramps, ~0.5 um; so 1 um of the
    # ~8 um wind-up)
    rpm = 250.0
    period = 60.0 / rpm
    r12 = simulate(rivola2002_12dof(rpm, second_mechanism=False), 1.1 * period,
                   output_rate_hz=20000)
    vt = rivola2002_valvetrain_at_speed(load_model(resolve(
        "params/models/rivola2002_valvetrain.yaml")), rpm)
    rvt = simulate(vt, 1.1 * period, output_rate_hz=20000)
    n = min(r12.time_s.size, rvt.time_s.size)
    sel = slice(n // 10, n - 10)
    t = r12.time_s[sel]
    x12, xvt = r12.coordinate("x5")[sel], rvt.coordinate("x5")[sel]
    f4 = r12.force("joint4")[sel]
    tau = rivola2002_cam_pair().positive.evaluate(rpm * np.pi / 30 * t)[1]
    t1 = table1
    compliance = (1 / t1["kb2"] + t1["tau2"] ** 2 * (1 / t1["kb1"] + 1 / t1["ks1"] + 1 / t1["ks2"])
                  + 1 / t1["k1"])
    windup = f4 * (tau ** 2 * compliance + values["tau7"] ** 2 / t1["k7"])
    assert np.max(xvt) > 10e-3                                        # the valve opened
    assert np.max(windup) > 5e-6                                      # and it matters
    assert np.max(np.abs((x12 - xvt) + windup)) < 1.0e-6
    # the pulley speed moves only by the rate of the wind-up (<= 6e-4 rad over ~20 deg)
    w_pulley = r12.coordinate("theta1", "velocity")[sel]
    assert np.max(np.abs(w_pulley / (rpm * np.pi / 30) - 1)) < 5e-3


def test_energy_balance_over_a_revolution_with_both_valves():
    m = rivola2002_12dof(6500.0)
    r = simulate(m, 60.0 / 6500.0, output_rate_hz=100000)
    w_in = np.max(np.abs(r.energy["input_work"]))
    moved = np.max(np.abs(r.energy["kinetic"] - r.energy["kinetic"][0]))
    assert moved > 0.1
    assert np.max(np.abs(r.energy_residual())) < 0.01 * max(w_in, moved)
    # the copy moves exactly with the first valve (same discs, same state)
    np.testing.assert_allclose(r.coordinate("x5_b"), r.coordinate("x5"), atol=1e-12)


def test_second_mechanism_doubles_the_cam_disc_torque():
    # the driving torque of the camshaft (belt 2) against the cam discs: with the copy the
    # torque through camshaft1 doubles (rigid discs at low speed, quasi-static)
    rpm = 1000.0
    period = 60.0 / rpm
    one = simulate(rivola2002_12dof(rpm, second_mechanism=False), period, output_rate_hz=20000)
    two = simulate(rivola2002_12dof(rpm, second_mechanism=True), period, output_rate_hz=20000)
    f1, f2 = one.force("camshaft1"), two.force("camshaft1")
    n = min(f1.size, f2.size)
    sel = slice(n // 10, n - 10)
    ratio = np.ptp(f2[sel]) / np.ptp(f1[sel])
    assert ratio == pytest.approx(2.0, rel=0.05)


def test_fd_matches_solve_ivp_on_a_short_window():
    m = rivola2002_12dof(6500.0, second_mechanism=False)
    period = 60.0 / 6500.0
    t0 = (1.0 + 118.0 / 360.0) * period
    warm = simulate(m, t0 + 1e-4, output_rate_hz=100000, state_times_s=[t0])
    state = warm.info["states"][0]
    t1 = t0 + 14.0 / 360.0 * period
    fd = simulate(m, t1, output_rate_hz=400000, initial_state=state, dt_s=0.25e-6)
    ref = simulate(m, t1, output_rate_hz=400000, initial_state=state, method="reference",
                   rtol=1e-8)
    t = fd.time_s[10:-10]
    for cid, what, tol in (("x5", "acceleration", 0.03), ("x5", "velocity", 3e-3),
                           ("theta2", "velocity", 1e-4)):
        a = np.interp(t, fd.time_s, fd.coordinate(cid, what))
        b = np.interp(t, ref.time_s, ref.coordinate(cid, what))
        assert np.max(np.abs(a - b)) < tol * np.max(np.abs(b)), (cid, what)


def test_closure_at_6500_rpm_is_periodic_and_on_time():
    # issue 11 / valve3: 5 revolutions at 6500 rpm (both valves), revolutions 3 and 4.
    # The positive rocker picks the valve up on the return at ~255 deg (row 5c reading B:
    # '55' = 255), the head seats at ~275 deg (row 5a: 'about 75' = 275; tolerance of the
    # Fig. 7 row, 5 deg) at a moderate speed, and the run is periodic from revolution 3 on.
    # Before the asymmetric return of valve3 (u1r = 0.30): pick-up 262, seat 264.4 deg at
    # 8.0 m/s -> this test fails (checked).
    period = 60.0 / 6500.0
    r = simulate(rivola2002_12dof(6500.0), 5 * period, output_rate_hz=200000)
    t = r.time_s
    seat_deg, x5_rev = [], []
    for k in (3, 4):
        sel = (t >= k * period) & (t < (k + 1) * period)
        ang = 360.0 * (t[sel] - k * period) / period
        x5 = r.coordinate("x5")[sel]
        v5 = r.coordinate("x5", "velocity")[sel]
        f4 = r.force("joint4")[sel]
        closed = r.state("seat")[sel] != 0
        top = int(np.argmax(x5))
        i0 = top + int(np.flatnonzero(closed[top:])[0])
        seat_deg.append(ang[i0])
        x5_rev.append(x5)
        # pick-up: where the joint-4 force rises through 100 N on its way to the first 1 kN
        # after the nose (203 deg; a light touch at ~235 deg precedes it while the valve
        # crosses its band)
        i1 = int(np.flatnonzero((ang > 203) & (f4 > 1000.0))[0])
        i_on = int(np.flatnonzero(f4[:i1] <= 100.0)[-1]) + 1
        assert 250.0 < ang[i_on] < 260.0, ang[i_on]
        assert abs(ang[i0] - 275.0) <= 5.0, ang[i0]
        assert abs(v5[i0]) < 3.5, v5[i0]                  # was 8 m/s
        # the contact starts where the head reaches the seat (within one sample's travel)
        assert abs(x5[i0]) <= abs(v5[i0]) / 200000 + 1e-6
        dwell = (ang > 20) & (ang < 100)
        assert np.max(np.abs(f4[dwell])) < 1.0           # the dwell is quiet again
        assert r.force("seat")[sel].min() >= 0.0          # the dry seat never pulls (-0.22 kN before)
    n = min(map(len, x5_rev))
    assert abs(seat_deg[0] - seat_deg[1]) < 0.2
    assert np.max(np.abs(x5_rev[0][:n] - x5_rev[1][:n])) < 20e-6   # 6 um measured
