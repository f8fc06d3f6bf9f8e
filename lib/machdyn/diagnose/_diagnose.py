"""``diagnose``: align, locate, explain (hypotheses), refit, decide, iterate — one call.

See ``docs/diagnose.md`` for the method. The recording's sidecar maps each channel to a
model coordinate (``dof``), quantity and unit; a channel with role ``drive`` whose ``dof``
is a model input prescribes that input (the measured motion, cubic spline in time), the
compared channel is the model's prediction of a measured one.
"""
from __future__ import annotations

import dataclasses
import time
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from machdyn.errors import MachdynInputError

from ._align import CycleAlignment, align_recording
from ._decide import decide
from ._fit import CyclePredictor, fit_candidate, prepare_fit_data, resolve_target
from ._locate import locate_mismatch
from ._report import build_report
from .hypotheses import get_hypotheses
from .hypotheses.inputs import with_input_law

__all__ = ["diagnose", "DiagnosisResult", "DiagnosisStep"]


@dataclass
class DiagnosisStep:
    """One iteration: the mismatch it started from, the candidates, the decision."""

    step: int
    alignment: CycleAlignment
    mismatch: object
    fits: list
    decision: object
    base_prediction: np.ndarray
    mismatch_after: object = None


@dataclass
class DiagnosisResult:
    """What :func:`diagnose` found.

    Attributes
    ----------
    report : dict
        Validates against ``docs/diagnose.schema.json``.
    verdict : str
    best : CandidateFit or None
        The first effect added (``report["best"]``).
    steps : list of DiagnosisStep
    model : Model
        The base model with every accepted effect added.
    alignment, mismatch
        Of the base model.
    runtime_s : float
    predictor : CyclePredictor
        With the final model's settled state as its warm state.
    kernel_signatures : int
        Compiled specialisations of the FD kernel (in this process and every worker) at
        the end: 1 — every candidate runs through the same compiled kernel.
    """

    report: dict
    verdict: str
    best: object
    steps: list
    model: object
    alignment: object
    mismatch: object
    runtime_s: float = 0.0
    files: dict = field(default_factory=dict)
    base_prediction: np.ndarray | None = None
    predictor: object = None
    kernel_signatures: int = 0

    @property
    def accepted(self) -> list:
        """The named effects in order (the best candidate of every accepted step)."""
        return [s.decision.best for s in self.steps if s.decision.best is not None]

    def write(self, out_dir, *, figures: bool = True) -> dict:
        """Write ``report.json``, ``report.md`` and the figures to ``out_dir`` (atomic)."""
        from ._write import write_outputs
        self.files = write_outputs(self, out_dir, figures=figures)
        return self.files


def _kernel_signatures() -> int:
    from machdyn.integrators.specialise import max_kernel_signatures
    return max_kernel_signatures()


def _load(model, recording):
    if isinstance(model, (str, Path)):
        from machdyn.models import load_model
        model = load_model(model)
    if isinstance(recording, (str, Path)):
        from machdyn.io import load_recording
        recording = load_recording(recording)
    return model, recording


def _apply_drives(model, recording):
    """Channels with role 'drive' on a model input prescribe it (cubic spline in time)."""
    from machdyn.models.laws import TimeTableLaw
    label = getattr(recording, "path", None)
    inputs = {i.id for i in model.inputs}
    for name, ch in recording.channels.items():
        if ch.role != "drive":
            continue
        if ch.dof not in inputs:
            raise MachdynInputError(
                f"drive channel '{name}' names '{ch.dof}', not an input of model '{model.name}'",
                file=label, field=f"channels.{name}.dof",
                fix=f"name one of the model's inputs ({', '.join(sorted(inputs)) or 'none'}) or "
                    "set role 'measure'")
        model = with_input_law(model, ch.dof, TimeTableLaw(np.asarray(recording.time_s) -
                                                           float(recording.time_s[0]),
                                                           np.asarray(ch.data), False))
    return model


def _cycle_frequency(recording, cycles_per_rev):
    from machdyn.signal import tach_edge_times
    if recording.tach_channel is not None:
        edges = tach_edge_times(recording[recording.tach_channel], recording.fs_hz)
        if edges.size >= 2:
            return (edges.size - 1) / (edges[-1] - edges[0]) * cycles_per_rev
    if recording.speed_hz is not None:
        return recording.speed_hz * cycles_per_rev
    raise MachdynInputError(
        "the recording declares no speed and no tach: the cycle-based diagnosis needs the "
        "machine's cycle (time-domain diagnosis of acyclic records is stage 3)",
        file=getattr(recording, "path", None), field="speed",
        fix="add \"speed\": {\"value\": ..., \"unit\": \"rpm\"} or a tach channel to the sidecar")


