"""Refit: a fit recovers a known parameter of a simulated recording within its stated
uncertainty, the uncertainty matches the seed-to-seed scatter, a null recording earns
nothing, and a recording that does not fit the model is refused with one clear error."""
import numpy as np
import pytest

from machdyn.diagnose import (CyclePredictor, align_recording, diagnose, fit_candidate,
                              prepare_fit_data, resolve_target, simulated_recording)
from machdyn.diagnose.hypotheses import HYPOTHESES
from machdyn.errors import MachdynInputError
from machdyn.io import Recording
from machdyn.models import load_model
from machdyn.paths import resolve

F_CYCLE = 500 / 60                       # paper 1's cam at 500 rpm
G1 = 25.5e-6                             # the model's cam-roller clearance g1 (reduced)


@pytest.fixture(scope="module")
def paper1():
    return load_model(resolve("params/models/dalpiaz1992_3dof.yaml"))


def _fit_backlash(model, truth, seed, noise=60.0, n_cycles=24):
    rec = simulated_recording(truth, channel_dof="y3", n_cycles=n_cycles,
                              cycle_frequency_hz=F_CYCLE, noise_sigma=noise, seed=seed)
    target = resolve_target(model, rec)
    p0 = CyclePredictor(target, F_CYCLE, 2048, 1023)
    s0 = p0.run(model)
    # the synthetic recording's angle origin is exact (t = 0 is cam angle 0), so no offset is
    # estimated: an offset fitted against the base model would absorb part of the backlash's
    # timing effect (a larger gap delays the contact)
    al = align_recording(rec, "signal", s0.channel, simulated_domain="cycle", band_hz=2000.0,
                         estimate_offset=False)
    pred = CyclePredictor(target, F_CYCLE, al.samples_per_cycle, al.max_order,
                          int(al.analysis_orders.min()), np.deg2rad(al.offset_deg))
    h = HYPOTHESES["backlash"]
    (place,) = [p for p in h.places(model) if p.element == "cam_roller"]
    params = h.parameters(model, place, pred.run(model))
    return fit_candidate("backlash", place, params, model, pred, prepare_fit_data(al), seed=seed)


def test_fit_recovers_a_larger_backlash_within_its_uncertainty(paper1):
    # truth: g1 three times the model's (the paper's "a larger backlash explains the
    # shocks"); noise 60 m/s^2 RMS per sample, ~1.5x the effect's RMS: single-cycle SNR < 1
    truth = paper1.with_params("cam_roller", clearance_total=3 * G1)
    fits = [_fit_backlash(paper1, truth, seed) for seed in (1, 2, 3, 4)]
    for f in fits:
        assert f.error is None
        g = f.params["clearance_total"]
        # within 3 stated standard deviations (99.7 % for a Gaussian estimate)
        assert abs(g["value"] - 3 * G1) < 3 * g["std"]
        assert f.bic_delta < 0 and f.p_value < 0.01
        # held-out noise floor: 60 m/s^2 over 12 cycles in the 2 kHz band of 5 kHz is
        # 60/sqrt(12)*sqrt(0.4) = 11 m/s^2, NRMSE 0.056 of the 194 m/s^2 signal; before ~0.10
        assert f.heldout_nrmse_after < 0.6 * f.heldout_nrmse_before
    # the stated std is the seed-to-seed scatter: with 4 seeds the sample sd has ~40 %
    # relative error, so ratio in [0.3, 3] (a wrong-by-10x uncertainty fails)
    values = np.array([f.params["clearance_total"]["value"] for f in fits])
    stds = np.array([f.params["clearance_total"]["std"] for f in fits])
    assert 0.3 < np.std(values, ddof=1) / np.mean(stds) < 3.0


def test_null_recording_earns_no_parameters(paper1):
    # recording = the model itself + noise: the fitted clearance stays near g1 and the
    # held-out test finds no improvement at alpha = 0.01
    f = _fit_backlash(paper1, paper1, seed=5)
    g = f.params["clearance_total"]
    assert abs(g["value"] - G1) < 3 * g["std"]
    assert not (f.p_value < 0.01 and f.bic_delta < 0)


def _rec(n_cycles=20, **kw):
    fs = 10000.0
    n = int(n_cycles / F_CYCLE * fs)
    y = np.random.default_rng(0).normal(size=n)
    args = dict(quantities={"acc": "acceleration"}, dofs={"acc": "y3"}, synthetic=True,
                source="test", speed_hz=F_CYCLE)
    args.update(kw)
    return Recording.from_arrays(fs, {"acc": y}, **args)


