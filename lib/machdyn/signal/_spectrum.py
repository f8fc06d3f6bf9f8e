"""Amplitude spectra and power spectral density (PSD) of sampled signals.

Conventions (used everywhere in :mod:`machdyn.signal`)
------------------------------------------------------
* **One-sided amplitude spectrum** (peak amplitude, not RMS): a sine
  ``A sin(2 pi f0 t + phi)`` whose frequency falls exactly on a bin shows the
  value ``A`` at that bin, whatever the window. The scaling is
  ``2 |DFT(w x)| / sum(w)``; the DC and Nyquist bins are *not* doubled.
* **Scalloping loss**: a sine *between* two bins is read low at the nearest bin by
  ``20 log10(|W(0)| / |W(delta)|)`` dB, where ``W`` is the window's spectrum and
  ``delta`` the offset in bins. The worst case is ``delta = 1/2``:

  ========================  ========  =================  =========
  window (``scipy`` name)   ENBW/bin  max scalloping dB  use
  ========================  ========  =================  =========
  ``"boxcar"``              1.000     3.92               transients
  ``"hann"``                1.500     1.42               general
  ``"blackmanharris"``      2.004     0.83               dynamic range
  ``"flattop"``             3.770     0.0098 (< 0.01)    amplitude
  ========================  ========  =================  =========

  :func:`scalloping_loss_db` computes the value for any window and offset.
  Windows are periodic ("DFT-even", ``scipy.signal.get_window`` default).
* **PSD** (Welch): one-sided density in unit**2/Hz, such that the sum of the
  PSD times the bin spacing equals the mean (windowed) power of the signal
  (Parseval). A sine of amplitude ``A`` contributes ``A**2 / 2`` to the
  integral around its peak; white noise of variance ``sigma**2`` gives a flat
  density ``2 sigma**2 / fs``.
"""
from __future__ import annotations

from typing import NamedTuple

import numpy as np
import scipy.signal as sps

from machdyn.errors import MachdynInputError

__all__ = [
    "AmplitudeSpectrum",
    "alias_frequency_hz",
    "WelchPSD",
    "amplitude_spectrum",
    "averaged_amplitude_spectrum",
    "psd_welch",
    "band_mean_psd",
    "band_power",
    "scalloping_loss_db",
    "welch_segment_length",
]


class AmplitudeSpectrum(NamedTuple):
    """One-sided peak-amplitude spectrum.

    Attributes
    ----------
    freqs_hz : ndarray
        Bin frequencies, Hz.
    amplitude : ndarray
        Peak amplitude per bin, in the unit of the signal.
    n_averages : int
        Number of segments averaged (1 for :func:`amplitude_spectrum`).
    segment_length : int
        Samples per segment (= FFT length).
    resolution_hz : float
        Bin spacing ``fs / segment_length``, Hz.
    enbw_hz : float
        Equivalent noise bandwidth of the window, Hz.
    """

    freqs_hz: np.ndarray
    amplitude: np.ndarray
    n_averages: int
    segment_length: int
    resolution_hz: float
    enbw_hz: float


class WelchPSD(NamedTuple):
    """Result of :func:`psd_welch`.

    Attributes
    ----------
    freqs_hz : ndarray
        Bin frequencies, Hz (0 ... fs/2).
    psd : ndarray
        One-sided power spectral density, unit**2/Hz.
    n_averages : int
        Number of (overlapping) segments actually averaged.
    segment_length : int
        Samples per segment (= FFT length).
    overlap : float
        Fractional overlap used (``noverlap / segment_length``).
    resolution_hz : float
        Bin spacing ``fs / segment_length``, Hz.
    enbw_hz : float
        Equivalent noise bandwidth of the window, ``fs sum(w**2) / sum(w)**2``, Hz.
    """

    freqs_hz: np.ndarray
    psd: np.ndarray
    n_averages: int
    segment_length: int
    overlap: float
    resolution_hz: float
    enbw_hz: float


