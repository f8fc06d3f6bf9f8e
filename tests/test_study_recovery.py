"""FRF estimate and output-member recovery of Dalpiaz & Maggiore 1992 (Sec. 4.1) on a linear path.

Reference system: an exactly linear, time-invariant "member -> case" path with three modes at
the bench's case frequencies (158 Hz / 3.5 %, 196 Hz / 4 %, 730 Hz / 3 %)::

    H(f) = 0.5 + sum_r a_r w_r^2 / (w_r^2 - w^2 + 2 i zeta_r w_r w),   a = (0.9, 0.5, -0.4)

(no zero: min|H|/max|H| = 0.029 over 0-1600 Hz, at 430 Hz). The member signal is periodic in
the cam angle (random harmonic content up to 1500 Hz, amplitudes ~ 1/(1 + k/20)), the case
signal is its exact steady-state response, harmonic by harmonic (no discretisation error). A
synthetic "bench" returns both with a once-per-revolution tach (machdyn.bench.tach_signal, edge
6 deg so the linear edge interpolation of tach_edge_times is accurate at the low test rate
fs = 3200 Hz). The FRF tests use nperseg = 2048 at 3200 Hz: the same df = 1.5625 Hz and segment
duration (0.64 s) as the bench default (8192 at 12.8 kHz), at a quarter of the cost.
"""
from types import SimpleNamespace

import numpy as np
import pytest

from machdyn.bench import tach_signal
from machdyn.diagnose import nrmse
from machdyn.errors import MachdynInputError
from machdyn.io import Recording
from machdyn.signal import cycle_from_spectrum, cycle_spectrum
from machdyn.studies.dalpiaz1992._recovery import (CycleMeasurement, band_rms,
                                                   estimate_member_to_case_frf, frf_from_records,
                                                   measure_cycle, mean_in_band,
                                                   record_length_for_averages,
                                                   recover_member_cycle)

FS = 3200.0
NPERSEG = 2048                       # df = 1.5625 Hz, as the bench default
F_MAX = 1500.0                       # member content up to here (< FS/2)
MODES = [(158.0, 0.035, 0.9), (196.0, 0.04, 0.5), (730.0, 0.03, -0.4)]
F_REV_500 = 500.0 / 60.0


def h_path(f):
    f = np.asarray(f, dtype=float)
    w = 2 * np.pi * f
    h = np.full(f.shape, 0.5 + 0j)
    for fr, z, a in MODES:
        wr = 2 * np.pi * fr
        h = h + a * wr ** 2 / (wr ** 2 - w ** 2 + 2j * z * wr * w)
    return h


def member_coefficients(f_rev, seed=1234):
    n_harm = int(F_MAX / f_rev)
    rng = np.random.default_rng(seed)
    k = np.arange(n_harm + 1)
    c = (rng.standard_normal(n_harm + 1) + 1j * rng.standard_normal(n_harm + 1)) / (1 + k / 20.0)
    c[0] = 0.3
    return c


def periodic(t, f_rev, c):
    """sum_k c_k exp(2 pi i k f_rev t) + c.c. (cycle_spectrum convention), chunked."""
    out = np.empty(t.size)
    k = np.arange(1, c.size)
    for i in range(0, t.size, 8192):
        e = np.exp(2j * np.pi * f_rev * np.outer(t[i:i + 8192], k))
        out[i:i + 8192] = c[0].real + 2 * np.real(e @ c[1:])
    return out


def linear_bench(noise_rms=0.0, angle0_rad=0.3):
    """A 'bench' with an exactly linear member -> case path (see module docstring)."""
    def bench(condition, *, speed_rpm, n_revolutions, seed):
        f_rev = speed_rpm / 60.0
        n = int(n_revolutions / f_rev * FS)
        t = np.arange(n) / FS
        t_cam = t + angle0_rad / (2 * np.pi * f_rev)      # time since cam angle 0
        c = member_coefficients(f_rev)
        member = periodic(t_cam, f_rev, c)
        case = periodic(t_cam, f_rev, c * h_path(f_rev * np.arange(c.size)))
        rng = np.random.default_rng([seed, int(speed_rpm)])
        member = member + noise_rms * rng.standard_normal(n)
        case = case + noise_rms * rng.standard_normal(n)
        tach = tach_signal(t, angle0_rad + 2 * np.pi * f_rev * t, edge_width_deg=6.0)
        rec = Recording.from_arrays(
            FS, {"member_acc": member, "case_acc": case, "tach": tach},
            quantities={"member_acc": "acceleration", "case_acc": "acceleration",
                        "tach": "voltage"},
            units={"member_acc": "m/s^2", "case_acc": "m/s^2", "tach": "V"},
            roles={"tach": "tach"}, tach_channel="tach", synthetic=True,
            source="synthetic linear test path (tests/test_study_recovery.py)")
        return SimpleNamespace(recording=rec, coefficients=c, params_files=[])
    return bench


