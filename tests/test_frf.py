"""FRF estimators H1, H2, Hv against an exact 2-dof mass-spring-damper.

Reference system (exact, analytic): two 1 kg masses in a chain, k1 = k2 = 41341 N/m,
stiffness-proportional damping with zeta_1 = 5 % at mode 1 (f1 = 20.0 Hz, f2 = 52.4 Hz).
Transfer receptance H_21 (force on mass 1, displacement of mass 2) times a sensor gain that
makes the peak |H| = 1, so that equal noise PSDs on input and output are "equal noise" for Hv.

Simulation: unit-variance white force, response = IFFT(H(f_k) F_k) over the whole record
(circular convolution = exact steady-state response of the periodic extension; the FRF at every
DFT bin is the continuous-system FRF, no ZOH/FOH discretisation error). fs = 256 Hz, resonance at
20 Hz, far below Nyquist.

Resolution: half-power bandwidth B = 2 zeta f1 = 2.0 Hz; nperseg = 2048 gives df = 0.125 Hz =
B/16. Measured leakage bias of the noise-free |H1| at the peak with a Hann window:
-1.98 % at B/8, -0.44 % at B/16, -0.06 % at B/32 (scales as (df/B)^2, ~ -1.1 (df/B)^2).
n_d = 1000 averages (50 % overlap): random error of |H1| at the peak with gamma^2 = 0.9 is
sqrt(1-gamma^2)/(gamma sqrt(2 n_d)) = 0.79 % (Bendat & Piersol Eq. 9.90).
"""
import numpy as np
import pytest
from scipy import signal as sps

from machdyn.errors import MachdynInputError
from machdyn.signal._frf import (cross_spectra, frf_estimate, hv_from_spectra, merge_cross_spectra,
                                 periodic_response, receptance, segment_length_for_resolution)

FS = 256.0
NPERSEG = 2048
N_AVG = 1000
N = (N_AVG + 1) * NPERSEG // 2
K_SPRING = 41341.0
MASS = np.eye(2)
STIFF = np.array([[2 * K_SPRING, -K_SPRING], [-K_SPRING, K_SPRING]])
ZETA1 = 0.05
OMEGA1 = np.sqrt(K_SPRING * (3 - np.sqrt(5)) / 2)          # chain of equal masses/springs
DAMP = (2 * ZETA1 / OMEGA1) * STIFF                          # C = beta K, zeta_1 = beta w1 / 2
F1 = OMEGA1 / (2 * np.pi)
HALF_POWER_BW = 2 * ZETA1 * F1                               # Hz

_fine = np.linspace(0, FS / 2, 400001)
GAIN = 1.0 / np.abs(receptance(MASS, DAMP, STIFF, _fine)[:, 1, 0]).max()
F_PEAK = _fine[np.argmax(np.abs(receptance(MASS, DAMP, STIFF, _fine)[:, 1, 0]))]
NOISE_VAR = 0.1          # white noise variance (per channel); PSD = 2 * 0.1 / fs one-sided
S_FF = 2.0 / FS          # one-sided PSD of the unit-variance white force


def exact_frf(f):
    return GAIN * receptance(MASS, DAMP, STIFF, f)[:, 1, 0]


@pytest.fixture(scope="module")
def records():
    rng = np.random.default_rng(20240501)
    force = rng.standard_normal(N)
    resp = periodic_response(force, FS, exact_frf)
    noise_in = np.sqrt(NOISE_VAR) * rng.standard_normal(N)
    noise_out = np.sqrt(NOISE_VAR) * rng.standard_normal(N)
    return force, resp, noise_in, noise_out


def _peak_and_band(est):
    f = est.frequency_hz
    i = int(np.argmin(np.abs(f - F_PEAK)))
    band = np.abs(f - F_PEAK) <= HALF_POWER_BW / 2
    return i, band


def _rel_err(h, f_idx, he):
    return np.abs(h[f_idx]) / np.abs(he[f_idx]) - 1.0