def test_recordings_that_do_not_fit_the_model_are_refused(paper1):
    with pytest.raises(MachdynInputError) as e:                   # unknown dof
        diagnose(paper1, _rec(dofs={"acc": "y9"}), progress=False)
    assert e.value.field == "channels.acc.dof" and "y9" in str(e.value) and "y3" in e.value.fix
    with pytest.raises(MachdynInputError) as e:                   # a pressure is no model output
        diagnose(paper1, _rec(quantities={"acc": "pressure"}, units={"acc": "Pa"}), progress=False)
    assert e.value.field == "channels.acc.unit"
    with pytest.raises(MachdynInputError) as e:                   # a force on a dof
        diagnose(paper1, _rec(quantities={"acc": "force"}), progress=False)
    assert e.value.field == "channels.acc.dof" and "element" in str(e.value)
    with pytest.raises(MachdynInputError) as e:                   # model runs at 500 rpm
        diagnose(paper1, _rec(speed_hz=600 / 60), progress=False)
    assert e.value.field == "speed" and "600" in str(e.value)
    with pytest.raises(MachdynInputError) as e:                   # shorter than 16 cycles
        diagnose(paper1, _rec(n_cycles=10), progress=False)
    assert "16" in str(e.value)
    with pytest.raises(MachdynInputError) as e:                   # fs 10 kHz < 2 x 6 kHz
        diagnose(paper1, _rec(), band_hz=6000.0, progress=False)
    assert e.value.field == "fs_hz" and "twice" in str(e.value)


# ---------------------------------------------------------------- decision: multiple testing
def _fake_fits(d):
    """CandidateFit stand-ins with per-held-out-cycle improvements d (m, n)."""
    from types import SimpleNamespace
    return [SimpleNamespace(error=None, improvement=row, p_value=1.0) for row in d]


def test_family_wise_rate_over_correlated_null_candidates_is_controlled():
    # 25 null candidates fitted to the same residual: per held-out cycle improvements share
    # a common symmetric part (correlation 0.8 between candidates), 12 held-out cycles
    # (a 24-cycle record). Over 400 seeded replicates the max-T adjusted p-values give at
    # least one p < 0.05 in a fraction consistent with 0.05 (binomial(400, 0.05): mean 20,
    # P(X >= 33) < 0.3 %), while the smallest per-candidate p does so far more often (the
    # inflation the adjustment removes; ~ 1 - 0.95^m_eff with m_eff > 3 here)
    from machdyn.diagnose._decide import family_wise_p
    rng = np.random.default_rng(7)
    # every sign pattern of 12 cycles, for the per-candidate (unadjusted) exact p-values
    eps = 1.0 - 2.0 * ((np.arange(4096)[:, None] >> np.arange(12)) & 1)
    any_family = any_single = 0
    for _ in range(400):
        common = rng.normal(size=12)
        d = np.sqrt(0.8) * common + np.sqrt(0.2) * rng.normal(size=(25, 12))
        any_family += min(family_wise_p(_fake_fits(d))) < 0.05
        t = np.einsum("cr,pr->cp", d / np.sqrt(np.sum(d ** 2, axis=1))[:, None], eps)
        any_single += np.min(np.mean(t >= t[:, :1] - 1e-12, axis=1)) < 0.05  # col 0: no flip
    assert any_family <= 32
    assert any_single >= 2 * 32


def test_a_real_improvement_survives_the_adjustment():
    # one candidate improves every held-out cycle by 3 sd of the null candidates' scatter:
    # its adjusted p is at the exact test's resolution (all 2^12 flips enumerated; only the
    # observed pattern reaches its statistic) and below alpha = 0.01; nulls stay large
    from machdyn.diagnose._decide import family_wise_p
    rng = np.random.default_rng(3)
    d = rng.normal(size=(25, 12))
    d[4] = 3.0 + rng.normal(size=12)
    p = family_wise_p(_fake_fits(d))
    assert p[4] == pytest.approx(1 / 4096) and p[4] < 0.01
    assert np.median(np.delete(p, 4)) > 0.3


