"""Diagnosis of real recordings without a cycle (issue 5, stage 3): EMPS and BRFD.

Reference values:

* EMPS (Janot, Gautier & Brunot 2019, benchmark IDIM-LS): M = 95.1089 kg, Fv = 203.5034
  N s/m, Fc = 20.3935 N, offset = -3.1648 N, stated relative error 4.08 %. An independent
  method in this repo (tests/test_real_data_physics.py: linear least squares on filtered
  central-difference derivatives) gives [94.98, 410.75, -3.13] without Coulomb and
  [94.96, 206.45, 20.11, -3.17] with it.
* BRFD (provider README, and the play-operator least-squares fit of
  tests/test_real_data_physics.py): Coulomb friction behind a clearance of ~0.2 in total
  (0.21 / 0.17 in fitted at 1 Hz / 0.5 Hz), Coulomb level 8.8 / 9.7 kN, a residual ringing
  at 45-46 Hz after the gap model.

The fast tests pin the pieces (base refit, the Coulomb candidate's refit and held-out
score on the validation file, the locate step's false-alarm rate, bad input); the full
diagnoses with the whole vocabulary are ``slow`` (about 1 min each on 2 cores).
"""
import json

import numpy as np
import pytest
from scipy import stats
from scipy.signal import butter, filtfilt

from machdyn.diagnose import diagnose
from machdyn.diagnose._fit import resolve_target
from machdyn.diagnose._timedomain import (_prepare, diagnose_in_time, fit_base,
                                          fit_time_candidate, locate_in_time,
                                          white_noise_sigma)
from machdyn.diagnose.hypotheses import HYPOTHESES
from machdyn.errors import MachdynInputError
from machdyn.io import Recording, load_recording
from machdyn.io.converters import EMPS_REFERENCE_PARAMETERS as REF
from machdyn.models import load_model
from machdyn.paths import resolve

EMPS_MODEL = resolve("params/models/emps_mass_viscous.yaml")
BRFD_MODEL = resolve("params/models/brfd_spring_viscous.yaml")
EMPS_EST = resolve("data/real/emps/emps_estimation.csv")
EMPS_VAL = resolve("data/real/emps/emps_validation.csv")
BRFD_DIR = resolve("data/real/arts-friction-backlash")
EMPS_BAND_HZ = 20.0      # the motion's bandwidth; above it encoder quantisation x d^2/dt^2
BRFD_BAND_HZ = 100.0     # keeps the 45-46 Hz ringing of the rig inside the band
INCH_M = 0.0254


@pytest.fixture(scope="module")
def emps():
    model = load_model(EMPS_MODEL)
    rec = load_recording(EMPS_EST)
    target = resolve_target(model, rec, "force")
    data = _prepare(model, rec, target, EMPS_BAND_HZ, 20, all_train=True)
    vrec = load_recording(EMPS_VAL)
    vd = _prepare(model, vrec, resolve_target(model, vrec, "force"), EMPS_BAND_HZ, 10,
                  all_train=True)
    vd.heldout_blocks = vd.train_blocks
    data.validation = vd
    base = fit_base(data.model, data, EMPS_BAND_HZ)
    return model, rec, data, base


def _linear_ls_emps():
    """Independent method: the IDIM-LS regression of tests/test_real_data_physics.py."""
    rec = load_recording(EMPS_EST)
    b, a = butter(2, 20.0 / (rec.fs_hz / 2.0))
    q = filtfilt(b, a, rec["position_m"])
    v = np.gradient(q, 1.0 / rec.fs_hz)
    acc = np.gradient(v, 1.0 / rec.fs_hz)
    tau = filtfilt(b, a, rec["force"])
    s = slice(100, -100)
    theta, *_ = np.linalg.lstsq(np.column_stack([acc[s], v[s], np.ones_like(v[s])]), tau[s],
                                rcond=None)
    return theta


# ----------------------------------------------------------------------------- EMPS

