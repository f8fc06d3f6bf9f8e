"""Sweep run files: the parameter points, the function, the seed and the output table.

A sweep run file ``params/sweeps/<name>.yaml`` (read with :func:`machdyn.params.load_yaml`,
so YAML 1.2 numbers and duplicate-key detection)::

    sweep: adams_gear_table2_doe            # optional id (default: the file stem)
    description: 7 x 7 DOE over bushing K and C
    function: machdyn.studies.some_module:some_function   # or module.function
    seed: 20261216                          # root seed; each point gets its own (recorded)
    grid:                                   # full factorial (last key varies fastest) ...
      K: [1.0e+4, 1.0e+5]
      C: [1.0e+5, 1.0e+6]
    # points:                               # ... or an explicit list (same keys in each)
    #   - {K: 1.0e+4, C: 1.0e+5}
    constants: {t_end_s: 5.0}               # optional: passed to every call, not swept
    output: build/sweeps/adams_gear_table2_doe.csv   # optional (default build/sweeps/<id>.csv)

Each point is called as ``function(**point, **constants[, seed=<point seed>])``; ``seed``
is passed only when the function takes a ``seed`` parameter (or ``**kwargs``). The function
returns a mapping of scalar results. A run file is checked at load time, including that
the function imports and accepts every swept and constant parameter, so a sweep never
starts with a typo in it.
"""
from __future__ import annotations

import difflib
import functools
import hashlib
import importlib
import importlib.util
import inspect
import itertools
import json
import numbers
from dataclasses import dataclass, field
from pathlib import Path

from machdyn.errors import MachdynInputError

__all__ = ["SweepSpec", "load_sweep_file", "resolve_function", "code_digest", "RESERVED_COLUMNS"]

_REQUIRED = ("function", "seed")
_OPTIONAL = ("sweep", "description", "grid", "points", "constants", "output")
#: Columns machdyn adds to every row; a parameter or result may not use these names.
RESERVED_COLUMNS = ("point", "seed", "wall_time_s", "status", "error")
_SCALAR = (bool, numbers.Integral, numbers.Real, str)


def _is_scalar(value) -> bool:
    return isinstance(value, _SCALAR)


def _canonical(obj) -> str:
    """Canonical JSON text (sorted keys, floats as repr) for hashing."""
    return json.dumps(obj, sort_keys=True, separators=(",", ":"), default=repr)


@dataclass(frozen=True)
class SweepSpec:
    """A validated sweep.

    Attributes
    ----------
    sweep_id : str
        The sweep's id (``sweep:`` or the file stem).
    function : str
        Dotted path ``package.module:function`` (normalised to the ``:`` form).
    seed : int
        Root seed of the sweep (``seed:``).
    parameters : tuple of str
        Swept parameter names, in column order.
    points : tuple of dict
        Every point, parameter name -> value, in run order.
    constants : dict
        Values passed to every call.
    output : Path
        Results table (``.csv``), absolute.
    passes_seed : bool
        Whether the function takes ``seed``.
    signature : str
        The function's signature text (part of the fingerprint).
    code : str
        SHA-256 of the source of the function's top-level package (part of the
        fingerprint): results computed by other code are a different sweep.
    path : Path or None
        The run file read (``None`` for a spec built in code).
    description : str or None
    """

    sweep_id: str
    function: str
    seed: int
    parameters: tuple
    points: tuple
    constants: dict = field(default_factory=dict)
    output: Path = Path("sweep.csv")
    passes_seed: bool = False
    signature: str = ""
    code: str = ""
    path: Path | None = None
    description: str | None = None

    @property
    def fingerprint(self) -> str:
        """SHA-256 of what decides the results: function, signature, code, points, constants,
        seed."""
        return hashlib.sha256(_canonical(self.identity()).encode()).hexdigest()

    def identity(self) -> dict:
        """The parts the fingerprint hashes (stored beside the results table)."""
        return {"function": self.function, "signature": self.signature, "code": self.code,
                "seed": self.seed,
                "parameters": list(self.parameters), "points": [dict(p) for p in self.points],
                "constants": dict(self.constants)}

    def __len__(self) -> int:
        return len(self.points)


