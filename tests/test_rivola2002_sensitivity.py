"""Rivola, Carlini & Dalpiaz (c. 2002): the alternative readings and the sensitivity study.

1. Every alternative reading of ``params/runs/rivola2002_sensitivity.yaml`` is admissible:
   printed as the paper prints it, the 0-4 digits deleted, it gives the damaged token of its
   row -- the rule and helpers of ``tests/test_rivola2002_params.py`` (imported, not copied).
   Every reconstructed Table 1 value is listed (readings, or none with a reason).
2. The model built from (modified) table values in memory is the files' model when nothing
   is modified, and an alternative reading lands where the figure notebooks put it by hand
   (Fig. 11's J1 and kb2 edits, Fig. 12's increased backlashes).
3. The reported numbers of the chosen readings are the figure modules' own (Figs. 6, 10, 11
   against valve_acceleration_comparison, contact_force_cycle, pulley_speed_cycle), and an
   alternative run reuses the compiled kernel.
"""
from __future__ import annotations

import numpy as np
import pytest

import test_rivola2002_params as admissible          # module import: its tests are not re-collected
from machdyn.errors import MachdynInputError
from machdyn.units import to_si
from machdyn.studies.rivola2002 import _sensitivity as sens
from machdyn.studies.rivola2002._sensitivity import (Reading, ReadingAlternatives,
                                                     load_sensitivity_alternatives,
                                                     rivola2002_12dof_from_values,
                                                     table_values, with_reading)


# ------------------------------------------------------------------ 1. admissible readings
def _printed(reading: Reading, decimals, sci, unit) -> str:
    """The reading as the paper prints it (the chosen value's format unless overridden)."""
    if "text" in reading.printed:
        return str(reading.printed["text"])
    dec = int(reading.printed.get("decimals", decimals))
    exp = reading.printed.get("exponent", sci)
    vals = np.atleast_1d(reading.value) / to_si(1.0, unit)
    return "÷".join(admissible.render(float(v), dec, exp) for v in vals)


def reading_errors(alternatives) -> list[str]:
    """Every reading that does not delete to its row's damaged token (or not exactly)."""
    errors = []
    for alt in alternatives:
        if alt.symbol == "q":
            row, token, unit, decimals, sci = admissible.Q_RANGE
        elif alt.symbol in admissible.RATIOS:
            row = admissible.RATIOS[alt.symbol][0]
            if alt.readings:
                errors.append(f"{alt.symbol}: ratios are not varied")
            token = None
        else:
            row, token, unit, decimals, sci = admissible.TABLE1[alt.symbol]
        if alt.row != row:
            errors.append(f"{alt.symbol}: row {alt.row}, Table 1 test says {row}")
        for sym in alt.also:
            if admissible.TABLE1.get(sym, (None, None))[1] != token:
                errors.append(f"{alt.symbol}: 'also' {sym} has another token")
        for r in alt.readings:
            printed = _printed(r, decimals, sci, unit)
            ends = printed.split("÷")
            if alt.symbol == "q":          # each end printed on its own ('range.5 5 s.5 5 s')
                bad = [p for p in ends if admissible.damage(p) != token]
            elif len(ends) > 1:
                bad = ([printed] if admissible.damage(printed).replace(" ", "")
                       != token.replace(" ", "") else [])
            else:
                bad = [printed] if admissible.damage(printed) != token else []
            if bad:
                errors.append(f"{alt.symbol} = {r.value}: '{printed}' does not damage to "
                              f"'{token}' (row {row})")
            back = np.array([admissible._parse(p) for p in ends]) * to_si(1.0, unit)
            if not np.allclose(back, np.atleast_1d(r.value), rtol=1e-9, atol=0):
                errors.append(f"{alt.symbol} = {r.value} is not exactly '{printed}'")
    return errors


def test_every_alternative_reading_is_admissible():
    alts = load_sensitivity_alternatives()
    assert reading_errors(alts) == []
    assert sum(len(a.readings) for a in alts) >= 40


def test_every_reconstructed_table1_value_is_listed():
    alts = load_sensitivity_alternatives()
    listed = [s for a in alts for s in (a.symbol, *a.also)]
    assert len(listed) == len(set(listed))
    expected = set(admissible.TABLE1) | set(admissible.RATIOS) | {"q"}
    assert set(listed) == expected
    for a in alts:
        assert a.readings or a.reason, a.symbol


