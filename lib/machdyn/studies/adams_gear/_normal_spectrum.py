"""Figs. 1 and 9 of the adams-gear paper: the gearbox "normal spectrum".

Fig. 1 is the paper's schematic of a healthy gearbox spectrum: the shaft rates, the mesh
frequency ``f_GMF = f1 t1 = f2 t2`` with its harmonics, and sidebands spaced by one shaft
rate. Fig. 9 is a measured velocity spectrum on the output shaft of a 3-stage cement-mill
gearbox with seven listed peaks (Sect. 9). Neither gives a record, so both are shown here on
SYNTHETIC records of known line content (:func:`machdyn.signal.gear_train_vibration`) and
labelled by :func:`machdyn.diagnostics.diagnose_gear` from the tooth counts and the input speed
alone. The 3-stage tooth counts are reconstructed from the listed peaks
(``params/adams_gear_fig09_cement_mill.yaml``; rule in :func:`cement_mill_teeth`).
"""
from __future__ import annotations


import numpy as np
import pandas as pd

from machdyn.errors import MachdynInputError
from machdyn.params import load_table
from machdyn.paths import resolve
from machdyn.signal import GearTrain, fundamental_from_harmonics, gear_train

__all__ = ["CEMENT_MILL_TABLE", "listed_peaks", "fitted_mesh_hz", "smallest_wheel_ratio",
           "cement_mill_teeth", "cement_mill_train", "paper_pair_train", "injected_lines_named"]

CEMENT_MILL_TABLE = "params/adams_gear_fig09_cement_mill.yaml"
_FAMILIES = ("GMF1", "GMF2", "GMF3")


def _table(table):
    return load_table(resolve(CEMENT_MILL_TABLE) if table is None else table)


def listed_peaks(table=None) -> pd.DataFrame:
    """The peaks Sect. 9 lists for Fig. 9, one row each.

    Parameters
    ----------
    table : ParamTable or path, optional
        ``params/adams_gear_fig09_cement_mill.yaml`` (default) or its loaded table.

    Returns
    -------
    pandas.DataFrame
        ``family`` (``GMF1``..``GMF3``), ``order`` k, ``frequency_hz`` (Hz) as printed.
    """
    t = table if hasattr(table, "is_reconstructed") else _table(table)
    rows = []
    for fam in _FAMILIES:
        tab = t[f"f_{fam}_peaks"]
        rows += [dict(family=fam, order=int(k), frequency_hz=float(f)) for k, f in zip(tab.x, tab.y)]
    return pd.DataFrame(rows)


def fitted_mesh_hz(table=None) -> dict:
    """Least-squares mesh fundamental of each listed family, Hz.

    ``GMF_i = sum(k f_k) / sum(k^2)`` over the family's listed peaks
    (:func:`machdyn.signal.fundamental_from_harmonics`): 513.3, 129.96 and 40.077 Hz.
    """
    peaks = listed_peaks(table)
    return {fam: fundamental_from_harmonics(g.frequency_hz, g.order)
            for fam, g in peaks.groupby("family", sort=True)}


def smallest_wheel_ratio(ratio: float, rel_tol: float, z_min: int = 17, z_max: int = 300):
    """The tooth pair ``(z_driver, z_driven)`` with the smallest wheel whose ratio fits.

    Parameters
    ----------
    ratio : float
        Target ``z_driver / z_driven`` (< 1 for a reduction), dimensionless.
    rel_tol : float
        Largest relative error ``|z_driver / z_driven - ratio| / ratio``.
    z_min : int
        Fewest teeth of the driver (17: no undercut on a 20 deg full-depth rack).
    z_max : int
        Most teeth of the wheel searched.

    Returns
    -------
    (int, int)
        Among pairs with the smallest ``z_driven`` that fit, the one with the smallest error.

    Raises
    ------
    MachdynInputError
        No pair fits up to ``z_max``.
    """
    r = float(ratio)
    if not 0 < r:
        raise MachdynInputError(f"ratio {ratio!r}", field="ratio", fix="give a positive ratio")
    for zd in range(int(z_min), int(z_max) + 1):
        zn = int(round(r * zd))
        cands = [z for z in (zn - 1, zn, zn + 1) if z >= z_min and abs(z / zd - r) <= rel_tol * r]
        if cands:
            return min(cands, key=lambda z: abs(z / zd - r)), zd
    raise MachdynInputError(f"no tooth pair within {rel_tol:g} of ratio {r:.6g} up to {z_max} teeth",
                            field="ratio_rel_tol", fix="raise ratio_rel_tol or z_max")


