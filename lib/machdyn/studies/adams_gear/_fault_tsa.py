"""adams-gear fault cases through the time-synchronous average and the gear indicators.

Orchestration only: the gear-pair model at a constant input speed (the paper's 1500 rpm
held, bushing dampers implicit in the FD step), one edit per fault through the public
``Model`` API (:mod:`._faults`), the Z housing velocity of the output bearing, its TSA over
the pinion revolution (:func:`machdyn.signal.time_synchronous_average`) and FM0, FM4, NA4,
SER, ... (:func:`machdyn.signal.gear_condition_indicators`, each with its literature
reference and known-answer tests there). The physics of the faults is in the element
library and in :mod:`._faults`; nothing here is tuned to a result.
"""
from __future__ import annotations

import math

import numpy as np
import pandas as pd

from machdyn.models import load_model, simulate
from machdyn.models.laws import ConstantSpeedLaw
from machdyn.paths import resolve
from machdyn.signal import gear_condition_indicators, time_synchronous_average

from ._design_study import BUSHINGS
from ._faults import with_eccentricity, with_misalignment, with_tooth_damage
from ._pair_model import GEAR_PAIR_MODEL, pair_values

__all__ = ["constant_speed_pair", "fault_models", "pinion_record", "pinion_tsa", "fault_indicator_table"]

PINION_TEETH = 23


def constant_speed_pair(input_hz: float = 25.0, model=None):
    """The gear pair with the pinion driven at a constant ``input_hz`` [Hz] from the kinematic
    state (wheel at ``rb1/rb2`` of it), bushing dampers implicit (``implicit_damping``)."""
    m = load_model(resolve(GEAR_PAIR_MODEL)) if model is None else model
    v = pair_values()
    w1 = 2.0 * math.pi * float(input_hz)
    m = m.with_input("theta1", ConstantSpeedLaw(w1)).with_params("theta2", velocity=w1 * v["rb1"] / v["rb2"])
    for eid in BUSHINGS:
        m = m.with_params(eid, implicit_damping=True)
    return m


def fault_models(base, *, tooth_stiffness_loss: float, misalignment_depth: float,
                 eccentricity_m: float) -> dict:
    """``{"healthy", "tooth_damage", "misalignment", "eccentricity"}`` -> Model (edits of ``base``)."""
    return {"healthy": base,
            "tooth_damage": with_tooth_damage(base, tooth_stiffness_loss),
            "misalignment": with_misalignment(base, misalignment_depth),
            "eccentricity": with_eccentricity(base, eccentricity_m)}


def pinion_record(model, *, input_hz: float, settle_revolutions: int, n_revolutions: int,
                  output_rate_hz: float):
    """The Z housing velocity (output bearing) after ``settle_revolutions`` whole pinion turns.

    Returns ``(x, fs_hz, start_time_s)``: the record [m/s] (mean removed), its rate [Hz] and
    the time of ``theta1 = 0`` (mod 2 pi) from its first sample [s].
    """
    rev_s = 1.0 / float(input_hz)
    t_end = (settle_revolutions + n_revolutions) * rev_s
    r = simulate(model, t_end + 0.5 * rev_s, output_rate_hz=float(output_rate_hz))
    t = np.asarray(r.time_s, float)
    x = np.asarray(r.coordinate("z2", "velocity"), float)
    fs = 1.0 / float(np.median(np.diff(t)))
    t0 = settle_revolutions * rev_s
    i0 = int(np.searchsorted(t, t0 - 0.25 / fs))
    seg = x[i0:]
    return seg - seg.mean(), fs, float(t0 - t[i0])


def pinion_tsa(record, *, input_hz: float, samples_per_rev: int, noise_rms: float = 0.0,
               seed: int | None = None):
    """TSA over the pinion revolution of ``record = (x, fs_hz, start_time_s)``
    (:func:`pinion_record`), with white measurement noise of RMS ``noise_rms`` (unit of x)
    added first (seeded): a noise-free simulation has a difference signal at round-off, on
    which FM4/NA4 (kurtosis) are meaningless. Returns :class:`machdyn.signal.TSAResult`."""
    x, fs, start = record
    if noise_rms > 0.0:
        x = x + np.random.default_rng(seed).normal(0.0, float(noise_rms), x.size)
    return time_synchronous_average(x, fs, samples_per_rev=int(samples_per_rev),
                                    speed_hz=float(input_hz), start_time_s=start)


def fault_indicator_table(tsas: dict) -> pd.DataFrame:
    """Indicators of every case and their ratio to ``tsas["healthy"]`` (NA4/NB4 normalised by
    the healthy record, the run history of Zakrajsek et al.), plus the TSA's shaft-order-1
    amplitude ``order1`` (once-per-revolution content, excluded from FM4/NA4 by design)."""
    healthy = tsas["healthy"].average
    rows = []
    for name, tsa in tsas.items():
        ens = None if name == "healthy" else healthy[None, :]
        gi = gear_condition_indicators(tsa.average, PINION_TEETH, ensemble=ens)
        osp = tsa.order_spectrum
        rows.append(dict(case=name, **gi._asdict(), order1=float(osp.amplitude[1]),
                         rms=float(np.sqrt(np.mean(tsa.average ** 2)))))
    tab = pd.DataFrame(rows).set_index("case")
    for col in ("FM0", "FM4", "NA4", "SER", "order1", "rms"):
        tab[f"{col}_ratio"] = tab[col] / tab.loc["healthy", col]
    return tab
