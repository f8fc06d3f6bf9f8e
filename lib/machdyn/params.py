"""Paper-table parameter files, run files and a strict YAML loader.

A *table file* ``params/<paper>_<table>.yaml`` holds the numbers of one paper table,
keyed by the paper's symbols, each with its unit and a ``source`` note; see
``docs/params-format.md``. :func:`load_table` validates it and converts every value to
SI with :func:`machdyn.units.to_si`.

A *run file* ``params/runs/<notebook>.yaml`` holds the papermill parameters of one
notebook run; :func:`load_run_file` validates it.

:func:`load_yaml` is the one YAML reader of machdyn (model files and run files use it
too). It differs from ``yaml.safe_load`` on purpose:

* a duplicated mapping key is an error (PyYAML silently keeps the last one);
* ``5e6`` and ``1.5e-3`` are floats (YAML 1.2; PyYAML's YAML 1.1 reads them as strings);
* ints are YAML 1.2 (``017`` is 17, not octal; ``1:30`` is a string, not 90);
* only ``true``/``false`` (any case) are booleans; ``yes``/``no``/``on``/``off`` stay
  strings (so a symbol called ``on`` cannot turn into ``True``);
* every error names the file and the line.
"""
from __future__ import annotations

import difflib
import hashlib
import re
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Iterator, NamedTuple

import numpy as np
import yaml

from machdyn.errors import MachdynInputError
from machdyn.units import dimension_of, si_unit, to_si

__all__ = ["load_yaml", "load_table", "load_run_file", "ParamTable", "Tabulated",
           "KNOWN_PAPERS"]

#: Paper ids a table file may name in ``paper:``.
KNOWN_PAPERS = ("dalpiaz1992", "rivola2002", "adams-gear", "machdyn")

_TABLE_KEYS_REQUIRED = ("table", "paper", "citation", "values")
_TABLE_KEYS_OPTIONAL = ("title", "notes")
_ENTRY_KEYS_REQUIRED = ("value", "unit", "source")
_ENTRY_KEYS_OPTIONAL = ("description", "symbol", "x_unit", "notes")
_RUN_KEYS_REQUIRED = ("notebook", "parameters")
_RUN_KEYS_OPTIONAL = ("description", "paper", "item")
_SYMBOL_RE = re.compile(r"^[A-Za-z][A-Za-z0-9_]*$")

# YAML 1.2 core-schema floats (exponent sign optional, dot optional if exponent given)
_FLOAT_RE = re.compile(r"""^(?:[-+]?(?:[0-9][0-9_]*)\.[0-9_]*(?:[eE][-+]?[0-9]+)?
    |[-+]?(?:[0-9][0-9_]*)(?:[eE][-+]?[0-9]+)
    |\.[0-9_]+(?:[eE][-+]?[0-9]+)?
    |[-+]?\.(?:inf|Inf|INF)
    |\.(?:nan|NaN|NAN))$""", re.X)
_BOOL_RE = re.compile(r"^(?:true|True|TRUE|false|False|FALSE)$")
# YAML 1.2 core ints (no YAML 1.1 base-60 "1:30" -> 90, no leading-zero octal)
_INT_RE = re.compile(r"^(?:[-+]?[0-9][0-9_]*|0o[0-7]+|0x[0-9a-fA-F]+)$")


class _StrictLoader(yaml.SafeLoader):
    """SafeLoader with YAML 1.2 floats/booleans and duplicate-key detection."""


# copy the resolver table so the global SafeLoader is left untouched
_StrictLoader.yaml_implicit_resolvers = {
    ch: [(tag, rx) for tag, rx in lst if tag not in ("tag:yaml.org,2002:float",
                                                    "tag:yaml.org,2002:bool",
                                                    "tag:yaml.org,2002:int")]
    for ch, lst in yaml.SafeLoader.yaml_implicit_resolvers.items()
}
_StrictLoader.add_implicit_resolver("tag:yaml.org,2002:float", _FLOAT_RE,
                                    list("-+0123456789."))
