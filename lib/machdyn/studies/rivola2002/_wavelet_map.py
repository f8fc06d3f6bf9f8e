"""Rivola, Carlini & Dalpiaz (c. 2002), Fig. 8: the dynamic part of the valve acceleration.

Fig. 8 maps the valve acceleration at 6500 rpm with the wavelet transform and reads the
rocker and seat impacts in the map. The rigid lift law's own acceleration pulses (35 km/s^2
over ~0.5 ms) carry content up to ~5 kHz that outshines the rocker resonances, so the map
is made of the **dynamic part**: the acceleration minus the rigid law at the mean camshaft
speed, for the bench through the same anti-alias filter as the recording
(``tests/test_impacts.py``, the Fig. 8 path). The maps themselves are
:func:`machdyn.signal.scalogram` and :func:`machdyn.signal.locate_impacts`.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from machdyn.errors import MachdynInputError
from machdyn.studies.rivola2002._bench import record_bench
from machdyn.studies.rivola2002._params import load_rivola2002_bench, rivola2002_cam_pair

__all__ = ["DynamicAcceleration", "dynamic_valve_acceleration"]


@dataclass(frozen=True)
class DynamicAcceleration:
    """Dynamic part of the valve-head acceleration, model and bench (Fig. 8).

    Attributes
    ----------
    speed_rpm : float
    model_time_s, model_m_s2 : numpy.ndarray
        The model's head acceleration minus the rigid law [m/s^2] at its output rate.
    model_fs_hz : float
    bench_time_s, bench_m_s2 : numpy.ndarray
        The recorded, numerically differentiated acceleration minus the rigid law through
        the vibrometer's anti-alias filter [m/s^2] (SYNTHETIC).
    bench_fs_hz : float
    """

    speed_rpm: float
    model_time_s: np.ndarray
    model_m_s2: np.ndarray
    model_fs_hz: float
    bench_time_s: np.ndarray
    bench_m_s2: np.ndarray
    bench_fs_hz: float

    @property
    def revolution_frequency_hz(self) -> float:
        """Mean camshaft revolution frequency [Hz]."""
        return self.speed_rpm / 60.0


def dynamic_valve_acceleration(model_run, truth_run, speed_rpm: float, *, bench=None,
                               seed: int | None = None,
                               coordinate: str = "x5") -> DynamicAcceleration:
    """The dynamic part of the head acceleration of a model run and a recorded truth run.

    Parameters
    ----------
    model_run, truth_run : machdyn.models.SimulationResult
        Runs from angle 0 at ``speed_rpm`` (the truth at the bench file's ``fs_simulation``).
    speed_rpm : float
        Mean camshaft speed [rev/min]: the rigid law is evaluated at ``360 f_rev t``.
    bench : ParamTable, optional
        ``params/rivola2002_bench.yaml``.
    seed : int, optional
        Vibrometer noise seed (default the bench file's).
    coordinate : str
        The head coordinate.
    """
    from scipy import signal as sg

    from machdyn.bench import LaserVibrometer
    if not speed_rpm > 0:
        raise MachdynInputError(f"speed_rpm must be > 0, got {speed_rpm}", field="speed_rpm",
                                fix="give the camshaft speed in rev/min")
    table = load_rivola2002_bench() if bench is None else bench
    lift = rivola2002_cam_pair().positive
    w = float(speed_rpm) * np.pi / 30.0
    t_m = np.asarray(model_run.time_s, float)
    acc_m = np.asarray(model_run.coordinate(coordinate, "acceleration"), float)
    dyn_m = acc_m - lift.evaluate(w * t_m)[2] * w * w
    fs_m = 1.0 / float(np.median(np.diff(t_m)))
    rec = record_bench(truth_run, bench=table, seed=seed, coordinate=coordinate)
    t_rec, acc_rec = rec.acceleration()
    t_in = np.asarray(truth_run.time_s, float)
    fs_in = 1.0 / float(np.median(np.diff(t_in)))
    step = int(round(fs_in / rec.fs_hz))
    if step < 1 or abs(step * rec.fs_hz - fs_in) > 1e-6 * fs_in:
        raise MachdynInputError(f"truth run at {fs_in:g} Hz is not a multiple of the recording "
                                f"rate {rec.fs_hz:g} Hz", field="truth_run",
                                fix="simulate the truth at the bench file's fs_simulation")
    rigid_in = lift.evaluate(w * t_in)[2] * w * w
    sos = LaserVibrometer.from_params(table, seed=seed).chains()[1].sos(fs_in)
    rigid_f, _ = sg.sosfilt(sos, rigid_in, zi=sg.sosfilt_zi(sos) * rigid_in[0])
    rigid_rec = rigid_f[::step][:np.size(acc_rec)]
    t_b = np.asarray(t_rec, float) + float(t_in[0])
    return DynamicAcceleration(float(speed_rpm), t_m, dyn_m, fs_m, t_b,
                               np.asarray(acc_rec, float) - rigid_rec, float(rec.fs_hz))
