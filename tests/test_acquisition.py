"""Acquisition chain of the virtual bench, and the bench recording writer.

References: LSB/sqrt(12) for uniform quantisation error; the designed elliptic ripple
and stop-band level; the analytic sensor gain 1/(1 - (f/f_s)^2); the first-order
high-pass decay e^{-2 pi f_hp t}; the arcsine law of a clipped sine; noise variance.
"""
import dataclasses
import math
import warnings

import numpy as np
import pytest
from scipy import signal as sig

from machdyn.bench import (AcquisitionChain, ClippingWarning, load_bench_params, quantise,
                           tach_signal, cam_angle_constant_speed, write_bench_recording,
                           BENCH_SOURCE)
from machdyn.errors import MachdynInputError
from machdyn.io import load_recording

FS_IN = 102400.0   # bench simulation rate (params: fs_simulation)
FS_OUT = 12800.0   # bench recording rate (params: fs_recording)


@pytest.fixture(scope="module")
def bench():
    return load_bench_params()


@pytest.fixture(scope="module")
def quiet_chain(bench):
    """The bench case-accelerometer chain without noise and ADC (filters only)."""
    ch = AcquisitionChain.from_params(bench, "case_acc")
    return dataclasses.replace(ch, noise_rms=0.0, pink_noise_rms=0.0, adc_bits=None,
                               full_scale=None)


def _fit(y, t, f):
    """Complex amplitude c with y ~ Re(c e^{i 2 pi f t})."""
    w = 2 * np.pi * f
    basis = np.column_stack([np.cos(w * t), -np.sin(w * t)])
    return complex(*np.linalg.lstsq(basis, y, rcond=None)[0])


def _record_sine(chain, f, duration_s=1.5, settle_s=1.0, amplitude=1.0):
    t = np.arange(int(round(duration_s * FS_IN))) / FS_IN
    y, fs_out, _ = chain.record(amplitude * np.cos(2 * np.pi * f * t), FS_IN)
    t_out = np.arange(y.size) / fs_out
    m = t_out >= settle_s
    return y, t_out, m


def test_bench_chain_parameters(bench):
    ch = AcquisitionChain.from_params(bench, "case_acc")
    assert ch.fs_out_hz == FS_OUT and bench["fs_simulation"] == FS_IN
    assert ch.antialias_cutoff_hz == 5000.0              # paper's 0-5000 Hz range (Sec. 4.1)
    assert ch.full_scale == pytest.approx(50 * 9.80665)  # 50 g in SI
    # whole chain (sensor resonance included) keeps >= 75 dB against aliasing into
    # 0-5 kHz (76.0 dB: the 80 dB filter minus the sensor's rise near 25 kHz)
    assert ch.alias_protection_db(FS_IN) >= 75.0


@pytest.mark.parametrize("f_hz, analog_db", [
    (140.37, 20 * np.log10(1 / (1 - (140.37 / 25000) ** 2))),   # mechanism fn1 region
    (4000.3, 20 * np.log10(1 / (1 - (4000.3 / 25000) ** 2))),   # top of the 1-4 kHz band
])
def test_passband_sine_amplitude_and_phase(quiet_chain, f_hz, analog_db):
    # Reference 1 (the specification): sensor gain 1/(1-(f/f_s)^2) (f_s = 25 kHz;
    # +0.0003 dB at 140 Hz, +0.226 dB at 4 kHz) times an elliptic pass band within
    # [-rp, 0] dB (rp = 0.1 dB, even order); ZOH realisation of the sensor adds at most
    # 1 - sinc(f/fs_in) (0.022 dB at 4 kHz). Stated tolerance: [-0.13 dB, +0.01 dB].
    # Reference 2 (the realised filter, sosfreqz): the recorded sine must equal it
    # within 1e-4 relative and 1e-4 rad (decimation timing and filter implementation;
    # the residual is the 1 Hz high-pass start-up transient, e^{-2 pi t}).
    y, t, m = _record_sine(quiet_chain, f_hz)
    c = _fit(y[m], t[m], f_hz)
    gain_db = 20 * np.log10(abs(c))
    assert analog_db - 0.13 <= gain_db <= analog_db + 0.01
    h = quiet_chain.frequency_response(f_hz, FS_IN)[0]
    assert abs(c / h - 1) < 1e-4
    assert abs(np.angle(c / h)) < 1e-4


