"""Issue 13 Sec. 7 on the SYNTHETIC hardening oscillator (``params/duffing_bench.yaml``).

The bench (``machdyn.bench.duffing_bench``): a Duffing truth driven by a recorded random
force; the user's first model is linear and takes its force from the estimation file
through a ``recorded`` law. Checked here, each against a number that is right or wrong:

* ``--validation`` with a recorded drive: the validation record's own force channel drives
  the validation prediction (main kept the estimation record's force: the hard-wired file);
* the settling rule: the scored samples start after ``ln(1000) / sigma_min``, sigma_min =
  c / (2 m) for the single dof, and a start transient has decayed to 1e-3 there (and not
  much before);
* the ``nonlinear_stiffness`` hypothesis: its edit is the cubic ``k3 = r k / d_ref^2``; its
  fingerprint tells a cubic (odd, symmetric) residual from a linear-in-position (even) one.
"""
from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from machdyn.bench.duffing_bench import load_duffing_bench, write_duffing_bench
from machdyn.diagnose._fit import resolve_target
from machdyn.diagnose._settling import SETTLE_FRACTION, settling_time_s, slowest_decay_rate
from machdyn.diagnose._timedomain import TimePredictor, _prepare, _View
from machdyn.diagnose.hypotheses import HYPOTHESES
from machdyn.diagnose.hypotheses.base import Place
from machdyn.errors import MachdynInputError
from machdyn.io import Recording, load_recording, write_recording
from machdyn.models import load_model, simulate

BAND_HZ = 40.0


@pytest.fixture(scope="module")
def bench(tmp_path_factory):
    out = tmp_path_factory.mktemp("duffing")
    files = write_duffing_bench(out, duration_s=12.0)
    return files, load_duffing_bench()


def _nrmse(a, b):
    return float(np.sqrt(np.mean((a - b) ** 2)) / np.std(b))


def test_bench_is_synthetic_and_hardening(bench):
    files, b = bench
    rec = load_recording(files["estimation"])
    assert rec.synthetic is True and "SYNTHETIC" in rec.source
    assert b.k3 == pytest.approx(0.25 * b.k / 1e-6)
    x = rec["x"]
    assert b.k3 * np.mean(x ** 2) / b.k > 0.3          # the cubic matters at the rms amplitude


def test_validation_record_drives_the_validation_prediction(bench):
    files, _ = bench
    model = load_model(files["model"])
    vrec = load_recording(files["validation"])
    target = resolve_target(model, vrec, None)
    vd = _prepare(model, vrec, target, BAND_HZ, 10, all_train=True, label=vrec.path)
    law = vd.model.element("drive").params["law"]
    t = np.asarray(vrec.time_s) - vrec.time_s[0]
    np.testing.assert_allclose(law.evaluate(t)[0], vrec["force"], rtol=0, atol=1e-12)
    # the truth model (its file reads the noise-free drive _drive_estimation.csv) under the
    # validation record's force reproduces the validation response; under the estimation
    # force (main: the hard-wired file) it does not
    truth = load_model(files["truth_estimation"])
    td = _prepare(truth, vrec, target, BAND_HZ, 10, all_train=True, label=vrec.path)
    ok = _nrmse(td.predictor.run(td.model).channel[td.scored], td.recorded[td.scored])
    bad = _nrmse(td.predictor.run(truth).channel[td.scored], td.recorded[td.scored])
    assert ok < 0.02 and bad > 0.8, (ok, bad)
    # the estimation record is the law's own file: unchanged
    erec = load_recording(files["estimation"])
    ed = _prepare(model, erec, target, BAND_HZ, 20, label=erec.path)
    assert "drive" not in ed.drives
    assert ed.model.element("drive").params["law"] is model.element("drive").params["law"]


