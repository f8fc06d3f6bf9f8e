"""Input family: ``speed_fluctuation`` and ``profile_error`` (prescribed-motion inputs).

* ``speed_fluctuation`` — the drive does not turn at constant speed: the cam angle is
  ``omega tau(t)`` with ``dtau/dt = 1 + sum_k (a_k cos k omega t + b_k sin k omega t)``
  (orders k = 1, 2). The input becomes ``x(tau)``, ``v = x'(tau) tau'``,
  ``a = x''(tau) tau'^2 + x'(tau) tau''``: the residual is ``dS/dtheta`` times a low-order
  pattern. Fingerprint: fraction of the residual explained by ``dS/dtheta cos(k theta)``,
  ``dS/dtheta sin(k theta)``.
* ``profile_error`` — the cam (or any periodic input) deviates from its nominal profile:
  ``x(theta) + delta(theta)``, ``delta = sum_k c_k cos k theta + s_k sin k theta`` over the
  (up to 3) strongest located orders. A profile error excites the mechanism through the
  contact at every time of contact (cycle-locked broadband content present whenever the
  follower touches the cam, Dalpiaz & Maggiore 1992, Sec. 4, cam-surface deviations).
  Fingerprint: residual energy while the input's contact is closed.

Both edit the input's motion law (:class:`_WarpedLaw`, :class:`_PerturbedLaw`, private
wrappers) through :func:`with_input_law` (a private model edit: the model core has no
public input edit yet).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from machdyn.models.laws import Law

from .base import Hypothesis, Param, Place, event_concentration, template_correlation

__all__ = ["SpeedFluctuation", "ProfileError", "with_input_law"]


def with_input_law(model, input_id, law):
    """A new model whose input ``input_id`` follows ``law`` (:meth:`Model.with_input`)."""
    return model.with_input(input_id, law)


@dataclass(frozen=True, eq=False)
class _WarpedLaw(Law):
    base: Law
    omega: float
    coeffs: tuple           # (a1, b1, a2, b2, ...)

    def evaluate(self, t_s):
        t = np.asarray(t_s, float)
        tau, d1, d2 = t.copy(), np.ones_like(t), np.zeros_like(t)
        for j in range(len(self.coeffs) // 2):
            k = j + 1
            a, b = self.coeffs[2 * j], self.coeffs[2 * j + 1]
            w = k * self.omega
            tau += (a * np.sin(w * t) + b * (1 - np.cos(w * t))) / w
            d1 += a * np.cos(w * t) + b * np.sin(w * t)
            d2 += w * (-a * np.sin(w * t) + b * np.cos(w * t))
        x, v, acc = self.base.evaluate(tau)
        return x, v * d1, acc * d1 * d1 + v * d2


@dataclass(frozen=True, eq=False)
class _PerturbedLaw(Law):
    base: Law
    omega: float
    orders: tuple
    coeffs: tuple           # (c_k, s_k) per order

    def evaluate(self, t_s):
        t = np.asarray(t_s, float)
        x, v, a = (np.array(q, float) for q in self.base.evaluate(t))
        for j, k in enumerate(self.orders):
            c, s = self.coeffs[2 * j], self.coeffs[2 * j + 1]
            w = k * self.omega
            cw, sw = np.cos(w * t), np.sin(w * t)
            x += c * cw + s * sw
            v += w * (-c * sw + s * cw)
            a += -w * w * (c * cw + s * sw)
        return x, v, a


def _cycle_param(sim):
    """The cycle frequency as a fixed parameter (lo == hi: not fitted)."""
    if sim is None:
        return []
    f = float(sim.cycle_frequency_hz)
    return [Param("cycle_frequency", f, f, f, "Hz", description="cycle frequency (fixed)")]


def _periodic_inputs(model, sim):
    return [i.id for i in model.inputs]


class SpeedFluctuation(Hypothesis):
    """Low-order fluctuation of the drive speed."""

    effect = "speed_fluctuation"
    physics = "x(tau(t)), dtau/dt = 1 + sum a_k cos(k w t) + b_k sin(k w t) (orders 1, 2)"
    coarse_parameters = ()

    def places(self, model, mismatch=None, sim=None):
        return [Place(dofs=(i,)) for i in _periodic_inputs(model, sim)]

    def parameters(self, model, where, sim=None):
        return [Param(f"speed_{ab}{k}", 0.0, -0.1, 0.1, "1",
                      description=f"relative speed deviation, order {k} ({'cos' if ab == 'a' else 'sin'})")
                for k in (1, 2) for ab in ("a", "b")] + _cycle_param(sim)

    def apply(self, model, where, params):
        inp = next(i for i in model.inputs if i.id == where.dofs[0])
        f = params["cycle_frequency"]
        co = tuple(float(params[f"speed_{ab}{k}"]) for k in (1, 2) for ab in ("a", "b"))
        return with_input_law(model, inp.id, _WarpedLaw(inp.law, 2 * np.pi * float(f), co))

    def signature(self, alignment, mismatch, model, sim, where):
        s = alignment.simulated_tsa
        n = s.size
        k = np.fft.rfftfreq(n, 1.0 / n)
        ds = np.fft.irfft(1j * k * np.fft.rfft(s), n=n)
        th = 2 * np.pi * np.arange(n) / n
        tpl = [ds * np.cos(m * th) for m in (1, 2)] + [ds * np.sin(m * th) for m in (1, 2)]
        return template_correlation(alignment.residual_tsa, tpl, alignment.max_order,
                                    int(alignment.analysis_orders.min()))


def _strong_orders(mismatch, n=3):
    if mismatch is None or mismatch.z_band is None or not mismatch.bands:
        return ()
    orders = np.asarray(mismatch.orders)
    inside = np.zeros(orders.size, bool)
    for b in mismatch.bands:
        if b.lo_order is not None:
            inside |= (orders >= b.lo_order) & (orders <= b.hi_order)
    if not inside.any():
        return ()
    z = np.where(inside, mismatch.z_band, -np.inf)
    top = np.argsort(z)[::-1][:n]
    return tuple(sorted(int(orders[i]) for i in top if np.isfinite(z[i])))


class ProfileError(Hypothesis):
    """A deviation of a periodic input's profile at the located orders."""

    effect = "profile_error"
    physics = "x(theta) + sum_k c_k cos(k theta) + s_k sin(k theta) at the located orders"
    coarse_parameters = ()

    def places(self, model, mismatch=None, sim=None):
        orders = _strong_orders(mismatch)
        if not orders:
            return []
        return [Place(dofs=(i,), orders=orders) for i in _periodic_inputs(model, sim)]

    def parameters(self, model, where, sim=None):
        amp = 1e-6
        if sim is not None:
            amp = max(1e-4 * float(np.ptp(sim.result.coordinate(where.dofs[0]))), 1e-12)
        return [Param(f"profile_{cs}{k}", 0.0, -100 * amp, 100 * amp, "m",
                      description=f"profile deviation, order {k} ({'cos' if cs == 'c' else 'sin'})")
                for k in where.orders for cs in ("c", "s")] + _cycle_param(sim)

    def apply(self, model, where, params):
        inp = next(i for i in model.inputs if i.id == where.dofs[0])
        f = params["cycle_frequency"]
        co = tuple(float(params[f"profile_{cs}{k}"]) for k in where.orders for cs in ("c", "s"))
        return with_input_law(model, inp.id, _PerturbedLaw(inp.law, 2 * np.pi * float(f),
                                                           tuple(where.orders), co))

    def signature(self, alignment, mismatch, model, sim, where):
        contact = np.zeros(sim.samples_per_cycle, bool)
        for e in model.elements:
            if e.type == "gap_contact" and where.dofs[0] in (e.a, e.b):
                contact |= np.abs(sim.cycle(sim.result.state(e.id))) > 0.5
        if not contact.any():
            return 0.0
        return max(event_concentration(alignment.residual_tsa, contact, alignment.max_order), 0.0)
