"""Evidence of expected lines in a spectrum and the labelled-peak tables (shared by both calls).

A line expected at ``f`` is looked for within its order-relative tolerance
``tol(f) = df + rel * f`` (``df`` = bin width, ``rel`` the family's slip or speed tolerance;
:func:`machdyn.signal.catalogue_tolerances_hz`). Its evidence is the largest bin there, as
``prominence_db = 20 log10(level / floor)`` with ``floor`` the running median of the spectrum
(:func:`machdyn.signal.local_floor`) at that bin. The line is *ambiguous* when that bin also
lies within the tolerance window of a line of another family: the peak cannot be attributed
to one source, so it is listed but counts as evidence for neither.

A line is *found* when that prominence reaches a level a noise-only window would reach
only with a stated probability: :func:`noise_line_threshold_db` (the largest of ``N``
bins of a power-averaged spectrum of Gaussian noise over their running median, with the
Welch average's degrees of freedom from :func:`welch_degrees_of_freedom`). A fixed level
(6 dB) is exceeded by chance more often the wider the window and the fewer the averages.
"""
from __future__ import annotations

import numpy as np
import pandas as pd

from machdyn.signal import unexplained_peaks

__all__ = ["LineEvidence", "line_evidence", "ambiguous_families", "nearer_line", "peaks_frame",
           "unexplained_frame", "PEAK_COLUMNS", "welch_degrees_of_freedom",
           "noise_line_threshold_db"]

#: Columns of the labelled-peak tables (``peaks``, ``unexplained``).
PEAK_COLUMNS = ["frequency_hz", "order", "amplitude", "prominence_db", "label", "family",
                "ambiguous", "alternatives"]


class LineEvidence(dict):
    """``{"label", "family", "kind", "frequency_hz", "tolerance_hz", "found_hz", "amplitude",
    "prominence_db", "ambiguous_with"}`` of one expected line."""


def welch_degrees_of_freedom(n_segments: int, segment_length: int, step: int,
                             window: str = "hann") -> float:
    """Equivalent degrees of freedom of a Welch (power-averaged) spectrum bin of noise.

    ``nu = 2 K / (1 + 2 sum_{j=1}^{K-1} (1 - j/K) rho(j s))``, with ``K`` segments, step ``s``
    between segment starts and ``rho(m) = (sum_n w_n w_{n+m})^2 / (sum_n w_n^2)^2`` the
    square of the window's overlap correlation (Percival & Walden 1993, *Spectral Analysis
    for Physical Applications*, Eq. 292b; Welch 1967). Hann at 50 % overlap: correlation
    0.167 (Harris 1978), ``rho = 0.028``, ``nu`` about 1.9 K; no overlap: exactly 2 K.

    Parameters
    ----------
    n_segments : int
        Segments averaged, ``K >= 1``.
    segment_length : int
        Samples per segment.
    step : int
        Samples between segment starts (``segment_length - noverlap``).
    window : str
        scipy window name.

    Returns
    -------
    float
        ``nu`` (1): a noise bin's power over its mean is ``chi2(nu) / nu``.
    """
    from scipy.signal import get_window
    k, n, st = int(n_segments), int(segment_length), int(step)
    if k < 1 or n < 2 or st < 1:
        raise ValueError(f"need n_segments >= 1, segment_length >= 2, step >= 1; got {k}, {n}, {st}")
    w = get_window(window, n, fftbins=True)
    den = float(np.sum(w * w)) ** 2
    acc = 0.0
    for j in range(1, k):
        m = j * st
        if m >= n:
            break
        acc += (1.0 - j / k) * float(np.dot(w[:n - m], w[m:])) ** 2 / den
    return 2.0 * k / (1.0 + 2.0 * acc)


