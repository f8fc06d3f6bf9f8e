"""Contact family: ``backlash``, ``hertz_contact``, ``squeeze_film`` (gap_contact elements).

* ``backlash`` — a clearance the model lacks or underestimates: the contact opens and
  closes on the other side when the transmitted force reverses; each side change is an
  impact that rings at the local natural frequency ``sqrt(k / m)`` (Eq. (3), Dalpiaz &
  Maggiore 1992: ``F = -k (u -+ g/2)`` outside the gap, 0 inside; the paper's "larger
  backlash explains the shocks"). Places: every ``gap_contact`` (refit its
  ``clearance_total``) and every constant ``spring_damper`` without offset/preload
  (replaced by a ``gap_contact`` of the same stiffness and damping). Fingerprint: residual
  energy concentrated near the force reversals of that element.
* ``hertz_contact`` — a force-dependent (stiffening) contact stiffness, Hertz ``F = K
  d^n`` in series with the rib (Johnson 1985, Ch. 4; n = 3/2 point, ~10/9 line). Places:
  every ``gap_contact``; one existing law has its ``K`` scaled, otherwise a point law is
  added whose deflection at the largest contact force is a fitted fraction of the rib's.
  Fingerprint: residual envelope grows with the contact force.
* ``squeeze_film`` — lubricant film damping while the gap is open (Eq. (1),
  ``c' = 12 eta' b' (d'/(4 h'))^(3/2)``), strongest just before a closure. Places: every
  ``gap_contact``; an existing film has its damping scale fitted, otherwise a film with a
  fitted damping scale is added (nominal 10 mm roller, 0.05 Pa s, h_min 1 um).
  Fingerprint: residual energy while the gap is open and at closures.
"""
from __future__ import annotations

from types import MappingProxyType

import numpy as np

from machdyn.models.model import Element, PositionTable

from .base import (Hypothesis, Param, Place, coordinate_history, dof_mass,
                   event_concentration, force_envelope_signature, near, stiffness_range)

__all__ = ["Backlash", "HertzContact", "SqueezeFilm"]


def _gaps(model):
    return [e for e in model.elements if e.type == "gap_contact"]


def _deflection(sim, el):
    return coordinate_history(sim, el.b) - coordinate_history(sim, el.a)


def _local_period_samples(model, el, sim):
    k = stiffness_range(el.params["stiffness"])[1]
    masses = [m for m in (dof_mass(model, el.a), dof_mass(model, el.b)) if m]
    f = np.sqrt(k / min(masses)) / (2 * np.pi) if masses else sim.cycle_frequency_hz * 50
    return max(2, int(np.ceil(2.0 / f * sim.cycle_frequency_hz * sim.samples_per_cycle)))


class Backlash(Hypothesis):
    """A (larger) total clearance in a contact or joint."""

    effect = "backlash"
    physics = "gap contact F = -k(u -+ g/2) outside |u| <= g/2 (Eq. (3), Dalpiaz & Maggiore 1992)"

    def places(self, model, mismatch=None, sim=None):
        out = [Place(element=e.id, dofs=(e.a, e.b)) for e in _gaps(model)]
        for e in model.elements:
            if (e.type == "spring_damper" and not isinstance(e.params["stiffness"], PositionTable)
                    and not e.params.get("offset") and not e.params.get("preload")):
                out.append(Place(element=e.id, dofs=(e.a, e.b)))
        return out

    def parameters(self, model, where, sim=None):
        el = model.element(where.element)
        scale = 1e-5
        if sim is not None:
            scale = max(float(np.ptp(_deflection(sim, el))), 1e-9)
        if el.type == "gap_contact":
            g = float(el.params["clearance_total"])
            return [Param("clearance_total", max(g, 1e-3 * scale), max(1e-4 * scale, 1e-3 * g, 1e-12),
                          max(10 * g, 2 * scale), "m", log=True, nominal=True,
                          description=f"total clearance g of {el.id}")]
        return [Param("clearance_total", 0.1 * scale, 1e-4 * scale, 2 * scale, "m", log=True,
                      description=f"total clearance g in {el.id} (spring made a gap contact)")]

    def apply(self, model, where, params):
        el = model.element(where.element)
        g = float(params["clearance_total"])
        if el.type == "gap_contact":
            return model.with_params(el.id, clearance_total=g)
        p = {k: v for k, v in el.params.items() if k in ("stiffness", "damping", "damping_q")}
        p["clearance_total"] = g
        return model.with_element(Element(el.id, "gap_contact", el.a, el.b, MappingProxyType(p)))

    def signature(self, alignment, mismatch, model, sim, where):
        el = model.element(where.element)
        f = sim.cycle(sim.result.force(el.id))
        tol = 0.02 * np.max(np.abs(f))
        s = np.where(np.abs(f) > tol, np.sign(f), 0.0)
        events = (s != np.roll(s, 1)) | (s == 0)
        return max(event_concentration(alignment.residual_tsa,
                                       near(events, _local_period_samples(model, el, sim)),
                                       alignment.max_order), 0.0)


