"""Time-synchronous averaging (TSA) and angle-domain resampling.

Dalpiaz & Maggiore 1992 average the case acceleration "with the help of a one-per-cam
revolution tachometer signal collected using an inductive proximity probe". Here:

1. :func:`tach_edge_times` finds the rising edges of a once-per-revolution pulse train
   (threshold with hysteresis, edge time refined by linear interpolation between the
   two samples that straddle the threshold).
2. :func:`angle_resample` maps time to shaft angle — a cubic spline through
   (revolution index, edge time), or a constant speed — and samples every revolution
   at ``samples_per_rev`` equally spaced angles. The value between time samples is
   the *band-limited* (sinc) interpolant: the record (mirror-extended, so its periodic
   continuation has no jump) is zero-padded in the frequency domain ``oversample``
   times and the fine grid is read with a cubic B-spline. Band-limited interpolation
   keeps the variance of white noise at every angle sample (``sum_n sinc^2(t - n) =
   1``); plain linear interpolation would lower it to between 1/2 and 1 of its value
   depending on the fractional position, and correlate neighbours.
3. :func:`time_synchronous_average` averages the revolutions.

Anti-aliasing. Angle sampling at ``samples_per_rev`` per revolution is a time sampling
at ``samples_per_rev * speed`` Hz. Two limits follow:

* the order band ``samples_per_rev / 2`` must stay below the original Nyquist:
  ``samples_per_rev * max_speed_hz <= fs_hz``, otherwise MachdynInputError (the
  upper orders would hold no information);
* content above the angle Nyquist would alias into the order spectrum, so by default
  (``anti_alias=True``) the record is low-passed (ideal, zero-phase, in the same FFT)
  at ``samples_per_rev / 2 * min_speed_hz``. White noise of variance sigma**2 then
  keeps the fraction ``2 f_cut / fs`` of its variance, and its angle samples are
  correlated as ``sinc(2 f_cut dt)``; with ``anti_alias=False`` the variance is kept
  whole and the correlation is ``sinc(fs dt)``.

Noise in the average. Revolutions occupy disjoint stretches of time, so the N
revolution values at one angle are independent and the noise variance of the average
is (noise variance per angle sample) / N.
"""
from __future__ import annotations

from typing import NamedTuple

import numpy as np
from scipy.interpolate import CubicSpline
from scipy.ndimage import map_coordinates

from machdyn.errors import MachdynInputError

from ._spectrum import _as_signal, _check_fs

__all__ = [
    "AngleResampled",
    "OrderSpectrum",
    "TSAResult",
    "tach_edge_times",
    "angle_resample",
    "time_synchronous_average",
    "order_spectrum",
    "NoiseInAverage",
    "noise_in_average",
]


class OrderSpectrum(NamedTuple):
    """One-sided order spectrum of one revolution.

    Attributes
    ----------
    orders : ndarray
        Shaft orders 0 ... samples_per_rev/2 (events per revolution).
    amplitude : ndarray
        Peak amplitude per order, unit of the signal.
    phase_rad : ndarray
        Phase per order, rad, cosine convention: the revolution is
        ``sum_k amplitude_k cos(k theta + phase_k)`` with theta = 0 at the tach edge.
    """

    orders: np.ndarray
    amplitude: np.ndarray
    phase_rad: np.ndarray


class AngleResampled(NamedTuple):
    """Result of :func:`angle_resample`.

    Attributes
    ----------
    revolutions : ndarray, shape (n_revolutions, samples_per_rev)
        Signal at angles ``angle_deg`` of each full revolution, unit of the signal.
    angle_deg : ndarray
        Angle of each column from the tach edge, deg (0 ... 360 - 360/samples_per_rev).
    sample_times_s : ndarray, shape (n_revolutions, samples_per_rev)
        Time of each angle sample, s.
    revolution_start_s : ndarray
        Time of angle 0 of each revolution (tach edge), s.
    speed_min_hz, speed_max_hz : float
        Slowest and fastest revolution (1 / revolution duration), Hz.
    anti_alias_cutoff_hz : float or None
        Cut-off of the ideal low-pass applied before resampling, Hz (None: none).
    """

    revolutions: np.ndarray
    angle_deg: np.ndarray
    sample_times_s: np.ndarray
    revolution_start_s: np.ndarray
    speed_min_hz: float
    speed_max_hz: float
    anti_alias_cutoff_hz: float | None


class NoiseInAverage(NamedTuple):
    """Statistics of white noise after resampling and averaging (:func:`noise_in_average`).

    Attributes
    ----------
    variance_per_sample : float
        Expected noise variance per angle sample of the average, unit**2
        (``sigma**2 * fraction / N``).
    chi2_scale, chi2_dof : float
        ``sum_j e_j**2`` over the angle samples of the average is distributed
        approximately as ``chi2_scale * chi2(chi2_dof)`` (Satterthwaite).
    variance_fraction : float
        Fraction of the input variance kept by the anti-alias low-pass (1 without).
    """

    variance_per_sample: float
    chi2_scale: float
    chi2_dof: float
    variance_fraction: float


