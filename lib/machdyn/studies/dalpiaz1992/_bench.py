"""The Dalpiaz & Maggiore (1992) virtual test bench: paper model, truth model, bench run.

SYNTHETIC DATA standing in for the paper's unpublished measurements
(docs/virtual-bench.md, docs/dalpiaz1992-reproduction.md):

* :func:`paper_model` -- the paper's reduced 3-dof model (Fig. 4(b), Eq. (3), Table 1;
  ``params/models/dalpiaz1992_3dof.yaml``) with the cam-roller backlash of a condition
  (g1' = 30 um "sound", 125 um "increased", Sect. 3.2) and seeded cam-profile deviations;
* :func:`truth_model` -- the richer mechanism of the bench (``params/models/
  dalpiaz1992_truth.yaml``): the paper model plus a flexibly mounted tool (the measured
  275-290 Hz resonance), a member-tip mode (1-4 kHz), its own cam-profile deviations
  (the model's RMS, own seed stream) and squeeze-film-locked rod bearings;
* :func:`run_bench` -- truth simulation at the bench simulation rate -> bearing forces ->
  :class:`machdyn.bench.CaseStructure` -> case acceleration; output-member acceleration;
  both through :class:`machdyn.bench.AcquisitionChain`; tach from the cam angle; a
  synthetic :class:`machdyn.io.Recording` (optionally written as CSV + sidecar).

Seeds: one integer ``seed`` per run; independent streams are derived from it with
``numpy.random.SeedSequence([seed, stream])`` (model profile, truth profile, case noise,
member noise). The condition is NOT part of any stream, so "sound" and "increased" with
the same seed share profile deviations and noise: the bench is frozen and only g1 changes
(Fig. 3).
"""
from __future__ import annotations

import dataclasses
import functools
import math
from dataclasses import dataclass, field

import numpy as np

from machdyn.bench import (BENCH_PARAMS_FILE, BENCH_SOURCE, AcquisitionChain, CaseStructure,
                           cam_angle_constant_speed, load_bench_params, tach_signal,
                           tach_times_from_angle, write_bench_recording)
from machdyn.errors import MachdynInputError
from machdyn.io import Recording
from machdyn.models import Dof, Element, Model, load_model, simulate
from machdyn.models.laws import FunctionLaw
from machdyn.models.reduction import reduce_lower_coordinate
from machdyn.params import load_table
from machdyn.paths import resolve

__all__ = ["BenchRun", "paper_model", "truth_model", "run_bench",
           "bench_case_structure", "bearing_forces", "RunVariability", "draw_run_variability",
           "CONDITIONS", "MODEL_FILE",
           "TRUTH_FILE", "TABLE1_FILE", "ADJUSTMENTS_FILE", "SETTLE_REVOLUTIONS"]

MODEL_FILE = "params/models/dalpiaz1992_3dof.yaml"
TRUTH_FILE = "params/models/dalpiaz1992_truth.yaml"
TABLE1_FILE = "params/dalpiaz1992_table1.yaml"
ADJUSTMENTS_FILE = "params/dalpiaz1992_model_adjustments.yaml"

#: condition -> Table 1 symbol of the cam-roller backlash g1' (30 / 125 um)
CONDITIONS = {"sound": "g1p_normal", "increased": "g1p_increased"}

#: revolutions simulated before the record starts and discarded (start-up transient)
SETTLE_REVOLUTIONS = 2

_STREAMS = {"model_profile": 0, "truth_profile": 1, "case_noise": 2, "member_noise": 3,
            "run_variability": 4}
_CAM_INPUT = "machdyn.kinematics:dalpiaz1992_cam_input"


def _stream_seed(seed: int, stream: str) -> int:
    """Independent integer seed of one random stream of a bench run."""
    return int(np.random.SeedSequence([int(seed), _STREAMS[stream]]).generate_state(1)[0])


def _check_seed(seed):
    if isinstance(seed, bool) or int(seed) != seed or seed < 0:
        raise MachdynInputError(f"seed must be a non-negative integer, got {seed!r}",
                                field="seed", fix="e.g. seed=0")
    return int(seed)