def test_emps_base_refit_equals_the_linear_least_squares_of_the_same_model(emps):
    """The refitted mass + viscous model (simulated, driven by the measured position) is the
    linear regression tau = M qdd + Fv qd + offset by another route.

    Independent LS (2nd-order 20 Hz filter, central differences): [94.98, 410.75, -3.13];
    the diagnosis simulates with a 4th-order zero-phase 20 Hz filter on drive, force and
    prediction. Filter choices move the LS estimates by M 0.4 %, Fv 0.2 % (physics test), so
    1 % on M, 2 % on Fv, 0.3 N on the offset. Fv ~ 410 is twice the benchmark's 203.5: the
    base model absorbs the missing Coulomb term (the decisive check: > 1.8x).
    """
    _, _, _, base = emps
    m_ls, fv_ls, off_ls = _linear_ls_emps()
    assert base.values["carriage.mass"] == pytest.approx(m_ls, rel=0.01)
    assert base.values["viscous.damping"] == pytest.approx(fv_ls, rel=0.02)
    assert base.offset == pytest.approx(off_ls, abs=0.3)
    assert base.values["viscous.damping"] / REF["Fv_N_s_per_m"] > 1.8


def test_emps_coulomb_candidate_recovers_the_benchmark_and_validates(emps):
    """coulomb_friction on the carriage, refitted with M and Fv on DATA_EMPS and scored on
    DATA_EMPS_PULSES (the benchmark's protocol).

    Measured: Fc 20.45 +- 0.55 N, M 95.35 +- 0.33 kg, Fv 202.9 +- 7.5 N s/m, offset -3.17 N,
    held-out NRMSE 0.180 -> 0.070. Tolerances as in tests/test_real_data_physics.py (the
    benchmark's own fit has 4.08 % relative error; filter choices move M 0.4 %, Fv 2 %,
    Fc 1.5 %): 5 % on M, 10 % on Fv and Fc, 0.5 N on the offset; and each estimate within
    3 of its own standard errors + the benchmark's 4 % of the reference (the uncertainty
    must be honest, not tiny). Held-out: >= 50 % better (issue's proof criterion; measured
    61 %), significant at alpha = 0.01, BIC negative.
    """
    _, _, data, base = emps
    hyp = HYPOTHESES["coulomb_friction"]
    sim = data.predictor.run(base.model)
    where = [w for w in hyp.places(base.model, None, sim) if w.dofs == ("carriage",)][0]
    fit = fit_time_candidate("coulomb_friction", where, hyp.parameters(base.model, where, sim),
                             base, data, EMPS_BAND_HZ, seed=1)
    assert fit.error is None
    p = fit.params
    fc = p["seal_force"]["value"] + 0.0
    for name, ref, rel in (("carriage.mass", REF["M_kg"], 0.05),
                           ("viscous.damping", REF["Fv_N_s_per_m"], 0.10),
                           ("seal_force", REF["Fc_N"], 0.10)):
        v, sd = p[name]["value"], p[name]["std"]
        assert v == pytest.approx(ref, rel=rel), name
        assert sd is not None and 0 < sd < 0.1 * v, name
        assert abs(v - ref) < 3 * sd + 0.0408 * ref, name
    # the friction that grows with the drive force is not needed: mu at its lower bound
    assert p["friction_coefficient"]["value"] * 200.0 < 0.05 * fc
    assert p["offset"]["value"] == pytest.approx(REF["offset_N"], abs=0.5)
    assert fit.heldout_nrmse_after < 0.5 * fit.heldout_nrmse_before
    assert fit.p_value < 0.01 and fit.bic_delta < 0


def test_diagnose_dispatches_records_without_a_cycle_and_writes_the_report(tmp_path):
    """``diagnose()`` on a recording without speed/tach takes the time-domain path and
    writes a schema-valid report.json, report.md and the three figures (plumbing; the
    effect list is narrowed here only to keep it fast — the full-vocabulary runs are the
    slow tests)."""
    res = diagnose(EMPS_MODEL, EMPS_EST, channel="force", band_hz=EMPS_BAND_HZ,
                   validation=EMPS_VAL, effects=["coulomb_friction"],
                   max_steps=1, progress=False, out_dir=tmp_path)
    rep = json.loads((tmp_path / "report.json").read_text())
    assert rep["verdict"] == "missing_physics"
    assert rep["best"]["effect"] == "coulomb_friction"
    assert rep["mismatch"]["windows_deg"] is None and rep["mismatch"]["bands_hz"]
    assert rep["recording"]["synthetic"] is False
    md = (tmp_path / "report.md").read_text()
    assert "(measured)" in md and "Coulomb friction on carriage" in md
    for name in ("diagnose_fit.png", "diagnose_residual_spectra.png", "diagnose_ranking.png"):
        assert (tmp_path / name).stat().st_size > 10_000
    assert res.best.params["carriage.mass"]["value"] == pytest.approx(REF["M_kg"], rel=0.05)


