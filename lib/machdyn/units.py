"""Explicit unit table: convert a value given in a named unit to SI.

machdyn keeps every number in SI internally. Files (params tables, model files,
recording sidecars) may state values in the units the papers use (``mm``, ``MN/m``,
``N*s/mm``, ``deg/s``, ``g``); :func:`to_si` converts them once, at the edge, and
refuses anything it does not know.

The table is deliberately small and explicit: every accepted spelling is listed in
``_TABLE`` with its SI factor and dimension. All conversions are pure factors (no
offsets: there is no temperature here).

Conventions (decisions, documented in ``docs/params-format.md``):

* ``rpm`` is an **angular velocity**: ``1 rpm = 2*pi/60 rad/s``. A revolution rate in
  rev/s (what a recording's ``speed_hz`` holds) is obtained with
  :func:`to_rev_per_s`, which accepts angular velocities (``rpm``, ``rad/s``,
  ``deg/s``, ``rev/s``) and frequencies (``Hz``). ``Hz`` is a *frequency*, not an
  angular velocity: ``to_si(1, "Hz", dimension="angular_velocity")`` is an error, so
  a shaft speed in Hz is never silently taken as rad/s.
* ``g`` is **standard gravity**, an acceleration (9.80665 m/s^2, exact by definition),
  because accelerometer channels are stated in g. Grams are spelled ``gram``.
* ``time_constant`` (the proportionality constant q in ``c = q*k``) is its own
  dimension name but accepts the time units (``s``, ``ms``...); its SI unit is ``s``.
* Spellings: ``*`` or a space or ``·`` between factors (``N*m``, ``N m``, ``N·m``),
  ``^2`` or ``2`` or ``²`` for powers (``m/s^2``, ``m/s2``, ``m/s²``), ``um``/``µm``/
  ``μm`` for micrometres. Prefixes are case sensitive (``MN`` is not ``mN``).
"""
from __future__ import annotations

import difflib
import math
from numbers import Real

import numpy as np

from machdyn.errors import MachdynInputError

__all__ = ["to_si", "to_rev_per_s", "dimension_of", "si_unit", "accepted_units",
           "dimensions", "STANDARD_GRAVITY"]

STANDARD_GRAVITY = 9.80665  # m/s^2, exact (CGPM 1901)
_INCH = 0.0254  # m, exact (international inch, 1959)
_LBF = 0.45359237 * STANDARD_GRAVITY  # N, exact: avoirdupois pound x g_n = 4.4482216152605
_PI = math.pi

# dimension -> SI unit string
_SI = {
    "dimensionless": "1",
    "length": "m",
    "area": "m^2",
    "mass": "kg",
    "density": "kg/m^3",
    "time": "s",
    "time_constant": "s",
    "frequency": "Hz",
    "angle": "rad",
    "angular_velocity": "rad/s",
    "angular_acceleration": "rad/s^2",
    "velocity": "m/s",
    "acceleration": "m/s^2",
    "force": "N",
    "torque": "N*m",
    "stiffness": "N/m",
    "rotational_stiffness": "N*m/rad",
    "length_per_angle": "m/rad",
    "angle_per_length": "rad/m",
    "damping": "N*s/m",
    "rotational_damping": "N*m*s/rad",
    "inertia": "kg*m^2",
    "pressure": "Pa",
    "dynamic_viscosity": "Pa*s",
    "voltage": "V",
}

# dimensions that accept the units of another dimension (same physical kind)
_ALIAS_OF = {"time_constant": "time"}

