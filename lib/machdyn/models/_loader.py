"""Read and validate a model file (YAML, see docs/model-format.md) into a :class:`Model`."""
from __future__ import annotations

import difflib
import importlib
from pathlib import Path
from types import MappingProxyType

import numpy as np

from machdyn.errors import MachdynInputError
from machdyn.models.laws import (AngleTableLaw, ConstantLaw, ConstantSpeedLaw, FunctionLaw,
                                 HarmonicLaw, SpeedRampLaw, TimeTableLaw)
from machdyn.elements.base import MAX_COUPLING_TERMS
from machdyn.models.model import (ELEMENT_PARAMS, GROUND, Coupling, CouplingTerm, Dof, Element,
                                  Input, Model, PositionTable, periodic_table_mismatch)
from machdyn.params import Tabulated, load_table, load_yaml
from machdyn.units import si_unit, to_si

__all__ = ["load_model"]

_TOP_REQUIRED = ("model", "dofs")
_TOP_OPTIONAL = ("description", "values", "derive", "inputs", "couplings", "elements", "notes")
_KINDS = ("translational", "rotational")
_POS_DIM = {"translational": "length", "rotational": "angle"}
_VEL_DIM = {"translational": "velocity", "rotational": "angular_velocity"}
_MASS_KEY = {"translational": "mass", "rotational": "inertia"}
_STIFF_DIM = {"translational": "stiffness", "rotational": "rotational_stiffness"}
_DAMP_DIM = {"translational": "damping", "rotational": "rotational_damping"}
_FORCE_DIM = {"translational": "force", "rotational": "torque"}

_ELEMENT_KEYS = {
    "spring_damper": ("stiffness", "damping", "damping_q", "offset", "preload",
                      "implicit_damping"),
    "gap_contact": ("clearance_total", "stiffness", "damping", "damping_q", "hertz",
                    "squeeze_film", "side", "clearance", "compressive_only", "tension_limit"),
    "coulomb_friction": ("mu", "seal_force", "normal_force", "normal_from", "normal_ratio",
                         "stribeck"),
    "external_force": ("law",),
    "impact": ("side", "clearance", "stiffness", "exponent", "damping", "penetration_depth",
               "damping_q", "stability_force"),
    "belt": ("radius_a", "radius_b", "span_stiffness", "preload", "damping", "damping_q",
             "offset"),
    "nonlinear_spring": ("coefficients", "force_deflection", "damping", "damping_q", "offset",
                         "stability_deflection"),
}
_ELEMENT_COMMON = ("id", "type", "between", "on", "description", "notes")


class _Ctx:
    def __init__(self, path: Path):
        self.path = path
        self.values: dict = {}
        self.value_units: dict = {}

    def err(self, what, field, fix):
        return MachdynInputError(what, file=self.path, field=field, fix=fix)


def _check_keys(ctx, obj, required, optional, field, what):
    if not isinstance(obj, dict):
        raise ctx.err(f"{what} must be a mapping (key: value lines), got "
                      f"{type(obj).__name__}", field or what, "see docs/model-format.md")
    allowed = tuple(required) + tuple(optional)
    pre = f"{field}." if field else ""
    for key in obj:
        if key not in allowed:
            close = difflib.get_close_matches(str(key), allowed, n=1)
            hint = f"did you mean '{close[0]}'? " if close else ""
            raise ctx.err(f"unknown {what} key '{key}'", f"{pre}{key}",
                          f"{hint}allowed keys: {', '.join(allowed)}")
    for key in required:
        if key not in obj or obj[key] is None:
            raise ctx.err(f"missing value for required {what} key '{key}'", f"{pre}{key}",
                          f"add '{key}:' with a value (see docs/model-format.md)")


def _stribeck_params(ctx, node, field):
    """The Stribeck option of a friction element: ``{static_over_kinetic, velocity[, viscous]}``."""
    keys = {"static_over_kinetic", "velocity", "viscous"}
    if not isinstance(node, dict) or not {"static_over_kinetic", "velocity"} <= set(node) \
            or set(node) - keys:
        raise ctx.err(f"stribeck must be a mapping of {sorted(keys)}", field,
                      "write stribeck: {static_over_kinetic: 1.5, velocity: {value: 20, "
                      "unit: mm/s}, viscous: {value: 0, unit: N*s/m}}")
    st = {"static_over_kinetic": _quantity(ctx, node["static_over_kinetic"], "dimensionless",
                                           f"{field}.static_over_kinetic"),
          "velocity": _quantity(ctx, node["velocity"], "velocity", f"{field}.velocity")}
    if node.get("viscous") is not None:
        st["viscous"] = _quantity(ctx, node["viscous"], "damping", f"{field}.viscous")
    return MappingProxyType(st)


