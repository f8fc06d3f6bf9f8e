"""Desmodromic cam pairs and the asymmetric valve-lift law (machdyn.kinematics).

References: the closed form of the asymmetric harmonic law (derived in the test below from
its acceleration, independently of the segment integration of MotionLaw), central finite
differences, virtual work, and the reconstructed Rivola 2002 law of params/.
"""
import numpy as np
import pytest

from machdyn.errors import MachdynInputError
from machdyn.kinematics import (DesmodromicCamPair, PeriodicLift, asymmetric_cycloidal_law,
                                asymmetric_harmonic_law, mirrored_law, motion_law)
from machdyn.studies import load_rivola2002_lift_law, rivola2002_cam_pair

RPM = 2 * np.pi / 60


def _closed_form_amplitude(u1):
    # s'' = A sin(pi u/u1) on [0, u1], -A u1/b sin(pi (u-u1)/(2b)) on [u1, 1], b = 1 - u1;
    # integrating twice with s(0) = s'(0) = 0: s(u1) = A u1^2/pi, s'(u1) = 2 A u1/pi and
    # s(1) = A (u1^2/pi + 4 u1 b/pi^2) = 1
    b = 1 - u1
    return 1.0 / (u1 ** 2 / np.pi + 4 * u1 * b / np.pi ** 2)


@pytest.mark.parametrize("u1", [0.2, 0.3, 0.5, 0.7])
def test_asymmetric_law_matches_its_closed_form(u1):
    law = asymmetric_harmonic_law(u1)
    a = _closed_form_amplitude(u1)
    b = 1 - u1
    s, s1, s2, s3 = law.evaluate(np.array([0.0, u1 / 2, u1, 1.0]))
    np.testing.assert_allclose(s[[0, 3]], [0.0, 1.0], atol=1e-12)
    np.testing.assert_allclose(s1[[0, 3]], [0.0, 0.0], atol=1e-12)
    assert s2[0] == pytest.approx(0.0, abs=1e-12)
    assert s2[1] == pytest.approx(a, rel=1e-12)                 # positive peak at u1/2
    assert s1[2] == pytest.approx(2 * a * u1 / np.pi, rel=1e-12)  # peak velocity at u1
    assert s[2] == pytest.approx(a * u1 ** 2 / np.pi, rel=1e-12)
    assert s2[3] == pytest.approx(-a * u1 / b, rel=1e-12)       # negative extreme at the top
    assert s3[3] == pytest.approx(0.0, abs=1e-9 * a)            # ... reached with zero jerk
    # peak ratio negative/positive = u1/(1-u1)
    _, _, acc, _ = law.evaluate(np.linspace(0, 1, 20001))
    assert -acc.min() / acc.max() == pytest.approx(u1 / b, rel=1e-6)


def _closed_form_cycloidal_amplitude(u1):
    # s'' = A (1 - cos(2 pi u/u1))/2 on [0, u1], -A k (1 - cos(pi (u-u1)/b))/2 on [u1, 1],
    # k = u1/b: s'(u1) = A u1/2, s(u1) = A u1^2/4, s(1) = A (u1^2/4 + u1 b/4 + u1 b/pi^2)
    b = 1 - u1
    return 1.0 / (u1 ** 2 / 4 + u1 * b / 4 + u1 * b / np.pi ** 2)


