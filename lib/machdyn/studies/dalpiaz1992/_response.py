"""Output-member acceleration over one cycle and its spectrum (Figs 5-8, Dalpiaz & Maggiore 1992).

The paper compares, at 500 rpm, sound and increased cam-roller backlash:

* Figs 5-6: output-member acceleration patterns that "correspond exactly to one machine
  cycle (one cam revolution) and begin at the bottom of the output member stroke, where it
  dwells" (Sec. 3.2) -- (a) model, (b) directly measured, (c) recovered from the case;
* Figs 7-8: "the amplitude spectra obtained by Fourier transforming the time patterns
  considered above", to 500 Hz.

**Cycle start.** The reconstructed cam law (machdyn.kinematics.DALPIAZ1992_CAM_SPEC) has
its bottom dwell from 330 to 60 deg; cam angle 0 -- the model's t = 0 and the bench tach's
rising edge (``tach_position`` 0 deg) -- is inside it, 20 ms before the rise, so a cycle
runs from one cam-angle-0 instant to the next: for a simulation at constant speed these
are ``k / f_rev``; for a recording, the tach edges (:func:`machdyn.signal.tach_edge_times`).
Every revolution is resampled at ``samples_per_rev`` equal cam-angle steps
(:func:`machdyn.signal.angle_resample`, band-limited, following a drifting speed through
the spline of the edge times), so a model cycle and a measured cycle sit on the same grid.

**One revolution, not an average.** The paper shows ONE cycle ("time patterns,
corresponding to one cam revolution exactly", Sec. 4.1) and its Fourier transform; the
measured pattern (b) is therefore by default one revolution of the member channel (the last
complete one of the record, ``revolution=-1``), noise and all. ``average=True`` gives the
time-synchronous average over the record's revolutions instead (less noise; the synchronous
content -- profile deviations, shocks -- is kept). The one-cycle spectrum of an exactly
periodic revolution is its DFT without window: bin k is revolution harmonic k (8.33 Hz at
500 rpm) and its amplitude is exact.

**Metrics** (all on cycles, all in SI): :func:`theoretical_member_cycle` (the rigid
kinematic pattern the oscillations ride on), :func:`oscillation_period_s` (zero crossings of
the band-limited deviation), :func:`shock_instants_s` (largest jerk of the low-passed
pattern inside search windows), :func:`contact_side_changes_s` (model truth: the instants
the roller closes the backlash on the other cam-rib flank), :func:`oscillation_amplitude`
(RMS of the band-limited deviation in windows), :func:`spectral_peak`,
:func:`band_amplitude_ratio`.
"""
from __future__ import annotations

from typing import NamedTuple

import numpy as np

from machdyn.errors import MachdynInputError
from machdyn.kinematics import DALPIAZ1992_CAM_SPEC, dalpiaz1992_cam_input
from machdyn.signal import AmplitudeSpectrum, amplitude_spectrum, angle_resample, tach_edge_times

__all__ = ["MemberCycle", "DEFAULT_SAMPLES_PER_REV", "cycle_from_record", "model_member_cycle",
           "bench_member_cycle", "theoretical_member_cycle", "cycle_amplitude_spectrum",
           "band_limited", "oscillation_period_s", "shock_instants_s", "shock_search_windows_s",
           "post_reversal_windows_s", "contact_side_changes_s", "oscillation_amplitude",
           "spectral_peak", "band_amplitude_ratio", "ResponsePatterns", "response_patterns",
           "pattern_metrics", "FN1_BAND_HZ", "SECOND_RESONANCE_SEARCH_HZ", "SECOND_RESONANCE_HZ",
           "FN2_BAND_HZ", "HF_BAND_HZ", "MODEL_REVOLUTIONS"]

#: Revolutions of the paper model simulated from rest for the model patterns (a) of Figs 5-8;
#: the last one is kept. Settling criterion: the kept cycle differs from the next one by
#: < 0.5 % (RMS of the difference / RMS of the cycle) and its post-reversal oscillation RMS
#: (100-200 Hz, the Figs 5-6 metric) by < 1 %. Measured (seed 0, 500 rpm, 12.8 kHz; pinned by
#: tests/test_study_response.py): revolution 1 -> 2 changes by 1.6 % (sound) / 5.0 %
#: (increased), oscillation RMS 81 -> 78 m/s^2 for the increased backlash; revolution 3 -> 4
#: (the kept cycle -> the next) by 0.13 % / 0.14 %, oscillation RMS 0.3 % / 0.1 %. Later
#: revolutions do not settle further: the model's rod backlash g2 = 60 um keeps a small
#: non-periodic rattle (0.17 % persistent for the increased backlash, slowly growing to
#: 0.6 % by revolution 16 for the sound one).
MODEL_REVOLUTIONS = 3

