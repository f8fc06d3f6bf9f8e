"""Amplitude statistics against analytic distributions (Gaussian, sine, uniform)."""
import numpy as np
import pytest
from scipy import stats

from machdyn.errors import MachdynInputError
from machdyn.signal import (amplitude_probability_density, amplitude_statistics, crest_factor,
                            kurtosis, rms)


def _kurtosis_standard_error(mu2, mu4, mu6, mu8, n):
    """Delta-method standard error of m4/m2^2 for a symmetric distribution.

    var = [ (mu8 - mu4^2)/mu2^4 - 4 mu4 (mu6 - mu2 mu4)/mu2^5 + 4 mu4^2 (mu4 - mu2^2)/mu2^6 ] / n;
    Gaussian (1, 3, 15, 105) gives the textbook 24 / n.
    """
    var = ((mu8 - mu4 ** 2) / mu2 ** 4 - 4 * mu4 * (mu6 - mu2 * mu4) / mu2 ** 5
           + 4 * mu4 ** 2 * (mu4 - mu2 ** 2) / mu2 ** 6)
    return np.sqrt(var / n)


def test_standard_error_formula_reduces_to_24_over_n():
    assert _kurtosis_standard_error(1, 3, 15, 105, 100) == pytest.approx(np.sqrt(24 / 100))


def test_apd_of_gaussian_matches_normal_pdf():
    sigma, n, bins = 2.0, 200_000, 60
    x = np.random.default_rng(21).normal(0.0, sigma, n)
    apd = amplitude_probability_density(x, bins=bins, range_=(-4 * sigma, 4 * sigma))
    width = np.diff(apd.bin_edges)
    inside = np.mean(np.abs(x) <= 4 * sigma)
    assert np.sum(apd.density * width) == pytest.approx(1.0, rel=1e-12)   # unit integral
    # expected density per bin = (bin probability of N(0, sigma) / P(|x|<=4 sigma)) / width;
    # its sampling sd is sqrt(p (1 - p) / n_in) / width (binomial count); 5 sd per bin
    # (60 bins: a 5-sd excursion by chance has probability ~3e-5)
    cdf = stats.norm.cdf(apd.bin_edges, scale=sigma)
    p = np.diff(cdf) / (cdf[-1] - cdf[0])
    expected = p / width
    sd = np.sqrt(p * (1 - p) / (n * inside)) / width
    assert np.all(np.abs(apd.density - expected) < 5 * sd)
    # and a wrong sigma (5 % off) fails the same check: the test is sharp
    wrong = np.diff(stats.norm.cdf(apd.bin_edges, scale=1.05 * sigma)) / width
    assert np.any(np.abs(apd.density - wrong / (np.sum(wrong * width))) > 5 * sd)


def test_gaussian_kurtosis_3_and_std_rms():
    n, sigma = 100_000, 0.8
    x = np.random.default_rng(2).normal(0.3, sigma, n)
    s = amplitude_statistics(x)
    se = np.sqrt(24 / n)                                  # standard error of Pearson kurtosis
    assert abs(s.kurtosis - 3.0) < 4 * se
    assert s.kurtosis == pytest.approx(kurtosis(x))
    # sample std of N values: relative sd 1 / sqrt(2 N) = 0.22 %; 4 sd
    assert s.std == pytest.approx(sigma, rel=4 / np.sqrt(2 * n))
    assert s.rms == pytest.approx(np.sqrt(0.3 ** 2 + sigma ** 2), rel=4 / np.sqrt(2 * n))
    assert abs(s.skewness) < 4 * np.sqrt(6 / n)            # skewness SE sqrt(6/N)
    assert s.n_samples == n


def test_uniform_kurtosis_1_8():
    n = 100_000
    x = np.random.default_rng(8).uniform(-1.0, 1.0, n)
    # moments of U(-1, 1): mu2 1/3, mu4 1/5, mu6 1/7, mu8 1/9 -> kurtosis 9/5, SE 3.6e-3
    se = _kurtosis_standard_error(1 / 3, 1 / 5, 1 / 7, 1 / 9, n)
    assert abs(kurtosis(x) - 1.8) < 4 * se
    assert abs(kurtosis(x) - 3.0) > 100 * se


def test_sine_kurtosis_1_5_crest_sqrt2():
    # 1000.37 cycles at 100.37 samples per cycle: the incomplete last cycle perturbs the
    # moments by ~1/(cycles) = 1e-3 at most; the largest sample misses the crest by at
    # most pi/100.37 rad -> peak >= cos(0.031) = 0.9995 of A
    a = 3.0
    spc = 100.37
    n = int(1000.37 * spc)
    x = a * np.sin(2 * np.pi * np.arange(n) / spc + 0.1)
    s = amplitude_statistics(x)
    assert s.kurtosis == pytest.approx(1.5, abs=1e-3)
    assert s.crest_factor == pytest.approx(np.sqrt(2), rel=1e-3)
    assert crest_factor(x) == s.crest_factor
    assert rms(x) == pytest.approx(a / np.sqrt(2), rel=1e-3)
    assert s.peak == pytest.approx(a, rel=5e-4)


def test_bad_input():
    with pytest.raises(MachdynInputError, match="constant"):
        amplitude_statistics(np.ones(10))
    with pytest.raises(MachdynInputError, match="NaN"):
        kurtosis(np.array([1.0, np.nan, 2.0]))
