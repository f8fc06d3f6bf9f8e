"""Linearised modal analysis: natural frequencies and modes from eig(K, M), gaps closed.

At a position of the mechanism every element is replaced by its tangent stiffness and
damping: gaps are closed (contact stiffness k at the position), a Hertz contact is either
rigid (``hertz_force=None``: the rib stiffness alone, which is the paper's k1' "neglecting
the Hertzian stiffness", Table 1) or linearised at a contact force, friction is dropped,
a coupled coordinate ``y = Y(x)`` contributes through ``T(x) = dY/dx`` (the geometric
term ``T'(x) F`` of a preloaded element is neglected, as in the paper's simplified system,
Sec. 3.1).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy import linalg

from machdyn.elements import base as B
from machdyn.elements._tables import table_lookup
from machdyn.elements.hertz import hertz_series_force
from machdyn.elements.squeeze import squeeze_film_damping

__all__ = ["linearised_matrices", "modal_analysis", "natural_frequencies_over_stroke",
           "ModalResult"]


@dataclass(frozen=True)
class ModalResult:
    """Undamped modes of the linearised model.

    Attributes
    ----------
    frequencies_hz : numpy.ndarray
        Natural frequencies [Hz], ascending.
    modes : numpy.ndarray
        Mass-normalised mode shapes, one column per mode (rows: dofs).
    dof_ids : tuple of str
    """

    frequencies_hz: np.ndarray
    modes: np.ndarray
    dof_ids: tuple


def _compiled(model_or_compiled):
    return model_or_compiled.compile() if hasattr(model_or_compiled, "compile") \
        else model_or_compiled


def _lookup(cm, t, x):
    off, ln, tx, ty, tz, tm = cm.tables
    return table_lookup.py_func(int(t), float(x), off, ln, tx, ty, tm)


def _coord_value(cm, kind, idx, w, xin):
    if kind == B.END_DOF:
        return w[idx]
    if kind == B.END_INPUT:
        return xin[idx]
    if kind == B.END_GROUND:
        return 0.0
    from machdyn.elements.assembly import endpoint_coupled
    zeros = np.zeros(max(w.size, np.size(xin), 1))
    return endpoint_coupled.py_func(int(idx), w, zeros, xin, zeros, cm.cp_master, cm.cp_table,
                                    cm.cp_c0, *cm.tables)[0]


def _jacobian(cm, kind, idx, w, xin=None):
    """d(coordinate)/d(dofs): 1 for a dof, ``T_i(x_i)`` on each dof master of a coupling
    (input masters are prescribed: no column)."""
    n = cm.mass.size
    j = np.zeros(n)
    if kind == B.END_DOF:
        j[idx] = 1.0
    elif kind == B.END_COUPLED:
        for i in range(int(cm.cp_master[idx, B.CP_N_TERMS])):
            if cm.cp_master[idx, B.cp_kind_col(i)] != B.END_DOF:
                continue
            m = cm.cp_master[idx, B.cp_idx_col(i)]
            j[m] += _lookup(cm, cm.cp_table[idx, i], w[m])[0]
    return j


def _new_element_tangent(cm, e, typ, fp, ip, k, deflection=None):
    """``(k_t, c, factor_b, factor_a)`` of an impact, belt or nonlinear spring element:
    tangent stiffness and damping on the coordinate ``factor_b w_b - factor_a w_a``.

    Impact (contact closed): ``e k delta_s^(e-1)`` at the stated penetration ``delta_s``
    (``FP_STAB``, :func:`machdyn.models.model.impact_stability_penetration`), damping
    ``c_max`` or ``q k_t``. Belt (both spans taut): ``2 k`` on ``r_b theta_b - r_a theta_a``,
    damping ``2 c``. Nonlinear spring: ``k1 + 2 k2 d + 3 k3 d^2`` at the element's
    deflection ``d = u - u0`` at the linearisation point (``deflection``: the static or
    present state, so a pre-loaded hardening spring has its stiffened tangent), or, when
    ``deflection`` is None (the stability rule), at ``stability_deflection`` d_s (default
    0); a tabulated spring: the table's steepest segment.
    """
    q = fp[B.FP_Q]
    if typ == B.IMPACT:
        expo = fp[B.FP_EXPONENT]
        kt = k if expo == 1.0 else expo * k * fp[B.FP_STAB] ** (expo - 1.0)
        return kt, (q * kt if q > 0 else fp[B.FP_C]), 1.0, 1.0
    if typ == B.BELT:
        c = q * k if q > 0 else fp[B.FP_C]
        return 2.0 * k, 2.0 * c, fp[B.FP_RB], fp[B.FP_RA]
    if ip[B.IP_FORCE_TABLE] >= 0:
        off, ln, tx, ty, tz, tm = cm.tables
        t = ip[B.IP_FORCE_TABLE]
        kt = float(np.max(np.abs(np.diff(ty[off[t]:off[t] + ln[t]])
                                 / np.diff(tx[off[t]:off[t] + ln[t]]))))
    else:
        ds = fp[B.FP_STAB] if deflection is None else float(deflection)
        kt = abs(k + 2.0 * fp[B.FP_K2] * ds + 3.0 * fp[B.FP_K3] * ds * ds)
    return kt, (q * kt if q > 0 else fp[B.FP_C]), 1.0, 1.0


def linearised_matrices(model, positions=None, input_positions=None, *, hertz_force=None,
                        damping="contact"):
    """Mass, tangent stiffness and damping matrices at one position (gaps closed).

    Parameters
    ----------
    model : Model or CompiledModel
    positions : array_like or dict, optional
        Dof positions (array in dof order, or ``{dof_id: value}``); default the initial ones.
    input_positions : array_like, optional
        Input coordinate values (for tables over an input).
    hertz_force : float, optional
        Contact force [N] at which a Hertz point contact is linearised; ``None`` = rigid
        Hertz (rib stiffness only: an upper bound of the series stiffness).
    damping : {"contact", "max"}
        ``"contact"``: damper of a closed gap (c = q k or c); ``"max"``: the larger of that
        and the squeeze-film damping at the minimum film thickness (for the stability rule).

    Returns
    -------
    (numpy.ndarray, numpy.ndarray, numpy.ndarray)
        ``M, K, C`` [kg, N/m, N s/m] in dof order.
    """
    cm = _compiled(model)
    n = cm.mass.size
    w = cm.w_init.copy()
    if isinstance(positions, dict):
        ids = [d.id for d in cm.model.dofs]
        for key, val in positions.items():
            w[ids.index(key)] = float(val)
    elif positions is not None:
        w = np.asarray(positions, float).copy()
    xin = np.zeros(max(len(cm.model.inputs), 1)) if input_positions is None \
        else np.asarray(input_positions, float)
    K = np.zeros((n, n))
    C = np.zeros((n, n))
    for e in range(cm.el_type.size):
        typ = cm.el_type[e]
        if typ not in (B.SPRING_DAMPER, B.GAP_CONTACT, B.IMPACT, B.BELT, B.NONLINEAR_SPRING):
            continue
        fp, ip = cm.el_fp[e], cm.el_ip[e]
        k = fp[B.FP_K]
        if ip[B.IP_K_TABLE] >= 0:
            s = _coord_value(cm, ip[B.IP_K_COORD_KIND], ip[B.IP_K_COORD_IDX], w, xin)
            k = _lookup(cm, ip[B.IP_K_TABLE], s)[0]
        if typ in (B.IMPACT, B.BELT, B.NONLINEAR_SPRING):
            defl = None
            if typ == B.NONLINEAR_SPRING and damping == "contact":
                defl = (_coord_value(cm, cm.eb_kind[e], cm.eb_idx[e], w, xin)
                        - _coord_value(cm, cm.ea_kind[e], cm.ea_idx[e], w, xin)
                        - fp[B.FP_U0])
            k, c, jb, ja = _new_element_tangent(cm, e, typ, fp, ip, k, defl)
            d = jb * _jacobian(cm, cm.eb_kind[e], cm.eb_idx[e], w) - \
                ja * _jacobian(cm, cm.ea_kind[e], cm.ea_idx[e], w)
            K += k * np.outer(d, d)
            C += c * np.outer(d, d)
            continue
        if typ == B.GAP_CONTACT and ip[B.IP_HERTZ] == B.HERTZ_POINT and hertz_force is not None:
            # tangent of the series law at the deflection that carries hertz_force
            n_exp = fp[B.FP_HERTZ_N]
            dh = (hertz_force / fp[B.FP_HERTZ_K]) ** (1.0 / n_exp)
            k = hertz_series_force.py_func(dh + hertz_force / k, fp[B.FP_HERTZ_K], k, n_exp)[1]
        elif typ == B.GAP_CONTACT and ip[B.IP_HERTZ] == B.HERTZ_TABLE:
            off, ln, tx, ty, tz, tm = cm.tables
            t = ip[B.IP_HERTZ_TABLE]
            seg = np.diff(ty[off[t]:off[t] + ln[t]]) / np.diff(tx[off[t]:off[t] + ln[t]])
            k = float(seg.max()) if hertz_force is None else float(
                np.interp(hertz_force, ty[off[t] + 1:off[t] + ln[t]], seg))
        c = fp[B.FP_Q] * k if fp[B.FP_Q] > 0 else fp[B.FP_C]
        if damping == "max" and typ == B.GAP_CONTACT and ip[B.IP_SQUEEZE] == 1:
            c_sq = fp[B.FP_DAMP_SCALE] * squeeze_film_damping.py_func(
                0.0, fp[B.FP_ETA], fp[B.FP_LEN], fp[B.FP_DIA], fp[B.FP_HMIN])
            c = max(c, c_sq)
        d = _jacobian(cm, cm.eb_kind[e], cm.eb_idx[e], w) - \
            _jacobian(cm, cm.ea_kind[e], cm.ea_idx[e], w)
        K += k * np.outer(d, d)
        C += c * np.outer(d, d)
    return np.diag(cm.mass), K, C


def modal_analysis(model, at=None, *, input_positions=None, hertz_force=None) -> ModalResult:
    """Natural frequencies and modes of the linearised model at one position.

    Parameters
    ----------
    model : Model or CompiledModel
    at : dict or array_like, optional
        Dof positions ``{dof_id: value}`` [m or rad]; default the initial positions.
    input_positions : array_like, optional
        Input coordinates (only matter for tables over an input).
    hertz_force : float, optional
        See :func:`linearised_matrices`.

    Returns
    -------
    ModalResult
        From the generalised symmetric eigenproblem ``K phi = omega^2 M phi``.
    """
    cm = _compiled(model)
    M, K, _ = linearised_matrices(cm, at, input_positions, hertz_force=hertz_force)
    lam, phi = linalg.eigh(K, M)
    lam = np.clip(lam, 0.0, None)
    return ModalResult(np.sqrt(lam) / (2 * np.pi), phi, tuple(d.id for d in cm.model.dofs))


def natural_frequencies_over_stroke(model, coordinate=None, n=51, *, values=None,
                                    hertz_force=None):
    """Linearised natural frequencies as a coordinate sweeps its stroke.

    Parameters
    ----------
    model : Model or CompiledModel
    coordinate : str, optional
        The dof that carries the position dependence (default: the first dof any table
        is tabulated over, e.g. paper 1's ``x2``).
    n : int
        Number of positions (evenly over the table range of that dof).
    values : array_like, optional
        Explicit positions instead.
    hertz_force : float, optional
        See :func:`linearised_matrices`.

    Returns
    -------
    (numpy.ndarray, numpy.ndarray)
        Positions ``(n,)`` and frequencies [Hz] ``(n, n_dof)`` (ascending per row).
    """
    cm = _compiled(model)
    ids = [d.id for d in cm.model.dofs]
    dof_coords = [(idx, lo, hi) for kind, idx, lo, hi in cm.table_coords if kind == B.END_DOF]
    if coordinate is None:
        if not dof_coords:
            raise ValueError("no table over a dof: give coordinate= and values=")
        idx = dof_coords[0][0]
    else:
        idx = ids.index(coordinate)
    if values is None:
        ranges = [(lo, hi) for i, lo, hi in dof_coords if i == idx]
        lo = min(r[0] for r in ranges)
        hi = max(r[1] for r in ranges)
        values = np.linspace(lo, hi, n)
    values = np.asarray(values, float)
    freqs = np.empty((values.size, cm.mass.size))
    for i, x in enumerate(values):
        w = cm.w_init.copy()
        w[idx] = x
        freqs[i] = modal_analysis(cm, w, hertz_force=hertz_force).frequencies_hz
    return values, freqs
