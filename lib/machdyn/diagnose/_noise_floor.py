"""Noise carried into a prediction through its driving channels (the inverse setup's floor).

The time-domain locate step (:func:`machdyn.diagnose._timedomain.locate_in_time`) tests the
residual ``recording - model`` against a noise floor. The recording's own white
measurement noise (second-difference estimate) is one part. When the model is *driven* by
measured channels — a displacement prescribing an input (the inverse setup: force predicted
from a measured displacement, ``m x'' + c x' + k x``), or a recorded force — the sensor noise
of those channels passes through the model into the prediction too, shaped by the model's
transfer function: a prescribed displacement's noise comes out of the inertia term
multiplied by ``omega^2`` (differentiated twice), strongest at the top of the band, where
it would otherwise be read as an ``unmodelled_mode``.

:func:`carried_noise` makes that part explicit and generic (no transfer function written by
hand): each driving channel's white noise (standard deviation :func:`drive_white_noise_sigma`:
the tighter of the second-difference and the above-band-spectrum bounds) is drawn once
(seeded), passed
through the same path as the channel itself (the zero-phase band filter for a sidecar drive;
none for a model-file ``recorded`` law), and the model is simulated with and without it;
the difference is one realisation of the carried noise on the recording's grid. Its Welch
spectrum, smoothed over neighbouring bins, is added to the white floor bin by bin. For a
linear model this is exact in distribution (Gaussian noise through a linear system); for a
nonlinear one it is the small-noise linearisation about the actual motion.

The recording is compared through the prediction's own filter path: with band-limited
sidecar drives the band filter acts on the prediction twice (drive and output), so the
recording is filtered twice as well before the locate step, and the white floor follows
that path's gain (:func:`filter_passes`, :func:`filtered_white_gain`); otherwise the
filter's roll-off at the band edge (``1 - |H|^2`` of the signal) would itself be located
as a mismatch at the top of the band.
"""
from __future__ import annotations

import numpy as np
from scipy.signal import sosfiltfilt

from machdyn.models.laws import RecordedLaw, TimeTableLaw

__all__ = ["drive_noise_sigmas", "carried_noise", "smoothed_psd", "drive_white_noise_sigma",
           "filter_passes", "filtered_white_gain"]

#: fraction of the Nyquist frequency above which a driving channel's spectrum is read as
#: its white sensor noise (the top 20 %: above any excitation band of interest there)
NOISE_SPECTRUM_FROM = 0.8

#: neighbouring bins on either side over which the carried-noise spectrum is median-smoothed
SMOOTH_BINS = 3


def drive_white_noise_sigma(x, fs_hz: float) -> float:
    """White-noise standard deviation of a driving channel: the smaller of two upper bounds.

    (1) second differences (:func:`~machdyn.diagnose._timedomain.white_noise_sigma`), tight
    when the signal is smooth at the sample rate; (2) the median Welch PSD over the top
    ``1 - NOISE_SPECTRUM_FROM`` of the band to Nyquist, ``sigma^2 = PSD fs / 2`` (one-sided
    white PSD ``2 sigma^2 / fs``), tight when the channel is band-limited well below Nyquist
    (a displacement at 10 x its band: its second differences are dominated by the motion).
    Both are upper bounds (the signal adds to each); the floor never undercounts noise.
    """
    from scipy.signal import welch
    from ._timedomain import white_noise_sigma
    x = np.asarray(x, float)
    s1 = white_noise_sigma(x)
    n = min(x.size, 1024)
    if n < 64:
        return s1
    f, p = welch(x - np.mean(x), fs=float(fs_hz), nperseg=n)
    top = f >= NOISE_SPECTRUM_FROM * float(fs_hz) / 2
    s2 = float(np.sqrt(np.median(p[top]) * float(fs_hz) / 2)) if top.any() else np.inf
    return float(min(s1, s2))


