"""Diagnosis of records without a cycle (``docs/diagnose.md``, "Records without a cycle").

A recording with no speed and no tach (a positioning drive, a test-rig stroke) has no
cycle to average over. The method keeps the cycle path's logic with the cycle replaced by
the record itself and the cycles by contiguous **blocks**:

* **Predict** (:class:`TimePredictor`): the driven model is simulated over the whole record
  (channels with role ``drive`` prescribe model inputs), the compared history is put on the
  recording's time grid, and recording, drive and prediction see the *same* zero-phase
  low-pass at the band of interest ("parallel filtering": the band-limited recording is
  compared with the band-limited model, so encoder quantisation amplified by a double
  derivative, or sensor noise above the band, never counts as mismatch). The last
  ``2 / band`` seconds (filter edge) are not scored, nor the first ``max(2 / band,
  t_settle)`` seconds: ``t_settle`` is the settling rule of :mod:`._settling` (the model's
  slowest decay: its start transient down to 0.1 %). A model's ``recorded`` drive laws
  (an ``external_force`` read from a file) are re-read from each record it predicts
  (:mod:`._recorded_drives`), so ``validation=`` works for them too.
* **Residual** = recording - model, per sample; NRMSE is the raw-sample NRMSE of the
  band-limited signals (no averaging).
* **Locate** (:func:`locate_in_time`): short-time spectra of the residual against the
  recording's white measurement-noise floor (second-difference estimate), Bonferroni over
  cells at the family-wise rate alpha (split between the time-window and band families),
  and narrow spectral lines above the local spectral continuum (candidate modes).
* **Split**: alternate contiguous blocks (even -> training, odd -> held-out) or, with
  ``validation=``, the whole record trains and a second recording is held out.
* **Fit** (:func:`fit_time_candidate`): the same hypothesis library (full vocabulary;
  hypotheses that cannot act on the model are skipped), the hypothesis' parameters *and*
  the nominal parameters it interacts with (dof masses, spring stiffnesses and dampings
  that act within the band, :func:`nominal_parameters`) and a constant channel offset (a
  nuisance parameter: sensor zero / drive bias) by bounded least squares (``trf``,
  central-difference Jacobian in scaled units, after a coarse scan of the hypothesis'
  main parameters). The base model is refitted the same way (its nominal parameters and
  offset), so a candidate is always compared with the best the base model can do.
* **Uncertainty**: block sandwich ``A^-1 (N_b cov_b(J_b^T r_b)) A^-1`` over the training
  blocks (the residual's correlation within a block is carried by the block sums).
* **Score**: held-out raw-sample NRMSE; BIC with ``n_eff`` (variance kind) of the base
  model's training residual; significance by sign flips of the per-block held-out
  improvement (``B = 1999``); decision with the cycle path's :func:`decide`; iteration
  until no candidate earns its parameters.
"""
from __future__ import annotations

import dataclasses
import time
from dataclasses import dataclass, field

import numpy as np
from scipy import stats
from scipy.interpolate import CubicSpline
from scipy.optimize import least_squares
from scipy.signal import butter, sosfiltfilt

from machdyn.errors import MachdynInputError
from machdyn.models.simulate import simulate

from ._decide import decide
from ._fit import (CandidateFit, _central_jacobian, _from_z, _sign_flip_p, _to_z,
                   resolve_target)
from ._locate import Band, Mismatch, NoiseFloor, Window, _runs
from ._metrics import effective_sample_size, nrmse
from .hypotheses import HYPOTHESES, get_hypotheses
from .hypotheses.base import CycleSimulation, Param, Place

__all__ = ["diagnose_in_time", "TimePredictor", "TimeData", "nominal_parameters",
           "locate_in_time", "fit_time_candidate", "TimeDiagnosisResult", "N_BLOCKS",
           "MIN_HELDOUT_BLOCKS"]

#: Default number of contiguous blocks a record is cut into (even: training, odd: held-out).
N_BLOCKS = 20
#: Fewest held-out blocks: the sign-flip test over n blocks cannot reach p < 2^-n, so
#: n >= 8 gives 0.0039, below the default alpha = 0.01.
MIN_HELDOUT_BLOCKS = 8
#: Order of the zero-phase Butterworth low-pass (applied forward and backward: -6 dB at the
#: band edge, magnitude order 8).
FILTER_ORDER = 4
#: A nominal element acts as a rigid link when its local natural frequency is above this
#: multiple of the band top: its stiffness/damping are not identifiable in the band and
#: are not refitted.
RIGID_FACTOR = 2.0
#: Bounds of a refitted nominal stiffness, damping or friction: value / NOMINAL_RANGE ...
#: value * NOMINAL_RANGE (a damping coefficient is easily off by a decade).
NOMINAL_RANGE = 10.0
#: Bounds of a refitted mass: value / MASS_RANGE ... value * MASS_RANGE (a mass is rarely off
#: by more than 3x; a lighter bound would force a much smaller stable time step).
MASS_RANGE = 3.0


# ------------------------------------------------------------------------------------
# prediction
# ------------------------------------------------------------------------------------
def _lowpass(band_hz, fs_hz):
    return butter(FILTER_ORDER, float(band_hz), fs=float(fs_hz), output="sos")


def _drive_laws(model, recording, sos) -> dict:
    """Input id -> law of every drive channel (checked by the cycle path's
    ``_apply_drives``), the drive band-limited with the same zero-phase filter."""
    from machdyn.models.laws import TimeTableLaw
    from ._diagnose import _apply_drives
    _apply_drives(model, recording)                # raises on a drive on a non-input
    t = np.asarray(recording.time_s, float) - float(recording.time_s[0])
    laws = {}
    for name, ch in recording.channels.items():
        if ch.role == "drive":
            laws[ch.dof] = TimeTableLaw(t, sosfiltfilt(sos, np.asarray(ch.data, float)), False)
    return laws


def _driven(model, laws: dict):
    from ._recorded_drives import apply_drives
    return apply_drives(model, laws)


@dataclass(frozen=True)
class TimePredictor:
    """Simulates a driven model over a whole record and band-limits the compared history.

    Attributes
    ----------
    target : Target
        The compared channel in the model (:func:`resolve_target`).
    fs_hz : float
        Sample rate of the recording, Hz.
    n_samples : int
        Samples of the recording.
    band_hz : float
        Top of the band of interest, Hz (zero-phase low-pass, same as the recording's).
    """

    target: object
    fs_hz: float
    n_samples: int
    band_hz: float

    def time_step(self, models) -> tuple:
        """(dt, StabilityLimit) stable for every model of ``models``, with an **odd** number
        of steps per output sample: the output is then the kernel's block average only
        (no FIR stage; the band filter that follows is the anti-alias filter), which keeps
        one evaluation at ~20 ms for a 25 s record (the FIR stage on every history took
        3/4 of the time).
        """
        from machdyn.integrators.stability import stable_time_step
        from machdyn.models.simulate import SAFETY
        lims = []
        for m in models:
            try:
                lims.append(stable_time_step(m))
            except (MachdynInputError, ValueError):
                continue
        lim = min(lims, key=lambda x: x.dt_max_s)
        total = int(np.ceil(1.0 / (self.fs_hz * SAFETY * lim.dt_max_s) - 1e-9))
        total += 1 - total % 2
        return 1.0 / (self.fs_hz * total), lim

    @property
    def sos(self):
        """Second-order sections of the band filter."""
        return _lowpass(self.band_hz, self.fs_hz)

    def run(self, model, *, dt_s=None, stability=None) -> CycleSimulation:
        """Simulate and return the record as one "cycle" (``.channel``: band-limited
        prediction on the recording's time grid, unit of the channel).

        The whole record is one period ``T = n / fs`` of the returned
        :class:`CycleSimulation` (cycle frequency ``fs / n``), so the hypotheses' signature
        and description code works unchanged on it (angle grid = time grid).
        """
        n, fs = int(self.n_samples), float(self.fs_hz)
        if dt_s is None:
            dt_s, stability = self.time_step([model])
        res = simulate(model, (n + 2) / fs, dt_s=dt_s, output_rate_hz=fs, stability=stability)
        y = np.asarray(self.target.extract(res), float)
        if not np.all(np.isfinite(y)):
            raise MachdynInputError("the simulation diverged", field="model",
                                    fix="check the edited parameters")
        t_grid = np.arange(n) / fs
        y_grid = CubicSpline(res.time_s, y)(np.clip(t_grid, res.time_s[0], res.time_s[-1]))
        sim = CycleSimulation(_Resampled(res, t_grid), 0, n, 0.0, n, 0.0,
                              int(np.floor(self.band_hz * n / fs)), fs / n)
        sim.channel = sosfiltfilt(self.sos, y_grid)
        return sim