def _quantity(ctx, node, dimension, field, allow_table=False):
    """A scalar SI value (or a PositionTable if allowed) from a model-file node."""
    if node is None:
        raise ctx.err("missing value", field, "give {value: <number>, unit: <unit>}")
    if isinstance(node, bool):
        raise ctx.err(f"expected a number, got {node!r}", field, "give a number")
    if isinstance(node, (int, float)):
        if dimension == "dimensionless":
            return float(node)
        raise ctx.err(f"a number without unit ({node})", field,
                      f"write {{value: {node}, unit: <{dimension} unit, e.g. "
                      f"{si_unit(dimension)}>}}")
    if not isinstance(node, dict):
        raise ctx.err(f"expected a quantity, got {node!r}", field,
                      "write {value: <number>, unit: <unit>} or {ref: <symbol>}")
    if "table" in node or ("over" in node):
        if not allow_table:
            raise ctx.err("this parameter cannot be tabulated", field,
                          "give a constant {value:, unit:}")
        _check_keys(ctx, node, ("over",), ("table", "ref", "periodic"), field, "table quantity")
        over = node["over"]
        periodic = node.get("periodic", False)
        if not isinstance(periodic, bool):
            raise ctx.err(f"periodic must be true or false, got {periodic!r}",
                          f"{field}.periodic", "write periodic: true (one period tabulated)")
        if "ref" in node:
            val = _ref(ctx, node["ref"], field)
            if not isinstance(val, Tabulated):
                raise ctx.err(f"'{node['ref']}' is not a tabulated value", f"{field}.ref",
                              "refer to a tabulated entry (value: {x: [...], y: [...]})")
            unit = ctx.value_units.get(node["ref"])
            if unit is not None and dimension is not None and unit != si_unit(dimension):
                raise ctx.err(f"'{node['ref']}' is in {unit}, expected {dimension} "
                              f"({si_unit(dimension)})", f"{field}.ref",
                              "refer to a table of the right dimension")
            return _position_table(ctx, np.asarray(val.x, float), np.asarray(val.y, float),
                                   str(over), periodic, field)
        tab = node.get("table")
        _check_keys(ctx, tab, ("x", "y"), (), f"{field}.table", "table")
        x = _array(ctx, tab["x"], None, f"{field}.table.x")
        y = _array(ctx, tab["y"], dimension, f"{field}.table.y")
        if x.shape != y.shape or x.size < 2:
            raise ctx.err(f"x and y need the same length >= 2 (got {x.size}, {y.size})",
                          f"{field}.table", "give one y per x")
        if np.any(np.diff(x) <= 0):
            raise ctx.err("x must be strictly increasing", f"{field}.table.x",
                          "sort x and remove repeats")
        return _position_table(ctx, x, y, str(over), periodic, field)
    if "ref" in node:
        _check_keys(ctx, node, ("ref",), ("scale",), field, "reference")
        val = _ref(ctx, node["ref"], field)
        if isinstance(val, Tabulated):
            raise ctx.err(f"'{node['ref']}' is tabulated", field,
                          "add over: <coordinate id> to use it as a position-dependent value")
        if isinstance(val, tuple):
            raise ctx.err(f"'{node['ref']}' is a range {val}", field,
                          "refer to a single value")
        unit = ctx.value_units.get(node["ref"])
        if unit is not None and dimension is not None and unit != si_unit(dimension):
            raise ctx.err(f"'{node['ref']}' is in {unit}, expected {dimension} "
                          f"({si_unit(dimension)})", f"{field}.ref", "refer to a symbol of "
                          "the right dimension")
        return float(val) * float(node.get("scale", 1.0))
    _check_keys(ctx, node, ("value", "unit"), ("source", "notes"), field, "quantity")
    return to_si(node["value"], str(node["unit"]), dimension=dimension, file=ctx.path,
                 field=f"{field}.value")


def _position_table(ctx, x, y, over, periodic, field):
    """A :class:`PositionTable`; a periodic one must have equal end values."""
    if periodic:
        why = periodic_table_mismatch(x, y)
        if why:
            raise ctx.err(why, f"{field}.periodic",
                          "tabulate exactly one period (last x - first x) with the last value "
                          "equal to the first, or drop periodic: true")
    return PositionTable(x, y, over, bool(periodic))


def _array(ctx, node, dimension, field):
    _check_keys(ctx, node, ("values", "unit"), (), field, "array")
    return np.atleast_1d(np.asarray(to_si(node["values"], str(node["unit"]),
                                          dimension=dimension, file=ctx.path,
                                          field=f"{field}.values"), float))


def _ref(ctx, sym, field):
    if sym not in ctx.values:
        close = difflib.get_close_matches(str(sym), list(ctx.values), n=1)
        hint = f"did you mean '{close[0]}'? " if close else ""
        raise ctx.err(f"unknown symbol '{sym}'", f"{field}.ref",
                      f"{hint}symbols available from 'values:'/'derive:': "
                      f"{', '.join(sorted(ctx.values)) or 'none (add values: <table file>)'}")
    return ctx.values[sym]