def code_digest(function_path: str) -> str:
    """SHA-256 over the Python source of the package that holds a sweep function.

    The function ``package.module:attr`` is looked up by its top-level ``package``; every
    ``*.py`` file under that package's folder (or the single module file) is hashed in
    sorted relative-path order, content only (no times). A sweep whose library changed is
    thus a different sweep: its old results are not resumed as if they were current.

    Parameters
    ----------
    function_path : str
        The resolved ``module:attr`` text of the function.

    Returns
    -------
    str
        Hex digest, or ``""`` when the package has no source files on disk.
    """
    top = function_path.split(":", 1)[0].split(".", 1)[0]
    return _package_digest(top)


@functools.lru_cache(maxsize=None)
def _package_digest(top: str) -> str:
    spec = importlib.util.find_spec(top)
    if spec is None or spec.origin is None:
        return ""
    origin = Path(spec.origin)
    if spec.submodule_search_locations:
        root = origin.parent
        files = sorted(root.rglob("*.py"))
    else:
        root, files = origin.parent, [origin]
    h = hashlib.sha256()
    for f in files:
        if "__pycache__" in f.parts:
            continue
        h.update(f.relative_to(root).as_posix().encode() + b"\0")
        h.update(f.read_bytes() + b"\0")
    return h.hexdigest()


def resolve_function(path_text: str, *, file=None, field_name: str = "function"):
    """Import ``package.module:attr`` (or ``package.module.attr``) and return the callable.

    Raises
    ------
    MachdynInputError
        Not a dotted path, module not importable, attribute missing or not callable.
    """
    if not isinstance(path_text, str) or not path_text.strip():
        raise MachdynInputError("function must be a dotted path text", file=file,
                                field=field_name,
                                fix="write function: package.module:function_name")
    text = path_text.strip()
    if ":" in text:
        module_name, _, attr = text.partition(":")
    else:
        module_name, _, attr = text.rpartition(".")
    if not module_name or not attr:
        raise MachdynInputError(f"'{text}' is not a dotted path to a function", file=file,
                                field=field_name,
                                fix="write function: package.module:function_name")
    try:
        module = importlib.import_module(module_name)
    except ImportError as exc:
        raise MachdynInputError(
            f"module '{module_name}' cannot be imported ({exc})", file=file, field=field_name,
            fix="check the spelling and that the module is on PYTHONPATH (machdyn's own "
                "modules: machdyn.studies...; a function of yours: put its folder on "
                "PYTHONPATH)") from None
    try:
        fn = getattr(module, attr)
    except AttributeError:
        names = [n for n in dir(module) if not n.startswith("_")]
        close = difflib.get_close_matches(attr, names, n=1)
        hint = f"did you mean '{close[0]}'? " if close else ""
        raise MachdynInputError(f"module '{module_name}' has no '{attr}'", file=file,
                                field=field_name,
                                fix=f"{hint}name a function defined in {module_name}") from None
    if not callable(fn):
        raise MachdynInputError(f"'{text}' is not callable", file=file, field=field_name,
                                fix="name a function (def ...) that takes the point's "
                                    "parameters and returns a dict of results")
    return fn, f"{module_name}:{attr}"


def _check_scalar_list(values, path, field_name):
    if not isinstance(values, list):
        raise MachdynInputError(
            f"a grid entry must be a list of values, got {type(values).__name__}", file=path,
            field=field_name, fix=f"write {field_name.split('.')[-1]}: [value, ...] "
                                   "(a single value also as a list, or move it to constants:)")
    if not values:
        raise MachdynInputError("empty list of values", file=path, field=field_name,
                                fix="give at least one value (or remove the parameter)")
    for i, v in enumerate(values):
        if not _is_scalar(v):
            raise MachdynInputError(f"value {i} is a {type(v).__name__}, not a number or "
                                    "text", file=path, field=f"{field_name}[{i}]",
                                    fix="list plain numbers or texts")
    if len({_canonical(v) for v in values}) != len(values):
        raise MachdynInputError("repeated value in the list", file=path, field=field_name,
                                fix="list each value once")


