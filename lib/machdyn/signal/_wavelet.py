"""Continuous wavelet scalogram (complex Morlet, PyWavelets) with cone of influence.

Wavelet. PyWavelets' ``'cmorB-C'`` is ``psi(t) = (pi B)^-1/2 exp(-t^2/B) exp(2 pi i C t)``
(t in units of the scale), with Fourier transform ``exp(-pi^2 B (f - C)^2)`` (peak 1 at the
centre frequency ``C``). At scale ``s`` samples and sampling period ``dt`` the analysed
frequency is ``f = C / (s dt)`` (``pywt.scale2frequency(wavelet, s) / dt``).

Frequency resolution. At scale ``s`` the wavelet's spectral magnitude is a Gaussian around ``f``
with standard deviation ``sigma_f = f / (pi C sqrt(2B))`` (relative 18.4 % for cmor1.5-1.0);
its time envelope ``exp(-t^2 / (B s^2 dt^2))`` has standard deviation
``sigma_t = sqrt(B/2) s dt`` (power: ``sqrt(B) s dt / 2``).

Amplitude normalisation. ``pywt.cwt`` returns ``W = s^-1/2 sum x[n] psi*((n - b)/s)`` computed
from the integrated wavelet and a first difference, i.e. ``psi`` averaged over one sample: the
signal is effectively filtered by a one-sample box, which attenuates frequency ``f`` by
``sinc(f dt)`` (``sinc(x) = sin(pi x)/(pi x)``; 0.935 at ``fs/5``). For ``x = A cos(2 pi f t)``
at the matching scale ``|W| = (A/2) sqrt(s) sinc(f dt)``. ``normalise="amplitude"`` divides the
signal's spectrum by ``sinc(f dt)`` before the transform (well conditioned: ``sinc >= 2/pi``
below Nyquist) and the coefficients by ``sqrt(s)/2``, so a sine of amplitude ``A`` gives ``A``
on its ridge and the ridge is not tilted (a scale-dependent ``1/sinc(f_scale dt)`` factor would
move a 400 Hz ridge by 0.5 % at fs = 2 kHz). Checked in tests/test_wavelet.py to 0.1 %. The coefficients' time alignment is
within +-2 samples (pywt's discrete convolution centring).

Ridge accuracy on a linear chirp of rate ``beta`` (Hz/s): the wavelet sees the frequency sweep
``beta sigma_t`` during its duration; the argmax ridge deviates from the instantaneous frequency
by less than ``2 beta sigma_t`` plus half the frequency-grid step (tests/test_wavelet.py), far
inside the resolution ``sigma_f``.

Cone of influence (Torrence & Compo 1998, Sec. 3g): the e-folding time of the wavelet power
of an impulse (edge discontinuity) at scale ``s``. The power response to ``delta(t)`` is
``|psi(t/(s dt))|^2 ∝ exp(-2 t^2 / (B s^2 dt^2))``, which falls by ``e^-2`` at
``tau = sqrt(B) s dt = sqrt(B) C / f``. (For Torrence & Compo's Morlet, envelope
``exp(-eta^2/2)``, i.e. ``B = 2``, this is their ``sqrt(2) s``.) Scalogram values closer than
``tau(f)`` to either end of the record are inside the COI (edge-affected).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pywt

from ..errors import MachdynInputError

__all__ = [
    "Scalogram",
    "scalogram",
    "cone_of_influence_s",
    "wavelet_frequency_resolution",
    "ridge_frequency",
]


def _cmor_params(wavelet: str) -> tuple[float, float]:
    if not (isinstance(wavelet, str) and wavelet.startswith("cmor") and "-" in wavelet):
        raise MachdynInputError(f"unsupported wavelet {wavelet!r}", field="wavelet",
                                fix="use a complex Morlet 'cmorB-C', e.g. 'cmor1.5-1.0'")
    try:
        b, c = (float(v) for v in wavelet[4:].split("-"))
    except ValueError:
        raise MachdynInputError(f"cannot read bandwidth/centre of {wavelet!r}", field="wavelet",
                                fix="write it as 'cmorB-C' with numbers, e.g. 'cmor1.5-1.0'") from None
    if b <= 0 or c <= 0:
        raise MachdynInputError(f"bandwidth and centre frequency must be positive in {wavelet!r}",
                                field="wavelet", fix="e.g. 'cmor1.5-1.0'")
    return b, c


def cone_of_influence_s(frequency_hz, wavelet: str = "cmor1.5-1.0") -> np.ndarray:
    """E-folding time of the cone of influence, ``tau = sqrt(B) C / f`` (module docstring).

    Parameters
    ----------
    frequency_hz : array_like
        Analysed frequencies, Hz.
    wavelet : str, optional
        Complex Morlet ``'cmorB-C'`` (default ``'cmor1.5-1.0'``).

    Returns
    -------
    ndarray
        ``tau`` in s: values closer than ``tau`` to a record end are edge-affected.
    """
    b, c = _cmor_params(wavelet)
    return np.sqrt(b) * c / np.asarray(frequency_hz, dtype=float)


def wavelet_frequency_resolution(frequency_hz, wavelet: str = "cmor1.5-1.0") -> np.ndarray:
    """Standard deviation of the wavelet's spectral magnitude, ``sigma_f = f / (pi C sqrt(2B))``.

    Parameters
    ----------
    frequency_hz : array_like
        Analysed frequencies, Hz.
    wavelet : str, optional
        Complex Morlet ``'cmorB-C'``.

    Returns
    -------
    ndarray
        ``sigma_f``, Hz.
    """
    b, c = _cmor_params(wavelet)
    return np.asarray(frequency_hz, dtype=float) / (np.pi * c * np.sqrt(2 * b))


@dataclass(frozen=True)
class Scalogram:
    """A complex Morlet scalogram.

    Attributes
    ----------
    time_s : ndarray, shape (n,)
        Time of each sample, s.
    frequency_hz : ndarray, shape (m,)
        Analysed frequencies, Hz (from ``pywt.scale2frequency``).
    coefficients : ndarray of complex, shape (m, n)
        Normalised wavelet coefficients (unit of the signal when ``normalise="amplitude"``).
    coi_s : ndarray, shape (m,)
        Cone-of-influence e-folding time at each frequency, s.
    wavelet : str
        The wavelet name.
    angle_deg : ndarray or None
        Cycle angle ``360 f_rev t`` (cumulative), degrees, when a revolution frequency is given.
    """

    time_s: np.ndarray
    frequency_hz: np.ndarray
    coefficients: np.ndarray
    coi_s: np.ndarray
    wavelet: str
    angle_deg: np.ndarray | None = None

    @property
    def magnitude(self) -> np.ndarray:
        """``|W|``, signal unit (amplitude-normalised)."""
        return np.abs(self.coefficients)

    @property
    def power(self) -> np.ndarray:
        """``|W|^2``, signal unit squared."""
        return np.abs(self.coefficients) ** 2

    @property
    def outside_coi(self) -> np.ndarray:
        """Boolean mask (m, n): True where the value is farther than ``coi_s`` from both ends."""
        t = self.time_s
        edge = np.minimum(t - t[0], t[-1] - t)
        return edge[None, :] >= self.coi_s[:, None]


def scalogram(x, fs: float, frequency_hz, *, wavelet: str = "cmor1.5-1.0",
              normalise: str = "amplitude", revolution_frequency_hz: float | None = None,
              t0_s: float = 0.0, precision: int = 16) -> Scalogram:
    """Continuous wavelet transform of a record on a frequency axis in Hz.

    Parameters
    ----------
    x : array_like, shape (n,)
        Signal, any unit.
    fs : float
        Sampling frequency, Hz.
    frequency_hz : array_like, shape (m,)
        Frequencies to analyse, Hz, in ``(0, fs/2)`` (e.g. ``np.geomspace(20, 500, 150)``).
    wavelet : str, optional
        Complex Morlet ``'cmorB-C'`` (default ``'cmor1.5-1.0'``); larger ``B`` or ``C`` gives finer
        frequency and coarser time resolution.
    normalise : {'amplitude', 'none'}, optional
        ``'amplitude'`` (default): a sine of amplitude ``A`` gives ``|W| = A`` on its ridge;
        ``'none'``: raw ``pywt.cwt`` coefficients.
    revolution_frequency_hz : float, optional
        Shaft/cam revolution frequency, Hz; adds a cycle-angle axis ``360 f_rev t`` in degrees.
    t0_s : float, optional
        Time of the first sample, s.
    precision : int, optional
        ``pywt.cwt`` integration precision (the wavelet is tabulated on ``2**precision``
        points). Default 16, not pywt's 12: with 12 the flooring of the tabulated wavelet at
        each scale makes the magnitude jitter by ~0.3 % from scale to scale, which moves the
        argmax ridge of a chirp by up to 1.7 %; with 16 the jitter is < 0.03 % (ridge 0.7 %).

    Returns
    -------
    Scalogram

    Raises
    ------
    MachdynInputError
        Non-finite signal, frequencies outside ``(0, fs/2)``, unknown wavelet or normalisation.
    """
    b, c = _cmor_params(wavelet)
    sig = np.asarray(x, dtype=float)
    if sig.ndim != 1 or sig.size < 2 or not np.all(np.isfinite(sig)):
        raise MachdynInputError("signal must be a finite 1-D array", field="x",
                                fix="remove NaN/inf samples and pass one channel")
    if not (np.isfinite(fs) and fs > 0):
        raise MachdynInputError(f"sampling frequency must be positive, got {fs}", field="fs",
                                fix="give fs in Hz")
    freqs = np.atleast_1d(np.asarray(frequency_hz, dtype=float))
    if np.any(~np.isfinite(freqs)) or np.any(freqs <= 0) or np.any(freqs >= fs / 2):
        raise MachdynInputError(f"frequencies must lie in (0, fs/2) = (0, {fs / 2:g}) Hz",
                                field="frequency_hz", fix="drop frequencies at or above Nyquist")
    if normalise not in ("amplitude", "none"):
        raise MachdynInputError(f"unknown normalisation {normalise!r}", field="normalise",
                                fix="use 'amplitude' or 'none'")
    dt = 1.0 / fs
    scales = pywt.central_frequency(wavelet) / (freqs * dt)
    if normalise == "amplitude":
        # undo pywt's one-sample box average: divide the spectrum by sinc(f dt)
        spec = np.fft.rfft(sig)
        sig = np.fft.irfft(spec / np.sinc(np.fft.rfftfreq(sig.size, dt) * dt), n=sig.size)
    coefs, f_out = pywt.cwt(sig, scales, wavelet, sampling_period=dt, method="fft",
                            precision=int(precision))
    if normalise == "amplitude":
        coefs = coefs * (2.0 / np.sqrt(scales))[:, None]
    t = t0_s + np.arange(sig.size) * dt
    angle = None if revolution_frequency_hz is None else 360.0 * revolution_frequency_hz * t
    return Scalogram(t, f_out, coefs, np.sqrt(b) * c / f_out, wavelet, angle)


def ridge_frequency(sc: Scalogram, *, outside_coi_only: bool = True) -> tuple[np.ndarray, np.ndarray]:
    """Ridge of a scalogram: the frequency of maximum magnitude at each time.

    Parameters
    ----------
    sc : Scalogram
        The scalogram.
    outside_coi_only : bool, optional
        If True (default), ridge points that fall inside the cone of influence (closer than
        ``coi_s`` at the ridge frequency to a record end) are discarded (NaN).

    Returns
    -------
    ridge_hz : ndarray, shape (n,)
        Ridge frequency at each time, Hz (on the analysed grid), NaN where discarded.
    ridge_magnitude : ndarray, shape (n,)
        Scalogram magnitude on the ridge, signal unit, NaN where discarded.
    """
    mag = sc.magnitude
    cols = np.arange(mag.shape[1])
    idx = np.argmax(mag, axis=0)
    ridge = sc.frequency_hz[idx].astype(float)
    best = mag[idx, cols].astype(float)
    if outside_coi_only:
        inside = ~sc.outside_coi[idx, cols]
        ridge[inside] = np.nan
        best[inside] = np.nan
    return ridge, best
