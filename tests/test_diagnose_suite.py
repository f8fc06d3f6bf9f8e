"""The concealed-effect suite (issue 5's proof) on paper 1's model: the cases conceal their
effect as stated (single-cycle SNR below 1, or a stronger non-synchronous sine), cover the
vocabulary with the confusable pairs and both papers' stories, and the full suite (slow)
names the right effect and place in every case with >= 50 % held-out improvement and no
more false alarms on 20 null seeds than the stated rate allows. Everything SYNTHETIC."""
import json

import numpy as np
import pytest

from machdyn.diagnose import EFFECTS
from machdyn.diagnose._suite import (CASES, F_CYCLE_HZ, SuiteCase, build_case, effect_rms,
                                     null_recording, run_case, run_suite, score_table_markdown,
                                     suite_report_rows, write_suite, _paper1)


def test_cases_cover_the_vocabulary_the_pairs_and_both_stories():
    assert len(CASES) >= 10 and len({c.name for c in CASES}) == len(CASES)
    effects = {c.effect for c in CASES}
    # every effect of the vocabulary once at least, but nonlinear_stiffness (issue 13): its
    # cases are out of sample (params/suites/diagnose_oos_paper1.yaml's cubic_spring, built
    # with the core's nonlinear_spring, not with the hypothesis) and the SYNTHETIC Duffing
    # bench (tests/test_diagnose_duffing_bench.py); and the gear effects of issue 12, whose
    # cases are on the gear pair (params/suites/diagnose_adams_gear.yaml)
    gear = {"mesh_stiffness_variation", "tooth_damage", "misalignment", "eccentricity"}
    assert effects == set(EFFECTS) - {"nonlinear_stiffness"} - gear
    # confusable pairs on the same place: backlash / hertz_contact on the cam-roller contact;
    # unmodelled_mode / profile_error both at 283 Hz (mode band and order 34 x 8.33 Hz)
    cam = {c.effect for c in CASES if c.place.get("element") == "cam_roller"}
    assert {"backlash", "hertz_contact"} <= cam
    mode = next(c for c in CASES if c.effect == "unmodelled_mode")
    lo, hi = mode.place["frequency_hz"]
    assert lo <= 34 * F_CYCLE_HZ <= hi and 275 >= lo and hi >= 290   # paper 1's 275-290 Hz
    # paper 2's story: the base model has a constant k3, the truth k3 over x2
    pds = next(c for c in CASES if c.effect == "position_dependent_stiffness")
    p1 = _paper1()
    assert isinstance(pds.base(p1).element("rod").params["stiffness"], float)
    assert pds.truth(p1).element("rod").params["stiffness"].over == "x2"
    assert {c.concealment for c in CASES} == {"snr", "interference"}


def test_tool_mode_case_is_paper1s_283hz_resonance_and_keeps_the_total_mass():
    # The truth of the 280 Hz case is the virtual bench's tool: 0.30 kg of m3 = 2.165 kg on
    # 0.78 MN/m -> sqrt(0.78e6 / 0.30) / 2 pi = 256.6 Hz uncoupled; coupled to y3 (2.165 - 0.30
    # kg) the linearised mode is 282.5-283.6 Hz over the stroke (docs/dalpiaz1992-reproduction.md).
    from machdyn.models import modal_analysis
    p1 = _paper1()
    truth = next(c for c in CASES if c.effect == "unmodelled_mode").truth(p1)
    assert sum(d.mass for d in truth.dofs) == pytest.approx(sum(d.mass for d in p1.dofs), rel=1e-12)
    f = modal_analysis(truth, at={"x2": 0.04}).frequencies_hz
    assert np.min(np.abs(f - 283.0)) < 1.5


