"""adams-gear: the concealed gear-effect suite of the diagnosis (issue 12).

Orchestration only. The cases, seeds, SNR and pass rule are registered in
``params/suites/diagnose_adams_gear.yaml`` (:data:`GEAR_SUITE_FILE`); the truths are the
fault edits of :mod:`._faults` (the faults notebook's) or an element-library mesh table, made
apart from the hypotheses of :mod:`machdyn.diagnose.hypotheses.gear`; the diagnosis runs
:func:`machdyn.diagnose.diagnose` with the **full vocabulary** on the base model. Scoring
reuses :class:`machdyn.diagnose._suite.CaseScore` / ``NullScore`` / ``SuiteTable`` (the
paper-1 suite's rule). Everything is SYNTHETIC.
"""
from __future__ import annotations

import time

import numpy as np

from machdyn.errors import MachdynInputError
from machdyn.studies._diagnosis_scoring import (failed_score, null_score, recording_signal,
                                                score_diagnosis, suite_recording)

__all__ = ["GEAR_SUITE_FILE", "GEAR_EFFECTS", "load_gear_suite", "gear_truth", "build_gear_case",
           "gear_confusion", "gear_suite_rows",
           "gear_null_recording", "run_gear_case", "run_gear_nulls", "run_gear_suite"]

GEAR_SUITE_FILE = "params/suites/diagnose_adams_gear.yaml"
_KINDS = ("mesh_double_to_single", "tooth_damage", "misalignment", "eccentricity")


def load_gear_suite(path=GEAR_SUITE_FILE) -> dict:
    """The registered suite (YAML) with its model loaded under ``"base"``."""
    import yaml

    from machdyn.models import load_model
    from machdyn.paths import resolve
    p = resolve(path)
    with open(p) as fh:
        doc = yaml.safe_load(fh)
    for key in ("model", "channel", "cycle_frequency_hz", "fs_hz", "simulation_rate_hz", "cycles",
                "settle_cycles",
                "snr_per_cycle", "cases", "nulls"):
        if key not in doc:
            raise MachdynInputError(f"suite has no '{key}'", file=str(p), field=key,
                                    fix="see the header of params/suites/diagnose_adams_gear.yaml")
    for c in doc["cases"]:
        if c.get("truth", {}).get("kind") not in _KINDS:
            raise MachdynInputError(f"case {c.get('id')}: unknown truth kind", file=str(p),
                                    field=f"cases.{c.get('id')}.truth.kind",
                                    fix=f"use one of {', '.join(_KINDS)}")
    doc["base"] = load_model(resolve(doc["model"]))
    doc["path"] = str(p)
    return doc


def gear_truth(base, spec: dict):
    """The machine of a case: ``base`` with the fault ``spec`` (the suite's ``truth``)."""
    from machdyn.elements.gear_mesh import mesh_stiffness_cycle_table
    from machdyn.models.model import PositionTable

    from ._faults import mesh_contact_elements, with_eccentricity, with_misalignment, with_tooth_damage
    from ._pair_model import pair_values
    kind = spec["kind"]
    if kind == "tooth_damage":
        return with_tooth_damage(base, float(spec["stiffness_loss"]), tooth=int(spec["tooth"]))
    if kind == "misalignment":
        return with_misalignment(base, float(spec["depth"]))
    if kind == "eccentricity":
        return with_eccentricity(base, float(spec["eccentricity_m"]),
                                 phase_rad=float(spec.get("phase_rad", 0.0)))
    # mesh_double_to_single: the ISO 6336 alternation with another double/single ratio,
    # the element's mean stiffness kept
    eps = pair_values()["eps_alpha"]
    tab = mesh_stiffness_cycle_table(teeth=23, contact_ratio=eps, single_stiffness_n_per_m=1.0,
                                     double_stiffness_n_per_m=float(spec["ratio"]))
    x, y = (np.asarray(v, float) for v in tab.as_table()[:2])
    m = base
    for eid in mesh_contact_elements(base):
        k = base.element(eid).params["stiffness"]
        level = np.trapezoid(k.y, k.x) / (k.x[-1] - k.x[0])
        m = m.with_params(eid, stiffness=PositionTable(x, level * y / tab.mean(), k.over, True))
    return m


def _record(suite, model, noise_sigma, seed):
    return suite_recording(suite, model, noise_sigma, seed,
                           simulation_rate_hz=float(suite["simulation_rate_hz"]),
                           source="machdyn adams-gear diagnosis suite")


