"""Rivola, Carlini & Dalpiaz (c. 2002): every reconstructed number is an admissible reading.

The extraction of the paper lost every digit 0-4 (and minus signs, "x10", superscripts,
primes and the range sign); /work/shared/papers/rivola2002-recovered-values.md lists the
damaged tokens. For each value of the params files this test prints it as the paper does
(its unit, its precision, x10^n notation where the token keeps an exponent or lost one),
deletes the digits 0-4 and those symbols, and requires the damaged token of the
extraction. Then physics: the sub-system natural frequencies, damping ratios, ranges and
event angles the reconstruction claims in its source notes.

Comparison rule: whitespace runs collapse to one space and the ends are stripped; for
ranges the extraction's spacing is inconsistent ('..8' vs '. 5.6') so spaces are removed.
"""
from __future__ import annotations

import math
import re

import numpy as np
import pytest
import scipy.linalg as sl

from machdyn.errors import MachdynInputError
from machdyn.params import load_table
from machdyn.paths import resolve
from machdyn.studies import (RockerStiffness, load_rivola2002_lift_law,
                             rivola2002_cam_pair)
from _rivola2002_fixtures import table1, bench  # noqa: F401 (pytest fixtures)

# ------------------------------------------------------------------ the damage rule
_DELETED = re.compile(r"[0-4\-−×^·]")
_SEPARATORS = re.compile(r"[–÷]")          # range signs: the extraction leaves a space


def damage(printed: str) -> str:
    """What the extraction keeps of a printed number: digits 0-4 and symbols removed."""
    return re.sub(r"\s+", " ", _SEPARATORS.sub(" ", _DELETED.sub("", printed))).strip()


def render(value: float, decimals: int, scientific) -> str:
    """The number as printed with fixed decimals.

    ``scientific``: False (plain), True (normalised ``m x10^n``, 1 <= m < 10) or an int
    ``n`` (the paper's fixed exponent, as in ``0.5 x10^-5``; then 0.1 <= m < 10).
    """
    if scientific is False:
        return f"{value:.{decimals}f}"
    if scientific is True:
        exp = math.floor(math.log10(abs(value)))
        mant = value / 10.0 ** exp
        if round(mant, decimals) >= 10.0:          # 9.96 -> 10.0: renormalise
            exp += 1
            mant /= 10.0
    else:
        exp = int(scientific)
        mant = value / 10.0 ** exp
        if not 0.1 <= abs(round(mant, decimals)) < 10.0:
            return f"{mant:.{decimals}f} ×10^{exp} (mantissa out of range)"
    return f"{mant:.{decimals}f} ×10^{exp}"


def _parse(printed: str) -> float:
    if "×10^" in printed:
        m, e = printed.split(" ×10^")
        return float(m) * 10.0 ** int(e)
    return float(printed)