# ----------------------------------------------------------------------------------
# input checks (shared by the signal modules)
# ----------------------------------------------------------------------------------
def _as_signal(x, field: str = "x", min_length: int = 2) -> np.ndarray:
    """Return ``x`` as a finite 1-D float array or raise MachdynInputError."""
    arr = np.asarray(x, dtype=float)
    if arr.ndim != 1:
        raise MachdynInputError(f"expected a 1-D signal, got shape {arr.shape}",
                                field=field, fix="pass one channel as a 1-D array")
    if arr.size < min_length:
        raise MachdynInputError(f"signal has {arr.size} samples, need at least {min_length}",
                                field=field, fix="pass a longer record")
    if not np.all(np.isfinite(arr)):
        n_bad = int(np.count_nonzero(~np.isfinite(arr)))
        raise MachdynInputError(f"signal contains {n_bad} NaN/inf samples", field=field,
                                fix="remove or interpolate the non-finite samples first")
    return arr


def _check_fs(fs_hz, field: str = "fs_hz") -> float:
    fs = float(fs_hz)
    if not np.isfinite(fs) or fs <= 0:
        raise MachdynInputError(f"sampling rate must be a positive number of Hz, got {fs_hz!r}",
                                field=field, fix="give the sampling rate in Hz, e.g. 12000.0")
    return fs


def _window(window, n: int) -> np.ndarray:
    try:
        return sps.get_window(window, n, fftbins=True)
    except (ValueError, TypeError) as exc:
        raise MachdynInputError(f"unknown window {window!r} ({exc})", field="window",
                                fix="use a scipy.signal.get_window name, e.g. 'hann' or 'flattop'")


# ----------------------------------------------------------------------------------
# amplitude spectra
# ----------------------------------------------------------------------------------
def scalloping_loss_db(window="hann", offset_bins: float = 0.5, n: int = 4096) -> float:
    """Amplitude loss of a sine lying ``offset_bins`` away from the nearest bin.

    Parameters
    ----------
    window : str or tuple
        ``scipy.signal.get_window`` specification.
    offset_bins : float
        Distance of the sine from the bin, in bins (0.5 = worst case, half-bin).
    n : int
        Window length used for the evaluation (the loss is essentially
        independent of ``n`` for ``n`` >= 64).

    Returns
    -------
    float
        ``20 log10(|W(0)| / |W(offset)|)``, dB (positive = reads low).
        Hann: 1.4236 dB at half-bin; scipy flattop: 0.0098 dB.
    """
    w = _window(window, n)
    k = np.arange(n)
    w0 = abs(w.sum())
    wd = abs(np.sum(w * np.exp(-2j * np.pi * offset_bins * k / n)))
    return float(20.0 * np.log10(w0 / wd))


def _one_sided_amplitude_scale(n: int, w: np.ndarray) -> np.ndarray:
    """Per-bin factor turning ``|rfft(w x)|`` into peak amplitude."""
    n_bins = n // 2 + 1
    scale = np.full(n_bins, 2.0 / w.sum())
    scale[0] = 1.0 / w.sum()
    if n % 2 == 0:
        scale[-1] = 1.0 / w.sum()
    return scale


def _detrend(x: np.ndarray, detrend) -> np.ndarray:
    if detrend in (False, None, "none"):
        return x
    if detrend not in ("constant", "linear"):
        raise MachdynInputError(f"unknown detrend {detrend!r}", field="detrend",
                                fix="use 'constant', 'linear' or False")
    return sps.detrend(x, type=detrend, axis=-1)


def amplitude_spectrum(x, fs_hz: float, *, window="hann", detrend="constant") -> AmplitudeSpectrum:
    """One-sided peak-amplitude spectrum of the whole record (one FFT).

    Parameters
    ----------
    x : array_like
        Signal, any unit (e.g. m/s**2).
    fs_hz : float
        Sampling rate, Hz.
    window : str or tuple, optional
        Window name (``scipy.signal.get_window``); default ``"hann"``. Use
        ``"flattop"`` when the amplitude of a sine between bins matters
        (scalloping < 0.01 dB, see the module docstring).
    detrend : {"constant", "linear", False}
        Trend removed before windowing.

    Returns
    -------
    AmplitudeSpectrum
        ``amplitude`` in the unit of ``x``; a sine of amplitude A on a bin reads A,
        between bins A minus the scalloping loss of the window.
    """
    return averaged_amplitude_spectrum(x, fs_hz, n_averages=1, window=window, detrend=detrend)


