"""The two-stage diagnosis (issue 13, section 6: speed): a cheap screen of every candidate,
the full refit of the plausible ones, and the base-model settle shared by the candidates.

Reference: the full fit of every candidate (``diagnose(..., screen=False)``, the diagnoser
before the screen). The screen must not change the decision, and a refit continued from
the screen's best scan point must land where the full fit (scan + least squares) lands.
Model: the 1-dof base-excited oscillator (``params/models/demo_oscillator_1dof.yaml``),
which simulates in milliseconds; the recording has a 0.3 N dry friction on x1 hidden
below the single-cycle noise (as in tests/test_diagnose_end_to_end.py)."""
import numpy as np
import pytest

from machdyn.diagnose import diagnose, simulated_recording
from machdyn.models import Element, load_model
from machdyn.paths import resolve

OSC_F = 7.3


@pytest.fixture(scope="module")
def oscillator():
    return load_model(resolve("params/models/demo_oscillator_1dof.yaml"))


@pytest.fixture(scope="module")
def friction_recording(oscillator):
    truth = oscillator.with_element(Element("seal", "coulomb_friction", "ground", "x1",
                                            {"mu": 0.0, "seal_force": 0.3}))
    return simulated_recording(truth, channel_dof="x1", n_cycles=24, cycle_frequency_hz=OSC_F,
                               fs_hz=5000.0, noise_sigma=0.34, seed=1)


def _fit_setup(model, rec):
    """(predictor, data, candidates) of diagnose()'s first step, without the fits."""
    from machdyn.diagnose import _diagnose as D
    from machdyn.diagnose._fit import CyclePredictor, prepare_fit_data, resolve_target
    from machdyn.diagnose._align import align_recording, _shift_cycles
    from machdyn.diagnose._locate import locate_mismatch
    from machdyn.diagnose.hypotheses import get_hypotheses
    target = resolve_target(model, rec)
    pred0 = CyclePredictor(target, OSC_F, 2048, 1023, 1, 0.0)
    base0 = pred0.run(model)
    raw = np.asarray(target.extract(base0.result), float)[base0.start_index:
                                                          base0.start_index + base0.samples]
    raw = _shift_cycles(raw[None, :], 2 * np.pi * base0.shift_s * OSC_F)[0]
    al = align_recording(rec, target.channel, raw, simulated_domain="cycle",
                         band_hz=0.4 * rec.fs_hz, simulated_unit=target.unit,
                         simulated_dof=None)
    pred = CyclePredictor(target, OSC_F, al.samples_per_cycle, al.max_order,
                          int(al.analysis_orders.min()), float(np.deg2rad(al.offset_deg)),
                          output_samples=max(2048, 2 * al.samples_per_cycle))
    data = prepare_fit_data(al)
    pred, sim = pred.with_warm_state(model, noise_floor=data.sigma)
    mm = locate_mismatch(al, seed=0)
    cands = D._candidates(get_hypotheses(["coulomb_friction", "stiffness_change"]), model,
                          mm, al, sim)
    return pred, data, cands


def test_refit_from_the_screen_lands_where_the_full_fit_lands(oscillator, friction_recording):
    from machdyn.diagnose._fit import fit_candidate
    pred, data, cands = _fit_setup(oscillator, friction_recording)
    eff, where, params, sig = next(c for c in cands if c[0] == "coulomb_friction")
    full = fit_candidate(eff, where, params, oscillator, pred, data, signature=sig, seed=3)
    scr = fit_candidate(eff, where, params, oscillator, pred, data, signature=sig, seed=3,
                        screen=True)
    ref = fit_candidate(eff, where, params, oscillator, pred, data, signature=sig, seed=3,
                        start=scr.start)
    assert full.error is None and scr.error is None and ref.error is None
    assert scr.screened and not ref.screened
    # the screen skips the least squares: its parameters carry no uncertainty
    assert all(v["std"] is None for v in scr.params.values())
    # the refit skips the scan (fewer evaluations than scan + least squares) ...
    assert ref.nfev < full.nfev
    # ... and lands on the full fit's values within a quarter of their standard deviation
    # (the two differ only in which settled state each evaluation starts from: the warm
    # start's remaining transient is 2 % of the noise floor; measured 0.19 sd on mu, which
    # trades off against the seal force along a flat valley)
    for name, v in full.params.items():
        assert abs(ref.params[name]["value"] - v["value"]) < 0.25 * v["std"], name
    assert ref.heldout_nrmse_after == pytest.approx(full.heldout_nrmse_after, rel=1e-3)
    assert ref.p_value == pytest.approx(full.p_value, abs=0.01)