def _check_condition(condition):
    if condition not in CONDITIONS:
        raise MachdynInputError(f"unknown condition {condition!r}", field="condition",
                                fix=f"use one of {', '.join(CONDITIONS)}")
    return condition


def _check_speed(speed_rpm):
    rpm = float(speed_rpm)
    if not math.isfinite(rpm) or rpm <= 0:
        raise MachdynInputError(f"cam speed must be finite and > 0 rpm, got {speed_rpm!r}",
                                field="speed_rpm", fix="e.g. 500 (paper: 260-500 rpm)")
    return rpm


# ---------------------------------------------------------------------- models
@functools.lru_cache(maxsize=1)
def _base_model() -> Model:
    return load_model(resolve(MODEL_FILE))


@functools.lru_cache(maxsize=4)
def _table(path):
    return load_table(resolve(path))


def _reduced_backlash(condition) -> float:
    t1 = _table(TABLE1_FILE)
    return float(reduce_lower_coordinate(t1[CONDITIONS[condition]], t1["i"]))


def _with_cam(model: Model, *, speed_rpm, deviation_rms_m, correlation_rad, seed) -> Model:
    i = float(_table(TABLE1_FILE)["i"])
    law = FunctionLaw(target=_CAM_INPUT,
                      args={"speed_rpm": float(speed_rpm),
                            "deviation_rms_um": float(deviation_rms_m) * 1e6,
                            "correlation_deg": math.degrees(correlation_rad),
                            "seed": int(seed), "lever_ratio": i})
    return model.with_input("x0", law)


def paper_model(condition: str = "sound", *, speed_rpm: float = 500.0, seed: int = 0) -> Model:
    """The paper's 3-dof model for a backlash condition (Fig. 4(b), Eq. (3), Table 1).

    ``params/models/dalpiaz1992_3dof.yaml`` with the cam-roller backlash g1 = g1' i
    (Eq. (2)) of the condition and the cam input at ``speed_rpm`` with the model's
    "small random deviations" of the cam profile (Sect. 3.1; RMS and correlation from
    ``params/dalpiaz1992_model_adjustments.yaml``), seeded.

    Parameters
    ----------
    condition : {"sound", "increased"}
        g1' = 30 um (sound) or 125 um (artificially increased backlash), Table 1.
    speed_rpm : float
        Cam speed [rev/min] (paper: 500; tests 260-500).
    seed : int
        Run seed; the profile deviation uses its "model_profile" stream (the same for both
        conditions).

    Returns
    -------
    machdyn.models.Model
        Dofs x1, x2, y3; input x0; elements cam_roller, lever, rod, guide_friction.
    """
    condition = _check_condition(condition)
    rpm = _check_speed(speed_rpm)
    seed = _check_seed(seed)
    adj = _table(ADJUSTMENTS_FILE)
    m = _with_cam(_base_model(), speed_rpm=rpm, deviation_rms_m=adj["deviation_rms"],
                  correlation_rad=adj["deviation_correlation"],
                  seed=_stream_seed(seed, "model_profile"))
    return m.with_params("cam_roller", clearance_total=_reduced_backlash(condition))


