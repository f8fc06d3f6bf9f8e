"""Acquisition chain of the virtual bench: a true signal at the simulation rate -> a recorded channel.

Stages, in signal order (all seeded, all in the channel's SI unit):

1. **Sensor**: a seismic accelerometer's mounted resonance, ``H_s(s) = w_s^2 /
   (s^2 + 2 zeta_s w_s s + w_s^2)`` (unit gain at DC, +(f/f_s)^2 rise below the
   resonance), and the AC-coupling first-order high-pass of the signal conditioner,
   ``H_hp(s) = s / (s + w_hp)``.
2. **Anti-alias low-pass**: elliptic (default) or Butterworth, cut-off ``fc`` and
   order ``N``; the elliptic one has a pass-band ripple ``rp`` dB and a stop-band
   attenuation ``rs`` dB.
3. **Sampling** at ``fs_out``: every ``D``-th sample, ``D = fs_in / fs_out`` an integer
   (anything else is an error: a real ADC samples the analogue signal, it does not
   interpolate).
4. **Noise** of the recorded channel: white, RMS ``sigma_w`` (flat up to ``fs_out/2``),
   plus an optional 1/f component whose RMS over the record is ``sigma_p``.
5. **Quantisation**: a ``B``-bit mid-tread ADC over +/- ``full_scale``; ``LSB =
   2 full_scale / 2^B``; samples outside the range are clipped, counted and warned
   about (:class:`ClippingWarning`).

The analogue stages are realised at the simulation rate ``fs_in``:

* the anti-alias filter by the bilinear transform with its cut-off pre-warped (what
  ``scipy.signal.ellip(..., fs=fs_in)`` does), so it meets its specification exactly
  (ripple up to ``fc``, ``rs`` dB from the stop-band edge up to ``fs_in/2``);
* sensor and high-pass by their zero-order-hold equivalent, which keeps the poles
  exact (the 25 kHz resonance stays at 25 kHz whatever ``fs_in``; the bilinear
  transform would move it to 21.3 kHz at 102.4 kHz); the price is an in-band gain
  error of at most ``1 - sinc(f/fs_in)`` (0.034 dB at 5 kHz for 102.4 kHz) and a
  delay of half a simulation step.

:meth:`AcquisitionChain.frequency_response` returns the realised digital response, so a
test can compare the recording against it.
"""
from __future__ import annotations

import math
import warnings
from dataclasses import asdict, dataclass, field

import numpy as np
from scipy import signal as _sig

from machdyn.errors import MachdynInputError

__all__ = ["AcquisitionChain", "AcquisitionInfo", "ClippingWarning", "quantise",
           "decimation_factor"]

#: Largest relative deviation of fs_in / fs_out from an integer that still counts as one.
DECIMATION_RTOL = 1e-9


class ClippingWarning(UserWarning):
    """Samples exceeded the ADC full-scale range and were clipped."""


def _positive(value, field_, what, *, allow_none=False):
    if value is None and allow_none:
        return None
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise MachdynInputError(f"{what} must be a number, got {value!r}", field=field_,
                                fix="give a finite positive number") from None
    if not math.isfinite(v) or v <= 0:
        raise MachdynInputError(f"{what} must be finite and > 0, got {value!r}",
                                field=field_, fix="give a finite positive number")
    return v


def _non_negative(value, field_, what):
    v = float(value)
    if not math.isfinite(v) or v < 0:
        raise MachdynInputError(f"{what} must be finite and >= 0, got {value!r}",
                                field=field_, fix="give 0 (off) or a positive number")
    return v