def test_receptance_matches_closed_form_2dof():
    # Independent closed form of (K - w^2 M + i w C)^-1 for the 2x2 chain: H_21 = (k2 + i w c2)/det
    f = np.array([3.0, F1, 33.3, 90.0])
    w = 2 * np.pi * f
    k = K_SPRING
    c = DAMP[1, 1]
    a11 = 2 * k - w ** 2 + 2j * w * c
    a22 = k - w ** 2 + 1j * w * c
    a12 = -(k + 1j * w * c)
    h21 = -a12 / (a11 * a22 - a12 ** 2)
    np.testing.assert_allclose(receptance(MASS, DAMP, STIFF, f)[:, 1, 0], h21, rtol=1e-12)
    # mode 1 at 20.0 Hz (sqrt(0.382 k)/2pi), and the resolution is B/16
    assert F1 == pytest.approx(20.0, abs=0.01)
    assert HALF_POWER_BW / (FS / NPERSEG) == pytest.approx(16.0, rel=0.01)


def test_spectra_match_scipy_welch_and_csd(records):
    # Independent implementation: scipy.signal.welch / csd with the same window and overlap.
    force, resp, noise_in, _ = records
    f_in = force[:20000] + noise_in[:20000]
    x = resp[:20000]
    sp = cross_spectra(f_in, x, FS, nperseg=512, overlap=0.5)
    _, pff = sps.welch(f_in, FS, window="hann", nperseg=512, noverlap=256)
    _, pxx = sps.welch(x, FS, window="hann", nperseg=512, noverlap=256)
    _, pfx = sps.csd(f_in, x, FS, window="hann", nperseg=512, noverlap=256)
    np.testing.assert_allclose(sp.g_ff, pff, rtol=1e-10)
    np.testing.assert_allclose(sp.g_xx, pxx, rtol=1e-10, atol=1e-12 * pxx.max())
    np.testing.assert_allclose(sp.g_fx, pfx, rtol=1e-10, atol=1e-12 * np.abs(pfx).max())
    assert sp.n_averages == 1 + (20000 - 512) // 256


def test_noise_free_leakage_bias_below_half_percent(records):
    # df = B/16: measured Hann leakage bias of |H1| at the peak -0.44 % (module docstring);
    # bound 1 % leaves room for the seed. H2 ~ unbiased by leakage at the peak, Hv between.
    force, resp, _, _ = records
    est = frf_estimate(force, resp, FS, nperseg=NPERSEG)
    he = exact_frf(est.frequency_hz)
    i, _ = _peak_and_band(est)
    assert est.n_averages == N_AVG
    for h in (est.h1, est.h2, est.hv):
        assert abs(_rel_err(h, i, he)) < 0.01
    # a coarse resolution (df = B/4) must show the leakage bias clearly (> 4 %)
    coarse = frf_estimate(force, resp, FS, nperseg=512)
    hc = exact_frf(coarse.frequency_hz)
    ic, _ = _peak_and_band(coarse)
    assert _rel_err(coarse.h1, ic, hc) < -0.04


def test_h1_unbiased_output_noise_h2_biased_high(records):
    force, resp, _, noise_out = records
    est = frf_estimate(force, resp + noise_out, FS, nperseg=NPERSEG)
    he = exact_frf(est.frequency_hz)
    i, band = _peak_and_band(est)
    # H1: leakage <= 0.5 % + 3 sigma random (3 x 0.79 %) -> 3 %
    assert abs(_rel_err(est.h1, i, he)) < 0.03
    # H2 theory: E[H2] = H (1 + N_xx/S_xx); at the peak S_xx = |H|^2 S_ff = S_ff (|H| = 1),
    # N_xx = 2 * 0.1 / fs -> +10 %.  Same 3 % tolerance; the +10 % must be clearly seen.
    expected = 1 + (2 * NOISE_VAR / FS) / (np.abs(he[i]) ** 2 * S_FF)
    assert np.abs(est.h2[i]) / np.abs(he[i]) == pytest.approx(expected, abs=0.03)
    assert _rel_err(est.h2, i, he) > 0.06
    # band-averaged |H1| over the half-power band: random error /sqrt(16 bins): 1.5 % bound
    assert abs(np.mean(np.abs(est.h1[band]) / np.abs(he[band])) - 1) < 0.015


