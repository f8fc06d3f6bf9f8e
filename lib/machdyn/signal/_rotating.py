"""Gear and rolling-bearing spectrum helpers: shaft rates, mesh and defect frequencies, labelled peaks.

* Gear train: stage ``i`` with driver/driven tooth counts ``(z_i, z'_i)`` turns shaft ``i+1`` at
  ``f_{i+1} = f_i z_i / z'_i`` and meshes at ``GMF_i = z_i f_i`` (paper 3: 23/36 teeth at
  1500 rpm = 25 Hz -> output 15.97 Hz, GMF 575 Hz).
* Sidebands: amplitude/phase modulation by a shaft rate puts lines at ``n GMF +- m f_shaft``.
* Rolling bearing with ``N_b`` balls of diameter ``d``, pitch diameter ``D``, contact angle
  ``phi``, shaft rate ``f_r``, stationary outer race (Harris, *Rolling Bearing Analysis*;
  Randall, *Vibration-based Condition Monitoring*, Eq. 5.1-5.4)::

      FTF  = f_r/2 (1 - d/D cos phi)
      BPFO = N_b f_r/2 (1 - d/D cos phi)
      BPFI = N_b f_r/2 (1 + d/D cos phi)
      BSF  = D f_r/(2 d) (1 - (d/D cos phi)^2)

* Peaks: ``scipy.signal.find_peaks`` with a prominence of at least ``prominence_ratio`` times
  the local median floor (running median over ``floor_window_hz``); each peak is labelled with
  the nearest catalogue line within ``tolerance_hz``, else ``"unexplained"``.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

import numpy as np
from scipy import ndimage as _ndi
from scipy import signal as _sps

from ..errors import MachdynInputError

__all__ = [
    "GearTrain",
    "gear_train",
    "bearing_defect_frequencies",
    "SpectralLine",
    "harmonic_lines",
    "sideband_lines",
    "gear_line_catalogue",
    "bearing_line_catalogue",
    "fundamental_from_harmonics",
    "LabelledPeak",
    "find_labelled_peaks",
    "label_frequencies",
]


def _positive(value, field: str, fix: str) -> float:
    v = float(value)
    if not (np.isfinite(v) and v > 0):
        raise MachdynInputError(f"must be positive and finite, got {value}", field=field, fix=fix)
    return v


@dataclass(frozen=True)
class GearTrain:
    """Shaft rates and mesh frequencies of a gear train.

    Attributes
    ----------
    shaft_hz : tuple of float
        Rotation rate of each shaft, Hz, input first (``len = n_stages + 1``).
    mesh_hz : tuple of float
        Gear-mesh frequency of each stage ``GMF_i = z_i f_i``, Hz.
    teeth : tuple of (int, int)
        (driver, driven) tooth counts per stage.
    """

    shaft_hz: tuple
    mesh_hz: tuple
    teeth: tuple

    @property
    def ratio(self) -> float:
        """Overall speed ratio output/input, dimensionless."""
        return self.shaft_hz[-1] / self.shaft_hz[0]


def gear_train(input_shaft_hz: float, teeth: Sequence[tuple[int, int]]) -> GearTrain:
    """Shaft rates and gear-mesh frequencies from the input speed and tooth counts.

    Parameters
    ----------
    input_shaft_hz : float
        Input shaft rate, Hz (1500 rpm = 25 Hz).
    teeth : sequence of (int, int)
        Per stage, (driver teeth on the faster shaft, driven teeth on the next shaft).

    Returns
    -------
    GearTrain
        e.g. ``gear_train(25.0, [(23, 36)])``: shafts (25, 15.972) Hz, GMF 575 Hz.
    """
    f = _positive(input_shaft_hz, "input_shaft_hz", "give the input shaft rate in Hz (rpm / 60)")
    stages = list(teeth)
    if not stages:
        raise MachdynInputError("no gear stage given", field="teeth", fix="e.g. teeth=[(23, 36)]")
    shafts, meshes = [f], []
    for i, st in enumerate(stages):
        if len(st) != 2 or any(int(z) != z or z < 1 for z in st):
            raise MachdynInputError(f"stage {i}: tooth counts must be two positive integers, got {st}",
                                    field=f"teeth[{i}]", fix="give (driver, driven), e.g. (23, 36)")
        z1, z2 = int(st[0]), int(st[1])
        meshes.append(z1 * shafts[-1])
        shafts.append(shafts[-1] * z1 / z2)
    return GearTrain(tuple(shafts), tuple(meshes), tuple((int(a), int(b)) for a, b in stages))


def bearing_defect_frequencies(shaft_hz: float, n_balls: int, ball_diameter: float,
                               pitch_diameter: float, contact_angle_rad: float = 0.0) -> dict:
    """Rolling-bearing characteristic (defect) frequencies, stationary outer race.

    Parameters
    ----------
    shaft_hz : float
        Inner-race (shaft) rate ``f_r``, Hz.
    n_balls : int
        Number of rolling elements ``N_b``.
    ball_diameter, pitch_diameter : float
        Rolling-element diameter ``d`` and pitch diameter ``D``, same unit (only ``d/D`` enters).
    contact_angle_rad : float, optional
        Contact angle ``phi``, rad (default 0).

    Returns
    -------
    dict
        ``{"FTF", "BPFO", "BPFI", "BSF"}`` in Hz (formulas in the module docstring). For the
        SKF 6205-2RS (9 balls, 0.3126 in, 1.537 in, 0 rad) per unit shaft rate: 0.3983, 3.5848,
        5.4152, 2.357 (CWRU Bearing Data Center).
    """
    fr = _positive(shaft_hz, "shaft_hz", "give the shaft rate in Hz")
    if int(n_balls) != n_balls or n_balls < 1:
        raise MachdynInputError(f"number of balls must be a positive integer, got {n_balls}",
                                field="n_balls", fix="e.g. 9 for a 6205")
    d = _positive(ball_diameter, "ball_diameter", "give the ball diameter (same unit as pitch)")
    dp = _positive(pitch_diameter, "pitch_diameter", "give the pitch diameter (same unit as ball)")
    if d >= dp:
        raise MachdynInputError(f"ball diameter {d} must be smaller than pitch diameter {dp}",
                                field="ball_diameter", fix="check the units: both in the same unit")
    r = d / dp * np.cos(contact_angle_rad)
    return {
        "FTF": 0.5 * fr * (1 - r),
        "BPFO": 0.5 * n_balls * fr * (1 - r),
        "BPFI": 0.5 * n_balls * fr * (1 + r),
        "BSF": dp / (2 * d) * fr * (1 - r ** 2),
    }


@dataclass(frozen=True)
class SpectralLine:
    """One expected spectral line.

    Attributes
    ----------
    frequency_hz : float
        Line frequency, Hz.
    label : str
        e.g. ``"GMF1×2"``, ``"GMF1×1+1×f_out"``, ``"BPFO×1"``.
    family : str
        e.g. ``"GMF1"``, ``"BPFO"``.
    """

    frequency_hz: float
    label: str
    family: str


def harmonic_lines(name: str, fundamental_hz: float, n_harmonics: int) -> list[SpectralLine]:
    """Lines ``k f`` for ``k = 1..n_harmonics`` labelled ``"<name>×k"``.

    Parameters
    ----------
    name : str
        Family name (``"GMF1"``, ``"BPFO"``, ``"f_in"``).
    fundamental_hz : float
        Fundamental, Hz.
    n_harmonics : int
        Number of harmonics.

    Returns
    -------
    list of SpectralLine
    """
    f = _positive(fundamental_hz, "fundamental_hz", "give the fundamental in Hz")
    return [SpectralLine(k * f, f"{name}×{k}", name) for k in range(1, int(n_harmonics) + 1)]


def sideband_lines(name: str, carrier_hz: float, n_harmonics: int, modulations: dict,
                   n_sidebands: int) -> list[SpectralLine]:
    """Sidebands ``n carrier +- m f_mod`` (m = 1..n_sidebands) for each modulating rate.

    Parameters
    ----------
    name : str
        Carrier family name, e.g. ``"GMF1"``.
    carrier_hz : float
        Carrier fundamental, Hz.
    n_harmonics : int
        Carrier harmonics ``n = 1..n_harmonics``.
    modulations : dict
        ``{"f_in": 25.0, "f_out": 15.97}``: modulating rate names and values, Hz.
    n_sidebands : int
        Sideband orders on each side.

    Returns
    -------
    list of SpectralLine
        Labels ``"GMF1×n+m×f_out"`` / ``"GMF1×n-m×f_out"``; lines at <= 0 Hz dropped.
    """
    out = []
    for n in range(1, int(n_harmonics) + 1):
        for mod_name, fm in modulations.items():
            for m in range(1, int(n_sidebands) + 1):
                for sign, ch in ((1, "+"), (-1, "-")):
                    f = n * carrier_hz + sign * m * fm
                    if f > 0:
                        out.append(SpectralLine(f, f"{name}×{n}{ch}{m}×{mod_name}", name))
    return out


def gear_line_catalogue(train: GearTrain, *, n_harmonics: int = 3, n_sidebands: int = 2,
                        shaft_harmonics: int = 3) -> list[SpectralLine]:
    """All expected lines of a gear train: shaft harmonics, GMF harmonics and their sidebands.

    Shafts are named ``f_in``, ``f_s1``, ... ``f_out`` (a single stage has ``f_in``, ``f_out``);
    stage ``i`` mesh is ``GMF{i+1}``, modulated by the two shafts it connects.

    Parameters
    ----------
    train : GearTrain
        From ``gear_train``.
    n_harmonics, n_sidebands, shaft_harmonics : int, optional
        GMF harmonics, sideband orders, shaft-rate harmonics.

    Returns
    -------
    list of SpectralLine
    """
    n_sh = len(train.shaft_hz)
    names = ["f_in"] + [f"f_s{i}" for i in range(1, n_sh - 1)] + ["f_out"]
    lines = []
    for nm, f in zip(names, train.shaft_hz):
        lines += harmonic_lines(nm, f, shaft_harmonics)
    for i, g in enumerate(train.mesh_hz):
        gname = f"GMF{i + 1}"
        lines += harmonic_lines(gname, g, n_harmonics)
        mods = {names[i]: train.shaft_hz[i], names[i + 1]: train.shaft_hz[i + 1]}
        lines += sideband_lines(gname, g, n_harmonics, mods, n_sidebands)
    return lines


def bearing_line_catalogue(defects: dict, *, n_harmonics: int = 3) -> list[SpectralLine]:
    """Harmonics of the bearing defect frequencies (``bearing_defect_frequencies`` output).

    Parameters
    ----------
    defects : dict
        Name -> frequency, Hz.
    n_harmonics : int, optional
        Harmonics per defect frequency.

    Returns
    -------
    list of SpectralLine
    """
    lines = []
    for name, f in defects.items():
        lines += harmonic_lines(name, f, n_harmonics)
    return lines


def fundamental_from_harmonics(frequencies_hz, orders) -> float:
    """Least-squares fundamental of a harmonic series: ``f0 = sum(n f_n) / sum(n^2)``.

    Parameters
    ----------
    frequencies_hz : array_like
        Measured peak frequencies, Hz.
    orders : array_like of int
        Their harmonic orders ``n``.

    Returns
    -------
    float
        ``f0``, Hz (minimises ``sum (f_n - n f0)^2``).
    """
    f = np.asarray(frequencies_hz, dtype=float)
    n = np.asarray(orders, dtype=float)
    if f.shape != n.shape or f.size == 0:
        raise MachdynInputError("need one harmonic order per frequency", field="orders",
                                fix="e.g. frequencies [130.4, 259.7], orders [1, 2]")
    return float(np.sum(n * f) / np.sum(n * n))


@dataclass(frozen=True)
class LabelledPeak:
    """A spectral peak and its source.

    Attributes
    ----------
    frequency_hz : float
        Peak frequency, Hz.
    amplitude : float
        Spectrum value at the peak (spectrum unit).
    label : str
        Nearest catalogue line's label within tolerance, or ``"unexplained"``.
    offset_hz : float
        Peak frequency minus the line frequency, Hz (NaN if unexplained).
    alternatives : tuple of str
        Other catalogue lines also within tolerance (ambiguity), nearest first.
    """

    frequency_hz: float
    amplitude: float
    label: str
    offset_hz: float
    alternatives: tuple = ()


def label_frequencies(frequencies_hz, catalogue: Sequence[SpectralLine], tolerance_hz: float,
                      amplitudes=None) -> list[LabelledPeak]:
    """Label given peak frequencies with the nearest catalogue line within a tolerance.

    Parameters
    ----------
    frequencies_hz : array_like
        Peak frequencies, Hz.
    catalogue : sequence of SpectralLine
        Expected lines.
    tolerance_hz : float
        Largest accepted |peak - line|, Hz (at least the spectral resolution plus the speed
        uncertainty times the line order).
    amplitudes : array_like, optional
        Peak amplitudes to carry along.

    Returns
    -------
    list of LabelledPeak
    """
    tol = _positive(tolerance_hz, "tolerance_hz", "give the matching tolerance in Hz")
    f = np.atleast_1d(np.asarray(frequencies_hz, dtype=float))
    amps = np.full(f.shape, np.nan) if amplitudes is None else np.asarray(amplitudes, dtype=float)
    cat_f = np.array([ln.frequency_hz for ln in catalogue], dtype=float)
    out = []
    for fi, ai in zip(f, amps):
        if cat_f.size:
            d = np.abs(cat_f - fi)
            order = np.argsort(d, kind="stable")
            within = [j for j in order if d[j] <= tol]
        else:
            within = []
        if within:
            j = within[0]
            out.append(LabelledPeak(float(fi), float(ai), catalogue[j].label,
                                    float(fi - cat_f[j]),
                                    tuple(catalogue[k].label for k in within[1:])))
        else:
            out.append(LabelledPeak(float(fi), float(ai), "unexplained", float("nan")))
    return out


def find_labelled_peaks(frequency_hz, spectrum, catalogue: Sequence[SpectralLine], *,
                        tolerance_hz: float, prominence_ratio: float = 4.0,
                        floor_window_hz: float | None = None,
                        min_frequency_hz: float = 0.0) -> list[LabelledPeak]:
    """Pick peaks standing out of the local median floor and label them with their source.

    A peak is kept if its prominence (``scipy.signal.find_peaks``) is at least
    ``prominence_ratio`` times the running median of the spectrum over ``floor_window_hz``
    around it.

    Parameters
    ----------
    frequency_hz : array_like
        Uniform frequency axis, Hz.
    spectrum : array_like
        Amplitude spectrum (linear, not dB), any unit.
    catalogue : sequence of SpectralLine
        Expected lines (``gear_line_catalogue``, ``bearing_line_catalogue``).
    tolerance_hz : float
        Matching tolerance, Hz.
    prominence_ratio : float, optional
        Required prominence / local median floor (default 4).
    floor_window_hz : float, optional
        Width of the running median, Hz (default: 1/20 of the axis span, at least 21 bins).
    min_frequency_hz : float, optional
        Ignore peaks below this frequency, Hz.

    Returns
    -------
    list of LabelledPeak
        In increasing frequency.
    """
    f = np.asarray(frequency_hz, dtype=float)
    s = np.asarray(spectrum, dtype=float)
    if f.shape != s.shape or f.ndim != 1 or f.size < 3:
        raise MachdynInputError("frequency axis and spectrum must be 1-D of the same length",
                                field="spectrum", fix="pass the spectrum on its own frequency axis")
    if not np.all(np.isfinite(s)) or np.any(s < 0):
        raise MachdynInputError("spectrum must be finite and non-negative (linear amplitude)",
                                field="spectrum", fix="pass a linear amplitude spectrum, not dB")
    df = f[1] - f[0]
    if not np.allclose(np.diff(f), df, rtol=1e-6):
        raise MachdynInputError("frequency axis is not uniform", field="frequency_hz",
                                fix="use an FFT frequency axis")
    ratio = _positive(prominence_ratio, "prominence_ratio", "e.g. 4")
    width_hz = (f[-1] - f[0]) / 20 if floor_window_hz is None else floor_window_hz
    n_win = max(21, int(round(width_hz / df)) | 1)
    floor = _ndi.median_filter(s, size=n_win, mode="nearest")
    floor = np.maximum(floor, np.finfo(float).tiny)
    idx, _ = _sps.find_peaks(s, prominence=ratio * floor)
    idx = idx[f[idx] >= min_frequency_hz]
    return label_frequencies(f[idx], catalogue, tolerance_hz, amplitudes=s[idx])