def test_single_cycle_snr_is_below_one_and_the_noise_has_the_stated_sigma():
    # build_case sets sigma = effect RMS / snr; the recording minus the noise-free truth must
    # be that white noise: its sample standard deviation over n = 48000 samples has relative
    # standard error 1/sqrt(2n) = 0.3 %, so 2 % is > 6 standard errors.
    case = next(c for c in CASES if c.name == "backlash_g1_increased")
    base, rec, info = build_case(case, n_cycles=40)
    assert info["single_cycle_snr"] == pytest.approx(case.snr) and case.snr < 1
    from machdyn.diagnose._suite import SETTLE_CYCLES, _channel
    clean = _channel(case.truth(_paper1()), n_cycles=40, noise_sigma=0.0, seed=0,
                     settle_cycles=SETTLE_CYCLES)
    noise = np.asarray(rec.channels["signal"].data) - np.asarray(clean.channels["signal"].data)
    assert np.std(noise) == pytest.approx(info["noise_sigma"], rel=0.02)
    assert rec.synthetic and rec.channels["signal"].dof == "y3"
    # the effect is real: the truth differs from the base by the stated RMS, and the base
    # itself is not the truth (the RMS of truth - truth is 0)
    assert info["effect_rms"] > 0.05 * np.std(np.asarray(clean.channels["signal"].data))
    assert effect_rms(base, base) == 0.0


def test_masked_case_sine_is_stronger_than_the_effect_and_not_synchronous():
    case = next(c for c in CASES if c.concealment == "interference")
    _, rec, info = build_case(case, n_cycles=24)
    assert info["interference_amplitude"] > 2 * info["effect_rms"]       # masked: stronger
    order = case.interference_hz / F_CYCLE_HZ
    assert abs(order - round(order)) > 0.2                               # not a cycle harmonic
    # the sine is in the recording: its amplitude from a DFT at the exact frequency matches
    # (noise contributes sigma sqrt(2/n) = 0.6 m/s^2 per bin, so 5 % of 184 m/s^2 is > 15 sd)
    y = np.asarray(rec.channels["signal"].data)
    t = np.arange(y.size) / rec.fs_hz
    amp = 2 * abs(np.mean(y * np.exp(-2j * np.pi * case.interference_hz * t)))
    assert amp == pytest.approx(info["interference_amplitude"], rel=0.05)


def test_null_recording_is_the_model_plus_noise():
    rec = null_recording(3, n_cycles=24, noise_sigma=30.0)
    assert rec.synthetic and rec.speed_hz == pytest.approx(F_CYCLE_HZ)
    # a case whose truth is its base hides nothing: refused, naming the field
    from machdyn.errors import MachdynInputError
    with pytest.raises(MachdynInputError) as e:
        build_case(SuiteCase("same", "backlash", {}, lambda m: m), n_cycles=24)
    assert e.value.field == "truth" and "equals the base" in str(e.value)


def test_score_table_and_rows_from_a_table(tmp_path):
    from machdyn.diagnose._suite import CaseScore, NullScore, SuiteTable
    ok = CaseScore("a", "backlash", "cam_roller", "snr", 0.67, "missing_physics", "backlash",
                   "cam_roller", True, True, 0.2, 0.05, 0.75, True, 1.0)
    bad = CaseScore("b", "hertz_contact", "cam_roller", "snr", 0.67, "missing_physics",
                    "backlash", "cam_roller", False, False, 0.2, 0.15, 0.25, False, 1.0)
    # 20 nulls at alpha 0.01: binom.ppf(0.95, 20, 0.01) = 1 alarm consistent; 1/20 has the
    # Clopper-Pearson interval [0.0013, 0.249]
    nl = NullScore(20, 0.01, 1, 1, (0.0013, 0.249), 1, 1.0)
    table = SuiteTable([ok, bad], nl, 0.01)
    assert ok.passed and not bad.passed and nl.passed and not table.passed
    md = score_table_markdown(table)
    assert "| a |" in md and "PASS" in md and "FAIL" in md and "1/2 cases pass" in md
    rows = suite_report_rows(table)
    assert [r["verdict"] for r in rows] == ["reproduced", "not_reproduced", "reproduced"]
    files = write_suite(table, tmp_path)
    doc = json.loads(files["json"].read_text())
    assert doc["cases"][0]["passed"] is True and doc["nulls"]["named"] == 1
    assert json.loads(files["rows"].read_text())["rows"][0]["paper"] == "machdyn"


def test_cheapest_case_full_vocabulary_names_the_lever_damping():
    # make test's end-to-end case (~30 s on 2 cores; the others run in make validate): lever
    # damping c2 x 4 at single-cycle SNR 0.67, every hypothesis of the vocabulary tried.
    # Suite run: damping_factor 3.96 +- 0.06 (truth 4), held-out NRMSE 0.127 -> 0.038. The
    # factor must come within 5 % of 4 (the fit's statistical sd is 1.4 %; the rest is the
    # difference of the recording's and the fit's integration steps).
    case = next(c for c in CASES if c.name == "damping_change_lever")
    sc = run_case(case, jobs=2, max_steps=1)
    assert sc.passed, (sc.verdict, sc.named_effect, sc.named_place, sc.improvement)
    assert sc.params["damping_factor"][0] == pytest.approx(4.0, rel=0.05)
    assert sc.improvement >= 0.5


