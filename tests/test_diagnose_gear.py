"""Gear hypotheses of the diagnosis (machdyn.diagnose.hypotheses.gear), against independent
answers, without a diagnosis run (cheap):

- structure: the adams-gear models have one mesh (both flanks, line of action ``delta``,
  over ``theta1``, 23 teeth); paper 1/2 and the demo models have none, so no gear candidate
  can appear there (paper-1 verdicts cannot move);
- the contact ratio read off the mesh table equals the geometry's (SpurGearPair, 1.642);
- each edit equals the independent fault edit of ``machdyn.studies.adams_gear._faults``
  (the faults notebook's), table for table / coupling for coupling, at the truth's values;
- ``mesh_stiffness_variation``: factor 1 is the identity, the table's mean is kept and the
  peak-to-peak scales by the factor;
- the fingerprint helper on a signal with a known answer; the tooth_damage places from a
  located window pick the damaged tooth.
"""
import math
from types import SimpleNamespace

import numpy as np
import pytest

from machdyn.diagnose.hypotheses import EFFECTS, HYPOTHESES, Place
from machdyn.diagnose.hypotheses.gear import (estimated_contact_ratio, gear_meshes,
                                              order_power_fraction)
from machdyn.models import load_model
from machdyn.paths import resolve

DIAG_MODEL = "params/models/adams_gear_pair_diagnosis.yaml"
GEAR_EFFECTS = ("mesh_stiffness_variation", "tooth_damage", "misalignment", "eccentricity")


@pytest.fixture(scope="module")
def model():
    return load_model(resolve(DIAG_MODEL))


def _k(m, eid="drive_flank"):
    return m.element(eid).params["stiffness"]


def _on(k, x):
    return np.interp(np.mod(x - k.x[0], k.x[-1] - k.x[0]) + k.x[0], k.x, k.y)


def test_vocabulary_has_the_gear_effects():
    assert set(GEAR_EFFECTS) <= set(EFFECTS) and tuple(HYPOTHESES) == EFFECTS


def test_gear_mesh_found_by_structure(model):
    (g,) = gear_meshes(model)
    assert (g.elements, g.coupling, g.over, g.teeth) == (("drive_flank", "coast_flank"), "delta",
                                                         "theta1", 23)
    assert len(gear_meshes(load_model(resolve("params/models/adams_gear_pair.yaml")))) == 1


@pytest.mark.parametrize("path", ["params/models/dalpiaz1992_3dof.yaml",
                                  "params/models/rivola2002_12dof.yaml",
                                  "params/models/demo_cam_rotating_2dof.yaml"])
def test_no_gear_places_on_models_without_a_mesh(path):
    m = load_model(resolve(path))
    assert gear_meshes(m) == []
    for e in GEAR_EFFECTS:
        assert HYPOTHESES[e].places(m) == []


def test_contact_ratio_from_the_table(model):
    from machdyn.studies.adams_gear import pair_values
    assert estimated_contact_ratio(_k(model)) == pytest.approx(pair_values()["eps_alpha"], abs=1e-3)


def test_mesh_variation_scales_about_the_mean(model):
    h = HYPOTHESES["mesh_stiffness_variation"]
    (w,) = h.places(model)
    k0 = _k(model)
    same = _k(h.apply(model, w, {"mesh_variation_factor": 1.0}))
    np.testing.assert_allclose(same.y, k0.y, rtol=1e-12)
    k = _k(h.apply(model, w, {"mesh_variation_factor": 1.5}), "coast_flank")
    mean = lambda t: np.trapezoid(t.y, t.x) / (t.x[-1] - t.x[0])  # noqa: E731
    assert mean(k) == pytest.approx(mean(k0), rel=1e-12)
    assert np.ptp(k.y) == pytest.approx(1.5 * np.ptp(k0.y), rel=1e-12)


def test_tooth_damage_equals_the_fault_edit(model):
    from machdyn.studies.adams_gear import with_tooth_damage
    h = HYPOTHESES["tooth_damage"]
    places = h.places(model)                   # no mismatch: every tooth
    assert len(places) == 23
    w = next(p for p in places if round(p.window_deg[0] * 23 / 360) == 7)
    kh = _k(h.apply(model, w, {"tooth_stiffness_loss": 0.3}))
    kt = _k(with_tooth_damage(model, 0.3, tooth=7))
    x = np.linspace(0, 2 * math.pi, 20001)
    assert kh.periodic and kh.x[-1] - kh.x[0] == pytest.approx(2 * math.pi)
    np.testing.assert_allclose(_on(kh, x), _on(kt, x), rtol=2e-3, atol=1e-4 * np.max(kt.y))
    # another tooth is a different edit
    w8 = next(p for p in places if round(p.window_deg[0] * 23 / 360) == 8)
    assert np.max(np.abs(_on(_k(h.apply(model, w8, {"tooth_stiffness_loss": 0.3})), x)
                         - _on(kt, x))) > 0.1 * np.max(kt.y)