def test_validation_record_without_the_drive_channel_is_refused(bench, tmp_path):
    files, _ = bench
    model = load_model(files["model"])
    vrec = load_recording(files["validation"])
    bare = Recording.from_arrays(vrec.fs_hz, {"x": vrec["x"]}, quantities={"x": "displacement"},
                                 dofs={"x": "x"}, synthetic=True, source="test: no force")
    path = write_recording(tmp_path / "bare.csv", bare)
    bare = load_recording(path)
    with pytest.raises(MachdynInputError) as exc:
        _prepare(model, bare, resolve_target(model, bare, None), BAND_HZ, 10, all_train=True,
                 label=path)
    assert exc.value.field == "elements.drive.law.channel" and "force" in str(exc.value)


def test_settling_rule_from_the_slowest_decay(bench):
    files, b = bench
    model = load_model(files["model"])
    sigma = slowest_decay_rate(model)
    assert sigma == pytest.approx(b.c / (2 * b.m), rel=1e-9)          # Re(lambda) = -c/(2m)
    t_settle = np.log(1 / SETTLE_FRACTION) / sigma
    assert settling_time_s(model, 1e3) == pytest.approx(t_settle, rel=1e-12)
    assert settling_time_s(model, 2.0) == pytest.approx(0.5)          # capped at 1/4 record
    rec = load_recording(files["estimation"])
    d = _prepare(model, rec, resolve_target(model, rec, None), BAND_HZ, 20, label=rec.path)
    first = int(np.flatnonzero(d.scored)[0])
    assert first == int(np.ceil(t_settle * rec.fs_hz))                 # main: 2 / band = 0.05 s
    # physics: two runs under the same force, one from rest, one from x0: their difference
    # (the free transient) is below 1e-3 x0 after t_settle and well above it at t_settle / 2
    x0 = 1e-3
    r0 = simulate(model, 1.2 * t_settle, dt_s=2e-4)
    r1 = simulate(model.with_params("x", position=x0), 1.2 * t_settle, dt_s=2e-4)
    diff = np.abs(r1.coordinate("x") - r0.coordinate("x"))
    t = r0.time_s
    assert np.max(diff[t >= t_settle]) < 1.01 * SETTLE_FRACTION * x0
    assert np.max(diff[(t > 0.45 * t_settle) & (t < 0.55 * t_settle)]) > 10 * SETTLE_FRACTION * x0


def test_settling_rule_ignores_rigid_body_modes():
    from machdyn.models.model import Dof, Element, Model
    free = Model("free", (Dof("x", "translational", 2.0, 0.0, 0.0),),
                 elements=(Element("v", "spring_damper", "ground", "x",
                                   {"stiffness": 0.0, "damping": 8.0}),))
    # a mass on a damper: lambda = 0 (rigid body, no transient) and -c/m
    assert slowest_decay_rate(free) == pytest.approx(4.0, rel=1e-12)
    bare = Model("bare", (Dof("x", "translational", 2.0, 0.0, 0.0),))
    assert slowest_decay_rate(bare) is None and settling_time_s(bare, 10.0) == 0.0


# ----------------------------------------------------------------------------- hypothesis
def _views(files):
    model = load_model(files["model"])
    rec = load_recording(files["estimation"])
    target = resolve_target(model, rec, None)
    pred = TimePredictor(target, rec.fs_hz, rec.n_samples, BAND_HZ)
    sim = pred.run(model)
    return model, pred, sim


def test_nonlinear_stiffness_edit_is_the_cubic(bench):
    files, b = bench
    model, pred, sim = _views(files)
    h = HYPOTHESES["nonlinear_stiffness"]
    places = h.places(model, None, sim)
    assert [p.element for p in places] == ["spring"]
    params = {p.name: p.value for p in h.parameters(model, places[0], sim)}
    x = sim.result.coordinate("x")
    assert params["reference_deflection"] == pytest.approx(np.sqrt(np.mean(x ** 2)), rel=1e-12)
    params.update(hardening_ratio=0.8, stiffness_factor=1.1)
    edited = h.apply(model, places[0], params)
    cubic = edited.element("diag_cubic_spring")
    k = 1.1 * b.k
    assert cubic.type == "nonlinear_spring" and cubic.a == "ground" and cubic.b == "x"
    assert cubic.params["coefficients"] == pytest.approx(
        (0.0, 0.0, 0.8 * k / params["reference_deflection"] ** 2), rel=1e-12)
    assert float(edited.element("spring").params["stiffness"]) == pytest.approx(k)
    # a second cubic on the same spring is not offered
    assert h.places(edited, None, sim) == []


