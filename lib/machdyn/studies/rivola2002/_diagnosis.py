"""Rivola, Carlini & Dalpiaz (c. 2002): the paper's own diagnosis, run by machdyn.

Orchestration only. The cases, seeds, noise and pass rule are registered in
``params/suites/diagnose_rivola2002.yaml`` (:data:`RIVOLA2002_SUITE_FILE`); the diagnosis is
:func:`machdyn.diagnose.diagnose` (the same as ``python -m machdyn diagnose``) with the full
vocabulary; scoring is the shared rule of :mod:`machdyn.studies._diagnosis_scoring`.
Everything is SYNTHETIC and self-consistent: the recordings come from the same code as the
models.

* ``constant_rocker_stiffness`` (the Fig. 9 story): base = the 12-dof model with constant
  rocker stiffness (:func:`with_constant_rocker_stiffness`), recording = the virtual bench
  (:func:`rivola2002_truth_model` through the laser vibrometer, :func:`record_bench`, noise
  seed ``seed_bench``), the vibrometer velocity of the head x5 cut to whole camshaft
  revolutions after ``settle_cycles``.
* concealed what-ifs: base = the nominal 12-dof model, truth = increased backlashes
  (:func:`with_backlashes`) or the return spring k6'' removed (both valves); recording =
  :func:`machdyn.diagnose.simulated_recording` of the truth with white noise of the
  effect's RMS / ``snr_per_cycle`` (noise seed = the case's seed).
* nulls: the nominal model + white noise.
"""
from __future__ import annotations

import time

import numpy as np

from machdyn.errors import MachdynInputError
from machdyn.studies._diagnosis_scoring import (failed_score, null_score, recording_signal,
                                                score_diagnosis, suite_recording)

__all__ = ["RIVOLA2002_SUITE_FILE", "load_rivola2002_suite", "rivola2002_case_models",
           "build_rivola2002_case", "rivola2002_null_recording", "windows_in_phases", "phase_energy_share", "base_heldout_nrmse",
           "run_rivola2002_case", "run_rivola2002_nulls", "run_rivola2002_suite"]

RIVOLA2002_SUITE_FILE = "params/suites/diagnose_rivola2002.yaml"
_KINDS = ("constant_rocker_stiffness", "increased_backlash", "broken_spring")
_RETURN_SPRINGS = ("return_spring", "return_spring_b")


def load_rivola2002_suite(path=RIVOLA2002_SUITE_FILE) -> dict:
    """The registered suite (YAML) as a dict, checked; ``"path"`` holds its file."""
    import yaml

    from machdyn.paths import resolve
    p = resolve(path)
    with open(p) as fh:
        doc = yaml.safe_load(fh)
    for key in ("speed_rpm", "channel", "fs_hz", "band_hz", "cycles", "settle_cycles",
                "snr_per_cycle", "false_alarm_rate", "seed_bench", "cases", "nulls"):
        if key not in doc:
            raise MachdynInputError(f"suite has no '{key}'", file=str(p), field=key,
                                    fix="see the header of params/suites/diagnose_rivola2002.yaml")
    for c in doc["cases"]:
        if c.get("kind") not in _KINDS:
            raise MachdynInputError(f"case {c.get('id')}: unknown kind {c.get('kind')!r}",
                                    file=str(p), field=f"cases.{c.get('id')}.kind",
                                    fix=f"use one of {', '.join(_KINDS)}")
    doc["path"] = str(p)
    doc["cycle_frequency_hz"] = float(doc["speed_rpm"]) / 60.0
    return doc


def rivola2002_case_models(suite: dict, case: dict):
    """(base model, truth model) of a case at the suite's speed.

    ``constant_rocker_stiffness``: (constant-stiffness 12-dof model, bench truth);
    ``increased_backlash`` / ``broken_spring``: (nominal 12-dof model, the what-if).
    """
    from ._bench import rivola2002_truth_model
    from ._constant_stiffness import with_constant_rocker_stiffness
    from ._drive import rivola2002_12dof
    from ._forces import with_backlashes
    speed = float(suite["speed_rpm"])
    nominal = rivola2002_12dof(speed)
    kind = case["kind"]
    if kind == "constant_rocker_stiffness":
        return with_constant_rocker_stiffness(nominal), rivola2002_truth_model(speed)
    if kind == "increased_backlash":
        return nominal, with_backlashes(nominal, "increased")
    truth = nominal
    for eid in _RETURN_SPRINGS:
        if eid in {e.id for e in truth.elements}:
            truth = truth.without_element(eid)
    return nominal, truth


def _predictor_rate(suite: dict) -> float:
    # the diagnosis predictor's output rate (2048 samples per cycle): the recording is simulated
    # at the same step as the prediction (machdyn.diagnose.simulated_recording's note)
    return 2048.0 * float(suite["cycle_frequency_hz"])


def _record(suite: dict, model, noise_sigma: float, seed: int):
    return suite_recording(suite, model, noise_sigma, seed,
                           simulation_rate_hz=_predictor_rate(suite), source="machdyn rivola2002 diagnosis suite")


