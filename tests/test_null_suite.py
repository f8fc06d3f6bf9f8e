"""The null suite of issue 13 section 5 (paper 1): registration, generator, rate interval.

``params/suites/diagnose_nulls_paper1.yaml`` was registered (commit 684c2b3) before any null
was run; its content is pinned here. The generator must be deterministic (same seed, same
bytes), each perturbation must move exactly the parameter it names (read back from the
model, and seen by the kernel), and the Clopper-Pearson interval must match table values
and an independent bisection on the binomial CDF.
"""
from __future__ import annotations

import hashlib
import json
import math

import numpy as np
import pytest
from scipy.stats import binom

from machdyn.errors import MachdynInputError
from machdyn.params import load_yaml
from machdyn.paths import resolve
from machdyn.studies.dalpiaz1992._null_scores import classify_base_off
from machdyn.studies.dalpiaz1992._null_suite import (NULL_SUITE_FILE, apply_target,
                                                     base_off_recording, load_null_suite,
                                                     null_rate_summary, null_recording,
                                                     perturbed_model, read_target)
from machdyn.studies.dalpiaz1992._oos_scores import clopper_pearson

#: sha256 of the registered content (version 1, commit 684c2b3); a change is a new version
FROZEN_SHA256 = {1: "012f54db1709dec96bad7abb9ccc0291a9846fe08263110e3d31a6ef249da647"}


@pytest.fixture(scope="module")
def suite():
    return load_null_suite()


def test_registration_is_frozen():
    d = load_yaml(resolve(NULL_SUITE_FILE))
    h = hashlib.sha256(json.dumps(d, sort_keys=True, default=str).encode()).hexdigest()
    assert h == FROZEN_SHA256[d["version"]], "the registered null suite was edited: bump version"
    assert d["nulls"]["count"] >= 300
    assert d["alpha"] == 0.01          # diagnose()'s default false_alarm_rate
    assert 6 <= len(d["base_off"]) <= 8
    for c in d["base_off"]:
        assert 0.05 - 1e-12 <= abs(c["factor"] - 1) <= 0.10 + 1e-12
    for p in d["perturbations"]:
        assert p["source"].startswith("reconstructed")


# ------------------------------------------------------------------ Clopper-Pearson
def _cp_by_bisection(k, n, conf=0.95):
    """Independent: the p at which the binomial tail equals a/2 (bisection on binom.cdf)."""
    a = 1 - conf

    def solve(f):
        lo, hi = 0.0, 1.0
        for _ in range(200):
            mid = 0.5 * (lo + hi)
            lo, hi = (mid, hi) if f(mid) > 0 else (lo, mid)
        return 0.5 * (lo + hi)
    upper = 1.0 if k == n else solve(lambda p: binom.cdf(k, n, p) - a / 2)
    lower = 0.0 if k == 0 else solve(lambda p: a / 2 - binom.sf(k - 1, n, p))
    return lower, upper


def test_clopper_pearson_table_values():
    lo, hi = clopper_pearson(0, 300)
    assert lo == 0.0
    assert hi == pytest.approx(1 - 0.025 ** (1 / 300), rel=1e-10)   # closed form for k = 0
    assert round(hi, 4) == 0.0122                                    # the table value
    lo, hi = clopper_pearson(3, 300)
    assert (round(lo, 4), round(hi, 4)) == (0.0021, 0.0289)         # table: 0.21 %, 2.89 %
    for k, n in ((3, 300), (17, 300), (1, 20), (20, 20)):
        assert clopper_pearson(k, n) == pytest.approx(_cp_by_bisection(k, n), abs=1e-9)


def test_rate_summary_splits_by_largest(suite):
    ids = [p.id for p in suite.perturbations]
    rows = []
    for i in range(30):
        z = {pid: 0.1 for pid in ids}
        z[ids[i % 3]] = 0.9                       # the largest cycles over the first three
        rows.append({"k": i, "false_alarm": i % 3 == 0, "z": z, "largest": ids[i % 3],
                     "detect_s": 1.0, "make_s": 1.0})
    s = null_rate_summary(suite, rows)
    assert (s["n"], s["false_alarms"]) == (30, 10)
    assert s["ci"] == clopper_pearson(10, 30)
    assert s["by_largest"][ids[0]]["rate"] == 1.0 and s["by_largest"][ids[1]]["rate"] == 0.0


# ------------------------------------------------------------------ perturbations
def test_each_target_moves_its_parameter_only(suite):
    base = perturbed_model(suite, {p.id: 0.0 for p in suite.perturbations})
    before = {p.id: read_target(base, p.target) for p in suite.perturbations}
    for p in suite.perturbations:
        if p.relative:
            m = apply_target(base, p.target, factor=1.07)
            assert read_target(m, p.target) == pytest.approx(1.07 * before[p.id], rel=1e-12)
        else:
            m = apply_target(base, p.target, delta=0.4)
            assert read_target(m, p.target) == pytest.approx(before[p.id] + 0.4, abs=1e-9)
        for q in suite.perturbations:
            if q.id != p.id:
                assert read_target(m, q.target) == pytest.approx(before[q.id], rel=1e-12), (p.id, q.id)


def test_draws_are_within_uncertainty_and_applied(suite):
    rng = np.random.default_rng([suite.seed_start, 5])
    from machdyn.studies.dalpiaz1992._null_suite import draw_perturbation
    z = draw_perturbation(suite, rng)
    assert all(abs(v) <= 1 for v in z.values())
    m = perturbed_model(suite, z)
    base = perturbed_model(suite, {p.id: 0.0 for p in suite.perturbations})
    for p in suite.perturbations:
        got, ref = read_target(m, p.target), read_target(base, p.target)
        if p.relative:
            assert got / ref == pytest.approx(1 + p.u * z[p.id], rel=1e-12)
        else:
            assert got - ref == pytest.approx(p.u * z[p.id], abs=1e-9)