class HertzContact(Hypothesis):
    """A force-dependent (Hertzian) contact stiffness in series with the rib."""

    effect = "hertz_contact"
    physics = "Hertz F = K d^n in series with the rib stiffness (Johnson 1985, Ch. 4)"

    def places(self, model, mismatch=None, sim=None):
        return [Place(element=e.id, dofs=(e.a, e.b)) for e in _gaps(model)]

    def parameters(self, model, where, sim=None):
        el = model.element(where.element)
        hz = el.params.get("hertz")
        if hz is not None and hz.get("law") in ("point", "power"):
            return [Param("hertz_coefficient_scale", 1.0, 0.02, 50.0, "1", log=True, nominal=True,
                          description=f"factor on the Hertz coefficient K of {el.id}")]
        # a point law whose deflection at the peak contact force is 0.3 x the rib's
        k = stiffness_range(el.params["stiffness"])[1]
        f_pk = 1e3 if sim is None else max(float(np.max(np.abs(sim.result.force(el.id)))), 1e-6)
        k0 = f_pk / (0.3 * f_pk / k) ** 1.5
        return [Param("hertz_coefficient", k0, 1e-3 * k0, 1e3 * k0, "N/m^1.5", log=True,
                      description=f"Hertz point-contact coefficient K of {el.id} (F = K d^1.5)")]

    def apply(self, model, where, params):
        el = model.element(where.element)
        hz = el.params.get("hertz")
        if hz is not None and hz.get("law") in ("point", "power"):
            new = dict(hz)
            new["coefficient"] = float(hz["coefficient"]) * float(params["hertz_coefficient_scale"])
            return model.with_params(el.id, hertz=MappingProxyType(new))
        return model.with_params(el.id, hertz=MappingProxyType(
            {"law": "point", "exponent": 1.5, "coefficient": float(params["hertz_coefficient"])}))

    def signature(self, alignment, mismatch, model, sim, where):
        return force_envelope_signature(alignment, sim, where.element)


class SqueezeFilm(Hypothesis):
    """Squeeze-film damping of a lubricated gap while it is open."""

    effect = "squeeze_film"
    physics = "c' = 12 eta' b' (d'/(4 h'))^(3/2) while the gap is open (Eq. (1), Dalpiaz & Maggiore 1992)"

    def places(self, model, mismatch=None, sim=None):
        return [Place(element=e.id, dofs=(e.a, e.b)) for e in _gaps(model)]

    def parameters(self, model, where, sim=None):
        el = model.element(where.element)
        if el.params.get("squeeze_film") is not None:
            return [Param("film_damping_scale", 1.0, 1e-3, 1e3, "1", log=True, nominal=True,
                          description=f"factor on the squeeze-film damping of {el.id}")]
        return [Param("film_damping_scale", 1.0, 1e-4, 1e3, "1", log=True,
                      description=f"squeeze-film damping of {el.id} relative to a 10 mm "
                                  "roller in 0.05 Pa s oil")]

    def apply(self, model, where, params):
        el = model.element(where.element)
        s = float(params["film_damping_scale"])
        sq = el.params.get("squeeze_film")
        if sq is not None:
            new = dict(sq)
            new["damping_scale"] = float(sq["damping_scale"]) * s
        else:
            new = {"viscosity": 0.05, "length": 0.01, "diameter": 0.01,
                   "min_film_thickness": 1e-6, "film_scale": 1.0, "damping_scale": s}
        return model.with_params(el.id, squeeze_film=MappingProxyType(new))

    def signature(self, alignment, mismatch, model, sim, where):
        st = sim.cycle(sim.result.state(where.element))
        open_ = np.abs(st) < 0.5
        return max(event_concentration(alignment.residual_tsa, near(open_, 2),
                                       alignment.max_order), 0.0)
