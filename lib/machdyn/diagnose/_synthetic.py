"""Synthetic model/recording pairs with a known hidden effect, for tests and calibration.

Everything here is **synthetic** (label it so in any figure). A recording is

    recorded(t) = model(theta(t)) + effect(theta(t)) + interference(t) + noise(t)

with a periodic "model" (a few cycle harmonics), an optional hidden effect (a tapered burst
of cycle order ``effect_order`` confined to ``effect_window_deg`` of the cycle), optional
non-synchronous interference (a sine at a frequency that is not a cycle harmonic), white
Gaussian noise of known sigma, and a speed that may drift sinusoidally. The tach is
``tanh(3 sin theta)``, rising through zero at every cycle start.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.signal.windows import tukey

__all__ = ["SyntheticCycleRecord", "synthetic_cycle_record", "DEFAULT_MODEL_ORDERS"]

#: Model content: order -> (amplitude, cosine phase rad).
DEFAULT_MODEL_ORDERS = {1: (2.0, 0.3), 2: (1.0, -1.1), 5: (0.6, 2.0), 11: (0.4, 0.7)}


@dataclass(frozen=True)
class SyntheticCycleRecord:
    """A synthetic recording and the model that misses ``effect`` (all SI, unit "1").

    Attributes
    ----------
    fs_hz : float
        Sample rate, Hz.
    time_s : ndarray
        Sample times, s.
    recorded : ndarray
        The "recording": model + effect + interference + noise.
    simulated : ndarray
        The model on the recording's time base (what ``simulated_domain="time"`` expects).
    model_cycle : ndarray
        One model cycle at ``samples_per_cycle`` equal angles from the cycle start.
    effect : ndarray
        The hidden effect alone (zeros for a null recording).
    tach : ndarray
        Once-per-cycle tach signal.
    cycle_angle_rad : ndarray
        True cycle angle theta(t), rad (cumulative).
    speed_hz : float
        Mean cycle frequency, Hz.
    noise_sigma : float
        Standard deviation of the white noise.
    """

    fs_hz: float
    time_s: np.ndarray
    recorded: np.ndarray
    simulated: np.ndarray
    model_cycle: np.ndarray
    effect: np.ndarray
    tach: np.ndarray
    cycle_angle_rad: np.ndarray
    speed_hz: float
    noise_sigma: float


def _model(theta, orders):
    return sum(a * np.cos(k * theta + p) for k, (a, p) in orders.items())


def _burst(theta, amplitude, order, window_deg, taper):
    """Tapered cosine of cycle order ``order`` inside ``window_deg`` of every cycle."""
    lo, hi = window_deg
    phi = np.rad2deg(np.mod(theta, 2 * np.pi))
    inside = (phi >= lo) & (phi < hi)
    out = np.zeros_like(theta)
    if not inside.any():
        return out
    # Tukey taper evaluated on the in-window position (continuous in angle)
    u = (phi[inside] - lo) / (hi - lo)
    a = float(taper)
    w = np.ones_like(u)
    if a > 0:
        edge = a / 2
        rise = u < edge
        fall = u > 1 - edge
        w[rise] = 0.5 * (1 - np.cos(np.pi * u[rise] / edge))
        w[fall] = 0.5 * (1 - np.cos(np.pi * (1 - u[fall]) / edge))
    out[inside] = amplitude * w * np.cos(order * theta[inside])
    return out


def synthetic_cycle_record(*, seed: int, fs_hz: float = 5000.0, speed_hz: float = 24.7,
                           n_cycles: float = 300.3, drift: float = 0.0,
                           noise_sigma: float = 1.0, model_orders: dict | None = None,
                           effect_amplitude: float = 0.0, effect_order: float = 40.0,
                           effect_window_deg=(35.0, 50.0), effect_taper: float = 0.2,
                           interference_amplitude: float = 0.0,
                           interference_hz: float | None = None,
                           samples_per_cycle: int = 128) -> SyntheticCycleRecord:
    """Build a synthetic model/recording pair (see module docstring).

    Parameters
    ----------
    seed : int
        Seed of the noise (numpy ``default_rng``).
    fs_hz : float
        Sample rate, Hz (default 5000: 202.4 samples per cycle at 24.7 Hz, non-integer).
    speed_hz : float
        Mean cycle frequency, Hz.
    n_cycles : float
        Record length in cycles (non-integer: the record does not end on a cycle).
    drift : float
        Peak relative speed deviation, e.g. 0.05 for +-5 %: ``f(t) = f0 (1 + drift
        sin(2 pi t / T))`` over the record length T.
    noise_sigma : float
        Standard deviation of the white Gaussian noise (unit of the signal).
    model_orders : dict, optional
        Order -> (amplitude, phase rad) of the model (default :data:`DEFAULT_MODEL_ORDERS`).
    effect_amplitude : float
        Peak amplitude of the hidden burst (0: null recording).
    effect_order : float
        Cycle order of the burst's carrier (frequency ``effect_order * f(t)``).
    effect_window_deg : (float, float)
        Cycle-angle window of the burst, deg.
    effect_taper : float
        Tukey taper fraction of the burst window (0: rectangular).
    interference_amplitude : float
        Amplitude of the non-synchronous sine.
    interference_hz : float, optional
        Its frequency, Hz (choose a non-harmonic of the cycle).
    samples_per_cycle : int
        Length of :attr:`SyntheticCycleRecord.model_cycle`.

    Returns
    -------
    SyntheticCycleRecord
    """
    orders = DEFAULT_MODEL_ORDERS if model_orders is None else model_orders
    duration = n_cycles / speed_hz
    t = np.arange(int(np.floor(duration * fs_hz))) / fs_hz
    big_t = t[-1] if t.size > 1 else 1.0
    # theta = 2 pi f0 (t + drift T / (2 pi) (1 - cos(2 pi t / T)))
    theta = 2 * np.pi * speed_hz * (t + drift * big_t / (2 * np.pi) * (1 - np.cos(2 * np.pi * t / big_t)))
    model = _model(theta, orders)
    effect = (_burst(theta, effect_amplitude, effect_order, effect_window_deg, effect_taper)
              if effect_amplitude else np.zeros_like(t))
    rng = np.random.default_rng(seed)
    noise = rng.normal(0.0, noise_sigma, t.size) if noise_sigma else 0.0
    interf = 0.0
    if interference_amplitude:
        if interference_hz is None:
            raise ValueError("interference_hz is required with interference_amplitude")
        interf = interference_amplitude * np.sin(2 * np.pi * interference_hz * t + 0.4)
    recorded = model + effect + interf + noise
    phi = 2 * np.pi * np.arange(samples_per_cycle) / samples_per_cycle
    return SyntheticCycleRecord(fs_hz, t, recorded, model, _model(phi, orders), effect,
                                np.tanh(3.0 * np.sin(theta)), theta, speed_hz, noise_sigma)
