"""Null recordings of the diagnosis on paper 1's mechanism (issue 13 section 5) — SYNTHETIC.

The suite is registered in ``params/suites/diagnose_nulls_paper1.yaml`` (perturbations with
their stated uncertainties, seeds, chain, alpha and decision rule) before any null was run;
this module only carries the registration out. A null is paper 1's model (Dalpiaz &
Maggiore 1992, ``params/models/dalpiaz1992_3dof.yaml``) with every base parameter drawn
within its stated uncertainty, integrated with the compiled FD kernel and recorded through
the out-of-sample suite's chain (:mod:`machdyn.bench._oos_truth`: the cam-law edit and the
settled-signal helper are reused from there; the chain is :class:`machdyn.bench.AcquisitionChain`).

* :func:`load_null_suite` reads and checks the file (unknown keys, NaN refused);
* :func:`null_recording` / :func:`base_off_recording` make one recording deterministically;
* :func:`run_null` runs the detection stage (``diagnose(..., max_steps=0)``) on null ``k``;
  :func:`run_nulls` many of them, :func:`null_rate_summary` the false-alarm rate with its
  Clopper–Pearson interval, also split by the perturbation that was largest.

The §5b base-off cases are scored (full diagnosis) by
:mod:`machdyn.studies.dalpiaz1992._null_scores`.
"""
from __future__ import annotations

import math
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from machdyn.errors import MachdynInputError

__all__ = ["NULL_SUITE_FILE", "NullSuite", "Perturbation", "BaseOffCase", "load_null_suite",
           "draw_perturbation", "apply_target", "read_target", "perturbed_model",
           "null_recording", "base_off_recording", "run_null", "run_nulls",
           "null_rate_summary"]

NULL_SUITE_FILE = "params/suites/diagnose_nulls_paper1.yaml"

_TOP_KEYS = {"version", "registered", "model", "channel", "cycles", "settle_cycles",
             "acquisition", "truth_integration", "noise", "diagnose_seed", "alpha", "nulls",
             "perturbations", "base_off"}
_PERT_KEYS = {"id", "target", "u", "relative", "distribution", "source"}
_OFF_KEYS = {"id", "seed", "target", "factor", "accept", "place"}
_NOISE_KEYS = {"alpha", "rms_relative_to_cycle_rms", "interference_tones",
               "tone_ratio_to_cycle_rms", "tone_hz", "tone_min_distance_to_harmonic"}
_ACQ_KEYS = {"rate_hz", "antialias_hz", "adc_bits", "adc_range_m_s2"}
_NULLS_KEYS = {"count", "seed_start", "rule", "interval"}


@dataclass(frozen=True)
class Perturbation:
    """One perturbed base parameter: ``target`` drawn within ``+- u`` (relative or absolute)."""

    id: str
    target: str
    u: float
    relative: bool
    distribution: str
    source: str


@dataclass(frozen=True)
class BaseOffCase:
    """A §5b case: the base model with ``target`` scaled by ``factor``, nothing else."""

    id: str
    seed: int
    target: str
    factor: float
    accept: tuple
    place: dict


@dataclass(frozen=True)
class NullSuite:
    """The registered null suite (see the file's header for every key)."""

    path: str
    version: int
    model_file: str
    channel: str
    cycles: int
    settle_cycles: int
    acquisition: dict
    noise: dict
    diagnose_seed: int
    alpha: float
    count: int
    seed_start: int
    output_rate_factor: int
    perturbations: tuple
    base_off: tuple
    raw: dict = field(repr=False, default_factory=dict)

    def case(self, case_id: str) -> BaseOffCase:
        for c in self.base_off:
            if c.id == case_id:
                return c
        raise MachdynInputError(f"no base_off case {case_id!r}", file=self.path, field="base_off",
                                fix=f"use one of {[c.id for c in self.base_off]}")


def _bad(msg, path, fld, fix):
    return MachdynInputError(msg, file=str(path), field=fld, fix=fix)