_StrictLoader.add_implicit_resolver("tag:yaml.org,2002:bool", _BOOL_RE, list("tTfF"))
_StrictLoader.add_implicit_resolver("tag:yaml.org,2002:int", _INT_RE, list("-+0123456789"))


def _construct_int(loader, node):
    text = loader.construct_scalar(node).replace("_", "")
    if text.startswith(("0o", "0x")):
        return int(text, 0)
    return int(text, 10)


_StrictLoader.add_constructor("tag:yaml.org,2002:int", _construct_int)


def _construct_mapping(loader: _StrictLoader, node: yaml.MappingNode, deep: bool = False):
    loader.flatten_mapping(node)
    seen: dict[Any, int] = {}
    for key_node, _ in node.value:
        key = loader.construct_object(key_node, deep=True)
        try:
            hash(key)
        except TypeError:
            raise yaml.constructor.ConstructorError(
                "while constructing a mapping", node.start_mark,
                "found an unhashable key", key_node.start_mark) from None
        line = key_node.start_mark.line + 1
        if key in seen:
            raise _DuplicateKey(key, seen[key], line)
        seen[key] = line
    return loader.construct_mapping(node, deep=deep)


class _DuplicateKey(Exception):
    def __init__(self, key, first_line, line):
        super().__init__(key)
        self.key, self.first_line, self.line = key, first_line, line


_StrictLoader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _construct_mapping)


def _read_bytes(path: Path, what: str) -> bytes:
    if not path.exists():
        raise MachdynInputError(f"{what} does not exist", file=path,
                                fix=f"check the path (resolved: {path.resolve()})")
    if path.is_dir():
        raise MachdynInputError(f"{what} is a directory, not a file", file=path,
                                fix="give the path of a .yaml file")
    return path.read_bytes()


def _parse_yaml(data: bytes, path: Path):
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise MachdynInputError(f"not UTF-8 text (byte {exc.start})", file=path,
                                fix="save the file as UTF-8") from None
    try:
        return yaml.load(text, Loader=_StrictLoader)  # noqa: S506 - strict safe loader
    except _DuplicateKey as exc:
        raise MachdynInputError(
            f"duplicate key '{exc.key}' at line {exc.line} (first defined at line "
            f"{exc.first_line}); YAML would silently keep only the last one",
            file=path, field=str(exc.key), fix="remove or rename one of the two entries") from None
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        line = f" at line {mark.line + 1}, column {mark.column + 1}" if mark else ""
        problem = exc.problem or exc.context or "syntax error"
        raise MachdynInputError(f"not valid YAML{line}: {problem}", file=path,
                                fix="fix the YAML syntax there (indentation, ':' after keys, "
                                    "quotes around text containing ': ' or '#')") from None
    except yaml.YAMLError as exc:
        raise MachdynInputError(f"not valid YAML: {exc}", file=path,
                                fix="fix the YAML syntax") from None


def load_yaml(path: str | Path) -> Any:
    """Read a YAML file strictly (duplicate keys rejected, YAML 1.2 numbers).

    Parameters
    ----------
    path : str or Path
        The file.

    Returns
    -------
    object
        The parsed document (usually a dict); ``None`` for an empty file.

    Raises
    ------
    MachdynInputError
        File missing, not UTF-8, YAML syntax error (with line and column), duplicate key
        (with both line numbers).
    """
    path = Path(path)
    return _parse_yaml(_read_bytes(path, "YAML file"), path)


class Tabulated(NamedTuple):
    """A tabulated function y(x) from a table file, both in SI.

    Attributes
    ----------
    x : numpy.ndarray
        Abscissa, strictly increasing, SI unit of the entry's ``x_unit``.
    y : numpy.ndarray
        Ordinate, SI unit of the entry's ``unit``.
    """

    x: np.ndarray
    y: np.ndarray


def _require_mapping(obj, path, field, what):
    if not isinstance(obj, dict):
        kind = type(obj).__name__ if obj is not None else "empty"
        raise MachdynInputError(f"{what} must be a mapping (key: value lines), got {kind}",
                                file=path, field=field,
                                fix=f"write {what} as a YAML mapping; see docs/params-format.md")