def averaged_amplitude_spectrum(x, fs_hz: float, *, n_averages: int | None = None,
                                segment_length: int | None = None, overlap: float = 0.5,
                                window="hann", detrend="constant") -> AmplitudeSpectrum:
    """Power-averaged (RMS-averaged) one-sided peak-amplitude spectrum.

    Segments are chosen as in :func:`psd_welch`; the result is
    ``sqrt(mean_k |DFT(w x_k)|**2) * 2 / sum(w)``, so a stationary sine of
    amplitude A on a bin still reads A while the noise floor fluctuates less.

    Parameters
    ----------
    x : array_like
        Signal, any unit.
    fs_hz : float
        Sampling rate, Hz.
    n_averages, segment_length, overlap, window, detrend
        As in :func:`psd_welch`.

    Returns
    -------
    AmplitudeSpectrum
    """
    x = _as_signal(x)
    fs = _check_fs(fs_hz)
    nperseg, noverlap, n_avg = _segments(x.size, n_averages, segment_length, overlap)
    w = _window(window, nperseg)
    step = nperseg - noverlap
    starts = np.arange(n_avg) * step
    segs = np.stack([x[s:s + nperseg] for s in starts])
    segs = _detrend(segs, detrend)
    spec = np.fft.rfft(segs * w, axis=-1)
    amp = np.sqrt(np.mean(np.abs(spec) ** 2, axis=0)) * _one_sided_amplitude_scale(nperseg, w)
    freqs = np.fft.rfftfreq(nperseg, 1.0 / fs)
    enbw = fs * np.sum(w ** 2) / np.sum(w) ** 2
    return AmplitudeSpectrum(freqs, amp, n_avg, nperseg, fs / nperseg, float(enbw))


# ----------------------------------------------------------------------------------
# Welch PSD
# ----------------------------------------------------------------------------------
def _count_segments(n: int, nperseg: int, noverlap: int) -> int:
    """Number of full segments scipy.signal.welch uses (no padding)."""
    return (n - nperseg) // (nperseg - noverlap) + 1


def welch_segment_length(n_samples: int, n_averages: int, overlap: float = 0.5) -> int:
    """Longest segment giving exactly ``n_averages`` segments of a record.

    Parameters
    ----------
    n_samples : int
        Record length, samples.
    n_averages : int
        Requested number of averages (segments), e.g. 18 (Fig. 3, Dalpiaz &
        Maggiore 1992).
    overlap : float
        Fractional overlap of consecutive segments, 0 <= overlap < 1.

    Returns
    -------
    int
        Segment length (samples); with ``noverlap = floor(overlap * L)`` the record
        holds exactly ``n_averages`` full segments and the resolution ``fs / L`` is the
        finest possible.
    """
    if int(n_averages) != n_averages or n_averages < 1:
        raise MachdynInputError(f"n_averages must be a positive integer, got {n_averages!r}",
                                field="n_averages", fix="pass e.g. n_averages=18")
    if not 0.0 <= overlap < 1.0:
        raise MachdynInputError(f"overlap must be in [0, 1), got {overlap!r}", field="overlap",
                                fix="pass a fraction such as 0.5")
    n_averages = int(n_averages)
    if n_averages == 1:
        return int(n_samples)
    guess = int(n_samples / (1.0 + (n_averages - 1) * (1.0 - overlap))) + 2
    for length in range(min(guess, n_samples), 1, -1):
        noverlap = int(np.floor(overlap * length))
        if noverlap >= length:
            continue
        count = _count_segments(n_samples, length, noverlap)
        if count == n_averages:
            return length
        if count > n_averages:
            break
    raise MachdynInputError(
        f"a record of {n_samples} samples cannot be split into exactly {n_averages} "
        f"segments at overlap {overlap}", field="n_averages",
        fix="use fewer averages or a longer record")