def decimation_factor(fs_in_hz: float, fs_out_hz: float) -> int:
    """Integer ratio ``D = fs_in / fs_out`` of the simulation and recording rates.

    Parameters
    ----------
    fs_in_hz, fs_out_hz : float
        Simulation (input) and recording (output) sample rates, Hz.

    Returns
    -------
    int
        ``D >= 1``.

    Raises
    ------
    MachdynInputError
        ``fs_in / fs_out`` is not an integer within ``DECIMATION_RTOL`` (1e-9), or < 1.
    """
    fs_in = _positive(fs_in_hz, "fs_in_hz", "simulation sample rate")
    fs_out = _positive(fs_out_hz, "fs_out_hz", "recording sample rate")
    ratio = fs_in / fs_out
    d = round(ratio)
    if d < 1 or abs(ratio - d) > DECIMATION_RTOL * ratio:
        k = max(1, math.ceil(ratio))
        raise MachdynInputError(
            f"simulation rate {fs_in:g} Hz is not an integer multiple of the recording rate "
            f"{fs_out:g} Hz (ratio {ratio:.9g})", field="fs_in_hz",
            fix=f"run the simulation at an integer multiple of {fs_out:g} Hz, e.g. "
                f"{k * fs_out:g} Hz (= {k} x fs_out); the bench samples like an ADC and "
                "does not resample")
    return int(d)


def quantise(x, bits: int, full_scale: float):
    """Mid-tread ADC quantisation with clipping.

    Parameters
    ----------
    x : array_like
        Signal, channel unit.
    bits : int
        ADC resolution ``B`` (2..32).
    full_scale : float
        Input range +/- ``full_scale``, channel unit.

    Returns
    -------
    y : ndarray
        ``LSB * clip(round(x / LSB), -2^(B-1), 2^(B-1) - 1)``, channel unit.
    n_clipped : int
        Number of samples outside the representable range.
    lsb : float
        ``2 full_scale / 2^B``, channel unit. For a busy signal the quantisation error
        is uniform on +/- LSB/2 with RMS ``LSB / sqrt(12)``.
    """
    b = int(bits)
    if b != bits or not 2 <= b <= 32:
        raise MachdynInputError(f"ADC bits must be an integer 2..32, got {bits!r}",
                                field="adc_bits", fix="e.g. 16 or 24")
    fs = _positive(full_scale, "full_scale", "ADC full-scale range")
    lsb = 2.0 * fs / 2.0 ** b
    codes = np.round(np.asarray(x, dtype=float) / lsb)
    lo, hi = -(2.0 ** (b - 1)), 2.0 ** (b - 1) - 1
    n_clipped = int(np.count_nonzero((codes < lo) | (codes > hi)))
    return np.clip(codes, lo, hi) * lsb, n_clipped, lsb


@dataclass(frozen=True)
class AcquisitionInfo:
    """What :meth:`AcquisitionChain.record` did.

    Attributes
    ----------
    fs_in_hz, fs_out_hz : float
        Input (simulation) and output (recording) rates, Hz.
    decimation_factor : int
        ``fs_in / fs_out``.
    n_samples : int
        Recorded samples.
    n_clipped : int
        Samples clipped by the ADC (0 without quantisation).
    lsb : float or None
        ADC step, channel unit.
    quantisation_noise_rms : float
        ``LSB / sqrt(12)`` (0 without ADC), channel unit.
    white_noise_rms, pink_noise_rms : float
        Noise RMS actually added (the realised sample RMS), channel unit.
    effective_noise_rms : float
        ``sqrt(white^2 + pink^2 + LSB^2/12)`` of the realised noise, channel unit.
    alias_protection_db : float
        Smallest anti-alias attenuation, dB, over the frequencies that alias into the
        pass band ``[0, fc]`` (``fs_out - fc`` .. ``fs_in / 2``).
    seed : int
        Seed of the noise generator.
    unit : str
        Channel unit.
    """

    fs_in_hz: float
    fs_out_hz: float
    decimation_factor: int
    n_samples: int
    n_clipped: int
    lsb: float | None
    quantisation_noise_rms: float
    white_noise_rms: float
    pink_noise_rms: float
    effective_noise_rms: float
    alias_protection_db: float
    seed: int
    unit: str

    def as_dict(self) -> dict:
        """Plain dict (JSON-serialisable) of the fields."""
        return asdict(self)


def _zoh_section(a_c, b_c, c_c, d_c, dt: float) -> np.ndarray:
    """One second-order section: ZOH equivalent of a state-space model of order <= 2."""
    ad, bd, cd, dd, _ = _sig.cont2discrete((a_c, b_c, c_c, d_c), dt, method="zoh")
    b, a = _sig.ss2tf(ad, bd, cd, dd)
    b = np.ravel(b)
    b[np.abs(b) < 1e-14 * np.max(np.abs(b))] = 0.0   # exact zeros lost to rounding
    b = np.concatenate([b, np.zeros(3 - b.size)])
    a = np.concatenate([np.ravel(a), np.zeros(3 - np.size(a))])
    return np.concatenate([b / a[0], a / a[0]])


