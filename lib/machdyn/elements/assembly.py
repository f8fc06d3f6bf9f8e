"""Force assembly shared by the compiled kernel and the reference (solve_ivp) path.

:func:`assemble_forces` evaluates every element of a compiled model at one state and
returns the generalised forces on the dofs. It is compiled (``@njit(cache=True)``) for
the finite-difference kernel; the reference integrator calls its interpreted version
``assemble_forces.py_func``, so both integrators share the element physics but not the
integration. Coulomb friction is *not* applied here (only its capacity ``mu|N| + Fls``
is computed): how the stick phase is resolved belongs to each integrator.
"""
from __future__ import annotations

from numba import njit

from machdyn.elements import base as B
from machdyn.elements._tables import table_integral, table_lookup
from machdyn.elements.friction import coulomb_capacity, stribeck_slip_magnitude
from machdyn.elements.gap import gap_penetration, one_sided_penetration
from machdyn.elements.belt import belt_force
from machdyn.elements.hertz import (hertz_series_force, hertz_series_force_near,
                                    series_node_index)
from machdyn.elements.impact import impact_element_force
from machdyn.elements.nonlinear_spring import polynomial_spring
from machdyn.elements.springs import damper_power, spring_energy, spring_force
from machdyn.elements.squeeze import squeeze_gap_damping

__all__ = ["assemble_forces", "element_force", "friction_capacity", "clear_forces",
           "endpoint_state", "distribute_force", "distribute_coupled", "coupled_outputs",
           "coupling_term", "coupled_extra_terms"]


@njit(cache=True, _nrt=False, inline="always")
def endpoint_dof(idx, w, v, xin, vin, cp_master, cp_table, cp_c0,
                 tab_off, tab_len, tab_x, tab_y, tab_z, tab_mode):
    """Endpoint that is the free dof ``idx``: ``(w, v, 1, idx)``."""
    return w[idx], v[idx], 1.0, idx


@njit(cache=True, _nrt=False, inline="always")
def endpoint_ground(idx, w, v, xin, vin, cp_master, cp_table, cp_c0,
                    tab_off, tab_len, tab_x, tab_y, tab_z, tab_mode):
    """The ground: ``(0, 0, 0, -1)``."""
    return 0.0, 0.0, 0.0, -1


@njit(cache=True, _nrt=False, inline="always")
def endpoint_input(idx, w, v, xin, vin, cp_master, cp_table, cp_c0,
                   tab_off, tab_len, tab_x, tab_y, tab_z, tab_mode):
    """Prescribed input ``idx``: ``(x, v, 0, -1)`` (its reaction is accumulated apart)."""
    return xin[idx], vin[idx], 0.0, -1


@njit(cache=True, _nrt=False, inline="always")
def coupling_term(j, i, w, v, xin, vin, cp_master, cp_table, tab_off, tab_len, tab_x, tab_y,
                  tab_mode):
    """Term ``i`` of coupling ``j``: ``(x_i, x_i', T_i(x_i), T_i'(x_i), table, kind, index)``.

    The master of a term is a dof (``w, v``) or a prescribed input (``xin, vin``).
    """
    kind = cp_master[j, 1 + 2 * i]
    m = cp_master[j, 2 + 2 * i]
    t = cp_table[j, i]
    if kind == B.END_DOF:
        x = w[m]
        xv = v[m]
    else:
        x = xin[m]
        xv = vin[m]
    ratio, slope = table_lookup(t, x, tab_off, tab_len, tab_x, tab_y, tab_mode)
    return x, xv, ratio, slope, t, kind, m


@njit(cache=True, _nrt=False)
def coupled_extra_terms(idx, w, v, xin, vin, cp_master, cp_table, tab_off, tab_len, tab_x,
                        tab_y, tab_z, tab_mode):
    """``(sum_{i>=1} Z_i(x_i), sum_{i>=1} T_i x_i')`` of coupling ``idx`` (terms after the
    first; a called, not inlined, function: it keeps the inlined kernels small)."""
    pos = 0.0
    vel = 0.0
    for i in range(1, cp_master[idx, 0]):
        x, xv, r, _, t, kind, m = coupling_term(idx, i, w, v, xin, vin, cp_master, cp_table,
                                                tab_off, tab_len, tab_x, tab_y, tab_mode)
        pos += table_integral(t, x, tab_off, tab_len, tab_x, tab_y, tab_z, tab_mode)
        vel += r * xv
    return pos, vel