def _check_name(name, path, field_name, taken):
    if not isinstance(name, str) or not name.isidentifier():
        raise MachdynInputError(f"parameter name {name!r} is not a Python identifier",
                                file=path, field=field_name,
                                fix="use letters, digits and '_' (it becomes a keyword "
                                    "argument of the function and a table column)")
    if name in RESERVED_COLUMNS:
        raise MachdynInputError(f"parameter name '{name}' is reserved", file=path,
                                field=field_name,
                                fix=f"rename it (reserved: {', '.join(RESERVED_COLUMNS)})")
    if name in taken:
        raise MachdynInputError(f"parameter '{name}' is given twice (grid/points and "
                                "constants)", file=path, field=field_name,
                                fix="keep it in one place")


def _points_from_grid(grid, path):
    if not isinstance(grid, dict):
        raise MachdynInputError("grid must be a mapping parameter: [values]", file=path,
                                field="grid", fix="write grid:\\n  K: [1e3, 1e4]\\n  C: [1e5]")
    if not grid:
        raise MachdynInputError("grid is empty: no parameter to sweep", file=path,
                                field="grid", fix="give at least one parameter with a list "
                                                  "of values, e.g. grid: {K: [1e3, 1e4]}")
    names = list(grid)
    for name in names:
        _check_name(name, path, f"grid.{name}", ())
        _check_scalar_list(grid[name], path, f"grid.{name}")
    combos = itertools.product(*(grid[n] for n in names))
    return tuple(names), tuple(dict(zip(names, c)) for c in combos)


def _points_from_list(points, path):
    if not isinstance(points, list) or not points:
        raise MachdynInputError("points must be a non-empty list of mappings", file=path,
                                field="points", fix="write points:\\n  - {K: 1e3, C: 1e5}")
    names = None
    seen = set()
    out = []
    for i, p in enumerate(points):
        fname = f"points[{i}]"
        if not isinstance(p, dict) or not p:
            raise MachdynInputError("a point must be a non-empty mapping name: value",
                                    file=path, field=fname, fix="write - {K: 1e3, C: 1e5}")
        if names is None:
            names = list(p)
            for n in names:
                _check_name(n, path, f"{fname}.{n}", ())
        elif set(p) != set(names):
            raise MachdynInputError(
                f"point has parameters {sorted(p)}, the first point {sorted(names)}",
                file=path, field=fname, fix="give every point the same parameters")
        for n, v in p.items():
            if not _is_scalar(v):
                raise MachdynInputError(f"value is a {type(v).__name__}, not a number or text",
                                        file=path, field=f"{fname}.{n}",
                                        fix="give plain numbers or texts")
        key = _canonical({n: p[n] for n in names})
        if key in seen:
            raise MachdynInputError("duplicate point", file=path, field=fname,
                                    fix="list each point once")
        seen.add(key)
        out.append({n: p[n] for n in names})
    return tuple(names), tuple(out)


def _check_signature(fn, fn_path, names, constants, path):
    try:
        sig = inspect.signature(fn)
    except (TypeError, ValueError):  # pragma: no cover - builtins without a signature
        return False, ""
    params = sig.parameters
    var_kw = any(p.kind is inspect.Parameter.VAR_KEYWORD for p in params.values())
    accepted = {n for n, p in params.items()
                if p.kind in (inspect.Parameter.POSITIONAL_OR_KEYWORD,
                              inspect.Parameter.KEYWORD_ONLY)}
    given = list(names) + list(constants)
    if not var_kw:
        for n in given:
            if n not in accepted:
                where = "grid/points" if n in names else "constants"
                close = difflib.get_close_matches(n, sorted(accepted), n=1)
                hint = f"did you mean '{close[0]}'? " if close else ""
                raise MachdynInputError(
                    f"{fn_path}{sig} takes no parameter '{n}' (given in {where})", file=path,
                    field="function",
                    fix=f"{hint}rename the parameter or add it to the function")
    passes_seed = "seed" in accepted or var_kw
    for n, p in params.items():
        if p.kind in (inspect.Parameter.POSITIONAL_ONLY,) or (
                p.kind in (inspect.Parameter.POSITIONAL_OR_KEYWORD,
                           inspect.Parameter.KEYWORD_ONLY)
                and p.default is inspect.Parameter.empty and n not in given and n != "seed"):
            raise MachdynInputError(
                f"{fn_path}{sig}: required parameter '{n}' is neither swept nor a constant",
                file=path, field="function",
                fix=f"add '{n}' to grid/points or constants, or give it a default")
    return passes_seed, str(sig)


