"""Amplitude spectrum and Welch PSD against analytic truths (sine on/between bins, Parseval)."""
import numpy as np
import pytest
import scipy.signal as sps

from machdyn.errors import MachdynInputError
from machdyn.signal import (amplitude_spectrum, averaged_amplitude_spectrum, band_mean_psd,
                            band_power, psd_welch, scalloping_loss_db, welch_segment_length)

FS = 10_000.0
N = 8192
DF = FS / N
T = np.arange(N) / FS


def _db(ratio):
    return 20 * np.log10(ratio)


@pytest.mark.parametrize("window", ["boxcar", "hann", "flattop"])
def test_sine_on_bin_reads_its_amplitude(window):
    # a sine exactly on bin 701 (period fits the record): any window reads A at that bin
    # (the window's DC gain is divided out); only float rounding remains
    a = 2.5
    x = a * np.sin(2 * np.pi * 701 * DF * T + 0.4)
    spec = amplitude_spectrum(x, FS, window=window)
    assert spec.amplitude[701] == pytest.approx(a, rel=1e-9)
    assert spec.freqs_hz[701] == pytest.approx(701 * DF)


def test_hann_scalloping_at_half_bin_is_1_42_db():
    # analytic: Hann window spectrum at half a bin = 8 / (3 pi) of its peak -> 1.4236 dB
    analytic_db = -_db(8 / (3 * np.pi))
    assert scalloping_loss_db("hann", 0.5) == pytest.approx(analytic_db, abs=1e-4)
    a = 1.7
    x = a * np.sin(2 * np.pi * 700.5 * DF * T)            # between bins 700 and 701
    spec = amplitude_spectrum(x, FS, window="hann")
    peak = spec.amplitude[700:702].max()
    # the sine reads low by 1.42 dB; the negative-frequency image leaks < 1e-4 dB at bin 700
    assert _db(a / peak) == pytest.approx(analytic_db, abs=2e-3)
    assert _db(a / peak) > 1.4                            # really lost: not within 1.4 dB


def test_flattop_between_bins_is_within_0_01_db():
    a = 1.7
    for offset in (0.5, 0.27):                            # worst case and an arbitrary offset
        x = a * np.sin(2 * np.pi * (700 + offset) * DF * T + 1.0)
        peak = amplitude_spectrum(x, FS, window="flattop").amplitude[699:703].max()
        assert abs(_db(a / peak)) < 0.01
    assert scalloping_loss_db("flattop", 0.5) < 0.01


def test_arbitrary_offset_matches_window_spectrum():
    # scalloping_loss_db is the window spectrum: a sine 0.3 bin off reads low by exactly it
    a = 1.0
    x = a * np.sin(2 * np.pi * 1200.3 * DF * T)
    peak = amplitude_spectrum(x, FS, window="hann").amplitude[1200]
    assert _db(a / peak) == pytest.approx(scalloping_loss_db("hann", 0.3), abs=2e-3)


def _welch_total_power_sd(n, nperseg, noverlap, n_avg, window, sigma2):
    """Exact standard deviation of sum(psd) df for Gaussian white noise (no detrend).

    sum(psd) df = (1/K) sum_i sum_n w_i(n)^2 x_n^2 / sum(w^2); with cov(x_n^2, x_m^2) =
    2 sigma^4 delta_nm (Isserlis): var = 2 sigma^4 sum_n (sum_i w_i(n)^2)^2 / (K sum w^2)^2.
    """
    w2 = sps.get_window(window, nperseg) ** 2
    acc = np.zeros(n)
    step = nperseg - noverlap
    for i in range(n_avg):
        acc[i * step:i * step + nperseg] += w2
    return np.sqrt(2 * sigma2 ** 2 * np.sum(acc ** 2)) / (n_avg * w2.sum())


@pytest.mark.parametrize("window", ["hann", "flattop"])
def test_parseval_white_noise_of_known_variance(window):
    sigma = 1.3
    n = 2 ** 16
    x = np.random.default_rng(7).normal(0.0, sigma, n)
    res = psd_welch(x, FS, n_averages=18, window=window, detrend=False)
    assert res.n_averages == 18
    total = np.sum(res.psd) * res.resolution_hz
    sd = _welch_total_power_sd(n, res.segment_length, int(0.5 * res.segment_length), 18, window,
                               sigma ** 2)
    # reference: the known variance sigma^2 (not the sample's); 5 sigma of the exact
    # sampling spread of a Welch power estimate (about 0.6 % here)
    assert abs(total - sigma ** 2) < 5 * sd
    assert sd / sigma ** 2 < 0.01                          # the bound is tight, not vacuous
    # flat density level 2 sigma^2 / fs (one-sided), band mean over 10 - 90 % of Nyquist
    level = band_mean_psd(res.freqs_hz, res.psd, 0.05 * FS, 0.45 * FS)
    assert level == pytest.approx(2 * sigma ** 2 / FS, rel=5 * sd / sigma ** 2)


