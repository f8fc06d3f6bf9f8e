"""The yardstick: a numba kernel of paper 1's reduced 3-dof model written by hand.

Dalpiaz & Maggiore 1992, Fig. 4(b), Eq. (3): cam input x0 -> gap ``cam_roller`` (power-law
Hertz contact in series with the rib, squeeze film while open) -> x1 -> spring ``lever`` ->
x2; coupled y2 = Y(x2) -> gap ``rod`` with k3(x2) -> y3; Coulomb friction on y3 with
N = tan(psi(x2)) |F_rod| + seal force. Same scheme as :mod:`machdyn.integrators.fd_kernel`
(backward-difference velocity, central-difference step, friction with stick) and the same
output channels, but the structure is fixed in the code: no element loop, no type
dispatch, the three tables over x2 looked up once per step each. It calls the scalar
physics functions of :mod:`machdyn.elements` (what a person writing the kernel by hand
would call), so it must agree with the library kernels to round-off
(``benchmarks/bench_integrators.py`` checks it and times both).

The values (stiffnesses, clearances, tables) come from the compiled model's arrays; only
the *structure* of ``params/models/dalpiaz1992_3dof.yaml`` is assumed (checked by
:func:`check_structure`).
"""
from __future__ import annotations

import numpy as np
from numba import njit

from machdyn.elements import base as B
from machdyn.elements._tables import table_integral, table_lookup
from machdyn.elements.friction import coulomb_capacity, coulomb_step_force
from machdyn.elements.gap import gap_penetration
from machdyn.elements.hertz import (hertz_series_force, hertz_series_force_tabulated,
                                    series_root_nodes)
from machdyn.elements.squeeze import squeeze_gap_damping

__all__ = ["handwritten_kernel", "check_structure", "run_handwritten", "hertz_nodes"]


def check_structure(cm):
    """Raise ValueError unless ``cm`` has the structure this kernel is written for."""
    ok = (list(cm.el_type) == [B.GAP_CONTACT, B.SPRING_DAMPER, B.GAP_CONTACT,
                               B.COULOMB_FRICTION]
          and list(cm.ea_kind) == [B.END_INPUT, B.END_DOF, B.END_COUPLED, B.END_GROUND]
          and list(cm.eb_kind) == [B.END_DOF] * 4 and list(cm.eb_idx) == [0, 1, 2, 2]
          and cm.cp_master.shape[0] == 1
          and list(cm.cp_master[0, :3]) == [1, B.END_DOF, 1]
          and cm.el_ip[0, B.IP_HERTZ] == B.HERTZ_POINT
          and cm.el_ip[0, B.IP_SQUEEZE] == 1 and cm.el_ip[2, B.IP_K_TABLE] >= 0
          and cm.el_ip[2, B.IP_K_COORD_KIND] == B.END_DOF and cm.el_ip[3, B.IP_REF_ELEMENT] == 2
          and cm.el_ip[3, B.IP_RATIO_TABLE] >= 0 and cm.el_ip[3, B.IP_N_TABLE] < 0)
    if not ok:
        raise ValueError("not the structure of params/models/dalpiaz1992_3dof.yaml")


