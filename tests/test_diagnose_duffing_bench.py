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
    files = write_duffing_bench(out, duration_s=24.0)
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
