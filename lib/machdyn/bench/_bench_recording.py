"""Write virtual-bench output as a machdyn recording (CSV + JSON sidecar), labelled synthetic.

Bench and real recordings share one loader (:func:`machdyn.io.load_recording`); what
tells them apart is the sidecar: ``"synthetic": true`` and a ``source`` that says
"machdyn virtual test bench (synthetic) - not a measurement", with the seed and the
SHA-256 of the bench parameter file in the notes.
"""
from __future__ import annotations

import math
from collections.abc import Mapping
from pathlib import Path

from machdyn.errors import MachdynInputError
from machdyn.io import Recording, write_recording

__all__ = ["write_bench_recording", "BENCH_SOURCE"]

#: The sidecar ``source`` of every bench recording.
BENCH_SOURCE = "machdyn virtual test bench (synthetic) \u2014 not a measurement"

_TACH_NAME = "tach"


def write_bench_recording(path, channels: Mapping[str, tuple], fs_hz: float, *, tach=None,
                          speed_rpm: float | None = None, notes: str = "", seed: int,
                          params_sha256: str, start_time_s: float = 0.0) -> Path:
    """Write bench channels as a synthetic CSV + JSON-sidecar recording.

    Parameters
    ----------
    path : str or Path
        Target ``.csv`` file; the sidecar goes to ``<stem>.json``. Both written atomically.
    channels : mapping of str to tuple
        Channel name -> ``(samples, quantity, unit, dof)``: samples (1-D, in ``unit``),
        quantity (``"acceleration"``...), unit (``"m/s^2"``, ``"g"``...), model dof the
        channel corresponds to (str or None).
    fs_hz : float
        Recording rate, Hz.
    tach : array_like, optional
        Once-per-revolution tach, V (from :func:`machdyn.bench.tach_signal`); written as
        channel ``"tach"`` with role ``tach``.
    speed_rpm : float, optional
        Nominal constant cam speed, rpm (stored as rev/s).
    notes : str
        Free text appended to the provenance notes (model, case, backlash...).
    seed : int
        The seed the bench run used (noise, cam-profile errors).
    params_sha256 : str
        ``ParamTable.sha256`` of the bench parameter file (64 hex digits).
    start_time_s : float
        Time of the first sample, s.

    Returns
    -------
    Path
        The CSV path.

    Raises
    ------
    MachdynInputError
        Bad channel tuple, a channel named ``tach`` together with ``tach=``, bad hash or
        seed, or anything :func:`machdyn.io.write_recording` rejects.
    """
    if int(seed) != seed:
        raise MachdynInputError(f"seed must be an integer, got {seed!r}", field="seed",
                                fix="pass the integer seed of the bench run")
    sha = str(params_sha256)
    if len(sha) != 64 or any(c not in "0123456789abcdef" for c in sha.lower()):
        raise MachdynInputError(f"params_sha256 is not a 64-digit hex SHA-256: {sha!r}",
                                field="params_sha256",
                                fix="pass load_bench_params().sha256")
    if not channels:
        raise MachdynInputError("no channels", field="channels",
                                fix="give {name: (samples, quantity, unit, dof)}")
    data, quantities, units, dofs, roles = {}, {}, {}, {}, {}
    for name, spec in channels.items():
        if not isinstance(spec, tuple) or len(spec) != 4:
            raise MachdynInputError(f"channel '{name}' must be a tuple (samples, quantity, "
                                    "unit, dof)", field=f"channels.{name}",
                                    fix="e.g. (acc, 'acceleration', 'm/s^2', 'y3')")
        data[name], quantities[name], units[name], dofs[name] = spec
    if tach is not None:
        if _TACH_NAME in data:
            raise MachdynInputError(f"a channel is already named '{_TACH_NAME}'",
                                    field=f"channels.{_TACH_NAME}",
                                    fix="pass the tach only through tach=")
        data[_TACH_NAME] = tach
        quantities[_TACH_NAME], units[_TACH_NAME], roles[_TACH_NAME] = "voltage", "V", "tach"
    speed_hz = None
    if speed_rpm is not None:
        rpm = float(speed_rpm)
        if not math.isfinite(rpm) or rpm <= 0:
            raise MachdynInputError(f"speed_rpm must be > 0, got {speed_rpm!r}",
                                    field="speed_rpm", fix="give the cam speed in rpm")
        speed_hz = rpm / 60.0
    provenance = (f"SYNTHETIC DATA - machdyn virtual test bench, not a measurement. "
                  f"seed={int(seed)}; bench params sha256={sha.lower()}.")
    if notes:
        provenance += " " + str(notes)
    rec = Recording.from_arrays(
        float(fs_hz), data, quantities=quantities, synthetic=True, source=BENCH_SOURCE,
        units=units, dofs=dofs, roles=roles, speed_hz=speed_hz,
        tach_channel=_TACH_NAME if tach is not None else None, notes=provenance,
        start_time_s=start_time_s)
    return write_recording(path, rec)
