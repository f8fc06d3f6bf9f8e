"""The compiled explicit finite-difference kernel (the paper's scheme), one generic function.

Scheme (Dalpiaz & Maggiore 1992, Sec. 3.1, after Levy & Wilkinson): at step k the
velocity is the backward difference ``v_k = (3 w_k - 4 w_{k-1} + w_{k-2}) / (2 dt)``, all
forces are evaluated from ``w_k, v_k`` (so each equation of motion gives ``a_k``
explicitly) and the central difference ``a_k = (w_{k+1} - 2 w_k + w_{k-1}) / dt^2`` gives
``w_{k+1}``. Start: the history ``w_{-1} = w_0 - v_0 dt + a_0 dt^2/2``,
``w_{-2} = w_0 - 2 v_0 dt + 2 a_0 dt^2`` with ``a_0`` the initial acceleration (forces at
t = 0; friction as stuck if within capacity, else kinetic), so the backward-difference
velocity at step 0 is exactly ``v_0`` and the start does not spoil the second order (a start
without ``a_0`` is an O(dt) velocity error).

Implicit linear viscous damping (opt-in, ``implicit_damping: true`` on a ``spring_damper``
with a constant ``c``): that damper is taken with the *central* velocity
``(w_{k+1} - w_{k-1}) / (2 dt)``, so the step solves
``(M/dt^2 + C_i/(2 dt)) w_{k+1} = M/dt^2 (2 w_k - w_{k-1}) + Q_k + C_i w_{k-1}/(2 dt)``
(:func:`implicit_damping`, with ``G = (M/dt^2 + C_i/(2 dt))^-1`` over the damped dofs
computed once per run, :func:`implicit_damping_matrix`). The damping rule of the stability
limit then does not apply to those dampers (central-difference damping is unconditionally
stable); without implicit dampers the loop is the explicit scheme, bit for bit.

Coulomb friction with stick (:func:`machdyn.elements.friction.coulomb_step_force`): the
next backward-difference velocity is affine in the friction force with slope
``1.5 dt / m``; the force that makes it zero is applied if within capacity (stick),
otherwise the saturated kinetic force (slip).

:func:`fd_kernel` takes only arrays and scalars, so every model (and every edited model)
runs through the same compiled specialisation: no recompilation (``cache=True`` keeps it
across processes). Outputs are averaged over blocks of ``block`` steps (the first stage
of the output decimation, :mod:`machdyn.integrators.decimation`).

This generic kernel is the reference. :mod:`machdyn.integrators.specialise` compiles, per
model structure, a copy of the same time loop (its source is copied verbatim) whose calls
of the structure-dependent helpers ``assemble_forces``, ``apply_friction`` and
``start_friction`` resolve to straight-line versions; so the loop below must reach the
element physics only through those three helpers (and the helpers only through the
element functions of :mod:`machdyn.elements.assembly` and :func:`friction_step` /
:func:`friction_start`).
"""
from __future__ import annotations

import hashlib
from pathlib import Path

import numpy as np
from numba import njit

from machdyn.elements import base as B
from machdyn.elements.assembly import assemble_forces, coupled_outputs
from machdyn.elements.friction import friction_step_force
from machdyn.elements.springs import damper_force, damper_power

__all__ = ["fd_kernel", "channel_count", "work_buffer", "WORK_ROWS", "implicit_damping",
           "implicit_damping_matrix", "IMP_EL", "IMP_A_KIND", "IMP_A_IDX", "IMP_B_KIND",
           "IMP_B_IDX"]

#: columns of ``imp_ab`` (one row per implicit damper): element index, endpoint kinds/indices
IMP_EL, IMP_A_KIND, IMP_A_IDX, IMP_B_KIND, IMP_B_IDX = range(5)

WORK_ROWS = 18  #: rows of the kernel's scratch buffer


def _invalidate_stale_cache():
    """Drop the on-disk kernel cache if an inlined element module changed.

    numba's ``cache=True`` keys the cache on this file only, but the kernel inlines the
    element functions of :mod:`machdyn.elements`; a hash of those sources is kept next to
    the cache and a mismatch removes this module's cache files (they are rebuilt on the
    next call, see ``compile time`` in benchmarks/bench_integrators.py).
    """
    here = Path(__file__).resolve()
    sources = sorted((here.parent.parent / "elements").glob("*.py")) + [here]
    digest = hashlib.sha256(b"".join(p.read_bytes() for p in sources)).hexdigest()
    cache_dir = here.parent / "__pycache__"
    stamp = cache_dir / "fd_kernel.elements.sha256"
    try:
        if stamp.exists() and stamp.read_text() == digest:
            return
        for p in cache_dir.glob(f"{here.stem}.*.nb[ic]"):
            p.unlink()
        cache_dir.mkdir(exist_ok=True)
        stamp.write_text(digest)
    except OSError:  # read-only install: numba falls back to its own cache checks
        pass


