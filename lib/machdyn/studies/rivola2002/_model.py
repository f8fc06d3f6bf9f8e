"""Rivola, Carlini & Dalpiaz (c. 2002): values of the 12-dof model derived from the tables.

The ``derive:`` hook of ``params/models/rivola2002_12dof.yaml``. It turns the paper's
tables (``params/rivola2002_table1.yaml``, ``params/rivola2002_model.yaml``, the lift law)
into the quantities the model file's elements take: the cam transmission-ratio tables over
the cam-disc angle, the (F, d) pairs of the Palmgren line contacts, the belt span
stiffnesses. No element physics here: every law is the element library's
(:func:`machdyn.elements.hertz.palmgren_line_deflection` for the steel line contacts).
"""
from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from machdyn.elements.hertz import palmgren_line_deflection
from machdyn.errors import MachdynInputError
from machdyn.params import Tabulated
from machdyn.studies.rivola2002._params import rivola2002_cam_pair

__all__ = ["derive_12dof", "palmgren_parallel_deflection", "belt_span_stiffness",
           "CAM_RATIO_INTERVALS", "JOINT_BACKLASH_SYMBOLS"]

#: grid intervals per revolution of the cam ratio tables (0.125 deg; lift error ~0.03 um)
CAM_RATIO_INTERVALS = 2880

#: joint -> (nominal backlash symbol, increased-backlash symbol) of Table 1
JOINT_BACKLASH_SYMBOLS = {"joint4": ("delta4", "delta4_increased"),
                          "joint4p": ("delta4p", "delta4p_increased"),
                          "joint6p": ("delta6p", "delta6p_increased"),
                          "joint6": ("delta6", "delta6_increased")}

_NEED = ("delta4", "delta4p", "delta6", "delta6p", "kb1", "kb2", "tau2", "tau7", "tau7p", "hertz_length_cam",
         "hertz_length_adjuster_positive", "hertz_length_adjuster_negative",
         "hertz_contacts_adjuster_negative", "hertz_reference_force", "belt1_radius",
         "belt2_radius_camshaft")


def palmgren_parallel_deflection(force_n: float, length_m: float, contacts: int = 1) -> float:
    """Approach of ``contacts`` identical steel line contacts sharing a force equally [m].

    Each carries ``F / n`` (Palmgren, ``d = 3.84e-5 (F/n)^0.9 / l^0.8``, mm, N, mm); in
    parallel they share the approach. Used for the two fingers of the forked negative rocker.

    Parameters
    ----------
    force_n : float
        Total joint force [N].
    length_m : float
        Length of each line contact [m].
    contacts : int
        Number of parallel contacts (>= 1).
    """
    n = int(contacts)
    if n < 1 or n != contacts:
        raise MachdynInputError(f"contacts must be a positive integer, got {contacts}",
                                field="hertz_contacts_adjuster_negative",
                                fix="give the number of parallel line contacts (e.g. 2)")
    return float(palmgren_line_deflection(float(force_n) / n, float(length_m)))


def belt_span_stiffness(torsional_stiffness: float, radius_m: float) -> float:
    """Span stiffness [N/m] of a two-span belt whose torsional stiffness is ``k_t`` [N m/rad].

    With both spans taut, ``k_t = 2 k_span r^2`` on the pulley of radius ``r`` the
    torsional stiffness is referred to (Table 1 refers kb1 to the intermediate shaft, kb2 to
    the camshaft).
    """
    if radius_m <= 0:
        raise MachdynInputError(f"belt pulley radius must be > 0, got {radius_m}",
                                field="belt radius", fix="give the pitch radius in mm")
    return float(torsional_stiffness) / (2.0 * float(radius_m) ** 2)


def derive_12dof(*tables: Mapping) -> dict:
    """Quantities of the 12-dof model from the paper's tables (SI).

    Parameters
    ----------
    *tables : Mapping
        The loaded tables of the model file's ``values:`` (Table 1, the model values);
        a later table's symbol replaces an earlier one.

    Returns
    -------
    dict
        ``lift_ratio_positive``, ``lift_ratio_negative`` : Tabulated over the cam-disc angle
        [rad] -> [m/rad], one closed revolution (first = last), whose exact integral is the
        reconstructed lift law x2(theta2) = x3(theta3) (conjugate cams, zero design play);
        ``lift_offset_positive``, ``lift_offset_negative`` [m]: the lift at theta = 0;
        ``hertz_cam_deflection``, ``hertz_adjuster_positive_deflection``,
        ``hertz_adjuster_negative_deflection`` [m] at ``hertz_reference_force`` (physical, at
        the contact); ``hertz_ratio_cam_positive`` = |tau7|, ``hertz_ratio_cam_negative`` =
        |tau7'| (the cam contacts are on the cam arm: x_valve = ratio x_contact);
        ``belt1_span_stiffness``, ``belt2_span_stiffness`` [N/m];
        ``belt2_radius_intermediate`` = tau2 r_cam [m];
        ``film_length_adjuster_negative`` = contacts x finger length [m] (Eq. (1) is linear
        in the length); ``cam_positive_offset`` = ``cam_negative_offset`` = lift(0)
        (the offsets of the 12-dof model's cam-contact couplings).
    """
    table: dict = {}
    for tab in tables:
        table.update({k: tab[k] for k in tab})
    missing = [k for k in _NEED if k not in table]
    if missing:
        raise MachdynInputError(f"missing symbols {missing} for the 12-dof model",
                                field=missing[0],
                                fix="load params/rivola2002_table1.yaml and "
                                    "params/rivola2002_model.yaml in the model's values:")
    pair = rivola2002_cam_pair()
    out: dict = {}
    for side, lift in (("positive", pair.positive), ("negative", pair.negative)):
        theta, tau, offset, _err = lift.ratio_table(CAM_RATIO_INTERVALS)
        out[f"lift_ratio_{side}"] = Tabulated(np.asarray(theta), np.asarray(tau))
        out[f"lift_offset_{side}"] = float(offset)
    f_ref = float(table["hertz_reference_force"])
    out["hertz_cam_deflection"] = palmgren_parallel_deflection(f_ref, table["hertz_length_cam"])
    out["hertz_adjuster_positive_deflection"] = palmgren_parallel_deflection(
        f_ref, table["hertz_length_adjuster_positive"])
    out["hertz_adjuster_negative_deflection"] = palmgren_parallel_deflection(
        f_ref, table["hertz_length_adjuster_negative"],
        int(round(float(table["hertz_contacts_adjuster_negative"]))))
    out["hertz_ratio_cam_positive"] = abs(float(table["tau7"]))
    out["hertz_ratio_cam_negative"] = abs(float(table["tau7p"]))
    out["belt1_span_stiffness"] = belt_span_stiffness(table["kb1"], table["belt1_radius"])
    out["belt2_span_stiffness"] = belt_span_stiffness(table["kb2"],
                                                      table["belt2_radius_camshaft"])
    out["belt2_radius_intermediate"] = float(table["tau2"]) * float(table["belt2_radius_camshaft"])
    out["film_length_adjuster_negative"] = (float(table["hertz_contacts_adjuster_negative"])
                                            * float(table["hertz_length_adjuster_negative"]))
    # the cam-contact couplings of the 12-dof model: lift(theta) + tau7 x7 + tau8 x8 (the
    # joints are the core's one-sided gap_contact since valve3: no shift)
    out["cam_positive_offset"] = out["lift_offset_positive"]
    out["cam_negative_offset"] = out["lift_offset_negative"]
    return out
