"""Once-per-revolution tach of the virtual bench.

Dalpiaz & Maggiore (1992), Section 2.1: the time-synchronous average "was carried out with
the help of a one-per-cam revolution tachometer signal collected using an inductive
proximity probe". The bench makes that signal from the cam angle history: a pulse of
``amplitude_v`` volts while the cam angle, measured from ``position_deg``, is within
``[0, pulse_width_deg)`` of each revolution. With ``edge_width_deg > 0`` each edge is a
raised-cosine ramp of that angular width centred on the switching angle (the finite
switching of a proximity switch as the target enters and leaves its field), so the 50 %
level is crossed exactly at the switching angle; with 0 the pulse is ideal (rectangular).
The tach is sampled directly at the recording rate (a trigger input, not through the
anti-alias filter).
"""
from __future__ import annotations

import math

import numpy as np

from machdyn.errors import MachdynInputError

__all__ = ["tach_signal", "tach_times_from_angle", "cam_angle_constant_speed"]


def _time_and_angle(angle_rad, time_s, field_angle="angle_rad", field_time="time_s"):
    a = np.asarray(angle_rad, dtype=float)
    t = np.asarray(time_s, dtype=float)
    if a.ndim != 1 or t.shape != a.shape or a.size < 2:
        raise MachdynInputError(
            f"angle and time must be 1-D of the same length >= 2 (got {a.shape} and {t.shape})",
            field=field_angle, fix="give one cam angle per time sample")
    for arr, name in ((a, field_angle), (t, field_time)):
        bad = ~np.isfinite(arr)
        if bad.any():
            raise MachdynInputError(f"{name} is not finite at sample {int(np.argmax(bad))}",
                                    field=name, fix="check the simulation output")
    if np.any(np.diff(t) <= 0):
        i = int(np.argmax(np.diff(t) <= 0)) + 1
        raise MachdynInputError(f"time is not strictly increasing at sample {i}",
                                field=field_time, fix="pass increasing sample times")
    if np.any(np.diff(a) <= 0):
        i = int(np.argmax(np.diff(a) <= 0)) + 1
        raise MachdynInputError(
            f"cam angle is not strictly increasing at sample {i} (the cam must turn forward; "
            "pass the unwrapped angle, np.unwrap)", field=field_angle,
            fix="unwrap the angle and check the cam speed is positive")
    return a, t


def cam_angle_constant_speed(time_s, speed_rpm: float, angle0_rad: float = 0.0) -> np.ndarray:
    """Cam angle at constant speed.

    Parameters
    ----------
    time_s : array_like
        Times, s.
    speed_rpm : float
        Cam speed, rpm (> 0). Dalpiaz & Maggiore 1992 test 260-500 rpm.
    angle0_rad : float
        Angle at t = 0, rad.

    Returns
    -------
    ndarray
        Unwrapped angle ``angle0 + 2 pi (rpm / 60) t``, rad.
    """
    rpm = float(speed_rpm)
    if not math.isfinite(rpm) or rpm <= 0:
        raise MachdynInputError(f"speed must be finite and > 0 rpm, got {speed_rpm!r}",
                                field="speed_rpm", fix="give the cam speed in rpm")
    return float(angle0_rad) + 2 * np.pi * rpm / 60.0 * np.asarray(time_s, dtype=float)


def tach_times_from_angle(angle_rad, time_s, *, position_deg: float = 0.0) -> np.ndarray:
    """Times at which the cam passes the tach position (the true once-per-rev times).

    Parameters
    ----------
    angle_rad : array_like
        Unwrapped cam angle history, rad, strictly increasing.
    time_s : array_like
        Its sample times, s.
    position_deg : float
        Tach (target) angular position, deg.

    Returns
    -------
    ndarray
        Times ``t_k``, s, where ``angle(t_k) = position + 2 pi k`` for every integer
        ``k`` inside the record, by linear interpolation of the angle between samples
        (exact for piecewise-linear angle histories; for a smooth angle sampled at
        ``dt`` the error is below ``max|angle''| dt^2 / (8 min angle')``).
    """
    a, t = _time_and_angle(angle_rad, time_s)
    pos = math.radians(float(position_deg))
    k0 = math.ceil((a[0] - pos) / (2 * np.pi))
    k1 = math.floor((a[-1] - pos) / (2 * np.pi))
    if k1 < k0:
        return np.zeros(0)
    targets = pos + 2 * np.pi * np.arange(k0, k1 + 1)
    return np.interp(targets, a, t)