# canonical unit -> (SI factor, dimension); aliases below map other spellings here
_TABLE: dict[str, tuple[float, str]] = {
    # dimensionless
    "1": (1.0, "dimensionless"),
    "-": (1.0, "dimensionless"),
    "": (1.0, "dimensionless"),
    "%": (0.01, "dimensionless"),
    # length
    "m": (1.0, "length"),
    "cm": (1e-2, "length"),
    "mm": (1e-3, "length"),
    "um": (1e-6, "length"),
    "in": (_INCH, "length"),
    "mil": (1e-3 * _INCH, "length"),
    # area
    "m^2": (1.0, "area"),
    "mm^2": (1e-6, "area"),
    # mass
    "kg": (1.0, "mass"),
    "gram": (1e-3, "mass"),
    # density
    "kg/m^3": (1.0, "density"),
    # time
    "s": (1.0, "time"),
    "ms": (1e-3, "time"),
    "us": (1e-6, "time"),
    "min": (60.0, "time"),
    # frequency
    "Hz": (1.0, "frequency"),
    "kHz": (1e3, "frequency"),
    "1/s": (1.0, "frequency"),
    # angle
    "rad": (1.0, "angle"),
    "mrad": (1e-3, "angle"),
    "deg": (_PI / 180.0, "angle"),
    "rev": (2.0 * _PI, "angle"),
    # angular velocity
    "rad/s": (1.0, "angular_velocity"),
    "deg/s": (_PI / 180.0, "angular_velocity"),
    "rpm": (2.0 * _PI / 60.0, "angular_velocity"),
    "rev/s": (2.0 * _PI, "angular_velocity"),
    # angular acceleration
    "rad/s^2": (1.0, "angular_acceleration"),
    "deg/s^2": (_PI / 180.0, "angular_acceleration"),
    # velocity
    "m/s": (1.0, "velocity"),
    "mm/s": (1e-3, "velocity"),
    "um/s": (1e-6, "velocity"),
    "in/s": (_INCH, "velocity"),
    # acceleration
    "m/s^2": (1.0, "acceleration"),
    "mm/s^2": (1e-3, "acceleration"),
    "in/s^2": (_INCH, "acceleration"),
    "g": (STANDARD_GRAVITY, "acceleration"),
    # force
    "N": (1.0, "force"),
    "kN": (1e3, "force"),
    "MN": (1e6, "force"),
    "lbf": (_LBF, "force"),
    "kip": (1e3 * _LBF, "force"),
    # torque
    "N*m": (1.0, "torque"),
    "kN*m": (1e3, "torque"),
    "N*mm": (1e-3, "torque"),
    "lbf*in": (_LBF * _INCH, "torque"),
    # stiffness
    "N/m": (1.0, "stiffness"),
    "kN/m": (1e3, "stiffness"),
    "MN/m": (1e6, "stiffness"),
    "GN/m": (1e9, "stiffness"),
    "N/mm": (1e3, "stiffness"),
    "kN/mm": (1e6, "stiffness"),
    "N/um": (1e6, "stiffness"),
    "lbf/in": (_LBF / _INCH, "stiffness"),
    # rotational stiffness
    "N*m/rad": (1.0, "rotational_stiffness"),
    "kN*m/rad": (1e3, "rotational_stiffness"),
    "N*mm/rad": (1e-3, "rotational_stiffness"),
    "N*m/deg": (180.0 / _PI, "rotational_stiffness"),
    # transmission ratio of a cam / rack (lift per disc angle) and its inverse
    "m/rad": (1.0, "length_per_angle"),
    "mm/rad": (1e-3, "length_per_angle"),
    "mm/deg": (1e-3 * 180.0 / _PI, "length_per_angle"),
    "um/deg": (1e-6 * 180.0 / _PI, "length_per_angle"),
    "rad/m": (1.0, "angle_per_length"),
    "rad/mm": (1e3, "angle_per_length"),
    "deg/mm": (1e3 * _PI / 180.0, "angle_per_length"),
    # damping
    "N*s/m": (1.0, "damping"),
    "kN*s/m": (1e3, "damping"),
    "N*s/mm": (1e3, "damping"),
    "kg/s": (1.0, "damping"),
    # rotational damping
    "N*m*s/rad": (1.0, "rotational_damping"),
    "N*mm*s/rad": (1e-3, "rotational_damping"),
    # inertia
    "kg*m^2": (1.0, "inertia"),
    "kg*mm^2": (1e-6, "inertia"),
    "gram*cm^2": (1e-7, "inertia"),
    # pressure / elastic modulus
    "Pa": (1.0, "pressure"),
    "kPa": (1e3, "pressure"),
    "MPa": (1e6, "pressure"),
    "GPa": (1e9, "pressure"),
    "N/mm^2": (1e6, "pressure"),
    "N/m^2": (1.0, "pressure"),
    "bar": (1e5, "pressure"),
    "psi": (_LBF / _INCH**2, "pressure"),
    # dynamic viscosity
    "Pa*s": (1.0, "dynamic_viscosity"),
    "mPa*s": (1e-3, "dynamic_viscosity"),
    "cP": (1e-3, "dynamic_viscosity"),
    # voltage
    "V": (1.0, "voltage"),
    "mV": (1e-3, "voltage"),
}

# explicit extra spellings -> canonical (beyond the mechanical rules in _normalise)
_EXPLICIT_ALIASES = {
    "Nm": "N*m", "kNm": "kN*m", "Nmm": "N*mm",
    "Nm/rad": "N*m/rad", "kNm/rad": "kN*m/rad", "Nmm/rad": "N*mm/rad",
    "Nms/rad": "N*m*s/rad", "N*m*s": "N*m*s/rad", "Nms": "N*m*s/rad",
    "Ns/m": "N*s/m", "Ns/mm": "N*s/mm", "kNs/m": "kN*s/m",
    "kgm^2": "kg*m^2", "kgmm^2": "kg*mm^2",
    "Pas": "Pa*s", "mPas": "mPa*s",
    "r/min": "rpm", "rev/min": "rpm", "RPM": "rpm",
    "s^-1": "1/s", "hz": "Hz", "khz": "kHz",
    "lb-in": "lbf*in", "in-lbf": "lbf*in", "lbf-in": "lbf*in",
    "degree": "deg", "degrees": "deg", "°": "deg", "°/s": "deg/s",
    "rps": "rev/s", "inch": "in",
}