def test_coherence_output_noise_matches_snr(records):
    # Exact: gamma^2 = S_xx / (S_xx + N_xx). Random error of gamma^2 estimate
    # sigma = sqrt(2) gamma (1 - gamma^2) / sqrt(n_d) (Bendat & Piersol Eq. 9.73).
    # The formula holds where gamma^2 is neither ~0 nor ~1: test the normalised errors z over
    # the bins of 2..120 Hz with 0.1 < gamma^2 < 0.98: rms z ~ 1 -> accept [0.7, 1.4] (50 %
    # overlap makes averages slightly correlated, so sigma is slightly underestimated); over all
    # bins the mean error must be < 0.005 (estimator bias ~ 1/n_d = 0.001 where gamma^2 ~ 0).
    force, resp, _, noise_out = records
    est = frf_estimate(force, resp + noise_out, FS, nperseg=NPERSEG)
    he = exact_frf(est.frequency_hz)
    s_xx = np.abs(he) ** 2 * S_FF
    exact = s_xx / (s_xx + 2 * NOISE_VAR / FS)
    sel = (est.frequency_hz > 2) & (est.frequency_hz < 120)
    assert abs(np.mean(est.coherence[sel] - exact[sel])) < 0.005
    mid = sel & (exact > 0.1) & (exact < 0.98)
    g = np.sqrt(exact[mid])
    sigma = np.sqrt(2) * g * (1 - g ** 2) / np.sqrt(est.n_averages)
    z = (est.coherence[mid] - exact[mid]) / sigma
    assert mid.sum() > 100
    assert 0.7 < np.sqrt(np.mean(z ** 2)) < 1.4
    # the exact coherence spans the whole range here, so this is not a trivial check
    assert exact[sel].min() < 0.01 and exact[sel].max() > 0.9


def test_h2_unbiased_input_noise_h1_biased_low(records):
    force, resp, noise_in, _ = records
    est = frf_estimate(force + noise_in, resp, FS, nperseg=NPERSEG)
    he = exact_frf(est.frequency_hz)
    i, _ = _peak_and_band(est)
    assert abs(_rel_err(est.h2, i, he)) < 0.03
    # H1 theory: E[H1] = H / (1 + N_ff/S_ff) = H / 1.1 -> -9.1 % (+ leakage -0.44 %)
    assert np.abs(est.h1[i]) / np.abs(he[i]) == pytest.approx(1 / 1.1, abs=0.03)


def test_hv_best_with_noise_on_both(records):
    # equal noise PSD on both channels -> Hv unbiased (module docstring); H1 ~ -9 %, H2 ~ +10 %
    force, resp, noise_in, noise_out = records
    est = frf_estimate(force + noise_in, resp + noise_out, FS, nperseg=NPERSEG)
    he = exact_frf(est.frequency_hz)
    i, band = _peak_and_band(est)
    e1, e2, ev = (abs(_rel_err(h, i, he)) for h in (est.h1, est.h2, est.hv))
    assert ev < 0.03
    assert ev < e1 and ev < e2
    assert e1 > 0.06 and e2 > 0.06
    # same ranking on the half-power band average
    b = [abs(np.mean(np.abs(h[band]) / np.abs(he[band])) - 1) for h in (est.h1, est.h2, est.hv)]
    assert b[2] < 0.015 and b[2] < b[0] and b[2] < b[1]


def test_hv_with_known_unequal_noise_ratio(records):
    # N_xx = 4 N_ff: plain Hv is biased; Hs with noise_ratio = 4 is unbiased (3 % as above)
    force, resp, noise_in, noise_out = records
    est_plain = frf_estimate(force + noise_in, resp + 2 * noise_out, FS, nperseg=NPERSEG)
    est_s = frf_estimate(force + noise_in, resp + 2 * noise_out, FS, nperseg=NPERSEG, noise_ratio=4.0)
    he = exact_frf(est_s.frequency_hz)
    i, _ = _peak_and_band(est_s)
    assert abs(_rel_err(est_s.hv, i, he)) < 0.03
    assert abs(_rel_err(est_plain.hv, i, he)) > abs(_rel_err(est_s.hv, i, he))


