"""Rivola, Carlini & Dalpiaz (c. 2002): the virtual test bench (SYNTHETIC data).

The bench is a second model, the *truth*, recorded through the laser vibrometer of the
bench file and differentiated as the paper did (``docs/reconstruction-rivola2002.md``,
Sect. 10). It is the 12-dof model with what a real head has and the model lacks, built
from the element library's own types (no law is written here):

* the head/seat contact as a Hertzian ring contact (``gap_contact`` ``hertz: point``,
  F = K h^1.5 with the unadjusted FEM stiffness at the static seating force) in series with
  the seat-insert compliance, its damper on the tangent stiffness (zero at first touch)
  -- instead of the model's linear k5' with c = q k5' from first touch;
* the valve stem as a discretised rod (``stem_segments`` springs of ``segments x k5``, the
  stem mass moved from m1, m5 onto the interior nodes) -- instead of one spring k5.

Total masses and static stiffnesses are the model's, so the slow dynamics agree and the
difference is where the paper saw it: the seat impact (higher frequency content).
"""
from __future__ import annotations

import dataclasses
from types import MappingProxyType

import numpy as np

from machdyn.errors import MachdynInputError
from machdyn.models import load_model
from machdyn.models.model import Dof, Element
from machdyn.params import load_table
from machdyn.paths import resolve
from machdyn.studies.rivola2002._drive import (RIVOLA2002_12DOF_FILE, VALVE_TRAIN_COUPLINGS,
                                               VALVE_TRAIN_DOFS, VALVE_TRAIN_ELEMENTS,
                                               rivola2002_12dof_at_speed, with_second_mechanism)

__all__ = ["RIVOLA2002_TRUTH_FILE", "load_rivola2002_truth", "rivola2002_truth_model",
           "seat_hertz_coefficient", "record_bench"]

#: values of the bench truth
RIVOLA2002_TRUTH_FILE = "params/rivola2002_truth.yaml"


def load_rivola2002_truth(path=RIVOLA2002_TRUTH_FILE):
    """The truth table (SI)."""
    return load_table(resolve(path))


def seat_hertz_coefficient(force_n: float, tangent_stiffness_n_m: float) -> float:
    """K of the Hertz law F = K h^1.5 whose tangent 1.5 F / h is ``k_t`` at ``F`` [N/m^1.5].

    Parameters
    ----------
    force_n : float
        Static seating force [N] (> 0).
    tangent_stiffness_n_m : float
        Tangent stiffness wanted at that force [N/m] (> 0).
    """
    if not (force_n > 0 and tangent_stiffness_n_m > 0):
        raise MachdynInputError("seating force and tangent stiffness must be > 0",
                                file=RIVOLA2002_TRUTH_FILE, field="values.seat_hertz_force",
                                fix="give both positive")
    h = 1.5 * float(force_n) / float(tangent_stiffness_n_m)
    return float(force_n) / h ** 1.5


def _stem_ids(n):
    return [f"stem_node{i}" for i in range(1, n)], [f"stem{i}" for i in range(1, n + 1)]


def rivola2002_truth_model(speed_rpm: float = 6500.0, *, second_mechanism: bool = True,
                           path: str = RIVOLA2002_12DOF_FILE, truth=None):
    """The bench truth: the 12-dof model with the Hertzian seat and the distributed stem.

    Parameters
    ----------
    speed_rpm : float
        Mean camshaft speed [rev/min].
    second_mechanism : bool
        With the camshaft's second valve (as the model, :func:`with_second_mechanism`).
    path : str
        The model file the truth starts from.
    truth : ParamTable, optional
        Truth values (default ``params/rivola2002_truth.yaml``).
    """
    tv = load_rivola2002_truth() if truth is None else truth
    model = load_model(resolve(path))
    # --- Hertzian ring contact in series with the seat insert
    k_hertz = seat_hertz_coefficient(tv["seat_hertz_force"], tv["seat_tangent_stiffness_static"])
    model = model.with_params("seat", stiffness=float(tv["seat_insert_stiffness"]),
                              hertz=MappingProxyType({"law": "point", "exponent": 1.5,
                                                      "coefficient": k_hertz}))
    # --- distributed stem: n springs n k5, the stem mass on the n - 1 interior nodes
    n = int(round(float(tv["stem_segments"])))
    if n < 2:
        raise MachdynInputError(f"stem_segments must be >= 2, got {n}", file=tv.path,
                                field="values.stem_segments", fix="e.g. 4")
    stem = model.element("stem")
    m_stem = float(tv["stem_mass"])
    x1, x5 = model.dof("x1"), model.dof("x5")
    if not m_stem < min(x1.mass, x5.mass) * 2:
        raise MachdynInputError("stem_mass exceeds the lumped valve masses", file=tv.path,
                                field="values.stem_mass", fix="give the stem's own mass")
    model = model.with_params("x1", mass=x1.mass - m_stem / 2)
    model = model.with_params("x5", mass=x5.mass - m_stem / 2)
    nodes, springs = _stem_ids(n)
    model = model.without_element("stem")
    chain = ["x1", *nodes, "x5"]
    params = dict(stem.params, stiffness=float(stem.params["stiffness"]) * n)
    new_elements = [Element(sid, "spring_damper", a, b, MappingProxyType(params))
                    for sid, a, b in zip(springs, chain[:-1], chain[1:])]
    for i, nid in enumerate(nodes):
        dof = Dof(nid, "translational", m_stem / (n - 1))
        model = model.with_dof(dof, *([new_elements[i]] if i < len(nodes) - 1 else
                                      new_elements[i:]))
    model = dataclasses.replace(model, name="rivola2002_truth")
    if second_mechanism:
        els = [e for e in VALVE_TRAIN_ELEMENTS if e != "stem"] + springs
        model = with_second_mechanism(model, dofs=(*VALVE_TRAIN_DOFS, *nodes),
                                      couplings=VALVE_TRAIN_COUPLINGS, elements=els)
    return rivola2002_12dof_at_speed(model, speed_rpm)


def record_bench(result, *, bench=None, seed: int | None = None, coordinate: str = "x5"):
    """Record a (truth) run through the bench's laser vibrometer (SYNTHETIC data).

    The vibrometer sees the valve-head face against a reference surface by the seat (the
    paper's differential measurement), i.e. the head coordinate itself (the cylinder head
    is the model's ground). Its input is the run's output at the run's own rate (give
    ``output_rate_hz`` = the bench file's ``fs_simulation``, 16 x the recording rate).

    Parameters
    ----------
    result : machdyn.models.SimulationResult
        A run of :func:`rivola2002_truth_model` (or of the model).
    bench : ParamTable, optional
        ``params/rivola2002_bench.yaml`` (default).
    seed : int, optional
        Noise seed (default the bench file's ``vib_seed``).
    coordinate : str
        The measured coordinate.

    Returns
    -------
    machdyn.bench.VibrometerRecord
        Displacement and velocity at the recording rate; ``.acceleration()`` is the
        numerical derivative the paper used.
    """
    from machdyn.bench import LaserVibrometer
    from machdyn.studies.rivola2002._params import load_rivola2002_bench
    table = load_rivola2002_bench() if bench is None else bench
    t = np.asarray(result.time_s, float)
    if t.size < 2:
        raise MachdynInputError("the run has fewer than two output samples", field="result",
                                fix="simulate at least one recording period")
    fs_in = 1.0 / float(np.median(np.diff(t)))
    vib = LaserVibrometer.from_params(table, seed=seed)
    return vib.record(result.coordinate(coordinate), result.coordinate(coordinate, "velocity"),
                      fs_in)
