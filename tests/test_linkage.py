"""Lever - rod - translating member kinematics, k3(position), and the params tables.

References: loop closure and the rod as a two-force member (geometry, computed from the
pin coordinates independently of the closed-form T), finite differences of y2(x2),
Table 1 of Dalpiaz & Maggiore 1992 (T and k3 ranges), and the reconstruction tables in
params/dalpiaz1992_model_adjustments.yaml (must equal what the functions give).
"""
from pathlib import Path

import numpy as np
import pytest

from machdyn.errors import MachdynInputError
from machdyn.kinematics import (LeverRodSlider, OverhangStiffness, dalpiaz1992_k3_law,
                                dalpiaz1992_linkage, dalpiaz1992_linkage_table)
from machdyn.params import load_table

ROOT = Path(__file__).resolve().parents[1]


def _pins(link, x2):
    a = link.lever_angle(x2)
    P = np.stack([link.lever_radius_m * np.cos(a), link.lever_radius_m * np.sin(a)])
    ys = link._pin_height(a)
    S = np.stack([np.full_like(ys, link.axis_offset_m), ys])
    return P, S


@pytest.mark.parametrize("T_max", [1.016, 1.616])
def test_T_spans_the_table_range_and_is_dy2_dx2(T_max):
    link = dalpiaz1992_linkage(T_max)
    x = np.linspace(0.0, link.stroke_m, 401)
    T = link.T(x)
    # Table 1 (read as 1.016 / literal 1.616) -> 1.00: ends exact to round-off
    assert T[0] == pytest.approx(T_max, abs=1e-12)
    assert T[-1] == pytest.approx(1.0, abs=1e-12)
    assert np.all(np.diff(T) < 0)                    # monotone over the stroke
    # independent method: central difference of y2 (from pin coordinates) -> T;
    # h = 1e-6 m, error ~ h^2 y2''' ~ 1e-12 x 1e2 -> 1e-9
    h = 1e-6
    fd = (link.y2(x + h) - link.y2(x - h)) / (2 * h)
    np.testing.assert_allclose(fd, T, atol=1e-8)
    fdT = (link.T(x + h) - link.T(x - h)) / (2 * h)
    np.testing.assert_allclose(fdT, link.dT_dx2(x), atol=1e-5 * max(1, np.abs(fdT).max()))
    # y2 = integral of T dx2: trapezoid rule on 401 points, error bound
    # stroke dx^2 max|T''| / 12 (T'' from differences of the analytic dT/dx2), x2 safety
    dx = x[1] - x[0]
    integral = np.concatenate([[0], np.cumsum(0.5 * (T[1:] + T[:-1]) * dx)])
    t2 = np.abs(np.gradient(link.dT_dx2(x), dx)).max()
    bound = 2 * link.stroke_m * dx ** 2 * t2 / 12
    assert np.abs(link.y2(x) - integral).max() < bound


def test_loop_closure_and_two_force_member_normal_force():
    link = dalpiaz1992_linkage()
    x = np.linspace(-0.002, link.stroke_m + 0.002, 57)   # a little past both ends too
    P, S = _pins(link, x)
    # rod length preserved (loop closure) to round-off
    np.testing.assert_allclose(np.hypot(*(S - P)), link.rod_length_m, rtol=1e-13)
    # the rod carries force only along S-P; its transverse/axial ratio at the member pin
    # is (S_x - P_x)/(S_y - P_y), computed here from coordinates, not from the class
    ratio = (S[0] - P[0]) / (S[1] - P[1])
    F_axial = np.linspace(-800.0, 1200.0, x.size)         # either sign (push and pull)
    np.testing.assert_allclose(link.normal_force(x, F_axial), np.abs(F_axial * ratio),
                               rtol=1e-12)
    # rod angle at the bottom of the stroke: 13.7 deg for the T = 1.016 layout
    assert np.degrees(link.rod_angle(0.0)) == pytest.approx(13.70, abs=0.01)