def test_stopband_sine_is_not_aliased():
    # 9123.7 Hz is above the elliptic stop-band edge (6.96 kHz for 8th order, 0.1/80 dB,
    # fc = 5 kHz) and folds to 12800 - 9123.7 = 3676.3 Hz, inside the pass band. The
    # aliased line must be <= -80 dB (designed stop-band) and equal to the realised
    # attenuation |H(9123.7 Hz)| within 2 % (fit of a 1e-4 line in a noise-free record).
    chain = AcquisitionChain(fs_out_hz=FS_OUT, antialias_cutoff_hz=5000.0, antialias_order=8,
                             antialias_ripple_db=0.1, antialias_stopband_db=80.0)
    f_in = 9123.7
    t = np.arange(int(0.5 * FS_IN)) / FS_IN
    y, fs_out, info = chain.record(np.cos(2 * np.pi * f_in * t), FS_IN)
    t_out = np.arange(y.size) / fs_out
    m = t_out > 0.1
    alias = abs(_fit(y[m], t_out[m], fs_out - f_in))
    assert 20 * np.log10(alias) <= -80.0
    assert alias == pytest.approx(abs(chain.frequency_response(f_in, FS_IN)[0]), rel=0.02)
    assert info.alias_protection_db >= 80.0 - 1e-6
    # and a Butterworth of the same order protects far less (31.7 dB at 7.8 kHz): the
    # elliptic choice matters
    bw = dataclasses.replace(chain, antialias_kind="butterworth")
    assert bw.alias_protection_db(FS_IN) < 35.0


def test_quantisation_noise_is_lsb_over_sqrt12():
    # busy signal (Gaussian, RMS 300 LSB): the error is uniform on +-LSB/2, RMS LSB/sqrt(12).
    # N = 200000: relative standard error of the RMS estimate sqrt(0.8/N)/2 = 0.1 %,
    # tolerance 1 % (10 sigma).
    rng = np.random.default_rng(1)
    bits, fs = 16, 1.0
    lsb = 2 * fs / 2 ** bits
    x = rng.normal(0.0, 300 * lsb, 200000)
    y, n_clipped, lsb_out = quantise(x, bits, fs)
    assert lsb_out == lsb and n_clipped == 0
    e = y - x
    assert np.sqrt(np.mean(e ** 2)) == pytest.approx(lsb / math.sqrt(12), rel=0.01)
    assert np.max(np.abs(e)) <= lsb / 2 * (1 + 1e-12)


def test_chain_quantisation_adds_lsb_over_sqrt12(bench):
    # same seed, with and without the ADC: the difference is the quantisation error only
    ch = AcquisitionChain.from_params(bench, "case_acc")
    t = np.arange(int(1.0 * FS_IN)) / FS_IN
    rng = np.random.default_rng(5)
    x = 20.0 * np.sin(2 * np.pi * 163.3 * t) + rng.normal(0, 5.0, t.size)  # busy, m/s^2
    y_q, _, info = ch.record(x, FS_IN, seed=3)
    y_f, _, _ = dataclasses.replace(ch, adc_bits=None, full_scale=None).record(x, FS_IN, seed=3)
    lsb = 2 * 50 * 9.80665 / 2 ** 16
    assert info.lsb == pytest.approx(lsb)
    assert info.quantisation_noise_rms == pytest.approx(lsb / math.sqrt(12))
    # 12800 samples: RMS standard error 0.8 %, tolerance 4 %
    assert np.sqrt(np.mean((y_q - y_f) ** 2)) == pytest.approx(lsb / math.sqrt(12), rel=0.04)


def test_clipping_counted_and_warned():
    # sine of amplitude A = 1.5 FS: fraction of time with |x| > FS is
    # 1 - (2/pi) asin(FS/A) = 0.5354 (arcsine law); 100000 samples over 37.3 periods
    # (not an integer number): count within 0.5 %
    n = 100000
    x = 1.5 * np.sin(2 * np.pi * 37.3 * np.arange(n) / n)
    _, n_clipped, _ = quantise(x, 12, 1.0)
    expected = 1 - 2 / np.pi * np.arcsin(1 / 1.5)
    assert n_clipped / n == pytest.approx(expected, rel=0.005)
    chain = AcquisitionChain(fs_out_hz=FS_OUT, antialias_cutoff_hz=5000.0, adc_bits=12,
                             full_scale=1.0)
    t = np.arange(int(0.2 * FS_IN)) / FS_IN
    with pytest.warns(ClippingWarning, match="exceeded the ADC range"):
        _, _, info = chain.record(1.5 * np.sin(2 * np.pi * 37.3 * t), FS_IN)
    assert info.n_clipped > 0


