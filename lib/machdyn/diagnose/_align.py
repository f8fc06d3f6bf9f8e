"""Align a simulated channel with a recorded one: to the machine cycle, or in time.

Cycle alignment (:func:`align_to_cycle`) — both signals are resampled to cycle angle with
the signal layer's band-limited resampler (:func:`machdyn.signal.angle_resample`, driven by
the tach edges or a constant speed), cut into cycles, and band-limited to the *analysis
orders* every cycle keeps in full: the anti-alias low-pass of the resampler sits at
``samples_per_cycle / 2 * f_min`` Hz, i.e. at order ``samples_per_cycle / 2 * f_min / f``
in a cycle of frequency ``f``, so orders ``1 ... ceil(samples_per_cycle / 2 * f_min / f_max) - 1``
(and at most the band of interest) survive in every cycle; higher orders are removed from
both signals so that the filter itself can never look like a mismatch.

The model's cycle start and the tach's are unknown relative to each other in general, so
the angle offset between the two TSAs is estimated (circular cross-correlation over the
analysis orders, refined by Newton's method on the trigonometric polynomial — sub-sample;
searched over the whole cycle unless ``max_offset_deg`` bounds it) and the model cycles
are shifted by it (Fourier shift, exact for the band-limited cycles). Convention:
``recorded(theta) ~ simulated(theta - offset)``.

Time alignment (:func:`align_in_time`) — for recordings without a cycle: an optional lag
estimate and a block structure (equal blocks of the residual) for block-bootstrap
statistics.
"""
from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from machdyn.errors import MachdynInputError
from machdyn.signal import angle_resample, tach_edge_times

__all__ = ["CycleAlignment", "TimeAlignment", "align_to_cycle", "align_in_time",
           "align_recording", "MIN_CYCLES", "MAX_DEFAULT_SAMPLES_PER_CYCLE"]

#: Fewest cycles a diagnosis accepts by default: the sign-flip null then has 2**16 patterns
#: and the per-angle noise floor rests on 15 degrees of freedom (relative uncertainty
#: 1/sqrt(2*15) = 18 %). Fewer cycles make the noise floor itself unreliable.
MIN_CYCLES = 16
#: Cap on the default angle grid (the band of interest or the sample rate set it otherwise).
MAX_DEFAULT_SAMPLES_PER_CYCLE = 1024