def _bench_recording(suite: dict, truth):
    """The virtual bench's vibrometer velocity of the head, whole revolutions after settling."""
    from machdyn.io import Recording
    from machdyn.models import simulate

    from ._bench import record_bench
    from ._params import load_rivola2002_bench
    bench = load_rivola2002_bench()
    ch = suite["channel"]
    if ch["quantity"] != "velocity":
        raise MachdynInputError("the bench case records the vibrometer's velocity output",
                                file=suite.get("path"), field="channel.quantity", fix="velocity")
    noise = suite.get("bench_velocity_noise")
    if noise is not None and abs(float(noise) - float(bench["vib_velocity_noise_rms"])) > 1e-12:
        raise MachdynInputError("the suite's bench noise differs from the bench file's",
                                file=suite.get("path"), field="bench_velocity_noise",
                                fix="use params/rivola2002_bench.yaml's vib_velocity_noise_rms")
    if abs(float(bench["fs_recording"]) - float(suite["fs_hz"])) > 1e-6:
        raise MachdynInputError("the suite's fs_hz is not the bench's sampling rate",
                                file=suite.get("path"), field="fs_hz",
                                fix=f"use {float(bench['fs']):g} Hz")
    f = float(suite["cycle_frequency_hz"])
    n_set, n_rec = int(suite["settle_cycles"]), int(suite["cycles"])
    run = simulate(truth, (n_set + n_rec) / f + 8.0 / float(suite["fs_hz"]),
                   output_rate_hz=float(bench["fs_simulation"]))
    vib = record_bench(run, bench=bench, seed=int(suite["seed_bench"]), coordinate=ch["dof"])
    fs = float(vib.fs_hz)
    i0 = int(round(n_set / f * fs))
    n = int(round(n_rec / f * fs))
    y = np.asarray(vib.velocity_m_s, float)[i0:i0 + n]
    rec = Recording.from_arrays(fs, {"signal": y}, quantities={"signal": "velocity"},
                                dofs={"signal": ch["dof"]}, synthetic=True,
                                source=(f"machdyn rivola2002 virtual bench (laser vibrometer velocity, "
                                        f"seed {int(suite['seed_bench'])}): truth {truth.name}"),
                                speed_hz=f)
    return rec, float(vib.velocity_info.effective_noise_rms)


def build_rivola2002_case(suite: dict, case: dict):
    """(base model, SYNTHETIC recording, info) of a registered case.

    ``info``: ``effect_rms`` (m/s, the truth minus the base, noise-free), ``noise_sigma``,
    ``single_cycle_snr``, ``cycle_rms``.
    """
    base, truth = rivola2002_case_models(suite, case)
    clean_t = recording_signal(_record(suite, truth, 0.0, 0))
    clean_b = recording_signal(_record(suite, base, 0.0, 0))
    eff = float(np.sqrt(np.mean((clean_t - clean_b) ** 2)))
    if eff <= 0:
        raise MachdynInputError(f"case {case['id']}: the truth equals the base model",
                                file=suite.get("path"), field=f"cases.{case['id']}", fix="edit the truth")
    if case["kind"] == "constant_rocker_stiffness":
        rec, sigma = _bench_recording(suite, truth)
    else:
        sigma = eff / float(case.get("snr_per_cycle", suite["snr_per_cycle"]))
        rec = _record(suite, truth, sigma, case["seed"])
    info = {"effect_rms": eff, "noise_sigma": sigma, "single_cycle_snr": eff / sigma,
            "cycle_rms": float(np.std(clean_b)), "interference_amplitude": 0.0,
            "interference_hz": 0.0, "truth_params": {}}
    return base, rec, info


def rivola2002_null_recording(suite: dict, seed: int):
    """A SYNTHETIC null recording: the nominal model + white noise of
    ``noise_rms_relative_to_cycle_rms`` x the channel's cycle RMS."""
    from ._drive import rivola2002_12dof
    base = rivola2002_12dof(float(suite["speed_rpm"]))
    rms = float(np.std(recording_signal(_record(suite, base, 0.0, 0))))
    rec = _record(suite, base, float(suite["nulls"]["noise_rms_relative_to_cycle_rms"]) * rms, seed)
    return base, rec


def windows_in_phases(windows_deg, phases_deg) -> bool:
    """True when a located window overlaps one of the phases [deg of cam angle]."""
    for w in windows_deg or []:
        lo, hi = float(w[0]), float(w[1])
        for a, b in phases_deg:
            for shift in (-360.0, 0.0, 360.0):
                if lo + shift < float(b) and hi + shift > float(a):
                    return True
    return False


def base_heldout_nrmse(alignment) -> float:
    """Held-out NRMSE of the base model (odd recorded cycles' TSA vs the model's cycle,
    orders 0 ... max_order), the ``heldout_nrmse_before`` of every candidate fit; available
    from the alignment alone (a locate-only diagnosis, ``max_steps=0``)."""
    from machdyn.diagnose._fit import prepare_fit_data
    from machdyn.diagnose._metrics import nrmse
    from machdyn.diagnose.hypotheses.base import band_limit
    d = prepare_fit_data(alignment)
    return float(nrmse(band_limit(d.heldout_tsa, d.max_order),
                       band_limit(alignment.simulated_tsa, d.max_order)))


