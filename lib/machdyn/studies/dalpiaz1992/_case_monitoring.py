"""Case-vibration monitoring of Dalpiaz & Maggiore (1992), Sect. 2.2 and Fig. 3, on the bench.

All data here come from the virtual bench (:func:`machdyn.studies.run_bench`): SYNTHETIC.

* :func:`fig3_comparison` -- PSD of the case acceleration (18 averages), sound vs
  increased backlash with the bench frozen (same seed: same profile deviations and noise,
  only g1' changes 30 -> 125 um), band mean 130-220 Hz and the ratio over several seeds;
* :func:`indicator_separation` -- the Sect. 2.2 indicators (PSD band mean, APD, standard
  deviation, kurtosis, TSA) of the case acceleration, sound vs backlash, and their
  separation index over seeds;
* :func:`speed_waterfall` -- case PSD over cam speed (the paper: the sensitive ranges "are
  not affected by cam speed", so they are resonances, while revolution orders move).
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from machdyn.errors import MachdynInputError
from machdyn.signal import (amplitude_probability_density, amplitude_statistics, band_mean_psd,
                            psd_welch, tach_edge_times, time_synchronous_average)
from machdyn.studies.dalpiaz1992._bench import run_bench

__all__ = ["CASE_BAND_HZ", "CasePSD", "case_psd", "Fig3Comparison", "fig3_comparison",
           "INDICATORS", "case_indicators", "separation_index", "IndicatorSeparation",
           "indicator_separation", "reference_apd", "SpeedWaterfall", "speed_waterfall"]

#: Fig. 3 / Sect. 2.2: the range of "clear-cut difference" between the conditions [Hz]
CASE_BAND_HZ = (130.0, 220.0)

#: Sect. 2.2 indicators of the case acceleration, in the order of the report
INDICATORS = ("psd_band_mean", "apd_distance", "std", "kurtosis", "tsa_rms")


def _seeds(seeds):
    s = [int(x) for x in np.atleast_1d(seeds)]
    if not s or len(set(s)) != len(s) or min(s) < 0:
        raise MachdynInputError(f"seeds must be distinct non-negative integers, got {seeds!r}",
                                field="seeds", fix="e.g. range(10)")
    return s


@dataclass(frozen=True)
class CasePSD:
    """Welch PSD of a case acceleration and its band mean.

    Attributes
    ----------
    freqs_hz, psd : numpy.ndarray
        Frequencies [Hz], PSD [(m/s^2)^2/Hz].
    band_mean : float
        Mean PSD over :data:`CASE_BAND_HZ` [(m/s^2)^2/Hz].
    n_averages : int
    resolution_hz : float
    """

    freqs_hz: np.ndarray
    psd: np.ndarray
    band_mean: float
    n_averages: int
    resolution_hz: float


def case_psd(x, fs_hz: float, *, n_averages: int | None = 18, segment_length: int | None = None,
             band_hz=CASE_BAND_HZ) -> CasePSD:
    """PSD of a case-acceleration record and its band mean (Fig. 3, Dalpiaz & Maggiore 1992).

    Parameters
    ----------
    x : array_like
        Case acceleration [m/s^2].
    fs_hz : float
        Sample rate [Hz].
    n_averages : int, optional
        Welch averages (paper: 18); ignored when ``segment_length`` is given.
    segment_length : int, optional
        Welch segment length [samples] instead of a number of averages.
    band_hz : (float, float)
        Band of the mean [Hz] (paper: 130-220 Hz).

    Returns
    -------
    CasePSD
    """
    w = psd_welch(x, fs_hz, n_averages=None if segment_length else n_averages,
                  segment_length=segment_length)
    return CasePSD(w.freqs_hz, w.psd, band_mean_psd(w.freqs_hz, w.psd, *band_hz),
                   int(w.n_averages), float(w.resolution_hz))


@dataclass(frozen=True)
class Fig3Comparison:
    """Sound vs increased backlash, bench frozen per seed (Fig. 3).

    Attributes
    ----------
    seeds : list of int
    band_mean_sound, band_mean_increased : numpy.ndarray
        Band mean 130-220 Hz of the recorded case acceleration per seed [(m/s^2)^2/Hz].
    ratio : numpy.ndarray
        increased / sound per seed.
    true_band_mean_sound, true_band_mean_increased : numpy.ndarray
        The same from the noise-free true case acceleration (bench truth).
    psd_sound, psd_increased : CasePSD
        PSDs of the first seed (for the figure).
    variance_sound : float
        Variance of the first seed's recorded sound case acceleration [(m/s^2)^2]
        (Parseval check of the PSD).
    speed_rpm : float
    n_revolutions : int
    """

    seeds: list
    band_mean_sound: np.ndarray
    band_mean_increased: np.ndarray
    ratio: np.ndarray
    true_band_mean_sound: np.ndarray
    true_band_mean_increased: np.ndarray
    psd_sound: CasePSD
    psd_increased: CasePSD
    variance_sound: float
    speed_rpm: float
    n_revolutions: int


def fig3_comparison(seeds=range(10), *, speed_rpm: float = 500.0, n_revolutions: int = 20,
                    n_averages: int = 18) -> Fig3Comparison:
    """Fig. 3 of Dalpiaz & Maggiore (1992) on the bench: case PSD, sound vs increased backlash.

    For every seed the bench is run twice with the same seed (frozen: same cam-profile
    deviations and noise) and g1' = 30 um ("sound") or 125 um ("increased"); the PSD of
    the recorded case acceleration with ``n_averages`` Welch averages gives the band mean
    over 130-220 Hz (paper: 0.05 -> 0.27 (m/s^2)^2/Hz, ratio 5.4).

    Parameters
    ----------
    seeds : iterable of int
        Bench seeds (paper comparison: 10).
    speed_rpm : float
        Cam speed [rev/min] (paper: 500).
    n_revolutions : int
        Recorded revolutions per run.
    n_averages : int
        Welch averages (paper: 18).

    Returns
    -------
    Fig3Comparison
    """
    seeds = _seeds(seeds)
    out = {k: [] for k in ("s", "b", "ts", "tb")}
    first = {}
    for seed in seeds:
        for cond, key, tkey in (("sound", "s", "ts"), ("increased", "b", "tb")):
            run = run_bench(cond, speed_rpm=speed_rpm, n_revolutions=n_revolutions, seed=seed)
            fs = run.recording.fs_hz
            p = case_psd(run.recording["case_acc"], fs, n_averages=n_averages)
            out[key].append(p.band_mean)
            out[tkey].append(case_psd(run.true_case_acc, fs, n_averages=n_averages).band_mean)
            if seed == seeds[0]:
                first[cond] = p
                if cond == "sound":
                    first["var"] = float(np.var(run.recording["case_acc"]))
    s, b = np.array(out["s"]), np.array(out["b"])
    return Fig3Comparison(seeds, s, b, b / s, np.array(out["ts"]), np.array(out["tb"]),
                          first["sound"], first["increased"], first["var"], float(speed_rpm),
                          int(n_revolutions))


def case_indicators(x, fs_hz: float, *, tach_times_s, apd_reference, samples_per_rev: int = 512,
                    n_averages: int = 18) -> dict:
    """The Sect. 2.2 condition indicators of one case-acceleration record.

    * ``psd_band_mean`` -- mean PSD over 130-220 Hz [(m/s^2)^2/Hz] (Fig. 3);
    * ``apd_distance`` -- total-variation distance 0.5 sum |p - p_ref| dx between the
      record's amplitude probability density (APD, mean removed) and a reference APD of the
      sound condition on the same bins [-] (0: same distribution, 1: disjoint);
    * ``std`` -- standard deviation [m/s^2];
    * ``kurtosis`` -- Pearson kurtosis (3 for a Gaussian) [-];
    * ``tsa_rms`` -- RMS of the time-synchronous average over the tach revolutions [m/s^2].

    Parameters
    ----------
    x : array_like
        Case acceleration [m/s^2].
    fs_hz : float
        Sample rate [Hz].
    tach_times_s : array_like
        Once-per-revolution times [s] (e.g. ``tach_edge_times`` of the tach channel).
    apd_reference : machdyn.signal.AmplitudeDensity
        Reference APD (sound baseline, mean removed); its bins are used for this record.
    samples_per_rev : int
        Angle samples per revolution of the TSA.
    n_averages : int
        Welch averages of the PSD.

    Returns
    -------
    dict of str to float
        Keys :data:`INDICATORS`.
    """
    x = np.asarray(x, float)
    st = amplitude_statistics(x)
    edges = apd_reference.bin_edges
    d = np.clip(x - st.mean, edges[0], edges[-1])          # out-of-range samples in end bins
    apd = amplitude_probability_density(d, bins=edges.size - 1, range_=(edges[0], edges[-1]))
    dist = 0.5 * float(np.sum(np.abs(apd.density - apd_reference.density) * np.diff(edges)))
    tsa = time_synchronous_average(x, fs_hz, samples_per_rev=samples_per_rev,
                                   tach_times_s=tach_times_s)
    return {"psd_band_mean": case_psd(x, fs_hz, n_averages=n_averages).band_mean,
            "apd_distance": dist, "std": st.std, "kurtosis": st.kurtosis,
            "tsa_rms": float(np.sqrt(np.mean((tsa.average - tsa.average.mean()) ** 2)))}


def reference_apd(x, *, sigmas: float = 4.0, bins: int = 64):
    """Reference APD of a sound baseline record (mean removed), over +-``sigmas`` std.

    Parameters
    ----------
    x : array_like
        Baseline case acceleration [m/s^2].
    sigmas : float
        Half-range of the bins in standard deviations.
    bins : int

    Returns
    -------
    machdyn.signal.AmplitudeDensity
    """
    x = np.asarray(x, float)
    d = x - x.mean()
    lim = sigmas * float(np.std(d))
    return amplitude_probability_density(np.clip(d, -lim, lim), bins=bins, range_=(-lim, lim))


def separation_index(a, b) -> float:
    """Separation of two samples of an indicator, ``|mean(b) - mean(a)| / s_pooled``.

    ``s_pooled = sqrt((var(a) + var(b)) / 2)`` with sample variances (ddof = 1); a value
    of 2 means the two conditions' distributions overlap by about 16 % (Gaussian).

    Parameters
    ----------
    a, b : array_like
        Indicator values of the two conditions (>= 2 each).

    Returns
    -------
    float
        [-]; ``inf`` if both samples are constant and their means differ.
    """
    a, b = np.asarray(a, float), np.asarray(b, float)
    if a.size < 2 or b.size < 2:
        raise MachdynInputError("a separation index needs >= 2 values per condition",
                                field="seeds", fix="use at least 2 seeds")
    s = np.sqrt(0.5 * (np.var(a, ddof=1) + np.var(b, ddof=1)))
    diff = abs(float(np.mean(b) - np.mean(a)))
    return float(diff / s) if s > 0 else (np.inf if diff > 0 else 0.0)


@dataclass(frozen=True)
class IndicatorSeparation:
    """Sect. 2.2 indicators, sound vs increased backlash, over seeds.

    Attributes
    ----------
    seeds : list of int
    sound, increased : dict of str to numpy.ndarray
        Indicator -> values per seed.
    separation : dict of str to float
        Indicator -> :func:`separation_index`.
    relative_change : dict of str to float
        Indicator -> mean(increased) / mean(sound) - 1.
    log_separation : dict of str to float
        Indicator -> :func:`separation_index` of the natural logarithms of the values
        (every indicator is positive): the separation for a multiplicative scatter, in
        which an indicator and any power of it (std and the band power of a band-limited
        signal) score the same.
    example : dict
        First seed's records for the figures: ``fs_hz``, ``tach_s``, ``sound``/``increased``
        case accelerations [m/s^2], ``apd_reference`` (the baseline APD).
    """

    seeds: list
    sound: dict
    increased: dict
    separation: dict
    relative_change: dict
    example: dict = field(default_factory=dict)
    log_separation: dict = field(default_factory=dict)


def indicator_separation(seeds=range(10), *, speed_rpm: float = 500.0, n_revolutions: int = 20,
                         baseline_seed: int = 1000, apd_sigmas: float = 4.0,
                         run_variability: bool = False) -> IndicatorSeparation:
    """Sect. 2.2 of Dalpiaz & Maggiore (1992) on the bench: which indicator separates best.

    A sound baseline run (``baseline_seed``, not among ``seeds``) gives the reference APD
    (:func:`reference_apd`, over +-``apd_sigmas`` std), as stored at installation.
    Then for every seed, sound and increased backlash (bench frozen per seed),
    :func:`case_indicators` of the recorded case acceleration (TSA with the recorded
    tach); :func:`separation_index` over the seeds.

    With ``run_variability=True`` every run (the baseline too) is its own test run with
    the seeded run-to-run conditions of :func:`machdyn.studies.draw_run_variability`
    (speed within the drive's regulation, oil viscosity, case damping after reassembly,
    accelerometer remount), as the paper's indicators were compared across runs; the
    default is the frozen bench (only g1 changes).

    Parameters
    ----------
    seeds : iterable of int
    speed_rpm : float
    n_revolutions : int
    baseline_seed : int
    apd_sigmas : float
    run_variability : bool
        Seeded run-to-run variability of the bench (see above).

    Returns
    -------
    IndicatorSeparation
        ``example["variability"]``: condition -> list of the
        :class:`machdyn.studies.RunVariability` of each seed's run.
    """
    seeds = _seeds(seeds)
    if baseline_seed in seeds:
        raise MachdynInputError(f"baseline_seed {baseline_seed} is among the seeds",
                                field="baseline_seed", fix="use a seed outside the comparison")
    var = bool(run_variability)
    base = run_bench("sound", speed_rpm=speed_rpm, n_revolutions=n_revolutions,
                     seed=baseline_seed, variability=var)
    ref = reference_apd(base.recording["case_acc"], sigmas=apd_sigmas)
    vals = {"sound": {k: [] for k in INDICATORS}, "increased": {k: [] for k in INDICATORS}}
    example = {"variability": {"sound": [], "increased": []}}
    for seed in seeds:
        for cond in ("sound", "increased"):
            run = run_bench(cond, speed_rpm=speed_rpm, n_revolutions=n_revolutions, seed=seed,
                            variability=var)
            example["variability"][cond].append(run.info["variability"])
            rec = run.recording
            tach = tach_edge_times(rec["tach"], rec.fs_hz)
            ind = case_indicators(rec["case_acc"], rec.fs_hz, tach_times_s=tach,
                                  apd_reference=ref)
            for k in INDICATORS:
                vals[cond][k].append(ind[k])
            if seed == seeds[0]:
                example.update(fs_hz=rec.fs_hz, tach_s=tach)
                example[cond] = np.array(rec["case_acc"])
    snd = {k: np.array(v) for k, v in vals["sound"].items()}
    inc = {k: np.array(v) for k, v in vals["increased"].items()}
    sep = {k: separation_index(snd[k], inc[k]) for k in INDICATORS}
    rel = {k: float(np.mean(inc[k]) / np.mean(snd[k]) - 1.0) for k in INDICATORS}
    log_sep = {k: separation_index(np.log(snd[k]), np.log(inc[k])) for k in INDICATORS}
    example["apd_reference"] = ref
    return IndicatorSeparation(seeds, snd, inc, sep, rel, example, log_sep)


@dataclass(frozen=True)
class SpeedWaterfall:
    """Case PSD over cam speed.

    Attributes
    ----------
    speeds_rpm : numpy.ndarray
    freqs_hz : numpy.ndarray
    psd : numpy.ndarray
        ``(n_speeds, n_freqs)`` [(m/s^2)^2/Hz], same segment length at every speed.
    band_centroid_hz : numpy.ndarray
        Power-weighted mean frequency of the PSD over 130-220 Hz per speed [Hz].
    band_mean : numpy.ndarray
        Band mean 130-220 Hz per speed [(m/s^2)^2/Hz].
    condition : str
    seed : int
    """

    speeds_rpm: np.ndarray
    freqs_hz: np.ndarray
    psd: np.ndarray
    band_centroid_hz: np.ndarray
    band_mean: np.ndarray
    condition: str
    seed: int

    def order_frequency_hz(self, order: float) -> np.ndarray:
        """Frequency of revolution order ``order`` at each speed [Hz] (``order rpm/60``)."""
        return float(order) * self.speeds_rpm / 60.0


def speed_waterfall(speeds_rpm=(260, 300, 340, 380, 420, 460, 500), *, condition: str = "sound",
                    seed: int = 0, n_revolutions: int = 20, segment_length: int = 4096
                    ) -> SpeedWaterfall:
    """Case PSD at several cam speeds (the paper's tests: 7 speeds, 260-500 rpm).

    Parameters
    ----------
    speeds_rpm : sequence of float
        Cam speeds [rev/min].
    condition : {"sound", "increased"}
    seed : int
        Bench seed (same at every speed).
    n_revolutions : int
        Recorded revolutions per speed.
    segment_length : int
        Welch segment [samples] at every speed (4096 at 12.8 kHz: 3.125 Hz resolution).

    Returns
    -------
    SpeedWaterfall
    """
    speeds = np.asarray(speeds_rpm, float)
    rows, cent, bm, freqs = [], [], [], None
    lo, hi = CASE_BAND_HZ
    for rpm in speeds:
        run = run_bench(condition, speed_rpm=float(rpm), n_revolutions=n_revolutions, seed=seed)
        p = case_psd(run.recording["case_acc"], run.recording.fs_hz,
                     segment_length=segment_length)
        freqs = p.freqs_hz
        band = (freqs >= lo) & (freqs <= hi)
        cent.append(float(np.sum(freqs[band] * p.psd[band]) / np.sum(p.psd[band])))
        bm.append(p.band_mean)
        rows.append(p.psd)
    return SpeedWaterfall(speeds, freqs, np.vstack(rows), np.array(cent), np.array(bm),
                          condition, int(seed))