# symbol -> (recovered-values row, damaged token, unit as printed, decimals, x10^n)
# a range entry gives one token for the whole range (low ÷ high)
TABLE1 = {
    "Js1": ("2.1", "8. 5", "kg*m^2", 1, True),
    "Js2": ("2.2", ".5", "kg*m^2", 3, False),
    "Js3": ("2.3", "6.", "kg*m^2", 1, True),
    "J1": ("2.4", ".65", "kg*m^2", 2, True),
    "J2": ("2.5", ". 5", "kg*m^2", 1, True),
    "J3": ("2.6", ".9 5", "kg*m^2", 1, True),
    "m1": ("2.7", ".", "kg", 3, False),
    "m4": ("2.8", ".66", "kg", 4, False),
    "m5": ("2.9", ".", "kg", 3, False),
    "m6": ("2.10", ".6", "kg", 3, False),
    "m7": ("2.11", "6.6", "kg", 1, True),
    "m8": ("2.11", "6.6", "kg", 1, True),
    "kb1": ("2.12", ".8", "N*m/rad", 1, True),
    "ks1": ("2.13", ".765", "N*m/rad", 3, True),
    "ks2": ("2.14", "5.6", "N*m/rad", 1, True),
    "kb2": ("2.15", ".5", "N*m/rad", 1, True),
    "k1": ("2.16", "7.6", "N*m/rad", 1, True),
    "k2": ("2.17", ".66 5", "N*m/rad", 2, True),
    "k5": ("2.18", "6.", "MN/m", 1, False),
    "k5p": ("2.19", "66.8", "MN/m", 1, False),
    "k6pp": ("2.20", "6.", "N/m", 1, True),
    "k7": ("2.21", "97.", "MN/m", 1, False),
    "k8": ("2.21", "97.", "MN/m", 1, False),
    "k4s": ("2.22", "..8", "MN/m", 1, False),
    "k6s": ("2.22", ". 5.6", "MN/m", 1, False),
    "k4ps": ("2.22", "..8", "MN/m", 1, False),
    "k6ps": ("2.22", "8.9.", "MN/m", 1, False),
    "delta4": ("2.23", ".5", "mm", 2, False),
    "delta6": ("2.24", ".", "mm", 2, False),
    "delta4p": ("2.25", ".", "mm", 2, False),
    "delta6p": ("2.25", ".", "mm", 2, False),
    "delta4_increased": ("4b", ".", "mm", 1, False),
    "delta6_increased": ("4b", ".5", "mm", 2, False),
    "delta4p_increased": ("4b", "", "mm", 0, False),
    "delta6p_increased": ("4b", "", "mm", 0, False),
    "belt_stiffness_factor": ("2.26", "", "%", 0, False),
    "bending_stiffness_factor": ("2.27", "8", "%", 0, False),
    "positive_rocker_stiffness_factor": ("2.27", "8", "%", 0, False),
    "negative_rocker_stiffness_factor": ("2.27", "", "%", 0, False),
    "head_stiffness_factor": ("2.27", "8", "%", 0, False),
    "q_belt": ("2.29", "5", "s", 0, True),
}
# the q range prints each end on its own: 'range.5 5 s.5 5 s'
Q_RANGE = ("2.28", ".5 5", "s", 1, -5)
# ratios printed as fractions of integers: symbol -> (row, numerator, denominator)
RATIOS = {"tau1": ("8a", 4, 1), "tau2": ("8a", 1, 2)}

BENCH = {
    "speed_fig4": ("1a", "5", "rpm", 0, False),
    "speed_fig5": ("1b", "55", "rpm", 0, False),
    "speed_fig6": ("1c", "65", "rpm", 0, False),
    "speed_max": ("6a", "", "rpm", 0, False),
    "camshaft_speed_oscillation": ("3", "", "%", 0, False),
    "oil_pressure": ("6b", "6", "bar", 0, False),
    "vibrometer_velocity_range": ("6e", "", "m/s", 0, False),
    "vibrometer_displacement_range": ("6e", "", "mm", 0, False),
    "vibrometer_max_frequency": ("6e", "5", "kHz", 0, False),
    "fs_recording": ("6f", "", "kHz", 0, False),
    "antialias_cutoff": ("6g", "5", "kHz", 0, False),
}
#: entries that are not printed at all (no damaged token): machdyn choices or interior FEM points
NOT_PRINTED_TABLE1 = {"k4s_fem", "k4ps_fem", "k6s_fem", "k6ps_fem"}
NOT_PRINTED_BENCH = {"vib_antialias_order", "vib_antialias_ripple_db",
                     "vib_antialias_stopband_db", "vib_velocity_noise_rms",
                     "vib_displacement_noise_rms", "vib_adc_bits", "vib_seed",
                     "fs_simulation"}


def _in_paper_unit(table, sym, unit):
    from machdyn.units import to_si
    return np.asarray(table[sym], float) / to_si(1.0, unit)


