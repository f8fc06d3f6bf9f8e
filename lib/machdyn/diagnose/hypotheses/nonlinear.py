"""``nonlinear_stiffness``: a spring that hardens (or softens) symmetrically with its deflection.

Physics: a cubic (Duffing) term in parallel with a linear spring of the model,
``F = -(k d + k3 d^3)`` with ``d = u - u0`` (the core's ``nonlinear_spring`` element,
``docs/model-format.md``; Nayfeh & Mook, *Nonlinear Oscillations*, 1979, Sect. 4.1). The
tangent stiffness ``k + 3 k3 d^2`` grows with the amplitude, so the free-vibration frequency
follows the backbone ``omega ~ omega0 (1 + 3 k3 A^2 / (8 k))`` and a harmonic drive at ``f``
produces its **odd** harmonics ``3 f, 5 f`` (``d^3`` of a sine holds ``sin`` and ``sin 3``
only); the law is odd in ``d``, so the effect is the same for a deflection ``+d`` and ``-d``.

Parametrisation: the dimensionless **hardening ratio** ``r = k3 d_ref^2 / k`` (the relative
stiffening at the reference deflection ``d_ref``, the rms of ``d`` over the base model's
run: the typical amplitude, which a scale-free bound can refer to), fitted in
``[-0.2, 10]`` (``r > -1/3`` keeps the tangent positive at ``d_ref``; ``r = 10`` is a
tangent 31 x the linear one at the rms deflection — the base model of a hardening system
over-predicts its amplitude, so the truth's ratio at the base model's rms is larger than
at its own), with the element's linear stiffness refitted as a nominal factor (the mean
stiffness over the amplitude trades with ``r``). ``d_ref`` and the peak ``|d|`` (the
stability rule's deflection, x 1.5) are fixed (``lo = hi``) and reported.

Places: every ``spring_damper`` with a constant stiffness (a tabulated ``k(s)`` is the
``position_dependent_stiffness`` family) whose deflection moves in the run.

How it is told apart from its neighbours (fingerprint, :meth:`NonlinearStiffness.signature`;
the held-out refit decides):

* ``position_dependent_stiffness`` (``k(s)`` linear in a coordinate ``s``): for ``s`` the
  spring's own deflection the extra force is ``beta d^2`` — **even** in ``d`` (asymmetric:
  stiffer on one side, softer on the other, even harmonics ``2 f``). The cubic's extra force
  ``k3 d^3`` is **odd** (symmetric, odd harmonics). The signature is the part of the
  residual explained by the odd template ``d^3`` times the odd share
  ``R^2_odd / (R^2_odd + R^2_even)`` against the even template ``d^2 - mean``.
* ``backlash`` (a gap spring ``-k (u -+ g/2)`` beyond ``|u| = g/2``): it also stiffens at
  large deflection, but acts only beyond the gap, with a kink (and, for a contact that
  opens, impacts) at the reversals ``|u| = g/2`` of the force — residual energy near the
  force reversals and content above the band. The cubic is smooth: residual at the
  deflection peaks (the envelope follows ``d^2 |F|``), none concentrated at reversals.
* ``stiffness_change``: a constant factor moves every frequency at every amplitude; the
  cubic's effect grows as ``d^2`` (zero at small deflection).
"""
from __future__ import annotations

from types import MappingProxyType

import numpy as np

from machdyn.models.model import Element, PositionTable

from .base import (Hypothesis, Param, Place, coordinate_history, force_envelope_signature,
                   scale_stiffness, template_correlation)

__all__ = ["NonlinearStiffness", "odd_even_templates", "HARDENING_RATIO_BOUNDS"]

#: bounds of the hardening ratio ``r = k3 d_ref^2 / k`` (see the module docstring)
HARDENING_RATIO_BOUNDS = (-0.2, 10.0)
#: prefix of the element the hypothesis adds (``diag_``: never refitted as a nominal)
ELEMENT_PREFIX = "diag_cubic_"


def _springs(model):
    return [e for e in model.elements if e.type == "spring_damper"
            and not isinstance(e.params["stiffness"], PositionTable)
            and float(e.params["stiffness"]) > 0]


def _deflection(sim, el):
    """``d = u - u0`` of an element over the run [m]."""
    u = coordinate_history(sim, el.b) - coordinate_history(sim, el.a)
    return u - float(el.params.get("offset") or 0.0)