def _truth_params(spec: dict) -> dict:
    """The truth in the named hypothesis' parameters (for the score table's fitted column)."""
    kind = spec["kind"]
    if kind == "tooth_damage":
        return {"tooth_stiffness_loss": float(spec["stiffness_loss"])}
    if kind == "misalignment":
        return {"misalignment_depth": float(spec["depth"]), "misalignment_phase": 0.0}
    if kind == "eccentricity":
        e, phi = float(spec["eccentricity_m"]), float(spec.get("phase_rad", 0.0))
        return {"eccentricity_cos": e * np.cos(phi), "eccentricity_sin": -e * np.sin(phi)}
    return {"double_to_single_ratio": float(spec["ratio"])}


def build_gear_case(suite: dict, case: dict):
    """(base model, SYNTHETIC recording, info) of a registered case; ``info`` holds
    ``effect_rms`` (m/s), ``noise_sigma``, ``single_cycle_snr``, ``cycle_rms``."""
    base = suite["base"]
    truth = gear_truth(base, case["truth"])
    clean_t = recording_signal(_record(suite, truth, 0.0, 0))
    clean_b = recording_signal(_record(suite, base, 0.0, 0))
    eff = float(np.sqrt(np.mean((clean_t - clean_b) ** 2)))
    if eff <= 0:
        raise MachdynInputError(f"case {case['id']}: the truth equals the base model",
                                file=suite.get("path"), field=f"cases.{case['id']}.truth",
                                fix="edit the truth")
    sigma = eff / float(case.get("snr_per_cycle", suite["snr_per_cycle"]))
    rec = _record(suite, truth, sigma, case["seed"])
    info = {"effect_rms": eff, "noise_sigma": sigma, "single_cycle_snr": eff / sigma,
            "cycle_rms": float(np.std(clean_b)), "interference_amplitude": 0.0,
            "interference_hz": 0.0, "truth_params": _truth_params(case["truth"])}
    return base, rec, info


def _place_text(place: dict) -> str:
    s = place.get("element") or place.get("coordinate", "")
    if place.get("element") and place.get("coordinate"):
        s += f" over {place['coordinate']}"
    if "tooth" in place:
        s += f" tooth {place['tooth']}"
    return s


def _gear_place_ok(fit, place: dict, teeth: int = 23) -> bool:
    w = fit.where
    if "element" in place and w.element != place["element"]:
        return False
    if "coordinate" in place and w.coordinate != place["coordinate"]:
        return False
    if "tooth" in place:
        if w.window_deg is None:
            return False
        return int(round(w.window_deg[0] * teeth / 360.0)) % teeth == int(place["tooth"])
    return True


def run_gear_case(suite: dict, case: dict, *, jobs: int = 1, seed: int = 0, **diagnose_kwargs):
    """Diagnose one registered case with the full vocabulary; a
    :class:`machdyn.diagnose._suite.CaseScore`."""
    from machdyn.diagnose import diagnose
    t0 = time.perf_counter()
    base, rec, info = build_gear_case(suite, case)
    place = dict(case.get("place", {}))
    args = (case["id"], case["expect"], _place_text(place), "snr", info["single_cycle_snr"])
    try:
        res = diagnose(base, rec, jobs=jobs, seed=seed, progress=False, figures=False,
                       false_alarm_rate=float(suite.get("false_alarm_rate", 0.01)),
                       band_hz=suite.get("band_hz"), **diagnose_kwargs)
    except Exception as exc:  # noqa: BLE001 - an honest failed row
        return failed_score(args, exc, info, t0)
    return score_diagnosis(res, args=args, expect=case["expect"],
                           place_ok=lambda fit: _gear_place_ok(fit, place), info=info, t0=t0)


def gear_null_recording(suite: dict, seed: int):
    """A SYNTHETIC null recording: the base model + white noise of
    ``noise_rms_relative_to_cycle_rms`` x the channel's cycle RMS."""
    base = suite["base"]
    rms = float(np.std(recording_signal(_record(suite, base, 0.0, 0))))
    return _record(suite, base, float(suite["nulls"]["noise_rms_relative_to_cycle_rms"]) * rms, seed)


