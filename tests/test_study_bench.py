"""Virtual bench of Dalpiaz & Maggiore (1992): paper model, truth model, bench runs (SYNTHETIC).

Reference values: Table 1 / Sect. 3.2 of the paper (natural-frequency ranges, the measured
275-290 Hz resonance), the acquisition chain's own realised frequency
response and noise specification, and the true cam angle (tach).
"""
import math

import numpy as np
import pytest

from machdyn.bench import AcquisitionChain, load_bench_params
from machdyn.errors import MachdynInputError
from machdyn.io import load_recording
from machdyn.models import natural_frequencies_over_stroke, simulate
from machdyn.signal import band_mean_psd, psd_welch, tach_edge_times
from machdyn.studies import (RunVariability, bench_case_structure, draw_run_variability,
                             fig3_comparison, paper_model, run_bench, truth_model)

FS_REC = 12800.0
D = 8          # 102.4 kHz simulation / 12.8 kHz recording


@pytest.fixture(scope="module")
def sound3():
    return run_bench("sound", n_revolutions=3, seed=3)


@pytest.fixture(scope="module")
def increased3():
    return run_bench("increased", n_revolutions=3, seed=3)


def test_truth_has_the_measured_second_resonance_and_keeps_fn1():
    # Sect. 3.2: the measured spectra show a second resonance at 275-290 Hz absent from the
    # model; the first one "corresponds to the numerical one" (~140 Hz). Linearised modes
    # over the stroke (21 positions of x2).
    _, f_truth = natural_frequencies_over_stroke(truth_model("sound"), "x2", 21)
    _, f_paper = natural_frequencies_over_stroke(paper_model("sound"), "x2", 21)
    in_band = (f_truth >= 275.0) & (f_truth <= 290.0)
    assert np.all(in_band.sum(axis=1) == 1)                  # one mode there at every position
    assert not np.any((f_paper > 200.0) & (f_paper < 400.0))  # the paper model has none
    # fn1 within 10 % of Table 1's 135-145 Hz (the issue's criterion) at every position,
    # and 0-4 % below the paper model's fn1: below its own resonance the flexibly mounted
    # tool (0.30 kg, uncoupled 257 Hz) adds m_t r^2/(1 - r^2) = 0.13 kg of effective mass at
    # r = 140/257, i.e. about -2.6 % on fn1 (measured -2.5 ... -3.0 %)
    assert np.all((f_truth[:, 0] > 0.9 * 135.0) & (f_truth[:, 0] < 1.1 * 145.0))
    ratio = f_truth[:, 0] / f_paper[:, 0]
    assert np.all((ratio > 0.96) & (ratio < 1.0))
    # a member-tip mode inside the 1-4 kHz band of high-frequency vibration (Sect. 3.2)
    assert np.all(np.any((f_truth > 2000.0) & (f_truth < 4000.0) & (f_truth > f_paper[:, -1:] * 1.2),
                         axis=1))


def test_conditions_set_table1_backlash_and_share_the_bench():
    # Table 1: g1' = 30 / 125 um; reduced g1 = g1' i (Eq. (2)), i = 0.85
    s, b = truth_model("sound", seed=4), truth_model("increased", seed=4)
    assert s.element("cam_roller").params["clearance_total"] == pytest.approx(30e-6 * 0.85, rel=1e-12)
    assert b.element("cam_roller").params["clearance_total"] == pytest.approx(125e-6 * 0.85, rel=1e-12)
    t = np.linspace(0.0, 0.24, 5001)
    xs, xb = s.inputs[0].law.evaluate(t), b.inputs[0].law.evaluate(t)
    assert all(np.array_equal(p, q) for p, q in zip(xs, xb))   # same profile deviations
    other = truth_model("sound", seed=5).inputs[0].law.evaluate(t)
    assert np.max(np.abs(other[2] - xs[2])) > 10.0                # another seed: other profile [m/s^2]
    # the truth's profile is not the model's (independent stream, same 1 um RMS: the
    # difference of two independent 0.85 um rms x0 deviations has ~1.2 um rms)
    xm = paper_model("sound", seed=4).inputs[0].law.evaluate(t)
    assert np.std(xs[0] - xm[0]) > 1e-7