def _check_periodic(model, f_cycle, recording):
    """The model's inputs must repeat at the recording's cycle (same speed).

    A rotational input repeats when its angle advances by a whole number of turns per cycle
    (a shaft at constant speed, or geared to the cycle: paper 2's motor pulley turns twice
    per camshaft revolution); any other input must return to the same value.
    """
    period = 1.0 / f_cycle
    t = np.linspace(period, 2 * period, 257)
    laws = [(i.id, i.law, i.kind == "rotational") for i in model.inputs]
    laws += [(e.id, e.params["law"], False) for e in model.elements
             if e.type == "external_force"]
    for lid, law, rotational in laws:
        x1 = np.asarray(law.evaluate(t)[0], float)
        x2 = np.asarray(law.evaluate(t + period)[0], float)
        span = max(float(np.ptp(x1)), float(np.max(np.abs(x1))), 1e-300)
        d = x2 - x1
        if rotational:
            turns = np.round(np.mean(d) / (2 * np.pi))
            d = d - 2 * np.pi * turns
            span = max(span if turns == 0 else 2 * np.pi, 1e-300)
        if np.max(np.abs(d)) > 1e-3 * span:
            raise MachdynInputError(
                f"model input '{lid}' does not repeat at the recording's cycle "
                f"({f_cycle:.6g} cycles/s, {60 * f_cycle:.6g} rpm): the model runs at another speed",
                file=getattr(recording, "path", None), field="speed",
                fix="simulate the model at the recording's speed (e.g. the input law's speed "
                    "argument), or check the sidecar's speed / cycles_per_rev")


def _hold_params(effect, params, hold):
    """Parameters with the ``hold`` entries ``"effect.param": value`` fixed (lo = hi = value)."""
    if not hold:
        return params
    return [dataclasses.replace(p, value=float(hold[f"{effect}.{p.name}"]),
                                lo=float(hold[f"{effect}.{p.name}"]),
                                hi=float(hold[f"{effect}.{p.name}"]))
            if f"{effect}.{p.name}" in hold else p for p in params]


def _check_hold(hold, hyps):
    """``hold`` keys must name a parameter of a hypothesis tried (else one clear error)."""
    if not hold:
        return {}
    from .hypotheses import HYPOTHESES
    effects = {h.effect for h in hyps}
    out = {}
    for key, value in dict(hold).items():
        effect, _, name = str(key).partition(".")
        if effect not in HYPOTHESES or not name:
            raise MachdynInputError(
                f"hold key '{key}' does not name a hypothesis parameter", field="hold",
                fix="write 'effect.parameter=value', e.g. 'coulomb_friction.mu=1e-4' "
                    f"(effects: {', '.join(sorted(HYPOTHESES))})")
        if effect not in effects:
            raise MachdynInputError(f"hold key '{key}': effect '{effect}' is not tried",
                                    field="hold", fix="add it to --effects or drop the hold")
        try:
            v = float(value)
        except (TypeError, ValueError):
            v = float("nan")
        if not np.isfinite(v):
            raise MachdynInputError(f"hold '{key}' = {value!r} is not a finite number (SI)",
                                    field="hold", fix="give the held value in SI units")
        out[str(key)] = v
    return out


def _candidates(hyps, model, mismatch, alignment, sim, exclude=(), hold=None):
    """Candidates (effect, place, parameters, signature), best signature first.

    ``hold`` (``{"effect.param": value}``, SI) fixes parameters the user knows (e.g. a
    friction's load-proportional coefficient on a device with a constant normal force).
    """
    out = []
    for h in hyps:
        try:
            places = h.places(model, mismatch, sim)
        except Exception:  # noqa: BLE001 - a hypothesis that does not fit this model is skipped
            continue
        for w in places:
            try:
                params = h.parameters(model, w, sim)
                h.apply(model, w, {p.name: p.value for p in params})
            except Exception:  # noqa: BLE001
                continue
            if (h.effect, w) in exclude:
                continue
            try:
                sig = float(h.signature(alignment, mismatch, model, sim, w))
            except Exception:  # noqa: BLE001
                sig = 0.0
            out.append((h.effect, w, _hold_params(h.effect, params, hold), sig))
    out.sort(key=lambda c: -c[3])
    return out


