"""Scoring a registered diagnosis case or a set of null recordings (shared by the papers).

A paper's suite (``params/suites/diagnose_*.yaml``) builds its own base model and SYNTHETIC
recording; what a diagnosis result scores to is the same for every paper: the paper-1
suite's rule (:class:`machdyn.diagnose._suite.CaseScore`: verdict ``missing_physics``, the
first effect named is the expected one at the expected place, held-out NRMSE at most half
the base model's) and its false-alarm count on null recordings
(:class:`machdyn.diagnose._suite.NullScore`). Used by :mod:`machdyn.studies.adams_gear` and
:mod:`machdyn.studies.rivola2002`.
"""
from __future__ import annotations

import time

__all__ = ["score_diagnosis", "failed_score", "null_score", "run_suite", "suite_recording",
           "recording_signal"]


def suite_recording(suite: dict, model, noise_sigma: float, seed: int, *,
                    simulation_rate_hz: float, source: str):
    """The SYNTHETIC recording of a suite's channel (:func:`machdyn.diagnose.simulated_recording`).

    Parameters
    ----------
    suite : dict
        The suite file's content: ``channel`` (``dof``, ``quantity``), ``cycles``,
        ``cycle_frequency_hz`` [Hz], ``fs_hz`` [Hz], ``settle_cycles``.
    model : machdyn.models.Model
        The truth (or base) model recorded.
    noise_sigma : float
        White measurement noise, standard deviation in the channel's unit.
    seed : int
        Seed of the noise draw.
    simulation_rate_hz : float
        Output rate of the simulation the recording is resampled from [Hz].
    source : str
        The recording's ``source`` text.
    """
    from machdyn.diagnose import simulated_recording
    ch = suite["channel"]
    return simulated_recording(model, channel_dof=ch["dof"], quantity=ch["quantity"],
                               n_cycles=int(suite["cycles"]),
                               cycle_frequency_hz=float(suite["cycle_frequency_hz"]),
                               fs_hz=float(suite["fs_hz"]), noise_sigma=float(noise_sigma),
                               seed=int(seed), settle_cycles=int(suite["settle_cycles"]),
                               simulation_rate_hz=float(simulation_rate_hz), source=source)


def recording_signal(rec):
    """The samples of a suite recording's ``"signal"`` channel (float array)."""
    import numpy as np
    return np.asarray(rec.channels["signal"].data, float)


def failed_score(args: tuple, exc: BaseException, info: dict, t0: float):
    """The honest row of a diagnosis that raised: verdict ``failed``.

    Parameters
    ----------
    args : tuple
        ``(name, expected effect, expected place text, concealment label, single-cycle SNR)``.
    exc : BaseException
        What the diagnosis raised.
    info : dict
        The case's build info (noise, effect RMS ...).
    t0 : float
        ``time.perf_counter()`` at the start of the case [s].
    """
    from machdyn.diagnose._suite import CaseScore
    return CaseScore(*args, "failed", None, None, False, False, float("nan"), float("nan"),
                     float("nan"), False, time.perf_counter() - t0,
                     error=f"{type(exc).__name__}: {exc}", info=info)


def score_diagnosis(res, *, args: tuple, expect: str, place_ok, info: dict, t0: float):
    """Score one :class:`machdyn.diagnose.DiagnosisResult` against its registered answer.

    Parameters
    ----------
    res : DiagnosisResult
    args : tuple
        ``(name, expected effect, expected place text, concealment label, single-cycle SNR)``.
    expect : str
        The expected effect name.
    place_ok : callable
        ``place_ok(fit) -> bool``: the named place is the registered one.
    info : dict
        The case's build info; ``nrmse_before`` (the alignment's NRMSE) is added.
    t0 : float
        ``time.perf_counter()`` at the start of the case [s].

    Returns
    -------
    machdyn.diagnose._suite.CaseScore
    """
    from machdyn.diagnose._suite import CaseScore
    best = res.best
    ranked = res.steps[0].decision.ranked if res.steps else []
    runner = next((f for f in ranked if best is None or f.label != best.label), None)
    seq = [f"{s['effect']}@{s['where']['label']}" for s in (res.report.get("sequence") or [])]
    info["nrmse_before"] = float(res.alignment.nrmse)
    if best is None:
        top = ranked[0] if ranked else None
        return CaseScore(*args, res.verdict, None if top is None else f"({top.effect})",
                         None if top is None else top.where.label, False, False,
                         float("nan") if top is None else top.heldout_nrmse_before,
                         float("nan") if top is None else top.heldout_nrmse_after,
                         float("nan"), False, time.perf_counter() - t0,
                         runner_up=None if runner is None else runner.label, info=info)
    before, after = float(best.heldout_nrmse_before), float(best.heldout_nrmse_after)
    imp = 1.0 - after / before
    params = {k: (v["value"], v["std"], v["unit"]) for k, v in best.params.items()}
    ok = best.effect == expect
    return CaseScore(*args, res.verdict, best.effect, best.where.label, ok,
                     ok and bool(place_ok(best)), before, after, imp, imp >= 0.5,
                     time.perf_counter() - t0, params, None if runner is None else runner.label,
                     seq, info=info)


