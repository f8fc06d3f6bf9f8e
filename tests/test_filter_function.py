"""Filter-function recovery (Dalpiaz & Maggiore 1992, Sec. 4.1) against exact transfer paths.

Transfer path H_cm: exact receptances of a 2-dof chain (m = 1 kg, k = (2 pi 38 f_rev)^2 =
3.96e6 N/m, C = 1e-5 K), modes at 195.7 and 512.4 Hz (the paper's case resonance is ~140 Hz;
the numbers only need to be inside the harmonic band). The driving-point receptance H_11 has an
anti-resonance (zero of |H| up to damping) at sqrt(k/m)/2pi = 38 f_rev = 316.7 Hz, i.e. exactly
on revolution harmonic 38, used for the regularisation tests.
Cam speed 500 rpm (paper): f_rev = 8.333 Hz; 720 samples per revolution -> fs = 6000 Hz.
"""
import numpy as np
import pytest

from machdyn.errors import MachdynInputError
from machdyn.signal._filter_function import (cycle_from_spectrum, cycle_spectrum, filter_function,
                                             interpolate_frf, recover_cycle_spectrum,
                                             recover_output_cycle)
from machdyn.signal._frf import receptance

F_REV = 500.0 / 60.0
N_REV = 720
K_ZERO_HARMONIC = 38
K = (2 * np.pi * K_ZERO_HARMONIC * F_REV) ** 2
M = np.eye(2)
KM = np.array([[2 * K, -K], [-K, K]])
CM = 1e-5 * KM


def h_transfer(f):
    return 1e6 * receptance(M, CM, KM, f)[:, 1, 0]      # no zeros


def h_driving(f):
    return 1e6 * receptance(M, CM, KM, f)[:, 0, 0]      # anti-resonance at 316.7 Hz = 38 f_rev