def _segments(n: int, n_averages, segment_length, overlap):
    if n_averages is not None and segment_length is not None:
        raise MachdynInputError("give n_averages or segment_length, not both",
                                field="n_averages",
                                fix="drop one of them; the other follows from the record length")
    if not 0.0 <= overlap < 1.0:
        raise MachdynInputError(f"overlap must be in [0, 1), got {overlap!r}", field="overlap",
                                fix="pass a fraction such as 0.5")
    if segment_length is None:
        n_averages = 8 if n_averages is None else n_averages
        segment_length = welch_segment_length(n, n_averages, overlap)
    segment_length = int(segment_length)
    if not 2 <= segment_length <= n:
        raise MachdynInputError(f"segment_length {segment_length} outside [2, {n}]",
                                field="segment_length", fix="choose a segment no longer than the record")
    noverlap = int(np.floor(overlap * segment_length))
    return segment_length, noverlap, _count_segments(n, segment_length, noverlap)


def psd_welch(x, fs_hz: float, *, n_averages: int | None = None,
              segment_length: int | None = None, overlap: float = 0.5, window="hann",
              detrend="constant") -> WelchPSD:
    """One-sided power spectral density by Welch's averaged periodogram.

    Parameters
    ----------
    x : array_like
        Signal, any unit (e.g. m/s**2).
    fs_hz : float
        Sampling rate, Hz.
    n_averages : int, optional
        Number of segments to average. The segment length is then the longest one
        for which the record holds exactly this many segments
        (:func:`welch_segment_length`), e.g. ``n_averages=18`` as in Fig. 3 of
        Dalpiaz & Maggiore 1992. Default (neither given): 8 averages.
    segment_length : int, optional
        Samples per segment instead of ``n_averages`` (trailing samples that do not fill
        a segment are dropped, as ``scipy.signal.welch`` does).
    overlap : float
        Fractional overlap, default 0.5; ``noverlap = floor(overlap * L)``.
    window : str or tuple
        ``scipy.signal.get_window`` spec, default ``"hann"`` (periodic).
    detrend : {"constant", "linear", False}
        Per-segment detrend, default ``"constant"`` (removes each segment's mean,
        which biases a white-noise PSD low by about ``1/L``).

    Returns
    -------
    WelchPSD
        ``psd`` in unit**2/Hz; ``sum(psd) * resolution_hz`` equals the mean windowed
        power (for white noise: the variance; for a sine of amplitude A: A**2/2).
        Computed with ``scipy.signal.welch`` (density scaling, one-sided).
    """
    x = _as_signal(x)
    fs = _check_fs(fs_hz)
    nperseg, noverlap, n_avg = _segments(x.size, n_averages, segment_length, overlap)
    w = _window(window, nperseg)
    freqs, psd = sps.welch(x, fs=fs, window=w, nperseg=nperseg, noverlap=noverlap,
                           nfft=nperseg, detrend=detrend if detrend not in (None, "none") else False,
                           return_onesided=True, scaling="density", average="mean")
    enbw = fs * np.sum(w ** 2) / np.sum(w) ** 2
    return WelchPSD(freqs, psd, n_avg, nperseg, noverlap / nperseg, fs / nperseg, float(enbw))


# ----------------------------------------------------------------------------------
# band quantities
# ----------------------------------------------------------------------------------
def _band_mask(freqs_hz, values, f_lo_hz, f_hi_hz):
    f = np.asarray(freqs_hz, dtype=float)
    v = np.asarray(values, dtype=float)
    if f.shape != v.shape or f.ndim != 1:
        raise MachdynInputError(f"frequency axis {f.shape} and values {v.shape} differ",
                                field="psd", fix="pass the freqs_hz and psd of one spectrum")
    if not f_lo_hz <= f_hi_hz:
        raise MachdynInputError(f"band [{f_lo_hz}, {f_hi_hz}] Hz has f_lo > f_hi", field="f_lo_hz",
                                fix="swap the band edges")
    df = np.median(np.diff(f)) if f.size > 1 else 1.0
    tol = 1e-9 * df
    mask = (f >= f_lo_hz - tol) & (f <= f_hi_hz + tol)
    if not mask.any():
        raise MachdynInputError(f"no frequency bin lies in [{f_lo_hz}, {f_hi_hz}] Hz "
                                f"(resolution {df:.4g} Hz)", field="f_lo_hz",
                                fix="widen the band or use a finer resolution")
    return f, v, mask, df


