"""Rivola, Carlini & Dalpiaz (c. 2002): parameter files, cam pair, rocker stiffness.

The paper's numbers live in three tables (``docs/reconstruction-rivola2002.md``):

* ``params/rivola2002_table1.yaml`` -- Table 1 and the model numbers of Sect. 3.2
  (almost all reconstructed readings of the damaged extraction);
* ``params/rivola2002_lift_law.yaml`` -- the reconstructed desmodromic lift law;
* ``params/rivola2002_bench.yaml`` -- speeds, bench, vibrometer and acquisition.

This module loads them, builds the cam pair (:func:`rivola2002_cam_pair`, a generic
:class:`machdyn.kinematics.DesmodromicCamPair`) and the position-dependent rocker
stiffness (:class:`RockerStiffness`), which interpolates the FEM positions of Table 1 with
the element library's own piecewise-linear tables (:mod:`machdyn.elements._tables`), the
same lookup the compiled kernel will do.
"""
from __future__ import annotations

import numpy as np

from machdyn.elements._tables import build_tables, table_lookup
from machdyn.errors import MachdynInputError
from machdyn.kinematics import DesmodromicCamPair, PeriodicLift
from machdyn.params import ParamTable, load_table
from machdyn.paths import resolve

__all__ = ["RIVOLA2002_TABLE1_FILE", "RIVOLA2002_LIFT_LAW_FILE", "RIVOLA2002_BENCH_FILE",
           "load_rivola2002_table1", "load_rivola2002_lift_law", "load_rivola2002_bench",
           "rivola2002_lift_segments", "rivola2002_cam_pair", "RockerStiffness",
           "ROCKER_STIFFNESS_SYMBOLS"]

#: Repo-relative parameter files.
RIVOLA2002_TABLE1_FILE = "params/rivola2002_table1.yaml"
RIVOLA2002_LIFT_LAW_FILE = "params/rivola2002_lift_law.yaml"
RIVOLA2002_BENCH_FILE = "params/rivola2002_bench.yaml"

_LIFT_LAW_SYMBOLS = {"opening_ramp_start": "angle", "ramp_duration": "angle",
                     "ramp_height": "length", "main_lift": "length",
                     "rise_duration": "angle", "return_duration": "angle",
                     "positive_fraction": "dimensionless",
                     "return_positive_fraction": "dimensionless"}

#: Tabulated rocker stiffnesses of Table 1 (FEM positions): symbol -> what it is.
ROCKER_STIFFNESS_SYMBOLS = {
    "k4s_fem": "positive rocker, cam side (k4*)",
    "k4ps_fem": "positive rocker, adjuster side (k4'*)",
    "k6s_fem": "negative rocker, cam side (k6*)",
    "k6ps_fem": "negative rocker, adjuster side (k6'*)",
}


def load_rivola2002_table1(path=RIVOLA2002_TABLE1_FILE) -> ParamTable:
    """Table 1 + Sect. 3.2 model numbers, SI (see the module docstring)."""
    return load_table(resolve(path))


def load_rivola2002_lift_law(path=RIVOLA2002_LIFT_LAW_FILE) -> ParamTable:
    """The reconstructed lift law parameters, SI (angles in rad, lifts in m)."""
    return load_table(resolve(path), expected=_LIFT_LAW_SYMBOLS)


def load_rivola2002_bench(path=RIVOLA2002_BENCH_FILE) -> ParamTable:
    """Speeds, bench and acquisition values, SI (speeds in rad/s, rates in Hz)."""
    return load_table(resolve(path))