# ----------------------------------------------------------------------------- locate

def test_white_noise_sigma_of_a_smooth_signal_plus_noise():
    """Second-difference estimate: a 3 Hz sine of amplitude 10 + white noise sigma = 0.05
    at 1 kHz (the sine's second difference is 10 (2 pi 3/1000)^2 = 0.0036, 7 % of the
    noise's sqrt(6) sigma = 0.12, and the median form is unbiased for Gaussian noise):
    within 5 % (the median of 10^4 chi^2_1 has ~2 % sampling error)."""
    rng = np.random.default_rng(3)
    t = np.arange(10_000) / 1000.0
    x = 10 * np.sin(2 * np.pi * 3 * t) + rng.normal(0, 0.05, t.size)
    assert white_noise_sigma(x) == pytest.approx(0.05, rel=0.05)


def test_locate_in_time_false_alarms_on_null_records_are_within_the_stated_rate():
    """20 null residuals (white Gaussian noise of the estimated level) at alpha = 0.05:
    Bonferroni over the three families is conservative, so at most binom.ppf(0.95, 20,
    0.05) = 3 alarms are consistent with the rate (measured: 0)."""
    alpha, fs, n = 0.05, 1000.0, 20_000
    alarms = 0
    for seed in range(20):
        r = np.random.default_rng(seed).normal(0, 1.3, n)
        mm = locate_in_time(r, fs, 20.0, white_noise_sigma(r), false_alarm_rate=alpha)
        alarms += bool(mm.significant)
    assert alarms <= stats.binom.ppf(0.95, 20, alpha)


def test_locate_in_time_finds_a_weak_line_and_its_time_window():
    """A 45.3 Hz decaying burst (between 1 Hz bins) at 7-8 s in white noise: the line is
    reported within one bin (1 Hz segments) and the window covers 7-8 s. Its in-band
    energy per segment is ~9x the noise's, far above the Bonferroni threshold."""
    fs, n = 1024.0, 16_384
    rng = np.random.default_rng(5)
    t = np.arange(n) / fs
    r = rng.normal(0, 1.0, n)
    burst = (t >= 7) & (t < 8)
    r[burst] += 3.0 * np.sin(2 * np.pi * 45.3 * t[burst])
    mm = locate_in_time(r, fs, 100.0, white_noise_sigma(r), false_alarm_rate=0.01)
    assert mm.significant
    lines = [b for b in mm.bands if b.lo_order is None]
    assert any(abs(b.peak_hz - 45.3) <= 1.0 for b in lines)
    assert any(w.start_s <= 7.5 <= w.end_s and w.end_s - w.start_s < 3.0 for w in mm.windows)


# ----------------------------------------------------------------------------- bad input

def _emps_like(n, fs=1000.0, drive_dof="load"):
    t = np.arange(n) / fs
    x = 0.1 * np.sin(2 * np.pi * 0.5 * t)
    f = 95 * np.gradient(np.gradient(x, t), t) + 400 * np.gradient(x, t)
    return Recording.from_arrays(fs, {"position_m": x, "force": f},
                                 quantities={"position_m": "position", "force": "force"},
                                 dofs={"position_m": drive_dof, "force": "load"},
                                 roles={"position_m": "drive", "force": "measure"},
                                 synthetic=True, source="test: synthetic EMPS-like record")


def test_bad_input_drive_channel_on_a_non_input():
    with pytest.raises(MachdynInputError) as e:
        diagnose(EMPS_MODEL, _emps_like(20_000, drive_dof="carriage"), channel="force",
                 band_hz=EMPS_BAND_HZ, progress=False)
    assert "not an input" in str(e.value) and "channels.position_m.dof" in str(e.value)


def test_bad_input_record_too_short_for_a_block_split():
    """2 s at a 20 Hz band: 20 blocks of >= 8 / 20 Hz = 0.4 s cannot fit."""
    with pytest.raises(MachdynInputError) as e:
        diagnose(EMPS_MODEL, _emps_like(2000), channel="force", band_hz=EMPS_BAND_HZ,
                 progress=False)
    assert "too short for a block split" in str(e.value) and "field 'time'" in str(e.value)


