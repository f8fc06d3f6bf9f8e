"""Truth recordings of the diagnosis' out-of-sample suite (issue 13) — SYNTHETIC.

The suite is registered in ``params/suites/diagnose_oos_paper1.yaml`` (cases, seeds,
dev/test split, scoring rule, how a recording is made) before any change to the
diagnoser; this module only carries the registration out. It is written **independently
of** :mod:`machdyn.diagnose.hypotheses`: every effect is a :class:`machdyn.models.Model`
edit made here (or a law written here), never a hypothesis class, so the diagnoser cannot
win by recognising its own parametrisation.

How one recording is made (the file's ``truth_integration``):

1. truth = paper 1's model (Dalpiaz & Maggiore 1992, ``params/models/dalpiaz1992_3dof.yaml``)
   with a seeded **base perturbation** (cam law amplitude and phase, every mass, stiffness
   and damping constant by a few per cent: a model is never exact) and the case's effects;
2. ``settle_cycles`` whole cycles with the compiled FD kernel, then ``reference_cycles``
   cycles with the **reference path** (``solve_ivp`` LSODA, rtol 1e-9) from that settled
   state, repeated to ``cycles`` (the settled truth is cycle periodic; period 3 is kept);
3. the acquisition chain of :mod:`machdyn.bench` (elliptic anti-alias filter, ADC), with
   coloured noise (PSD ~ 1/f^alpha) of RMS ``effect RMS / snr_per_cycle`` and the case's
   non-synchronous interference tones.

The effect RMS (truth minus the truth without the effect, per sample) is computed with the
FD kernel: it only scales the noise.
"""
from __future__ import annotations

import dataclasses
import hashlib
import json
import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from machdyn.errors import MachdynInputError
from machdyn.models.laws import Law

__all__ = ["OOS_SUITE_FILE", "OosCase", "OosSuite", "load_oos_suite", "base_model", "truth_model",
           "truth_signal", "oos_recording", "null_case", "store_truths", "TRUTH_STORE",
           "EFFECT_KINDS", "NotGeneratable", "write_truth_manifest", "check_truth_manifest",
           "TRUTH_MANIFEST"]

OOS_SUITE_FILE = "params/suites/diagnose_oos_paper1.yaml"
#: simulation output rate of the truth, Hz (the chain decimates it to the recording rate)
_FS_SIM_FACTOR = 2

_TOP_KEYS = {"version", "registered", "model", "channel", "cycles", "settle_cycles",
             "acquisition", "noise_defaults", "truth_integration",
             "base_perturbation_defaults", "cases", "nulls"}
_CASE_KEYS = {"id", "split", "seed", "effects", "accept", "accept_ambiguous_with", "place",
              "family", "base_without", "base_constant_table", "interference"}


class NotGeneratable(MachdynInputError):
    """A registered effect the model core cannot express yet (scored ``not_generated``)."""


@dataclass(frozen=True)
class OosCase:
    """One registered case (see the suite file's header for every key)."""

    id: str
    split: str
    seed: int
    effects: tuple
    accept: tuple
    family: str
    accept_ambiguous_with: tuple = ()
    place: dict = field(default_factory=dict)
    base_without: str | None = None
    base_constant_table: dict | None = None
    interference: tuple = ()

    @property
    def is_null(self) -> bool:
        return self.family in ("no_effect", "null_param_off")


@dataclass(frozen=True)
class OosSuite:
    """The registered suite."""

    path: str
    version: int
    model_file: str
    channel: str
    cycles: int
    settle_cycles: int
    acquisition: dict
    noise: dict
    truth_integration: dict
    perturbation: dict
    cases: tuple
    nulls: dict
    raw: dict = field(repr=False, default_factory=dict)

    def case(self, case_id: str) -> OosCase:
        for c in self.cases:
            if c.id == case_id:
                return c
        raise MachdynInputError(f"no case {case_id!r} in {self.path}", file=self.path,
                                field="cases", fix=f"use one of {[c.id for c in self.cases]}")

    def split(self, name: str) -> tuple:
        return tuple(c for c in self.cases if c.split == name)


