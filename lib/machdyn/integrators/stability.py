"""Stability rules of the explicit finite-difference scheme, generalised to any model.

Dalpiaz & Maggiore 1992, Sec. 3.1 (after Levy & Wilkinson, for mdof systems):

    dt < 0.31 / Omega_max          (stiffness rule)
    dt < 0.25 / (q Omega_max^2)    (damping rule)

``Omega_max`` is the highest natural frequency [rad/s] of the linearised model with gaps
closed, taken over the stroke. For stiffness-proportional damping ``C = q K`` the damping
rule is ``dt < 0.25 / lambda_max(M^-1 C)`` since ``M^-1 C = q M^-1 K``; machdyn uses this
generalised form for any damping (``= 0.25 m / c`` for one dof), with C assembled from the
contact dampers and the squeeze film at its minimum film thickness (its largest ``c``).
The stroke is swept by moving every tabulated coordinate (dofs and inputs) through its
table range jointly (same fraction), 101 positions; Hertz contacts count as rigid (the
rib stiffness bounds the series stiffness from above). Dampers taken implicitly
(``implicit_damping: true``, central velocity in the step, :mod:`machdyn.integrators.fd_kernel`)
are left out of C: the damping rule does not apply to them.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy import linalg

from machdyn.elements import base as B

__all__ = ["stable_time_step", "StabilityLimit", "STIFFNESS_RULE", "DAMPING_RULE"]

STIFFNESS_RULE = 0.31  #: dt < 0.31 / Omega_max (Dalpiaz & Maggiore 1992, Sec. 3.1)
DAMPING_RULE = 0.25    #: dt < 0.25 / (q Omega_max^2) (ibid.), generalised to lambda_max(M^-1 C)


@dataclass(frozen=True)
class StabilityLimit:
    """The largest stable step and what sets it.

    Attributes
    ----------
    dt_max_s : float
        ``min(dt_stiffness_s, dt_damping_s)`` [s].
    dt_stiffness_s, dt_damping_s : float
        The two rules [s].
    omega_max_rad_s : float
        Highest natural frequency over the stroke [rad/s].
    damping_rate_max_1_s : float
        ``lambda_max(M^-1 C)`` over the stroke [1/s].
    """

    dt_max_s: float
    dt_stiffness_s: float
    dt_damping_s: float
    omega_max_rad_s: float
    damping_rate_max_1_s: float


def stable_time_step(model, n_positions=101) -> StabilityLimit:
    """Largest time step allowed by the paper's rules, over the stroke.

    Parameters
    ----------
    model : Model or CompiledModel
    n_positions : int
        Positions sampled over the table ranges.

    Returns
    -------
    StabilityLimit
    """
    from machdyn.models.modal import linearised_matrices
    cm = model.compile() if hasattr(model, "compile") else model
    n_in = len(cm.model.inputs)
    fracs = np.linspace(0.0, 1.0, n_positions) if cm.table_coords else np.array([0.0])
    om2 = 0.0
    rate = 0.0
    minv_sqrt = 1.0 / np.sqrt(cm.mass)
    for s in fracs:
        w = cm.w_init.copy()
        xin = np.zeros(max(n_in, 1))
        for kind, idx, lo, hi in cm.table_coords:
            if kind == B.END_DOF:
                w[idx] = lo + s * (hi - lo)
            elif kind == B.END_INPUT:
                xin[idx] = lo + s * (hi - lo)
        M, K, C = linearised_matrices(cm, w, xin, damping="max")
        if cm.imp_c.size:   # central-velocity (implicit) dampers: no damping rule
            C = C - cm.implicit_damping_matrix()
        Ks = K * np.outer(minv_sqrt, minv_sqrt)
        Cs = C * np.outer(minv_sqrt, minv_sqrt)
        om2 = max(om2, float(linalg.eigvalsh(Ks)[-1]))
        rate = max(rate, float(linalg.eigvalsh(Cs)[-1]))
    om = np.sqrt(om2)
    dt_k = STIFFNESS_RULE / om if om > 0 else np.inf
    dt_c = DAMPING_RULE / rate if rate > 0 else np.inf
    return StabilityLimit(float(min(dt_k, dt_c)), float(dt_k), float(dt_c), float(om), rate)
