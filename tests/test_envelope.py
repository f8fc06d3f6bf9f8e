"""Envelope, squared-envelope spectrum and spectral-kurtosis band selection on signals
whose answer is known analytically (AM signal; periodic impacts ringing a resonance)."""
import numpy as np
import pytest
import scipy.signal as sps

from machdyn.errors import MachdynInputError
from machdyn.signal import (envelope, line_prominence_db, spectral_kurtosis_bands,
                            squared_envelope_spectrum)

FS = 20_000.0
N = 2 ** 15
T = np.arange(N) / FS
FC, FM, DEPTH, AMP = 3000.3, 97.3, 0.4, 2.0     # carrier and modulation between FFT bins


def _am():
    return AMP * (1 + DEPTH * np.cos(2 * np.pi * FM * T)) * np.cos(2 * np.pi * FC * T + 0.3)


def _interior(a):
    k = N // 20                                   # drop 5 % at each end (filter edge effects)
    return a[k:-k]


@pytest.mark.parametrize("method, tol", [("fft", 2e-3), ("butter", 2e-2)])
def test_envelope_recovers_modulation(method, tol):
    # truth: A (1 + m cos(2 pi fm t)). FFT band-pass: only leakage of the between-bin lines
    # beyond +-500 Hz (~800 bins, falls as 1/k^2 after mirror extension) is lost -> 2e-3 A;
    # Butterworth (order 4 forward-backward, 2-4 kHz): |H|^2 at fc +- fm differs from 1
    # by < 1 % -> 2 % of A
    band = (FC - 500, FC + 500) if method == "fft" else (2000.0, 4000.0)
    env = envelope(_am(), FS, band, method=method)
    truth = AMP * (1 + DEPTH * np.cos(2 * np.pi * FM * T))
    assert np.max(np.abs(_interior(env - truth))) < tol * AMP


def test_envelope_lowpass_removes_carrier_ripple():
    # without band-pass, a second carrier at 5 kHz beats with the first; a 1 kHz low-pass
    # of the envelope removes the 2 kHz beat: the envelope is again A (1 + m cos) within 2 %
    x = _am() + 0.1 * np.cos(2 * np.pi * 5000.0 * T)
    truth = AMP * (1 + DEPTH * np.cos(2 * np.pi * FM * T))
    raw = envelope(x, FS)
    smooth = envelope(x, FS, lowpass_hz=1000.0)
    assert np.max(np.abs(_interior(raw - truth))) > 0.05 * AMP       # beat present
    assert np.max(np.abs(_interior(smooth - truth))) < 0.02 * AMP


def test_ses_line_amplitudes_of_am_signal():
    # squared envelope A^2 (1 + m cos)^2 = A^2 (1 + m^2/2) + 2 m A^2 cos(w t) + m^2 A^2/2 cos(2 w t):
    # SES lines 2 m A^2 at fm and m^2 A^2 / 2 at 2 fm. fm is between bins: flattop window
    # reads within 0.01 dB (0.12 %); band-pass leakage adds < 0.3 %: tolerance 0.5 %
    ses = squared_envelope_spectrum(_am(), FS, (FC - 500, FC + 500), window="flattop")
    f, a = ses.freqs_hz, ses.amplitude
    near = lambda f0: a[np.abs(f - f0) <= 2 * ses.resolution_hz].max()
    assert near(FM) == pytest.approx(2 * DEPTH * AMP ** 2, rel=5e-3)
    assert near(2 * FM) == pytest.approx(DEPTH ** 2 * AMP ** 2 / 2, rel=5e-3)
    low = (f > 10) & (f < 1000)
    assert abs(f[low][np.argmax(a[low])] - FM) < 2 * ses.resolution_hz


def _impacts(rate_hz=97.3, fn_hz=3200.0, zeta=0.03, noise_sigma=0.0, seed=0, duration_s=2.0):
    """Periodic impacts (rate_hz, impulse at the nearest sample) ringing a 1-dof resonance
    fn_hz with damping zeta, plus white Gaussian noise: a synthetic bearing defect."""
    n = int(duration_s * FS)
    x = np.zeros(n)
    x[np.round(np.arange(0, duration_s, 1 / rate_hz) * FS).astype(int)] = 1.0
    wn = 2 * np.pi * fn_hz
    th = np.arange(int(0.01 * FS)) / FS
    h = np.exp(-zeta * wn * th) * np.sin(wn * np.sqrt(1 - zeta ** 2) * th)
    x = sps.fftconvolve(x, h)[:n]
    return x + np.random.default_rng(seed).normal(0, noise_sigma, n)