def test_a_wrong_angle_offset_of_a_few_samples_is_reestimated_with_the_fit(paper1):
    # the alignment's offset is a nuisance parameter refitted with every prediction
    # (refit_offset_deg, +-3 deg): a predictor whose offset is 2 angle samples off (the
    # synthetic recording's true offset is 0) fits the larger backlash as well as the right
    # one, and reports the re-estimated offset (back to 0 within a tenth of a sample: the
    # cross-correlation's Newton step is sub-sample)
    truth = paper1.with_params("cam_roller", clearance_total=3 * G1)
    rec = simulated_recording(truth, channel_dof="y3", n_cycles=24, cycle_frequency_hz=F_CYCLE,
                              noise_sigma=60.0, seed=1)
    target = resolve_target(paper1, rec)
    s0 = CyclePredictor(target, F_CYCLE, 2048, 1023).run(paper1)
    al = align_recording(rec, "signal", s0.channel, simulated_domain="cycle", band_hz=2000.0,
                         estimate_offset=False)
    h = HYPOTHESES["backlash"]
    (place,) = [p for p in h.places(paper1) if p.element == "cam_roller"]
    step = 2 * np.pi / al.samples_per_cycle
    fits = []
    for off in (0.0, 2 * step):
        pred = CyclePredictor(target, F_CYCLE, al.samples_per_cycle, al.max_order,
                              int(al.analysis_orders.min()), off)
        fits.append(fit_candidate("backlash", place, h.parameters(paper1, place, pred.run(paper1)),
                                  paper1, pred, prepare_fit_data(al), seed=1))
    right, wrong = fits
    assert abs(np.deg2rad(wrong.offset_deg)) < 0.1 * step
    assert abs(np.deg2rad(wrong.base_offset_deg)) < 0.5 * step   # the base's: 0.25, biased
    assert wrong.heldout_nrmse_after == pytest.approx(right.heldout_nrmse_after, rel=0.02)
    g_r, g_w = (f.params["clearance_total"] for f in fits)
    assert abs(g_w["value"] - g_r["value"]) < 0.5 * g_r["std"]


def test_stability_memo_returns_the_sweep_of_the_same_values_only(paper1):
    # the memo of the fit's bounds (_stability_of) keys on the values, not the Model object:
    # a second object with the same values hits it; any edited value is swept anew and
    # gives exactly what stable_time_step gives
    from machdyn.diagnose._fit import _stability_of
    from machdyn.integrators.stability import stable_time_step
    first = _stability_of(paper1)
    assert first == stable_time_step(paper1)
    same = paper1.with_params("lever", stiffness=paper1.element("lever").params["stiffness"])
    assert same is not paper1 and _stability_of(same) is first
    stiff = paper1.with_params("lever", stiffness=4.0 * paper1.element("lever").params["stiffness"])
    lim = _stability_of(stiff)
    assert lim == stable_time_step(stiff) and lim.dt_max_s < first.dt_max_s
    # a value the sweep does not read (the clearance: gaps count as closed) is a new key, same limit
    heavy = paper1.with_params("cam_roller", clearance_total=2.0 * paper1.element(
        "cam_roller").params["clearance_total"])
    assert _stability_of(heavy) == stable_time_step(heavy)


def test_stability_memo_shares_the_sweep_of_a_model_that_differs_by_a_friction_only(paper1):
    # the sweep linearises springs and contacts only (friction has no tangent stiffness):
    # the coulomb_friction hypothesis' corners (another seal force, a new friction element)
    # reuse the base model's sweep, which is exactly what stable_time_step gives for them;
    # a stiffness edit next to the friction is swept anew
    from machdyn.diagnose._fit import _stability_of
    from machdyn.integrators.stability import stable_time_step
    from machdyn.models import Element
    # (paper 1's guide friction reads its tan(psi) from a table over a coordinate the
    # sweep then moves: that one is a different key)
    base = paper1.without_element("guide_friction")
    for ref, edited in ((paper1, paper1.with_params("guide_friction", seal_force=40.0)),
                        (base, base.with_element(Element("f1", "coulomb_friction", "ground",
                                                         "y3", {"mu": 1e-3, "seal_force": 5.0,
                                                                "normal_from": "rod"})))):
        first = _stability_of(ref)
        assert _stability_of(edited) is first
        assert stable_time_step(edited) == first
    stiff = paper1.with_params("lever", stiffness=4.0 * paper1.element("lever").params["stiffness"])
    assert _stability_of(stiff) is not first and _stability_of(stiff) == stable_time_step(stiff)