def _law(ctx, node, value_dim, field):
    laws = ("constant", "harmonic", "table", "cam_table", "function", "recorded",
            "constant_speed", "speed_ramp")
    if not isinstance(node, dict) or "law" not in node:
        raise ctx.err("missing value for 'law'", f"{field}.law", f"use one of {', '.join(laws)}")
    law = node["law"]
    if law == "constant":
        _check_keys(ctx, node, ("law", "value"), (), field, "constant law")
        return ConstantLaw(_quantity(ctx, node["value"], value_dim, f"{field}.value"))
    if law == "harmonic":
        _check_keys(ctx, node, ("law", "amplitude", "frequency"), ("phase", "offset"), field,
                    "harmonic law")
        return HarmonicLaw(_quantity(ctx, node["amplitude"], value_dim, f"{field}.amplitude"),
                           _quantity(ctx, node["frequency"], "frequency", f"{field}.frequency"),
                           _quantity(ctx, node.get("phase", 0.0), "dimensionless"
                                     if not isinstance(node.get("phase"), dict) else "angle",
                                     f"{field}.phase"),
                           _quantity(ctx, node["offset"], value_dim, f"{field}.offset")
                           if "offset" in node else 0.0)
    if law == "table":
        _check_keys(ctx, node, ("law", "time", "values"), ("periodic",), field, "table law")
        t = _array(ctx, node["time"], "time", f"{field}.time")
        y = _array(ctx, node["values"], value_dim, f"{field}.values")
        if t.shape != y.shape or t.size < 2 or np.any(np.diff(t) <= 0):
            raise ctx.err("time must be strictly increasing and as long as values",
                          f"{field}.time", "give one value per time, times increasing")
        return TimeTableLaw(t, y, bool(node.get("periodic", False)))
    if law == "cam_table":
        _check_keys(ctx, node, ("law", "angle", "values", "speed"), ("start_angle",), field,
                    "cam_table law")
        th = _array(ctx, node["angle"], "angle", f"{field}.angle")
        y = _array(ctx, node["values"], value_dim, f"{field}.values")
        if th.shape != y.shape or np.any(np.diff(th) <= 0) or \
                abs(th[-1] - th[0] - 2 * np.pi) > 1e-9:
            raise ctx.err("angle must increase over exactly one revolution (last - first = "
                          "360 deg) with one value per angle", f"{field}.angle",
                          "tabulate 0..360 deg, last value equal to the first")
        return AngleTableLaw(th, y, _quantity(ctx, node["speed"], "angular_velocity",
                                              f"{field}.speed"),
                             _quantity(ctx, node["start_angle"], "angle", f"{field}.start_angle")
                             if "start_angle" in node else 0.0)
    if law in ("constant_speed", "speed_ramp"):
        if value_dim != "angle":
            raise ctx.err(f"law {law} drives a rotational coordinate (an angle)", f"{field}.law",
                          "use it for a rotational input (kind: rotational)")
        start = _quantity(ctx, node["start_angle"], "angle", f"{field}.start_angle") \
            if "start_angle" in node else 0.0
        if law == "constant_speed":
            _check_keys(ctx, node, ("law", "speed"), ("start_angle",), field,
                        "constant_speed law")
            return ConstantSpeedLaw(_quantity(ctx, node["speed"], "angular_velocity",
                                              f"{field}.speed"), start)
        _check_keys(ctx, node, ("law", "speed_start", "speed_end", "t_start", "t_end"),
                    ("start_angle",), field, "speed_ramp law")
        t0 = _quantity(ctx, node["t_start"], "time", f"{field}.t_start")
        t1 = _quantity(ctx, node["t_end"], "time", f"{field}.t_end")
        if not t1 > t0:
            raise ctx.err(f"t_end ({t1} s) must be after t_start ({t0} s)", f"{field}.t_end",
                          "give the end of the speed ramp after its start")
        return SpeedRampLaw(_quantity(ctx, node["speed_start"], "angular_velocity",
                                      f"{field}.speed_start"),
                            _quantity(ctx, node["speed_end"], "angular_velocity",
                                      f"{field}.speed_end"), t0, t1, start)
    if law == "function":
        _check_keys(ctx, node, ("law", "function"), ("args",), field, "function law")
        target = str(node["function"])
        mod, _, name = target.partition(":")
        if not mod.startswith("machdyn.") or not name:
            raise ctx.err(f"function '{target}' must be 'machdyn.<module>:<name>'",
                          f"{field}.function", "name a function of the machdyn package")
        try:
            getattr(importlib.import_module(mod), name)
        except (ImportError, AttributeError) as exc:
            raise ctx.err(f"cannot import '{target}' ({exc})", f"{field}.function",
                          "check the module path and the function name") from None
        args = {}
        for key, val in (node.get("args") or {}).items():
            if isinstance(val, dict) and ("value" in val or "ref" in val):
                args[key] = _quantity(ctx, val, None, f"{field}.args.{key}")
            else:
                args[key] = val
        return FunctionLaw(target, args)
    if law == "recorded":
        _check_keys(ctx, node, ("law", "file", "channel"), ("periodic",), field, "recorded law")
        from machdyn.io import load_recording
        p = (ctx.path.parent / str(node["file"])).resolve()
        rec = load_recording(p)
        name = str(node["channel"])
        if name not in rec.channels:
            raise ctx.err(f"no channel '{name}' in {p}", f"{field}.channel",
                          f"use one of {', '.join(rec.channels)}")
        ch = rec.channels[name]
        if value_dim is not None and ch.unit != si_unit(value_dim):
            raise ctx.err(f"channel '{name}' is in {ch.unit}, expected {value_dim} "
                          f"({si_unit(value_dim)})", f"{field}.channel",
                          "use a displacement (or force) channel of the right dimension")
        from machdyn.models.laws import RecordedLaw
        return RecordedLaw(np.asarray(rec.time_s, float) - float(rec.time_s[0]),
                           np.asarray(ch.data, float), bool(node.get("periodic", False)),
                           channel=name, file=str(p), unit=ch.unit)
    raise ctx.err(f"unknown law '{law}'", f"{field}.law", f"use one of {', '.join(laws)}")