class _Resampled:
    """A SimulationResult view whose histories are interpolated onto the recording's grid."""

    def __init__(self, res, t_grid):
        self._res, self._t = res, t_grid
        self.time_s = t_grid

    def _on_grid(self, y):
        return np.interp(self._t, self._res.time_s, np.asarray(y, float))

    def coordinate(self, *a, **k):
        return self._on_grid(self._res.coordinate(*a, **k))

    def force(self, *a, **k):
        return self._on_grid(self._res.force(*a, **k))

    def state(self, *a, **k):
        return self._on_grid(self._res.state(*a, **k))

    def reaction(self, *a, **k):
        return self._on_grid(self._res.reaction(*a, **k))

    def __getattr__(self, name):
        return getattr(self._res, name)


# ------------------------------------------------------------------------------------
# data, split
# ------------------------------------------------------------------------------------
@dataclass
class TimeData:
    """Training and held-out samples of one (or two) recordings, band-limited.

    Attributes
    ----------
    recorded : ndarray
        Band-limited compared channel of the estimation record (unit of the channel).
    raw : ndarray
        The compared channel as recorded (for the noise floor).
    scored : ndarray of bool
        Samples scored (filter edges and the settling time excluded).
    block : ndarray of int
        Block index per sample (-1: not scored).
    train : ndarray of bool
        Training samples of the estimation record.
    heldout_blocks : list of ndarray of int
        Sample indices of each held-out block (of the estimation record, or of the
        validation record when ``validation`` is set).
    validation : TimeData or None
        The held-out recording's data (its own predictor and model).
    """

    recorded: np.ndarray
    raw: np.ndarray
    scored: np.ndarray
    block: np.ndarray
    train: np.ndarray
    train_blocks: list
    heldout_blocks: list
    predictor: TimePredictor
    model: object
    drives: dict
    validation: "TimeData | None" = None
    reference: object = None
    drive_noise: dict = None


def _check_band(recording, band_hz, label):
    fs = float(recording.fs_hz)
    if not np.isfinite(band_hz) or band_hz <= 0:
        raise MachdynInputError(f"band of interest {band_hz!r} Hz", file=label, field="band_hz",
                                fix="give the top of the band of interest in Hz (> 0)")
    if fs < 2.0 * band_hz:
        raise MachdynInputError(
            f"sample rate {fs:g} Hz is below twice the band of interest ({band_hz:g} Hz): "
            "the band is not resolved (aliasing)", file=label, field="sample_rate_hz",
            fix=f"record at >= {2 * band_hz:g} Hz or lower the band (band_hz <= {fs / 2:g} Hz)")


def _prepare(model, recording, target, band_hz, n_blocks, *, all_train=False, label=None):
    _check_band(recording, band_hz, label)
    fs = float(recording.fs_hz)
    sos = _lowpass(band_hz, fs)
    from ._recorded_drives import swapped_recorded_drives
    from ._settling import settling_time_s
    laws = _drive_laws(model, recording, sos)
    laws.update(swapped_recorded_drives(model, recording, label))
    driven = _driven(model, laws)
    raw = np.asarray(recording[target.channel], float)
    y = sosfiltfilt(sos, raw)
    n = raw.size
    trim = int(np.ceil(2.0 / band_hz * fs))
    # the start transient of the simulation: excluded by the settling rule (_settling.py)
    trim0 = max(trim, int(np.ceil(settling_time_s(driven, n / fs) * fs)))
    n_scored = n - trim - trim0
    block_len = n_scored // int(n_blocks) if n_scored > 0 else 0
    min_block = int(np.ceil(max(8.0 / band_hz, 0.0) * fs))
    if n_scored <= 0 or block_len < max(min_block, 16):
        need = (trim + trim0 + int(n_blocks) * max(min_block, 16)) / fs
        raise MachdynInputError(
            f"record of {n / fs:.4g} s is too short for a block split: {n_blocks} blocks of at "
            f"least {max(min_block, 16) / fs:.3g} s (8 periods of the band top {band_hz:g} Hz) "
            f"plus {trim0 / fs:.3g} s at the start (filter edge and settling) and "
            f"{trim / fs:.3g} s at the end", file=label, field="time",
            fix=f"use a record of >= {need:.3g} s, fewer blocks (n_blocks >= "
                f"{2 * MIN_HELDOUT_BLOCKS}), or a higher band")
    block = np.full(n, -1, int)
    idx = np.arange(trim0, trim0 + block_len * int(n_blocks))
    block[idx] = (idx - trim0) // block_len
    blocks = [np.flatnonzero(block == b) for b in range(int(n_blocks))]
    scored = block >= 0
    if all_train:
        train_b, held_b = blocks, []
    else:
        train_b, held_b = blocks[0::2], blocks[1::2]
    train = np.zeros(n, bool)
    for b in train_b:
        train[b] = True
    pred = TimePredictor(target, fs, n, float(band_hz))
    from ._noise_floor import drive_noise_sigmas
    return TimeData(y, raw, scored, block, train, train_b, held_b, pred, driven, laws,
                    reference=model, drive_noise=drive_noise_sigmas(model, recording, laws))


# ------------------------------------------------------------------------------------
# nominal parameters
# ------------------------------------------------------------------------------------
def _local_frequency_hz(model, el):
    """sqrt(k / m) of an elastic element against the lighter dof it joins (inf: no dof)."""
    from .hypotheses.base import dof_mass, stiffness_range
    k = stiffness_range(el.params.get("stiffness", 0.0))[1]
    masses = [m for m in (dof_mass(model, el.a), dof_mass(model, el.b)) if m]
    if not masses or k <= 0:
        return 0.0
    return float(np.sqrt(k / min(masses)) / (2 * np.pi))