def _finite(x, path, fld, *, positive=False):
    try:
        v = float(x)
    except (TypeError, ValueError):
        raise _bad(f"{x!r} is not a number", path, fld, "give a finite number") from None
    if not math.isfinite(v) or (positive and v <= 0):
        raise _bad(f"{x!r} is not a finite{' positive' if positive else ''} number", path, fld,
                   "give a finite" + (" positive" if positive else "") + " number")
    return v


def _check_keys(d, allowed, path, fld):
    if not isinstance(d, dict):
        raise _bad(f"expected a mapping, got {type(d).__name__}", path, fld, f"use keys {sorted(allowed)}")
    bad = set(d) - allowed
    if bad:
        raise _bad(f"unknown key(s) {sorted(bad)}", path, fld, f"use {sorted(allowed)}")
    missing = allowed - set(d) - {"source", "place"}
    if missing:
        raise _bad(f"missing key(s) {sorted(missing)}", path, fld, f"give {sorted(missing)}")


def load_null_suite(path: str | Path = NULL_SUITE_FILE) -> NullSuite:
    """Read and check the registered null suite.

    Raises
    ------
    MachdynInputError
        An unknown or missing key, a non-finite number (NaN, inf) or a non-positive
        uncertainty, an unknown distribution, or a target the model does not have — naming
        the file and the field.
    """
    from machdyn.params import load_yaml
    from machdyn.paths import resolve
    p = resolve(path)
    d = load_yaml(p)
    _check_keys(d, _TOP_KEYS, p, "(top level)")
    _check_keys(d["noise"], _NOISE_KEYS, p, "noise")
    _check_keys(d["acquisition"], _ACQ_KEYS, p, "acquisition")
    _check_keys(d["nulls"], _NULLS_KEYS, p, "nulls")
    for k in ("alpha", "rms_relative_to_cycle_rms", "tone_ratio_to_cycle_rms",
              "tone_min_distance_to_harmonic"):
        _finite(d["noise"][k], p, f"noise.{k}")
    for i, f in enumerate(d["noise"]["tone_hz"]):
        _finite(f, p, f"noise.tone_hz[{i}]", positive=True)
    for k in _ACQ_KEYS:
        _finite(d["acquisition"][k], p, f"acquisition.{k}", positive=True)
    alpha = _finite(d["alpha"], p, "alpha", positive=True)
    if alpha >= 1:
        raise _bad(f"alpha = {alpha} is not a rate", p, "alpha", "give 0 < alpha < 1")
    perts = []
    for i, e in enumerate(d["perturbations"]):
        fld = f"perturbations[{i}]"
        _check_keys(e, _PERT_KEYS, p, fld)
        if e["distribution"] not in ("uniform", "normal"):
            raise _bad(f"unknown distribution {e['distribution']!r}", p, f"{fld}.distribution",
                       "use uniform or normal")
        perts.append(Perturbation(str(e["id"]), str(e["target"]),
                                  _finite(e["u"], p, f"{fld}.u", positive=True),
                                  bool(e["relative"]), str(e["distribution"]), str(e.get("source", ""))))
    offs = []
    for i, e in enumerate(d["base_off"]):
        fld = f"base_off[{i}]"
        _check_keys(e, _OFF_KEYS, p, fld)
        offs.append(BaseOffCase(str(e["id"]), int(e["seed"]), str(e["target"]),
                                _finite(e["factor"], p, f"{fld}.factor", positive=True),
                                tuple(e["accept"]), dict(e.get("place") or {})))
    ti = d["truth_integration"]
    if ti.get("kernel") != "fd_compiled":
        raise _bad(f"truth_integration.kernel {ti.get('kernel')!r}", p, "truth_integration.kernel",
                   "only fd_compiled is implemented")
    suite = NullSuite(path=str(p), version=int(d["version"]), model_file=str(d["model"]),
                      channel=str(d["channel"]), cycles=int(d["cycles"]),
                      settle_cycles=int(d["settle_cycles"]), acquisition=dict(d["acquisition"]),
                      noise=dict(d["noise"]), diagnose_seed=int(d["diagnose_seed"]), alpha=alpha,
                      count=int(d["nulls"]["count"]), seed_start=int(d["nulls"]["seed_start"]),
                      output_rate_factor=int(ti.get("output_rate_factor", 2)),
                      perturbations=tuple(perts), base_off=tuple(offs), raw=d)
    base = _paper1(suite)
    for i, pt in enumerate(perts):
        _check_target(base, pt.target, p, f"perturbations[{i}].target")
    for i, c in enumerate(offs):
        _check_target(base, c.target, p, f"base_off[{i}].target")
    return suite