@pytest.mark.parametrize("u1", [0.2, 0.3, 0.5, 0.7])
def test_asymmetric_cycloidal_law_matches_its_closed_form_and_is_jerk_continuous(u1):
    law = asymmetric_cycloidal_law(u1)
    a = _closed_form_cycloidal_amplitude(u1)
    b = 1 - u1
    s, s1, s2, s3 = law.evaluate(np.array([0.0, u1 / 2, u1, 1.0]))
    np.testing.assert_allclose(s[[0, 3]], [0.0, 1.0], atol=1e-12)
    np.testing.assert_allclose(s1[[0, 3]], 0.0, atol=1e-12)
    assert s2[1] == pytest.approx(a, rel=1e-12)
    assert s1[2] == pytest.approx(a * u1 / 2, rel=1e-12)
    assert s[2] == pytest.approx(a * u1 ** 2 / 4, rel=1e-12)
    assert s2[3] == pytest.approx(-a * u1 / b, rel=1e-12)
    # zero acceleration and jerk at the start and at u1, zero jerk at the top
    np.testing.assert_allclose([s2[0], s2[2], s3[0], s3[2], s3[3]], 0.0, atol=1e-9 * a)
    # jerk continuous: no step anywhere (the harmonic law has one at u1)
    u = np.linspace(0, 1, 100001)
    jerk = law.evaluate(u)[3]
    assert np.max(np.abs(np.diff(jerk))) < 1e-3 * np.max(np.abs(jerk))
    jerk_h = asymmetric_harmonic_law(u1).evaluate(u)[3]
    assert np.max(np.abs(np.diff(jerk_h))) > 0.1 * np.max(np.abs(jerk_h))


def test_asymmetric_law_rejects_bad_fraction():
    for bad in (0.0, 1.0, -0.1, float("nan"), "x"):
        with pytest.raises(MachdynInputError, match="positive_fraction"):
            asymmetric_harmonic_law(bad)


def test_mirrored_law_is_the_time_reversal():
    base = asymmetric_harmonic_law(0.3)
    m = mirrored_law(base)
    u = np.linspace(0, 1, 1001)
    s, s1, s2, s3 = m.evaluate(u)
    b0, b1, b2, b3 = base.evaluate(1 - u)
    np.testing.assert_allclose(s, 1 - b0, atol=1e-15)
    np.testing.assert_allclose(s1, b1, atol=1e-15)
    np.testing.assert_allclose(s2, -b2, atol=1e-15)
    np.testing.assert_allclose(s3, b3, atol=1e-15)
    # a symmetric law is its own mirror
    cyc = motion_law("cycloidal")
    np.testing.assert_allclose(mirrored_law(cyc).evaluate(u)[0], cyc.evaluate(u)[0], atol=1e-12)
    # and the asymmetric one is not (so the check above can fail)
    assert np.max(np.abs(s - base.evaluate(u)[0])) > 0.05


@pytest.fixture(scope="module")
def pair():
    return rivola2002_cam_pair()


def test_lift_is_periodic_over_one_revolution(pair):
    th = np.linspace(-3 * np.pi, 3 * np.pi, 5003)
    a = np.array(pair.positive.evaluate(th))
    b = np.array(pair.positive.evaluate(th + 2 * np.pi))
    np.testing.assert_allclose(a, b, atol=1e-15)
    # the dwell is at zero lift, the top at main_lift + ramp_height = 11.2 mm
    x = pair.positive.evaluate(np.radians(np.linspace(0, 360, 36001)))[0]
    assert x.min() == pytest.approx(0.0, abs=1e-15) and x.max() == pytest.approx(11.2e-3, rel=1e-12)
    np.testing.assert_allclose(pair.positive.evaluate(np.radians([0.0, 50.0, 359.0]))[0], 0.0,
                               atol=1e-15)


def test_transmission_ratio_and_slope_agree_with_finite_differences(pair):
    # independent method: central differences of x and tau over the whole revolution,
    # through the 0/360 wrap and all segment joins. h = 1e-5 rad: truncation of the first
    # difference h^2/6 x''' ~ 1e-10 x 1 m/rad^3; tau' has jerk steps at the joins where the
    # central difference errs by up to |jerk step| h / 4
    h = 1e-5
    th = np.linspace(-0.3, 2 * np.pi + 0.3, 40011)
    x_p, t_p, _ = pair.positive.evaluate(th + h)
    x_m, t_m, _ = pair.positive.evaluate(th - h)
    x, tau, dtau = pair.positive.evaluate(th)
    np.testing.assert_allclose((x_p - x_m) / (2 * h), tau, atol=1e-9)
    jerk_scale = 1.0                                   # m/rad^3: max |d3x/dtheta3| ~ 0.5
    np.testing.assert_allclose((t_p - t_m) / (2 * h), dtau, atol=jerk_scale * h)
    # the slope is continuous (the acceleration has no step): no jump over the joins
    joins = np.radians([113, 133, 203, 203 + 85.571, 308.571])
    _, _, lo = pair.positive.evaluate(joins - 1e-9)
    _, _, hi = pair.positive.evaluate(joins + 1e-9)
    np.testing.assert_allclose(lo, hi, atol=1e-6)


