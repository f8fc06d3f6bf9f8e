"""Eq. (2) of Dalpiaz & Maggiore 1992 (reduction to the upper lever extremity) and the
natural frequencies the reduced Table 1 values give.

References: energy equivalence (1/2 k' z^2 = 1/2 k x^2 with x = z i), an independent
static model of the compliant lever (rigid bar with a compliant pivot and arms, solved as
a 2x2 linear system), and Table 1's own numbers (fn1 135-145, fn2 921-1271,
fn3 1693-1700 Hz).
"""
from pathlib import Path

import numpy as np
import pytest
from scipy.linalg import eigh

from machdyn.errors import MachdynInputError
from machdyn.models.reduction import (lever_series_damping, lever_series_stiffness,
                                      reduce_dalpiaz1992, reduce_lower_coordinate,
                                      reduce_lower_damping, reduce_lower_mass,
                                      reduce_lower_stiffness)
from machdyn.params import load_table

ROOT = Path(__file__).resolve().parents[1]
TABLE1 = ROOT / "params" / "dalpiaz1992_table1.yaml"
ADJUST = ROOT / "params" / "dalpiaz1992_model_adjustments.yaml"


def test_energy_equivalence_of_the_lower_arm_reduction():
    rng = np.random.default_rng(11)
    for _ in range(20):
        i = rng.uniform(0.3, 2.5)
        k, m, c = rng.uniform(1e5, 1e8), rng.uniform(0.1, 5), rng.uniform(1, 1e4)
        z, zdot = rng.uniform(-1e-3, 1e-3), rng.uniform(-2, 2)
        x, xdot = reduce_lower_coordinate(z, i), reduce_lower_coordinate(zdot, i)
        # a rigid lever turns by z/R1 = x/R2 -> x = z i exactly
        assert x == pytest.approx(z * i, rel=1e-15)
        # potential, kinetic energy and dissipated power are invariant (round-off only)
        assert 0.5 * reduce_lower_stiffness(k, i) * x ** 2 == pytest.approx(0.5 * k * z ** 2,
                                                                            rel=1e-13)
        assert 0.5 * reduce_lower_mass(m, i) * xdot ** 2 == pytest.approx(0.5 * m * zdot ** 2,
                                                                          rel=1e-13)
        assert reduce_lower_damping(c, i) * xdot ** 2 == pytest.approx(c * zdot ** 2, rel=1e-13)


def _lever_static_compliance(k_lower, k_pin, k_upper, R1, R2):
    """Upper-end deflection per unit force of a rigid lever with compliant parts.

    DOFs: pivot translation p, rotation theta (small). Lower end (held through k_lower)
    moves R1 theta - p along z; upper end moves p + R2 theta. Minimising
    U = k_pin p^2/2 + k_lower (R1 theta - p)^2/2 - F (p + R2 theta) gives K w = f.
    """
    K = np.array([[k_pin + k_lower, -k_lower * R1],
                  [-k_lower * R1, k_lower * R1 ** 2]])
    f = np.array([1.0, R2])
    p, th = np.linalg.solve(K, f)
    return p + R2 * th + 1.0 / k_upper


def test_lever_series_formula_equals_an_independent_static_model():
    # the (1 + i)^2 pin term and the i^2 lower-arm term of Eq. (2) come out of statics
    rng = np.random.default_rng(5)
    for _ in range(20):
        R1, R2 = rng.uniform(0.05, 0.4, 2)
        k_l, k_p, k_u = rng.uniform(1e6, 2e8, 3)
        ref = 1.0 / _lever_static_compliance(k_l, k_p, k_u, R1, R2)
        assert lever_series_stiffness(k_l, k_p, k_u, R2 / R1) == pytest.approx(ref, rel=1e-10)
    # limits: a rigid pin and lower arm leave the upper part only
    assert lever_series_stiffness(1e30, 1e30, 3.2e6, 0.85) == pytest.approx(3.2e6, rel=1e-12)


def test_proportional_damping_survives_the_series_reduction():
    # c = q k for every element -> c2 = q k2 exactly (paper: c_j = q k_j)
    q = 5.8e-5
    ks = (37.8e6, 110e6, 3.2e6)
    c2 = lever_series_damping(*(q * k for k in ks), 0.85)
    assert c2 == pytest.approx(q * lever_series_stiffness(*ks, 0.85), rel=1e-13)