def test_same_seed_identical_recording_and_shared_noise(sound3, increased3):
    again = run_bench("sound", n_revolutions=3, seed=3)
    for name in ("case_acc", "member_acc", "tach"):
        assert np.array_equal(again.recording[name], sound3.recording[name])
    # condition is not part of any random stream: same noise seeds, different signals
    for key in ("case_acquisition", "member_acquisition"):
        assert sound3.info[key].seed == increased3.info[key].seed
    assert not np.array_equal(sound3.true_case_acc, increased3.true_case_acc)
    other = run_bench("sound", n_revolutions=3, seed=4)
    assert other.info["case_acquisition"].seed != sound3.info["case_acquisition"].seed


def test_recording_is_labelled_synthetic_with_si_units(sound3, tmp_path):
    rec = sound3.recording
    assert rec.synthetic is True
    assert "synthetic" in rec.source.lower()
    assert rec.fs_hz == FS_REC and rec.tach_channel == "tach"
    assert rec.speed_hz == pytest.approx(500.0 / 60.0)
    assert rec.channels["case_acc"].unit == "m/s^2"
    assert rec.channels["member_acc"].unit == "m/s^2"
    assert rec.channels["tach"].unit == "V"
    assert rec.n_samples == 3 * 1536                         # 3 x 0.12 s at 12.8 kHz
    path = run_bench("sound", n_revolutions=3, seed=3, write_to=tmp_path / "b.csv").info["written"]
    back = load_recording(path)
    assert back.synthetic is True and "SYNTHETIC" in back.meta["notes"]
    for name in ("case_acc", "member_acc", "tach"):
        np.testing.assert_allclose(back[name], rec[name], rtol=1e-9, atol=1e-12)


def test_tach_edges_at_true_revolution_starts_within_a_sample():
    # 437 rpm: 1757.4 recording samples per revolution (non-integer), record start not
    # on a revolution start. True revolution starts: cam angle = 0 mod 360 deg, i.e.
    # k * 60/437 s in simulation time.
    rpm = 437.0
    run = run_bench("sound", speed_rpm=rpm, n_revolutions=4, seed=1)
    true = run.revolution_start_s
    period = 60.0 / rpm
    k = np.round((true + run.info["record_start_s"]) / period)
    np.testing.assert_allclose(true + run.info["record_start_s"], k * period, atol=1e-9)
    assert true.size == 4 or true.size == 3
    edges = tach_edge_times(run.recording["tach"], run.recording.fs_hz)
    assert edges.size == true.size
    assert np.max(np.abs(edges - true)) < 1.0 / FS_REC


def test_settle_revolutions_remove_the_start_up_transient():
    # without settling, revolution 1 differs from revolution 2 by > 10 % (the mechanism
    # starts at rest mid-backlash); after the 2 discarded revolutions the change is below
    # 5 % (measured 0.15 % sound, ~2 % increased, whose impacts stay slightly aperiodic)
    n = 1536
    raw = run_bench("sound", n_revolutions=2, seed=0, settle_revolutions=0).true_case_acc
    r = raw[:2 * n].reshape(2, n)
    assert np.std(r[1] - r[0]) > 0.1 * np.std(r[0])
    for cond in ("sound", "increased"):
        a = run_bench(cond, n_revolutions=2, seed=0).true_case_acc[:2 * n].reshape(2, n)
        assert np.std(a[1] - a[0]) < 0.05 * np.std(a[0])


