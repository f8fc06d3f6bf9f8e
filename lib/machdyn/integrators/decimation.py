"""Output decimation: from the integration step to the requested output sample rate.

Two stages, both linear-phase, documented responses:

1. **Block average** (boxcar / first-order CIC) over ``block`` integration steps, done
   inside the kernel while integrating (so a long simulation never stores every step).
   Amplitude response at frequency f, step dt: ``|H1(f)| = |sin(pi f B dt) / (B sin(pi f dt))|``
   with nulls at multiples of the block rate ``1/(B dt)``; the block value is stamped at
   the block centre ``t = (j B + (B-1)/2) dt`` (zero phase there).
2. **FIR** decimation by ``fir_factor`` (1, 2 or 4) with ``scipy.signal.resample_poly``:
   Kaiser-window (beta = 5) low-pass of ``20 * fir_factor + 1`` taps, cutoff at the output
   Nyquist frequency, delay compensated (zero phase), edges padded by a fitted line
   (``padtype='line'``) — so the first/last ~10 output samples feel the edge.

:func:`decimation_plan` picks ``fir_factor = 4`` whenever the total factor allows it, so
that the boxcar only has to suppress images near multiples of 4x the output rate (where
its own response already has nulls) and its passband droop at the output Nyquist is
``|H1| = sin(pi/8)/(pi/8) ~= 0.974`` (-0.23 dB); :func:`decimation_response` evaluates
the combined response.
"""
from __future__ import annotations

import math

import numpy as np
from scipy import signal

from machdyn.errors import MachdynInputError

__all__ = ["decimation_plan", "block_average", "fir_decimate", "decimation_response",
           "auto_time_step"]


def decimation_plan(dt_s, output_rate_hz):
    """Split the decimation factor ``1/(dt fs)`` into block and FIR stages.

    Parameters
    ----------
    dt_s : float
        Integration (or sampling) step [s].
    output_rate_hz : float or None
        Output sample rate [Hz]; ``None`` keeps every step.

    Returns
    -------
    (int, int)
        ``(block, fir_factor)`` with ``block * fir_factor = 1 / (dt fs)``.

    Raises
    ------
    MachdynInputError
        If ``1/(dt fs)`` is not an integer (within 1e-6) or the output rate exceeds 1/dt.
    """
    if output_rate_hz is None:
        return 1, 1
    ratio = 1.0 / (dt_s * output_rate_hz)
    total = int(round(ratio))
    if total < 1 or abs(ratio - total) > 1e-6 * max(1.0, ratio):
        raise MachdynInputError(
            f"the output rate {output_rate_hz} Hz is not an integer fraction of 1/dt = "
            f"{1 / dt_s:.6g} Hz (ratio {ratio:.6g})", field="output_rate_hz",
            fix=f"use dt_s = 1/(n * output_rate_hz), e.g. {1 / (math.ceil(ratio) * output_rate_hz):.6g} s, "
                "or leave dt_s=None (chosen automatically)")
    for fir in (4, 2):
        if total % fir == 0 and total >= 2 * fir:
            return total // fir, fir
    return total, 1


def auto_time_step(dt_max_s, output_rate_hz, safety=0.8):
    """The largest step ``<= safety * dt_max`` that divides the output period evenly.

    Returns
    -------
    float
        ``dt`` [s]; with an output rate, ``1/(dt fs)`` is an integer (a multiple of 4
        when >= 8, so the FIR stage can decimate by 4).
    """
    dt = safety * dt_max_s
    if output_rate_hz is None:
        return dt
    total = math.ceil(1.0 / (output_rate_hz * dt) - 1e-9)
    if total >= 8:
        total = 4 * math.ceil(total / 4)
    return 1.0 / (output_rate_hz * total)


def block_average(x, block):
    """Mean over consecutive blocks of ``block`` rows (drops an incomplete last block)."""
    x = np.asarray(x, float)
    n = x.shape[0] // block
    return x[: n * block].reshape((n, block) + x.shape[1:]).mean(axis=1)


_FIR_TAPS: dict = {}


def _fir_taps(factor):
    """The taps ``resample_poly(x, 1, factor)`` designs with its default Kaiser window
    (``firwin(20 factor + 1, 1/factor, ("kaiser", 5.0))``), designed once per factor."""
    taps = _FIR_TAPS.get(factor)
    if taps is None:
        taps = _FIR_TAPS[factor] = signal.firwin(2 * 10 * factor + 1, 1.0 / factor,
                                                 window=("kaiser", 5.0))
    return taps


def fir_decimate(x, factor):
    """FIR decimation by ``factor`` along axis 0 (``resample_poly``, Kaiser beta 5)."""
    if factor == 1:
        return np.asarray(x, float)
    return signal.resample_poly(np.asarray(x, float), 1, factor, axis=0, padtype="line",
                                window=_fir_taps(factor))


def decimation_response(frequency_hz, dt_s, block, fir_factor):
    """Amplitude response of the two-stage decimation at ``frequency_hz``.

    Parameters
    ----------
    frequency_hz : array_like
        Frequencies [Hz] (of the signal before decimation).
    dt_s : float
        Integration step [s].
    block, fir_factor : int
        From :func:`decimation_plan`.

    Returns
    -------
    numpy.ndarray
        ``|H1(f) H2(f)|`` (H2 evaluated from the same resample_poly filter taps).
    """
    f = np.asarray(frequency_hz, float)
    x = np.pi * f * dt_s
    with np.errstate(invalid="ignore", divide="ignore"):
        h1 = np.where(np.abs(np.sin(x)) < 1e-15, 1.0, np.sin(block * x) / (block * np.sin(x)))
    if fir_factor == 1:
        return np.abs(h1)
    taps = signal.firwin(2 * 10 * fir_factor + 1, 1.0 / fir_factor, window=("kaiser", 5.0))
    fs_block = 1.0 / (block * dt_s)
    _, h2 = signal.freqz(taps, worN=2 * np.pi * f / fs_block)
    return np.abs(h1 * h2)