class TSAResult(NamedTuple):
    """Result of :func:`time_synchronous_average`.

    Attributes
    ----------
    average : ndarray, shape (samples_per_rev,)
        Time-synchronous average per angle sample, unit of the signal.
    residual : ndarray, shape (n_revolutions, samples_per_rev)
        Each revolution minus the average, in the angle domain (row r = revolution r).
    revolutions : ndarray, shape (n_revolutions, samples_per_rev)
        The angle-resampled revolutions.
    angle_deg : ndarray
        Angle of each sample from the tach edge, deg.
    order_spectrum : OrderSpectrum
        Order spectrum of ``average``.
    n_revolutions : int
        Number of revolutions averaged.
    resampled : AngleResampled
        Full resampling result (times, speed range, anti-alias cut-off).
    """

    average: np.ndarray
    residual: np.ndarray
    revolutions: np.ndarray
    angle_deg: np.ndarray
    order_spectrum: OrderSpectrum
    n_revolutions: int
    resampled: AngleResampled


def tach_edge_times(tach, fs_hz: float, *, threshold: float | None = None,
                    hysteresis: float | None = None) -> np.ndarray:
    """Rising-edge times of a once-per-revolution tachometer pulse train.

    Parameters
    ----------
    tach : array_like
        Tach signal (any unit, e.g. V).
    fs_hz : float
        Sampling rate, Hz.
    threshold : float, optional
        Trigger level, unit of ``tach``. Default: midway between the 1st and 99th
        percentiles (robust to spikes).
    hysteresis : float, optional
        An edge counts only if the signal fell below ``threshold - hysteresis`` since
        the previous edge (Schmitt trigger; rejects noise chatter around the level).
        Default: 20 % of the 1st-99th percentile span.

    Returns
    -------
    ndarray
        Edge times, s, from the first sample (t = 0). Each is the linear
        interpolation between the samples straddling the threshold (exact for a
        linear ramp).
    """
    x = _as_signal(tach, field="tach")
    fs = _check_fs(fs_hz)
    lo, hi = np.percentile(x, [1.0, 99.0])
    if hi <= lo:
        raise MachdynInputError("tach signal is flat (1st and 99th percentiles equal)",
                                field="tach", fix="check the tach channel")
    thr = 0.5 * (lo + hi) if threshold is None else float(threshold)
    hyst = 0.2 * (hi - lo) if hysteresis is None else float(hysteresis)
    if hyst < 0:
        raise MachdynInputError(f"hysteresis must be >= 0, got {hyst}", field="hysteresis",
                                fix="pass a non-negative level difference")
    cand = np.flatnonzero((x[:-1] < thr) & (x[1:] >= thr)) + 1
    below = np.flatnonzero(x < thr - hyst) if hyst > 0 else np.flatnonzero(x < thr)
    edges = []
    last = -1
    for i in cand:
        # armed if some sample after the last accepted edge went below the low level
        k = np.searchsorted(below, last, side="right")
        if k < below.size and below[k] < i:
            edges.append(i)
            last = i
    edges = np.asarray(edges, dtype=int)
    if edges.size == 0:
        return np.zeros(0)
    x0, x1 = x[edges - 1], x[edges]
    frac = (thr - x0) / (x1 - x0)
    return (edges - 1 + frac) / fs


def _revolution_map(n_samples: int, fs: float, tach_times_s, speed_hz, start_time_s: float):
    """Edge times of full revolutions and a map (fractional revolution -> time)."""
    t_end = (n_samples - 1) / fs
    if (tach_times_s is None) == (speed_hz is None):
        raise MachdynInputError("give exactly one of tach_times_s and speed_hz",
                                field="tach_times_s",
                                fix="pass tach edge times (tach_edge_times) or a constant speed in Hz")
    if tach_times_s is not None:
        edges = np.asarray(tach_times_s, dtype=float)
        if edges.ndim != 1 or edges.size < 2 or not np.all(np.isfinite(edges)):
            raise MachdynInputError("need at least two finite tach edge times",
                                    field="tach_times_s", fix="pass a longer record or check the tach")
        if np.any(np.diff(edges) <= 0):
            raise MachdynInputError("tach edge times are not strictly increasing",
                                    field="tach_times_s", fix="sort them / remove duplicate edges")
        edges = edges[(edges >= 0.0) & (edges <= t_end)]
        if edges.size < 2:
            raise MachdynInputError("fewer than two tach edges fall inside the record",
                                    field="tach_times_s", fix="give times in s from the first sample")
        rev = np.arange(edges.size, dtype=float)
        if edges.size >= 4:
            spline = CubicSpline(rev, edges)
            return edges, spline
        return edges, lambda u: np.interp(u, rev, edges)
    speed = float(speed_hz)
    if not np.isfinite(speed) or speed <= 0:
        raise MachdynInputError(f"speed must be a positive number of Hz, got {speed_hz!r}",
                                field="speed_hz", fix="give the shaft speed in Hz (rpm / 60)")
    n_rev = int(np.floor((t_end - start_time_s) * speed + 1e-12))
    if n_rev < 1:
        raise MachdynInputError("record shorter than one revolution", field="speed_hz",
                                fix="pass a longer record")
    edges = start_time_s + np.arange(n_rev + 1) / speed
    return edges, lambda u: start_time_s + np.asarray(u) / speed