def _paper1(suite: NullSuite):
    from machdyn.models import load_model
    from machdyn.paths import resolve
    return load_model(resolve(suite.model_file))


# ------------------------------------------------------------------------ targets
def _check_target(model, target, path, fld):
    try:
        read_target(model, target)
    except (KeyError, ValueError, AttributeError) as exc:
        raise _bad(f"target {target!r} is not a parameter of the model ({exc})", path, fld,
                   "use element.param, element.group.key, dof.mass, cam.amplitude or cam.phase_deg") from None


def read_target(model, target: str):
    """The model's current value of ``target`` (a float; a position table: its mean y;
    ``cam.amplitude`` / ``cam.phase_deg``: the cam law's scale / shift in deg of cam angle)."""
    from machdyn.bench._oos_truth import _ScaledShiftedLaw, _cycle_omega
    parts = target.split(".")
    if parts[0] == "cam":
        law = model.inputs[0].law
        if parts[1] == "amplitude":
            return float(law.scale) if isinstance(law, _ScaledShiftedLaw) else 1.0
        if parts[1] == "phase_deg":
            return (math.degrees(float(law.shift_s) * _cycle_omega(model))
                    if isinstance(law, _ScaledShiftedLaw) else 0.0)
        raise KeyError(parts[1])
    if len(parts) == 2 and parts[1] == "mass" and parts[0] in {dd.id for dd in model.dofs}:
        return float(model.dof(parts[0]).mass)
    el = model.element(parts[0])
    v = el.params[parts[1]]
    if len(parts) == 3:
        v = v[parts[2]]
    elif len(parts) != 2:
        raise ValueError("too many dots")
    if hasattr(v, "y"):
        return float(np.mean(v.y))
    return float(v)


def apply_target(model, target: str, factor: float = 1.0, delta: float = 0.0):
    """``model`` with ``target`` multiplied by ``factor`` (``cam.phase_deg``: shifted by
    ``delta`` deg of cam angle), through the public Model API."""
    from types import MappingProxyType
    from machdyn.bench._oos_truth import _ScaledShiftedLaw, _cycle_omega, _scale_param
    parts = target.split(".")
    if parts[0] == "cam":
        inp = model.inputs[0]
        law = inp.law
        base, scale, shift = ((law.base, law.scale, law.shift_s) if isinstance(law, _ScaledShiftedLaw)
                              else (law, 1.0, 0.0))
        if parts[1] == "amplitude":
            scale *= float(factor)
        else:
            shift += math.radians(float(delta)) / _cycle_omega(model)
        return model.with_input(inp.id, _ScaledShiftedLaw(base, scale, shift))
    if len(parts) == 2 and parts[1] == "mass" and parts[0] in {dd.id for dd in model.dofs}:
        return model.with_params(parts[0], mass=model.dof(parts[0]).mass * float(factor))
    if len(parts) == 2:
        return _scale_param(model, parts[0], parts[1], float(factor))
    group = dict(model.element(parts[0]).params[parts[1]])
    group[parts[2]] = float(group[parts[2]]) * float(factor)
    return model.with_params(parts[0], **{parts[1]: MappingProxyType(group)})


def draw_perturbation(suite: NullSuite, rng: np.random.Generator) -> dict:
    """One standardised draw per perturbation (``{id: z}``, ``|z| <= 1`` for uniform; the
    change is ``u z``), in the file's order."""
    out = {}
    for pt in suite.perturbations:
        out[pt.id] = float(rng.uniform(-1.0, 1.0) if pt.distribution == "uniform"
                           else rng.standard_normal())
    return out