def admissibility_errors(table, spec: dict, *, q_range=None, ratios=None) -> list[str]:
    """Every entry of ``spec`` whose printed form does not damage to its token."""
    errors = []
    for sym, (row, token, unit, decimals, sci) in spec.items():
        val = _in_paper_unit(table, sym, unit)
        if val.ndim:                                   # a range 'low ÷ high'
            printed = "÷".join(render(float(v), decimals, sci) for v in val)
            got, want = damage(printed).replace(" ", ""), token.replace(" ", "")
            back = [_parse(p) for p in printed.split("÷")]
        else:
            printed = render(float(val), decimals, sci)
            got, want, back = damage(printed), token, [_parse(printed)]
        if got != want:
            errors.append(f"{sym}: printed '{printed}' damages to '{got}', the extraction "
                          f"has '{want}' (row {row})")
        if not np.allclose(back, np.atleast_1d(val), rtol=1e-9, atol=0):
            errors.append(f"{sym}: {val} is not exactly '{printed}' at the printed precision")
        src = table.source(sym)
        if sym != "speed_fig6" and not src.startswith("reconstructed - row"):
            errors.append(f"{sym}: source must start 'reconstructed - row ...'")
        if f"row {row}" not in src:
            errors.append(f"{sym}: source does not name row {row}")
    if q_range is not None:
        row, token, unit, decimals, sci = q_range
        for v in _in_paper_unit(table, "q", unit):
            printed = render(float(v), decimals, sci)
            if damage(printed) != token:
                errors.append(f"q: end '{printed}' damages to '{damage(printed)}', not '{token}'")
    for sym, (row, num, den) in (ratios or {}).items():
        if damage(f"{num}/{den}") != "/" or not np.isclose(table[sym], num / den, rtol=1e-12):
            errors.append(f"{sym}: {table[sym]} is not the 0-4-digit fraction {num}/{den}")
        if f"row {row}" not in table.source(sym):
            errors.append(f"{sym}: source does not name row {row}")
    return errors


# ------------------------------------------------------------------ the rule itself
def test_damage_rule_reproduces_the_checked_examples():
    # the recovered-values file checked the rule on independent text (its "How the text
    # was damaged" section): addresses, page ranges, and its own examples
    # (ref. [5] and [7] page ranges: the en dash goes too)
    assert damage("pp. 517–534") == "pp. 57 5"
    assert damage("pp. 699–704") == "pp. 699 7"
    assert damage("6500") == "65" and damage("1500") == "5" and damage("10000") == ""
    assert render(8.2e-5, 1, True) == "8.2 ×10^-5" and damage("8.2 ×10^-5") == "8. 5"


def test_every_table1_value_is_an_admissible_reading(table1):
    assert admissibility_errors(table1, TABLE1, q_range=Q_RANGE, ratios=RATIOS) == []


def test_every_bench_value_is_an_admissible_reading(bench):
    assert admissibility_errors(bench, BENCH) == []


def test_every_entry_is_checked_or_declared_not_printed(table1, bench):
    covered = set(TABLE1) | set(RATIOS) | {"q"} | NOT_PRINTED_TABLE1
    assert set(table1) == covered
    assert set(bench) == set(BENCH) | NOT_PRINTED_BENCH
    for tab, names in ((table1, NOT_PRINTED_TABLE1), (bench, NOT_PRINTED_BENCH)):
        for sym in names:
            assert tab.is_reconstructed(sym), sym
    law = load_rivola2002_lift_law()
    assert all(law.is_reconstructed(s) for s in law)     # the paper prints no lift law


def test_a_non_admissible_value_is_caught(tmp_path):
    # break one value of each kind in a copy of the file and watch the check fail
    src = resolve("params/rivola2002_table1.yaml").read_text()
    cases = {"value: 8.2e-5": "value: 7.2e-5",        # mantissa digit 7 would survive
             "value: 2.65e-4": "value: 2.65e-3",      # 2.65e-3 still prints '.65': allowed
             "value: [3.4, 5.6]": "value: [3.4, 6.6]",   # k6* end 6.6 -> '6.6'
             "value: 0.0266": "value: 0.0276",        # m4: '.76'
             "value: 4.0\n": "value: 5.0\n"}          # tau1 no longer 4/1
    expected_bad = {"Js1", "k6s", "m4", "tau1"}
    for old, new in cases.items():
        assert src.count(old) == 1, old
        src = src.replace(old, new)
    p = tmp_path / "rivola2002_table1.yaml"
    p.write_text(src)
    errs = admissibility_errors(load_table(p), TABLE1, q_range=Q_RANGE, ratios=RATIOS)
    flagged = {e.split(":")[0] for e in errs}
    assert flagged == expected_bad, errs


