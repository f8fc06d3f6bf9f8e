"""adams-gear lumped spur pair (params/models/adams_gear_pair.yaml) against hand calculations.

Known answers, at the paper's 1500 rpm held constant (ConstantSpeedLaw edit of the input) and
the nominal stiff bushings (K = 1e6 N/mm, C = 1e3 N s/mm per bushing):
- mean output speed = 9000 deg/s x 23/36 = 5750 deg/s (the teeth cannot slip; with the
  paper's STEP end value 157 rad/s it would be 5747.08 deg/s);
- static equilibrium of the centres: the mean tooth force F = T / rb2 along the line of
  action (T = c_load omega2, the viscous load) deflects the bushings by F cos(aw) / 2K (Y) and
  F sin(aw) / 2K (Z), pinion and wheel in opposite directions (the separating force pushes
  the centres apart);
- the housing velocity of the output shaft carries the mesh frequency 23 x 25 = 575 Hz;
- the modal frequencies of the linearised pair are the roots of the secular equation of a
  rank-one mesh spring on diagonal bushings (hand derivation in the test), plus the two
  bushing modes perpendicular to the line of action at sqrt(2K/m).
"""
import math

import numpy as np
import pytest
from scipy.optimize import brentq

from machdyn.models import load_model, simulate
from machdyn.models.laws import ConstantSpeedLaw
from machdyn.paths import resolve
from machdyn.signal import amplitude_spectrum
from machdyn.studies.adams_gear import GEAR_PAIR_MODEL, pair_values

F_IN = 25.0
T_END, T0 = 0.16, 0.04


@pytest.fixture(scope="module")
def values():
    return pair_values()


@pytest.fixture(scope="module")
def model(values):
    m = load_model(resolve(GEAR_PAIR_MODEL))
    w1 = 2 * math.pi * F_IN
    m = m.with_input("theta1", ConstantSpeedLaw(w1))
    return m.with_params("theta2", velocity=w1 * values["rb1"] / values["rb2"])


@pytest.fixture(scope="module")
def run(model):
    r = simulate(model, T_END, output_rate_hz=25000.0)
    df = r.to_dataframe()
    sel = np.asarray(r.time_s) >= T0
    return r, df[sel]


def test_mean_output_speed_is_kinematic(run):
    _, df = run
    w2 = np.rad2deg(df["theta2.velocity"].to_numpy())
    assert w2.mean() == pytest.approx(9000.0 * 23 / 36, rel=2e-5)


def test_static_deflection_of_the_centres(run, values):
    _, df = run
    K2 = values["K_pair"]
    T = values["c_load"] * df["theta2.velocity"].mean()
    F = T / values["rb2"]
    assert df["delta.position"].mean() > 0       # drive flank penetrated
    for dof, sign, proj in (("y2", 1, "cos_aw"), ("z2", 1, "sin_aw"), ("y1", -1, "cos_aw"), ("z1", -1, "sin_aw")):
        assert df[f"{dof}.position"].mean() == pytest.approx(sign * F * values[proj] / K2, rel=0.02), dof


def test_gmf_line_in_housing_velocity(run):
    _, df = run
    for ch in ("y2.velocity", "z2.velocity"):
        v = df[ch].to_numpy()
        sp = amplitude_spectrum(v - v.mean(), 25000.0)
        band = sp.freqs_hz < 1000.0
        f_peak = sp.freqs_hz[band][np.argmax(sp.amplitude[band])]
        assert f_peak == pytest.approx(575.0, abs=sp.freqs_hz[1]), ch
        floor = np.median(sp.amplitude[band])
        assert sp.amplitude[band].max() > 100 * floor, ch


def test_modal_frequencies_vs_secular_equation(model, values):
    from machdyn.models import modal_analysis
    res = modal_analysis(model, input_positions=[0.0])
    f_model = np.sort(np.asarray(res[0] if isinstance(res, tuple) else res.frequencies_hz))
    # hand: K = diag(2K, 2K, 0, 2K, 2K) + k g g^T, g = (cos, sin, -rb2, -cos, -sin); M diagonal.
    # det(D + k g g^T) = det(D) (1 + k sum g_i^2 / D_i): roots of
    # 1 + k [1/(2K - w^2 m1) + 1/(2K - w^2 m2) - rb2^2 / (w^2 J2)] = 0, plus sqrt(2K/m1), sqrt(2K/m2)
    from machdyn.models.modal import linearised_matrices
    from machdyn.models.model import CompiledModel
    M, K, _ = linearised_matrices(CompiledModel.from_model(model), None, [0.0])
    k_mesh = -K[0, 3] / values["cos_aw"] ** 2               # the mesh spring read off one entry
    K2, m1, m2, J2, rb2 = values["K_pair"], M[0, 0], M[3, 3], M[2, 2], values["rb2"]

    def secular(w):
        return 1 + k_mesh * (1 / (K2 - w * w * m1) + 1 / (K2 - w * w * m2) - rb2 ** 2 / (w * w * J2))

    poles = sorted([math.sqrt(K2 / m1), math.sqrt(K2 / m2)])
    brackets = [(1e-3, poles[0]), (poles[0], poles[1]), (poles[1], 1e7)]
    roots = [brentq(secular, a * (1 + 1e-9), b * (1 - 1e-9)) for a, b in brackets]
    f_hand = np.sort(np.array(roots + poles) / (2 * math.pi))
    assert f_model == pytest.approx(f_hand, rel=1e-6)


def test_fd_vs_reference_short_window(model):
    """The compiled FD kernel against solve_ivp (LSODA, same assembly) over 0.5 ms from the
    kinematic state (the stiff bushing damping makes the reference slow: ~30 s per ms)."""
    a = simulate(model, 5e-4, output_rate_hz=100000.0).to_dataframe()
    b = simulate(model, 5e-4, output_rate_hz=100000.0, method="reference").to_dataframe()
    n = min(len(a), len(b))
    for col in ("delta.position", "theta2.velocity", "z2.velocity"):
        x, y = a[col].to_numpy()[5:n - 5], b[col].to_numpy()[5:n - 5]
        assert np.max(np.abs(x - y)) <= 1e-3 * max(np.ptp(y), np.max(np.abs(y))), col