def phase_energy_share(alignment, phases_deg) -> tuple[float, float]:
    """Where the residual lies: the share of the residual TSA's energy inside the phases and
    the phases' share of the cycle (equal: no localisation; a window covering the whole
    cycle says nothing on its own).

    Parameters
    ----------
    alignment : CycleAlignment
    phases_deg : list of (float, float)
        Cam-angle intervals [deg].

    Returns
    -------
    (float, float)
        (energy share, angle share), both in [0, 1].
    """
    ang = np.asarray(alignment.angle_deg, float) % 360.0
    r2 = np.asarray(alignment.residual_tsa, float) ** 2
    inside = np.zeros(ang.size, bool)
    for a, b in phases_deg:
        inside |= (ang >= float(a) % 360.0) & (ang < float(b) % 360.0) if float(b) - float(a) < 360 \
            else np.ones(ang.size, bool)
    return float(r2[inside].sum() / r2.sum()), float(inside.mean())


def _place_ok(fit, place: dict) -> bool:
    allowed = place.get("element")
    if allowed is None:
        return True
    allowed = [allowed] if isinstance(allowed, str) else list(allowed)
    return fit.where.element in allowed


def _place_text(place: dict) -> str:
    el = place.get("element")
    return el if isinstance(el, str) else " or ".join(el or [])


def run_rivola2002_case(suite: dict, case: dict, *, jobs: int = 1, **diagnose_kwargs):
    """Diagnose one registered case (full vocabulary; diagnosis seed = the case's seed).

    Returns
    -------
    (CaseScore, DiagnosisResult or None)
        The result carries the located windows (``result.mismatch``) for the phase check.
    """
    from machdyn.diagnose import diagnose
    t0 = time.perf_counter()
    base, rec, info = build_rivola2002_case(suite, case)
    info["build_s"] = time.perf_counter() - t0
    place = dict(case.get("place", {}))
    args = (case["id"], case["expect"], _place_text(place), "snr", info["single_cycle_snr"])
    t1 = time.perf_counter()
    try:
        res = diagnose(base, rec, jobs=jobs, seed=int(case["seed"]), progress=False,
                       figures=False, false_alarm_rate=float(suite["false_alarm_rate"]),
                       band_hz=float(suite["band_hz"]), **diagnose_kwargs)
    except Exception as exc:  # noqa: BLE001 - an honest failed row
        return failed_score(args, exc, info, t0), None
    info["diagnosis_s"] = time.perf_counter() - t1
    info["windows_deg"] = [list(w) for w in res.report["mismatch"].get("windows_deg", [])]
    info["base_heldout_nrmse"] = base_heldout_nrmse(res.alignment)
    if "phases_deg" in case:
        info["in_paper_phases"] = windows_in_phases(info["windows_deg"], case["phases_deg"])
        info["phase_energy_share"], info["phase_angle_share"] = phase_energy_share(
            res.alignment, case["phases_deg"])
    return score_diagnosis(res, args=args, expect=case["expect"],
                           place_ok=lambda fit: _place_ok(fit, place), info=info, t0=t0), res


def run_rivola2002_nulls(suite: dict, seeds=None, *, jobs: int = 1, **diagnose_kwargs):
    """Diagnose the null recordings; a :class:`machdyn.diagnose._suite.NullScore`."""
    from machdyn.diagnose import diagnose
    t0 = time.perf_counter()
    seeds = [int(s) for s in (suite["nulls"]["seeds"] if seeds is None else seeds)]
    alpha = float(suite["false_alarm_rate"])
    located, verdicts = 0, []
    for s in seeds:
        base, rec = rivola2002_null_recording(suite, s)
        res = diagnose(base, rec, jobs=jobs, seed=s, false_alarm_rate=alpha, progress=False,
                       figures=False, band_hz=float(suite["band_hz"]), **diagnose_kwargs)
        located += int(res.mismatch.significant)
        verdicts.append(res.verdict)
    return null_score(verdicts, located, alpha, t0)


def run_rivola2002_suite(suite: dict | None = None, *, case_ids=None, null_seeds=None,
                         jobs: int = 1, log=None, **diagnose_kwargs):
    """Run registered cases (default all) and nulls.

    Returns
    -------
    (SuiteTable, dict)
        The score table and ``{case id: DiagnosisResult}``.
    """
    from machdyn.studies._diagnosis_scoring import run_suite
    suite = load_rivola2002_suite() if suite is None else suite
    return run_suite(suite, lambda c: run_rivola2002_case(suite, c, jobs=jobs, **diagnose_kwargs),
                     lambda seeds: run_rivola2002_nulls(suite, seeds, jobs=jobs, **diagnose_kwargs),
                     case_ids=case_ids, null_seeds=null_seeds, log=log,
                     detail=lambda sc: (f"; windows {sc.info.get('windows_deg')}, diagnosis "
                                        f"{sc.info.get('diagnosis_s', float('nan')):.0f} s"))
