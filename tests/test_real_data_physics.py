"""Physics the later diagnosis must find in the real EMPS and BRFD recordings.

These tests fit small least-squares models to the committed SI CSVs (data/real/) and pin
(1) which model terms are needed and (2) the values the published analyses report, so a
broken converter, a wrong unit or a wrong channel fails them.

EMPS (Janot, Gautier & Brunot 2019, "Data Set and Reference Models of EMPS"): inverse
dynamic model tau = M*qdd + Fv*qd + Fc*sign(qd) + offset, tau = gtau*vir. Reference
(IDIM-LS, benchmark document): M = 95.1089 kg, Fv = 203.5034 N s/m, Fc = 20.3935 N,
offset = -3.1648 N, with a stated relative error of 4.08 %.

BRFD (ARTS Lab friction damper with backlash; provider README and our own fits): the
friction force is Coulomb friction transmitted through a clearance of ~0.2 in total;
spring + viscous explains R^2 ~ 0.82 only.

Derivatives: the position is low-pass filtered with a zero-phase 2nd-order Butterworth at
20 Hz (scipy filtfilt, so 4th-order magnitude, no phase lag), then differentiated twice
with central differences (numpy.gradient). The force is filtered with the same filter
("parallel filtering" of IDIM-LS): both sides of the model equation see the same
filter, which leaves the linear-in-parameters regression unbiased while removing
encoder quantisation noise amplified by the double derivative. 100 samples at each end
(the filter's start-up transient) are dropped.
"""
import numpy as np
import pytest
from numba import njit
from scipy.signal import butter, filtfilt, welch

from machdyn.io.converters import EMPS_REFERENCE_PARAMETERS
from machdyn.io.recordings import load_recording
from machdyn.paths import resolve

EMPS = resolve("data/real/emps")
BRFD = resolve("data/real/arts-friction-backlash")
INCH_M = 0.0254           # exact
KIP_N = 4448.2216152605   # exact

EMPS_FILTER_HZ = 20.0     # well above the motion bandwidth (a few Hz), below encoder noise
EMPS_TRIM = 100           # samples dropped at each end (filter transient, 0.1 s)


# ------------------------------------------------------------------------- helpers

def _lstsq(columns, y):
    """Least squares y ~ X theta; returns theta, residual, R^2."""
    x = np.column_stack(columns)
    theta, *_ = np.linalg.lstsq(x, y, rcond=None)
    resid = y - x @ theta
    return theta, resid, 1.0 - resid.var() / y.var()


def _rms(x):
    return float(np.sqrt(np.mean(np.square(x))))


def _emps_regressors(csv_name):
    """(velocity m/s, acceleration m/s^2, filtered force N) of one EMPS file, trimmed."""
    rec = load_recording(EMPS / csv_name)
    b, a = butter(2, EMPS_FILTER_HZ / (rec.fs_hz / 2.0))
    dt = 1.0 / rec.fs_hz
    q = filtfilt(b, a, rec["position_m"])
    v = np.gradient(q, dt)
    acc = np.gradient(v, dt)
    tau = filtfilt(b, a, rec["force"])
    s = slice(EMPS_TRIM, -EMPS_TRIM)
    return v[s], acc[s], tau[s]


def _emps_linear_columns(v, acc):
    return [acc, v, np.ones_like(v)]                        # M, Fv, offset


def _emps_coulomb_columns(v, acc):
    return [acc, v, np.sign(v), np.ones_like(v)]            # M, Fv, Fc, offset


@pytest.fixture(scope="module")
def emps_fits():
    v, acc, tau = _emps_regressors("emps_estimation.csv")
    lin = _lstsq(_emps_linear_columns(v, acc), tau)
    cou = _lstsq(_emps_coulomb_columns(v, acc), tau)
    return {"linear": lin, "coulomb": cou}


@njit(cache=False)
def _play(x, r):
    """Play (backlash) operator of half-width r: y follows x only once |x - y| > r."""
    y = np.empty_like(x)
    yy = x[0]
    for i in range(x.size):
        if x[i] - yy > r:
            yy = x[i] - r
        elif yy - x[i] > r:
            yy = x[i] + r
        y[i] = yy
    return y


