"""Recorded drives of a model swapped for another recording's channel (``--validation``).

A model may take its excitation from a recording file through the model-file law
``recorded`` (``docs/model-format.md``): an ``external_force`` on a dof (the forward setup of
a shaker test: force in, displacement out) or a prescribed input. Such a drive is the
estimation record's; scoring on a *validation* record with the estimation record's drive
would compare the validation response with the response to the wrong excitation. So for
every recording the diagnosis predicts, each recorded law whose file is not that
recording is replaced by the recording's channel **of the same name** (same unit checked,
cubic spline from its first sample, as the loader does); a recording without that channel
is refused (``MachdynInputError`` naming the channel and the law's field). Nothing is
hard-wired: the swap follows the model's own ``channel:`` key.

The swapped laws join the drive laws of the sidecar (channels with role ``drive``), keyed by
the element or input id (ids are unique across a model), and are applied by
:func:`apply_drives`.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np

from machdyn.errors import MachdynInputError
from machdyn.models.laws import RecordedLaw

__all__ = ["recorded_drives", "swapped_recorded_drives", "apply_drives"]


def recorded_drives(model) -> list:
    """``[(kind, id, law)]`` of every recorded law of a model (kind ``"element"`` for an
    ``external_force``, ``"input"`` for a prescribed input)."""
    out = []
    for e in model.elements:
        law = e.params.get("law") if e.type == "external_force" else None
        if isinstance(law, RecordedLaw):
            out.append(("element", e.id, law))
    for i in model.inputs:
        if isinstance(i.law, RecordedLaw):
            out.append(("input", i.id, i.law))
    return out


def _same_file(law, recording) -> bool:
    path = getattr(recording, "path", None)
    if path is None or not law.file:
        return False
    try:
        return Path(law.file).resolve() == Path(path).resolve()
    except OSError:
        return False


def swapped_recorded_drives(model, recording, label=None) -> dict:
    """``{id: RecordedLaw}``: the model's recorded drives re-read from ``recording``.

    A law whose file *is* ``recording`` is left as it is (not in the result).

    Raises
    ------
    MachdynInputError
        The recording lacks the law's channel, or holds it in another unit.
    """
    out = {}
    for kind, ident, law in recorded_drives(model):
        if _same_file(law, recording):
            continue
        field = (f"elements.{ident}.law.channel" if kind == "element"
                 else f"inputs.{ident}.motion.channel")
        ch = recording.channels.get(law.channel)
        if ch is None:
            raise MachdynInputError(
                f"the model's recorded drive '{ident}' reads channel '{law.channel}' of "
                f"{law.file}; the recording {label or getattr(recording, 'path', '')} has no "
                f"such channel (channels: {', '.join(recording.channels)})",
                file=label or getattr(recording, "path", None), field=field,
                fix=f"record the drive as channel '{law.channel}' in every recording you pass "
                    "(estimation and validation), or rename the model's channel: key")
        old_unit = law.unit or None
        if old_unit is not None and ch.unit != old_unit:
            raise MachdynInputError(
                f"channel '{law.channel}' is in {ch.unit}, the model's drive in {old_unit}",
                file=label or getattr(recording, "path", None), field=field,
                fix="record the drive channel in the same quantity as the model's")
        t = np.asarray(recording.time_s, float) - float(recording.time_s[0])
        out[ident] = RecordedLaw(t, np.asarray(ch.data, float), law.periodic,
                                 channel=law.channel, unit=ch.unit,
                                 file=str(getattr(recording, "path", "") or ""))
    return out


def apply_drives(model, laws: dict):
    """The model with each drive law applied: an input id -> its motion law, an
    ``external_force`` id -> its force law."""
    from machdyn.diagnose.hypotheses.inputs import with_input_law
    inputs = {i.id for i in model.inputs}
    for ident, law in laws.items():
        if ident in inputs:
            model = with_input_law(model, ident, law)
        else:
            model = model.with_params(ident, law=law)
    return model