def _line_over_median_db(f, a, f0):
    """Largest SES value within +-2 % of f0 over the median in +-20 % excluding +-2 %, dB."""
    return line_prominence_db(f, a, f0)


def test_line_prominence_definition_on_constructed_spectrum():
    # 1 Hz grid, floor values 1..: the median over 80-98 and 102-120 Hz (|d| in (2, 20]) of
    # a floor equal to 1 + (f mod 3) is 2; a line of 8 at 101 Hz (inside +-2 %): 20 log10(4)
    f = np.arange(0.0, 200.0)
    a = 1.0 + (f % 3)
    a[101] = 8.0
    a[103] = 100.0                       # just outside the +-2 % window (|d| = 3 > 2): floor only
    assert line_prominence_db(f, a, 100.0) == pytest.approx(20 * np.log10(8.0 / 2.0))


def test_ses_of_impacts_has_lines_at_rate_and_harmonics():
    x = _impacts(noise_sigma=0.3, seed=1)           # ringing peak ~1, noise sigma 0.3
    ses = squared_envelope_spectrum(x, FS, (2200.0, 4200.0), segment_length=int(FS / 2))
    f, a = ses.freqs_hz, ses.amplitude
    low = (f > 50) & (f < 150)
    assert abs(f[low][np.argmax(a[low])] - 97.3) <= ses.resolution_hz
    for k in (1, 2, 3):
        # noise-only SES: max of ~5 bins over the median of an averaged spectrum is < 3 dB
        assert _line_over_median_db(f, a, k * 97.3) > 10.0
    # the same noise without impacts shows no line (the test can fail)
    n_only = squared_envelope_spectrum(np.random.default_rng(1).normal(0, 0.3, x.size), FS,
                                       (2200.0, 4200.0), segment_length=int(FS / 2))
    assert _line_over_median_db(n_only.freqs_hz, n_only.amplitude, 97.3) < 6.0


def test_spectral_kurtosis_of_gaussian_noise_is_zero_within_standard_error():
    # complex-envelope kurtosis of white Gaussian noise: 0 with SE 2 / sqrt(M) (M bins per
    # band, independent complex Gaussians). 5 SE over ~250 bands: false alarm ~1e-4.
    x = np.random.default_rng(9).normal(0, 1.0, N)
    res = spectral_kurtosis_bands(x, FS, max_level=6)
    for (bw, lowers, kurt), m in zip(res.levels, res.n_bins):
        assert np.nanmax(np.abs(kurt)) < 5 * 2 / np.sqrt(m), bw
    # a sine has a constant envelope: kurtosis -1 in its band
    s = spectral_kurtosis_bands(np.cos(2 * np.pi * 1234.5 * T), FS, max_level=3)
    assert s.levels[0][2].min() == pytest.approx(-1.0, abs=0.05)


def test_spectral_kurtosis_picks_the_resonance_band():
    # impacts ring 3.2 kHz under noise that hides them in the raw signal; a 60 Hz-ish
    # strong tone is put at low frequency to make a naive "largest energy" choice wrong
    x = _impacts(noise_sigma=0.5, seed=2) + 3.0 * np.sin(2 * np.pi * 60.1 * np.arange(40000) / FS)
    res = spectral_kurtosis_bands(x, FS, max_level=6, min_bandwidth_hz=300.0)
    lo, hi = res.band_hz
    assert lo <= 3200.0 <= hi
    # strongly impulsive: > 10 standard errors of the noise-only estimate (finest level)
    assert res.kurtosis > 10 * 2 / np.sqrt(min(res.n_bins))
    ses = squared_envelope_spectrum(x, FS, res.band_hz, segment_length=int(FS / 2))
    assert _line_over_median_db(ses.freqs_hz, ses.amplitude, 97.3) > 10.0


def test_bad_band_is_input_error():
    with pytest.raises(MachdynInputError) as info:
        envelope(np.zeros(100) + np.arange(100), FS, (4000.0, 2000.0))
    assert info.value.field == "band_hz" and "Fix:" in str(info.value)
    with pytest.raises(MachdynInputError, match="unknown band-pass method"):
        envelope(np.arange(100.0), FS, (1000.0, 2000.0), method="wavelet")