def _load_values(ctx, doc):
    vals = doc.get("values")
    if vals is None:
        return []
    files = vals if isinstance(vals, list) else [vals]
    tables = []
    for i, rel in enumerate(files):
        p = (ctx.path.parent / str(rel)).resolve()
        if not p.exists():
            raise ctx.err(f"values file '{rel}' does not exist (resolved: {p})", f"values[{i}]",
                          "give the path of a params table file relative to the model file")
        tab = load_table(p)
        tables.append(tab)
        for sym in tab:
            ctx.values[sym] = tab[sym]
            try:
                ctx.value_units[sym] = tab.unit_si(sym)
            except MachdynInputError:
                pass
    return tables


def _derive(ctx, doc, tables):
    target = doc.get("derive")
    if target is None:
        return
    mod, _, name = str(target).partition(":")
    if not mod.startswith("machdyn.") or not name:
        raise ctx.err(f"derive '{target}' must be 'machdyn.<module>:<name>'", "derive",
                      "name a function of the machdyn package")
    try:
        fn = getattr(importlib.import_module(mod), name)
    except (ImportError, AttributeError) as exc:
        raise ctx.err(f"cannot import '{target}' ({exc})", "derive",
                      "check the module path and the function name") from None
    derived = fn(*tables)
    for sym, val in dict(derived).items():
        ctx.values[sym] = val
        ctx.value_units.pop(sym, None)


def _coordinate_kind(model_parts, cid):
    dofs, inputs, couplings = model_parts
    for group in (dofs, inputs, couplings):
        for it in group:
            if it.id == cid:
                return it.kind
    return None


