"""Rivola, Carlini & Dalpiaz (c. 2002), Figs. 10 and 12: the positive cam-rocker contact force.

The force of joint 4 (positive cam on the positive rocker, valve direction) over one
revolution of the 12-dof model, with the nominal backlashes of Table 1 or the increased set
(``delta*_increased``, the what-if of Fig. 12), applied to both valves of the camshaft.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from machdyn.errors import MachdynInputError
from machdyn.models import simulate
from machdyn.studies.rivola2002._drive import rivola2002_12dof
from machdyn.studies.rivola2002._model import JOINT_BACKLASH_SYMBOLS
from machdyn.studies.rivola2002._params import load_rivola2002_table1

__all__ = ["ContactForceCycle", "contact_force_cycle", "with_backlashes"]


@dataclass(frozen=True)
class ContactForceCycle:
    """Joint-4 force over the last simulated revolution.

    Attributes
    ----------
    speed_rpm : float
    backlash : str
        ``"nominal"`` or ``"increased"``.
    angle_deg, force_n : numpy.ndarray
        Camshaft angle [deg], contact force on the rocker (compressive > 0) [N].
    rigid_acceleration_m_s2 : numpy.ndarray
        The rigid lift law's acceleration at the same angles (its sign marks the phases).
    """

    speed_rpm: float
    backlash: str
    angle_deg: np.ndarray
    force_n: np.ndarray
    rigid_acceleration_m_s2: np.ndarray

    def share_in_positive_acceleration(self) -> float:
        """Share of the force impulse (integral of the compressive force) where the rigid
        law's acceleration is positive [-]."""
        f = np.clip(self.force_n, 0.0, None)
        total = float(np.sum(f))
        if total <= 0:
            return 0.0
        return float(np.sum(f[self.rigid_acceleration_m_s2 > 0]) / total)


def with_backlashes(model, which: str = "increased"):
    """The model with the joints' clearances of Table 1's nominal or increased set.

    Every joint of :data:`JOINT_BACKLASH_SYMBOLS` (and its second-mechanism copy ``*_b``)
    gets ``clearance = delta`` (one-sided ``gap_contact``).
    """
    if which not in ("nominal", "increased"):
        raise MachdynInputError(f"unknown backlash set '{which}'", field="backlash",
                                fix="use 'nominal' or 'increased'")
    table = load_rivola2002_table1()
    ids = {e.id for e in model.elements}
    for joint, (nominal, increased) in JOINT_BACKLASH_SYMBOLS.items():
        sym = nominal if which == "nominal" else increased
        for eid in (joint, joint + "_b"):
            if eid in ids:
                model = model.with_params(eid, clearance=float(table[sym]))
    return model


def contact_force_cycle(speed_rpm: float = 6500.0, *, backlash: str = "nominal",
                        n_revolutions: int = 4) -> ContactForceCycle:
    """Positive cam-rocker contact force over one revolution (Figs. 10, 12).

    Parameters
    ----------
    speed_rpm : float
        Mean camshaft speed [rev/min].
    backlash : {"nominal", "increased"}
        Table 1's backlash set.
    n_revolutions : int
        Revolutions from the nominal-speed start (>= 2); the last one is returned.
    """
    if int(n_revolutions) < 2:
        raise MachdynInputError(f"n_revolutions must be >= 2, got {n_revolutions}",
                                field="n_revolutions", fix="give 2 or more")
    n = int(n_revolutions)
    model = with_backlashes(rivola2002_12dof(speed_rpm), backlash)
    period = 60.0 / float(speed_rpm)
    r = simulate(model, n * period, output_rate_hz=200000)
    t = r.time_s
    sel = (t >= (n - 1) * period) & (t < n * period)
    ang = 360.0 * (t[sel] - (n - 1) * period) / period
    from machdyn.studies.rivola2002._params import rivola2002_cam_pair
    w = float(speed_rpm) * np.pi / 30.0
    acc = rivola2002_cam_pair().positive.evaluate(np.radians(ang))[2] * w * w
    return ContactForceCycle(float(speed_rpm), backlash, ang, r.force("joint4")[sel], acc)
