"""Cam motion laws and the cam-law assembly (machdyn.kinematics).

Reference values: textbook peak coefficients of the normalised laws (e.g. R. L. Norton,
Cam Design and Manufacturing Handbook, Table 3-2; H. A. Rothbart, Cam Design Handbook):
cycloidal Cv = 2, Ca = 2 pi, Cj = 4 pi^2; modified trapezoid Cv = 2, Ca = 4.888,
Cj = 61.43; modified sine Cv = 1.760, Ca = 5.528, Cj = 69.47; 3-4-5 polynomial
Cv = 1.875, Ca = 10/sqrt(3) = 5.7735, Cj = 60; 4-5-6-7 polynomial Cv = 35/16 = 2.1875,
Ca = 7.5132, Cj = 52.5 (the jerk 840u - 5040u^2 + 8400u^3 - 4200u^4 peaks at u = 1/2,
where it is -52.5; Cv at u = 1/2: 35/16). The piecewise laws compute their amplitude
from s(1) = 1, so matching Ca to 4 digits is a real check of the segment integration.
"""
import numpy as np
import pytest

from machdyn.errors import MachdynInputError
from machdyn.kinematics import (MOTION_LAW_NAMES, CamLaw, ProfileDeviation,
                                dalpiaz1992_cam_input, dalpiaz1992_cam_law, motion_law)

# (Cv, Ca, Cj) textbook values; tolerance 5e-4 relative: the textbook numbers are printed
# with 4 significant digits (4.888, 5.528), so the rounding is <= 1e-4 relative.
TEXTBOOK = {
    "cycloidal": (2.0, 2 * np.pi, 4 * np.pi ** 2),
    "modified_trapezoid": (2.0, 4.888, 61.43),
    "modified_sine": (1.760, 5.528, 69.47),
    "polynomial_345": (1.875, 10 / np.sqrt(3), 60.0),
    "polynomial_4567": (2.1875, 7.5132, 52.5),
}


@pytest.mark.parametrize("name", MOTION_LAW_NAMES)
def test_peak_coefficients_match_textbook(name):
    cv, ca, cj = motion_law(name).peak_coefficients()
    ref = TEXTBOOK[name]
    assert cv == pytest.approx(ref[0], rel=5e-4)
    assert ca == pytest.approx(ref[1], rel=5e-4)
    assert cj == pytest.approx(ref[2], rel=5e-4)


@pytest.mark.parametrize("name", MOTION_LAW_NAMES)
def test_boundary_values_and_symmetry(name):
    law = motion_law(name)
    s, s1, s2, _ = law.evaluate(np.array([0.0, 1.0]))
    # rise of unit height that starts and ends at rest with zero acceleration (all four
    # laws are "dwell-compatible"); 1e-12: round-off of the analytic expressions
    np.testing.assert_allclose(s, [0.0, 1.0], atol=1e-12)
    np.testing.assert_allclose(s1, [0.0, 0.0], atol=1e-12)
    np.testing.assert_allclose(s2, [0.0, 0.0], atol=1e-12)
    # every law is symmetric about the midpoint: s(u) + s(1 - u) = 1, and the
    # acceleration changes sign there (inertia-force reversal, paper 1's shocks)
    u = np.linspace(0.0, 1.0, 997)            # odd, not aligned with the segment joins
    su, *_ = law.evaluate(u)
    sr, *_ = law.evaluate(1.0 - u)
    np.testing.assert_allclose(su + sr, 1.0, atol=1e-12)
    _, _, a, _ = law.evaluate(np.array([0.5 - 1e-3, 0.5 + 1e-3]))
    assert a[0] < 0 < a[1] or a[0] > 0 > a[1]


@pytest.mark.parametrize("name", MOTION_LAW_NAMES)
def test_derivatives_agree_with_finite_differences(name):
    # independent method: central differences of the analytic s, s', s''.
    # h = 1e-5 -> truncation error ~ h^2 s'''' ~ 1e-10 x O(1e3) and round-off ~ 1e-16/h^2
    # for the 2nd difference; tolerance 1e-4 absolute on O(1..100) quantities.
    law = motion_law(name)
    u = np.linspace(0.013, 0.987, 311)
    h = 1e-5
    s_p, s1_p, s2_p, _ = law.evaluate(u + h)
    s_m, s1_m, s2_m, _ = law.evaluate(u - h)
    s, s1, s2, s3 = law.evaluate(u)
    np.testing.assert_allclose((s_p - s_m) / (2 * h), s1, atol=1e-6)
    np.testing.assert_allclose((s1_p - s1_m) / (2 * h), s2, atol=1e-5)
    np.testing.assert_allclose((s2_p - s2_m) / (2 * h), s3, atol=1e-3)