@pytest.fixture(scope="module")
def frf_noise_free():
    # the paper's protocol: 7 speeds 260-500 rpm, 20 averages each
    return estimate_member_to_case_frf(seed=0, bench=linear_bench(), nperseg=NPERSEG,
                                       max_frequency_hz=F_MAX)


def test_frf_estimate_counts_and_reproduces_linear_path(frf_noise_free):
    frf = frf_noise_free
    assert frf.n_averages == 140 and frf.resolution_hz == 1.5625
    f = frf.frequency_hz
    band = (f >= 30) & (f <= 1000)
    rel = np.abs(frf.hv[band] / h_path(f[band]) - 1)
    # Leakage is the only error without noise: each bin is the power-weighted mean of H over
    # the lines inside the Hann main lobe (+-2 df). At the sharpest peak (158 Hz, B = 2 zeta f
    # = 11.06 Hz) the Hann bias for broadband input is -1.1 (df/B)^2 = -2.2 %
    # (machdyn.signal._frf docstring); line excitation at 7 speeds measured -1.6 %. Allow
    # [-2 x 2.2 %, +0.5 %]: a resolution twice as coarse (-8.8 %) fails.
    b = 2 * 0.035 * 158.0
    fine = np.linspace(150, 166, 16001)
    peak_bias = (np.abs(frf.hv[(f > 150) & (f < 166)]).max() / np.abs(h_path(fine)).max() - 1)
    assert -2 * 1.1 * (frf.resolution_hz / b) ** 2 < peak_bias < 0.005
    # Away from the peaks the curvature of H is smaller: measured median 0.25 %, 95th
    # percentile 3.3 % (the worst bins sit on the steep phase slopes beside the modes).
    assert np.median(rel) < 0.01
    assert np.percentile(rel, 95) < 0.05
    # a linear noise-free path is coherent wherever the lines of the 7 speeds fill the bins
    # (measured min 0.94 in 30-1000 Hz); < 0.9 would mean the speeds do not fill the grid
    assert frf.coherence[band].min() > 0.9