#: Angle samples per cycle: 1500 x 8.33 Hz = 12.5 kHz <= the bench's 12.8 kHz recording rate
#: (the order band of ``angle_resample`` must stay below the record's Nyquist, with 2.4 %
#: room for speed drift), orders up to 750 = 6.25 kHz at 500 rpm (the 1-4 kHz content kept).
DEFAULT_SAMPLES_PER_REV = 1500


class MemberCycle(NamedTuple):
    """One cycle (one cam revolution) of output-member acceleration.

    Attributes
    ----------
    time_s : numpy.ndarray
        Time from the cycle start (cam angle 0, bottom dwell) at the equal angle steps,
        ``k / (samples_per_rev f_rev)`` [s], k = 0 ... samples_per_rev - 1.
    acceleration_m_s2 : numpy.ndarray
        Acceleration at those instants [m/s^2].
    revolution_hz : float
        Mean revolution frequency of the cycle (1 / its duration) [Hz].
    start_s : float
        Time of the cycle start in the source record [s] (first one for an average).
    n_revolutions : int
        Revolutions averaged (1 = a single revolution, as the paper shows).
    label : str
        What it is (``"model"``, ``"measured [synthetic bench]"``, ...).
    """

    time_s: np.ndarray
    acceleration_m_s2: np.ndarray
    revolution_hz: float
    start_s: float
    n_revolutions: int
    label: str

    @property
    def fs_hz(self) -> float:
        """Equivalent sample rate of the cycle, ``samples_per_rev x f_rev`` [Hz]."""
        return self.acceleration_m_s2.size * self.revolution_hz


def _samples_per_rev(n) -> int:
    if int(n) != n or n < 8 or int(n) % 2:
        raise MachdynInputError(f"samples_per_rev must be an even integer >= 8, got {n!r}",
                                field="samples_per_rev", fix=f"e.g. {DEFAULT_SAMPLES_PER_REV}")
    return int(n)


def cycle_from_record(x, fs_hz: float, cycle_starts_s, *, samples_per_rev: int = DEFAULT_SAMPLES_PER_REV,
                      revolution: int = -1, average: bool = False, label: str = "") -> MemberCycle:
    """One cycle of a record, between consecutive cycle-start instants.

    Parameters
    ----------
    x : array_like
        Record sampled at ``fs_hz``, sample 0 at t = 0 (e.g. member acceleration [m/s^2]).
    fs_hz : float
        Sample rate [Hz].
    cycle_starts_s : array_like
        Cycle-start instants [s] (tach edges at cam angle 0; ``k / f_rev`` for a model at
        constant speed), strictly increasing, at least two inside the record.
    samples_per_rev : int
        Equal cam-angle samples per cycle (even); ``samples_per_rev x f_rev,max <= fs_hz``.
    revolution : int
        Which complete revolution (Python index: -1 = the last, the most settled).
    average : bool
        Time-synchronous average over all complete revolutions instead of one.
    label : str
        Stored in the result.

    Returns
    -------
    MemberCycle
        The cycle; ``time_s`` from its start, ``revolution_hz`` = 1 / its duration (the mean
        over the averaged revolutions when ``average``).
    """
    spr = _samples_per_rev(samples_per_rev)
    res = angle_resample(x, fs_hz, samples_per_rev=spr, tach_times_s=cycle_starts_s)
    starts = np.asarray(cycle_starts_s, float)
    starts = starts[(starts >= 0.0) & (starts <= (np.size(x) - 1) / float(fs_hz))]
    durations = np.diff(starts)[: res.revolutions.shape[0]]
    if average:
        acc = res.revolutions.mean(axis=0)
        f_rev = 1.0 / float(np.mean(durations))
        start, n = float(res.revolution_start_s[0]), int(res.revolutions.shape[0])
    else:
        n_rev = res.revolutions.shape[0]
        if not -n_rev <= revolution < n_rev:
            raise MachdynInputError(f"revolution {revolution} not in the record's {n_rev} complete "
                                    "revolutions", field="revolution",
                                    fix=f"use -{n_rev} ... {n_rev - 1} (-1 = last)")
        acc = res.revolutions[revolution]
        f_rev = 1.0 / float(durations[revolution])
        start, n = float(res.revolution_start_s[revolution]), 1
    t = np.arange(spr) / (spr * f_rev)
    return MemberCycle(t, np.asarray(acc, float), f_rev, start, n, label)


def _revolution_hz(speed_rpm) -> float:
    rpm = float(speed_rpm)
    if not np.isfinite(rpm) or rpm <= 0:
        raise MachdynInputError(f"speed must be a positive rpm, got {speed_rpm!r}", field="speed_rpm",
                                fix="give the cam speed in rev/min, e.g. 500")
    return rpm / 60.0


