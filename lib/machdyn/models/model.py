"""The in-memory model: dofs, prescribed inputs, couplings, elements (all SI).

A :class:`Model` is immutable; edits (:meth:`Model.with_element`,
:meth:`Model.without_element`, :meth:`Model.with_params`, :meth:`Model.with_dof`) return a
new model, which is
what the discrepancy diagnosis needs (add a gap, a friction element, change a value and
re-simulate). :meth:`Model.compile` turns a model into the flat arrays of
:class:`CompiledModel` that the compiled kernel and the reference path both consume.
"""
from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field
from pathlib import Path
from types import MappingProxyType
from typing import Any, Mapping

import numpy as np

from machdyn.elements import base as B
from machdyn.elements._tables import EXTRAPOLATED, HELD, PERIODIC, ROOT_NODES, build_tables
from machdyn.elements.hertz import (series_force_deflection_table, series_root_nodes,
                                    series_root_table_range)
from machdyn.errors import MachdynInputError
from machdyn.models.laws import Law

__all__ = ["Dof", "Input", "Coupling", "CouplingTerm", "Element", "PositionTable", "Model",
           "CompiledModel", "ELEMENT_PARAMS", "periodic_table_mismatch"]

GROUND = "ground"

#: parameters each element type accepts (SI values) -> required?
ELEMENT_PARAMS = {
    "spring_damper": {"stiffness": True, "damping": False, "damping_q": False,
                      "offset": False, "preload": False, "implicit_damping": False},
    "gap_contact": {"clearance_total": False, "stiffness": True, "damping": False,
                    "damping_q": False, "hertz": False, "squeeze_film": False,
                    "side": False, "clearance": False, "compressive_only": False,
                    "tension_limit": False},
    "coulomb_friction": {"mu": True, "seal_force": False, "normal_force": False,
                         "normal_from": False, "normal_ratio": False, "stribeck": False},
    "external_force": {"law": True},
    "impact": {"side": True, "stiffness": True, "clearance": False, "exponent": False,
               "damping": False, "penetration_depth": False, "damping_q": False,
               "stability_force": False},
    "belt": {"radius_a": True, "radius_b": True, "span_stiffness": True, "preload": True,
             "damping": False, "damping_q": False, "offset": False},
    "nonlinear_spring": {"coefficients": False, "force_deflection": False, "damping": False,
                         "damping_q": False, "offset": False, "stability_deflection": False},
}


@dataclass(frozen=True)
class PositionTable:
    """A parameter tabulated over a coordinate: ``y(s)`` with ``s`` the coordinate ``over``.

    Attributes
    ----------
    x : numpy.ndarray
        Node values of the coordinate (strictly increasing, SI).
    y : numpy.ndarray
        Parameter values at the nodes (SI).
    over : str
        Id of the coordinate (a dof, an input or a coupled coordinate).
    periodic : bool
        The nodes cover exactly one period ``x[-1] - x[0]`` (equal end values) and the
        table repeats (:data:`machdyn.elements._tables.PERIODIC`); else held outside.
    """

    x: np.ndarray
    y: np.ndarray
    over: str
    periodic: bool = False


def periodic_table_mismatch(x, y, rtol=1e-9):
    """Why ``(x, y)`` cannot be a periodic table (``None`` if it can).

    One period is tabulated: at least two nodes, and the values at both ends must agree
    (to ``rtol`` of the largest ``|y|``), or the lookups would jump at every period.
    """
    x = np.asarray(x, float)
    y = np.asarray(y, float)
    if x.size < 2 or not x[-1] > x[0]:
        return "a periodic table needs at least two increasing nodes (one period)"
    scale = max(float(np.max(np.abs(y))), 1e-300)
    if abs(y[-1] - y[0]) > rtol * scale:
        return (f"the values at both ends of a periodic table differ ({y[0]:.9g} at "
                f"{x[0]:.9g}, {y[-1]:.9g} at {x[-1]:.9g})")
    return None


@dataclass(frozen=True)
class Dof:
    """A free degree of freedom.

    Attributes
    ----------
    id : str
    kind : str
        ``"translational"`` (mass [kg], position [m]) or ``"rotational"`` (inertia
        [kg m^2], angle [rad]).
    mass : float
        Mass or inertia (> 0).
    position : float
        Initial position.
    velocity : float
        Initial velocity.
    """

    id: str
    kind: str
    mass: float
    position: float = 0.0
    velocity: float = 0.0


@dataclass(frozen=True)
class Input:
    """A prescribed coordinate (its reaction force is an output).

    Attributes
    ----------
    id : str
    kind : str
    law : Law
        Position law of time (:mod:`machdyn.models.laws`).
    """

    id: str
    kind: str
    law: Law


@dataclass(frozen=True)
class CouplingTerm:
    """One term ``Y_i(x_i) = \\int_{reference}^{x_i} T_i(s) ds`` of a coupled coordinate.

    Attributes
    ----------
    master : str
        A dof or a prescribed input.
    ratio_x, ratio : numpy.ndarray
        Nodes of ``T_i(x)`` (a constant ratio is two equal nodes).
    reference : float
        Lower limit of the integral (SI of the master).
    periodic : bool
        ``T_i`` repeats with period ``ratio_x[-1] - ratio_x[0]`` (a cam over a disc angle).
    """

    master: str
    ratio_x: np.ndarray
    ratio: np.ndarray
    reference: float = 0.0
    periodic: bool = False


