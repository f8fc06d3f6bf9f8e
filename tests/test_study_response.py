"""One-cycle output-member patterns and their metrics (Figs 5-8, Dalpiaz & Maggiore 1992).

Every reference value is analytic (a pattern defined in the cam-angle domain, a damped
sinusoid, steps at chosen instants, a sine of known amplitude) or comes from an independent
computation (finite differences of the rigid kinematics). Inputs are chosen so that a wrong
method cannot pass by accident: >= 5 % speed drift, a non-integer number of samples per
revolution, a cycle start that is not at t = 0, frequencies and instants off any grid.
"""
from types import SimpleNamespace

import numpy as np
import pytest

from machdyn.errors import MachdynInputError
from machdyn.studies import (MemberCycle, band_limited, contact_side_changes_s,
                             cycle_amplitude_spectrum, cycle_from_record, oscillation_amplitude,
                             oscillation_period_s, post_reversal_windows_s, shock_instants_s,
                             shock_search_windows_s, spectral_peak, theoretical_member_cycle)

FS = 12800.0                      # the bench's recording rate
ORDERS = {1: (250.0, 0.4), 2: (90.0, -1.1), 17: (3.2, 0.7), 41: (1.5, 2.2)}   # order: (amp, phase)


def _pattern(theta_rad):
    """A cycle defined in the cam-angle domain (orders up to 41, i.e. 0.1 deg features)."""
    return sum(a * np.cos(k * theta_rad + p) for k, (a, p) in ORDERS.items())


def _drifting_record(drift=0.06, f0=8.0, theta0_deg=-37.0, duration=2.5):
    """Record of _pattern under a linear speed ramp f0 (1 + drift t / duration)."""
    t = np.arange(int(duration * FS)) / FS
    theta = np.deg2rad(theta0_deg) + 2 * np.pi * f0 * (t + drift * t ** 2 / (2 * duration))
    # exact cycle starts: theta = 2 pi k  ->  solve the quadratic for t
    k = np.arange(1, int(theta[-1] / (2 * np.pi)) + 1)
    a, b = np.pi * f0 * drift / duration, 2 * np.pi * f0
    c = np.deg2rad(theta0_deg) - 2 * np.pi * k
    starts = (-b + np.sqrt(b * b - 4 * a * c)) / (2 * a)
    return t, _pattern(theta), starts, (a, b)


def test_cycle_extraction_follows_drift_and_starts_at_cam_angle_zero():
    # 6 % speed ramp (8.0 -> 8.48 Hz, 1600 -> 1509 samples/rev, never an integer), the first
    # cycle start at 37 deg of cam rotation after t = 0. The extracted cycle must equal the
    # pattern at equal angle steps from angle 0: an error in the start (0.1 deg) would move
    # order 41 by 0.07 rad -> 0.1 m/s^2, in the drift handling much more.
    t, x, starts, (a, b) = _drifting_record()
    n = 1400                                          # 1400 x 8.48 Hz = 11.9 kHz <= 12.8 kHz
    truth = _pattern(2 * np.pi * np.arange(n) / n)
    for rev in (0, 7, -1):
        cyc = cycle_from_record(x, FS, starts, samples_per_rev=n, revolution=rev)
        # the cubic spline through the edges follows the quadratic angle law to ~1e-6 rev;
        # 2e-3 m/s^2 out of 250 = 1e-5 relative (band-limited interpolation error ~1e-4 of
        # the highest order's 1.5 m/s^2)
        assert np.max(np.abs(cyc.acceleration_m_s2 - truth)) < 2e-3, rev
        i = rev % (starts.size - 1)
        assert cyc.start_s == pytest.approx(starts[i], abs=1e-12)
        assert cyc.revolution_hz == pytest.approx(1.0 / (starts[i + 1] - starts[i]), rel=1e-12)
        assert cyc.n_revolutions == 1
    avg = cycle_from_record(x, FS, starts, samples_per_rev=n, average=True)
    assert avg.n_revolutions == starts.size - 1
    assert np.max(np.abs(avg.acceleration_m_s2 - truth)) < 2e-3
    # the same record cut at t = 0 (the wrong start) does not pass: 37 deg of order 1 alone
    wrong = cycle_from_record(x, FS, starts - starts[0] + 1e-9, samples_per_rev=n, revolution=0)
    assert np.max(np.abs(wrong.acceleration_m_s2 - truth)) > 50.0