# not cache=True: numba would not notice an edit of the element functions it inlines (a
# stale yardstick); it compiles in ~2 s
@njit(_nrt=False)
def handwritten_kernel(dt, n_samples, block, mass, w_init, v_init, in_x, in_v, fp, t_tab,
                       k_tab, r_tab, c0, tab_off, tab_len, tab_x, tab_y, tab_z, tab_mode,
                       out, acc, hertz_nodes_d, hertz_nodes_h, hertz_nodes_s):
    """Integrate paper 1's 3-dof model (fixed structure); channels as ``fd_kernel``.

    Parameters
    ----------
    dt : float
        Step [s].
    n_samples, block : int
        Steps, and steps per output row (block mean).
    mass, w_init, v_init : numpy.ndarray
        ``(3,)`` masses [kg], initial positions [m] and velocities [m/s] of x1, x2, y3.
    in_x, in_v : numpy.ndarray
        ``(1, n_samples + 1)`` cam input x0 [m], x0' [m/s].
    fp : numpy.ndarray
        The model's ``el_fp`` (rows: cam_roller, lever, rod, guide_friction).
    t_tab, k_tab, r_tab : int
        Table ids of T(x2), k3(x2), tan psi(x2).
    c0 : float
        Offset of y2 = c0 + Z(x2).
    tab_off ... tab_mode : numpy.ndarray
        Flattened tables.
    out : numpy.ndarray
        ``(n_samples // block, 28)`` output rows (the channels of ``fd_kernel``).
    acc : numpy.ndarray
        ``(28,)`` scratch (zeros).
    hertz_nodes_d, hertz_nodes_h, hertz_nodes_s : numpy.ndarray
        Empty: the cam-roller Hertz solve from scratch (:func:`hertz_series_force`, what
        the library kernels do); else a :func:`series_root_nodes` table of the contact and
        the power-free solve from its nearest node
        (:func:`hertz_series_force_tabulated`, round-off equal; not yet in the library
        kernels).

    Returns
    -------
    int
        Rows written.
    """
    m1 = mass[0]
    m2 = mass[1]
    m3 = mass[2]
    g1 = fp[0, B.FP_GAP]
    k1 = fp[0, B.FP_K]
    q1 = fp[0, B.FP_Q]
    hk = fp[0, B.FP_HERTZ_K]
    hn = fp[0, B.FP_HERTZ_N]
    tabulated = hertz_nodes_d.size > 0
    eta = fp[0, B.FP_ETA]
    blen = fp[0, B.FP_LEN]
    dia = fp[0, B.FP_DIA]
    hmin = fp[0, B.FP_HMIN]
    fscale = fp[0, B.FP_FILM_SCALE]
    dscale = fp[0, B.FP_DAMP_SCALE]
    k2 = fp[1, B.FP_K]
    q2 = fp[1, B.FP_Q]
    g3 = fp[2, B.FP_GAP]
    q3 = fp[2, B.FP_Q]
    mu = fp[3, B.FP_MU]
    fls = fp[3, B.FP_FLS]
    n_out = out.shape[0]
    n_ch = out.shape[1]
    inv2dt = 1.0 / (2.0 * dt)
    dt2 = dt * dt
    x1 = w_init[0]
    x2 = w_init[1]
    y3 = w_init[2]
    # ---- initial acceleration (friction stuck if within capacity) and start-up history
    v1 = v_init[0]
    v2 = v_init[1]
    v3 = v_init[2]
    a1 = 0.0
    a2 = 0.0
    a3 = 0.0
    x1m1 = x1m2 = x2m1 = x2m2 = y3m1 = y3m2 = 0.0
    row = 0
    count = 0
    w_in = 0.0
    w_diss = 0.0
    w_par = 0.0
    p_in_prev = 0.0
    p_d_prev = 0.0
    p_par_prev = 0.0
    for k in range(-1, n_samples):
        kk = 0 if k < 0 else k
        if k >= 0:
            v1 = (3.0 * x1 - 4.0 * x1m1 + x1m2) * inv2dt
            v2 = (3.0 * x2 - 4.0 * x2m1 + x2m2) * inv2dt
            v3 = (3.0 * y3 - 4.0 * y3m1 + y3m2) * inv2dt
        x0 = in_x[0, kk]
        v0 = in_v[0, kk]
        # tables over x2: T (coupling), k3, tan psi
        ratio, tslope = table_lookup(t_tab, x2, tab_off, tab_len, tab_x, tab_y, tab_mode)
        y2 = c0 + table_integral(t_tab, x2, tab_off, tab_len, tab_x, tab_y, tab_z, tab_mode)
        v2y = ratio * v2
        k3, k3slope = table_lookup(k_tab, x2, tab_off, tab_len, tab_x, tab_y, tab_mode)
        tanpsi, _ = table_lookup(r_tab, x2, tab_off, tab_len, tab_x, tab_y, tab_mode)
        p_d = 0.0
        p_par = 0.0
        e_pot = 0.0
        # cam_roller: gap x0 -> x1, Hertz in series with the rib, squeeze film while open
        u = x1 - x0
        du = v1 - v0
        pen = gap_penetration(u, g1)
        f1 = 0.0
        s1 = 0.0
        if pen != 0.0:
            s1 = 1.0 if pen > 0.0 else -1.0
            if tabulated:
                fm, kt, en = hertz_series_force_tabulated(abs(pen), hk, k1, hn, hertz_nodes_d,
                                                          hertz_nodes_h, hertz_nodes_s)
            else:
                fm, kt, en = hertz_series_force(abs(pen), hk, k1, hn)
            c = q1 * kt
            f1 = -s1 * fm - c * du
            e_pot += en
            p_d += c * du * du
        else:
            c = squeeze_gap_damping(u, du, g1, eta, blen, dia, hmin, fscale, dscale)
            f1 = -c * du
            p_d += c * du * du
        # lever: spring-damper x1 -> x2
        u = x2 - x1
        du = v2 - v1
        c = q2 * k2
        f2 = -k2 * u - c * du
        e_pot += 0.5 * k2 * u * u
        p_d += c * du * du
        # rod: gap y2 -> y3, k3(x2)
        u = y3 - y2
        du = v3 - v2y
        pen = gap_penetration(u, g3)
        f3 = 0.0
        s3 = 0.0
        if pen != 0.0:
            s3 = 1.0 if pen > 0.0 else -1.0
            c = q3 * k3
            fm = k3 * abs(pen)
            f3 = -s3 * fm - c * du
            e_pot += 0.5 * k3 * pen * pen
            p_d += c * du * du
            p_par += 0.5 * pen * pen * (k3slope * v2)
        q_1 = f1 - f2
        q_2 = f2 - ratio * f3
        q_3 = f3
        reaction = f1  # the drive's force on x0 (minus the element forces on it)
        cap = coulomb_capacity(mu, tanpsi * abs(f3), fls)
        if k < 0:   # initial acceleration: stuck if within capacity
            if v3 != 0.0:
                q_3 -= cap if v3 > 0.0 else -cap
            elif abs(q_3) <= cap:
                q_3 = 0.0
            else:
                q_3 -= cap if q_3 > 0.0 else -cap
            a1 = q_1 / m1
            a2 = q_2 / m2
            a3 = q_3 / m3
            x1m1 = x1 - v1 * dt + 0.5 * a1 * dt2
            x1m2 = x1 - 2.0 * v1 * dt + 2.0 * a1 * dt2
            x2m1 = x2 - v2 * dt + 0.5 * a2 * dt2
            x2m2 = x2 - 2.0 * v2 * dt + 2.0 * a2 * dt2
            y3m1 = y3 - v3 * dt + 0.5 * a3 * dt2
            y3m2 = y3 - 2.0 * v3 * dt + 2.0 * a3 * dt2
            continue
        # guide friction with stick on y3
        w_free = 2.0 * y3 - y3m1 + dt2 * q_3 / m3
        v_free = (3.0 * w_free - 4.0 * y3 + y3m1) * inv2dt
        ff, stick = coulomb_step_force(v_free, 1.5 * dt / m3, cap)
        q_3 += ff
        p_d -= ff * v3
        p_in = reaction * v0
        a1 = q_1 / m1
        a2 = q_2 / m2
        a3 = q_3 / m3
        e_kin = 0.5 * m1 * v1 * v1 + 0.5 * m2 * v2 * v2 + 0.5 * m3 * v3 * v3
        if k > 0:
            w_in += 0.5 * (p_in + p_in_prev) * dt
            w_diss += 0.5 * (p_d + p_d_prev) * dt
            w_par += 0.5 * (p_par + p_par_prev) * dt
        p_in_prev = p_in
        p_d_prev = p_d
        p_par_prev = p_par
        if row < n_out:
            acc[0] += x1
            acc[1] += x2
            acc[2] += y3
            acc[3] += v1
            acc[4] += v2
            acc[5] += v3
            acc[6] += a1
            acc[7] += a2
            acc[8] += a3
            acc[9] += y2
            acc[10] += v2y
            acc[11] += ratio * a2 + tslope * v2 * v2
            acc[12] += f1
            acc[13] += f2
            acc[14] += f3
            acc[15] += ff
            acc[16] += s1
            acc[18] += s3
            acc[19] += stick
            acc[20] += x0
            acc[21] += v0
            acc[22] += reaction
            acc[23] += e_kin
            acc[24] += e_pot
            acc[25] += w_in
            acc[26] += w_diss
            acc[27] += w_par
            count += 1
            if count == block:
                inv = 1.0 / block
                for ch in range(n_ch):
                    out[row, ch] = acc[ch] * inv
                    acc[ch] = 0.0
                count = 0
                row += 1
        x1n = 2.0 * x1 - x1m1 + dt2 * a1
        x1m2 = x1m1
        x1m1 = x1
        x1 = x1n
        x2n = 2.0 * x2 - x2m1 + dt2 * a2
        x2m2 = x2m1
        x2m1 = x2
        x2 = x2n
        y3n = 2.0 * y3 - y3m1 + dt2 * a3
        y3m2 = y3m1
        y3m1 = y3
        y3 = y3n
    return row


