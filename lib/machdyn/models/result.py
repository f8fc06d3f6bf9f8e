"""The result of a simulation: time histories of every coordinate, force and energy term."""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

__all__ = ["SimulationResult"]


@dataclass(frozen=True, eq=False)
class SimulationResult:
    """Time histories at the output sample rate (SI units).

    Attributes
    ----------
    time_s : numpy.ndarray
        Output times [s] (block centres when block-averaged).
    dof_ids, element_ids, input_ids, coupling_ids : tuple of str
    position, velocity, acceleration : numpy.ndarray
        ``(n_t, n_dof)`` [m, m/s, m/s^2 or rad...].
    coupled_position, coupled_velocity, coupled_acceleration : numpy.ndarray
        ``(n_t, n_coupling)`` (``y = Y(x)``, ``T x'``, ``T x'' + T' x'^2``).
    element_force : numpy.ndarray
        ``(n_t, n_el)`` force of each element on its endpoint b [N] (total: spring +
        damper; friction; external).
    element_state : numpy.ndarray
        ``(n_t, n_el)`` gap: +-1 closed on the +/- side, 0 open; friction: 1 stuck, 0 slip
        (block averages are fractions of time).
    input_position, input_velocity, reaction_force : numpy.ndarray
        ``(n_t, n_in)``; ``reaction_force`` is the force the drive applies to the prescribed
        coordinate (minus the sum of element forces on it) [N].
    energy : dict of numpy.ndarray
        ``kinetic, potential, input_work, dissipated, parametric`` [J].
    info : dict
        ``method, dt_s, block, fir_factor, stability`` (a StabilityLimit), timings, counts.
    """

    time_s: np.ndarray
    dof_ids: tuple
    element_ids: tuple
    input_ids: tuple
    coupling_ids: tuple
    position: np.ndarray
    velocity: np.ndarray
    acceleration: np.ndarray
    coupled_position: np.ndarray
    coupled_velocity: np.ndarray
    coupled_acceleration: np.ndarray
    element_force: np.ndarray
    element_state: np.ndarray
    input_position: np.ndarray
    input_velocity: np.ndarray
    reaction_force: np.ndarray
    energy: dict
    info: dict = field(default_factory=dict)

    def _col(self, ids, arr, cid):
        return arr[:, list(ids).index(cid)]

    def coordinate(self, cid, what="position"):
        """History of one coordinate (dof, coupled or input) [SI].

        Parameters
        ----------
        cid : str
        what : {"position", "velocity", "acceleration"}
        """
        if cid in self.dof_ids:
            return self._col(self.dof_ids, getattr(self, what), cid)
        if cid in self.coupling_ids:
            return self._col(self.coupling_ids, getattr(self, f"coupled_{what}"), cid)
        if cid in self.input_ids and what != "acceleration":
            return self._col(self.input_ids, getattr(self, f"input_{what}"), cid)
        raise KeyError(f"no coordinate '{cid}' ({what})")

    def force(self, element_id):
        """Force history of one element (on its endpoint b) [N]."""
        return self._col(self.element_ids, self.element_force, element_id)

    def state(self, element_id):
        """State history of one element (see ``element_state``)."""
        return self._col(self.element_ids, self.element_state, element_id)

    def reaction(self, input_id):
        """Drive force history of a prescribed input [N]."""
        return self._col(self.input_ids, self.reaction_force, input_id)

    def energy_residual(self):
        """``E(t) - E(0) - (W_in - D + W_par)`` [J]: zero for an exact energy balance."""
        e = self.energy
        total = e["kinetic"] + e["potential"]
        return (total - total[0]) - (e["input_work"] - e["input_work"][0]) + \
            (e["dissipated"] - e["dissipated"][0]) - (e["parametric"] - e["parametric"][0])

    def to_dataframe(self):
        """All histories as a pandas DataFrame indexed by ``time_s``.

        Columns: ``<dof>.position/.velocity/.acceleration``, the same for couplings,
        ``<input>.position/.velocity/.reaction``, ``<element>.force/.state``,
        ``energy.<term>``.
        """
        import pandas as pd
        cols = {}
        for ids, groups in ((self.dof_ids, (("position", self.position), ("velocity", self.velocity),
                                            ("acceleration", self.acceleration))),
                            (self.coupling_ids, (("position", self.coupled_position),
                                                 ("velocity", self.coupled_velocity),
                                                 ("acceleration", self.coupled_acceleration))),
                            (self.input_ids, (("position", self.input_position),
                                              ("velocity", self.input_velocity),
                                              ("reaction", self.reaction_force))),
                            (self.element_ids, (("force", self.element_force),
                                                ("state", self.element_state)))):
            for j, cid in enumerate(ids):
                for name, arr in groups:
                    cols[f"{cid}.{name}"] = arr[:, j]
        for key, arr in self.energy.items():
            cols[f"energy.{key}"] = arr
        return pd.DataFrame(cols, index=pd.Index(self.time_s, name="time_s"))
