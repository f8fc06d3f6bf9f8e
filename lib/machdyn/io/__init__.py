"""Input/output: recordings (CSV + JSON sidecar, npz, mat, wav), converters, atomic writes.

Public names: :func:`load_recording`, :func:`write_recording`, :class:`Recording`,
:class:`Channel` (from :mod:`machdyn.io.recordings`); the real-data converters
:func:`convert_emps`, :func:`convert_brfd`, :func:`regenerate_real_data` (from
:mod:`machdyn.io.converters`); atomic writes live in :mod:`machdyn.io.atomic`.
"""
from .converters import (EMPS_REFERENCE_PARAMETERS, convert_brfd, convert_emps,
                         regenerate_real_data)
from .recordings import Channel, Recording, load_recording, write_recording

__all__ = ["Channel", "Recording", "load_recording", "write_recording",
           "EMPS_REFERENCE_PARAMETERS", "convert_brfd", "convert_emps",
           "regenerate_real_data"]