@dataclass(frozen=True)
class CycleAlignment:
    """Recorded and simulated signal cut into machine cycles on a common angle grid.

    Attributes
    ----------
    recorded_cycles : ndarray, shape (n_cycles, samples_per_cycle)
        Recorded signal per cycle (rows) at ``angle_deg``, band-limited to orders
        ``0 ... max_order``, unit of the recording.
    simulated_cycles : ndarray, shape (n_model_cycles, samples_per_cycle)
        Model signal per cycle, same band, shifted by ``offset_deg`` when
        ``offset_applied``. One row for a deterministic model; several rows when the model
        has run-to-run scatter (their scatter enters the noise floor).
    angle_deg : ndarray, shape (samples_per_cycle,)
        Cycle angle of each column, deg, 0 at the tach edge / cycle start.
    cycle_start_s : ndarray, shape (n_cycles,)
        Time of angle 0 of each recorded cycle, s from the first sample.
    sample_times_s : ndarray, shape (n_cycles, samples_per_cycle)
        Time of each angle sample, s.
    cycle_frequency_hz : float
        Mean cycle frequency (cycles / s).
    cycle_frequency_range_hz : tuple of float
        Slowest and fastest cycle, Hz.
    fs_hz : float
        Sample rate of the recording, Hz.
    max_order : int
        Highest order kept (events per cycle).
    analysis_orders : ndarray of int
        Orders the statistics test (``1 ... max_order`` by default, restricted to the band
        of interest; order 0 only with ``include_dc``).
    offset_deg : float
        Estimated model-to-recording angle offset, deg: ``recorded(theta) ~
        simulated(theta - offset_deg)``; in (-180, 180].
    offset_std_deg : float
        Its standard error from the cycle-to-cycle scatter (linearised), deg; NaN when the
        model has no content in the analysis band or the offset was not estimated.
    offset_applied : bool
        Whether ``simulated_cycles`` are shifted by ``offset_deg``.
    cycles_per_rev : float
        Machine cycles per tach/speed revolution.
    anti_alias_cutoff_hz : float or None
        Cut-off of the resampler's low-pass, Hz.
    """

    recorded_cycles: np.ndarray
    simulated_cycles: np.ndarray
    angle_deg: np.ndarray
    cycle_start_s: np.ndarray
    sample_times_s: np.ndarray
    cycle_frequency_hz: float
    cycle_frequency_range_hz: tuple
    fs_hz: float
    max_order: int
    analysis_orders: np.ndarray
    offset_deg: float
    offset_std_deg: float
    offset_applied: bool
    cycles_per_rev: float
    anti_alias_cutoff_hz: float | None

    @property
    def n_cycles(self) -> int:
        """Number of recorded cycles."""
        return int(self.recorded_cycles.shape[0])

    @property
    def samples_per_cycle(self) -> int:
        """Angle samples per cycle."""
        return int(self.recorded_cycles.shape[1])

    @property
    def recorded_tsa(self) -> np.ndarray:
        """Time-synchronous average of the recorded cycles, unit of the recording."""
        return self.recorded_cycles.mean(axis=0)

    @property
    def simulated_tsa(self) -> np.ndarray:
        """Average of the model cycles, unit of the recording."""
        return self.simulated_cycles.mean(axis=0)

    @property
    def residual_tsa(self) -> np.ndarray:
        """``recorded_tsa - simulated_tsa`` per angle sample, unit of the recording."""
        return self.recorded_tsa - self.simulated_tsa

    @property
    def noise_floor(self) -> np.ndarray:
        """Standard error of ``residual_tsa`` per angle sample, unit of the recording.

        ``sqrt(s_rec**2 / N + s_sim**2 / N_sim)``: ``s`` is the cycle-to-cycle standard
        deviation (ddof 1) at that angle; the model term only when it has several cycles.
        """
        var = self.recorded_cycles.var(axis=0, ddof=1) / self.n_cycles
        n_sim = self.simulated_cycles.shape[0]
        if n_sim > 1:
            var = var + self.simulated_cycles.var(axis=0, ddof=1) / n_sim
        return np.sqrt(var)

    @property
    def cycle_time_s(self) -> np.ndarray:
        """Time from the cycle start of each angle sample at the mean speed, s."""
        return self.angle_deg / 360.0 / self.cycle_frequency_hz

    @property
    def nrmse(self) -> float:
        """NRMSE of the cycle-averaged signals (see :func:`machdyn.diagnose.nrmse`)."""
        from ._metrics import nrmse
        return nrmse(self.recorded_tsa, self.simulated_tsa)

    def subset(self, cycles) -> "CycleAlignment":
        """The same alignment restricted to some recorded cycles (e.g. held-out cycles).

        Parameters
        ----------
        cycles : array_like of int or bool
            Indices (or mask) of the recorded cycles to keep; model cycles are kept whole
            (a deterministic model has one).

        Returns
        -------
        CycleAlignment
            Offset and band unchanged (not re-estimated).
        """
        idx = np.arange(self.n_cycles)[np.asarray(cycles)]
        if idx.size < 2:
            raise MachdynInputError(f"subset keeps {idx.size} cycles, need at least 2",
                                    field="cycles", fix="keep at least two cycles")
        return replace(self, recorded_cycles=self.recorded_cycles[idx],
                       cycle_start_s=self.cycle_start_s[idx],
                       sample_times_s=self.sample_times_s[idx])