def perturbed_model(suite: NullSuite, z: dict, model=None):
    """Paper 1's model with every perturbation applied: relative ``x (1 + u z)``, absolute
    ``x + u z``."""
    m = _paper1(suite) if model is None else model
    for pt in suite.perturbations:
        if pt.relative:
            m = apply_target(m, pt.target, factor=1.0 + pt.u * z[pt.id])
        else:
            m = apply_target(m, pt.target, delta=pt.u * z[pt.id])
    return m


# ------------------------------------------------------------------------ recordings
def _tones(suite: NullSuite, rng, f_cyc):
    nz = suite.noise
    lo, hi = (float(v) for v in nz["tone_hz"])
    out = []
    for _ in range(int(nz["interference_tones"])):
        while True:
            f = float(rng.uniform(lo, hi))
            r = f / f_cyc
            if abs(r - round(r)) >= float(nz["tone_min_distance_to_harmonic"]):
                break
        out.append((f, float(rng.uniform(0.0, 2.0 * math.pi))))
    return out


def _record(suite: NullSuite, truth, rng, label: str):
    """The recording of a truth model: FD kernel, chain, pink noise, tones, ADC."""
    from machdyn.bench import AcquisitionChain, quantise
    from machdyn.bench._acquisition import _pink
    from machdyn.bench._oos_truth import _channel_parts, _cycle_omega, _fd_signal
    from machdyn.io import Recording
    acq = suite.acquisition
    fs = float(acq["rate_hz"])
    fs_sim = fs * suite.output_rate_factor
    f_cyc = _cycle_omega(truth) / (2 * math.pi)
    y_true = _fd_signal(truth, suite, suite.cycles, fs_sim)
    chain = AcquisitionChain(fs_out_hz=fs, antialias_cutoff_hz=float(acq["antialias_hz"]))
    y, _, _ = chain.record(y_true, fs_sim)
    cycle_rms = float(np.sqrt(np.mean(y ** 2)))
    tones = _tones(suite, rng, f_cyc)
    noise_rms = float(suite.noise["rms_relative_to_cycle_rms"]) * cycle_rms
    y = y + _pink(rng, y.size, noise_rms, float(suite.noise["alpha"]))
    t = np.arange(y.size) / fs
    amp = float(suite.noise["tone_ratio_to_cycle_rms"]) * cycle_rms
    for f, ph in tones:
        y = y + amp * np.sin(2 * np.pi * f * t + ph)
    y, n_clip, _ = quantise(y, int(acq["adc_bits"]), float(acq["adc_range_m_s2"]))
    dof, what = _channel_parts(suite)
    rec = Recording.from_arrays(
        fs, {"signal": y}, quantities={"signal": suite.channel.split(".")[1]}, dofs={"signal": dof},
        synthetic=True, speed_hz=f_cyc,
        source=(f"machdyn null suite v{suite.version} {label}: FD-kernel truth, coloured noise "
                f"{noise_rms:.4g}, tones {[round(f, 2) for f, _ in tones]} Hz"))
    info = {"cycle_rms": cycle_rms, "noise_rms": noise_rms, "tones_hz": [f for f, _ in tones],
            "tone_amplitude": amp, "adc_clipped": int(n_clip)}
    return rec, info


def null_recording(suite: NullSuite, k: int):
    """Null ``k``: ``(base model, recording, info)``; ``info["z"]`` the standardised draws.

    Everything is drawn from ``numpy.random.default_rng([seed_start, k])`` in a fixed order
    (perturbation, tones, noise): the same ``k`` gives the same samples, bit for bit.
    """
    if not 0 <= int(k):
        raise MachdynInputError(f"null index {k} < 0", file=suite.path, field="nulls.count",
                                fix="use 0 <= k < count")
    rng = np.random.default_rng([suite.seed_start, int(k)])
    z = draw_perturbation(suite, rng)
    base = _paper1(suite)
    truth = perturbed_model(suite, z, base)
    rec, info = _record(suite, truth, rng, f"null {k}")
    info["z"] = z
    return base, rec, info