def truth_model(condition: str = "sound", *, speed_rpm: float = 500.0, seed: int = 0,
                deviation_rms_m: float | None = None, oil_viscosity_factor: float = 1.0
                ) -> Model:
    """The bench's truth mechanism: the paper model plus what the real machine has.

    Edits of ``params/models/dalpiaz1992_truth.yaml`` (every value reconstructed) applied
    to :func:`paper_model`: the tool taken out of m3 and flexibly mounted on y3 (dof
    ``tool``, element ``tool_mount``: the measured 275-290 Hz resonance, Sect. 3.2), the
    member-tip mode (dof ``member_tip``, element ``tip_mount``, 1-4 kHz) carrying the
    output-member accelerometer, the truth cam-profile deviations (the model's RMS,
    its own "truth_profile" seed stream), and connecting-rod bearings locked by their oil squeeze
    film (clearance ``rod_clearance_effective`` = 2 um instead of Table 1's g2 = 60 um,
    which the paper model keeps; reasoning in the params file).

    Parameters
    ----------
    condition : {"sound", "increased"}
    speed_rpm : float
        Cam speed [rev/min].
    seed : int
        Run seed (profile deviations of the truth: stream "truth_profile").
    deviation_rms_m : float, optional
        RMS of the truth's cam-profile deviation [m] instead of the truth file's
        ``deviation_rms`` (0: the cam law alone; for studies of where the case energy
        comes from, docs/dalpiaz1992-reproduction.md §2).
    oil_viscosity_factor : float
        Factor on eta' of the cam-roller squeeze film, Eq. (1) [-] (run-to-run oil
        temperature, :class:`RunVariability`).

    Returns
    -------
    machdyn.models.Model
        Dofs x1, x2, y3, tool, member_tip.
    """
    m = paper_model(condition, speed_rpm=speed_rpm, seed=seed)
    tr = _table(TRUTH_FILE)
    dev = tr["deviation_rms"] if deviation_rms_m is None else float(deviation_rms_m)
    if not (math.isfinite(dev) and dev >= 0):
        raise MachdynInputError(f"deviation_rms_m must be finite and >= 0, got {deviation_rms_m!r}",
                                field="deviation_rms_m", fix="e.g. 1e-6 (1 um rms)")
    m = _with_oil_viscosity(m, oil_viscosity_factor)
    m = _with_cam(m, speed_rpm=float(speed_rpm), deviation_rms_m=dev,
                  correlation_rad=tr["deviation_correlation"],
                  seed=_stream_seed(int(seed), "truth_profile"))
    # lubricated rod journals: the squeeze film locks them, only the film-floor play is
    # left (rod_clearance_effective; the paper model keeps Table 1's g2 = 60 um)
    m = m.with_params("rod", clearance_total=tr["rod_clearance_effective"])
    m3 = m.dof("y3").mass
    m_rigid = m3 - tr["tool_mass"] - tr["tip_mass"]
    m = m.with_params("y3", mass=m_rigid)
    m = m.with_dof(Dof("tool", "translational", tr["tool_mass"]),
                   Element("tool_mount", "spring_damper", "y3", "tool",
                           {"stiffness": tr["tool_stiffness"],
                            "damping_q": tr["tool_damping_q"]}))
    m = m.with_dof(Dof("member_tip", "translational", tr["tip_mass"]),
                   Element("tip_mount", "spring_damper", "y3", "member_tip",
                           {"stiffness": tr["tip_stiffness"],
                            "damping_q": tr["tip_damping_q"]}))
    return dataclasses.replace(m, name="dalpiaz1992_truth",
                               description="virtual-bench truth mechanism (SYNTHETIC): "
                                           "paper 3-dof model + " + TRUTH_FILE)


# ---------------------------------------------------------------------- bench
def bench_case_structure(params=None, *, damping_factor: float = 1.0) -> CaseStructure:
    """The bench case structure (``params/dalpiaz1992_bench.yaml``, calibrated masses).

    Parameters
    ----------
    params : machdyn.params.ParamTable, optional
        Bench table (default: the repo's).
    damping_factor : float
        Factor on every modal damping ratio [-] (run-to-run variability of the bolted
        joints, :class:`RunVariability`); frequencies, masses and shapes unchanged.

    Returns
    -------
    machdyn.bench.CaseStructure
    """
    case = CaseStructure.from_params(load_bench_params() if params is None else params)
    if float(damping_factor) == 1.0:
        return case
    return CaseStructure([dataclasses.replace(m, damping_ratio=m.damping_ratio
                                              * float(damping_factor)) for m in case.modes])


#: bench-table keys of the run-to-run variability (relative standard deviations) and the
#: RunVariability field each one drives
_VARIABILITY_KEYS = {"speed_factor": "run_speed_sd",
                     "oil_viscosity_factor": "run_oil_viscosity_log_sd",
                     "case_damping_factor": "run_case_damping_log_sd",
                     "case_sensitivity_factor": "run_case_sensitivity_sd"}


