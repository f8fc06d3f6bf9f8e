"""Hypothesis library: each apply() makes the intended model change (checked on the compiled
arrays, a modal analysis or a simulation property), places come from the model's structure,
and the cheap signatures point at the right fingerprint."""
import numpy as np
import pytest

from machdyn.diagnose.hypotheses import EFFECTS, HYPOTHESES, Place, get_hypotheses
from machdyn.elements import base as B
from machdyn.errors import MachdynInputError
from machdyn.models import load_model, modal_analysis, simulate
from machdyn.paths import resolve

PAPER1 = resolve("params/models/dalpiaz1992_3dof.yaml")
DEMO = resolve("params/models/demo_gap_friction_2dof.yaml")
ONE_DOF = resolve("params/models/demo_oscillator_1dof.yaml")


@pytest.fixture(scope="module")
def paper1():
    return load_model(PAPER1)


def _fp(model, element_id, column):
    cm = model.compile()
    return cm.el_fp[[e.id for e in model.elements].index(element_id), column]


def test_vocabulary_is_the_issues_and_unknown_names_are_refused():
    assert set(HYPOTHESES) == set(EFFECTS) and len(EFFECTS) == 15
    with pytest.raises(MachdynInputError) as e:
        get_hypotheses("backlash,friction")
    assert e.value.field == "effects" and "friction" in str(e.value)


def test_places_come_from_the_model_structure():
    m = load_model(DEMO)
    # backlash: every gap (refit) + every constant spring without offset (made a gap);
    # the demo's spring is position dependent -> not convertible
    assert [p.element for p in HYPOTHESES["backlash"].places(m)] == ["cam_contact"]
    # friction: one place per dof; the dof that already has friction refits it
    fr = {p.dofs[0]: p.element for p in HYPOTHESES["coulomb_friction"].places(m)}
    assert fr == {"x1": None, "x2": "slide_friction"}
    assert {p.element for p in HYPOTHESES["stiffness_change"].places(m)} == {"cam_contact", "rod"}


def test_coulomb_friction_makes_the_member_stick_in_the_dwell(paper1):
    # paper 1 without its guide friction: y3 floats in the rod clearance during the dwell
    # before the rise (cam 0-60 deg; the rise starts at 60 deg). With a 10 N seal force it
    # sticks once the ringing of the previous return has decayed (40-58 deg).
    base = paper1.without_element("guide_friction")
    h = HYPOTHESES["coulomb_friction"]
    (place,) = [p for p in h.places(base) if p.dofs == ("y3",)]
    assert place.element is None
    edited = h.apply(base, place, {"seal_force": 10.0, "friction_coefficient": 0.0})
    el = edited.element("diag_friction_y3")
    assert el.type == "coulomb_friction" and el.a == "ground" and el.b == "y3"
    assert _fp(edited, el.id, B.FP_FLS) == 10.0
    t_rev = 0.12
    r = simulate(edited, 3 * t_rev, output_rate_hz=20000)
    cyc = (r.time_s >= 2 * t_rev) & (r.time_s < 3 * t_rev)
    ang = (r.time_s[cyc] - 2 * t_rev) / t_rev * 360
    stuck = r.state(el.id)[cyc]
    dwell = (ang > 40) & (ang < 58)
    assert stuck[dwell].mean() > 0.99
    r0 = simulate(base, 3 * t_rev, output_rate_hz=20000)
    v0 = r0.coordinate("y3", "velocity")[cyc][dwell]
    v1 = r.coordinate("y3", "velocity")[cyc][dwell]
    # stuck: |v| at rounding level (< 1e-9 m/s); free: the member still moves (> 1 mm/s)
    assert np.max(np.abs(v1)) < 1e-9 < 1e-3 < np.max(np.abs(v0))


def test_unmodelled_mode_adds_a_natural_frequency_at_the_requested_value(paper1):
    # A resonator of mass ratio mu attached to a host splits into a pair around f_a whose
    # distance to f_a is O(sqrt(mu)) only when the host itself resonates near f_a; the host
    # y3's modes are 139-151 Hz and above 960 Hz, so at mu = 1e-3 one mode lies within
    # 1 % of the requested 280 Hz (first-order perturbation: shift ~ mu f^2/(f^2 - f_h^2) ~ 0.1 %).
    h = HYPOTHESES["unmodelled_mode"]
    place = Place(dofs=("y3",), band_hz=(270.0, 290.0))
    edited = h.apply(paper1, place, {"mode_frequency": 280.0, "mode_mass_ratio": 1e-3,
                                     "mode_damping_ratio": 0.02})
    f0 = modal_analysis(paper1, at={"x2": 0.04}).frequencies_hz
    f1 = modal_analysis(edited, at={"x2": 0.04}).frequencies_hz
    assert f1.size == f0.size + 1
    assert np.min(np.abs(f1 - 280.0)) < 2.8
    # the existing modes barely move (mu = 1e-3): within 1 %
    assert np.all([np.min(np.abs(f1 - f)) < 0.01 * f for f in f0])
    # the modal mass is split off the host: total (rigid-body) mass conserved exactly, the
    # host keeps (1 - mu) of its mass
    assert sum(d.mass for d in edited.dofs) == pytest.approx(sum(d.mass for d in paper1.dofs), rel=1e-12)
    assert edited.dof("y3").mass == pytest.approx((1 - 1e-3) * paper1.dof("y3").mass, rel=1e-12)