# ------------------------------------------------------------------ physics of the readings
def _driveline_matrices(t):
    """Inertia, stiffness and damping (c = q k) of the 6-dof torsional chain.

    Coordinates on the camshaft axis: tau2 phi1, tau2 phi2, tau2 phi3 (the intermediate
    shaft reduced by tau2), theta1, theta2, theta3; the motor pulley (phi0) is prescribed,
    so kb1 is a spring to ground. Belts damp with q_belt, shafts with the top of q.
    """
    r = t["tau2"]
    inertia = np.diag([t["Js1"] / r ** 2, t["Js2"] / r ** 2, t["Js3"] / r ** 2,
                       t["J1"], t["J2"], t["J3"]])
    k = np.zeros((6, 6))
    c = np.zeros((6, 6))
    q_shaft = t["q"][1]
    for i, j, kk, q in ((0, None, t["kb1"] / r ** 2, t["q_belt"]),
                        (0, 1, t["ks1"] / r ** 2, q_shaft), (1, 2, t["ks2"] / r ** 2, q_shaft),
                        (2, 3, t["kb2"], t["q_belt"]), (3, 4, t["k1"], q_shaft),
                        (4, 5, t["k2"], q_shaft)):
        for m, val in ((k, kk), (c, q * kk)):
            m[i, i] += val
            if j is not None:
                m[j, j] += val
                m[i, j] -= val
                m[j, i] -= val
    return inertia, k, c


def _driveline(t):
    """Natural frequencies [Hz] and mode shapes of the undamped torsional chain."""
    inertia, k, _ = _driveline_matrices(t)
    w2, modes = sl.eigh(k, inertia)
    return np.sqrt(w2) / (2 * np.pi), modes


def _speed_oscillation(t, speed_rad_s, n=4096):
    """Periodic speed of the 6 inertias [% of the mean]: (max, min) of each.

    Linear steady state of the torsional chain under the rigid-valve cam torque of the two
    valves of the intake camshaft: T(theta) = -2 F tau, F = (m1 + m4 + m5 + m6) a + k6'' x
    with x, tau, a of the reconstructed lift law at constant speed (the paper: the second
    mechanism applies the same forces and torques), split equally on theta2, theta3; each
    revolution harmonic solved exactly. A lower bound of the paper's model: no impacts,
    no belt pre-load loss.
    """
    pair = rivola2002_cam_pair()
    th = 2 * np.pi * np.arange(n) / n
    x, tau, dtau = pair.positive_cam(th)
    mass = t["m1"] + t["m4"] + t["m5"] + t["m6"]
    torque = -2.0 * (mass * dtau * speed_rad_s ** 2 + t["k6pp"] * x) * tau
    inertia, k, c = _driveline_matrices(t)
    coef = np.fft.rfft(torque) / n
    vel = np.zeros((6, coef.size), complex)
    for h in range(1, coef.size):
        w = h * speed_rad_s
        f = np.zeros(6, complex)
        f[4] = f[5] = coef[h] / 2
        vel[:, h] = 1j * w * np.linalg.solve(-w * w * inertia + 1j * w * c + k, f)
    v = np.fft.irfft(vel * n, n)
    return 100 * v.max(axis=1) / speed_rad_s, 100 * v.min(axis=1) / speed_rad_s