@dataclass(frozen=True)
class RunVariability:
    """Conditions of one bench run that differ from run to run (SYNTHETIC).

    Sect. 2.2 of Dalpiaz & Maggiore (1992) compares indicators across test runs (sound
    vs artificially increased backlash; the backlash change needs the subassembly taken
    apart and reassembled). Between runs the bench then differs in (each value drawn by
    :func:`draw_run_variability` from ``params/dalpiaz1992_bench.yaml``, source notes
    there): the cam speed within the drive's regulation, the oil viscosity of the
    cam-roller squeeze film (Eq. (1)) through the oil temperature, the damping of the
    bolted case joints, and the sensitivity of the remounted case accelerometer. The
    nominal run (all factors 1) is the frozen bench of Fig. 3.

    Attributes
    ----------
    speed_factor : float
        Actual / nominal cam speed [-].
    oil_viscosity_factor : float
        Factor on eta' of the cam-roller squeeze film [-].
    case_damping_factor : float
        Factor on every case modal damping ratio [-].
    case_sensitivity_factor : float
        Gain of the case accelerometer relative to its calibration [-].
    """

    speed_factor: float = 1.0
    oil_viscosity_factor: float = 1.0
    case_damping_factor: float = 1.0
    case_sensitivity_factor: float = 1.0

    def __post_init__(self):
        for name in _VARIABILITY_KEYS:
            v = getattr(self, name)
            if not (isinstance(v, (int, float)) and math.isfinite(v) and v > 0):
                raise MachdynInputError(f"{name} must be a finite number > 0, got {v!r}",
                                        field=name, fix="factors are relative to nominal, e.g. 1.02")


def draw_run_variability(seed: int, condition: str, params=None) -> RunVariability:
    """Draw the run-to-run conditions of one bench run (seeded).

    Speed and sensitivity factors are ``1 + s z``, viscosity and damping factors
    ``exp(s z)`` (log-normal: positive, multiplicative), with ``z`` standard normal
    clipped to +-3 and ``s`` the table's ``run_speed_sd``, ``run_oil_viscosity_log_sd``,
    ``run_case_damping_log_sd``, ``run_case_sensitivity_sd``. The stream is
    ``SeedSequence([seed, 4, k])`` with ``k`` the index of the condition: each (seed,
    condition) is its own test run (the backlash change is a reassembly).

    Parameters
    ----------
    seed : int
        Run seed.
    condition : {"sound", "increased"}
    params : machdyn.params.ParamTable, optional
        Bench table (default: the repo's).

    Returns
    -------
    RunVariability
    """
    seed = _check_seed(seed)
    condition = _check_condition(condition)
    p = load_bench_params() if params is None else params
    k = list(CONDITIONS).index(condition)
    rng = np.random.default_rng(np.random.SeedSequence([seed, _STREAMS["run_variability"], k]))
    z = np.clip(rng.standard_normal(len(_VARIABILITY_KEYS)), -3.0, 3.0)
    sd = {f: float(p[key]) for f, key in _VARIABILITY_KEYS.items()}
    return RunVariability(
        speed_factor=float(1.0 + sd["speed_factor"] * z[0]),
        oil_viscosity_factor=float(np.exp(sd["oil_viscosity_factor"] * z[1])),
        case_damping_factor=float(np.exp(sd["case_damping_factor"] * z[2])),
        case_sensitivity_factor=float(1.0 + sd["case_sensitivity_factor"] * z[3]))


def _with_oil_viscosity(model: Model, factor: float) -> Model:
    """The model with eta' of the cam-roller squeeze film (Eq. (1)) multiplied by ``factor``."""
    if not (math.isfinite(float(factor)) and float(factor) > 0):
        raise MachdynInputError(f"oil_viscosity_factor must be finite and > 0, got {factor!r}",
                                field="oil_viscosity_factor", fix="e.g. 1.0 (nominal eta')")
    if float(factor) == 1.0:
        return model
    film = dict(model.element("cam_roller").params["squeeze_film"])
    film["viscosity"] = float(film["viscosity"]) * float(factor)
    return model.with_params("cam_roller", squeeze_film=film)


