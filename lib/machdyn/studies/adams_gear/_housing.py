"""adams-gear Figs. 6-8: bearing-housing velocities of the output shaft and their spectrum.

The paper records the velocity "on the output bearing" in the radial directions Y (vertical)
and Z (horizontal) with a 0.5 ms output step (Nyquist 1000 Hz), so its "harmonics" of the
575 Hz mesh cannot be the true 1150 and 1725 Hz lines. Here the model is sampled fast enough
for them, and the paper's sampling is imitated by taking every n-th sample of the fast output
(point samples, no anti-alias filter, as a solver's output step), so the figure shows where the
true harmonics alias to (:func:`machdyn.signal.alias_frequency_hz`).
"""
from __future__ import annotations

import numpy as np
import pandas as pd

from machdyn.errors import MachdynInputError
from machdyn.models import load_model, simulate
from machdyn.paths import resolve
from machdyn.signal import alias_frequency_hz, amplitude_spectrum

from ._pair_model import GEAR_PAIR_MODEL

__all__ = ["housing_velocity_run", "point_samples", "mesh_harmonic_lines"]


def housing_velocity_run(t_end_s: float, output_rate_hz: float, model=None) -> pd.DataFrame:
    """Simulate the gear pair and return the output bearing's housing velocities.

    Parameters
    ----------
    t_end_s : float
        Simulated time, s (the paper: 5 s).
    output_rate_hz : float
        Output sample rate, Hz (e.g. 20000: lines up to 10 kHz).
    model : Model, optional
        Default ``params/models/adams_gear_pair.yaml``.

    Returns
    -------
    pandas.DataFrame
        ``time_s``, ``vy_m_s``, ``vz_m_s`` (output shaft centre velocity relative to the
        frame, Y vertical and Z horizontal = across the bushing), ``omega1_rad_s``,
        ``omega2_rad_s``.
    """
    m = load_model(resolve(GEAR_PAIR_MODEL)) if model is None else model
    r = simulate(m, float(t_end_s), output_rate_hz=float(output_rate_hz))
    df = r.to_dataframe()
    return pd.DataFrame(dict(time_s=np.asarray(r.time_s, float), vy_m_s=df["y2.velocity"].to_numpy(),
                             vz_m_s=df["z2.velocity"].to_numpy(), omega1_rad_s=df["theta1.velocity"].to_numpy(),
                             omega2_rad_s=df["theta2.velocity"].to_numpy()))


def point_samples(time_s, x, step_s: float):
    """Every n-th sample, ``n = step_s / dt`` (must be an integer): a solver's output step.

    Raises
    ------
    MachdynInputError
        ``step_s`` is not an integer multiple of the sample spacing.
    """
    t = np.asarray(time_s, float)
    dt = float(np.median(np.diff(t)))
    n = step_s / dt
    if abs(n - round(n)) > 1e-6 * n or round(n) < 1:
        raise MachdynInputError(f"output step {step_s} s is not a multiple of the sample spacing {dt} s",
                                field="step_s", fix="simulate at an output rate that is a multiple of 1/step")
    n = int(round(n))
    return t[::n], np.asarray(x, float)[::n]


def mesh_harmonic_lines(time_s, x, gmf_hz: float, n_harmonics: int, paper_step_s: float) -> pd.DataFrame:
    """Mesh harmonics in the fast record and where the paper's output step puts them.

    Parameters
    ----------
    time_s, x : array_like
        The fast record (uniform).
    gmf_hz : float
        Mesh frequency, Hz.
    n_harmonics : int
        Harmonics ``k = 1..n``.
    paper_step_s : float
        The paper's output step (0.5 ms).

    Returns
    -------
    pandas.DataFrame
        Per k: ``true_hz`` = k GMF, ``amplitude`` (largest bin within 1.5 bins of it, fast
        spectrum), ``alias_hz`` (apparent frequency at the paper's rate),
        ``paper_amplitude`` (largest bin within 1.5 bins of ``alias_hz`` in the spectrum of
        the point samples), ``aliased`` (``alias_hz != true_hz``).
    """
    t = np.asarray(time_s, float)
    fs = 1.0 / float(np.median(np.diff(t)))
    sp = amplitude_spectrum(np.asarray(x, float), fs)
    tp, xp = point_samples(t, x, paper_step_s)
    spp = amplitude_spectrum(xp, 1.0 / paper_step_s)

    def level(s, f):
        df = s.freqs_hz[1] - s.freqs_hz[0]
        sel = np.abs(s.freqs_hz - f) <= 1.5 * df
        return float(s.amplitude[sel].max()) if sel.any() else float("nan")

    rows = []
    for k in range(1, int(n_harmonics) + 1):
        f = k * float(gmf_hz)
        fa = float(alias_frequency_hz(f, 1.0 / paper_step_s))
        rows.append(dict(k=k, true_hz=f, amplitude=level(sp, f), alias_hz=fa,
                         paper_amplitude=level(spp, fa), aliased=not np.isclose(fa, f)))
    return pd.DataFrame(rows)
