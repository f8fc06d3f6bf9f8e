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

__all__ = ["rivola2002_cam_input", "rivola2002_valvetrain_at_speed", "CAM_INPUTS"]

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