def _element(ctx, node, i, parts, all_ids):
    f = f"elements[{i}]"
    if not isinstance(node, dict):
        raise ctx.err("an element must be a mapping", f, "see docs/model-format.md")
    typ = node.get("type")
    if typ not in _ELEMENT_KEYS:
        raise ctx.err(f"unknown element type '{typ}'", f"{f}.type",
                      f"use one of {', '.join(_ELEMENT_KEYS)}")
    required = ["id", "type"] + [k for k, req in ELEMENT_PARAMS[typ].items() if req]
    required.append("on" if typ == "external_force" else "between")
    optional = [k for k in _ELEMENT_COMMON + _ELEMENT_KEYS[typ] if k not in required]
    if typ == "gap_contact" and node.get("stiffness") is None and "clearance_total" in node:
        raise ctx.err(f"gap_contact '{node.get('id')}' has no stiffness (a gap without "
                      "stiffness transmits no force)", f"{f}.stiffness",
                      "add stiffness: {value: ..., unit: N/m} (the contact stiffness)")
    if "on" in optional:
        optional.remove("on")
    if typ == "external_force" and "between" in optional:
        optional.remove("between")
    _check_keys(ctx, node, required, optional, f, f"{typ} element")
    eid = str(node["id"])
    if typ == "external_force":
        a, b = GROUND, str(node["on"])
    else:
        btw = node["between"]
        if not (isinstance(btw, list) and len(btw) == 2):
            raise ctx.err("between must be a list of two coordinate ids [a, b]", f"{f}.between",
                          "write between: [<a>, <b>] (force reported on b, u = b - a)")
        a, b = str(btw[0]), str(btw[1])
    for end in (a, b):
        if end not in all_ids:
            raise ctx.err(f"element '{eid}' refers to unknown coordinate '{end}'", f"{f}.between",
                          f"use one of: {', '.join(sorted(all_ids))}")
    kind = _coordinate_kind(parts, b) or _coordinate_kind(parts, a) or "translational"
    p: dict = {}
    if typ in ("spring_damper", "gap_contact"):
        p["stiffness"] = _quantity(ctx, node["stiffness"], _STIFF_DIM[kind], f"{f}.stiffness",
                                   allow_table=True)
        if node.get("damping") is not None:
            p["damping"] = _quantity(ctx, node["damping"], _DAMP_DIM[kind], f"{f}.damping")
        if node.get("damping_q") is not None:
            p["damping_q"] = _quantity(ctx, node["damping_q"], "time_constant", f"{f}.damping_q")
    if typ == "spring_damper":
        for key, dim in (("offset", _POS_DIM[kind]), ("preload", _FORCE_DIM[kind])):
            if node.get(key) is not None:
                p[key] = _quantity(ctx, node[key], dim, f"{f}.{key}")
        if node.get("implicit_damping") is not None:
            if not isinstance(node["implicit_damping"], bool):
                raise ctx.err(f"implicit_damping must be true or false, got "
                              f"{node['implicit_damping']!r}", f"{f}.implicit_damping",
                              "write implicit_damping: true (damper taken with the central "
                              "velocity in the FD step)")
            if node["implicit_damping"]:
                p["implicit_damping"] = True
    if typ == "gap_contact":
        if ("side" in node) == ("clearance_total" in node):
            raise ctx.err("give clearance_total (two-sided gap) or side (+ clearance: "
                          "one-sided contact)", f"{f}.clearance_total",
                          "clearance_total: g (contact at u = +-g/2), or side: positive|negative "
                          "with clearance: the free gap on that side")
        if "side" in node:
            if node["side"] not in ("positive", "negative"):
                raise ctx.err(f"side must be positive or negative, got {node['side']!r}",
                              f"{f}.side", "side: positive closes for u = b - a > clearance, "
                                           "negative for u < -clearance")
            p["side"] = 1.0 if node["side"] == "positive" else -1.0
            p["clearance"] = _quantity(ctx, node["clearance"], _POS_DIM[kind],
                                       f"{f}.clearance") if "clearance" in node else 0.0
        else:
            if "clearance" in node:
                raise ctx.err("clearance belongs to a one-sided contact", f"{f}.clearance",
                              "add side: positive|negative, or use clearance_total")
            p["clearance_total"] = _quantity(ctx, node["clearance_total"], _POS_DIM[kind],
                                             f"{f}.clearance_total")
        if "compressive_only" in node:
            if not isinstance(node["compressive_only"], bool):
                raise ctx.err(f"compressive_only must be true or false, got "
                              f"{node['compressive_only']!r}", f"{f}.compressive_only",
                              "write compressive_only: true (the contact cannot pull) or false")
            p["compressive_only"] = bool(node["compressive_only"])
        if node.get("tension_limit") is not None:
            if p.get("compressive_only"):
                raise ctx.err("compressive_only and tension_limit exclude each other",
                              f"{f}.tension_limit", "compressive_only: true is tension_limit 0; "
                              "give one of them")
            p["tension_limit"] = _quantity(ctx, node["tension_limit"], _FORCE_DIM[kind],
                                           f"{f}.tension_limit")
            if not p["tension_limit"] >= 0.0:
                raise ctx.err(f"tension_limit must be >= 0, got {p['tension_limit']!r}",
                              f"{f}.tension_limit", "the largest pull of the contact, N (>= 0)")
        hz = node.get("hertz")
        if hz is not None:
            fh = f"{f}.hertz"
            law = hz.get("law") if isinstance(hz, dict) else None
            if law in ("point", "power"):
                opt = ("reduction_ratio",) + (("exponent",) if law == "power" else ())
                req = ("law", "force", "deflection") + (("exponent",) if law == "power" else ())
                _check_keys(ctx, hz, req, tuple(k for k in opt if k not in req), fh,
                            f"hertz {law} law")
                force = _quantity(ctx, hz["force"], "force", f"{fh}.force")
                defl = _quantity(ctx, hz["deflection"], "length", f"{fh}.deflection")
                expo = 1.5 if law == "point" else _quantity(ctx, hz["exponent"], "dimensionless",
                                                            f"{fh}.exponent")
                ratio = _quantity(ctx, hz.get("reduction_ratio", 1.0), "dimensionless",
                                  f"{fh}.reduction_ratio")
                if force <= 0 or defl <= 0 or expo < 1 or ratio <= 0:
                    raise ctx.err("force, deflection, reduction_ratio must be > 0 and exponent "
                                  ">= 1", fh, "give one point (F, d) of the curve F = K d^n")
                # physical pair (F', d') -> reduced coordinates x = z i: F = F'/i, d = d' i
                p["hertz"] = MappingProxyType({"law": law, "exponent": expo,
                                               "coefficient": (force / ratio) /
                                               (defl * ratio) ** expo})
            elif law == "table":
                _check_keys(ctx, hz, ("law", "force", "stiffness"), (), fh, "hertz table law")
                force = _array(ctx, hz["force"], "force", f"{fh}.force")
                kh = _array(ctx, hz["stiffness"], "stiffness", f"{fh}.stiffness")
                if force.shape != kh.shape or force[0] != 0 or np.any(np.diff(force) <= 0) \
                        or np.any(kh <= 0):
                    raise ctx.err("force must start at 0 and increase; stiffness > 0, one per "
                                  "force", fh, "tabulate k_h(F) from F = 0")
                p["hertz"] = MappingProxyType({"law": "table", "force": force, "stiffness": kh})
            else:
                raise ctx.err(f"unknown hertz law {law!r}", f"{fh}.law", "use point, power or table")
        sq = node.get("squeeze_film")
        if sq is not None:
            fs = f"{f}.squeeze_film"
            _check_keys(ctx, sq, ("viscosity", "length", "diameter", "min_film_thickness"),
                        ("film_scale", "damping_scale", "reduction_ratio"), fs, "squeeze_film")
            if "reduction_ratio" in sq and ("film_scale" in sq or "damping_scale" in sq):
                raise ctx.err("give reduction_ratio or film_scale/damping_scale, not both", fs,
                              "reduction_ratio: i sets film_scale = i, damping_scale = 1/i^2")
            sqp = {"viscosity": _quantity(ctx, sq["viscosity"], "dynamic_viscosity",
                                          f"{fs}.viscosity"),
                   "length": _quantity(ctx, sq["length"], "length", f"{fs}.length"),
                   "diameter": _quantity(ctx, sq["diameter"], "length", f"{fs}.diameter"),
                   "min_film_thickness": _quantity(ctx, sq["min_film_thickness"], "length",
                                                   f"{fs}.min_film_thickness"),
                   "film_scale": _quantity(ctx, sq.get("film_scale", 1.0), "dimensionless",
                                           f"{fs}.film_scale"),
                   "damping_scale": _quantity(ctx, sq.get("damping_scale", 1.0),
                                              "dimensionless", f"{fs}.damping_scale")}
            if "reduction_ratio" in sq:
                ratio = _quantity(ctx, sq["reduction_ratio"], "dimensionless",
                                  f"{fs}.reduction_ratio")
                if ratio <= 0:
                    raise ctx.err("reduction_ratio must be > 0", f"{fs}.reduction_ratio",
                                  "give i = R2/R1")
                # Eq. (2): h' = h / i, c = c' / i^2
                sqp["film_scale"] = ratio
                sqp["damping_scale"] = 1.0 / ratio ** 2
            if sqp["min_film_thickness"] <= 0:
                raise ctx.err("min_film_thickness must be > 0 (keeps c finite)",
                              f"{fs}.min_film_thickness", "give e.g. {value: 1, unit: um}")
            p["squeeze_film"] = MappingProxyType(sqp)
    if typ == "coulomb_friction":
        p["mu"] = _quantity(ctx, node["mu"], "dimensionless", f"{f}.mu")
        if node.get("seal_force") is not None:
            p["seal_force"] = _quantity(ctx, node["seal_force"], "force", f"{f}.seal_force")
        if node.get("normal_force") is not None:
            p["normal_force"] = _quantity(ctx, node["normal_force"], "force",
                                          f"{f}.normal_force", allow_table=True)
        if node.get("normal_from") is not None:
            p["normal_from"] = str(node["normal_from"])
        if node.get("normal_ratio") is not None:
            p["normal_ratio"] = _quantity(ctx, node["normal_ratio"], "dimensionless",
                                          f"{f}.normal_ratio", allow_table=True)
        if node.get("stribeck") is not None:
            p["stribeck"] = _stribeck_params(ctx, node["stribeck"], f"{f}.stribeck")
    if typ == "external_force":
        p["law"] = _law(ctx, node["law"], _FORCE_DIM[kind], f"{f}.law")
    if typ == "impact":
        _impact_params(ctx, node, f, kind, p)
    if typ == "belt":
        _belt_params(ctx, node, f, parts, a, b, p)
    if typ == "nonlinear_spring":
        _nonlinear_spring_params(ctx, node, f, kind, p)
    return Element(eid, typ, a, b, MappingProxyType(p))