def load_oos_suite(path: str | Path = OOS_SUITE_FILE) -> OosSuite:
    """Read and check the registered suite file (unknown keys refused)."""
    from machdyn.params import load_yaml
    from machdyn.paths import resolve
    p = resolve(path)
    d = load_yaml(p)
    bad = set(d) - _TOP_KEYS
    if bad:
        raise MachdynInputError(f"unknown key(s) {sorted(bad)}", file=str(p), field="(top level)",
                                fix=f"use {sorted(_TOP_KEYS)}")
    cases = []
    for i, c in enumerate(d["cases"]):
        bad = set(c) - _CASE_KEYS
        if bad:
            raise MachdynInputError(f"unknown key(s) {sorted(bad)}", file=str(p),
                                    field=f"cases[{i}]", fix=f"use {sorted(_CASE_KEYS)}")
        for e in c.get("effects") or ():
            if e.get("kind") not in EFFECT_KINDS:
                raise MachdynInputError(f"unknown effect kind {e.get('kind')!r}", file=str(p),
                                        field=f"cases[{i}].effects", fix=f"use one of {sorted(EFFECT_KINDS)}")
        cases.append(OosCase(id=c["id"], split=c["split"], seed=int(c["seed"]),
                             effects=tuple(c.get("effects") or ()), accept=tuple(c.get("accept") or ()),
                             family=c["family"],
                             accept_ambiguous_with=tuple(c.get("accept_ambiguous_with") or ()),
                             place=dict(c.get("place") or {}), base_without=c.get("base_without"),
                             base_constant_table=c.get("base_constant_table"),
                             interference=tuple(c.get("interference") or ())))
    return OosSuite(path=str(p), version=int(d["version"]), model_file=d["model"],
                    channel=d["channel"], cycles=int(d["cycles"]),
                    settle_cycles=int(d["settle_cycles"]), acquisition=dict(d["acquisition"]),
                    noise=dict(d["noise_defaults"]), truth_integration=dict(d["truth_integration"]),
                    perturbation=dict(d["base_perturbation_defaults"]), cases=tuple(cases),
                    nulls=dict(d["nulls"]), raw=d)


# ------------------------------------------------------------------------ cam-law edits
@dataclass(frozen=True)
class _ScaledShiftedLaw(Law):
    """``x(t) = s * x_b(t + dt)``: a cam law off by a scale and a phase (a model is never exact)."""

    base: Law
    scale: float
    shift_s: float

    def evaluate(self, t_s):
        x, v, a = self.base.evaluate(np.asarray(t_s, dtype=float) + self.shift_s)
        return self.scale * x, self.scale * v, self.scale * a


@dataclass(frozen=True)
class _SpeedRippleLaw(Law):
    """The cam driven at ``omega(t) = Omega (1 + r sin(n Omega t + phi))``.

    The cam angle is ``theta = Omega t - (r/n)(cos(n Omega t + phi) - cos phi)``; with the
    base law ``x_b`` of the nominal time ``tau = theta / Omega``: ``x = x_b(tau)``,
    ``x' = x_b'(tau) tau'``, ``x'' = x_b''(tau) tau'^2 + x_b'(tau) tau''`` (chain rule).
    """

    base: Law
    omega_rad_s: float
    order: int
    ripple: float
    phase_rad: float

    def evaluate(self, t_s):
        t = np.asarray(t_s, dtype=float)
        w, n, r, ph = self.omega_rad_s, self.order, self.ripple, self.phase_rad
        arg = n * w * t + ph
        tau = t - (r / (n * w)) * (np.cos(arg) - math.cos(ph))
        dtau = 1.0 + r * np.sin(arg)
        ddtau = r * n * w * np.cos(arg)
        x, v, a = self.base.evaluate(tau)
        return x, v * dtau, a * dtau ** 2 + v * ddtau


