"""Gear family: ``mesh_stiffness_variation``, ``tooth_damage``, ``misalignment``,
``eccentricity`` — effects of a gear mesh (issue 12; the adams-gear paper's next steps).

A **gear mesh** is found by structure, never by a model's name (:func:`gear_meshes`): contact
elements whose stiffness is a *periodic* table over a rotational coordinate ``theta`` with a
period ``2 pi / z`` (one mesh cycle of a wheel of ``z`` teeth, or a whole revolution), acting
on a coupled coordinate (the line-of-action displacement) with at least two rotational masters,
one of them ``theta``. Every edit goes through the public ``Model`` API
(``with_params`` on the contact elements' stiffness tables, ``with_coupling`` on the
line-of-action coupling). The cycle of the diagnosis is the revolution of ``theta``.

* ``mesh_stiffness_variation`` — the single/double tooth-pair alternation of the mesh
  stiffness deeper or shallower than modelled (e.g. another contact ratio, profile
  modification or tooth flexibility): the parametric excitation at the gear-mesh frequency
  and its harmonics changes (Kahraman & Singh 1991; ISO 6336-1 for the alternation). Edit:
  ``k(theta) = kbar + f (k0(theta) - kbar)``, ``kbar`` the table's mean. Fitted: ``f``.
  Fingerprint: share of the residual's power at the mesh orders ``m z``.
* ``tooth_damage`` — one tooth's pair stiffer-less (a crack, a spall): the mesh stiffness
  drops while that tooth is engaged, once per revolution
  (:func:`machdyn.elements.gear_mesh.tooth_damage_stiffness_table`; Chaari et al. 2009).
  Places: the 3 teeth whose engagement window holds most of the located residual
  (:attr:`Mismatch.z_angle` over the window, shifted by the alignment offset), the window
  in :attr:`Place.window_deg` (model angle). Fitted: the stiffness loss. Fingerprint:
  concentration of the residual's envelope in that window.
* ``misalignment`` — a tilted (wobbling) wheel carries the load on part of its face width,
  the part moving with the shaft: ``k(theta) = k0(theta) [1 - a (1 - cos(theta - phi)) / 2]``,
  once per revolution (the model of ``machdyn.studies.adams_gear._faults.with_misalignment``
  with a free phase). Fitted: depth ``a`` and phase ``phi``. Fingerprint: share of the
  residual's power at the shaft order 1, 2 and the sidebands ``m z +- 1``.
* ``eccentricity`` — an eccentric wheel adds a once-per-revolution transmission error
  along the line of action: the coupling term ``T(theta) = r_b + e_c cos theta + e_s sin theta``
  (so ``delta`` gains ``e_c sin theta + e_s (cos theta - 1)``; Randall 1982 for the
  shaft-rate sidebands). Fitted: ``e_c, e_s`` (m). Fingerprint: as misalignment.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from machdyn.elements.gear_mesh import tooth_damage_stiffness_table
from machdyn.models.model import PositionTable

from .base import Hypothesis, Param, Place, band_limit, event_concentration

__all__ = ["GearMesh", "gear_meshes", "estimated_contact_ratio", "order_power_fraction",
           "MeshStiffnessVariation", "ToothDamage", "Misalignment", "Eccentricity"]

TWO_PI = 2.0 * np.pi
#: nodes per revolution of a table built over a whole revolution (72 per mesh cycle of 23)
NODES_PER_REVOLUTION = 23 * 72
#: tooth_damage places tried per mesh (the teeth whose window holds most located residual)
TOOTH_CANDIDATES = 3


@dataclass(frozen=True)
class GearMesh:
    """A gear mesh found in a model's structure.

    Attributes
    ----------
    elements : tuple of str
        Contact elements (flanks) whose stiffness is periodic over :attr:`over`.
    coupling : str
        The line-of-action coordinate they act on.
    over : str
        Rotational coordinate of the tables (its revolution is the diagnosis cycle).
    teeth : int or None
        Teeth of the wheel turning with :attr:`over` (``2 pi / period`` of a mesh-cycle
        table); None when the tables already span a whole revolution.
    """

    elements: tuple
    coupling: str
    over: str
    teeth: int | None

    def place(self, **kw) -> Place:
        return Place(element=self.elements[0], dofs=(self.coupling,), coordinate=self.over, **kw)


def _rotational(model, cid):
    for d in model.dofs:
        if d.id == cid:
            return d.kind == "rotational"
    for i in model.inputs:
        if i.id == cid:
            return i.kind == "rotational"
    return False


def _period(k) -> float:
    return float(k.x[-1] - k.x[0])


def gear_meshes(model) -> list:
    """The gear meshes of a model (structural test, see the module docstring)."""
    couplings = {c.id: c for c in model.couplings}
    found = {}
    for el in model.elements:
        k = el.params.get("stiffness")
        if not (isinstance(k, PositionTable) and k.periodic and _rotational(model, k.over)):
            continue
        ends = [e for e in (getattr(el, "a", None), getattr(el, "b", None)) if e in couplings]
        for cid in ends:
            masters = couplings[cid].masters
            if k.over not in masters or sum(_rotational(model, m) for m in masters) < 2:
                continue
            n = TWO_PI / _period(k)
            if abs(n - round(n)) > 1e-6 or round(n) < 1:
                continue
            key = (cid, k.over)
            teeth = int(round(n)) if round(n) >= 2 else None
            els, t0 = found.get(key, ((), teeth))
            found[key] = (els + (el.id,), t0 if t0 == teeth else None)
    return [GearMesh(els, cid, over, teeth) for (cid, over), (els, teeth) in found.items()]


def estimated_contact_ratio(table: PositionTable) -> float:
    """Transverse contact ratio read off a mesh-cycle stiffness table: ``1 +`` the fraction
    of the cycle above the midpoint between its single- and double-pair levels."""
    u = np.linspace(table.x[0], table.x[-1], 4001)[:-1]
    y = np.interp(u, table.x, table.y)
    mid = 0.5 * (float(np.min(y)) + float(np.max(y)))
    return float(np.clip(1.0 + np.mean(y > mid), 1.0 + 1e-6, 2.0 - 1e-6))


def _mean(k: PositionTable) -> float:
    return float(np.trapezoid(k.y, k.x) / _period(k))


def _revolution_nodes(k: PositionTable, extra=None) -> tuple:
    """A mesh-cycle table repeated over one revolution of its coordinate: (x, y)."""
    x, y, p = np.asarray(k.x, float), np.asarray(k.y, float), _period(k)
    n = int(round(TWO_PI / p))
    xs = (x[None, :-1] + p * np.arange(n)[:, None]).ravel()
    xs = np.union1d(np.r_[xs, x[0] + TWO_PI], np.linspace(x[0], x[0] + TWO_PI, NODES_PER_REVOLUTION + 1))
    if extra is not None:
        xs = np.union1d(xs, np.mod(np.asarray(extra, float) - x[0], TWO_PI) + x[0])
    ys = np.interp(np.mod(xs - x[0], p) + x[0], x, y)
    ys[-1] = ys[0]
    return xs, ys


def _edit_tables(model, mesh, make):
    for eid in mesh.elements:
        k = model.element(eid).params["stiffness"]
        x, y = make(k)
        model = model.with_params(eid, stiffness=PositionTable(np.asarray(x, float),
                                                               np.asarray(y, float), k.over, True))
    return model


def order_power_fraction(residual, orders, max_order: int, min_order: int = 1) -> float:
    """Share of a cycle residual's power (orders ``min_order ... max_order``) at ``orders``."""
    spec = np.abs(np.fft.rfft(band_limit(residual, max_order, min_order))) ** 2
    total = float(spec.sum())
    ks = [int(k) for k in orders if min_order <= k <= max_order and k < spec.size]
    return float(spec[ks].sum() / total) if total > 0 and ks else 0.0