def test_a_non_admissible_reading_is_caught():
    # break each kind: a kept digit (J1 2.75e-4 prints '.75'), a range end (k6* 3.4 ÷ 6.6),
    # a q end (5.5e-5 s keeps a 5), a lost exponent that would survive (ks1 1.765e5)
    bad = [ReadingAlternatives("J1", (), "2.4", (Reading(2.75e-4, "x", {}),), "", {}),
           ReadingAlternatives("k6s", (), "2.22", (Reading((3.4e6, 6.6e6), "x", {}),), "", {}),
           ReadingAlternatives("q", (), "2.28", (Reading((0.5e-5, 5.5e-5), "x", {}),), "", {}),
           ReadingAlternatives("ks1", (), "2.13", (Reading(1.765e5, "x", {}),), "", {}),
           ReadingAlternatives("m4", (), "2.7", (), "", {})]              # wrong row
    flagged = {e.split(":")[0].split(" ")[0] for e in reading_errors(bad)}
    assert flagged == {"J1", "k6s", "q", "ks1", "m4"}


def test_the_loader_refuses_bad_entries():
    with pytest.raises(MachdynInputError, match="not a Table 1 symbol"):
        load_sensitivity_alternatives(entries=[{"symbol": "J9", "row": "2.4", "readings": []}])
    with pytest.raises(MachdynInputError, match="no alternatives and no reason"):
        load_sensitivity_alternatives(entries=[{"symbol": "J1", "row": "2.4", "readings": []}])
    with pytest.raises(MachdynInputError, match="is the chosen value"):
        load_sensitivity_alternatives(entries=[{"symbol": "J1", "row": "2.4",
                                                "readings": [{"value": 2.65e-4, "why": "x"}]}])
    with pytest.raises(MachdynInputError, match="shape"):
        load_sensitivity_alternatives(entries=[{"symbol": "k4s", "row": "2.22",
                                                "readings": [{"value": 3e7, "why": "x"}]}])


# ------------------------------------------------------------------ 2. the model from values
def _compiled_equal(a, b) -> bool:
    ca, cb = a.compile(), b.compile()
    arrays = [(ca.mass, cb.mass), (ca.w_init, cb.w_init), (ca.v_init, cb.v_init)]
    arrays += list(zip(ca.arrays, cb.arrays))
    return len(ca.arrays) == len(cb.arrays) and all(
        x.shape == y.shape and np.array_equal(x, y) for x, y in arrays)


def _alt(symbol):
    return next(a for a in load_sensitivity_alternatives() if a.symbol == symbol)


def test_model_from_the_files_values_is_the_files_model():
    from machdyn.studies import rivola2002_12dof
    assert _compiled_equal(rivola2002_12dof_from_values(table_values(), 6500.0),
                           rivola2002_12dof(6500.0))
    assert _compiled_equal(rivola2002_12dof_from_values(table_values(), 5500.0),
                           rivola2002_12dof(5500.0))


def test_alternative_readings_land_where_the_notebooks_put_them_by_hand():
    from machdyn.studies import belt_span_stiffness, rivola2002_12dof, with_backlashes
    base = table_values()
    nominal = rivola2002_12dof(6500.0)
    # Fig. 11 notebook: J1 and kb2 set by hand on the loaded model
    j1 = with_reading(base, _alt("J1"), Reading(3.65e-4, "x", {}))
    assert _compiled_equal(rivola2002_12dof_from_values(j1, 6500.0),
                           nominal.with_params("theta1", mass=3.65e-4))
    kb2 = with_reading(base, _alt("kb2"), Reading(2.5e3, "x", {}))
    r_cam = float(nominal.element("belt2").params["radius_b"])
    by_hand = nominal.with_params("belt2", span_stiffness=belt_span_stiffness(2.5e3, r_cam))
    assert _compiled_equal(rivola2002_12dof_from_values(kb2, 6500.0), by_hand)
    assert not _compiled_equal(by_hand, nominal)                  # the check can fail
    # Fig. 12: the increased backlashes on both valves
    assert _compiled_equal(rivola2002_12dof_from_values(sens._increased(base), 6500.0),
                           with_backlashes(nominal, "increased"))
    # m7 = m8 together; k7 = k8 together
    m7 = rivola2002_12dof_from_values(with_reading(base, _alt("m7"), Reading(0.606, "x", {})))
    assert m7.dof("x7").mass == m7.dof("x8").mass == pytest.approx(0.606)


