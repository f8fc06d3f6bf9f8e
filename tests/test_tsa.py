"""Time-synchronous averaging: tach edges, angle resampling, order recovery, noise reduction.

Every case uses a speed drifting 6 % over the record and fs / speed = 134.05... samples
per revolution (non-integer), so nothing passes by a lucky alignment of revolutions
with samples.
"""
import numpy as np
import pytest
from scipy import stats

from machdyn.errors import MachdynInputError
from machdyn.signal import angle_resample, tach_edge_times, time_synchronous_average

FS_HZ = 5000.0
DURATION_S = 4.0
SPEED0_HZ = 37.3            # 5000 / 37.3 = 134.05 samples per revolution
DRIFT = 0.06                # speed rises 6 % over the record
SAMPLES_PER_REV = 64
ORDERS = {1: (1.0, 0.3), 3: (0.5, -1.2), 7: (0.8, 2.0), 12: (0.3, 0.7)}   # order: (amplitude, phase)


def _shaft_angle(t):
    """theta(t) for speed f0 (1 + DRIFT t / T): 2 pi (f0 t + f0 DRIFT t^2 / 2T), rad."""
    return 2 * np.pi * SPEED0_HZ * (t + DRIFT * t ** 2 / (2 * DURATION_S))


def _true_edge_times(t_end):
    """Analytic times where theta = 2 pi m (roots of the quadratic), s."""
    a = SPEED0_HZ * DRIFT / (2 * DURATION_S)
    m = np.arange(0, 400)
    t = (-SPEED0_HZ + np.sqrt(SPEED0_HZ ** 2 + 4 * a * m)) / (2 * a)
    return t[t <= t_end]


def _record(noise_sigma=0.0, seed=0):
    t = np.arange(int(DURATION_S * FS_HZ)) / FS_HZ
    theta = _shaft_angle(t)
    x = sum(a * np.cos(k * theta + p) for k, (a, p) in ORDERS.items())
    noise = np.random.default_rng(seed).normal(0.0, noise_sigma, t.size) if noise_sigma else 0.0
    tach = np.tanh(3.0 * np.sin(theta))   # proximity-probe-like pulse, rising through 0 at theta = 2 pi m
    return t, x, x + noise, tach


def _true_revolution():
    phi = 2 * np.pi * np.arange(SAMPLES_PER_REV) / SAMPLES_PER_REV
    return sum(a * np.cos(k * phi + p) for k, (a, p) in ORDERS.items())


def test_tach_edges_are_subsample_exact_on_linear_ramps():
    # pulses with 5-sample linear rising ramps crossing the mid level at known
    # non-integer sample positions: linear interpolation is exact there (float rounding only)
    fs = 1000.0
    n = 5000
    crossings = 37.3 + np.arange(40) * 123.456          # samples
    idx = np.arange(n, dtype=float)
    tach = np.zeros(n)
    for c in crossings:
        ramp = np.clip((idx - c) / 5.0 + 0.5, 0.0, 1.0)  # 0 -> 1 over 5 samples, 0.5 at c
        fall = np.clip((idx - (c + 40)) / 5.0 + 0.5, 0.0, 1.0)
        tach += ramp - fall
    edges = tach_edge_times(tach, fs, threshold=0.5)
    np.testing.assert_allclose(edges, crossings / fs, atol=1e-12)


def test_tach_hysteresis_rejects_chatter():
    # slow sinusoidal tach (0 ... 1 V, rising 0.032 V per sample at the crossing) + noise
    # of sigma 0.05 V: without hysteresis the mid level is crossed several times per edge;
    # the default hysteresis (20 % of the 1-99 % span, about 0.22 V = 4.4 sigma) counts
    # every revolution once.
    fs = 2000.0
    t = np.arange(int(3.0 * fs)) / fs
    clean = 0.5 + 0.5 * np.sin(2 * np.pi * 20.3 * t)
    noisy = clean + np.random.default_rng(3).normal(0, 0.05, t.size)
    true_count = int(np.floor(t[-1] * 20.3))   # upward crossings at t = k / 20.3, k = 1, 2, ...
    assert tach_edge_times(noisy, fs).size == true_count
    assert tach_edge_times(noisy, fs, hysteresis=0.0).size > true_count   # the test can fail


def test_edges_of_drifting_tach_within_1e_3_sample():
    t, _, _, tach = _record()
    edges = tach_edge_times(tach, FS_HZ)
    true = _true_edge_times(t[-1])[1:]            # theta = 0 at t = 0 is not a crossing
    assert edges.size == true.size
    # tanh(3 sin theta) is odd about each crossing, so linear interpolation errs only at
    # third order in the sample step (0.047 rad): well below 1e-3 sample
    assert np.max(np.abs(edges - true)) * FS_HZ < 1e-3