def test_recorded_member_acc_equals_truth_through_the_chain(sound3):
    # Re-simulate the truth at the simulation rate over the whole run (settle revolutions
    # included, as the bench's chain sees them) and filter it with the chain's realised
    # filter cascade (scipy sosfilt, steady start, every D-th sample) -- the recorded
    # channel minus this must be the chain's noise: RMS = sqrt(white^2 + 1/f^2 + LSB^2/12)
    # = info.effective_noise_rms (0.057 m/s^2) within 10 % (4608 samples: the RMS of
    # white noise scatters ~1 %, the 1/f part more), with no part proportional to the signal.
    # And the chain's pass band |H| is flat to 0.5 dB over 20-4000 Hz (elliptic ripple
    # 0.1 dB, 40 kHz sensor +0.09 dB at 4 kHz, AC coupling -0.01 dB at 20 Hz), so the
    # recorded member acceleration equals the true one within noise + that filter error.
    from scipy import signal as sps
    p = load_bench_params()
    fs_sim = p["fs_simulation"]
    k0 = 2 * 1536
    n = sound3.recording.n_samples
    res = simulate(truth_model("sound", seed=3), ((k0 + n) * D + 2) / fs_sim,
                   output_rate_hz=fs_sim)
    xall = res.coordinate("member_tip", "acceleration")[:(k0 + n) * D]
    np.testing.assert_array_equal(xall[k0 * D::D], sound3.true_member_acc)
    chain = AcquisitionChain.from_params(p, "member_acc")
    sos = chain.sos(fs_sim)
    z, _ = sps.sosfilt(sos, xall, zi=sps.sosfilt_zi(sos) * xall[0])
    expected = z[::D][k0:]
    resid = sound3.recording["member_acc"] - expected
    info = sound3.info["member_acquisition"]
    assert np.std(resid) == pytest.approx(info.effective_noise_rms, rel=0.10)
    # no signal leaks into the residual: its regression coefficient on the expected signal
    # (a chain gain error) is < 1e-4. Noise alone gives ~1e-5 (0.056 m/s^2 of noise, whose
    # 1/f part correlates by chance with the few low cam harmonics of a ~214 m/s^2 rms
    # signal: measured 2e-6 ... 1.3e-5 over seeds 3, 4 and both conditions); a pass-band
    # error of 0.01 dB would already give 1.2e-3. (A correlation bound is the wrong
    # statistic here: the chance correlation of 1/f noise with a signal of ~10 dominant
    # harmonics scatters by ~0.03, not 1/sqrt(4608).)
    e0 = expected - expected.mean()
    assert abs(np.dot(resid - resid.mean(), e0) / np.dot(e0, e0)) < 1e-4
    # the check can fail: the truth one recording sample late is far outside
    late = sound3.recording["member_acc"] - np.roll(expected, 1)
    assert np.std(late) > 10 * info.effective_noise_rms
    f = np.linspace(20.0, 4000.0, 400)
    gain_db = 20 * np.log10(np.abs(chain.frequency_response(f, fs_sim)))
    assert np.max(np.abs(gain_db)) < 0.5


def test_case_level_calibrated_to_the_paper_sound_band_mean():
    # one paper number fixes the absolute level: Fig. 3 sound band mean 130-220 Hz =
    # 0.05 (m/s^2)^2/Hz (params/dalpiaz1992_bench.yaml case_level_calibration, fitted on
    # the mean of seeds 0-3). Seed-to-seed spread measured 4 %: tolerance 15 %.
    run = run_bench("sound", n_revolutions=20, seed=0)
    psd = psd_welch(run.recording["case_acc"], FS_REC, n_averages=18)
    assert band_mean_psd(psd.freqs_hz, psd.psd, 130.0, 220.0) == pytest.approx(0.05, rel=0.15)


@pytest.mark.parametrize("kwargs, field", [
    (dict(condition="worn"), "condition"),
    (dict(condition="sound", speed_rpm=-5.0), "speed_rpm"),
    (dict(condition="sound", n_revolutions=0), "n_revolutions"),
    (dict(condition="sound", seed=1.5), "seed"),
])
def test_bad_input_raises(kwargs, field):
    with pytest.raises(MachdynInputError) as exc:
        run_bench(**kwargs)
    assert exc.value.field == field
    assert "Fix:" in str(exc.value)


def test_truth_rod_bearings_are_locked_paper_model_keeps_table1_g2():
    # params/models/dalpiaz1992_truth.yaml rod_clearance_effective: 2 x the 1 um film floor;
    # the paper model keeps Table 1's g2 = 60 um (total backlash of the two rod bearings)
    assert truth_model("sound").element("rod").params["clearance_total"] == pytest.approx(2e-6, rel=1e-12)
    assert paper_model("sound").element("rod").params["clearance_total"] == pytest.approx(60e-6, rel=1e-12)


def _fn1_ring_rms(model, n_rev=3):
    # y3'' band-passed 100-200 Hz (4th-order Butterworth, zero phase) over the last revolution
    # after n_rev - 1 settling ones [m/s^2]
    from scipy import signal as sps
    fs = 12800.0
    res = simulate(model, n_rev * 0.12, output_rate_hz=fs)
    a = np.asarray(res.coordinate("y3", "acceleration"))[-int(0.12 * fs):]
    b, c = sps.butter(4, [100.0 / (fs / 2), 200.0 / (fs / 2)], "band")
    return float(np.std(sps.filtfilt(b, c, a)))