def test_kinematic_limits_at_6500_rpm(pair):
    law = load_rivola2002_lift_law()
    h = law["main_lift"]
    beta = law["rise_duration"]
    u1 = law["positive_fraction"]
    a = _closed_form_cycloidal_amplitude(u1)
    om = 6500 * RPM
    pk = pair.positive.peak_kinematics(6500)
    # main-rise peaks from the closed form (the ramps peak far lower)
    assert pk["velocity_max_m_s"] == pytest.approx(h * a * u1 / 2 / beta * om, rel=1e-6)
    assert pk["acceleration_max_m_s2"] == pytest.approx(h * a / beta ** 2 * om ** 2, rel=1e-6)
    assert pk["acceleration_min_m_s2"] == pytest.approx(-h * a * u1 / (1 - u1) / beta ** 2
                                                        * om ** 2, rel=1e-6)
    # racing-engine magnitudes: ~10 m/s and ~3600 g at 6500 camshaft rpm
    assert 8 < pk["velocity_max_m_s"] < 12
    assert 2.0e4 < pk["acceleration_max_m_s2"] < 4.0e4
    assert pair.theoretical_max_acceleration(6500) == pk["acceleration_max_m_s2"]
    # speed scaling: v ~ omega, a ~ omega^2
    pk2 = pair.positive.peak_kinematics(3250)
    assert pk2["velocity_max_m_s"] == pytest.approx(pk["velocity_max_m_s"] / 2, rel=1e-12)
    assert pk2["acceleration_max_m_s2"] == pytest.approx(pk["acceleration_max_m_s2"] / 4, rel=1e-12)
    # jerk continuous over the whole revolution (ramps and main law join with zero jerk)
    th = np.linspace(0, 2 * np.pi, 200001)
    d = 1e-7
    jerk = (pair.positive.evaluate(th + d)[2] - pair.positive.evaluate(th - d)[2]) / (2 * d)
    assert np.max(np.abs(np.diff(jerk))) < 2e-3 * np.max(np.abs(jerk))


def test_conjugacy_of_the_reconstructed_pair(pair):
    th = np.linspace(0, 2 * np.pi, 7201)
    np.testing.assert_allclose(pair.conjugacy_residual(th), 0.0, atol=0)
    # zero backlash, rigid links: both rockers on the adjuster (x4 = x6 = x2) keep both
    # contacts exactly closed at every angle
    x2 = pair.positive_cam(th)[0]
    g4, g6 = pair.contact_gaps(th, th, x2, x2)
    np.testing.assert_allclose(g4, 0.0, atol=0)
    np.testing.assert_allclose(g6, 0.0, atol=0)
    # at rest (dwell, x4 = x6 = 0) the gaps are the backlashes delta4, delta6
    g4, g6 = pair.contact_gaps(0.0, 0.0, 0.0, 0.0, delta4_m=0.15e-3, delta6_m=0.02e-3)
    assert g4 == pytest.approx(0.15e-3) and g6 == pytest.approx(0.02e-3)