@dataclass(frozen=True)
class TimeAlignment:
    """Recorded and simulated signal on a common time base (no cycle).

    Attributes
    ----------
    recorded, simulated : ndarray, shape (n,)
        The overlapping samples after removing the lag, unit of the recording.
    time_s : ndarray, shape (n,)
        Time of each kept recorded sample, s from the first recorded sample.
    fs_hz : float
        Sample rate, Hz.
    lag_s : float
        Estimated lag, s: ``recorded(t) ~ simulated(t - lag_s)`` (0 when not estimated).
    block_length : int
        Samples per block of the block structure.

    Notes
    -----
    :attr:`residual_blocks` cuts ``recorded - simulated`` into ``n_blocks`` equal blocks
    (the tail that does not fill a block is dropped there): blocks long compared with
    the residual's correlation time are nearly independent, so later statistics can
    resample them.
    """

    recorded: np.ndarray
    simulated: np.ndarray
    time_s: np.ndarray
    fs_hz: float
    lag_s: float
    block_length: int

    @property
    def residual(self) -> np.ndarray:
        """``recorded - simulated`` per sample, unit of the recording."""
        return self.recorded - self.simulated

    @property
    def n_blocks(self) -> int:
        """Number of full blocks."""
        return int(self.recorded.size // self.block_length)

    @property
    def residual_blocks(self) -> np.ndarray:
        """Residual cut into blocks, shape (n_blocks, block_length)."""
        n = self.n_blocks * self.block_length
        return self.residual[:n].reshape(self.n_blocks, self.block_length)

    @property
    def nrmse(self) -> float:
        """Raw-sample NRMSE (no cycle), see :func:`machdyn.diagnose.nrmse`."""
        from ._metrics import nrmse
        return nrmse(self.recorded, self.simulated)


# ------------------------------------------------------------------------------------
# input checks
# ------------------------------------------------------------------------------------
def _signal(x, field: str, *, ndim=(1,)) -> np.ndarray:
    arr = np.asarray(x, dtype=float)
    if arr.ndim not in ndim:
        raise MachdynInputError(f"expected {' or '.join(f'{d}-D' for d in ndim)} samples, "
                                f"got shape {arr.shape}", field=field,
                                fix="pass one channel as an array of samples")
    if arr.size < 2:
        raise MachdynInputError(f"{arr.size} samples", field=field, fix="pass a longer record")
    bad = int(np.count_nonzero(~np.isfinite(arr)))
    if bad:
        raise MachdynInputError(f"{bad} NaN/inf samples", field=field,
                                fix="remove or interpolate the non-finite samples (or cut the "
                                    "record to a finite stretch) before diagnosing")
    return arr


def _positive(value, field: str, fix: str) -> float:
    v = float(value)
    if not (np.isfinite(v) and v > 0):
        raise MachdynInputError(f"must be a positive number, got {value!r}", field=field, fix=fix)
    return v


def _band(band_hz, fs: float):
    """(lo, hi) band of interest in Hz or None; checks fs >= 2 hi."""
    if band_hz is None:
        return None
    b = np.atleast_1d(np.asarray(band_hz, dtype=float))
    lo, hi = (0.0, float(b[0])) if b.size == 1 else (float(b[0]), float(b[1]))
    if b.size > 2 or not (np.isfinite(lo) and np.isfinite(hi) and 0 <= lo < hi):
        raise MachdynInputError(f"band of interest {band_hz!r} is not (lo, hi) with 0 <= lo < hi Hz",
                                field="band_hz", fix="pass e.g. band_hz=(0, 2000.0) or band_hz=2000.0")
    if fs < 2.0 * hi:
        raise MachdynInputError(
            f"sample rate {fs:g} Hz is below twice the band of interest ({hi:g} Hz): content up "
            "to that frequency is not in the recording (aliased or filtered)", field="fs_hz",
            fix=f"record at >= {2 * hi:g} Hz, or lower band_hz to <= {fs / 2:g} Hz")
    return lo, hi


def _cycle_layout(cycles_per_rev) -> tuple[int, int]:
    """(cycles per rev k, revs per cycle m), one of them 1."""
    c = float(cycles_per_rev)
    if c >= 1 and abs(c - round(c)) < 1e-9:
        return int(round(c)), 1
    if 0 < c < 1 and abs(1 / c - round(1 / c)) < 1e-6:
        return 1, int(round(1 / c))
    raise MachdynInputError(f"cycles_per_rev={cycles_per_rev!r} is neither an integer nor "
                            "1/integer", field="cycles_per_rev",
                            fix="e.g. 1 (cam: one cycle per revolution), 2, or 0.5 (one cycle "
                                "every two revolutions)")


def _too_few(n_cycles: int, min_cycles: int, f_cycle: float, field: str):
    need_s = min_cycles / f_cycle
    raise MachdynInputError(
        f"the record holds {n_cycles} full cycle(s) at {f_cycle:.4g} cycles/s; the diagnosis "
        f"needs at least {min_cycles} (the noise floor is the cycle-to-cycle scatter)",
        field=field, fix=f"record at least {need_s:.3g} s ({min_cycles} cycles), or lower "
                         f"min_cycles (>= 2) knowingly")


# ------------------------------------------------------------------------------------
# order-domain helpers
# ------------------------------------------------------------------------------------
def _lowpass_orders(cycles: np.ndarray, max_order: int) -> np.ndarray:
    """Keep orders 0..max_order of each row (ideal low-pass in the cycle's DFT)."""
    spec = np.fft.rfft(cycles, axis=-1)
    spec[..., max_order + 1:] = 0.0
    return np.fft.irfft(spec, n=cycles.shape[-1], axis=-1)


def _resample_cycle(cycles: np.ndarray, n: int) -> np.ndarray:
    """Band-limited resampling of periodic rows to ``n`` samples per cycle."""
    m = cycles.shape[-1]
    if m == n:
        return cycles.copy()
    spec = np.fft.rfft(cycles, axis=-1)
    keep = min(spec.shape[-1], n // 2 + 1)
    out = np.zeros(cycles.shape[:-1] + (n // 2 + 1,), dtype=complex)
    out[..., :keep] = spec[..., :keep]
    if m % 2 == 0 and keep == m // 2 + 1 and n > m:
        out[..., keep - 1] *= 0.5          # split the old Nyquist bin between +-
    return np.fft.irfft(out, n=n, axis=-1) * (n / m)


def _shift_cycles(cycles: np.ndarray, shift_rad: float) -> np.ndarray:
    """x(theta) -> x(theta - shift) for periodic band-limited rows (Fourier shift)."""
    n = cycles.shape[-1]
    k = np.arange(n // 2 + 1)
    spec = np.fft.rfft(cycles, axis=-1) * np.exp(-1j * k * shift_rad)
    if n % 2 == 0:
        spec[..., -1] = spec[..., -1].real      # keep the Nyquist bin real
    return np.fft.irfft(spec, n=n, axis=-1)


def _estimate_offset(rec: np.ndarray, sim: np.ndarray, orders: np.ndarray,
                     max_offset_deg: float | None):
    """Angle offset phi (rad) maximising the circular cross-correlation; and its std.

    ``rec`` (N, M) recorded cycles, ``sim`` (M,) model TSA. Maximises
    ``c(phi) = Re sum_k R_k conj(S_k) exp(i k phi)`` (``recorded(theta) = sim(theta - phi)``
    gives ``R_k = S_k exp(-i k phi)``) over the analysis orders: coarse grid (8x zero-padded
    inverse FFT) inside the bound, then Newton on the trigonometric polynomial.
    """
    m = rec.shape[1]
    r_spec = np.fft.rfft(rec.mean(axis=0))[orders]
    s_spec = np.fft.rfft(sim)[orders]
    if not np.any(np.abs(s_spec) > 0):
        return 0.0, float("nan")
    phi, p, weight, k = _offset_maximum(r_spec, s_spec, orders, m, max_offset_deg)
    # linearised standard error: d(c')/dR in the direction of each cycle's deviation
    e = np.exp(1j * k * phi)
    d2 = np.sum(weight * np.real(-(k ** 2) * p * e))
    dev = np.fft.rfft(rec - rec.mean(axis=0), axis=1)[:, orders]
    dfd = np.sum(weight * np.real(1j * k * dev * np.conj(s_spec) * e), axis=1)
    n = rec.shape[0]
    var_f = np.sum(dfd ** 2) / (n * (n - 1))
    std = float(np.sqrt(var_f) / abs(d2)) if d2 < 0 else float("nan")
    return float(np.angle(np.exp(1j * phi))), std


def refine_offset(recorded_tsa, model_cycle, orders, max_offset_deg: float) -> float:
    """Angle shift (rad) that best aligns a model cycle with a recorded TSA, within a bound.

    The same estimator as the alignment's offset (maximum of the circular cross-correlation
    over ``orders``, Newton on the trigonometric polynomial), for re-aligning an *edited*
    model: the alignment's offset is estimated once against the base model, and a model
    that lacks physics biases it (paper 1's model against a recording with the 283 Hz tool:
    0.46 deg, i.e. 16 deg of phase at order 34). Shift the model cycle by the result with
    :func:`_shift_cycles` (``recorded(theta) ~ model(theta - shift)``).

    Parameters
    ----------
    recorded_tsa, model_cycle : ndarray, shape (M,)
        On the same angle grid (unit of the channel).
    orders : ndarray of int
        Orders used.
    max_offset_deg : float
        Bound on the shift, deg.

    Returns
    -------
    float
        Shift, rad (0 when the model has no content in ``orders``).
    """
    m = np.asarray(recorded_tsa).size
    r_spec = np.fft.rfft(recorded_tsa)[orders]
    s_spec = np.fft.rfft(model_cycle)[orders]
    if not np.any(np.abs(s_spec) > 0):
        return 0.0
    return float(np.angle(np.exp(1j * _offset_maximum(r_spec, s_spec, orders, m,
                                                      max_offset_deg)[0])))


def _offset_maximum(r_spec, s_spec, orders, m, max_offset_deg):
    """Maximum of c(phi) = Re sum_k w_k R_k conj(S_k) exp(i k phi): (phi, p, w, k)."""
    p = r_spec * np.conj(s_spec)
    weight = np.where(orders == 0, 1.0, 2.0)
    k = orders.astype(float)
    n_grid = 8 * m
    grid = np.zeros(n_grid, dtype=complex)
    np.add.at(grid, orders % n_grid, weight * p)
    c_grid = np.real(np.fft.ifft(grid) * n_grid)          # c at phi_j = 2 pi j / n_grid
    phi_grid = 2 * np.pi * np.arange(n_grid) / n_grid
    wrapped = np.angle(np.exp(1j * phi_grid))
    if max_offset_deg is not None:
        bound = np.deg2rad(float(max_offset_deg))
        c_grid = np.where(np.abs(wrapped) <= bound, c_grid, -np.inf)
    phi = wrapped[int(np.argmax(c_grid))]
    for _ in range(20):
        e = np.exp(1j * k * phi)
        d1 = np.sum(weight * np.real(1j * k * p * e))
        d2 = np.sum(weight * np.real(-(k ** 2) * p * e))
        if d2 >= 0:
            break
        step = -d1 / d2
        phi += step
        if abs(step) < 1e-12:
            break
    if max_offset_deg is not None:
        phi = float(np.clip(phi, -bound, bound))
    return phi, p, weight, k


# ------------------------------------------------------------------------------------
# cycle alignment
# ------------------------------------------------------------------------------------
def align_to_cycle(recorded, simulated, fs_hz: float, *, speed_hz: float | None = None,
                   tach=None, tach_times_s=None, samples_per_cycle: int | None = None,
                   cycles_per_rev: float = 1, simulated_domain: str = "time",
                   band_hz=None, estimate_offset: bool = True,
                   max_offset_deg: float | None = None, include_dc: bool = False,
                   min_cycles: int = MIN_CYCLES) -> CycleAlignment:
    """Resample a recorded and a simulated channel to cycle angle and cut them into cycles.

    Parameters
    ----------
    recorded : array_like, shape (n,)
        Recorded channel, sampled at ``fs_hz``, sample 0 at t = 0 (SI unit, e.g. m/s**2).
    simulated : array_like
        The model's prediction of that channel, same unit. ``simulated_domain="time"``: a
        time series on the recording's time base (shape (n,), resampled with the same tach
        / speed). ``"cycle"``: one cycle ``(m,)`` or several ``(n_model_cycles, m)`` at ``m``
        equal angle steps from the model's cycle start (any ``m``; band-limited
        resampling to ``samples_per_cycle``).
    fs_hz : float
        Sample rate of the recording, Hz.
    speed_hz : float, optional
        Constant shaft speed, rev/s (Hz). Exactly one of ``speed_hz``, ``tach``,
        ``tach_times_s``.
    tach : array_like, optional
        Once-per-revolution tach signal, shape (n,) (edges by
        :func:`machdyn.signal.tach_edge_times`).
    tach_times_s : array_like, optional
        Tach edge times, s.
    samples_per_cycle : int, optional
        Angle samples per cycle (even). Default: enough for the band of interest
        (``>= 2.2 band_hi / f_min``), else ``floor(fs / f_max)`` capped at
        :data:`MAX_DEFAULT_SAMPLES_PER_CYCLE`.
    cycles_per_rev : float
        Machine cycles per revolution of the tach/speed: an integer, or 1/integer when a
        cycle spans several revolutions (default 1).
    simulated_domain : {"time", "cycle"}
        How ``simulated`` is given (above).
    band_hz : float or (float, float), optional
        Band of interest, Hz (upper edge, or (lo, hi)). The sample rate must be at least
        twice its upper edge and the angle grid must resolve it; only orders inside it are
        tested.
    estimate_offset : bool
        Estimate and remove the model-to-recording angle offset (default True).
    max_offset_deg : float, optional
        Bound of the offset search, deg (default: the whole cycle — the tach's phase
        relative to the model's cycle start is unknown in general).
    include_dc : bool
        Test order 0 too (default False: a constant offset is usually a sensor bias).
    min_cycles : int
        Fewest full cycles accepted (default :data:`MIN_CYCLES` = 16; at least 2).

    Returns
    -------
    CycleAlignment

    Raises
    ------
    MachdynInputError
        NaN/inf samples; no or two speed sources; a record shorter than ``min_cycles``
        cycles; a sample rate below twice the band of interest; an angle grid too coarse
        for the band; a simulated series not on the recording's time base.
    """
    fs = _positive(fs_hz, "fs_hz", "give the sample rate in Hz, e.g. 10000.0")
    rec = _signal(recorded, "recorded")
    if simulated_domain not in ("time", "cycle"):
        raise MachdynInputError(f"unknown simulated_domain {simulated_domain!r}",
                                field="simulated_domain", fix="use 'time' or 'cycle'")
    sim = _signal(simulated, "simulated", ndim=(1,) if simulated_domain == "time" else (1, 2))
    if simulated_domain == "time" and sim.shape != rec.shape:
        raise MachdynInputError(
            f"simulated series has {sim.size} samples, the recording {rec.size}: a time-domain "
            "model must be on the recording's time base", field="simulated",
            fix="simulate over the recording's time vector, or pass one model cycle with "
                "simulated_domain='cycle'")
    band = _band(band_hz, fs)
    n_sources = sum(v is not None for v in (speed_hz, tach, tach_times_s))
    if n_sources == 0:
        raise MachdynInputError(
            "no speed or tach given: a cycle alignment needs the machine's cycle", field="speed_hz",
            fix="pass speed_hz (rev/s), tach (the once-per-rev channel) or tach_times_s; for a "
                "recording without a cycle use align_in_time")
    if n_sources > 1:
        raise MachdynInputError("give exactly one of speed_hz, tach, tach_times_s",
                                field="speed_hz", fix="drop all but one speed source")
    min_cycles = int(min_cycles)
    if min_cycles < 2:
        raise MachdynInputError(f"min_cycles={min_cycles} < 2", field="min_cycles",
                                fix="the noise floor needs at least 2 cycles")
    k_per_rev, revs_per_cycle = _cycle_layout(cycles_per_rev)
    t_end = (rec.size - 1) / fs

    # revolution edges -> cycle count and speed range, checked before resampling
    if tach is not None:
        tach_arr = _signal(tach, "tach")
        if tach_arr.shape != rec.shape:
            raise MachdynInputError(f"tach has {tach_arr.size} samples, the recording {rec.size}",
                                    field="tach", fix="pass the tach channel of the same recording")
        tach_times_s = tach_edge_times(tach_arr, fs)
        src_field = "tach"
    else:
        src_field = "tach_times_s" if tach_times_s is not None else "speed_hz"
    if tach_times_s is not None:
        edges = np.asarray(tach_times_s, dtype=float)
        if edges.ndim != 1 or not np.all(np.isfinite(edges)):
            raise MachdynInputError("tach edge times must be a finite 1-D array", field=src_field,
                                    fix="pass edge times in s (tach_edge_times)")
        edges = edges[(edges >= 0) & (edges <= t_end)]
        n_rev = max(edges.size - 1, 0)
        durations = np.diff(edges) if n_rev else np.array([np.inf])
        if n_rev and np.any(durations <= 0):
            raise MachdynInputError("tach edge times are not strictly increasing", field=src_field,
                                    fix="sort them / remove duplicate edges")
        f_rev_min, f_rev_max = 1 / durations.max(), 1 / durations.min()
        f_rev_mean = n_rev / (edges[-1] - edges[0]) if n_rev else 0.0
    else:
        speed = _positive(speed_hz, "speed_hz", "give the shaft speed in rev/s (rpm / 60)")
        n_rev = int(np.floor(t_end * speed + 1e-12))
        f_rev_min = f_rev_max = f_rev_mean = speed
    n_cycles_avail = n_rev * k_per_rev // revs_per_cycle
    f_cyc_mean = f_rev_mean * k_per_rev / revs_per_cycle
    if n_cycles_avail < min_cycles:
        f_report = f_cyc_mean if f_cyc_mean > 0 else float("nan")
        if not np.isfinite(f_report):
            raise MachdynInputError(
                f"fewer than two tach edges in the record: not even one cycle", field=src_field,
                fix=f"record at least {min_cycles} cycles, and check the tach channel")
        _too_few(n_cycles_avail, min_cycles, f_report, src_field)
    f_cyc_min = f_rev_min * k_per_rev / revs_per_cycle
    f_cyc_max = f_rev_max * k_per_rev / revs_per_cycle

    # angle grid
    limit = int(np.floor(fs / f_cyc_max * (1 - 1e-9)))
    limit -= limit % 2
    if samples_per_cycle is None:
        if band is not None:
            spc = int(np.ceil(2.2 * band[1] / f_cyc_min))
            spc += spc % 2
            spc = min(max(spc, 16), limit)
        else:
            spc = min(limit, MAX_DEFAULT_SAMPLES_PER_CYCLE)
    else:
        spc = int(samples_per_cycle)
        if spc != samples_per_cycle or spc < 8:
            raise MachdynInputError(f"samples_per_cycle={samples_per_cycle!r}", field="samples_per_cycle",
                                    fix="pass an integer >= 8, e.g. 256")
    if spc % revs_per_cycle:
        raise MachdynInputError(f"samples_per_cycle={spc} not divisible by the {revs_per_cycle} "
                                "revolutions per cycle", field="samples_per_cycle",
                                fix=f"use a multiple of {revs_per_cycle}")
    if spc > limit:
        raise MachdynInputError(
            f"samples_per_cycle={spc} at up to {f_cyc_max:.4g} cycles/s needs fs >= "
            f"{spc * f_cyc_max:.6g} Hz, the record has {fs:.6g} Hz", field="samples_per_cycle",
            fix=f"use samples_per_cycle <= {limit}")
    spr = spc * k_per_rev // revs_per_cycle
    kw = dict(samples_per_rev=spr)
    if tach_times_s is not None:
        kw["tach_times_s"] = tach_times_s
    else:
        kw["speed_hz"] = speed_hz
    res_rec = angle_resample(rec, fs, **kw)

    def to_cycles(revs):
        if k_per_rev > 1:
            return revs.reshape(revs.shape[0] * k_per_rev, spc)
        n = (revs.shape[0] // revs_per_cycle) * revs_per_cycle
        return revs[:n].reshape(n // revs_per_cycle, spc)

    rec_cycles = to_cycles(res_rec.revolutions)
    times = to_cycles(res_rec.sample_times_s)
    cutoff = res_rec.anti_alias_cutoff_hz

    # orders every cycle keeps whole
    edge_order = (cutoff if cutoff is not None else fs / 2) / f_cyc_max
    max_order = min(int(np.ceil(edge_order * (1 - 1e-9))) - 1, spc // 2 - 1)
    lo_order = 0 if include_dc else 1
    if band is not None:
        band_top = int(np.floor(band[1] / f_cyc_mean + 1e-9))
        if band_top > max_order:
            raise MachdynInputError(
                f"the angle grid keeps orders up to {max_order} ({max_order * f_cyc_mean:.5g} Hz at "
                f"the mean speed), below the band of interest's {band[1]:g} Hz",
                field="samples_per_cycle",
                fix=f"use samples_per_cycle >= {int(np.ceil(2.2 * band[1] / f_cyc_min))} (or leave "
                    "it unset)")
        max_order = band_top
        lo_order = max(lo_order, int(np.ceil(band[0] / f_cyc_mean - 1e-9)))
    if max_order < max(lo_order, 1):
        raise MachdynInputError(f"no order left to test (max order {max_order})",
                                field="samples_per_cycle", fix="use a finer angle grid or a wider band")
    orders = np.arange(lo_order, max_order + 1)
    rec_cycles = _lowpass_orders(rec_cycles, max_order)

    if simulated_domain == "time":
        sim_cycles = to_cycles(angle_resample(sim, fs, **kw).revolutions)
    else:
        sim_cycles = _resample_cycle(np.atleast_2d(sim), spc)
    sim_cycles = _lowpass_orders(sim_cycles, max_order)

    offset, offset_std = 0.0, float("nan")
    if estimate_offset:
        offset, offset_std = _estimate_offset(rec_cycles, sim_cycles.mean(axis=0), orders,
                                              max_offset_deg)
        sim_cycles = _shift_cycles(sim_cycles, offset)
    return CycleAlignment(
        recorded_cycles=rec_cycles, simulated_cycles=sim_cycles,
        angle_deg=np.arange(spc) * 360.0 / spc, cycle_start_s=times[:, 0].copy(),
        sample_times_s=times, cycle_frequency_hz=float(f_cyc_mean),
        cycle_frequency_range_hz=(float(f_cyc_min), float(f_cyc_max)), fs_hz=fs,
        max_order=int(max_order), analysis_orders=orders,
        offset_deg=float(np.rad2deg(offset)), offset_std_deg=float(np.rad2deg(offset_std)),
        offset_applied=bool(estimate_offset), cycles_per_rev=float(cycles_per_rev),
        anti_alias_cutoff_hz=cutoff)


# ------------------------------------------------------------------------------------
# time alignment
# ------------------------------------------------------------------------------------
def align_in_time(recorded, simulated, fs_hz: float, *, max_lag_s: float = 0.0,
                  block_length_s: float | None = None, n_blocks: int = 32) -> TimeAlignment:
    """Align a simulated and a recorded channel in time (recordings without a cycle).

    Parameters
    ----------
    recorded, simulated : array_like, shape (n,)
        Recorded channel and model prediction on the same time base, same unit.
    fs_hz : float
        Sample rate, Hz.
    max_lag_s : float
        Search the lag in ``[-max_lag_s, max_lag_s]``, s, by cross-correlation with parabolic
        sub-sample refinement (default 0: no lag estimated). The non-overlapping ends are cut.
    block_length_s : float, optional
        Block length of the block structure, s (default: the record cut into ``n_blocks``).
    n_blocks : int
        Number of blocks when ``block_length_s`` is not given (default 32).

    Returns
    -------
    TimeAlignment
    """
    fs = _positive(fs_hz, "fs_hz", "give the sample rate in Hz")
    rec = _signal(recorded, "recorded")
    sim = _signal(simulated, "simulated")
    if sim.shape != rec.shape:
        raise MachdynInputError(f"simulated has {sim.size} samples, the recording {rec.size}",
                                field="simulated", fix="simulate over the recording's time vector")
    max_lag = int(np.floor(float(max_lag_s) * fs))
    lag = 0
    lag_s = 0.0
    if max_lag > 0:
        if max_lag >= rec.size // 2:
            raise MachdynInputError(f"max_lag_s={max_lag_s} is half the record or more",
                                    field="max_lag_s", fix="bound the lag well below the record length")
        n = rec.size
        nfft = int(2 ** np.ceil(np.log2(2 * n)))
        xc = np.fft.irfft(np.fft.rfft(rec - rec.mean(), nfft) *
                          np.conj(np.fft.rfft(sim - sim.mean(), nfft)), nfft)
        lags = np.arange(-max_lag, max_lag + 1)
        vals = xc[lags % nfft]
        i = int(np.argmax(vals))
        lag = int(lags[i])
        frac = 0.0
        if 0 < i < vals.size - 1:
            a, b, c = vals[i - 1], vals[i], vals[i + 1]
            den = a - 2 * b + c
            frac = 0.5 * (a - c) / den if den < 0 else 0.0
        lag_s = (lag + frac) / fs
    if lag > 0:
        rec_k, sim_k, t0 = rec[lag:], sim[:-lag], lag
    elif lag < 0:
        rec_k, sim_k, t0 = rec[:lag], sim[-lag:], 0
    else:
        rec_k, sim_k, t0 = rec, sim, 0
    if block_length_s is None:
        if int(n_blocks) < 2:
            raise MachdynInputError(f"n_blocks={n_blocks}", field="n_blocks", fix="use >= 2 blocks")
        block = rec_k.size // int(n_blocks)
    else:
        block = int(round(_positive(block_length_s, "block_length_s", "give a block length in s") * fs))
    if block < 2 or rec_k.size // block < 2:
        raise MachdynInputError(f"block of {block} samples leaves fewer than 2 blocks in "
                                f"{rec_k.size} samples", field="block_length_s",
                                fix="use shorter blocks or a longer record")
    t = (t0 + np.arange(rec_k.size)) / fs
    return TimeAlignment(rec_k.copy(), sim_k.copy(), t, fs, float(lag_s), int(block))


def align_recording(recording, channel: str, simulated, **kwargs):
    """Align a model prediction with one channel of a :class:`machdyn.io.Recording`.

    Uses the recording's tach channel when it has one, else its constant speed, else (no
    cycle declared) :func:`align_in_time`.

    Parameters
    ----------
    recording : machdyn.io.Recording
        The recording (SI units).
    channel : str
        Name of the recorded channel the model predicts.
    simulated : array_like
        The prediction (see :func:`align_to_cycle` / :func:`align_in_time`), in the
        channel's SI unit.
    **kwargs
        ``simulated_unit`` / ``simulated_dof`` (checked against the channel's unit and dof),
        then passed to :func:`align_to_cycle` or :func:`align_in_time`.

    Returns
    -------
    CycleAlignment or TimeAlignment

    Raises
    ------
    MachdynInputError
        Unknown channel, unit or dof not matching the model's, or any error of the
        alignment functions (the recording's file is named).
    """
    label = getattr(recording, "path", None)
    if channel not in recording.channels:
        raise MachdynInputError(f"no channel '{channel}' (channels: {', '.join(recording.channels)})",
                                file=label, field="channel", fix="name a recorded channel")
    ch = recording.channels[channel]
    unit = kwargs.pop("simulated_unit", None)
    if unit is not None and unit != ch.unit:
        raise MachdynInputError(f"channel unit is {ch.unit!r}, the model's output is {unit!r}",
                                file=label, field=f"channels.{channel}.unit",
                                fix="compare like with like: pick the channel of the model's "
                                    "quantity, or convert the model output (machdyn.units.to_si)")
    dof = kwargs.pop("simulated_dof", None)
    if dof is not None and ch.dof is not None and dof != ch.dof:
        raise MachdynInputError(f"channel measures dof {ch.dof!r}, the model output is dof {dof!r}",
                                file=label, field=f"channels.{channel}.dof",
                                fix="compare the model output of the dof the sensor measures")
    try:
        if recording.tach_channel is not None and "speed_hz" not in kwargs:
            return align_to_cycle(ch.data, simulated, recording.fs_hz,
                                  tach=recording.channels[recording.tach_channel].data, **kwargs)
        if recording.speed_hz is not None or "speed_hz" in kwargs:
            kwargs.setdefault("speed_hz", recording.speed_hz)
            return align_to_cycle(ch.data, simulated, recording.fs_hz, **kwargs)
        return align_in_time(ch.data, simulated, recording.fs_hz, **kwargs)
    except MachdynInputError as exc:
        if exc.file is None and label is not None:
            raise MachdynInputError(exc.what, file=label, field=exc.field, fix=exc.fix) from exc
        raise