def run_gear_nulls(suite: dict, seeds=None, *, jobs: int = 1, confidence: float = 0.95,
                   **diagnose_kwargs):
    """Diagnose the null recordings; a :class:`machdyn.diagnose._suite.NullScore`."""
    from machdyn.diagnose import diagnose
    t0 = time.perf_counter()
    seeds = [int(s) for s in (suite["nulls"]["seeds"] if seeds is None else seeds)]
    alpha = float(suite.get("false_alarm_rate", 0.01))
    located = 0
    verdicts = []
    for s in seeds:
        res = diagnose(suite["base"], gear_null_recording(suite, s), jobs=jobs, seed=s,
                       false_alarm_rate=alpha, progress=False, figures=False,
                       band_hz=suite.get("band_hz"), **diagnose_kwargs)
        located += int(res.mismatch.significant)
        verdicts.append(res.verdict)
    return null_score(verdicts, located, alpha, t0, confidence)


def run_gear_suite(suite: dict | None = None, *, case_ids=None, null_seeds=None, jobs: int = 1,
                   log=None, **diagnose_kwargs):
    """Run registered cases (default all) and nulls; a :class:`machdyn.diagnose._suite.SuiteTable`."""
    from machdyn.studies._diagnosis_scoring import run_suite
    suite = load_gear_suite() if suite is None else suite
    table, _ = run_suite(suite, lambda c: (run_gear_case(suite, c, jobs=jobs, **diagnose_kwargs), None),
                         lambda seeds: run_gear_nulls(suite, seeds, jobs=jobs, **diagnose_kwargs),
                         case_ids=case_ids, null_seeds=null_seeds, log=log)
    return table


GEAR_EFFECTS = ("mesh_stiffness_variation", "tooth_damage", "misalignment", "eccentricity")


def gear_confusion(table):
    """Confusion counts of a gear :class:`SuiteTable`: rows the expected effect (``null`` for
    the null recordings), columns the named effect (``none`` when nothing was named, ``other``
    for an effect outside the gear family); a ``pandas.DataFrame`` of ints."""
    import pandas as pd
    cols = list(GEAR_EFFECTS) + ["other", "none"]
    rows = list(GEAR_EFFECTS) + ["null"]
    m = pd.DataFrame(0, index=rows, columns=cols)
    for c in table.cases:
        named = c.named_effect if c.verdict == "missing_physics" else None
        col = "none" if named is None else (named if named in GEAR_EFFECTS else "other")
        m.loc[c.expected, col] += 1
    if table.nulls is not None:
        for v in table.nulls.verdicts:
            m.loc["null", "none" if v in ("no_significant_mismatch", "unexplained_mismatch")
                  else "other"] += 1
    return m


def gear_suite_rows(table, *, fast: bool, figure: str | None = None) -> list:
    """Report rows (paper ``adams-gear``, item "Diagnosis on a gear") of a gear suite run:
    ``in_sample`` (the hypotheses were written with these faults in view and the suite's
    recording method was changed once after a look, v1 -> v2); the pass rule is the
    registered one (``criterion_fixed = before_result``)."""
    from machdyn.report import make_row
    tag = " (fast)" if fast else ""
    rows = []
    for c in table.cases:
        rows.append(make_row(
            paper="adams-gear", item="Diagnosis on a gear",
            quantity=f"held-out NRMSE improvement, concealed {c.expected} ({c.name}){tag}",
            reproduced_value=None if not np.isfinite(c.improvement) else float(c.improvement),
            unit="1", verdict="reproduced" if c.passed else "not_reproduced",
            evidence="in_sample", criterion_fixed="before_result",
            reason=(f"IN SAMPLE, SYNTHETIC; named {c.named_effect} @ {c.named_place}, verdict "
                    f"{c.verdict}, single-cycle SNR {c.single_cycle_snr:.2f}; pass = right effect "
                    f"and place and >= 50 % held-out improvement (params/suites/diagnose_adams_gear.yaml)"
                    + (f"; {c.error}" if c.error else "")), figure=figure))
    if table.nulls is not None:
        nl = table.nulls
        rows.append(make_row(
            paper="adams-gear", item="Diagnosis on a gear",
            quantity=f"false alarms (effect named) on {nl.n} null recordings, alpha {nl.alpha:g}{tag}",
            reproduced_value=float(nl.named), unit="1",
            verdict="reproduced" if nl.passed else "not_reproduced",
            evidence="in_sample", criterion_fixed="before_result",
            reason=(f"IN SAMPLE, SYNTHETIC; {nl.named}/{nl.n} named, {nl.located}/{nl.n} located; "
                    f"consistent with alpha up to {nl.max_consistent}"), figure=figure))
    return rows
