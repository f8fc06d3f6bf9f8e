"""``coulomb_friction``: a dry-friction force the model lacks (or underestimates) on a dof.

Physics: Coulomb's law with a stick phase, ``Ff = -sign(v) (mu N + Fls)`` while slipping
(Dalpiaz & Maggiore 1992, Sec. 3.1: prismatic pair + lip seals). The force *jumps* by
``2 (mu N + Fls)`` whenever the sliding velocity reverses, so a model without it misses a
step of ``2 Fls / m`` in the member's acceleration at every velocity reversal (and the
member sticks in a dwell instead of drifting). Fingerprint: the residual correlates with
``-sign(v)`` of that coordinate (a step train at its reversals).

Places: every dof (friction acts between the ground and a dof in the element library).
On a dof that already has a ``coulomb_friction`` element, the hypothesis is "more seal
friction than modelled" (its ``seal_force`` refitted); otherwise a new element
``diag_friction_<dof>`` with ``mu = 0`` and a fitted ``seal_force`` is added. Nominal
interaction: none refitted (the viscous damping of the neighbours is kept; the refit of a
damping is the separate ``damping_change`` hypothesis, so BIC can weigh them). A new
element also fits ``mu`` with the normal force taken from the elastic element that loads the
dof (``normal_from``; paper 1's guide: ``N = |F_rod| tan psi``, here with a constant ratio).
"""
from __future__ import annotations

import numpy as np

from machdyn.models.model import Element

from .base import Hypothesis, Param, Place, band_limit, template_correlation

__all__ = ["CoulombFriction"]


def _friction_on(model, dof):
    for e in model.elements:
        if e.type == "coulomb_friction" and e.b == dof:
            return e
    return None


def _driving_element(model, dof, sim=None):
    """The elastic element that carries the load into ``dof`` (the first spring/gap on it,
    directly or through a coupled coordinate): its force presses a guide's contact surfaces,
    so a guide's normal force is proportional to it (paper 1: N = |F_rod| tan psi)."""
    coords = {dof} | {c.id for c in model.couplings if c.master == dof}
    for e in model.elements:
        if e.type in ("spring_damper", "gap_contact") and (e.a in coords or e.b in coords):
            return e.id
    return None


def _reversals(v):
    """Indices of velocity sign changes on the circle (dead band 1 % of the peak)."""
    dead = 0.01 * np.max(np.abs(v))
    s = np.where(np.abs(v) > dead, np.sign(v), 0.0)
    nz = np.flatnonzero(s)
    if nz.size < 2:
        return np.array([], int)
    prev = s[nz]
    flips = nz[np.flatnonzero(prev != np.roll(prev, 1))]
    return flips


class CoulombFriction(Hypothesis):
    """Coulomb friction (with stick) between the ground and a dof."""

    effect = "coulomb_friction"
    coarse_parameters = (0, 1)
    physics = "Ff = -sign(v)(mu N + Fls) with stick (Dalpiaz & Maggiore 1992, Sec. 3.1)"

    def places(self, model, mismatch=None, sim=None):
        return [Place(element=(_friction_on(model, d.id).id if _friction_on(model, d.id)
                               else None), dofs=(d.id,)) for d in model.dofs]

    def parameters(self, model, where, sim=None):
        dof = where.dofs[0]
        mass = model.dof(dof).mass
        force_scale = 1.0
        if sim is not None:
            a = sim.result.coordinate(dof, "acceleration")
            force_scale = max(float(np.max(np.abs(a))) * mass, 1e-12)
        if where.element is not None:
            cur = float(model.element(where.element).params.get("seal_force", 0.0) or 0.0)
            return [Param("seal_force", max(cur, 1e-3 * force_scale), 1e-6 * force_scale,
                          max(0.5 * force_scale, 10 * cur), "N", log=True, nominal=True,
                          description=f"seal / dry friction force Fls on {dof}")]
        out = [Param("seal_force", 0.01 * force_scale, 1e-3 * force_scale, 0.1 * force_scale,
                     "N", log=True, description=f"dry friction force Fls on {dof}")]
        if _driving_element(model, dof, sim) is not None:
            out.append(Param("friction_coefficient", 1e-3, 1e-4, 1.0, "1", log=True,
                             description=f"mu of a normal force = |force of "
                                         f"{_driving_element(model, dof, sim)}|"))
        return out

    def apply(self, model, where, params):
        f = float(params["seal_force"])
        if where.element is not None:
            return model.with_params(where.element, seal_force=f)
        dof = where.dofs[0]
        p = {"mu": float(params.get("friction_coefficient", 0.0)), "seal_force": f}
        ref = _driving_element(model, dof, None)
        if ref is not None:
            p["normal_from"] = ref
        return model.with_element(Element(f"diag_friction_{dof}", "coulomb_friction",
                                          "ground", dof, p))

    def signature(self, alignment, mismatch, model, sim, where):
        v = sim.cycle(sim.result.coordinate(where.dofs[0], "velocity"))
        dead = 0.01 * np.max(np.abs(v))
        step = -np.where(np.abs(v) > dead, np.sign(v), 0.0)
        # acceleration, velocity, displacement channels see the step, its integral, ...
        k = np.fft.rfftfreq(step.size, 1.0 / step.size)
        spec = np.fft.rfft(step)
        integ = np.fft.irfft(np.where(k > 0, spec / (1j * np.maximum(k, 1)), 0), n=step.size)
        return template_correlation(alignment.residual_tsa, [step, integ], alignment.max_order,
                                    int(alignment.analysis_orders.min()))

    def describe(self, where, params, sim=None):
        txt = f"Coulomb friction on {where.dofs[0]}"
        if sim is not None:
            v = sim.cycle(sim.result.coordinate(where.dofs[0], "velocity"))
            idx = _reversals(v)
            if idx.size:
                t = idx / v.size / sim.cycle_frequency_hz * 1e3
                txt += (": residual steps at velocity reversals ("
                        + ", ".join(f"{x:.0f} ms" for x in t[:4]) + ")")
        return txt
