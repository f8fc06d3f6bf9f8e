"""False-alarm calibration: run the locate step on null recordings and count alarms.

A *null recording* is one the model explains (model + noise + non-synchronous content, no
hidden effect). On ``n`` independent null recordings the number of false alarms ``X`` is
binomial ``B(n, alpha)`` if the locate step holds its nominal family-wise rate ``alpha``.
:func:`calibrate_false_alarms` reports the observed rate with its exact (Clopper–Pearson)
confidence interval and the largest count still consistent with ``alpha`` at one-sided
confidence ``confidence``: ``k_max = binom.ppf(confidence, n, alpha)`` (20 seeds at alpha =
0.05, 95 %: ``P(X <= 3) = 0.984 >= 0.95 > P(X <= 2) = 0.925``, so ``k_max = 3``).
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

import numpy as np
from scipy import stats

from machdyn.errors import MachdynInputError

from ._locate import locate_mismatch

__all__ = ["FalseAlarmCalibration", "calibrate_false_alarms", "clopper_pearson",
           "max_consistent_false_alarms"]


@dataclass(frozen=True)
class FalseAlarmCalibration:
    """Observed false alarms on null recordings.

    Attributes
    ----------
    nominal_rate : float
        The locate step's nominal family-wise false-alarm rate.
    n_seeds : int
        Null recordings tried.
    n_false_alarms : int
        Recordings with at least one window or band reported.
    observed_rate : float
        ``n_false_alarms / n_seeds``.
    interval : tuple of float
        Two-sided Clopper–Pearson interval of the true rate at ``confidence``.
    max_consistent : int
        Largest count consistent with ``nominal_rate`` (one-sided, ``confidence``).
    consistent : bool
        ``n_false_alarms <= max_consistent``.
    p_values : ndarray
        Global p-value of each null recording (uniform or larger if calibrated).
    confidence : float
        Confidence level used.
    """

    nominal_rate: float
    n_seeds: int
    n_false_alarms: int
    observed_rate: float
    interval: tuple
    max_consistent: int
    consistent: bool
    p_values: np.ndarray
    confidence: float


def clopper_pearson(k: int, n: int, confidence: float = 0.95) -> tuple[float, float]:
    """Exact two-sided binomial confidence interval for a rate.

    Parameters
    ----------
    k, n : int
        Successes and trials (0 <= k <= n, n >= 1).
    confidence : float
        Coverage, e.g. 0.95.

    Returns
    -------
    (float, float)
        Lower and upper bound of the rate (dimensionless); Beta quantiles
        ``B(a/2; k, n-k+1)`` and ``B(1-a/2; k+1, n-k)``.
    """
    if not (0 <= k <= n and n >= 1):
        raise MachdynInputError(f"need 0 <= k <= n, n >= 1; got k={k}, n={n}", field="k",
                                fix="pass counts of a binomial experiment")
    a = 1.0 - confidence
    lo = 0.0 if k == 0 else float(stats.beta.ppf(a / 2, k, n - k + 1))
    hi = 1.0 if k == n else float(stats.beta.ppf(1 - a / 2, k + 1, n - k))
    return lo, hi


def max_consistent_false_alarms(n: int, rate: float, confidence: float = 0.95) -> int:
    """Largest false-alarm count on ``n`` null recordings consistent with ``rate``.

    Parameters
    ----------
    n : int
        Null recordings.
    rate : float
        Nominal rate alpha.
    confidence : float
        One-sided confidence (default 0.95).

    Returns
    -------
    int
        Smallest ``k`` with ``P(X <= k) >= confidence`` for ``X ~ B(n, rate)``.
    """
    return int(stats.binom.ppf(confidence, n, rate))


def calibrate_false_alarms(make_null_alignment: Callable[[int], object], n_seeds: int = 20, *,
                           false_alarm_rate: float = 0.05, confidence: float = 0.95,
                           first_seed: int = 0, **locate_kwargs) -> FalseAlarmCalibration:
    """Observed false-alarm rate of :func:`locate_mismatch` on null recordings.

    Parameters
    ----------
    make_null_alignment : callable
        ``seed -> CycleAlignment | TimeAlignment``: builds a null recording with that seed
        (model + noise + non-synchronous content, no effect) and aligns it.
    n_seeds : int
        Number of null recordings (default 20, seeds ``first_seed ...``).
    false_alarm_rate : float
        Nominal rate passed to :func:`locate_mismatch`.
    confidence : float
        Confidence of the interval and of the consistency bound.
    first_seed : int
        First seed.
    **locate_kwargs
        Passed to :func:`locate_mismatch` (its replicate ``seed`` is the null seed + 10**6
        unless given, so the replicates never reuse the noise seed).

    Returns
    -------
    FalseAlarmCalibration
    """
    if int(n_seeds) < 1:
        raise MachdynInputError(f"n_seeds={n_seeds}", field="n_seeds", fix="use >= 20 seeds")
    alarms = 0
    p_values = []
    fixed_seed = locate_kwargs.pop("seed", None)
    for s in range(int(first_seed), int(first_seed) + int(n_seeds)):
        mm = locate_mismatch(make_null_alignment(s), false_alarm_rate=false_alarm_rate,
                             seed=(s + 10 ** 6) if fixed_seed is None else fixed_seed,
                             **locate_kwargs)
        alarms += int(mm.significant)
        p_values.append(mm.p_value)
    n = int(n_seeds)
    k_max = max_consistent_false_alarms(n, false_alarm_rate, confidence)
    return FalseAlarmCalibration(float(false_alarm_rate), n, alarms, alarms / n,
                                 clopper_pearson(alarms, n, confidence), k_max, alarms <= k_max,
                                 np.asarray(p_values), float(confidence))
