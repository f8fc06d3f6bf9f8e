"""Filter-function recovery of output-member motion from case vibration.

Dalpiaz & Maggiore 1992, Sec. 4.1 (Mechanical Systems and Signal Processing 6(6) 517-534):
the FRF ``H_cm`` between the output member (input, spectrum ``F_m``) and the case (output,
spectrum ``F_c``) is estimated once (Hv, 140 averages), ``F_c = H_cm F_m``; the filter function
is its complex inverse ``G_mc = 1 / H_cm`` and recovers ``F_m = G_mc F_c``. The lowest cam
revolution harmonics (up to the 4th), poorly recovered because of the bad coherence at low
frequency, are copied from an output spectrum stored in any condition; an inverse Fourier
transform gives the time pattern over exactly one cam revolution.

Design choices (documented here once):

* **Cycle spectrum.** The spectrum of exactly one revolution (e.g. the time-synchronous average
  over revolutions) sampled with ``n`` points: ``c_k = rfft(x)[k] / n`` are the complex Fourier
  coefficients of ``x(t) = sum_k c_k exp(2 pi i k f_rev t)``, so bin ``k`` is the ``k``-th
  revolution harmonic at ``k f_rev`` Hz and a cosine of amplitude ``A`` on harmonic ``k`` gives
  ``|c_k| = A/2`` (``0 < k < n/2``). DC is harmonic 0.
* **Regularised inverse.** ``G = conj(H) / (|H|^2 + eps^2)`` (Tikhonov), ``eps = regularisation
  * max|H|``. Then ``G H = |H|^2/(|H|^2 + eps^2)``: the relative error of ``G`` against ``1/H``
  is ``-eps^2/(|H|^2 + eps^2)`` (below ``(eps/|H|)^2`` where ``|H| >> eps``) and ``|G| <=
  1/(2 eps)`` everywhere (the maximum, reached at ``|H| = eps``), so noise in ``F_c`` near a zero
  of ``H`` is amplified at most ``1/(2 eps)`` times instead of ``1/|H|``.
* **Coherence weighting** (optional). ``G_w = gamma^2 G``. For noise on the case signal only,
  ``gamma^2/H`` is the Wiener (least-mean-square) estimator of ``F_m`` from ``F_c``:
  ``S_mc/S_cc = conj(H) S_mm / (|H|^2 S_mm + N) = gamma^2 / H``.
* **Smoothing** (optional; the paper's "data smoothing, as low amplitude is generally confined
  to very narrow bands"). ``|H|`` is replaced by its centred moving average over
  ``smoothing_bins`` bins before inversion (the phase is kept), so a narrow notch of ``|H|`` is
  filled by its neighbours. Complex averaging would not do that: ``H`` passes close to zero
  linearly in the complex plane and its complex mean is again near zero.
* **Interpolation** of ``G`` onto the harmonic frequencies ``k f_rev``: linear in magnitude and
  in unwrapped phase. Near a lightly damped mode ``H`` traces a circle in the complex plane; a
  linear real/imaginary interpolation runs along the chord and underestimates the magnitude by
  ``1 - cos(dtheta/2)`` (``dtheta`` = phase step between grid points), magnitude/phase
  interpolation follows the arc.
"""
from __future__ import annotations

import numpy as np

from ..errors import MachdynInputError

__all__ = [
    "filter_function",
    "interpolate_frf",
    "cycle_spectrum",
    "cycle_from_spectrum",
    "recover_cycle_spectrum",
    "recover_output_cycle",
]


def _finite_1d(values, field: str, dtype=float) -> np.ndarray:
    arr = np.asarray(values, dtype=dtype)
    if arr.ndim != 1 or arr.size == 0:
        raise MachdynInputError(f"expected a non-empty 1-D array, got shape {arr.shape}", field=field,
                                fix="pass a 1-D array")
    if not np.all(np.isfinite(arr)):
        raise MachdynInputError("contains NaN or inf", field=field,
                                fix="remove non-finite values (e.g. where an FRF estimate is undefined)")
    return arr