@njit(cache=True, _nrt=False, inline="always")
def endpoint_coupled(idx, w, v, xin, vin, cp_master, cp_table, cp_c0,
                     tab_off, tab_len, tab_x, tab_y, tab_z, tab_mode):
    """Coupled coordinate ``y = c0 + sum_i Z_i(x_i)``: ``(y, sum_i T_i x_i', T_0, dof)``.

    ``dof`` is the master of a single-term coupling over a dof (a force ``F`` on ``y`` then
    adds ``T_0 F`` to it, :func:`distribute_force`); ``-2`` for a coupling with several
    terms or an input master, whose force :func:`distribute_coupled` spreads over every
    master by virtual work.
    """
    n = cp_master[idx, 0]
    x, xv, ratio, _, t, kind, m = coupling_term(idx, 0, w, v, xin, vin, cp_master, cp_table,
                                                tab_off, tab_len, tab_x, tab_y, tab_mode)
    pos = cp_c0[idx] + table_integral(t, x, tab_off, tab_len, tab_x, tab_y, tab_z, tab_mode)
    vel = ratio * xv
    dof = m if (n == 1 and kind == B.END_DOF) else -2
    if n > 1:
        dp, dv = coupled_extra_terms(idx, w, v, xin, vin, cp_master, cp_table, tab_off,
                                     tab_len, tab_x, tab_y, tab_z, tab_mode)
        pos += dp
        vel += dv
    return pos, vel, ratio, dof


@njit(cache=True, _nrt=False, inline="always")
def coupled_outputs(j, w, v, a, xin, vin, ain, cp_master, cp_table, cp_c0,
                    tab_off, tab_len, tab_x, tab_y, tab_z, tab_mode):
    """``(y, y', y'')`` of coupling ``j``: ``y' = sum T_i x_i'``,
    ``y'' = sum (T_i x_i'' + T_i'(x_i) x_i'^2)`` (``ain``: input accelerations)."""
    y = cp_c0[j]
    yv = 0.0
    ya = 0.0
    for i in range(cp_master[j, 0]):
        x, xv, ratio, slope, t, kind, m = coupling_term(j, i, w, v, xin, vin, cp_master,
                                                        cp_table, tab_off, tab_len, tab_x,
                                                        tab_y, tab_mode)
        xa = a[m] if kind == B.END_DOF else ain[m]
        z = table_integral(t, x, tab_off, tab_len, tab_x, tab_y, tab_z, tab_mode)
        if i == 0:
            y = y + z
            yv = ratio * xv
            ya = ratio * xa + slope * xv * xv
        else:
            y += z
            yv += ratio * xv
            ya += ratio * xa + slope * xv * xv
    return y, yv, ya


@njit(cache=True, _nrt=False, inline="always")
def endpoint_state(kind, idx, w, v, xin, vin, cp_master, cp_table, cp_c0,
                   tab_off, tab_len, tab_x, tab_y, tab_z, tab_mode):
    """Position, velocity, force ratio and master dof of one endpoint.

    Dispatches on ``kind`` to :func:`endpoint_dof`, :func:`endpoint_ground`,
    :func:`endpoint_input`, :func:`endpoint_coupled` (:data:`ENDPOINT_FUNCTIONS`; a
    specialised kernel calls the one of a literal kind directly).

    Returns
    -------
    (float, float, float, int)
        ``(position, velocity, ratio, dof)``: a force F on this endpoint adds
        ``ratio * F`` to the generalised force of ``dof`` (``-1``: none, the reaction of
        an input is accumulated separately). For a coupled coordinate ``y = Y(x)``:
        ``ratio = T(x) = dY/dx`` and ``velocity = T(x) x'``.
    """
    if kind == B.END_DOF:
        return endpoint_dof(idx, w, v, xin, vin, cp_master, cp_table, cp_c0,
                            tab_off, tab_len, tab_x, tab_y, tab_z, tab_mode)
    if kind == B.END_GROUND:
        return endpoint_ground(idx, w, v, xin, vin, cp_master, cp_table, cp_c0,
                               tab_off, tab_len, tab_x, tab_y, tab_z, tab_mode)
    if kind == B.END_INPUT:
        return endpoint_input(idx, w, v, xin, vin, cp_master, cp_table, cp_c0,
                              tab_off, tab_len, tab_x, tab_y, tab_z, tab_mode)
    return endpoint_coupled(idx, w, v, xin, vin, cp_master, cp_table, cp_c0,
                            tab_off, tab_len, tab_x, tab_y, tab_z, tab_mode)