def load_sweep_file(path: str | Path, *, output: str | Path | None = None) -> SweepSpec:
    """Load and validate a sweep run file.

    Parameters
    ----------
    path : str or Path
        The run file (YAML, format in this module's docstring and docs/sweeps.md).
    output : str or Path, optional
        Override of the results table path (tests; the CLI uses the file's ``output``).

    Returns
    -------
    SweepSpec

    Raises
    ------
    MachdynInputError
        Not YAML; unknown or missing key; both or neither of ``grid``/``points``; empty
        grid or empty value list; non-scalar or repeated values; bad parameter names;
        function not importable or not accepting the parameters; bad seed or output.
    """
    from machdyn.params import load_yaml
    from machdyn.paths import resolve

    path = Path(path)
    doc = load_yaml(path)
    if not isinstance(doc, dict):
        raise MachdynInputError("a sweep run file must be a mapping (key: value lines)",
                                file=path, fix="see docs/sweeps.md for the format")
    allowed = _REQUIRED + _OPTIONAL
    for key in doc:
        if key not in allowed:
            close = difflib.get_close_matches(str(key), allowed, n=1)
            hint = f"did you mean '{close[0]}'? " if close else ""
            raise MachdynInputError(f"unknown key '{key}'", file=path, field=str(key),
                                    fix=f"{hint}allowed keys: {', '.join(allowed)}")
    for key in _REQUIRED:
        if key not in doc:
            raise MachdynInputError(f"missing required key '{key}'", file=path, field=key,
                                    fix=f"add '{key}:' (required: {', '.join(_REQUIRED)}, "
                                        "and one of grid/points)")
    if ("grid" in doc) == ("points" in doc):
        raise MachdynInputError("give exactly one of 'grid' (full factorial) and 'points' "
                                "(explicit list)", file=path, field="grid",
                                fix="keep one of the two keys")
    seed = doc["seed"]
    if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0:
        raise MachdynInputError(f"seed must be a non-negative integer, got {seed!r}",
                                file=path, field="seed", fix="write seed: 12345")
    constants = doc.get("constants") or {}
    if not isinstance(constants, dict):
        raise MachdynInputError("constants must be a mapping name: value", file=path,
                                field="constants", fix="write constants: {t_end_s: 5.0}")
    for name in constants:
        _check_name(name, path, f"constants.{name}", ())
    if "grid" in doc:
        names, points = _points_from_grid(doc["grid"], path)
        src = "grid"
    else:
        names, points = _points_from_list(doc["points"], path)
        src = "points"
    for n in names:
        if n in constants:
            _check_name(n, path, f"{src}.{n}", set(constants))
    fn, fn_path = resolve_function(doc["function"], file=path)
    passes_seed, signature = _check_signature(fn, fn_path, names, constants, path)
    sweep_id = doc.get("sweep", path.stem)
    if not isinstance(sweep_id, str) or not sweep_id.strip():
        raise MachdynInputError("sweep must be a non-empty id text", file=path, field="sweep",
                                fix=f"write sweep: {path.stem}")
    out = output if output is not None else doc.get("output",
                                                     f"build/sweeps/{sweep_id}.csv")
    if not isinstance(out, (str, Path)) or Path(out).suffix.lower() != ".csv":
        raise MachdynInputError(f"output must be a .csv path, got {out!r}", file=path,
                                field="output",
                                fix=f"write output: build/sweeps/{sweep_id}.csv (CSV is the "
                                    "one table format; it round-trips floats exactly)")
    desc = doc.get("description")
    if desc is not None and not isinstance(desc, str):
        raise MachdynInputError("description must be a text", file=path, field="description",
                                fix="write description: <one line>")
    return SweepSpec(sweep_id=sweep_id, function=fn_path, seed=seed, parameters=names,
                     points=points, constants=dict(constants), output=resolve(out),
                     passes_seed=passes_seed, signature=signature,
                     code=code_digest(fn_path), path=path, description=desc)
