"""The numbers of docs/reconstruction-adams-gear.md, "The static separation checked, and the
load the ADAMS model most plausibly had": the centre-distance increase F sin(aw) / K of the
bushings under the mesh force, against the contact-ratio limits of the reconstructed geometry.

References: the statics by hand (two bushings per shaft in parallel, both shafts move), the
simulated nominal Table 1 point (K = C = 1e3 in N/mm, N s/mm) for the 10 N m load, and the
geometry's own limits (``separation_limits_m``).
"""
from __future__ import annotations

import math

import pytest

from machdyn.kinematics import SpurGearPair
from machdyn.params import load_table
from machdyn.paths import resolve
from machdyn.studies.adams_gear import pair_values, separation_limits_m

OMEGA2_DEG_S = 5750.0


def _contact_ratio(da_m):
    g = load_table(resolve("params/adams_gear_geometry.yaml"))
    ref = SpurGearPair(int(g["z1"]), int(g["z2"]), g["m"], g["alpha"], g["ha_star"], g["hf_star"],
                       centre_distance_m=g["a"])
    rb1, rb2 = ref.base_radius_m
    ra1, ra2 = ref.tip_radius_m
    a = g["a"] + da_m
    aw = math.acos((rb1 + rb2) / a)
    return (math.sqrt(ra1 ** 2 - rb1 ** 2) + math.sqrt(ra2 ** 2 - rb2 ** 2) - a * math.sin(aw)) \
        / ref.base_pitch_m


def _separation_m(torque_n_m, K_n_per_m):
    v = pair_values()
    return torque_n_m / v["rb2"] * v["sin_aw"] / K_n_per_m


def test_nominal_load_separates_the_centres_by_67_um_at_the_softest_bushing():
    v = pair_values()
    assert v["rb2"] == pytest.approx(0.0507434, rel=1e-5)
    assert 10.0 / v["rb2"] == pytest.approx(197.1, abs=0.05)
    assert _separation_m(10.0, 1e6) == pytest.approx(67.4e-6, abs=0.05e-6)
    lim = separation_limits_m()
    assert lim["unit_contact_ratio"] == pytest.approx(2.102e-3, abs=1e-6)
    assert lim["tips_apart"] == pytest.approx(6.0e-3, abs=1e-9)
    assert _contact_ratio(lim["unit_contact_ratio"]) == pytest.approx(1.0, abs=1e-9)
    assert _contact_ratio(_separation_m(10.0, 1e6)) == pytest.approx(1.620, abs=5e-4)


def test_load_bracket_that_gives_table1_shape():
    v = pair_values()
    lim = separation_limits_m()
    # the torque at which K = 1e4 N/mm puts the centres at eps = 1 and at the tips-apart limit
    lo = lim["unit_contact_ratio"] * 1e7 * v["rb2"] / v["sin_aw"]
    hi = lim["tips_apart"] * 1e7 * v["rb2"] / v["sin_aw"]
    assert lo == pytest.approx(3119, abs=1) and hi == pytest.approx(8902, abs=1)


def test_bushing_brake_of_1e3_n_mm_s_per_deg_gives_the_three_regimes():
    c_t = 1e3 * 1e-3 * 180.0 / math.pi                   # N mm s/deg -> N m s/rad
    torque = c_t * math.radians(OMEGA2_DEG_S)
    assert torque == pytest.approx(5750.0, rel=1e-12)      # = 1e3 N mm s/deg x 5750 deg/s
    lim = separation_limits_m()
    da = {K: _separation_m(torque, K * 1e3) for K in (1e3, 1e4, 1e5, 1e6)}   # K in N/mm
    assert da[1e3] == pytest.approx(38.76e-3, abs=0.01e-3) and da[1e3] > lim["tips_apart"]
    assert lim["unit_contact_ratio"] < da[1e4] < lim["tips_apart"]
    assert _contact_ratio(da[1e4]) == pytest.approx(0.519, abs=1e-3)
    assert _contact_ratio(da[1e5]) == pytest.approx(1.516, abs=1e-3)
    assert _contact_ratio(da[1e6]) == pytest.approx(1.629, abs=1e-3)
    # Table 2, trial 17 (K 1e3 N/mm, C 1e5 N s/mm): the creep after 4 s under load stays in mesh
    da17 = da[1e3] * (1.0 - math.exp(-4.0 / (1e8 / 1e6)))
    assert da17 == pytest.approx(1.52e-3, abs=0.01e-3) and da17 < lim["unit_contact_ratio"]
