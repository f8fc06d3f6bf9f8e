"""Output-member recovery from case vibration on the virtual bench (Dalpiaz & Maggiore 1992, Sec. 4.1-4.2).

The paper's procedure, step by step (Mechanical Systems and Signal Processing 6(6) 517-534):

1. **FRF** (Sec. 4.1, Fig. 10). On the machine in *sound* condition, output-member and case
   accelerations are acquired at seven speeds, 260-500 rpm; auto and cross spectra are averaged
   over 140 segments (20 per speed) in 0-5000 Hz; the Hv estimate with the output-member
   acceleration as *input* and the case acceleration as *output* gives ``H_cm``
   (``F_c = H_cm F_m``), with its coherence (poor below ~20 Hz). Here:
   :func:`estimate_member_to_case_frf` (bench runs) / :func:`frf_from_records` (any records),
   both through ``machdyn.signal.frf_estimate`` with one record per speed.
2. **Filter function** ``G_mc = 1 / H_cm`` (``machdyn.signal.filter_function``), regularised
   where ``|H|`` is small ("low amplitude is generally confined to very narrow bands", so
   smoothing is the paper's remedy; Tikhonov regularisation and magnitude smoothing are both
   available).
3. **Recovery** (Sec. 4.1, Figs 11-13). One cycle of case acceleration — the time-synchronous
   average over the run with the tach — its cycle spectrum ``F_c`` (revolution harmonics),
   ``F_m = G_mc F_c`` on every harmonic above the 4th; harmonics 0..4 (DC is harmonic 0) copied
   from an output-member spectrum measured once in sound condition and stored (the monitoring
   procedure of Sec. 4.2); inverse FFT to exactly one cycle: :func:`recover_member_cycle`.
   ``copy_up_to_harmonic=None`` is the "without copy" variant of Fig. 12.

Frequency resolution of the FRF (the segment length). ``fs = 12 800 Hz``, ``nperseg = 8192``:
``df = 1.5625 Hz``, segment ``T = 0.64 s``. Why:

* *Case-mode bandwidths.* The bench case modes have half-power bandwidths ``B = 2 zeta f``:
  11.1 Hz (158 Hz, 3.5 %), 15.7 Hz (196 Hz, 4 %), 43.8 Hz (730 Hz, 3 %). A Hann window biases a
  resonance peak low by about ``1.1 (df/B)^2`` (machdyn.signal._frf docstring): 2.2 % at the
  narrowest case mode with ``df = 1.5625 Hz``, 8.8 % with 3.125 Hz, 35 % with 6.25 Hz.
* *Revolution frequency.* The excitation is periodic: at one speed both signals are lines at
  ``k f_rev`` (4.33-8.33 Hz for 260-500 rpm) with nothing between them but noise. A Hann main
  lobe is ``4 df`` = 6.25 Hz wide, so at one speed some bins fall between lines; the seven
  speeds interleave their lines (the k-th harmonics spread over ``k x 4 Hz``), which fills every
  bin above a few tens of Hz. A finer ``df`` (0.78 Hz) would leave empty bins well above 20 Hz
  and double the bench time; a coarser one biases the case peaks. The segment also spans 2.8
  (260 rpm) to 5.3 (500 rpm) revolutions, so every segment contains whole shocks.
* *Interpolation onto the 500 rpm harmonics* (8.33 Hz apart) for the recovery is then over a
  grid 5.3 times finer than the harmonics (``machdyn.signal.interpolate_frf``).

The "true" member -> case relation. It is not a linear time-invariant path: the case is driven
by the bearing forces (lever pin, prismatic guide) of a non-linear mechanism (backlash,
Hertz contact, position-dependent T and k3), not by the output-member acceleration. The ratio
``F_c / F_m`` therefore depends on speed and condition; the Hv estimate pooled over speeds is a
best linear approximation of it, which is exactly the paper's caveat: "Strictly speaking, the
FRF can be defined only for a linear, time invariant system ... since the purpose is not
system identification but signal recovery, the use of the FRF in order to obtain a filtering
function is allowable". What *is* a fixed LTI truth on the bench is the case accelerance
force -> case acceleration (``machdyn.bench.CaseStructure.frf``): its modes are where the
estimated ``|H_cm|`` must peak.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Callable, Sequence

import numpy as np

from machdyn.errors import MachdynInputError
from machdyn.signal import (FRFEstimate, cycle_from_spectrum, cycle_spectrum, filter_function,
                      frf_estimate, interpolate_frf, recover_cycle_spectrum, tach_edge_times,
                      time_synchronous_average)

__all__ = [
    "PAPER_FRF_SPEEDS_RPM",
    "FRF_SEGMENT_LENGTH",
    "MemberToCaseFRF",
    "CycleMeasurement",
    "RecoveredCycle",
    "restored_band_nrmse",
    "record_length_for_averages",
    "frf_from_records",
    "estimate_member_to_case_frf",
    "measure_cycle",
    "recover_member_cycle",
    "band_rms",
    "mean_in_band",
    "peak_frequency_in_band",
    "low_coherence_edge_hz",
]

#: The seven test speeds of Sec. 4.1 ("seven different angular speeds, ranging from 260 to
#: 500 rpm"; the paper does not list them: equally spaced by 40 rpm), rpm.
PAPER_FRF_SPEEDS_RPM = (260.0, 300.0, 340.0, 380.0, 420.0, 460.0, 500.0)
#: Segment length of the FRF estimate at the bench recording rate 12 800 Hz: df = 1.5625 Hz
#: (reasoning in the module docstring), samples.
FRF_SEGMENT_LENGTH = 8192


# ------------------------------------------------------------------ results
@dataclass(frozen=True)
class MemberToCaseFRF:
    """Estimated FRF ``H_cm`` from output-member acceleration (input) to case acceleration (output).

    Attributes
    ----------
    estimate : machdyn.signal.FRFEstimate
        H1, H2, Hv, coherence and the averaged spectra; ``hv`` in (m/s^2)/(m/s^2) = 1.
    speeds_rpm : tuple of float
        Cam speeds of the pooled runs, rpm.
    averages_per_speed : int
        Segments averaged per speed (the paper: 20).
    condition : str
        Bench condition of the runs (the paper: sound).
    seed : int or None
        Bench seed.
    max_frequency_hz : float
        Upper end of the range the estimate is valid for (the paper: 5000 Hz; the anti-alias
        filter cuts above), Hz.
    params_files : tuple of str
        Parameter files the bench used (provenance).
    """

    estimate: FRFEstimate
    speeds_rpm: tuple
    averages_per_speed: int
    condition: str
    seed: int | None
    max_frequency_hz: float
    params_files: tuple = field(default_factory=tuple)

    @property
    def frequency_hz(self) -> np.ndarray:
        """Frequency axis, Hz."""
        return self.estimate.frequency_hz

    @property
    def hv(self) -> np.ndarray:
        """Hv estimate of ``H_cm``, dimensionless (case per output-member acceleration)."""
        return self.estimate.hv

    @property
    def coherence(self) -> np.ndarray:
        """Ordinary coherence, dimensionless in [0, 1]."""
        return self.estimate.coherence

    @property
    def n_averages(self) -> int:
        """Total number of averaged segments (the paper: 140)."""
        return self.estimate.n_averages

    @property
    def resolution_hz(self) -> float:
        """Frequency resolution ``fs / nperseg``, Hz."""
        return self.estimate.resolution_hz


@dataclass(frozen=True)
class CycleMeasurement:
    """One cycle (cam revolution) of a channel: time-synchronous average and its spectrum.

    Attributes
    ----------
    cycle : ndarray, shape (samples_per_rev,)
        TSA over the run, unit of the channel (m/s^2).
    spectrum : ndarray of complex
        ``machdyn.signal.cycle_spectrum(cycle)``: bin k = revolution harmonic k (DC = 0),
        a cosine of amplitude A gives ``|c_k| = A/2``.
    revolution_frequency_hz : float
        Mean revolution frequency from the tach, Hz.
    n_revolutions : int
        Revolutions averaged.
    """

    cycle: np.ndarray
    spectrum: np.ndarray
    revolution_frequency_hz: float
    n_revolutions: int

    @property
    def samples_per_rev(self) -> int:
        """Samples per revolution."""
        return int(self.cycle.size)

    @property
    def time_s(self) -> np.ndarray:
        """Time of each sample from the tach edge, s (0 ... T_rev)."""
        return np.arange(self.cycle.size) / (self.cycle.size * self.revolution_frequency_hz)

    @property
    def harmonic_frequency_hz(self) -> np.ndarray:
        """Frequency of each spectrum bin ``k f_rev``, Hz."""
        return self.revolution_frequency_hz * np.arange(self.spectrum.size)


@dataclass(frozen=True)
class RecoveredCycle:
    """Output-member cycle recovered from case vibration (Dalpiaz & Maggiore 1992, Sec. 4.1).

    Attributes
    ----------
    cycle : ndarray
        Recovered output-member acceleration over one revolution, m/s^2.
    spectrum : ndarray of complex
        Its cycle spectrum ``F_m`` (harmonics 0..n/2).
    case : CycleMeasurement
        The case cycle it was recovered from (``F_c`` = ``case.spectrum``).
    filter_at_harmonics : ndarray of complex
        ``G_mc(k f_rev)`` used on every harmonic (also on copied ones, for reference), 1.
    copied_harmonics : ndarray of int
        Harmonics taken from the stored reference spectrum (empty without copy).
    max_frequency_hz : float
        Harmonics above this were set to zero (outside the FRF's valid range), Hz.
    """

    cycle: np.ndarray
    spectrum: np.ndarray
    case: CycleMeasurement
    filter_at_harmonics: np.ndarray
    copied_harmonics: np.ndarray
    max_frequency_hz: float

    @property
    def revolution_frequency_hz(self) -> float:
        """Revolution frequency, Hz."""
        return self.case.revolution_frequency_hz

    @property
    def time_s(self) -> np.ndarray:
        """Time of each sample from the tach edge, s."""
        return self.case.time_s

    @property
    def harmonic_frequency_hz(self) -> np.ndarray:
        """Frequency of each spectrum bin, Hz."""
        return self.case.harmonic_frequency_hz


# ------------------------------------------------------------------ FRF
def _check_count(value, field_name: str, minimum: int = 1) -> int:
    if isinstance(value, bool) or int(value) != value or value < minimum:
        raise MachdynInputError(f"{field_name} must be an integer >= {minimum}, got {value!r}",
                                field=field_name, fix=f"give an integer >= {minimum}")
    return int(value)


def record_length_for_averages(n_averages: int, nperseg: int, overlap: float = 0.5) -> int:
    """Samples a record needs to give exactly ``n_averages`` Welch segments.

    Parameters
    ----------
    n_averages : int
        Segments wanted (the paper: 20 per speed).
    nperseg : int
        Segment length, samples.
    overlap : float
        Overlap fraction in [0, 1) (``floor(overlap * nperseg)`` samples shared).

    Returns
    -------
    int
        ``nperseg + (n_averages - 1) * (nperseg - floor(overlap * nperseg))``, samples.
    """
    n = _check_count(n_averages, "averages_per_speed")
    nperseg = _check_count(nperseg, "nperseg", 8)
    if not 0.0 <= overlap < 1.0:
        raise MachdynInputError(f"overlap must be in [0, 1), got {overlap}", field="overlap",
                                fix="use e.g. 0.5")
    step = nperseg - int(math.floor(overlap * nperseg))
    return nperseg + (n - 1) * step


def frf_from_records(member_records: Sequence, case_records: Sequence, fs_hz: float, *,
                     averages_per_speed: int, nperseg: int = FRF_SEGMENT_LENGTH,
                     overlap: float = 0.5, window: str = "hann") -> FRFEstimate:
    """Hv / H1 / H2 and coherence pooled over several runs, exactly ``averages_per_speed`` each.

    Dalpiaz & Maggiore 1992, Sec. 4.1: "autopower spectra of the two signals were evaluated over
    140 averages (20 averages for each speed) ... The Hv estimation of the FRF was then
    evaluated considering output member acceleration as input and case acceleration as
    output". Each record is cut to the first :func:`record_length_for_averages` samples so that
    every run contributes the same number of segments.

    Parameters
    ----------
    member_records, case_records : sequence of array_like
        Output-member (input) and case (output) accelerations, m/s^2, one pair per run,
        sampled together at ``fs_hz``.
    fs_hz : float
        Sample rate, Hz.
    averages_per_speed : int
        Segments per run.
    nperseg : int
        Segment length, samples (default 8192: 1.5625 Hz at 12.8 kHz, see module docstring).
    overlap : float
        Segment overlap fraction (default 0.5).
    window : str
        Window (default Hann).

    Returns
    -------
    machdyn.signal.FRFEstimate
        ``n_averages = len(records) * averages_per_speed``.

    Raises
    ------
    MachdynInputError
        A record shorter than needed, unequal numbers of records.
    """
    member_records = list(member_records)
    case_records = list(case_records)
    if not member_records or len(member_records) != len(case_records):
        raise MachdynInputError(f"{len(member_records)} member records but {len(case_records)} "
                                "case records", field="case_records",
                                fix="give one case record per member record (one pair per speed)")
    need = record_length_for_averages(averages_per_speed, nperseg, overlap)
    cut_m, cut_c = [], []
    for i, (m, c) in enumerate(zip(member_records, case_records)):
        m = np.asarray(m, dtype=float)
        c = np.asarray(c, dtype=float)
        if m.size < need or c.size < need:
            raise MachdynInputError(
                f"run {i} has {min(m.size, c.size)} samples, {need} are needed for "
                f"{averages_per_speed} averages of {nperseg} samples ({overlap:.0%} overlap)",
                field=f"member_records[{i}]", fix="record longer runs or ask for fewer averages")
        cut_m.append(m[:need])
        cut_c.append(c[:need])
    est = frf_estimate(cut_m, cut_c, fs_hz, nperseg=nperseg, window=window, overlap=overlap)
    assert est.n_averages == len(cut_m) * averages_per_speed
    return est


def _default_bench():
    from machdyn.studies.dalpiaz1992._bench import run_bench  # imported late, no cycle
    return run_bench


def estimate_member_to_case_frf(speeds_rpm: Sequence[float] = PAPER_FRF_SPEEDS_RPM,
                                averages_per_speed: int = 20, *, seed: int,
                                condition: str = "sound", nperseg: int = FRF_SEGMENT_LENGTH,
                                overlap: float = 0.5, max_frequency_hz: float = 5000.0,
                                settle_revolutions: int = 0,
                                bench: Callable | None = None,
                                progress: bool = False) -> MemberToCaseFRF:
    """The paper's FRF between output member and case, measured on the virtual bench.

    Dalpiaz & Maggiore 1992, Sec. 4.1, Fig. 10: bench runs (sound condition) at each speed,
    output-member acceleration as input, case acceleration as output, ``averages_per_speed``
    Hann segments per speed pooled (7 x 20 = 140), Hv estimate and coherence over 0 -
    ``max_frequency_hz`` (the paper: 0-5000 Hz, shown to 1000 Hz).

    Parameters
    ----------
    speeds_rpm : sequence of float
        Cam speeds, rpm (default the seven of the paper, 260-500 rpm by 40).
    averages_per_speed : int
        Segments per speed (default 20).
    seed : int
        Bench seed (profile deviations, noise); the same machine at every speed.
    condition : str
        Bench condition (default "sound", as in the paper).
    nperseg : int
        Segment length, samples (default 8192, df = 1.5625 Hz at 12.8 kHz).
    overlap : float
        Segment overlap (default 0.5).
    max_frequency_hz : float
        Upper end of the estimated range, Hz (default 5000).
    settle_revolutions : int
        Revolutions dropped at the start of every run, default 0 (``run_bench`` already
        discards its own settling revolutions).
    bench : callable, optional
        ``bench(condition, speed_rpm=..., n_revolutions=..., seed=...) -> BenchRun``
        (default ``machdyn.studies.run_bench``); any object with ``.recording`` holding
        channels "member_acc" and "case_acc" works (tests pass a linear synthetic bench).
    progress : bool
        Show a tqdm bar over the speeds.

    Returns
    -------
    MemberToCaseFRF
    """
    speeds = tuple(float(s) for s in speeds_rpm)
    if not speeds or any(not (math.isfinite(s) and s > 0) for s in speeds):
        raise MachdynInputError(f"speeds must be positive rpm, got {speeds_rpm!r}",
                                field="speeds_rpm", fix="e.g. (260, 300, 340, 380, 420, 460, 500)")
    n_avg = _check_count(averages_per_speed, "averages_per_speed")
    settle = _check_count(settle_revolutions, "settle_revolutions", 0)
    bench = _default_bench() if bench is None else bench
    members, cases, params_files = [], [], []
    fs = None
    iterator = speeds
    if progress:
        from tqdm.auto import tqdm
        iterator = tqdm(speeds, desc="FRF bench runs", unit="speed")
    need = record_length_for_averages(n_avg, nperseg, overlap)
    for s in iterator:
        # the record length in revolutions needs the recording rate: the bench's 12.8 kHz
        # first, the run's own rate if it differs (one re-run, only for a non-default bench)
        fs_try = fs if fs is not None else 12800.0
        for _ in range(2):
            n_rev = int(math.ceil(need / fs_try * s / 60.0)) + settle + 1
            run = bench(condition, speed_rpm=s, n_revolutions=n_rev, seed=seed)
            rec = run.recording
            if float(rec.fs_hz) == fs_try:
                break
            fs_try = float(rec.fs_hz)
        fs = float(rec.fs_hz)
        start = int(round(settle * 60.0 / s * fs))
        members.append(np.asarray(rec["member_acc"], dtype=float)[start:])
        cases.append(np.asarray(rec["case_acc"], dtype=float)[start:])
        params_files.extend(str(p) for p in getattr(run, "params_files", ()) or ())
    est = frf_from_records(members, cases, fs, averages_per_speed=n_avg, nperseg=nperseg,
                           overlap=overlap)
    if not 0 < max_frequency_hz <= fs / 2:
        raise MachdynInputError(f"max_frequency_hz={max_frequency_hz} outside (0, fs/2 = {fs / 2}]",
                                field="max_frequency_hz", fix="use e.g. 5000 Hz")
    return MemberToCaseFRF(est, speeds, n_avg, condition, seed, float(max_frequency_hz),
                           tuple(dict.fromkeys(params_files)))


# ------------------------------------------------------------------ cycles
def measure_cycle(run, channel: str, *, samples_per_rev: int | None = None) -> CycleMeasurement:
    """Time-synchronous average of one channel of a bench run over its revolutions (tach).

    Parameters
    ----------
    run : BenchRun or machdyn.io.Recording
        A run (its ``.recording``) or a recording with a tach channel.
    channel : str
        Channel name, e.g. "case_acc" or "member_acc".
    samples_per_rev : int, optional
        Angle samples per revolution. Default: the largest even number with
        ``samples_per_rev * max_speed <= fs`` for the fastest tach-measured revolution: 1534
        at 500 rpm and 12.8 kHz (fs / f_rev = 1536 exactly, but the interpolated tach edges
        make some revolutions a hair shorter), so the order band reaches 6392 Hz, above the
        5000 Hz analysis range.

    Returns
    -------
    CycleMeasurement
    """
    rec = getattr(run, "recording", run)
    if rec.tach_channel is None:
        raise MachdynInputError("the recording has no tach channel", field="tach_channel",
                                fix="record a once-per-revolution tach (role tach)")
    fs = float(rec.fs_hz)
    edges = tach_edge_times(rec[rec.tach_channel], fs)
    if edges.size < 2:
        raise MachdynInputError(f"only {edges.size} tach edges in the record", field="tach",
                                fix="record at least one full revolution")
    durations = np.diff(edges)
    if samples_per_rev is None:
        samples_per_rev = 2 * int(math.floor(fs * durations.min() / 2.0 * (1 - 1e-9)))
    tsa = time_synchronous_average(np.asarray(rec[channel], dtype=float), fs,
                                   samples_per_rev=int(samples_per_rev), tach_times_s=edges)
    f_rev = 1.0 / float(np.mean(durations[: tsa.n_revolutions]))
    return CycleMeasurement(tsa.average, cycle_spectrum(tsa.average), f_rev, tsa.n_revolutions)


def _frf_grid(frf):
    """(frequency_hz, h, coherence, max_frequency_hz) from the accepted FRF forms."""
    if isinstance(frf, MemberToCaseFRF):
        return frf.frequency_hz, frf.hv, frf.coherence, frf.max_frequency_hz
    if isinstance(frf, FRFEstimate):
        return frf.frequency_hz, frf.hv, frf.coherence, float(frf.frequency_hz[-1])
    try:
        f, h = frf
    except (TypeError, ValueError):
        raise MachdynInputError(f"cannot read an FRF from {type(frf).__name__}", field="frf",
                                fix="pass a MemberToCaseFRF, an FRFEstimate or (frequency_hz, h)"
                                ) from None
    f = np.asarray(f, dtype=float)
    return f, np.asarray(h, dtype=complex), None, float(f[-1])


def recover_member_cycle(case_cycle_or_run, frf, *, reference_spectrum,
                         copy_up_to_harmonic: int | None = 4, regularisation: float = 1e-3,
                         smoothing_bins: int = 1, coherence_weighting: bool = False,
                         revolution_frequency_hz: float | None = None,
                         samples_per_rev: int | None = None,
                         max_frequency_hz: float | None = None) -> RecoveredCycle:
    """Recover the output-member acceleration over one cycle from case acceleration.

    Dalpiaz & Maggiore 1992, Sec. 4.1-4.2: ``G_mc = 1/H_cm`` (regularised), case cycle spectrum
    ``F_c`` (TSA over the run with the tach, then its harmonics), ``F_m = G_mc F_c`` above the
    ``copy_up_to_harmonic``-th revolution harmonic, harmonics 0..``copy_up_to_harmonic`` copied
    from the stored sound-condition output spectrum, inverse FFT to one cycle.

    Parameters
    ----------
    case_cycle_or_run : BenchRun, Recording, CycleMeasurement or array_like
        A run / recording (its "case_acc" channel is time-synchronously averaged with the
        tach), an already measured case cycle, or one revolution of case acceleration
        (m/s^2; then ``revolution_frequency_hz`` is required).
    frf : MemberToCaseFRF, machdyn.signal.FRFEstimate or (frequency_hz, h)
        ``H_cm`` (case per output-member acceleration); its Hv is used.
    reference_spectrum : array_like of complex or CycleMeasurement or None
        Stored output-member cycle spectrum (``cycle_spectrum`` convention, at least
        ``copy_up_to_harmonic + 1`` bins), measured once in sound condition; None only
        with ``copy_up_to_harmonic=None``.
    copy_up_to_harmonic : int or None
        Highest harmonic copied (default 4, the paper); None = the "without copy" variant
        (every harmonic, DC included, through ``G``).
    regularisation : float
        ``eps / max|H|`` of the Tikhonov inverse (``machdyn.signal.filter_function``),
        default 1e-3: ``|G| <= 1/(2 eps)`` and ``G`` within ``(eps/|H|)^2`` of ``1/H``.
    smoothing_bins : int
        Odd width of the moving average of ``|H|`` before inversion (default 1: none).
    coherence_weighting : bool
        Multiply ``G`` by the coherence (Wiener weighting), default False (the paper's
        plain inverse).
    revolution_frequency_hz : float, optional
        Needed only when a bare cycle array is given, Hz.
    samples_per_rev : int, optional
        For runs/recordings: angle samples per revolution (see :func:`measure_cycle`).
    max_frequency_hz : float, optional
        Harmonics above are set to zero (default: the FRF's valid range, 5000 Hz).

    Returns
    -------
    RecoveredCycle
    """
    if isinstance(case_cycle_or_run, CycleMeasurement):
        case = case_cycle_or_run
    elif hasattr(case_cycle_or_run, "recording") or hasattr(case_cycle_or_run, "tach_channel"):
        case = measure_cycle(case_cycle_or_run, "case_acc", samples_per_rev=samples_per_rev)
    else:
        if revolution_frequency_hz is None:
            raise MachdynInputError("a bare case cycle needs its revolution frequency",
                                    field="revolution_frequency_hz",
                                    fix="pass revolution_frequency_hz = rpm / 60")
        cyc = np.asarray(case_cycle_or_run, dtype=float)
        case = CycleMeasurement(cyc, cycle_spectrum(cyc), float(revolution_frequency_hz), 1)
    freq, h, coh, f_valid = _frf_grid(frf)
    f_max = f_valid if max_frequency_hz is None else float(max_frequency_hz)
    in_range = freq <= f_max * (1 + 1e-12)
    freq, h = freq[in_range], h[in_range]
    # Hv is undefined (0/0) where the cross spectrum is exactly zero, e.g. the detrended DC bin
    h = np.where(np.isfinite(h), h, 0.0)
    weights = None
    if coherence_weighting:
        if coh is None:
            raise MachdynInputError("coherence weighting needs the coherence", field="frf",
                                    fix="pass a MemberToCaseFRF or FRFEstimate")
        weights = np.where(np.isfinite(coh[in_range]), coh[in_range], 0.0)
    g = filter_function(h, regularisation=regularisation, coherence=weights,
                        smoothing_bins=smoothing_bins)
    c = case.spectrum
    harm_hz = case.revolution_frequency_hz * np.arange(c.size)
    n_valid = int(np.count_nonzero(harm_hz <= min(f_max, freq[-1]) * (1 + 1e-12)))
    ref = None
    if copy_up_to_harmonic is not None:
        if reference_spectrum is None:
            raise MachdynInputError("the low-harmonic copy needs the stored reference spectrum",
                                    field="reference_spectrum",
                                    fix="pass measure_cycle(sound_run, 'member_acc').spectrum, "
                                        "or copy_up_to_harmonic=None")
        ref = getattr(reference_spectrum, "spectrum", reference_spectrum)
        ref = np.asarray(ref, dtype=complex)
    spec = np.zeros_like(c)
    spec[:n_valid] = recover_cycle_spectrum(c[:n_valid], case.revolution_frequency_hz, freq, g,
                                            reference_spectrum=ref,
                                            copy_up_to_harmonic=copy_up_to_harmonic)
    g_h = np.zeros(c.size, dtype=complex)
    g_h[:n_valid] = interpolate_frf(freq, g, harm_hz[:n_valid])
    copied = (np.arange(min(int(copy_up_to_harmonic) + 1, n_valid))
              if copy_up_to_harmonic is not None else np.zeros(0, dtype=int))
    cycle = cycle_from_spectrum(spec, case.cycle.size)
    return RecoveredCycle(cycle, spec, case, g_h, copied, f_max)


# ------------------------------------------------------------------ band metrics
def restored_band_nrmse(measured, recovered, *, first_harmonic: int, max_frequency_hz: float,
                        revolution_frequency_hz: float | None = None) -> float:
    """NRMSE of the part of the cycle that the filter function restores (Figs 11–13 check).

    Dalpiaz & Maggiore 1992, Sec. 4.2 copy harmonics 0–4 from a stored spectrum and restore
    the rest with ``G_mc``. Those low harmonics hold most of the output member's cycle energy
    (about 90 % on the bench), so a whole-cycle NRMSE passes even when ``G`` restores nothing.
    This score uses only the restored harmonics ``first_harmonic <= k <= K``,
    ``K f_rev <= max_frequency_hz`` (Parseval over the one-sided cycle spectrum)::

        sqrt( sum_k |R_k - M_k|^2 / sum_k |M_k|^2 )

    Parameters
    ----------
    measured, recovered : CycleMeasurement / RecoveredCycle or array_like of complex
        Measured and recovered cycle spectra (``machdyn.signal.cycle_spectrum`` convention,
        bin k = harmonic k), or objects with ``.spectrum``.
    first_harmonic : int
        Lowest harmonic scored (``copy_up_to_harmonic + 1``: 5 in the paper).
    max_frequency_hz : float
        Highest frequency restored (the FRF's valid range), Hz.
    revolution_frequency_hz : float, optional
        ``f_rev``, Hz; default ``measured.revolution_frequency_hz``.

    Returns
    -------
    float
        0 for a perfect restoration; exactly 1 when nothing is restored (``G = 0``).

    Raises
    ------
    MachdynInputError
        Spectra of different lengths, no harmonic in the band, or a band without energy.
    """
    f_rev = getattr(measured, "revolution_frequency_hz", revolution_frequency_hz)
    if revolution_frequency_hz is not None:
        f_rev = revolution_frequency_hz
    if f_rev is None:
        raise MachdynInputError("bare spectra need the revolution frequency",
                                field="revolution_frequency_hz", fix="pass rpm / 60")
    f_rev = float(f_rev)
    m = np.asarray(getattr(measured, "spectrum", measured), dtype=complex)
    r = np.asarray(getattr(recovered, "spectrum", recovered), dtype=complex)
    if m.shape != r.shape:
        raise MachdynInputError(f"measured spectrum has {m.size} bins, recovered {r.size}",
                                field="recovered", fix="recover with the measured cycle's "
                                                       "samples_per_rev")
    k = np.arange(m.size)
    sel = (k >= int(first_harmonic)) & (k * f_rev <= float(max_frequency_hz) * (1 + 1e-12))
    if not sel.any():
        raise MachdynInputError(f"no harmonic from {first_harmonic} up to {max_frequency_hz} Hz",
                                field="first_harmonic", fix="lower it or raise max_frequency_hz")
    energy = float(np.sum(np.abs(m[sel]) ** 2))
    if energy == 0.0:
        raise MachdynInputError("the measured cycle has no energy in the restored band",
                                field="measured", fix="check the channel")
    return float(np.sqrt(np.sum(np.abs(r[sel] - m[sel]) ** 2) / energy))


def band_rms(spectrum, revolution_frequency_hz: float, f_lo_hz: float, f_hi_hz: float) -> float:
    """RMS over one cycle of the harmonics of a cycle spectrum inside ``[f_lo, f_hi]``.

    ``sqrt(sum_k 2 |c_k|^2)`` over harmonics ``k f_rev`` in the band (Parseval for the
    ``cycle_spectrum`` convention, ``0 < k < n/2``): the RMS of the band-passed cycle.

    Parameters
    ----------
    spectrum : array_like of complex
        Cycle spectrum ``c_k`` (bin k = harmonic k).
    revolution_frequency_hz : float
        ``f_rev``, Hz.
    f_lo_hz, f_hi_hz : float
        Band edges, Hz (inclusive).

    Returns
    -------
    float
        Band RMS, unit of the cycle (m/s^2).

    Raises
    ------
    MachdynInputError
        No harmonic in the band.
    """
    c = np.asarray(spectrum, dtype=complex)
    f = revolution_frequency_hz * np.arange(c.size)
    sel = (f >= f_lo_hz) & (f <= f_hi_hz) & (np.arange(c.size) > 0)
    if not sel.any():
        raise MachdynInputError(f"no revolution harmonic in {f_lo_hz}-{f_hi_hz} Hz "
                                f"(f_rev = {revolution_frequency_hz:.4g} Hz)", field="f_lo_hz",
                                fix="widen the band")
    return float(np.sqrt(2.0 * np.sum(np.abs(c[sel]) ** 2)))


def mean_in_band(frequency_hz, values, f_lo_hz: float, f_hi_hz: float) -> float:
    """Mean of ``values`` over the bins with ``f_lo <= f < f_hi`` (e.g. coherence 0-20 Hz).

    Parameters
    ----------
    frequency_hz : array_like
        Frequency axis, Hz.
    values : array_like
        Values on that axis (finite ones are averaged).
    f_lo_hz, f_hi_hz : float
        Band, Hz.

    Returns
    -------
    float
        Mean over the band's bins.
    """
    f = np.asarray(frequency_hz, dtype=float)
    v = np.asarray(values, dtype=float)
    sel = (f >= f_lo_hz) & (f < f_hi_hz) & np.isfinite(v)
    if not sel.any():
        raise MachdynInputError(f"no bin in {f_lo_hz}-{f_hi_hz} Hz", field="f_lo_hz",
                                fix="widen the band")
    return float(np.mean(v[sel]))


def peak_frequency_in_band(frequency_hz, magnitude, f_lo_hz: float, f_hi_hz: float) -> float:
    """Frequency of the largest value of ``magnitude`` with ``f_lo <= f <= f_hi``.

    Parameters
    ----------
    frequency_hz : array_like
        Frequency axis, Hz.
    magnitude : array_like
        E.g. ``abs(frf.hv)`` on that axis.
    f_lo_hz, f_hi_hz : float
        Search band, Hz.

    Returns
    -------
    float
        Peak frequency, Hz (bin centre).
    """
    f = np.asarray(frequency_hz, dtype=float)
    m = np.asarray(magnitude, dtype=float)
    sel = (f >= f_lo_hz) & (f <= f_hi_hz) & np.isfinite(m)
    if not sel.any():
        raise MachdynInputError(f"no bin in {f_lo_hz}-{f_hi_hz} Hz", field="f_lo_hz",
                                fix="widen the band")
    return float(f[sel][np.argmax(m[sel])])


def low_coherence_edge_hz(frequency_hz, coherence, *, level: float = 0.8,
                          hold_hz: float = 10.0, f_max_hz: float = 1000.0) -> float:
    """Upper edge of the low-frequency band of poor coherence (the paper: "0 to about 20 Hz").

    The lowest frequency ``f0`` from which the coherence stays at or above ``level`` over
    ``[f0, f0 + hold_hz]``.

    Parameters
    ----------
    frequency_hz, coherence : array_like
        Coherence ``gamma^2`` on its frequency axis (Hz, increasing).
    level : float
        Coherence counted as good (default 0.8).
    hold_hz : float
        How long it must stay good, Hz (default 10 Hz).
    f_max_hz : float
        Search limit, Hz.

    Returns
    -------
    float
        ``f0``, Hz; ``nan`` if the coherence never stays good below ``f_max_hz``.
    """
    f = np.asarray(frequency_hz, dtype=float)
    c = np.asarray(coherence, dtype=float)
    good = np.isfinite(c) & (c >= level)
    for i in np.flatnonzero(good & (f <= f_max_hz)):
        span = (f >= f[i]) & (f <= f[i] + hold_hz)
        if good[span].all():
            return float(f[i])
    return float("nan")