def test_psd_of_sine_between_bins_integrates_to_half_a_squared():
    # integrated PSD over the main lobe +- 6 bins = A^2/2 (Parseval per segment; leakage of
    # Hann beyond 6 bins is < 1e-5 of the power, the 2f cross term < 1e-6): 0.1 %
    a, f0 = 3.0, 1234.567
    x = a * np.sin(2 * np.pi * f0 * np.arange(2 ** 15) / FS + 0.2)
    res = psd_welch(x, FS, n_averages=18)
    half = 6 * res.resolution_hz
    assert band_power(res.freqs_hz, res.psd, f0 - half, f0 + half) == pytest.approx(a ** 2 / 2,
                                                                                     rel=1e-3)
    # the whole-axis integral is the signal's mean square as well
    assert np.sum(res.psd) * res.resolution_hz == pytest.approx(a ** 2 / 2, rel=1e-3)
    assert res.enbw_hz == pytest.approx(1.5 * res.resolution_hz)     # Hann ENBW = 1.5 bins


def test_n_averages_picks_segment_length_exactly():
    n = 30_000
    for k in (1, 2, 7, 18, 140):
        length = welch_segment_length(n, k, 0.5)
        noverlap = length // 2
        # scipy.signal.welch's own segment count for that length is k ...
        assert (n - length) // (length - noverlap) + 1 == k
        # ... and one sample longer would give fewer (longest such segment)
        assert (n - length - 1) // (length + 1 - (length + 1) // 2) + 1 < k
    res = psd_welch(np.random.default_rng(1).normal(size=n), FS, n_averages=18)
    assert (res.n_averages, res.segment_length) == (18, welch_segment_length(n, 18, 0.5))
    assert res.resolution_hz == pytest.approx(FS / res.segment_length)
    res2 = psd_welch(np.zeros(n) + 1.0, FS, segment_length=4096, overlap=0.0)
    assert res2.n_averages == 30_000 // 4096


def test_both_or_bad_parameters_are_input_errors():
    x = np.random.default_rng(0).normal(size=1000)
    with pytest.raises(MachdynInputError, match="not both"):
        psd_welch(x, FS, n_averages=4, segment_length=100)
    with pytest.raises(MachdynInputError) as info:
        psd_welch(np.r_[x, np.nan], FS)
    assert info.value.field == "x" and "NaN" in str(info.value)
    with pytest.raises(MachdynInputError, match="overlap"):
        psd_welch(x, FS, overlap=1.0)


def test_band_mean_psd_edges_are_inclusive_on_bin_centres():
    # grid from rfftfreq (df = 10000/8192, edges hit bins only up to float rounding)
    f = np.fft.rfftfreq(8192, 1 / FS)
    psd = f ** 2
    lo, hi = f[107], f[180]                     # band edges exactly on bin centres
    expected = np.mean(f[107:181] ** 2)         # both edge bins included
    assert band_mean_psd(f, psd, lo, hi) == pytest.approx(expected, rel=1e-12)
    # edges slightly inside the edge bins exclude them
    assert band_mean_psd(f, psd, lo + 0.01, hi - 0.01) == pytest.approx(np.mean(f[108:180] ** 2),
                                                                       rel=1e-12)
    # paper 1 band 130 - 220 Hz on a 1 Hz grid: bins 130 ... 220, 91 of them
    g = np.arange(0.0, 501.0)
    assert band_mean_psd(g, g, 130.0, 220.0) == pytest.approx(175.0)
    assert band_power(g, np.ones_like(g), 130.0, 220.0) == pytest.approx(91.0)
    with pytest.raises(MachdynInputError, match="no frequency bin"):
        band_mean_psd(g, g, 130.2, 130.8)


def test_averaged_amplitude_spectrum_keeps_line_amplitude():
    rng = np.random.default_rng(4)
    n = 2 ** 16
    a, f0 = 0.8, 160 * FS / 4096               # on a bin of a 4096-sample segment
    x = a * np.cos(2 * np.pi * f0 * np.arange(n) / FS) + rng.normal(0, 0.5, n)
    spec = averaged_amplitude_spectrum(x, FS, segment_length=4096, window="flattop")
    # power average at the line = a^2 + 4 sigma^2 ENBW_bins / L = 0.64 + 9.2e-4 (flattop ENBW
    # 3.77 bins): +0.07 % in amplitude; 1 % leaves room for the average's 1/sqrt(31) spread
    assert spec.amplitude[160] == pytest.approx(a, rel=0.01)
    assert spec.n_averages == (n - 4096) // 2048 + 1


def test_alias_frequency_against_sampled_tone():
    """The alias rule against the FFT of the sampled tone itself (second method)."""
    from machdyn.signal import alias_frequency_hz
    fs = 2000.0                                   # the adams-gear paper's 0.5 ms output step
    assert alias_frequency_hz(575.0, fs) == 575.0
    assert list(alias_frequency_hz([1150.0, 1725.0, 2300.0], fs)) == [850.0, 275.0, 300.0]
    n = 4000
    t = np.arange(n) / fs
    for f in (575.0, 1150.0, 1725.0, 2300.0, 3456.5):
        spec = np.abs(np.fft.rfft(np.cos(2 * np.pi * f * t)))
        assert np.fft.rfftfreq(n, 1 / fs)[np.argmax(spec)] == pytest.approx(alias_frequency_hz(f, fs), abs=fs / n)
    with pytest.raises(MachdynInputError):
        alias_frequency_hz(100.0, 0.0)