def bearing_forces(result, model: Model) -> dict:
    """Bearing forces of the mechanism that load the case [N], from a simulation.

    * ``lever_pin``: force on the lever pivot pin, (1 + i) F2 with F2 the condensed lever
      element force: the pin carries (1 + i) times the force at the upper lever end
      (first-class lever, the (1 + i)^2 compliance term of Eq. (2), Dalpiaz & Maggiore
      1992);
    * ``guide``: normal force of the prismatic pair, N = F_rod tan(psi(x2)) (signed; the
      rod is a two-force member, Sect. 3.1 and docs/reconstruction-dalpiaz1992.md).

    Parameters
    ----------
    result : machdyn.models.SimulationResult
    model : machdyn.models.Model
        The simulated model (paper or truth).

    Returns
    -------
    dict of str to numpy.ndarray
        ``{"lever_pin": ..., "guide": ...}`` at the result's time samples [N].
    """
    i = float(_table(TABLE1_FILE)["i"])
    tan_psi = _table(ADJUSTMENTS_FILE)["tan_rod_angle_of_x2"]
    x2 = result.coordinate("x2")
    return {"lever_pin": (1.0 + i) * result.force("lever"),
            "guide": result.force("rod") * np.interp(x2, tan_psi.x, tan_psi.y)}


@dataclass(frozen=True, eq=False)
class BenchRun:
    """One virtual-bench run (SYNTHETIC).

    Attributes
    ----------
    recording : machdyn.io.Recording
        ``synthetic=True``; channels ``case_acc`` [m/s^2] (case accelerometer next to the
        lever bearing), ``member_acc`` [m/s^2] (output member, dof ``y3``), ``tach`` [V]
        (role tach); ``fs_hz`` = bench ``fs_recording``; ``time_s`` from 0.
    true_case_acc, true_member_acc : numpy.ndarray
        Noise-free true accelerations at the recording instants (every D-th simulation
        sample, no anti-alias filter) [m/s^2].
    time_s : numpy.ndarray
        Recording times [s] (0 = first recorded sample).
    speed_rpm : float
        Actual cam speed of the run [rev/min] (the nominal one unless a
        :class:`RunVariability` changed it; the recording's ``speed_hz`` is the nominal).
    condition : str
    seed : int
    revolution_start_s : numpy.ndarray
        True times [s] at which the cam passes the tach position (0 deg, bottom of the
        stroke) inside the record.
    params_files : list of str
        Repo-relative parameter files used (provenance).
    forces : dict of str to numpy.ndarray
        True bearing forces ``lever_pin``, ``guide`` at the recording instants [N].
    info : dict
        ``fs_simulation_hz``, ``dt_s``, ``settle_revolutions``, ``record_start_s`` (time
        of the first recorded sample in the simulation), acquisition infos, path written,
        ``variability`` (the :class:`RunVariability` used), ``nominal_speed_rpm``.
    """

    recording: Recording
    true_case_acc: np.ndarray
    true_member_acc: np.ndarray
    time_s: np.ndarray
    speed_rpm: float
    condition: str
    seed: int
    revolution_start_s: np.ndarray
    params_files: list
    forces: dict = field(default_factory=dict)
    info: dict = field(default_factory=dict)