def _gap_coulomb_shape(x, half_gap, ramp):
    """Normalised friction force in [-1, 1] of a Coulomb element behind a dead-zone gap.

    The element engages after the displacement x has crossed the gap (half-width
    ``half_gap``, total clearance 2*half_gap), builds up over a pre-sliding ramp ``ramp``
    (elasto-plastic, stiffness Fc/ramp) and then slides at +-1. half_gap = 0 gives the
    elasto-plastic (Dahl-like) Coulomb element without backlash. Units: those of x.
    """
    u = x - _play(x, half_gap + ramp)
    return np.sign(u) * np.maximum(np.abs(u) - half_gap, 0.0) / ramp


BRFD_FILES = {"1hz": "brfd_1hz.csv", "0p5hz": "brfd_0p5hz.csv"}
BRFD_RAMPS_IN = (0.01, 0.02, 0.03, 0.05, 0.08, 0.12, 0.2)       # pre-sliding ramp grid, in
BRFD_HALF_GAPS_IN = np.round(np.arange(0.0, 0.2001, 0.005), 3)  # half-width grid, in


@pytest.fixture(scope="module")
def brfd_fits():
    out = {}
    for key, name in BRFD_FILES.items():
        rec = load_recording(BRFD / name)
        x = rec["displacement_m"]
        v = rec["velocity"]
        f = rec["friction_force"]
        one = np.ones_like(x)
        lin = _lstsq([x, v, one], f)
        ep = max((_lstsq([x, v, _gap_coulomb_shape(x, 0.0, d * INCH_M), one], f) + (d,)
                  for d in BRFD_RAMPS_IN), key=lambda fit: fit[2])
        grid = np.empty((BRFD_HALF_GAPS_IN.size, len(BRFD_RAMPS_IN)))
        best = None
        for i, g in enumerate(BRFD_HALF_GAPS_IN):
            for j, d in enumerate(BRFD_RAMPS_IN):
                fit = _lstsq([x, v, _gap_coulomb_shape(x, g * INCH_M, d * INCH_M), one], f)
                grid[i, j] = fit[2]
                if best is None or fit[2] > best[0][2]:
                    best = (fit, g, d)
        out[key] = {"rec": rec, "linear": lin, "elastoplastic": ep, "gap": best,
                    "grid_r2": grid}
    return out


# ------------------------------------------------------------------------- EMPS

def test_emps_linear_model_fits_well_but_doubles_viscous_friction(emps_fits):
    """Mass + viscous only: R^2 ~ 0.97 yet Fv ~ 410 N s/m, twice the reference 203.5.

    Provider README (same filter): [M, Fv, offset] = [95.0, 410.1, -3.13], R^2 0.971;
    measured here [94.98, 410.75, -3.13], R^2 0.9706. The linear model absorbs the
    missing Coulomb term Fc*sign(v) into Fv (sign(v) and v are correlated). Tolerance
    +-5 % on Fv ~ 410 (filter choices move it by < 0.2 %: 10-30 Hz, order 2/4 give
    410.6-411.0); the decisive check is Fv / Fv_ref > 1.8, which a correct Coulomb-free
    system would not show.
    """
    theta, resid, r2 = emps_fits["linear"]
    mass, fv, offset = theta
    assert 0.96 < r2 < 0.98
    assert fv == pytest.approx(410.0, rel=0.05)
    assert fv / EMPS_REFERENCE_PARAMETERS["Fv_N_s_per_m"] > 1.8
    assert mass == pytest.approx(EMPS_REFERENCE_PARAMETERS["M_kg"], rel=0.05)
    assert _rms(resid) == pytest.approx(9.06, rel=0.1)       # README: 9.06 N