@dataclass(frozen=True)
class Coupling:
    """A coupled (massless, virtual) coordinate ``y = offset + sum_i Y_i(x_i)``.

    ``Y_i(x) = \\int_{reference_i}^{x} T_i(s) ds`` (exact integral of the piecewise-linear
    ``T_i``, periodic or held outside its nodes), so ``dy/dx_i = T_i`` exactly (energy
    consistent). The first term is given by ``master, ratio_x, ratio, reference,
    periodic`` (the single-master form of paper 1's ``y2``); further terms by
    ``extra_terms``. A master is a dof or a prescribed input; a force ``F`` on ``y``
    acts on each dof master as ``T_i F`` (virtual work) and adds ``T_i F`` to an input
    master's reaction.

    Attributes
    ----------
    id, master : str
        Coordinate id and the master of the first term.
    ratio_x, ratio : numpy.ndarray
        Nodes of ``T_0(x)``.
    offset, reference : float
        ``y = offset`` when every master is at its term's reference.
    kind : str
        Kind of the coupled coordinate (``translational``/``rotational``).
    periodic : bool
        ``T_0`` is periodic.
    extra_terms : tuple of CouplingTerm
        Terms 1.. (at most ``MAX_COUPLING_TERMS - 1``).
    """

    id: str
    master: str
    ratio_x: np.ndarray
    ratio: np.ndarray
    offset: float = 0.0
    reference: float = 0.0
    kind: str = "translational"
    periodic: bool = False
    extra_terms: tuple = ()

    @property
    def terms(self) -> tuple:
        """Every term, the first one included (:class:`CouplingTerm`)."""
        return (CouplingTerm(self.master, self.ratio_x, self.ratio, self.reference,
                             self.periodic),) + tuple(self.extra_terms)

    @property
    def masters(self) -> tuple:
        """The master coordinate of every term."""
        return tuple(t.master for t in self.terms)


@dataclass(frozen=True)
class Element:
    """One element between endpoints ``a`` and ``b`` (force reported on b, ``u = b - a``).

    Attributes
    ----------
    id, type : str
        Unique id and type name (a key of :data:`ELEMENT_PARAMS`).
    a, b : str
        Endpoint ids (``"ground"``, a dof, an input or a coupled coordinate).
    params : Mapping
        SI parameters (floats, :class:`PositionTable`, dicts for ``hertz`` and
        ``squeeze_film``, a :class:`Law` for ``external_force``).
    """

    id: str
    type: str
    a: str
    b: str
    params: Mapping[str, Any] = field(default_factory=dict)


def impact_stability_penetration(params) -> float:
    """Penetration [m] at which the stability rule takes an impact element's tangent
    stiffness ``e k delta^(e-1)``: where ``k delta^e = stability_force`` if that is given,
    else ``penetration_depth`` (d_max); irrelevant (0) for ``e = 1`` (tangent ``k``).
    A tabulated ``k(s)`` uses its largest value."""
    e = float(params.get("exponent") or 1.0)
    if e == 1.0:
        return 0.0
    fs = params.get("stability_force")
    if fs is not None:
        k = params["stiffness"]
        kmax = float(np.max(k.y)) if isinstance(k, PositionTable) else float(k)
        return float((float(fs) / kmax) ** (1.0 / e))
    return float(params.get("penetration_depth") or 0.0)


def implicit_damping_coefficient(params) -> float:
    """The constant c [N s/m] of a spring_damper taken implicitly: ``damping``, or
    ``damping_q`` times a constant stiffness."""
    if params.get("damping") is not None:
        return float(params["damping"])
    return float(params.get("damping_q") or 0.0) * float(params["stiffness"])


def _validate_implicit_damper(e, f, src, dof_ids, input_ids, elements):
    """``implicit_damping: true`` needs a constant c between dofs, the ground or inputs,
    and no Coulomb friction on a dof it damps (the stick rule is explicit)."""
    def bad(what, key, fix):
        raise MachdynInputError(f"spring_damper '{e.id}': implicit_damping {what}", file=src,
                                field=f"{f}.{key}", fix=fix)

    p = e.params
    if p.get("damping") is None and p.get("damping_q") is None:
        bad("needs a damping", "damping", "add damping: {value: ..., unit: N*s/m} or drop "
            "implicit_damping")
    if p.get("damping") is None and isinstance(p.get("stiffness"), PositionTable):
        bad("needs a constant c: damping_q with a tabulated stiffness varies with the "
            "position", "damping_q", "give a constant damping: {value, unit: N*s/m}")
    for end in (e.a, e.b):
        if end != GROUND and end not in dof_ids and end not in input_ids:
            bad(f"acts between dofs, the ground or inputs, not the coupled coordinate "
                f"'{end}'", "between", "put the damper on the dofs (a coupled coordinate's "
                "ratio depends on the position), or drop implicit_damping")
    for other in elements:
        if other.type == "coulomb_friction" and other.b in (e.a, e.b):
            bad(f"cannot share dof '{other.b}' with the Coulomb friction '{other.id}' (its "
                "stick rule is explicit)", "implicit_damping",
                "drop implicit_damping on this element")


