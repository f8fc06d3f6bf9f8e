"""Locate a model-recording mismatch in cycle angle and frequency, at a stated false-alarm rate.

Statistics (``docs/diagnose.md`` has the derivation)
----------------------------------------------------
The TSA residual is ``e = mean_r R_r - mean_q S_q`` (recorded cycles ``R_r``, model cycles
``S_q``). Under the null (the model explains the synchronous part) the per-cycle residuals
``x_r = R_r - mean S`` are noise, independent from cycle to cycle, correlated *within* a cycle
(oversampling, transfer path, interference) and symmetric about zero. Every statistic below
is a linear map ``L`` of the residual, studentised by the cycle-to-cycle scatter
(``|mean L(x)| / se``, ``se**2 = var_r L(x_r) / N``), then maximised over the grid. Its null
distribution comes from **random sign flips of whole cycles**, each replicate studentised
like the observation: an exact permutation test for a deterministic model, whatever the
correlation within a cycle. A model with run-to-run scatter adds ``var_q L(S_q) / N_s`` to
``se**2`` and its centred cycles are flipped independently (approximate, Welch-like).

Two families of statistics are tested together:

* **angle** — ``z_a(theta) = |h(theta)| / sd``, ``h`` the analytic signal (FFT, periodic) of
  the residual *whitened across orders* (each order divided by its noise floor from the
  scatter of the per-cycle spectra). Whitening is the matched pre-filter for an unknown
  signal in coloured noise: a strong non-synchronous component only raises the floor of
  the orders it leaks into, so it does not mask an effect in the others. ``|h|`` is the
  envelope, so an oscillating effect gives one window, not one per half-period.
* **band** — ``S_w(k) = sum_{j=k}^{k+w-1} |E_j|**2 / var_j`` for the widths
  ``w = 1, 3, 9, 27, ...`` orders (a narrow line and a broad-band burst are both found),
  standardised per position by the mean and standard deviation of its own sign-flip null
  (neighbouring orders are correlated where a strong component leaks, so ``(S - w)/sqrt(w)``
  would not be pivotal).

The family-wise false-alarm rate alpha = P(at least one window or band reported | null) is
controlled by a joint max-statistic: for each family (angle; each band width) the maximum
over the grid; the families are combined by Westfall & Young's min-p over the same sign-flip
replicates, and each family's threshold is its statistic's value at the common level.
With B replicates the threshold is a quantile estimated from B draws: its tail probability
has Monte-Carlo standard error ``sqrt(alpha (1 - alpha) / B)`` (B = 400 at alpha 0.05:
+-0.011).
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from machdyn.errors import MachdynInputError

from ._align import CycleAlignment, TimeAlignment

__all__ = ["Window", "Band", "NoiseFloor", "Mismatch", "locate_mismatch", "ResidualScalogram",
           "residual_scalogram", "default_n_boot"]


@dataclass(frozen=True)
class Window:
    """A stretch of the cycle (or of time) where the residual stands above the noise floor.

    Attributes
    ----------
    start_deg, end_deg : float or None
        Cycle angle of the start and end, deg; ``start_deg`` in [0, 360), ``end_deg`` may
        exceed 360 for a window across the cycle start. None without a cycle.
    start_s, end_s : float
        Time of the start and end, s: from the cycle start at the mean speed (cyclic), from
        the first sample (no cycle).
    peak_z : float
        Largest studentised statistic inside the window (dimensionless).
    peak_deg : float or None
        Angle of the peak, deg.
    peak_s : float
        Time of the peak, s (same origin as ``start_s``).
    """

    start_deg: float | None
    end_deg: float | None
    start_s: float
    end_s: float
    peak_z: float
    peak_deg: float | None
    peak_s: float


@dataclass(frozen=True)
class Band:
    """A frequency band where the residual spectrum stands above the noise floor.

    Attributes
    ----------
    lo_hz, hi_hz : float
        Band edges, Hz (order edges +-1/2 times the mean cycle frequency when cyclic).
    lo_order, hi_order : int or None
        First and last order of the band (events per cycle).
    peak_z : float
        Largest statistic of the band (dimensionless).
    peak_hz : float
        Frequency of the strongest single order / bin in the band, Hz.
    """

    lo_hz: float
    hi_hz: float
    lo_order: int | None
    hi_order: int | None
    peak_z: float
    peak_hz: float


@dataclass(frozen=True)
class NoiseFloor:
    """The noise floor the test used.

    Attributes
    ----------
    method : str
        How it was obtained (e.g. ``"cycle-to-cycle scatter, sign-flip over cycles"``).
    per_angle : ndarray or None
        Standard error of the TSA residual per angle sample, unit of the recording.
    per_order_amplitude : ndarray or None
        Standard error of the residual's peak amplitude per analysis order, unit.
    orders : ndarray or None
        The analysis orders (events per cycle).
    rms : float
        RMS of the noise floor over the cycle (or the residual noise RMS without a cycle), unit.
    """

    method: str
    per_angle: np.ndarray | None
    per_order_amplitude: np.ndarray | None
    orders: np.ndarray | None
    rms: float


@dataclass(frozen=True)
class Mismatch:
    """Where the residual stands above the noise floor (:func:`locate_mismatch`).

    Attributes
    ----------
    windows : tuple of Window
        Significant stretches of the cycle / record.
    bands : tuple of Band
        Significant frequency bands.
    false_alarm_rate : float
        Nominal probability of reporting at least one window or band on a null recording.
    thresholds : dict
        Family name (``"angle"``, ``"band_w1"``, ``"band_w3"`` ...) -> threshold on its
        statistic.
    statistics : dict
        Family name -> observed maximum.
    p_value : float
        Global (family-wise) p-value of the observed statistics, resolution ``1 / (B + 1)``.
    noise_floor : NoiseFloor
    z_angle : ndarray or None
        Studentised angle statistic per angle sample (cyclic) / per sample (time).
    z_band : ndarray or None
        Width-1 band statistic ``|E_k| / sd_k`` per analysis order (cyclic).
    angle_deg : ndarray or None
        The angle grid, deg.
    orders : ndarray or None
        Analysis orders.
    n_cycles : int or None
        Recorded cycles used.
    n_boot : int
        Sign-flip / surrogate replicates.
    resampling : str
        ``"sign-flip"`` (cycles) or ``"phase-randomised"`` (no cycle).
    cycle_frequency_hz : float or None
        Mean cycle frequency, Hz.
    offset_deg : float or None
        The alignment's angle offset, deg.
    """

    windows: tuple
    bands: tuple
    false_alarm_rate: float
    thresholds: dict
    statistics: dict
    p_value: float
    noise_floor: NoiseFloor
    z_angle: np.ndarray | None = None
    z_band: np.ndarray | None = None
    angle_deg: np.ndarray | None = None
    orders: np.ndarray | None = None
    n_cycles: int | None = None
    n_boot: int = 0
    resampling: str = "sign-flip"
    cycle_frequency_hz: float | None = None
    offset_deg: float | None = None
    method: str = "max-stat"
    extra: dict = field(default_factory=dict)

    @property
    def excess_peaks(self) -> tuple:
        """Narrow bands where the recording has significantly *more* content than the model.

        Each a :class:`Band` around one run of orders whose studentised excess amplitude
        ``(|mean R_k| - |S_k|) / sd_k`` exceeds its family-wise threshold (see
        :func:`_excess_peaks`), strongest first. A component the model lacks altogether
        (a resonance, a line) shows here even when a larger mismatch elsewhere (a shifted
        existing mode) makes the located band span the whole spectrum. Empty without a cycle
        or without a significant mismatch.
        """
        return tuple(self.extra.get("excess_peaks", ()))

    @property
    def significant(self) -> bool:
        """True when at least one window or band is reported."""
        return bool(self.windows or self.bands)

    def to_dict(self, *, include_arrays: bool = False) -> dict:
        """The ``mismatch`` object of the diagnosis report (``docs/diagnose.schema.json``).

        Parameters
        ----------
        include_arrays : bool
            Also write the per-angle / per-order noise floor (long lists).

        Returns
        -------
        dict
            JSON-ready (plain floats and lists).
        """
        nf = {"method": self.noise_floor.method, "rms": float(self.noise_floor.rms)}
        if include_arrays:
            if self.noise_floor.per_angle is not None:
                nf["per_angle"] = [float(v) for v in self.noise_floor.per_angle]
            if self.noise_floor.per_order_amplitude is not None:
                nf["per_order_amplitude"] = [float(v) for v in self.noise_floor.per_order_amplitude]
                nf["orders"] = [int(v) for v in self.noise_floor.orders]
        cyclic = self.angle_deg is not None
        return {
            "significant": self.significant,
            "windows_s": [[float(w.start_s), float(w.end_s)] for w in self.windows],
            "windows_deg": ([[float(w.start_deg), float(w.end_deg)] for w in self.windows]
                            if cyclic else None),
            "bands_hz": [[float(b.lo_hz), float(b.hi_hz)] for b in self.bands],
            "windows": [{"start_s": float(w.start_s), "end_s": float(w.end_s),
                         "start_deg": None if w.start_deg is None else float(w.start_deg),
                         "end_deg": None if w.end_deg is None else float(w.end_deg),
                         "peak_z": float(w.peak_z), "peak_s": float(w.peak_s),
                         "peak_deg": None if w.peak_deg is None else float(w.peak_deg)}
                        for w in self.windows],
            "bands": [{"lo_hz": float(b.lo_hz), "hi_hz": float(b.hi_hz),
                       "lo_order": b.lo_order, "hi_order": b.hi_order,
                       "peak_z": float(b.peak_z), "peak_hz": float(b.peak_hz)} for b in self.bands],
            "noise_floor": nf,
            "false_alarm_rate": float(self.false_alarm_rate),
            "false_alarm_definition": "probability of reporting at least one window or band "
                                      "on a null recording (family-wise)",
            "method": self.method,
            "resampling": self.resampling,
            "n_boot": int(self.n_boot),
            "thresholds": {k: float(v) for k, v in self.thresholds.items()},
            "statistics": {k: float(v) for k, v in self.statistics.items()},
            "p_value": float(self.p_value),
            "n_cycles": None if self.n_cycles is None else int(self.n_cycles),
            "cycle_frequency_hz": None if self.cycle_frequency_hz is None
            else float(self.cycle_frequency_hz),
            "offset_deg": None if self.offset_deg is None else float(self.offset_deg),
        }


def default_n_boot(false_alarm_rate: float) -> int:
    """Default replicate count: ``max(400, ceil(20 / alpha))`` (>= 20 replicates beyond the threshold).

    Parameters
    ----------
    false_alarm_rate : float
        Nominal family-wise false-alarm rate alpha.

    Returns
    -------
    int
        400 at alpha = 0.05, 2000 at alpha = 0.01.
    """
    return int(max(400, np.ceil(20.0 / false_alarm_rate)))


# ------------------------------------------------------------------------------------
# joint max-statistic threshold (Westfall & Young min-p over the same replicates)
# ------------------------------------------------------------------------------------
def _upper_tail_p(null_sorted: np.ndarray, values: np.ndarray) -> np.ndarray:
    """Fraction of null draws >= value (null sorted ascending)."""
    b = null_sorted.size
    return (b - np.searchsorted(null_sorted, values, side="left")) / b


def _joint_thresholds(null: dict, observed: dict, alpha: float):
    """Per-family thresholds with family-wise level alpha, and the global p-value."""
    names = list(null)
    sorted_null = {k: np.sort(null[k]) for k in names}
    b = null[names[0]].size
    p_rep = np.min(np.stack([_upper_tail_p(sorted_null[k], null[k]) for k in names]), axis=0)
    # largest common level c with fraction(p_rep <= c) <= alpha
    levels = np.unique(p_rep)
    frac = np.searchsorted(np.sort(p_rep), levels, side="right") / b
    ok = levels[frac <= alpha]
    c = float(ok.max()) if ok.size else 0.0
    thresholds = {}
    for k in names:
        s = sorted_null[k]
        # smallest value t with tail fraction(>= t') <= c for all t' > t: the null value of
        # rank ceil((1 - c) b) (ascending), so that #{null > t} <= c b
        n_above = int(np.floor(c * b + 1e-9))
        thresholds[k] = float(s[b - n_above - 1]) if n_above < b else float(-np.inf)
    p_obs = min(float(_upper_tail_p(sorted_null[k], np.array([observed[k]]))[0]) for k in names)
    p_global = (1 + np.count_nonzero(p_rep <= p_obs)) / (b + 1)
    return thresholds, float(p_global)


def _runs(mask: np.ndarray, circular: bool, merge_gap: int):
    """Start/stop index pairs (stop exclusive) of True runs, gaps <= merge_gap merged."""
    n = mask.size
    if not mask.any():
        return []
    if circular and mask.all():
        return [(0, n)]
    idx = np.flatnonzero(mask)
    runs = []
    start = prev = idx[0]
    for i in idx[1:]:
        if i - prev - 1 <= merge_gap:
            prev = i
            continue
        runs.append((start, prev + 1))
        start = prev = i
    runs.append((start, prev + 1))
    if circular and len(runs) > 1:
        first, last = runs[0], runs[-1]
        if (first[0] + n) - last[1] <= merge_gap:
            runs = [(last[0], first[1] + n)] + runs[1:-1]
    return runs


def _crossing(z: np.ndarray, i_in: int, i_out: int, thr: float, n: int) -> float:
    """Fractional index where z crosses thr between sample i_out (below) and i_in (above)."""
    a, b = z[i_out % n], z[i_in % n]
    if b == a:
        return float(i_in)
    frac = (thr - a) / (b - a)
    return i_out + frac * (i_in - i_out)


# ------------------------------------------------------------------------------------
# cycle-domain locate
# ------------------------------------------------------------------------------------
def _band_widths(n_orders: int) -> list[int]:
    widths = [1]
    while widths[-1] * 3 <= n_orders:
        widths.append(widths[-1] * 3)
    return widths


def _band_sums(power: np.ndarray, widths) -> dict:
    """Sliding sums of |z|^2 over ``w`` consecutive orders; width -> (..., K - w + 1)."""
    out = {}
    csum = np.concatenate([np.zeros(power.shape[:-1] + (1,)), np.cumsum(power, axis=-1)], axis=-1)
    for w in widths:
        out[w] = csum[..., w:] - csum[..., :-w]
    return out


def _flip_test(x: np.ndarray, g: np.ndarray | None, eps: np.ndarray, eta: np.ndarray | None):
    """Studentised |mean| of per-cycle linear statistics, observed and under sign flips.

    ``x`` (N, ...) are the statistics of the per-cycle residuals ``R_r - mean(S)``; ``g``
    (N_s, ...) those of the centred model cycles (None for a deterministic model). The
    observation is ``|mean x| / se`` with ``se**2 = var(x)/N (+ var(g)/N_s)``. Replicates: with a
    deterministic model ``x`` itself is flipped (exact sign-flip test of the studentised
    mean: under the null ``x_r`` is noise symmetric about 0); with model scatter the centred
    recorded and model deviations are flipped independently (approximate, Welch-like). Each
    replicate is studentised with its own variance estimate, like the observation.
    """
    n = x.shape[0]
    mean = x.mean(axis=0)
    x_sq = np.sum(np.abs(x) ** 2, axis=0)
    var_obs = (x_sq - n * np.abs(mean) ** 2) / (n * (n - 1.0))
    rows = x if g is None else x - mean
    r_sq = x_sq if g is None else np.sum(np.abs(rows) ** 2, axis=0)
    m_r = np.tensordot(eps, rows, axes=(1, 0)) / n
    var_rep = (r_sq - n * np.abs(m_r) ** 2) / (n * (n - 1.0))
    num_rep = m_r
    if g is not None:
        n_s = g.shape[0]
        g_sq = np.sum(np.abs(g) ** 2, axis=0)
        var_obs = var_obs + g_sq / (n_s * (n_s - 1.0))
        m_g = np.tensordot(eta, g, axes=(1, 0)) / n_s
        var_rep = var_rep + (g_sq - n_s * np.abs(m_g) ** 2) / (n_s * (n_s - 1.0))
        num_rep = m_r - m_g
    floor = max(float(np.max(x_sq)) / n ** 2 * 1e-12, np.finfo(float).tiny)
    z_obs = np.abs(mean) / np.sqrt(np.maximum(var_obs, floor))
    z_rep = np.abs(num_rep) / np.sqrt(np.maximum(var_rep, floor))
    return z_obs, z_rep, np.sqrt(np.maximum(var_obs, floor))


def _locate_cycles(al: CycleAlignment, alpha: float, n_boot: int, seed: int,
                   merge_gap_deg: float | None, whiten: bool) -> Mismatch:
    rec, sim = al.recorded_cycles, al.simulated_cycles
    n, m = rec.shape
    n_s = sim.shape[0]
    orders = al.analysis_orders
    k_count = orders.size
    s_mean = sim.mean(axis=0)
    x_spec = np.fft.rfft(rec - s_mean, axis=1)[:, orders]            # (N, K)
    g_spec = np.fft.rfft(sim - s_mean, axis=1)[:, orders] if n_s > 1 else None
    rng = np.random.default_rng(seed)
    eps = rng.choice(np.array([-1.0, 1.0]), size=(n_boot, n))
    eta = rng.choice(np.array([-1.0, 1.0]), size=(n_boot, n_s)) if n_s > 1 else None

    # band family: per order
    z_band, z_band_rep, sd_k = _flip_test(x_spec, g_spec, eps, eta)

    # angle family: whitened analytic signal of each cycle residual
    weight = 1.0 / sd_k if whiten else np.ones(k_count)
    two = np.where(orders == 0, 1.0, 2.0)
    if m % 2 == 0:
        two = np.where(orders == m // 2, 1.0, two)

    def analytic(spec_rows):
        full = np.zeros(spec_rows.shape[:-1] + (m,), dtype=complex)
        full[..., orders] = spec_rows * (weight * two)
        return np.fft.ifft(full, axis=-1)

    z_angle, z_a_rep, _ = _flip_test(analytic(x_spec), None if g_spec is None else analytic(g_spec),
                                     eps, eta)
    widths = _band_widths(k_count)
    band_obs = _band_sums(z_band ** 2, widths)
    band_rep = _band_sums(z_band_rep ** 2, widths)
    for w in widths:
        # standardise each (order, width) position by its own null mean and sd: a strong
        # component correlates neighbouring orders (leakage), which widens the null of the
        # sums that cover it; per-position standardisation keeps the other positions' power
        mu, sd = band_rep[w].mean(axis=0), band_rep[w].std(axis=0)
        sd = np.maximum(sd, 1e-12 * max(float(sd.max()), 1e-300))
        band_obs[w] = (band_obs[w] - mu) / sd
        band_rep[w] = (band_rep[w] - mu) / sd

    null = {"angle": z_a_rep.max(axis=1)}
    observed = {"angle": float(z_angle.max())}
    for w in widths:
        null[f"band_w{w}"] = band_rep[w].max(axis=1)
        observed[f"band_w{w}"] = float(band_obs[w].max())
    thresholds, p_value = _joint_thresholds(null, observed, alpha)

    # windows (circular angle grid)
    step = 360.0 / m
    gap = 2 if merge_gap_deg is None else int(np.floor(merge_gap_deg / step))
    t_cycle = 1.0 / al.cycle_frequency_hz
    windows = []
    thr_a = thresholds["angle"]
    for i0, i1 in _runs(z_angle > thr_a, True, gap):
        if i1 - i0 >= m:
            s_idx, e_idx = 0.0, float(m)
        else:
            s_idx = _crossing(z_angle, i0, i0 - 1, thr_a, m)
            e_idx = _crossing(z_angle, i1 - 1, i1, thr_a, m)
        idx = np.arange(i0, i1) % m
        ipk = idx[int(np.argmax(z_angle[idx]))]
        s_deg = (s_idx * step) % 360.0
        e_deg = s_deg + (e_idx - s_idx) * step
        windows.append(Window(float(s_deg), float(e_deg), float(s_deg / 360 * t_cycle),
                              float(e_deg / 360 * t_cycle), float(z_angle[ipk]),
                              float(ipk * step), float(ipk * step / 360 * t_cycle)))
    windows.sort(key=lambda w: -w.peak_z)

    # bands: union of significant (order, width) intervals
    f0 = al.cycle_frequency_hz
    cover = np.zeros(k_count, dtype=bool)
    best = np.full(k_count, -np.inf)
    for w in widths:
        for s0 in np.flatnonzero(band_obs[w] > thresholds[f"band_w{w}"]):
            cover[s0:s0 + w] = True
            best[s0:s0 + w] = np.maximum(best[s0:s0 + w], band_obs[w][s0])
    bands = []
    for i0, i1 in _runs(cover, False, 0):
        k_lo, k_hi = int(orders[i0]), int(orders[i1 - 1])
        ipk = i0 + int(np.argmax(z_band[i0:i1]))
        bands.append(Band(float(max(k_lo - 0.5, 0.0) * f0), float((k_hi + 0.5) * f0), k_lo, k_hi,
                          float(best[i0:i1].max()), float(orders[ipk] * f0)))
    bands.sort(key=lambda b: -b.peak_z)

    peaks = _excess_peaks(x_spec, s_mean, orders, eps, alpha, f0) if (windows or bands) else ()

    per_angle = al.noise_floor
    noise = NoiseFloor("cycle-to-cycle scatter of the recorded (and model) cycles; null by "
                       "sign flips of whole cycles", per_angle,
                       2.0 * sd_k / m * np.where(orders == 0, 0.5, 1.0), orders,
                       float(np.sqrt(np.mean(per_angle ** 2))))
    return Mismatch(tuple(windows), tuple(bands), alpha, thresholds, observed, p_value, noise,
                    z_angle=z_angle, z_band=z_band, angle_deg=al.angle_deg, orders=orders,
                    n_cycles=n, n_boot=n_boot, resampling="sign-flip",
                    cycle_frequency_hz=al.cycle_frequency_hz, offset_deg=al.offset_deg,
                    extra={"excess_peaks": peaks})


def _excess_peaks(x_spec, s_mean, orders, eps, alpha, f0, max_peaks: int = 3,
                  half_width: int = 2):
    """Orders where the recording's amplitude exceeds the model's (a component it lacks).

    Statistic per order ``k``: ``z_k = (|mean_r R_r,k| - |S_k|) / sd_k`` (``R_r = S + x_r``
    the recorded cycle spectra, ``sd_k`` their standard error). A mode or line the model
    lacks *adds* response, so ``z_k`` is large and positive at its frequency; a shifted
    existing mode gives an excess on one side and a deficit on the other, a mismatch of
    phase only gives none. Threshold: the ``1 - alpha`` quantile of ``max_k z_k`` under the
    same sign flips of whole cycles as the locate step (family-wise over the orders). Each
    run of significant orders is one peak at its largest ``z``; at most ``max_peaks``
    (strongest first), each reported as orders ``peak +- half_width`` (a resonance with
    ``zeta <= 5 %`` at order ``>= 10`` is narrower).

    Only proposes places (``unmodelled_mode``) once a mismatch is located; it is not a
    family of the joint threshold, so it does not change the false-alarm rate. (A model with
    run-to-run scatter: its scatter is not added to ``sd_k`` here, so peaks are proposed a
    little more liberally; the refit decides.)
    """
    n = x_spec.shape[0]
    s_k = np.fft.rfft(s_mean)[orders]

    def z_of(mean_x, var_x):
        return (np.abs(s_k + mean_x) - np.abs(s_k)) / np.sqrt(np.maximum(var_x, 1e-300))
    mean = x_spec.mean(axis=0)
    var = np.sum(np.abs(x_spec - mean) ** 2, axis=0) / (n * (n - 1.0))
    z = z_of(mean, var)
    x_sq = np.sum(np.abs(x_spec) ** 2, axis=0)
    mx = np.empty(eps.shape[0])
    for j in range(0, eps.shape[0], 256):
        m_r = eps[j:j + 256] @ x_spec / n
        v_r = (x_sq - n * np.abs(m_r) ** 2) / (n * (n - 1.0))
        mx[j:j + 256] = z_of(m_r, v_r).max(axis=1)
    thr = float(np.quantile(mx, 1.0 - alpha))
    out = []
    for i0, i1 in _runs(z > thr, False, 1):
        ipk = i0 + int(np.argmax(z[i0:i1]))
        k = int(orders[ipk])
        lo, hi = max(k - half_width, int(orders[0])), min(k + half_width, int(orders[-1]))
        out.append(Band(float(max(lo - 0.5, 0.0) * f0), float((hi + 0.5) * f0), lo, hi,
                        float(z[ipk]), float(k * f0)))
    out.sort(key=lambda b: -b.peak_z)
    return tuple(out[:max_peaks])


# ------------------------------------------------------------------------------------
# time-domain locate (no cycle)
# ------------------------------------------------------------------------------------
def _octave_bands(n: int, fs: float, n_min_periods: float = 50.0):
    """Bin ranges [i0, i1) of octave bands from fs/2 down to >= n_min_periods / duration."""
    duration = n / fs
    edges = [n // 2 + 1]
    while True:
        lo = edges[-1] // 2
        if lo * fs / n < n_min_periods / duration or lo < 4:
            break
        edges.append(lo)
    edges = edges[::-1]
    return [(edges[i], edges[i + 1]) for i in range(len(edges) - 1)]


def _band_envelopes(spec: np.ndarray, i0: int, i1: int) -> np.ndarray:
    """Envelope of the analytic band signal of bins [i0, i1), on a grid of 2 (i1 - i0) points."""
    width = i1 - i0
    length = 2 * width
    full = np.zeros(spec.shape[:-1] + (length,), dtype=complex)
    full[..., :width] = spec[..., i0:i1]
    return np.abs(np.fft.ifft(full, axis=-1))


def _locate_time(al: TimeAlignment, alpha: float, n_boot: int, seed: int,
                 merge_gap_s: float | None) -> Mismatch:
    """Windows and octave bands where the residual's band envelope exceeds stationary noise.

    Null: phase-randomised surrogates of the residual (the same periodogram, hence the same
    autocorrelation and the same power per band, but no localisation in time). Per octave
    band the statistic is the band envelope over its RMS (identical for the surrogates by
    Parseval), maximised over time; the bands are combined by min-p like the cycle families.
    This finds *localised* mismatches (transients, stick-slip events); a stationary mismatch
    needs a noise reference, which a single record without cycles does not provide.
    """
    r = al.residual - al.residual.mean()
    n = r.size
    fs = al.fs_hz
    spec = np.fft.rfft(r)
    if not np.any(np.abs(spec[1:]) > 0):
        raise MachdynInputError("the residual is constant", field="recorded",
                                fix="nothing to locate: recording equals the model")
    bands = _octave_bands(n, fs)
    rng = np.random.default_rng(seed)
    null, observed, env_obs, scales = {}, {}, {}, {}
    phases = np.exp(2j * np.pi * rng.random((n_boot, spec.size)))
    for i0, i1 in bands:
        name = f"band_{i0 * fs / n:.4g}-{i1 * fs / n:.4g}Hz"
        env = _band_envelopes(spec, i0, i1)
        scale = np.sqrt(np.mean(env ** 2))
        if scale == 0:
            continue
        env_obs[name] = (env / scale, i0, i1)
        observed[name] = float(env.max() / scale)
        chunk = max(1, int(4e6 // (2 * (i1 - i0))))
        mx = np.empty(n_boot)
        for j in range(0, n_boot, chunk):
            sur = np.abs(spec)[None, :] * phases[j:j + chunk]
            mx[j:j + chunk] = _band_envelopes(sur, i0, i1).max(axis=1) / scale
        null[name] = mx
    thresholds, p_value = _joint_thresholds(null, observed, alpha)
    # runs within one band merge across gaps of <= 2 envelope samples; across bands,
    # windows closer than merge_gap_s merge (default: 2 samples of the coarsest band grid)
    coarsest = max(n / (2 * (i1 - i0)) for i0, i1 in bands) / fs
    gap_s = 2.0 * coarsest if merge_gap_s is None else float(merge_gap_s)
    t0 = al.time_s[0]
    intervals, sig_bands = [], []
    for name, (z, i0, i1) in env_obs.items():
        dt = n / z.size / fs
        above = z > thresholds[name]
        if not above.any():
            continue
        sig_bands.append(Band(i0 * fs / n, i1 * fs / n, None, None, float(z.max()),
                              float(0.5 * (i0 + i1) * fs / n)))
        for a, b in _runs(above, False, 2):
            ipk = a + int(np.argmax(z[a:b]))
            intervals.append([t0 + a * dt, t0 + (b - 1) * dt, float(z[ipk]), t0 + ipk * dt])
    windows = []
    for iv in sorted(intervals):
        if windows and iv[0] - windows[-1][1] <= gap_s:
            last = windows[-1]
            last[1] = max(last[1], iv[1])
            if iv[2] > last[2]:
                last[2], last[3] = iv[2], iv[3]
        else:
            windows.append(list(iv))
    win = sorted((Window(None, None, float(a), float(b), float(z), None, float(tp))
                  for a, b, z, tp in windows), key=lambda w: -w.peak_z)
    merged = []
    for bd in sorted(sig_bands, key=lambda b: b.lo_hz):
        if merged and abs(bd.lo_hz - merged[-1].hi_hz) < 1e-9:
            prev = merged[-1]
            top = prev if prev.peak_z >= bd.peak_z else bd
            merged[-1] = Band(prev.lo_hz, bd.hi_hz, None, None, top.peak_z, top.peak_hz)
        else:
            merged.append(bd)
    noise = NoiseFloor("residual RMS; null by phase-randomised surrogates (stationary noise of "
                       "the residual's own spectrum), octave-band envelopes", None, None, None,
                       float(np.sqrt(np.mean(r ** 2))))
    return Mismatch(tuple(win), tuple(sorted(merged, key=lambda b: -b.peak_z)), alpha,
                    thresholds, observed, p_value, noise, n_boot=n_boot,
                    resampling="phase-randomised")


def locate_mismatch(alignment, *, false_alarm_rate: float = 0.01, method: str = "max-stat",
                    resampling: str = "sign-flip", n_boot: int | None = None, seed: int = 0,
                    merge_gap_deg: float | None = None, whiten: bool = True) -> Mismatch:
    """Find where (cycle angle, time) and in which bands the residual exceeds the noise floor.

    Parameters
    ----------
    alignment : CycleAlignment or TimeAlignment
        From :func:`align_to_cycle` / :func:`align_in_time` / :func:`align_recording`.
    false_alarm_rate : float
        Family-wise rate alpha: the probability that a null recording (model right, only
        noise and non-synchronous content) gets at least one window or band reported.
        Default 0.01.
    method : {"max-stat"}
        Joint max-statistic over the whole angle grid and all orders (the only method; the
        name is kept for later alternatives).
    resampling : {"sign-flip"}
        Null generator over whole cycles: random sign flips of the per-cycle residuals
        ``R_r - mean(S)``, each replicate studentised like the observation — exact when the
        cycle residuals are symmetric about zero under the null, whatever their correlation
        within a cycle. Without a cycle, phase-randomised surrogates are used.
    n_boot : int, optional
        Replicates (default :func:`default_n_boot`: ``max(400, ceil(20 / alpha))``).
    seed : int
        Seed of the replicates (numpy ``default_rng``).
    merge_gap_deg : float, optional
        Significant stretches closer than this are one window, deg (default 2 angle samples);
        without a cycle the same number is read as s.
    whiten : bool
        Whiten the residual across orders before the angle test (default True; see the
        module docstring).

    Returns
    -------
    Mismatch

    Raises
    ------
    MachdynInputError
        ``false_alarm_rate`` outside (0, 0.5], ``n_boot`` too small for it, unknown method or
        resampling, wrong alignment type.
    """
    alpha = float(false_alarm_rate)
    if not 0.0 < alpha <= 0.5:
        raise MachdynInputError(f"false_alarm_rate={false_alarm_rate!r} not in (0, 0.5]",
                                field="false_alarm_rate", fix="pass e.g. 0.01 or 0.05")
    if method != "max-stat":
        raise MachdynInputError(f"unknown method {method!r}", field="method", fix="use 'max-stat'")
    if resampling != "sign-flip":
        raise MachdynInputError(f"unknown resampling {resampling!r}", field="resampling",
                                fix="use 'sign-flip'")
    b = default_n_boot(alpha) if n_boot is None else int(n_boot)
    if b * alpha < 5:
        raise MachdynInputError(
            f"n_boot={b} leaves {b * alpha:.1f} replicates beyond the threshold at alpha={alpha}",
            field="n_boot", fix=f"use n_boot >= {int(np.ceil(5 / alpha))} (>= 20 / alpha advised)")
    if isinstance(alignment, CycleAlignment):
        return _locate_cycles(alignment, alpha, b, int(seed), merge_gap_deg, whiten)
    if isinstance(alignment, TimeAlignment):
        return _locate_time(alignment, alpha, b, int(seed), merge_gap_deg)
    raise MachdynInputError(f"expected a CycleAlignment or TimeAlignment, got "
                            f"{type(alignment).__name__}", field="alignment",
                            fix="align first (align_to_cycle / align_in_time)")


# ------------------------------------------------------------------------------------
# residual scalogram
# ------------------------------------------------------------------------------------
@dataclass(frozen=True)
class ResidualScalogram:
    """Scalogram of the TSA residual over one cycle, with the significant regions marked.

    Attributes
    ----------
    angle_deg : ndarray, shape (M,)
        Cycle angle, deg.
    time_s : ndarray, shape (M,)
        Time from the cycle start at the mean speed, s.
    frequency_hz : ndarray, shape (F,)
        Analysed frequencies, Hz.
    magnitude : ndarray, shape (F, M)
        ``|W|`` of the residual, unit of the recording (amplitude-normalised: a sine of
        amplitude A reads A on its ridge).
    noise_floor : ndarray, shape (F, M)
        RMS of ``|W|`` over sign-flip null replicates of the residual, unit.
    significant : ndarray of bool, shape (F, M)
        Cells inside a significant window *and* a significant band of the
        :class:`Mismatch` (family-wise controlled); all False without a mismatch.
    """

    angle_deg: np.ndarray
    time_s: np.ndarray
    frequency_hz: np.ndarray
    magnitude: np.ndarray
    noise_floor: np.ndarray
    significant: np.ndarray


def residual_scalogram(alignment: CycleAlignment, mismatch: Mismatch | None = None, *,
                       frequency_hz=None, n_replicates: int = 16, seed: int = 0,
                       wavelet: str = "cmor1.5-1.0") -> ResidualScalogram:
    """Complex-Morlet scalogram of the TSA residual (signal layer's CWT), significant cells marked.

    The residual is one period of a periodic signal, so it is tiled three times (time base
    ``t = angle / (360 f_cycle)``, sample rate ``M f_cycle``) and the middle cycle is kept:
    there is no edge, hence no cone of influence, as long as the wavelet's e-folding time
    ``sqrt(B) C / f`` is below one cycle (``f >= 1.3 f_cycle`` for the default wavelet).

    Parameters
    ----------
    alignment : CycleAlignment
    mismatch : Mismatch, optional
        From :func:`locate_mismatch` on the same alignment; marks ``significant``.
    frequency_hz : array_like, optional
        Frequencies, Hz (default 64 log-spaced from ``1.5 f_cycle`` to the top analysis order).
    n_replicates : int
        Sign-flip null replicates for the noise floor (default 16).
    seed : int
        Seed of the replicates.
    wavelet : str
        Complex Morlet name (``machdyn.signal.scalogram``).

    Returns
    -------
    ResidualScalogram
    """
    from machdyn.signal import scalogram

    if not isinstance(alignment, CycleAlignment):
        raise MachdynInputError("a residual scalogram needs a cycle alignment", field="alignment",
                                fix="use align_to_cycle")
    m = alignment.samples_per_cycle
    f0 = alignment.cycle_frequency_hz
    fs_eq = m * f0
    if frequency_hz is None:
        top = alignment.analysis_orders.max() * f0
        frequency_hz = np.geomspace(1.5 * f0, min(top, 0.45 * fs_eq), 64)
    freqs = np.asarray(frequency_hz, dtype=float)

    def cwt(x):
        sc = scalogram(np.tile(x, 3), fs_eq, freqs, wavelet=wavelet)
        return sc.magnitude[:, m:2 * m], sc.frequency_hz

    mag, f_out = cwt(alignment.residual_tsa)
    dev = alignment.recorded_cycles - alignment.recorded_tsa
    n = dev.shape[0]
    rng = np.random.default_rng(seed)
    acc = np.zeros_like(mag)
    for _ in range(int(n_replicates)):
        eps = rng.choice(np.array([-1.0, 1.0]), size=n)
        rep = eps @ dev / n
        if alignment.simulated_cycles.shape[0] > 1:
            g = alignment.simulated_cycles - alignment.simulated_tsa
            rep = rep - rng.choice(np.array([-1.0, 1.0]), size=g.shape[0]) @ g / g.shape[0]
        acc += cwt(rep)[0] ** 2
    floor = np.sqrt(acc / max(int(n_replicates), 1))
    sig = np.zeros(mag.shape, dtype=bool)
    if mismatch is not None and mismatch.windows and mismatch.bands:
        ang = alignment.angle_deg
        in_win = np.zeros(m, dtype=bool)
        for w in mismatch.windows:
            span = (ang - w.start_deg) % 360.0
            in_win |= span <= (w.end_deg - w.start_deg)
        in_band = np.zeros(f_out.size, dtype=bool)
        for bd in mismatch.bands:
            in_band |= (f_out >= bd.lo_hz) & (f_out <= bd.hi_hz)
        sig = in_band[:, None] & in_win[None, :]
    return ResidualScalogram(alignment.angle_deg, alignment.cycle_time_s, f_out, mag, floor, sig)