def test_nonlinear_stiffness_fingerprint_is_odd_and_symmetric(bench):
    """A cubic's residual scores higher than the residual of a stiffness linear in position
    (pds, even in the deflection); pds' own edit is the even case."""
    files, _ = bench
    model, pred, sim = _views(files)
    h = HYPOTHESES["nonlinear_stiffness"]
    where = h.places(model, None, sim)[0]
    params = {p.name: p.value for p in h.parameters(model, where, sim)}
    cubic = h.apply(model, where, {**params, "hardening_ratio": 0.05})
    pds = HYPOTHESES["position_dependent_stiffness"]
    pw = Place(element="spring", dofs=("ground", "x"), coordinate="x")
    pp = {p.name: p.value for p in pds.parameters(model, pw, sim)}
    slope = pds.apply(model, pw, {**pp, "stiffness_slope": 0.1})

    def score(edited):
        res = pred.run(edited).channel - sim.channel
        view = _View(res, sim.channel, sim.max_order, sim.cycle_frequency_hz)
        return h.signature(view, None, model, sim, where)

    s_cubic, s_even = score(cubic), score(slope)
    assert s_cubic > 0.3 and s_cubic > 3 * s_even, (s_cubic, s_even)


# ----------------------------------------------------------------------------- end to end
@pytest.mark.slow          # ~4 min on the loaded 2-core machine (the diagnosis of 2 x 12 s at 2 kHz)
def test_forward_setup_names_nonlinear_stiffness_with_a_held_out_gain(bench):
    """Fix (a) + (b): the linear first model, driven by its recorded force, held out on the
    validation record (its own force): ``nonlinear_stiffness`` is named (not ``backlash``),
    with >= 50 % lower held-out NRMSE, and the fitted k3 is the truth's within 10 %."""
    from machdyn.diagnose._timedomain import diagnose_in_time
    files, b = bench
    res = diagnose_in_time(files["model"], files["estimation"], band_hz=BAND_HZ,
                           validation=files["validation"], progress=False, figures=False,
                           effects="nonlinear_stiffness,backlash,position_dependent_stiffness,"
                                   "stiffness_change,damping_change")
    assert res.verdict == "missing_physics"
    first = res.steps[0]
    assert first.decision.best.effect == "nonlinear_stiffness"
    best = first.decision.best
    gain = 1 - best.heldout_nrmse_after / best.heldout_nrmse_before
    assert gain > 0.5, gain
    by = {f.effect: f for f in first.fits}
    bl = by["backlash"]
    assert bl.heldout_nrmse_after > 5 * best.heldout_nrmse_after
    k3 = res.model.element("diag_cubic_spring").params["coefficients"][2]
    assert k3 == pytest.approx(b.k3, rel=0.1)