def hertz_nodes(cm):
    """The :func:`series_root_nodes` table of ``cm``'s cam-roller contact: the one the
    library kernels use (``el_ip[0, IP_HERTZ_TABLE]``), or built here if it has none."""
    fp = cm.el_fp
    ht = int(cm.el_ip[0, B.IP_HERTZ_TABLE])
    if ht < 0:
        return series_root_nodes(fp[0, B.FP_HERTZ_K], fp[0, B.FP_K], fp[0, B.FP_HERTZ_N],
                                 d_min_m=1e-12, d_max_m=1e-3)
    off, ln, tx, ty, tz, _ = cm.tables
    sl = slice(int(off[ht]), int(off[ht] + ln[ht]))
    return (np.ascontiguousarray(tx[sl]), np.ascontiguousarray(ty[sl]),
            np.ascontiguousarray(tz[sl]))


def run_handwritten(cm, dt, n_samples, block, in_x, in_v, out, w0=None, v0=None,
                    hertz_nodes=None):
    """Call :func:`handwritten_kernel` with the arrays of the compiled model ``cm``
    (``hertz_nodes``: a table of :func:`hertz_nodes`, the cam-roller Hertz solve from it)."""
    check_structure(cm)
    nodes = (np.zeros(0),) * 3 if hertz_nodes is None else hertz_nodes
    return handwritten_kernel(dt, n_samples, block, cm.mass,
                              cm.w_init if w0 is None else w0, cm.v_init if v0 is None else v0,
                              in_x, in_v, cm.el_fp, int(cm.cp_table[0, 0]),
                              int(cm.el_ip[2, B.IP_K_TABLE]), int(cm.el_ip[3, B.IP_RATIO_TABLE]),
                              float(cm.cp_c0[0]), *cm.tables, out, np.zeros(out.shape[1]),
                              *nodes)