@pytest.mark.parametrize("name,joins", [("modified_sine", [0.125, 0.875]),
                                        ("modified_trapezoid", [0.125, 0.375, 0.625, 0.875])])
def test_continuity_at_segment_joins(name, joins):
    # s, s', s'' continuous across each join: the jump over +-1e-9 must be what the
    # slope gives (|jump| <= 2e-9 x max derivative ~ 2e-9 x 100), i.e. ~0, not a step
    law = motion_law(name)
    eps = 1e-9
    for uj in joins:
        left = law.evaluate(np.array([uj - eps]))
        right = law.evaluate(np.array([uj + eps]))
        for k in range(3):
            assert abs(right[k][0] - left[k][0]) < 1e-6, (uj, k)


def test_unknown_law_is_an_input_error():
    with pytest.raises(MachdynInputError) as exc:
        motion_law("harmonic_dwell")
    assert "unknown motion law 'harmonic_dwell'" in str(exc.value)
    assert "modified_sine" in str(exc.value)


SPEC = {"speed_rpm": 500.0, "segments": [
    {"start_deg": 60.0, "end_deg": 180.0, "law": "modified_sine", "stroke_m": 0.08},
    {"start_deg": 210.0, "end_deg": 330.0, "law": "cycloidal", "stroke_m": -0.08}]}


def test_cam_law_peaks_follow_Ca_h_omega2_over_beta2():
    law = CamLaw.from_spec(SPEC)
    assert law.period_s == pytest.approx(0.12, rel=1e-15)  # 500 rpm -> 120 ms
    t = np.linspace(0.0, 0.12, 120_001)
    x, v, a = law.sample(t)
    om = 500 * 2 * np.pi / 60
    beta = np.radians(120.0)
    # rise: modified sine, max a = 5.528 h (om/beta)^2 = 276.4 m/s^2; return: cycloidal
    # 2 pi h (om/beta)^2 = 314.2 m/s^2. Grid: 1 us steps -> peak sampled to < 1e-6 rel.
    rise = (t > 0.02) & (t < 0.06)
    ret = (t > 0.07) & (t < 0.11)
    assert np.max(np.abs(a[rise])) == pytest.approx(5.528 * 0.08 * (om / beta) ** 2, rel=2e-4)
    assert np.max(np.abs(a[ret])) == pytest.approx(2 * np.pi * 0.08 * (om / beta) ** 2,
                                                   rel=1e-6)
    # dwells: bottom before 20 ms and after 110 ms, top between 60 and 70 ms
    assert np.all(x[t < 0.02] == 0.0) and np.all(np.abs(x[t > 0.1100001]) < 1e-15)
    np.testing.assert_allclose(x[(t > 0.06) & (t < 0.07)], 0.08, atol=1e-15)
    assert x.max() == pytest.approx(0.08, abs=1e-15)


def test_cam_law_sample_is_consistent_with_finite_differences_at_arbitrary_times():
    law = CamLaw.from_spec(SPEC)
    rng = np.random.default_rng(3)
    t = rng.uniform(0.0, 0.36, 500)           # three revolutions, irregular instants
    h = 1e-7
    x, v, a = law.sample(t)
    xp, vp, _ = law.sample(t + h)
    xm, vm, _ = law.sample(t - h)
    # central differences: error ~ h^2 x jerk ~ 1e-14 x 1e5; round-off ~ 1e-17/1e-7
    np.testing.assert_allclose((xp - xm) / (2 * h), v, atol=1e-6)
    np.testing.assert_allclose((vp - vm) / (2 * h), a, atol=1e-3 * 300)
    # periodic: one revolution later, same state
    x2, v2, a2 = law.sample(t + 0.12)
    np.testing.assert_allclose(x2, x, atol=1e-12)
    np.testing.assert_allclose(a2, a, atol=1e-6)


def test_cam_law_speed_scaling():
    # same law at 260 rpm (lowest test speed of paper 1): accelerations scale with speed^2
    fast = CamLaw.from_spec(SPEC)
    slow = CamLaw.from_spec(dict(SPEC, speed_rpm=260.0))
    u = np.linspace(0.0, 1.0, 101)
    _, _, a_f = fast.sample(u * fast.period_s)
    _, _, a_s = slow.sample(u * slow.period_s)
    np.testing.assert_allclose(a_s, a_f * (260 / 500) ** 2, rtol=1e-12, atol=1e-12)