def nominal_parameters(model, band_hz: float, reference=None) -> list:
    """The nominal parameters a diagnosis without a cycle refits with every candidate.

    Every dof mass / inertia, the seal force and friction coefficient of every friction
    element and the clearance of every gap (so an effect accepted in an earlier step is
    refitted with the next), and the stiffness and damping of every constant
    ``spring_damper`` or ``gap_contact`` whose local natural frequency ``sqrt(k / m)``
    lies below ``RIGID_FACTOR x band_hz`` (above it the element is a rigid link within the
    band: its stiffness and damping do not change the band-limited prediction and cannot
    be identified). A damping given as ``damping_q`` is refitted as ``q``. Bounds: the
    value / 10 ... x 10 (masses / 3 ... x 3; clearances / 3 ... x 3), fitted in ``ln``.

    Parameters
    ----------
    model : Model
    band_hz : float
        Top of the band of interest, Hz.
    reference : Model, optional
        The model as given (its values are the documented initial guesses): bounds are
        taken around *its* values where it has the parameter, so an iterated diagnosis
        cannot walk a mass or a damping step by step far from its physical range.

    Returns
    -------
    list of Param
        Names ``"<id>.<key>"`` (``key`` = mass, stiffness, damping, damping_q).
    """
    from machdyn.models.model import PositionTable
    out = _nominal_parameters(model, band_hz)
    if reference is None:
        return out
    ref = {p.name: p for p in _nominal_parameters(reference, float("inf"))}
    bounded = []
    for p in out:
        r = ref.get(p.name)
        if r is not None:
            p = dataclasses.replace(p, lo=r.lo, hi=r.hi,
                                    value=float(np.clip(p.value, r.lo, r.hi)))
        bounded.append(p)
    return bounded


def _nominal_parameters(model, band_hz):
    from machdyn.models.model import PositionTable
    out = []
    for d in model.dofs:
        if d.id.startswith("diag_"):
            continue
        unit = "kg*m^2" if d.kind == "rotational" else "kg"
        out.append(Param(f"{d.id}.mass", float(d.mass), d.mass / MASS_RANGE,
                         d.mass * MASS_RANGE, unit, log=True, nominal=True,
                         description=f"mass of {d.id} (nominal, refitted)"))
    for el in model.elements:
        if el.type == "coulomb_friction":
            for key, unit in (("seal_force", "N"), ("mu", "1")):
                v = el.params.get(key)
                if v is not None and not isinstance(v, PositionTable) and float(v) > 0:
                    out.append(Param(f"{el.id}.{key}", float(v), float(v) / NOMINAL_RANGE,
                                     float(v) * NOMINAL_RANGE, unit, log=True, nominal=True,
                                     description=f"{key.replace('_', ' ')} of {el.id} (refitted)"))
            continue
        if el.type == "gap_contact":
            g = float(el.params["clearance_total"])
            if g > 0:
                out.append(Param(f"{el.id}.clearance_total", g, g / 3.0, g * 3.0, "m", log=True,
                                 nominal=True, description=f"total clearance of {el.id} (refitted)"))
        if el.type not in ("spring_damper", "gap_contact") or el.id.startswith("diag_"):
            continue
        if _local_frequency_hz(model, el) > RIGID_FACTOR * band_hz:
            continue
        k = el.params.get("stiffness")
        if not isinstance(k, PositionTable) and k is not None and float(k) > 0:
            out.append(Param(f"{el.id}.stiffness", float(k), float(k) / NOMINAL_RANGE,
                             float(k) * NOMINAL_RANGE, "N/m", log=True, nominal=True,
                             description=f"stiffness of {el.id} (nominal, refitted)"))
        for key, unit in (("damping", "N*s/m"), ("damping_q", "s")):
            c = el.params.get(key)
            if c is not None and float(c) > 0:
                out.append(Param(f"{el.id}.{key}", float(c), float(c) / NOMINAL_RANGE,
                                 float(c) * NOMINAL_RANGE, unit, log=True, nominal=True,
                                 description=f"{key.replace('_', ' ')} of {el.id} (nominal, refitted)"))
    return out


def _with_nominals(model, values: dict):
    for name, v in values.items():
        target, key = name.rsplit(".", 1)
        model = model.with_params(target, **{key: float(v)})
    return model


# ------------------------------------------------------------------------------------
# locate
# ------------------------------------------------------------------------------------
def white_noise_sigma(x) -> float:
    """Robust white measurement-noise standard deviation from second differences.

    ``d = x[k+1] - 2 x[k] + x[k-1]`` removes a signal that is smooth at the sample rate;
    white noise of variance s^2 gives ``var(d) = 6 s^2``. Robust form: ``median(d^2) /
    (6 * 0.4549)`` (0.4549 = median of chi^2_1), insensitive to the steps and spikes of
    the signal itself. An upper bound when the signal is not smooth at the sample rate.

    Parameters
    ----------
    x : array_like
        Recorded samples (any unit).

    Returns
    -------
    float
        Noise standard deviation, unit of ``x``.
    """
    d = np.diff(np.asarray(x, float), 2)
    return float(np.sqrt(np.median(d * d) / (6.0 * stats.chi2.median(1))))


