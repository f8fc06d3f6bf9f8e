"""Diagnosis stage 1, locate: a hidden effect below single-cycle noise is found after TSA, in
the right window and band, also under 5 % speed drift and when masked by a 10x stronger
non-synchronous sine; the interference is not reported; the residual scalogram marks it.

The effect: a Tukey-tapered (20 %) burst of cycle order 40 (988 Hz at 24.7 cycles/s) confined
to 35-50 deg of the cycle, peak amplitude 0.3 against white noise of sigma 1, i.e. a
single-cycle SNR (peak / noise sigma) of 0.3. After the resampler's low-pass (fraction 0.6 of
the variance kept) and the TSA over 300 cycles, the per-angle noise is 0.77/sqrt(300) =
0.045, so the burst's envelope stands at z ~ 0.3 / (0.045 sqrt 2) ~ 4.7 against a
max-statistic threshold of ~2.9 (alpha = 0.05, 128 angles).
"""
import numpy as np
import pytest

from machdyn.diagnose import (align_in_time, align_to_cycle, locate_mismatch,
                              residual_scalogram, synthetic_cycle_record)
from machdyn.errors import MachdynInputError

F0 = 24.7
SPC = 128
EFFECT = dict(effect_amplitude=0.3, effect_order=40.0, effect_window_deg=(35.0, 50.0))
ALPHA = 0.05


def _windows_deg(mm):
    return [(w.start_deg, w.end_deg) for w in mm.windows]


def _assert_found(mm, f_effect_hz):
    assert len(mm.windows) == 1, _windows_deg(mm)
    w = mm.windows[0]
    # window edges within 3 deg of the truth: the threshold is crossed where the taper
    # (1.5 deg long at each end) and the band-limited envelope (order <= 57 resolves ~3 deg)
    # have risen to threshold/peak ~ 0.6 of the burst
    assert w.start_deg == pytest.approx(35.0, abs=3.0)
    assert w.end_deg == pytest.approx(50.0, abs=3.0)
    assert w.start_s == pytest.approx(w.start_deg / 360 / mm.cycle_frequency_hz)
    assert any(b.lo_hz <= f_effect_hz <= b.hi_hz for b in mm.bands), mm.bands


@pytest.mark.parametrize("seed", [1, 2])
def test_effect_below_single_cycle_noise_found_under_drift_with_tach(seed):
    rec = synthetic_cycle_record(seed=seed, drift=0.05, **EFFECT)
    assert EFFECT["effect_amplitude"] / rec.noise_sigma < 1        # single-cycle SNR 0.3
    al = align_to_cycle(rec.recorded, rec.simulated, rec.fs_hz, tach=rec.tach,
                        samples_per_cycle=SPC)
    mm = locate_mismatch(al, false_alarm_rate=ALPHA, seed=seed)
    _assert_found(mm, 40 * al.cycle_frequency_hz)
    # invisible in one cycle: the measured single-cycle noise at the angle grid (floor x
    # sqrt(N)) is more than twice the burst's peak
    assert np.sqrt(al.n_cycles) * np.min(al.noise_floor) > 2 * EFFECT["effect_amplitude"]


def test_effect_masked_by_10x_nonsynchronous_sine_is_found_and_sine_not_reported():
    f_int = 17.37 * F0                  # 429 Hz, not a cycle harmonic (0.37 order off)
    rec = synthetic_cycle_record(seed=3, interference_amplitude=3.0, interference_hz=f_int,
                                 **EFFECT)
    al = align_to_cycle(rec.recorded, rec.model_cycle, rec.fs_hz, speed_hz=F0,
                        samples_per_cycle=SPC, simulated_domain="cycle")
    mm = locate_mismatch(al, false_alarm_rate=ALPHA, seed=3)
    _assert_found(mm, 40 * F0)
    # the interference (10x the effect) is not reported as a band of its own
    assert not any(b.lo_hz <= f_int <= b.hi_hz for b in mm.bands), mm.bands
    # without whitening the sine's power (4.5 sigma**2) sets the angle floor everywhere:
    # z ~ 0.3 / sqrt((0.6 + 4.5)/300 * 2) ~ 1.6 < threshold -- whitening is what finds it
    plain = locate_mismatch(al, false_alarm_rate=ALPHA, seed=3, whiten=False)
    assert not plain.windows


def test_statistics_are_studentised_on_a_null_recording():
    # on a null recording the angle statistic has unit mean square (exact sign-flip variance
    # with the (N-1)/N correction): mean of z**2 over 128 angles within 15 % (correlated
    # angles: ~ 60 effective, sd of the mean ~ 13 %... 4 sd would be 50 %; take the mean over
    # 4 records -> sd ~ 6 %, 15 % ~ 2.5 sd)
    vals = []
    for seed in range(4):
        rec = synthetic_cycle_record(seed=seed + 20, n_cycles=200.3)
        al = align_to_cycle(rec.recorded, rec.model_cycle, rec.fs_hz, speed_hz=F0,
                            samples_per_cycle=SPC, simulated_domain="cycle")
        mm = locate_mismatch(al, false_alarm_rate=ALPHA, seed=seed)
        vals.append(np.mean(mm.z_angle ** 2))
        vals.append(np.mean(mm.z_band ** 2))
    assert np.mean(vals) == pytest.approx(1.0, rel=0.15)