def filter_function(h, *, regularisation: float = 0.0, coherence=None,
                    smoothing_bins: int = 1) -> np.ndarray:
    """Filter function ``G_mc = 1/H_cm`` (Dalpiaz & Maggiore 1992, Sec. 4.1), regularised.

    ``G = w conj(Hs) / (|Hs|^2 + eps^2)`` with ``eps = regularisation * max|H|``, ``Hs`` = ``H``
    with its magnitude smoothed over ``smoothing_bins`` bins, ``w = coherence`` or 1 (see the
    module docstring for the error and noise-gain bounds).

    Parameters
    ----------
    h : array_like of complex
        FRF ``H_cm`` from the output member to the case (case unit / output-member unit),
        e.g. ``FRFEstimate.hv``.
    regularisation : float, optional
        ``eps / max|H|``, dimensionless, >= 0 (default 0: plain complex inverse).
    coherence : array_like, optional
        Coherence ``gamma^2`` of the FRF estimate on the same grid; if given, ``G`` is
        multiplied by it (Wiener weighting).
    smoothing_bins : int, optional
        Odd width of the centred moving average applied to ``|H|`` before inversion
        (default 1: none). Edges use the available bins.

    Returns
    -------
    ndarray of complex
        ``G_mc``, output-member unit / case unit.

    Raises
    ------
    MachdynInputError
        Non-finite ``H``, negative regularisation, even or non-positive smoothing width, an
        exact zero of ``H`` without regularisation, coherence outside [0, 1].
    """
    h = _finite_1d(h, "h", dtype=complex)
    if not (np.isfinite(regularisation) and regularisation >= 0):
        raise MachdynInputError(f"regularisation must be >= 0, got {regularisation}",
                                field="regularisation", fix="use e.g. 1e-3 (eps = 1e-3 max|H|)")
    if int(smoothing_bins) != smoothing_bins or smoothing_bins < 1 or smoothing_bins % 2 == 0:
        raise MachdynInputError(f"smoothing_bins must be a positive odd integer, got {smoothing_bins}",
                                field="smoothing_bins", fix="use 1 (none), 3, 5, ...")
    mag = np.abs(h)
    if smoothing_bins > 1:
        half = smoothing_bins // 2
        csum = np.concatenate([[0.0], np.cumsum(mag)])
        lo = np.clip(np.arange(h.size) - half, 0, h.size)
        hi = np.clip(np.arange(h.size) + half + 1, 0, h.size)
        mag_s = (csum[hi] - csum[lo]) / (hi - lo)
        h = mag_s * np.exp(1j * np.angle(h))
        mag = mag_s
    eps = regularisation * mag.max()
    denom = mag ** 2 + eps ** 2
    if np.any(denom == 0):
        raise MachdynInputError("H is exactly zero at some frequency; 1/H is undefined", field="h",
                                fix="set regularisation > 0 (e.g. 1e-3) or smoothing_bins > 1")
    g = np.conj(h) / denom
    if coherence is not None:
        coh = _finite_1d(coherence, "coherence")
        if coh.shape != g.shape:
            raise MachdynInputError(f"coherence has {coh.size} values, H has {g.size}",
                                    field="coherence", fix="give the coherence on the FRF grid")
        if np.any((coh < 0) | (coh > 1)):
            raise MachdynInputError("coherence outside [0, 1]", field="coherence",
                                    fix="pass the ordinary coherence gamma^2")
        g = g * coh
    return g


