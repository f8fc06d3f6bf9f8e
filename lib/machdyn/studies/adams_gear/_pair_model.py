"""The adams-gear lumped spur-pair model: derived values and run helpers (no physics here).

The model file is ``params/models/adams_gear_pair.yaml`` (design:
``docs/reconstruction-adams-gear.md`` Sect. 8). The element physics (couplings, the ADAMS
IMPACT contact, the speed ramp, bushings) lives in :mod:`machdyn.elements`; this module only
derives the model's values from the paper's and the reconstructed tables and reads results.
"""
from __future__ import annotations

import math

import numpy as np

from machdyn.elements.gear_mesh import iso6336_single_stiffness, mesh_stiffness_cycle_table
from machdyn.elements.impact import impact_stiffness_si
from machdyn.errors import MachdynInputError
from machdyn.kinematics import SpurGearPair
from machdyn.params import Tabulated

__all__ = ["GEAR_PAIR_MODEL", "PAIR_TABLES", "derive_gear_pair", "pair_values", "omega2_statistics",
           "separation_limits_m"]

GEAR_PAIR_MODEL = "params/models/adams_gear_pair.yaml"
#: The tables the model file loads, in its order.
PAIR_TABLES = ("params/adams_gear_geometry.yaml", "params/adams_gear_table1.yaml",
               "params/adams_gear_model.yaml")


def derive_gear_pair(*tables) -> dict:
    """All derived values of the gear-pair model, SI.

    Usable as the model file's ``derive: machdyn.studies.adams_gear:derive_gear_pair`` with
    ``adams_gear_geometry.yaml``, ``adams_gear_table1.yaml`` and ``adams_gear_model.yaml``.

    Returns
    -------
    dict
        - ``rb1``, ``rb2`` [m]: base radii (line-of-action ratios in m/rad), ``neg_rb2`` = -rb2;
        - ``cos_aw``, ``sin_aw``, ``neg_cos_aw``, ``neg_sin_aw`` [-]: projections of the
          centres' lateral motion (Y, Z) on the line of action (working pressure angle);
        - ``p_b`` [m]: base pitch; ``eps_alpha`` [-]: transverse contact ratio;
        - ``k_impact`` [N/m^e]: the paper's 1e7 N/mm as the SI coefficient of k delta^e;
        - ``d_contact`` [m], ``cmax_contact`` [N s/m], ``e_contact`` [-];
        - ``mesh_factor_of_theta1`` (tabulated over the pinion angle, one mesh cycle
          2 pi / z1, mean 1): the ISO 6336 single/double tooth-pair alternation
          (:func:`machdyn.elements.gear_mesh.mesh_stiffness_cycle_table`) divided by its
          mean, the factor on the contact stiffness;
        - ``K_pair``, ``C_pair``: two bushings in parallel per radial direction, 2 K and 2 C
          of the nominal values;
        - ``k_mesh_of_theta1`` [N/m] (tabulated over theta1, one mesh cycle): the ISO 6336
          mesh stiffness itself (single/double pair, mean c_gamma_alpha b), the linear mesh
          law of the interim model;
        - ``k_impact_of_theta1`` [N/m^e] (tabulated over theta1, one mesh cycle):
          ``k_impact`` times the mesh factor, the drive- and coast-flank contact stiffness;
        - ``c_load`` [N m s/rad]: the load as a viscous brake on theta2 that takes ``T_load`` at
          the nominal output speed ``omega1_step rb1 / rb2`` and nothing at rest (the drive
          starts from rest, so a constant torque would turn the wheel backwards before the
          teeth close).
    """
    t: dict = {}
    for tab in tables:
        t.update({k: tab[k] for k in tab})
    need = ("z1", "z2", "m", "alpha", "ha_star", "hf_star", "a", "b", "k_contact", "d_contact",
            "e_contact", "cmax_contact", "T_load", "K_nominal", "C_nominal", "omega1_step")
    missing = [k for k in need if k not in t]
    if missing:
        raise MachdynInputError(f"missing symbols {missing}", field=missing[0],
                                fix="load adams_gear_geometry.yaml, adams_gear_table1.yaml and "
                                    "adams_gear_model.yaml")
    pair = SpurGearPair(int(t["z1"]), int(t["z2"]), t["m"], t["alpha"], t["ha_star"], t["hf_star"],
                        centre_distance_m=t["a"], face_width_m=t["b"])
    rb1, rb2 = pair.base_radius_m
    aw = pair.working_pressure_angle_rad
    eps = pair.transverse_contact_ratio
    ks = iso6336_single_stiffness(pair.pinion_teeth, pair.gear_teeth, pressure_angle_rad=t["alpha"],
                                  dedendum_coefficient=t["hf_star"]) * t["b"]
    table = mesh_stiffness_cycle_table(teeth=pair.pinion_teeth, contact_ratio=eps,
                                       single_stiffness_n_per_m=ks)
    x, y, _ = table.as_table()
    factor = Tabulated(np.asarray(x, float), np.asarray(y, float) / table.mean())
    e = float(t["e_contact"])
    # k_contact was loaded as N/mm -> N/m (x 1e3); ADAMS means N/mm^e (model units)
    k_impact = impact_stiffness_si(t["k_contact"] / 1e3, e)
    return dict(rb1=rb1, rb2=rb2, neg_rb2=-rb2, cos_aw=math.cos(aw), sin_aw=math.sin(aw),
                neg_cos_aw=-math.cos(aw), neg_sin_aw=-math.sin(aw), p_b=pair.base_pitch_m,
                eps_alpha=eps, k_impact=k_impact, e_contact=e, d_contact=t["d_contact"],
                cmax_contact=t["cmax_contact"], mesh_factor_of_theta1=factor,
                K_pair=2.0 * t["K_nominal"], C_pair=2.0 * t["C_nominal"],
                k_impact_of_theta1=Tabulated(factor.x, k_impact * factor.y),
                k_mesh_of_theta1=Tabulated(np.asarray(x, float), np.asarray(y, float)),
                c_load=t["T_load"] / (t["omega1_step"] * rb1 / rb2))


