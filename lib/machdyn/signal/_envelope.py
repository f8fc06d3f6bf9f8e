"""Envelope (amplitude demodulation) analysis and band selection by spectral kurtosis.

Method (the classical bearing-diagnosis chain, Randall & Antoni 2011):

1. band-pass the signal around a structural resonance excited by the defect impacts;
2. take the magnitude of the analytic signal (Hilbert transform) -> envelope;
3. optionally low-pass the envelope; the spectrum of the *squared* envelope (SES)
   shows lines at the impact repetition rate and its harmonics.

Band-pass choices
-----------------
``method="fft"`` (default): ideal (brick-wall), zero-phase band-pass and the analytic
signal in one FFT — positive-frequency bins inside ``[f_lo, f_hi]`` doubled, all others
zeroed. The record is mirror-extended first so its periodic continuation has no jump,
which keeps Gibbs ringing at the record ends small. ``method="butter"``: zero-phase
Butterworth (``scipy.signal.sosfiltfilt``, the given order applied twice), then
``scipy.signal.hilbert``.

Band selection: :func:`spectral_kurtosis_bands` computes a simple kurtogram — the
kurtosis of the complex envelope of every band on a dyadic grid of bandwidths
``(fs/2) / 2**level`` with 50 % overlapping centres — and returns the band of largest
kurtosis (impulsive content). For stationary Gaussian noise the complex-envelope
kurtosis ``E|c|^4 / (E|c|^2)^2 - 2`` is 0, with standard error ``2 / sqrt(M)``
for an estimate from M independent samples (here M = number of FFT bins of the record
in the band; the band's complex envelope is their inverse DFT, a unitary map). The record
is mirror-extended before the FFT so a strong non-periodic tone does not leave a Gibbs
spike at the wrap-around, which would read as an impulse.
"""
from __future__ import annotations

from typing import NamedTuple

import numpy as np
import scipy.signal as sps

from machdyn.errors import MachdynInputError

from ._spectrum import _as_signal, _check_fs, averaged_amplitude_spectrum

__all__ = [
    "SquaredEnvelopeSpectrum",
    "SpectralKurtosisResult",
    "analytic_band",
    "envelope",
    "squared_envelope_spectrum",
    "spectral_kurtosis_bands",
    "line_prominence_db",
]


class SquaredEnvelopeSpectrum(NamedTuple):
    """Result of :func:`squared_envelope_spectrum`.

    Attributes
    ----------
    freqs_hz : ndarray
        Frequencies, Hz.
    amplitude : ndarray
        One-sided peak amplitude of the squared envelope (mean removed), unit**2 of the
        signal (power-averaged over ``n_averages`` segments).
    band_hz : tuple of float or None
        Demodulation band, Hz (None: whole band).
    n_averages : int
        Segments averaged.
    resolution_hz : float
        Bin spacing, Hz.
    """

    freqs_hz: np.ndarray
    amplitude: np.ndarray
    band_hz: tuple[float, float] | None
    n_averages: int
    resolution_hz: float


class SpectralKurtosisResult(NamedTuple):
    """Result of :func:`spectral_kurtosis_bands` (a simple kurtogram).

    Attributes
    ----------
    band_hz : (float, float)
        Band of largest complex-envelope kurtosis, Hz.
    kurtosis : float
        Its kurtosis (0 for Gaussian noise, -1 for a constant envelope).
    levels : list of (bandwidth_hz, lower_edges_hz, kurtosis)
        Every level of the kurtogram: bandwidth (Hz), lower band edges (Hz, array),
        kurtosis per band (array).
    n_bins : list of int
        FFT bins per band at each level (the M of the 2 / sqrt(M) standard error).
    """

    band_hz: tuple[float, float]
    kurtosis: float
    levels: list
    n_bins: list


def _check_band(band_hz, fs: float):
    try:
        f_lo, f_hi = (float(b) for b in band_hz)
    except (TypeError, ValueError):
        raise MachdynInputError(f"band must be (f_lo_hz, f_hi_hz), got {band_hz!r}", field="band_hz",
                                fix="pass e.g. band_hz=(2000.0, 4000.0)")
    if not 0.0 <= f_lo < f_hi <= 0.5 * fs:
        raise MachdynInputError(f"band ({f_lo}, {f_hi}) Hz not inside (0, fs/2 = {0.5 * fs}) Hz "
                                "with f_lo < f_hi", field="band_hz",
                                fix="choose band edges below the Nyquist frequency")
    return f_lo, f_hi