def test_driveline_modes_make_the_belt_not_the_flywheel_oscillate(table1, bench):
    f, modes = _driveline(table1)
    f_rev = bench["speed_fig6"] / (2 * np.pi)          # 108.3 Hz at 6500 rpm
    # flywheel mode below the revolution frequency: the flywheel is isolated (Fig. 11:
    # 'the angular speed of the flywheel is practically constant')
    assert f[0] < 0.5 * f_rev
    # camshaft-on-second-belt mode (claimed 423 Hz, 3.9 cam orders at 6500 rpm), with the
    # flywheel still in it
    assert f[1] == pytest.approx(423.1, abs=0.5)
    shape = modes[:, 1] / modes[3, 1]
    assert abs(shape[1]) < 0.05
    # the flywheel mode claimed in the Js2 note (40 Hz); Js2 / 10 (the 0.0025 reading)
    # would move it onto the first cam order (112 Hz vs 108 Hz)
    assert f[0] == pytest.approx(40.1, abs=0.3)
    low = dict(table1)
    low["Js2"] = table1["Js2"] / 10
    assert abs(_driveline(low)[0][0] / f_rev - 1) < 0.05


def test_pulley_speed_oscillation_fits_fig11(table1, bench):
    # Fig. 11 (simulated, 6500 rpm): the damaged axis keeps the ticks 6900 ... 6500 and two
    # or three lost 6x00 labels (row 1d), i.e. the pulley speed peaks between 6800 and
    # 6900 rpm (+4.6..+6.2 %) and dips to 6200-6400 rpm (-1.5..-4.6 %); measured 'up to
    # +-4 %' (row 3). The flywheel speed is 'practically constant'.
    # This linear rigid-valve estimate is a LOWER bound of the 12-dof model (no impacts, no
    # pre-load loss): with the asymmetric return of valve3 (u1r = 0.5, a gentler closing
    # deceleration) it gives +3.1 %, the 12-dof model 6831 rpm (+5.1 %, inside the axis;
    # pulley_speed_cycle, 5 revolutions). So it bounds from below, the 12-dof run decides.
    top, bottom = _speed_oscillation(table1, bench["speed_fig6"])
    assert 2.5 < top[3] < 6.2 and -4.6 < bottom[3] < -1.5
    assert top[1] < 0.1 and bottom[1] > -0.1                # flywheel
    # the J1 alternative 1.65e-3 cannot show Fig. 11 (axis would span 6400-6600)
    heavy = dict(table1)
    heavy["J1"] = 1.65e-3
    assert _speed_oscillation(heavy, bench["speed_fig6"])[0][3] < 1.5
    # an overdamped belt (q_belt 5e-3) halves it
    stiff = dict(table1)
    stiff["q_belt"] = 5e-3
    assert _speed_oscillation(stiff, bench["speed_fig6"])[0][3] < 0.6 * top[3]


def test_belt_damping_reading_leaves_the_belt_mode_underdamped(table1):
    f, _ = _driveline(table1)
    zeta = table1["q_belt"] * 2 * np.pi * f[1] / 2
    assert zeta == pytest.approx(0.66, abs=0.01)        # 'high', not overdamped
    assert 10 * zeta > 1                                # 5e-3 s would be overdamped
    q_lo, q_hi = table1["q"]
    assert table1["q_belt"] > q_hi                      # belts above the range of the others


def test_valve_and_camshaft_modes(table1, bench):
    t = table1
    head_seated = np.sqrt((t["k5"] + t["k5p"]) / t["m5"]) / (2 * np.pi)
    stem = np.sqrt(t["k5"] * (1 / t["m1"] + 1 / t["m5"])) / (2 * np.pi)
    bending = np.sqrt(t["k7"] / t["m7"]) / (2 * np.pi)
    assert head_seated == pytest.approx(10.86e3, rel=2e-3)
    assert stem == pytest.approx(8.16e3, rel=2e-3)
    # the head ringing must be inside the acquisition band (the measurement shows the real
    # head with *higher* frequency content than the model), and above the 5 kHz reading
    fc = bench["antialias_cutoff"]
    assert 5e3 < stem < head_seated < fc
    assert bench["fs_recording"] > 2 * fc
    # camshaft bending 1-5 kHz with the x10^-1 reading; the literal 6.6 kg gives 0.6 kHz
    assert 1e3 < bending < 5e3
    assert np.sqrt(t["k7"] / 6.6) / (2 * np.pi) < 1e3
    # seat damping at the low end of the q range keeps bounces possible: zeta < 0.3
    q_lo, q_hi = t["q"]
    assert q_lo * 2 * np.pi * head_seated / 2 < 0.3
    assert 1.5e-5 * 2 * np.pi * head_seated / 2 > 0.5   # the next reading would not