def test_unmodelled_mode_split_off_the_host_reproduces_a_flexibly_mounted_part(paper1):
    # The virtual bench's tool (params/models/dalpiaz1992_truth.yaml): 0.30 kg of m3 on a
    # 0.78 MN/m mount, c = q_t k_t. The hypothesis with mu = 0.30 / m3, f_a = sqrt(k_t/m_t)/(2 pi)
    # and zeta = q_t 2 pi f_a / 2 is the same mechanism, so every natural frequency agrees
    # (to rounding, 1e-9 relative).
    from machdyn.diagnose._suite import _tool_mode
    truth = _tool_mode(paper1)
    tool_mass, k_t = truth.dof("tool").mass, truth.element("tool_mount").params["stiffness"]
    q_t = truth.element("tool_mount").params["damping_q"]
    f_a = np.sqrt(k_t / tool_mass) / (2 * np.pi)
    h = HYPOTHESES["unmodelled_mode"]
    hyp = h.apply(paper1, Place(dofs=("y3",), band_hz=(275.0, 290.0)),
                  {"mode_frequency": f_a, "mode_mass_ratio": tool_mass / paper1.dof("y3").mass,
                   "mode_damping_ratio": q_t * 2 * np.pi * f_a / 2})
    fa = modal_analysis(truth, at={"x2": 0.04}).frequencies_hz
    fb = modal_analysis(hyp, at={"x2": 0.04}).frequencies_hz
    assert np.allclose(np.sort(fa), np.sort(fb), rtol=1e-9)
    assert np.min(np.abs(fa - 283.0)) < 2.0        # docs: 282.5-283.6 Hz over the stroke


def test_backlash_sets_the_clearance_and_turns_a_spring_into_a_gap(paper1):
    h = HYPOTHESES["backlash"]
    places = {p.element: p for p in h.places(paper1)}
    assert set(places) == {"cam_roller", "rod", "lever"}
    m = h.apply(paper1, places["cam_roller"], {"clearance_total": 76.5e-6})
    assert _fp(m, "cam_roller", B.FP_GAP) == pytest.approx(76.5e-6, rel=1e-12)
    m2 = h.apply(paper1, places["lever"], {"clearance_total": 5e-6})
    lever = m2.element("lever")
    assert lever.type == "gap_contact"
    assert _fp(m2, "lever", B.FP_K) == _fp(paper1, "lever", B.FP_K)      # same stiffness
    assert _fp(m2, "lever", B.FP_Q) == _fp(paper1, "lever", B.FP_Q)      # same c = q k


def test_stiffness_change_moves_the_natural_frequency_as_sqrt_k():
    # one dof: f = sqrt(k/m)/(2 pi) -> a factor s on k gives sqrt(s) on f (exact)
    m = load_model(ONE_DOF)
    h = HYPOTHESES["stiffness_change"]
    (place,) = h.places(m)
    f0 = modal_analysis(m).frequencies_hz[0]
    f1 = modal_analysis(h.apply(m, place, {"stiffness_factor": 2.25})).frequencies_hz[0]
    assert f1 / f0 == pytest.approx(1.5, rel=1e-9)


def test_damping_change_scales_c_and_position_dependent_stiffness_tilts_k(paper1):
    hd = HYPOTHESES["damping_change"]
    (pl,) = [p for p in hd.places(paper1) if p.element == "lever"]
    m = hd.apply(paper1, pl, {"damping_factor": 3.0})
    assert _fp(m, "lever", B.FP_Q) == pytest.approx(3 * _fp(paper1, "lever", B.FP_Q))
    hp = HYPOTHESES["position_dependent_stiffness"]
    (pl,) = [p for p in hp.places(paper1) if p.element == "lever" and p.coordinate == "x2"]
    k = paper1.element("lever").params["stiffness"]
    m = hp.apply(paper1, pl, {"stiffness_slope": 0.4, "stiffness_factor": 1.0,
                              "stroke_min": 0.0, "stroke_max": 0.08})
    tab = m.element("lever").params["stiffness"]
    # k(s) = k0 (1 + beta (s - mid)/span): ends at k0 (1 -+ beta/2)
    assert tab.over == "x2"
    assert tab.y[0] == pytest.approx(0.8 * k) and tab.y[-1] == pytest.approx(1.2 * k)