@pytest.mark.slow
def test_resolved_rod_squeeze_film_cushions_like_the_locked_joint():
    # Independent check of the truth's locked rod joint (~16 s): the paper model in the sound
    # condition with the rod's oil film resolved by Eq. (1) (squeeze_film of gap_contact) for
    # the conformal pin-in-bushing geometry -- equivalent-cylinder diameter 2 R^2 / C with
    # R = 10 mm, C = 15 um (g2/4), b = 20 mm, eta' = 30 mPa s; two bearings in series: each has
    # half the gap (film_scale 2) and the series damping is halved (damping_scale 0.5); film
    # floor 5 um (1 um would need dt ~ 2e-9 s). Measured over 4 revolutions (seed 1): g2 =
    # 60 um without film 43.5 m/s^2, resolved film 11.3, locked joint 2 um 17.6. Bounds: the
    # film removes more than half the rod-rattle ringing, and the locked joint is within a
    # factor 2 of the resolved film (the surrogate neither invents nor hides the effect).
    R, C = 10e-3, 15e-6
    film = {"viscosity": 0.030, "length": 20e-3, "diameter": 2 * R * R / C,
            "min_film_thickness": 5e-6, "film_scale": 2.0, "damping_scale": 0.5}
    base = paper_model("sound", seed=1)
    open_rms = _fn1_ring_rms(base)
    film_rms = _fn1_ring_rms(base.with_params("rod", squeeze_film=film))
    locked_rms = _fn1_ring_rms(base.with_params("rod", clearance_total=2e-6))
    assert film_rms < 0.5 * open_rms and locked_rms < 0.5 * open_rms
    assert 0.5 < film_rms / locked_rms < 2.0


# ---------------------------------------------------------------- Fig. 3 physics
def _reversal_closure_speeds(model, n_rev=3):
    """|x0' - x1'| [m/s] at the hardest cam-roller gap closure near each inertia reversal
    (35-50 ms and 85-100 ms of the last of ``n_rev`` simulated revolutions)."""
    fs = 102400.0
    n = int(round(n_rev * 0.12 * fs))
    res = simulate(model, (n + 2) / fs, output_rate_hz=fs)
    t, state = res.time_s[:n], res.state("cam_roller")[:n]
    v = res.coordinate("x0", "velocity")[:n] - res.coordinate("x1", "velocity")[:n]
    k = np.flatnonzero((state[1:] != 0) & (state[:-1] == 0)) + 1    # open -> closed
    k = k[t[k] >= (n_rev - 1) * 0.12]
    phase = t[k] - (n_rev - 1) * 0.12
    return [float(np.max(np.abs(v[k][(phase > lo) & (phase < hi)])))
            for lo, hi in ((0.035, 0.050), (0.085, 0.100))]


def test_reversal_impacts_close_the_gap_as_free_flight_predicts():
    # Fig. 3 physics (docs/dalpiaz1992-reproduction.md §2). At an inertia reversal (40 and
    # 90 ms, the middle of the 4-5-6-7 rise and return) the cam's acceleration passes
    # through zero with jerk J = 52.5 h / T^3 (h = 80 mm on x0, T = 40 ms at 500 rpm:
    # 65.6 km/s^3). The unloaded roller flies freely while the rib accelerates as J t, so
    # the relative displacement is J t^3 / 6 and the reduced gap g = g1' i closes at
    # v = J t^2 / 2 = 0.5 6^(2/3) g^(2/3) J^(1/3): 0.0577 m/s (30 um), 0.149 m/s (125 um),
    # ratio (125/30)^(2/3) = 2.59 (a constant-acceleration flight, v = sqrt(2 a g), would
    # give 2.04). Measured without profile deviation (the law alone): 0.069 / 0.064 and
    # 0.179 / 0.176 m/s, ratios 2.59 / 2.76, 11-20 % above the rigid values (the elastic
    # unloading of the mechanism adds to the relative velocity). Bounds: ratio within
    # 10 % of 2.59 (excludes 2.04 and a squeeze film that cushions the small gap much
    # more), absolute 1.0-1.35 x the rigid value. So the impact energy, ~ v^2, grows ~x7.
    i, h, T = 0.85, 0.080, 0.040
    J = 52.5 * h / T ** 3
    rigid = {c: 0.5 * 6 ** (2 / 3) * (g * i) ** (2 / 3) * J ** (1 / 3)
             for c, g in (("sound", 30e-6), ("increased", 125e-6))}
    v = {c: _reversal_closure_speeds(truth_model(c, seed=0, deviation_rms_m=0.0))
         for c in ("sound", "increased")}
    for a, b in zip(v["sound"], v["increased"]):
        assert b / a == pytest.approx((125 / 30) ** (2 / 3), rel=0.10)
    for c in v:
        assert all(1.0 < x / rigid[c] < 1.35 for x in v[c]), (c, v[c], rigid[c])


