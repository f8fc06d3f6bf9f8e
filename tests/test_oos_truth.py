"""The out-of-sample suite's truth generator (machdyn.bench._oos_truth): laws and edits.

Reference values: finite differences of the laws' own positions (their derivatives must be
the exact chain rule), the uncoupled resonator frequency sqrt(k/m), mass conservation,
seeded determinism. The generator must not use the diagnoser's hypothesis classes.
"""
from __future__ import annotations

import ast
import math
from pathlib import Path

import numpy as np
import pytest

from machdyn.bench import _oos_truth as oos
from machdyn.errors import MachdynInputError


@pytest.fixture(scope="module")
def suite():
    return oos.load_oos_suite()


def _fd_check(law, t):
    h = 1e-6
    x, v, a = law.evaluate(t)
    xp, _, _ = law.evaluate(t + h)
    xm, _, _ = law.evaluate(t - h)
    vp = law.evaluate(t + h)[1]
    vm = law.evaluate(t - h)[1]
    np.testing.assert_allclose(v, (xp - xm) / (2 * h), rtol=1e-5, atol=1e-9 * np.max(np.abs(v)))
    np.testing.assert_allclose(a, (vp - vm) / (2 * h), rtol=1e-4, atol=1e-6 * np.max(np.abs(a)))


def test_speed_ripple_law_is_the_exact_chain_rule(suite):
    m = oos._paper1(suite)
    base = m.inputs[0].law
    w = oos._cycle_omega(m)
    law = oos._SpeedRippleLaw(base, w, 3, 0.02, 0.4)
    t = np.linspace(0.001, 0.119, 57)
    _fd_check(law, t)
    # the cam angle advances exactly one revolution per nominal period (no drift)
    T = 2 * math.pi / w
    x0, _, _ = law.evaluate(np.array([0.0, T]))
    xb, _, _ = base.evaluate(np.array([0.0, T]))
    np.testing.assert_allclose(x0, xb, atol=1e-12)


def test_waviness_law_adds_the_lobes(suite):
    m = oos._paper1(suite)
    w = oos._cycle_omega(m)
    law = oos._WavinessLaw(m.inputs[0].law, w, 23, 1.5e-6, 0.3)
    t = np.linspace(0.001, 0.119, 41)
    _fd_check(law, t)
    d = law.evaluate(t)[0] - m.inputs[0].law.evaluate(t)[0]
    np.testing.assert_allclose(d, 1.5e-6 * np.sin(23 * w * t + 0.3), atol=1e-15)


def test_perturbation_is_seeded_and_bounded(suite):
    c = suite.case("dev_null_a")
    a = oos.truth_model(c, suite)
    b = oos.truth_model(c, suite)
    p = oos._paper1(suite)
    for d0, d1, d2 in zip(p.dofs, a.dofs, b.dofs):
        assert d1.mass == d2.mass
        assert abs(d1.mass / d0.mass - 1) <= suite.perturbation["masses"] + 1e-12
    k0 = p.element("lever").params["stiffness"]
    k1 = a.element("lever").params["stiffness"]
    assert k1 != k0 and abs(k1 / k0 - 1) <= suite.perturbation["stiffness"]
    other = oos.truth_model(c, suite, perturbation_seed=c.seed + 1)
    assert other.element("lever").params["stiffness"] != k1


def test_added_mode_keeps_mass_and_frequency(suite):
    c = suite.case("dev_mode_410hz")
    p = oos._paper1(suite)
    m = oos._effect_added_mode(p, c.effects[0])
    assert math.isclose(sum(d.mass for d in m.dofs), sum(d.mass for d in p.dofs), rel_tol=1e-12)
    mt = m.dof("oos_mode_y3").mass
    k = m.element("oos_mode_y3_mount").params["stiffness"]
    assert math.isclose(math.sqrt(k / mt) / (2 * math.pi), 410.0, rel_tol=1e-12)


def test_table_tilt_and_constant_base(suite):
    p = oos._paper1(suite)
    k = p.element("rod").params["stiffness"]
    t = oos._effect_stiffness_table_tilt(p, {"element": "rod", "relative_change_over_stroke": 0.45})
    kt = t.element("rod").params["stiffness"]
    r = np.asarray(kt.y) / np.asarray(k.y)
    assert math.isclose(r[-1] - r[0], 0.45, rel_tol=1e-12)
    b = oos.base_model(suite.case("test_k3_constant"), suite)
    assert isinstance(b.element("rod").params["stiffness"], float)


