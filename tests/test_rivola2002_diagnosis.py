"""The paper-2 diagnosis suite's orchestration (machdyn.studies.rivola2002._diagnosis) and the
shared scoring of a diagnosis against its registered answer (machdyn.studies._diagnosis_scoring).
No 12-dof simulation here: the notebook rivola2002_diagnosis runs the registered cases."""
from __future__ import annotations

from types import SimpleNamespace

import numpy as np
import pytest

from machdyn.errors import MachdynInputError
from machdyn.studies import base_heldout_nrmse, load_rivola2002_suite, windows_in_phases
from machdyn.studies._diagnosis_scoring import null_score, score_diagnosis
from machdyn.studies.rivola2002._diagnosis import _place_ok


def test_windows_in_phases_overlap_and_wrap():
    phases = [[161.0, 246.0], [256.0, 272.0]]
    assert windows_in_phases([[240.0, 250.0]], phases)
    assert windows_in_phases([[265.0, 268.0]], phases)
    assert not windows_in_phases([[248.0, 255.0], [280.0, 350.0]], phases)   # between / after
    assert not windows_in_phases([], phases)
    # a window across the cycle start (end > 360) overlaps a phase just after 0 deg
    assert windows_in_phases([[350.0, 370.0]], [[2.0, 5.0]])
    assert not windows_in_phases([[350.0, 360.0]], [[2.0, 5.0]])


def test_registered_suite_loads_and_rejects_an_unknown_kind(tmp_path):
    s = load_rivola2002_suite()
    assert s["cycle_frequency_hz"] == pytest.approx(6500.0 / 60.0)
    assert [c["id"] for c in s["cases"]] == ["constant_rocker_stiffness", "increased_backlash",
                                             "broken_spring"]
    assert len(s["nulls"]["seeds"]) >= 2
    bad = tmp_path / "suite.yaml"
    bad.write_text(open(s["path"]).read().replace("kind: broken_spring", "kind: broken_cam"))
    with pytest.raises(MachdynInputError, match="unknown kind"):
        load_rivola2002_suite(bad)


def test_place_check_takes_any_listed_element():
    fit = SimpleNamespace(where=SimpleNamespace(element="joint4_b"))
    assert _place_ok(fit, {"element": ["joint4", "joint4_b"]})
    assert not _place_ok(fit, {"element": ["return_spring"]})
    assert _place_ok(fit, {"element": "joint4_b"})


def _fake_result(effect, element, before, after, verdict="missing_physics"):
    best = SimpleNamespace(effect=effect, where=SimpleNamespace(element=element, label=element),
                           label=f"{effect}@{element}", heldout_nrmse_before=before,
                           heldout_nrmse_after=after, params={})
    dec = SimpleNamespace(ranked=[best])
    return SimpleNamespace(best=best, steps=[SimpleNamespace(decision=dec)], report={},
                           alignment=SimpleNamespace(nrmse=before), verdict=verdict)


def test_score_diagnosis_applies_the_suite_rule():
    args = ("case", "backlash", "joint4", "snr", 1.0)
    ok = lambda fit: fit.where.element == "joint4"  # noqa: E731
    sc = score_diagnosis(_fake_result("backlash", "joint4", 0.4, 0.1), args=args, expect="backlash",
                         place_ok=ok, info={}, t0=0.0)
    assert sc.passed and sc.improvement == pytest.approx(0.75)
    # right effect, wrong place; right place, too small an improvement; wrong effect
    assert not score_diagnosis(_fake_result("backlash", "joint6", 0.4, 0.1), args=args,
                               expect="backlash", place_ok=ok, info={}, t0=0.0).passed
    sc = score_diagnosis(_fake_result("backlash", "joint4", 0.4, 0.3), args=args, expect="backlash",
                         place_ok=ok, info={}, t0=0.0)
    assert not sc.passed and sc.improvement == pytest.approx(0.25)
    assert not score_diagnosis(_fake_result("stiffness_change", "joint4", 0.4, 0.1), args=args,
                               expect="backlash", place_ok=ok, info={}, t0=0.0).passed


def test_null_score_counts_named_effects_only():
    nl = null_score(["no_significant_mismatch", "unexplained_mismatch", "missing_physics"], 2,
                    0.01, 0.0)
    assert (nl.n, nl.named, nl.located) == (3, 1, 2)
    assert not nl.passed          # 1 of 3 at alpha 0.01 is not consistent (max 0)
    assert null_score(["no_significant_mismatch"] * 2, 0, 0.01, 0.0).passed


def test_base_heldout_nrmse_is_the_odd_cycles_nrmse():
    # every recorded cycle = model + a known deterministic error: the held-out (odd) TSA is
    # model + error, so the NRMSE is rms(e) / rms(s + e) exactly (low orders, inside the band)
    from machdyn.diagnose import align_to_cycle
    f, fs, n_cyc = 10.0, 2560.0, 20
    t = np.arange(int(n_cyc * fs / f)) / fs
    th = 2 * np.pi * f * t
    s = np.sin(th) + 0.5 * np.cos(3 * th)
    e = 0.2 * np.sin(5 * th + 0.3)
    al = align_to_cycle(s + e, s, fs, speed_hz=f, estimate_offset=False)
    expect = np.sqrt(np.mean(e ** 2) / np.mean((s + e) ** 2))
    assert base_heldout_nrmse(al) == pytest.approx(expect, rel=1e-3)


def test_phase_energy_share_of_a_localised_residual():
    from machdyn.studies import phase_energy_share
    ang = np.arange(0.0, 360.0, 0.5)
    res = np.where((ang >= 170) & (ang < 200), 1.0, 0.0) + np.where((ang >= 300) & (ang < 310), 1.0, 0.0)
    al = SimpleNamespace(angle_deg=ang, residual_tsa=res)
    e, a = phase_energy_share(al, [[161.0, 246.0], [256.0, 272.0]])
    assert e == pytest.approx(30.0 / 40.0) and a == pytest.approx(101.0 / 360.0)
    e, _ = phase_energy_share(SimpleNamespace(angle_deg=ang, residual_tsa=np.ones_like(ang)),
                              [[161.0, 246.0]])
    assert e == pytest.approx(85.0 / 360.0)