def locate_in_time(residual_raw, fs_hz: float, band_hz: float, noise_sigma: float, *,
                   false_alarm_rate: float = 0.01, segment_s: float | None = None,
                   scored=None, n_lines: int = 3, carried_noise=None,
                   white_gain=None) -> Mismatch:
    """Where in time and in which bands a residual stands above the measurement-noise floor.

    * **Noise floor**: white Gaussian noise of standard deviation ``noise_sigma`` (from
      :func:`white_noise_sigma` of the recording): a Hann-windowed segment's periodogram
      bin ``P = |X|^2 / (fs sum w^2)`` is then ``s^2 / fs x chi^2_2 / 2`` (one-sided x 2).
    * **Time windows**: per segment (length ``segment_s``, default ``max(1 s, 8 / band)``,
      50 % overlap) the in-band power of the unwindowed segment, summed over its ``m``
      independent DFT bins, against ``chi^2_{2m}``; Bonferroni over segments at
      ``alpha / 2``.
    * **Bands**: the Welch average over the segments (``nu = 2 K_eff`` degrees of freedom,
      ``K_eff`` for Hann at 50 % overlap) per bin against ``chi^2_nu / nu``; Bonferroni over
      the in-band bins at ``alpha / 4``; contiguous significant bins are one band.
    * **Lines** (candidate modes): bins whose Welch power exceeds the *local* continuum
      (median over 3-15 Hz on either side: a lightly damped mode is a few Hz wide) by the
      same ``chi^2_nu`` rule at ``alpha / 4``; the strongest
      ``n_lines`` local maxima are reported as narrow bands (``lo_order`` None).

    * **Carried noise** (``carried_noise``, :mod:`._noise_floor`): a realisation of the
      driving channels' noise in the prediction; its Welch spectrum on the same segments,
      median-smoothed, is added to the white floor bin by bin (the floor is then
      coloured: the inverse setup's twice-differentiated displacement noise at the top of
      the band is floor, not mismatch).

    The false-alarm rate is family-wise over the three families (Bonferroni: each is
    conservative for overlapping segments / correlated bins). It holds for white Gaussian
    measurement noise; coloured sensor noise inside the band would be reported as
    mismatch (the floor is then optimistic: state it with the result).

    Parameters
    ----------
    residual_raw : ndarray
        Recording minus model (not band-limited), unit of the channel.
    fs_hz, band_hz : float
        Sample rate and top of the band of interest, Hz.
    noise_sigma : float
        Measurement-noise standard deviation, unit of the channel.
    false_alarm_rate : float
        alpha (family-wise).
    segment_s : float, optional
    scored : ndarray of bool, optional
        Samples to analyse (default all).
    n_lines : int
        Most spectral lines reported.

    Returns
    -------
    Mismatch
        ``resampling = "none (analytic chi-square null, Bonferroni)"``.
    """
    alpha = float(false_alarm_rate)
    fs = float(fs_hz)
    r = np.asarray(residual_raw, float)
    t_all = np.arange(r.size) / fs
    if scored is not None:
        idx = np.flatnonzero(scored)
        r, t_all = r[idx[0]:idx[-1] + 1], t_all[idx[0]:idx[-1] + 1]
    seg = int(round((segment_s or max(1.0, 8.0 / band_hz)) * fs))
    seg = max(16, min(seg, r.size // 4))
    hop = seg // 2
    w = np.hanning(seg)
    starts = np.arange(0, r.size - seg + 1, hop)
    frames = np.stack([r[s:s + seg] * w for s in starts])
    spec = np.fft.rfft(frames, axis=1)
    freq = np.fft.rfftfreq(seg, 1.0 / fs)
    p = np.abs(spec) ** 2 / (fs * np.sum(w ** 2)) * 2.0          # one-sided PSD, unit^2/Hz
    p0 = max(noise_sigma, 1e-300) ** 2 / fs * 2.0                  # white floor, unit^2/Hz
    p0 = np.full(freq.size, p0)
    if white_gain is not None:
        p0 = np.maximum(p0 * np.asarray(white_gain(freq), float), 1e-300)
    if carried_noise is not None:
        from ._noise_floor import smoothed_psd
        c = np.asarray(carried_noise, float)
        if scored is not None:
            c = c[idx[0]:idx[-1] + 1]
        pc = np.abs(np.fft.rfft(np.stack([c[s:s + seg] * w for s in starts]), axis=1)) ** 2
        p0 = p0 + smoothed_psd((pc / (fs * np.sum(w ** 2)) * 2.0).mean(axis=0))
    inb = (freq > 0) & (freq <= band_hz)
    m = int(inb.sum())
    # time windows: the in-band power of each *unwindowed* segment (rectangular: the DFT
    # bins of white noise are then independent, so the sum is exactly p0 chi^2_{2m} / 2;
    # Hann-windowed neighbours are correlated and the sum's tail is heavier)
    rect = np.abs(np.fft.rfft(np.stack([r[s:s + seg] for s in starts]), axis=1)) ** 2
    stat_t = (rect[:, inb] / (fs * seg) * 2.0 / p0[inb]).sum(axis=1) * 2.0
    thr_t = stats.chi2.isf(alpha / 2 / len(starts), 2 * m)
    above_t = stat_t > thr_t
    windows = []
    for i, stop in _runs(above_t, False, 0):
        j = stop - 1
        k = i + int(np.argmax(stat_t[i:j + 1]))
        zt = float(stat_t[k] / (2 * m))
        windows.append(Window(None, None, float(t_all[starts[i]]),
                              float(t_all[min(starts[j] + seg - 1, t_all.size - 1)]),
                              zt, None, float(t_all[starts[k] + seg // 2])))
    # bands: Welch average
    k_seg = len(starts)
    k_eff = k_seg / (1.0 + 2 * 0.167 ** 2 * (k_seg - 1) / k_seg)   # Hann, 50 % overlap (Welch 1967)
    nu = 2.0 * k_eff
    welch = p.mean(axis=0)
    thr_b = stats.chi2.isf(alpha / 4 / m, nu) / nu
    sig = inb & (welch > thr_b * p0)
    bands = []
    df = fs / seg
    fi = np.flatnonzero(inb)
    for i, stop in _runs(sig, False, 0):
        j = stop - 1
        kk = i + int(np.argmax(welch[i:j + 1]))
        bands.append(Band(float(max(freq[i] - df / 2, 0.0)), float(freq[j] + df / 2), int(i),
                          int(j), float(welch[kk] / p0[kk]), float(freq[kk])))
    # lines above the local continuum
    half = max(6, int(round(15.0 / df)))
    gap = max(2, int(round(3.0 / df)))
    cont = np.array([np.median(np.r_[welch[max(q - half, 1):max(q - gap, 1)],
                                     welch[q + gap + 1:q + half + 1]]) if q > gap else np.inf
                     for q in range(freq.size)])
    ratio = np.where(inb & np.isfinite(cont) & (cont > 0), welch / np.where(cont > 0, cont, 1), 0)
    thr_l = stats.chi2.isf(alpha / 4 / m, nu) / nu
    peaks = [q for q in fi if 1 <= q < freq.size - 1 and ratio[q] > thr_l
             and welch[q] >= welch[q - 1] and welch[q] >= welch[q + 1] and welch[q] > thr_b * p0[q]]
    peaks = sorted(peaks, key=lambda q: -ratio[q])[:int(n_lines)]
    lines = [Band(float(freq[q] - df), float(freq[q] + df), None, None, float(ratio[q]),
                  float(freq[q])) for q in peaks]
    noise = NoiseFloor("white measurement noise from second differences of the recording "
                       "(median form); analytic chi-square null of Hann-windowed short-time "
                       f"spectra ({seg / fs:.3g} s segments, 50 % overlap), Bonferroni",
                       None, None, None, float(noise_sigma))
    p_val = float(min(1.0, min(stats.chi2.sf(stat_t.max(), 2 * m) * len(starts) * 2,
                               stats.chi2.sf((welch[inb] / p0[inb]).max() * nu, nu) * m * 4)))
    return Mismatch(tuple(sorted(windows, key=lambda x: -x.peak_z)),
                    tuple(lines + sorted(bands, key=lambda b: -b.peak_z)), alpha,
                    {"time_segment_chi2": float(thr_t / (2 * m)), "band_chi2": float(thr_b),
                     "line_over_continuum": float(thr_l)},
                    {"time_segment_chi2": float(stat_t.max() / (2 * m)),
                     "band_chi2": float((welch[inb] / p0[inb]).max()),
                     "line_over_continuum": float(ratio.max()) if ratio.size else 0.0},
                    p_val, noise, n_boot=1, resampling="none (analytic chi-square null, Bonferroni; n_boot=1: no replicates)",
                    method="short-time spectra vs measurement-noise floor",
                    extra={"segment_s": seg / fs, "psd_hz": freq, "psd": welch,
                           "psd_floor": p0, "segment_times_s": t_all[starts] + seg / (2 * fs),
                           "segment_stat": stat_t / (2 * m), "stft": p[:, inb],
                           "stft_freq_hz": freq[inb]})


@dataclass
class _View:
    """What a hypothesis' signature reads of an alignment, for a record without a cycle."""

    residual_tsa: np.ndarray
    simulated_tsa: np.ndarray
    max_order: int
    cycle_frequency_hz: float

    @property
    def analysis_orders(self):
        return np.arange(1, self.max_order + 1)


# ------------------------------------------------------------------------------------
# fit
# ------------------------------------------------------------------------------------
class _Evaluator:
    """Prediction of a (nominals + hypothesis) parameter vector, cached per vector."""

    def __init__(self, data: TimeData, base_model, hyp, where, params, dt_s=None):
        self.data, self.base, self.hyp, self.where = data, base_model, hyp, where
        self.params = list(params)
        self.free = [i for i, p in enumerate(params) if p.hi > p.lo]
        self.fixed = {p.name: p.value for p in params}
        self.cache = {}
        self.nfev = 0
        self.dt_s, self.stability = dt_s, None
        if dt_s is None:
            self._stable_bounds()

    def _stable_bounds(self):
        """Fix one time step for the fit, stable at the bound corners; bounds that would
        need a step below MIN_DT_RATIO x the base model's are narrowed toward the start
        (halved in the fitted units, at most 8 times) - the cycle path's rule."""
        from ._fit import MIN_DT_RATIO
        dt_base, _ = self.data.predictor.time_step([self.base])
        for _ in range(8):
            corners, bad = [], []
            for side in ("lo", "hi"):
                vals = {p.name: getattr(p, side) if i in self.free else p.value
                        for i, p in enumerate(self.params)}
                try:
                    m = self.model_for(vals)
                    d, _ = self.data.predictor.time_step([m])
                except (MachdynInputError, ValueError):
                    d, m = 0.0, None
                if d < MIN_DT_RATIO * dt_base:
                    bad.append(side)
                if m is not None:
                    corners.append(m)
            if not bad:
                break
            for i in self.free:
                p = self.params[i]
                if "hi" in bad:
                    hi = np.sqrt(p.hi * p.value) if p.log else 0.5 * (p.hi + p.value)
                    p = dataclasses.replace(p, hi=max(hi, p.value))
                if "lo" in bad:
                    lo = np.sqrt(p.lo * p.value) if p.log else 0.5 * (p.lo + p.value)
                    p = dataclasses.replace(p, lo=min(lo, p.value))
                self.params[i] = p
        try:
            init = self.model_for({p.name: p.value for p in self.params})
            corners.append(init)
        except (MachdynInputError, ValueError):
            pass
        self.dt_s, self.stability = self.data.predictor.time_step(corners or [self.base])

    def values(self, z):
        v = dict(self.fixed)
        for zi, i in zip(z, self.free):
            p = self.params[i]
            v[p.name] = float(np.clip(_from_z(p, zi), p.lo, p.hi))
        return v

    def model_for(self, vals):
        nom = {k: v for k, v in vals.items() if "." in k}
        m = _with_nominals(self.base, nom)
        if self.hyp is not None:
            m = self.hyp.apply(m, self.where, {k: v for k, v in vals.items() if "." not in k})
        return m

    def predict(self, z, data=None):
        """Band-limited prediction on ``data`` (default: the estimation record; the
        validation record's own drive is applied to the same model)."""
        data = data or self.data
        key = (id(data), tuple(np.round(np.asarray(z, float), 12)))
        if key not in self.cache:
            self.nfev += 1
            m = _driven(self.model_for(self.values(z)), data.drives)
            self.cache[key] = data.predictor.run(m, dt_s=self.dt_s, stability=self.stability).channel
            if len(self.cache) > 64:
                self.cache.pop(next(iter(self.cache)))
        return self.cache[key]


def _offset(y, pred, mask):
    return float(np.mean(y[mask] - pred[mask]))


#: A nominal parameter is held (not refitted) when changing it by a factor e changes the
#: normalised training residual by less than this fraction of its norm at the start:
#: the data cannot move it (e.g. a link's stiffness while nothing loads the link).
SENSITIVITY_MIN = 0.01


def _fit(ev: _Evaluator, sigma, *, n_coarse=7, max_nfev=30, coarse=(), n_always=0,
         n_starts=1):
    """Bounded least squares of the training samples (offset eliminated in closed form).

    Coarse scan of the ``coarse`` parameters; from each of the ``n_starts`` best scan
    points (the best per value of the first scanned parameter) a sensitivity screen of the
    others (parameters ``>= n_always``; :data:`SENSITIVITY_MIN`), then ``trf`` on the
    rest; the lowest cost wins.
    Returns the full z, the Jacobian (zero columns for held parameters) and the held
    parameter indices (into ``ev.free``)."""
    d = ev.data
    mask = d.train
    y = d.recorded

    def resid(z):
        try:
            pr = ev.predict(z)
        except (MachdynInputError, ValueError, FloatingPointError):
            return np.full(int(mask.sum()), 1e3)
        r = (y[mask] - pr[mask])
        r = (r - r.mean()) / sigma
        return r if np.all(np.isfinite(r)) else np.full(r.size, 1e3)

    params, free = ev.params, ev.free
    z0 = np.array([_to_z(params[i], params[i].value) for i in free])
    zlo = np.array([_to_z(params[i], params[i].lo) for i in free])
    zhi = np.array([_to_z(params[i], params[i].hi) for i in free])
    if not free:
        return z0, np.zeros((int(mask.sum()), 0)), []
    scan = [(float(np.sum(resid(z0) ** 2)), z0)]
    axes = [free.index(i) for i in coarse if i in free][:2]
    if axes and n_coarse > 1:
        grids = [np.linspace(zlo[j], zhi[j], n_coarse) for j in axes]
        for point in np.array(np.meshgrid(*grids, indexing="ij")).reshape(len(axes), -1).T:
            z = z0.copy()
            z[axes] = point
            scan.append((float(np.sum(resid(z) ** 2)), z))
    # starts: the best scan point per value of the first scanned parameter, best n_starts
    # (a clearance or a frequency has separated local minima; the refinement of each
    # start lets the other parameters follow into its valley)
    per_value = {}
    for c, z in scan:
        key = round(float(z[axes[0]]), 9) if axes else 0.0
        if key not in per_value or c < per_value[key][0]:
            per_value[key] = (c, z)
    starts = [z for _c, z in sorted(per_value.values(), key=lambda t: t[0])[:max(1, n_starts)]]
    best = None
    for z_s in starts:
        out = _refine(resid, z_s, zlo, zhi, free, n_always, max_nfev)
        cost = float(np.sum(resid(out[0]) ** 2))
        if best is None or cost < best[0]:
            best = (cost,) + out
    return best[1:]


def _refine(resid, z_start, zlo, zhi, free, n_always, max_nfev):
    """Sensitivity screen + bounded least squares from one start (see :func:`_fit`)."""
    start = np.clip(z_start, zlo + 1e-9 * (zhi - zlo), zhi - 1e-9 * (zhi - zlo))
    r0 = resid(start)
    j0 = _central_jacobian(resid, start, zlo, zhi)
    norm = float(np.linalg.norm(r0)) or 1.0
    held = [k for k, i in enumerate(free)
            if i >= n_always and np.linalg.norm(j0[:, k]) < SENSITIVITY_MIN * norm]
    act = [k for k in range(len(free)) if k not in held]

    def full(zs):
        z = start.copy()
        z[act] = zs
        return z

    def resid_a(zs):
        return resid(full(zs))

    jac = np.zeros_like(j0)
    if not act:
        return start, jac, held
    ls = least_squares(resid_a, start[act], bounds=(zlo[act], zhi[act]), x_scale="jac",
                       jac=lambda zs: _central_jacobian(resid_a, zs, zlo[act], zhi[act]),
                       method="trf", max_nfev=max_nfev * len(act), xtol=1e-6, ftol=1e-8)
    jac[:, act] = ls.jac
    return full(ls.x), jac, held


@dataclass
class _BaseFit:
    model: object
    values: dict
    std: dict
    offset: float
    predicted: np.ndarray
    heldout_predicted: list
    n_eff: float
    rss: float
    params: list


def _sandwich(jac, r_train, data, free):
    """Block sandwich covariance of the fitted z (see the module docstring)."""
    if not free or jac.size == 0:
        return np.zeros(0)
    idx_train = np.flatnonzero(data.train)
    pos = {b: k for k, b in enumerate(idx_train)}
    a = jac.T @ jac
    g = np.array([jac[[pos[i] for i in blk]].T @ r_train[[pos[i] for i in blk]]
                  for blk in data.train_blocks])
    meat = np.cov(g, rowvar=False, ddof=1).reshape(len(free), len(free)) * len(data.train_blocks)
    a_inv = np.linalg.pinv(a)
    return np.sqrt(np.clip(np.diag(a_inv @ meat @ a_inv), 0, None))


def _param_report(params, free, vals, std_z, z_hat, zlo, zhi, held=()):
    out = {}
    for i, p in enumerate(params):
        if i not in free:
            continue
        k = free.index(i)
        v = vals[p.name]
        if k in held:
            out[p.name] = {"value": float(v), "std": None, "unit": p.unit,
                           "source": p.description + " [held: the data do not move it]",
                           "nominal": p.nominal, "initial": p.value, "held": True}
            continue
        sd = v * std_z[k] if p.log else std_z[k] * max(abs(p.value), (p.hi - p.lo) / 20.0, 1e-300)
        at_bound = (abs(z_hat[k] - zlo[k]) < 1e-6 * (zhi[k] - zlo[k]) or
                    abs(z_hat[k] - zhi[k]) < 1e-6 * (zhi[k] - zlo[k]))
        out[p.name] = {"value": float(v), "std": float(sd) if np.isfinite(sd) else None,
                       "unit": p.unit, "source": p.description + (" [at bound]" if at_bound else ""),
                       "nominal": p.nominal, "initial": p.value}
    return out


def fit_base(model, data: TimeData, band_hz, *, seed=0) -> _BaseFit:
    """Refit the base model's nominal parameters (and the offset) on the training blocks."""
    params = nominal_parameters(model, band_hz, reference=data.reference)
    ev = _Evaluator(data, model, None, None, params)
    sigma0 = float(np.std(data.recorded[data.train])) or 1.0
    z, jac, held = _fit(ev, sigma0, coarse=())
    params = ev.params
    vals = ev.values(z)
    pred = ev.predict(z)
    off = _offset(data.recorded, pred, data.train)
    r = data.recorded - pred - off
    n_eff = effective_sample_size(r[data.train], kind="variance")
    std_z = _sandwich(jac, (r[data.train]) / sigma0, data, ev.free)
    zlo = np.array([_to_z(params[i], params[i].lo) for i in ev.free])
    zhi = np.array([_to_z(params[i], params[i].hi) for i in ev.free])
    rep = _param_report(params, ev.free, vals, std_z, z, zlo, zhi, held)
    rep["offset"] = {"value": off, "std": _offset_std(r, data), "unit": data.predictor.target.unit,
                     "source": "constant channel offset (nuisance: sensor zero / drive bias)",
                     "nominal": True, "initial": 0.0}
    ho = []
    src = data.validation or data
    pr_h = ev.predict(z, data.validation) if data.validation else pred
    for blk in src.heldout_blocks:
        ho.append(pr_h[blk] + off)
    return _BaseFit(ev.model_for(vals), vals, rep, off, pred + off, ho, float(n_eff),
                    float(np.sum(r[data.train] ** 2)), params)


def _offset_std(r, data):
    means = np.array([r[b].mean() for b in data.train_blocks])
    return float(np.std(means, ddof=1) / np.sqrt(means.size)) if means.size > 1 else None


def fit_time_candidate(effect, where, params, base: _BaseFit, data: TimeData, band_hz, *,
                       signature=0.0, seed=0, n_coarse=7, max_nfev=30) -> CandidateFit:
    """Fit one candidate (hypothesis parameters + the nominal ones + offset) and score it.

    Parameters
    ----------
    effect : str
    where : Place
    params : list of Param
        The hypothesis' parameters.
    base : _BaseFit
        The refitted base model (its nominal values start the candidate's).
    data : TimeData
    band_hz : float

    Returns
    -------
    CandidateFit
        With ``improvement`` per held-out block and the report fields.
    """
    t0 = time.perf_counter()
    hyp = HYPOTHESES[effect]
    out = CandidateFit(effect, where, signature=float(signature))
    base_model = base.model
    try:
        nominal = nominal_parameters(base_model, band_hz, reference=data.reference)
        all_params = list(params) + nominal
        ev = _Evaluator(data, base_model, hyp, where, all_params)
        out.n_params = len([i for i in ev.free if i < len(params)])
        sigma0 = float(np.std(data.recorded[data.train])) or 1.0
        coarse = tuple(i for i in hyp.coarse_parameters if i < len(params))
        names = [p.name for p in all_params]
        if len(coarse) < 2 and where.element and f"{where.element}.stiffness" in names:
            # a clearance (or a contact law) trades off against the stiffness of the same
            # element - a softer contact takes over part of the force-free travel - so the
            # coarse grid spans both (a 1-D scan at the base stiffness misses the valley)
            coarse = coarse + (names.index(f"{where.element}.stiffness"),)
        z, jac, held = _fit(ev, sigma0, n_coarse=n_coarse, max_nfev=max_nfev, coarse=coarse,
                            n_always=len(params))
        all_params = ev.params
        vals = ev.values(z)
        pred = ev.predict(z)
        off = _offset(data.recorded, pred, data.train)
        r = data.recorded - pred - off
        std_z = _sandwich(jac, r[data.train] / sigma0, data, ev.free)
        zlo = np.array([_to_z(all_params[i], all_params[i].lo) for i in ev.free])
        zhi = np.array([_to_z(all_params[i], all_params[i].hi) for i in ev.free])
        out.params = _param_report(all_params, ev.free, vals, std_z, z, zlo, zhi, held)
        out.params["offset"] = {"value": off, "std": _offset_std(r, data),
                                "unit": data.predictor.target.unit,
                                "source": "constant channel offset (nuisance)", "nominal": True,
                                "initial": base.offset}
        out.model = ev.model_for(vals)
        _score(out, base, data, pred + off, ev, z, off, seed)
        sim = data.predictor.run(out.model)
        out.description = hyp.describe(where, {k: v for k, v in vals.items() if "." not in k}, sim)
        out.nfev = ev.nfev
    except Exception as exc:  # noqa: BLE001 - a candidate that cannot run is reported
        out.error = f"{type(exc).__name__}: {exc}"
    out.runtime_s = time.perf_counter() - t0
    return out


def _score(out, base, data, pred_c, ev, z, off, seed):
    y = data.recorded
    tr = data.train
    out.predicted, out.base_predicted = pred_c, base.predicted
    out.nrmse_before = nrmse(y[tr], base.predicted[tr])
    out.nrmse_after = nrmse(y[tr], pred_c[tr])
    src = data.validation or data
    pr_h = (ev.predict(z, data.validation) + off) if data.validation else pred_c
    yh = src.recorded
    hb = np.concatenate(src.heldout_blocks)
    base_h = np.concatenate(base.heldout_predicted)
    out.heldout_nrmse_before = nrmse(yh[hb], base_h)
    out.heldout_nrmse_after = nrmse(yh[hb], pr_h[hb])
    rss_c = float(np.sum((y[tr] - pred_c[tr]) ** 2))
    out.n_eff = base.n_eff
    out.bic_delta = base.n_eff * np.log(max(rss_c, 1e-300) / max(base.rss, 1e-300)) + \
        out.n_params * np.log(base.n_eff)
    e_b = np.array([np.mean((yh[b] - pb) ** 2) for b, pb in zip(src.heldout_blocks,
                                                                   base.heldout_predicted)])
    e_c = np.array([np.mean((yh[b] - pr_h[b]) ** 2) for b in src.heldout_blocks])
    out.improvement, out.heldout_sq_error = e_b - e_c, e_c
    out.p_value = _sign_flip_p(out.improvement, np.random.default_rng(seed))
    out.heldout_predicted = pr_h


# ------------------------------------------------------------------------------------
# the diagnosis
# ------------------------------------------------------------------------------------
@dataclass
class TimeStep:
    """One iteration of the time-domain diagnosis."""

    step: int
    base: _BaseFit
    mismatch: Mismatch
    fits: list
    decision: object
    mismatch_after: Mismatch | None = None


@dataclass
class TimeDiagnosisResult:
    """What :func:`diagnose_in_time` found (``diagnose`` returns it for records without a
    cycle).

    Attributes
    ----------
    report : dict
        Validates against ``docs/diagnose.schema.json``.
    verdict : str
    best : CandidateFit or None
    steps : list of TimeStep
    model : Model
        The base model with every accepted effect (and refitted nominal values).
    base : _BaseFit
        The refitted base model of the first step.
    mismatch : Mismatch
        Of the refitted base model.
    data : TimeData
    runtime_s : float
    """

    report: dict
    verdict: str
    best: object
    steps: list
    model: object
    base: object
    mismatch: object
    data: object
    runtime_s: float = 0.0
    files: dict = field(default_factory=dict)
    titles: str = ""
    final_prediction: np.ndarray | None = None

    @property
    def accepted(self) -> list:
        """The named effects in order (the best candidate of every accepted step)."""
        return [s.decision.best for s in self.steps if s.decision.best is not None]

    @property
    def alignment(self):
        return None

    def write(self, out_dir, *, figures: bool = True) -> dict:
        """Write ``report.json``, ``report.md`` and figures to ``out_dir`` (atomic)."""
        self.files = _write(self, out_dir, figures=figures)
        return self.files


def _mismatch_of(data, pred, fs, band_hz, alpha, carried=None):
    """Locate: the raw residual against the recording's white floor (windows, bands, lines),
    with the bands and lines kept only where they also stand above the floor of the
    driving channels.

    The second test (:mod:`._noise_floor`) takes the recording through the prediction's
    own filter path — the band filter acts on the prediction once more when band-limited
    sidecar drives prescribe inputs (:func:`._noise_floor.filter_passes`) — against the
    white floor shaped by that path's gain plus the noise the drives carry in
    (``carried``, :func:`._noise_floor.carried_noise`). A band or line of the first test
    with no overlap in the second is the drives' noise or the filter's roll-off at the
    band edge (the inverse setup's "mode at the top of the band"), not mismatch, and
    proposes no ``unmodelled_mode`` place. The time windows (and so whether a mismatch is
    significant while any remains) are the first test's.
    """
    from ._noise_floor import filter_passes, filtered_white_gain
    sigma = white_noise_sigma(data.raw)
    mm = locate_in_time(data.raw - pred, fs, band_hz, sigma, false_alarm_rate=alpha,
                        scored=data.scored)
    passes = filter_passes(data)
    if carried is None and passes == 1:
        return mm
    rec = np.asarray(data.raw, float)
    for _ in range(passes):
        rec = sosfiltfilt(data.predictor.sos, rec)
    col = locate_in_time(rec - pred, fs, band_hz, sigma, false_alarm_rate=alpha,
                         scored=data.scored, carried_noise=carried,
                         white_gain=filtered_white_gain(data.predictor.sos, fs, passes))

    def confirmed(b):          # the band's peak lies in a band or line of the second test
        return any(c.lo_hz <= b.peak_hz <= c.hi_hz for c in col.bands)
    extra = dict(mm.extra)
    extra.update(psd_floor_with_drives=col.extra["psd_floor"], psd_with_drives=col.extra["psd"],
                 bands_not_above_drive_floor=[[b.lo_hz, b.hi_hz] for b in mm.bands
                                              if not confirmed(b)])
    return dataclasses.replace(mm, bands=tuple(b for b in mm.bands if confirmed(b)), extra=extra)


def _candidates(hyps, model, mismatch, view, sim, exclude=(), force_scale=None, hold=None):
    """The cycle path's candidate list (places, parameters, signatures) on the record view.

    ``force_scale`` (N, when the compared channel is a force): a *new* force parameter's
    upper bound is raised to twice the residual's peak, so an effect as strong as the
    mismatch itself (a damper's friction, kN) is inside the search range whatever scale
    the hypothesis guessed from the model's own forces (an inertia force, N).
    """
    from ._diagnose import _candidates as cyc_candidates
    from ._diagnose import _hold_params
    out = cyc_candidates(hyps, model, mismatch, view, sim, exclude=exclude)
    if force_scale:
        out = [(e, w, [dataclasses.replace(p, hi=max(p.hi, 2.0 * force_scale))
                       if (p.unit == "N" and not p.nominal and p.hi > p.lo) else p
                       for p in params], sig) for e, w, params, sig in out]
    return [(e, w, _hold_params(e, params, hold), sig) for e, w, params, sig in out]


def _practical(fits, min_improvement):
    """Split fits: those whose held-out NRMSE improves by >= min_improvement (relative)."""
    ok, small = [], []
    for f in fits:
        gain = (1.0 - f.heldout_nrmse_after / f.heldout_nrmse_before
                if f.error is None and f.heldout_nrmse_before > 0 else 0.0)
        (ok if gain >= min_improvement else small).append(f)
    return ok, small


def diagnose_in_time(model, recording, *, channel=None, effects=None, jobs=1,
                     false_alarm_rate=0.01, seed=0, out_dir=None, progress=True, band_hz=None,
                     validation=None, n_blocks=N_BLOCKS, max_steps=3, max_candidates=20,
                     min_improvement=0.05, hold=None, figures=True,
                     title="") -> TimeDiagnosisResult:
    """Diagnose a recording without a cycle (see the module docstring and ``docs/diagnose.md``).

    Parameters
    ----------
    model, recording : Model or path, Recording or path
    channel : str, optional
        Compared channel (default: the only measured channel with a dof).
    effects : list of str or str, optional
        Hypotheses (default: the whole vocabulary).
    jobs : int
        Worker processes for the candidate fits.
    false_alarm_rate : float
        alpha of the locate step and level of the held-out test.
    seed : int
    out_dir : path, optional
    progress : bool
    band_hz : float, optional
        Top of the band of interest, Hz (default ``0.4 fs``).
    validation : Recording or path, optional
        A second recording of the same machine (other excitation) used as the held-out
        data: the whole first record trains. Default: alternate blocks of one record.
    n_blocks : int
        Contiguous blocks of the estimation record (even: training, odd: held-out); with
        ``validation`` the validation record is cut into ``n_blocks // 2`` held-out blocks.
    max_steps, max_candidates : int
    min_improvement : float
        Practical significance: a candidate is named only when it also lowers the held-out
        NRMSE by at least this fraction (default 5 %). With 10^4 correlated samples the
        statistical tests pass a 1 % gain that is a band-edge detail (a link's dynamics, the
        filter) rather than missing physics; such candidates are listed, not named.
    hold : dict, optional
        ``{"effect.parameter": value}``: hypothesis parameters held at a value the user
        knows (physics, not the answer), e.g. ``{"coulomb_friction.friction_coefficient":
        1e-4}`` for a brake whose normal force is an applied constant band tension (no
        friction proportional to the transmitted force). Reported with the candidates.
    figures : bool
    title : str
        Figure title prefix (e.g. ``"measured (EMPS benchmark)"``).

    Returns
    -------
    TimeDiagnosisResult

    Raises
    ------
    MachdynInputError
        Unknown channel or dof, wrong unit, a drive channel on a non-input, a record too
        short for the block split, a sample rate below twice the band of interest.
    """
    from ._diagnose import _load, _run_fits
    t_start = time.perf_counter()
    alpha = float(false_alarm_rate)
    model, recording = _load(model, recording)
    hyps = get_hypotheses(effects)
    from ._diagnose import _check_hold
    hold = _check_hold(hold, hyps)
    label = getattr(recording, "path", None)
    target = resolve_target(model, recording, channel)
    band = float(0.4 * recording.fs_hz if band_hz is None else
                 (band_hz[1] if np.ndim(band_hz) else band_hz))
    n_blocks = int(n_blocks)
    if n_blocks // 2 < MIN_HELDOUT_BLOCKS and validation is None:
        raise MachdynInputError(f"n_blocks={n_blocks} leaves {n_blocks // 2} held-out blocks",
                                field="n_blocks",
                                fix=f"use n_blocks >= {2 * MIN_HELDOUT_BLOCKS}")
    data = _prepare(model, recording, target, band, n_blocks, all_train=validation is not None,
                    label=label)
    if validation is not None:
        _, vrec = _load(model, validation)
        vtarget = resolve_target(model, vrec, target.channel)
        if abs(float(vrec.fs_hz) - float(recording.fs_hz)) > 1e-9 * recording.fs_hz:
            raise MachdynInputError(f"validation recording at {vrec.fs_hz:g} Hz, estimation at "
                                    f"{recording.fs_hz:g} Hz", file=getattr(vrec, "path", None),
                                    field="sample_rate_hz", fix="use recordings of one sample rate")
        vd = _prepare(model, vrec, vtarget, band, max(n_blocks // 2, MIN_HELDOUT_BLOCKS),
                      all_train=True, label=getattr(vrec, "path", None))
        vd.heldout_blocks = vd.train_blocks
        data.validation = vd
    steps, current, tried = [], data.model, set()
    base = fit_base(current, data, band, seed=seed)
    first_base = base
    from ._noise_floor import carried_noise
    carried = carried_noise(data, base.model, seed=seed)
    mm = _mismatch_of(data, base.predicted, recording.fs_hz, band, alpha, carried)
    mm_k = mm
    for k in range(int(max_steps)):
        if not mm_k.significant:
            break
        sim = data.predictor.run(base.model)
        view = _View(np.where(data.scored, data.recorded - base.predicted, 0.0), sim.channel,
                     sim.max_order, sim.cycle_frequency_hz)
        scale = (float(np.max(np.abs(view.residual_tsa)))
                 if target.unit in ("N", "N*m") else None)
        cands = _candidates(hyps, base.model, mm_k, view, sim, exclude=tried,
                            force_scale=scale, hold=hold)[:int(max_candidates)]
        fits = _run_fits(cands, fit_time_candidate, (base, data, band), jobs=jobs,
                         seed=seed + 1000 * k, progress=progress)
        ok, small = _practical(fits, float(min_improvement))
        dec = decide(ok, alpha)
        dec.ranked = dec.ranked + sorted(small, key=lambda f: f.bic_delta)
        steps.append(TimeStep(k + 1, base, mm_k, fits, dec))
        if dec.best is None:
            break
        tried.add((dec.best.effect, dec.best.where))
        base = fit_base(dec.best.model, data, band, seed=seed)
        # keep the candidate's fitted values (the refit of the accepted model starts there)
        mm_k = _mismatch_of(data, base.predicted, recording.fs_hz, band, alpha, carried)
        steps[-1].mismatch_after = mm_k
    current = base.model
    result = _assemble(model, recording, target, first_base, mm, steps, current, alpha, data)
    result.runtime_s = time.perf_counter() - t_start
    result.titles = title
    result.final_prediction = base.predicted
    if out_dir is not None:
        result.write(out_dir, figures=figures)
    return result


def _assemble(model, recording, target, base, mm, steps, current, alpha, data):
    from ._diagnose import _recording_info, _verdict_and_sequence
    from ._report import build_report
    verdict, best, tied, candidates, sequence = _verdict_and_sequence(mm, steps)
    nb = nrmse(data.recorded[data.scored], base.predicted[data.scored])
    report = build_report(mm, candidates=candidates,
                          best=None if best is None else best.to_report(), tied=tied,
                          sequence=sequence, verdict=verdict, nrmse_before=nb,
                          recording=_recording_info(recording, target),
                          model=str(model.source or model.name))
    return TimeDiagnosisResult(report, verdict, best, steps, current, base, mm, data)


# ------------------------------------------------------------------------------------
# writing
# ------------------------------------------------------------------------------------
def time_summary(result) -> str:
    """The verdict for an engineer, one sentence per accepted effect."""
    from ._write import effect_sentence
    from ._write import unexplained_sentence
    rep = result.report
    if result.verdict == "unexplained_mismatch":
        return unexplained_sentence(rep)
    if result.verdict == "no_significant_mismatch":
        return ("No significant mismatch above the noise floor "
                f"(raw-sample NRMSE {rep['nrmse_before']:.3f}).")
    if result.verdict == "ambiguous":
        return "Ambiguous: " + " and ".join(rep["tied"]) + " explain the held-out data equally."
    lines = []
    for s in result.steps:
        b = s.decision.best
        if b is None:
            continue
        lines.append(effect_sentence(b))
    return "Step " + ". Step ".join(f"{i + 1}: {t}" for i, t in enumerate(lines)) + "."


def _write(result, out_dir, *, figures=True):
    import json
    from pathlib import Path
    from machdyn.io.atomic import atomic_write_text
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    files = {}
    if figures:
        from machdyn.plotting.diagnose_time import time_diagnosis_figures
        files.update(time_diagnosis_figures(result, out))
    files["report.json"] = out / "report.json"
    atomic_write_text(files["report.json"], json.dumps(result.report, indent=2) + "\n")
    rep = result.report
    mm = rep["mismatch"]
    rec = rep.get("recording", {})
    md = [f"# Diagnosis (record without a cycle): {rep.get('model')} vs {rec.get('file')}"
          + (" (synthetic)" if rec.get("synthetic") else " (measured)"), "",
          f"**Verdict: {rep['verdict']}.** {time_summary(result)}", "",
          f"Channel `{rec.get('channel')}` [{rec.get('unit')}]; base model refitted "
          f"(nominal parameters + offset): raw-sample NRMSE {rep['nrmse_before']:.4f}.",
          f"Noise floor: {mm['noise_floor']['method']}; sigma = {mm['noise_floor']['rms']:.4g} "
          f"{rec.get('unit')}; family-wise false-alarm rate {mm['false_alarm_rate']:g}.",
          f"Windows (s): {', '.join(f'{a:.2f}-{b:.2f}' for a, b in mm['windows_s'][:8]) or 'none'}"
          + (" ..." if len(mm['windows_s']) > 8 else ""),
          f"Bands (Hz): {', '.join(f'{a:.1f}-{b:.1f}' for a, b in mm['bands_hz']) or 'none'}", "",
          "## Candidates (first step)", "",
          "| candidate | held-out NRMSE before → after | ΔBIC | p | n params |",
          "|---|---|---|---|---|"]
    for c in rep["candidates"]:
        ho_b, ho_a = c.get("heldout_nrmse_before"), c.get("heldout_nrmse_after")
        md.append(f"| {c['effect']}@{c['where']['label']} | "
                  f"{'' if ho_b is None else f'{ho_b:.4f}'} → {'' if ho_a is None else f'{ho_a:.4f}'} | "
                  f"{c['bic_delta']:.4g} | {c['significance']['p_value']:.3g} | {c['n_params']} |")
    md += ["", "## Sequence", ""]
    for s in (rep.get("sequence") or []):
        md.append(f"{s['step']}. {s['effect']} at {s['where']['label']}: held-out NRMSE "
                  f"{s['heldout_nrmse_after']:.4f}, ΔBIC {s['bic_delta']:.4g}, p {s['p_value']:.3g}")
    md += ["", "## Figures", ""]
    for k, p in files.items():
        if k.startswith("fig_"):
            md.append(f"![{k}]({Path(p).name})")
    files["report.md"] = out / "report.md"
    atomic_write_text(files["report.md"], "\n".join(md) + "\n")
    return files