def _normalise(unit: str) -> str:
    """Mechanical normalisation: micro signs, middle dots, spaces, superscripts."""
    u = unit.strip()
    u = u.replace("µ", "u").replace("μ", "u")  # micro sign U+00B5 and greek mu U+03BC
    u = u.replace("·", "*").replace("⋅", "*").replace("²", "^2").replace("³", "^3")
    u = "*".join(u.split())  # runs of whitespace between factors -> '*'
    u = u.replace("**", "^")
    return u


def _strip_caret(u: str) -> str:
    return u.replace("^", "")


def _build_lookup() -> dict[str, str]:
    lookup: dict[str, str] = {}
    for canon in _TABLE:
        for spelling in (canon, _strip_caret(canon)):
            lookup.setdefault(spelling, canon)
    for alias, canon in _EXPLICIT_ALIASES.items():
        n = _normalise(alias)
        lookup.setdefault(n, canon)
        lookup.setdefault(_strip_caret(n), canon)
    return lookup


_LOOKUP = _build_lookup()


def _canonical(unit: str) -> str | None:
    if not isinstance(unit, str):
        return None
    n = _normalise(unit)
    if n in _LOOKUP:
        return _LOOKUP[n]
    return _LOOKUP.get(_strip_caret(n))


def _base_dimension(dimension: str) -> str:
    return _ALIAS_OF.get(dimension, dimension)


def dimensions() -> list[str]:
    """All dimension names known to the unit table.

    Returns
    -------
    list of str
        Sorted dimension names (``"length"``, ``"stiffness"``, ...).
    """
    return sorted(_SI)


def accepted_units(dimension: str | None = None) -> list[str]:
    """Canonical unit strings accepted for a dimension (or all of them).

    Parameters
    ----------
    dimension : str, optional
        A dimension name from :func:`dimensions`. ``None`` lists every unit.

    Returns
    -------
    list of str
        Canonical spellings, in table order (SI unit first for each dimension).
        Equivalent spellings (``m/s2``, ``N m``, ``µm``) are accepted too, see the
        module docstring.

    Raises
    ------
    MachdynInputError
        Unknown dimension name.
    """
    if dimension is None:
        return [u for u in _TABLE if u != ""]
    if dimension not in _SI:
        raise MachdynInputError(f"unknown dimension '{dimension}'", field="dimension",
                                fix=f"use one of {', '.join(dimensions())}")
    base = _base_dimension(dimension)
    return [u for u, (_, d) in _TABLE.items() if d == base and u != ""]


def dimension_of(unit: str) -> str:
    """Dimension name of a unit string.

    Parameters
    ----------
    unit : str
        Any accepted spelling, e.g. ``"MN/m"`` or ``"m/s2"``.

    Returns
    -------
    str
        The dimension, e.g. ``"stiffness"``. Time units return ``"time"`` (they also
        serve the ``"time_constant"`` dimension).

    Raises
    ------
    MachdynInputError
        Unknown unit.
    """
    canon = _canonical(unit)
    if canon is None:
        raise _unknown_unit_error(unit, None, None, None)
    return _TABLE[canon][1]


def si_unit(dimension: str) -> str:
    """SI unit string of a dimension (``"stiffness"`` -> ``"N/m"``).

    Parameters
    ----------
    dimension : str
        A dimension name from :func:`dimensions`.

    Returns
    -------
    str
        The SI unit in canonical spelling.

    Raises
    ------
    MachdynInputError
        Unknown dimension name.
    """
    if dimension not in _SI:
        raise MachdynInputError(f"unknown dimension '{dimension}'", field="dimension",
                                fix=f"use one of {', '.join(dimensions())}")
    return _SI[dimension]


def _unknown_unit_error(unit, dimension, file, field) -> MachdynInputError:
    pool = accepted_units(dimension) if dimension in _SI else accepted_units()
    hint = ""
    if isinstance(unit, str):
        n = _normalise(unit)
        ci = [c for c in _TABLE if c and c.lower() == n.lower()]
        close = ci or difflib.get_close_matches(n, pool, n=3, cutoff=0.6)
        if close:
            hint = f" (did you mean {', '.join(repr(c) for c in close)}? prefixes are case sensitive)"
    scope = f"{dimension} units" if dimension in _SI else "units"
    return MachdynInputError(
        f"unknown unit {unit!r}{hint}", file=file, field=field,
        fix=f"use one of the accepted {scope}: {', '.join(pool)}")