def band_mean_psd(freqs_hz, psd, f_lo_hz: float, f_hi_hz: float) -> float:
    """Mean value of a PSD in a frequency band.

    The quantity of Fig. 3 of Dalpiaz & Maggiore 1992 ("PSD mean value in the
    range 130 to 220 Hz", 0.05 -> 0.27 (m/s**2)**2/Hz with increased backlash).

    Band edges: the arithmetic mean of the PSD values at every bin whose centre
    frequency ``f`` satisfies ``f_lo_hz <= f <= f_hi_hz`` (closed interval; a bin
    centre within 1e-9 bin of an edge counts as on it). No interpolation and no
    partial-bin weights: on a uniform grid this is the integral over the covered
    bins divided by their total width.

    Parameters
    ----------
    freqs_hz : array_like
        Bin frequencies, Hz (uniform grid).
    psd : array_like
        PSD, unit**2/Hz.
    f_lo_hz, f_hi_hz : float
        Band edges, Hz.

    Returns
    -------
    float
        Mean PSD, unit**2/Hz.
    """
    _, v, mask, _ = _band_mask(freqs_hz, psd, f_lo_hz, f_hi_hz)
    return float(np.mean(v[mask]))


def band_power(freqs_hz, psd, f_lo_hz: float, f_hi_hz: float) -> float:
    """Power in a band: sum of PSD over the bins of ``[f_lo_hz, f_hi_hz]`` times the bin width.

    Same bin selection as :func:`band_mean_psd` (closed interval on bin centres).

    Parameters
    ----------
    freqs_hz : array_like
        Bin frequencies, Hz (uniform grid).
    psd : array_like
        PSD, unit**2/Hz.
    f_lo_hz, f_hi_hz : float
        Band edges, Hz.

    Returns
    -------
    float
        Band power, unit**2 (a sine of amplitude A: A**2/2 once the band holds its
        main lobe; white noise over the whole axis: its variance).
    """
    _, v, mask, df = _band_mask(freqs_hz, psd, f_lo_hz, f_hi_hz)
    return float(np.sum(v[mask]) * df)


def alias_frequency_hz(frequency_hz, fs_hz: float):
    """Frequency at which a tone appears after sampling at ``fs_hz`` without anti-alias filter.

    A tone at ``f`` sampled at ``fs`` is indistinguishable from one at ``|f - n fs|`` for the
    integer ``n`` nearest ``f / fs``: the alias folds ``f`` into ``[0, fs/2]``
    (Oppenheim & Schafer, *Discrete-Time Signal Processing*, 3rd ed., Sect. 4.2).

    Parameters
    ----------
    frequency_hz : float or array_like
        Tone frequencies, Hz (>= 0).
    fs_hz : float
        Sample rate, Hz.

    Returns
    -------
    float or ndarray
        Apparent frequencies in ``[0, fs_hz / 2]``, Hz. With the adams-gear paper's 0.5 ms
        output step (2000 Hz), 575, 1150, 1725 Hz appear at 575, 850, 275 Hz.

    Raises
    ------
    MachdynInputError
        ``fs_hz`` not positive, or a negative frequency.
    """
    fs = float(fs_hz)
    if not (np.isfinite(fs) and fs > 0):
        raise MachdynInputError(f"sample rate {fs_hz!r}", field="fs_hz", fix="give a positive rate in Hz")
    f = np.asarray(frequency_hz, dtype=float)
    if np.any(f < 0) or not np.all(np.isfinite(f)):
        raise MachdynInputError("frequencies must be finite and >= 0", field="frequency_hz",
                                fix="give tone frequencies in Hz")
    out = np.abs(f - fs * np.round(f / fs))
    return float(out) if out.ndim == 0 else out