def _periodic_output(seed, n_harm=120):
    # random harmonic content on k = 1..n_harm (< N_REV/2), plus a DC offset
    rng = np.random.default_rng(seed)
    c = np.zeros(N_REV // 2 + 1, complex)
    c[0] = rng.standard_normal()
    c[1:n_harm + 1] = (rng.standard_normal(n_harm) + 1j * rng.standard_normal(n_harm)) / np.arange(1, n_harm + 1)
    return cycle_from_spectrum(c, N_REV), c


def _case_from_output(out_spec, h):
    k = np.arange(out_spec.size)
    return cycle_from_spectrum(h(k * F_REV) * out_spec, N_REV)


def test_round_trip_and_amplitude_convention():
    # one revolution, a cosine of amplitude 2.5 on harmonic 7 -> |c_7| = 1.25 (= A/2)
    t = np.arange(N_REV) / N_REV
    x = 2.5 * np.cos(2 * np.pi * 7 * t + 0.4) + 0.1 * np.sin(2 * np.pi * 31 * t)
    c = cycle_spectrum(x)
    assert abs(c[7]) == pytest.approx(1.25, rel=1e-12)
    assert np.angle(c[7]) == pytest.approx(0.4, abs=1e-12)
    np.testing.assert_allclose(cycle_from_spectrum(c, N_REV), x, atol=1e-13)


def test_exact_recovery_with_known_path():
    # F_c = H F_m built from the exact H at k f_rev; G interpolated on a grid that contains
    # every harmonic (step f_rev/8) -> recovery exact to rounding: the case cycle carries
    # rounding ~eps max|case|, amplified by 1/|H| of the weakest harmonic -> bound
    # 100 eps (max|H|/min|H| over the harmonics) max|out|.
    out, out_spec = _periodic_output(1)
    case = _case_from_output(out_spec, h_transfer)
    grid = (F_REV / 8) * np.arange(8 * (N_REV // 2) + 1)
    rec = recover_output_cycle(case, F_REV, grid, h_transfer(grid), copy_up_to_harmonic=None)
    hk = np.abs(h_transfer(F_REV * np.arange(121)))
    bound = 100 * np.finfo(float).eps * hk.max() / hk.min() * np.max(np.abs(out))
    assert np.max(np.abs(rec - out)) < bound
    assert bound < 1e-9 * np.max(np.abs(out))
    # and the case pattern is genuinely different from the output (the path is not trivial)
    assert np.max(np.abs(case / np.std(case) - out / np.std(out))) > 0.5


def test_interpolation_magnitude_phase_beats_real_imag_near_mode():
    # 1-dof FRF, zeta = 1 %, fn = 100 Hz (B = 2 Hz) on a coarse 0.5 Hz grid (B/4): at the grid
    # midpoints, magnitude/phase interpolation follows the Nyquist circle; real/imag runs along
    # the chord and underestimates |H| (measured here: 5.6 % vs 1.5 % worst case).
    fn, z = 100.0, 0.01
    h1 = lambda f: 1.0 / (1 - (f / fn) ** 2 + 2j * z * f / fn)
    grid = np.arange(80.0, 120.0 + 1e-9, 0.5)
    mid = grid[:-1] + 0.25
    exact = h1(mid)
    mp = interpolate_frf(grid, h1(grid), mid)
    ri = np.interp(mid, grid, h1(grid).real) + 1j * np.interp(mid, grid, h1(grid).imag)
    err_mp = np.max(np.abs(mp - exact) / np.abs(exact))
    err_ri = np.max(np.abs(ri - exact) / np.abs(exact))
    assert err_ri > 0.03
    assert err_mp < 0.5 * err_ri
    # exact at the nodes
    np.testing.assert_allclose(interpolate_frf(grid, h1(grid), grid[3:7]), h1(grid[3:7]), rtol=1e-14)


def test_regularisation_error_and_noise_gain_near_zero():
    grid = np.linspace(0.0, 3000.0, 30001)
    h = h_driving(grid)
    reg = 1e-3
    eps = reg * np.abs(h).max()
    g = filter_function(h, regularisation=reg)
    # documented: G H - 1 = -eps^2 / (|H|^2 + eps^2) exactly, |G| <= 1/(2 eps)
    np.testing.assert_allclose(g * h - 1, -eps ** 2 / (np.abs(h) ** 2 + eps ** 2), atol=1e-13)
    assert np.abs(g).max() <= 1 / (2 * eps) * (1 + 1e-12)
    # the anti-resonance really is deep enough for the bound to bite (min |H| < eps)
    assert np.abs(h).min() < eps
    # away from the zero (|H| > 10 eps) G = 1/H within (eps/|H|)^2 <= 1 %
    far = np.abs(h) > 10 * eps
    assert np.max(np.abs(g[far] * h[far] - 1)) <= 0.01

    # noise on the case signal: the recovered noise (case = noise only, recovery is linear) is
    # amplified by |G| <= 1/(2 eps) with regularisation, by 1/|H| without; harmonic 38 sits on
    # the anti-resonance where 1/|H| >> 1/(2 eps)
    noise = np.random.default_rng(5).standard_normal(N_REV)
    nspec = np.abs(cycle_spectrum(noise))
    k = np.arange(1, 121)
    gain_reg = np.abs(cycle_spectrum(recover_output_cycle(noise, F_REV, grid, h, regularisation=reg,
                                                          copy_up_to_harmonic=None)))[k] / nspec[k]
    gain_plain = np.abs(cycle_spectrum(recover_output_cycle(noise, F_REV, grid, h,
                                                            copy_up_to_harmonic=None)))[k] / nspec[k]
    # (0.1 Hz grid, harmonics between nodes: magnitude/phase interpolation error ~1e-4)
    np.testing.assert_allclose(gain_plain, 1 / np.abs(h_driving(k * F_REV)), rtol=1e-3)
    assert np.all(gain_reg <= 1 / (2 * eps) * (1 + 1e-9))
    i38 = K_ZERO_HARMONIC - 1
    assert gain_plain[i38] > 4 / (2 * eps) and gain_reg[i38] < 1 / (2 * eps)   # 199 vs 33.6
    # ... at the price of a bias on the signal there: G H = |H|^2/(|H|^2 + eps^2) = 0.10
    h38 = h_driving(np.array([K_ZERO_HARMONIC * F_REV]))
    g38 = interpolate_frf(grid, g, [K_ZERO_HARMONIC * F_REV])
    expected = abs(h38[0]) ** 2 / (abs(h38[0]) ** 2 + eps ** 2)
    assert abs(g38[0] * h38[0]) == pytest.approx(expected, rel=1e-3) and expected < 0.2


def test_coherence_weighting_is_wiener_optimal():
    # Monte Carlo at one frequency: F_c = H F_m + N, complex Gaussian F_m (S_mm = 1), N (S_nn).
    # MSE of gamma^2/H is S_mm (1 - gamma^2); of 1/H is S_nn/|H|^2. 40000 draws: the MSE
    # estimate of an exponential variable has relative std 1/sqrt(40000) = 0.5 % -> 3 %.
    rng = np.random.default_rng(11)
    n = 40000
    h = np.array([0.2 - 0.1j])
    s_nn = 0.05
    fm = (rng.standard_normal(n) + 1j * rng.standard_normal(n)) / np.sqrt(2)
    fc = h * fm + np.sqrt(s_nn / 2) * (rng.standard_normal(n) + 1j * rng.standard_normal(n))
    gamma2 = np.abs(h) ** 2 / (np.abs(h) ** 2 + s_nn)
    g_w = filter_function(h, coherence=gamma2)
    g_0 = filter_function(h)
    mse_w = np.mean(np.abs(g_w * fc - fm) ** 2)
    mse_0 = np.mean(np.abs(g_0 * fc - fm) ** 2)
    assert mse_w == pytest.approx(1 - gamma2[0], rel=0.03)
    assert mse_0 == pytest.approx(s_nn / np.abs(h[0]) ** 2, rel=0.03)
    assert mse_w < mse_0


def test_smoothing_fills_a_narrow_notch():
    # |H| = 1 except a 1-bin notch to exactly 0; smoothing over 5 bins -> finite G, |G| at the
    # notch = 5/4 (mean of 4 ones and one zero), and G = 1/H exactly 3+ bins away from it.
    f = np.arange(200.0)
    h = np.exp(1j * 0.01 * f ** 1.5)
    h[100] = 0.0
    with pytest.raises(MachdynInputError, match="exactly zero"):
        filter_function(h)
    g = filter_function(h, smoothing_bins=5)
    assert np.all(np.isfinite(g))
    assert abs(g[100]) == pytest.approx(1.25, rel=1e-12)
    away = np.abs(f - 100) >= 3
    away[:2] = away[-2:] = False                             # edges use fewer bins, still ones
    np.testing.assert_allclose(g[away], 1 / h[away], rtol=1e-12)


@pytest.mark.parametrize("n_copy", [0, 2, 4])
def test_low_harmonic_copy_replaces_exactly_0_to_n(n_copy):
    # reference spectrum deliberately different from the truth: bins 0..n (DC counts) must equal
    # the reference, bins > n the filtered case spectrum (here = truth, exact path).
    out, out_spec = _periodic_output(3)
    case = _case_from_output(out_spec, h_transfer)
    grid = (F_REV / 8) * np.arange(8 * (N_REV // 2) + 1)
    ref_cycle, ref_spec = _periodic_output(99)
    rec = recover_output_cycle(case, F_REV, grid, h_transfer(grid), reference_output_cycle=ref_cycle,
                               copy_up_to_harmonic=n_copy)
    rs = cycle_spectrum(rec)
    np.testing.assert_allclose(rs[:n_copy + 1], ref_spec[:n_copy + 1], atol=1e-13)
    # rounding amplified by max|H|/min|H| as in test_exact_recovery_with_known_path
    np.testing.assert_allclose(rs[n_copy + 1:], out_spec[n_copy + 1:], atol=1e-10)
    assert np.all(np.abs(ref_spec[:n_copy + 1] - out_spec[:n_copy + 1]) > 1e-3)
    # at the spectrum level too (paper default 4)
    spec = recover_cycle_spectrum(cycle_spectrum(case), F_REV, grid, filter_function(h_transfer(grid)),
                                  reference_spectrum=ref_spec)
    np.testing.assert_array_equal(spec[:5], ref_spec[:5])


def test_bad_inputs():
    grid = np.linspace(0, 100, 11)
    with pytest.raises(MachdynInputError) as e:
        interpolate_frf(grid, np.ones(11), [150.0])
    assert e.value.field == "target_hz" and "outside the FRF range" in str(e.value)
    with pytest.raises(MachdynInputError) as e:
        recover_cycle_spectrum(np.ones(5, complex), F_REV, grid, np.ones(11))
    assert e.value.field == "reference_spectrum"
    with pytest.raises(MachdynInputError) as e:
        filter_function(np.ones(4), smoothing_bins=4)
    assert e.value.field == "smoothing_bins"
    with pytest.raises(MachdynInputError) as e:
        filter_function(np.array([1.0, np.nan]))
    assert e.value.field == "h"
    with pytest.raises(MachdynInputError) as e:
        recover_output_cycle(np.ones(8), F_REV, grid, np.ones(11), reference_output_cycle=np.ones(9))
    assert e.value.field == "reference_output_cycle"
