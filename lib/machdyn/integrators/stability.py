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

__all__ = ["stable_time_step", "exclusive_contacts_time_step", "scheme_time_step_limit",
           "scheme_spectral_radius", "StabilityLimit", "STIFFNESS_RULE", "DAMPING_RULE"]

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


def _stroke_matrices(cm, n_positions):
    """``(M, K, C_explicit, C_implicit)`` of the compiled model ``cm`` linearised at
    ``n_positions`` positions over the stroke (every tabulated coordinate moved through its
    table range jointly; one position without tables), gaps closed, damping at its largest;
    ``C_explicit`` without the central-velocity (implicit) dampers, which are ``C_implicit``."""
    from machdyn.models.modal import linearised_matrices
    n_in = len(cm.model.inputs)
    fracs = np.linspace(0.0, 1.0, n_positions) if cm.table_coords else np.array([0.0])
    C_imp = cm.implicit_damping_matrix() if cm.imp_c.size else np.zeros((cm.mass.size,) * 2)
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
            C = C - C_imp
        yield M, K, C, C_imp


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
    cm = model.compile() if hasattr(model, "compile") else model
    om2 = 0.0
    rate = 0.0
    minv_sqrt = 1.0 / np.sqrt(cm.mass)
    for M, K, C, _ in _stroke_matrices(cm, n_positions):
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


def scheme_spectral_radius(M, K, C_explicit, C_implicit, dt) -> float:
    """Spectral radius of one step of the FD scheme on the linear system ``M, K, C``.

    The kernel's step (:mod:`machdyn.integrators.fd_kernel`): ``M (w_{k+1} - 2 w_k +
    w_{k-1}) / dt^2 = -K w_k - C_e v_k - C_i (w_{k+1} - w_{k-1}) / (2 dt)`` with the
    backward-difference velocity ``v_k = (3 w_k - 4 w_{k-1} + w_{k-2}) / (2 dt)`` for the
    explicit dampers ``C_e`` and the central one for the implicit dampers ``C_i``: a linear
    map of ``(w_k, w_{k-1}, w_{k-2})``; the scheme is stable when its eigenvalues lie in
    ``|z| <= 1`` (a free rigid-body coordinate gives ``z = 1``).

    Parameters
    ----------
    M, K, C_explicit, C_implicit : numpy.ndarray
        ``(n, n)`` mass [kg], stiffness [N/m], explicit and implicit damping [N s/m].
    dt : float
        Step [s].

    Returns
    -------
    float
        ``max |z|``.
    """
    n = M.shape[0]
    A = M / dt ** 2 + C_implicit / (2.0 * dt)
    B0 = 2.0 * M / dt ** 2 - K - 1.5 * C_explicit / dt
    B1 = -M / dt ** 2 + 2.0 * C_explicit / dt + C_implicit / (2.0 * dt)
    B2 = -0.5 * C_explicit / dt
    T = np.zeros((3 * n, 3 * n))
    T[:n] = np.linalg.solve(A, np.hstack([B0, B1, B2]))
    T[n:2 * n, :n] = np.eye(n)
    T[2 * n:, n:2 * n] = np.eye(n)
    return float(np.max(np.abs(np.linalg.eigvals(T))))


def scheme_time_step_limit(model, n_positions=101, rel_tol=1e-3, growth=1e-7) -> float:
    """The largest step at which the linearised FD scheme is stable, over the stroke [s].

    Not the paper's rules (:func:`stable_time_step`, which set the default step and are far
    inside this limit: for one mode of damping ratio ``zeta`` this limit is
    ``Omega dt = 2.0, 1.64, 1.13, 0.83`` at ``zeta = 0, 0.1, 0.3, 0.5`` with the damper
    explicit, ``2.0`` at any ``zeta`` with it implicit) but the scheme's own: the smallest
    over the stroke positions of :func:`stable_time_step` (gaps closed, damping at its
    largest) of the largest ``dt`` with :func:`scheme_spectral_radius` ``<= 1 + growth``,
    found by stepping up from the paper's limit and bisecting to ``rel_tol``. A measure of
    how much room the rules leave; ``simulate`` still refuses a step above the rules.

    Parameters
    ----------
    model : Model or CompiledModel
    n_positions : int
        Positions over the table ranges (as :func:`stable_time_step`).
    rel_tol : float
        Relative accuracy of the limit.
    growth : float
        Tolerance on ``|z| = 1`` (rigid-body coordinates, round-off).

    Returns
    -------
    float
        ``dt`` [s]; ``inf`` if stable up to 1e4 x the paper's limit.
    """
    cm = model.compile() if hasattr(model, "compile") else model
    mats = list(_stroke_matrices(cm, n_positions))
    minv_sqrt = 1.0 / np.sqrt(cm.mass)
    om2 = max(float(linalg.eigvalsh(K * np.outer(minv_sqrt, minv_sqrt))[-1]) for _, K, _, _ in mats)
    if not om2 > 0:
        return float("inf")
    start = STIFFNESS_RULE / np.sqrt(om2)     # the stiffness rule: where the search starts

    def stable(dt):
        return all(scheme_spectral_radius(M, K, Ce, Ci, dt) <= 1.0 + growth for M, K, Ce, Ci in mats)

    lo = start
    if not stable(lo):
        while not stable(lo):       # the rules are inside the limit for every tested mode
            lo *= 0.5
        hi = 2.0 * lo
    else:
        hi = lo * 1.25
        while stable(hi):
            lo, hi = hi, hi * 1.25
            if hi > 1e4 * start:
                return float("inf")
    while hi - lo > rel_tol * lo:
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if stable(mid) else (lo, mid)
    return float(lo)
