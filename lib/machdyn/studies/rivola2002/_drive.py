"""Rivola, Carlini & Dalpiaz (c. 2002): the camshaft drive of the valve-train models.

Two ways to drive the valve train, both from the reconstructed lift law
(:func:`machdyn.studies.rivola2002.rivola2002_cam_pair`):

* :func:`rivola2002_cam_input` -- the cam lift at a constant camshaft speed as a prescribed
  input (``law: function`` in a model file): the rigid-camshaft limit
  (``params/models/rivola2002_valvetrain.yaml``);
* the 12-dof model turns the cam discs as dofs (the lift is a coupling over the disc angle).

:func:`rivola2002_valvetrain_at_speed` sets the speed of a loaded valve-train model.
"""
from __future__ import annotations

import numpy as np

from machdyn.errors import MachdynInputError
from machdyn.models.laws import FunctionLaw
from machdyn.studies.rivola2002._params import rivola2002_cam_pair

__all__ = ["rivola2002_cam_input", "rivola2002_valvetrain_at_speed", "CAM_INPUTS",
           "RIVOLA2002_12DOF_FILE", "with_second_mechanism", "rivola2002_12dof_at_speed",
           "rivola2002_12dof", "VALVE_TRAIN_DOFS", "VALVE_TRAIN_COUPLINGS", "VALVE_TRAIN_ELEMENTS"]

#: input id -> cam side of the valve-train model file
CAM_INPUTS = {"cam_positive": "positive", "cam_negative": "negative"}

_PAIR = None


def _pair():
    global _PAIR
    if _PAIR is None:
        _PAIR = rivola2002_cam_pair()
    return _PAIR


def rivola2002_cam_input(t_s, speed_rpm: float = 6500.0, side: str = "positive",
                         start_deg: float = 0.0, offset_m: float = 0.0):
    """Cam lift in the valve direction at constant camshaft speed, for ``law: function``.

    ``x(t) = offset + L(theta0 + omega t)``, ``v = tau omega``, ``a = tau' omega^2`` with the
    exact transmission ratio ``tau = dL/dtheta`` of the reconstructed lift law
    (``params/rivola2002_lift_law.yaml``, x2 = x3: conjugate cams).

    Parameters
    ----------
    t_s : array_like
        Times [s].
    speed_rpm : float
        Camshaft speed [rev/min] (> 0).
    side : {"positive", "negative"}
        Opening (x2) or closing (x3) cam.
    start_deg : float
        Cam angle at t = 0 [deg].
    offset_m : float
        Constant added to the lift [m] (the one-sided-joint shift of the model file).

    Returns
    -------
    (x, v, a) : tuple of numpy.ndarray
        [m], [m/s], [m/s^2].
    """
    if not speed_rpm > 0:
        raise MachdynInputError(f"speed_rpm must be > 0, got {speed_rpm}", field="args.speed_rpm",
                                fix="give the camshaft speed in rev/min, e.g. 6500")
    pair = _pair()
    lifts = {"positive": pair.positive, "negative": pair.negative}
    if side not in lifts:
        raise MachdynInputError(f"unknown cam side '{side}'", field="args.side",
                                fix="use side: positive or side: negative")
    w = float(speed_rpm) * 2.0 * np.pi / 60.0
    theta = np.radians(float(start_deg)) + w * np.asarray(t_s, float)
    x, tau, dtau = lifts[side].evaluate(theta)
    return float(offset_m) + x, tau * w, dtau * w * w


def rivola2002_valvetrain_at_speed(model, speed_rpm: float, *, start_deg: float | None = None):
    """The rigid-camshaft valve-train model with both cam inputs at ``speed_rpm``.

    Parameters
    ----------
    model : machdyn.models.Model
        ``params/models/rivola2002_valvetrain.yaml`` (inputs :data:`CAM_INPUTS`).
    speed_rpm : float
        Camshaft speed [rev/min].
    start_deg : float, optional
        Cam angle at t = 0 [deg] (default: the file's).
    """
    for iid in CAM_INPUTS:
        law = next((i.law for i in model.inputs if i.id == iid), None)
        if law is None or not isinstance(law, FunctionLaw):
            raise MachdynInputError(f"model '{model.name}' has no function input '{iid}'",
                                    file=model.source, field="inputs",
                                    fix="use params/models/rivola2002_valvetrain.yaml")
        args = dict(law.args, speed_rpm=float(speed_rpm))
        if start_deg is not None:
            args["start_deg"] = float(start_deg)
        model = model.with_input(iid, FunctionLaw(law.target, args))
    return model


# ---------------------------------------------------------------------- the 12-dof model

#: file of the 12-dof model
RIVOLA2002_12DOF_FILE = "params/models/rivola2002_12dof.yaml"
#: the valve-train part of the 12-dof model (copied for the second mechanism)
VALVE_TRAIN_DOFS = ("x4", "x6", "x1", "x5")
VALVE_TRAIN_COUPLINGS = ("cam_positive", "cam_negative")
VALVE_TRAIN_ELEMENTS = ("joint4", "joint4p", "joint6p", "joint6", "stem", "seat",
                        "return_spring")
#: rotational dofs on the intermediate-shaft axis (speed = camshaft speed / tau2)
_INTERMEDIATE = ("phi1", "phi2", "phi3")
_CAMSHAFT = ("theta1", "theta2", "theta3")


def _renamed(cid: str, suffix: str, names) -> str:
    return f"{cid}{suffix}" if cid in names else cid