def test_bad_input_sample_rate_below_twice_the_band():
    with pytest.raises(MachdynInputError) as e:
        diagnose(EMPS_MODEL, _emps_like(20_000), channel="force", band_hz=600.0, progress=False)
    assert "below twice the band" in str(e.value) and "sample_rate_hz" in str(e.value)


# ----------------------------------------------------------------------------- full runs

@pytest.mark.slow
def test_emps_full_vocabulary_names_coulomb_friction_only():
    """Full vocabulary, iterated: EMPS -> coulomb_friction on the carriage and nothing
    else (measured: step 2's best candidates gain < 2 % held-out and are not named).
    Values and tolerances as in the fast candidate test."""
    res = diagnose(EMPS_MODEL, EMPS_EST, channel="force", band_hz=EMPS_BAND_HZ,
                   validation=EMPS_VAL, progress=False, jobs=2)
    assert res.verdict == "missing_physics"
    assert [s["effect"] for s in res.report["sequence"]] == ["coulomb_friction"]
    p = res.best.params
    assert p["carriage.mass"]["value"] == pytest.approx(REF["M_kg"], rel=0.05)
    assert p["viscous.damping"]["value"] == pytest.approx(REF["Fv_N_s_per_m"], rel=0.10)
    assert p["seal_force"]["value"] == pytest.approx(REF["Fc_N"], rel=0.10)
    assert res.best.heldout_nrmse_after < 0.5 * res.best.heldout_nrmse_before


@pytest.mark.slow
@pytest.mark.parametrize("stem", ["brfd_1hz", "brfd_0p5hz"])
def test_brfd_full_vocabulary_names_coulomb_friction_then_backlash(stem):
    """Full vocabulary, iterated, spring + viscous model; the band brake's normal force is
    held constant (applied band tension; physics of the device, not the answer).

    Expected (provider + tests/test_real_data_physics.py): Coulomb friction, then a
    clearance of ~0.2 in total (LS: 0.21 / 0.17 in; the play trades off against the
    engagement ramp, hence 0.15-0.25 in as in the LS test), Coulomb level 1.7-2.6 kip.
    Measured (1 Hz): coulomb_friction (held-out NRMSE 0.444 -> 0.237), backlash 0.175 in
    (0.237 -> 0.179), Fc 8.3 kN = 1.86 kip. A mode, if named, must be the rig's 45-46 Hz
    ringing (the residual below 10 Hz sits on drive harmonics), never forced.
    """
    res = diagnose_in_time(BRFD_MODEL, BRFD_DIR / f"{stem}.csv", channel="friction_force",
                           band_hz=BRFD_BAND_HZ, progress=False, jobs=2,
                           hold={"coulomb_friction.friction_coefficient": 1e-4})
    first, second = res.steps[0].decision, res.steps[1].decision
    assert first.verdict == "missing_physics" and first.best.effect == "coulomb_friction"
    # step 2: the clearance. With `nonlinear_stiffness` in the vocabulary (issue 13) a cubic
    # imitates the clearance's engagement ramp on the 1 Hz record (measured: backlash
    # 0.2483 -> 0.1873, BIC -54.9; cubic 0.2483 -> 0.1819, BIC -54.7): the decision rules
    # then report the tie as `ambiguous` (issue 13 section 2: better than a wrong name). The
    # right physics must be named or be among the tied, with its documented values.
    if second.verdict == "ambiguous":
        tied = {f.effect for f in second.tied}
        assert "backlash" in tied and tied <= {"backlash", "nonlinear_stiffness"}, tied
        clearance = next(f for f in second.tied if f.effect == "backlash")
    else:
        assert second.verdict == "missing_physics" and second.best.effect == "backlash"
        clearance = second.best
    seq = [first.best, clearance] + [s.decision.best for s in res.steps[2:]
                                     if s.decision.best is not None]
    gap = seq[1].params["clearance_total"]["value"] / INCH_M
    assert 0.15 <= gap <= 0.25
    fc_kip = seq[1].params["diag_friction_band.seal_force"]["value"] / 4448.2216152605
    assert 1.7 < fc_kip < 2.6
    assert seq[0].heldout_nrmse_after < 0.7 * seq[0].heldout_nrmse_before
    assert seq[1].heldout_nrmse_after < 0.9 * seq[1].heldout_nrmse_before
    for f in seq[2:]:
        if f.effect == "unmodelled_mode":
            assert 40.0 <= f.params["mode_frequency"]["value"] <= 50.0