def _expected_cost(cand):
    """Relative cost of a candidate's fit: coarse-scan points + least-squares evaluations."""
    from .hypotheses import HYPOTHESES
    eff, _w, params, _sig = cand
    free = [i for i, p in enumerate(params) if p.hi > p.lo]
    axes = [i for i in getattr(HYPOTHESES.get(eff), "coarse_parameters", ()) if i in free][:2]
    return 7 ** len(axes) + 20 * len(free)


#: ``(fit_fn, fit_args)`` of the running ``_run_fits``: fork workers inherit it, so the
#: base model and predictor are not pickled per candidate and keep their identity (the
#: per-process caches of ``_fit`` are keyed by it)
_FORK_SHARED = None


def _shared_fit(effect, where, params, **kw):
    fit_fn, fit_args = _FORK_SHARED
    return fit_fn(effect, where, params, *fit_args, **kw)


def _run_fits(cands, fit_fn, fit_args, *, jobs, seed, progress, seeds=None, extra=None,
              desc="diagnose"):
    """Fit every candidate ``(effect, place, params, signature)``, in worker processes when
    ``jobs > 1`` (fork: the compiled kernel is shared, not recompiled); results in the
    candidates' order. ``fit_fn(effect, place, params, *fit_args, signature=, seed=)`` is
    :func:`fit_candidate` (cycle path) or the time path's fit; the tqdm bar names the
    candidates being fitted. ``seeds`` (default ``seed + k``) and ``extra`` (keyword
    arguments of ``fit_fn``, one dict per candidate) are per candidate."""
    global _FORK_SHARED
    from tqdm.auto import tqdm
    seeds = [seed + k for k in range(len(cands))] if seeds is None else list(seeds)
    extra = [{} for _ in cands] if extra is None else list(extra)
    bar = tqdm(total=len(cands), desc=desc, disable=not progress, leave=False)
    fits = []
    try:
        if jobs <= 1:
            for k, (eff, w, params, sig) in enumerate(cands):
                bar.set_postfix_str(f"fitting {eff}@{w.label}")
                fits.append(fit_fn(eff, w, params, *fit_args, signature=sig, seed=seeds[k],
                                   **extra[k]))
                bar.update()
        else:
            import multiprocessing as mp
            ctx = mp.get_context("fork") if "fork" in mp.get_all_start_methods() else None
            # longest first (a 7 x 7 coarse grid, many free parameters), so that no worker
            # is left with one long fit at the end
            order = sorted(range(len(cands)), key=lambda k: -_expected_cost(cands[k]))
            if ctx is not None:
                _FORK_SHARED = (fit_fn, fit_args)
            with ProcessPoolExecutor(max_workers=int(jobs), mp_context=ctx) as pool:
                if ctx is not None:
                    futs = {pool.submit(_shared_fit, *cands[k][:3], signature=cands[k][3],
                                        seed=seeds[k], **extra[k]): cands[k][:2] for k in order}
                else:
                    futs = {pool.submit(fit_fn, *cands[k][:3], *fit_args,
                                        signature=cands[k][3], seed=seeds[k], **extra[k]):
                            cands[k][:2] for k in order}
                pending = set(futs)
                while pending:       # the bar names the candidates being fitted right now
                    done, pending = wait(pending, timeout=0.5, return_when=FIRST_COMPLETED)
                    for fut in done:
                        fits.append(fut.result())
                        bar.update()
                    # the pool takes them in submission order; a few more than `jobs`
                    # already count as running (queued to the workers)
                    running = [lab for f, lab in futs.items()
                               if f in pending and f.running()][:int(jobs)]
                    if running:
                        bar.set_postfix_str("fitting " + ", ".join(f"{e}@{w.label}"
                                                                   for e, w in running))
            order = {(e, w): i for i, (e, w, _p, _s) in enumerate(cands)}
            fits.sort(key=lambda f: order[(f.effect, f.where)])
    finally:
        _FORK_SHARED = None
        bar.close()
    return fits