def interpolate_frf(frequency_hz, h, target_hz) -> np.ndarray:
    """Interpolate a complex FRF linearly in magnitude and unwrapped phase.

    Parameters
    ----------
    frequency_hz : array_like
        Strictly increasing frequency grid of ``h``, Hz.
    h : array_like of complex
        FRF (or filter function) values on that grid.
    target_hz : array_like
        Frequencies to evaluate, Hz, inside ``[frequency_hz[0], frequency_hz[-1]]``.

    Returns
    -------
    ndarray of complex
        Interpolated values; exact at grid nodes.

    Raises
    ------
    MachdynInputError
        Non-increasing grid, or a target outside the grid (no extrapolation).
    """
    f = _finite_1d(frequency_hz, "frequency_hz")
    h = _finite_1d(h, "h", dtype=complex)
    t = np.atleast_1d(np.asarray(target_hz, dtype=float))
    if f.size != h.size:
        raise MachdynInputError(f"{f.size} frequencies but {h.size} FRF values", field="h",
                                fix="give one FRF value per frequency")
    if np.any(np.diff(f) <= 0):
        raise MachdynInputError("frequency grid is not strictly increasing", field="frequency_hz",
                                fix="sort the grid and drop duplicates")
    span = 1e-9 * (f[-1] - f[0])
    if t.size and (t.min() < f[0] - span or t.max() > f[-1] + span):
        raise MachdynInputError(
            f"target frequencies {t.min():.6g}..{t.max():.6g} Hz outside the FRF range "
            f"{f[0]:.6g}..{f[-1]:.6g} Hz", field="target_hz",
            fix="estimate the FRF over the whole band of the case spectrum, or truncate the harmonics")
    mag = np.interp(t, f, np.abs(h))
    phase = np.interp(t, f, np.unwrap(np.angle(h)))
    return mag * np.exp(1j * phase)


def cycle_spectrum(cycle) -> np.ndarray:
    """Complex Fourier coefficients of exactly one revolution.

    Parameters
    ----------
    cycle : array_like, shape (n,)
        One revolution (e.g. a time-synchronous average), ``n`` equally spaced samples; any unit.

    Returns
    -------
    ndarray of complex, shape (n//2 + 1,)
        ``c_k = rfft(cycle)[k] / n``; bin ``k`` is revolution harmonic ``k`` (``k f_rev`` Hz);
        a cosine of amplitude ``A`` on harmonic ``k`` has ``|c_k| = A/2``.
    """
    x = _finite_1d(cycle, "cycle")
    return np.fft.rfft(x) / x.size


def cycle_from_spectrum(spectrum, n_samples: int) -> np.ndarray:
    """Inverse of :func:`cycle_spectrum`: one revolution from its Fourier coefficients.

    Parameters
    ----------
    spectrum : array_like of complex, shape (n_samples//2 + 1,)
        Coefficients ``c_k`` as returned by ``cycle_spectrum``.
    n_samples : int
        Samples per revolution of the result.

    Returns
    -------
    ndarray, shape (n_samples,)
        Time pattern over exactly one revolution (``irfft(c * n)``; the imaginary parts of DC
        and, for even ``n``, of the Nyquist bin are discarded).
    """
    c = _finite_1d(spectrum, "spectrum", dtype=complex)
    if c.size != n_samples // 2 + 1:
        raise MachdynInputError(f"{c.size} coefficients do not fit {n_samples} samples per revolution",
                                field="spectrum", fix="pass n_samples//2 + 1 coefficients")
    return np.fft.irfft(c * n_samples, n=n_samples)


