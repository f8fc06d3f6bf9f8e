"""Step convergence of the FD kernel band by band (machdyn.integrators.convergence)."""
from pathlib import Path

import numpy as np
import pytest

from machdyn.errors import MachdynInputError
from machdyn.integrators.convergence import relative_band_errors, step_convergence
from machdyn.models import load_model, simulate, stable_time_step

ROOT = Path(__file__).resolve().parents[1]
OSC = ROOT / "params" / "models" / "demo_oscillator_1dof.yaml"


def test_relative_band_errors_of_two_sines_with_a_known_difference():
    fs = 20000.0
    t = np.arange(20000) / fs
    ref = np.sin(2 * np.pi * 100 * t) + 0.1 * np.sin(2 * np.pi * 1000 * t)
    y = np.sin(2 * np.pi * 100 * t) + 0.1 * 1.02 * np.sin(2 * np.pi * 1000 * t)
    e = relative_band_errors(y, ref, fs, ((0, 500), (500, 2000)))
    assert e[0] < 1e-9        # the 100 Hz lines are equal (Hann leakage of the 1 kHz one: 3e-12)
    assert e[1] == pytest.approx(0.02, rel=1e-3)          # 2 % of the 1 kHz line


def test_fd_converges_at_second_order_to_the_reference_on_a_smooth_oscillator():
    # demo oscillator (1 kg, 1e4 N/m, 5 N s/m, base at 7.3 Hz): smooth, so the scheme's
    # second order must show in the band of its motion (the reference path is exact to
    # 1e-6 here: tests/test_integrators.py), with errors far above the reference's
    m = load_model(OSC)
    start = simulate(m, 0.2, dt_s=1e-4, state_times_s=[0.2]).info["states"][0]
    dt = stable_time_step(m).dt_max_s / 8
    conv = step_convergence(m, start, 0.5, dof="x1", quantity="position", dt_s=dt,
                            dt_factors=(1, 2, 4), bands_hz=((0.0, 30.0),), rtol=1e-11)
    e = conv.error_vs_reference[:, 0]
    assert np.all(np.diff(e) < 0), e
    assert e[-1] > 1e-5                                   # still far above the reference's error
    orders = conv.observed_order()[:, 0]
    assert np.all(np.abs(orders - 2.0) < 0.3), orders
    assert conv.band_share[0] > 0.99
    assert "| dt [us] |" in conv.markdown()


@pytest.mark.parametrize("kw, field", [
    (dict(duration_s=0.0), "duration_s"),
    (dict(dt_factors=(2, 1)), "dt_factors"),
    (dict(dt_factors=(1,)), "dt_factors"),
    (dict(bands_hz=((0.0, 6000.0),)), "bands_hz"),          # above 1 / (2 dt) = 5 kHz
    (dict(reference_factor=0), "reference_factor"),
])
def test_bad_arguments_name_their_field(kw, field):
    m = load_model(OSC)
    start = simulate(m, 0.01, dt_s=1e-4, state_times_s=[0.01]).info["states"][0]
    args = dict(duration_s=0.1, dof="x1", quantity="position", dt_s=1e-4)
    args.update(kw)
    duration = args.pop("duration_s")
    with pytest.raises(MachdynInputError) as exc:
        step_convergence(m, start, duration, **args)
    assert exc.value.field == field


@pytest.mark.slow
def test_paper1_fd_and_reference_converge_to_the_same_cycle_band_by_band():
    # paper 1's model (Dalpiaz & Maggiore 1992), one settled 500-rpm cycle of y3'': at dt/16
    # the FD kernel and solve_ivp with located events agree within 0.5 % in every band to
    # 8 kHz (measured 2.1e-5 / 8.7e-4 / 1.3e-3 / 1.6e-3, benchmarks/README.md), while the
    # default step is accurate below 500 Hz (3.6e-4) but not above (2.5 % at 0.5-2 kHz)
    m = load_model(ROOT / "params" / "models" / "dalpiaz1992_3dof.yaml")
    run = simulate(m, 1.44, output_rate_hz=20000.0, state_times_s=[1.44])
    conv = step_convergence(m, run.info["states"][0], 0.12, dof="y3", dt_s=run.info["dt_s"],
                            dt_factors=(1, 16), reference_factor=4)
    assert np.all(conv.error_vs_reference[1] < 5e-3), conv.markdown()
    assert conv.error_vs_reference[0, 0] < 1e-3, conv.markdown()
    assert conv.error_vs_reference[0, 1] > 1e-2, conv.markdown()