def _check_keys(obj: dict, required, optional, path, field_prefix, what):
    allowed = tuple(required) + tuple(optional)
    for key in obj:
        if key not in allowed:
            close = difflib.get_close_matches(str(key), allowed, n=1)
            hint = f"did you mean '{close[0]}'? " if close else ""
            raise MachdynInputError(
                f"unknown {what} key '{key}'", file=path,
                field=f"{field_prefix}{key}",
                fix=f"{hint}allowed keys: {', '.join(allowed)}")
    for key in required:
        if key not in obj:
            raise MachdynInputError(f"missing required {what} key '{key}'", file=path,
                                    field=f"{field_prefix}{key}",
                                    fix=f"add '{key}:' (required keys: {', '.join(required)})")


def _convert_entry(sym: str, entry: dict, path: Path, dimension: str | None):
    unit = entry["unit"]
    field = f"values.{sym}"
    if not isinstance(unit, str) and unit is not None:
        unit = str(unit)  # e.g. unit: 1
    if unit is None:
        unit = ""
    source = entry["source"]
    if not isinstance(source, str) or not source.strip():
        raise MachdynInputError("source must be a non-empty text", file=path,
                                field=f"{field}.source",
                                fix="say where the value comes from, e.g. \"Table 1, Dalpiaz & "
                                    "Maggiore 1992\" or \"reconstructed - <why>\"")
    value = entry["value"]
    if isinstance(value, dict):
        return _convert_tabulated(sym, entry, path, dimension), unit
    if "x_unit" in entry:
        raise MachdynInputError("x_unit is only for tabulated values ({x: [...], y: [...]})",
                                file=path, field=f"{field}.x_unit", fix="remove x_unit")
    if isinstance(value, list):
        if len(value) != 2:
            raise MachdynInputError(
                f"a list value is a range [low, high]; got {len(value)} items", file=path,
                field=f"{field}.value",
                fix="give one number, a range [low, high], or a table {x: [...], y: [...]}")
        lo, hi = (to_si(v, unit, dimension=dimension, file=path, field=f"{field}.value")
                  for v in value)
        if lo > hi:
            raise MachdynInputError(f"range low {value[0]} > high {value[1]}", file=path,
                                    field=f"{field}.value", fix="write the range as [low, high]")
        return (lo, hi), unit
    return to_si(value, unit, dimension=dimension, file=path, field=f"{field}.value"), unit


def _convert_tabulated(sym, entry, path, dimension):
    field = f"values.{sym}"
    value = entry["value"]
    _check_keys(value, ("x", "y"), (), path, f"{field}.value.", "table")
    if "x_unit" not in entry:
        raise MachdynInputError("a tabulated value needs x_unit (the unit of x)", file=path,
                                field=f"{field}.x_unit", fix="add x_unit: <unit of x>")
    x = to_si(value["x"], str(entry["x_unit"]), file=path, field=f"{field}.value.x")
    y = to_si(value["y"], str(entry["unit"]), dimension=dimension, file=path,
              field=f"{field}.value.y")
    x, y = np.atleast_1d(x), np.atleast_1d(y)
    if x.ndim != 1 or x.shape != y.shape or x.size < 2:
        raise MachdynInputError(
            f"x and y must be lists of the same length >= 2 (got {x.shape} and {y.shape})",
            file=path, field=f"{field}.value", fix="give one y per x")
    steps = np.diff(x)
    if (steps <= 0).any():
        i = int(np.argmax(steps <= 0)) + 1
        raise MachdynInputError(f"x is not strictly increasing at index {i}", file=path,
                                field=f"{field}.value.x", fix="sort x and remove repeats")
    x.setflags(write=False)
    y.setflags(write=False)
    return Tabulated(x, y)


