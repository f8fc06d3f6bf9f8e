"""The one exception type for bad input, and helpers that build its message.

Every check at the edge of machdyn (a params file, a model file, a recording, a run
file, a time step) raises :class:`MachdynInputError`. Its message always names *where*
(file and field/column/key), *what* is wrong and *the fix*, so a user can act on it
without reading the code::

    params/dalpiaz1992_table1.yaml: field 'k3.unit': unknown unit 'MN/mm'.
    Fix: use one of N/m, kN/m, MN/m, N/mm.
"""
from __future__ import annotations

from pathlib import Path

__all__ = ["MachdynInputError"]


class MachdynInputError(ValueError):
    """Bad input caught at the edge of the library.

    Parameters
    ----------
    what : str
        What is wrong, e.g. ``"unknown unit 'MN/mm'"``.
    file : str or Path, optional
        The file the input came from (omit for in-memory input).
    field : str, optional
        Key, column or argument name, dotted for nesting (``"elements[3].stiffness"``).
    fix : str, optional
        What the user should do.

    Attributes
    ----------
    file, field, what, fix : str or None
        The parts, kept for programmatic inspection (tests assert them).
    """

    def __init__(self, what: str, *, file: str | Path | None = None,
                 field: str | None = None, fix: str | None = None):
        self.file = None if file is None else str(file)
        self.field = field
        self.what = what
        self.fix = fix
        super().__init__(self._compose())

    def _compose(self) -> str:
        where = []
        if self.file:
            where.append(self.file)
        if self.field:
            where.append(f"field '{self.field}'")
        head = ": ".join(where)
        msg = f"{head}: {self.what}" if head else self.what
        if self.fix:
            msg += f"\nFix: {self.fix}"
        return msg
