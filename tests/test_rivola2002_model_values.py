"""Physics of the model values Rivola et al. (c. 2002) describe but do not print.

``params/rivola2002_model.yaml`` holds machdyn's reconstruction of the bending transmission
ratios, the Hertz and squeeze-film geometry, the belt spans and pre-loads, the k6'' pre-load
and which link takes which q of Table 1's range. Each test checks the physical claim a
source note makes (docs/reconstruction-rivola2002.md, Sect. 9).
"""
from __future__ import annotations

import numpy as np
import pytest

from machdyn.elements._tables import build_tables, table_integral
from machdyn.elements.hertz import palmgren_line_deflection
from machdyn.studies import (belt_span_stiffness, load_rivola2002_bench,
                             palmgren_parallel_deflection,
                             rivola2002_cam_pair)
from _rivola2002_fixtures import table1, values, derived  # noqa: F401 (pytest fixtures)



def _rigid_valve(table1, values, rpm):
    """Valve-direction cam force of one valve and the cam torque of the two (rigid links)."""
    pair = rivola2002_cam_pair()
    th = np.linspace(0.0, 2.0 * np.pi, 7200, endpoint=False)
    x, tau, dtau = pair.positive.evaluate(th)
    w = rpm * 2.0 * np.pi / 60.0
    acc = dtau * w ** 2
    mass = table1["m1"] + table1["m4"] + table1["m5"] + table1["m6"]
    force = mass * acc + table1["k6pp"] * x + values["F6pp"]
    return x, force, 2.0 * force * tau


def test_every_value_is_a_reconstruction_with_its_reason(values):
    for sym in values:
        assert values.is_reconstructed(sym), sym
        assert len(values.source(sym)) > 60, f"{sym}: the source note must say why"


def test_damping_assignment_stays_in_the_printed_range(table1, values):
    q_low, q_high = table1["q"]
    qs = {s: values[s] for s in values if s.startswith("q_")}
    assert set(qs) == {"q_shaft", "q_stem", "q_seat", "q_joint", "q_spring"}
    for sym, q in qs.items():
        assert q_low * (1 - 1e-12) <= q <= q_high * (1 + 1e-12), sym
    # the seat takes the low end (bounces, Fig. 7), the oily rocker joints the high end
    assert values["q_seat"] == pytest.approx(q_low)
    assert values["q_joint"] == pytest.approx(q_high)
    assert table1["q_belt"] > q_high                      # "higher for the belts"


def test_camshaft_bending_squeezes_the_valve_between_the_rockers(values):
    # gap g4 = x4 - (x2 + tau7 x7 - delta4), g6 = (x3 + tau7' x7 + delta6) - x6: a deflection
    # x7 > 0 (towards the rockers) must close BOTH joints (the desmodromic load path)
    dg4_dx7 = -values["tau7"]
    dg6_dx7 = values["tau7p"]
    assert dg4_dx7 < 0 and dg6_dx7 < 0
    assert 1.0 <= values["tau7"] <= 1.5 and 0.8 <= -values["tau7p"] <= 1.3   # lever ratios


def test_second_belt_goes_slack_only_at_the_top_speed(table1, values):
    # the span tension swing of the rigid-valve cam torque, T / (2 r): 'the belt can lose
    # its pre-load under dynamic load' -> slack at 6500 rpm, taut at 5500 rpm
    r = values["belt2_radius_camshaft"]
    swing = {rpm: np.max(np.abs(_rigid_valve(table1, values, rpm)[2])) / (2.0 * r)
             for rpm in (5500, 6500)}
    assert swing[5500] < values["belt2_preload"] < swing[6500]
    assert swing[6500] == pytest.approx(610, rel=0.05)