@pytest.mark.slow  # the full suite: all cases + 20 null seeds (benchmarks/diagnose_suite.py)
def test_full_suite_names_every_effect_and_keeps_the_false_alarm_rate(tmp_path):
    table = run_suite(jobs=2, null_seeds=range(20))
    write_suite(table, tmp_path)
    failed = [(c.name, c.named_effect, c.named_place, c.improvement) for c in table.cases
              if not c.passed]
    assert not failed, score_table_markdown(table)
    assert table.nulls.passed, score_table_markdown(table)


# ---------------------------------------------------------------- fixes the suite needed
def test_refine_offset_recovers_a_sub_sample_shift_within_its_bound():
    # A band-limited cycle shifted by 0.73 deg (0.53 of a 1.4-deg sample): the
    # cross-correlation maximum is found by Newton on the trigonometric polynomial, exact
    # without noise (1e-9 deg); with a 1 deg bound a 2.5 deg shift is clipped to the bound.
    from machdyn.diagnose._align import _shift_cycles, refine_offset
    m = 256
    th = 2 * np.pi * np.arange(m) / m
    model = np.cos(3 * th) + 0.5 * np.sin(17 * th + 0.4) + 0.2 * np.cos(40 * th)
    orders = np.arange(1, 60)
    for shift_deg in (0.73, -0.2):
        rec = _shift_cycles(model[None, :], np.deg2rad(shift_deg))[0]
        got = np.rad2deg(refine_offset(rec, model, orders, 3.0))
        assert got == pytest.approx(shift_deg, abs=1e-9)
    rec = _shift_cycles(model[None, :], np.deg2rad(2.5))[0]
    assert np.rad2deg(refine_offset(rec, model, orders, 1.0)) == pytest.approx(1.0, abs=1e-9)


def test_whitened_heldout_test_is_not_swamped_by_a_strong_non_synchronous_sine():
    # 40 cycles of 128 samples: effect = 0.3 cos(9 theta) + 0.6 cos(18 theta), noise sigma
    # 1, plus a sine of amplitude 6 at order 17.68 (its phase walks 0.68 cycle per cycle),
    # as in the suite's masked case (147.3 Hz next to fn1's orders). The plain per-cycle
    # improvement d_r carries the cross term 2 (C - B)(R_r - B) with the sine at order 18:
    # sd(d_r) ~ 2 x 0.6 x 6 x leakage ~ 2, so its mean 0.23 over 20 held-out cycles is
    # not significant (p ~ 0.3). Whitened, order 18 is weighted by its training scatter
    # (the sine's leakage) and order 9 carries the test: p at the resolution 1/(B+1).
    from machdyn.diagnose._fit import FitData, _sign_flip_p, _whitened_cycle_errors
    rng = np.random.default_rng(7)
    m, n = 128, 40
    th = 2 * np.pi * np.arange(m) / m
    truth = np.cos(3 * th) + 0.3 * np.cos(9 * th) + 0.6 * np.cos(18 * th)
    base = np.cos(3 * th)
    cyc = np.array([truth + rng.normal(0, 1, m) + 6 * np.sin(17.68 * (th + 2 * np.pi * r))
                    for r in range(n)])
    d = FitData(cyc[0::2], cyc[1::2], cyc[0::2].mean(0), cyc[1::2].mean(0), 1.0, 1.0, 60, 1)
    e_b, e_c = _whitened_cycle_errors(d, base, truth)
    ho = d.band(d.heldout_cycles)
    plain = np.mean((ho - d.band(base)) ** 2, axis=1) - np.mean((ho - d.band(truth)) ** 2, axis=1)
    p_w = _sign_flip_p(e_b - e_c, np.random.default_rng(1))
    p_plain = _sign_flip_p(plain, np.random.default_rng(1))
    assert p_w < 0.01 < 0.1 < p_plain
    # white noise alone (no sine): the whitened errors equal the plain mean squares within
    # the scatter of the per-order weights (20 training cycles: var estimates +-32 %)
    cyc0 = np.array([truth + rng.normal(0, 1, m) for _ in range(n)])
    d0 = FitData(cyc0[0::2], cyc0[1::2], cyc0[0::2].mean(0), cyc0[1::2].mean(0), 1.0, 1.0, 60, 1)
    e_b0, _ = _whitened_cycle_errors(d0, base, truth)
    plain0 = np.mean((d0.band(d0.heldout_cycles) - d0.band(base)) ** 2, axis=1)
    assert np.mean(e_b0) == pytest.approx(np.mean(plain0), rel=0.15)