def _damping_params(ctx, node, f, damp_dim, p):
    if node.get("damping") is not None:
        p["damping"] = _quantity(ctx, node["damping"], damp_dim, f"{f}.damping")
    if node.get("damping_q") is not None:
        p["damping_q"] = _quantity(ctx, node["damping_q"], "time_constant", f"{f}.damping_q")


def _length_unit_m(ctx, unit, field):
    """The length unit (in m) of a stiffness unit ``force/length`` (``N/mm`` -> 1e-3)."""
    den = str(unit).split("/")[-1]
    return to_si(1.0, den, dimension="length", file=ctx.path, field=field)


def _impact_params(ctx, node, f, kind, p):
    side = node["side"]
    if side not in ("positive", "negative"):
        raise ctx.err(f"side must be positive or negative, got {side!r}", f"{f}.side",
                      "side: positive closes when u = b - a exceeds the clearance, negative "
                      "when u < -clearance")
    p["side"] = 1.0 if side == "positive" else -1.0
    expo = _quantity(ctx, node["exponent"], "dimensionless", f"{f}.exponent") \
        if node.get("exponent") is not None else 1.0
    p["exponent"] = expo
    k = _quantity(ctx, node["stiffness"], _STIFF_DIM[kind], f"{f}.stiffness",
                  allow_table=True)
    if expo != 1.0:
        # ADAMS convention: a stiffness "N/mm" with e != 1 is N/mm^e (k_SI = v F / L^e)
        sn = node["stiffness"]
        unit = None
        if isinstance(sn, dict) and "unit" in sn:
            unit = sn["unit"]
        elif isinstance(sn, dict) and isinstance(sn.get("table"), dict):
            unit = (sn["table"].get("y") or {}).get("unit")
        scale = _length_unit_m(ctx, unit, f"{f}.stiffness") ** (1.0 - expo) if unit else 1.0
        k = PositionTable(k.x, k.y * scale, k.over, k.periodic) \
            if isinstance(k, PositionTable) else k * scale
    p["stiffness"] = k
    pos = _POS_DIM[kind]
    for key, dim in (("clearance", pos), ("penetration_depth", pos),
                     ("stability_force", _FORCE_DIM[kind])):
        if node.get(key) is not None:
            p[key] = _quantity(ctx, node[key], dim, f"{f}.{key}")
    _damping_params(ctx, node, f, _DAMP_DIM[kind], p)