def _validate_new_element(e, f, src):
    """Checks of the impact, belt and nonlinear_spring parameters (values in SI)."""
    p = e.params

    def bad(what, key, fix):
        raise MachdynInputError(f"{e.type} '{e.id}': {what}", file=src, field=f"{f}.{key}",
                                fix=fix)

    if p.get("damping") is not None and p.get("damping_q") is not None:
        bad("give damping or damping_q, not both", "damping", "keep one damping law")
    for key in ("damping", "damping_q"):
        val = p.get(key)
        if val is not None and val < 0:
            bad(f"{key} must be >= 0", key, "give a value >= 0")
    if e.type == "impact":
        if p["side"] not in (1.0, -1.0):
            bad(f"side must be positive or negative, got {p['side']!r}", "side",
                "side: positive closes for u = b - a > clearance, negative for u < -clearance")
        if (p.get("clearance") or 0.0) < 0:
            bad("clearance must be >= 0", "clearance", "give the free gap before contact")
        expo = p.get("exponent") or 1.0
        if expo < 1.0:
            bad(f"exponent must be >= 1, got {expo}", "exponent", "give e >= 1 (1.5: Hertz)")
        if p.get("damping") is not None and not (p.get("penetration_depth") or 0) > 0:
            bad("damping (c_max) needs penetration_depth d_max > 0", "penetration_depth",
                "add penetration_depth: {value: 0.001, unit: mm} (ADAMS' d)")
        if expo != 1.0 and p.get("stability_force") is None and \
                not (p.get("penetration_depth") or 0) > 0:
            bad("with exponent != 1 the stability rule needs a scale of the tangent stiffness",
                "stability_force", "give stability_force (the largest expected contact force) "
                "or penetration_depth")
    if e.type == "belt":
        for key in ("radius_a", "radius_b", "span_stiffness"):
            if not p[key] > 0:
                bad(f"{key} must be > 0", key, "give a positive value")
        if p["preload"] < 0:
            bad("preload must be >= 0", "preload", "give the span pre-load tension T0 >= 0")
    if e.type == "nonlinear_spring":
        has_c = p.get("coefficients") is not None
        has_t = p.get("force_deflection") is not None
        if has_c == has_t:
            bad("give coefficients or force_deflection (exactly one)", "coefficients",
                "coefficients: {values: [k1, k2, k3], force_unit: N, length_unit: mm}")
        if has_c:
            co = tuple(float(v) for v in p["coefficients"])
            if len(co) != 3 or not all(math.isfinite(v) for v in co):
                bad(f"coefficients must be three finite numbers [k1, k2, k3], got {co}",
                    "coefficients", "give finite k1 [N/m], k2 [N/m^2], k3 [N/m^3] "
                    "(0 for an absent term)")
            # signs are free: k3 < 0 is a softening spring, k1 < 0 < k3 a double well
            # (both physical); the model's own sign convention holds (docs/model-format.md)
        for key in ("offset", "stability_deflection", "damping", "damping_q"):
            v = p.get(key)
            if v is not None and not isinstance(v, PositionTable) and \
                    not math.isfinite(float(v)):
                bad(f"{key} must be finite, got {v}", key, "give a finite value")


def _freeze(d):
    return MappingProxyType(dict(d))