def test_one_cycle_spectrum_reads_each_revolution_harmonic_exactly():
    # a cycle is one period, so its un-windowed DFT puts order k on bin k with its exact
    # amplitude, even though the record had 1509-1600 samples per revolution
    t, x, starts, _ = _drifting_record()
    cyc = cycle_from_record(x, FS, starts, samples_per_rev=1400, revolution=3)
    sp = cycle_amplitude_spectrum(cyc)
    assert sp.freqs_hz[17] == pytest.approx(17 * cyc.revolution_hz, rel=1e-12)
    for k, (amp, _) in ORDERS.items():
        # 1e-3 absolute: the interpolation error above, spread over 1400 bins
        assert sp.amplitude[k] == pytest.approx(amp, abs=1e-3), k
    others = np.delete(sp.amplitude, list(ORDERS))
    assert others.max() < 1e-3                         # no leakage into other harmonics
    f, a = spectral_peak(sp, (100.0, 200.0))           # order 17 = 17 x ~8.2 Hz ~ 140 Hz
    assert f == pytest.approx(17 * cyc.revolution_hz) and a == pytest.approx(3.2, abs=1e-3)


def _cycle_time(n=1500, f_rev=500 / 60):
    return np.arange(n) / (n * f_rev), n * f_rev


def test_oscillation_period_of_a_damped_sinusoid_after_a_shock():
    # damped sinusoid of 143.7 Hz (between harmonics 17 and 18 of 8.33 Hz), zeta 3 %, starting
    # at 41.3 ms, on a large low-harmonic "theoretical pattern" (harmonics 1-3, 300 m/s^2)
    # plus white noise (sigma 5 m/s^2). Zero crossings of a damped sinusoid are exactly
    # pi / w_d apart: the period is 1 / f_d, f_d = f sqrt(1 - zeta^2).
    t, fs = _cycle_time()
    f, zeta, t0, amp = 143.7, 0.03, 0.0413, 100.0
    w = 2 * np.pi * f
    on = t >= t0
    osc = np.where(on, amp * np.exp(-zeta * w * (t - t0)) * np.sin(w * np.sqrt(1 - zeta ** 2) * (t - t0)), 0.0)
    slow = 300 * np.sin(2 * np.pi * t * 500 / 60) + 80 * np.cos(3 * 2 * np.pi * t * 500 / 60)
    noise = np.random.default_rng(3).normal(0.0, 5.0, t.size)
    period = oscillation_period_s(osc + slow + noise, fs, window_s=(t0 + 1e-3, t0 + 25e-3))
    expected = 1.0 / (f * np.sqrt(1 - zeta ** 2))
    # 0.5 %: crossing jitter sigma / (2 pi f A e^-decay) ~ 0.1 ms over ~7 periods gives a
    # slope error ~ 0.1 %; 140 vs 143.7 Hz (2.6 %) would fail
    assert period == pytest.approx(expected, rel=5e-3)
    # without a window the pre-shock stretch (pure noise in the band) spoils the estimate
    assert abs(oscillation_period_s(osc + slow + noise, fs) / expected - 1) > 0.05


def _stepped_cycle(steps, seed=5):
    t, fs = _cycle_time()
    x = 280 * np.sin(2 * np.pi * t * 500 / 60 - 1.0)                 # smooth pattern
    w = 2 * np.pi * 141.0
    for t0, s in steps:
        on = t >= t0
        x = x + np.where(on, s, 0.0)
        # each impact also starts a 141 Hz oscillation of amplitude 0.8 S (decaying, zeta 3 %)
        x = x + np.where(on, 0.8 * s * np.exp(-0.03 * w * (t - t0)) * np.sin(w * (t - t0)), 0.0)
    x = x - np.mean(x)
    return t, fs, x + np.random.default_rng(seed).normal(0.0, 3.0, t.size)


@pytest.mark.parametrize("method", ["burst", "jerk"])
def test_shock_instants_of_steps_at_known_times(method):
    # steps of +120 and -150 m/s^2 at 43.3 and 87.6 ms (off-centre in their windows, off the
    # sample grid), each followed by a 141 Hz oscillation, on a 280 m/s^2 pattern + noise
    steps = [(0.04330, 120.0), (0.08762, -150.0)]
    t, fs, x = _stepped_cycle(steps)
    wins = shock_search_windows_s(500.0)
    assert wins[0][0] < steps[0][0] < wins[0][1] and wins[1][0] < steps[1][0] < wins[1][1]
    got = shock_instants_s(x, fs, wins, method=method)
    # 0.15 ms = 1.9 samples at 12.5 kHz: both detectors are zero phase, the step response is
    # symmetric about the step; the noise moves the peak by a fraction of a sample
    assert got == pytest.approx([s for s, _ in steps], abs=1.5e-4)


