"""Linearised modal analysis and the stability sweep against closed forms."""
from pathlib import Path

import numpy as np
import pytest
from scipy import linalg

from machdyn.models import (linearised_matrices, load_model, modal_analysis,
                            natural_frequencies_over_stroke, stable_time_step)

ROOT = Path(__file__).resolve().parents[1]
OSC = ROOT / "params" / "models" / "demo_oscillator_1dof.yaml"
GAP = ROOT / "params" / "models" / "demo_gap_friction_2dof.yaml"


def test_one_dof_frequency_and_rules():
    # sqrt(k/m)/(2 pi) with k = 1e4 N/m, m = 1 kg: 15.9155 Hz; rules 0.31/100 s, 0.25 m/c
    m = load_model(OSC)
    assert modal_analysis(m).frequencies_hz[0] == pytest.approx(100.0 / (2 * np.pi), rel=1e-12)
    lim = stable_time_step(m)
    assert lim.dt_stiffness_s == pytest.approx(0.31 / 100.0, rel=1e-12)
    assert lim.dt_damping_s == pytest.approx(0.25 * 1.0 / 5.0, rel=1e-12)


def test_two_dof_with_coupling_and_position_dependent_stiffness():
    # at x1 = 3 mm: T = 1.0 + (0.8-1.0)*3/6 = 0.9, k_rod = 4 + 2*(9/12) = 5.5 MN/m, contact
    # closed with the rib 40 MN/m (Hertz rigid). Hand-assembled K (virtual work, y2 = Y(x1)):
    # [[k_c + T^2 k_r, -T k_r], [-T k_r, k_r]]
    m = load_model(GAP)
    T, kr, kc = 0.9, 5.5e6, 40e6
    M_ref = np.diag([0.4, 1.5])
    K_ref = np.array([[kc + T * T * kr, -T * kr], [-T * kr, kr]])
    M, K, _ = linearised_matrices(m, {"x1": 3e-3, "x2": 0.0})
    np.testing.assert_allclose(K, K_ref, rtol=1e-12)
    np.testing.assert_allclose(M, M_ref)
    f_ref = np.sqrt(linalg.eigh(K_ref, M_ref, eigvals_only=True)) / (2 * np.pi)
    np.testing.assert_allclose(modal_analysis(m, {"x1": 3e-3}).frequencies_hz, f_ref, rtol=1e-10)
    x, f = natural_frequencies_over_stroke(m, "x1", 7)
    assert x[0] == pytest.approx(-6e-3) and x[-1] == pytest.approx(6e-3)
    assert np.all(np.diff(f[:, 0]) != 0)  # position dependence shows


def test_stability_uses_squeeze_maximum_when_it_dominates():
    # squeeze film at h_min: c' = 12 eta b (d/(4 h_min))^1.5; make it dominate the damping
    m = load_model(GAP).with_params("cam_contact", squeeze_film={
        "viscosity": 5.0, "length": 0.01, "diameter": 0.03, "min_film_thickness": 1e-6,
        "film_scale": 1.0, "damping_scale": 1.0})
    c_max = 12 * 5.0 * 0.01 * (0.03 / 4e-6) ** 1.5
    lim = stable_time_step(m)
    # the squeeze damper on x1 (0.4 kg) dominates: lambda_max(M^-1 C) ~= c/m1 = 9.74e5 1/s;
    # the rod damper q k_rod (<= 60 N s/m, T^2 ~ 1.4 on x1) adds <= 2e2 1/s (< 0.03 %)
    assert lim.damping_rate_max_1_s == pytest.approx(c_max / 0.4, rel=3e-4)
    assert lim.damping_rate_max_1_s >= c_max / 0.4
    assert lim.dt_max_s == pytest.approx(0.25 / lim.damping_rate_max_1_s, rel=1e-12)