@dataclass(frozen=True, eq=False)
class Model:
    """A lumped-parameter model (component element method), immutable.

    Attributes
    ----------
    name : str
    dofs, inputs, couplings, elements : tuple
    source : Path or None
        File it was loaded from (named in error messages).
    description : str
    """

    name: str
    dofs: tuple
    inputs: tuple = ()
    couplings: tuple = ()
    elements: tuple = ()
    source: Path | None = None
    description: str = ""

    # ------------------------------------------------------------------ queries
    @property
    def coordinate_ids(self) -> list[str]:
        """All coordinate ids: dofs, inputs, couplings (and ``ground``)."""
        return ([d.id for d in self.dofs] + [i.id for i in self.inputs]
                + [c.id for c in self.couplings] + [GROUND])

    def element(self, element_id: str) -> Element:
        """The element with this id (``KeyError`` listing the ids if absent)."""
        for e in self.elements:
            if e.id == element_id:
                return e
        raise KeyError(f"no element '{element_id}'; elements: {[e.id for e in self.elements]}")

    def dof(self, dof_id: str) -> Dof:
        """The dof with this id."""
        for d in self.dofs:
            if d.id == dof_id:
                return d
        raise KeyError(f"no dof '{dof_id}'; dofs: {[d.id for d in self.dofs]}")

    # ------------------------------------------------------------------ edits
    def with_element(self, element: Element) -> "Model":
        """A new model with ``element`` added (or replacing the element of the same id)."""
        els = [e for e in self.elements if e.id != element.id]
        replaced = len(els) != len(self.elements)
        if replaced:
            els = [element if e.id == element.id else e for e in self.elements]
        else:
            els.append(element)
        new = dataclasses.replace(self, elements=tuple(els))
        new.validate()
        return new

    def with_dof(self, dof: Dof, *elements: Element) -> "Model":
        """A new model with an extra dof (and the elements that attach it), e.g. a mode.

        Parameters
        ----------
        dof : Dof
            The new degree of freedom (unique id).
        *elements : Element
            Elements connecting it (added after the existing ones).
        """
        new = dataclasses.replace(self, dofs=self.dofs + (dof,),
                                  elements=self.elements + tuple(elements))
        new.validate()
        return new

    def without_element(self, element_id: str) -> "Model":
        """A new model without the element ``element_id``."""
        self.element(element_id)
        new = dataclasses.replace(self, elements=tuple(e for e in self.elements
                                                       if e.id != element_id))
        new.validate()
        return new

    def with_input(self, input_id: str, law) -> "Model":
        """A new model whose prescribed input ``input_id`` follows ``law``.

        Parameters
        ----------
        input_id : str
            Id of an existing input.
        law : machdyn.models.laws.Law
            Position law of time (SI: m or rad over s).
        """
        ids = [i.id for i in self.inputs]
        if input_id not in ids:
            raise MachdynInputError(f"model '{self.name}' has no input '{input_id}'",
                                    field="inputs", fix=f"use one of: {', '.join(ids) or 'none'}")
        new = dataclasses.replace(self, inputs=tuple(
            dataclasses.replace(i, law=law) if i.id == input_id else i for i in self.inputs))
        new.validate()
        return new

    def with_coupling(self, coupling_id: str, **changes) -> "Model":
        """A new model with fields of the coupled coordinate ``coupling_id`` changed.

        Parameters
        ----------
        coupling_id : str
            Id of an existing coupling.
        **changes
            New values of :class:`Coupling` fields (``ratio_x``, ``ratio`` (1), ``offset``,
            ``reference`` (SI of the coordinates), ``periodic`` (the first term's table
            repeats over its nodes' span, e.g. an eccentric pinion's ``rb + e cos(theta + phi)``
            over one revolution)).
        """
        ids = [c.id for c in self.couplings]
        if coupling_id not in ids:
            raise MachdynInputError(f"model '{self.name}' has no coupling '{coupling_id}'",
                                    field="couplings", fix=f"use one of: {', '.join(ids) or 'none'}")
        allowed = {"ratio_x", "ratio", "offset", "reference", "periodic"}
        bad = set(changes) - allowed
        if bad:
            raise MachdynInputError(f"unknown coupling field(s) {sorted(bad)}", field=coupling_id,
                                    fix=f"use {', '.join(sorted(allowed))}")
        new = dataclasses.replace(self, couplings=tuple(
            dataclasses.replace(c, **changes) if c.id == coupling_id else c
            for c in self.couplings))
        new.validate()
        return new

    def with_params(self, target_id: str, **changes) -> "Model":
        """A new model with parameters of one element or dof changed (SI values).

        Parameters
        ----------
        target_id : str
            An element id (keys of :data:`ELEMENT_PARAMS` for its type, ``None`` removes
            an optional parameter) or a dof id (``mass``, ``position``, ``velocity``).
        **changes
            New values.
        """
        for d in self.dofs:
            if d.id == target_id:
                bad = set(changes) - {"mass", "position", "velocity"}
                if bad:
                    raise MachdynInputError(f"unknown dof parameter(s) {sorted(bad)}",
                                            field=target_id, fix="use mass, position, velocity")
                dofs = tuple(dataclasses.replace(d, **changes) if d.id == target_id else d
                             for d in self.dofs)
                new = dataclasses.replace(self, dofs=dofs)
                new.validate()
                return new
        el = self.element(target_id)
        allowed = ELEMENT_PARAMS[el.type]
        bad = set(changes) - set(allowed)
        if bad:
            raise MachdynInputError(f"unknown {el.type} parameter(s) {sorted(bad)}",
                                    field=target_id, fix=f"use {', '.join(allowed)}")
        params = dict(el.params)
        for key, val in changes.items():
            if val is None:
                params.pop(key, None)
            else:
                params[key] = val
        return self.with_element(dataclasses.replace(el, params=_freeze(params)))

    # ------------------------------------------------------------------ checks
    def validate(self) -> None:
        """Check ids, endpoints and required parameters (MachdynInputError if bad)."""
        src = self.source
        seen: dict[str, str] = {}
        for what, items in (("dofs", self.dofs), ("inputs", self.inputs),
                            ("couplings", self.couplings), ("elements", self.elements)):
            for i, it in enumerate(items):
                if it.id == GROUND:
                    raise MachdynInputError("'ground' is reserved", file=src,
                                            field=f"{what}[{i}].id", fix="rename it")
                if it.id in seen:
                    raise MachdynInputError(
                        f"duplicate id '{it.id}' (also in {seen[it.id]})", file=src,
                        field=f"{what}[{i}].id", fix="give every dof/input/coupling/element "
                                                     "a unique id")
                seen[it.id] = what
        if not self.dofs:
            raise MachdynInputError("a model needs at least one dof", file=src, field="dofs",
                                    fix="add a dof with id, kind and mass")
        for i, d in enumerate(self.dofs):
            if not (np.isfinite(d.mass) and d.mass > 0):
                raise MachdynInputError(f"mass/inertia of dof '{d.id}' must be > 0, got {d.mass}",
                                        file=src, field=f"dofs[{i}].mass",
                                        fix="give a positive mass (kg) or inertia (kg*m^2)")
        dof_ids = {d.id for d in self.dofs}
        coords = set(self.coordinate_ids)
        masters_ok = dof_ids | {i.id for i in self.inputs}
        for i, c in enumerate(self.couplings):
            terms = c.terms
            if len(terms) > B.MAX_COUPLING_TERMS:
                raise MachdynInputError(
                    f"coupling '{c.id}' has {len(terms)} terms, at most "
                    f"{B.MAX_COUPLING_TERMS} are supported", file=src,
                    field=f"couplings[{i}].terms", fix="combine terms over the same master")
            for j, t in enumerate(terms):
                fld = f"couplings[{i}].master" if not c.extra_terms \
                    else f"couplings[{i}].terms[{j}].master"
                if t.master not in masters_ok:
                    raise MachdynInputError(
                        f"coupling '{c.id}' refers to unknown dof '{t.master}'", file=src,
                        field=fld, fix=f"use one of the dofs or inputs: "
                                       f"{', '.join(sorted(masters_ok))}")
                if t.periodic:
                    why = periodic_table_mismatch(t.ratio_x, t.ratio)
                    if why:
                        raise MachdynInputError(
                            f"coupling '{c.id}': {why}", file=src,
                            field=fld.replace(".master", ".ratio"),
                            fix="tabulate exactly one period with the last value equal to "
                                "the first (or drop periodic: true)")
        el_ids = [e.id for e in self.elements]
        for i, e in enumerate(self.elements):
            f = f"elements[{i}]"
            if e.type not in ELEMENT_PARAMS:
                raise MachdynInputError(f"unknown element type '{e.type}'", file=src,
                                        field=f"{f}.type",
                                        fix=f"use one of {', '.join(ELEMENT_PARAMS)}")
            for end, name in ((e.a, "a"), (e.b, "b")):
                if end not in coords:
                    raise MachdynInputError(
                        f"element '{e.id}' refers to unknown coordinate '{end}'", file=src,
                        field=f"{f}.between",
                        fix=f"use one of: {', '.join(sorted(coords))}")
            for key, req in ELEMENT_PARAMS[e.type].items():
                if req and e.params.get(key) is None:
                    extra = " (a gap without stiffness transmits no force)" \
                        if e.type == "gap_contact" and key == "stiffness" else ""
                    raise MachdynInputError(f"{e.type} '{e.id}' needs '{key}'{extra}", file=src,
                                            field=f"{f}.{key}", fix=f"add {key}: to the element")
            for key, val in e.params.items():
                if isinstance(val, PositionTable) and val.over not in coords:
                    raise MachdynInputError(
                        f"table of '{key}' is over unknown coordinate '{val.over}'", file=src,
                        field=f"{f}.{key}.over", fix=f"use one of: {', '.join(sorted(coords))}")
                if isinstance(val, PositionTable) and val.periodic:
                    why = periodic_table_mismatch(val.x, val.y)
                    if why:
                        raise MachdynInputError(
                            f"{e.type} '{e.id}', {key}: {why}", file=src, field=f"{f}.{key}",
                            fix="tabulate exactly one period with the last value equal to "
                                "the first (or drop periodic: true)")
            if e.type == "coulomb_friction":
                if e.b not in dof_ids or (e.a != GROUND and e.a not in
                                          {i.id for i in self.inputs}):
                    raise MachdynInputError(
                        f"friction '{e.id}' must act between ground or an input (a) and a dof (b)",
                        file=src, field=f"{f}.between", fix="write between: [ground, <dof id>]")
                st = e.params.get("stribeck")
                if st is not None:
                    r, vs = float(st["static_over_kinetic"]), float(st["velocity"])
                    cv = float(st.get("viscous") or 0.0)
                    if not (r >= 1.0 and vs > 0.0 and cv >= 0.0 and math.isfinite(r * vs * cv)):
                        raise MachdynInputError(
                            f"friction '{e.id}': Stribeck curve needs static_over_kinetic >= 1, "
                            f"velocity > 0 and viscous >= 0 (got {r}, {vs} m/s, {cv} N s/m)",
                            file=src, field=f"{f}.stribeck",
                            fix="give the static over kinetic level (>= 1), the Stribeck "
                                "velocity in m/s (> 0) and the viscous coefficient (>= 0)")
                ref = e.params.get("normal_from")
                if ref is not None and ref not in el_ids:
                    raise MachdynInputError(f"normal_from refers to unknown element '{ref}'",
                                            file=src, field=f"{f}.normal_from",
                                            fix=f"use one of {', '.join(el_ids)}")
            if e.type == "external_force" and (e.a != GROUND or e.b not in dof_ids):
                raise MachdynInputError(f"external force '{e.id}' must act on a dof",
                                        file=src, field=f"{f}.on", fix="write on: <dof id>")
            if e.type in ("spring_damper", "gap_contact"):
                if e.params.get("damping") is not None and e.params.get("damping_q") is not None:
                    raise MachdynInputError("give damping or damping_q, not both", file=src,
                                            field=f"{f}.damping",
                                            fix="keep c = q k (damping_q) or a direct c")
                for key in ("damping", "damping_q"):
                    val = e.params.get(key)
                    if val is not None and not isinstance(val, PositionTable) and val < 0:
                        raise MachdynInputError(f"{key} must be >= 0", file=src,
                                                field=f"{f}.{key}", fix="give a value >= 0")
            if e.type == "spring_damper" and e.params.get("implicit_damping"):
                _validate_implicit_damper(e, f, src, dof_ids, {i.id for i in self.inputs},
                                          self.elements)
            if e.type in ("impact", "belt", "nonlinear_spring"):
                _validate_new_element(e, f, src)
            if e.type == "gap_contact":
                one_sided = e.params.get("side") is not None
                if one_sided == (e.params.get("clearance_total") is not None):
                    raise MachdynInputError(
                        "give clearance_total (two-sided gap) or side (+ clearance: one-sided)",
                        file=src, field=f"{f}.clearance_total",
                        fix="clearance_total: g (contact at u = +-g/2), or side: positive|negative "
                            "with clearance: the free gap on that side")
                if one_sided and e.params["side"] not in (1.0, -1.0):
                    raise MachdynInputError(f"side must be +1 or -1, got {e.params['side']!r}",
                                            file=src, field=f"{f}.side",
                                            fix="side: positive or negative")
                gap = e.params.get("clearance_total") if not one_sided \
                    else (e.params.get("clearance") or 0.0)
                if gap < 0:
                    key = "clearance" if one_sided else "clearance_total"
                    raise MachdynInputError(f"{key} must be >= 0", file=src, field=f"{f}.{key}",
                                            fix="give the clearance (>= 0)")

    # ------------------------------------------------------------------ compile
    def compile(self) -> "CompiledModel":
        """Flatten the model into the arrays of :class:`CompiledModel`."""
        self.validate()
        return CompiledModel.from_model(self)