def test_oil_viscosity_factor_scales_the_squeeze_film_and_cushions_the_impact():
    # Eq. (1): c1' = 12 pi eta' b' (d'/4h')^1.5 is proportional to eta'; the factor must
    # act on eta' only. Physics: the film's time constant m1 / c1 (0.69 kg / ~180 N s/m at
    # mid-gap = 4 ms) is longer than the free flight across the sound gap ((6 g / J)^(1/3)
    # = 1.3 ms), so 4 x eta' must slow the sound closure a lot (measured 0.46 / 0.41 x)
    # and 0.25 x eta' speed it up (1.15 x): bounds < 0.6 and > 1.05.
    base = truth_model("sound", seed=0, deviation_rms_m=0.0)
    film = base.element("cam_roller").params["squeeze_film"]
    thick = truth_model("sound", seed=0, deviation_rms_m=0.0, oil_viscosity_factor=4.0)
    film4 = thick.element("cam_roller").params["squeeze_film"]
    assert film4["viscosity"] == pytest.approx(4.0 * film["viscosity"], rel=1e-12)
    assert {k: film4[k] for k in film if k != "viscosity"} == {k: film[k] for k in film
                                                              if k != "viscosity"}
    v1 = _reversal_closure_speeds(base)
    v4 = _reversal_closure_speeds(thick)
    v025 = _reversal_closure_speeds(truth_model("sound", seed=0, deviation_rms_m=0.0,
                                                oil_viscosity_factor=0.25))
    assert all(b < 0.6 * a for a, b in zip(v1, v4))
    assert all(b > 1.05 * a for a, b in zip(v1, v025))
    with pytest.raises(MachdynInputError) as exc:
        truth_model("sound", oil_viscosity_factor=0.0)
    assert exc.value.field == "oil_viscosity_factor"


def _closure_energy_per_rev(model, n_rev=4, settle=2):
    """Sum of (x0' - x1')^2 over the cam-roller gap closures per revolution [(m/s)^2]:
    (at the two inertia reversals, elsewhere)."""
    fs = 102400.0
    n = int(round((settle + n_rev) * 0.12 * fs))
    res = simulate(model, (n + 2) / fs, output_rate_hz=fs)
    t, state = res.time_s[:n], res.state("cam_roller")[:n]
    v = res.coordinate("x0", "velocity")[:n] - res.coordinate("x1", "velocity")[:n]
    k = np.flatnonzero((state[1:] != 0) & (state[:-1] == 0)) + 1
    k = k[t[k] >= settle * 0.12]
    phase = (t[k] - settle * 0.12) % 0.12
    rev = ((phase > 0.035) & (phase < 0.050)) | ((phase > 0.085) & (phase < 0.100))
    return np.sum(v[k][rev] ** 2) / n_rev, np.sum(v[k][~rev] ** 2) / n_rev


def test_truth_waviness_does_not_make_the_sound_roller_chatter():
    # Why the truth's cam deviation is the model's 1 um (params/models/dalpiaz1992_truth.yaml,
    # docs/dalpiaz1992-reproduction.md §2.1): nothing preloads the roller against a rib flank
    # in the dwells and near the reversals, so waviness can throw it across its backlash.
    # Measured, sound: closure energy away from the two reversal impacts / at them = 1.2
    # with 1 um, 4.9 with 2 um (the chatter that cut the Fig. 3 ratio to 3.24), 0.3 with no
    # deviation (seeds 0-2, 4 revolutions); per seed over 2 revolutions 1.0-1.35 (1 um) and
    # 3.1-10 (2 um), seeds 0-3. Bounds on seeds 0-1, 2 revolutions: < 2 for the truth's
    # deviation, > 3 at 2 um (so the test fails if the waviness is raised back).
    def ratio(dev):
        e = np.array([_closure_energy_per_rev(truth_model("sound", seed=s, deviation_rms_m=dev),
                                              n_rev=2) for s in range(2)]).mean(axis=0)
        return e[1] / e[0]
    assert ratio(None) < 2.0
    assert ratio(2e-6) > 3.0