def base_off_recording(suite: NullSuite, case: BaseOffCase):
    """A §5b recording: the base model with the case's one parameter off; ``(base, rec, info)``."""
    base = _paper1(suite)
    truth = apply_target(base, case.target, factor=case.factor)
    rng = np.random.default_rng([suite.seed_start, case.seed])
    rec, info = _record(suite, truth, rng, f"base_off {case.id}")
    return base, rec, info


# ------------------------------------------------------------------------ detection stage
def _largest(suite: NullSuite, z: dict) -> str:
    return max(suite.perturbations, key=lambda pt: abs(z[pt.id])).id


def run_null(suite: NullSuite, k: int) -> dict:
    """The detection stage on null ``k``: verdict, false alarm (registered rule), seconds."""
    from machdyn.diagnose import diagnose
    t0, c0 = time.perf_counter(), time.process_time()
    base, rec, info = null_recording(suite, k)
    t1 = time.perf_counter()
    res = diagnose(base, rec, max_steps=0, seed=suite.diagnose_seed,
                   false_alarm_rate=suite.alpha, progress=False, figures=False)
    mm = res.report.get("mismatch") or {}
    return {"k": int(k), "verdict": res.verdict,
            "false_alarm": res.verdict != "no_significant_mismatch",
            "p_value": mm.get("p_value"), "n_windows": len(mm.get("windows_deg") or ()),
            "n_bands": len(mm.get("bands_hz") or ()), "z": info["z"],
            "largest": _largest(suite, info["z"]), "tones_hz": info["tones_hz"],
            "make_s": t1 - t0, "detect_s": time.perf_counter() - t1,
            "cpu_s": time.process_time() - c0}


def _run_chunk(args):
    path, ks = args
    suite = load_null_suite(path)
    return [run_null(suite, k) for k in ks]


def run_nulls(suite: NullSuite, indices=None, *, jobs: int = 1, progress: bool = True) -> list:
    """:func:`run_null` on ``indices`` (default ``range(count)``), ``jobs`` processes."""
    from tqdm.auto import tqdm
    ks = list(range(suite.count) if indices is None else indices)
    if jobs <= 1:
        return [run_null(suite, k) for k in tqdm(ks, disable=not progress, desc="nulls", unit="null")]
    from concurrent.futures import ProcessPoolExecutor
    chunks = [ks[i::jobs] for i in range(jobs)]
    with ProcessPoolExecutor(jobs) as ex:
        rows = [r for part in ex.map(_run_chunk, [(suite.path, c) for c in chunks]) for r in part]
    return sorted(rows, key=lambda r: r["k"])


def null_rate_summary(suite: NullSuite, rows, confidence: float = 0.95) -> dict:
    """False-alarm count, rate and two-sided Clopper–Pearson interval, overall and split by
    the perturbation that was largest relative to its uncertainty."""
    from ._oos_scores import clopper_pearson
    n = len(rows)
    k = sum(bool(r["false_alarm"]) for r in rows)
    lo, hi = clopper_pearson(k, n, confidence)
    by = {}
    for pt in suite.perturbations:
        sub = [r for r in rows if r["largest"] == pt.id]
        if sub:
            kk = sum(bool(r["false_alarm"]) for r in sub)
            by[pt.id] = {"n": len(sub), "false_alarms": kk, "rate": kk / len(sub),
                         "ci": clopper_pearson(kk, len(sub), confidence)}
    return {"n": n, "false_alarms": k, "rate": k / n if n else float("nan"), "ci": (lo, hi),
            "alpha": suite.alpha, "by_largest": by,
            "detect_s_median": float(np.median([r["detect_s"] for r in rows])) if rows else float("nan"),
            "make_s_median": float(np.median([r["make_s"] for r in rows])) if rows else float("nan")}
