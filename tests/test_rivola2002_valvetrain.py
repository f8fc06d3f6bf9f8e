"""The desmodromic valve train of Rivola et al. (c. 2002) on a rigid camshaft.

``params/models/rivola2002_valvetrain.yaml``: the four valve-train dofs of the 12-dof model
(rockers x4, x6, adjuster x1, head x5) driven by the prescribed conjugate cam lifts. Checked
against independent references: hand-assembled stiffness and mass matrices (modes), the
quasi-static limit at low speed (statics by hand), the energy balance, solve_ivp.
"""
from __future__ import annotations

import numpy as np
import pytest
from scipy import linalg

from machdyn.elements.hertz import palmgren_line_deflection
from machdyn.models import load_model, modal_analysis, simulate
from machdyn.paths import resolve
from machdyn.studies import (rivola2002_cam_pair,
                             rivola2002_valvetrain_at_speed)
from _rivola2002_fixtures import table1, values  # noqa: F401 (pytest fixtures)

MODEL = "params/models/rivola2002_valvetrain.yaml"


@pytest.fixture(scope="module")
def model():
    return load_model(resolve(MODEL))


def _k0(table1, sym):
    """FEM rocker stiffness at zero lift (the first tabulated position)."""
    return float(table1[sym].y[0])


def test_seated_modes_equal_the_hand_assembled_matrices(model, table1):
    # all joints closed, valve on the seat, Hertz rigid, lift 0: the chain
    # ground -k4*- x4 -k4'*- x1 -k5- x5 -k5'- ground, x1 -k6'*- x6 -k6*- ground, x6 -k6''- ground
    k4, k4p = _k0(table1, "k4s_fem"), _k0(table1, "k4ps_fem")
    k6, k6p = _k0(table1, "k6s_fem"), _k0(table1, "k6ps_fem")
    k5, k5p, k6pp = table1["k5"], table1["k5p"], table1["k6pp"]
    order = ["x4", "x6", "x1", "x5"]
    K = np.zeros((4, 4))

    def spring(i, j, k):
        K[i, i] += k
        if j is not None:
            K[j, j] += k
            K[i, j] -= k
            K[j, i] -= k
    spring(0, None, k4)
    spring(0, 2, k4p)
    spring(2, 1, k6p)
    spring(1, None, k6 + k6pp)
    spring(2, 3, k5)
    spring(3, None, k5p)
    M = np.diag([table1["m4"], table1["m6"], table1["m1"], table1["m5"]])
    f_hand = np.sqrt(linalg.eigh(K, M, eigvals_only=True)) / (2 * np.pi)
    res = modal_analysis(model, at={d: 0.0 for d in order})
    np.testing.assert_allclose(np.sort(res.frequencies_hz), np.sort(f_hand), rtol=1e-9)
    # and the physics the Table 1 readings were picked for: a seated-head mode ~11 kHz
    assert 9e3 < f_hand.max() < 14e3
    assert 1e3 < f_hand.min() < 3e3


def test_low_speed_follows_the_lift_law_less_play_and_static_deflection(table1, values, model):
    # 250 rpm: inertia forces ~ 1/700 of 6500 rpm. The k6'' spring keeps the positive rocker
    # on its cam over the whole event, so the head sits below the lift by the positive-side
    # play delta4 + delta4' and the quasi-static deflection of the positive chain (rocker
    # tables, Palmgren contacts) under the spring force plus the rigid-body inertia of the
    # four masses; the stem carries the head's inertia only -- statics by hand
    rpm = 250.0
    m = rivola2002_valvetrain_at_speed(model, rpm)
    period = 60.0 / rpm
    r = simulate(m, 1.2 * period, output_rate_hz=20000)
    t = r.time_s
    w = 2 * np.pi * rpm / 60.0
    lift, _tau, dtau = rivola2002_cam_pair().positive.evaluate(w * t)
    open_ = (lift > 0.5e-3) & (t > 0.1 * period)
    lift, acc = lift[open_], dtau[open_] * w * w
    x5, x6 = r.coordinate("x5")[open_], r.coordinate("x6")[open_]
    masses = table1["m4"] + table1["m6"] + table1["m1"] + table1["m5"]
    force = values["F6pp"] + table1["k6pp"] * x6 + masses * acc        # through joint 4
    force_tip = force - table1["m4"] * acc                             # through joint 4'
    k4 = np.interp(x5, table1["k4s_fem"].x, table1["k4s_fem"].y)
    k4p = np.interp(x5, table1["k4ps_fem"].x, table1["k4ps_fem"].y)
    i = abs(values["tau7"])
    d_cam = palmgren_line_deflection(force * i, values["hertz_length_cam"]) * i
    d_tip = palmgren_line_deflection(force_tip, values["hertz_length_adjuster_positive"])
    expected = (lift - table1["delta4"] - table1["delta4p"] - force / k4 - d_cam
                - force_tip / k4p - d_tip + table1["m5"] * acc / table1["k5"])
    err = x5 - expected
    assert np.max(np.abs(err)) < 0.2e-6, np.max(np.abs(err))       # 0.2 um of 11 mm
    assert np.all(r.state("joint4")[open_] != 0)                   # positive rocker on its cam
    assert np.all(r.state("joint6")[open_] == 0)                   # the negative cam idle


def test_energy_balance_over_a_revolution_at_6500_rpm(model):
    r = simulate(model, 60.0 / 6500.0, output_rate_hz=100000)
    w_in = np.max(np.abs(r.energy["input_work"]))
    assert w_in > 1.0                                               # the cams do work (J)
    assert np.max(np.abs(r.energy_residual())) < 0.01 * w_in


def test_fd_matches_solve_ivp_on_the_opening_ramp(model):
    # short window through the positive backlash take-up (the first impact of Fig. 8): the
    # FD kernel and solve_ivp from the same state of a settled FD run (dwell, 118 deg)
    period = 60.0 / 6500.0
    t0 = (1.0 + 118.0 / 360.0) * period
    warm = simulate(model, t0 + 1e-4, output_rate_hz=100000, state_times_s=[t0])
    state = warm.info["states"][0]
    t1 = t0 + 14.0 / 360.0 * period                                 # 118-132 deg
    # dt = dt_max / 11 (docs: ~1 % on an acceleration with contact kinks needs ~dt_max/5);
    # 400 kHz output so the FIR edges (10 samples) leave the closing inside
    fd = simulate(model, t1, output_rate_hz=400000, initial_state=state, dt_s=0.25e-6)
    ref = simulate(model, t1, output_rate_hz=400000, initial_state=state, method="reference",
                   rtol=1e-8)
    assert np.any(ref.state("joint4") != 0) and ref.state("joint4")[0] == 0   # closes inside
    t = fd.time_s[10:-10]

    def on(res, what):
        return np.interp(t, res.time_s, res.coordinate("x5", what))
    a_fd, a_ref = on(fd, "acceleration"), on(ref, "acceleration")
    scale = np.max(np.abs(a_ref))
    assert scale > 1e3                                              # the ramp take-up is in
    err = np.max(np.abs(a_fd - a_ref)) / scale
    assert err < 0.03, err
    v_fd, v_ref = on(fd, "velocity"), on(ref, "velocity")
    assert np.max(np.abs(v_fd - v_ref)) < 3e-3 * np.max(np.abs(v_ref))
    np.testing.assert_allclose(on(fd, "position"), on(ref, "position"), atol=0.1e-6)