def test_exact_recovery_of_bare_cycle_with_exact_frf():
    # F_c = H F_m on every harmonic, G = 1/H exactly (no regularisation) on a grid containing
    # every harmonic: recovery is exact to rounding. Bound as tests/test_filter_function.py:
    # rounding ~ eps max|case| amplified by 1/min|H| -> 100 eps (max|H|/min|H|) max|member|.
    n = 384
    c = np.zeros(n // 2 + 1, complex)
    cm = member_coefficients(F_REV_500)
    c[:cm.size] = cm
    member = cycle_from_spectrum(c, n)
    case = cycle_from_spectrum(c * h_path(F_REV_500 * np.arange(c.size)), n)
    grid = (F_REV_500 / 8) * np.arange(8 * (n // 2) + 1)
    rec = recover_member_cycle(case, (grid, h_path(grid)), reference_spectrum=None,
                               copy_up_to_harmonic=None, regularisation=0.0,
                               revolution_frequency_hz=F_REV_500)
    hk = np.abs(h_path(F_REV_500 * np.arange(c.size)))
    bound = 100 * np.finfo(float).eps * hk.max() / hk.min() * np.abs(member).max()
    assert np.abs(rec.cycle - member).max() < bound < 1e-9 * np.abs(member).max()
    assert nrmse(member, case) > 0.5          # the path is not trivial


def test_exact_recovery_through_tach_and_tsa():
    # A run of 10 revolutions at 500 rpm, case and member TSA'd with the same tach edges, G = 1/H
    # exact: the recovered cycle equals the member TSA up to the TSA's band-limited interpolation
    # of the case record (measured NRMSE 4e-6; a wrong harmonic-to-frequency map gives O(1)).
    run = linear_bench()("sound", speed_rpm=500.0, n_revolutions=10, seed=0)
    grid = np.linspace(0, FS / 2, 12289)
    rec = recover_member_cycle(run, (grid, h_path(grid)), reference_spectrum=None,
                               copy_up_to_harmonic=None, regularisation=0.0)
    measured = measure_cycle(run, "member_acc")
    assert rec.case.samples_per_rev == measured.samples_per_rev
    assert measured.revolution_frequency_hz == pytest.approx(F_REV_500, rel=1e-6)
    assert nrmse(measured.cycle, rec.cycle) < 1e-4
    # and the TSA member cycle is the true one (phase 0 at the tach edge). Measured 2.3e-3: the
    # linear interpolation of the sampled raised-cosine tach edge (6 deg = 6.4 samples here)
    # leaves a small timing error. A one-sample edge error (0.31 ms) would turn the 1500 Hz
    # harmonics by up to 2.9 rad and give NRMSE ~ 0.5; a wrong angle origin gives O(1).
    c = np.zeros(measured.samples_per_rev // 2 + 1, complex)
    cm = run.coefficients
    c[:cm.size] = cm
    truth = cycle_from_spectrum(c, measured.samples_per_rev)
    assert nrmse(truth, measured.cycle) < 1e-2


def test_low_harmonic_copy_replaces_exactly_harmonics_0_to_4():
    # DC is harmonic 0 (machdyn.signal.cycle_spectrum): with copy_up_to_harmonic = 4 the bins
    # 0..4 are the reference's, bit for bit; 5.. are G F_c, untouched by the reference.
    n = 384
    rng = np.random.default_rng(7)
    case = rng.standard_normal(n)
    ref = rng.standard_normal(n // 2 + 1) + 1j * rng.standard_normal(n // 2 + 1)
    grid = np.linspace(0, 1600, 4097)
    kw = dict(revolution_frequency_hz=F_REV_500, regularisation=0.0)
    with_copy = recover_member_cycle(case, (grid, h_path(grid)), reference_spectrum=ref, **kw)
    other_ref = recover_member_cycle(case, (grid, h_path(grid)), reference_spectrum=2 * ref, **kw)
    without = recover_member_cycle(case, (grid, h_path(grid)), reference_spectrum=None,
                                   copy_up_to_harmonic=None, **kw)
    np.testing.assert_array_equal(with_copy.spectrum[:5], ref[:5])
    np.testing.assert_array_equal(with_copy.copied_harmonics, np.arange(5))
    np.testing.assert_array_equal(with_copy.spectrum[5:], without.spectrum[5:])
    np.testing.assert_array_equal(other_ref.spectrum[5:], with_copy.spectrum[5:])
    assert np.all(np.abs(with_copy.spectrum[:5] - without.spectrum[:5]) > 0)
    # harmonic 5 is recovered as G(5 f_rev) F_c[5] = F_c[5] / H(5 f_rev) (interpolated G)
    fc5 = cycle_spectrum(case)[5]
    assert with_copy.spectrum[5] == pytest.approx(fc5 / complex(h_path(5 * F_REV_500)), rel=1e-4)
    # the recovered time pattern is the inverse of the spectrum
    np.testing.assert_allclose(cycle_spectrum(with_copy.cycle)[1:-1], with_copy.spectrum[1:-1],
                               atol=1e-12)


def test_recovery_error_decreases_with_averages():
    # White noise of equal RMS on both channels (1.0 vs member RMS ~ 9, case ~ 26): the Hv random
    # error falls as 1/sqrt(n_d) (Bendat & Piersol Eq. 9.90), so 4 -> 32 averages per speed
    # should divide the recovery error of the noise-free 500 rpm case cycle by sqrt(8) = 2.8,
    # less the resolution bias that averaging does not remove (measured 2.5-3 for 4 -> 32/64).
    # A ratio below 1.8 means averaging does not help.
    run = linear_bench()("sound", speed_rpm=500.0, n_revolutions=6, seed=0)
    measured = measure_cycle(run, "member_acc")
    errors = []
    for n_avg in (4, 32):
        frf = estimate_member_to_case_frf(averages_per_speed=n_avg, seed=3,
                                          bench=linear_bench(noise_rms=1.0), nperseg=NPERSEG,
                                          max_frequency_hz=F_MAX)
        assert frf.n_averages == 7 * n_avg
        rec = recover_member_cycle(run, frf, reference_spectrum=measured)
        errors.append(nrmse(measured.cycle, rec.cycle))
    assert errors[0] / errors[1] > 1.8, errors
    assert errors[1] < 0.03


def test_record_length_and_exact_segment_count():
    assert record_length_for_averages(20, 8192, 0.5) == 8192 + 19 * 4096
    assert record_length_for_averages(20, 8192, 0.0) == 20 * 8192
    rng = np.random.default_rng(0)
    long = [rng.standard_normal(30000), rng.standard_normal(25000)]
    est = frf_from_records(long, [2 * x for x in long], FS, averages_per_speed=10, nperseg=1024)
    assert est.n_averages == 20                          # 10 per record, not all that fit
    np.testing.assert_allclose(est.hv[1:], 2.0, rtol=1e-12)   # x = 2 f exactly


def test_band_rms_is_parseval_of_the_band():
    # a cosine of amplitude 3 on harmonic 34 (283.3 Hz at 500 rpm) plus one outside the band:
    # RMS of the 275-290 Hz band = 3/sqrt(2)
    n = 1536
    theta = 2 * np.pi * np.arange(n) / n
    x = 3 * np.cos(34 * theta + 0.2) + 5 * np.cos(36 * theta)
    assert band_rms(cycle_spectrum(x), F_REV_500, 275, 290) == pytest.approx(3 / np.sqrt(2),
                                                                            rel=1e-12)
    assert mean_in_band([0, 10, 20, 30], [1.0, 3.0, 5.0, 7.0], 0, 20) == 2.0


def test_bad_inputs_name_the_field_and_fix():
    with pytest.raises(MachdynInputError, match=r"member_records\[0\].*9000 samples, 21504 are"):
        frf_from_records([np.zeros(9000)], [np.zeros(9000)], FS, averages_per_speed=20,
                         nperseg=2048)
    grid = np.linspace(0, 1600, 101)
    with pytest.raises(MachdynInputError, match=r"reference_spectrum.*stored reference") as e:
        recover_member_cycle(np.ones(64), (grid, h_path(grid)), reference_spectrum=None,
                             revolution_frequency_hz=F_REV_500)
    assert "copy_up_to_harmonic=None" in str(e.value)
    with pytest.raises(MachdynInputError, match="revolution_frequency_hz"):
        recover_member_cycle(np.ones(64), (grid, h_path(grid)), reference_spectrum=None,
                             copy_up_to_harmonic=None)
    with pytest.raises(MachdynInputError, match="averages_per_speed"):
        estimate_member_to_case_frf(averages_per_speed=0, seed=0, bench=linear_bench())
    assert isinstance(CycleMeasurement(np.zeros(4), np.zeros(3, complex), 1.0, 1).time_s,
                      np.ndarray)


# ---------------------------------------------------------------- the Figs 11-13 check can fail
def test_restored_band_score_fails_for_a_broken_filter_function():
    # Issue: harmonics 0-4 hold ~90 % of the bench's member-cycle energy, so a whole-cycle NRMSE
    # passes the 0.30 threshold even when G restores nothing. Built here: a member cycle whose
    # harmonics 0-4 carry 92 % of its energy (1 - 0.08), the exact linear path of this module.
    from machdyn.studies import restored_band_nrmse
    n = 768
    c = member_coefficients(F_REV_500)
    full = np.zeros(n // 2 + 1, complex)
    full[:c.size] = c
    low_energy = np.sum(np.abs(full[:5]) ** 2)
    high_energy = np.sum(np.abs(full[5:]) ** 2)
    full[5:] *= np.sqrt(0.08 / 0.92 * low_energy / high_energy)
    member = cycle_from_spectrum(full, n)
    harm_hz = F_REV_500 * np.arange(full.size)
    case = cycle_from_spectrum(full * np.where(harm_hz <= F_MAX, h_path(harm_hz), 0), n)
    grid = np.linspace(0, F_MAX, 6001)
    kw = dict(revolution_frequency_hz=F_REV_500, reference_spectrum=full, copy_up_to_harmonic=4,
              regularisation=0.0, max_frequency_hz=F_MAX)
    score = lambda rec: restored_band_nrmse(full, rec, first_harmonic=5, max_frequency_hz=F_MAX,
                                            revolution_frequency_hz=F_REV_500)
    good = recover_member_cycle(case, (grid, h_path(grid)), **kw)
    # G = 0 above the copied harmonics: an FRF so large that the Tikhonov inverse vanishes
    dead = recover_member_cycle(case, (grid, 1e15 * h_path(grid)), **kw)
    # G of a wrong path: the same modes 30 % higher in frequency
    wrong = recover_member_cycle(case, (grid, h_path(grid / 1.3)), **kw)
    assert score(good) < 1e-3                        # interpolation of G on the grid only
    assert score(dead) == pytest.approx(1.0, abs=1e-9)
    assert score(wrong) > 0.5                        # the threshold of the run file
    # the old whole-cycle score would have passed the dead filter: sqrt(0.08) = 0.28 < 0.30
    assert nrmse(member, dead.cycle) < 0.30
    with pytest.raises(MachdynInputError, match="bins"):
        restored_band_nrmse(full, full[:-1], first_harmonic=5, max_frequency_hz=F_MAX,
                            revolution_frequency_hz=F_REV_500)
    with pytest.raises(MachdynInputError, match="no harmonic"):
        restored_band_nrmse(full, full, first_harmonic=10 ** 6, max_frequency_hz=F_MAX,
                            revolution_frequency_hz=F_REV_500)