def analytic_band(x, fs_hz: float, band_hz=None, *, method: str = "fft", order: int = 4
                  ) -> np.ndarray:
    """Analytic signal of the band-passed record.

    Parameters
    ----------
    x : array_like
        Signal, any unit.
    fs_hz : float
        Sampling rate, Hz.
    band_hz : (float, float), optional
        Pass band, Hz; None = no band-pass (plain Hilbert transform).
    method : {"fft", "butter"}
        Ideal zero-phase FFT band-pass (default) or zero-phase Butterworth of ``order``
        (see module docstring).
    order : int
        Butterworth order (applied forward and backward).

    Returns
    -------
    ndarray of complex
        ``y + i H[y]`` with ``y`` the band-passed signal; its magnitude is the envelope.
    """
    x = _as_signal(x)
    fs = _check_fs(fs_hz)
    band = None if band_hz is None else _check_band(band_hz, fs)
    if method == "butter":
        y = x - x.mean()
        if band is not None:
            lo, hi = band
            if lo <= 0.0:
                sos = sps.butter(order, hi, btype="lowpass", fs=fs, output="sos")
            elif hi >= 0.5 * fs:
                sos = sps.butter(order, lo, btype="highpass", fs=fs, output="sos")
            else:
                sos = sps.butter(order, [lo, hi], btype="bandpass", fs=fs, output="sos")
            y = sps.sosfiltfilt(sos, y)
        return sps.hilbert(y)
    if method != "fft":
        raise MachdynInputError(f"unknown band-pass method {method!r}", field="method",
                                fix="use 'fft' or 'butter'")
    n = x.size
    ext = np.concatenate([x, x[::-1]])
    spec = np.fft.fft(ext)
    freqs = np.fft.fftfreq(ext.size, 1.0 / fs)
    gain = np.zeros(ext.size)
    gain[freqs > 0] = 2.0
    gain[0] = 1.0
    if ext.size % 2 == 0:
        gain[ext.size // 2] = 1.0                # Nyquist bin (freq reported as -fs/2)
    if band is not None:
        lo, hi = band
        af = np.abs(freqs)
        gain[(af < lo) | (af > hi)] = 0.0
    return np.fft.ifft(spec * gain)[:n]


def envelope(x, fs_hz: float, band_hz=None, *, method: str = "fft", order: int = 4,
             lowpass_hz: float | None = None) -> np.ndarray:
    """Envelope of the band-passed signal (magnitude of the analytic signal).

    Parameters
    ----------
    x : array_like
        Signal, any unit.
    fs_hz : float
        Sampling rate, Hz.
    band_hz : (float, float), optional
        Demodulation band, Hz (see :func:`analytic_band`).
    method, order
        Band-pass method, see :func:`analytic_band`.
    lowpass_hz : float, optional
        Zero-phase 4th-order Butterworth low-pass applied to the envelope, Hz.

    Returns
    -------
    ndarray
        Envelope, unit of ``x``. For ``A (1 + m cos(2 pi fm t)) cos(2 pi fc t)`` with
        the band holding fc +- fm: ``A (1 + m cos(2 pi fm t))``.
    """
    env = np.abs(analytic_band(x, fs_hz, band_hz, method=method, order=order))
    if lowpass_hz is not None:
        fs = _check_fs(fs_hz)
        if not 0.0 < lowpass_hz < 0.5 * fs:
            raise MachdynInputError(f"lowpass_hz={lowpass_hz} not in (0, fs/2)", field="lowpass_hz",
                                    fix="choose a cut-off below the Nyquist frequency")
        sos = sps.butter(4, lowpass_hz, btype="lowpass", fs=fs, output="sos")
        env = sps.sosfiltfilt(sos, env)
    return env


def squared_envelope_spectrum(x, fs_hz: float, band_hz=None, *, method: str = "fft",
                              n_averages: int | None = None, segment_length: int | None = None,
                              overlap: float = 0.5, window="hann") -> SquaredEnvelopeSpectrum:
    """Squared-envelope spectrum (SES).

    Parameters
    ----------
    x : array_like
        Signal, any unit (e.g. m/s**2).
    fs_hz : float
        Sampling rate, Hz.
    band_hz : (float, float), optional
        Demodulation band, Hz (e.g. the resonance band, or the band of
        :func:`spectral_kurtosis_bands`).
    method : {"fft", "butter"}
        Band-pass method (:func:`analytic_band`).
    n_averages, segment_length, overlap, window
        Segmenting of the squared envelope as in :func:`machdyn.signal.psd_welch`;
        default (neither given) one segment = whole record.

    Returns
    -------
    SquaredEnvelopeSpectrum
        Peak-amplitude spectrum of ``|analytic|**2`` with its mean removed, unit**2.
        For ``A (1 + m cos(2 pi fm t)) cos(2 pi fc t)``: ``2 m A**2`` at fm and
        ``m**2 A**2 / 2`` at 2 fm.
    """
    se = np.abs(analytic_band(x, fs_hz, band_hz, method=method)) ** 2
    if n_averages is None and segment_length is None:
        n_averages = 1
    spec = averaged_amplitude_spectrum(se, fs_hz, n_averages=n_averages,
                                       segment_length=segment_length, overlap=overlap,
                                       window=window, detrend="constant")
    band = None if band_hz is None else tuple(float(b) for b in band_hz)
    return SquaredEnvelopeSpectrum(spec.freqs_hz, spec.amplitude, band, spec.n_averages,
                                   spec.resolution_hz)


def spectral_kurtosis_bands(x, fs_hz: float, *, max_level: int = 6,
                            min_bandwidth_hz: float | None = None,
                            f_min_hz: float = 0.0) -> SpectralKurtosisResult:
    """Simple kurtogram: complex-envelope kurtosis over a dyadic grid of bands.

    Parameters
    ----------
    x : array_like
        Signal, any unit.
    fs_hz : float
        Sampling rate, Hz.
    max_level : int
        Finest level; level k has bandwidth ``(fs/2) / 2**k`` and lower edges at
        multiples of half that bandwidth (50 % overlap), k = 1 ... max_level.
    min_bandwidth_hz : float, optional
        Skip levels narrower than this, Hz (a demodulation band must be wider than a
        few harmonics of the expected fault frequency).
    f_min_hz : float
        Ignore bands whose lower edge is below this, Hz (e.g. to skip shaft harmonics).

    Returns
    -------
    SpectralKurtosisResult
        Best band and the full map. Kurtosis per band ``mean|c|^4 / mean(|c|^2)^2 - 2``
        with ``c`` the inverse DFT of the band's bins.
    """
    x = _as_signal(x, min_length=64)
    fs = _check_fs(fs_hz)
    d = x - x.mean()
    ext = np.concatenate([d, d[::-1]])           # mirror: no jump at the wrap (no Gibbs spike)
    spec = np.fft.rfft(ext)
    freqs = np.fft.rfftfreq(ext.size, 1.0 / fs)
    levels, n_bins = [], []
    best = (-np.inf, (0.0, 0.5 * fs))
    for level in range(1, int(max_level) + 1):
        bw = 0.5 * fs / 2 ** level
        if min_bandwidth_hz is not None and bw < min_bandwidth_hz:
            break
        lowers = np.arange(2 ** (level + 1) - 1) * bw / 2
        lowers = lowers[lowers >= f_min_hz]
        kurt = np.full(lowers.size, np.nan)
        m_min = None
        for i, lo in enumerate(lowers):
            sel = (freqs >= lo) & (freqs < lo + bw)
            m = int(np.count_nonzero(sel)) // 2          # bins of the original record
            if m < 8:
                continue
            c = np.fft.ifft(spec[sel])[:m]               # first half = the original record
            p = np.abs(c) ** 2
            kurt[i] = np.mean(p * p) / np.mean(p) ** 2 - 2.0
            m_min = m if m_min is None else min(m_min, m)
            if kurt[i] > best[0]:
                best = (float(kurt[i]), (float(lo), float(lo + bw)))
        levels.append((bw, lowers, kurt))
        n_bins.append(m_min)
    if not levels:
        raise MachdynInputError("no kurtogram level is wider than min_bandwidth_hz",
                                field="min_bandwidth_hz", fix="lower min_bandwidth_hz")
    return SpectralKurtosisResult(best[1], best[0], levels, n_bins)


def line_prominence_db(freqs_hz, amplitude, f_line_hz: float, *, line_halfwidth: float = 0.02,
                       floor_halfwidth: float = 0.2) -> float:
    """Height of a spectral line above the local median, dB.

    Line level: the largest ``amplitude`` with ``|f - f_line| <= line_halfwidth * f_line``.
    Local median: the median of ``amplitude`` over
    ``line_halfwidth * f_line < |f - f_line| <= floor_halfwidth * f_line`` (the line window
    itself excluded). Result ``20 log10(line / median)`` — amplitude spectra, so 6 dB is
    a factor 2 in amplitude.

    Parameters
    ----------
    freqs_hz : array_like
        Frequency axis, Hz.
    amplitude : array_like
        Amplitude spectrum (e.g. an SES), any unit.
    f_line_hz : float
        Expected line frequency (e.g. BPFI), Hz.
    line_halfwidth, floor_halfwidth : float
        Relative half-widths of the line window (default +-2 %) and of the floor window
        (default +-20 %).

    Returns
    -------
    float
        Line over local median, dB.
    """
    f = np.asarray(freqs_hz, dtype=float)
    a = np.asarray(amplitude, dtype=float)
    if f.shape != a.shape or f.ndim != 1:
        raise MachdynInputError(f"frequency axis {f.shape} and amplitude {a.shape} differ",
                                field="amplitude", fix="pass freqs_hz and amplitude of one spectrum")
    if not 0.0 < line_halfwidth < floor_halfwidth:
        raise MachdynInputError("need 0 < line_halfwidth < floor_halfwidth", field="line_halfwidth",
                                fix="e.g. line_halfwidth=0.02, floor_halfwidth=0.2")
    d = np.abs(f - float(f_line_hz))
    in_line = d <= line_halfwidth * f_line_hz
    in_floor = (d > line_halfwidth * f_line_hz) & (d <= floor_halfwidth * f_line_hz)
    if not in_line.any() or np.count_nonzero(in_floor) < 3:
        raise MachdynInputError(f"too few bins around {f_line_hz} Hz for a line/floor comparison",
                                field="f_line_hz", fix="use a finer frequency resolution")
    return float(20.0 * np.log10(a[in_line].max() / np.median(a[in_floor])))