@dataclass(frozen=True, eq=False)
class ParamTable(Mapping):
    """One paper table: a read-only mapping symbol -> value in SI.

    Values are Python floats, ``(low, high)`` tuples for ranges, or :class:`Tabulated`
    for tabulated functions.

    Attributes
    ----------
    table_id : str
        The ``table:`` id, e.g. ``"dalpiaz1992_table1"``.
    paper : str
        Paper id (one of :data:`KNOWN_PAPERS`).
    citation : str
        Full citation text.
    title : str or None
        Table caption.
    path : Path
        The file read.
    sha256 : str
        Hex SHA-256 of the file bytes (for report provenance).
    """

    table_id: str
    paper: str
    citation: str
    title: str | None
    path: Path
    sha256: str
    _values: dict
    _units: dict
    _entries: dict

    def __getitem__(self, sym: str):
        try:
            return self._values[sym]
        except KeyError:
            close = difflib.get_close_matches(str(sym), list(self._values), n=1)
            hint = f" (did you mean '{close[0]}'?)" if close else ""
            raise KeyError(f"{self.path}: no symbol '{sym}'{hint}; "
                           f"symbols: {', '.join(self._values)}") from None

    def __iter__(self) -> Iterator[str]:
        return iter(self._values)

    def __len__(self) -> int:
        return len(self._values)

    def source(self, sym: str) -> str:
        """Source note of ``sym`` (where the paper value comes from)."""
        self[sym]
        return self._entries[sym]["source"]

    def is_reconstructed(self, sym: str) -> bool:
        """True if the source note starts with ``reconstructed`` (value not printed in the paper)."""
        return self.source(sym).strip().lower().startswith("reconstructed")

    def unit_si(self, sym: str) -> str:
        """SI unit string of the value of ``sym`` (e.g. ``"N/m"``)."""
        self[sym]
        return si_unit(dimension_of(self._units[sym]))

    def unit_file(self, sym: str) -> str:
        """Unit string as written in the file (e.g. ``"MN/m"``)."""
        self[sym]
        return self._units[sym]

    def entry(self, sym: str) -> dict:
        """The raw entry of ``sym`` as written in the file (a copy)."""
        self[sym]
        return dict(self._entries[sym])

    def __repr__(self) -> str:
        return f"ParamTable({self.table_id!r}, {len(self)} values, path={str(self.path)!r})"


def load_table(path: str | Path, *, expected: Mapping[str, str] | set | frozenset | None = None
               ) -> ParamTable:
    """Load and validate a paper-table parameter file; values converted to SI.

    Parameters
    ----------
    path : str or Path
        A ``params/*.yaml`` table file (format: ``docs/params-format.md``).
    expected : dict or set, optional
        The symbols the caller needs. A dict maps symbol -> dimension name
        (``{"k3": "stiffness"}``) and also checks each unit's dimension; a set only
        checks the names. With ``expected`` given, a symbol in the file that is not
        expected, or an expected symbol missing from the file, is an error.

    Returns
    -------
    ParamTable
        Mapping symbol -> SI value (float, ``(low, high)`` tuple, or :class:`Tabulated`).

    Raises
    ------
    MachdynInputError
        File missing; not YAML (with line); duplicate key; unknown or missing top-level
        key; unknown ``paper``; entry missing ``value``/``unit``/``source``; unknown
        entry key; bad symbol name; unknown unit or wrong dimension; NaN/inf; symbol not
        in ``expected`` (closest name suggested) or expected symbol missing.
    """
    path = Path(path)
    data = _read_bytes(path, "parameter table file")
    doc = _parse_yaml(data, path)
    _require_mapping(doc, path, None, "a table file")
    _check_keys(doc, _TABLE_KEYS_REQUIRED, _TABLE_KEYS_OPTIONAL, path, "", "top-level")
    if doc["paper"] not in KNOWN_PAPERS:
        raise MachdynInputError(f"unknown paper id {doc['paper']!r}", file=path, field="paper",
                                fix=f"use one of {', '.join(KNOWN_PAPERS)} (or add the new "
                                    "paper to machdyn.params.KNOWN_PAPERS)")
    for key in ("table", "citation"):
        if not isinstance(doc[key], str) or not doc[key].strip():
            raise MachdynInputError(f"'{key}' must be a non-empty text", file=path, field=key,
                                    fix=f"write {key}: <text>")
    values = doc["values"]
    _require_mapping(values, path, "values", "'values'")
    if not values:
        raise MachdynInputError("'values' is empty", file=path, field="values",
                                fix="list at least one symbol")
    dims = dict(expected) if isinstance(expected, Mapping) else None
    names = set(expected) if expected is not None else None
    out, units, entries = {}, {}, {}
    for sym, entry in values.items():
        sym_s = str(sym)
        if not isinstance(sym, str) or not _SYMBOL_RE.match(sym):
            raise MachdynInputError(
                f"symbol {sym!r} is not a valid name", file=path, field=f"values.{sym_s}",
                fix="use letters, digits and '_' starting with a letter; write a prime as "
                    "'p' (m1' -> m1p) and Greek letters spelled out (delta1)")
        if names is not None and sym not in names:
            close = difflib.get_close_matches(sym, sorted(names), n=1)
            hint = f"did you mean '{close[0]}'? " if close else ""
            raise MachdynInputError(
                f"unexpected symbol '{sym}'", file=path, field=f"values.{sym}",
                fix=f"{hint}expected symbols: {', '.join(sorted(names))}")
        _require_mapping(entry, path, f"values.{sym}", f"entry '{sym}'")
        _check_keys(entry, _ENTRY_KEYS_REQUIRED, _ENTRY_KEYS_OPTIONAL, path,
                    f"values.{sym}.", "entry")
        dimension = dims.get(sym) if dims is not None else None
        out[sym], units[sym] = _convert_entry(sym, entry, path, dimension)
        entries[sym] = entry
    if names is not None:
        missing = sorted(names - set(out))
        if missing:
            raise MachdynInputError(
                f"missing symbol(s) {', '.join(missing)}", file=path, field=f"values.{missing[0]}",
                fix="add an entry {value, unit, source} for each (a value not printed in the "
                    "paper gets source \"reconstructed - <why>\")")
    return ParamTable(table_id=doc["table"], paper=doc["paper"], citation=doc["citation"],
                      title=doc.get("title"), path=path,
                      sha256=hashlib.sha256(data).hexdigest(),
                      _values=out, _units=units, _entries=entries)


