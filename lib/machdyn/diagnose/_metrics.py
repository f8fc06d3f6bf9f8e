"""Fit metrics of a diagnosis: NRMSE and the effective sample size of correlated residuals.

NRMSE (defined once, here and in ``docs/diagnose.md``)::

    NRMSE = rms(recorded - model) / rms(recorded),    rms(x) = sqrt(mean(x**2))

evaluated on the *cycle-averaged* (TSA) signals where there is a cycle, on the raw samples
where there is none. The mean is not removed (0 = perfect, 1 = the model explains no more
than a zero prediction would).

Effective sample size. Residuals of oversampled signals are strongly correlated, so ``n``
samples carry the information of fewer independent ones. For a stationary series with
autocorrelation ``rho_k``:

* ``kind="mean"`` (Bartlett 1946): ``Var(mean) = sigma**2 / n_eff`` with
  ``n_eff = n / (1 + 2 sum_{k>=1} (1 - k/n) rho_k)``; AR(1): ``n (1 - rho) / (1 + rho)``.
* ``kind="variance"`` (Bayley & Hammersley 1946): the variance estimate is as precise as one
  from ``n_eff = n / (1 + 2 sum_{k>=1} (1 - k/n) rho_k**2)`` independent samples;
  AR(1): ``n (1 - rho**2) / (1 + rho**2)``. This is the count a Gaussian log-likelihood of the
  residual (a BIC) should use.

The sum is truncated by Geyer's (1992) initial positive sequence: pair sums
``rho_{2m} + rho_{2m+1}`` are added while positive, which stops the sum before the noisy tail
of the estimated autocorrelation.
"""
from __future__ import annotations

import numpy as np

from machdyn.errors import MachdynInputError

__all__ = ["nrmse", "effective_sample_size"]


def _finite(x, field: str) -> np.ndarray:
    arr = np.asarray(x, dtype=float)
    if arr.size == 0:
        raise MachdynInputError("empty signal", field=field, fix="pass at least one sample")
    if not np.all(np.isfinite(arr)):
        raise MachdynInputError(f"{int(np.count_nonzero(~np.isfinite(arr)))} NaN/inf samples",
                                field=field, fix="remove or interpolate the non-finite samples first")
    return arr


def nrmse(recorded, model) -> float:
    """Normalised RMS error ``rms(recorded - model) / rms(recorded)``, dimensionless.

    Pass the cycle-averaged (TSA) signals where there is a cycle
    (:attr:`CycleAlignment.recorded_tsa`, :attr:`CycleAlignment.simulated_tsa`, or simply
    :attr:`CycleAlignment.nrmse`), the raw samples where there is none.

    Parameters
    ----------
    recorded : array_like
        Recorded signal (any unit, e.g. m/s**2), any shape.
    model : array_like
        Model prediction, same shape and unit.

    Returns
    -------
    float
        0 for a perfect model; 1 when the model is no better than predicting zero; the mean
        is *not* removed.

    Raises
    ------
    MachdynInputError
        Shapes differ, NaN/inf samples, or an all-zero recording (NRMSE undefined).
    """
    r = _finite(recorded, "recorded")
    m = _finite(model, "model")
    if r.shape != m.shape:
        raise MachdynInputError(f"recorded shape {r.shape} and model shape {m.shape} differ",
                                field="model", fix="compare signals on the same grid (align first)")
    den = np.sqrt(np.mean(r * r))
    if den == 0.0:
        raise MachdynInputError("the recording is all zeros: NRMSE is undefined", field="recorded",
                                fix="check the channel")
    return float(np.sqrt(np.mean((r - m) ** 2)) / den)


def _autocorrelation(x: np.ndarray, circular: bool) -> np.ndarray:
    """Biased autocorrelation rho_0..rho_{n-1} of a mean-removed series (FFT)."""
    n = x.size
    nfft = n if circular else int(2 ** np.ceil(np.log2(2 * n)))
    spec = np.fft.rfft(x, n=nfft)
    acov = np.fft.irfft(np.abs(spec) ** 2, n=nfft)[:n] / n
    return acov / acov[0]


def effective_sample_size(residual, *, kind: str = "mean", circular: bool = False,
                          max_lag: int | None = None) -> float:
    """Effective number of independent samples of a correlated residual.

    Parameters
    ----------
    residual : array_like, shape (n,)
        Residual samples (any unit); the mean is removed first.
    kind : {"mean", "variance"}
        ``"mean"``: Bartlett's ``n / (1 + 2 sum (1 - k/n) rho_k)``, the count for the precision
        of a mean. ``"variance"``: Bayley & Hammersley's ``n / (1 + 2 sum (1 - k/n) rho_k**2)``,
        the count for a variance / Gaussian likelihood (use it in a BIC).
    circular : bool
        True for a periodic series (one cycle of a TSA residual): circular autocorrelation
        and no ``(1 - k/n)`` taper; the sum then runs over lags up to ``n/2``.
    max_lag : int, optional
        Hard cap on the lags summed (default: Geyer's initial positive sequence decides).

    Returns
    -------
    float
        ``n_eff`` in samples, clipped to ``[1, n]``.

    Raises
    ------
    MachdynInputError
        Fewer than 4 samples, non-finite or constant residual, unknown ``kind``.
    """
    x = _finite(residual, "residual").ravel()
    if kind not in ("mean", "variance"):
        raise MachdynInputError(f"unknown kind {kind!r}", field="kind", fix="use 'mean' or 'variance'")
    n = x.size
    if n < 4:
        raise MachdynInputError(f"{n} samples, need at least 4", field="residual",
                                fix="pass a longer residual")
    x = x - x.mean()
    if not np.any(x):
        raise MachdynInputError("constant residual: autocorrelation undefined", field="residual",
                                fix="check the residual; it has no variation")
    rho = _autocorrelation(x, circular)
    top = n // 2 if circular else n - 1
    if max_lag is not None:
        top = min(top, int(max_lag))
    # Geyer's initial positive sequence on pair sums Gamma_m = rho_2m + rho_2m+1 (rho_0 = 1)
    n_pairs = (top + 1) // 2
    pairs = rho[0:2 * n_pairs:2] + rho[1:2 * n_pairs:2]
    nonpos = np.flatnonzero(pairs <= 0.0)
    last = (nonpos[0] if nonpos.size else n_pairs)      # pairs 0..last-1 are kept
    lags = np.arange(1, 2 * last)
    r = rho[lags]
    taper = 1.0 if circular else (1.0 - lags / n)
    terms = taper * (r if kind == "mean" else r * r)
    tau = 1.0 + 2.0 * float(np.sum(terms))
    return float(np.clip(n / tau, 1.0, n))
