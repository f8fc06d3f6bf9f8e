"""adams-gear Table 1 (design study) and Table 2 (DOE): one point of the bushing K, C grid.

Orchestration only: a bushing edit of the gear-pair model (:func:`bushing_variant`, through the
public ``Model`` API), one simulation, and the Table 1/2 quantity (the RMS of omega2 over the
stabilised part) with what explains it (mean, fluctuation, centre separation, teeth lost).
Used by ``params/sweeps/adams_gear_table1_ds.yaml`` and ``adams_gear_table2_doe.yaml`` through
:mod:`machdyn.sweep`; the DOE's step choices (``exclusive_flanks``, ``bushing_step``) and
their convergence: ``benchmarks/README.md`` (adams-gear Table 2 DOE).
"""
from __future__ import annotations

import dataclasses
import functools
import time

import numpy as np

from machdyn.errors import MachdynInputError
from machdyn.integrators.stability import exclusive_contacts_time_step, scheme_time_step_limit
from machdyn.models import load_model, simulate
from machdyn.paths import resolve

from ._pair_model import GEAR_PAIR_MODEL, omega2_statistics, pair_values

__all__ = ["BUSHINGS", "FLANKS", "bushing_variant", "design_point"]

#: The four radial bushing elements of the model (two shafts x two directions).
BUSHINGS = ("bushing1_y", "bushing1_z", "bushing2_y", "bushing2_z")
#: The two tooth-flank contacts; the backlash keeps them from being closed together.
FLANKS = ("drive_flank", "coast_flank")


@functools.lru_cache(maxsize=4)
def _base_model(model_file: str):
    """The model file loaded once per process (a ``Model`` is immutable; a sweep worker runs
    many points of it)."""
    return load_model(resolve(model_file))


@functools.lru_cache(maxsize=1)
def _pitch_values() -> tuple:
    """``(rb1, rb2, p_b)`` [m] of :func:`pair_values`, derived once per process."""
    v = pair_values()
    return float(v["rb1"]), float(v["rb2"]), float(v["p_b"])


#: With ``bushing_step="scheme"``: the fraction of the scheme's own stability limit
#: (:func:`machdyn.integrators.stability.scheme_time_step_limit`) that bounds the step's
#: limit (the automatic step is then 0.8 of it: at most 0.4 x the scheme's limit).
SCHEME_FRACTION = 0.5


@functools.lru_cache(maxsize=64)
def _flank_stability(model_file: str, K_n_per_m: float, C_ns_per_m: float | None,
                     bushing_step: str = "paper"):
    """:func:`exclusive_contacts_time_step` over :data:`FLANKS` of the bushing variant, once
    per process and (K, C); ``C_ns_per_m=None``: dampers implicit, which the limit does not
    depend on (the damping rule leaves implicit dampers out), so the 7 C of a K share it.

    ``bushing_step="scheme"`` (implicit dampers only): the paper's rules on the mesh with the
    bushings' stiffness left out, bounded by :data:`SCHEME_FRACTION` of the scheme's own
    limit of the full model with one flank (:func:`scheme_time_step_limit`)."""
    implicit = C_ns_per_m is None
    model = bushing_variant(_base_model(model_file), K_n_per_m, 1.0 if implicit else C_ns_per_m,
                            implicit_damping=implicit)
    lim = exclusive_contacts_time_step(model, [FLANKS])
    if bushing_step == "paper":
        return lim
    mesh = exclusive_contacts_time_step(bushing_variant(model, 0.0, 1.0, implicit_damping=True),
                                        [FLANKS])
    # a bound taken at half its value: 2 % and 26 stroke positions are ample
    own = min(scheme_time_step_limit(model.without_element(f), n_positions=26, rel_tol=0.02)
              for f in FLANKS)
    dt_max = min(mesh.dt_max_s, SCHEME_FRACTION * own)
    # only dt_max_s is replaced (what simulate's automatic step reads); the rule fields stay
    return dataclasses.replace(lim, dt_max_s=float(dt_max))


def bushing_variant(model, K_n_per_m: float, C_ns_per_m: float, implicit_damping: bool = False):
    """The model with every bushing at stiffness K and damping C (per bushing).

    Each shaft sits on two bushings acting in parallel, so each radial direction gets 2 K
    and 2 C (the model's elements hold the pair).

    Parameters
    ----------
    model : Model
        The gear-pair model (``params/models/adams_gear_pair.yaml``).
    K_n_per_m : float
        Bushing radial stiffness K of one bushing, N/m (1e3 N/mm = 1e6 N/m).
    C_ns_per_m : float
        Bushing radial damping C of one bushing, N s/m (1e3 N s/mm = 1e6 N s/m).
    implicit_damping : bool
        Take the bushing dampers with the central velocity in the FD step
        (``implicit_damping: true``, docs/model-format.md): the step is then set by the
        stiffnesses, not by the damping rule ``0.25 m / c``.

    Returns
    -------
    Model
    """
    for eid in BUSHINGS:
        model = model.with_params(eid, stiffness=2.0 * float(K_n_per_m), damping=2.0 * float(C_ns_per_m),
                                  implicit_damping=True if implicit_damping else None)
    return model


