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

:func:`stable_time_step` closes every contact at once. Two one-sided contacts on the same
coordinate that face each other across a positive free gap (the drive and coast flank of a
gear pair with backlash) can never be closed together; :func:`exclusive_contacts_time_step`
takes the limit over the states that can occur (one member closed at a time), so the step is
set by what actually limits it, not by a state the model cannot reach.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy import linalg

from machdyn.elements import base as B

__all__ = ["stable_time_step", "exclusive_contacts_time_step", "StabilityLimit", "STIFFNESS_RULE",
           "DAMPING_RULE"]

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


_ONE_SIDED = ("impact", "gap_contact")


def _check_exclusive(model, group):
    """``MachdynInputError`` unless the elements of ``group`` are one-sided contacts between
    the same two coordinates on opposite sides whose free gaps sum to more than zero (so
    ``u > c_+`` and ``u < -c_-`` cannot both hold)."""
    from machdyn.errors import MachdynInputError
    src = getattr(model, "source", None)
    if len(group) != 2:
        raise MachdynInputError(f"an exclusive group needs two contacts, got {list(group)}",
                                file=src, field="groups",
                                fix="give pairs of opposite one-sided contacts, e.g. "
                                    "('drive_flank', 'coast_flank')")
    els = []
    for eid in group:
        try:
            e = model.element(eid)
        except KeyError as exc:
            raise MachdynInputError(str(exc), file=src, field="groups",
                                    fix="name elements of the model") from None
        if e.type not in _ONE_SIDED or "side" not in e.params:
            raise MachdynInputError(f"element '{eid}' ({e.type}) is not a one-sided contact",
                                    file=src, field="groups",
                                    fix="group only impact / gap_contact elements with side:")
        els.append(e)
    a, b = els
    if {a.a, a.b} != {b.a, b.b}:
        raise MachdynInputError(f"'{a.id}' ({a.a}-{a.b}) and '{b.id}' ({b.a}-{b.b}) act on "
                                "different coordinates", file=src, field="groups",
                                fix="group two contacts between the same endpoints")
    # side of each in the orientation of the first one (u = b - a of element a)
    side_b = float(b.params["side"]) * (1.0 if (b.a, b.b) == (a.a, a.b) else -1.0)
    if side_b != -float(a.params["side"]):
        raise MachdynInputError(f"'{a.id}' and '{b.id}' close on the same side", file=src,
                                field="groups", fix="group a positive and a negative contact")
    gap = float(a.params.get("clearance") or 0.0) + float(b.params.get("clearance") or 0.0)
    if not gap > 0.0:
        raise MachdynInputError(f"'{a.id}' and '{b.id}' leave no free gap between them "
                                f"(clearances sum to {gap:g}): both can be closed", file=src,
                                field="groups", fix="exclusive only with a positive gap")


def exclusive_contacts_time_step(model, groups, n_positions=101) -> StabilityLimit:
    """:func:`stable_time_step` with at most one contact of each group closed at a time.

    Each group is a pair of one-sided contacts between the same coordinates on opposite
    sides with a positive free gap between them (checked): only one of them can carry
    force, so the limit is the smallest over the models that keep one member of every
    group (the other removed), each by :func:`stable_time_step` (which closes what is left).

    Parameters
    ----------
    model : Model
        The model (not compiled: members are removed by ``Model.without_element``).
    groups : sequence of (str, str)
        Element ids of the mutually exclusive contacts, e.g.
        ``[("drive_flank", "coast_flank")]``.
    n_positions : int
        Passed to :func:`stable_time_step`.

    Returns
    -------
    StabilityLimit
        The componentwise worst (smallest step, largest frequency and rate) over the
        reachable combinations.

    Raises
    ------
    MachdynInputError
        A group that is not a pair of opposite one-sided contacts with a positive gap.
    """
    import itertools
    for g in groups:
        _check_exclusive(model, g)
    lims = []
    for keep in itertools.product(*[tuple(g) for g in groups]):
        m = model
        for g, k in zip(groups, keep):
            for eid in g:
                if eid != k:
                    m = m.without_element(eid)
        lims.append(stable_time_step(m, n_positions))
    dt_k = min(x.dt_stiffness_s for x in lims)
    dt_c = min(x.dt_damping_s for x in lims)
    return StabilityLimit(float(min(dt_k, dt_c)), float(dt_k), float(dt_c),
                          max(x.omega_max_rad_s for x in lims),
                          max(x.damping_rate_max_1_s for x in lims))