#: endpoint kind -> the function :func:`endpoint_state` dispatches to (used by the
#: kernel generator, :mod:`machdyn.integrators.specialise`)
ENDPOINT_FUNCTIONS = {B.END_DOF: "endpoint_dof", B.END_GROUND: "endpoint_ground",
                      B.END_INPUT: "endpoint_input", B.END_COUPLED: "endpoint_coupled"}


@njit(cache=True, _nrt=False)
def distribute_coupled(force, idx, w, xin, cp_master, cp_table, tab_off, tab_len, tab_x,
                       tab_y, tab_mode, Q, R):
    """A force ``F`` on the coupled coordinate ``idx`` by virtual work: ``T_i(x_i) F`` on
    every master (a dof's generalised force, or an input's reaction)."""
    for i in range(cp_master[idx, 0]):
        kind = cp_master[idx, 1 + 2 * i]
        m = cp_master[idx, 2 + 2 * i]
        x = w[m] if kind == B.END_DOF else xin[m]
        ratio, _ = table_lookup(cp_table[idx, i], x, tab_off, tab_len, tab_x, tab_y, tab_mode)
        if kind == B.END_DOF:
            Q[m] += ratio * force
        else:
            R[m] += ratio * force


@njit(cache=True, _nrt=False, inline="always")
def distribute_force(force, kind, idx, ratio, dof, w, xin, cp_master, cp_table, tab_off,
                     tab_len, tab_x, tab_y, tab_mode, Q, R):
    """Add a force acting on one endpoint to the dof forces Q or input reactions R.

    ``ratio, dof`` as returned by :func:`endpoint_state`; ``dof == -2`` (a coupling with
    several terms or an input master) spreads it with :func:`distribute_coupled`.
    """
    if dof >= 0:
        Q[dof] += ratio * force
    elif kind == B.END_INPUT:
        R[idx] += force
    elif dof == -2:
        distribute_coupled(force, idx, w, xin, cp_master, cp_table, tab_off, tab_len, tab_x,
                           tab_y, tab_mode, Q, R)