@dataclass(frozen=True)
class _WavinessLaw(Law):
    """A cam-surface waviness of ``order`` lobes per revolution added to the lift."""

    base: Law
    omega_rad_s: float
    order: int
    amplitude_m: float
    phase_rad: float

    def evaluate(self, t_s):
        t = np.asarray(t_s, dtype=float)
        x, v, a = self.base.evaluate(t)
        wn = self.order * self.omega_rad_s
        s = np.sin(wn * t + self.phase_rad)
        c = np.cos(wn * t + self.phase_rad)
        A = self.amplitude_m
        return x + A * s, v + A * wn * c, a - A * wn * wn * s


# ------------------------------------------------------------------------ model edits
def _cycle_omega(model) -> float:
    law = model.inputs[0].law
    rpm = float(getattr(law, "args", {}).get("speed_rpm", 500.0))
    return 2.0 * math.pi * rpm / 60.0


def _scale_param(model, element_id, key, factor):
    v = model.element(element_id).params[key]
    if hasattr(v, "y"):  # a PositionTable
        v = dataclasses.replace(v, y=np.asarray(v.y) * factor)
    else:
        v = float(v) * factor
    return model.with_params(element_id, **{key: v})


def _perturb(model, pert: dict, rng: np.random.Generator):
    """The seeded base perturbation of a truth (the file's ``base_perturbation_defaults``)."""
    inp = model.inputs[0]
    omega = _cycle_omega(model)
    scale = 1.0 + float(pert["cam_law_amplitude"]) * rng.uniform(-1, 1)
    shift = math.radians(float(pert["cam_law_phase_deg"]) * rng.uniform(-1, 1)) / omega
    m = model.with_input(inp.id, _ScaledShiftedLaw(inp.law, scale, shift))
    for d in model.dofs:
        m = m.with_params(d.id, mass=d.mass * (1.0 + float(pert["masses"]) * rng.uniform(-1, 1)))
    for e in model.elements:
        if "stiffness" in e.params:
            m = _scale_param(m, e.id, "stiffness", 1.0 + float(pert["stiffness"]) * rng.uniform(-1, 1))
        if "damping_q" in e.params:
            m = _scale_param(m, e.id, "damping_q", 1.0 + float(pert["damping_q"]) * rng.uniform(-1, 1))
    return m


def _effect_clearance_scale(m, e):
    return _scale_param(m, e["element"], "clearance_total", float(e["factor"]))


def _effect_stiffness_scale(m, e):
    return _scale_param(m, e["element"], "stiffness", float(e["factor"]))


def _effect_damping_scale(m, e):
    return _scale_param(m, e["element"], "damping_q", float(e["factor"]))


def _effect_seal_force_scale(m, e):
    return _scale_param(m, e["element"], "seal_force", float(e["factor"]))


def _effect_hertz_coefficient_scale(m, e):
    from types import MappingProxyType
    hz = dict(m.element(e["element"]).params["hertz"])
    hz["coefficient"] = float(hz["coefficient"]) * float(e["factor"])
    return m.with_params(e["element"], hertz=MappingProxyType(hz))


def _effect_added_mode(m, e):
    """A resonator the model lacks: mass ``r m_host`` taken out of the host on a spring
    tuned to ``frequency_hz`` (uncoupled), damping ratio ``zeta`` (total mass unchanged)."""
    from machdyn.models.model import Dof, Element
    host = m.dof(e["on"])
    mt = float(e["mass_ratio"]) * host.mass
    k = mt * (2 * math.pi * float(e["frequency_hz"])) ** 2
    c = 2.0 * float(e["damping_ratio"]) * math.sqrt(k * mt)
    name = f"oos_mode_{e['on']}"
    m = m.with_params(host.id, mass=host.mass - mt)
    return m.with_dof(Dof(name, "translational", mt, position=host.position),
                      Element(f"{name}_mount", "spring_damper", host.id, name,
                              {"stiffness": k, "damping": c}))


def _effect_stiffness_table_tilt(m, e):
    """k(s) tilted linearly over its table: ``k (1 + r (s - s_mid)/(s_max - s_min))``."""
    k = m.element(e["element"]).params["stiffness"]
    x = np.asarray(k.x)
    tilt = 1.0 + float(e["relative_change_over_stroke"]) * (x - 0.5 * (x[0] + x[-1])) / (x[-1] - x[0])
    return m.with_params(e["element"], stiffness=dataclasses.replace(k, y=np.asarray(k.y) * tilt))


