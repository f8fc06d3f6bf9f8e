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

__all__ = ["fd_kernel", "channel_count", "work_buffer", "WORK_ROWS"]

WORK_ROWS = 15  #: rows of the kernel's scratch buffer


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
              tab_off, tab_len, tab_x, tab_y, tab_z, tab_mode, out, work):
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
