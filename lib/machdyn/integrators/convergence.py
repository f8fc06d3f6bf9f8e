"""Time-step convergence of the compiled FD kernel, band by band, against the reference path.

A model's automatic step (:func:`machdyn.models.simulate`, ``SAFETY x dt_max``) is chosen for
stability, not accuracy. How accurate it is depends on the band: a cam mechanism's
low orders converge quickly, while the ringing of its contact modes after each impact
carries a phase error that grows with the frequency. And where forces switch (a gap
closing, a friction reversal, a squeeze film giving way to contact), an unlocated switch
inside a step costs O(dt) per event, so the scheme's second order (smooth models,
``tests/test_integrators.py``) drops to first order.

:func:`step_convergence` measures this for any model and coordinate. From one state (for
example a settled cycle), the FD kernel is run at the steps ``dt / k`` of ``dt_factors``,
keeping every step, and the reference path (solve_ivp with located switching events) is
run over the same window; every run is read at the same instants (point samples on the
coarsest step's grid, no interpolation). Errors are relative spectral norms per band:

``e = ||Y - Y_ref||_band / ||Y_ref||_band``   (Hann-windowed FFT of the window),

against the reference (the accuracy) and against the finest FD step (the self-convergence,
which separates the scheme's own error from any gap between the two paths). The observed
order of a band is ``log2(e(dt_a) / e(dt_b))`` between neighbouring steps of ratio 2.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from machdyn.errors import MachdynInputError

__all__ = ["StepConvergence", "step_convergence", "relative_band_errors"]

#: default bands [Hz] of the table
DEFAULT_BANDS_HZ = ((0.0, 500.0), (500.0, 2000.0), (2000.0, 5000.0), (5000.0, 8000.0))


@dataclass(frozen=True)
class StepConvergence:
    """Band errors of the FD kernel at several steps.

    Attributes
    ----------
    dt_s : tuple of float
        The FD steps run [s], coarsest first.
    bands_hz : tuple of (float, float)
        The bands [Hz].
    error_vs_reference : numpy.ndarray
        ``(n_steps, n_bands)`` relative error against the reference path (1).
    error_vs_finest : numpy.ndarray
        ``(n_steps - 1, n_bands)`` relative difference to the finest FD step (1).
    band_share : tuple of float
        Each band's share of the reference signal's energy (1).
    reference : dict
        How the reference was run (``method``, ``rtol``, ``max_step_s``).
    """

    dt_s: tuple
    bands_hz: tuple
    error_vs_reference: np.ndarray
    error_vs_finest: np.ndarray
    band_share: tuple
    reference: dict

    def observed_order(self, against: str = "reference") -> np.ndarray:
        """``(n_steps - 1, n_bands)`` order ``log2(e_i / e_{i+1})`` between neighbouring steps
        (meaningful when the steps halve; ``against``: ``"reference"`` or ``"finest"``)."""
        e = self.error_vs_reference if against == "reference" else self.error_vs_finest
        with np.errstate(divide="ignore", invalid="ignore"):
            return np.log2(e[:-1] / e[1:])

    def markdown(self) -> str:
        """The table: one row per step, errors against the reference (and the finest step)."""
        head = "| dt [us] | " + " | ".join(f"{lo:g}-{hi:g} Hz" for lo, hi in self.bands_hz) + " |"
        lines = [head, "|" + " --- |" * (len(self.bands_hz) + 1)]
        for i, dt in enumerate(self.dt_s):
            cells = []
            for j in range(len(self.bands_hz)):
                c = f"{self.error_vs_reference[i, j]:.2e}"
                if i < self.error_vs_finest.shape[0]:
                    c += f" ({self.error_vs_finest[i, j]:.1e})"
                cells.append(c)
            lines.append(f"| {dt * 1e6:.3g} | " + " | ".join(cells) + " |")
        lines.append("| energy share | " + " | ".join(f"{s:.1e}" for s in self.band_share) + " |")
        return "\n".join(lines)


def relative_band_errors(y, y_ref, fs_hz: float, bands_hz) -> np.ndarray:
    """``||Y - Y_ref|| / ||Y_ref||`` over each band of the Hann-windowed spectra.

    Parameters
    ----------
    y, y_ref : array_like
        Two signals on the same uniform grid (same unit).
    fs_hz : float
        Their sample rate [Hz].
    bands_hz : sequence of (float, float)
        Bands ``[lo, hi)`` [Hz].

    Returns
    -------
    numpy.ndarray
        One relative error per band (1); NaN for a band with no bin or no reference energy.
    """
    y, y_ref = np.asarray(y, float), np.asarray(y_ref, float)
    if y.shape != y_ref.shape or y.ndim != 1:
        raise MachdynInputError(f"the signals differ in shape: {y.shape} vs {y_ref.shape}",
                                field="y", fix="sample both on the same grid")
    w = np.hanning(y.size)
    a, b = np.fft.rfft(w * y), np.fft.rfft(w * y_ref)
    fr = np.fft.rfftfreq(y.size, 1.0 / float(fs_hz))
    out = []
    for lo, hi in bands_hz:
        m = (fr >= lo) & (fr < hi)
        den = float(np.sum(np.abs(b[m]) ** 2))
        out.append(float(np.sqrt(np.sum(np.abs(a[m] - b[m]) ** 2) / den)) if den > 0 else math.nan)
    return np.array(out)


def _band_shares(y_ref, fs_hz, bands_hz):
    w = np.hanning(y_ref.size)
    p = np.abs(np.fft.rfft(w * y_ref)) ** 2
    fr = np.fft.rfftfreq(y_ref.size, 1.0 / fs_hz)
    return tuple(float(p[(fr >= lo) & (fr < hi)].sum() / p.sum()) for lo, hi in bands_hz)


def step_convergence(model, initial_state, duration_s: float, *, dof: str, quantity: str =
                     "acceleration", dt_s: float | None = None, dt_factors=(1, 2, 4, 8, 16),
                     bands_hz=DEFAULT_BANDS_HZ, reference_factor: int = 4,
                     reference_method: str = "LSODA", rtol: float = 1e-10) -> StepConvergence:
    """Run the FD kernel at ``dt / k`` for ``k`` in ``dt_factors`` and the reference path from
    one state, and compare them band by band on one grid of point samples.

    The comparison grid is ``t0 + j dt`` (``dt`` = ``dt_s``): every run keeps every step and
    is read at exactly those instants (the FD run at ``dt / k`` every ``k``-th step, the
    reference every ``reference_factor``-th of its samples at ``dt / reference_factor``), so
    no interpolation enters the comparison. (Interpolating histories with force jumps —
    friction reversals, a contact's damper switching on — between samples would itself add
    broadband errors of the size of the ones measured.)

    Parameters
    ----------
    model : machdyn.models.Model
    initial_state : machdyn.models.SimulationState
        Where every run starts (e.g. ``simulate(..., state_times_s=[t])``'s state).
    duration_s : float
        Length of the compared window after the state [s].
    dof : str
        Compared dof id.
    quantity : {"position", "velocity", "acceleration"}
        Compared quantity of ``dof``.
    dt_s : float, optional
        The coarsest FD step, also the comparison grid's spacing [s] (default: the
        automatic step at a 20 kHz output).
    dt_factors : sequence of int
        Divisors of ``dt_s``, increasing (halving steps give the observed order).
    bands_hz : sequence of (float, float)
        Bands of the table [Hz], below the grid's Nyquist ``1 / (2 dt_s)``.
    reference_factor : int
        The reference path samples at ``dt_s / reference_factor``, also its largest solver
        step.
    reference_method, rtol : str, float
        The reference path's solve_ivp method and relative tolerance.

    Returns
    -------
    StepConvergence

    Raises
    ------
    MachdynInputError
        A non-positive duration, factors that are not increasing positive integers, a band
        above the grid's Nyquist.
    """
    from machdyn.models import simulate
    if not (np.isfinite(duration_s) and duration_s > 0):
        raise MachdynInputError(f"duration_s must be > 0, got {duration_s}", field="duration_s",
                                fix="give the compared window in seconds")
    factors = [int(k) for k in dt_factors]
    if (len(factors) < 2 or any(k < 1 for k in factors) or factors != sorted(set(factors))
            or any(k != f for k, f in zip(factors, dt_factors))):
        raise MachdynInputError(f"dt_factors must be >= 2 increasing positive integers, got "
                                f"{tuple(dt_factors)}", field="dt_factors", fix="e.g. (1, 2, 4, 8)")
    if int(reference_factor) != reference_factor or reference_factor < 1:
        raise MachdynInputError(f"reference_factor must be a positive integer, got "
                                f"{reference_factor!r}", field="reference_factor", fix="e.g. 4")
    if dt_s is None:
        dt_s = simulate(model, 2.0 / 20000.0, output_rate_hz=20000.0).info["dt_s"]
    dt_s = float(dt_s)
    bands = tuple((float(lo), float(hi)) for lo, hi in bands_hz)
    if max(hi for _, hi in bands) > 0.5 / dt_s:
        raise MachdynInputError(f"the bands reach {max(hi for _, hi in bands):g} Hz, above the "
                                f"grid's Nyquist {0.5 / dt_s:g} Hz (1 / (2 dt_s))",
                                field="bands_hz", fix="lower the bands or give a smaller dt_s")
    n = int(np.floor(float(duration_s) / dt_s + 1e-9))
    t1 = float(initial_state.time_s) + (n + 1) * dt_s

    def on_grid(res, k):
        y = np.asarray(res.coordinate(dof, quantity), float)[::k][:n]
        if y.size < n:
            raise RuntimeError(f"a run gave {y.size} of {n} grid samples")
        return y

    rf = int(reference_factor)
    ref = on_grid(simulate(model, t1, method="reference", initial_state=initial_state,
                           dt_s=dt_s / rf, output_rate_hz=None,
                           reference_method=reference_method, rtol=rtol), rf)
    fd = [on_grid(simulate(model, t1, dt_s=dt_s / k, initial_state=initial_state,
                           output_rate_hz=None), k) for k in factors]
    fs = 1.0 / dt_s
    e_ref = np.array([relative_band_errors(y, ref, fs, bands) for y in fd])
    e_fin = np.array([relative_band_errors(y, fd[-1], fs, bands) for y in fd[:-1]])
    return StepConvergence(tuple(dt_s / k for k in factors), bands, e_ref, e_fin,
                           _band_shares(ref, fs, bands),
                           {"method": reference_method, "rtol": float(rtol),
                            "max_step_s": dt_s / rf})