#: Candidates refitted in full after the screen (``diagnose(screen=True)``): the best
#: SCREEN_KEEP by the screen's bic_delta, every other whose screen bic_delta is at least
#: SCREEN_BIC_SHARE of the best one's (a gain of the same order), and every candidate the
#: screen could not scan (a hypothesis without coarse parameters, e.g. speed_fluctuation:
#: its screen is its start value only, which says nothing about its fit).
SCREEN_KEEP = 4
SCREEN_BIC_SHARE = 0.5


def _plausible(screened) -> list:
    """Indices of the screened candidates that get the full refit (see SCREEN_KEEP)."""
    ok = [i for i, f in enumerate(screened) if f.error is None and f.start is not None]
    ok.sort(key=lambda i: screened[i].bic_delta)
    keep = set(ok[:SCREEN_KEEP]) | {i for i in ok if not screened[i].start.get("scanned", True)}
    if ok and screened[ok[0]].bic_delta < 0:
        best = screened[ok[0]].bic_delta
        keep |= {i for i in ok if screened[i].bic_delta <= SCREEN_BIC_SHARE * best}
    return sorted(keep)


def _screen_and_fit(cands, fit_args, *, jobs, seed, progress, screen):
    """Every candidate's fit: with ``screen``, a cheap screen of all
    (``fit_candidate(..., screen=True)``) and the full refit of the plausible ones
    (:func:`_plausible`), continued from the screen's best scan point with the candidate's
    own seed; the others keep their screen scores (they stay in the family of the max-T
    test). Without, the full fit of every candidate."""
    from ._fit import prewarm_base
    prewarm_base(*fit_args)
    if not screen:
        return _run_fits(cands, fit_candidate, fit_args, jobs=jobs, seed=seed,
                         progress=progress)
    fits = _run_fits(cands, fit_candidate, fit_args, jobs=jobs, seed=seed, progress=progress,
                     extra=[{"screen": True} for _ in cands], desc="screen")
    pick = _plausible(fits)
    refits = _run_fits([cands[i] for i in pick], fit_candidate, fit_args, jobs=jobs,
                       seed=seed, progress=progress, seeds=[seed + i for i in pick],
                       extra=[{"start": fits[i].start} for i in pick], desc="refit")
    for i, f in zip(pick, refits):
        f.runtime_s += fits[i].runtime_s
        f.nfev += fits[i].nfev
        f.cycles_simulated += fits[i].cycles_simulated
        fits[i] = f
    return fits