def _bandlimited_fine_grid(x: np.ndarray, fs: float, oversample: int, cutoff_hz: float | None):
    """Sinc-interpolated record on a grid ``oversample`` times finer (mirror-extended)."""
    n = x.size
    ext = np.concatenate([x, x[::-1]])          # continuous periodic continuation
    spec = np.fft.rfft(ext)
    freqs = np.fft.rfftfreq(ext.size, 1.0 / fs)
    spec[-1] *= 0.5                              # split the (even-length) Nyquist bin
    if cutoff_hz is not None:
        spec[freqs > cutoff_hz] = 0.0
    fine = np.fft.irfft(spec, n=ext.size * oversample) * oversample
    return fine[: (n - 1) * oversample + 1]


def angle_resample(x, fs_hz: float, *, samples_per_rev: int, tach_times_s=None,
                   speed_hz: float | None = None, start_time_s: float = 0.0,
                   anti_alias: bool = True, oversample: int = 8) -> AngleResampled:
    """Resample a record at equal shaft-angle increments, revolution by revolution.

    Parameters
    ----------
    x : array_like
        Signal sampled at ``fs_hz``, any unit; sample 0 is at t = 0.
    fs_hz : float
        Sampling rate, Hz.
    samples_per_rev : int
        Angle samples per revolution (even recommended); must satisfy
        ``samples_per_rev * max_speed_hz <= fs_hz`` (see module docstring).
    tach_times_s : array_like, optional
        Once-per-revolution edge times, s (e.g. from :func:`tach_edge_times`); angle 0
        at each edge; angle between edges from a cubic spline through
        (revolution index, edge time), which follows a drifting speed smoothly.
    speed_hz : float, optional
        Constant shaft speed instead of a tach, Hz; revolution 0 starts at ``start_time_s``.
    start_time_s : float
        Time of angle 0 when ``speed_hz`` is given, s.
    anti_alias : bool
        Low-pass at ``samples_per_rev / 2 * min_speed_hz`` before resampling (default True).
    oversample : int
        Fine-grid factor of the band-limited interpolation (default 8; the cubic
        B-spline read-out error is then below 1e-4 of the amplitude at the Nyquist).

    Returns
    -------
    AngleResampled
    """
    x = _as_signal(x)
    fs = _check_fs(fs_hz)
    if int(samples_per_rev) != samples_per_rev or samples_per_rev < 4:
        raise MachdynInputError(f"samples_per_rev must be an integer >= 4, got {samples_per_rev!r}",
                                field="samples_per_rev", fix="pass e.g. samples_per_rev=256")
    n_ang = int(samples_per_rev)
    edges, rev_to_time = _revolution_map(x.size, fs, tach_times_s, speed_hz, start_time_s)
    durations = np.diff(edges)
    speed_min, speed_max = 1.0 / durations.max(), 1.0 / durations.min()
    if n_ang * speed_max > fs * (1.0 + 1e-9):
        raise MachdynInputError(
            f"samples_per_rev={n_ang} at up to {speed_max:.4g} rev/s needs fs >= "
            f"{n_ang * speed_max:.6g} Hz, the record has {fs:.6g} Hz: the order band would "
            "exceed the original Nyquist", field="samples_per_rev",
            fix=f"use samples_per_rev <= {int(np.floor(fs / speed_max))}")
    cutoff = 0.5 * n_ang * speed_min if anti_alias else None
    if cutoff is not None and cutoff >= 0.5 * fs:
        cutoff = None
    fine = _bandlimited_fine_grid(x, fs, int(oversample), cutoff)
    n_rev = edges.size - 1
    u = np.arange(n_rev)[:, None] + np.arange(n_ang)[None, :] / n_ang
    times = np.asarray(rev_to_time(u), dtype=float)
    pos = times * fs * oversample
    revs = map_coordinates(fine, [pos.ravel()], order=3, mode="mirror").reshape(times.shape)
    angle = np.arange(n_ang) * 360.0 / n_ang
    return AngleResampled(revs, angle, times, edges[:-1], float(speed_min), float(speed_max),
                          cutoff)