def test_a_negative_cam_defined_on_its_own_must_be_conjugate(pair):
    segs = [s.__dict__ | {} for s in pair.positive.segments]
    same = PeriodicLift(segs, name="negative cam")
    DesmodromicCamPair(pair.positive, same)           # accepted: residual 0
    # a 0.5 deg phase error of the closing lobe is refused, naming the angle
    shifted = [dict(d, start_deg=d["start_deg"] + 0.5, end_deg=d["end_deg"] + 0.5) for d in segs]
    with pytest.raises(MachdynInputError, match="not conjugate") as e:
        DesmodromicCamPair(pair.positive, PeriodicLift(shifted))
    assert "deg" in str(e.value)
    # a designed play: conjugate() builds x3 = x2 + c; the check accepts it with c declared
    p = DesmodromicCamPair.conjugate(pair.positive, design_play_m=20e-6)
    th = np.linspace(0, 2 * np.pi, 361)
    np.testing.assert_allclose(p.negative_cam(th)[0] - p.positive_cam(th)[0], 20e-6, rtol=1e-9)
    with pytest.raises(MachdynInputError, match="not conjugate"):
        DesmodromicCamPair(pair.positive, p.negative)   # same cams, play not declared


def test_from_spec_and_input_errors():
    spec = {"positive": {"segments": [
        {"start_deg": 100, "end_deg": 170, "law": "asymmetric_harmonic", "stroke_m": 0.01,
         "positive_fraction": 0.3},
        {"start_deg": 170, "end_deg": 240, "law": "asymmetric_harmonic", "stroke_m": -0.01,
         "positive_fraction": 0.3, "mirrored": True}]}, "negative": "conjugate"}
    p = DesmodromicCamPair.from_spec(spec)
    assert p.positive.event_span_deg() == (100.0, 240.0)
    bad = {"positive": {"segments": [dict(spec["positive"]["segments"][0], stroke_m=0.02),
                                     spec["positive"]["segments"][1]]}}
    with pytest.raises(MachdynInputError, match="not periodic"):
        DesmodromicCamPair.from_spec(bad)
    with pytest.raises(MachdynInputError, match="positive_fraction goes with the asymmetric"):
        PeriodicLift([{"start_deg": 0, "end_deg": 90, "law": "cycloidal", "stroke_m": 1e-3,
                       "positive_fraction": 0.3},
                      {"start_deg": 90, "end_deg": 180, "law": "cycloidal", "stroke_m": -1e-3}])
    with pytest.raises(MachdynInputError, match="unknown lift law"):
        PeriodicLift([{"start_deg": 0, "end_deg": 90, "law": "harmonic", "stroke_m": 0.0}])


def test_reaction_torque_does_the_work_of_the_contact_force(pair):
    # virtual work: with a force F(theta) on the follower, the disc torque T = -F tau and
    # int T dtheta = -int F dx. Take F = k x (a spring load) over the rise: -int k x dx =
    # -k x_top^2 / 2 exactly
    k = 1e5
    th = np.radians(np.linspace(113, 203, 200001))
    x, tau, _ = pair.positive_cam(th)
    torque = pair.reaction_torque(k * x, tau)
    work = np.trapezoid(torque, th)
    assert work == pytest.approx(-k * x[-1] ** 2 / 2, rel=1e-8)
    # over a whole revolution a conservative (position-only) load does no net work
    th = np.linspace(0, 2 * np.pi, 400001)
    x, tau, _ = pair.positive_cam(th)
    assert abs(np.trapezoid(pair.reaction_torque(k * x, tau), th)) < 1e-9 * k * 11.2e-3 ** 2


def test_handover_angles(pair):
    ch = pair.positive.acceleration_sign_changes_deg()
    # ramps (113-133, 288.6-308.6) change sign at their middles and ends; the main law at
    # 133 + 0.3 x 70 = 154 (rise) and 203 + 0.5 x 85.571 = 245.8 deg (return, u1r = 0.5)
    end = 203 + 85.571
    np.testing.assert_allclose(ch, [123, 133, 154, 203 + 0.5 * 85.571, end, end + 10],
                               atol=0.01)