def test_white_noise_rms_as_specified():
    # zero input: the record is the noise. 64000 Gaussian samples: relative standard
    # error of the RMS 1/sqrt(2N) = 0.28 %, tolerance 1.5 % (5 sigma)
    chain = AcquisitionChain(fs_out_hz=FS_OUT, antialias_cutoff_hz=5000.0, noise_rms=0.02)
    y, _, info = chain.record(np.zeros(64000 * 8), FS_IN, seed=7)
    assert np.sqrt(np.mean(y ** 2)) == pytest.approx(0.02, rel=0.015)
    assert info.white_noise_rms == pytest.approx(np.sqrt(np.mean(y ** 2)), rel=1e-12)
    assert abs(np.mean(y)) < 5 * 0.02 / np.sqrt(y.size)


def test_pink_noise_rms_and_slope():
    # 1/f component: realised RMS exactly the specified value (scaled per record);
    # PSD ~ 1/f: band power per decade is constant, so mean PSD in 10-20 Hz / 100-200 Hz
    # = 10. Welch, 10 s, 2.5 Hz bins -> ~50 averages x 4-40 bins; tolerance 25 %.
    chain = AcquisitionChain(fs_out_hz=FS_OUT, antialias_cutoff_hz=5000.0, pink_noise_rms=0.01)
    y, fs, info = chain.record(np.zeros(int(10 * FS_IN)), FS_IN, seed=2)
    assert np.sqrt(np.mean(y ** 2)) == pytest.approx(0.01, rel=1e-9)
    assert info.effective_noise_rms == pytest.approx(0.01)
    f, p = sig.welch(y, fs, nperseg=5120)
    ratio = p[(f >= 10) & (f <= 20)].mean() / p[(f >= 100) & (f <= 200)].mean()
    assert ratio == pytest.approx(10.0, rel=0.25)


@pytest.mark.parametrize("alpha", [0.0, 2.0])
def test_coloured_noise_exponent(alpha):
    # PSD ~ 1/f^alpha: mean PSD in 10-20 Hz over 100-200 Hz is 10^alpha (1 white, 100
    # brown); 10 s at 25.6 kHz, Welch 2.5 Hz bins; tolerance 25 %. RMS exact.
    from machdyn.bench._acquisition import _pink
    fs = 25600.0
    y = _pink(np.random.default_rng(5), int(10 * fs), 0.3, alpha)
    assert np.sqrt(np.mean(y ** 2)) == pytest.approx(0.3, rel=1e-12)
    f, p = sig.welch(y, fs, nperseg=10240)
    ratio = p[(f >= 10) & (f <= 20)].mean() / p[(f >= 100) & (f <= 200)].mean()
    assert ratio == pytest.approx(10.0 ** alpha, rel=0.25)


def test_effective_noise_rms_of_bench_chain(bench):
    # white 0.02 + 1/f 0.01 + quantisation 0.0043 m/s^2 add in power:
    # sqrt(0.02^2 + 0.01^2 + LSB^2/12) = 0.0228 m/s^2; 25600 samples, tolerance 3 %
    ch = AcquisitionChain.from_params(bench, "case_acc")
    y, _, info = ch.record(np.zeros(int(2 * FS_IN)), FS_IN)
    lsb = 2 * 50 * 9.80665 / 2 ** 16
    assert info.effective_noise_rms == pytest.approx(
        math.sqrt(info.white_noise_rms ** 2 + 0.01 ** 2 + lsb ** 2 / 12), rel=1e-12)
    assert np.sqrt(np.mean(y ** 2)) == pytest.approx(info.effective_noise_rms, rel=0.03)