def model_member_cycle(result, *, speed_rpm: float, dof: str = "y3",
                       samples_per_rev: int = DEFAULT_SAMPLES_PER_REV, revolution: int = -1,
                       label: str = "model") -> MemberCycle:
    """One cycle of a simulated output-member acceleration (pattern (a) of Figs 5-6).

    The model's cam angle is 0 at t = 0 (bottom dwell, ``dalpiaz1992_cam_input``) and the
    speed is constant, so the cycles start at ``k / f_rev``.

    Parameters
    ----------
    result : machdyn.models.SimulationResult
        A simulation of the paper model over at least two revolutions (from t = 0).
    speed_rpm : float
        The cam speed of the simulation [rev/min].
    dof : str
        Output coordinate (paper: y3).
    samples_per_rev, revolution, label
        As in :func:`cycle_from_record` (default: the last complete revolution, i.e. after
        the start-up from rest).

    Returns
    -------
    MemberCycle
    """
    f_rev = _revolution_hz(speed_rpm)
    t = np.asarray(result.time_s, float)
    fs = 1.0 / float(np.mean(np.diff(t)))
    a = result.coordinate(dof, "acceleration")
    starts = np.arange(int(np.floor((t[-1] - t[0]) * f_rev + 1e-9)) + 1) / f_rev
    return cycle_from_record(a, fs, starts, samples_per_rev=samples_per_rev,
                             revolution=revolution, label=label)


def bench_member_cycle(run, *, channel: str = "member_acc", truth: bool = False,
                       samples_per_rev: int = DEFAULT_SAMPLES_PER_REV, revolution: int = -1,
                       average: bool = False, label: str | None = None) -> MemberCycle:
    """One cycle of the virtual bench's output-member acceleration (pattern (b), SYNTHETIC).

    The cycle starts are the rising edges of the recording's tach channel (the bench's tach
    sits at cam angle 0, the bottom dwell), found by :func:`machdyn.signal.tach_edge_times`
    as an experimenter would. The recorded channel carries the acquisition chain (sensor,
    anti-alias filter and its group delay, ADC, noise); ``truth=True`` takes the noise-free
    true acceleration of the bench instead (``BenchRun.true_member_acc``) on the same edges.

    Parameters
    ----------
    run : machdyn.studies.BenchRun
        A bench run.
    channel : str
        Recording channel (default ``"member_acc"``, dof y3).
    truth : bool
        Use the noise-free truth instead of the recorded channel.
    samples_per_rev, revolution, average
        As in :func:`cycle_from_record`.
    label : str, optional
        Default ``"measured [synthetic bench]"`` (``"bench truth [synthetic]"``).

    Returns
    -------
    MemberCycle
    """
    rec = run.recording
    edges = tach_edge_times(rec[rec.tach_channel], rec.fs_hz)
    x = run.true_member_acc if truth else rec[channel]
    if label is None:
        label = "bench truth [synthetic]" if truth else "measured [synthetic bench]"
    return cycle_from_record(x, rec.fs_hz, edges, samples_per_rev=samples_per_rev,
                             revolution=revolution, average=average, label=label)


def theoretical_member_cycle(model, *, speed_rpm: float, samples_per_rev: int = DEFAULT_SAMPLES_PER_REV
                             ) -> MemberCycle:
    """The rigid-mechanism output acceleration over one cycle (the "theoretical pattern").

    With no compliance and no backlash, x2 = x0 and y3 = y2 = Y(x0), so
    ``y3'' = T(x0) x0'' + dT/dx2(x0) x0'^2`` with the nominal cam law (no profile
    deviation) and the model's coupling table T(x2) (Fig. 4(b), Dalpiaz & Maggiore 1992).

    Parameters
    ----------
    model : machdyn.models.Model
        The paper model (its coupling ``y2`` gives T(x2)).
    speed_rpm : float
        Cam speed [rev/min].
    samples_per_rev : int
        Angle samples per cycle.

    Returns
    -------
    MemberCycle
        Label ``"theoretical (rigid)"``.
    """
    spr = _samples_per_rev(samples_per_rev)
    f_rev = _revolution_hz(speed_rpm)
    t = np.arange(spr) / (spr * f_rev)
    x0, v0, a0 = dalpiaz1992_cam_input(t, speed_rpm=float(speed_rpm))
    coupling = next(c for c in model.couplings if c.id == "y2")
    tx, ty = np.asarray(coupling.ratio_x, float), np.asarray(coupling.ratio, float)
    T = np.interp(x0, tx, ty)
    slope = np.diff(ty) / np.diff(tx)               # T is piecewise linear between nodes
    seg = np.clip(np.searchsorted(tx, x0, side="right") - 1, 0, slope.size - 1)
    acc = T * a0 + slope[seg] * v0 * v0
    return MemberCycle(t, acc, f_rev, 0.0, 1, "theoretical (rigid)")