def _effect_speed_ripple(m, e):
    inp = m.inputs[0]
    return m.with_input(inp.id, _SpeedRippleLaw(inp.law, _cycle_omega(m), int(e["order"]),
                                                float(e["amplitude"]), math.radians(float(e["phase_deg"]))))


def _effect_profile_waviness(m, e):
    inp = m.inputs[0]
    return m.with_input(inp.id, _WavinessLaw(inp.law, _cycle_omega(m), int(e["order"]),
                                             float(e["amplitude_m"]), math.radians(float(e["phase_deg"]))))


def _effect_cubic_spring(m, e):
    """A hardening lever: a cubic spring in parallel, ``k3 (1 mm)^2 = ratio k1``."""
    from machdyn.elements.base import ELEMENT_TYPES
    if "nonlinear_spring" not in ELEMENT_TYPES:
        raise NotGeneratable("a cubic spring needs the core's nonlinear_spring element",
                             field="effects.cubic_spring", fix="land the nonlinear_spring element")
    from machdyn.models.model import Element
    el = m.element(e["element"])
    k1 = float(el.params["stiffness"])
    k3 = float(e["k3_over_k1_at_1mm"]) * k1 / 1e-6
    return m.with_element(Element(f"oos_cubic_{el.id}", "nonlinear_spring", el.a, el.b,
                                  {"coefficients": (0.0, 0.0, k3)}))


def _effect_stribeck_friction(m, e):
    """The friction on dof ``on`` follows a Stribeck curve instead of plain Coulomb.

    The friction element acting on the dof (paper 1: the guide's ``mu N + Fls``) gets the
    core's Stribeck option (``docs/model-format.md``): static level ``static_over_kinetic``
    times the kinetic one, falling to it over ``stribeck_velocity_m_s``; no viscous term.
    """
    from types import MappingProxyType
    els = [el for el in m.elements if el.type == "coulomb_friction" and el.b == e["on"]]
    if len(els) != 1:
        raise MachdynInputError(f"stribeck_friction needs one friction element on {e['on']!r}, "
                                f"found {len(els)}", field="effects.stribeck_friction.on",
                                fix="name a dof that carries exactly one coulomb_friction")
    return m.with_params(els[0].id, stribeck=MappingProxyType({
        "static_over_kinetic": float(e["static_over_kinetic"]),
        "velocity": float(e["stribeck_velocity_m_s"]), "viscous": 0.0}))


#: registered effect kind -> model edit ``(model, effect dict) -> Model``
EFFECT_KINDS = {
    "clearance_scale": _effect_clearance_scale,
    "stiffness_scale": _effect_stiffness_scale,
    "damping_scale": _effect_damping_scale,
    "seal_force_scale": _effect_seal_force_scale,
    "hertz_coefficient_scale": _effect_hertz_coefficient_scale,
    "added_mode": _effect_added_mode,
    "stiffness_table_tilt": _effect_stiffness_table_tilt,
    "speed_ripple": _effect_speed_ripple,
    "profile_waviness": _effect_profile_waviness,
    "cubic_spring": _effect_cubic_spring,
    "stribeck_friction": _effect_stribeck_friction,
}


def _base_edit(model, case: OosCase):
    """The engineer's omission applied to a model (``base_without``, ``base_constant_table``)."""
    if case.base_without:
        model = model.without_element(case.base_without)
    if case.base_constant_table:
        eid = case.base_constant_table["element"]
        k = model.element(eid).params["stiffness"]
        grid = np.linspace(k.x[0], k.x[-1], 201)
        model = model.with_params(eid, stiffness=float(np.mean(np.interp(grid, k.x, k.y))))
    return model


def _paper1(suite: OosSuite):
    from machdyn.models import load_model
    from machdyn.paths import resolve
    return load_model(resolve(suite.model_file))


