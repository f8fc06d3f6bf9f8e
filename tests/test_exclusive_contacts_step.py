"""The step limit with one of two opposite contacts across a gap closed at a time.

References: the paper's rules (``0.31 / Omega``, ``0.25 m / c``) evaluated by hand on a
1-dof oscillator between two stops; the gear pair's limit with its coast flank removed
(``Model.without_element``); and, for the doubled step it gives the adams-gear DOE, the
same run at half that step.
"""
from __future__ import annotations

import numpy as np
import pytest

from machdyn.errors import MachdynInputError
from machdyn.integrators.stability import exclusive_contacts_time_step
from machdyn.models import load_model, stable_time_step
from machdyn.models.model import Dof, Element, Model
from machdyn.paths import resolve

M, K_BASE, K_STOP, C_STOP, GAP = 2.0, 1.0e4, 1.0e6, 100.0, 1.0e-4


def between_stops(gap_pos=GAP, gap_neg=GAP, side_neg=-1.0, b_neg="x1"):
    """A mass on a base spring between two linear stops (free gaps ``gap_pos``, ``gap_neg``)."""
    base = Element("base", "spring_damper", "ground", "x1", {"stiffness": K_BASE, "damping": 0.0})
    pos = Element("stop_pos", "gap_contact", "ground", "x1",
                  {"side": 1.0, "clearance": gap_pos, "stiffness": K_STOP, "damping": C_STOP})
    neg = Element("stop_neg", "gap_contact", "ground", b_neg,
                  {"side": side_neg, "clearance": gap_neg, "stiffness": K_STOP, "damping": C_STOP})
    dofs = (Dof("x1", "translational", M, 0.0, 0.0), Dof("x2", "translational", M, 0.0, 0.0))
    extra = (Element("x2_mount", "spring_damper", "ground", "x2", {"stiffness": K_BASE, "damping": 0.0}),)
    return Model(name="stops", dofs=dofs, elements=(base, pos, neg) + extra)


def test_one_stop_closed_at_a_time_gives_the_rules_of_the_single_contact():
    model = between_stops()
    both = stable_time_step(model)
    one = exclusive_contacts_time_step(model, [("stop_pos", "stop_neg")])
    # every contact closed: Omega^2 = (k + 2 k_s) / m, rate 2 c / m
    assert both.dt_stiffness_s == pytest.approx(0.31 / np.sqrt((K_BASE + 2 * K_STOP) / M), rel=1e-12)
    assert both.dt_damping_s == pytest.approx(0.25 * M / (2 * C_STOP), rel=1e-12)
    # one stop closed: Omega^2 = (k + k_s) / m, rate c / m
    assert one.dt_stiffness_s == pytest.approx(0.31 / np.sqrt((K_BASE + K_STOP) / M), rel=1e-12)
    assert one.dt_damping_s == pytest.approx(0.25 * M / C_STOP, rel=1e-12)
    assert one.dt_max_s == min(one.dt_stiffness_s, one.dt_damping_s)
    assert one.omega_max_rad_s == pytest.approx(np.sqrt((K_BASE + K_STOP) / M), rel=1e-12)


@pytest.mark.parametrize("kwargs, what", [
    (dict(side_neg=1.0), "same side"),
    (dict(gap_pos=0.0, gap_neg=0.0), "no free gap"),
    (dict(gap_pos=1e-4, gap_neg=-2e-4), "no free gap"),      # overlapping stops: both can close
    (dict(b_neg="x2"), "different coordinates"),
])
def test_contacts_that_can_close_together_are_refused(kwargs, what):
    with pytest.raises(MachdynInputError, match="same side|no free gap|different coordinates"):
        exclusive_contacts_time_step(between_stops(**kwargs), [("stop_pos", "stop_neg")])


def test_a_group_of_non_contacts_or_unknown_ids_is_refused():
    model = between_stops()
    with pytest.raises(MachdynInputError, match="not a one-sided contact"):
        exclusive_contacts_time_step(model, [("base", "stop_neg")])
    with pytest.raises(MachdynInputError, match="no element"):
        exclusive_contacts_time_step(model, [("stop_pos", "nope")])
    with pytest.raises(MachdynInputError, match="two contacts"):
        exclusive_contacts_time_step(model, [("stop_pos",)])