def test_residual_scalogram_marks_the_effect():
    rec = synthetic_cycle_record(seed=1, **EFFECT)
    al = align_to_cycle(rec.recorded, rec.model_cycle, rec.fs_hz, speed_hz=F0,
                        samples_per_cycle=SPC, simulated_domain="cycle")
    mm = locate_mismatch(al, false_alarm_rate=ALPHA, seed=1)
    sc = residual_scalogram(al, mm, n_replicates=8)
    assert sc.magnitude.shape == (sc.frequency_hz.size, SPC)
    assert sc.significant.any()
    # the strongest cell relative to the noise floor sits in the burst: 35-50 deg, and at the
    # carrier 988 Hz within the wavelet's frequency resolution (cmor1.5-1.0: sigma_f = f/5.4,
    # i.e. +-2 sigma_f = +-37 %)
    ratio = sc.magnitude / sc.noise_floor
    i_f, i_a = np.unravel_index(np.argmax(ratio), ratio.shape)
    assert 35.0 <= sc.angle_deg[i_a] <= 50.0
    assert sc.frequency_hz[i_f] == pytest.approx(40 * F0, rel=0.37)
    assert sc.significant[i_f].any()
    # cells far from the burst are not marked
    assert not sc.significant[:, (sc.angle_deg > 90) & (sc.angle_deg < 330)].any()


def test_time_domain_burst_located_in_a_non_cyclic_record():
    # no cycle, no averaging: residual = white noise (sigma 1) + one Gaussian-enveloped burst
    # (peak 3 sigma, envelope sd 20 ms, 200 Hz) at 6.0 s; the octave band 125-250 Hz keeps a
    # quarter of the noise power (analytic envelope RMS 0.71), so the burst stands at ~4.2
    fs, n = 1000.0, 10_000
    # (seed 8's noise holds a 5 %-level false alarm at 4.58 s -- the rate is what
    # tests/test_diagnose_calibration.py checks -- so this test uses seed 9)
    rng = np.random.default_rng(9)
    t = np.arange(n) / fs
    model = np.sin(2 * np.pi * 3.1 * t)
    burst = 3.0 * np.exp(-0.5 * ((t - 6.0) / 0.02) ** 2) * np.cos(2 * np.pi * 200 * t)
    recorded = model + burst + rng.normal(0, 1, n)
    mm = locate_mismatch(align_in_time(recorded, model, fs), false_alarm_rate=ALPHA, seed=0)
    assert len(mm.windows) == 1, mm.windows
    # the envelope exceeds the threshold within ~1 sd (20 ms) of its peak; the band grid
    # samples the envelope every 4 ms
    assert mm.windows[0].peak_s == pytest.approx(6.0, abs=0.02)
    assert 5.95 < mm.windows[0].start_s <= mm.windows[0].end_s < 6.05
    assert any(b.lo_hz <= 200.0 <= b.hi_hz for b in mm.bands)
    assert mm.to_dict()["windows_deg"] is None


def test_locate_rejects_bad_settings():
    rec = synthetic_cycle_record(seed=0, n_cycles=40.3)
    al = align_to_cycle(rec.recorded, rec.model_cycle, rec.fs_hz, speed_hz=F0,
                        samples_per_cycle=SPC, simulated_domain="cycle")
    with pytest.raises(MachdynInputError) as e:
        locate_mismatch(al, false_alarm_rate=0.01, n_boot=100)   # 1 replicate beyond threshold
    assert e.value.field == "n_boot" and "500" in e.value.fix
    with pytest.raises(MachdynInputError) as e:
        locate_mismatch(al, false_alarm_rate=0.0)
    assert e.value.field == "false_alarm_rate"
    with pytest.raises(MachdynInputError) as e:
        locate_mismatch(rec.recorded)
    assert e.value.field == "alignment"


def test_excess_peak_finds_a_weak_missing_line_under_a_stronger_shifted_component():
    # The "machine" has the model's orders, but order 11 is shifted in phase by 1.2 rad (a
    # shifted existing mode: residual amplitude 2 * 0.4 * sin(0.6) = 0.45, same recorded
    # amplitude as the model's), plus a line at order 27 (667 Hz) of amplitude 0.08 the
    # model lacks altogether. The ordinary band statistic peaks at order 11; the excess
    # statistic (|mean R| - |S|) / sd is ~0 there (equal amplitudes) and ~14 at order 27:
    # per-order amplitude noise sigma sqrt(2 / 202) / sqrt(300) = 0.0081 (x the resampler's
    # low-pass), 0.08 / 0.0081 = 10-14 against a family-wise threshold of ~3.5.
    from machdyn.diagnose._synthetic import DEFAULT_MODEL_ORDERS, _model
    truth = dict(DEFAULT_MODEL_ORDERS)
    truth[11] = (0.4, 0.7 + 1.2)
    truth[27] = (0.08, 0.5)
    rec = synthetic_cycle_record(seed=5, model_orders=truth)
    phi = 2 * np.pi * np.arange(SPC) / SPC
    al = align_to_cycle(rec.recorded, _model(phi, DEFAULT_MODEL_ORDERS), rec.fs_hz, speed_hz=F0,
                        samples_per_cycle=SPC, simulated_domain="cycle", max_offset_deg=1.0)
    mm = locate_mismatch(al, false_alarm_rate=ALPHA, seed=5)
    assert mm.significant
    strongest = int(mm.orders[int(np.argmax(mm.z_band))])
    assert strongest == 11                                   # the shifted component dominates
    peaks = mm.excess_peaks
    assert peaks and peaks[0].lo_order <= 27 <= peaks[0].hi_order
    assert peaks[0].peak_hz == pytest.approx(27 * al.cycle_frequency_hz)
    assert not any(b.lo_order <= 11 <= b.hi_order for b in peaks)
    # a null recording locates nothing, hence proposes no peak
    null = synthetic_cycle_record(seed=6)
    al0 = align_to_cycle(null.recorded, null.model_cycle, null.fs_hz, speed_hz=F0,
                         samples_per_cycle=SPC, simulated_domain="cycle")
    assert locate_mismatch(al0, false_alarm_rate=ALPHA, seed=6).excess_peaks == ()