def _sensor_ss(resonance_hz: float, damping_ratio: float):
    """w^2 / (s^2 + 2 zeta w s + w^2): seismic accelerometer, unit gain at DC."""
    w = 2 * np.pi * resonance_hz
    return (np.array([[0.0, 1.0], [-w * w, -2 * damping_ratio * w]]), np.array([[0.0], [1.0]]),
            np.array([[w * w, 0.0]]), np.array([[0.0]]))


def _highpass_ss(corner_hz: float):
    """s / (s + w_hp): first-order AC coupling."""
    a = 2 * np.pi * corner_hz
    return np.array([[-a]]), np.array([[1.0]]), np.array([[-a]]), np.array([[1.0]])


def _pink(rng: np.random.Generator, n: int, rms: float, alpha: float = 1.0) -> np.ndarray:
    """Coloured noise, PSD ~ 1/f^alpha from 1/T to fs/2 (no DC), realised RMS exactly ``rms``.

    Parameters
    ----------
    rng : numpy.random.Generator
        Seeded generator (one standard-normal draw per sample).
    n : int
        Number of samples.
    rms : float
        RMS of the result, unit of the channel (0 gives zeros).
    alpha : float
        Spectral exponent (1: pink, 0: white, 2: brown).
    """
    if rms <= 0:
        return np.zeros(n)
    spec = np.fft.rfft(rng.standard_normal(n))
    k = np.arange(spec.size, dtype=float)
    k[0] = np.inf  # no DC
    x = np.fft.irfft(spec / (np.sqrt(k) if alpha == 1.0 else k ** (0.5 * alpha)), n)
    x -= x.mean()
    return x * (rms / np.sqrt(np.mean(x * x)))