def base_model(case: OosCase, suite: OosSuite):
    """The model the diagnosis starts from: paper 1's model (unperturbed) with the case's omission."""
    return _base_edit(_paper1(suite), case)


def truth_model(case: OosCase, suite: OosSuite, *, perturbation_seed: int | None = None,
                with_effects: bool = True):
    """The machine: perturbed paper-1 model + the case's effects.

    ``with_effects=False`` gives the truth *without* the effect (for the effect RMS): the
    perturbed model with the base's omission instead of the effect edits.
    """
    rng = np.random.default_rng(case.seed if perturbation_seed is None else perturbation_seed)
    m = _perturb(_paper1(suite), suite.perturbation, rng)
    if not with_effects:
        return _base_edit(m, case)
    for e in case.effects:
        m = EFFECT_KINDS[e["kind"]](m, e)
    return m


# ------------------------------------------------------------------------ simulation
def _channel_parts(suite):
    dof, what = suite.channel.split(".")
    return dof, {"acceleration": "acceleration", "velocity": "velocity",
                 "displacement": "position"}[what]


def _fd_signal(model, suite, n_cycles, fs):
    """Channel by the FD kernel after the settle cycles (for the effect RMS)."""
    from machdyn.models import simulate
    from scipy.interpolate import CubicSpline
    dof, what = _channel_parts(suite)
    f = _cycle_omega(model) / (2 * math.pi)
    t0 = suite.settle_cycles / f
    res = simulate(model, t0 + n_cycles / f + 4.0 / fs, output_rate_hz=fs)
    n = int(round(n_cycles / f * fs))
    return CubicSpline(res.time_s, res.coordinate(dof, what))(t0 + np.arange(n) / fs)


def truth_signal(model, suite: OosSuite, fs_hz: float) -> np.ndarray:
    """``reference_cycles`` settled cycles of the truth by the reference path, at ``fs_hz``."""
    from machdyn.models import simulate
    from scipy.interpolate import CubicSpline
    ti = suite.truth_integration
    if ti.get("settle") != "fd_kernel" or ti.get("recorded") != "reference":
        raise MachdynInputError("only settle: fd_kernel, recorded: reference is implemented",
                                file=suite.path, field="truth_integration", fix="use those")
    dof, what = _channel_parts(suite)
    f = _cycle_omega(model) / (2 * math.pi)
    t0 = suite.settle_cycles / f
    settled = simulate(model, t0, output_rate_hz=fs_hz, state_times_s=[t0])
    state = settled.info["states"][0]
    n_ref = int(ti["reference_cycles"])
    t1 = t0 + n_ref / f + 8.0 / fs_hz
    res = simulate(model, t1, method="reference", initial_state=state, output_rate_hz=fs_hz,
                   reference_method="LSODA", rtol=1e-9)
    n = int(round(n_ref / f * fs_hz))
    return CubicSpline(res.time_s, res.coordinate(dof, what))(t0 + np.arange(n) / fs_hz)


def _cache_key(case, suite, extra) -> str:
    from machdyn.paths import resolve
    h = hashlib.sha256()
    h.update(json.dumps({"case": dataclasses.asdict(case), "suite": {
        k: suite.raw[k] for k in ("version", "cycles", "settle_cycles", "acquisition", "channel",
                                  "noise_defaults", "truth_integration", "base_perturbation_defaults")},
        "extra": extra}, sort_keys=True, default=str).encode())
    h.update(Path(resolve(suite.model_file)).read_bytes())
    # deliberately not the element/integrator sources: the stored truths are data (a
    # recording of the machine), regenerated only when the case or the model file changes;
    # tests/test_oos_truth.py (slow) regenerates one and compares it with the stored one
    return h.hexdigest()[:20]


def _cached_truth(model, case, suite, fs_sim, cache_dir, key_extra):
    if cache_dir is None:
        return truth_signal(model, suite, fs_sim)
    from machdyn.io.atomic import atomic_write_bytes
    from machdyn.paths import resolve
    cache_dir = Path(resolve(cache_dir))
    key = _cache_key(case, suite, key_extra)
    f = cache_dir / f"{case.id}-{key}.npy"
    if f.exists():
        return np.load(f).astype(float)
    y = truth_signal(model, suite, fs_sim)
    import io
    buf = io.BytesIO()
    np.save(buf, y.astype(np.float32))
    cache_dir.mkdir(parents=True, exist_ok=True)
    atomic_write_bytes(f, buf.getvalue())
    return y