def test_hertz_and_squeeze_film_edit_the_contact(paper1):
    hh = HYPOTHESES["hertz_contact"]
    (pl,) = [p for p in hh.places(paper1) if p.element == "cam_roller"]      # has a Hertz law
    m = hh.apply(paper1, pl, {"hertz_coefficient_scale": 0.5})
    assert _fp(m, "cam_roller", B.FP_HERTZ_K) == pytest.approx(0.5 * _fp(paper1, "cam_roller", B.FP_HERTZ_K))
    (pl,) = [p for p in hh.places(paper1) if p.element == "rod"]             # none: point law added
    m = hh.apply(paper1, pl, {"hertz_coefficient": 3e10})
    assert m.compile().el_ip[2, B.IP_HERTZ] == B.HERTZ_POINT
    assert _fp(m, "rod", B.FP_HERTZ_N) == 1.5 and _fp(m, "rod", B.FP_HERTZ_K) == 3e10
    hs = HYPOTHESES["squeeze_film"]
    (pl,) = [p for p in hs.places(paper1) if p.element == "cam_roller"]
    m = hs.apply(paper1, pl, {"film_damping_scale": 4.0})
    assert _fp(m, "cam_roller", B.FP_DAMP_SCALE) == pytest.approx(4 * _fp(paper1, "cam_roller", B.FP_DAMP_SCALE))


def test_speed_fluctuation_and_profile_error_edit_the_input_law(paper1):
    f = 500 / 60
    t = np.linspace(0.0, 0.24, 4801)
    x_ref, v_ref, _ = paper1.inputs[0].law.evaluate(t)
    hs = HYPOTHESES["speed_fluctuation"]
    (pl,) = hs.places(paper1)
    m = hs.apply(paper1, pl, {"speed_a1": 0.02, "speed_b1": 0.0, "speed_a2": 0.0, "speed_b2": 0.0,
                              "cycle_frequency": f})
    x, v, a = m.inputs[0].law.evaluate(t)
    # tau(t) = t + a1 sin(w t)/w: x(t) = x_ref(tau); one period later tau advanced by exactly T
    tau = t + 0.02 * np.sin(2 * np.pi * f * t) / (2 * np.pi * f)
    assert np.allclose(x, paper1.inputs[0].law.evaluate(tau)[0], atol=1e-15)
    # its velocity is the derivative of x (central differences, error O(dt^2) ~ 1e-7 relative)
    dxdt = np.gradient(x, t)
    assert np.max(np.abs(dxdt - v)[5:-5]) < 1e-3 * np.max(np.abs(v))
    hp = HYPOTHESES["profile_error"]
    pl = Place(dofs=("x0",), orders=(17,))
    m = hp.apply(paper1, pl, {"profile_c17": 2e-6, "profile_s17": 0.0, "cycle_frequency": f})
    x2 = m.inputs[0].law.evaluate(t)[0]
    assert np.allclose(x2 - x_ref, 2e-6 * np.cos(2 * np.pi * 17 * f * t), atol=1e-18)


def test_unmodelled_mode_signature_sees_a_narrow_band():
    from types import SimpleNamespace
    n, f0 = 512, 500 / 60
    th = 2 * np.pi * np.arange(n) / n
    line = np.cos(34 * th)                        # 283 Hz at 8.33 Hz: a narrow band
    rng = np.random.default_rng(3)
    broad = rng.normal(size=n)
    h = HYPOTHESES["unmodelled_mode"]
    place = Place(dofs=("y3",), band_hz=(278.0, 288.0))
    sig = lambda r: h.signature(SimpleNamespace(residual_tsa=r, max_order=200, analysis_orders=np.arange(1, 201),  # noqa: E731
                                                cycle_frequency_hz=f0), None, None, None, place)
    # all of a line's power is within +-2 orders; white noise puts 5/200 of it there
    assert sig(line) > 0.99
    assert sig(broad) < 0.1


def test_position_dependent_stiffness_keeps_one_of_two_coordinates_that_move_together(paper1):
    # The rod's ends y2 (master x2) and y3 move together over the 75 mm stroke (they differ
    # by the rod's um deflection): k(x2) and k(y3) are the same function up to an affine map,
    # so they are one place (two made a tie: 'ambiguous'). Without a simulation both are
    # proposed (structure only).
    h = HYPOTHESES["position_dependent_stiffness"]
    k = paper1.element("rod").params["stiffness"]
    base = paper1.with_params("rod", stiffness=float(np.mean(k.y)))
    assert [p.coordinate for p in h.places(base) if p.element == "rod"] == ["x2", "y3"]
    r = simulate(base, 0.24, output_rate_hz=5000)
    assert abs(np.corrcoef(r.coordinate("x2"), r.coordinate("y3"))[0, 1]) > 0.999
    assert [p.coordinate for p in h.places(base, None, r) if p.element == "rod"] == ["x2"]