@njit(cache=True, _nrt=False, inline="always")
def element_force(e, typ, a_kind, b_kind, k_kind, hertz, squeeze, w, v, xin, vin, fext,
                  ea_idx, eb_idx, el_fp, el_ip, cp_master, cp_table, cp_c0,
                  tab_off, tab_len, tab_x, tab_y, tab_z, tab_mode, Q, R, F, state):
    """Evaluate one non-friction element and add its force to Q / R (the element physics).

    This is the one place where a spring-damper, a gap contact (linear, power-law Hertz —
    solved from the nearest node of its root-node table when it has one,
    :func:`machdyn.elements.hertz.hertz_series_force_near` — or tabulated Hertz, optional
    squeeze film), an impact contact (ADAMS IMPACT), a belt (two
    spans that can go slack), a nonlinear spring and an external force are evaluated. Its first
    arguments are the element's *structure*: ``typ`` (element type code), ``a_kind`` /
    ``b_kind`` (endpoint kinds), ``k_kind`` (kind of the coordinate of a k(s) table, -1:
    constant k), ``hertz`` (HERTZ_* law) and ``squeeze`` (1: squeeze film while open). The
    generic :func:`assemble_forces` reads them from the compiled arrays; a kernel
    specialised to a model's structure (:mod:`machdyn.integrators.specialise`) passes them
    as literals, so the compiler folds every branch that does not apply. Values
    (stiffness, clearance, table ids and nodes) are always read from the arrays.

    Parameters
    ----------
    e : int
        Element index.
    typ, a_kind, b_kind, k_kind, hertz, squeeze : int
        Structure of the element (see above).
    w, v, xin, vin, fext, ea_idx ... tab_mode, Q, R, F, state
        As in :func:`assemble_forces`.

    Returns
    -------
    (float, float, float, float)
        This element's external power [W], dissipated power [W], parametric power [W]
        and potential energy [J] (each a single term: adding them to running sums gives
        the sums of the element loop exactly).

    Notes
    -----
    A numba-compiled call takes at most 30 positional arguments (CPython 3.11 passes more
    as ``*args``, which numba's inliner refuses), hence the returned terms.
    """
    p_ext = 0.0
    p_diss = 0.0
    p_par = 0.0
    energy = 0.0
    pa, va, ra_, da = endpoint_state(a_kind, ea_idx[e], w, v, xin, vin, cp_master,
                                    cp_table, cp_c0, tab_off, tab_len, tab_x, tab_y,
                                    tab_z, tab_mode)
    pb, vb, rb_, db = endpoint_state(b_kind, eb_idx[e], w, v, xin, vin, cp_master,
                                    cp_table, cp_c0, tab_off, tab_len, tab_x, tab_y,
                                    tab_z, tab_mode)
    if typ == B.EXTERNAL_FORCE:
        f = fext[el_ip[e, B.IP_N_TABLE]]
        p_ext += f * vb
        F[e] = f
        distribute_force(f, b_kind, eb_idx[e], rb_, db, w, xin, cp_master, cp_table, tab_off,
                         tab_len, tab_x, tab_y, tab_mode, Q, R)
        return p_ext, p_diss, p_par, energy
    u = pb - pa
    du = vb - va
    k = el_fp[e, B.FP_K]
    dkdt = 0.0
    if k_kind >= 0:
        t = el_ip[e, B.IP_K_TABLE]
        s, sv, _, _ = endpoint_state(k_kind, el_ip[e, B.IP_K_COORD_IDX],
                                     w, v, xin, vin, cp_master, cp_table, cp_c0, tab_off,
                                     tab_len, tab_x, tab_y, tab_z, tab_mode)
        k, slope = table_lookup(t, s, tab_off, tab_len, tab_x, tab_y, tab_mode)
        dkdt = slope * sv
    q = el_fp[e, B.FP_Q]
    f = 0.0
    fa = 0.0       # force on a, if not -f (a belt's torques differ by the radii)
    two_radii = False
    if typ == B.BELT:
        ra = el_fp[e, B.FP_RA]
        rb = el_fp[e, B.FP_RB]
        c = q * k if q > 0.0 else el_fp[e, B.FP_C]
        net, en, pd, st = belt_force(rb * pb - ra * pa - el_fp[e, B.FP_U0], rb * vb - ra * va,
                                     el_fp[e, B.FP_PRELOAD], k, c)
        f = -rb * net
        fa = ra * net
        two_radii = True
        energy += en
        p_diss += pd
        state[e] = st
    elif typ == B.SPRING_DAMPER:
        u0 = el_fp[e, B.FP_U0]
        c = q * k if q > 0.0 else el_fp[e, B.FP_C]
        f = spring_force(u, k, u0) - c * du + el_fp[e, B.FP_PRELOAD]
        energy += spring_energy(u, k, u0) - el_fp[e, B.FP_PRELOAD] * u
        p_diss += damper_power(du, c)
        d = u - u0
        p_par += 0.5 * d * d * dkdt
    elif typ == B.IMPACT:
        side = el_fp[e, B.FP_SIDE]
        pen = side * u - el_fp[e, B.FP_GAP]
        if pen > 0.0:
            expo = el_fp[e, B.FP_EXPONENT]
            fn, en, pd = impact_element_force(pen, side * du, k, expo, el_fp[e, B.FP_C],
                                              el_fp[e, B.FP_DEPTH], q)
            f = -side * fn
            energy += en
            p_diss += pd
            p_par += pen ** (expo + 1.0) / (expo + 1.0) * dkdt
            state[e] = side
    elif typ == B.NONLINEAR_SPRING:
        d = u - el_fp[e, B.FP_U0]
        ft = el_ip[e, B.IP_FORCE_TABLE]
        if ft >= 0:
            fs, kt = table_lookup(ft, d, tab_off, tab_len, tab_x, tab_y, tab_mode)
            en = table_integral(ft, d, tab_off, tab_len, tab_x, tab_y, tab_z, tab_mode)
        else:
            fs, kt, en = polynomial_spring(d, k, el_fp[e, B.FP_K2], el_fp[e, B.FP_K3])
        if q > 0.0:
            c = q * kt if kt > 0.0 else 0.0
        else:
            c = el_fp[e, B.FP_C]
        f = -fs - c * du
        energy += en
        p_diss += damper_power(du, c)
    elif typ == B.GAP_CONTACT:
        side = el_fp[e, B.FP_SIDE]
        if side == 0.0:
            pen = gap_penetration(u, el_fp[e, B.FP_GAP])
        else:
            pen = one_sided_penetration(u, side, el_fp[e, B.FP_GAP])
        if pen != 0.0:
            sgn = 1.0 if pen > 0.0 else -1.0
            if hertz == B.HERTZ_POINT:
                ht = el_ip[e, B.IP_HERTZ_TABLE]
                j = -1
                if ht >= 0:   # nearest exact root of the element's root-node table
                    j = series_node_index(abs(pen), tab_x[tab_off[ht]], tab_len[ht])
                if j >= 0:
                    fm, kt, en = hertz_series_force_near(
                        abs(pen), el_fp[e, B.FP_HERTZ_K], k, el_fp[e, B.FP_HERTZ_N],
                        tab_y[tab_off[ht] + j], tab_z[tab_off[ht] + j])
                else:
                    fm, kt, en = hertz_series_force(abs(pen), el_fp[e, B.FP_HERTZ_K], k,
                                                    el_fp[e, B.FP_HERTZ_N])
            elif hertz == B.HERTZ_TABLE:
                ht = el_ip[e, B.IP_HERTZ_TABLE]
                fm, kt = table_lookup(ht, abs(pen), tab_off, tab_len, tab_x, tab_y, tab_mode)
                en = table_integral(ht, abs(pen), tab_off, tab_len, tab_x, tab_y, tab_z,
                                    tab_mode)
            else:
                fm = k * abs(pen)
                kt = k
                en = 0.5 * k * pen * pen
                p_par += 0.5 * pen * pen * dkdt
            c = q * kt if q > 0.0 else el_fp[e, B.FP_C]
            f = -sgn * fm - c * du
            energy += en
            if el_fp[e, B.FP_NO_PULL] > 0.0 and sgn * f > el_fp[e, B.FP_PULL_LIMIT]:
                # limited pull: a fast separation would make the damper pull harder than the
                # limit T (0: compressive only; > 0: an oil film that cavitates); the force is
                # clipped at the pull T and the power the contact gives up is dissipated
                # (-f du - d(en)/dt = -sgn (T + fm) du >= 0 here, since sgn du < 0)
                f = sgn * el_fp[e, B.FP_PULL_LIMIT]
                p_diss += -sgn * (el_fp[e, B.FP_PULL_LIMIT] + fm) * du
            else:
                p_diss += damper_power(du, c)
            state[e] = sgn
        elif squeeze == 1:
            if side == 0.0:
                c = squeeze_gap_damping(u, du, el_fp[e, B.FP_GAP], el_fp[e, B.FP_ETA],
                                        el_fp[e, B.FP_LEN], el_fp[e, B.FP_DIA],
                                        el_fp[e, B.FP_HMIN], el_fp[e, B.FP_FILM_SCALE],
                                        el_fp[e, B.FP_DAMP_SCALE])
            elif side * du > 0.0:   # one-sided: the film of the approached side only
                c = squeeze_gap_damping(side * u, side * du, 2.0 * el_fp[e, B.FP_GAP],
                                        el_fp[e, B.FP_ETA], el_fp[e, B.FP_LEN],
                                        el_fp[e, B.FP_DIA], el_fp[e, B.FP_HMIN],
                                        el_fp[e, B.FP_FILM_SCALE], el_fp[e, B.FP_DAMP_SCALE])
            else:                   # separating: cavitated
                c = 0.0
            f = -c * du
            p_diss += damper_power(du, c)
    F[e] = f
    if not two_radii:
        fa = -f
    distribute_force(f, b_kind, eb_idx[e], rb_, db, w, xin, cp_master, cp_table, tab_off,
                     tab_len, tab_x, tab_y, tab_mode, Q, R)
    distribute_force(fa, a_kind, ea_idx[e], ra_, da, w, xin, cp_master, cp_table, tab_off,
                     tab_len, tab_x, tab_y, tab_mode, Q, R)
    return p_ext, p_diss, p_par, energy