_invalidate_stale_cache()


def channel_count(n_dof, n_cp, n_el, n_in):
    """Number of output channels written by :func:`fd_kernel` per output sample."""
    return 3 * n_dof + 3 * n_cp + 2 * n_el + 3 * n_in + 5


def work_buffer(n_dof, n_cp, n_el, n_in, n_ext):
    """The scratch buffer :func:`fd_kernel` needs (zeros)."""
    width = max(n_dof, n_el, n_in, n_ext, channel_count(n_dof, n_cp, n_el, n_in), 1)
    return np.zeros((WORK_ROWS, width))



def implicit_damping_matrix(mass, imp_ab, imp_c, imp_dofs, dt):
    """``G = (M/dt^2 + C_i/(2 dt))^-1`` over the dofs touched by implicit dampers.

    Parameters
    ----------
    mass : numpy.ndarray
        Mass or inertia of every dof [kg or kg m^2].
    imp_ab : numpy.ndarray
        ``(n_imp, 5)`` int: element index and endpoint kinds/indices (``IMP_*`` columns).
    imp_c : numpy.ndarray
        ``(n_imp,)`` damping coefficients c [N s/m or N m s/rad].
    imp_dofs : numpy.ndarray
        ``(n_d,)`` the dofs that are an endpoint of an implicit damper (sorted).
    dt : float
        Time step [s].

    Returns
    -------
    numpy.ndarray
        ``(n_d, 3 n_d)``: ``[G | g(alpha) M^-1 | f(alpha)]``, ``G`` the inverse of the step
        matrix and ``f, g`` the start-up matrices of :func:`implicit_damping_start`
        (``alpha = dt/2 M^-1 C_i``); ``(0, 0)`` without implicit dampers.
        ``C_i`` is the damping matrix of the implicit dampers alone: ``c`` on the diagonal
        of each dof endpoint, ``-c`` between two dof endpoints (ground and input endpoints
        contribute to the diagonal only).
    """
    nd = imp_dofs.shape[0]
    if nd == 0:
        return np.zeros((0, 0))
    pos = {int(d): r for r, d in enumerate(imp_dofs)}
    C = np.zeros((nd, nd))
    for m in range(imp_c.shape[0]):
        ends = [pos[int(imp_ab[m, ic])] for kc, ic in ((IMP_A_KIND, IMP_A_IDX),
                                                       (IMP_B_KIND, IMP_B_IDX))
                if imp_ab[m, kc] == B.END_DOF]
        for r in ends:
            C[r, r] += imp_c[m]
        if len(ends) == 2:
            C[ends[0], ends[1]] -= imp_c[m]
            C[ends[1], ends[0]] -= imp_c[m]
    m = np.asarray(mass, float)[imp_dofs]
    G = np.linalg.inv(np.diag(m) / (dt * dt) + C / (2.0 * dt))
    alpha = 0.5 * dt * C / m[:, None]
    eye = np.eye(nd)
    S = np.linalg.inv(eye + alpha @ alpha)
    g = S @ (eye - alpha) / m[None, :]
    f = S @ (eye + alpha)
    return np.ascontiguousarray(np.hstack([G, g, f]))


@njit(cache=True, _nrt=False, inline="always")
def _central_velocity(kind, idx, wn, wm1, inv2dt, vin):
    """Velocity of an implicit damper's endpoint: central difference of a dof, the
    prescribed velocity of an input, 0 for the ground."""
    if kind == B.END_DOF:
        return (wn[idx] - wm1[idx]) * inv2dt
    if kind == B.END_INPUT:
        return vin[idx]
    return 0.0