def _chain_first_mode(masses, springs):
    """Lowest natural frequency of a chain ground-k0-m0-k1-m1-...-m_{n-1} (last end free)."""
    n = len(masses)
    k = np.zeros((n, n))
    for i, kk in enumerate(springs):
        k[i, i] += kk
        if i:
            k[i - 1, i - 1] += kk
            k[i - 1, i] -= kk
            k[i, i - 1] -= kk
    return float(np.sqrt(sl.eigh(k, np.diag(masses), eigvals_only=True)[0]) / (2 * np.pi))


def test_valve_train_modes_fit_the_phases_at_6500_rpm(table1, bench):
    t = table1
    pair = rivola2002_cam_pair()
    mid = {s: float(np.mean(t[s])) for s in ("k4s", "k4ps", "k6s", "k6ps")}
    # positive chain: cam - k4 - m4 - k4' - m1 - k5 - m5 (open valve, rigid Hertz)
    f_pos = _chain_first_mode([t["m4"], t["m1"], t["m5"]], [mid["k4s"], mid["k4ps"], t["k5"]])
    # negative chain: cam - k6 - m6 - k6' - m1 - k5 - m5
    f_neg = _chain_first_mode([t["m6"], t["m1"], t["m5"]], [mid["k6s"], mid["k6ps"], t["k5"]])
    assert 1e3 < f_neg < f_pos < 4e3
    # the negative phase (between the two changes of sign) must hold several periods of the
    # negative-chain mode, or Fig. 9 could not show 'the period of the oscillations' there
    changes = pair.positive.acceleration_sign_changes_deg()
    main = changes[(changes > 140) & (changes < 270)]
    assert main.size == 2
    om = bench["speed_fig6"]
    negative_phase_s = np.radians(main[1] - main[0]) / om
    assert negative_phase_s * f_neg > 2
    # the closing rocker is softer than the opening one on both arms
    assert max(t["k6s"]) < min(t["k4s"]) and max(t["k6ps"]) < min(t["k4ps"])


def test_vibrometer_range_and_lift_consistent_with_the_bench(bench):
    pair = rivola2002_cam_pair()
    to_rpm = 60 / (2 * np.pi)
    at_6500 = pair.positive.peak_kinematics(bench["speed_fig6"] * to_rpm)
    at_max = pair.positive.peak_kinematics(bench["speed_max"] * to_rpm)
    v_range = bench["vibrometer_velocity_range"]
    assert at_6500["velocity_max_m_s"] < v_range
    # the bench reaches 10000 rpm: 10 m/s would be too small there, 20 m/s is not
    assert 10.0 < at_max["velocity_max_m_s"] < v_range
    assert at_6500["lift_m"] == pytest.approx(11.2e-3, rel=1e-9)
    assert at_6500["lift_m"] < bench["vibrometer_displacement_range"] - 3e-3


def _event_angles(table1):
    pair = rivola2002_cam_pair()
    th = np.radians(np.linspace(0.0, 360.0, 360001))
    x = pair.positive.evaluate(th)[0]
    take_up = table1["delta4"] + table1["delta4p"]        # positive-side play
    on = np.flatnonzero(x >= take_up)
    return np.degrees(th[on[0]]), np.degrees(th[on[-1]]), pair


