"""adams-gear gear-pair model: derived values against hand calculations.

Hand values: base radii m z cos(alpha) / 2 = 3 mm x 23 x cos 20 deg / 2 = 32.419 mm and
3 x 36 x cos 20 / 2 = 50.743 mm; base pitch pi m cos(alpha) = 8.856 mm; the IMPACT coefficient
1e7 N/mm^2.2 = 1e7 x 1000^2.2 N/m^2.2; the mesh factor has mean 1 and the ISO double/single
ratio 1.75; two bushings in parallel give 2 K, 2 C. omega2_statistics: for w = W + A sin, the
RMS is sqrt(W^2 + A^2 / 2) over whole periods.
"""
import math

import numpy as np
import pytest

from machdyn.errors import MachdynInputError
from machdyn.params import load_table
from machdyn.paths import resolve
from machdyn.studies.adams_gear import derive_gear_pair, omega2_statistics


@pytest.fixture(scope="module")
def derived():
    return derive_gear_pair(*[load_table(resolve(f"params/{f}")) for f in
                              ("adams_gear_geometry.yaml", "adams_gear_table1.yaml",
                               "adams_gear_model.yaml")])


def test_geometry_and_contact_values(derived):
    c20 = math.cos(math.radians(20))
    assert derived["rb1"] == pytest.approx(0.003 * 23 * c20 / 2, rel=1e-12)
    assert derived["rb2"] == pytest.approx(0.003 * 36 * c20 / 2, rel=1e-12)
    assert derived["neg_rb2"] == -derived["rb2"]
    assert derived["p_b"] == pytest.approx(math.pi * 0.003 * c20, rel=1e-12)
    assert derived["cos_aw"] == pytest.approx(c20) and derived["sin_aw"] == pytest.approx(math.sin(math.radians(20)))
    assert derived["k_impact"] == pytest.approx(1e7 * 1000 ** 2.2, rel=1e-12)
    assert derived["d_contact"] == pytest.approx(1e-6) and derived["cmax_contact"] == pytest.approx(1e4)
    assert derived["K_pair"] == pytest.approx(2e9) and derived["C_pair"] == pytest.approx(2e6)
    assert derived["c_load"] * 157.0 * 23 / 36 == pytest.approx(10.0, rel=1e-12)   # T_L at nominal speed
    kt = derived["k_impact_of_theta1"]
    assert np.allclose(kt.y, derived["k_impact"] * derived["mesh_factor_of_theta1"].y, rtol=1e-14)
    km = derived["k_mesh_of_theta1"]        # ISO 6336: c' = 12.75 N/(mm um), mean c' (0.75 eps + 0.25), b = 30 mm
    mean = np.trapezoid(km.y, km.x) / km.x[-1]
    assert mean == pytest.approx(12.75e9 * (0.75 * derived["eps_alpha"] + 0.25) * 0.03, rel=0.01)


def test_mesh_factor_periodic_mean_one(derived):
    f = derived["mesh_factor_of_theta1"]
    assert f.x[0] == 0 and f.x[-1] == pytest.approx(2 * math.pi / 23) and f.y[0] == f.y[-1]
    mean = np.trapezoid(f.y, f.x) / (f.x[-1] - f.x[0])
    assert mean == pytest.approx(1.0, rel=1e-9)
    assert f.y.max() / f.y.min() == pytest.approx(1.75, rel=1e-9)
    # double contact over eps - 1 of the cycle (nodes at the ramp centres' level split)
    xf = np.linspace(0, f.x[-1], 200001)
    frac_double = np.mean(np.interp(xf, f.x, f.y) > (f.y.max() + f.y.min()) / 2)
    assert frac_double == pytest.approx(derived["eps_alpha"] - 1, abs=0.01)


def test_omega2_statistics_known_answer():
    t = np.arange(0, 5.0, 1e-4)
    w = np.deg2rad(5750.0 + 300.0 * np.sin(2 * np.pi * 576 * t))
    s = omega2_statistics(t, w, 2.5)
    assert s["omega2_mean_deg_s"] == pytest.approx(5750.0, rel=1e-6)
    assert s["omega2_rms_deg_s"] == pytest.approx(math.sqrt(5750.0 ** 2 + 300.0 ** 2 / 2), rel=1e-6)
    assert s["omega2_std_deg_s"] == pytest.approx(300.0 / math.sqrt(2), rel=1e-4)
    with pytest.raises(MachdynInputError, match="t_stable"):
        omega2_statistics(t, w, 6.0)


def test_separation_limits_against_spur_gear_pair():
    """The centre-distance increase at eps = 1 against SpurGearPair's own contact ratio."""
    from machdyn.kinematics import SpurGearPair
    from machdyn.studies.adams_gear import separation_limits_m
    lim = separation_limits_m()
    assert lim["tips_apart"] == pytest.approx(0.0375 + 0.057 - 0.0885)        # r_a1 + r_a2 - a
    p = SpurGearPair(23, 36, 0.003, math.radians(20), centre_distance_m=0.0885 + lim["unit_contact_ratio"] - 1e-9)
    assert p.transverse_contact_ratio == pytest.approx(1.0, abs=1e-6)
    assert 2.0e-3 < lim["unit_contact_ratio"] < 2.2e-3
