"""Once-per-revolution tach of the virtual bench.

Reference: the exact once-per-rev times of an analytic cam angle with a +-5 % speed
fluctuation, found by root finding (brentq) - independent of the interpolation used by
the library. Edges are recovered with machdyn.signal.tach_edge_times (threshold +
linear interpolation), the same routine the TSA notebooks use on real tach channels.
"""
import numpy as np
import pytest
from scipy.optimize import brentq

from machdyn.bench import cam_angle_constant_speed, tach_signal, tach_times_from_angle
from machdyn.errors import MachdynInputError
from machdyn.signal import tach_edge_times

FS_SIM = 102400.0
FS_OUT = 12800.0
RPM = 487.0                      # 8.1167 rev/s: 1577.0 recorded samples per rev (not integer)
EPS = 0.05                       # speed fluctuation +-5 %
F_MOD = 1.37                     # Hz, not a multiple of the revolution frequency
POSITION_DEG = 37.0


def _angle(t):
    """theta(t) = w0 t + (eps w0 / W) sin(W t): speed w0 (1 + eps cos W t)."""
    w0 = 2 * np.pi * RPM / 60
    wm = 2 * np.pi * F_MOD
    return w0 * t + EPS * w0 / wm * np.sin(wm * t)


def _true_times(duration_s, position_deg=POSITION_DEG):
    pos = np.radians(position_deg)
    k0 = int(np.ceil((_angle(0.0) - pos) / (2 * np.pi)))
    k1 = int(np.floor((_angle(duration_s) - pos) / (2 * np.pi)))
    out = []
    for k in range(k0, k1 + 1):
        target = pos + 2 * np.pi * k
        out.append(brentq(lambda t: _angle(t) - target, 0.0, duration_s, xtol=1e-14))
    return np.array(out)


def test_speed_really_fluctuates_by_5_percent():
    # the input condition of the other tests: revolution periods vary by >= +-4.5 %
    periods = np.diff(_true_times(3.0))
    assert periods.max() / periods.min() > 1.09


def test_tach_times_from_angle_match_root_finding():
    # linear interpolation of the angle sampled at 102.4 kHz: error
    # <= max|theta''| dt^2 / (8 min theta') = 21.9 * 9.5e-11 / (8 * 48.4) = 5e-12 s;
    # tolerance 1e-9 s
    t = np.arange(int(3.0 * FS_SIM)) / FS_SIM
    got = tach_times_from_angle(_angle(t), t, position_deg=POSITION_DEG)
    ref = _true_times(t[-1])
    assert got.size == ref.size >= 24        # ~24.3 revolutions in 3 s
    np.testing.assert_allclose(got, ref, rtol=0, atol=1e-9)


@pytest.mark.parametrize("edge_width_deg, tol_samples", [
    (0.0, 0.5),    # ideal switch: crossing interpolated mid-way between the straddling
                   # samples -> error <= 1/2 sample (measured 0.498; brief asks < 1)
    (1.0, 0.05),   # proximity-probe edge (1 deg = 4.3 samples): 50 % point interpolated
])
def test_rising_edges_recovered_within_one_sample(edge_width_deg, tol_samples):
    # tach built from the angle on the simulation grid, sampled at the recording rate,
    # speed +-5 %; edges by threshold + linear interpolation (machdyn.signal)
    # Tolerances: rectangular pulse - the crossing interpolated between the last low and
    # the first high sample is within one recording sample of the truth (stated by the
    # brief); raised-cosine edge spanning ~4 samples - interpolating at its inflection
    # point leaves a third-order error, measured 0.01 sample, tolerance 0.05 sample.
    t_sim = np.arange(int(3.0 * FS_SIM)) / FS_SIM
    t_out = np.arange(int(3.0 * FS_OUT) - 1) / FS_OUT
    tach = tach_signal(t_out, _angle(t_sim), angle_time_s=t_sim, position_deg=POSITION_DEG,
                       pulse_width_deg=10.0, amplitude_v=5.0, edge_width_deg=edge_width_deg)
    assert tach.max() == pytest.approx(5.0) and tach.min() == 0.0
    edges = tach_edge_times(tach, FS_OUT, threshold=2.5)
    ref = _true_times(t_out[-1])
    assert edges.size == ref.size
    err_samples = np.abs(edges - ref) * FS_OUT
    assert err_samples.max() < tol_samples


def test_pulse_width_in_degrees():
    # constant 487 rpm: 10 deg last 10 / (487 * 6) s = 3.422 ms; measured from rising
    # to falling 50 % crossings (edges of the negated signal), within one recording
    # sample for the ideal pulse
    t = np.arange(int(2.0 * FS_OUT)) / FS_OUT
    tach = tach_signal(t, cam_angle_constant_speed(t, RPM), position_deg=5.0,
                       pulse_width_deg=10.0, amplitude_v=5.0)
    rise = tach_edge_times(tach, FS_OUT, threshold=2.5)
    fall = tach_edge_times(-tach, FS_OUT, threshold=-2.5)
    fall = fall[fall > rise[0]][: rise.size]
    width_s = 10.0 / (RPM * 6.0)
    np.testing.assert_allclose(fall - rise[: fall.size], width_s, atol=1.0 / FS_OUT)
    # rising edges at cam angle 5 deg: t_k = (5/360 + k) / (487/60)
    k = np.arange(rise.size)
    np.testing.assert_allclose(rise, (5.0 / 360.0 + k) * 60.0 / RPM, atol=1.0 / FS_OUT)


def test_bad_tach_input_raises():
    t = np.arange(100) / 1000.0
    with pytest.raises(MachdynInputError, match="not strictly increasing") as exc:
        tach_times_from_angle(-t, t)
    assert exc.value.field == "angle_rad"
    with pytest.raises(MachdynInputError, match="not < 180"):
        tach_signal(t, cam_angle_constant_speed(t, 500.0), pulse_width_deg=170.0,
                    edge_width_deg=20.0)
    with pytest.raises(MachdynInputError, match="outside the angle history"):
        tach_signal(t + 1.0, cam_angle_constant_speed(t, 500.0), angle_time_s=t)