def _belt_params(ctx, node, f, parts, a, b, p):
    for end, name in ((a, "a"), (b, "b")):
        if _coordinate_kind(parts, end) != "rotational":
            raise ctx.err(f"a belt joins two rotational coordinates; '{end}' ({name}) is "
                          f"{_coordinate_kind(parts, end) or 'the ground'}", f"{f}.between",
                          "write between: [<pulley a angle>, <pulley b angle>]")
    for key, dim in (("radius_a", "length"), ("radius_b", "length"),
                     ("span_stiffness", "stiffness"), ("preload", "force"),
                     ("offset", "length")):
        if node.get(key) is not None:
            p[key] = _quantity(ctx, node[key], dim, f"{f}.{key}")
    _damping_params(ctx, node, f, "damping", p)


def _nonlinear_spring_params(ctx, node, f, kind, p):
    pos = _POS_DIM[kind]
    co = node.get("coefficients")
    if co is not None:
        fc = f"{f}.coefficients"
        _check_keys(ctx, co, ("values", "force_unit", "length_unit"), (), fc, "coefficients")
        vals = co["values"]
        if not isinstance(vals, list) or not 1 <= len(vals) <= 3 or \
                not all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in vals):
            raise ctx.err("values must be a list of 1 to 3 numbers [k1, k2, k3]",
                          f"{fc}.values", "write values: [k1, k2, k3]")
        fu = to_si(1.0, str(co["force_unit"]), dimension=_FORCE_DIM[kind], file=ctx.path,
                   field=f"{fc}.force_unit")
        lu = to_si(1.0, str(co["length_unit"]), dimension=pos, file=ctx.path,
                   field=f"{fc}.length_unit")
        ks = [float(v) * fu / lu ** (n + 1) for n, v in enumerate(vals)]
        p["coefficients"] = tuple(ks + [0.0] * (3 - len(ks)))
    fd = node.get("force_deflection")
    if fd is not None:
        ff = f"{f}.force_deflection"
        _check_keys(ctx, fd, ("deflection", "force"), (), ff, "force_deflection")
        d = _array(ctx, fd["deflection"], pos, f"{ff}.deflection")
        force = _array(ctx, fd["force"], _FORCE_DIM[kind], f"{ff}.force")
        if d.shape != force.shape or d.size < 2 or np.any(np.diff(d) <= 0):
            raise ctx.err("deflection must increase strictly, one force per deflection",
                          f"{ff}.deflection", "tabulate f(d) over increasing d")
        p["force_deflection"] = (d, force)
    for key in ("offset", "stability_deflection"):
        if node.get(key) is not None:
            p[key] = _quantity(ctx, node[key], pos, f"{f}.{key}")
    _damping_params(ctx, node, f, _DAMP_DIM[kind], p)


#: dimension of a coupling ratio T = dy/dx: (kind of y, kind of x) -> dimension
_RATIO_DIM = {("translational", "translational"): "dimensionless",
              ("rotational", "rotational"): "dimensionless",
              ("translational", "rotational"): "length_per_angle",
              ("rotational", "translational"): "angle_per_length"}


def _coupling_term(ctx, node, field, kind, masters, cid):
    """One term ``{master, ratio, reference}`` of a coupling -> :class:`CouplingTerm`."""
    master = node.get("master") if isinstance(node, dict) else None
    if master not in masters:
        raise ctx.err(f"coupling '{cid}' refers to unknown dof '{master}' (nor an input)",
                      f"{field}.master", f"use one of the dofs or inputs: "
                                         f"{', '.join(sorted(masters)) or 'none'}")
    master = str(master)
    mkind = masters[master]
    dim = _RATIO_DIM[(kind, mkind)]
    rnode = node["ratio"]
    ratio = _quantity(ctx, rnode, dim, f"{field}.ratio", allow_table=True)
    if isinstance(ratio, PositionTable):
        if ratio.over != master:
            raise ctx.err(f"ratio table must be over the master '{master}'",
                          f"{field}.ratio.over", f"write over: {master}")
        rx, ry, periodic = ratio.x, ratio.y, ratio.periodic
    else:
        rx, ry, periodic = np.array([0.0, 1.0]), np.array([ratio, ratio]), False
    ref = _quantity(ctx, node["reference"], _POS_DIM[mkind], f"{field}.reference") \
        if "reference" in node else 0.0
    return CouplingTerm(master, rx, ry, ref, periodic)