def test_range_and_q_readings_map_onto_the_model_tables():
    base = table_values()
    v = with_reading(base, _alt("k6s"), Reading((2.2e6, 5.6e6), "x", {}))
    y = np.asarray(v["k6s_fem"].y)
    assert y[0] == pytest.approx(2.2e6) and y[-1] == pytest.approx(5.6e6)
    assert np.all(np.diff(y) > 0)                                   # the trend is kept
    model = rivola2002_12dof_from_values(v)
    for eid in ("joint6", "joint6_b"):
        np.testing.assert_allclose(model.element(eid).params["stiffness"].y, y, rtol=1e-12)
    q = with_reading(base, _alt("q"), Reading((1.5e-5, 4.5e-5), "x", {}))
    assert q["q_seat"] == q["q_shaft"] == q["q_stem"] == 1.5e-5
    assert q["q_joint"] == q["q_spring"] == 4.5e-5
    model = rivola2002_12dof_from_values(q)
    assert model.element("seat_b").params["damping_q"] == 1.5e-5
    assert model.element("joint4").params["damping_q"] == 4.5e-5
    with pytest.raises(MachdynInputError, match="tau2"):
        rivola2002_12dof_from_values(dict(base, tau2=2.0 / 3.0))


# ------------------------------------------------------------------ 3. the numbers
def test_chosen_numbers_are_the_figure_functions_and_alternatives_reuse_the_kernel():
    from machdyn.integrators.specialise import kernel_signature_count
    from machdyn.studies import (contact_force_cycle, phase_peaks, pulley_speed_cycle,
                                 valve_acceleration_comparison)
    n = 3
    benches = {6500.0: sens.bench_reference(6500.0, n, 2002)}
    nums = sens.reported_numbers(table_values(), n_revolutions=n, benches=benches, cache={})
    # Figs. 4-6: the notebook's valve_acceleration_comparison + phase_peaks, exactly
    vac = valve_acceleration_comparison(6500.0, n_revolutions=n, seed=2002)
    pm = phase_peaks(vac.model_angle_deg, vac.model_norm, sens.PHASES)
    pb = phase_peaks(vac.bench_angle_deg, vac.bench_norm, sens.PHASES)
    assert nums["fig6_opening_ratio"] == pm["opening (positive)"] / pb["opening (positive)"]
    assert nums["fig6_negative_ratio"] == pm["negative"] / pb["negative"]
    # Figs. 10, 12: contact_force_cycle, exactly
    nominal = contact_force_cycle(6500.0, n_revolutions=n)
    increased = contact_force_cycle(6500.0, n_revolutions=n, backlash="increased")
    assert nums["fig10_share"] == nominal.share_in_positive_acceleration()
    peaks = [float(np.max(c.force_n[(c.angle_deg >= 100) & (c.angle_deg < 160)]))
             for c in (nominal, increased)]
    assert nums["fig12_rise"] == pytest.approx(100 * (peaks[1] / peaks[0] - 1), rel=1e-12)
    # Fig. 11: pulley_speed_cycle samples at 50 kHz, the study at 200 kHz: within 3 rpm
    cyc = pulley_speed_cycle(6500.0, n_revolutions=n)
    assert nums["fig11_pulley_max"] == pytest.approx(np.max(cyc.pulley_rpm), abs=3.0)
    assert nums["fig11_pulley_min"] == pytest.approx(np.min(cyc.pulley_rpm), abs=3.0)
    # an alternative reading: no new compile, and it does move its number (a heavier pulley
    # oscillates less: Fig. 11 estimate of the J1 note)
    sig = kernel_signature_count()
    alt = sens.reported_numbers(with_reading(table_values(), _alt("J1"), Reading(1.65e-3, "x", {})),
                                n_revolutions=n, benches=benches, cache={})
    assert kernel_signature_count() == sig
    assert alt["fig11_oscillation"] < 0.5 * nums["fig11_oscillation"]


def test_reference_scales_and_flagged_pairs():
    import pandas as pd
    assert sens._reference(None, -2.0) == 2.0
    assert sens._reference(160.0, 271.8) == 160.0
    assert sens._reference({"about": 6500.0}, 6845.0) == pytest.approx(345.0)
    with pytest.raises(MachdynInputError, match="reference scale"):
        sens._reference({"around": 6500.0}, 6845.0)
    # two readings of one parameter: the pair keeps the reading that moves the number most
    t = pd.DataFrame({"parameter": ["J1", "J1", "J1", "kb2"], "key": ["a", "a", "b", "a"],
                      "relative_change": [0.2, -0.5, 0.05, 0.11], "flag": [True, True, False, True],
                      "alternative": ["x", "y", "x", "z"]})
    f = sens.flagged_pairs(t)
    assert list(zip(f["parameter"], f["key"], f["alternative"])) == [("J1", "a", "y"), ("kb2", "a", "z")]