def test_output_motion_chain_rule():
    # y2(x2(t)) for x2(t) = A sin(w t) + B: dy/dt = T v, d2y/dt2 = T a + T' v^2, checked by
    # finite differences in time (h = 1e-6 s, error ~ h^2 x 1e5 = 1e-7 m/s^2 level)
    link = dalpiaz1992_linkage(1.616)
    A, B, w = 0.03, 0.04, 2 * np.pi * 7.3
    t = np.linspace(0.0, 0.2, 131)
    x2 = lambda tt: A * np.sin(w * tt) + B
    v2 = A * w * np.cos(w * t)
    a2 = -A * w * w * np.sin(w * t)
    y, vy, ay = link.output_motion(x2(t), v2, a2)
    h = 1e-5
    yp, ym = link.y2(x2(t + h)), link.y2(x2(t - h))
    np.testing.assert_allclose((yp - ym) / (2 * h), vy, atol=1e-6)
    np.testing.assert_allclose((yp - 2 * y + ym) / h ** 2, ay, atol=1e-3 * np.abs(ay).max())


def test_fit_rejects_impossible_layouts():
    with pytest.raises(MachdynInputError) as exc:
        LeverRodSlider.fit(1.016, stroke_m=0.08, lever_radius_m=0.13, rod_length_m=0.08)
    assert exc.value.field == "rod_length_m" and "not monotone" in str(exc.value)
    with pytest.raises(MachdynInputError) as exc:
        LeverRodSlider.fit(0.9, stroke_m=0.08, lever_radius_m=0.2, rod_length_m=0.12)
    assert exc.value.field == "T_start"
    with pytest.raises(MachdynInputError) as exc:
        LeverRodSlider.fit(1.2, 1.1, stroke_m=0.08, lever_radius_m=0.2, rod_length_m=0.12)
    assert exc.value.field == "T_end"


def test_k3_spans_the_table_range_with_a_cubic_overhang_law():
    link = dalpiaz1992_linkage()
    law = dalpiaz1992_k3_law(link)
    h = float(link.y2(link.stroke_m))
    y = np.linspace(0.0, h, 101)
    k = law(y)
    # Table 1: k3 = 6.5 / 11.1 MN/m "depending on the mechanism position"
    assert k[0] == pytest.approx(11.1e6, rel=1e-12)
    assert k[-1] == pytest.approx(6.5e6, rel=1e-12)
    assert np.all(np.diff(k) < 0)
    # bending part of the compliance grows with the overhang cubed: (1/k - c_pin) / L^3
    # constant (cantilever L^3 / 3EI)
    bend = (1.0 / k - law.compliance_pin) / (law.overhang_bottom_m + y) ** 3
    np.testing.assert_allclose(bend, bend[0], rtol=1e-9)
    assert law.compliance_pin > 0
    with pytest.raises(MachdynInputError) as exc:
        OverhangStiffness(11.1e6, 6.5e6, 5.0, h)          # absurd overhang -> c_pin < 0
    assert exc.value.field == "overhang_bottom_m"


def test_params_tables_equal_the_reconstruction_functions():
    # the adjustments file embeds the tables a model file uses; they must be what the
    # functions give (printed with 6-7 significant digits -> 5e-6 relative)
    tab = load_table(ROOT / "params" / "dalpiaz1992_model_adjustments.yaml")
    k3_lo, k3_hi = tab["k3"]
    ref = dalpiaz1992_linkage_table(41, T_max=tab["T"][1], k_bottom_n_m=k3_hi,
                                    k_top_n_m=k3_lo)
    for sym, key in (("T_of_x2", "T"), ("y2_of_x2", "y2"), ("k3_of_x2", "k3"),
                     ("tan_rod_angle_of_x2", "tan_rod_angle")):
        np.testing.assert_allclose(tab[sym].x, ref["x2"], atol=1e-9)
        np.testing.assert_allclose(tab[sym].y, ref[key], rtol=5e-6, atol=1e-9)
    link = dalpiaz1992_linkage(tab["T"][1])
    assert tab["axis_offset"] == pytest.approx(link.axis_offset_m, abs=1e-6)
    assert tab["lever_start_angle"] == pytest.approx(link.start_angle_rad, abs=1e-6)
    assert tab["lever_radius_R2"] == link.lever_radius_m
    assert tab["x2_stroke"] == link.stroke_m