#: where the reference-path truths are stored (committed data: ~10-15 s of solve_ivp per cycle)
TRUTH_STORE = "data/synthetic/oos_paper1"
#: sha256 of every stored truth (``{file name: sha256}``), next to them
TRUTH_MANIFEST = "manifest.json"


def _sha256(path) -> str:
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def write_truth_manifest(store=TRUTH_STORE) -> dict:
    """Write ``manifest.json`` (sha256 of every ``*.npy`` truth of the store), atomically."""
    from machdyn.io.atomic import atomic_write_text
    from machdyn.paths import resolve
    d = Path(resolve(store))
    man = {p.name: _sha256(p) for p in sorted(d.glob("*.npy"))}
    atomic_write_text(d / TRUTH_MANIFEST, json.dumps(man, indent=1, sort_keys=True) + "\n")
    return man


def check_truth_manifest(store=TRUTH_STORE) -> dict:
    """The manifest, after checking that it lists exactly the stored truths with their sha256.

    Raises
    ------
    MachdynInputError
        A truth missing from the manifest, a listed file missing, or a sha256 mismatch.
    """
    from machdyn.paths import resolve
    d = Path(resolve(store))
    mf = d / TRUTH_MANIFEST
    if not mf.exists():
        raise MachdynInputError("no truth manifest", file=str(mf), field="(file)",
                                fix="run machdyn.bench._oos_truth.write_truth_manifest()")
    man = json.loads(mf.read_text())
    files = {p.name for p in d.glob("*.npy")}
    if set(man) != files:
        raise MachdynInputError(f"manifest and store differ: {sorted(set(man) ^ files)}",
                                file=str(mf), field="(keys)",
                                fix="regenerate the manifest after adding truths")
    for name, sha in man.items():
        if _sha256(d / name) != sha:
            raise MachdynInputError(f"sha256 of {name} is not the manifest's", file=str(mf),
                                    field=name, fix="restore the committed truth (git checkout)")
    return man