@dataclass(frozen=True)
class AcquisitionChain:
    """Sensor + conditioning + anti-alias filter + ADC of one recorded channel.

    Parameters
    ----------
    fs_out_hz : float
        Recording sample rate, Hz.
    antialias_cutoff_hz : float
        Anti-alias cut-off ``fc``, Hz: pass-band edge of the elliptic filter (ripple
        ``rp`` up to ``fc``), -3 dB point of the Butterworth. Must be < ``fs_out/2``.
    antialias_order : int
        Filter order ``N``.
    antialias_kind : {"elliptic", "butterworth"}
        Filter family.
    antialias_ripple_db : float
        Elliptic pass-band ripple ``rp``, dB (peak-to-peak).
    antialias_stopband_db : float
        Elliptic stop-band attenuation ``rs``, dB.
    sensor_resonance_hz : float or None
        Mounted resonance ``f_s`` of the transducer, Hz (None: ideal sensor).
    sensor_damping_ratio : float
        Damping ratio of that resonance.
    highpass_hz : float or None
        Corner of the first-order AC-coupling high-pass, Hz (None: DC coupled).
    noise_rms : float
        White noise RMS in the recorded band, channel unit (0: none).
    pink_noise_rms : float
        1/f noise RMS over the record, channel unit (0: none).
    adc_bits : int or None
        ADC resolution (None: no quantisation).
    full_scale : float or None
        ADC range +/- ``full_scale``, channel unit (required with ``adc_bits``).
    seed : int
        Default noise seed (``record(seed=...)`` overrides it).
    unit : str
        Channel SI unit (for the info only), e.g. ``"m/s^2"``.
    """

    fs_out_hz: float
    antialias_cutoff_hz: float
    antialias_order: int = 8
    antialias_kind: str = "elliptic"
    antialias_ripple_db: float = 0.1
    antialias_stopband_db: float = 80.0
    sensor_resonance_hz: float | None = None
    sensor_damping_ratio: float = 0.02
    highpass_hz: float | None = None
    noise_rms: float = 0.0
    pink_noise_rms: float = 0.0
    adc_bits: int | None = None
    full_scale: float | None = None
    seed: int = 0
    unit: str = "m/s^2"
    _sos_cache: dict = field(default_factory=dict, init=False, repr=False, compare=False)

    def __post_init__(self):
        fs_out = _positive(self.fs_out_hz, "fs_out_hz", "recording sample rate")
        fc = _positive(self.antialias_cutoff_hz, "antialias_cutoff_hz", "anti-alias cut-off")
        if fc >= fs_out / 2:
            raise MachdynInputError(
                f"anti-alias cut-off {fc:g} Hz is not below the recording Nyquist "
                f"frequency {fs_out / 2:g} Hz", field="antialias_cutoff_hz",
                fix=f"use a cut-off of about 0.4 x fs_out = {0.4 * fs_out:g} Hz")
        if int(self.antialias_order) != self.antialias_order or not 1 <= self.antialias_order <= 16:
            raise MachdynInputError(f"anti-alias order must be an integer 1..16, got "
                                    f"{self.antialias_order!r}", field="antialias_order",
                                    fix="e.g. 8")
        if self.antialias_kind not in ("elliptic", "butterworth"):
            raise MachdynInputError(f"unknown anti-alias kind {self.antialias_kind!r}",
                                    field="antialias_kind", fix="use 'elliptic' or 'butterworth'")
        if self.antialias_kind == "elliptic":
            _positive(self.antialias_ripple_db, "antialias_ripple_db", "pass-band ripple")
            _positive(self.antialias_stopband_db, "antialias_stopband_db", "stop-band attenuation")
        _positive(self.sensor_resonance_hz, "sensor_resonance_hz", "sensor resonance",
                  allow_none=True)
        z = float(self.sensor_damping_ratio)
        if not math.isfinite(z) or not 0 < z < 1:
            raise MachdynInputError(f"sensor damping ratio must be in (0, 1), got {z!r}",
                                    field="sensor_damping_ratio", fix="e.g. 0.02")
        _positive(self.highpass_hz, "highpass_hz", "high-pass corner", allow_none=True)
        _non_negative(self.noise_rms, "noise_rms", "white noise RMS")
        _non_negative(self.pink_noise_rms, "pink_noise_rms", "1/f noise RMS")
        if self.adc_bits is not None:
            if self.full_scale is None:
                raise MachdynInputError("adc_bits given without full_scale", field="full_scale",
                                        fix="give the ADC range +/- full_scale in the channel unit")
            quantise(np.zeros(1), self.adc_bits, self.full_scale)  # validates both
        if int(self.seed) != self.seed:
            raise MachdynInputError(f"seed must be an integer, got {self.seed!r}", field="seed",
                                    fix="e.g. seed=0")

    # ---------------------------------------------------------------- construction
    @classmethod
    def from_params(cls, table, prefix: str, *, seed: int | None = None) -> "AcquisitionChain":
        """Build the chain of one channel from the bench parameter table.

        Parameters
        ----------
        table : machdyn.params.ParamTable
            The bench table. Reads ``fs_recording`` and ``<prefix>_sensor_resonance``,
            ``<prefix>_sensor_damping``, ``<prefix>_highpass``,
            ``<prefix>_antialias_cutoff``, ``<prefix>_antialias_order``,
            ``<prefix>_antialias_ripple_db``, ``<prefix>_antialias_stopband_db``,
            ``<prefix>_noise_rms``, ``<prefix>_pink_noise_rms``, ``<prefix>_adc_bits``,
            ``<prefix>_full_scale`` and ``<prefix>_seed``.
        prefix : str
            Channel prefix, e.g. ``"case_acc"`` or ``"member_acc"``.
        seed : int, optional
            Overrides ``<prefix>_seed``.

        Returns
        -------
        AcquisitionChain
            Elliptic anti-alias filter, unit m/s^2.
        """
        def get(key):
            sym = f"{prefix}_{key}"
            if sym not in table:
                raise MachdynInputError(f"missing bench parameter '{sym}'",
                                        file=getattr(table, "path", None), field=f"values.{sym}",
                                        fix="add it {value, unit, source} to the bench table")
            return table[sym]

        if "fs_recording" not in table:
            raise MachdynInputError("missing bench parameter 'fs_recording'",
                                    file=getattr(table, "path", None),
                                    field="values.fs_recording", fix="add the recording rate")
        return cls(fs_out_hz=table["fs_recording"],
                   antialias_cutoff_hz=get("antialias_cutoff"),
                   antialias_order=int(get("antialias_order")),
                   antialias_kind="elliptic",
                   antialias_ripple_db=get("antialias_ripple_db"),
                   antialias_stopband_db=get("antialias_stopband_db"),
                   sensor_resonance_hz=get("sensor_resonance"),
                   sensor_damping_ratio=get("sensor_damping"),
                   highpass_hz=get("highpass"),
                   noise_rms=get("noise_rms"), pink_noise_rms=get("pink_noise_rms"),
                   adc_bits=int(get("adc_bits")), full_scale=get("full_scale"),
                   seed=int(get("seed")) if seed is None else int(seed), unit="m/s^2")

    # ---------------------------------------------------------------- filters
    def sos(self, fs_in_hz: float) -> np.ndarray:
        """Second-order sections of sensor + high-pass + anti-alias filter at ``fs_in_hz``.

        Parameters
        ----------
        fs_in_hz : float
            Simulation rate, Hz (> 2 x anti-alias cut-off).

        Returns
        -------
        ndarray
            ``(n_sections, 6)``, for ``scipy.signal.sosfilt``.
        """
        fs_in = _positive(fs_in_hz, "fs_in_hz", "simulation sample rate")
        if fs_in in self._sos_cache:
            return self._sos_cache[fs_in]
        if self.antialias_cutoff_hz >= fs_in / 2:
            raise MachdynInputError(
                f"anti-alias cut-off {self.antialias_cutoff_hz:g} Hz is above the simulation "
                f"Nyquist frequency {fs_in / 2:g} Hz", field="fs_in_hz",
                fix="simulate at a higher rate (an integer multiple of fs_out)")
        if self.antialias_kind == "elliptic":
            aa = _sig.ellip(int(self.antialias_order), self.antialias_ripple_db,
                            self.antialias_stopband_db, self.antialias_cutoff_hz,
                            btype="low", fs=fs_in, output="sos")
        else:
            aa = _sig.butter(int(self.antialias_order), self.antialias_cutoff_hz, btype="low",
                             fs=fs_in, output="sos")
        # sensor and high-pass: zero-order-hold equivalents, one section each: exact
        # poles (resonance frequency and damping kept for any fs_in), in-band gain
        # error <= 1 - sinc(f / fs_in)
        front = []
        if self.sensor_resonance_hz is not None:
            front.append(_zoh_section(*_sensor_ss(self.sensor_resonance_hz,
                                                  self.sensor_damping_ratio), 1.0 / fs_in))
        if self.highpass_hz is not None:
            front.append(_zoh_section(*_highpass_ss(self.highpass_hz), 1.0 / fs_in))
        sos = np.vstack(front + [aa])
        self._sos_cache[fs_in] = sos
        return sos

    def frequency_response(self, frequency_hz, fs_in_hz: float) -> np.ndarray:
        """Realised complex response of the analogue stages (sensor, high-pass, anti-alias).

        Parameters
        ----------
        frequency_hz : array_like
            Frequencies, Hz (< fs_in / 2).
        fs_in_hz : float
            Simulation rate the chain is realised at, Hz.

        Returns
        -------
        ndarray of complex
            Dimensionless gain (recorded / true) of a sine at each frequency, before
            sampling, convention ``e^{+i 2 pi f t}``.
        """
        f = np.atleast_1d(np.asarray(frequency_hz, dtype=float))
        _, h = _sig.sosfreqz(self.sos(fs_in_hz), worN=f, fs=float(fs_in_hz))
        return h

    def alias_protection_db(self, fs_in_hz: float, n_grid: int = 20000) -> float:
        """Smallest attenuation, dB, of any frequency that aliases into ``[0, fc]``.

        Parameters
        ----------
        fs_in_hz : float
            Simulation rate, Hz.
        n_grid : int
            Grid points between ``fs_out - fc`` and ``fs_in / 2``.

        Returns
        -------
        float
            ``-20 log10 max |H(f)|`` over ``fs_out - fc <= f <= fs_in / 2`` (the
            frequencies that fold onto the pass band when sampled at ``fs_out``).
        """
        f_lo = self.fs_out_hz - self.antialias_cutoff_hz
        f = np.linspace(f_lo, fs_in_hz / 2, n_grid)
        return float(-20 * np.log10(np.max(np.abs(self.frequency_response(f, fs_in_hz)))))

    # ---------------------------------------------------------------- recording
    def record(self, signal, fs_in_hz: float, *, seed: int | None = None):
        """Record a true physical signal through the chain.

        Parameters
        ----------
        signal : array_like
            True signal at the simulation rate (e.g. case acceleration, m/s^2), 1-D.
        fs_in_hz : float
            Its sample rate, Hz; must be an integer multiple of ``fs_out_hz``.
        seed : int, optional
            Noise seed (default: the chain's ``seed``). Same seed -> identical samples.

        Returns
        -------
        samples : ndarray
            Recorded channel at ``fs_out_hz``, channel unit; sample ``k`` is at time
            ``k / fs_out`` (the first input sample's time is 0).
        fs_out_hz : float
            Recording rate, Hz.
        info : AcquisitionInfo
            Clipping count, LSB, realised noise RMS, alias protection, seed.

        Warns
        -----
        ClippingWarning
            When samples exceed the ADC range (they are clipped and counted).

        Raises
        ------
        MachdynInputError
            Non-finite or too short signal; ``fs_in / fs_out`` not an integer.
        """
        x = np.asarray(signal, dtype=float)
        if x.ndim != 1:
            raise MachdynInputError(f"signal must be 1-D, got shape {x.shape}", field="signal",
                                    fix="record one channel at a time")
        bad = ~np.isfinite(x)
        if bad.any():
            raise MachdynInputError(f"signal is not finite at sample {int(np.argmax(bad))}",
                                    field="signal", fix="check the simulation output")
        d = decimation_factor(fs_in_hz, self.fs_out_hz)
        if x.size < 2 * d:
            raise MachdynInputError(f"signal has {x.size} samples, fewer than 2 recorded "
                                    f"samples (decimation {d})", field="signal",
                                    fix="simulate longer")
        seed = self.seed if seed is None else seed
        if int(seed) != seed:
            raise MachdynInputError(f"seed must be an integer, got {seed!r}", field="seed",
                                    fix="e.g. seed=0")
        seed = int(seed)
        sos = self.sos(fs_in_hz)
        # start in steady state for a constant input x[0] (instrument switched on long
        # before the record starts): no start-up transient of filters or AC coupling
        y, _ = _sig.sosfilt(sos, x, zi=_sig.sosfilt_zi(sos) * x[0])
        y = y[::d].copy()
        n = y.size
        white_rng, pink_rng = (np.random.default_rng(s)
                               for s in np.random.SeedSequence(seed).spawn(2))
        white_rms = pink_rms = 0.0
        if self.noise_rms > 0:
            w = white_rng.normal(0.0, self.noise_rms, n)
            white_rms = float(np.sqrt(np.mean(w * w)))
            y += w
        if self.pink_noise_rms > 0:
            y += _pink(pink_rng, n, self.pink_noise_rms)
            pink_rms = float(self.pink_noise_rms)
        n_clipped, lsb, q_rms = 0, None, 0.0
        if self.adc_bits is not None:
            y, n_clipped, lsb = quantise(y, self.adc_bits, self.full_scale)
            q_rms = lsb / math.sqrt(12.0)
            if n_clipped:
                warnings.warn(
                    f"{n_clipped} of {n} samples ({100 * n_clipped / n:.3g} %) exceeded the ADC "
                    f"range +/-{self.full_scale:g} {self.unit} and were clipped; raise "
                    "full_scale", ClippingWarning, stacklevel=2)
        info = AcquisitionInfo(
            fs_in_hz=float(fs_in_hz), fs_out_hz=float(self.fs_out_hz), decimation_factor=d,
            n_samples=n, n_clipped=n_clipped, lsb=lsb, quantisation_noise_rms=q_rms,
            white_noise_rms=white_rms, pink_noise_rms=pink_rms,
            effective_noise_rms=float(math.sqrt(white_rms ** 2 + pink_rms ** 2 + q_rms ** 2)),
            alias_protection_db=self.alias_protection_db(fs_in_hz), seed=seed, unit=self.unit)
        return y, float(self.fs_out_hz), info