def test_hv_limits_and_eigenvector_identity():
    rng = np.random.default_rng(3)
    gff = rng.uniform(0.5, 2, 50)
    gxx = rng.uniform(0.5, 2, 50)
    gfx = np.sqrt(gff * gxx) * rng.uniform(0.1, 0.99, 50) * np.exp(1j * rng.uniform(-3, 3, 50))
    hv = hv_from_spectra(gff, gxx, gfx)
    # principal eigenvector of [[Gff, Gxf], [Gfx, Gxx]] from numpy.linalg.eigh (independent)
    for j in range(50):
        s = np.array([[gff[j], np.conj(gfx[j])], [gfx[j], gxx[j]]])
        _, vec = np.linalg.eigh(s)
        u = vec[:, -1]
        assert hv[j] == pytest.approx(u[1] / u[0], rel=1e-10)
    # Hv always lies between H1 and H2 in magnitude (|H1| <= |Hv| <= |H2|)
    assert np.all(np.abs(gfx / gff) <= np.abs(hv) * (1 + 1e-12))
    assert np.all(np.abs(hv) <= np.abs(gxx / np.conj(gfx)) * (1 + 1e-12))
    # kappa -> inf gives H1, kappa -> 0 gives H2
    np.testing.assert_allclose(hv_from_spectra(gff, gxx, gfx, noise_ratio=1e10), gfx / gff, rtol=1e-6)
    np.testing.assert_allclose(hv_from_spectra(gff, gxx, gfx, noise_ratio=1e-10),
                               gxx / np.conj(gfx), rtol=1e-6)


def test_merge_seven_runs_equals_pooled_average(records):
    # Paper 1: 140 averages = 20 at each of 7 speeds. Here 7 runs of different length and
    # force level; pooled spectra must equal the segment-count-weighted mean of scipy.welch of
    # each run (independent), and n_averages must add up.
    force, resp, _, noise_out = records
    seg = NPERSEG // 2
    levels = [0.5, 0.8, 1.0, 1.3, 1.7, 2.0, 2.5]
    lengths = [(20 + 1) * seg + 37 * r for r in range(7)]         # not multiples of the step
    starts = np.cumsum([0] + lengths[:-1])
    ins = [lv * force[s:s + n] for lv, s, n in zip(levels, starts, lengths)]
    outs = [lv * resp[s:s + n] + noise_out[s:s + n] for lv, s, n in zip(levels, starts, lengths)]
    est = frf_estimate(ins, outs, FS, nperseg=NPERSEG)
    assert est.n_averages == 140
    ref = sum(20 * sps.welch(fi, FS, nperseg=NPERSEG, noverlap=seg)[1] for fi in ins) / 140
    np.testing.assert_allclose(est.spectra.g_ff, ref, rtol=1e-10)
    # H1 at the peak: 140 averages, gamma^2 ~ 0.95 -> random 1.5 %; 3 sigma + leakage -> 5 %
    he = exact_frf(est.frequency_hz)
    i, _ = _peak_and_band(est)
    assert abs(_rel_err(est.h1, i, he)) < 0.05
    # mixing runs with different nperseg is refused
    a = cross_spectra(ins[0], outs[0], FS, nperseg=1024)
    b = cross_spectra(ins[1], outs[1], FS, nperseg=2048)
    with pytest.raises(MachdynInputError, match="nperseg"):
        merge_cross_spectra([a, b])


def test_segment_length_for_resolution():
    # fs/df = 256/0.125 = 2048 exactly; a hair finer needs the next power of two
    assert segment_length_for_resolution(FS, 0.125) == 2048
    assert segment_length_for_resolution(FS, 0.124) == 4096
    assert segment_length_for_resolution(1000.0, 0.3) == 4096       # 1000/0.3 = 3333 -> 4096


def test_bad_inputs_raise_with_field_and_fix():
    x = np.zeros(4096)
    with pytest.raises(MachdynInputError) as e:
        frf_estimate(x, np.zeros(4000), FS, nperseg=1024)
    assert e.value.field == "outputs" and "4096" in str(e.value) and e.value.fix
    bad = x.copy()
    bad[7] = np.nan
    with pytest.raises(MachdynInputError, match="NaN") as e:
        frf_estimate(bad, x, FS, nperseg=1024)
    assert e.value.field == "inputs"
    with pytest.raises(MachdynInputError, match="shorter than nperseg"):
        frf_estimate(x[:100], x[:100], FS, nperseg=1024)
    with pytest.raises(MachdynInputError) as e:
        frf_estimate(x, x, -1.0, nperseg=1024)
    assert e.value.field == "fs"
    with pytest.raises(MachdynInputError) as e:
        frf_estimate([x], x, FS, nperseg=1024)
    assert "lists" in str(e.value)