@njit(cache=True, _nrt=False, inline="always")
def friction_capacity(e, a_kind, n_kind, has_n_table, has_ratio_table, has_ref, w, v, xin,
                      vin, ea_idx, eb_idx, el_fp, el_ip, cp_master, cp_table, cp_c0,
                      tab_off, tab_len, tab_x, tab_y, tab_z, tab_mode, F, capacity):
    """Capacity ``mu |N| + Fls`` of the Coulomb friction element ``e`` into ``capacity[e]``.

    ``N = N0 + N(s) + ratio(s) |F_ref|``. Structure arguments (literals in a specialised
    kernel, read from the arrays by :func:`assemble_forces`): ``n_kind`` (kind of the
    coordinate s of the tables, -1 none), ``has_n_table``, ``has_ratio_table``, ``has_ref``
    (the normal force follows the force of another element). Called after every other
    element has set its force ``F``.

    ``capacity[e]`` is the static level (what a stuck member can hold): ``mu |N| + Fls``,
    times ``r`` with the Stribeck option. ``F[e]`` carries the sliding magnitude at the
    present relative velocity (:func:`machdyn.elements.friction.stribeck_slip_magnitude`;
    the kinetic level for plain Coulomb) to the integrator's friction step, which then
    overwrites ``F[e]`` with the force applied. ``a_kind`` (ground or input) is structure.
    """
    normal = el_fp[e, B.FP_N0]
    s = 0.0
    if has_n_table or has_ratio_table:
        s, _, _, _ = endpoint_state(n_kind, el_ip[e, B.IP_N_COORD_IDX],
                                    w, v, xin, vin, cp_master, cp_table, cp_c0, tab_off,
                                    tab_len, tab_x, tab_y, tab_z, tab_mode)
    if has_n_table:
        n_tab, _ = table_lookup(el_ip[e, B.IP_N_TABLE], s, tab_off, tab_len, tab_x, tab_y,
                                tab_mode)
        normal += n_tab
    if has_ref:
        ratio = 1.0
        if has_ratio_table:
            ratio, _ = table_lookup(el_ip[e, B.IP_RATIO_TABLE], s, tab_off, tab_len, tab_x,
                                    tab_y, tab_mode)
        normal += ratio * abs(F[el_ip[e, B.IP_REF_ELEMENT]])
    kinetic = coulomb_capacity(el_fp[e, B.FP_MU], normal, el_fp[e, B.FP_FLS])
    r = el_fp[e, B.FP_STATIC_RATIO]
    if r > 0.0:
        vr = v[eb_idx[e]]
        if a_kind == B.END_INPUT:
            vr -= vin[ea_idx[e]]
        F[e] = stribeck_slip_magnitude(kinetic, r, el_fp[e, B.FP_STRIBECK_V], el_fp[e, B.FP_C], vr)
        capacity[e] = r * kinetic
    else:
        F[e] = kinetic
        capacity[e] = kinetic