def test_grouped_and_table_targets_reach_the_kernel(suite):
    """Scaling hertz.coefficient, squeeze_film.viscosity or the k3 table changes the motion."""
    from machdyn.bench._oos_truth import _fd_signal
    base = perturbed_model(suite, {p.id: 0.0 for p in suite.perturbations})
    y0 = _fd_signal(base, suite, 2, 20000.0)
    for target in ("cam_roller.hertz.coefficient", "cam_roller.squeeze_film.viscosity",
                   "rod.stiffness"):
        y = _fd_signal(apply_target(base, target, factor=0.5), suite, 2, 20000.0)
        assert np.sqrt(np.mean((y - y0) ** 2)) > 1e-4 * np.sqrt(np.mean(y0 ** 2)), target


# ------------------------------------------------------------------ generator
def test_null_recording_is_deterministic(suite):
    _, r1, i1 = null_recording(suite, 7)
    _, r2, i2 = null_recording(suite, 7)
    _, r3, _ = null_recording(suite, 8)
    a1, a2, a3 = (np.asarray(r["signal"]) for r in (r1, r2, r3))
    assert a1.tobytes() == a2.tobytes() and i1["z"] == i2["z"]
    assert a1.tobytes() != a3.tobytes()
    f_cyc = 500.0 / 60.0
    assert a1.size == round(suite.cycles / f_cyc * suite.acquisition["rate_hz"])
    # the tone is non-synchronous as registered
    r = i1["tones_hz"][0] / f_cyc
    assert abs(r - round(r)) >= suite.noise["tone_min_distance_to_harmonic"]
    # the noise level is the registered share of the channel RMS
    assert i1["noise_rms"] == pytest.approx(0.01 * i1["cycle_rms"], rel=1e-12)


def test_base_off_recording_differs_from_base(suite):
    c = suite.case("off_k3_m10")
    b, rec, _ = base_off_recording(suite, c)
    assert read_target(b, c.target) == pytest.approx(read_target(b, "rod.stiffness"))
    assert rec.synthetic


# ------------------------------------------------------------------ classification
def test_classify_base_off(suite):
    c = suite.case("off_q2_m10")          # lever damping_q x 0.90
    assert classify_base_off(c, "no_significant_mismatch", None, None) == "correct"
    assert classify_base_off(c, "missing_physics", "damping_change", "lever") == "correct"
    assert classify_base_off(c, "missing_physics", "damping_change", "rod") == "wrong"
    assert classify_base_off(c, "missing_physics", "backlash", "cam_roller") == "wrong"
    assert classify_base_off(c, "ambiguous", None, None, ("damping_change", "stiffness_change"),
                             ("lever", "lever")) == "ambiguous_ok"
    assert classify_base_off(c, "unexplained_mismatch", None, None) == "unexplained"


# ------------------------------------------------------------------ bad input
def _write_variant(tmp_path, edit):
    d = load_yaml(resolve(NULL_SUITE_FILE))
    edit(d)
    p = tmp_path / "suite.yaml"
    import yaml
    p.write_text(yaml.safe_dump(d, sort_keys=False))
    return p


@pytest.mark.parametrize("edit, field", [
    (lambda d: d.update(extra_key=1), "(top level)"),
    (lambda d: d["perturbations"][3].update(sigma=0.1), "perturbations[3]"),
    (lambda d: d["perturbations"][5].update(u=float("nan")), "perturbations[5].u"),
    (lambda d: d["base_off"][1].update(factor=float("nan")), "base_off[1].factor"),
    (lambda d: d["noise"].update(rms_relative_to_cycle_rms=float("nan")), "noise.rms_relative_to_cycle_rms"),
    (lambda d: d["perturbations"][0].update(target="lever.no_such"), "perturbations[0].target"),
    (lambda d: d.update(alpha=math.inf), "alpha"),
])
def test_bad_suite_raises_naming_file_and_field(tmp_path, edit, field):
    p = _write_variant(tmp_path, edit)
    with pytest.raises(MachdynInputError) as ei:
        load_null_suite(p)
    assert ei.value.field == field
    assert ei.value.file == str(p)
    assert ei.value.fix


def test_largest_is_relative_to_uncertainty(suite):
    from machdyn.studies.dalpiaz1992._null_suite import _largest
    z = {p.id: 0.2 for p in suite.perturbations}
    z["m2"] = -0.95                  # u = 2 %: the absolute change (1.9 %) is small ...
    z["mu"] = 0.5                    # ... next to mu's 12.5 %, but the largest relative to u
    assert _largest(suite, z) == "m2"


def test_control_with_both_on_is_the_registered_null(suite):
    """The controls switch ingredients off on the registered stream: both on = null k itself."""
    from machdyn.studies.dalpiaz1992._null_controls import control_recording
    _, reg, _ = null_recording(suite, 2)
    _, ctl = control_recording(suite, 2, perturbed=True, chain=True)
    _, exact = control_recording(suite, 2, perturbed=False, chain=True)
    assert np.asarray(reg["signal"]).tobytes() == np.asarray(ctl["signal"]).tobytes()
    assert np.asarray(reg["signal"]).tobytes() != np.asarray(exact["signal"]).tobytes()