def with_second_mechanism(model, suffix: str = "_b", *, dofs=VALVE_TRAIN_DOFS,
                          couplings=VALVE_TRAIN_COUPLINGS, elements=VALVE_TRAIN_ELEMENTS):
    """The model with the camshaft's second valve as an exact copy of the first.

    The paper's simplification (Sect. 3.1): the other cam mechanism of the camshaft is
    identical, moves in phase and 'applies the same forces and torques to the camshaft'.
    The copy has its own rockers, adjuster and head (ids + ``suffix``) on the same cam
    discs and the same camshaft bending dofs, so the cam-disc torques and the bending
    forces are doubled with the energy balance intact (the copy's energy is counted). It
    stands in for a coupling whose reaction acts twice, which the core does not have.

    Parameters
    ----------
    model : machdyn.models.Model
        The 12-dof model (:data:`RIVOLA2002_12DOF_FILE`).
    suffix : str
        Appended to the copied ids.
    dofs, couplings, elements : sequence of str
        Ids of the valve train to copy (default: the 12-dof file's; the bench truth adds its
        stem nodes).
    """
    import dataclasses

    from machdyn.models.model import PositionTable
    names = set(dofs) | set(couplings)
    have = {d.id for d in model.dofs} | {c.id for c in model.couplings}
    missing = sorted(names - have)
    if missing:
        raise MachdynInputError(f"model '{model.name}' lacks the valve-train ids {missing}",
                                file=model.source, field="dofs",
                                fix=f"use {RIVOLA2002_12DOF_FILE}")
    element_ids = set(elements)
    coupling_ids = set(couplings)
    dofs = [dataclasses.replace(d, id=d.id + suffix) for d in model.dofs
            if d.id in names]
    couplings = []
    for c in model.couplings:
        if c.id not in coupling_ids:
            continue
        changes = {"id": c.id + suffix, "master": _renamed(c.master, suffix, names)}
        if getattr(c, "extra_terms", None):
            changes["extra_terms"] = tuple(
                dataclasses.replace(t, master=_renamed(t.master, suffix, names))
                for t in c.extra_terms)
        couplings.append(dataclasses.replace(c, **changes))
    missing = sorted(element_ids - {e.id for e in model.elements})
    if missing:
        raise MachdynInputError(f"model '{model.name}' lacks the elements {missing}",
                                file=model.source, field="elements",
                                fix="name existing valve-train elements")
    elements = []
    for e in model.elements:
        if e.id not in element_ids:
            continue
        params = {}
        for k, v in e.params.items():
            if isinstance(v, PositionTable):
                v = dataclasses.replace(v, over=_renamed(v.over, suffix, names))
            params[k] = v
        elements.append(dataclasses.replace(e, id=e.id + suffix,
                                            a=_renamed(e.a, suffix, names),
                                            b=_renamed(e.b, suffix, names),
                                            params=type(e.params)(params)
                                            if not isinstance(e.params, dict) else params))
    new = dataclasses.replace(model, name=model.name + "+second_mechanism",
                              dofs=model.dofs + tuple(dofs),
                              couplings=model.couplings + tuple(couplings),
                              elements=model.elements + tuple(elements))
    new.validate()
    return new


def rivola2002_12dof_at_speed(model, speed_rpm: float):
    """The 12-dof model with the motor at the speed that turns the camshaft at ``speed_rpm``.

    The motor pulley phi0 (reduced to the intermediate shaft) turns at ``speed_rpm / tau2``
    (tau2 = 1/2, Table 1); every rotational dof starts at its nominal speed (the
    intermediate shaft at ``speed_rpm / tau2``, the camshaft at ``speed_rpm``), so a run
    starts near the periodic steady state.

    Parameters
    ----------
    model : machdyn.models.Model
        The 12-dof model (with or without the second mechanism).
    speed_rpm : float
        Mean camshaft speed [rev/min] (> 0).
    """
    import dataclasses

    from machdyn.models.laws import ConstantSpeedLaw
    from machdyn.studies.rivola2002._params import load_rivola2002_table1
    if not speed_rpm > 0:
        raise MachdynInputError(f"speed_rpm must be > 0, got {speed_rpm}", field="speed_rpm",
                                fix="give the camshaft speed in rev/min, e.g. 6500")
    tau2 = float(load_rivola2002_table1()["tau2"])
    w_cam = float(speed_rpm) * 2.0 * np.pi / 60.0
    w_int = w_cam / tau2
    phi0 = next((i for i in model.inputs if i.id == "phi0"), None)
    if phi0 is None:
        raise MachdynInputError(f"model '{model.name}' has no motor input 'phi0'",
                                file=model.source, field="inputs",
                                fix=f"use {RIVOLA2002_12DOF_FILE}")
    law = phi0.law
    start = float(getattr(law, "start_angle_rad", 0.0))
    model = model.with_input("phi0", dataclasses.replace(law, speed_rad_s=w_int,
                                                         start_angle_rad=start)
                             if isinstance(law, ConstantSpeedLaw) else
                             ConstantSpeedLaw(w_int, start))
    for did in _INTERMEDIATE:
        model = model.with_params(did, velocity=w_int)
    for did in _CAMSHAFT:
        model = model.with_params(did, velocity=w_cam)
    return model


def rivola2002_12dof(speed_rpm: float = 6500.0, *, second_mechanism: bool = True,
                     path: str = RIVOLA2002_12DOF_FILE):
    """Load the 12-dof model at a camshaft speed, with the second valve by default.

    Parameters
    ----------
    speed_rpm : float
        Mean camshaft speed [rev/min].
    second_mechanism : bool
        Add the camshaft's second valve (:func:`with_second_mechanism`, the paper's model).
    path : str
        Model file (repo-relative).
    """
    from machdyn.models import load_model
    from machdyn.paths import resolve
    model = load_model(resolve(path))
    if second_mechanism:
        model = with_second_mechanism(model)
    return rivola2002_12dof_at_speed(model, speed_rpm)
