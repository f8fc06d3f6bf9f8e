"""Rivola, Carlini & Dalpiaz (c. 2002), Fig. 9: the model with constant rocker stiffness.

The paper's discrepancy story: with the rocker stiffnesses held constant (instead of the
FEM values interpolated over the mechanism position) the model gets the oscillation period
of the negative phase wrong and overestimates the acceleration amplitude in the second
positive phase. Here the variant replaces the four position-dependent tables of Table 1 by
one value each (:meth:`RockerStiffness.constant_at`: the opening rocker at zero lift, the
closing rocker at the maximum lift, the convention of ``tests/test_rivola2002_params.py``)
and is compared with the virtual bench (the position-dependent truth, SYNTHETIC).
"""
from __future__ import annotations

import numpy as np

from machdyn.errors import MachdynInputError
from machdyn.studies.rivola2002._params import (RockerStiffness, load_rivola2002_lift_law,
                                                load_rivola2002_table1)

__all__ = ["CONSTANT_STIFFNESS_POSITIONS", "with_constant_rocker_stiffness",
           "oscillation_period_deg"]

#: joint -> (tabulated stiffness of Table 1, where the constant is taken: "closed" = zero
#: lift, "open" = the maximum lift)
CONSTANT_STIFFNESS_POSITIONS = {"joint4": ("k4s_fem", "closed"),
                                "joint4p": ("k4ps_fem", "closed"),
                                "joint6p": ("k6ps_fem", "open"),
                                "joint6": ("k6s_fem", "open")}


def with_constant_rocker_stiffness(model, table=None):
    """The model with each rocker joint's FEM stiffness table replaced by a constant.

    Parameters
    ----------
    model : machdyn.models.Model
        The 12-dof model (or the valve-train model; the second mechanism's ``*_b`` joints
        are changed too).
    table : ParamTable, optional
        Table 1 (default ``params/rivola2002_table1.yaml``).

    Returns
    -------
    machdyn.models.Model
        The same model with ``stiffness`` [N/m] constant on the four joints.
    """
    tab = load_rivola2002_table1() if table is None else table
    law = load_rivola2002_lift_law()
    lift = {"closed": 0.0, "open": float(law["main_lift"] + law["ramp_height"])}
    rs = RockerStiffness(tab)
    ids = {e.id for e in model.elements}
    missing = [j for j in CONSTANT_STIFFNESS_POSITIONS if j not in ids]
    if missing:
        raise MachdynInputError(f"model '{model.name}' lacks the rocker joints {missing}",
                                file=model.source, field="elements",
                                fix="use params/models/rivola2002_12dof.yaml")
    for joint, (sym, where) in CONSTANT_STIFFNESS_POSITIONS.items():
        k = rs.constant_at(sym, lift[where])
        for eid in (joint, joint + "_b"):
            if eid in ids:
                model = model.with_params(eid, stiffness=k)
    return model


def oscillation_period_deg(angle_deg, signal, window_deg) -> float:
    """Mean period of an oscillation inside an angle window, from its zero crossings [deg].

    The signal's mean over the window is removed; the crossings are located by linear
    interpolation and the period is twice the mean spacing between the first and the last.

    Parameters
    ----------
    angle_deg, signal : array_like
        Camshaft angle [deg] (increasing) and the oscillating quantity (any unit).
    window_deg : (float, float)
        Angle window [deg].

    Returns
    -------
    float
        Period [deg] (divide by 6 x rpm for seconds).
    """
    a = np.asarray(angle_deg, float)
    y = np.asarray(signal, float)
    lo, hi = (float(v) for v in window_deg)
    sel = (a >= lo) & (a <= hi)
    if np.count_nonzero(sel) < 8:
        raise MachdynInputError(f"fewer than 8 samples in the window {lo}-{hi} deg",
                                field="window_deg", fix="widen the window or sample faster")
    a, y = a[sel], y[sel] - np.mean(y[sel])
    i = np.flatnonzero(np.signbit(y[:-1]) != np.signbit(y[1:]))
    if i.size < 3:
        raise MachdynInputError(f"fewer than 3 zero crossings in {lo}-{hi} deg",
                                field="window_deg",
                                fix="the window must hold at least one full period")
    cross = a[i] - y[i] * (a[i + 1] - a[i]) / (y[i + 1] - y[i])
    return float(2.0 * (cross[-1] - cross[0]) / (cross.size - 1))
