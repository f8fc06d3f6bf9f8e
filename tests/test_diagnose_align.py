"""Diagnosis stage 1, alignment: cycle resampling under drift, angle offset, noise floor, lag,
bad inputs, and the metrics (NRMSE, effective sample size).

Synthetic signals throughout (machdyn.diagnose.synthetic_cycle_record): fs = 5000 Hz at a
mean 24.7 cycles/s is 202.4 samples per cycle (non-integer), so nothing passes by a lucky
alignment of cycles with samples.
"""
import numpy as np
import pytest
from scipy import stats

from machdyn.diagnose import (DEFAULT_MODEL_ORDERS, align_in_time, align_recording,
                              align_to_cycle, effective_sample_size, nrmse,
                              synthetic_cycle_record)
from machdyn.errors import MachdynInputError
from machdyn.io import Recording

F0 = 24.7
SPC = 128
STEP_DEG = 360.0 / SPC


def _model_cycle(shift_deg=0.0, n=SPC):
    """Analytic model cycle evaluated at theta + shift (i.e. the model's cycle starts early)."""
    phi = 2 * np.pi * np.arange(n) / n + np.deg2rad(shift_deg)
    return sum(a * np.cos(k * phi + p) for k, (a, p) in DEFAULT_MODEL_ORDERS.items())


def test_tach_follows_5_percent_drift_and_tsa_equals_model_cycle():
    rec = synthetic_cycle_record(seed=0, drift=0.05, noise_sigma=0.0, n_cycles=60.3)
    al = align_to_cycle(rec.recorded, rec.simulated, rec.fs_hz, tach=rec.tach,
                        samples_per_cycle=SPC, estimate_offset=False)
    # speed f0 (1 + 0.05 sin): slowest/fastest cycle within 0.3 % of f0 (1 -+ 0.05) -- a
    # cycle averages the speed over 1/60 of the drift period, which changes it by < 0.1 %
    lo, hi = al.cycle_frequency_range_hz
    assert lo == pytest.approx(F0 * 0.95, rel=3e-3)
    assert hi == pytest.approx(F0 * 1.05, rel=3e-3)
    # the noise-free TSA is the analytic model cycle: errors from the spline angle map and
    # band-limited interpolation only (tests/test_tsa.py bounds them at 1e-3 of O(1) values)
    np.testing.assert_allclose(al.recorded_tsa, _model_cycle(), atol=2e-3)
    assert al.nrmse < 2e-3
    # the orders every cycle keeps: ceil(64 * 0.95 / 1.05) - 1 = 57
    assert al.max_order == int(np.ceil(SPC / 2 * lo / hi)) - 1
    # averaging at the mean speed instead smears the drifting orders: the test can fail
    smeared = align_to_cycle(rec.recorded, rec.simulated, rec.fs_hz, speed_hz=F0,
                             samples_per_cycle=SPC, estimate_offset=False)
    assert nrmse(smeared.recorded_tsa, _model_cycle()) > 0.05


@pytest.mark.parametrize("shift_deg", [7.3, -151.9])
def test_offset_recovered_to_a_fraction_of_a_sample(shift_deg):
    # the model's cycle starts shift_deg early: recorded(theta) = model(theta - shift);
    # 7.3 deg = 2.6 samples and -151.9 deg (far away: the full-cycle search finds it)
    rec = synthetic_cycle_record(seed=4, n_cycles=100.3)
    al = align_to_cycle(rec.recorded, _model_cycle(shift_deg), rec.fs_hz, speed_hz=F0,
                        samples_per_cycle=SPC, simulated_domain="cycle")
    # the standard error from the cycle scatter is ~0.09 deg (noise 0.77/sqrt(100) per angle
    # on a model of RMS 1.6): the estimate must be within 0.1 sample spacing (0.28 deg) and
    # within 4 standard errors
    err = al.offset_deg - shift_deg
    assert abs(err) < 0.1 * STEP_DEG
    assert abs(err) < 4 * al.offset_std_deg
    assert 0.02 < al.offset_std_deg < 0.3
    # after the shift the model matches: NRMSE = TSA noise / signal RMS (0.077/1.65 = 0.047)
    assert al.nrmse < 0.06
    # a bounded search that excludes the truth cannot find it
    if abs(shift_deg) > 20:
        bounded = align_to_cycle(rec.recorded, _model_cycle(shift_deg), rec.fs_hz, speed_hz=F0,
                                 samples_per_cycle=SPC, simulated_domain="cycle", max_offset_deg=20)
        assert abs(bounded.offset_deg) <= 20 + 1e-9
        assert bounded.nrmse > 0.5