def order_spectrum(revolution) -> OrderSpectrum:
    """One-sided order spectrum of one revolution sampled at equal angles.

    Parameters
    ----------
    revolution : array_like
        Values at angles ``360 k / n`` deg, k = 0 ... n-1, any unit.

    Returns
    -------
    OrderSpectrum
        Orders 0 ... n/2, peak amplitude (unit of the input) and cosine phase, rad.
    """
    r = _as_signal(revolution, field="revolution", min_length=4)
    n = r.size
    spec = np.fft.rfft(r)
    amp = np.abs(spec) * 2.0 / n
    amp[0] /= 2.0
    if n % 2 == 0:
        amp[-1] /= 2.0
    return OrderSpectrum(np.arange(spec.size, dtype=float), amp, np.angle(spec))


def time_synchronous_average(x, fs_hz: float, *, samples_per_rev: int, tach_times_s=None,
                             speed_hz: float | None = None, start_time_s: float = 0.0,
                             anti_alias: bool = True) -> TSAResult:
    """Time-synchronous average of a record over its full revolutions.

    Parameters
    ----------
    x : array_like
        Signal, any unit (e.g. m/s**2), sample 0 at t = 0.
    fs_hz : float
        Sampling rate, Hz.
    samples_per_rev, tach_times_s, speed_hz, start_time_s, anti_alias
        As in :func:`angle_resample`.

    Returns
    -------
    TSAResult
        ``average`` (per angle sample), ``residual`` = revolutions - average (angle
        domain, per revolution), ``revolutions``, ``angle_deg``, ``order_spectrum`` of
        the average, ``n_revolutions``. Uncorrelated noise of variance s**2 per angle
        sample is reduced to s**2 / n_revolutions in the average.
    """
    res = angle_resample(x, fs_hz, samples_per_rev=samples_per_rev, tach_times_s=tach_times_s,
                         speed_hz=speed_hz, start_time_s=start_time_s, anti_alias=anti_alias)
    avg = res.revolutions.mean(axis=0)
    return TSAResult(avg, res.revolutions - avg, res.revolutions, res.angle_deg,
                     order_spectrum(avg), int(res.revolutions.shape[0]), res)


def noise_in_average(resampled: AngleResampled, fs_hz: float, noise_variance: float,
                     n_revolutions: int | None = None) -> NoiseInAverage:
    """Expected statistics of white input noise in a time-synchronous average.

    The band-limited resampled noise is stationary with autocovariance
    ``r(tau) = sigma**2 q sinc(B tau)``, where ``B = fs`` and ``q = 1`` without
    anti-alias filter and ``B = 2 f_cut``, ``q = 2 f_cut / fs`` with it. Revolutions are
    disjoint in time (their cross-covariance, below ``1 / (pi B T_rev)``, is neglected),
    so the average of the first N revolutions has the covariance
    ``C_jk = (1/N**2) sum_r r(t_rj - t_rk)``. The sum of squares over the angle samples is
    a Gaussian quadratic form with mean ``tr C`` and variance ``2 tr C**2``; it is matched
    to ``g chi2(nu)`` with ``g = tr C**2 / tr C`` and ``nu = (tr C)**2 / tr C**2``
    (Satterthwaite). ``nu`` is below ``samples_per_rev`` because neighbouring angle
    samples are correlated through the sinc.

    Parameters
    ----------
    resampled : AngleResampled
        From :func:`angle_resample` (gives the sample times and the anti-alias cut-off).
    fs_hz : float
        Sampling rate of the original record, Hz.
    noise_variance : float
        Variance sigma**2 of the white input noise, unit**2.
    n_revolutions : int, optional
        Average of the first N revolutions (default: all).

    Returns
    -------
    NoiseInAverage
    """
    fs = _check_fs(fs_hz)
    times = resampled.sample_times_s
    n = times.shape[0] if n_revolutions is None else int(n_revolutions)
    if not 1 <= n <= times.shape[0]:
        raise MachdynInputError(f"n_revolutions={n_revolutions} not in 1..{times.shape[0]}",
                                field="n_revolutions", fix="average at most the available revolutions")
    f_cut = resampled.anti_alias_cutoff_hz
    bandwidth, fraction = (fs, 1.0) if f_cut is None else (2.0 * f_cut, 2.0 * f_cut / fs)
    dt = times[:n, :, None] - times[:n, None, :]
    cov = (noise_variance * fraction * np.sinc(bandwidth * dt)).sum(axis=0) / n ** 2
    tr, tr2 = float(np.trace(cov)), float(np.sum(cov * cov))
    return NoiseInAverage(tr / times.shape[1], tr2 / tr, tr * tr / tr2, fraction)