@njit(cache=True, _nrt=False, inline="always")
def clear_forces(Q, R, F, state, capacity):
    """Zero the outputs of an assembly (dof forces, input reactions, element force/state)."""
    for i in range(Q.shape[0]):
        Q[i] = 0.0
    for i in range(R.shape[0]):
        R[i] = 0.0
    for e in range(F.shape[0]):
        F[e] = 0.0
        state[e] = 0.0
        capacity[e] = 0.0


@njit(cache=True, _nrt=False, inline="always")
def assemble_forces(w, v, xin, vin, fext,
                    el_type, ea_kind, ea_idx, eb_kind, eb_idx, el_fp, el_ip,
                    cp_master, cp_table, cp_c0,
                    tab_off, tab_len, tab_x, tab_y, tab_z, tab_mode,
                    Q, R, F, state, capacity):
    """Evaluate all non-friction elements at one state (the generic, data-driven assembly).

    Every element is evaluated by :func:`element_force` (friction capacities by
    :func:`friction_capacity`) with its structure read from the arrays; a specialised
    kernel (:mod:`machdyn.integrators.specialise`) makes the same calls with the structure
    as literals.

    Parameters
    ----------
    w, v : numpy.ndarray
        Dof positions [m or rad] and velocities.
    xin, vin : numpy.ndarray
        Prescribed input positions and velocities at this time.
    fext : numpy.ndarray
        External force signals at this time [N or N m].
    el_type ... tab_mode : numpy.ndarray
        The compiled model arrays (:class:`machdyn.models.CompiledModel`).
    Q : numpy.ndarray
        Out: generalised force on each dof (friction excluded) [N].
    R : numpy.ndarray
        Out: sum of element forces acting on each input coordinate [N].
    F : numpy.ndarray
        Out: force of each element on its endpoint b [N] (0 for friction).
    state : numpy.ndarray
        Out: gap contacts +-1 when closed on the +/- side, 0 open; others 0.
    capacity : numpy.ndarray
        Out: friction capacity ``mu |N| + Fls`` of each friction element [N].

    Returns
    -------
    (float, float, float, float)
        ``(external power, dissipated power, parametric power, potential energy)``
        [W, W, W, J].
    """
    clear_forces(Q, R, F, state, capacity)
    p_ext = 0.0
    p_diss = 0.0
    p_par = 0.0
    energy = 0.0
    n_el = el_type.shape[0]
    for e in range(n_el):
        typ = el_type[e]
        if typ == B.COULOMB_FRICTION:
            continue
        k_kind = -1
        if el_ip[e, B.IP_K_TABLE] >= 0:
            k_kind = el_ip[e, B.IP_K_COORD_KIND]
        pe, pd, pp, en = element_force(
            e, typ, ea_kind[e], eb_kind[e], k_kind, el_ip[e, B.IP_HERTZ],
            el_ip[e, B.IP_SQUEEZE], w, v, xin, vin, fext, ea_idx, eb_idx, el_fp, el_ip,
            cp_master, cp_table, cp_c0, tab_off, tab_len, tab_x, tab_y, tab_z, tab_mode,
            Q, R, F, state)
        p_ext += pe
        p_diss += pd
        p_par += pp
        energy += en
    # friction capacities (after all forces, so a normal force may follow an element force)
    for e in range(n_el):
        if el_type[e] != B.COULOMB_FRICTION:
            continue
        nt = el_ip[e, B.IP_N_TABLE] >= 0
        rt = el_ip[e, B.IP_RATIO_TABLE] >= 0
        friction_capacity(e, ea_kind[e], el_ip[e, B.IP_N_COORD_KIND], nt, rt,
                          el_ip[e, B.IP_REF_ELEMENT] >= 0, w, v, xin, vin, ea_idx, eb_idx,
                          el_fp, el_ip,
                          cp_master, cp_table, cp_c0, tab_off, tab_len, tab_x, tab_y, tab_z,
                          tab_mode, F, capacity)
    return p_ext, p_diss, p_par, energy
