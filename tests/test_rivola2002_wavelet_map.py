"""Fig. 8 of Rivola, Carlini & Dalpiaz (c. 2002): the dynamic part of the valve acceleration.

Reference: a 'run' that follows the rigid lift law exactly has no dynamic part — exactly for
the model channel, to the recording's noise and numerical-derivative error for the bench
channel (only if the rigid law goes through the same anti-alias filter)."""
from __future__ import annotations

import numpy as np

from machdyn.studies import (dynamic_valve_acceleration, load_rivola2002_bench,
                             rivola2002_cam_pair)


class _RigidRun:
    """A stand-in SimulationResult whose head follows the rigid lift law."""

    def __init__(self, fs, speed_rpm, n_rev=2, shift_s=0.0):
        w = speed_rpm * np.pi / 30
        self.time_s = np.arange(int(n_rev * 60 / speed_rpm * fs)) / fs
        th = w * (self.time_s + shift_s)
        self._x, tau, dtau = rivola2002_cam_pair().positive.evaluate(th)
        self._v, self._a = tau * w, dtau * w * w

    def coordinate(self, cid, what="position"):
        return {"position": self._x, "velocity": self._v, "acceleration": self._a}[what]


def test_rigid_motion_has_no_dynamic_part():
    bench = load_rivola2002_bench()
    rpm = 6500.0
    peak = np.max(np.abs(_RigidRun(bench["fs_recording"], rpm).coordinate("x5", "acceleration")))
    d = dynamic_valve_acceleration(_RigidRun(bench["fs_recording"], rpm),
                                   _RigidRun(bench["fs_simulation"], rpm), rpm, bench=bench)
    assert np.max(np.abs(d.model_m_s2)) < 1e-9 * peak
    assert d.bench_fs_hz == bench["fs_recording"]
    late = d.bench_time_s > 0.2 * 60 / rpm            # past the filter's start transient
    rms = np.sqrt(np.mean(d.bench_m_s2[late] ** 2))
    assert rms < 0.01 * peak, rms / peak
    # a half-degree phase error of the rigid reference leaves a large residue (the check bites)
    shifted = dynamic_valve_acceleration(
        _RigidRun(bench["fs_recording"], rpm, shift_s=0.5 / 360 * 60 / rpm),
        _RigidRun(bench["fs_simulation"], rpm), rpm, bench=bench)
    assert np.max(np.abs(shifted.model_m_s2)) > 0.02 * peak