def diagnose(model, recording, *, channel=None, effects=None, jobs=1, false_alarm_rate=0.01,
             seed=0, out_dir=None, progress=True, band_hz=None, cycles_per_rev=1,
             max_steps=3, n_boot=None, max_candidates=60, figures=True,
             warm_start=True, validation=None, hold=None, screen=True) -> DiagnosisResult:
    """Find where a model and a recording differ, name the missing physics, refit, iterate.

    Parameters
    ----------
    model : Model or path
        The base model (``docs/model-format.md``).
    recording : Recording or path
        The recording (SI CSV + sidecar, ``docs/recording-format.md``); needs a speed or a
        tach (cycle).
    channel : str, optional
        Compared channel (default: the only measured channel with a ``dof``).
    effects : list of str or str, optional
        Hypotheses to try (default: the whole vocabulary, ``hypotheses.EFFECTS``).
    jobs : int
        Worker processes for the candidate fits.
    false_alarm_rate : float
        alpha: family-wise false-alarm rate of the locate step and level of the
        candidates' held-out test.
    seed : int
        Seed of every random draw (sign flips).
    out_dir : path, optional
        Write ``report.json``, ``report.md`` and figures there.
    progress : bool
        tqdm bar naming the candidate being fitted.
    band_hz : float or (lo, hi), optional
        Band of interest, Hz (the recording must be sampled at >= twice its top). Default
        ``0.4 fs``: clear of any anti-alias filter's roll-off, which the model does not have.
    cycles_per_rev : int or 1/int
        Machine cycles per tach/speed revolution.
    max_steps : int
        Most effects added one after the other.
    n_boot : int, optional
        Replicates of the locate step (default ``max(400, 20 / alpha)``).
    max_candidates : int
        Candidates refitted per step, best signatures first (the signature orders and
        prunes, the refit decides).
    figures : bool
        Draw figures into ``out_dir``.
    validation : Recording or path, optional
        Records without a cycle only: a second recording held out for scoring
        (``docs/diagnose.md``, "Records without a cycle").
    screen : bool
        Two stages (default): every candidate is screened (its coarse scan at a looser
        settling tolerance, scored on the best scan point) and only the plausible ones
        are refitted in full (``SCREEN_KEEP``, ``SCREEN_BIC_SHARE``); False: the full fit
        of every candidate (the diagnoser before issue 13, section 6).
    warm_start : bool
        Start every simulation from the base model's (or the previous evaluation's)
        settled state (default); False: from rest (slower, for comparison).
    hold : dict, optional
        ``{"effect.parameter": value}`` (SI): parameters fixed at a known value in every
        candidate of that effect, e.g. ``{"coulomb_friction.mu": 1e-4}`` for a device whose
        friction normal force is a constant preload (not the transmitted force). Keys must
        name a tried hypothesis' parameter.

    Returns
    -------
    DiagnosisResult

    Raises
    ------
    MachdynInputError
        A recording that does not fit the model: unknown channel or dof, a unit that is not
        the model output's, a drive channel on a non-input, a record shorter than the
        cycles the noise floor needs, a sample rate below twice the band of interest, a
        model that runs at another speed, no speed/tach.
    """
    t_start = time.perf_counter()
    alpha = float(false_alarm_rate)
    model, recording = _load(model, recording)
    if recording.speed_hz is None and recording.tach_channel is None:   # no cycle: stage 3
        from ._timedomain import diagnose_in_time
        return diagnose_in_time(model, recording, channel=channel, effects=effects, jobs=jobs,
                                false_alarm_rate=alpha, seed=seed, out_dir=out_dir,
                                progress=progress, band_hz=band_hz, validation=validation,
                                max_steps=max_steps, max_candidates=max_candidates,
                                figures=figures, hold=hold)
    hyps = get_hypotheses(effects)
    hold = _check_hold(hold, hyps)
    target = resolve_target(model, recording, channel)
    model = _apply_drives(model, recording)
    f_cycle = _cycle_frequency(recording, float(cycles_per_rev))
    _check_periodic(model, f_cycle, recording)
    pred0 = CyclePredictor(target, f_cycle, 2048, 1023, 1, 0.0)
    base0 = pred0.run(model)
    raw_base = np.asarray(target.extract(base0.result), float)[base0.start_index:
                                                               base0.start_index + base0.samples]
    from ._align import _resample_cycle, _shift_cycles
    raw_base = _shift_cycles(raw_base[None, :], 2 * np.pi * base0.shift_s * f_cycle)[0]
    if band_hz is None:       # stay clear of the anti-alias / decimation roll-off near Nyquist
        band_hz = 0.4 * recording.fs_hz
    al = align_recording(recording, target.channel, raw_base, simulated_domain="cycle",
                         band_hz=band_hz, cycles_per_rev=cycles_per_rev,
                         simulated_unit=target.unit, simulated_dof=None)
    predictor = CyclePredictor(target, f_cycle, al.samples_per_cycle, al.max_order,
                               int(al.analysis_orders.min()), float(np.deg2rad(al.offset_deg)),
                               output_samples=max(2048, 2 * al.samples_per_cycle),
                               warm=bool(warm_start))
    # warm start: the base model's settled state is where every candidate's runs begin
    predictor, base_sim = predictor.with_warm_state(model, noise_floor=prepare_fit_data(al).sigma)
    mm = locate_mismatch(al, false_alarm_rate=alpha, seed=seed, n_boot=n_boot)
    steps, current, al_k, mm_k, tried = [], model, al, mm, set()
    base_pred = base_sim.channel
    sig0 = _kernel_signatures()
    for k in range(int(max_steps)):
        if not mm_k.significant:
            break
        sim = base_sim if k == 0 else predictor.run(current)
        cands = _candidates(hyps, current, mm_k, al_k, sim, exclude=tried,
                            hold=hold)[:int(max_candidates)]
        data = prepare_fit_data(al_k)
        fits = _screen_and_fit(cands, (current, predictor, data), jobs=jobs,
                               seed=seed + 1000 * k, progress=progress, screen=screen)
        dec = decide(fits, alpha, seed=seed + 1000 * k)
        steps.append(DiagnosisStep(k + 1, al_k, mm_k, fits, dec, sim.channel))
        if dec.best is None:
            break
        tried.add((dec.best.effect, dec.best.where))
        current = dec.best.model
        # the next step's base: the accepted model, its motion from rest as the warm state
        # (the candidates' scores start from rest too, see fit_candidate), at the angle
        # offset re-estimated with it (the alignment's offset was estimated against the
        # model that lacked the effect, which biases it: 2 deg for the 1-dof friction case)
        if dec.best.offset_deg is not None:
            predictor = dataclasses.replace(predictor,
                                            offset_rad=float(np.deg2rad(dec.best.offset_deg)))
        predictor, new_sim = predictor.with_warm_state(current, noise_floor=data.sigma)
        new_pred = new_sim.channel
        al_k = dataclasses.replace(al_k, simulated_cycles=new_pred[None, :],
                                   offset_deg=float(np.rad2deg(predictor.offset_rad)))
        mm_k = locate_mismatch(al_k, false_alarm_rate=alpha, seed=seed + k + 1, n_boot=n_boot)
        steps[-1].mismatch_after = mm_k
    result = _assemble(model, recording, target, al, mm, steps, current, alpha)
    result.runtime_s = time.perf_counter() - t_start
    result.base_prediction = base_pred
    result.predictor = predictor
    result.kernel_signatures = max([_kernel_signatures()] +
                                   [f.kernel_signatures for s in steps for f in s.fits])
    if result.kernel_signatures > sig0:
        import warnings
        warnings.warn(f"the FD kernel was recompiled during the diagnosis ({sig0} -> "
                      f"{result.kernel_signatures} signatures)", RuntimeWarning, stacklevel=2)
    if out_dir is not None:
        result.write(out_dir, figures=figures)
    return result


