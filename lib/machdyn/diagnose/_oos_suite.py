"""Score the diagnosis on the registered out-of-sample suite (issue 13).

The cases, seeds, split and scoring rule are fixed in
``params/suites/diagnose_oos_paper1.yaml`` (registered before any issue-13 change of the
diagnoser; its test part is hash-frozen by ``tests/test_oos_registration.py``); the
recordings are made by :mod:`machdyn.bench._oos_truth`, written apart from the hypotheses.
This module only runs :func:`machdyn.diagnose.diagnose` with the **full vocabulary** on
each recording and applies the registered rule:

* ``correct`` — ``missing_physics`` and the first effect named is accepted (at the
  registered place, if one is given); or ``ambiguous`` with every tied name accepted or
  registered as an acceptable partner and at least one accepted;
* ``ambiguous_ok`` — ``ambiguous`` listing an accepted name among at most 3;
* ``missed`` — ``no_significant_mismatch`` on an effect case;
* ``wrong`` — anything else (another name, an invented effect on a null, an unexplained
  mismatch); ``not_generated`` — the case's effect cannot be built by the core yet;
  ``failed`` — the diagnosis raised.

Null cases (``no_effect``, ``null_param_off``) are correct iff the verdict is
``no_significant_mismatch`` or the named effect is accepted. The test part's score is
reported as ``out_of_sample`` whatever it is; the dev part as ``in_sample``.
"""
from __future__ import annotations

import time
from dataclasses import asdict, dataclass, field

import numpy as np

__all__ = ["OosScore", "classify", "run_oos_case", "run_oos_split", "oos_summary"]

OUTCOMES = ("correct", "ambiguous_ok", "missed", "wrong", "not_generated", "failed")


@dataclass
class OosScore:
    """Outcome of one registered case."""

    case: str
    split: str
    family: str
    accept: tuple
    verdict: str
    named: str | None
    named_place: str | None
    tied: tuple
    outcome: str
    place_ok: bool | None
    heldout_nrmse_before: float = float("nan")
    heldout_nrmse_after: float = float("nan")
    improvement: float = float("nan")
    runtime_s: float = float("nan")
    info: dict = field(default_factory=dict)
    error: str | None = None

    def to_dict(self) -> dict:
        return asdict(self)


def _names(labels) -> tuple:
    return tuple(str(lb).split("@", 1)[0].strip("()") for lb in labels or ())


def classify(case, verdict: str, named: str | None, tied=(), place_ok: bool | None = None) -> str:
    """The registered outcome of one answer (see the module docstring).

    Parameters
    ----------
    case : machdyn.bench.OosCase
    verdict : str
        The diagnosis verdict.
    named : str or None
        First effect added (``missing_physics``).
    tied : sequence of str
        Effect names of an ``ambiguous`` verdict.
    place_ok : bool or None
        Whether the named effect sits at the registered place (None: no place registered).
    """
    accept = set(case.accept)
    partners = accept | set(case.accept_ambiguous_with)
    if case.is_null:
        if verdict == "no_significant_mismatch":
            return "correct"
        if verdict == "missing_physics" and named in accept:
            return "correct"
        return "wrong"
    if verdict == "missing_physics":
        return "correct" if named in accept and place_ok is not False else "wrong"
    if verdict == "ambiguous":
        names = set(tied)
        if names and names <= partners and names & accept:
            return "correct"
        if names & accept and len(names) <= 3:
            return "ambiguous_ok"
        return "wrong"
    if verdict == "no_significant_mismatch":
        return "missed"
    return "wrong"


def run_oos_case(case, suite, *, jobs: int = 1, seed: int = 0, null_index: int | None = None,
                 progress: bool = False, **diagnose_kwargs) -> OosScore:
    """Make a registered recording and diagnose it with the full vocabulary; score it."""
    from machdyn.bench._oos_truth import NotGeneratable, oos_recording
    from ._diagnose import diagnose
    from ._suite import _place_ok
    t0 = time.perf_counter()
    name = case.id if null_index is None else f"null{null_index}"
    try:
        base, rec, info = oos_recording(case, suite, null_index=null_index)
    except NotGeneratable as exc:
        return OosScore(name, case.split, case.family, case.accept, "not_generated", None, None,
                        (), "not_generated", None, error=str(exc))
    try:
        res = diagnose(base, rec, jobs=jobs, seed=seed, progress=progress, **diagnose_kwargs)
    except Exception as exc:  # noqa: BLE001 - an honest failed row, not a crash of the suite
        return OosScore(name, case.split, case.family, case.accept, "failed", None, None, (),
                        "failed", None, runtime_s=time.perf_counter() - t0, info=info,
                        error=f"{type(exc).__name__}: {exc}")
    best = res.best
    tied = _names(res.report.get("tied") or ())
    named = None if best is None else best.effect
    place_ok = None
    if best is not None and case.place:
        place = {k: (tuple(v) if isinstance(v, list) else v) for k, v in case.place.items()}
        try:
            place_ok = bool(_place_ok(best, place))
        except Exception:  # noqa: BLE001 - a place that cannot be evaluated is not a match
            place_ok = False
    before = after = imp = float("nan")
    if best is not None:
        before, after = float(best.heldout_nrmse_before), float(best.heldout_nrmse_after)
        imp = 1.0 - after / before if before > 0 else float("nan")
    return OosScore(name, case.split, case.family, case.accept, res.verdict, named,
                    None if best is None else best.where.label, tied,
                    classify(case, res.verdict, named, tied, place_ok), place_ok,
                    before, after, imp, time.perf_counter() - t0, info)


def run_oos_split(suite, split: str = "test", *, jobs: int = 1, progress: bool = True,
                  case_ids=None, **diagnose_kwargs) -> list:
    """Score every registered case of one split (``"dev"`` or ``"test"``)."""
    from tqdm.auto import tqdm
    cases = [c for c in suite.split(split) if case_ids is None or c.id in case_ids]
    return [run_oos_case(c, suite, jobs=jobs, **diagnose_kwargs)
            for c in tqdm(cases, disable=not progress, desc=f"out-of-sample {split}", unit="case")]


def oos_summary(scores) -> dict:
    """Counts per outcome, the generated count, and the within-family refit gains."""
    counts = {o: sum(s.outcome == o for s in scores) for o in OUTCOMES}
    generated = [s for s in scores if s.outcome != "not_generated"]
    within = [s for s in generated if s.family == "within" and s.outcome == "correct"
              and s.named is not None]
    gains = [s.improvement for s in within if np.isfinite(s.improvement)]
    return {"n": len(scores), "generated": len(generated), **counts,
            "score": (counts["correct"] / len(generated)) if generated else float("nan"),
            "within_family_gain_ok": sum(g >= 0.5 for g in gains), "within_family_named": len(gains)}
