"""Synthetic gear-train vibration of known line content (for labelling checks and demos).

The signal is a sum of cosines at the lines of :func:`machdyn.signal.gear_line_catalogue`:
mesh harmonics ``k GMF_i``, their first ``n_sidebands`` sidebands ``k GMF_i +- m f`` at the
two shaft rates of the stage (amplitude ``sideband_ratio**m`` times the carrier's, i.e. the
spectrum of a mild amplitude/phase modulation at each shaft rate), shaft-rate lines, and
white Gaussian noise. Every line's amplitude is exact, so a spectrum or a labeller run on it
has a known answer. It is SYNTHETIC: no dynamics, no transfer path.
"""
from __future__ import annotations

from typing import Mapping, NamedTuple, Sequence

import numpy as np

from machdyn.errors import MachdynInputError

from ._rotating import GearTrain

__all__ = ["SyntheticLine", "gear_train_vibration"]


def _shaft_names(n: int) -> list[str]:
    return ["f_in"] + [f"f_s{i}" for i in range(1, n - 1)] + ["f_out"]


class SyntheticLine(NamedTuple):
    """One injected line: frequency (Hz), amplitude (signal unit), catalogue label."""

    frequency_hz: float
    amplitude: float
    label: str


def gear_train_vibration(train: GearTrain, fs_hz: float, duration_s: float,
                         mesh_amplitudes: Sequence[Mapping[int, float]], *,
                         sideband_ratio: float = 0.0, n_sidebands: int = 1,
                         shaft_amplitudes: Mapping[str, float] | None = None,
                         noise_rms: float = 0.0, seed: int | None = None):
    """A synthetic vibration record of a gear train with exactly known lines.

    Parameters
    ----------
    train : GearTrain
        Shaft rates and mesh frequencies (:func:`machdyn.signal.gear_train`).
    fs_hz : float
        Sample rate, Hz.
    duration_s : float
        Record length, s.
    mesh_amplitudes : sequence of dict
        Per stage, ``{k: A}``: amplitude ``A`` (signal unit, e.g. mm/s) of the mesh harmonic
        ``k GMF``; harmonics not listed are absent.
    sideband_ratio : float
        Amplitude of the ``m``-th sideband ``k GMF +- m f`` over the carrier's, per shaft of
        the stage: ``sideband_ratio**m`` (0 = no sidebands).
    n_sidebands : int
        Sideband orders ``m = 1..n_sidebands`` on each side.
    shaft_amplitudes : dict, optional
        Shaft name (``"f_in"``, ``"f_s1"``, ... ``"f_out"``) -> amplitude of its rate line.
    noise_rms : float
        Standard deviation of the additive white Gaussian noise (signal unit).
    seed : int, optional
        Seed of the line phases (uniform on [0, 2 pi)) and of the noise.

    Returns
    -------
    t : ndarray
        Sample times, s.
    x : ndarray
        The record (signal unit).
    lines : list of SyntheticLine
        Every injected line: frequency (Hz), amplitude, catalogue label (``"GMF2×1"``,
        ``"GMF1×2+1×f_in"``, ``"f_out×1"``).

    Raises
    ------
    MachdynInputError
        One dict per stage is not given; a line at or above the Nyquist frequency; a
        negative amplitude or noise level.
    """
    fs, dur = float(fs_hz), float(duration_s)
    if not (fs > 0 and dur > 0):
        raise MachdynInputError(f"fs_hz={fs_hz}, duration_s={duration_s}", field="fs_hz",
                                fix="give a positive sample rate and duration")
    if len(mesh_amplitudes) != len(train.mesh_hz):
        raise MachdynInputError(
            f"{len(mesh_amplitudes)} mesh-amplitude dicts for {len(train.mesh_hz)} stages",
            field="mesh_amplitudes", fix="give one {harmonic: amplitude} dict per stage")
    if sideband_ratio < 0 or noise_rms < 0:
        raise MachdynInputError("sideband_ratio and noise_rms must be >= 0",
                                field="sideband_ratio", fix="use 0 for none")
    names = _shaft_names(len(train.shaft_hz))
    lines: list[SyntheticLine] = []
    for i, (gmf, amps) in enumerate(zip(train.mesh_hz, mesh_amplitudes)):
        fam = f"GMF{i + 1}"
        for k, a in sorted(amps.items()):
            k = int(k)
            lines.append(SyntheticLine(k * gmf, float(a), f"{fam}×{k}"))
            for nm in (names[i], names[i + 1]):
                fr = train.shaft_hz[names.index(nm)]
                for m in range(1, int(n_sidebands) + 1):
                    am = float(a) * float(sideband_ratio) ** m
                    if am > 0:
                        lines.append(SyntheticLine(k * gmf + m * fr, am, f"{fam}×{k}+{m}×{nm}"))
                        lines.append(SyntheticLine(k * gmf - m * fr, am, f"{fam}×{k}-{m}×{nm}"))
    for nm, a in (shaft_amplitudes or {}).items():
        if nm not in names:
            raise MachdynInputError(f"unknown shaft {nm!r}", field="shaft_amplitudes",
                                    fix=f"use one of {', '.join(names)}")
        lines.append(SyntheticLine(train.shaft_hz[names.index(nm)], float(a), f"{nm}×1"))
    for ln in lines:
        if ln.amplitude < 0:
            raise MachdynInputError(f"negative amplitude for {ln.label}", field="mesh_amplitudes",
                                    fix="amplitudes are magnitudes (>= 0)")
        if not 0 < ln.frequency_hz < fs / 2:
            raise MachdynInputError(
                f"line {ln.label} at {ln.frequency_hz:.6g} Hz is outside (0, fs/2 = {fs / 2:.6g}) Hz",
                field="fs_hz", fix="sample faster or drop the line")
    rng = np.random.default_rng(seed)
    phases = rng.uniform(0.0, 2 * np.pi, len(lines))
    t = np.arange(int(round(fs * dur))) / fs
    x = np.zeros_like(t)
    for ln, ph in zip(lines, phases):
        x += ln.amplitude * np.cos(2 * np.pi * ln.frequency_hz * t + ph)
    if noise_rms > 0:
        x += float(noise_rms) * rng.standard_normal(t.size)
    return t, x, lines