def _verdict_and_sequence(mm, steps):
    """The decision of a diagnosis from its steps (shared by the cycle and time paths).

    Returns
    -------
    verdict : str
    best : CandidateFit or None
        The first effect added.
    tied : list of str or None
        Labels of the tied candidates when the verdict is ``ambiguous``.
    candidates : list of dict
        The first step's ranked candidates (report form).
    sequence : list of dict or None
        One entry per accepted effect (report form).
    """
    first = steps[0] if steps else None
    accepted = [s for s in steps if s.decision.best is not None]
    if not mm.significant:
        verdict, best, tied = "no_significant_mismatch", None, None
    elif first is None:                       # located, nothing tried (max_steps=0)
        verdict, best, tied = "missing_physics", None, None
    elif accepted:
        verdict, best, tied = "missing_physics", accepted[0].decision.best, None
    elif first.decision.verdict == "ambiguous":
        verdict, best, tied = "ambiguous", None, [f.label for f in first.decision.tied]
    else:                                     # located above the floor, nothing explains it
        verdict, best, tied = "unexplained_mismatch", None, None
    candidates = [f.to_report() for f in first.decision.ranked] if first else []
    sequence = None
    if accepted:
        sequence = []
        for s in accepted:
            b = s.decision.best
            after = getattr(s, "mismatch_after", None)
            sequence.append({"step": s.step, "effect": b.effect, "where": b.where.to_dict(),
                             "nrmse_after": float(b.nrmse_after),
                             "heldout_nrmse_after": float(b.heldout_nrmse_after),
                             "bic_delta": float(b.bic_delta),
                             "p_value": float(b.p_value if b.p_family is None else b.p_family),
                             "mismatch_after": None if after is None else after.to_dict()})
        last = steps[-1]
        if last.decision.verdict == "ambiguous":
            sequence[-1]["stopped"] = "ambiguous: " + ", ".join(f.label for f in last.decision.tied)
    return verdict, best, tied, candidates, sequence


def _recording_info(recording, target) -> dict:
    """The report's ``recording`` object."""
    return {"file": None if recording.path is None else str(recording.path),
            "channel": target.channel, "synthetic": recording.synthetic, "unit": target.unit}


def _assemble(model, recording, target, al, mm, steps, current, alpha):
    verdict, best, tied, candidates, sequence = _verdict_and_sequence(mm, steps)
    report = build_report(mm, candidates=candidates, best=None if best is None else best.to_report(),
                          tied=tied, sequence=sequence, verdict=verdict, nrmse_before=al.nrmse,
                          recording=_recording_info(recording, target),
                          model=str(model.source or model.name))
    return DiagnosisResult(report, verdict, best, steps, current, al, mm)