def cycle_amplitude_spectrum(cycle: MemberCycle) -> AmplitudeSpectrum:
    """Amplitude spectrum of exactly one cycle (Figs 7-8, Dalpiaz & Maggiore 1992).

    The cycle is one period of a periodic pattern, so its DFT without window
    (:func:`machdyn.signal.amplitude_spectrum`, ``window="boxcar"``, no detrend) has bin k
    at revolution harmonic ``k f_rev`` and the exact peak amplitude of that harmonic.

    Parameters
    ----------
    cycle : MemberCycle

    Returns
    -------
    AmplitudeSpectrum
        ``freqs_hz`` = k f_rev, ``amplitude`` [m/s^2] (peak); DC is the mean.
    """
    return amplitude_spectrum(cycle.acceleration_m_s2, cycle.fs_hz, window="boxcar", detrend=False)


def band_limited(x, fs_hz: float, band_hz, *, periodic: bool = True) -> np.ndarray:
    """Zero-phase band-pass in the frequency domain, raised-cosine edges.

    Gain 1 on ``[lo, hi]``, falling as a raised cosine to 0 at ``lo / 2`` and ``1.5 hi``
    (smooth edges: a step in the input rings little and symmetrically, so zero crossings and
    jerk peaks keep their times).

    Parameters
    ----------
    x : array_like
        Signal; ``periodic=True`` (a cycle) filters it as one period, otherwise it is
        mirror-extended first.
    fs_hz : float
        Sample rate [Hz].
    band_hz : (float, float)
        Pass band ``(lo, hi)`` [Hz]; ``lo = 0`` for a low-pass.
    periodic : bool
        See ``x``.

    Returns
    -------
    numpy.ndarray
        Filtered signal, same unit and length.
    """
    x = np.asarray(x, float)
    lo, hi = (float(b) for b in band_hz)
    if not (0.0 <= lo < hi):
        raise MachdynInputError(f"band {band_hz!r} must be (lo, hi) with 0 <= lo < hi",
                                field="band_hz", fix="e.g. (70, 400)")
    ext = x if periodic else np.concatenate([x, x[::-1]])
    f = np.fft.rfftfreq(ext.size, 1.0 / float(fs_hz))
    g = np.ones_like(f)
    if lo > 0:
        rise = (f >= 0.5 * lo) & (f < lo)
        g[f < 0.5 * lo] = 0.0
        g[rise] = 0.5 - 0.5 * np.cos(np.pi * (f[rise] - 0.5 * lo) / (0.5 * lo))
    fall = (f > hi) & (f < 1.5 * hi)
    g[f >= 1.5 * hi] = 0.0
    g[fall] = 0.5 + 0.5 * np.cos(np.pi * (f[fall] - hi) / (0.5 * hi))
    y = np.fft.irfft(np.fft.rfft(ext) * g, n=ext.size)
    return y[: x.size]


def _window_mask(t, window_s):
    if window_s is None:
        return np.ones(t.size, bool)
    a, b = (float(w) for w in window_s)
    return (t >= a) & (t <= b)


def oscillation_period_s(x, fs_hz: float, *, band_hz=(70.0, 400.0), window_s=None,
                         periodic: bool = True) -> float:
    """Period of the dominant oscillation in a band, from its zero crossings.

    The signal (e.g. a cycle minus its theoretical pattern) is band-limited
    (:func:`band_limited`); its zero crossings (linear interpolation between samples) inside
    ``window_s`` are fitted by a straight line against their index: the slope is half the
    period. For a damped sinusoid ``e^{-zeta w t} sin(w_d t)`` the crossings are exactly
    ``pi / w_d`` apart, so the estimate is ``2 pi / w_d``.

    Parameters
    ----------
    x : array_like
        Signal [any unit], sample 0 at t = 0.
    fs_hz : float
        Sample rate [Hz].
    band_hz : (float, float)
        Band of the oscillation [Hz] (default 70-400 Hz around the paper's fn1 ~ 140 Hz).
    window_s : (float, float), optional
        Time window [s] (e.g. after a shock); default the whole signal.
    periodic : bool
        Whether ``x`` is one period (a cycle); see :func:`band_limited`.

    Returns
    -------
    float
        Period [s]; NaN when fewer than 3 crossings fall in the window.
    """
    y = band_limited(x, fs_hz, band_hz, periodic=periodic)
    i = np.flatnonzero(np.signbit(y[:-1]) != np.signbit(y[1:]))
    frac = y[i] / (y[i] - y[i + 1])
    tc = (i + frac) / float(fs_hz)
    tc = tc[_window_mask(tc, window_s)]
    if tc.size < 3:
        return float("nan")
    slope = np.polyfit(np.arange(tc.size), tc, 1)[0]
    return float(2.0 * slope)


