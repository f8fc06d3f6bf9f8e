"""Stiffness/damping family: ``stiffness_change``, ``damping_change``,
``position_dependent_stiffness`` (spring_damper and gap_contact elements).

* ``stiffness_change`` — a joint or member stiffer/softer than modelled: every natural
  frequency involving it moves as ``sqrt(k)`` (``omega^2 = k / m`` for one dof), so the
  ringing after each event drifts in phase against the model. Fitted: a factor on the
  element's stiffness (a table is scaled whole). Fingerprint: residual envelope follows
  the element's force.
* ``damping_change`` — more/less dissipation: the decay rate of the ringing is
  ``zeta omega = c / (2 m)``. Fitted: a factor on ``c`` (or on ``q`` of ``c = q k``).
  Fingerprint: residual envelope follows the element's relative velocity.
* ``position_dependent_stiffness`` — a stiffness that varies over the stroke (paper 2's
  rocker; paper 1's k3(x2)): ``k(s) = k0(s) (1 + beta (s - s_mid) / (s_max - s_min))``
  over a coordinate ``s`` the element's own endpoints move with (the dof, or the master of a
  coupled coordinate). The local natural frequency then follows the position
  (``f ~ sqrt(k(s))``). Fitted: ``beta`` and the nominal overall factor (interaction:
  a slope is only identifiable together with the mean level). Fingerprint: residual
  envelope follows ``|F| |s - s_mid|``.
"""
from __future__ import annotations

import numpy as np

from machdyn.models.model import PositionTable

from .base import (Hypothesis, Param, Place, coordinate_history, envelope_correlation,
                   force_envelope_signature, scale_stiffness)

__all__ = ["StiffnessChange", "DampingChange", "PositionDependentStiffness"]

_ELASTIC = ("spring_damper", "gap_contact")


def _elastic(model):
    return [e for e in model.elements if e.type in _ELASTIC]


class StiffnessChange(Hypothesis):
    """The stiffness of one element differs from the model's by a factor."""

    effect = "stiffness_change"
    physics = "natural frequency ~ sqrt(k): omega^2 = k/m (one dof)"

    def places(self, model, mismatch=None, sim=None):
        return [Place(element=e.id, dofs=(e.a, e.b)) for e in _elastic(model)]

    def parameters(self, model, where, sim=None):
        return [Param("stiffness_factor", 1.0, 0.25, 4.0, "1", log=True, nominal=True,
                      description=f"factor on the stiffness of {where.element}")]

    def apply(self, model, where, params):
        el = model.element(where.element)
        return model.with_params(el.id, stiffness=scale_stiffness(el.params["stiffness"],
                                                                  float(params["stiffness_factor"])))

    def signature(self, alignment, mismatch, model, sim, where):
        return force_envelope_signature(alignment, sim, where.element)


class DampingChange(Hypothesis):
    """The damping of one element differs from the model's by a factor."""

    effect = "damping_change"
    physics = "decay rate of free ringing zeta*omega = c/(2m)"

    def places(self, model, mismatch=None, sim=None):
        return [Place(element=e.id, dofs=(e.a, e.b)) for e in _elastic(model)
                if e.params.get("damping") or e.params.get("damping_q")]

    def parameters(self, model, where, sim=None):
        return [Param("damping_factor", 1.0, 0.02, 50.0, "1", log=True, nominal=True,
                      description=f"factor on the damping of {where.element}")]

    def apply(self, model, where, params):
        el = model.element(where.element)
        s = float(params["damping_factor"])
        key = "damping_q" if el.params.get("damping_q") else "damping"
        return model.with_params(el.id, **{key: float(el.params[key]) * s})

    def signature(self, alignment, mismatch, model, sim, where):
        el = model.element(where.element)
        du = np.abs(sim.cycle(coordinate_history(sim, el.b, "velocity")
                              - coordinate_history(sim, el.a, "velocity")))
        return envelope_correlation(alignment.residual_tsa, du, alignment.max_order)


def _movers(model, el):
    """Coordinates an element's stiffness may depend on: its endpoints' dofs / masters."""
    out = []
    cp = {c.id: c.master for c in model.couplings}
    dofs = {d.id for d in model.dofs}
    for end in (el.a, el.b):
        c = cp.get(end, end)
        if c in dofs and c not in out:
            out.append(c)
    k = el.params["stiffness"]
    if isinstance(k, PositionTable) and k.over not in out:
        out.insert(0, k.over)
    return out


class PositionDependentStiffness(Hypothesis):
    """A stiffness that varies linearly over the stroke of a coordinate."""

    effect = "position_dependent_stiffness"
    physics = "k(s) varying over the stroke; local natural frequency ~ sqrt(k(s)) tracks position"
    coarse_parameters = (0,)

    def places(self, model, mismatch=None, sim=None):
        out = []
        for e in _elastic(model):
            k = e.params["stiffness"]
            kept = []
            for s in _movers(model, e):
                if isinstance(k, PositionTable) and s != k.over:
                    continue
                if sim is not None:
                    x = coordinate_history(sim, s)
                    if np.ptp(x) <= 0:
                        continue
                    # a coordinate that moves with one already kept (|corr| > 0.999 over the
                    # run: the rod's two ends over a 75 mm stroke differ by its um deflection)
                    # gives the same k(s) up to an affine map: the same physics, one place
                    if any(abs(np.corrcoef(x, y)[0, 1]) > 0.999 for y in kept):
                        continue
                    kept.append(x)
                out.append(Place(element=e.id, dofs=(e.a, e.b), coordinate=s))
        return out

    def _stroke(self, sim, where):
        if sim is None:
            return -1.0, 1.0
        x = coordinate_history(sim, where.coordinate)
        return float(np.min(x)), float(np.max(x))

    def parameters(self, model, where, sim=None):
        lo, hi = self._stroke(sim, where)
        return [Param("stiffness_slope", 0.0, -1.2, 1.2, "1",
                      description=f"relative change of the {where.element} stiffness over the "
                                  f"stroke of {where.coordinate} ({(hi - lo) * 1e3:.3g} mm)"),
                Param("stiffness_factor", 1.0, 0.5, 2.0, "1", log=True, nominal=True,
                      description=f"factor on the mean stiffness of {where.element}"),
                Param("stroke_min", lo, lo, lo, "m", description="start of the stroke (fixed)"),
                Param("stroke_max", hi, hi, hi, "m", description="end of the stroke (fixed)")]

    def apply(self, model, where, params):
        el = model.element(where.element)
        beta, fac = float(params["stiffness_slope"]), float(params["stiffness_factor"])
        lo, hi = float(params["stroke_min"]), float(params["stroke_max"])
        mid, span = 0.5 * (lo + hi), max(hi - lo, 1e-12)
        k = el.params["stiffness"]
        if isinstance(k, PositionTable) and k.over == where.coordinate:
            x = np.union1d(k.x, [lo, hi])
            y = np.interp(x, k.x, k.y)
        else:
            x = np.linspace(lo, hi, 5)
            if isinstance(k, PositionTable):
                raise ValueError("stiffness tabulated over another coordinate")
            y = np.full_like(x, float(k))
        shape = np.clip(1 + beta * (np.clip(x, lo, hi) - mid) / span, 0.05, None)
        return model.with_params(el.id, stiffness=PositionTable(x, y * fac * shape, where.coordinate))

    def signature(self, alignment, mismatch, model, sim, where):
        s = sim.cycle(coordinate_history(sim, where.coordinate))
        return force_envelope_signature(alignment, sim, where.element, np.abs(s - s.mean()))