def noise_line_threshold_db(n_bins: int, dof: float, false_alarm: float) -> float:
    """Prominence (dB, ``20 log10`` of amplitude over the running-median floor) that the
    largest of ``n_bins`` noise-only bins exceeds with probability ``false_alarm``.

    Each bin's power is ``sigma^2 chi2(nu) / nu`` (independent bins); the floor is their
    median ``sigma^2 m_nu / nu`` (``m_nu`` the chi-square median). ``P(max > T) = 1 - (1 -
    q)^N`` gives the per-bin tail ``q = 1 - (1 - alpha)^(1/N)`` and ``T = chi2.isf(q, nu) /
    m_nu`` in power, ``10 log10 T`` dB. The floor's own scatter (a median over a few dozen
    bins) is neglected: a few tenths of a dB.

    Parameters
    ----------
    n_bins : int
        Bins searched (the line's tolerance window).
    dof : float
        Degrees of freedom of a bin (:func:`welch_degrees_of_freedom`).
    false_alarm : float
        Probability, in ``(0, 1)``, that a window holding noise only passes.

    Returns
    -------
    float
        Threshold [dB].
    """
    from scipy.stats import chi2
    n = max(int(n_bins), 1)
    a = float(false_alarm)
    if not 0.0 < a < 1.0:
        raise ValueError(f"false_alarm must be in (0, 1), got {false_alarm!r}")
    q = -np.expm1(np.log1p(-a) / n)
    return float(10.0 * np.log10(chi2.isf(q, float(dof)) / chi2.median(float(dof))))


def line_evidence(freqs_hz, amplitude, floor, line, tolerance_hz: float) -> LineEvidence:
    """Largest bin within ``tolerance_hz`` of an expected line, and its level over the floor.

    Parameters
    ----------
    freqs_hz, amplitude, floor : ndarray
        Spectrum axis (Hz), amplitude and local floor (same unit).
    line : SpectralLine
        The expected line.
    tolerance_hz : float
        The line's tolerance, Hz.

    Returns
    -------
    LineEvidence
        ``prominence_db`` NaN when no bin lies within tolerance; ``ambiguous_with`` empty
        (filled by :func:`ambiguous_families`).
    """
    f0 = line.frequency_hz
    sel = np.flatnonzero(np.abs(freqs_hz - f0) <= tolerance_hz)
    ev = LineEvidence(label=line.label, family=line.family, kind=line.kind, frequency_hz=f0,
                      tolerance_hz=float(tolerance_hz), found_hz=np.nan, amplitude=np.nan,
                      prominence_db=np.nan, ambiguous_with=[])
    if sel.size:
        j = sel[np.argmax(amplitude[sel])]
        ev.update(found_hz=float(freqs_hz[j]), amplitude=float(amplitude[j]),
                  prominence_db=float(20 * np.log10(max(amplitude[j], 1e-300) / floor[j])))
    return ev


def ambiguous_families(found_hz: float, own_family: str, lines, tolerances_hz) -> list[str]:
    """Families other than ``own_family`` with a line whose tolerance window holds ``found_hz``."""
    out = []
    if not np.isfinite(found_hz):
        return out
    for ln, t in zip(lines, tolerances_hz):
        if ln.family != own_family and ln.family not in out and abs(ln.frequency_hz - found_hz) <= t:
            out.append(ln.family)
    return out


def nearer_line(found_hz: float, line, lines, tolerances_hz):
    """Label of another line (any family) nearer to ``found_hz`` in units of its own
    tolerance than ``line`` is, or ``None``: the bin then belongs to that line."""
    if not np.isfinite(found_hz):
        return None
    best, best_d = None, None
    for ln, t in zip(lines, tolerances_hz):
        d = abs(ln.frequency_hz - found_hz) / t
        if ln.label == line.label:
            own = d
        elif d <= 1.0 and (best_d is None or d < best_d):
            best, best_d = ln.label, d
    return best if best is not None and best_d < own else None


def peaks_frame(peaks, speed_hz: float) -> pd.DataFrame:
    """Labelled peaks as a table (:data:`PEAK_COLUMNS`; ``order`` = f / shaft speed)."""
    rows = [{"frequency_hz": p.frequency_hz, "order": p.frequency_hz / speed_hz,
             "amplitude": p.amplitude, "prominence_db": p.prominence_db, "label": p.label,
             "family": p.family or "unexplained", "ambiguous": p.ambiguous,
             "alternatives": ", ".join(p.alternatives)} for p in peaks]
    return pd.DataFrame(rows, columns=PEAK_COLUMNS)


def unexplained_frame(peaks, speed_hz: float) -> pd.DataFrame:
    """The unexplained peaks ranked by prominence, most prominent first."""
    return peaks_frame(unexplained_peaks(peaks), speed_hz).reset_index(drop=True)