def null_score(verdicts: list, located: int, alpha: float, t0: float, confidence: float = 0.95):
    """The false-alarm count of null diagnoses.

    Parameters
    ----------
    verdicts : list of str
        One verdict per null recording; a false alarm is ``missing_physics`` or
        ``ambiguous`` (an effect named).
    located : int
        Recordings whose locate step reported a mismatch.
    alpha : float
        The diagnosis' false-alarm rate.
    t0 : float
        ``time.perf_counter()`` at the start [s].
    confidence : float
        Of the Clopper-Pearson interval and of the consistent count.

    Returns
    -------
    machdyn.diagnose._suite.NullScore
    """
    from machdyn.diagnose._calibration import clopper_pearson, max_consistent_false_alarms
    from machdyn.diagnose._suite import NullScore
    n = len(verdicts)
    named = sum(v in ("missing_physics", "ambiguous") for v in verdicts)
    return NullScore(n, alpha, int(located), int(named), clopper_pearson(named, n, confidence),
                     max_consistent_false_alarms(n, alpha, confidence),
                     time.perf_counter() - t0, list(verdicts))


def run_suite(suite: dict, run_case, run_nulls, *, case_ids=None, null_seeds=None, log=None,
              detail=None):
    """Run a registered suite's cases (default all) and its nulls, logging a line per case.

    Parameters
    ----------
    suite : dict
        The loaded suite (``cases``, ``false_alarm_rate``).
    run_case : callable
        ``run_case(case) -> (CaseScore, result)``: one case, scored.
    run_nulls : callable
        ``run_nulls(null_seeds) -> NullScore``.
    case_ids : list of str, optional
        Cases to run (default all).
    null_seeds : list of int, optional
        None: the registered seeds; an empty list: no nulls.
    log : callable, optional
        ``log(str)``: one line per case and one for the nulls.
    detail : callable, optional
        ``detail(score) -> str``: text added to a case's log line.

    Returns
    -------
    (SuiteTable, dict)
        The score table and ``{case id: result}``.
    """
    from machdyn.diagnose._suite import SuiteTable
    t0 = time.perf_counter()
    scores, results = [], {}
    for c in suite["cases"]:
        if case_ids is not None and c["id"] not in case_ids:
            continue
        sc, res = run_case(c)
        scores.append(sc)
        results[c["id"]] = res
        if log:
            log(f"{sc.name}: {'PASS' if sc.passed else 'FAIL'} {sc.verdict} {sc.named_effect}@"
                f"{sc.named_place} held-out NRMSE {sc.heldout_nrmse_before:.3f} -> "
                f"{sc.heldout_nrmse_after:.3f}{detail(sc) if detail else ''} ({sc.runtime_s:.0f} s)"
                f"{' ' + sc.error if sc.error else ''}")
    nulls = run_nulls(null_seeds) if null_seeds is None or len(null_seeds) else None
    if log and nulls is not None:
        log(f"nulls: {nulls.named}/{nulls.n} named, {nulls.located}/{nulls.n} located, "
            f"verdicts {nulls.verdicts} ({nulls.runtime_s:.0f} s)")
    return SuiteTable(scores, nulls, float(suite.get("false_alarm_rate", 0.01)),
                      time.perf_counter() - t0), results