def cement_mill_teeth(table=None) -> list[tuple[int, int]]:
    """The reconstruction rule for the Fig. 9 train, from the listed peaks alone.

    1. ``z1 = round(GMF1 / f_motor)``; 2. each later stage's driver/driven pair is
    :func:`smallest_wheel_ratio` of ``GMF_{i+1} / GMF_i`` within ``ratio_rel_tol``; 3. the
    output wheel ``z6`` is not identifiable and is taken from the params file. Stage 1's wheel
    ``z2`` and stage 2's driver ``z3`` only enter through ``z3 / z2``.

    Returns
    -------
    list of (int, int)
        ``[(z1, z2), (z3, z4), (z5, z6)]``.
    """
    t = table if hasattr(table, "is_reconstructed") else _table(table)
    g = fitted_mesh_hz(t)
    z1 = int(round(g["GMF1"] / t["f_motor"]))
    z3, z2 = smallest_wheel_ratio(g["GMF2"] / g["GMF1"], t["ratio_rel_tol"])
    z5, z4 = smallest_wheel_ratio(g["GMF3"] / g["GMF2"], t["ratio_rel_tol"])
    return [(z1, z2), (z3, z4), (z5, int(t["z6"]))]


def cement_mill_train(table=None) -> GearTrain:
    """The reconstructed 3-stage train of Fig. 9 (tooth counts as stored in the params file).

    The input speed is ``f_in = GMF1 / z1`` with ``GMF1`` the fitted fundamental
    (16.558 Hz for 513.3 Hz and 31 teeth).

    Raises
    ------
    MachdynInputError
        The stored tooth counts do not follow the rule of :func:`cement_mill_teeth`.
    """
    t = table if hasattr(table, "is_reconstructed") else _table(table)
    stored = [(int(t["z1"]), int(t["z2"])), (int(t["z3"]), int(t["z4"])), (int(t["z5"]), int(t["z6"]))]
    rule = cement_mill_teeth(t)
    if stored != rule:
        raise MachdynInputError(f"stored tooth counts {stored} differ from the rule's {rule}",
                                file=CEMENT_MILL_TABLE, field="z1",
                                fix=f"store {rule} or change the rule's inputs")
    return gear_train(fitted_mesh_hz(t)["GMF1"] / stored[0][0], stored)


def paper_pair_train(geometry=None, table1=None) -> GearTrain:
    """The paper's 23/36 pair at its 25 Hz (1500 rpm) input, for Fig. 1."""
    geo = load_table(resolve("params/adams_gear_geometry.yaml") if geometry is None else geometry)
    t1 = load_table(resolve("params/adams_gear_table1.yaml") if table1 is None else table1)
    return gear_train(t1["f_in"], [(int(geo["z1"]), int(geo["z2"]))])


def injected_lines_named(diagnosis, injected) -> pd.DataFrame:
    """Was every injected line found by the labeller under its own name?

    Parameters
    ----------
    diagnosis : GearDiagnosis
        From :func:`machdyn.diagnostics.diagnose_gear`.
    injected : sequence of SyntheticLine
        From :func:`machdyn.signal.gear_train_vibration`.

    Returns
    -------
    pandas.DataFrame
        Per injected line: ``label``, ``frequency_hz``, ``amplitude``, ``peak_label`` (label of
        the labelled spectrum peak nearest the line, or ``""``), ``peak_hz``,
        ``prominence_db``, ``named`` (``peak_label == label``, the peak within one bin).
    """
    peaks = diagnosis.peaks
    df = diagnosis.resolution_hz
    rows = []
    for ln in injected:
        row = dict(label=ln.label, frequency_hz=ln.frequency_hz, amplitude=ln.amplitude,
                   peak_label="", peak_hz=np.nan, prominence_db=np.nan, named=False)
        if len(peaks):
            j = int(np.argmin(np.abs(peaks.frequency_hz.to_numpy() - ln.frequency_hz)))
            p = peaks.iloc[j]
            if abs(p.frequency_hz - ln.frequency_hz) <= 1.5 * df:
                row.update(peak_label=p.label, peak_hz=float(p.frequency_hz),
                           prominence_db=float(p.prominence_db), named=p.label == ln.label)
        rows.append(row)
    return pd.DataFrame(rows)