def test_inverse_setup_noise_floor_carries_the_differentiated_drive_noise(bench, tmp_path):
    """Fix (d) (partial, see the last comment): in the inverse setup (force predicted from a measured displacement) the
    displacement noise, differentiated twice by the inertia, rises as f^4 toward the top of
    the band, and the band filter acts on the prediction twice (drive and output). A
    recording whose force is the exact (here linear) model's response to a clean motion and
    whose drive is that motion plus sensor noise leaves noise only. Main's locate step
    (raw recording minus prediction against the force channel's white floor) calls it a
    mismatch at the top of the band (an ``unmodelled_mode`` there); with the recording
    taken through the prediction's filter path and the carried noise in the floor nothing
    is located at the top of the band. A real mismatch (the cubic model against this linear truth) still stands out."""
    from scipy.signal import butter, sosfiltfilt
    from machdyn.bench.duffing_bench import write_inverse_setup
    from machdyn.diagnose._noise_floor import carried_noise
    from machdyn.diagnose._timedomain import _mismatch_of, locate_in_time, white_noise_sigma
    from machdyn.models.laws import TimeTableLaw
    files, b = bench
    inv = write_inverse_setup(tmp_path, files)
    model = load_model(inv["model"])                       # linear inverse model = the truth here
    src = load_recording(inv["estimation"])
    # the bench's motion, its sensor noise removed above 1.5 x the band
    x_clean = sosfiltfilt(butter(8, 1.5 * BAND_HZ, fs=src.fs_hz, output="sos"),
                          load_recording(files["estimation"])["x"])
    t = np.asarray(src.time_s) - src.time_s[0]
    clean = model.with_input("x_in", TimeTableLaw(t, x_clean))
    pred = TimePredictor(resolve_target(model, src, "force"), src.fs_hz, src.n_samples, BAND_HZ)
    force = pred.run(clean).result.reaction("x_in")
    rng = np.random.default_rng(b.seed_estimation + 99)
    sx, sf = b.displacement_noise_m, b.force_noise_n
    rec = Recording.from_arrays(
        src.fs_hz, {"x": x_clean + sx * rng.standard_normal(t.size),
                    "force": force + sf * rng.standard_normal(t.size)},
        quantities={"x": "displacement", "force": "force"}, dofs={"x": "x_in", "force": "x_in"},
        roles={"x": "drive"}, synthetic=True, source="test: exact model + sensor noise")
    rec = load_recording(write_recording(tmp_path / "noise_only.csv", rec))
    target = resolve_target(model, rec, "force")
    data = _prepare(model, rec, target, BAND_HZ, 20, label=rec.path)
    assert set(data.drive_noise) == {"x_in"}
    assert data.drive_noise["x_in"][0] == pytest.approx(sx, rel=0.1)     # the bench's sensor
    p = data.predictor.run(data.model).channel
    # main's locate: raw residual, white floor of the force channel only
    main = locate_in_time(data.raw - p, rec.fs_hz, BAND_HZ, white_noise_sigma(data.raw),
                          scored=data.scored)
    assert main.significant
    c = carried_noise(data, data.model, seed=0)
    full = _mismatch_of(data, p, rec.fs_hz, BAND_HZ, 0.01, c)
    f, fl = full.extra["psd_hz"], full.extra["psd_floor_with_drives"]
    # nothing located at the top of the band any more (main: the inertia-amplified noise
    # and the filter's roll-off there); what is left, 20-35 Hz at ~2 x the floor, is the
    # known remainder (see the report: the carried floor is short by ~3 x there)
    top_main = [bd.peak_hz for bd in main.bands if bd.peak_hz > 0.8 * BAND_HZ]
    top_full = [bd.peak_hz for bd in full.bands if bd.peak_hz > 0.8 * BAND_HZ]
    assert top_main and not top_full, (top_main, top_full)
    # the carried part of the floor: sigma_x^2 2/fs |k - m omega^2|^2 |H|^8 (stiffness at
    # low frequency, inertia at the top), against the exact transfer function
    white = _mismatch_of(data, p, rec.fs_hz, BAND_HZ, 0.01).extra["psd_floor_with_drives"]
    from scipy.signal import sosfreqz
    h2 = np.abs(sosfreqz(data.predictor.sos, worN=f, fs=rec.fs_hz)[1]) ** 2
    expect = (2 * sx ** 2 / rec.fs_hz * (b.k - b.m * (2 * np.pi * f) ** 2) ** 2
              * h2 ** 4)
    for lo, hi in ((2, 5), (28, 32)):
        band = (f > lo) & (f < hi)
        assert np.mean((fl - white)[band]) == pytest.approx(np.mean(expect[band]), rel=0.35)
    assert np.mean(expect[(f > 28) & (f < 32)]) > 3 * np.mean(expect[(f > 2) & (f < 5)])
    # a real mismatch still stands above the floor: the cubic model against this linear truth
    cub = load_model(inv["truth"])
    cd = _prepare(cub, rec, target, BAND_HZ, 20, label=rec.path)
    cm = _mismatch_of(cd, cd.predictor.run(cd.model).channel, rec.fs_hz, BAND_HZ, 0.01,
                      carried_noise(cd, cd.model, seed=0))
    assert cm.significant