def test_noise_floor_is_cycle_scatter_over_sqrt_n_including_model_scatter():
    sigma, n_cyc = 0.8, 200
    rec = synthetic_cycle_record(seed=7, noise_sigma=sigma, n_cycles=n_cyc + 0.4)
    al = align_to_cycle(rec.recorded, rec.model_cycle, rec.fs_hz, speed_hz=F0,
                        samples_per_cycle=SPC, simulated_domain="cycle")
    # white noise through the resampler's ideal low-pass at 64 * 24.7 Hz keeps the fraction
    # 2 f_cut / fs of its variance (machdyn.signal._tsa docstring); per angle the N cycle
    # values are independent, so var(floor**2 * N) / sigma_eff**2 ~ chi2(N - 1) / (N - 1):
    # the mean over 128 angles is within +-3.5 % (4 sd of a mean of 128 such values)
    frac = 2 * al.anti_alias_cutoff_hz / rec.fs_hz
    expected = sigma ** 2 * frac / al.n_cycles
    assert np.mean(al.noise_floor ** 2) == pytest.approx(expected, rel=0.035)
    # a model with run-to-run scatter (40 cycles, sigma 0.5 white per angle sample) adds
    # 0.25 / 40 per angle sample
    sim = rec.model_cycle + np.random.default_rng(1).normal(0, 0.5, (40, SPC))
    al2 = align_to_cycle(rec.recorded, sim, rec.fs_hz, speed_hz=F0, samples_per_cycle=SPC,
                         simulated_domain="cycle", estimate_offset=False)
    # the model rows lose the orders above max_order (62 of 64 kept): fraction 63/64 of 0.25
    model_term = 0.25 * (2 * al2.max_order + 1) / SPC / 40
    # chi2 over 39 dof x 128 angles, model orders pooled: 5 %
    assert np.mean(al2.noise_floor ** 2) == pytest.approx(expected + model_term, rel=0.05)


def test_two_cycles_per_revolution():
    # a tach once per shaft revolution; the machine cycle repeats twice per revolution
    rec = synthetic_cycle_record(seed=0, noise_sigma=0.0, n_cycles=40.3, speed_hz=F0)
    theta2 = 2 * rec.cycle_angle_rad              # cycle angle when cycles_per_rev = 2
    x = sum(a * np.cos(k * theta2 + p) for k, (a, p) in DEFAULT_MODEL_ORDERS.items())
    al = align_to_cycle(x, x, rec.fs_hz, tach=rec.tach, samples_per_cycle=64, cycles_per_rev=2)
    # tach edges where theta = 2 pi m, m = 1 ... 40 (theta = 0 at t = 0 is no crossing):
    # 39 full revolutions = 78 cycles
    n_rev = int(np.floor(rec.cycle_angle_rad[-1] / (2 * np.pi))) - 1
    assert al.n_cycles == 2 * n_rev
    np.testing.assert_allclose(al.recorded_tsa, _model_cycle(n=64), atol=2e-3)
    assert al.cycle_frequency_hz == pytest.approx(2 * F0, rel=1e-3)