def test_return_duration_keeps_the_nose_acceleration_continuous():
    # the rise (u1, beta) ends at -A(u1) k(u1) h / beta^2, the mirrored return (u1r, beta_r)
    # starts at -A(u1r) k(u1r) h / beta_r^2: the lift-law file's return_duration must make
    # them equal (no acceleration step at the nose), with A from the closed form
    law = load_rivola2002_lift_law()
    u1, u1r = law["positive_fraction"], law["return_positive_fraction"]

    def nose(u, beta):
        return _closed_form_cycloidal_amplitude(u) * u / (1 - u) / beta ** 2

    assert nose(u1r, law["return_duration"]) == pytest.approx(
        nose(u1, law["rise_duration"]), rel=1e-4)
    assert u1r != u1                     # the return really is asymmetric (valve3)


def test_ratio_table_for_the_kernel_reproduces_the_lift(pair):
    # the kernel's own piecewise-linear table and its exact integral (read-only use of
    # machdyn.elements._tables): x(theta) = offset + int tau must follow the exact lift
    # within the tabulation error the table reports, close over one revolution, and the
    # error must shrink as h^2 when the grid is refined
    from machdyn.elements._tables import build_tables, table_integral, table_lookup
    errors = []
    for n in (720, 1440, 2880):
        th, tau, offset, max_err = pair.positive.ratio_table(n)
        off, ln, tx, ty, tz, mode = build_tables([(th, tau, 0)])
        probe = np.linspace(0.0, 2 * np.pi, 5001)
        x_tab = np.array([offset + table_integral(0, p, off, ln, tx, ty, tz, mode)
                          for p in probe])
        x_true = pair.positive.evaluate(probe)[0]
        err = np.max(np.abs(x_tab - x_true))
        assert err <= 1.05 * max_err + 1e-12            # the reported bound holds off-grid too
        errors.append(err)
        # periodic closure: zero net lift over the revolution
        assert abs(table_integral(0, 2 * np.pi, off, ln, tx, ty, tz, mode)) < 1e-15
        # the lookup returns tau and a slope close to dtau/dtheta
        t_mid = np.radians(150.0)
        tau_k, slope = table_lookup(0, t_mid, off, ln, tx, ty, mode)
        _, tau_e, dtau_e = pair.positive.evaluate(t_mid)
        assert tau_k == pytest.approx(tau_e, abs=2 * max_err + 1e-9)
        # the segment slope is the mean of dtau over the segment: off by <= h |d3x| / 2
        h = th[1] - th[0]
        assert slope == pytest.approx(dtau_e, abs=h * 1.0)
    assert errors[0] / errors[2] > 10                   # ~ h^2 (x16 for 4x finer)
    assert errors[-1] < 1e-6                            # 0.125 deg grid: < 1 um
    with pytest.raises(MachdynInputError, match="n_intervals"):
        pair.positive.ratio_table(4)


def test_ratio_table_closes_even_with_an_acceleration_step():
    # an asymmetric rise (ends at its negative acceleration extreme) followed by a
    # cycloidal return (starts at zero acceleration): dtau jumps at the top, so the plain
    # trapezoid of tau drifts per revolution by O(h^2 x jump); the table removes it
    from machdyn.elements._tables import build_tables, table_integral
    lift = PeriodicLift([
        {"start_deg": 90, "end_deg": 160, "law": "asymmetric_harmonic", "stroke_m": 0.01,
         "positive_fraction": 0.3},
        {"start_deg": 160, "end_deg": 250, "law": "cycloidal", "stroke_m": -0.01}])
    n = 360
    th = 2 * np.pi * np.arange(n + 1) / n
    tau_plain = lift.evaluate(th)[1]
    drift = np.sum(0.5 * (tau_plain[1:] + tau_plain[:-1])) * (th[1] - th[0])
    assert abs(drift) > 1e-9                            # the plain table would drift
    th, tau, offset, max_err = lift.ratio_table(n)
    off, ln, tx, ty, tz, mode = build_tables([(th, tau, 0)])
    assert abs(table_integral(0, 2 * np.pi, off, ln, tx, ty, tz, mode)) < 1e-15
    assert max_err < 1e-5