def shock_search_windows_s(speed_rpm: float, *, half_width_deg: float = 25.0):
    """Where the internal shocks of the acceleration reversal are sought, per cycle.

    Sec. 3.2, Dalpiaz & Maggiore 1992: the contact side between rollers and cam rib changes
    "when the inertia force direction reverses", i.e. near the middle of each motion
    segment of the cam law (rise 60-180 deg, return 210-330 deg of ``DALPIAZ1992_CAM_SPEC``:
    120 and 270 deg, 40 and 90 ms at 500 rpm). The windows are centred there, +-
    ``half_width_deg`` of cam rotation (default 25 deg = 8.3 ms at 500 rpm: the backlash
    traversal delays the shock by a few ms, and the start-of-motion shocks, "after the
    initial backlash is traversed", stay outside).

    Parameters
    ----------
    speed_rpm : float
        Cam speed [rev/min].
    half_width_deg : float
        Half width of each window [deg of cam rotation].

    Returns
    -------
    list of (float, float)
        ``[(t_a, t_b), ...]`` from the cycle start [s], one per motion segment.
    """
    f_rev = _revolution_hz(speed_rpm)
    deg_s = 360.0 * f_rev
    out = []
    for s in DALPIAZ1992_CAM_SPEC["segments"]:
        mid = 0.5 * (s["start_deg"] + s["end_deg"])
        out.append(((mid - half_width_deg) / deg_s, (mid + half_width_deg) / deg_s))
    return out


def post_reversal_windows_s(speed_rpm: float, *, duration_deg: float = 60.0):
    """Windows after the acceleration reversals, where the post-shock oscillations are read.

    From the middle of each motion segment of the cam law (the reversal: 120 and 270 deg,
    40 and 90 ms at 500 rpm) over ``duration_deg`` of cam rotation (default 60 deg = 20 ms
    at 500 rpm, about three periods of the 140 Hz oscillation).

    Parameters
    ----------
    speed_rpm : float
        Cam speed [rev/min].
    duration_deg : float
        Window length [deg].

    Returns
    -------
    list of (float, float)
        Windows from the cycle start [s].
    """
    f_rev = _revolution_hz(speed_rpm)
    deg_s = 360.0 * f_rev
    out = []
    for s in DALPIAZ1992_CAM_SPEC["segments"]:
        mid = 0.5 * (s["start_deg"] + s["end_deg"])
        out.append((mid / deg_s, (mid + duration_deg) / deg_s))
    return out


def shock_instants_s(x, fs_hz: float, search_windows_s, *, method: str = "burst",
                     band_hz=(800.0, 2500.0), lowpass_hz: float = 700.0,
                     periodic: bool = True) -> np.ndarray:
    """Instants of the internal shocks, one per search window.

    A shock is an impact that closes a backlash: a step of the acceleration (Fig. 6: "high
    steps, due to internal shocks") that also excites the mechanism's higher modes (fn2,
    fn3 ~ 1-1.7 kHz, Table 1). Two detectors, both zero phase (:func:`band_limited`, so a
    step's response is symmetric about the step and peaks at its instant):

    * ``"burst"`` (default): the peak of ``|x|`` band-passed in ``band_hz`` (800-2500 Hz):
      the broadband impact stands out against the ~140 Hz oscillation, which the band
      rejects, even when the step itself is smaller than that oscillation (as in the
      reconstructed model);
    * ``"jerk"``: the peak of the jerk of ``x`` low-passed at ``lowpass_hz``: a step of
      height S gives ~ ``2 f_c S``, an oscillation of amplitude A at f gives ``2 pi f A``,
      so at f = 140 Hz, f_c = 700 Hz a step wins once S > 0.6 A.

    Parameters
    ----------
    x : array_like
        Acceleration [m/s^2] (a cycle, or any record with ``periodic=False``).
    fs_hz : float
        Sample rate [Hz].
    search_windows_s : sequence of (float, float)
        One window per expected shock [s] (e.g. :func:`shock_search_windows_s`).
    method : {"burst", "jerk"}
        Detector.
    band_hz : (float, float)
        Band of the burst detector [Hz].
    lowpass_hz : float
        Low-pass of the jerk detector [Hz].
    periodic : bool
        See :func:`band_limited`.

    Returns
    -------
    numpy.ndarray
        One instant per window [s] (parabolic interpolation of the detector's peak).
    """
    if method == "burst":
        det = np.abs(band_limited(x, fs_hz, band_hz, periodic=periodic))
    elif method == "jerk":
        y = band_limited(x, fs_hz, (0.0, lowpass_hz), periodic=periodic)
        det = np.abs(np.gradient(y) * float(fs_hz))
    else:
        raise MachdynInputError(f"unknown shock detector {method!r}", field="method",
                                fix="use 'burst' or 'jerk'")
    t = np.arange(det.size) / float(fs_hz)
    out = []
    for w in search_windows_s:
        idx = np.flatnonzero(_window_mask(t, w))
        if idx.size == 0:
            raise MachdynInputError(f"search window {w!r} s is outside the signal (0 ... {t[-1]:.4g} s)",
                                    field="search_windows_s", fix="give windows inside the cycle")
        k = idx[np.argmax(det[idx])]
        off = 0.0
        if 0 < k < det.size - 1:
            a, b, c = det[k - 1], det[k], det[k + 1]
            den = a - 2 * b + c
            off = 0.5 * (a - c) / den if den != 0 else 0.0
        out.append((k + off) / float(fs_hz))
    return np.asarray(out)