def test_tsa_recovers_orders_under_drift_noise_free():
    _, x, _, tach = _record()
    res = time_synchronous_average(x, FS_HZ, samples_per_rev=SAMPLES_PER_REV,
                                   tach_times_s=tach_edge_times(tach, FS_HZ))
    # the average must equal the analytic revolution: residual errors come from the
    # spline angle map (speed is a smooth quadratic, spline error ~1e-6 rev) and the
    # band-limited interpolation (<1e-4): 1e-3 absolute on O(1) amplitudes
    np.testing.assert_allclose(res.average, _true_revolution(), atol=1e-3)
    for k, (a, p) in ORDERS.items():
        assert res.order_spectrum.amplitude[k] == pytest.approx(a, abs=1e-3)
        assert res.order_spectrum.phase_rad[k] == pytest.approx(p, abs=1e-3)
    assert res.n_revolutions == tach_edge_times(tach, FS_HZ).size - 1
    assert res.residual.shape == (res.n_revolutions, SAMPLES_PER_REV)
    assert res.angle_deg[1] == pytest.approx(360.0 / SAMPLES_PER_REV)


def test_tsa_without_tach_smears_drifting_orders():
    # the same record averaged as if the speed were constant (mean speed) loses order 12:
    # its phase slips by 2 pi * 12 * (drift) ... over the record -> amplitude well below 0.3
    _, x, _, _ = _record()
    mean_speed = SPEED0_HZ * (1 + DRIFT / 2)
    res = time_synchronous_average(x, FS_HZ, samples_per_rev=SAMPLES_PER_REV, speed_hz=mean_speed)
    assert res.order_spectrum.amplitude[12] < 0.5 * ORDERS[12][0]


def _noise_covariance_of_average(times, sigma2, corr_bandwidth_hz, variance_fraction):
    """Covariance of the noise in the TSA, (n_angle x n_angle).

    The resampled noise is stationary with autocovariance
    r(tau) = sigma2 * variance_fraction * sinc(corr_bandwidth_hz * tau):
    without anti-alias filter the band-limited interpolant of white noise has
    sinc(fs tau), variance fraction 1; with the ideal low-pass at f_cut it is
    sinc(2 f_cut tau) and fraction 2 f_cut / fs. Revolutions are disjoint in time
    (cross terms < |sinc| ~ 1/(pi 2 f_cut T_rev) ~ 0.005, neglected), so
    C_jk = (1/N^2) sum_r r(t_rj - t_rk).
    """
    n_rev = times.shape[0]
    dt = times[:, :, None] - times[:, None, :]
    r = sigma2 * variance_fraction * np.sinc(corr_bandwidth_hz * dt)
    return r.sum(axis=0) / n_rev ** 2


@pytest.mark.parametrize("anti_alias", [False, True])
def test_tsa_noise_variance_is_sigma2_over_n_within_chi2(anti_alias):
    sigma = 0.7
    _, x, xn, tach = _record(noise_sigma=sigma, seed=11)
    edges = tach_edge_times(tach, FS_HZ)
    res = time_synchronous_average(xn, FS_HZ, samples_per_rev=SAMPLES_PER_REV, tach_times_s=edges,
                                   anti_alias=anti_alias)
    clean = time_synchronous_average(x, FS_HZ, samples_per_rev=SAMPLES_PER_REV, tach_times_s=edges,
                                     anti_alias=anti_alias)
    err = res.average - clean.average               # the noise in the average, exactly (linear chain)
    if anti_alias:
        f_cut = res.resampled.anti_alias_cutoff_hz
        bandwidth, fraction = 2 * f_cut, 2 * f_cut / FS_HZ
    else:
        bandwidth, fraction = FS_HZ, 1.0
    cov = _noise_covariance_of_average(res.resampled.sample_times_s, sigma ** 2, bandwidth, fraction)
    # Q = sum_j err_j^2 is a Gaussian quadratic form: mean tr C, variance 2 tr C^2.
    # Satterthwaite: Q ~ g chi2(nu), g = tr C^2 / tr C, nu = (tr C)^2 / tr C^2
    # (nu < 64 because neighbouring angle samples are correlated by the sinc).
    tr, tr2 = np.trace(cov), np.sum(cov * cov)
    g, nu = tr2 / tr, tr ** 2 / tr2
    q = np.sum(err ** 2)
    lo, hi = stats.chi2.ppf([0.0005, 0.9995], nu)    # 99.9 % two-sided
    assert g * lo < q < g * hi, (q, g * lo, g * hi, nu)
    # the headline number: mean noise variance per angle sample = sigma^2 fraction / N
    expected = sigma ** 2 * fraction / res.n_revolutions
    assert tr / SAMPLES_PER_REV == pytest.approx(expected, rel=1e-12)
    # and the residual (revolutions - average) estimates sigma^2 fraction per sample:
    # var over N*n samples with (N-1) n dof (correlations widen it a little): 5 %
    assert np.var(res.residual - clean.residual) == pytest.approx(sigma ** 2 * fraction, rel=0.05)