@njit(cache=True, _nrt=False, inline="always")
def _implicit_damper(m, imp_ab, imp_c, wn, wm1, inv2dt, vin):
    """Implicit damper ``m``: its endpoints ``(a_kind, a_idx, b_kind, b_idx)``, the relative
    central velocity ``du`` [m/s or rad/s] of its endpoints with the dof positions ``wn``
    at step k+1, and its force ``f = -c du`` on endpoint b [N or N m]."""
    ak = imp_ab[m, IMP_A_KIND]
    ai = imp_ab[m, IMP_A_IDX]
    bk = imp_ab[m, IMP_B_KIND]
    bi = imp_ab[m, IMP_B_IDX]
    du = _central_velocity(bk, bi, wn, wm1, inv2dt, vin) - \
        _central_velocity(ak, ai, wn, wm1, inv2dt, vin)
    return ak, ai, bk, bi, du, damper_force(du, imp_c[m])


@njit(cache=True, _nrt=False)
def implicit_damping(dt2, inv2dt, mass, w, wm1, vin, imp_ab, imp_c, imp_dofs, imp_G,
                     Q, R, F, wn, fd, dl, p_d):
    """Add the implicit dampers' forces at the central velocity of step ``k`` to ``Q``.

    ``wn`` is first the explicit prediction ``2 w_k - w_{k-1} + dt^2 Q/m`` of the damped
    dofs; with the damper forces ``f_p`` at its central velocity the exact step is
    ``w_{k+1} = wn + G f_p`` (``G`` of :func:`implicit_damping_matrix`), since
    ``M (w_{k+1} - wn)/dt^2 = f_p - C_i (w_{k+1} - wn)/(2 dt)`` is the damper force at the
    final central velocity. That final force is added to ``Q`` (so the kernel's step
    ``2 w_k - w_{k-1} + dt^2 Q/m`` lands on ``w_{k+1}``), to the element force ``F`` and
    to the reaction ``R`` of an input endpoint; its power ``c du^2`` is added to ``p_d``.

    Parameters
    ----------
    dt2, inv2dt : float
        ``dt^2`` [s^2] and ``1/(2 dt)`` [1/s].
    mass, w, wm1, vin : numpy.ndarray
        Masses, positions at steps k and k-1, input velocities at step k.
    imp_ab, imp_c, imp_dofs, imp_G : numpy.ndarray
        The implicit dampers (see :func:`implicit_damping_matrix`).
    Q, R, F : numpy.ndarray
        Dof forces (in: without the implicit dampers), input reactions, element forces.
    wn, fd, dl : numpy.ndarray
        Scratch rows (length >= n_dof).
    p_d : float
        Dissipated power so far [W].

    Returns
    -------
    float
        ``p_d`` with the implicit dampers' dissipated power added [W].
    """
    nd = imp_dofs.shape[0]
    n_imp = imp_c.shape[0]
    for r in range(nd):
        i = imp_dofs[r]
        wn[i] = 2.0 * w[i] - wm1[i] + dt2 * Q[i] / mass[i]
        fd[i] = 0.0
    for m in range(n_imp):
        ak, ai, bk, bi, du, f = _implicit_damper(m, imp_ab, imp_c, wn, wm1, inv2dt, vin)
        if bk == B.END_DOF:
            fd[bi] += f
        if ak == B.END_DOF:
            fd[ai] -= f
    for r in range(nd):
        s = 0.0
        for c in range(nd):
            s += imp_G[r, c] * fd[imp_dofs[c]]
        dl[r] = s
    for r in range(nd):
        wn[imp_dofs[r]] += dl[r]
    for m in range(n_imp):
        ak, ai, bk, bi, du, f = _implicit_damper(m, imp_ab, imp_c, wn, wm1, inv2dt, vin)
        if bk == B.END_DOF:
            Q[bi] += f
        elif bk == B.END_INPUT:
            R[bi] += f
        if ak == B.END_DOF:
            Q[ai] -= f
        elif ak == B.END_INPUT:
            R[ai] -= f
        F[imp_ab[m, IMP_EL]] += f
        p_d += damper_power(du, imp_c[m])
    return p_d