@pytest.mark.slow
def test_fig3_ratio_inside_the_paper_tolerance_over_ten_seeds():
    # Fig. 3 / Sect. 2.2: band mean 130-220 Hz rises 0.05 -> 0.27, x5.4; tolerance +-30 %
    # (3.78-7.02). Measured 5.50 +- 0.45 (4.91-6.13) with the truth's 1 um deviation; 3.24
    # with 2 um (sound-roller chatter). ~30 s.
    cmp = fig3_comparison(range(10))
    assert 3.78 <= float(np.mean(cmp.ratio)) <= 7.02


# ---------------------------------------------------------------- run-to-run variability
def test_run_variability_draws_follow_the_bench_table():
    # 400 draws: the sample sd of 400 normal values scatters by 1/sqrt(2 x 399) = 3.5 %,
    # bound 12 % (3.4 sigma); the mean scatters by sd/20, bound sd/5 (4 sigma)
    p = load_bench_params()
    draws = [draw_run_variability(s, "sound", p) for s in range(400)]
    for field, key, to_z in (("speed_factor", "run_speed_sd", lambda x: x - 1.0),
                             ("oil_viscosity_factor", "run_oil_viscosity_log_sd", np.log),
                             ("case_damping_factor", "run_case_damping_log_sd", np.log),
                             ("case_sensitivity_factor", "run_case_sensitivity_sd",
                              lambda x: x - 1.0)):
        z = to_z(np.array([getattr(d, field) for d in draws]))
        assert np.std(z, ddof=1) == pytest.approx(p[key], rel=0.12), field
        assert abs(np.mean(z)) < p[key] / 5, field
    assert draw_run_variability(3, "sound") == draw_run_variability(3, "sound")
    assert draw_run_variability(3, "sound") != draw_run_variability(3, "increased")
    with pytest.raises(MachdynInputError) as exc:
        RunVariability(speed_factor=0.0)
    assert exc.value.field == "speed_factor" and "Fix:" in str(exc.value)


def test_run_variability_acts_where_it_should(sound3):
    # sensor gain: the case motion is unchanged and the recording scales by the gain; the
    # noise is added after the sensor (not scaled), so rec(1.1) - 1.1 rec(1) is only
    # -0.1 x noise + two quantisations: sqrt((0.1 x 0.0224)^2 + 2.21 x 0.0043^2) = 0.007
    # m/s^2; bound 0.012 (a gain error of 1 % would leave 0.02 of a ~2 m/s^2 signal)
    g = run_bench("sound", n_revolutions=3, seed=3,
                  variability=RunVariability(case_sensitivity_factor=1.1))
    np.testing.assert_array_equal(g.true_case_acc, sound3.true_case_acc)
    assert np.std(g.recording["case_acc"] - 1.1 * sound3.recording["case_acc"]) < 0.012
    # speed: the cam turns 3 % faster, tach edges 60/515 s apart (within a sample); the
    # recording keeps the nominal speed, the run the actual one
    f = run_bench("sound", n_revolutions=4, seed=3, variability=RunVariability(speed_factor=1.03))
    edges = tach_edge_times(f.recording["tach"], FS_REC)
    np.testing.assert_allclose(np.diff(edges), 60.0 / 515.0, atol=1.0 / FS_REC)
    assert f.speed_rpm == pytest.approx(515.0) and f.recording.speed_hz == pytest.approx(500 / 60)
    assert "run-to-run variability" in f.recording.meta["notes"]
    # case damping: every ratio scaled, frequencies and masses kept (the 130-220 Hz modes
    # that the diagnosis suite and Figs 7-8 / 10 rely on do not move)
    nom, damp = bench_case_structure(), bench_case_structure(damping_factor=1.3)
    np.testing.assert_allclose(damp.damping_ratios, 1.3 * nom.damping_ratios, rtol=1e-12)
    np.testing.assert_array_equal(damp.frequencies_hz, nom.frequencies_hz)
    np.testing.assert_array_equal(damp.modal_masses_kg, nom.modal_masses_kg)
    # default = frozen bench: variability=False is bit-identical to the nominal run
    again = run_bench("sound", n_revolutions=3, seed=3, variability=False)
    np.testing.assert_array_equal(again.recording["case_acc"], sound3.recording["case_acc"])
    assert again.info["variability"] == RunVariability()
    with pytest.raises(MachdynInputError) as exc:
        run_bench("sound", n_revolutions=1, variability="yes")
    assert exc.value.field == "variability"