def test_shock_search_and_reversal_windows_at_500_rpm():
    # the reconstructed cam law reverses the acceleration at 120 and 270 deg = 40 and 90 ms
    wins = shock_search_windows_s(500.0)
    assert [0.5 * (a + b) for a, b in wins] == pytest.approx([0.040, 0.090], abs=1e-12)
    post = post_reversal_windows_s(500.0)
    assert post == [pytest.approx((0.040, 0.060)), pytest.approx((0.090, 0.110))]
    with pytest.raises(MachdynInputError, match="rpm"):
        shock_search_windows_s(-1.0)


def test_contact_side_changes_from_a_gap_state():
    # state -1 (closed on one flank) -> 0 (open, traversing the backlash) -> +1 at 41.0 ms;
    # +1 -> 0 -> +1 (a bounce on the same flank) is NOT a side change; +1 -> -1 at 92.0 ms
    t = np.arange(0, 0.12, 1e-4)
    s = np.full(t.size, -1.0)
    s[(t >= 0.0398) & (t < 0.0410)] = 0.0
    s[t >= 0.0410] = 1.0
    s[(t >= 0.060) & (t < 0.062)] = 0.0
    s[(t >= 0.0905) & (t < 0.0920)] = 1.0 / 3.0               # a block-averaged partial state
    s[t >= 0.0920] = -1.0
    res = SimpleNamespace(time_s=t, state=lambda element: s)
    got = contact_side_changes_s(res)
    assert got == pytest.approx([0.0410, 0.0920], abs=1e-9)
    assert contact_side_changes_s(res, cycle_start_s=0.05) == pytest.approx([0.0420], abs=1e-9)


def test_oscillation_amplitude_is_the_rms_of_a_sine_in_the_band():
    # a 150 Hz sine of amplitude 40 (harmonic 18: periodic in the cycle; each 20 ms window
    # holds exactly 3 periods) plus a 25 Hz one of 300 (harmonic 3, below the band's lo/2 =
    # 50 Hz: gain 0) -> RMS 40 / sqrt(2). The
    # same sine at 91.7 Hz (harmonic 11, below the band's flat part: gain
    # 0.5 - 0.5 cos(pi 41.7/50) = 0.933), read over the whole cycle, must read lower: the
    # band really limits.
    t, fs = _cycle_time()
    x = 40 * np.sin(2 * np.pi * 150.0 * t + 0.3) + 300 * np.sin(2 * np.pi * 25.0 * t)
    rms = oscillation_amplitude(x, fs, [(0.03, 0.05), (0.07, 0.09)])
    # 5e-3: each window holds 251 samples = 3 periods + 1 sample (edges inclusive), which
    # moves the mean square by up to 1/251
    assert rms == pytest.approx(40 / np.sqrt(2), rel=5e-3)
    f11 = 11 * 500 / 60
    low = oscillation_amplitude(40 * np.sin(2 * np.pi * f11 * t), fs, [(0.0, 0.12)])
    gain = 0.5 - 0.5 * np.cos(np.pi * (f11 - 50.0) / 50.0)
    assert gain == pytest.approx(0.933, abs=1e-3)
    assert low == pytest.approx(gain * 40 / np.sqrt(2), rel=1e-6)