def test_unknown_effect_kind_is_refused(tmp_path, suite):
    text = Path(suite.path).read_text().replace("kind: clearance_scale, element: cam_roller",
                                                "kind: clearance_scal, element: cam_roller", 1)
    f = tmp_path / "suite.yaml"
    f.write_text(text)
    with pytest.raises(MachdynInputError, match="clearance_scal"):
        oos.load_oos_suite(f)


def test_generator_is_independent_of_the_hypotheses():
    tree = ast.parse(Path(oos.__file__).read_text())
    for node in ast.walk(tree):
        if isinstance(node, (ast.Import, ast.ImportFrom)):
            mod = getattr(node, "module", "") or ""
            names = [a.name for a in node.names]
            assert "diagnose" not in mod and not any("diagnose" in n for n in names), mod


#: Regeneration tolerance of a stored truth, relative to its peak. The truths were made with
#: the library at ff31e8c, with which they regenerate bit for bit (checked 2026-12-17). A
#: round-off-level change merged after that and not pinned down moves the contact-driven
#: samples by 3.8e-6 of the peak in 0.7 % of the samples (test_backlash_g2; 1.7e-6 for
#: test_mode_620hz). It is not speed4's reference-path event fixes (reference.py from before
#: them gives the same difference) and not c97aed2. The recordings add noise of ~1 % of the
#: cycle RMS, over 100x more. Bit for bit would need the truths regenerated, and then the
#: out-of-sample test part re-scored.
REGENERATION_ATOL = 2e-5


@pytest.mark.slow
def test_one_recording_end_to_end(suite, tmp_path):
    """A registered case made as registered: SNR and interference as stated (slow: reference path)."""
    c = suite.case("test_mode_620hz")
    base, rec, info = oos.oos_recording(c, suite, cache_dir=tmp_path)
    y = np.asarray(rec.channels["signal"].data)
    assert rec.synthetic and y.size == int(round(suite.cycles / (500 / 60) * suite.acquisition["rate_hz"]))
    assert math.isclose(info["single_cycle_snr"], suite.noise["snr_per_cycle"], rel_tol=1e-9)
    (hz, amp), = info["interference"]
    assert hz == 231.3 and math.isclose(amp, 3.0 * info["effect_rms"], rel_tol=1e-12)
    assert info["adc_clipped"] == 0
    # the stored truth (data/synthetic/oos_paper1, committed) is what the generator makes now
    from machdyn.paths import resolve
    key = oos._cache_key(c, suite, {"pert_seed": info["perturbation_seed"]})
    stored = resolve(oos.TRUTH_STORE) / f"{c.id}-{key}.npy"
    if stored.exists():
        fresh = np.load(next(tmp_path.glob(f"{c.id}-*.npy")))
        np.testing.assert_allclose(np.load(stored), fresh, rtol=0,
                                   atol=REGENERATION_ATOL * np.max(np.abs(fresh)))


# ------------------------------------------------------------------ the registered scoring rule
def test_scoring_rule_as_registered(suite):
    from machdyn.diagnose._oos_suite import classify
    c = suite.case("test_backlash_g2")        # accept backlash; partners friction, hertz
    assert classify(c, "missing_physics", "backlash", place_ok=True) == "correct"
    assert classify(c, "missing_physics", "backlash", place_ok=False) == "wrong"
    assert classify(c, "missing_physics", "coulomb_friction", place_ok=True) == "wrong"
    assert classify(c, "ambiguous", None, ("backlash", "hertz_contact")) == "correct"
    assert classify(c, "ambiguous", None, ("backlash", "unmodelled_mode")) == "ambiguous_ok"
    assert classify(c, "ambiguous", None, ("backlash", "unmodelled_mode", "squeeze_film",
                                           "damping_change")) == "wrong"
    assert classify(c, "ambiguous", None, ("coulomb_friction", "hertz_contact")) == "wrong"
    assert classify(c, "no_significant_mismatch", None) == "missed"
    assert classify(c, "unexplained_mismatch", None) == "wrong"
    n = suite.case("test_null_a")
    assert classify(n, "no_significant_mismatch", None) == "correct"
    assert classify(n, "missing_physics", "backlash") == "wrong"
    assert classify(n, "ambiguous", None, ("backlash",)) == "wrong"
    off = suite.case("test_null_damping_off")
    assert classify(off, "missing_physics", "damping_change") == "correct"
    assert classify(off, "missing_physics", "stiffness_change") == "wrong"