def contact_side_changes_s(result, *, element: str = "cam_roller", cycle_start_s: float = 0.0,
                           cycle_duration_s: float | None = None) -> np.ndarray:
    """Model truth of the internal shocks: the roller closes the backlash on the other flank.

    Sec. 3.2, Dalpiaz & Maggiore 1992: when the inertia force reverses, the backlash is
    traversed and the contact side between rollers and cam rib changes. From the gap
    element's state (+1 / -1 closed on either side, 0 open; block-averaged fractions at the
    output rate), the instants at which a contact on one side is followed, after an open
    stretch, by a contact on the other side (the first sample with the new side's state
    >= 0.5 in magnitude).

    Parameters
    ----------
    result : machdyn.models.SimulationResult
    element : str
        Gap element (paper: cam_roller).
    cycle_start_s : float
        Start of the cycle [s]; times are returned from it.
    cycle_duration_s : float, optional
        Keep only changes inside ``[cycle_start_s, cycle_start_s + duration)``.

    Returns
    -------
    numpy.ndarray
        Times of the side changes from ``cycle_start_s`` [s].
    """
    t = np.asarray(result.time_s, float)
    s = np.asarray(result.state(element), float)
    side = np.where(s >= 0.5, 1, np.where(s <= -0.5, -1, 0))
    closed = np.flatnonzero(side != 0)
    if closed.size < 2:
        return np.zeros(0)
    changes = closed[1:][np.diff(side[closed]) != 0]
    times = t[changes] - float(cycle_start_s)
    keep = times >= 0.0
    if cycle_duration_s is not None:
        keep &= times < float(cycle_duration_s)
    return times[keep]


def oscillation_amplitude(x, fs_hz: float, windows_s, *, band_hz=(100.0, 200.0),
                          periodic: bool = True) -> float:
    """RMS of the band-limited signal inside time windows (post-shock oscillation size).

    Parameters
    ----------
    x : array_like
        Signal [m/s^2] (e.g. a cycle minus its theoretical pattern).
    fs_hz : float
        Sample rate [Hz].
    windows_s : sequence of (float, float)
        Windows [s] (e.g. :func:`post_reversal_windows_s`); their samples are pooled.
    band_hz : (float, float)
        Band [Hz] (default 100-200 Hz around fn1).
    periodic : bool
        See :func:`band_limited`.

    Returns
    -------
    float
        RMS [unit of x] (a sine of amplitude A in the band gives A / sqrt(2)).
    """
    y = band_limited(x, fs_hz, band_hz, periodic=periodic)
    t = np.arange(y.size) / float(fs_hz)
    mask = np.zeros(y.size, bool)
    for w in windows_s:
        mask |= _window_mask(t, w)
    if not mask.any():
        raise MachdynInputError("no sample inside the windows", field="windows_s",
                                fix="give windows inside the signal")
    return float(np.sqrt(np.mean(y[mask] ** 2)))


def spectral_peak(spectrum: AmplitudeSpectrum, band_hz) -> tuple[float, float]:
    """Frequency and amplitude of the highest bin of a spectrum inside a band.

    Parameters
    ----------
    spectrum : AmplitudeSpectrum
    band_hz : (float, float)
        Band [Hz], edges included.

    Returns
    -------
    (float, float)
        Peak frequency [Hz] (a bin: a revolution harmonic for a one-cycle spectrum) and its
        amplitude [unit of the spectrum].
    """
    f, a = np.asarray(spectrum.freqs_hz), np.asarray(spectrum.amplitude)
    m = (f >= band_hz[0]) & (f <= band_hz[1])
    if not m.any():
        raise MachdynInputError(f"no spectral line in {band_hz!r} Hz", field="band_hz",
                                fix="widen the band (one-cycle lines are f_rev apart)")
    k = np.flatnonzero(m)[np.argmax(a[m])]
    return float(f[k]), float(a[k])


def band_amplitude_ratio(spectrum: AmplitudeSpectrum, band_hz, reference_band_hz) -> float:
    """Highest amplitude in ``band_hz`` over the highest in ``reference_band_hz`` (-)."""
    return spectral_peak(spectrum, band_hz)[1] / spectral_peak(spectrum, reference_band_hz)[1]