def _coupling(ctx, d, i, dofs, inputs):
    """A coupling: the single-master form (master, ratio, reference) or ``terms:``."""
    f = f"couplings[{i}]"
    masters = {x.id: x.kind for x in list(dofs) + list(inputs)}
    if isinstance(d, dict) and "terms" in d:
        _check_keys(ctx, d, ("id", "terms"), ("kind", "offset", "description", "notes"), f,
                    "coupling")
        nodes = d["terms"]
        if not isinstance(nodes, list) or not nodes:
            raise ctx.err("terms must be a non-empty list", f"{f}.terms",
                          "write terms: [{master: <dof or input>, ratio: ...}, ...]")
        if len(nodes) > MAX_COUPLING_TERMS:
            raise ctx.err(f"{len(nodes)} terms, at most {MAX_COUPLING_TERMS} are supported",
                          f"{f}.terms", "combine terms over the same master")
        for j, t in enumerate(nodes):
            _check_keys(ctx, t, ("master", "ratio"), ("reference", "description", "notes"),
                        f"{f}.terms[{j}]", "coupling term")
    else:
        _check_keys(ctx, d, ("id", "master", "ratio"), ("kind", "offset", "reference",
                                                        "description", "notes"), f, "coupling")
        nodes = None
    kind = d.get("kind", "translational")
    if kind not in _KINDS:
        raise ctx.err(f"unknown coupling kind {kind!r}", f"{f}.kind",
                      "use translational or rotational")
    if nodes is None:
        terms = [_coupling_term(ctx, d, f, kind, masters, d["id"])]
    else:
        terms = [_coupling_term(ctx, t, f"{f}.terms[{j}]", kind, masters, d["id"])
                 for j, t in enumerate(nodes)]
    offset = _quantity(ctx, d["offset"], _POS_DIM[kind], f"{f}.offset") \
        if "offset" in d else 0.0
    t0 = terms[0]
    return Coupling(str(d["id"]), t0.master, t0.ratio_x, t0.ratio, offset, t0.reference, kind,
                    t0.periodic, tuple(terms[1:]))


def load_model(path) -> Model:
    """Load and validate a model file.

    Parameters
    ----------
    path : str or Path
        A YAML model file (format: docs/model-format.md).

    Returns
    -------
    Model

    Raises
    ------
    MachdynInputError
        Unknown key, missing value, unknown unit, negative mass, a gap without stiffness,
        a coupling or element referring to an unknown coordinate, ... (file, key and fix
        are named in the message).
    """
    path = Path(path)
    ctx = _Ctx(path)
    doc = load_yaml(path)
    _check_keys(ctx, doc, _TOP_REQUIRED, _TOP_OPTIONAL, "", "model file")
    tables = _load_values(ctx, doc)
    _derive(ctx, doc, tables)
    dofs = []
    for i, d in enumerate(doc["dofs"] or []):
        f = f"dofs[{i}]"
        kind = d.get("kind", "translational") if isinstance(d, dict) else None
        if kind not in _KINDS:
            raise ctx.err(f"unknown dof kind {kind!r}", f"{f}.kind", "use translational or "
                          "rotational")
        mk = _MASS_KEY[kind]
        _check_keys(ctx, d, ("id", mk), ("kind", "position", "velocity", "description",
                                         "notes"), f, f"{kind} dof")
        mass = _quantity(ctx, d[mk], mk, f"{f}.{mk}")
        if mass <= 0:
            raise ctx.err(f"{mk} of dof '{d['id']}' must be > 0, got {mass}", f"{f}.{mk}",
                          f"give a positive {mk}")
        pos = _quantity(ctx, d["position"], _POS_DIM[kind], f"{f}.position") \
            if "position" in d else 0.0
        vel = _quantity(ctx, d["velocity"], _VEL_DIM[kind], f"{f}.velocity") \
            if "velocity" in d else 0.0
        dofs.append(Dof(str(d["id"]), kind, mass, pos, vel))
    inputs = []
    for i, d in enumerate(doc.get("inputs") or []):
        f = f"inputs[{i}]"
        _check_keys(ctx, d, ("id", "motion"), ("kind", "description", "notes"), f, "input")
        kind = d.get("kind", "translational")
        if kind not in _KINDS:
            raise ctx.err(f"unknown input kind {kind!r}", f"{f}.kind",
                          "use translational or rotational")
        inputs.append(Input(str(d["id"]), kind, _law(ctx, d["motion"], _POS_DIM[kind],
                                                     f"{f}.motion")))
    couplings = [_coupling(ctx, d, i, dofs, inputs)
                 for i, d in enumerate(doc.get("couplings") or [])]
    parts = (dofs, inputs, couplings)
    all_ids = {x.id for grp in parts for x in grp} | {GROUND}
    elements = [_element(ctx, e, i, parts, all_ids)
                for i, e in enumerate(doc.get("elements") or [])]
    model = Model(str(doc["model"]), tuple(dofs), tuple(inputs), tuple(couplings),
                  tuple(elements), path, str(doc.get("description", "")))
    model.validate()
    return model