def test_the_base_settle_is_shared_only_for_the_same_model_state_and_step(oscillator,
                                                                         friction_recording):
    from machdyn.diagnose import _fit as F
    pred, data, _ = _fit_setup(oscillator, friction_recording)
    lim = F._stability_of(oscillator)
    dt = F.auto_time_step(lim.dt_max_s, pred.output_rate_hz, F.SAFETY)
    F._BASE_SETTLE_CACHE.clear()
    a, st_a, fresh_a = F._settled_base(pred, oscillator, dt, lim, data.sigma)
    b, st_b, fresh_b = F._settled_base(pred, oscillator, dt, lim, data.sigma)
    assert fresh_a and not fresh_b
    # the shared result is the one a fresh settle gives (same model, state and step)
    ref, st_ref = pred.run_warm(oscillator, dt_s=dt, stability=lim, noise_floor=data.sigma,
                                fraction=F.FINAL_FRACTION, max_cycles=pred.max_warm)
    np.testing.assert_array_equal(b.channel, ref.channel)
    np.testing.assert_array_equal(st_b.positions, st_ref.positions)
    # another step, another model object with other values: settled anew
    assert F._settled_base(pred, oscillator, 0.5 * dt, lim, data.sigma)[2]
    stiffer = oscillator.with_params("base_spring", stiffness=1.2e4)
    c, _, fresh_c = F._settled_base(pred, stiffer, dt, lim, data.sigma)
    assert fresh_c and not np.allclose(c.channel, a.channel)


@pytest.mark.parametrize("case", ["friction", "null"])
def test_two_stage_diagnosis_decides_as_the_full_fit_of_every_candidate(oscillator,
                                                                       friction_recording,
                                                                       case):
    rec = friction_recording if case == "friction" else simulated_recording(
        oscillator, channel_dof="x1", n_cycles=24, cycle_frequency_hz=OSC_F, fs_hz=5000.0,
        noise_sigma=0.34, seed=2)
    fast = diagnose(oscillator, rec, jobs=1, seed=0, max_steps=1, progress=False)
    full = diagnose(oscillator, rec, jobs=1, seed=0, max_steps=1, progress=False,
                    screen=False)
    assert fast.verdict == full.verdict
    assert [f.label for f in fast.accepted] == [f.label for f in full.accepted]
    if case == "friction":
        assert fast.verdict == "missing_physics"
        assert fast.best.heldout_nrmse_after == pytest.approx(full.best.heldout_nrmse_after,
                                                              rel=0.02)
        nfev = lambda r: sum(f.nfev for s in r.steps for f in s.fits)  # noqa: E731
        assert nfev(fast) < nfev(full)
        # only some candidates were refitted; the others keep their screen scores
        fits = fast.steps[0].fits
        assert any(f.screened for f in fits) and not fast.best.screened
    else:
        assert fast.verdict == full.verdict == "no_significant_mismatch"


def test_the_screen_refits_the_best_and_every_candidate_it_could_not_scan():
    # the rule alone (no simulation): the best SCREEN_KEEP by the screen's bic_delta, those
    # with at least SCREEN_BIC_SHARE of the best gain, and every unscanned candidate (a
    # hypothesis without coarse parameters: its screen is its start value, which says
    # nothing - the suite's speed_fluctuation_1x case was lost that way); failures never
    from machdyn.diagnose._diagnose import SCREEN_BIC_SHARE, SCREEN_KEEP, _plausible
    from machdyn.diagnose._fit import CandidateFit
    from machdyn.diagnose.hypotheses import Place

    def fit(bic, scanned=True, error=None):
        f = CandidateFit("x", Place(dofs=("a",)), bic_delta=bic, error=error)
        f.start = {"scanned": scanned}
        return f

    bics = [-100.0, -60.0, -55.0, -40.0, -30.0, -10.0, -5.0, 3.0]
    fits = [fit(b) for b in bics] + [fit(50.0, scanned=False), fit(-500.0, error="boom")]
    keep = _plausible(fits)
    expect = set(range(SCREEN_KEEP)) | {i for i, b in enumerate(bics)
                                        if b <= SCREEN_BIC_SHARE * bics[0]} | {8}
    assert set(keep) == expect and 9 not in keep and 7 not in keep