def test_hertz_softens_the_cam_joint_by_a_few_percent(table1, values, derived):
    # the instantaneous Hertz stiffness in series with the FEM rocker value (Table 1 k4*
    # excludes it): at the 6500 rpm peak force it must matter (> 2 %) but not dominate (< 15 %)
    i = derived["hertz_ratio_cam_positive"]
    f_valve = np.max(_rigid_valve(table1, values, 6500)[1])
    f_contact = f_valve * i
    d = palmgren_line_deflection(f_contact, values["hertz_length_cam"])
    k_contact = f_contact / (0.9 * d)                     # tangent of F ~ d^(1/0.9)
    k_hertz_reduced = k_contact / i ** 2
    k_rocker = max(table1["k4s"])
    drop = 1.0 - 1.0 / (1.0 / k_rocker + 1.0 / k_hertz_reduced) / k_rocker
    assert 0.02 < drop < 0.15, drop


def test_return_spring_preload_holds_the_closed_valve_and_stays_small(table1, values):
    x, force, _ = _rigid_valve(table1, values, 6500)
    held = table1["m1"] + table1["m5"] + table1["m6"]
    assert values["F6pp"] / held > 30 * 9.81            # holds > 30 g of dwell vibration
    spring_max = values["F6pp"] + table1["k6pp"] * np.max(x)
    assert spring_max < 0.05 * np.max(force)             # 'small': the cams close the valve


def test_squeeze_film_damps_the_last_micrometres_of_the_approach(table1, values, derived):
    # c ~ h^-3/2: at the 1 um floor the film of the cam joint is a damper of the size of the
    # closed contact's own q k (0.1-10x), at 10 % of the backlash delta4 it is < 10 % of it:
    # the film softens the impact at the very end of the approach, it does not hold the joint
    from machdyn.elements.squeeze import squeeze_film_damping
    c_contact = values["q_joint"] * max(table1["k4s"])
    i = derived["hertz_ratio_cam_positive"]

    def c_reduced(h_valve):
        return squeeze_film_damping(h_valve / i, values["eta_oil"], values["hertz_length_cam"],
                                    values["film_diameter_cam"],
                                    values["film_min_thickness"]) / i ** 2

    assert 0.1 < c_reduced(values["film_min_thickness"] * i) / c_contact < 10.0
    assert c_reduced(0.1 * table1["delta4"]) / c_contact < 0.1


def test_derived_cam_ratio_integrates_to_the_lift_law(derived):
    pair = rivola2002_cam_pair()
    tab = derived["lift_ratio_positive"]
    assert tab.y[0] == pytest.approx(tab.y[-1], abs=1e-15)         # closed revolution
    arrays = build_tables([(tab.x, tab.y, 0)])
    th = np.linspace(0.0, 2.0 * np.pi, 721)
    lift = np.array([derived["lift_offset_positive"] + table_integral(0, t, *arrays)
                     for t in th])
    assert np.max(np.abs(lift - pair.positive.evaluate(th)[0])) < 0.1e-6
    assert np.max(lift) == pytest.approx(11.2e-3, rel=1e-3)


def test_derived_contacts_and_belts(table1, values, derived):
    f = values["hertz_reference_force"]
    assert derived["hertz_adjuster_negative_deflection"] == pytest.approx(
        palmgren_line_deflection(f / 2, values["hertz_length_adjuster_negative"]))
    assert palmgren_parallel_deflection(f, 3e-3, 2) < palmgren_parallel_deflection(f, 3e-3, 1)
    for k_t, r, sym in ((table1["kb1"], values["belt1_radius"], "belt1_span_stiffness"),
                        (table1["kb2"], values["belt2_radius_camshaft"], "belt2_span_stiffness")):
        assert 2.0 * derived[sym] * r ** 2 == pytest.approx(k_t)
    assert derived["belt2_radius_intermediate"] == pytest.approx(0.0275)
    assert belt_span_stiffness(3.5e3, 0.055) == pytest.approx(5.785e5, rel=1e-3)


def test_bench_speeds_used_here_are_the_bench_files(table1):
    bench = load_rivola2002_bench()
    assert bench["speed_fig5"] == pytest.approx(5500 * 2 * np.pi / 60)
    assert bench["speed_fig6"] == pytest.approx(6500 * 2 * np.pi / 60)