def oos_recording(case: OosCase, suite: OosSuite, *, cache_dir=TRUTH_STORE,
                  null_index: int | None = None):
    """The **synthetic** recording of one case (or of null ``null_index`` of the null pool).

    Returns
    -------
    (Model, machdyn.io.Recording, dict)
        The base model, the recording (channel ``"signal"``, ``synthetic=True``) and the
        numbers of its making: ``effect_rms``, ``noise_rms``, ``single_cycle_snr``,
        ``interference`` (Hz, amplitude), ``perturbation_seed``, ``noise_seed``.
    """
    from machdyn.bench import AcquisitionChain
    from machdyn.bench import quantise
    from machdyn.bench._acquisition import _pink
    from machdyn.io import Recording
    acq = suite.acquisition
    fs = float(acq["rate_hz"])
    fs_sim = fs * _FS_SIM_FACTOR
    if null_index is None:
        pert_seed, noise_seed = case.seed, case.seed + 7919
    else:
        pool = int(suite.truth_integration["null_truth_pool"])
        pert_seed = int(suite.nulls["seed_start"]) + null_index % pool
        noise_seed = int(suite.nulls["seed_start"]) + 100000 + null_index
    truth = truth_model(case, suite, perturbation_seed=pert_seed)
    base = base_model(case, suite)
    periodic = _cached_truth(truth, case if null_index is None else dataclasses.replace(
        case, id=f"null{null_index % int(suite.truth_integration['null_truth_pool'])}", seed=pert_seed),
        suite, fs_sim, cache_dir, {"pert_seed": pert_seed})
    n_ref = int(suite.truth_integration["reference_cycles"])
    reps = int(math.ceil(suite.cycles / n_ref))
    f_cyc = _cycle_omega(truth) / (2 * math.pi)
    n_sim = int(round(suite.cycles / f_cyc * fs_sim))
    y_true = np.tile(periodic, reps)[:n_sim]
    chain = AcquisitionChain(fs_out_hz=fs, antialias_cutoff_hz=float(acq["antialias_hz"]))
    y, _, _ = chain.record(y_true, fs_sim)
    cycle_rms = float(np.sqrt(np.mean(y ** 2)))
    if case.is_null and not case.effects:
        eff = 0.0
    else:
        a = _fd_signal(truth, suite, 2, fs)
        b = _fd_signal(truth_model(case, suite, perturbation_seed=pert_seed, with_effects=False),
                       suite, 2, fs)
        eff = float(np.sqrt(np.mean((a - b) ** 2)))
    if case.is_null:
        noise_rms = float(suite.noise["null_noise_rms_relative_to_cycle_rms"]) * cycle_rms
    else:
        noise_rms = eff / float(suite.noise["snr_per_cycle"])
    rng = np.random.default_rng(noise_seed)
    y = y + _pink(rng, y.size, noise_rms, float(suite.noise["alpha"]))
    t = np.arange(y.size) / fs
    tones = []
    for k, tone in enumerate(case.interference):
        amp = (float(tone["ratio_to_effect_rms"]) * eff if "ratio_to_effect_rms" in tone
               else float(tone["ratio_to_cycle_rms"]) * cycle_rms)
        y = y + amp * np.sin(2 * np.pi * float(tone["hz"]) * t + 0.7 * (k + 1))
        tones.append((float(tone["hz"]), amp))
    y, n_clip, lsb = quantise(y, int(acq["adc_bits"]), float(acq["adc_range_m_s2"]))
    dof, _ = _channel_parts(suite)
    what = suite.channel.split(".")[1]
    rec = Recording.from_arrays(
        fs, {"signal": y}, quantities={"signal": what}, dofs={"signal": dof}, synthetic=True,
        source=(f"machdyn out-of-sample suite v{suite.version} case {case.id}"
                + ("" if null_index is None else f" null {null_index}")
                + f": perturbed truth (seed {pert_seed}), reference path, coloured noise "
                  f"{noise_rms:.4g} (seed {noise_seed})"),
        speed_hz=f_cyc)
    info = {"effect_rms": eff, "noise_rms": noise_rms, "cycle_rms": cycle_rms,
            "single_cycle_snr": (eff / noise_rms) if noise_rms > 0 else float("nan"),
            "interference": tones, "perturbation_seed": pert_seed, "noise_seed": noise_seed,
            "adc_clipped": int(n_clip), "adc_lsb": float(lsb)}
    return base, rec, info


def null_case(suite: OosSuite) -> OosCase:
    """The case of the suite's null recordings (paper 1's model is the whole truth)."""
    return OosCase(id="null", split=str(suite.nulls.get("split", "test")),
                   seed=int(suite.nulls["seed_start"]), effects=(), accept=(), family="no_effect")


def store_truths(suite: OosSuite, *, case_ids=None, nulls: bool = True, progress: bool = True,
                 store=TRUTH_STORE) -> list:
    """Generate (or find) every stored reference-path truth of the suite.

    Returns the list of ``(name, seconds)``; cases whose effect cannot be generated yet
    (:class:`NotGeneratable`) are listed with ``None``.
    """
    import time
    from tqdm.auto import tqdm
    todo = [c for c in suite.cases if case_ids is None or c.id in case_ids]
    jobs = [(c, None) for c in todo]
    if nulls:
        jobs += [(null_case(suite), k) for k in range(int(suite.truth_integration["null_truth_pool"]))]
    out = []
    for c, k in tqdm(jobs, disable=not progress, desc="out-of-sample truths", unit="truth"):
        t0 = time.perf_counter()
        try:
            oos_recording(c, suite, cache_dir=store, null_index=k)
        except NotGeneratable:
            out.append((c.id, None))
            continue
        out.append((c.id if k is None else f"null{k}", time.perf_counter() - t0))
    return out
