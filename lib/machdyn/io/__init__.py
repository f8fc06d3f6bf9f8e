"""Input/output: recordings (CSV + JSON sidecar, npz, mat, wav) and atomic writes.

Public names: :func:`load_recording`, :func:`write_recording`, :class:`Recording`,
:class:`Channel` (from :mod:`machdyn.io.recordings`); atomic writes live in
:mod:`machdyn.io.atomic`.
"""
from .recordings import Channel, Recording, load_recording, write_recording

__all__ = ["Channel", "Recording", "load_recording", "write_recording"]