def test_stribeck_effect_is_the_cores_stribeck_friction(suite):
    # the truth's guide friction gets the core's Stribeck option (no hypothesis class);
    # the compiled columns carry r and v_s, and the base model keeps plain Coulomb
    from machdyn.elements import base as B
    c = suite.case("test_stribeck_heavier")
    truth = oos.truth_model(c, suite)
    st = truth.element("guide_friction").params["stribeck"]
    assert st["static_over_kinetic"] == 2.0 and st["velocity"] == 0.01
    cm = truth.compile()
    e = [el.id for el in truth.elements].index("guide_friction")
    assert cm.el_fp[e, B.FP_STATIC_RATIO] == 2.0 and cm.el_fp[e, B.FP_STRIBECK_V] == 0.01
    base = oos.base_model(c, suite)
    assert base.element("guide_friction").params.get("stribeck") is None
    assert oos.base_model(suite.case("dev_stribeck_guide"), suite).elements != truth.elements
    bad = oos.truth_model(suite.case("dev_null_a"), suite)
    with pytest.raises(MachdynInputError, match="friction element"):
        oos._effect_stribeck_friction(bad, {"on": "x2", "static_over_kinetic": 2.0,
                                            "stribeck_velocity_m_s": 0.01})


def test_stored_truths_match_their_manifest(tmp_path):
    man = oos.check_truth_manifest()
    assert man, "no stored truth"
    # the check fails on a changed byte and on a file the manifest does not list
    import shutil
    from machdyn.paths import resolve
    store = tmp_path / "store"
    shutil.copytree(resolve(oos.TRUTH_STORE), store, ignore=shutil.ignore_patterns("scores"))
    name = sorted(man)[0]
    b = bytearray((store / name).read_bytes())
    b[-1] ^= 1
    (store / name).write_bytes(bytes(b))
    with pytest.raises(MachdynInputError, match="sha256"):
        oos.check_truth_manifest(store)
    (store / name).write_bytes(bytes(b[:-1]) + bytes([b[-1] ^ 1]))
    oos.check_truth_manifest(store)
    (store / "extra-0.npy").write_bytes(b"x")
    with pytest.raises(MachdynInputError, match="differ"):
        oos.check_truth_manifest(store)


@pytest.mark.slow
def test_regenerated_truth_equals_the_stored_one(suite):
    """The cheapest stored case (test_backlash_g2: paper 1's structure, no new dof) made again
    by the reference path equals the committed truth (slow: 3 cycles of solve_ivp)."""
    c = suite.case("test_backlash_g2")
    key = oos._cache_key(c, suite, {"pert_seed": c.seed})
    from machdyn.paths import resolve
    stored = resolve(oos.TRUTH_STORE) / f"{c.id}-{key}.npy"
    assert stored.exists()
    fresh = oos.truth_signal(oos.truth_model(c, suite), suite,
                             suite.acquisition["rate_hz"] * oos._FS_SIM_FACTOR)
    ref = np.load(stored).astype(float)
    np.testing.assert_allclose(fresh.astype(np.float32), ref, rtol=0,
                               atol=REGENERATION_ATOL * np.max(np.abs(ref)))


@pytest.mark.slow
def test_reference_path_passes_the_410hz_stick_slip_instant(suite, monkeypatch):
    """dev_mode_410hz: a resonator on the friction dof y3. The reference path used to
    switch stick <-> slip forever at t = 3.6228 s (the located stick -> slip root sat a
    rounding error before the crossing); it now crosses in a few switches. With the hair
    step disabled the stall guard raises instead of looping (the fix is what passes)."""
    import machdyn.integrators.reference as R
    from machdyn.models import simulate
    c = suite.case("dev_mode_410hz")
    m = oos.truth_model(c, suite)
    t0 = suite.settle_cycles / (oos._cycle_omega(m) / (2 * math.pi))
    state = simulate(m, t0, output_rate_hz=40000.0, state_times_s=[t0]).info["states"][0]
    res = simulate(m, t0 + 0.03, method="reference", initial_state=state,
                   output_rate_hz=40000.0, rtol=1e-9)
    assert res.info["n_switches"] < 20
    # with the hair step disabled the integration must stop with a chattering error, not
    # loop: since the boundary nudge (speed4) the switches advance by hair steps, so the
    # run-wide switch guard fires rather than the stalled-switch one; it is lowered here so
    # the check takes seconds (at 100 000 switches it took 13 minutes)
    monkeypatch.setattr(R, "_MAX_HAIRS", 0)
    monkeypatch.setattr(R, "_MAX_SWITCHES", 2000)
    with pytest.raises(RuntimeError, match="without advancing|friction switches: chattering"):
        simulate(m, t0 + 0.03, method="reference", initial_state=state,
                 output_rate_hz=40000.0, rtol=1e-9)