def test_tsa_noisy_orders_within_statistical_bound():
    sigma = 0.7
    _, _, xn, tach = _record(noise_sigma=sigma, seed=5)
    res = time_synchronous_average(xn, FS_HZ, samples_per_rev=SAMPLES_PER_REV,
                                   tach_times_s=tach_edge_times(tach, FS_HZ))
    f_cut = res.resampled.anti_alias_cutoff_hz
    var_avg = sigma ** 2 * (2 * f_cut / FS_HZ) / res.n_revolutions
    # an order coefficient's real and imaginary parts carry noise of variance 2 var_avg / n:
    # 5 sigma bound on amplitude and on phase * amplitude
    sd = np.sqrt(2 * var_avg / SAMPLES_PER_REV)
    for k, (a, p) in ORDERS.items():
        assert abs(res.order_spectrum.amplitude[k] - a) < 5 * sd
        assert abs(np.angle(np.exp(1j * (res.order_spectrum.phase_rad[k] - p)))) < 5 * sd / a


def test_constant_speed_non_integer_samples_per_rev_and_anti_alias():
    # constant speed 31.7 Hz at fs 4000 Hz (126.18 samples/rev); a tone at order 45 lies
    # above the angle Nyquist (order 32 of 64 samples/rev) and would alias to order 19
    fs, speed = 4000.0, 31.7
    t = np.arange(int(3.0 * fs)) / fs
    theta = 2 * np.pi * speed * t
    x = 0.9 * np.cos(5 * theta + 0.4) + 0.5 * np.cos(45 * theta)
    res = time_synchronous_average(x, fs, samples_per_rev=64, speed_hz=speed)
    assert res.order_spectrum.amplitude[5] == pytest.approx(0.9, abs=1e-3)
    assert res.order_spectrum.phase_rad[5] == pytest.approx(0.4, abs=1e-3)
    assert res.order_spectrum.amplitude[19] < 1e-3          # removed by the anti-alias low-pass
    raw = time_synchronous_average(x, fs, samples_per_rev=64, speed_hz=speed, anti_alias=False)
    assert raw.order_spectrum.amplitude[19] == pytest.approx(0.5, abs=2e-3)   # aliased at full size
    assert res.n_revolutions == int(np.floor(t[-1] * speed))


def test_too_many_samples_per_rev_is_an_input_error():
    _, x, _, tach = _record()
    edges = tach_edge_times(tach, FS_HZ)
    # max speed 39.5 Hz: 128 samples/rev need 5060 Hz > 5000 Hz
    with pytest.raises(MachdynInputError) as info:
        angle_resample(x, FS_HZ, samples_per_rev=128, tach_times_s=edges)
    assert info.value.field == "samples_per_rev"
    assert "Nyquist" in str(info.value) and "samples_per_rev <= 126" in str(info.value)


def test_tach_and_speed_are_exclusive():
    with pytest.raises(MachdynInputError, match="exactly one"):
        angle_resample(np.zeros(1000), 1000.0, samples_per_rev=8)


def test_noise_in_average_helper_matches_independent_derivation():
    # machdyn.signal.noise_in_average (used by notebook sig02) against the derivation above
    from machdyn.signal import noise_in_average
    _, x, _, tach = _record()
    res = angle_resample(x, FS_HZ, samples_per_rev=SAMPLES_PER_REV,
                         tach_times_s=tach_edge_times(tach, FS_HZ))
    f_cut = res.anti_alias_cutoff_hz
    cov = _noise_covariance_of_average(res.sample_times_s, 0.49, 2 * f_cut, 2 * f_cut / FS_HZ)
    stat = noise_in_average(res, FS_HZ, 0.49)
    assert stat.variance_per_sample == pytest.approx(0.49 * 2 * f_cut / FS_HZ / res.revolutions.shape[0])
    assert stat.chi2_dof == pytest.approx(np.trace(cov) ** 2 / np.sum(cov * cov), rel=1e-9)
    assert 20 < stat.chi2_dof < SAMPLES_PER_REV         # correlated neighbours: fewer dof