def design_point(K_n_per_m: float, C_ns_per_m: float, t_end_s: float = 5.0,
                 t_stable_s: float = 2.5, output_rate_hz: float = 2000.0,
                 model_file: str = GEAR_PAIR_MODEL, implicit_damping: bool = False,
                 exclusive_flanks: bool = False, bushing_step: str = "paper",
                 dt_s: float | None = None) -> dict:
    """One point of the design study / DOE: simulate and reduce to the table's quantities.

    Parameters
    ----------
    K_n_per_m, C_ns_per_m : float
        Bushing stiffness and damping per bushing, SI (N/m, N s/m).
    t_end_s : float
        Simulated time, s (the paper: 5 s).
    t_stable_s : float
        Start of the "revolution-stable" part for the RMS, s (the paper: 2.5 s).
    output_rate_hz : float
        Output sample rate, Hz (2000 = the paper's 0.5 ms output step).
    model_file : str
        The model file, repository-relative.
    implicit_damping : bool
        Bushing dampers implicit in the FD step (see :func:`bushing_variant`); Table 2's
        C up to 1e9 N s/mm needs it.
    exclusive_flanks : bool
        Take the automatic step from the stability limit with one flank closed at a time
        (:func:`machdyn.integrators.stability.exclusive_contacts_time_step` over
        :data:`FLANKS`: the backlash keeps the drive and the coast flank from being closed
        together), instead of both closed at once; at the DOE's levels this doubles the
        step for K <= 1e5 N/mm (5.7 -> 11.4 us, set by the mesh contact; K = 1e6 N/mm:
        6.6 us, K = 1e7 N/mm: 2.2 us, set by the bushings). Convergence against half
        that step: ``benchmarks/README.md`` (adams-gear Table 2 DOE).
    bushing_step : {"paper", "scheme"}
        With ``exclusive_flanks`` and ``implicit_damping``: ``"scheme"`` sets the step's limit
        by the paper's rules on the mesh alone (the bushings' stiffness left out: their modes
        are damped implicitly, and central differences with a central-velocity damper are
        stable to Omega dt = 2 at any damping), bounded by :data:`SCHEME_FRACTION` of the
        scheme's own limit of the whole model (bushings included). At K = 1e7 N/mm the step
        goes 2.2 -> 6.6 us, at 1e6 N/mm 6.6 -> 11.4 us; the softer rows keep 11.4 us.
        Convergence against half the step: ``benchmarks/README.md``. ``"paper"``: the
        paper's rules on the whole model.
    dt_s : float, optional
        Integration step [s] (default: automatic, 0.8 x the stability limit; a step above
        the limit is refused by :func:`machdyn.models.simulate`), e.g. half the automatic
        step for a convergence check.

    Returns
    -------
    dict
        ``omega2_rms_deg_s``, ``omega2_mean_deg_s``, ``omega2_std_deg_s`` [deg/s] over
        ``t >= t_stable_s``; ``omega2_kinematic_deg_s`` (mean input speed over the same part x rb1/rb2);
        ``max_separation_mm`` (largest centre-distance increase ``z2 - z1``);
        ``teeth_lost`` (lag of the wheel behind the kinematic angle at the end, in base
        pitches along the line of action); ``dt_s`` and ``wall_time_sim_s``.
    """
    model = bushing_variant(_base_model(str(model_file)), K_n_per_m, C_ns_per_m,
                            implicit_damping=bool(implicit_damping))
    if bushing_step not in ("paper", "scheme") or (
            bushing_step == "scheme" and not (exclusive_flanks and implicit_damping)):
        raise MachdynInputError(f"bushing_step {bushing_step!r} with exclusive_flanks="
                                f"{exclusive_flanks}, implicit_damping={implicit_damping}",
                                field="bushing_step",
                                fix="bushing_step is 'paper' or 'scheme'; 'scheme' needs "
                                    "exclusive_flanks and implicit_damping true")
    lim = None
    if exclusive_flanks:
        lim = _flank_stability(str(model_file), float(K_n_per_m),
                               None if implicit_damping else float(C_ns_per_m), bushing_step)
    t0 = time.perf_counter()
    res = simulate(model, float(t_end_s), output_rate_hz=float(output_rate_hz), stability=lim,
                   dt_s=None if dt_s is None else float(dt_s))
    wall = time.perf_counter() - t0
    t = np.asarray(res.time_s, float)
    dof = {d: i for i, d in enumerate(res.dof_ids)}
    pos, vel = res.position, res.velocity         # the two histories read (not all twelve)
    stats = omega2_statistics(t, vel[:, dof["theta2"]], float(t_stable_s))
    rb1, rb2, pb = _pitch_values()
    w1 = res.input_velocity[:, res.input_ids.index("theta1")]
    lag = (res.input_position[-1, res.input_ids.index("theta1")] * rb1
           - pos[-1, dof["theta2"]] * rb2)
    sep = pos[:, dof["z2"]] - pos[:, dof["z1"]]
    stable = t >= float(t_stable_s)
    return dict(stats, omega2_kinematic_deg_s=float(np.rad2deg(np.mean(w1[stable]) * rb1 / rb2)),
                max_separation_mm=float(1e3 * np.max(sep)), teeth_lost=float(lag / pb),
                dt_s=float(res.info["dt_s"]), wall_time_sim_s=float(wall))