def test_emps_coulomb_model_recovers_the_benchmark_parameters(emps_fits):
    """+ Fc*sign(v): M, Fv, Fc, offset near the published IDIM-LS values.

    Measured [94.96, 206.45, 20.11, -3.17] (README: [95.0, 206.4, 20.1, -3.18]).
    Tolerances: the benchmark itself gives 4.08 % relative error for its IDIM-LS fit,
    and our filter (2nd-order 20 Hz) differs from theirs (not stated): over 10-30 Hz and
    orders 2-4 the estimates move by M 0.4 %, Fv 2 %, Fc 1.5 %. Hence 5 % on M, 10 % on
    Fv and Fc (the friction terms are the least well conditioned: sign(v) and v are
    correlated), 0.5 N on the offset (4 % of Fc, the benchmark's relative error scale).
    """
    ref = EMPS_REFERENCE_PARAMETERS
    theta, resid, r2 = emps_fits["coulomb"]
    mass, fv, fc, offset = theta
    assert mass == pytest.approx(ref["M_kg"], rel=0.05)
    assert fv == pytest.approx(ref["Fv_N_s_per_m"], rel=0.10)
    assert fc == pytest.approx(ref["Fc_N"], rel=0.10)
    assert offset == pytest.approx(ref["offset_N"], abs=0.5)
    assert r2 > 0.995                                          # measured 0.9983
    # README: residual RMS 9.06 -> 2.20 N (~4x); measured 9.07 -> 2.17 N
    assert _rms(emps_fits["linear"][1]) / _rms(resid) > 3.0


def test_emps_coulomb_model_validates_on_the_pulses_file(emps_fits):
    """Parameters estimated on DATA_EMPS predict DATA_EMPS_PULSES (benchmark protocol).

    The pulses file has square force pulses added to the controller output, a different
    excitation. Measured validation residual RMS: linear 9.32 N, Coulomb 2.60 N (ratio
    3.6). The stated factor 2.5 leaves room for filter choices (10-30 Hz: ratio 3.2-3.6)
    and still fails if the Coulomb term were an over-fit of the estimation file (then
    the ratio would be ~1).
    """
    v, acc, tau = _emps_regressors("emps_validation.csv")
    lin_theta = emps_fits["linear"][0]
    cou_theta = emps_fits["coulomb"][0]
    r_lin = tau - np.column_stack(_emps_linear_columns(v, acc)) @ lin_theta
    r_cou = tau - np.column_stack(_emps_coulomb_columns(v, acc)) @ cou_theta
    assert _rms(r_lin) / _rms(r_cou) > 2.5
    assert _rms(r_cou) < 0.15 * np.std(tau)        # measured 2.60 N; std of the force 54 N


# ------------------------------------------------------------------------- BRFD

@pytest.mark.parametrize("key,r2_readme", [("1hz", 0.825), ("0p5hz", 0.818)])
def test_brfd_spring_viscous_model_explains_only_82_percent(brfd_fits, key, r2_readme):
    """Linear F = k x + c v + b: R^2 0.825 / 0.818 (provider README); measured 0.8246 /
    0.8181. Tolerance 0.01 (a least-squares fit of the same data: only rounding)."""
    _, resid, r2 = brfd_fits[key]["linear"]
    assert r2 == pytest.approx(r2_readme, abs=0.01)
    f = brfd_fits[key]["rec"]["friction_force"]
    # README: residual RMS 0.77 kip (1 Hz); the force swings +-3 kip
    assert _rms(resid) / KIP_N == pytest.approx(0.77 if key == "1hz" else 0.80, rel=0.05)
    assert np.max(np.abs(f)) / KIP_N > 2.5


@pytest.mark.parametrize("key", ["1hz", "0p5hz"])
def test_brfd_coulomb_then_backlash_each_improve_the_fit(brfd_fits, key):
    """linear < elasto-plastic Coulomb (no gap) < Coulomb behind a gap.

    Provider README: R^2 0.825 -> 0.914 -> 0.959 (1 Hz), 0.818 -> 0.937 -> 0.980 (0.5 Hz);
    measured here (finer ramp grid, best ramp 0.2 in without gap) 0.825 -> 0.933 -> 0.963
    and 0.818 -> 0.952 -> 0.983.
    The stated margins (0.07, then 0.015) are about half the measured gains (0.11-0.13,
    then 0.030-0.031), so the test
    fails if either term stops mattering.
    A plain Fc*sign(v) term does NOT do it (R^2 0.829 / 0.822): the force reverses over
    the clearance, not at the velocity reversal - also pinned here.
    """
    fits = brfd_fits[key]
    rec = fits["rec"]
    x, v, f = rec["displacement_m"], rec["velocity"], rec["friction_force"]
    r2_lin = fits["linear"][2]
    r2_sign = _lstsq([x, v, np.sign(v), np.ones_like(x)], f)[2]
    r2_ep = fits["elastoplastic"][2]
    r2_gap = fits["gap"][0][2]
    assert r2_sign - r2_lin < 0.02
    assert r2_ep > r2_lin + 0.07
    assert r2_gap > r2_ep + 0.015
    assert r2_gap > 0.95
    # Coulomb level: README Fc ~ 2.15-2.20 kip; measured 1.98 / 2.18 kip at the optimum
    fc_kip = fits["gap"][0][0][2] / KIP_N
    assert 1.7 < fc_kip < 2.6


