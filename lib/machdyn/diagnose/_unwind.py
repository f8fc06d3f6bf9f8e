"""Warm starts of machines with spinning shafts: a settled state carried one cycle back.

A warm start (:meth:`machdyn.diagnose._fit.CyclePredictor.run_warm`) restamps the state at
the end of a run one or more whole cycles earlier (``SimulationState.at_time``). The inputs
then restart from their law at that earlier time. A dof that *spins* (a free wheel driven
through a gear mesh, a belt pulley) has advanced by its whole rotation meanwhile, so its
restamped angle no longer matches the inputs' (the adams-gear wheel: ``rb2 theta2`` off by
``rb1 2 pi`` = 0.2 m along the line of action, a run that diverges). A periodic machine's
state one cycle earlier has every spinning dof one cycle's advance back:
:func:`unwind_spinning_dofs` subtracts the advance measured over the last cycle (two states of
the same run, exact) from the rotational dofs that turned more than a quarter turn in it.
Oscillating dofs (translational, or a rocker's angle) are left exactly as they were.
"""
from __future__ import annotations

import dataclasses

import numpy as np

__all__ = ["SPIN_THRESHOLD_RAD", "unwind_spinning_dofs"]

#: advance over one cycle above which a rotational dof is treated as spinning, rad
SPIN_THRESHOLD_RAD = 0.5 * np.pi


def unwind_spinning_dofs(end, one_cycle_before, model, n_cycles: int = 1):
    """``end`` with each spinning rotational dof moved back by ``n_cycles`` cycles' advance.

    Parameters
    ----------
    end, one_cycle_before : SimulationState
        States of one run, one whole cycle apart.
    model : Model
    n_cycles : int
        Whole cycles the state is carried back (its restamp).

    Returns
    -------
    SimulationState
        Positions of spinning dofs minus ``n_cycles`` x their advance over the last cycle;
        everything else (velocities, other dofs) unchanged.
    """
    kinds = {d.id: d.kind for d in model.dofs}
    adv = np.asarray(end.positions, float) - np.asarray(one_cycle_before.positions, float)
    spin = np.array([kinds.get(d) == "rotational" and abs(a) > SPIN_THRESHOLD_RAD
                     for d, a in zip(end.dof_ids, adv)])
    if not spin.any():
        return end
    pos = np.asarray(end.positions, float) - np.where(spin, n_cycles * adv, 0.0)
    return dataclasses.replace(end, positions=pos)