def test_gear_pair_flanks_limit_is_the_single_flank_model_and_doubles_the_doe_step():
    from machdyn.integrators.decimation import auto_time_step
    from machdyn.studies.adams_gear import FLANKS, GEAR_PAIR_MODEL, bushing_variant
    model = bushing_variant(load_model(resolve(GEAR_PAIR_MODEL)), 1.0e6, 1.0e8, implicit_damping=True)
    one = exclusive_contacts_time_step(model, [FLANKS])
    drive_only = stable_time_step(model.without_element("coast_flank"))
    assert one.dt_max_s == drive_only.dt_max_s
    both = stable_time_step(model)
    # the two flank dampers (cmax each) no longer add: the damping rule's rate halves (the
    # viscous load on theta2 is the small rest)
    assert both.damping_rate_max_1_s / one.damping_rate_max_1_s == pytest.approx(2.0, rel=2e-3)
    # the automatic step at the paper's 2 kHz output: 5.68 us -> 11.36 us (88 -> 44 per sample)
    assert auto_time_step(both.dt_max_s, 2000.0) == pytest.approx(1 / (2000 * 88), rel=1e-12)
    assert auto_time_step(one.dt_max_s, 2000.0) == pytest.approx(1 / (2000 * 44), rel=1e-12)


def test_doe_point_at_the_single_flank_step_agrees_with_half_that_step():
    # the start-up (0 -> 1500 rpm over 1 s, teeth closing across the backlash): the
    # exclusive-flank step and its half give the same speeds and deflections
    from machdyn.studies.adams_gear import design_point
    kw = dict(t_end_s=0.4, t_stable_s=0.3, implicit_damping=True, exclusive_flanks=True)
    a = design_point(1.0e6, 1.0e8, **kw)
    b = design_point(1.0e6, 1.0e8, dt_s=a["dt_s"] / 2, **kw)
    assert a["dt_s"] == pytest.approx(1 / (2000 * 44), rel=1e-12)
    for key in ("omega2_rms_deg_s", "omega2_mean_deg_s"):
        assert a[key] == pytest.approx(b[key], rel=2e-5), key
    assert a["omega2_std_deg_s"] == pytest.approx(b["omega2_std_deg_s"], rel=2e-3)
    assert a["max_separation_mm"] == pytest.approx(b["max_separation_mm"], rel=2e-3)


def test_stiff_bushing_point_at_the_mesh_step_agrees_with_half_that_step():
    # K = 1e7 N/mm: the bushing mode (2e10 N/m on the pinion shaft, damped implicitly) no
    # longer sets the step (2.2 -> 6.6 us, 0.4 x the scheme's own limit at most)
    from machdyn.studies.adams_gear import design_point
    kw = dict(t_end_s=0.4, t_stable_s=0.3, implicit_damping=True, exclusive_flanks=True,
              bushing_step="scheme")
    a = design_point(1.0e10, 1.0e6, **kw)
    b = design_point(1.0e10, 1.0e6, dt_s=a["dt_s"] / 2, **kw)
    paper = design_point(1.0e10, 1.0e6, **dict(kw, bushing_step="paper"))
    assert a["dt_s"] == pytest.approx(1 / (2000 * 76), rel=1e-12)
    assert paper["dt_s"] == pytest.approx(1 / (2000 * 224), rel=1e-12)
    for ref in (b, paper):
        for key in ("omega2_rms_deg_s", "omega2_mean_deg_s"):
            assert a[key] == pytest.approx(ref[key], rel=2e-5), key
        assert a["omega2_std_deg_s"] == pytest.approx(ref["omega2_std_deg_s"], rel=2e-3)
        assert a["max_separation_mm"] == pytest.approx(ref["max_separation_mm"], rel=2e-3)


@pytest.mark.parametrize("kw", [dict(bushing_step="fast"),
                                dict(bushing_step="scheme", implicit_damping=False),
                                dict(bushing_step="scheme", exclusive_flanks=False)])
def test_bushing_step_needs_a_known_rule_exclusive_flanks_and_implicit_dampers(kw):
    from machdyn.studies.adams_gear import design_point
    args = dict(t_end_s=0.01, t_stable_s=0.005, implicit_damping=True, exclusive_flanks=True)
    with pytest.raises(MachdynInputError, match="bushing_step"):
        design_point(1.0e10, 1.0e6, **{**args, **kw})