def rivola2002_lift_segments(law: ParamTable) -> list[dict]:
    """Lift segments of the positive cam from the lift-law table.

    Opening ramp (4-5-6-7 polynomial, +ramp_height), main rise (asymmetric cycloidal,
    +main_lift, ``positive_fraction``), main return (the mirrored law, -main_lift, its own
    ``return_positive_fraction`` over ``return_duration``, the file keeping the acceleration
    continuous over the nose), closing ramp (4-5-6-7,
    -ramp_height), contiguous from ``opening_ramp_start``: acceleration and jerk are
    continuous over the whole revolution (no jerk step to ring the valve train or to
    show on the wavelet map like an impact).

    Returns
    -------
    list of dict
        ``{start_deg, end_deg, law, stroke_m[, positive_fraction, mirrored]}`` for
        :class:`machdyn.kinematics.PeriodicLift`.
    """
    deg = 180.0 / np.pi
    t0 = law["opening_ramp_start"] * deg
    ramp = law["ramp_duration"] * deg
    rise = law["rise_duration"] * deg
    ret = law["return_duration"] * deg
    h_r, h, u1 = law["ramp_height"], law["main_lift"], law["positive_fraction"]
    u1r = law["return_positive_fraction"]
    t1, t2, t3 = t0 + ramp, t0 + ramp + rise, t0 + ramp + rise + ret
    t4 = t3 + ramp
    if t4 > 360.0:
        raise MachdynInputError(
            f"the lift event ends at {t4:g} deg, beyond one revolution", file=law.path,
            field="values.opening_ramp_start", fix="start the event earlier or shorten it")
    return [
        {"start_deg": t0, "end_deg": t1, "law": "polynomial_4567", "stroke_m": h_r},
        {"start_deg": t1, "end_deg": t2, "law": "asymmetric_cycloidal", "stroke_m": h,
         "positive_fraction": u1},
        {"start_deg": t2, "end_deg": t3, "law": "asymmetric_cycloidal", "stroke_m": -h,
         "positive_fraction": u1r, "mirrored": True},
        {"start_deg": t3, "end_deg": t4, "law": "polynomial_4567", "stroke_m": -h_r},
    ]


def rivola2002_cam_pair(path=RIVOLA2002_LIFT_LAW_FILE) -> DesmodromicCamPair:
    """The reconstructed positive cam and its conjugate negative cam (zero design play).

    The backlashes of Table 1 (delta4, delta6, delta4', delta6') are the contact gaps of
    the model, not part of the cam laws (the paper: separations 'when the mechanism is at
    rest'), so the reduced cam laws coincide: ``x3(theta) = x2(theta)``.
    """
    law = load_rivola2002_lift_law(path)
    positive = PeriodicLift(rivola2002_lift_segments(law), name="positive cam")
    return DesmodromicCamPair.conjugate(positive)


class RockerStiffness:
    """Position-dependent rocker stiffness interpolated between the FEM positions.

    Piecewise-linear in the valve lift, held constant outside the tabulated range (the
    ``mode 0`` tables of :func:`machdyn.elements._tables.build_tables`), evaluated with
    the kernel's own :func:`machdyn.elements._tables.table_lookup`.

    Parameters
    ----------
    table : machdyn.params.ParamTable
        Table 1 (needs the four ``*_fem`` tabulated entries).
    scale : float
        Factor applied to every stiffness (1: as in Table 1).
    """

    def __init__(self, table: ParamTable, *, scale: float = 1.0):
        self.symbols = tuple(ROCKER_STIFFNESS_SYMBOLS)
        tabs = []
        for sym in self.symbols:
            if sym not in table:
                raise MachdynInputError(f"missing tabulated rocker stiffness '{sym}'",
                                        file=table.path, field=f"values.{sym}",
                                        fix="add {value: {x, y}, x_unit, unit, source}")
            tab = table[sym]
            tabs.append((tab.x, np.asarray(tab.y) * float(scale), 0))
        self.arrays = build_tables(tabs)
        self.positions_m = {s: np.asarray(table[s].x) for s in self.symbols}

    def evaluate(self, symbol: str, lift_m):
        """Stiffness and its slope at the given valve lifts.

        Parameters
        ----------
        symbol : str
            One of :data:`ROCKER_STIFFNESS_SYMBOLS`.
        lift_m : array_like
            Valve lift (mechanism position) [m].

        Returns
        -------
        (k, dk_dx) : tuple of numpy.ndarray
            [N/m], [N/m^2].
        """
        if symbol not in self.symbols:
            raise MachdynInputError(f"unknown rocker stiffness '{symbol}'", field="symbol",
                                    fix=f"use one of {', '.join(self.symbols)}")
        t = self.symbols.index(symbol)
        off, ln, tx, ty, _tz, mode = self.arrays
        x = np.atleast_1d(np.asarray(lift_m, float))
        out = np.array([table_lookup(t, float(v), off, ln, tx, ty, mode) for v in x.ravel()])
        k = out[:, 0].reshape(x.shape)
        dk = out[:, 1].reshape(x.shape)
        if np.ndim(lift_m) == 0:
            return float(k[0]), float(dk[0])
        return k, dk

    def constant_at(self, symbol: str, lift_m: float) -> float:
        """The constant stiffness of the paper's Fig. 9 case: the value at one position [N/m]."""
        return float(self.evaluate(symbol, float(lift_m))[0])