def _as_finite_array(value, file, field) -> np.ndarray:
    """Numbers only (no strings, no booleans), all finite; float64 array."""
    if isinstance(value, (str, bytes, bool, np.bool_)) or value is None:
        raise MachdynInputError(
            f"value {value!r} is not a number", file=file, field=field,
            fix="give a finite number (in YAML write 5.0e6 or 5e6, unquoted, with the unit "
                "in the 'unit' field)")
    if isinstance(value, Real):
        arr = np.asarray(float(value))
    else:
        try:
            raw = np.asarray(value)
        except (TypeError, ValueError):
            raw = np.asarray([None])
        if raw.dtype.kind not in "iuf" or raw.size == 0:
            raise MachdynInputError(
                f"value {value!r} is not a number or an array of numbers", file=file,
                field=field, fix="give finite numbers (no strings, booleans or empty lists)")
        arr = raw.astype(float)
    bad = ~np.isfinite(arr)
    if bad.any():
        where = "" if arr.ndim == 0 else f" at index {tuple(int(i) for i in np.argwhere(bad)[0])}"
        raise MachdynInputError(f"value is not finite (NaN or inf){where}", file=file,
                                field=field, fix="give a finite number")
    return arr


def to_si(value, unit: str, *, dimension: str | None = None,
          file=None, field: str | None = None):
    """Convert a value in ``unit`` to SI.

    Parameters
    ----------
    value : float, int, sequence or numpy.ndarray
        The number(s) in ``unit``. Must be finite.
    unit : str
        Unit string, any accepted spelling (see :func:`accepted_units` and the module
        docstring), e.g. ``"mm"``, ``"MN/m"``, ``"N*s/mm"``, ``"rpm"``, ``"g"``.
    dimension : str, optional
        Expected dimension (``"stiffness"``...). If given, a unit of another dimension is
        an error; ``"time_constant"`` accepts time units.
    file : str or Path, optional
        Where the value came from, for the error message.
    field : str, optional
        Key/column name, for the error message.

    Returns
    -------
    float or numpy.ndarray
        The value in the SI unit of its dimension (:func:`si_unit`): a Python float for a
        scalar input, a float64 array of the same shape otherwise.

    Raises
    ------
    MachdynInputError
        Unknown unit (lists accepted units of the expected dimension, or all), unit of
        the wrong dimension, non-numeric value, NaN or infinite value.

    Examples
    --------
    >>> to_si(50.0, "MN/m", dimension="stiffness")
    50000000.0
    >>> to_si(1.0, "in")
    0.0254
    """
    if dimension is not None and dimension not in _SI:
        raise MachdynInputError(f"unknown dimension '{dimension}'", file=file, field=field,
                                fix=f"use one of {', '.join(dimensions())}")
    canon = _canonical(unit)
    if canon is None:
        raise _unknown_unit_error(unit, dimension, file, field)
    factor, dim = _TABLE[canon]
    if dimension is not None and dim != _base_dimension(dimension):
        extra = ""
        if canon == "g" and dimension == "mass":
            extra = " ('g' is standard gravity here; write grams as 'gram')"
        if dim == "frequency" and dimension == "angular_velocity":
            extra = " (Hz is a frequency; write the speed in rpm or rad/s, or rev/s)"
        raise MachdynInputError(
            f"expected {dimension}, got {unit!r} ({dim}){extra}", file=file, field=field,
            fix=f"give the value in one of the {dimension} units: {', '.join(accepted_units(dimension))}")
    arr = _as_finite_array(value, file, field)
    out = arr * factor
    if arr.ndim == 0:
        return float(out)
    return out


def to_rev_per_s(value, unit: str, *, file=None, field: str | None = None):
    """Convert a rotational speed to revolutions per second.

    Parameters
    ----------
    value : float or array_like
        Speed in ``unit``.
    unit : str
        An angular-velocity unit (``rpm``, ``rad/s``, ``deg/s``, ``rev/s``) or a
        frequency unit (``Hz``, ``kHz``), the latter read as revolutions per second.
    file, field : optional
        For the error message.

    Returns
    -------
    float or numpy.ndarray
        Speed in rev/s (= Hz of the once-per-revolution component).

    Raises
    ------
    MachdynInputError
        Unit neither angular velocity nor frequency; non-finite value.
    """
    canon = _canonical(unit)
    if canon is not None and _TABLE[canon][1] == "frequency":
        return to_si(value, unit, dimension="frequency", file=file, field=field)
    if canon is None:
        raise _unknown_unit_error(unit, "angular_velocity", file, field)
    if _TABLE[canon][1] != "angular_velocity":
        raise MachdynInputError(
            f"expected a rotational speed, got {unit!r} ({_TABLE[canon][1]})", file=file,
            field=field, fix="give the speed in rpm, rad/s, deg/s, rev/s or Hz")
    return to_si(value, unit, dimension="angular_velocity", file=file, field=field) / (2.0 * _PI)