def odd_even_templates(d) -> tuple:
    """The odd (``d^3``) and even (``d^2 - mean``) templates of a deflection history.

    The odd template is the force of a cubic spring; the even one that of a stiffness
    linear in the deflection (``beta d^2``), without its mean (a constant force is a static
    offset, not a stiffness).
    """
    d = np.asarray(d, float)
    return d ** 3, d ** 2 - np.mean(d ** 2)


class NonlinearStiffness(Hypothesis):
    """A cubic (Duffing) stiffening of a linear spring of the model."""

    effect = "nonlinear_stiffness"
    physics = ("cubic spring F = -(k d + k3 d^3): tangent k + 3 k3 d^2 grows with the amplitude, "
               "odd harmonics, symmetric in +-d (Nayfeh & Mook 1979, Sect. 4.1)")
    coarse_parameters = (0,)

    def places(self, model, mismatch=None, sim=None):
        out = []
        for e in _springs(model):
            if model_has_cubic(model, e.id):
                continue
            if sim is not None and not np.ptp(_deflection(sim, e)) > 0:
                continue
            out.append(Place(element=e.id, dofs=(e.a, e.b)))
        return out

    def _deflections(self, model, where, sim):
        """(rms, peak) of the element's deflection in the base model's run [m]."""
        el = model.element(where.element)
        if sim is None:
            return 1e-3, 3e-3
        d = _deflection(sim, el)
        return (max(float(np.sqrt(np.mean(d * d))), 1e-12),
                max(float(np.max(np.abs(d))), 1e-12))

    def parameters(self, model, where, sim=None):
        d_ref, d_pk = self._deflections(model, where, sim)
        lo, hi = HARDENING_RATIO_BOUNDS
        return [Param("hardening_ratio", 0.0, lo, hi, "1",
                      description=f"relative stiffening k3 d_ref^2 / k of {where.element} at "
                                  f"its rms deflection d_ref = {d_ref * 1e3:.4g} mm"),
                Param("stiffness_factor", 1.0, 0.5, 2.0, "1", log=True, nominal=True,
                      description=f"factor on the linear stiffness of {where.element}"),
                Param("reference_deflection", d_ref, d_ref, d_ref, "m",
                      description="rms deflection of the base model's run (fixed)"),
                Param("peak_deflection", d_pk, d_pk, d_pk, "m",
                      description="largest |deflection| of the base model's run (fixed; "
                                  "x 1.5 = the stability rule's deflection)")]

    def apply(self, model, where, params):
        el = model.element(where.element)
        fac = float(params["stiffness_factor"])
        k = float(el.params["stiffness"]) * fac
        d_ref = float(params["reference_deflection"])
        k3 = float(params["hardening_ratio"]) * k / (d_ref * d_ref)
        edited = model.with_params(el.id, stiffness=scale_stiffness(el.params["stiffness"], fac))
        cubic = Element(ELEMENT_PREFIX + el.id, "nonlinear_spring", el.a, el.b, MappingProxyType({
            "coefficients": (0.0, 0.0, k3),
            "offset": float(el.params.get("offset") or 0.0),
            # the stability rule takes the tangent at 1.5 x the largest deflection seen
            "stability_deflection": 1.5 * float(params.get("peak_deflection", 3 * d_ref))}))
        return edited.with_element(cubic)

    def signature(self, alignment, mismatch, model, sim, where):
        el = model.element(where.element)
        d = sim.cycle(_deflection(sim, el))
        odd, even = odd_even_templates(d)
        r_odd = template_correlation(alignment.residual_tsa, [odd], alignment.max_order)
        r_even = template_correlation(alignment.residual_tsa, [even], alignment.max_order)
        share = r_odd / (r_odd + r_even) if r_odd + r_even > 0 else 0.0
        env = force_envelope_signature(alignment, sim, el.id, d * d)
        return float(max(r_odd, env) * share)

    def describe(self, where, params, sim=None):
        r = float(params.get("hardening_ratio", 0.0))
        d_ref = float(params.get("reference_deflection", 0.0))
        kind = "hardening" if r >= 0 else "softening"
        return (f"{kind} cubic spring in parallel with {where.element}: tangent stiffness "
                f"{1 + 3 * r:.3g} x the linear one at {d_ref * 1e3:.3g} mm "
                f"(k3 d^2 / k = {r:.3g})")


def model_has_cubic(model, element_id: str) -> bool:
    """Whether the diagnosis already added a cubic spring to ``element_id``."""
    return any(e.id == ELEMENT_PREFIX + element_id for e in model.elements)