def pair_values() -> dict:
    """:func:`derive_gear_pair` of the model's tables (:data:`PAIR_TABLES`), SI."""
    from machdyn.params import load_table
    from machdyn.paths import resolve
    return derive_gear_pair(*[load_table(resolve(p)) for p in PAIR_TABLES])


def omega2_statistics(time_s, omega2_rad_s, t_stable_s: float) -> dict:
    """Mean, RMS and standard deviation of the output speed over the stabilised part.

    The paper's Table 1 and 2 value is "an effective value of omega2 (RMS)" over the
    revolution-stable section (after ``t_stable_s`` = 2.5 s of 5 s, Sect. 7). The RMS of a
    speed is ``sqrt(mean^2 + std^2)``, so mean and RMS are reported separately.

    Parameters
    ----------
    time_s, omega2_rad_s : array_like
        Uniformly sampled output speed, rad/s.
    t_stable_s : float
        Start of the stabilised part, s.

    Returns
    -------
    dict
        ``omega2_mean_deg_s``, ``omega2_rms_deg_s``, ``omega2_std_deg_s`` [deg/s].
    """
    t = np.asarray(time_s, float)
    w = np.rad2deg(np.asarray(omega2_rad_s, float))[t >= t_stable_s]
    if w.size < 2:
        raise MachdynInputError(f"no samples after t_stable = {t_stable_s} s", field="t_stable_s",
                                fix="simulate past the start of the stabilised part")
    return dict(omega2_mean_deg_s=float(w.mean()), omega2_rms_deg_s=float(np.sqrt(np.mean(w ** 2))),
                omega2_std_deg_s=float(w.std()))


def separation_limits_m(geometry=None) -> dict:
    """Centre-distance increases at which the pair loses its overlap, m.

    Parameters
    ----------
    geometry : ParamTable or path, optional
        ``params/adams_gear_geometry.yaml`` (default).

    Returns
    -------
    dict
        ``unit_contact_ratio``: the increase of the centre distance ``a`` at which the
        transverse contact ratio of :class:`machdyn.kinematics.SpurGearPair` falls to 1
        (found by ``brentq``; beyond it the mesh has gaps between successive tooth pairs);
        ``tips_apart``: ``r_a1 + r_a2 - a``, where the tip circles stop overlapping.
    """
    from scipy.optimize import brentq

    from machdyn.params import load_table
    from machdyn.paths import resolve
    g = load_table(resolve("params/adams_gear_geometry.yaml") if geometry is None else geometry)
    base = dict(pinion_teeth=int(g["z1"]), gear_teeth=int(g["z2"]), module_m=g["m"],
                pressure_angle_rad=g["alpha"], addendum_coefficient=g["ha_star"],
                dedendum_coefficient=g["hf_star"])
    ref = SpurGearPair(**base, centre_distance_m=g["a"])

    def eps_minus_one(da):
        # the contact ratio without SpurGearPair's [1, 2) check: path of contact / base pitch
        a = g["a"] + da
        rb1, rb2 = ref.base_radius_m
        ra1, ra2 = ref.tip_radius_m
        aw = math.acos((rb1 + rb2) / a)
        path = math.sqrt(ra1 ** 2 - rb1 ** 2) + math.sqrt(ra2 ** 2 - rb2 ** 2) - a * math.sin(aw)
        return path / ref.base_pitch_m - 1.0

    tips = ref.tip_radius_m[0] + ref.tip_radius_m[1] - g["a"]
    return dict(unit_contact_ratio=float(brentq(eps_minus_one, 0.0, tips)), tips_apart=float(tips))