def _ramp(x: np.ndarray) -> np.ndarray:
    """0 for x <= -1/2, 1 for x >= 1/2, raised cosine between (0.5 at x = 0)."""
    return 0.5 * (1.0 + np.sin(np.pi * np.clip(x, -0.5, 0.5)))


def tach_signal(time_s, angle_rad, *, angle_time_s=None, position_deg: float = 0.0,
                pulse_width_deg: float = 10.0, amplitude_v: float = 5.0,
                edge_width_deg: float = 0.0) -> np.ndarray:
    """Once-per-revolution tach pulse train sampled at the recording times.

    Parameters
    ----------
    time_s : array_like
        Recording sample times, s (e.g. ``arange(n) / fs_out``).
    angle_rad : array_like
        Unwrapped cam angle, rad, at ``angle_time_s`` (e.g. the simulation grid);
        linearly interpolated onto ``time_s``.
    angle_time_s : array_like, optional
        Times of ``angle_rad``, s. Default: ``time_s`` (angle already on the recording grid).
    position_deg : float
        Cam angle of the rising edge (the target's leading edge), deg.
    pulse_width_deg : float
        Angular width of the pulse (rising to falling 50 % crossings), deg (> 0).
    amplitude_v : float
        Pulse height, V.
    edge_width_deg : float
        Angular width of each raised-cosine edge, deg (0: ideal rectangular pulse).
        ``pulse_width_deg + edge_width_deg`` must be < 180.

    Returns
    -------
    ndarray
        Tach voltage, V, one sample per ``time_s``. The rising edge crosses
        ``amplitude_v / 2`` exactly when the cam passes ``position_deg``
        (:func:`tach_times_from_angle`).
    """
    t_out = np.asarray(time_s, dtype=float)
    t_ang = t_out if angle_time_s is None else angle_time_s
    a, t_ang = _time_and_angle(angle_rad, t_ang, field_time="angle_time_s")
    if t_out.ndim != 1 or t_out.size < 1 or not np.all(np.isfinite(t_out)):
        raise MachdynInputError("time_s must be a finite 1-D array", field="time_s",
                                fix="pass the recording sample times")
    if t_out[0] < t_ang[0] or t_out[-1] > t_ang[-1]:
        raise MachdynInputError(
            f"recording times [{t_out[0]:g}, {t_out[-1]:g}] s are outside the angle history "
            f"[{t_ang[0]:g}, {t_ang[-1]:g}] s", field="time_s",
            fix="record only inside the simulated interval")
    width = float(pulse_width_deg)
    edge = float(edge_width_deg)
    if not (math.isfinite(width) and width > 0) or not (math.isfinite(edge) and edge >= 0):
        raise MachdynInputError(f"pulse width {pulse_width_deg!r} must be > 0 and edge width "
                                f"{edge_width_deg!r} >= 0 deg", field="pulse_width_deg",
                                fix="e.g. pulse_width_deg=10, edge_width_deg=2")
    if width + edge >= 180.0:
        raise MachdynInputError(f"pulse width + edge width = {width + edge:g} deg is not < 180",
                                field="pulse_width_deg",
                                fix="a once-per-rev pulse is narrow: use e.g. 10 deg")
    amp = float(amplitude_v)
    if not math.isfinite(amp):
        raise MachdynInputError("amplitude is not finite", field="amplitude_v", fix="give volts")
    theta = np.interp(t_out, t_ang, a)
    # angle after the rising-edge position, wrapped to [-180, 180) deg
    phi = (np.degrees(theta) - float(position_deg) + 180.0) % 360.0 - 180.0
    if edge == 0:
        level = ((phi >= 0) & (phi < width)).astype(float)
    else:
        level = _ramp(phi / edge) * (1.0 - _ramp((phi - width) / edge))
    return amp * level
