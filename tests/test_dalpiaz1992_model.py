"""Paper 1's reduced 3-dof model (Dalpiaz & Maggiore 1992, Eqs. (1)-(3), Table 1)."""
from pathlib import Path

import numpy as np
import pytest

from machdyn.models import (load_model, natural_frequencies_over_stroke, simulate,
                            stable_time_step)
from machdyn.params import load_table

ROOT = Path(__file__).resolve().parents[1]
MODEL = ROOT / "params" / "models" / "dalpiaz1992_3dof.yaml"
TABLE = ROOT / "params" / "dalpiaz1992_table1.yaml"
REV_S = 60.0 / 500.0  # one cam revolution at 500 rpm [s]
FS_OUT = 20000.0      # output rate of the comparisons [Hz]
DT_AGREE = 1.0 / (FS_OUT * 8)  # 6.25 us = dt_max / 4.8


@pytest.fixture(scope="module")
def model():
    return load_model(MODEL)


@pytest.fixture(scope="module")
def pair(model):
    """FD and solve_ivp runs of 1.15 revolutions, same step grid and decimation."""
    fd = simulate(model, 1.15 * REV_S, dt_s=DT_AGREE, output_rate_hz=FS_OUT)
    ref = simulate(model, 1.15 * REV_S, dt_s=DT_AGREE, output_rate_hz=FS_OUT,
                   method="reference", rtol=1e-9)
    return fd, ref


def test_model_loads_reduced_values_of_eq2(model):
    tab = load_table(TABLE)
    i = tab["i"]
    # Eq. (2): m1 = m1'/i^2, k1 = k1'/i^2, g1 = g1' i (values of Table 1)
    assert model.dof("x1").mass == pytest.approx(tab["m1p"] / i ** 2, rel=1e-12)
    cam = model.element("cam_roller").params
    assert cam["stiffness"] == pytest.approx(tab["k1p"] / i ** 2, rel=1e-12)
    assert cam["clearance_total"] == pytest.approx(tab["g1p_normal"] * i, rel=1e-12)
    # 1/k2 = i^2/k2' + (1+i)^2/k2'' + 1/k2'''
    k2 = 1.0 / (i ** 2 / tab["k2p"] + (1 + i) ** 2 / tab["k2pp"] + 1 / tab["k2ppp"])
    assert model.element("lever").params["stiffness"] == pytest.approx(k2, rel=1e-12)
    assert {e.type for e in model.elements} == {"gap_contact", "spring_damper",
                                                "coulomb_friction"}


def test_linearised_natural_frequencies_over_stroke_match_table1(model):
    # Table 1: fn1 135-145, fn2 921-1271, fn3 1693-1700 Hz (gaps closed, no damping,
    # friction or Hertz compliance: Sec. 3.1). Each end of each range within 10 %.
    _, f = natural_frequencies_over_stroke(model, "x2", 41)
    table = {0: (135.0, 145.0), 1: (921.0, 1271.0), 2: (1693.0, 1700.0)}
    for j, (lo, hi) in table.items():
        assert f[:, j].min() == pytest.approx(lo, rel=0.10), (j, f[:, j].min())
        assert f[:, j].max() == pytest.approx(hi, rel=0.10), (j, f[:, j].max())


def test_stability_rule_uses_the_highest_frequency_over_the_stroke(model):
    # Omega_max = 2 pi x fn3 max (~1632 Hz) -> dt < 0.31/Omega_max ~ 30 us, the paper's rule
    lim = stable_time_step(model)
    _, f = natural_frequencies_over_stroke(model, "x2", 41)
    assert lim.omega_max_rad_s == pytest.approx(2 * np.pi * f[:, 2].max(), rel=0.005)
    assert lim.dt_stiffness_s == pytest.approx(0.31 / lim.omega_max_rad_s, rel=1e-12)


def test_fd_and_reference_agree_within_one_percent_over_a_revolution(pair):
    # max|d y3''| / max|y3''| < 1 % (issue 3) at a 20 kHz output through the same decimation
    # (point samples differ by the friction and contact-damper jumps, ~4 %, see
    # test_integrators); measured 0.45 % at dt = 6.25 us, 0.34 % at 3.1 us.
    fd, ref = pair
    rev = ref.time_s <= REV_S
    a_fd = fd.coordinate("y3", "acceleration")[rev]
    a_ref = ref.coordinate("y3", "acceleration")[rev]
    assert np.max(np.abs(a_fd - a_ref)) / np.max(np.abs(a_ref)) < 0.01
    # the acceleration pattern is the paper's order of magnitude (Figs 5-6: +-400 m/s^2)
    assert 200.0 < np.max(np.abs(a_ref)) < 800.0


def test_energy_balance_over_a_revolution(model, pair):
    # E(t) - E(0) = W_in - D + W_par. FD at the automatic step (0.8 x the paper's rule):
    # measured 0.06 % of the input work -> bound 1 %; reference (work as ODE states, rtol
    # 1e-9): bound 1e-5.
    fd = simulate(model, REV_S)
    scale = np.max(np.abs(fd.energy["input_work"]))
    assert np.max(np.abs(fd.energy_residual())) < 0.01 * scale
    _, ref = pair
    assert np.max(np.abs(ref.energy_residual())) < 1e-5 * np.max(np.abs(ref.energy["input_work"]))


def _final_stick_onset(r, t0, t1, level=1.0):
    """Index of the start of the stick phase that lasts to the end of [t0, t1]."""
    idx = np.flatnonzero((r.time_s > t0) & (r.time_s < t1))
    stuck = r.state("guide_friction")[idx] >= level
    if not stuck[-1]:
        return None, idx
    k = idx.size - 1
    while k > 0 and stuck[k - 1]:
        k -= 1
    return idx[k], idx


def test_member_sticks_through_the_dwell_at_the_largest_step(model, pair):
    # the cam dwells at the bottom from 330 deg to 60 deg of the next revolution. After the
    # return the member first rattles in the rod backlash g2 (rod forces ~100-250 N >> the
    # capacity mu N + Fls ~ 10-20 N: physical slip reversals, reproduced by the reference);
    # then it sticks and must stay stuck through the rest of the dwell: |v| < 1e-9 m/s
    # (rounding of stuck positions ~1e-15 m/s), no sign reversal -- at the largest step the
    # stability rules allow. The stick onset agrees with the event-driven reference within
    # 1 ms (the rattling phase lasts ~23 ms).
    lim = stable_time_step(model)
    r = simulate(model, 1.15 * REV_S, dt_s=lim.dt_max_s)
    t0, t1 = REV_S * 330 / 360, REV_S * (1 + 55 / 360)
    k, idx = _final_stick_onset(r, t0, t1)
    assert k is not None
    after = idx[idx > k]  # the flag at step k sticks the velocity from step k+1 on
    assert after.size > 0.1 * idx.size
    v = r.coordinate("y3", "velocity")
    eps = 1e-9
    assert np.max(np.abs(v[after])) < eps
    s = np.where(np.abs(v) < eps, 0.0, np.sign(v))
    assert np.sum(s[after][1:] * s[after][:-1] < 0) == 0
    assert np.max(np.abs(v)) > 1.0  # the member did move during the revolution
    _, ref = pair
    # (the decimated reference carries the stick flag as a block fraction: >= 0.99)
    k_ref, _ = _final_stick_onset(ref, t0, t1, level=0.99)
    assert k_ref is not None
    assert abs(ref.time_s[k_ref] - r.time_s[k]) < 1e-3
