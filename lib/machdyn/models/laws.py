"""Prescribed motion and force laws of time (inputs and external forces of a model).

Every law returns position (or force), its first and its second time derivative at an
array of times, so the finite-difference kernel can be fed sampled arrays and the
reference integrator can evaluate the same law at any time.
"""
from __future__ import annotations

import importlib
from dataclasses import dataclass, field

import numpy as np
from scipy.interpolate import CubicSpline

__all__ = ["Law", "ConstantLaw", "HarmonicLaw", "TimeTableLaw", "RecordedLaw", "AngleTableLaw",
           "FunctionLaw", "ConstantSpeedLaw", "SpeedRampLaw"]


class Law:
    """A function of time with two derivatives (base class)."""

    def evaluate(self, t_s):
        """Value, first and second derivative at times ``t_s`` [s].

        Returns
        -------
        (numpy.ndarray, numpy.ndarray, numpy.ndarray)
        """
        raise NotImplementedError


@dataclass(frozen=True)
class ConstantLaw(Law):
    """``x(t) = value``."""

    value: float

    def evaluate(self, t_s):
        t = np.asarray(t_s, float)
        return np.full_like(t, self.value), np.zeros_like(t), np.zeros_like(t)


@dataclass(frozen=True)
class HarmonicLaw(Law):
    """``x(t) = offset + amplitude sin(2 pi f t + phase)``; f [Hz], phase [rad]."""

    amplitude: float
    frequency_hz: float
    phase_rad: float = 0.0
    offset: float = 0.0

    def evaluate(self, t_s):
        t = np.asarray(t_s, float)
        om = 2.0 * np.pi * self.frequency_hz
        arg = om * t + self.phase_rad
        return (self.offset + self.amplitude * np.sin(arg), self.amplitude * om * np.cos(arg),
                -self.amplitude * om * om * np.sin(arg))


@dataclass(frozen=True, eq=False)
class TimeTableLaw(Law):
    """Cubic-spline interpolation of a table of time (``periodic``: period = last - first time).

    Outside the table a non-periodic law is held at its end values (zero derivatives).
    """

    time_s: np.ndarray
    values: np.ndarray
    periodic: bool = False
    _spline: CubicSpline = field(init=False, repr=False)

    def __post_init__(self):
        bc = "periodic" if self.periodic else "not-a-knot"
        y = np.asarray(self.values, float).copy()
        if self.periodic:
            y[-1] = y[0]
        object.__setattr__(self, "_spline", CubicSpline(np.asarray(self.time_s, float), y,
                                                        bc_type=bc))

    def evaluate(self, t_s):
        t = np.asarray(t_s, float)
        t0, t1 = float(self.time_s[0]), float(self.time_s[-1])
        if self.periodic:
            tt = t0 + np.mod(t - t0, t1 - t0)
            return self._spline(tt), self._spline(tt, 1), self._spline(tt, 2)
        tt = np.clip(t, t0, t1)
        inside = (t >= t0) & (t <= t1)
        return (self._spline(tt), np.where(inside, self._spline(tt, 1), 0.0),
                np.where(inside, self._spline(tt, 2), 0.0))


@dataclass(frozen=True, eq=False)
class RecordedLaw(TimeTableLaw):
    """A recorded channel (model-file law ``recorded``): a :class:`TimeTableLaw` that keeps
    the channel name and the file it was read from, so a diagnosis can swap it for the same
    channel of another recording (``--validation``, :mod:`machdyn.diagnose._recorded_drives`).
    """

    channel: str = ""
    file: str = ""
    unit: str = ""


@dataclass(frozen=True, eq=False)
class AngleTableLaw(Law):
    """A cam law: position tabulated over one revolution of a shaft at constant speed.

    ``x(t) = X(theta0 + omega t)`` with ``X`` a periodic cubic spline over the angle table
    (which must span exactly one revolution, 2 pi rad, first and last value equal).
    """

    angle_rad: np.ndarray
    values: np.ndarray
    speed_rad_s: float
    start_angle_rad: float = 0.0
    _table: TimeTableLaw = field(init=False, repr=False)

    def __post_init__(self):
        object.__setattr__(self, "_table", TimeTableLaw(np.asarray(self.angle_rad, float),
                                                        np.asarray(self.values, float), True))

    def evaluate(self, t_s):
        theta = self.start_angle_rad + self.speed_rad_s * np.asarray(t_s, float)
        x, dx, ddx = self._table.evaluate(theta)
        om = self.speed_rad_s
        return x, dx * om, ddx * om * om


@dataclass(frozen=True, eq=False)
class FunctionLaw(Law):
    """A law given by a function of machdyn, ``"machdyn.module:function"``.

    The function is called as ``function(t_s, **args)`` with an array of times [s] and
    must return ``(value, first derivative, second derivative)`` arrays (analytic
    derivatives: the kernel and the reference path must see the same input).
    """

    target: str
    args: dict

    def _function(self):
        module, _, name = self.target.partition(":")
        return getattr(importlib.import_module(module), name)

    def evaluate(self, t_s):
        t = np.asarray(t_s, float)
        res = self._function()(t, **self.args)
        if not (isinstance(res, tuple) and len(res) == 3):
            raise TypeError(f"{self.target} must return (value, velocity, acceleration)")
        return tuple(np.asarray(r, float) * np.ones_like(t) for r in res)


@dataclass(frozen=True)
class ConstantSpeedLaw(Law):
    """A shaft turning at constant speed: ``theta(t) = start_angle + speed t``.

    Attributes
    ----------
    speed_rad_s : float
        Angular velocity omega [rad/s].
    start_angle_rad : float
        Angle at t = 0 [rad].
    """

    speed_rad_s: float
    start_angle_rad: float = 0.0

    def evaluate(self, t_s):
        t = np.asarray(t_s, float)
        return (self.start_angle_rad + self.speed_rad_s * t, np.full_like(t, self.speed_rad_s),
                np.zeros_like(t))


@dataclass(frozen=True)
class SpeedRampLaw(Law):
    """A shaft run up with the ADAMS STEP: ``omega(t) = STEP(t, t0, omega0, t1, omega1)``.

    ``omega(t) = omega0 + (omega1 - omega0) D^2 (3 - 2 D)``, ``D = (t - t0)/(t1 - t0)``
    (held outside ``[t0, t1]``), the angle its exact integral from t = 0,
    ``theta(t) = start_angle + \\int_0^t omega`` (:func:`machdyn.elements.impact.adams_step`
    and its integral; paper 3 starts its input shaft with ``STEP(time, 0, 0, 1, 157)``).

    Attributes
    ----------
    speed_start_rad_s, speed_end_rad_s : float
        omega0, omega1 [rad/s].
    t_start_s, t_end_s : float
        t0 < t1 [s].
    start_angle_rad : float
        Angle at t = 0 [rad].
    """

    speed_start_rad_s: float
    speed_end_rad_s: float
    t_start_s: float
    t_end_s: float
    start_angle_rad: float = 0.0

    def evaluate(self, t_s):
        from machdyn.elements.impact import adams_step_integral, adams_step_profile
        t = np.asarray(t_s, float)
        args = (self.t_start_s, self.speed_start_rad_s, self.t_end_s, self.speed_end_rad_s)
        flat = np.ascontiguousarray(np.atleast_1d(t).ravel())
        integral, omega, alpha = adams_step_profile(flat, *args)
        # the integral runs from t0; the angle from t = 0
        theta = self.start_angle_rad + integral - adams_step_integral(0.0, *args)
        return (theta.reshape(t.shape), omega.reshape(t.shape), alpha.reshape(t.shape))