@njit(cache=True, _nrt=False)
def implicit_damping_start(dt, dt2, w_init, v_init, vin, imp_ab, imp_c, imp_dofs, imp_G, Q,
                           wm1, wm2, fd):
    """Start-up history ``w_{-1}, w_{-2}`` of the damped dofs.

    With ``alpha = dt/2 M^-1 C_i`` (on the damped dofs) and ``Q`` the other forces at t = 0
    (an input endpoint's ``c v_in`` included), ``w_{-1} = w_0 - dt f(alpha) v_0 +
    dt^2/2 g(alpha) M^-1 Q`` and ``w_{-2} = w_0 - 2 dt f v_0 + 2 dt^2 g M^-1 Q`` with
    ``f = (1 + alpha^2)^-1 (1 + alpha)``, ``g = (1 + alpha^2)^-1 (1 - alpha)``
    (:func:`implicit_damping_matrix`). For ``alpha -> 0`` this is the explicit start with
    the true initial acceleration ``M^-1 (Q - C_i v_0)`` up to O(dt^3) in position (so the
    scheme stays second order); for ``c dt/m >> 1`` it tends to ``w_{-1} = w_0 - dt C_i^-1
    Q``, the creep velocity of the slow mode, so the scheme's weakly damped parasitic root
    (``z ~ -1``) is not excited by the start.
    """
    nd = imp_dofs.shape[0]
    for m in range(imp_c.shape[0]):
        ak = imp_ab[m, IMP_A_KIND]
        ai = imp_ab[m, IMP_A_IDX]
        bk = imp_ab[m, IMP_B_KIND]
        bi = imp_ab[m, IMP_B_IDX]
        if ak == B.END_INPUT and bk == B.END_DOF:
            Q[bi] -= damper_force(vin[ai], imp_c[m])
        elif bk == B.END_INPUT and ak == B.END_DOF:
            Q[ai] += damper_force(vin[bi], imp_c[m])
    for r in range(nd):
        sf = 0.0
        sg = 0.0
        for c in range(nd):
            sg += imp_G[r, nd + c] * Q[imp_dofs[c]]
            sf += imp_G[r, 2 * nd + c] * v_init[imp_dofs[c]]
        fd[r] = sf * dt
        fd[nd + r] = sg * dt2
    for r in range(nd):
        i = imp_dofs[r]
        wm1[i] = w_init[i] - fd[r] + 0.5 * fd[nd + r]
        wm2[i] = w_init[i] - 2.0 * fd[r] + 2.0 * fd[nd + r]


@njit(cache=True, _nrt=False, inline="always")
def friction_step(e, a_kind, k, dt, dt2, inv2dt, mass, w, wm1, v, in_v, ea_idx, eb_idx,
                  Q, R, F, state, cap, p_d):
    """Coulomb friction element ``e`` with stick in step ``k`` (the scheme's stick rule).

    The next backward-difference velocity of the member ``b`` is affine in the friction
    force (slope ``1.5 dt / m``); :func:`friction_step_force` applies the force that makes it
    zero if within the static capacity ``cap[e]`` (stick), else the sliding force of
    magnitude ``F[e]`` (set by the assembly: the kinetic level, or the Stribeck curve at the
    present velocity).
    ``a_kind`` (ground or input) is the element's structure. Returns ``p_d`` with the
    dissipated power of the friction added [W].
    """
    b = eb_idx[e]
    m = mass[b]
    va_next = 0.0
    va_now = 0.0
    if a_kind == B.END_INPUT:
        va_next = in_v[ea_idx[e], k + 1]
        va_now = in_v[ea_idx[e], k]
    w_free = 2.0 * w[b] - wm1[b] + dt2 * Q[b] / m
    v_free = (3.0 * w_free - 4.0 * w[b] + wm1[b]) * inv2dt - va_next
    ff, stick = friction_step_force(v_free, 1.5 * dt / m, cap[e], F[e])
    Q[b] += ff
    if a_kind == B.END_INPUT:
        R[ea_idx[e]] -= ff
    F[e] = ff
    state[e] = stick
    p_d -= ff * (v[b] - va_now)
    return p_d


@njit(cache=True, _nrt=False, inline="always")
def friction_start(e, a_kind, v_init, in_v, ea_idx, eb_idx, Q, cap):
    """Friction element ``e`` in the initial acceleration: stuck if within capacity."""
    b = eb_idx[e]
    vr = v_init[b] - (in_v[ea_idx[e], 0] if a_kind == B.END_INPUT else 0.0)
    if vr != 0.0:
        Q[b] -= cap[e] if vr > 0.0 else -cap[e]
    elif abs(Q[b]) <= cap[e]:
        Q[b] = 0.0
    else:
        Q[b] -= cap[e] if Q[b] > 0.0 else -cap[e]