def test_time_alignment_lag_and_blocks():
    rng = np.random.default_rng(3)
    fs, n = 1000.0, 20000
    # band-limited random signal (low-pass at 100 Hz), delayed by 12.4 samples (Fourier shift)
    spec = np.fft.rfft(rng.normal(size=n))
    f = np.fft.rfftfreq(n, 1 / fs)
    spec[f > 100] = 0
    lag = 12.4
    sim = np.fft.irfft(spec, n)
    recd = np.fft.irfft(spec * np.exp(-2j * np.pi * f * lag / fs), n)
    al = align_in_time(recd, sim, fs, max_lag_s=0.05, n_blocks=16)
    # parabolic refinement of the cross-correlation peak (width ~ fs/200 = 5 samples): the
    # bias of a parabola on a sinc-like peak is below 0.1 sample
    assert al.lag_s * fs == pytest.approx(lag, abs=0.1)
    assert al.residual_blocks.shape == (16, al.recorded.size // 16)
    assert al.recorded.size == n - 12


def _recording(x, fs, **kw):
    return Recording.from_arrays(fs, {"acc": x}, quantities={"acc": "acceleration"},
                                 units={"acc": "m/s^2"}, synthetic=True, source="test", **kw)


def test_bad_inputs_raise_one_clear_error():
    rec = synthetic_cycle_record(seed=0, n_cycles=40.3)
    fs = rec.fs_hz
    bad = rec.recorded.copy()
    bad[100] = np.nan
    with pytest.raises(MachdynInputError) as e:
        align_to_cycle(bad, rec.simulated, fs, speed_hz=F0)
    assert e.value.field == "recorded" and "NaN" in e.value.what and e.value.fix

    short = rec.recorded[: int(10.5 / F0 * fs)]            # 10 full cycles < 16
    with pytest.raises(MachdynInputError) as e:
        align_to_cycle(short, short, fs, speed_hz=F0)
    assert e.value.field == "speed_hz" and "10 full cycle" in e.value.what
    assert "16 cycles" in e.value.fix
    tach_short = rec.tach[: int(0.6 / F0 * fs)]             # shorter than one cycle
    with pytest.raises(MachdynInputError) as e:
        align_to_cycle(rec.recorded[:tach_short.size], rec.simulated[:tach_short.size], fs,
                       tach=tach_short)
    assert e.value.field == "tach"

    with pytest.raises(MachdynInputError) as e:                 # 5000 Hz < 2 x 3000 Hz
        align_to_cycle(rec.recorded, rec.simulated, fs, speed_hz=F0, band_hz=3000.0)
    assert e.value.field == "fs_hz" and "twice the band" in e.value.what and "2500" in e.value.fix

    with pytest.raises(MachdynInputError) as e:                 # 64 samples: orders <= 31 = 766 Hz
        align_to_cycle(rec.recorded, rec.simulated, fs, speed_hz=F0, band_hz=1500.0,
                       samples_per_cycle=64)
    assert e.value.field == "samples_per_cycle"

    with pytest.raises(MachdynInputError) as e:
        align_to_cycle(rec.recorded, rec.simulated, fs)
    assert e.value.field == "speed_hz" and "align_in_time" in e.value.fix
    with pytest.raises(MachdynInputError) as e:
        align_to_cycle(rec.recorded, rec.simulated, fs, speed_hz=F0, tach=rec.tach)
    assert "exactly one" in e.value.what
    with pytest.raises(MachdynInputError) as e:
        align_to_cycle(rec.recorded, rec.simulated[:-5], fs, speed_hz=F0)
    assert e.value.field == "simulated" and "simulated_domain='cycle'" in e.value.fix

    r = _recording(rec.recorded, fs, speed_hz=F0, dofs={"acc": "x_case"})
    with pytest.raises(MachdynInputError) as e:
        align_recording(r, "acc", rec.simulated, simulated_unit="m")
    assert e.value.field == "channels.acc.unit"
    with pytest.raises(MachdynInputError) as e:
        align_recording(r, "acc", rec.simulated, simulated_dof="x_cam")
    assert e.value.field == "channels.acc.dof"
    with pytest.raises(MachdynInputError) as e:
        align_recording(r, "vel", rec.simulated)
    assert e.value.field == "channel" and "acc" in e.value.what


def test_align_recording_uses_the_recordings_speed():
    rec = synthetic_cycle_record(seed=2, n_cycles=40.3)
    r = _recording(rec.recorded, rec.fs_hz, speed_hz=F0)
    al = align_recording(r, "acc", rec.simulated, samples_per_cycle=SPC)
    assert al.n_cycles == 40 and al.cycle_frequency_hz == pytest.approx(F0)


def test_nrmse_exact_on_constructed_signals():
    theta = 2 * np.pi * np.arange(256) / 256
    recorded = np.cos(theta)                                # RMS 1/sqrt(2)
    # residual 0.1 cos: RMS 0.1/sqrt(2) -> exactly 0.1
    assert nrmse(recorded, 0.9 * np.cos(theta)) == pytest.approx(0.1, rel=1e-12)
    # residual 0.3 sin, orthogonal on the full cycle: 0.3
    assert nrmse(recorded, recorded + 0.3 * np.sin(theta)) == pytest.approx(0.3, rel=1e-12)
    # predicting zero gives 1 by definition
    assert nrmse(recorded, np.zeros_like(recorded)) == pytest.approx(1.0)
    with pytest.raises(MachdynInputError):
        nrmse(np.zeros(8), np.ones(8))


@pytest.mark.parametrize("rho", [0.0, 0.6, 0.9])
def test_effective_sample_size_of_ar1(rho):
    # AR(1) x_t = rho x_{t-1} + w_t: rho_k = rho**k, so n_eff(mean) -> n (1 - rho)/(1 + rho)
    # and n_eff(variance) -> n (1 - rho**2)/(1 + rho**2) (Bayley & Hammersley 1946)
    n = 100_000
    rng = np.random.default_rng(11)
    w = rng.normal(size=n)
    from scipy.signal import lfilter
    x = lfilter([1.0], [1.0, -rho], w)
    # estimator spread: the summed autocorrelation over ~2/(1-rho) lags has relative sd
    # ~ sqrt(2 L / n) * (1+rho)/(1-rho)-ish: < 4 % at rho 0.9, n 1e5; 8 % tolerance
    assert effective_sample_size(x) == pytest.approx(n * (1 - rho) / (1 + rho), rel=0.08)
    assert effective_sample_size(x, kind="variance") == pytest.approx(
        n * (1 - rho ** 2) / (1 + rho ** 2), rel=0.08)


def test_effective_sample_size_predicts_spread_of_the_mean():
    # independent check: 400 AR(1) records (rho 0.8, n 2000): the spread of their means
    # is sigma_x / sqrt(n_eff); chi2 bound on the sample variance of 400 means (99.9 %)
    rho, n, m = 0.8, 2000, 400
    from scipy.signal import lfilter
    x = lfilter([1.0], [1.0, -rho], np.random.default_rng(5).normal(size=(m, n)), axis=1)
    n_eff = np.median([effective_sample_size(r) for r in x[:50]])
    var_means = np.var(x.mean(axis=1), ddof=1)
    predicted = np.var(x) / n_eff
    lo, hi = stats.chi2.ppf([0.0005, 0.9995], m - 1) / (m - 1)
    # + 10 % for the spread of the n_eff estimate itself
    assert 0.9 * lo < var_means / predicted < 1.1 * hi


def test_rotating_inputs_repeat_at_the_cycle_modulo_whole_turns():
    # paper 2's motor pulley turns twice per camshaft revolution (constant speed): its angle
    # grows, but the machine repeats. Half a turn per cycle more does not repeat; a linear
    # drift of a translational input does not either.
    from machdyn.diagnose._diagnose import _check_periodic
    from machdyn.errors import MachdynInputError
    from machdyn.models.laws import ConstantSpeedLaw
    from machdyn.models.model import Dof, Input, Model
    f_cycle = 6500.0 / 60.0

    def model(kind, turns_per_cycle):
        law = ConstantSpeedLaw(2 * np.pi * f_cycle * turns_per_cycle, 0.3)
        return Model("m", (Dof("x", "translational", 1.0),), inputs=(Input("phi0", kind, law),))

    _check_periodic(model("rotational", 2.0), f_cycle, None)
    _check_periodic(model("rotational", 1.0), f_cycle, None)
    for kind, turns in (("rotational", 2.5), ("translational", 2.0)):
        with pytest.raises(MachdynInputError, match="does not repeat"):
            _check_periodic(model(kind, turns), f_cycle, None)