def test_reduced_table1_numbers():
    red = reduce_dalpiaz1992(load_table(TABLE1))
    # hand values from Table 1 with i = 0.85, i^2 = 0.7225, (1 + i)^2 = 3.4225:
    # k1 = 50/0.7225 = 69.204 MN/m; 1/k2 = 0.7225/37.8 + 3.4225/110 + 1/3.2 = 0.36272
    # -> k2 = 2.7569 MN/m; m1 = 0.501/0.7225 = 0.69343 kg; g1 = 25.5 / 106.25 um
    assert red["k1"] == pytest.approx(69.204e6, rel=1e-4)
    assert red["k2"] == pytest.approx(2.7569e6, rel=1e-4)
    assert red["m1"] == pytest.approx(0.69343, rel=1e-4)
    assert red["g1_normal"] == pytest.approx(25.5e-6, rel=1e-12)
    assert red["g1_increased"] == pytest.approx(106.25e-6, rel=1e-12)
    assert red["c1"] == pytest.approx(5.8e-5 * red["k1"], rel=1e-14)
    # as a model file's derive: every table passed in order, later symbols replace earlier
    red2 = reduce_dalpiaz1992(load_table(TABLE1), {"k1p": 65e6})
    assert red2["k1"] == pytest.approx(65e6 / 0.7225, rel=1e-12)
    assert red2["k2"] == red["k2"]


def test_bad_ratio_and_stiffness_are_input_errors():
    with pytest.raises(MachdynInputError) as exc:
        reduce_lower_stiffness(50e6, 0.0)
    assert exc.value.field == "i" and "R2/R1" in str(exc.value)
    with pytest.raises(MachdynInputError) as exc:
        lever_series_stiffness(37.8e6, -1.0, 3.2e6, 0.85)
    assert exc.value.field == "k2pp"
    with pytest.raises(MachdynInputError) as exc:
        reduce_dalpiaz1992({"i": 0.85})
    assert "missing Table 1 symbols" in str(exc.value)


def _frequencies(red, m2, m3, T, k3):
    k1, k2 = red["k1"], red["k2"]
    K = np.array([[k1 + k2, -k2, 0.0], [-k2, k2 + T * T * k3, -T * k3], [0.0, -T * k3, k3]])
    return np.sqrt(eigh(K, np.diag([red["m1"], m2, m3]), eigvals_only=True)) / (2 * np.pi)


def test_model_values_reproduce_table1_natural_frequencies_within_10_percent():
    # Eq. (3) linearised (gaps closed, no friction, Hertz rigid as Table 1's '*'),
    # T(x2) and k3(x2) from the reconstruction tables; Table 1 gives the fn ranges.
    t1, adj = load_table(TABLE1), load_table(ADJUST)
    red = reduce_dalpiaz1992(t1)
    F = np.array([_frequencies(red, t1["m2"], t1["m3"], T, k3)
                  for T, k3 in zip(adj["T_of_x2"].y, adj["k3_of_x2"].y)])
    for j, sym in enumerate(("fn1", "fn2", "fn3")):
        lo, hi = t1[sym]
        # 10 %: the acceptance; the reconstruction is at 5 % (see the file notes)
        assert F[:, j].min() == pytest.approx(lo, rel=0.10), sym
        assert F[:, j].max() == pytest.approx(hi, rel=0.10), sym
    # the documented numbers (params notes / docs): fn1 139.4-151.4, fn2 967-1321,
    # fn3 1627-1632 Hz (to 0.5 Hz / 1 Hz: printed rounding)
    assert F[:, 0].min() == pytest.approx(139.4, abs=0.1)
    assert F[:, 0].max() == pytest.approx(151.4, abs=0.1)
    assert F[:, 1].min() == pytest.approx(967, abs=1)
    assert F[:, 2].max() == pytest.approx(1632, abs=1)


def test_literal_T_1616_cannot_give_table1_fn1_even_with_30_percent_adjustments():
    # why T_max was re-read: at T = 1.616 stiffen every lever-side element by 30 % and
    # take the stiffest k3 (11.1 MN/m x 1.3); fn1 is still below 135 x 0.9 = 121.5 Hz
    t1 = load_table(TABLE1)
    red = reduce_dalpiaz1992({**dict(t1), "k1p": 1.3 * t1["k1p"], "k2p": 1.3 * t1["k2p"],
                              "k2pp": 1.3 * t1["k2pp"], "k2ppp": 1.3 * t1["k2ppp"]})
    fn1 = _frequencies(red, t1["m2"], t1["m3"], 1.616, 1.3 * 11.1e6)[0]
    assert fn1 < 121.5
    assert fn1 == pytest.approx(116.5, abs=1.0)