def run_bench(condition: str = "sound", *, speed_rpm: float = 500.0, n_revolutions: int = 20,
              seed: int = 0, write_to=None, settle_revolutions: int = SETTLE_REVOLUTIONS,
              variability=None) -> BenchRun:
    """Run the virtual test bench once (SYNTHETIC recording).

    The truth mechanism (:func:`truth_model`) is simulated at the bench simulation rate
    ``fs_simulation`` (102.4 kHz) for ``settle_revolutions + n_revolutions`` cam
    revolutions; its bearing forces (:func:`bearing_forces`) drive the case structure
    (:func:`bench_case_structure`); the case acceleration and the output-member
    acceleration go through their acquisition chains (``case_acc``, ``member_acc`` of
    ``params/dalpiaz1992_bench.yaml``); the tach is sampled from the true cam angle. The
    first ``settle_revolutions`` are then discarded from every channel (mechanism,
    case, filters and AC coupling all run through them).

    Parameters
    ----------
    condition : {"sound", "increased"}
        Cam-roller backlash g1' = 30 / 125 um (Table 1, Sect. 3.2).
    speed_rpm : float
        Constant cam speed [rev/min] (paper: 500; tests 260-500).
    n_revolutions : int
        Recorded revolutions (>= 1). 20 at 500 rpm = 2.4 s.
    seed : int
        Run seed: profile deviations and noise (same seed -> identical recording; the
        condition does not enter any random stream).
    write_to : str or Path, optional
        Also write the recording as CSV + JSON sidecar (``write_bench_recording``).
    settle_revolutions : int
        Revolutions simulated and discarded before the record (default 2: the mechanism
        starts at rest in the middle of its backlashes and the first rise settles it on
        its periodic motion; the revolution-to-revolution change of the case signal is
        at the noise level from the 2nd revolution on, tests/test_study_bench.py).
    variability : None, bool or RunVariability
        Run-to-run conditions. ``None``/``False`` (default): the nominal, frozen bench
        (Fig. 3: only g1 changes). ``True``: drawn by :func:`draw_run_variability` from
        ``seed`` and ``condition``. A :class:`RunVariability`: used as given. The cam
        then turns at ``speed_rpm x speed_factor`` (``BenchRun.speed_rpm``; the
        recording's nominal speed stays ``speed_rpm``); the other factors act on the
        truth's squeeze film, the case damping and the case sensor gain
        (``true_case_acc`` is the case motion before the sensor).

    Returns
    -------
    BenchRun
    """
    condition = _check_condition(condition)
    rpm = _check_speed(speed_rpm)
    seed = _check_seed(seed)
    if int(n_revolutions) != n_revolutions or n_revolutions < 1:
        raise MachdynInputError(f"n_revolutions must be an integer >= 1, got {n_revolutions!r}",
                                field="n_revolutions", fix="e.g. 20")
    if int(settle_revolutions) != settle_revolutions or settle_revolutions < 0:
        raise MachdynInputError(f"settle_revolutions must be an integer >= 0, got "
                                f"{settle_revolutions!r}", field="settle_revolutions",
                                fix="e.g. 2")
    p = load_bench_params()
    if variability is None or variability is False:
        var = RunVariability()
    elif variability is True:
        var = draw_run_variability(seed, condition, p)
    elif isinstance(variability, RunVariability):
        var = variability
    else:
        raise MachdynInputError(f"variability must be None, a bool or a RunVariability, got "
                                f"{variability!r}", field="variability",
                                fix="e.g. variability=True (drawn from the seed)")
    nominal_rpm = rpm
    rpm = rpm * var.speed_factor
    fs_sim, fs_rec = float(p["fs_simulation"]), float(p["fs_recording"])
    dec = int(round(fs_sim / fs_rec))
    period = 60.0 / rpm
    # first recorded sample: the first recording instant at or after the settle time
    k0 = int(math.ceil(settle_revolutions * period * fs_rec - 1e-9))
    n_rec = int(math.floor(n_revolutions * period * fs_rec + 1e-9))
    n_sim = (k0 + n_rec) * dec
    model = truth_model(condition, speed_rpm=rpm, seed=seed,
                        oil_viscosity_factor=var.oil_viscosity_factor)
    res = simulate(model, (n_sim + 2) / fs_sim, output_rate_hz=fs_sim)
    t_sim = res.time_s[:n_sim]
    forces = {k: v[:n_sim] for k, v in bearing_forces(res, model).items()}
    case = bench_case_structure(p, damping_factor=var.case_damping_factor)
    a_case = case.response(forces, fs_sim)["case"]
    a_member = res.coordinate("member_tip", "acceleration")[:n_sim]
    case_chain = AcquisitionChain.from_params(p, "case_acc")
    mem_chain = AcquisitionChain.from_params(p, "member_acc")
    rec_case, _, info_case = case_chain.record(a_case * var.case_sensitivity_factor, fs_sim,
                                               seed=_stream_seed(seed, "case_noise"))
    rec_mem, _, info_mem = mem_chain.record(a_member, fs_sim,
                                            seed=_stream_seed(seed, "member_noise"))
    sl = slice(k0, k0 + n_rec)
    t0 = k0 / fs_rec
    time_s = np.arange(n_rec) / fs_rec
    theta_sim = cam_angle_constant_speed(t_sim, rpm)
    tach = tach_signal(time_s + t0, theta_sim, angle_time_s=t_sim,
                       position_deg=math.degrees(p["tach_position"]),
                       pulse_width_deg=math.degrees(p["tach_pulse_width"]),
                       edge_width_deg=math.degrees(p["tach_edge_width"]),
                       amplitude_v=p["tach_amplitude"])
    rev = tach_times_from_angle(theta_sim, t_sim, position_deg=math.degrees(p["tach_position"]))
    rev = rev[(rev >= t0 - 1e-12) & (rev < t0 + n_rec / fs_rec)] - t0
    g1p = _table(TABLE1_FILE)[CONDITIONS[condition]]
    notes = (f"truth mechanism {TRUTH_FILE} on {MODEL_FILE}; condition {condition} "
             f"(g1' = {g1p * 1e6:.0f} um); {rpm:g} rpm; {settle_revolutions} settle "
             f"revolution(s) discarded")
    if var != RunVariability():
        notes += (f"; run-to-run variability: speed x{var.speed_factor:.4f}, oil viscosity "
                  f"x{var.oil_viscosity_factor:.3f}, case damping x{var.case_damping_factor:.3f}, "
                  f"case sensor gain x{var.case_sensitivity_factor:.4f}")
    channels = {"case_acc": (rec_case[sl], "acceleration", "m/s^2", None),
                "member_acc": (rec_mem[sl], "acceleration", "m/s^2", "y3")}
    written = None
    if write_to is not None:
        written = write_bench_recording(write_to, channels, fs_rec, tach=tach,
                                        speed_rpm=nominal_rpm,
                                        notes=notes, seed=seed, params_sha256=p.sha256)
    recording = _recording(channels, fs_rec, tach, nominal_rpm, notes, seed, p.sha256)
    info = {"fs_simulation_hz": fs_sim, "dt_s": res.info["dt_s"],
            "settle_revolutions": int(settle_revolutions), "record_start_s": t0,
            "decimation": dec, "case_acquisition": info_case, "member_acquisition": info_mem,
            "written": written, "variability": var, "nominal_speed_rpm": nominal_rpm}
    return BenchRun(recording=recording, true_case_acc=a_case[::dec][sl].copy(),
                    true_member_acc=a_member[::dec][sl].copy(), time_s=time_s,
                    speed_rpm=rpm, condition=condition, seed=seed, revolution_start_s=rev,
                    params_files=[MODEL_FILE, TABLE1_FILE, ADJUSTMENTS_FILE, TRUTH_FILE,
                                  BENCH_PARAMS_FILE],
                    forces={k: v[::dec][sl].copy() for k, v in forces.items()}, info=info)


def _recording(channels, fs_hz, tach, rpm, notes, seed, sha) -> Recording:
    """The in-memory twin of what :func:`write_bench_recording` writes."""
    data = {k: v[0] for k, v in channels.items()}
    quantities = {k: v[1] for k, v in channels.items()}
    units = {k: v[2] for k, v in channels.items()}
    dofs = {k: v[3] for k, v in channels.items()}
    data["tach"], quantities["tach"], units["tach"] = tach, "voltage", "V"
    provenance = (f"SYNTHETIC DATA - machdyn virtual test bench, not a measurement. "
                  f"seed={int(seed)}; bench params sha256={sha.lower()}. {notes}")
    return Recording.from_arrays(float(fs_hz), data, quantities=quantities, synthetic=True,
                                 source=BENCH_SOURCE, units=units, dofs=dofs,
                                 roles={"tach": "tach"}, speed_hz=rpm / 60.0,
                                 tach_channel="tach", notes=provenance)