def test_theoretical_pattern_equals_finite_differences_of_the_rigid_kinematics():
    # independent route: y3 = Y(x0(t)) with Y the integral of the tabulated T, differentiated
    # twice numerically. Central differences at 12.5 kHz are exact to ~h^2 y''''/12 << 0.05
    # m/s^2 except where a step straddles a node of the piecewise-linear T (dT/dx2 jumps
    # there, so T' x0'^2 jumps by up to ~1 m/s^2): median < 0.05, max < 2 m/s^2 of 378
    from machdyn.kinematics import dalpiaz1992_cam_input
    from machdyn.models import load_model
    from machdyn.paths import resolve
    model = load_model(resolve("params/models/dalpiaz1992_3dof.yaml"))
    th = theoretical_member_cycle(model, speed_rpm=500.0)
    c = next(c for c in model.couplings if c.id == "y2")
    xs = np.linspace(0.0, 0.08, 8001)
    T = np.interp(xs, c.ratio_x, c.ratio)
    Y = np.concatenate([[0.0], np.cumsum(0.5 * (T[1:] + T[:-1]) * np.diff(xs))])
    h = th.time_s[1] - th.time_s[0]
    tt = np.concatenate([th.time_s - h, th.time_s, th.time_s + h])
    y = np.interp(dalpiaz1992_cam_input(tt, speed_rpm=500.0)[0], xs, Y).reshape(3, -1)
    fd = (y[0] - 2 * y[1] + y[2]) / h ** 2
    err = np.abs(th.acceleration_m_s2 - fd)
    assert np.median(err) < 0.05 and err.max() < 2.0
    # peak: 4-5-6-7 cam law x0'' = Ca h (om/beta)^2 = 7.5132 x 0.08 / 0.04^2 = 375.7 m/s^2,
    # times T (1.00-1.016) plus T' x0'^2 -> +378.4 / -378.8 m/s^2 (docs); 1 m/s^2: the
    # 12.5 kHz grid samples the flat peak to << 0.1 m/s^2
    assert np.max(th.acceleration_m_s2) == pytest.approx(378.4, abs=1.0)
    assert np.min(th.acceleration_m_s2) == pytest.approx(-378.8, abs=1.0)
    assert isinstance(th, MemberCycle) and th.fs_hz == pytest.approx(1500 * 500 / 60)


def test_bad_inputs_name_the_field():
    with pytest.raises(MachdynInputError) as exc:
        cycle_from_record(np.zeros(1000), FS, [0.0, 0.05], samples_per_rev=601)
    assert exc.value.field == "samples_per_rev"
    with pytest.raises(MachdynInputError) as exc:
        cycle_from_record(np.zeros(4000), 1000.0, [0.0, 1.0, 2.0], samples_per_rev=100, revolution=5)
    assert exc.value.field == "revolution"
    with pytest.raises(MachdynInputError) as exc:
        shock_instants_s(np.zeros(100), 1000.0, [(0.2, 0.3)])
    assert exc.value.field == "search_windows_s"


@pytest.mark.parametrize("condition", ["sound", "increased"])
def test_model_cycle_of_figs_5_6_is_settled(condition):
    # The model pattern (a) of Figs 5-8 is the last of MODEL_REVOLUTIONS revolutions
    # simulated from rest (response_patterns). Criterion (stated with MODEL_REVOLUTIONS):
    # that cycle differs from the NEXT one by < 0.5 % (RMS of the difference / RMS of the
    # cycle) and its post-reversal 100-200 Hz oscillation RMS (the Figs 5-6 metric) by < 1 %.
    # Measured at seed 0, 500 rpm: 0.13 % / 0.14 % and 0.3 % / 0.1 % (sound / increased), so
    # the bounds leave ~4x margin; the model's g2 = 60 um rod rattle keeps a non-periodic
    # 0.1-0.6 % floor, so a much tighter bound would test chaos, not settling. The test can
    # fail: the FIRST revolution from rest differs from the second by 1.6 % / 5.0 %
    # (asserted below as > 1 %), i.e. a pattern taken too early is caught.
    from machdyn.models import simulate
    from machdyn.studies import MODEL_REVOLUTIONS, model_member_cycle, paper_model
    rpm, fs = 500.0, 12800.0            # response_patterns' output rate at 500 rpm
    model = paper_model(condition, speed_rpm=rpm, seed=0)
    n = MODEL_REVOLUTIONS + 1
    sim = simulate(model, n * 60.0 / rpm + 2.0 / fs, output_rate_hz=fs)
    cycles = [model_member_cycle(sim, speed_rpm=rpm, revolution=k) for k in range(n)]
    theo = theoretical_member_cycle(model, speed_rpm=rpm)
    windows = post_reversal_windows_s(rpm)

    def change(a, b):
        x, y = a.acceleration_m_s2, b.acceleration_m_s2
        return np.sqrt(np.mean((y - x) ** 2)) / np.sqrt(np.mean(x ** 2))

    def osc(c):
        return oscillation_amplitude(c.acceleration_m_s2 - theo.acceleration_m_s2, c.fs_hz,
                                     windows)

    used, nxt = cycles[MODEL_REVOLUTIONS - 1], cycles[MODEL_REVOLUTIONS]
    assert change(used, nxt) < 0.005
    assert abs(osc(nxt) / osc(used) - 1) < 0.01
    assert change(cycles[0], cycles[1]) > 0.01