def test_lift_law_puts_the_events_where_the_damaged_text_allows(table1):
    first_contact, seat, pair = _event_angles(table1)
    # the first rocker impact: token '5' -> 105..154 (reading B of row 5c)
    assert 105 <= first_contact <= 154
    # the RIGID law would seat on the closing ramp (after the main return): the valve of
    # the 12-dof model seats ~23 deg earlier (chain deflection + play; the dynamic seat
    # angle, Fig. 7 'about 75' = 275, is checked on the 12-dof model in
    # tests/test_rivola2002_12dof.py::test_closure_at_6500_rpm_is_periodic_and_on_time)
    law = load_rivola2002_lift_law()
    end_of_return = np.degrees(law["opening_ramp_start"] + law["ramp_duration"]
                               + law["rise_duration"] + law["return_duration"])
    assert end_of_return < seat < end_of_return + np.degrees(law["ramp_duration"])
    # the changes of sign precede the rocker impacts at ~165 and ~255 by ~10 deg (the
    # model's pick-up lag: 7 deg on the rise, 10 deg on the return)
    changes = pair.positive.acceleration_sign_changes_deg()
    main = changes[(changes > 140) & (changes < 270)]
    assert 150 < main[0] < 160 and 240 < main[1] < 250
    # backlash below the ramp height: the ramp picks the valve up
    assert table1["delta4"] < law["ramp_height"] < table1["delta4_increased"]
    assert table1["delta6"] < table1["delta4"]
    assert (table1["delta6_increased"] + table1["delta6p_increased"]
            > table1["delta6"] + table1["delta6p"])
    # seating velocity at 6500 rpm: the ramp's reason to be (< 1 m/s)
    th = np.radians(seat)
    v = abs(pair.positive.evaluate(th)[1]) * 6500 * 2 * np.pi / 60
    assert 0.3 < v < 1.0


def test_rocker_fem_tables_span_the_printed_ranges(table1):
    rs = RockerStiffness(table1)
    lift_top = load_rivola2002_lift_law()
    top = lift_top["main_lift"] + lift_top["ramp_height"]
    for tab, rng in (("k4s_fem", "k4s"), ("k4ps_fem", "k4ps"), ("k6s_fem", "k6s"),
                     ("k6ps_fem", "k6ps")):
        y = np.asarray(table1[tab].y)
        assert min(y) == pytest.approx(table1[rng][0]) and max(y) == pytest.approx(table1[rng][1])
        assert np.all(np.diff(y) != 0) and (np.all(np.diff(y) > 0) or np.all(np.diff(y) < 0))
        assert table1[tab].x[-1] == pytest.approx(top)
    # the constant-stiffness case of Fig. 9: positive at zero lift, negative at max lift
    assert rs.constant_at("k4s_fem", 0.0) == pytest.approx(table1["k4s"][1])
    assert rs.constant_at("k6s_fem", top) == pytest.approx(table1["k6s"][1])


def test_rocker_stiffness_interpolates_like_the_kernel_tables(table1):
    # independent method: numpy's piecewise-linear interpolation of the same nodes; the
    # slope against a central difference; held constant outside the FEM positions
    rs = RockerStiffness(table1)
    for sym in ("k4s_fem", "k4ps_fem", "k6s_fem", "k6ps_fem"):
        tab = table1[sym]
        x = np.linspace(-2e-3, 14e-3, 1601)
        k, dk = rs.evaluate(sym, x)
        np.testing.assert_allclose(k, np.interp(x, tab.x, tab.y), rtol=1e-12)
        inside = (x > tab.x[0] + 1e-6) & (x < tab.x[-1] - 1e-6)
        inside &= np.min(np.abs(x[:, None] - np.asarray(tab.x)[None, :]), axis=1) > 1e-6
        h = 1e-7
        fd = (np.interp(x + h, tab.x, tab.y) - np.interp(x - h, tab.x, tab.y)) / (2 * h)
        np.testing.assert_allclose(dk[inside], fd[inside], rtol=1e-6)
        assert np.all(dk[x < tab.x[0]] == 0) and np.all(dk[x > tab.x[-1]] == 0)
    # scalar call and scale factor (a what-if; Table 1 values are already the adjusted ones)
    half = RockerStiffness(table1, scale=0.5)
    assert (half.constant_at("k6ps_fem", 2e-3)
            == pytest.approx(0.5 * rs.constant_at("k6ps_fem", 2e-3)))
    with pytest.raises(MachdynInputError, match="unknown rocker stiffness"):
        rs.evaluate("k5", 0.0)