# ---------------------------------------------------------------------------------------
# The Figs 5-8 study: the patterns of one condition and their metrics
# ---------------------------------------------------------------------------------------
#: Bands of the Figs 5-8 metrics [Hz]: around fn1 (paper ~140 Hz), the measured second
#: resonance (275-290 Hz, searched in a 250-320 Hz window), the model's fn2 (Table 1:
#: 921-1271 Hz), and the high-frequency vibrations (1-4 kHz).
FN1_BAND_HZ = (100.0, 200.0)
SECOND_RESONANCE_SEARCH_HZ = (250.0, 320.0)
SECOND_RESONANCE_HZ = (275.0, 290.0)
FN2_BAND_HZ = (900.0, 1350.0)
HF_BAND_HZ = (1000.0, 4000.0)


class ResponsePatterns(NamedTuple):
    """The one-cycle output-member patterns of one condition (Figs 5-6 (a), (b), (c)).

    Attributes
    ----------
    condition : str
        ``"sound"`` or ``"increased"``.
    speed_rpm : float
    seed : int
    model : MemberCycle
        (a) the paper model (``paper_model``), last of ``model_revolutions`` simulated.
    measured : MemberCycle
        (b) one revolution (the last) of the bench's recorded ``member_acc`` (SYNTHETIC).
    bench_truth : MemberCycle
        The same revolution of the bench's noise-free truth (SYNTHETIC).
    recovered : MemberCycle or None
        (c) recovered from the case acceleration with P3's filter function
        (``recover_member_cycle``) when a FRF was given, else None.
    theoretical : MemberCycle
        The rigid kinematic pattern (:func:`theoretical_member_cycle`).
    model_contact_changes_s : numpy.ndarray
        Model truth of the internal shocks: the first contact-side change inside each
        :func:`shock_search_windows_s` window (NaN if none) [s from the cycle start].
    params_files : list of str
        Files used (provenance).
    """

    condition: str
    speed_rpm: float
    seed: int
    model: MemberCycle
    measured: MemberCycle
    bench_truth: MemberCycle
    recovered: MemberCycle | None
    theoretical: MemberCycle
    model_contact_changes_s: np.ndarray
    params_files: list


def response_patterns(condition: str, *, speed_rpm: float = 500.0, seed: int = 0,
                      n_revolutions: int = 20, model_revolutions: int = MODEL_REVOLUTIONS,
                      frf=None,
                      reference_spectrum=None, recovery_kwargs=None,
                      samples_per_rev: int = DEFAULT_SAMPLES_PER_REV) -> ResponsePatterns:
    """Model, measured (synthetic bench) and recovered one-cycle patterns of one condition.

    Parameters
    ----------
    condition : {"sound", "increased"}
        g1' = 30 or 125 um (Table 1).
    speed_rpm : float
        Cam speed [rev/min] (paper: 500).
    seed : int
        Seed of the model's profile deviation and of the bench run.
    n_revolutions : int
        Revolutions recorded by the bench (the recovery averages the case over them).
    model_revolutions : int
        Revolutions simulated with the paper model from rest (the last is kept; default
        :data:`MODEL_REVOLUTIONS`, settled to < 0.5 % cycle-to-cycle).
    frf : MemberToCaseFRF, optional
        Member-to-case FRF (``estimate_member_to_case_frf``); with it the recovered pattern
        (c) is computed from the run's case acceleration.
    reference_spectrum : optional
        Stored output spectrum for the low-harmonic copy (``measure_cycle`` of a sound run).
    recovery_kwargs : dict, optional
        Extra keywords of ``recover_member_cycle`` (e.g. ``max_frequency_hz``).
    samples_per_rev : int
        Angle samples per cycle (all patterns on one grid).

    Returns
    -------
    ResponsePatterns
    """
    from machdyn.models import simulate
    from machdyn.studies.dalpiaz1992._bench import paper_model, run_bench
    f_rev = _revolution_hz(speed_rpm)
    model = paper_model(condition, speed_rpm=speed_rpm, seed=seed)
    # output rate: the cycle rate rounded up to a multiple of 100 Hz (a multiple of the
    # simulation's rate rules), >= 2.4 % above it (angle_resample needs samples_per_rev x
    # f_rev <= fs); 12.8 kHz at 500 rpm, as the bench records
    fs_out = 100.0 * np.ceil(1.024 * samples_per_rev * f_rev / 100.0)
    sim = simulate(model, model_revolutions / f_rev + 2.0 / fs_out, output_rate_hz=fs_out)
    cyc_model = model_member_cycle(sim, speed_rpm=speed_rpm, samples_per_rev=samples_per_rev)
    run = run_bench(condition, speed_rpm=speed_rpm, n_revolutions=n_revolutions, seed=seed)
    measured = bench_member_cycle(run, samples_per_rev=samples_per_rev)
    truth = bench_member_cycle(run, truth=True, samples_per_rev=samples_per_rev)
    recovered = None
    if frf is not None:
        from machdyn.studies.dalpiaz1992._recovery import recover_member_cycle
        rec = recover_member_cycle(run, frf, reference_spectrum=reference_spectrum,
                                   samples_per_rev=samples_per_rev, **(recovery_kwargs or {}))
        rec_cycle = np.asarray(rec.cycle, float)
        f_rec = float(rec.case.revolution_frequency_hz)
        recovered = MemberCycle(np.arange(rec_cycle.size) / (rec_cycle.size * f_rec), rec_cycle,
                                f_rec, float("nan"), int(rec.case.n_revolutions),
                                "recovered from the case [synthetic bench]")
    changes = contact_side_changes_s(sim, cycle_start_s=cyc_model.start_s,
                                     cycle_duration_s=1.0 / f_rev)
    first = []
    for a, b in shock_search_windows_s(speed_rpm):
        inside = changes[(changes >= a) & (changes <= b)]
        first.append(inside[0] if inside.size else np.nan)
    files = sorted(set(list(run.params_files)))
    return ResponsePatterns(condition, float(speed_rpm), int(seed), cyc_model, measured, truth,
                            recovered, theoretical_member_cycle(model, speed_rpm=speed_rpm,
                                                                samples_per_rev=samples_per_rev),
                            np.asarray(first), files)