@njit(cache=True, _nrt=False, inline="always")
def apply_friction(k, dt, dt2, inv2dt, mass, w, wm1, v, in_v, el_type, ea_kind, ea_idx,
                   eb_idx, Q, R, F, state, cap, p_d):
    """:func:`friction_step` of every friction element (generic: structure from arrays)."""
    for e in range(el_type.shape[0]):
        if el_type[e] == B.COULOMB_FRICTION:
            p_d = friction_step(e, ea_kind[e], k, dt, dt2, inv2dt, mass, w, wm1, v, in_v,
                                ea_idx, eb_idx, Q, R, F, state, cap, p_d)
    return p_d


@njit(cache=True, _nrt=False, inline="always")
def start_friction(v_init, in_v, el_type, ea_kind, ea_idx, eb_idx, Q, cap):
    """:func:`friction_start` of every friction element (generic)."""
    for e in range(el_type.shape[0]):
        if el_type[e] == B.COULOMB_FRICTION:
            friction_start(e, ea_kind[e], v_init, in_v, ea_idx, eb_idx, Q, cap)


@njit(cache=True, _nrt=False)
def fd_kernel(dt, n_samples, block, mass, w_init, v_init, in_x, in_v, in_a, ext_f,
              el_type, ea_kind, ea_idx, eb_kind, eb_idx, el_fp, el_ip,
              cp_master, cp_table, cp_c0,
              tab_off, tab_len, tab_x, tab_y, tab_z, tab_mode,
              imp_ab, imp_c, imp_dofs, imp_G, out, work):
    """Integrate a compiled model with the explicit finite-difference scheme.

    Parameters
    ----------
    dt : float
        Time step [s].
    n_samples : int
        Number of steps (samples t_k = k dt, k = 0..n_samples-1).
    block : int
        Output block length: each output row is the mean of ``block`` consecutive steps.
    mass : numpy.ndarray
        Mass or inertia of each dof [kg or kg m^2].
    w_init, v_init : numpy.ndarray
        Initial positions and velocities.
    in_x, in_v, in_a : numpy.ndarray
        Prescribed input positions/velocities/accelerations, shape
        ``(n_inputs, n_samples + 1)`` (the accelerations only enter the output ``y''`` of a
        coupling over an input).
    ext_f : numpy.ndarray
        External force signals, shape ``(n_signals, n_samples + 1)`` [N].
    el_type ... tab_mode : numpy.ndarray
        Compiled model arrays (see :mod:`machdyn.elements.base`).
    imp_ab, imp_c, imp_dofs, imp_G : numpy.ndarray
        The implicit dampers and their step matrix (:func:`implicit_damping_matrix`);
        zero-length arrays for an explicit model.
    work : numpy.ndarray
        Scratch, shape ``(WORK_ROWS, >= max(n_dof, n_el, n_inputs, n_signals, n_channels, 1))``
        (the kernel allocates nothing: it runs without numba's reference counting,
        ``_nrt=False``, which removes a per-call increment/decrement of every array argument
        of the inner functions, a 10x cost on small models).
    out : numpy.ndarray
        Output, shape ``(n_samples // block, channel_count(...))``; channels in order:
        w, v, a (dofs), y, y', y'' (couplings), element force, element state,
        x, v, reaction (inputs), kinetic energy, potential energy, input work,
        dissipated energy, parametric work.

    Returns
    -------
    int
        Number of output rows written.
    """
    n_dof = mass.shape[0]
    n_el = el_type.shape[0]
    n_in = in_x.shape[0]
    n_cp = cp_master.shape[0]
    n_ext = ext_f.shape[0]
    n_ch = out.shape[1]
    w = work[0]
    v = work[1]
    a = work[2]
    Q = work[3]
    R = work[4]
    F = work[5]
    state = work[6]
    cap = work[7]
    xin = work[8]
    vin = work[9]
    fext = work[10]
    acc = work[11]
    wm1 = work[12]
    wm2 = work[13]
    ain = work[14]
    w_next = work[15]
    fd = work[16]
    dl = work[17]
    n_imp = imp_c.shape[0]
    for i in range(n_dof):
        w[i] = w_init[i]
    for i in range(n_ch):
        acc[i] = 0.0
    w_in = 0.0
    w_diss = 0.0
    w_par = 0.0
    p_in_prev = 0.0
    p_d_prev = 0.0
    p_par_prev = 0.0
    inv2dt = 1.0 / (2.0 * dt)
    dt2 = dt * dt
    row = 0
    count = 0
    n_out = out.shape[0]
    # initial acceleration for the start-up history
    for j in range(n_in):
        xin[j] = in_x[j, 0]
        vin[j] = in_v[j, 0]
    for j in range(n_ext):
        fext[j] = ext_f[j, 0]
    assemble_forces(w, v_init, xin, vin, fext, el_type, ea_kind, ea_idx, eb_kind, eb_idx, el_fp,
                    el_ip, cp_master, cp_table, cp_c0, tab_off, tab_len, tab_x, tab_y, tab_z,
                    tab_mode, Q, R, F, state, cap)
    start_friction(v_init, in_v, el_type, ea_kind, ea_idx, eb_idx, Q, cap)
    for i in range(n_dof):
        a0 = Q[i] / mass[i]
        wm1[i] = w_init[i] - v_init[i] * dt + 0.5 * a0 * dt2
        wm2[i] = w_init[i] - 2.0 * v_init[i] * dt + 2.0 * a0 * dt2
    if n_imp > 0:
        implicit_damping_start(dt, dt2, w_init, v_init, vin, imp_ab, imp_c, imp_dofs, imp_G,
                               Q, wm1, wm2, fd)
    for k in range(n_samples):
        for i in range(n_dof):
            v[i] = (3.0 * w[i] - 4.0 * wm1[i] + wm2[i]) * inv2dt
        for j in range(n_in):
            xin[j] = in_x[j, k]
            vin[j] = in_v[j, k]
            ain[j] = in_a[j, k]
        for j in range(n_ext):
            fext[j] = ext_f[j, k]
        p_ext, p_d, p_par, e_pot = assemble_forces(
            w, v, xin, vin, fext, el_type, ea_kind, ea_idx, eb_kind, eb_idx, el_fp, el_ip,
            cp_master, cp_table, cp_c0, tab_off, tab_len, tab_x, tab_y, tab_z, tab_mode,
            Q, R, F, state, cap)
        # Coulomb friction with stick (member b is a dof, a is ground or an input)
        p_d = apply_friction(k, dt, dt2, inv2dt, mass, w, wm1, v, in_v, el_type, ea_kind, ea_idx,
                             eb_idx, Q, R, F, state, cap, p_d)
        if n_imp > 0:
            p_d = implicit_damping(dt2, inv2dt, mass, w, wm1, vin, imp_ab, imp_c, imp_dofs,
                                   imp_G, Q, R, F, w_next, fd, dl, p_d)
        p_in = p_ext
        for j in range(n_in):
            p_in -= R[j] * vin[j]
        e_kin = 0.0
        for i in range(n_dof):
            a[i] = Q[i] / mass[i]
            e_kin += 0.5 * mass[i] * v[i] * v[i]
        if k > 0:
            w_in += 0.5 * (p_in + p_in_prev) * dt
            w_diss += 0.5 * (p_d + p_d_prev) * dt
            w_par += 0.5 * (p_par + p_par_prev) * dt
        p_in_prev = p_in
        p_d_prev = p_d
        p_par_prev = p_par
        # ---- output accumulation
        if row < n_out:
            c = 0
            for i in range(n_dof):
                acc[c] += w[i]
                acc[c + n_dof] += v[i]
                acc[c + 2 * n_dof] += a[i]
                c += 1
            c = 3 * n_dof
            for j in range(n_cp):
                y, yv, ya = coupled_outputs(j, w, v, a, xin, vin, ain, cp_master, cp_table,
                                            cp_c0, tab_off, tab_len, tab_x, tab_y, tab_z,
                                            tab_mode)
                acc[c + j] += y
                acc[c + n_cp + j] += yv
                acc[c + 2 * n_cp + j] += ya
            c += 3 * n_cp
            for e in range(n_el):
                acc[c + e] += F[e]
                acc[c + n_el + e] += state[e]
            c += 2 * n_el
            for j in range(n_in):
                acc[c + j] += xin[j]
                acc[c + n_in + j] += vin[j]
                acc[c + 2 * n_in + j] += -R[j]
            c += 3 * n_in
            acc[c] += e_kin
            acc[c + 1] += e_pot
            acc[c + 2] += w_in
            acc[c + 3] += w_diss
            acc[c + 4] += w_par
            count += 1
            if count == block:
                inv = 1.0 / block
                for ch in range(n_ch):
                    out[row, ch] = acc[ch] * inv
                    acc[ch] = 0.0
                count = 0
                row += 1
        # ---- step
        for i in range(n_dof):
            wn = 2.0 * w[i] - wm1[i] + dt2 * a[i]
            wm2[i] = wm1[i]
            wm1[i] = w[i]
            w[i] = wn
    return row
