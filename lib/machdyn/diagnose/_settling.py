"""Settling rule: how long the start transient of a forward simulation is kept out of the score.

A simulation of a driven model starts from its initial state (rest, or the model file's
positions and velocities) while the recorded machine was already moving: the difference
is a free response of the model, which decays as ``exp(-sigma t)`` with the decay rates
``sigma_i = -Re(lambda_i)`` of the linearised model (eigenvalues ``lambda`` of
``[[0, I], [-M^-1 K, -M^-1 C]]``, :func:`machdyn.models.modal.linearised_matrices` at the
initial state, inputs held). The slowest decaying mode sets the rule:

    ``t_settle = ln(1 / SETTLE_FRACTION) / sigma_min``

i.e. the time after which a start transient of any shape has fallen to ``SETTLE_FRACTION``
(0.1 %) of its initial amplitude — below the noise of any recording whose transient is not
larger than the motion itself by a factor of 1000. Rigid-body (zero) eigenvalues carry no
decaying transient and are left out. The rule is capped at ``MAX_RECORD_FRACTION`` of the
record so that a nearly undamped model still leaves data to score (the cap is reported).
"""
from __future__ import annotations

import numpy as np

__all__ = ["SETTLE_FRACTION", "MAX_RECORD_FRACTION", "slowest_decay_rate", "settling_time_s"]

#: amplitude fraction a start transient must have decayed to before samples are scored
SETTLE_FRACTION = 1e-3
#: most of a record the settling rule may exclude
MAX_RECORD_FRACTION = 0.25
#: eigenvalues below this fraction of the largest |lambda| count as rigid-body (zero) modes
_ZERO = 1e-9


def slowest_decay_rate(model) -> float | None:
    """Smallest decay rate ``-Re(lambda) > 0`` of the linearised model [1/s] (None: none).

    Parameters
    ----------
    model : Model
        Linearised at its initial state (gaps closed, inputs held).
    """
    from machdyn.models.modal import linearised_matrices
    M, K, C = linearised_matrices(model)
    n = M.shape[0]
    if n == 0:
        return None
    Minv = np.linalg.inv(M)
    A = np.block([[np.zeros((n, n)), np.eye(n)], [-Minv @ K, -Minv @ C]])
    lam = np.linalg.eigvals(A)
    scale = max(float(np.max(np.abs(lam))), 1e-300)
    rates = -lam.real[np.abs(lam) > _ZERO * scale]
    rates = rates[rates > _ZERO * scale]
    return float(np.min(rates)) if rates.size else None


def settling_time_s(model, record_s: float | None = None) -> float:
    """``ln(1 / SETTLE_FRACTION) / sigma_min`` [s], capped at ``MAX_RECORD_FRACTION x
    record_s``; 0 when the model has no decaying mode (see the module docstring)."""
    sigma = slowest_decay_rate(model)
    if sigma is None:
        return 0.0
    t = float(np.log(1.0 / SETTLE_FRACTION) / sigma)
    if record_s is not None:
        t = min(t, MAX_RECORD_FRACTION * float(record_s))
    return t