def _harmonic_rms(spectrum: AmplitudeSpectrum, band_hz) -> float:
    f, a = np.asarray(spectrum.freqs_hz), np.asarray(spectrum.amplitude)
    # edges may fall exactly on a revolution harmonic (1000 Hz = 120 x 8.33 Hz at 500 rpm):
    # lines within 1e-9 relative of an edge count as inside, whatever the float rounding
    m = (f >= band_hz[0] * (1 - 1e-9)) & (f <= band_hz[1] * (1 + 1e-9))
    return float(np.sqrt(0.5 * np.sum(a[m] ** 2)))


def pattern_metrics(cycle: MemberCycle, theoretical: MemberCycle, *, speed_rpm: float) -> dict:
    """The Figs 5-8 numbers of one pattern.

    Parameters
    ----------
    cycle : MemberCycle
        A pattern (model, measured, recovered).
    theoretical : MemberCycle
        The rigid pattern on the same grid (subtracted before the oscillation metrics: the
        paper's "oscillations around the theoretical pattern").
    speed_rpm : float
        Cam speed [rev/min].

    Returns
    -------
    dict
        ``period_s`` (mean of :func:`oscillation_period_s` over the two
        :func:`post_reversal_windows_s`), ``periods_s``, ``shock_instants_s``
        (:func:`shock_instants_s`, burst detector), ``oscillation_rms`` [m/s^2]
        (:func:`oscillation_amplitude` in ``FN1_BAND_HZ`` after the reversals),
        ``max_abs``, ``max``, ``min`` [m/s^2], ``spectrum`` (:func:`cycle_amplitude_spectrum`),
        ``fn1_peak`` and ``second_peak`` ((Hz, m/s^2) in ``FN1_BAND_HZ`` and
        ``SECOND_RESONANCE_SEARCH_HZ``), ``ratio_275_290`` (highest line in 275-290 Hz over
        the fn1 peak), ``ratio_fn2`` (highest line in ``FN2_BAND_HZ`` over the fn1 peak),
        ``hf_rms`` [m/s^2] (RMS of the 1-4 kHz harmonics).
    """
    fs = cycle.fs_hz
    dev = cycle.acceleration_m_s2 - theoretical.acceleration_m_s2
    windows = post_reversal_windows_s(speed_rpm)
    periods = [oscillation_period_s(dev, fs, window_s=w) for w in windows]
    sp = cycle_amplitude_spectrum(cycle)
    fn1 = spectral_peak(sp, FN1_BAND_HZ)
    return {"period_s": float(np.nanmean(periods)), "periods_s": periods,
            "shock_instants_s": shock_instants_s(cycle.acceleration_m_s2, fs,
                                                 shock_search_windows_s(speed_rpm)),
            "oscillation_rms": oscillation_amplitude(dev, fs, windows),
            "max_abs": float(np.max(np.abs(cycle.acceleration_m_s2))),
            "max": float(np.max(cycle.acceleration_m_s2)),
            "min": float(np.min(cycle.acceleration_m_s2)),
            "spectrum": sp, "fn1_peak": fn1,
            "second_peak": spectral_peak(sp, SECOND_RESONANCE_SEARCH_HZ),
            "ratio_275_290": spectral_peak(sp, SECOND_RESONANCE_HZ)[1] / fn1[1],
            "ratio_fn2": spectral_peak(sp, FN2_BAND_HZ)[1] / fn1[1],
            "hf_rms": _harmonic_rms(sp, HF_BAND_HZ)}