@pytest.mark.parametrize("segments,field,part", [
    ([{"start_deg": 60, "end_deg": 180, "law": "modified_sine", "stroke_m": 0.08}],
     "segments", "not periodic"),
    ([{"start_deg": 60, "end_deg": 200, "law": "modified_sine", "stroke_m": 0.08},
      {"start_deg": 190, "end_deg": 330, "law": "modified_sine", "stroke_m": -0.08}],
     "segments[1].start_deg", "overlaps"),
    ([{"start_deg": 300, "end_deg": 400, "law": "cycloidal", "stroke_m": 0.08},
      {"start_deg": 10, "end_deg": 100, "law": "cycloidal", "stroke_m": -0.08}],
     "segments[1]", "inside 0..360"),
    ([{"start_deg": 60, "end_deg": 180, "law": "sine", "stroke_m": 0.08},
      {"start_deg": 210, "end_deg": 330, "law": "cycloidal", "stroke_m": -0.08}],
     "segments[0].law", "unknown motion law 'sine'"),
    ([{"start_deg": 60, "end_deg": 180, "law": "cycloidal", "stroke": 0.08}],
     "segments[0].stroke", "unknown key"),
])
def test_bad_cam_specs_raise_input_errors(segments, field, part):
    with pytest.raises(MachdynInputError) as exc:
        CamLaw(segments, 500.0)
    assert exc.value.field == field
    assert part in str(exc.value)
    assert "Fix:" in str(exc.value)


def test_bad_speed_is_an_input_error():
    with pytest.raises(MachdynInputError) as exc:
        CamLaw.from_spec(dict(SPEC, speed_rpm=0.0))
    assert exc.value.field == "speed_rpm"


def test_profile_deviation_rms_band_periodicity_and_seed():
    dev = ProfileDeviation(2e-6, 0.25, seed=7, min_harmonic=60, max_harmonic=1200)
    # exact harmonics on one revolution: 8192 points resolve harmonics up to 4095
    n = 8192
    th = np.arange(n) * 2 * np.pi / n
    d, d1, d2 = dev.evaluate(th)
    # RMS over one revolution is exactly the requested one (Parseval, to round-off)
    assert np.sqrt(np.mean(d ** 2)) == pytest.approx(2e-6, rel=1e-10)
    spec = np.abs(np.fft.rfft(d)) ** 2
    k = np.arange(spec.size)
    out_of_band = spec[(k < 60) | (k > 1200)].sum() / spec.sum()
    assert out_of_band < 1e-20                  # nothing outside the band but round-off
    # Gaussian correlation 0.25 deg: harmonic variance ~ exp(-(n l)^2/2), so the expected
    # share of the power above harmonic 480 (4 kHz at 500 rpm) is
    # sum_{481..1200} w_n / sum_{60..1200} w_n = 0.0453. One random draw scatters (each
    # harmonic is chi2 with 2 dof; over 40 seeds the share has std 0.0044): accept +-30 %
    # (about 3 std), which a flat band (share 0.63) or a wrong l (0.5 deg: 0.0001) fails.
    ell = np.radians(0.25)
    nn = np.arange(60, 1201)
    w = np.exp(-(nn * ell) ** 2 / 2)
    expected = w[nn > 480].sum() / w.sum()
    assert expected == pytest.approx(0.0453, abs=5e-4)
    frac_hi = spec[481:1201].sum() / spec[60:1201].sum()
    assert frac_hi == pytest.approx(expected, rel=0.3)
    # periodic over a revolution, derivatives consistent with differences
    np.testing.assert_allclose(dev.evaluate(th + 2 * np.pi)[0], d, atol=1e-18)
    h = 1e-6
    dp = dev.evaluate(th[:50] + h)[0]
    dm = dev.evaluate(th[:50] - h)[0]
    np.testing.assert_allclose((dp - dm) / (2 * h), d1[:50], rtol=0,
                               atol=1e-6 * np.abs(d1).max())
    # same seed -> same deviation; other seed -> different
    np.testing.assert_array_equal(ProfileDeviation(2e-6, 0.25, seed=7).evaluate(th)[0], d)
    other = ProfileDeviation(2e-6, 0.25, seed=8).evaluate(th)[0]
    assert np.corrcoef(other, d)[0, 1] < 0.2


