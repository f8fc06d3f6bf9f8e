"""Frequency response function (FRF) estimators H1, H2, Hv with coherence.

All estimators are built from segment-averaged one-sided auto and cross spectral
densities of an input ``f`` (excitation, e.g. the output-member acceleration in
Dalpiaz & Maggiore 1992, Sec. 4.1) and an output ``x`` (response, e.g. the case
acceleration)::

    G_ff = 2/(fs U) <|F_k|^2>,   G_xx = 2/(fs U) <|X_k|^2>,   G_fx = 2/(fs U) <conj(F_k) X_k>

where ``F_k, X_k`` are the DFTs of the windowed segment ``k``, ``U = sum(w^2)`` and ``< >`` is
the average over all segments of all records (``G_fx`` follows ``scipy.signal.csd(f, x)``).

Estimators (Bendat & Piersol, *Random Data*, Ch. 9; Allemang, *Vibrations: Experimental
Modal Analysis*, UC-SDRL CN-20-263-663/664, Ch. 3 — ref. [11] of Dalpiaz & Maggiore 1992):

* ``H1 = G_fx / G_ff`` — unbiased by uncorrelated noise on the output. Noise of PSD ``N_ff``
  on the measured input biases it low: ``E[H1] = H / (1 + N_ff/S_ff)``.
* ``H2 = G_xx / G_xf`` with ``G_xf = conj(G_fx)`` — unbiased by noise on the input; noise of
  PSD ``N_xx`` on the output biases it high: ``E[H2] = H (1 + N_xx/S_xx)``.
* ``Hv`` — total least squares. Each segment gives a point ``z_k = [F_k, X_k]^T`` in C^2; a
  noise-free linear system puts every point on the line ``z = F [1, H]^T``. The direction
  that minimises the summed squared *perpendicular* distances of the points to the line is
  the principal eigenvector ``u`` of the 2x2 Hermitian spectral matrix::

      S = <z z^H> = [[G_ff,  G_xf],
                     [G_fx,  G_xx]]

  and ``Hv = u_2 / u_1``. With ``S = S_ff [1, H]^T [1, conj(H)] + N I`` (equal noise PSD ``N``
  on input and output) the eigenvectors of ``S`` are those of the rank-one signal part, so
  ``Hv = H`` exactly: Hv is unbiased when the noise on both channels has equal PSD. Solving
  ``(S - lambda_max I) u = 0`` with ``lambda_max = (G_ff + G_xx)/2 + sqrt(((G_xx - G_ff)/2)^2 + |G_fx|^2)``
  gives the closed form::

      Hv = (G_xx - G_ff + sqrt((G_xx - G_ff)^2 + 4 |G_fx|^2)) / (2 G_xf)

  If the noise PSD ratio ``kappa = N_xx / N_ff`` is known and not 1, the input is rescaled by
  ``sqrt(kappa)`` before the eigen-analysis (the "Hs" estimator); ``kappa -> inf`` gives H1,
  ``kappa -> 0`` gives H2.
* Ordinary coherence ``gamma^2 = |G_fx|^2 / (G_ff G_xx)``. With noise on the output only it is
  ``S_xx / (S_xx + N_xx)`` (signal-to-total output power).

Frequency resolution: ``df = fs / nperseg``. The window smears a resonance of half-power
bandwidth ``B = 2 zeta f_n``. Measured on an exact 2-dof model (tests/test_frf.py, Hann window,
zeta = 5 %) the noise-free ``|H1|`` at the peak is biased low by about ``1.1 (df/B)^2``:
-7 % at ``df = B/4``, -2 % at ``B/8``, -0.44 % at ``B/16``, -0.06 % at ``B/32``. Choose
``df <= B/16`` for < 0.5 % (``segment_length_for_resolution`` picks ``nperseg``).

Random error (Bendat & Piersol Eq. 9.90): the normalised random error of ``|H1|`` is
``sqrt(1 - gamma^2) / (|gamma| sqrt(2 n_d))`` for ``n_d`` averages.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

import numpy as np
from scipy import signal as _sps

from ..errors import MachdynInputError

__all__ = [
    "CrossSpectra",
    "FRFEstimate",
    "cross_spectra",
    "merge_cross_spectra",
    "frf_from_spectra",
    "frf_estimate",
    "hv_from_spectra",
    "segment_length_for_resolution",
    "receptance",
    "periodic_response",
]


@dataclass(frozen=True)
class CrossSpectra:
    """Segment-averaged one-sided spectral densities of an input/output pair.

    Attributes
    ----------
    frequency_hz : ndarray
        Frequency axis, Hz (``rfftfreq(nperseg, 1/fs)``).
    g_ff : ndarray
        Input auto spectral density ``G_ff``, (input unit)^2/Hz.
    g_xx : ndarray
        Output auto spectral density ``G_xx``, (output unit)^2/Hz.
    g_fx : ndarray of complex
        Cross spectral density ``G_fx = <conj(F) X>``, input unit * output unit / Hz.
    n_averages : int
        Number of segments averaged (summed over all records).
    fs : float
        Sampling frequency, Hz.
    nperseg : int
        Segment length, samples.
    """

    frequency_hz: np.ndarray
    g_ff: np.ndarray
    g_xx: np.ndarray
    g_fx: np.ndarray
    n_averages: int
    fs: float
    nperseg: int

    @property
    def resolution_hz(self) -> float:
        """Frequency resolution ``fs / nperseg``, Hz."""
        return self.fs / self.nperseg


@dataclass(frozen=True)
class FRFEstimate:
    """FRF estimates and coherence on one frequency axis.

    Attributes
    ----------
    frequency_hz : ndarray
        Frequency axis, Hz.
    h1, h2, hv : ndarray of complex
        H1, H2 and Hv (total-least-squares) estimates, output unit / input unit.
    coherence : ndarray
        Ordinary coherence ``gamma^2`` in [0, 1], dimensionless.
    spectra : CrossSpectra
        The averaged spectra they were computed from.
    """

    frequency_hz: np.ndarray
    h1: np.ndarray
    h2: np.ndarray
    hv: np.ndarray
    coherence: np.ndarray
    spectra: CrossSpectra

    @property
    def n_averages(self) -> int:
        """Number of averaged segments."""
        return self.spectra.n_averages

    @property
    def resolution_hz(self) -> float:
        """Frequency resolution, Hz."""
        return self.spectra.resolution_hz


def _as_record(values, field: str) -> np.ndarray:
    arr = np.asarray(values, dtype=float)
    if arr.ndim != 1:
        raise MachdynInputError(f"expected a 1-D record, got shape {arr.shape}", field=field,
                                fix="pass one 1-D array per record (a list for several records)")
    if not np.all(np.isfinite(arr)):
        raise MachdynInputError("record contains NaN or inf", field=field,
                                fix="remove or interpolate the non-finite samples")
    return arr


def _check_common(fs: float, nperseg: int, overlap: float) -> None:
    if not np.isfinite(fs) or fs <= 0:
        raise MachdynInputError(f"sampling frequency must be positive, got {fs}", field="fs",
                                fix="give fs in Hz, e.g. fs=10240.0")
    if int(nperseg) != nperseg or nperseg < 8:
        raise MachdynInputError(f"nperseg must be an integer >= 8, got {nperseg}", field="nperseg",
                                fix="use segment_length_for_resolution(fs, df) to choose it")
    if not 0.0 <= overlap < 1.0:
        raise MachdynInputError(f"overlap must be in [0, 1), got {overlap}", field="overlap",
                                fix="use a fraction such as 0.5 (50 % overlap)")


def segment_length_for_resolution(fs: float, max_resolution_hz: float) -> int:
    """Smallest power-of-two segment length with ``fs / nperseg <= max_resolution_hz``.

    Parameters
    ----------
    fs : float
        Sampling frequency, Hz.
    max_resolution_hz : float
        Largest acceptable frequency resolution, Hz (e.g. half-power bandwidth / 16).

    Returns
    -------
    int
        Segment length ``nperseg``, samples.
    """
    if not (np.isfinite(max_resolution_hz) and max_resolution_hz > 0):
        raise MachdynInputError(f"resolution must be positive, got {max_resolution_hz}",
                                field="max_resolution_hz", fix="give a resolution in Hz > 0")
    _check_common(fs, 8, 0.0)
    return int(2 ** np.ceil(np.log2(max(8.0, fs / max_resolution_hz))))


def cross_spectra(f, x, fs: float, *, nperseg: int, window: str | tuple = "hann",
                  overlap: float = 0.5, detrend: str | bool = "constant") -> CrossSpectra:
    """Segment-averaged auto and cross spectral densities of one input/output record.

    Parameters
    ----------
    f, x : array_like, shape (n,)
        Input and output records, sampled together, any units.
    fs : float
        Sampling frequency, Hz.
    nperseg : int
        Segment length, samples; resolution ``fs / nperseg`` Hz.
    window : str or tuple, optional
        Window passed to ``scipy.signal.get_window`` (default Hann).
    overlap : float, optional
        Segment overlap fraction in [0, 1) (default 0.5).
    detrend : {'constant', 'linear', False}, optional
        Per-segment detrending, as ``scipy.signal.welch`` (default ``'constant'``).

    Returns
    -------
    CrossSpectra
        One-sided densities; ``g_ff`` equals ``scipy.signal.welch(f, fs, window, nperseg,
        noverlap)`` and ``g_fx`` equals ``scipy.signal.csd(f, x, ...)``.

    Raises
    ------
    MachdynInputError
        Records of different length, non-finite samples, record shorter than ``nperseg``.
    """
    _check_common(fs, nperseg, overlap)
    nperseg = int(nperseg)
    f = _as_record(f, "inputs")
    x = _as_record(x, "outputs")
    if f.size != x.size:
        raise MachdynInputError(f"input has {f.size} samples but output has {x.size}",
                                field="outputs", fix="input and output must be sampled together")
    if f.size < nperseg:
        raise MachdynInputError(f"record of {f.size} samples is shorter than nperseg={nperseg}",
                                field="inputs", fix="use a longer record or a smaller nperseg")
    noverlap = int(np.floor(overlap * nperseg))
    step = nperseg - noverlap
    n_seg = 1 + (f.size - nperseg) // step
    win = _sps.get_window(window, nperseg)
    scale = 1.0 / (fs * np.sum(win ** 2))

    idx = np.arange(nperseg)[None, :] + step * np.arange(n_seg)[:, None]
    fseg = f[idx]
    xseg = x[idx]
    if detrend:
        fseg = _sps.detrend(fseg, axis=-1, type=detrend)
        xseg = _sps.detrend(xseg, axis=-1, type=detrend)
    F = np.fft.rfft(fseg * win, axis=-1)
    X = np.fft.rfft(xseg * win, axis=-1)
    one_sided = np.full(F.shape[-1], 2.0)
    one_sided[0] = 1.0
    if nperseg % 2 == 0:
        one_sided[-1] = 1.0
    g_ff = scale * one_sided * np.mean(np.abs(F) ** 2, axis=0)
    g_xx = scale * one_sided * np.mean(np.abs(X) ** 2, axis=0)
    g_fx = scale * one_sided * np.mean(np.conj(F) * X, axis=0)
    return CrossSpectra(np.fft.rfftfreq(nperseg, 1.0 / fs), g_ff, g_xx, g_fx, int(n_seg),
                        float(fs), nperseg)


def merge_cross_spectra(parts: Sequence[CrossSpectra]) -> CrossSpectra:
    """Pool spectra averaged in several runs into one average over all their segments.

    Each part is weighted by its number of segments, so merging 7 runs of 20 averages gives
    exactly the 140-segment average (Dalpiaz & Maggiore 1992, Sec. 4.1: 20 averages at each of
    7 speeds).

    Parameters
    ----------
    parts : sequence of CrossSpectra
        Spectra with identical ``fs`` and ``nperseg``.

    Returns
    -------
    CrossSpectra
        Pooled spectra, ``n_averages`` = sum of the parts'.
    """
    parts = list(parts)
    if not parts:
        raise MachdynInputError("no spectra to merge", field="parts", fix="pass at least one record")
    first = parts[0]
    for i, p in enumerate(parts[1:], start=1):
        if p.nperseg != first.nperseg or p.fs != first.fs:
            raise MachdynInputError(
                f"run {i} has fs={p.fs} Hz, nperseg={p.nperseg}; run 0 has fs={first.fs} Hz, "
                f"nperseg={first.nperseg}", field=f"parts[{i}]",
                fix="resample the runs to one fs and use one nperseg")
    n = np.array([p.n_averages for p in parts], dtype=float)
    w = n / n.sum()
    g_ff = sum(wi * p.g_ff for wi, p in zip(w, parts))
    g_xx = sum(wi * p.g_xx for wi, p in zip(w, parts))
    g_fx = sum(wi * p.g_fx for wi, p in zip(w, parts))
    return CrossSpectra(first.frequency_hz, g_ff, g_xx, g_fx, int(n.sum()), first.fs, first.nperseg)


def hv_from_spectra(g_ff, g_xx, g_fx, *, noise_ratio: float = 1.0) -> np.ndarray:
    """Total-least-squares FRF estimate Hv (Allemang; ref. [11] of Dalpiaz & Maggiore 1992).

    ``Hv = u_2/u_1`` for the principal eigenvector ``u`` of ``[[G_ff, G_xf], [G_fx, G_xx]]``,
    closed form ``(G_xx - G_ff + sqrt((G_xx - G_ff)^2 + 4|G_fx|^2)) / (2 G_xf)`` (derivation in
    the module docstring). Unbiased when the input and output noise PSDs are equal; give their
    ratio ``noise_ratio = N_xx / N_ff`` otherwise (the input is rescaled by its square root).

    Parameters
    ----------
    g_ff, g_xx : array_like
        Input and output auto spectral densities, unit^2/Hz.
    g_fx : array_like of complex
        Cross spectral density ``<conj(F) X>``.
    noise_ratio : float, optional
        Output-to-input noise PSD ratio ``N_xx / N_ff`` in (output unit / input unit)^2
        (default 1: the classical Hv).

    Returns
    -------
    ndarray of complex
        Hv, output unit / input unit (NaN where ``G_fx = 0``).
    """
    if not (np.isfinite(noise_ratio) and noise_ratio > 0):
        raise MachdynInputError(f"noise_ratio must be positive, got {noise_ratio}", field="noise_ratio",
                                fix="give N_xx/N_ff > 0 (1.0 for the classical Hv)")
    s = np.sqrt(noise_ratio)
    a = noise_ratio * np.asarray(g_ff, dtype=float)      # scaled input auto spectrum
    c = np.asarray(g_xx, dtype=float)
    b = s * np.asarray(g_fx, dtype=complex)              # scaled cross spectrum
    d = c - a
    root = np.sqrt(d * d + 4.0 * np.abs(b) ** 2)
    with np.errstate(divide="ignore", invalid="ignore"):
        # Hv_scaled = (lambda_max - a) / conj(b) = (d + root) / (2 conj(b)); for d < 0 the sum
        # cancels, so use the equivalent 2 b / (root - d) there (no cancellation).
        h_scaled = np.where(d >= 0, (d + root) / (2.0 * np.conj(b)), 2.0 * b / (root - d))
    return s * h_scaled


def frf_from_spectra(spectra: CrossSpectra, *, noise_ratio: float = 1.0) -> FRFEstimate:
    """H1, H2, Hv and coherence from averaged spectra.

    Parameters
    ----------
    spectra : CrossSpectra
        Averaged spectra (``cross_spectra`` / ``merge_cross_spectra``).
    noise_ratio : float, optional
        ``N_xx / N_ff`` for Hv (default 1); see ``hv_from_spectra``.

    Returns
    -------
    FRFEstimate
    """
    g_ff, g_xx, g_fx = spectra.g_ff, spectra.g_xx, spectra.g_fx
    with np.errstate(divide="ignore", invalid="ignore"):
        h1 = g_fx / g_ff
        h2 = g_xx / np.conj(g_fx)
        coh = np.abs(g_fx) ** 2 / (g_ff * g_xx)
    hv = hv_from_spectra(g_ff, g_xx, g_fx, noise_ratio=noise_ratio)
    return FRFEstimate(spectra.frequency_hz, h1, h2, hv, np.clip(coh, 0.0, 1.0), spectra)


def frf_estimate(inputs, outputs, fs: float, *, nperseg: int, window: str | tuple = "hann",
                 overlap: float = 0.5, detrend: str | bool = "constant",
                 noise_ratio: float = 1.0) -> FRFEstimate:
    """Estimate H1, H2, Hv and coherence from one record or a list of records.

    Several records (e.g. runs at different speeds) are pooled: every segment of every record
    counts as one average (``merge_cross_spectra``).

    Parameters
    ----------
    inputs, outputs : array_like or list of array_like
        Input (excitation) and output (response) records; a list of records for several runs.
        In Dalpiaz & Maggiore 1992 Sec. 4.1 the input is the output-member acceleration and the
        output the case acceleration, giving ``H_cm`` with ``F_c = H_cm F_m``.
    fs : float
        Sampling frequency, Hz (common to all records).
    nperseg : int
        Segment length, samples (resolution ``fs/nperseg`` Hz; keep it <= half-power bandwidth/16).
    window, overlap, detrend
        As in ``cross_spectra``.
    noise_ratio : float, optional
        ``N_xx / N_ff`` for Hv (default 1).

    Returns
    -------
    FRFEstimate
    """
    if isinstance(inputs, (list, tuple)) != isinstance(outputs, (list, tuple)):
        raise MachdynInputError("inputs and outputs must both be lists of records or both single records",
                                field="outputs", fix="wrap single records in a list on both sides")
    if isinstance(inputs, (list, tuple)):
        if len(inputs) != len(outputs) or not inputs:
            raise MachdynInputError(f"{len(inputs)} input records but {len(outputs)} output records",
                                    field="outputs", fix="give one output record per input record")
        parts = [cross_spectra(fi, xi, fs, nperseg=nperseg, window=window, overlap=overlap,
                               detrend=detrend) for fi, xi in zip(inputs, outputs)]
        spectra = merge_cross_spectra(parts)
    else:
        spectra = cross_spectra(inputs, outputs, fs, nperseg=nperseg, window=window,
                                overlap=overlap, detrend=detrend)
    return frf_from_spectra(spectra, noise_ratio=noise_ratio)


def receptance(mass, damping, stiffness, frequency_hz) -> np.ndarray:
    """Exact receptance matrix ``H(omega) = (K - omega^2 M + i omega C)^-1`` of a linear system.

    Parameters
    ----------
    mass, damping, stiffness : array_like, shape (n, n)
        Mass (kg), viscous damping (N s/m) and stiffness (N/m) matrices.
    frequency_hz : array_like, shape (m,)
        Frequencies, Hz.

    Returns
    -------
    ndarray of complex, shape (m, n, n)
        ``H[j, r, s]`` = displacement of dof r (m) per unit harmonic force at dof s (N).
    """
    m = np.atleast_2d(np.asarray(mass, dtype=float))
    c = np.atleast_2d(np.asarray(damping, dtype=float))
    k = np.atleast_2d(np.asarray(stiffness, dtype=float))
    w = 2.0 * np.pi * np.atleast_1d(np.asarray(frequency_hz, dtype=float))
    dyn = k[None] - (w ** 2)[:, None, None] * m[None] + 1j * w[:, None, None] * c[None]
    return np.linalg.inv(dyn)


def periodic_response(excitation, fs: float, frf) -> np.ndarray:
    """Steady-state response of a linear system to a record treated as one period.

    The record's DFT is multiplied by the exact FRF at the DFT bins and transformed back
    (circular convolution): the response of the system to the periodic extension of the record,
    with no transient and no discretisation error in the FRF (exact at every bin below Nyquist).

    Parameters
    ----------
    excitation : array_like, shape (n,)
        Input record (e.g. force, N).
    fs : float
        Sampling frequency, Hz.
    frf : callable
        ``frf(frequency_hz) -> complex ndarray``, output unit per input unit.

    Returns
    -------
    ndarray, shape (n,)
        Response record, output unit.
    """
    e = _as_record(excitation, "excitation")
    _check_common(fs, 8, 0.0)
    freq = np.fft.rfftfreq(e.size, 1.0 / fs)
    h = np.asarray(frf(freq), dtype=complex)
    if e.size % 2 == 0:
        h[-1] = h[-1].real        # Nyquist bin of a real signal must be real
    h[0] = h[0].real
    return np.fft.irfft(np.fft.rfft(e) * h, n=e.size)