# ---------------------------------------------------------------- paper 1's story, fast
@pytest.fixture(scope="module")
def tool_case():
    from machdyn.diagnose import diagnose
    case = next(c for c in CASES if c.name == "unmodelled_mode_280hz")
    base, rec, info = build_case(case)
    res = diagnose(base, rec, max_steps=0, progress=False)          # align + locate only
    return case, base, rec, res


def test_tool_mode_is_located_by_its_excess_although_fn1_dominates_the_residual(tool_case):
    # The tool pulls fn1 (~145 Hz, orders 16-18 at 8.33 Hz) down by ~2.7 %: that shift is
    # most of the residual, so the ordinary band statistic peaks at fn1 and the located band
    # spans the spectrum (the defect: unmodelled_mode proposed at 142 Hz). The recording's
    # *excess* over the model peaks at the tool's coupled mode, 283 Hz (order 34; +-2 orders).
    _, _, _, res = tool_case
    mm = res.mismatch
    strongest_hz = mm.orders[int(np.argmax(mm.z_band))] * mm.cycle_frequency_hz
    assert 130 < strongest_hz < 160
    assert any(b.hi_order - b.lo_order > 100 for b in mm.bands)        # one broad band
    top = mm.excess_peaks[0]
    assert top.lo_hz <= 283.0 <= top.hi_hz
    assert not any(b.lo_hz <= 145.0 <= b.hi_hz for b in mm.excess_peaks)


def test_tool_mode_refit_at_the_excess_peak_recovers_the_tool(tool_case):
    # One candidate of the diagnosis (unmodelled_mode on y3 at the top excess peak), fitted
    # as diagnose() fits it. The hypothesis family contains the truth exactly (mass split off
    # y3: f_a = sqrt(0.78e6/0.30)/2 pi = 256.6 Hz, mu = 0.30/2.165 = 0.1386, zeta = q_t
    # omega_a / 2 = 0.047), so the fit must return it within a few of its standard errors
    # (suite run: 256.9 +- 0.9 Hz, 0.1388 +- 0.0012, 0.047 +- 0.003) and more than halve the
    # held-out NRMSE (noise floor ~0.032 of 0.104).
    from machdyn.diagnose import fit_candidate, prepare_fit_data
    from machdyn.diagnose._fit import CyclePredictor
    from machdyn.diagnose.hypotheses import HYPOTHESES
    case, base, rec, res = tool_case
    al, mm = res.alignment, res.mismatch
    pred = res.predictor
    h = HYPOTHESES["unmodelled_mode"]
    sim = pred.run(base)
    place = next(p for p in h.places(base, mm, sim) if p.dofs == ("y3",)
                 and p.band_hz == (mm.excess_peaks[0].lo_hz, mm.excess_peaks[0].hi_hz))
    fit = fit_candidate("unmodelled_mode", place, h.parameters(base, place, sim), base, pred,
                        prepare_fit_data(al))
    assert fit.error is None
    truth = case.truth_params
    for name in ("mode_frequency", "mode_mass_ratio", "mode_damping_ratio"):
        v, sd = fit.params[name]["value"], fit.params[name]["std"]
        assert abs(v - truth[name]) < max(4 * sd, 0.02 * truth[name]), (name, v, sd)
    assert fit.heldout_nrmse_after < 0.5 * fit.heldout_nrmse_before
    assert fit.p_value < 0.01 and fit.bic_delta < 0
    # the coupled natural frequency of the fitted model is paper 1's 275-290 Hz
    from machdyn.diagnose._suite import mode_natural_frequencies
    f = mode_natural_frequencies(fit.model)
    assert np.any((f > 275) & (f < 290))