def recover_cycle_spectrum(case_spectrum, revolution_frequency_hz: float, frequency_hz, g, *,
                           reference_spectrum=None, copy_up_to_harmonic: int | None = 4) -> np.ndarray:
    """Recover the output-member cycle spectrum ``F_m = G_mc F_c`` with low-harmonic copy.

    Dalpiaz & Maggiore 1992, Sec. 4.1: harmonics ``k = 0 .. copy_up_to_harmonic`` (DC counts as
    harmonic 0 and is copied) are taken from ``reference_spectrum``; harmonics above are
    ``G(k f_rev) * case_spectrum[k]`` with ``G`` interpolated (``interpolate_frf``).

    Parameters
    ----------
    case_spectrum : array_like of complex
        Case cycle spectrum ``c_k`` (``cycle_spectrum`` of one revolution of the case signal).
    revolution_frequency_hz : float
        Revolution (cam) frequency ``f_rev``, Hz (500 rpm -> 8.333 Hz).
    frequency_hz, g : array_like
        Grid (Hz) and values of the filter function ``G_mc`` (``filter_function``).
    reference_spectrum : array_like of complex, optional
        Stored output-member cycle spectrum (same length as ``case_spectrum``, or at least
        ``copy_up_to_harmonic + 1`` bins); required unless ``copy_up_to_harmonic`` is None.
    copy_up_to_harmonic : int or None, optional
        Highest harmonic copied from the reference (default 4, as in the paper); None: copy
        nothing, DC included in the filtering.

    Returns
    -------
    ndarray of complex
        Recovered output-member cycle spectrum, same length as ``case_spectrum``.
    """
    c = _finite_1d(case_spectrum, "case_spectrum", dtype=complex)
    if not (np.isfinite(revolution_frequency_hz) and revolution_frequency_hz > 0):
        raise MachdynInputError(f"revolution frequency must be positive, got {revolution_frequency_hz}",
                                field="revolution_frequency_hz", fix="give f_rev in Hz (rpm / 60)")
    harmonics_hz = revolution_frequency_hz * np.arange(c.size)
    out = np.empty_like(c)
    first = 0
    if copy_up_to_harmonic is not None:
        if int(copy_up_to_harmonic) != copy_up_to_harmonic or copy_up_to_harmonic < 0:
            raise MachdynInputError(f"copy_up_to_harmonic must be an integer >= 0 or None, got "
                                    f"{copy_up_to_harmonic}", field="copy_up_to_harmonic",
                                    fix="use 4 (paper) or None (no copy)")
        if reference_spectrum is None:
            raise MachdynInputError("a reference spectrum is needed to copy the low harmonics",
                                    field="reference_spectrum",
                                    fix="pass the stored output cycle spectrum, or copy_up_to_harmonic=None")
        ref = _finite_1d(reference_spectrum, "reference_spectrum", dtype=complex)
        first = min(int(copy_up_to_harmonic) + 1, c.size)
        if ref.size < first:
            raise MachdynInputError(f"reference has {ref.size} harmonics, {first} needed",
                                    field="reference_spectrum", fix="store more harmonics")
        out[:first] = ref[:first]
    if first < c.size:
        out[first:] = interpolate_frf(frequency_hz, g, harmonics_hz[first:]) * c[first:]
    return out


def recover_output_cycle(case_cycle, revolution_frequency_hz: float, frequency_hz, h_cm, *,
                         reference_output_cycle=None, copy_up_to_harmonic: int | None = 4,
                         regularisation: float = 0.0, coherence=None,
                         smoothing_bins: int = 1) -> np.ndarray:
    """Output-member time pattern over one revolution from one revolution of case vibration.

    Chains ``cycle_spectrum`` -> ``filter_function`` -> ``recover_cycle_spectrum`` ->
    ``cycle_from_spectrum`` (Dalpiaz & Maggiore 1992, Sec. 4.1-4.2).

    Parameters
    ----------
    case_cycle : array_like, shape (n,)
        One revolution of case acceleration (e.g. TSA), m/s^2.
    revolution_frequency_hz : float
        Revolution frequency ``f_rev``, Hz.
    frequency_hz, h_cm : array_like
        FRF grid (Hz) and FRF ``H_cm`` (case per output member).
    reference_output_cycle : array_like, shape (n,), optional
        Stored output-member revolution whose harmonics ``0..copy_up_to_harmonic`` are copied.
    copy_up_to_harmonic : int or None, optional
        See ``recover_cycle_spectrum`` (default 4).
    regularisation, coherence, smoothing_bins
        See ``filter_function``.

    Returns
    -------
    ndarray, shape (n,)
        Recovered output-member acceleration over one revolution, m/s^2.
    """
    case = _finite_1d(case_cycle, "case_cycle")
    g = filter_function(h_cm, regularisation=regularisation, coherence=coherence,
                        smoothing_bins=smoothing_bins)
    ref = None
    if reference_output_cycle is not None:
        r = _finite_1d(reference_output_cycle, "reference_output_cycle")
        if r.size != case.size:
            raise MachdynInputError(f"reference has {r.size} samples per revolution, case has {case.size}",
                                    field="reference_output_cycle",
                                    fix="resample both to the same samples per revolution")
        ref = cycle_spectrum(r)
    spec = recover_cycle_spectrum(cycle_spectrum(case), revolution_frequency_hz, frequency_hz, g,
                                  reference_spectrum=ref, copy_up_to_harmonic=copy_up_to_harmonic)
    return cycle_from_spectrum(spec, case.size)