def drive_noise_sigmas(model, recording, laws: dict) -> dict:
    """``{id: (sigma, filtered)}`` of every driving channel.

    Sidecar drive channels (role ``drive``; ``filtered=True``: the diagnosis band-limits
    them) and the model's ``recorded`` laws (``filtered=False``: used as recorded), each
    with the white-noise standard deviation of its samples.
    """
    from ._recorded_drives import recorded_drives
    fs = float(recording.fs_hz)
    out = {}
    for ch in recording.channels.values():
        if ch.role == "drive" and ch.dof in laws:
            out[ch.dof] = (drive_white_noise_sigma(ch.data, fs), True)
    for _, ident, law in recorded_drives(model):
        law = laws.get(ident, law)
        if isinstance(law, RecordedLaw) and ident not in out:
            t = np.asarray(law.time_s, float)
            fs_law = (t.size - 1) / (t[-1] - t[0]) if t.size > 1 and t[-1] > t[0] else fs
            out[ident] = (drive_white_noise_sigma(law.values, fs_law), False)
    return out


def _law_of(model, ident, laws):
    if ident in laws:
        return laws[ident]
    for i in model.inputs:
        if i.id == ident:
            return i.law
    return model.element(ident).params["law"]


def carried_noise(data, model, *, seed=0):
    """One realisation of the driving channels' noise in the band-limited prediction.

    Parameters
    ----------
    data : TimeData
        With ``drive_noise`` (:func:`drive_noise_sigmas`), ``drives`` and ``predictor``.
    model : Model
        The (refitted) model the prediction comes from.
    seed : int

    Returns
    -------
    ndarray or None
        On the recording's grid, unit of the compared channel; None without driving noise.
    """
    from ._recorded_drives import apply_drives
    sig = {k: v for k, v in (getattr(data, "drive_noise", None) or {}).items() if v[0] > 0}
    if not sig:
        return None
    rng = np.random.default_rng(int(seed) + 7919)
    noisy = dict(data.drives)
    sos = data.predictor.sos
    for ident, (sigma, filtered) in sorted(sig.items()):
        law = _law_of(model, ident, data.drives)
        vals = np.asarray(law.values, float)
        e = sigma * rng.standard_normal(vals.size)
        if filtered:
            e = sosfiltfilt(sos, e)
        kw = ({"channel": law.channel, "file": law.file, "unit": law.unit}
              if isinstance(law, RecordedLaw) else {})
        cls = RecordedLaw if isinstance(law, RecordedLaw) else TimeTableLaw
        noisy[ident] = cls(np.asarray(law.time_s, float), vals + e, law.periodic, **kw)
    base = apply_drives(model, data.drives)
    pert = apply_drives(model, noisy)
    dt_s, stab = data.predictor.time_step([base, pert])
    p0 = data.predictor.run(base, dt_s=dt_s, stability=stab).channel
    p1 = data.predictor.run(pert, dt_s=dt_s, stability=stab).channel
    return p1 - p0


def smoothed_psd(welch_psd) -> np.ndarray:
    """Running median over ``2 SMOOTH_BINS + 1`` bins (a Welch estimate's scatter removed)."""
    w = np.asarray(welch_psd, float)
    out = np.empty_like(w)
    for i in range(w.size):
        out[i] = np.median(w[max(i - SMOOTH_BINS, 0):i + SMOOTH_BINS + 1])
    return out


def filter_passes(data) -> int:
    """How many times the band filter acts on the prediction: once on the output, once
    more when band-limited sidecar drives prescribe inputs (a linear model commutes)."""
    dn = getattr(data, "drive_noise", None) or {}
    return 1 + int(any(filtered for _, filtered in dn.values()))


def filtered_white_gain(sos, fs_hz: float, passes: int):
    """``f -> |H(f)|^(4 passes)``: the PSD gain of ``passes`` zero-phase (forward-backward)
    passes of the band filter ``sos`` on white noise (``|H|^2`` per forward-backward pass,
    squared for power)."""
    from scipy.signal import sosfreqz

    def gain(freq):
        _, h = sosfreqz(sos, worN=np.asarray(freq, float), fs=float(fs_hz))
        return np.abs(h) ** (4 * int(passes))
    return gain
