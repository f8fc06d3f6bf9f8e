"""Rivola, Carlini & Dalpiaz (c. 2002), Figs. 4-6: valve acceleration over one revolution.

The numerical valve motion is the acceleration of the head mass m5 of the 12-dof model; the
'experimental' one is the bench truth recorded by the laser vibrometer and differentiated
numerically, as the paper did (SYNTHETIC). Both are normalised by the theoretical maximum,
the peak of the rigid lift law's acceleration at that speed, over the camshaft angle of the
last simulated revolution (a once-per-revolution reference at the mean speed).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from machdyn.errors import MachdynInputError
from machdyn.models import simulate
from machdyn.studies.rivola2002._bench import record_bench, rivola2002_truth_model
from machdyn.studies.rivola2002._drive import rivola2002_12dof
from machdyn.studies.rivola2002._params import load_rivola2002_bench, rivola2002_cam_pair

__all__ = ["AccelerationComparison", "valve_acceleration_comparison",
           "theoretical_max_acceleration", "phase_peaks"]


@dataclass(frozen=True)
class AccelerationComparison:
    """Normalised valve acceleration over one revolution, model and bench (Figs. 4-6).

    Attributes
    ----------
    speed_rpm : float
    theoretical_max_m_s2 : float
        Peak of the rigid lift law's acceleration at this speed [m/s^2].
    model_angle_deg, model_norm : numpy.ndarray
        Camshaft angle [deg] and the model's m5 acceleration / theoretical max [-].
    bench_angle_deg, bench_norm : numpy.ndarray
        The same for the recorded, numerically differentiated bench acceleration (SYNTHETIC).
    rigid_norm_on_model : numpy.ndarray
        The rigid law's acceleration / its maximum on the model's angles (1 at its peak).
    """

    speed_rpm: float
    theoretical_max_m_s2: float
    model_angle_deg: np.ndarray
    model_norm: np.ndarray
    bench_angle_deg: np.ndarray
    bench_norm: np.ndarray
    rigid_norm_on_model: np.ndarray


def theoretical_max_acceleration(speed_rpm: float) -> float:
    """Peak acceleration of the rigid reconstructed lift law at ``speed_rpm`` [m/s^2]."""
    pair = rivola2002_cam_pair()
    th = np.linspace(0.0, 2.0 * np.pi, 36000, endpoint=False)
    w = float(speed_rpm) * np.pi / 30.0
    return float(np.max(pair.positive.evaluate(th)[2]) * w * w)


def _last_revolution(t, y, period, n_rev):
    t0 = (n_rev - 1) * period
    sel = (t >= t0) & (t < t0 + period)
    return 360.0 * (t[sel] - t0) / period, y[sel]


def valve_acceleration_comparison(speed_rpm: float, *, n_revolutions: int = 3,
                                  seed: int | None = None, model=None) -> AccelerationComparison:
    """Model vs bench valve acceleration at one camshaft speed (Figs. 4-6).

    Parameters
    ----------
    speed_rpm : float
        Camshaft speed [rev/min].
    n_revolutions : int
        Revolutions simulated from the nominal-speed start (>= 2); the last one is shown.
    seed : int, optional
        Vibrometer noise seed (default the bench file's ``vib_seed``).
    model : machdyn.models.Model, optional
        A variant of the 12-dof model at ``speed_rpm`` to compare with the bench (Fig. 9's
        constant rocker stiffness); default :func:`rivola2002_12dof` at that speed.
    """
    if int(n_revolutions) < 2:
        raise MachdynInputError(f"n_revolutions must be >= 2, got {n_revolutions}",
                                field="n_revolutions", fix="give 2 or more (settling)")
    n = int(n_revolutions)
    period = 60.0 / float(speed_rpm)
    a_max = theoretical_max_acceleration(speed_rpm)
    bench = load_rivola2002_bench()
    model = rivola2002_12dof(speed_rpm) if model is None else model
    model_run = simulate(model, n * period, output_rate_hz=200000)
    ang_m, acc_m = _last_revolution(model_run.time_s, model_run.coordinate("x5", "acceleration"),
                                    period, n)
    truth_run = simulate(rivola2002_truth_model(speed_rpm), n * period,
                         output_rate_hz=float(bench["fs_simulation"]))
    rec = record_bench(truth_run, bench=bench, seed=seed)
    t_rec, acc_rec = rec.acceleration()
    ang_b, acc_b = _last_revolution(np.asarray(t_rec) + float(truth_run.time_s[0]), acc_rec,
                                    period, n)
    w = float(speed_rpm) * np.pi / 30.0
    rigid = rivola2002_cam_pair().positive.evaluate(np.radians(ang_m))[2] * w * w
    return AccelerationComparison(float(speed_rpm), a_max, ang_m, acc_m / a_max, ang_b,
                                  acc_b / a_max, rigid / a_max)


def phase_peaks(angle_deg, norm, phases) -> dict:
    """Peak of a normalised trace inside each named angle window, in the phase's sign.

    Parameters
    ----------
    angle_deg, norm : array_like
    phases : dict
        ``{name: (start_deg, end_deg, sign)}``; sign +1 takes the maximum (a positive
        acceleration phase), -1 the minimum (the negative phase).

    Returns
    -------
    dict
        ``{name: peak value}``.
    """
    a = np.asarray(angle_deg, float)
    y = np.asarray(norm, float)
    out = {}
    for name, spec in phases.items():
        if len(spec) != 3 or spec[2] not in (1, -1):
            raise MachdynInputError(f"phase '{name}' must be (start_deg, end_deg, +1|-1)",
                                    field="phases", fix="e.g. {'negative': (154, 252, -1)}")
        lo, hi, sign = spec
        sel = (a >= lo) & (a < hi)
        if not np.any(sel):
            raise MachdynInputError(f"no samples in phase '{name}' ({lo}-{hi} deg)",
                                    field="phases", fix="give windows inside 0-360 deg")
        out[name] = float(np.max(y[sel]) if sign > 0 else np.min(y[sel]))
    return out
