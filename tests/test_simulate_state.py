"""Warm starts: a simulation from a given state (positions, velocities at a time) and the
state it returns at chosen times (``simulate(..., initial_state=, state_times_s=)``)."""
from pathlib import Path

import numpy as np
import pytest

from machdyn.diagnose import CyclePredictor
from machdyn.diagnose._fit import Target
from machdyn.errors import MachdynInputError
from machdyn.integrators.fd_kernel import fd_kernel
from machdyn.models import Dof, Element, load_model, simulate
from machdyn.models.simulate import SimulationState

ROOT = Path(__file__).resolve().parents[1]
OSC = ROOT / "params" / "models" / "demo_oscillator_1dof.yaml"
GAP = ROOT / "params" / "models" / "demo_gap_friction_2dof.yaml"
PAPER1 = ROOT / "params" / "models" / "dalpiaz1992_3dof.yaml"
F_CYCLE = 500 / 60                       # paper 1's cam at 500 rpm


def exact_from_state(t, t0, x0, v0, m=1.0, k=1e4, c=5.0, amp=1e-3, f_hz=7.3):
    """Exact x(t), t >= t0, of m x'' + c (x' - x0') + k (x - x0) = 0 with base x0 = A sin(w t)
    and x(t0) = x0, x'(t0) = v0 (steady state + the homogeneous part matching the start)."""
    w = 2 * np.pi * f_hz
    h = (k + 1j * c * w) * amp / (k - m * w * w + 1j * c * w)
    xp = lambda s: np.imag(h * np.exp(1j * w * s))            # noqa: E731
    vp = lambda s: np.imag(1j * w * h * np.exp(1j * w * s))   # noqa: E731
    wn, z = np.sqrt(k / m), c / (2 * np.sqrt(k * m))
    wd = wn * np.sqrt(1 - z * z)
    c1 = x0 - xp(t0)
    c2 = (v0 - vp(t0) + z * wn * c1) / wd
    s = t - t0
    return xp(t) + np.exp(-z * wn * s) * (c1 * np.cos(wd * s) + c2 * np.sin(wd * s))


def test_warm_start_follows_the_exact_solution_from_that_state():
    # 1-dof base-excited oscillator started at t0 = 0.3 s from a state that is NOT on the
    # rest solution (x = 2 mm, v = -0.1 m/s): the inputs must be evaluated at t0 + k dt and
    # the start must keep the scheme's second order. dt = 1e-4 s gives a max error of
    # ~1e-3 of the amplitude from rest (test_integrators' order test); the same bound here.
    m = load_model(OSC)
    st = SimulationState(0.3, ("x1",), np.array([2e-3]), np.array([-0.1]))
    r = simulate(m, 1.0, dt_s=1e-4, initial_state=st)
    assert r.time_s[0] == pytest.approx(0.3)
    exact = exact_from_state(r.time_s, 0.3, 2e-3, -0.1)
    assert np.max(np.abs(r.coordinate("x1") - exact)) < 1e-3 * np.max(np.abs(exact))
    # the reference path (solve_ivp) takes the same state: 1e-6 of the amplitude (rtol 1e-10)
    ref = simulate(m, 1.0, dt_s=1e-3, method="reference", rtol=1e-10, initial_state=st)
    exact = exact_from_state(ref.time_s, 0.3, 2e-3, -0.1)
    assert np.max(np.abs(ref.coordinate("x1") - exact)) < 1e-6 * np.max(np.abs(exact))


def test_returned_states_continue_a_run_seamlessly():
    # gap + Hertz + squeeze film + friction with stick (every non-linearity): a run split at
    # 0.2 s and continued from the returned state matches the unsplit run. The restart
    # rebuilds the two-step history from (w, v, a): O(dt^3) in position, so 1e-6 of the
    # displacement range (the scheme's own error is ~1e-3), in the outputs and in the state
    # both runs return at 0.5 s (the kernel's own w_n and backward-difference v_n)
    m = load_model(GAP)
    full = simulate(m, 0.5, output_rate_hz=20000, state_times_s=[0.2, 0.5])
    first, last = full.info["states"]
    assert first.time_s == pytest.approx(0.2, abs=full.info["dt_s"] * full.info["block"])
    cont = simulate(m, 0.5, output_rate_hz=20000, initial_state=first, state_times_s=0.5)
    n = cont.time_s.size
    span = np.ptp(full.position, axis=0)
    vspan = np.ptp(full.velocity, axis=0)
    np.testing.assert_allclose(cont.time_s, full.time_s[-n:], rtol=0, atol=1e-12)
    assert np.all(np.max(np.abs(cont.position - full.position[-n:]), axis=0) < 1e-6 * span)
    (end,) = cont.info["states"]
    assert end.time_s == pytest.approx(last.time_s, abs=1e-12)
    assert np.all(np.abs(end.positions - last.positions) < 1e-6 * span)
    assert np.all(np.abs(end.velocities - last.velocities) < 1e-4 * vspan)
    assert len(fd_kernel.signatures) == 1      # segments reuse the one compiled kernel