def _sideband_orders(teeth, max_order):
    out = {1, 2}
    if teeth:
        for m in range(1, max_order // teeth + 2):
            out |= {m * teeth - 1, m * teeth + 1}
    return sorted(out)


class _GearHypothesis(Hypothesis):
    def _meshes(self, model):
        return gear_meshes(model)

    def _mesh(self, model, where):
        for g in gear_meshes(model):
            if g.coupling == where.dofs[0] and g.over == where.coordinate:
                return g
        raise ValueError(f"no gear mesh on {where.label}")


class MeshStiffnessVariation(_GearHypothesis):
    """The mesh-stiffness alternation over the mesh cycle deeper/shallower than modelled."""

    effect = "mesh_stiffness_variation"
    physics = ("parametric excitation at the mesh frequency: k(theta) = kbar + f (k0 - kbar) "
               "(single/double pair alternation, ISO 6336-1; Kahraman & Singh 1991)")

    def places(self, model, mismatch=None, sim=None):
        return [g.place() for g in self._meshes(model)]

    def parameters(self, model, where, sim=None):
        return [Param("mesh_variation_factor", 1.0, 0.0, 3.0, "1",
                      description=f"factor on the mesh-stiffness variation about its mean "
                                  f"({where.label})")]

    def apply(self, model, where, params):
        f = float(params["mesh_variation_factor"])

        def make(k):
            kbar = _mean(k)
            return k.x, np.clip(kbar + f * (np.asarray(k.y) - kbar), 0.02 * kbar, None)
        return _edit_tables(model, self._mesh(model, where), make)

    def signature(self, alignment, mismatch, model, sim, where):
        z = self._mesh(model, where).teeth or 1
        mx = alignment.max_order
        return order_power_fraction(alignment.residual_tsa, range(z, mx + 1, z), mx)

    def describe(self, where, params, sim=None):
        return (f"the mesh-stiffness variation at {where.label} is "
                f"{params['mesh_variation_factor']:.2f} x the model's")


class ToothDamage(_GearHypothesis):
    """One tooth's pair loses a fraction of its stiffness (once per revolution)."""

    effect = "tooth_damage"
    physics = ("mesh stiffness drops while one damaged tooth is engaged, once per revolution "
               "(Chaari, Fakhfakh & Haddar 2009)")

    def places(self, model, mismatch=None, sim=None):
        out = []
        off = 0.0 if sim is None else float(np.rad2deg(sim.offset_rad))
        for g in self._meshes(model):
            if g.teeth is None:
                continue
            k = model.element(g.elements[0]).params["stiffness"]
            eps = estimated_contact_ratio(k)
            pitch = 360.0 / g.teeth
            windows = [(d * pitch, (d + eps) * pitch) for d in range(g.teeth)]
            z = None if mismatch is None else getattr(mismatch, "z_angle", None)
            ang = None if mismatch is None else getattr(mismatch, "angle_deg", None)
            if z is not None and ang is not None and np.size(z) == np.size(ang):
                z = np.asarray(z, float)
                a = np.mod(np.asarray(ang, float) - off, 360.0)
                score = []
                for lo, hi in windows:
                    m = (np.mod(a - lo, 360.0) < hi - lo)
                    score.append(float(np.mean(z[m] ** 2)) if m.any() else 0.0)
                keep = np.argsort(score)[::-1][:TOOTH_CANDIDATES]
            else:
                keep = range(g.teeth)
            out += [g.place(window_deg=(float(windows[d][0]), float(windows[d][1])))
                    for d in keep]
        return out

    def parameters(self, model, where, sim=None):
        return [Param("tooth_stiffness_loss", 0.2, 0.0, 0.9, "1",
                      description=f"lost fraction of the pair stiffness of the tooth engaging "
                                  f"at {where.window_deg[0]:.1f} deg of {where.coordinate}")]

    def apply(self, model, where, params):
        g = self._mesh(model, where)
        tooth = int(round(where.window_deg[0] * g.teeth / 360.0)) % g.teeth
        loss = float(params["tooth_stiffness_loss"])

        def make(k):
            eps = estimated_contact_ratio(k)
            kw = dict(teeth=g.teeth, damaged_tooth=tooth, contact_ratio=eps,
                      single_stiffness_n_per_m=1.0)
            xh, yh = tooth_damage_stiffness_table(stiffness_loss=0.0, **kw).as_table()[:2]
            xd, yd = tooth_damage_stiffness_table(stiffness_loss=loss, **kw).as_table()[:2]
            x, y = _revolution_nodes(k, extra=xd)
            ratio = np.interp(np.mod(x, TWO_PI), xd, yd) / np.interp(np.mod(x, TWO_PI), xh, yh)
            return x, y * ratio
        return _edit_tables(model, g, make)

    def signature(self, alignment, mismatch, model, sim, where):
        m = alignment.samples_per_cycle
        off = 0.0 if sim is None else float(np.rad2deg(sim.offset_rad))
        a = np.mod(360.0 * np.arange(m) / m - off - where.window_deg[0], 360.0)
        return max(event_concentration(alignment.residual_tsa,
                                       a < where.window_deg[1] - where.window_deg[0],
                                       alignment.max_order), 0.0)

    def describe(self, where, params, sim=None):
        return (f"tooth damage: the tooth engaging at {where.window_deg[0]:.1f} deg of "
                f"{where.coordinate} has lost {100 * params['tooth_stiffness_loss']:.0f} % "
                "of its pair stiffness")


class Misalignment(_GearHypothesis):
    """The mesh stiffness modulated once per revolution (a tilted, wobbling wheel)."""

    effect = "misalignment"
    coarse_parameters = (0, 1)
    physics = ("load on part of the face width, moving with the shaft: "
               "k = k0 [1 - a (1 - cos(theta - phi)) / 2] (shaft-rate sidebands)")

    def places(self, model, mismatch=None, sim=None):
        return [g.place(orders=(1,)) for g in self._meshes(model)]

    def parameters(self, model, where, sim=None):
        return [Param("misalignment_depth", 0.1, 0.0, 0.9, "1",
                      description="fraction of the mesh stiffness lost at the worst angle"),
                Param("misalignment_phase", 0.0, -np.pi, np.pi, "rad",
                      description=f"angle of {where.coordinate} at the worst angle")]

    def apply(self, model, where, params):
        a, phi = float(params["misalignment_depth"]), float(params["misalignment_phase"])

        def make(k):
            x, y = (_revolution_nodes(k) if _period(k) < TWO_PI - 1e-9 else
                    (np.asarray(k.x, float), np.asarray(k.y, float)))
            return x, y * (1.0 - a * (1.0 - np.cos(x - phi)) / 2.0)
        return _edit_tables(model, self._mesh(model, where), make)

    def signature(self, alignment, mismatch, model, sim, where):
        z = self._mesh(model, where).teeth
        mx = alignment.max_order
        return order_power_fraction(alignment.residual_tsa, _sideband_orders(z, mx), mx)


class Eccentricity(_GearHypothesis):
    """An eccentric wheel: a once-per-revolution term in the line-of-action coordinate."""

    effect = "eccentricity"
    coarse_parameters = (0, 1)
    physics = ("eccentric wheel: line-of-action ratio r_b + e_c cos theta + e_s sin theta "
               "(transmission error once per revolution, shaft-rate sidebands; Randall 1982)")

    def places(self, model, mismatch=None, sim=None):
        out = []
        for g in self._meshes(model):
            c = next(c for c in model.couplings if c.id == g.coupling)
            if c.master == g.over:        # the public edit reaches the first term
                out.append(Place(dofs=(g.coupling,), coordinate=g.over, orders=(1,)))
        return out

    def parameters(self, model, where, sim=None):
        return [Param("eccentricity_cos", 0.0, -50e-6, 50e-6, "m",
                      description=f"eccentricity component along theta = 0 of {where.coordinate}"),
                Param("eccentricity_sin", 0.0, -50e-6, 50e-6, "m",
                      description=f"eccentricity component along theta = 90 deg of {where.coordinate}")]

    def apply(self, model, where, params):
        c = next(c for c in model.couplings if c.id == where.dofs[0])
        ec, es = float(params["eccentricity_cos"]), float(params["eccentricity_sin"])
        theta = np.linspace(0.0, TWO_PI, NODES_PER_REVOLUTION + 1)
        if c.periodic and abs(float(c.ratio_x[-1] - c.ratio_x[0]) - TWO_PI) < 1e-9:
            base = np.interp(np.mod(theta - c.ratio_x[0], TWO_PI) + c.ratio_x[0],
                             np.asarray(c.ratio_x, float), np.asarray(c.ratio, float))
        elif np.ptp(np.asarray(c.ratio, float)) == 0.0:
            base = np.full_like(theta, float(c.ratio[0]))
        else:
            raise ValueError(f"coupling {c.id}: first term neither constant nor periodic")
        t = base + ec * np.cos(theta) + es * np.sin(theta)
        t[-1] = t[0]
        return model.with_coupling(c.id, ratio_x=theta, ratio=t, periodic=True)

    def signature(self, alignment, mismatch, model, sim, where):
        g = self._mesh(model, Place(dofs=where.dofs, coordinate=where.coordinate))
        mx = alignment.max_order
        return order_power_fraction(alignment.residual_tsa, _sideband_orders(g.teeth, mx), mx)

    def describe(self, where, params, sim=None):
        e = float(np.hypot(params["eccentricity_cos"], params["eccentricity_sin"]))
        return f"an eccentricity of {e * 1e6:.1f} um of the wheel turning with {where.coordinate}"