def test_dalpiaz_cam_law_timing_matches_the_paper():
    # Paper 1: 500 rpm, cycle 120 ms starting at the bottom dwell; inertia force reverses
    # (acceleration sign change inside a motion) at about 40 and 90 ms.
    law = dalpiaz1992_cam_law()
    t = np.arange(0, 120_000) * 1e-6 + 0.5e-6   # 1 us grid, off the segment joins
    x, v, a = law.sample(t)
    assert x[0] == 0.0 and v[0] == 0.0          # bottom dwell at t = 0
    moving = np.abs(v) > 1e-9
    idx = np.where(moving[:-1] & moving[1:] & (np.sign(a[:-1]) * np.sign(a[1:]) < 0))[0]
    reversal_ms = t[idx] * 1e3
    np.testing.assert_allclose(reversal_ms, [40.0, 90.0], atol=0.01)
    # output member accelerations of a few hundred m/s^2 (Figs 5-6 reach -400 m/s^2):
    # 4-5-6-7 polynomial, 80 mm over 120 deg (40 ms) at 500 rpm ->
    # Ca h / T^2 = 7.5132 x 0.08 / 0.04^2 = 375.66 m/s^2 (1 us grid: peak sampled to < 1e-6)
    assert np.max(np.abs(a)) == pytest.approx(375.66, rel=1e-3)
    # jerk-continuous: at the dwell ends (20, 60, 70, 110 ms) the acceleration leaves zero
    # quadratically (s'' = 420 u^2 + O(u^3)); at 0.1 ms from a dwell end
    # a ~ 420 h (t/T)^2 / T^2 = 420 x 0.08 x (0.1/40)^2 / 0.04^2 = 0.131 m/s^2 for
    # 4-5-6-7 (a modified sine gives 0.08 x 5.528 sin(4 pi 0.0025) / 0.04^2 = 8.7 m/s^2: a jerk step)
    for t_end_ms in (20.0, 60.0, 70.0, 110.0):
        near = np.abs(t * 1e3 - t_end_ms) < 0.1
        assert np.max(np.abs(a[near])) < 0.14


def test_dalpiaz_cam_input_is_the_function_law_form_and_adds_deviation():
    t = np.linspace(0.0, 0.12, 12_001) + 1.3e-6
    x, v, a = dalpiaz1992_cam_input(t)
    xn, vn, an = dalpiaz1992_cam_law().sample(t)
    np.testing.assert_array_equal(x, xn)
    xd, _, _ = dalpiaz1992_cam_input(t, deviation_rms_um=1.0, seed=4)
    # a 1 um RMS deviation on the cam surface is 0.85 um RMS on x0 (x0 = z0 i, Eq. (2));
    # sampled on 12001 points of one revolution the RMS matches to ~1 %
    assert np.sqrt(np.mean((xd - x) ** 2)) == pytest.approx(0.85e-6, rel=0.02)


def test_jerk_continuous_law_has_zero_jerk_at_the_dwells():
    # jerk of the 4-5-6-7 polynomial: s' = 140 u^3 (1 - u)^3 has triple roots at u = 0, 1, so
    # its second derivative (the jerk) is zero there (analytic),
    # while the modified sine starts with jerk 4 pi Ca = 69.47 (its Cj): the jerk step that
    # rings a follower mode at every dwell end (docs/reconstruction-dalpiaz1992.md)
    _, _, _, j = motion_law("polynomial_4567").evaluate(np.array([0.0, 1.0]))
    np.testing.assert_allclose(j, [0.0, 0.0], atol=1e-9)
    _, _, _, jm = motion_law("modified_sine").evaluate(np.array([0.0]))
    assert jm[0] == pytest.approx(69.47, rel=5e-4)


def test_fast_cam_input_equals_direct_harmonic_sum():
    # dalpiaz1992_cam_input tabulates the profile deviation on 2^18 points/rev and
    # interpolates linearly; reference: the direct sum over harmonics 60-1200 of
    # dalpiaz1992_cam_law(...).sample at 1500 random (off-grid) times over 3 revolutions at
    # 437 rpm. Relative interpolation error at the top harmonic <= (pi/218)^2/8 = 2.6e-5 of
    # its amplitude; tolerance 1e-4 of the deviation's max.
    t = np.sort(np.random.default_rng(5).uniform(0.0, 3 * 60 / 437, 1500))
    args = dict(speed_rpm=437.0, correlation_deg=0.25, seed=11)
    fast = dalpiaz1992_cam_input(t, deviation_rms_um=1.7, **args)
    direct = dalpiaz1992_cam_law(deviation_rms_m=1.7e-6, **args).sample(t)
    nominal = dalpiaz1992_cam_law(speed_rpm=437.0).sample(t)
    for f, d, n in zip(fast, direct, nominal):
        dev = d - n
        assert np.max(np.abs(dev)) > 0                       # the deviation is really there
        assert np.max(np.abs(f - d)) <= 1e-4 * np.max(np.abs(dev))