def test_brfd_total_clearance_is_about_0p2_in_in_both_files(brfd_fits):
    """Best total clearance 2*half_gap within 0.15-0.25 in of both files, and consistent.

    Provider README: half-width ~0.10 in (total ~0.2 in), consistent across files.
    Measured optimum (half-gap, ramp) = (0.105, 0.05) in at 1 Hz and (0.085, 0.08) in at
    0.5 Hz: total 0.21 and 0.17 in. The half-gap trades off against the engagement ramp
    (a softer ramp takes over part of the gap; across ramps 0.01-0.08 in the best half-gap
    moves 0.12 -> 0.08 in while R^2 changes < 0.01 near the optimum), hence the range
    +-0.05 in around 0.2 in and a between-file agreement of 0.05 in. The half-force point
    half_gap + ramp/2 is much better determined (0.13 / 0.125 in) and must agree within
    0.02 in. The R^2 profile must also have an interior maximum: no gap (0; measured 0.933 /
    0.952 vs 0.963 / 0.983) and a 0.4 in clearance are both worse by > 0.02, so a data set without backlash fails.
    """
    totals, half_force = [], []
    for key, fits in brfd_fits.items():
        _, g, d = fits["gap"]
        totals.append(2 * g)
        half_force.append(g + d / 2)
        profile = fits["grid_r2"].max(axis=1)             # best over ramps, per half-gap
        best = profile.max()
        assert profile[BRFD_HALF_GAPS_IN == 0.0][0] < best - 0.02
        assert profile[BRFD_HALF_GAPS_IN == 0.2][0] < best - 0.02
        assert 0.15 <= 2 * g <= 0.25, key
    assert abs(totals[0] - totals[1]) <= 0.05 + 1e-9
    assert abs(half_force[0] - half_force[1]) <= 0.02 + 1e-9


def test_brfd_residual_after_backlash_rings_at_a_drive_independent_frequency(brfd_fits):
    """What the gap model leaves is a lightly damped ringing of the test frame at ~46 Hz.

    Measured (Welch, 1 s Hann segments, 1 Hz resolution): the residual's peak in 30-70 Hz
    is at 45-47 Hz in BOTH files although the drive frequency differs by 2x - a
    structural resonance, not a drive harmonic - and the 42-50 Hz band holds more than
    twice the power density of the neighbouring 30-38 Hz and 56-64 Hz bands (measured
    45 / 46 Hz, ratio 2.7 at 1 Hz drive, 9.9 at 0.5 Hz).
    NOTE: the provider README calls it '~4-6 Hz ringing'. The residual's largest values
    below 10 Hz are at drive harmonics (4-5 Hz at 1 Hz drive, 2.5-6.5 Hz at 0.5 Hz)
    with an envelope that falls with frequency (model error at each reversal), not a
    drive-independent peak; the ringing visible after each snap has a ~22 ms period.
    """
    peaks = []
    for key, fits in brfd_fits.items():
        resid = fits["gap"][0][1]
        fs = fits["rec"].fs_hz
        freq, psd = welch(resid, fs=fs, nperseg=int(fs), window="hann")
        band = (freq >= 30) & (freq <= 70)
        peak = freq[band][np.argmax(psd[band])]
        peaks.append(peak)
        assert 44.0 <= peak <= 48.0, key
        ring = psd[(freq >= 42) & (freq <= 50)].mean()
        side = np.r_[psd[(freq >= 30) & (freq <= 38)], psd[(freq >= 56) & (freq <= 64)]].mean()
        assert ring > 2.0 * side, key
    assert abs(peaks[0] - peaks[1]) <= 2.0
