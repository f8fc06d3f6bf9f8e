"""Amplitude-domain statistics: amplitude probability density (APD) and moments.

Dalpiaz & Maggiore 1992 (Sec. 2.2) use the APD "also to evaluate some amplitude
statistical parameters, such as standard deviation and kurtosis". Definitions here:

* standard deviation: population value about the mean, ``sqrt(mean((x - mean)**2))``;
* RMS: ``sqrt(mean(x**2))`` (mean *not* removed);
* peak: ``max |x|``; crest factor: peak / RMS (sine: sqrt(2); Gaussian: grows with N);
* skewness ``m3 / m2**1.5`` and Pearson kurtosis ``m4 / m2**2`` from the biased central
  moments ``m_k = mean((x - mean)**k)`` (Gaussian 3, sine 1.5, uniform 1.8; *not* the
  "excess" kurtosis).
"""
from __future__ import annotations

from typing import NamedTuple

import numpy as np

from machdyn.errors import MachdynInputError

from ._spectrum import _as_signal

__all__ = [
    "AmplitudeDensity",
    "AmplitudeStatistics",
    "amplitude_probability_density",
    "amplitude_statistics",
    "kurtosis",
    "crest_factor",
    "rms",
]


class AmplitudeDensity(NamedTuple):
    """Histogram estimate of the amplitude probability density.

    Attributes
    ----------
    bin_centres : ndarray
        Amplitude at the bin centres, unit of the signal.
    density : ndarray
        Probability density, 1/unit; ``sum(density * diff(bin_edges)) == 1``.
    bin_edges : ndarray
        ``len(bin_centres) + 1`` edges, unit of the signal.
    """

    bin_centres: np.ndarray
    density: np.ndarray
    bin_edges: np.ndarray


class AmplitudeStatistics(NamedTuple):
    """Amplitude statistics of one record (see module docstring for definitions).

    Attributes
    ----------
    mean, std, rms, peak : float
        Unit of the signal.
    crest_factor, skewness, kurtosis : float
        Dimensionless (kurtosis is Pearson's, Gaussian = 3).
    n_samples : int
    """

    mean: float
    std: float
    rms: float
    peak: float
    crest_factor: float
    skewness: float
    kurtosis: float
    n_samples: int


def amplitude_probability_density(x, *, bins: int = 64, range_: tuple[float, float] | None = None
                                  ) -> AmplitudeDensity:
    """Amplitude probability density (APD) by a normalised histogram.

    Parameters
    ----------
    x : array_like
        Signal, any unit.
    bins : int
        Number of equal-width bins (default 64).
    range_ : (float, float), optional
        Amplitude range covered, unit of ``x``; default ``(min(x), max(x))``.
        Samples outside are ignored and the density is normalised over the
        samples inside (``numpy.histogram(density=True)``).

    Returns
    -------
    AmplitudeDensity
        Density in 1/unit with unit integral over the bins.
    """
    x = _as_signal(x)
    if int(bins) != bins or bins < 1:
        raise MachdynInputError(f"bins must be a positive integer, got {bins!r}", field="bins",
                                fix="pass e.g. bins=64")
    density, edges = np.histogram(x, bins=int(bins), range=range_, density=True)
    return AmplitudeDensity(0.5 * (edges[:-1] + edges[1:]), density, edges)


def rms(x) -> float:
    """Root mean square ``sqrt(mean(x**2))`` (mean not removed).

    Parameters
    ----------
    x : array_like
        Signal, any unit.

    Returns
    -------
    float
        RMS, unit of ``x`` (sine of amplitude A: A / sqrt(2)).
    """
    x = _as_signal(x, min_length=1)
    return float(np.sqrt(np.mean(x * x)))


def crest_factor(x) -> float:
    """Crest factor ``max|x| / rms(x)``.

    Parameters
    ----------
    x : array_like
        Signal, any unit.

    Returns
    -------
    float
        Dimensionless; sine sqrt(2) (when a sample falls near the crest).
    """
    x = _as_signal(x, min_length=1)
    r = rms(x)
    if r == 0.0:
        raise MachdynInputError("crest factor of an all-zero signal is undefined", field="x",
                                fix="check the channel; it contains only zeros")
    return float(np.max(np.abs(x)) / r)


def kurtosis(x) -> float:
    """Pearson kurtosis ``m4 / m2**2`` from the biased central moments.

    Parameters
    ----------
    x : array_like
        Signal, any unit.

    Returns
    -------
    float
        Dimensionless; Gaussian 3, sine 1.5, uniform 1.8 (large-sample values). The
        standard error for Gaussian data is ``sqrt(24 / N)``.
    """
    x = _as_signal(x)
    d = x - x.mean()
    m2 = np.mean(d * d)
    if m2 == 0.0:
        raise MachdynInputError("kurtosis of a constant signal is undefined", field="x",
                                fix="check the channel; it is constant")
    return float(np.mean(d ** 4) / m2 ** 2)


def amplitude_statistics(x) -> AmplitudeStatistics:
    """All amplitude statistics of one record.

    Parameters
    ----------
    x : array_like
        Signal, any unit (e.g. m/s**2).

    Returns
    -------
    AmplitudeStatistics
        mean, std (population), rms, peak, crest factor, skewness, Pearson kurtosis
        and the number of samples.
    """
    x = _as_signal(x)
    mean = float(x.mean())
    d = x - mean
    m2 = float(np.mean(d * d))
    if m2 == 0.0:
        raise MachdynInputError("statistics of a constant signal are undefined", field="x",
                                fix="check the channel; it is constant")
    r = rms(x)
    peak = float(np.max(np.abs(x)))
    return AmplitudeStatistics(
        mean=mean, std=float(np.sqrt(m2)), rms=r, peak=peak, crest_factor=peak / r,
        skewness=float(np.mean(d ** 3) / m2 ** 1.5), kurtosis=float(np.mean(d ** 4) / m2 ** 2),
        n_samples=int(x.size))