def load_run_file(path: str | Path) -> dict:
    """Load and validate a run file ``params/runs/<notebook>.yaml``.

    Parameters
    ----------
    path : str or Path
        The run file. Its stem must equal the notebook's stem.

    Returns
    -------
    dict
        ``{"notebook": str, "description": str or None, "paper": str or None,
        "item": str or None, "parameters": dict}`` (``paper``/``item`` are the optional
        report labels the runner uses).

    Raises
    ------
    MachdynInputError
        File missing/not YAML/duplicate key; unknown top-level key; missing
        ``notebook`` or ``parameters``; ``notebook`` not a ``.ipynb`` name or not matching
        the file name; ``parameters`` not a mapping or with non-identifier names.
    """
    path = Path(path)
    doc = load_yaml(path)
    _require_mapping(doc, path, None, "a run file")
    _check_keys(doc, _RUN_KEYS_REQUIRED, _RUN_KEYS_OPTIONAL, path, "", "top-level")
    nb = doc["notebook"]
    if not isinstance(nb, str) or not nb.endswith(".ipynb"):
        raise MachdynInputError(f"notebook must be a .ipynb file name, got {nb!r}", file=path,
                                field="notebook", fix=f"write notebook: {path.stem}.ipynb")
    if Path(nb).stem != path.stem:
        raise MachdynInputError(
            f"notebook '{nb}' does not match the run file name '{path.name}'", file=path,
            field="notebook",
            fix=f"name the run file {Path(nb).stem}.yaml or set notebook: {path.stem}.ipynb")
    params = doc["parameters"]
    _require_mapping(params, path, "parameters", "'parameters'")
    for key in params:
        if not isinstance(key, str) or not key.isidentifier():
            raise MachdynInputError(f"parameter name {key!r} is not a Python identifier",
                                    file=path, field=f"parameters.{key}",
                                    fix="use a notebook variable name (letters, digits, '_')")
    desc = doc.get("description")
    if desc is not None and not isinstance(desc, str):
        raise MachdynInputError("description must be a text", file=path, field="description",
                                fix="write description: <one line>")
    return {"notebook": nb, "description": desc, "paper": doc.get("paper"),
            "item": doc.get("item"), "parameters": dict(params)}