def test_new_dof_starts_at_static_equilibrium_relative_to_its_host():
    # a state of the 1-dof model mapped onto the model with a mode attached to x1 by a
    # spring with offset u0 = 1 mm and preload 5 N at k = 1e3 N/m: the mode's spring is at
    # rest when x_mode = x1 + u0 + preload/k (F = -k(u - u0) + preload = 0), and it moves
    # with x1
    m = load_model(OSC)
    edited = m.with_dof(Dof("mode", "translational", 0.1),
                        Element("mode_spring", "spring_damper", "x1", "mode",
                                {"stiffness": 1e3, "damping": 1.0, "offset": 1e-3,
                                 "preload": 5.0}))
    st = SimulationState(0.1, ("x1",), np.array([2e-3]), np.array([0.3])).for_model(edited)
    assert st.dof_ids == ("x1", "mode")
    np.testing.assert_allclose(st.positions, [2e-3, 2e-3 + 1e-3 + 5.0 / 1e3], rtol=1e-12)
    np.testing.assert_allclose(st.velocities, [0.3, 0.3], rtol=1e-12)


@pytest.fixture(scope="module")
def paper1_settled():
    model = load_model(PAPER1)
    pred = CyclePredictor(Target("acc", "y3", "acceleration", "m/s^2"), F_CYCLE, 256, 100)
    warm, sim = pred.with_warm_state(model)
    return model, pred, warm, sim


def test_own_settled_state_reproduces_the_settled_cycle_after_one_cycle(paper1_settled):
    # paper 1 (Table 1 rod backlash g2 = 60 um, settles over ~13 cycles from rest): started
    # from its own settled state, the first simulated cycle is the settled cycle to < 1e-3
    # of its RMS (the brief's bound; the restart itself is O(dt^3))
    model, pred, warm, sim = paper1_settled
    res, idx, _ = warm._chunk(model, warm.warm_state, 1, None, None)
    first = warm._cycle(res, idx[0], 0.0).channel
    rms = np.sqrt(np.mean(sim.channel ** 2))
    assert np.sqrt(np.mean((first - sim.channel) ** 2)) < 1e-3 * rms
    # and it is settled by the predictor's own test in 2 cycles, not the ~13 from rest
    again, _ = warm.run_warm(model)
    assert again.cycles_simulated == 2 and sim.cycles_simulated >= 5


def test_rest_and_warm_start_give_the_same_settled_cycle(paper1_settled):
    # an edited model (rod clearance g2 60 -> 70 um) settled from rest and from the base
    # model's settled state: the same settled cycle within the settling tolerance
    # (settle_rel = 1e-3 of the cycle RMS per cycle; a geometric remainder is at most a few
    # times that). (A clearance change moves the slowly settling position inside the gap,
    # so here the warm start is not shorter: 15 cycles vs 10; a fit's 2 % steps are.)
    model, pred, warm, _ = paper1_settled
    edited = model.with_params("rod", clearance_total=70e-6)
    cold, _ = pred.run_warm(edited, None)
    hot, _ = warm.run_warm(edited)
    rms = np.sqrt(np.mean(cold.channel ** 2))
    assert np.sqrt(np.mean((hot.channel - cold.channel) ** 2)) < 3e-3 * rms


def test_coexisting_motions_are_found_from_rest_by_the_scores(paper1_settled):
    # paper 1 with twice the cam-roller clearance has two stable periodic motions, 2.9 % of
    # the RMS apart: one reached from rest, one from the base model's settled motion (both
    # drift < 1e-8 per cycle over 100 cycles). This is why fit_candidate scores from rest.
    model, pred, warm, _ = paper1_settled
    edited = model.with_params("cam_roller", clearance_total=2 * 25.5e-6)
    cold, _ = pred.run_warm(edited, None, max_cycles=60)
    hot, _ = warm.run_warm(edited, max_cycles=60)
    rms = np.sqrt(np.mean(cold.channel ** 2))
    assert 0.01 < np.sqrt(np.mean((hot.channel - cold.channel) ** 2)) / rms < 0.06


def test_bad_states_are_refused():
    m = load_model(OSC)
    with pytest.raises(MachdynInputError, match="initial_state"):
        simulate(m, 1.0, initial_state=SimulationState(0.0, ("x1",), np.array([np.nan]),
                                                       np.array([0.0])))
    with pytest.raises(MachdynInputError, match="t_end_s"):
        simulate(m, 0.5, initial_state=SimulationState(0.6, ("x1",), np.zeros(1), np.zeros(1)))
    with pytest.raises(MachdynInputError, match="state_times_s"):
        simulate(m, 0.5, dt_s=1e-4, state_times_s=[0.7])