def test_tooth_damage_places_follow_the_located_window(model):
    h = HYPOTHESES["tooth_damage"]
    ang = np.arange(720) * 0.5
    z = np.where((ang > 7 * 360 / 23) & (ang < 8.2 * 360 / 23), 5.0, 0.3)
    mm = SimpleNamespace(z_angle=z, angle_deg=ang)
    teeth = [round(p.window_deg[0] * 23 / 360) for p in h.places(model, mm)]
    assert teeth[0] == 7 and len(teeth) == 3


def test_misalignment_equals_the_fault_edit(model):
    from machdyn.studies.adams_gear import with_misalignment
    h = HYPOTHESES["misalignment"]
    (w,) = h.places(model)
    kh = _k(h.apply(model, w, {"misalignment_depth": 0.2, "misalignment_phase": 0.0}))
    kt = _k(with_misalignment(model, 0.2))
    x = np.linspace(0, 2 * math.pi, 20001)
    np.testing.assert_allclose(_on(kh, x), _on(kt, x), rtol=1e-9)
    # the phase moves the worst angle: at phi = pi/2 the stiffness at theta = pi/2 is healthy
    kp = _k(h.apply(model, w, {"misalignment_depth": 0.2, "misalignment_phase": math.pi / 2}))
    k0 = _k(model)
    assert _on(kp, np.array([math.pi / 2]))[0] == pytest.approx(_on(k0, np.array([math.pi / 2]))[0],
                                                                 rel=1e-9)


def test_eccentricity_equals_the_fault_edit(model):
    from machdyn.studies.adams_gear import with_eccentricity
    h = HYPOTHESES["eccentricity"]
    (w,) = h.places(model)
    e, phi = 5e-6, 0.7
    mh = h.apply(model, w, {"eccentricity_cos": e * math.cos(phi),
                            "eccentricity_sin": -e * math.sin(phi)})
    mt = with_eccentricity(model, e, phase_rad=phi)
    ch, ct = mh.couplings[0], mt.couplings[0]
    assert ch.periodic and ct.periodic
    x = np.linspace(0, 2 * math.pi, 5001)
    np.testing.assert_allclose(np.interp(x, ch.ratio_x, ch.ratio), np.interp(x, ct.ratio_x, ct.ratio),
                               rtol=1e-12)


def test_order_power_fraction_known_answer():
    n = 512
    th = 2 * np.pi * np.arange(n) / n
    x = 3.0 * np.cos(23 * th) + 4.0 * np.sin(22 * th)        # powers 9 : 16
    assert order_power_fraction(x, [23, 46], 100) == pytest.approx(9 / 25, rel=1e-9)
    assert order_power_fraction(x, [22, 24], 100) == pytest.approx(16 / 25, rel=1e-9)


def test_place_window_in_report_form():
    w = Place(element="drive_flank", dofs=("delta",), coordinate="theta1", window_deg=(109.6, 135.3))
    d = w.to_dict()
    assert d["windows_deg"] == [[109.6, 135.3]] and "110-135 deg" in d["label"]


def test_warm_start_unwinds_the_spinning_wheel(model):
    """A warm start restamps the settled state whole cycles back; the wheel angle theta2 (a
    spinning dof) must go back by its advance, else the line of action jumps by rb1 2 pi and
    the run diverges. The warm-started cycle equals the cold one (same step, settled)."""
    from machdyn.diagnose._fit import CyclePredictor, Target
    from machdyn.diagnose._unwind import unwind_spinning_dofs
    from machdyn.models.simulate import SimulationState
    pred = CyclePredictor(Target("z2", "z2", "velocity", "m/s"), 25.0, 512, 160, 1, 0.0)
    pred, cold = pred.with_warm_state(model)
    warm, _ = pred.run_warm(model, max_cycles=2)
    rms = np.sqrt(np.mean(cold.channel ** 2))
    assert np.sqrt(np.mean((warm.channel - cold.channel) ** 2)) < 1e-6 * rms
    # the helper: only the rotational dof that turned more than a quarter turn moves back
    a = SimulationState(0.0, ("z2", "theta2"), np.array([1e-6, 0.0]), np.zeros(2))
    b = SimulationState(0.04, ("z2", "theta2"), np.array([2e-6, 2.5]), np.zeros(2))
    u = unwind_spinning_dofs(b, a, model, 2)
    np.testing.assert_allclose(u.positions, [2e-6, 2.5 - 5.0])