def test_seed_determinism(bench):
    ch = AcquisitionChain.from_params(bench, "case_acc")
    x = np.sin(2 * np.pi * 151.3 * np.arange(int(0.2 * FS_IN)) / FS_IN)
    a, _, ia = ch.record(x, FS_IN, seed=4)
    b, _, _ = ch.record(x, FS_IN, seed=4)
    c, _, _ = ch.record(x, FS_IN, seed=5)
    d, _, idef = ch.record(x, FS_IN)
    assert np.array_equal(a, b)
    assert not np.array_equal(a, c)
    assert ia.seed == 4 and idef.seed == 11          # default from case_acc_seed
    e, _, _ = AcquisitionChain.from_params(bench, "case_acc", seed=4).record(x, FS_IN)
    assert np.array_equal(a, e)


def test_highpass_decay_rate():
    # AC coupling, first order at 1 Hz: after a unit step the output decays as
    # e^{-2 pi t}; the ratio over 0.2 s is e^{-0.4 pi} = 0.2846, independent of the
    # anti-alias delay; tolerance 1e-3 relative (AA ripple/transient long gone)
    chain = AcquisitionChain(fs_out_hz=FS_OUT, antialias_cutoff_hz=5000.0, highpass_hz=1.0)
    t = np.arange(int(1.0 * FS_IN)) / FS_IN
    y, fs, _ = chain.record((t >= 0.1).astype(float), FS_IN)
    t_out = np.arange(y.size) / fs
    y1 = np.interp(0.3, t_out, y)
    y2 = np.interp(0.5, t_out, y)
    assert y2 / y1 == pytest.approx(np.exp(-0.4 * np.pi), rel=1e-3)
    assert np.max(np.abs(y[t_out < 0.099])) < 1e-12    # starts at rest: no transient


def test_non_integer_decimation_is_an_error():
    chain = AcquisitionChain(fs_out_hz=FS_OUT, antialias_cutoff_hz=5000.0)
    with pytest.raises(MachdynInputError, match="not an integer multiple") as exc:
        chain.record(np.zeros(10000), 100000.0)
    assert exc.value.field == "fs_in_hz" and "102400" in exc.value.fix


@pytest.mark.parametrize("kwargs, field", [
    (dict(antialias_cutoff_hz=6400.0), "antialias_cutoff_hz"),     # at Nyquist: aliasing
    (dict(adc_bits=16), "full_scale"),
    (dict(noise_rms=-1.0), "noise_rms"),
    (dict(antialias_kind="chebyshev"), "antialias_kind"),
])
def test_bad_chain_raises(kwargs, field):
    args = dict(fs_out_hz=FS_OUT, antialias_cutoff_hz=5000.0)
    args.update(kwargs)
    with pytest.raises(MachdynInputError) as exc:
        AcquisitionChain(**args)
    assert exc.value.field == field


def test_bench_recording_round_trip(tmp_path, bench):
    # write -> load gives bit-identical samples (17 significant digits), synthetic=True,
    # the synthetic source text, the seed and the bench-params hash in the notes
    ch = AcquisitionChain.from_params(bench, "case_acc")
    x = np.sin(2 * np.pi * 151.3 * np.arange(int(0.25 * FS_IN)) / FS_IN)
    acc, fs, _ = ch.record(x, FS_IN, seed=9)
    t = np.arange(acc.size) / fs
    tach = tach_signal(t, cam_angle_constant_speed(t, 500.0), pulse_width_deg=10.0,
                       amplitude_v=5.0)
    path = write_bench_recording(tmp_path / "bench.csv",
                                 {"case_acc": (acc, "acceleration", "m/s^2", None)}, fs,
                                 tach=tach, speed_rpm=500.0, notes="sound condition",
                                 seed=9, params_sha256=bench.sha256)
    rec = load_recording(path)
    assert rec.synthetic is True
    assert rec.source == BENCH_SOURCE and "synthetic" in rec.source
    assert np.array_equal(rec["case_acc"], acc)
    assert np.array_equal(rec["tach"], tach)
    assert rec.tach_channel == "tach" and rec.channels["tach"].role == "tach"
    assert rec.fs_hz == FS_OUT and rec.speed_hz == pytest.approx(500.0 / 60.0)
    notes = rec.meta["notes"]
    assert "SYNTHETIC" in notes and "seed=9" in notes and bench.sha256 in notes
    with pytest.raises(MachdynInputError, match="sha256"):
        write_bench_recording(tmp_path / "x.csv", {"a": (acc, "acceleration", "m/s^2", None)},
                              fs, seed=1, params_sha256="abc")