@dataclass(frozen=True, eq=False)
class CompiledModel:
    """Flat arrays of a model (what the kernel and the reference path consume).

    See :mod:`machdyn.elements.base` for the columns of ``el_fp``/``el_ip``; tables are
    flattened by :func:`machdyn.elements._tables.build_tables`.
    """

    model: Model
    mass: np.ndarray
    w_init: np.ndarray
    v_init: np.ndarray
    el_type: np.ndarray
    ea_kind: np.ndarray
    ea_idx: np.ndarray
    eb_kind: np.ndarray
    eb_idx: np.ndarray
    el_fp: np.ndarray
    el_ip: np.ndarray
    cp_master: np.ndarray
    cp_table: np.ndarray
    cp_c0: np.ndarray
    tables: tuple
    ext_laws: tuple
    table_coords: tuple  # (kind, idx) of every table coordinate used (for stroke sweeps)
    #: implicit dampers (``implicit_damping: true``): ``(n_imp, 5)`` element index and
    #: endpoint kinds/indices (``fd_kernel.IMP_*`` columns), their c, the dofs they touch
    imp_ab: np.ndarray = dataclasses.field(default_factory=lambda: np.zeros((0, 5), np.int64))
    imp_c: np.ndarray = dataclasses.field(default_factory=lambda: np.zeros(0))
    imp_dofs: np.ndarray = dataclasses.field(default_factory=lambda: np.zeros(0, np.int64))

    @property
    def arrays(self) -> tuple:
        """Element/coupling/table arrays in the order of ``assemble_forces``."""
        return (self.el_type, self.ea_kind, self.ea_idx, self.eb_kind, self.eb_idx, self.el_fp,
                self.el_ip, self.cp_master, self.cp_table, self.cp_c0) + tuple(self.tables)

    @property
    def fd_arrays(self) -> tuple:
        """:attr:`arrays` for the FD kernel: the implicit dampers' c removed from ``el_fp``
        (the kernel applies them itself), followed by ``imp_ab, imp_c, imp_dofs``."""
        arr = list(self.arrays)
        if self.imp_c.size:
            fp = self.el_fp.copy()
            fp[self.imp_ab[:, 0], B.FP_C] = 0.0
            fp[self.imp_ab[:, 0], B.FP_Q] = 0.0
            arr[5] = fp
        return tuple(arr) + (self.imp_ab, self.imp_c, self.imp_dofs)

    def implicit_damping_matrix(self) -> np.ndarray:
        """``(n_dof, n_dof)`` damping matrix of the implicit dampers alone [N s/m]."""
        n = self.mass.size
        C = np.zeros((n, n))
        for (_, ak, ai, bk, bi), c in zip(self.imp_ab, self.imp_c):
            ends = [i for k, i in ((ak, ai), (bk, bi)) if k == B.END_DOF]
            for i in ends:
                C[i, i] += c
            if len(ends) == 2:
                C[ends[0], ends[1]] -= c
                C[ends[1], ends[0]] -= c
        return C

    @classmethod
    def from_model(cls, model: Model) -> "CompiledModel":
        dof_index = {d.id: i for i, d in enumerate(model.dofs)}
        in_index = {c.id: i for i, c in enumerate(model.inputs)}
        cp_index = {c.id: i for i, c in enumerate(model.couplings)}
        el_index = {e.id: i for i, e in enumerate(model.elements)}

        def endpoint(cid):
            if cid == GROUND:
                return B.END_GROUND, 0
            if cid in dof_index:
                return B.END_DOF, dof_index[cid]
            if cid in in_index:
                return B.END_INPUT, in_index[cid]
            return B.END_COUPLED, cp_index[cid]

        tables: list = []
        table_coords: list = []

        def add_table(x, y, mode, z=None):
            tables.append((np.asarray(x, float), np.asarray(y, float), mode)
                          + (() if z is None else (np.asarray(z, float),)))
            return len(tables) - 1

        n_cp = len(model.couplings)
        cp_master = np.zeros((n_cp, B.CP_WIDTH), np.int64)
        cp_table = np.zeros((n_cp, B.MAX_COUPLING_TERMS), np.int64)
        cp_c0 = np.zeros(n_cp)
        for j, c in enumerate(model.couplings):
            cp_master[j, B.CP_N_TERMS] = len(c.terms)
            for i, term in enumerate(c.terms):
                kind, idx = endpoint(term.master)
                cp_master[j, B.cp_kind_col(i)] = kind
                cp_master[j, B.cp_idx_col(i)] = idx
                cp_table[j, i] = add_table(term.ratio_x, term.ratio,
                                           PERIODIC if term.periodic else HELD)
                table_coords.append((kind, idx, float(np.min(term.ratio_x)),
                                     float(np.max(term.ratio_x))))
        n_el = len(model.elements)
        fp = np.zeros((n_el, B.N_FLOAT))
        ip = np.full((n_el, B.N_INT), -1, np.int64)
        ip[:, B.IP_HERTZ] = B.HERTZ_NONE
        ip[:, B.IP_SQUEEZE] = 0
        etype = np.zeros(n_el, np.int64)
        ea_k = np.zeros(n_el, np.int64)
        ea_i = np.zeros(n_el, np.int64)
        eb_k = np.zeros(n_el, np.int64)
        eb_i = np.zeros(n_el, np.int64)
        ext_laws = []

        def table_param(e, val, table_col, kind_col, idx_col):
            """Store a float or a PositionTable; returns the constant part."""
            if isinstance(val, PositionTable):
                ip[e, table_col] = add_table(val.x, val.y, PERIODIC if val.periodic else HELD)
                kind, idx = endpoint(val.over)
                ip[e, kind_col] = kind
                ip[e, idx_col] = idx
                table_coords.append((kind, idx, float(val.x[0]), float(val.x[-1])))
                return 0.0
            return float(val)

        for e, el in enumerate(model.elements):
            etype[e] = B.ELEMENT_TYPES[el.type]
            ea_k[e], ea_i[e] = endpoint(el.a)
            eb_k[e], eb_i[e] = endpoint(el.b)
            p = el.params
            if el.type in ("spring_damper", "gap_contact"):
                fp[e, B.FP_K] = table_param(e, p["stiffness"], B.IP_K_TABLE, B.IP_K_COORD_KIND,
                                            B.IP_K_COORD_IDX)
                fp[e, B.FP_Q] = float(p.get("damping_q") or 0.0)
                fp[e, B.FP_C] = float(p.get("damping") or 0.0)
                fp[e, B.FP_U0] = float(p.get("offset") or 0.0)
                fp[e, B.FP_PRELOAD] = float(p.get("preload") or 0.0)
            if el.type == "gap_contact":
                if p.get("side") is not None:
                    fp[e, B.FP_SIDE] = float(p["side"])
                    fp[e, B.FP_GAP] = float(p.get("clearance") or 0.0)
                else:
                    fp[e, B.FP_GAP] = float(p["clearance_total"])
                limited = bool(p.get("compressive_only")) or p.get("tension_limit") is not None
                fp[e, B.FP_NO_PULL] = 1.0 if limited else 0.0
                fp[e, B.FP_PULL_LIMIT] = float(p.get("tension_limit") or 0.0)
                hz = p.get("hertz")
                if hz is not None:
                    if hz["law"] in ("point", "power"):
                        ip[e, B.IP_HERTZ] = B.HERTZ_POINT
                        fp[e, B.FP_HERTZ_K] = float(hz["coefficient"])
                        fp[e, B.FP_HERTZ_N] = float(hz.get("exponent", 1.5))
                        if ip[e, B.IP_K_TABLE] < 0 and fp[e, B.FP_K] > 0:
                            # exact roots to start the solve from (no pow per step); a
                            # value, not structure: built again after any edit of K, k, n
                            d, h, s = series_root_nodes(
                                fp[e, B.FP_HERTZ_K], fp[e, B.FP_K], fp[e, B.FP_HERTZ_N],
                                *series_root_table_range(fp[e, B.FP_GAP]))
                            ip[e, B.IP_HERTZ_TABLE] = add_table(d, h, ROOT_NODES, s)
                    else:
                        ip[e, B.IP_HERTZ] = B.HERTZ_TABLE
                        rib = fp[e, B.FP_K] if fp[e, B.FP_K] > 0 else np.inf
                        d, f = series_force_deflection_table(hz["force"], hz["stiffness"], rib)
                        ip[e, B.IP_HERTZ_TABLE] = add_table(d, f, 1)
                sq = p.get("squeeze_film")
                if sq is not None:
                    ip[e, B.IP_SQUEEZE] = 1
                    fp[e, B.FP_ETA] = sq["viscosity"]
                    fp[e, B.FP_LEN] = sq["length"]
                    fp[e, B.FP_DIA] = sq["diameter"]
                    fp[e, B.FP_HMIN] = sq["min_film_thickness"]
                    fp[e, B.FP_FILM_SCALE] = sq.get("film_scale", 1.0)
                    fp[e, B.FP_DAMP_SCALE] = sq.get("damping_scale", 1.0)
            elif el.type == "coulomb_friction":
                fp[e, B.FP_MU] = float(p["mu"])
                fp[e, B.FP_FLS] = float(p.get("seal_force") or 0.0)
                st = p.get("stribeck")
                if st is not None:
                    fp[e, B.FP_STATIC_RATIO] = float(st["static_over_kinetic"])
                    fp[e, B.FP_STRIBECK_V] = float(st["velocity"])
                    fp[e, B.FP_C] = float(st.get("viscous") or 0.0)
                over = None
                for key in ("normal_force", "normal_ratio"):
                    if isinstance(p.get(key), PositionTable):
                        if over is not None and p[key].over != over:
                            raise MachdynInputError(
                                "normal_force and normal_ratio tables must be over the same "
                                "coordinate", file=model.source, field=f"elements[{e}].normal_ratio",
                                fix=f"tabulate both over '{over}'")
                        over = p[key].over
                nf = p.get("normal_force")
                if nf is not None:
                    fp[e, B.FP_N0] = table_param(e, nf, B.IP_N_TABLE, B.IP_N_COORD_KIND,
                                                 B.IP_N_COORD_IDX)
                if p.get("normal_from") is not None:
                    ip[e, B.IP_REF_ELEMENT] = el_index[p["normal_from"]]
                    nr = p.get("normal_ratio")
                    if isinstance(nr, PositionTable):
                        table_param(e, nr, B.IP_RATIO_TABLE, B.IP_N_COORD_KIND, B.IP_N_COORD_IDX)
                    elif nr is not None:
                        ip[e, B.IP_RATIO_TABLE] = add_table([0.0, 1.0], [float(nr)] * 2, 0)
            elif el.type == "external_force":
                ip[e, B.IP_N_TABLE] = len(ext_laws)
                ext_laws.append(p["law"])
            elif el.type == "impact":
                fp[e, B.FP_K] = table_param(e, p["stiffness"], B.IP_K_TABLE, B.IP_K_COORD_KIND,
                                            B.IP_K_COORD_IDX)
                fp[e, B.FP_SIDE] = float(p["side"])
                fp[e, B.FP_GAP] = float(p.get("clearance") or 0.0)
                fp[e, B.FP_EXPONENT] = float(p.get("exponent") or 1.0)
                fp[e, B.FP_C] = float(p.get("damping") or 0.0)
                fp[e, B.FP_DEPTH] = float(p.get("penetration_depth") or 0.0)
                fp[e, B.FP_Q] = float(p.get("damping_q") or 0.0)
                fp[e, B.FP_STAB] = impact_stability_penetration(p)
            elif el.type == "belt":
                fp[e, B.FP_K] = float(p["span_stiffness"])
                fp[e, B.FP_PRELOAD] = float(p["preload"])
                fp[e, B.FP_RA] = float(p["radius_a"])
                fp[e, B.FP_RB] = float(p["radius_b"])
                fp[e, B.FP_U0] = float(p.get("offset") or 0.0)
                fp[e, B.FP_Q] = float(p.get("damping_q") or 0.0)
                fp[e, B.FP_C] = float(p.get("damping") or 0.0)
            elif el.type == "nonlinear_spring":
                if p.get("force_deflection") is not None:
                    d, f = p["force_deflection"]
                    ip[e, B.IP_FORCE_TABLE] = add_table(d, f, EXTRAPOLATED)
                else:
                    fp[e, B.FP_K], fp[e, B.FP_K2], fp[e, B.FP_K3] = (float(c) for c in
                                                                     p["coefficients"])
                fp[e, B.FP_U0] = float(p.get("offset") or 0.0)
                fp[e, B.FP_Q] = float(p.get("damping_q") or 0.0)
                fp[e, B.FP_C] = float(p.get("damping") or 0.0)
                fp[e, B.FP_STAB] = float(p.get("stability_deflection") or 0.0)
        imp = [e for e, el in enumerate(model.elements)
               if el.type == "spring_damper" and el.params.get("implicit_damping")]
        imp_ab = np.array([[e, ea_k[e], ea_i[e], eb_k[e], eb_i[e]] for e in imp],
                          np.int64).reshape(-1, 5)
        imp_c = np.array([implicit_damping_coefficient(model.elements[e].params) for e in imp],
                         float)
        imp_dofs = np.array(sorted({int(i) for row in imp_ab for k, i in
                                    ((row[1], row[2]), (row[3], row[4])) if k == B.END_DOF}),
                            np.int64)
        obj = cls(model=model,
                   mass=np.array([d.mass for d in model.dofs], float),
                   w_init=np.array([d.position for d in model.dofs], float),
                   v_init=np.array([d.velocity for d in model.dofs], float),
                   el_type=etype, ea_kind=ea_k, ea_idx=ea_i, eb_kind=eb_k, eb_idx=eb_i,
                   el_fp=fp, el_ip=ip, cp_master=cp_master, cp_table=cp_table, cp_c0=cp_c0,
                   tables=build_tables(tables), ext_laws=tuple(ext_laws),
                   table_coords=tuple(table_coords), imp_ab=imp_ab, imp_c=imp_c,
                   imp_dofs=imp_dofs)
        return obj.finish_couplings()

    def finish_couplings(self):
        """Offsets ``c0`` of the coupled coordinates: ``Y(x) = c0 + Z(x)``."""
        from machdyn.elements._tables import table_integral
        off, ln, tx, ty, tz, tm = self.tables
        for j, c in enumerate(self.model.couplings):
            c0 = c.offset
            for i, term in enumerate(c.terms):
                c0 -= table_integral.py_func(int(self.cp_table[j, i]), term.reference, off, ln,
                                             tx, ty, tz, tm)
            self.cp_c0[j] = c0
        return self

    @property
    def n_couplings(self) -> int:
        """Number of coupled coordinates."""
        return int(self.cp_master.shape[0])
