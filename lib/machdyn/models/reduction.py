"""Reduction of the lower-lever quantities to the upper lever extremity, Eq. (2),
Dalpiaz & Maggiore 1992.

The lever pivots between its two arms: the rollers (cam side) sit on the lower arm of
radius R1, the connecting rod on the upper arm of radius R2; ``i = R2/R1``. A coordinate
``z`` on the lower arc corresponds, for a rigid lever, to ``x = z i`` on the upper arc
(same rotation). Equating energies with ``x = z i``:

* potential ``1/2 k' z^2 = 1/2 k x^2``  ->  ``k = k'/i^2``;
* kinetic ``1/2 m' zdot^2 = 1/2 m xdot^2``  ->  ``m = m'/i^2``;
* dissipation ``1/2 c' zdot^2 = 1/2 c xdot^2``  ->  ``c = c'/i^2``;
* a backlash is a length: ``g = g' i``.

The three compliances between the lower and upper extremity (lower arm + roller pins
k2', lever pin k2'', upper arm + lever-rod pin k2''') are in series. With a force F at the
upper extremity and the lower extremity held, moment balance gives ``F i`` at the lower
extremity and ``F (1 + i)`` on the pin; the pin deflection ``F (1 + i)/k2''`` rotates the
lever about the lower extremity and moves the upper one ``(1 + i)`` times as much; the
lower-arm deflection ``F i / k2'`` appears at the top multiplied by ``i``. Hence
``1/k2 = i^2/k2' + (1 + i)^2/k2'' + 1/k2'''`` -- the OCR'd Eq. (2) is physically right as
printed (``x1 = z1 i``, not ``z1 / i``; the pin term ``(1 + i)^2``).
"""
from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from machdyn.errors import MachdynInputError

__all__ = ["reduce_lower_coordinate", "reduce_lower_stiffness", "reduce_lower_mass",
           "reduce_lower_damping", "lever_series_stiffness", "lever_series_damping",
           "reduce_dalpiaz1992"]


def _ratio(i):
    i = float(i)
    if not np.isfinite(i) or i <= 0:
        raise MachdynInputError(f"lever ratio i = R2/R1 must be > 0, got {i}", field="i",
                                fix="give i = R2/R1 (Table 1: 0.85)")
    return i


def _positive(value, name):
    v = np.asarray(value, float)
    if not np.all(np.isfinite(v)) or np.any(v <= 0):
        raise MachdynInputError(f"{name} must be finite and > 0, got {value}", field=name,
                                fix="give a positive value in SI")
    return v


def reduce_lower_coordinate(z_m, i):
    """Lower-arc length (coordinate or backlash) reduced to the upper arc, ``x = z i``.

    Eq. (2), Dalpiaz & Maggiore 1992: ``x1 = z1 i``, ``x0 = z0 i``, ``g1 = g1' i``.

    Parameters
    ----------
    z_m : float or array_like
        Displacement or backlash on the arc of radius R1 [m].
    i : float
        Lever ratio R2/R1 (dimensionless, > 0).

    Returns
    -------
    float or numpy.ndarray
        The same length on the arc of radius R2 [m].
    """
    return np.asarray(z_m, float) * _ratio(i) if np.ndim(z_m) else float(z_m) * _ratio(i)


def reduce_lower_stiffness(k_p_n_m, i):
    """Lower-arc stiffness reduced to the upper arc, ``k = k'/i^2`` [N/m].

    Eq. (2), Dalpiaz & Maggiore 1992: ``k1 = k1'/i^2`` (equal potential energy with
    ``x = z i``).

    Parameters
    ----------
    k_p_n_m : float
        Stiffness on the arc of radius R1 [N/m] (> 0).
    i : float
        Lever ratio R2/R1.
    """
    return float(_positive(k_p_n_m, "k")) / _ratio(i) ** 2


def reduce_lower_mass(m_p_kg, i):
    """Lower-arc mass reduced to the upper arc, ``m = m'/i^2`` [kg].

    Eq. (2), Dalpiaz & Maggiore 1992: ``m1 = m1'/i^2`` (equal kinetic energy).

    Parameters
    ----------
    m_p_kg : float
        Mass moving with the lower extremity [kg] (> 0).
    i : float
        Lever ratio R2/R1.
    """
    return float(_positive(m_p_kg, "m")) / _ratio(i) ** 2


def reduce_lower_damping(c_p_n_s_m, i):
    """Lower-arc damping coefficient reduced to the upper arc, ``c = c'/i^2`` [N s/m].

    Eq. (2), Dalpiaz & Maggiore 1992: ``c1 = c1'/i^2`` (equal dissipated power); also
    used for the squeeze-film coefficient of Eq. (1) when the backlash is traversed.

    Parameters
    ----------
    c_p_n_s_m : float or array_like
        Damping on the arc of radius R1 [N s/m] (>= 0).
    i : float
        Lever ratio R2/R1.
    """
    c = np.asarray(c_p_n_s_m, float)
    if not np.all(np.isfinite(c)) or np.any(c < 0):
        raise MachdynInputError(f"damping must be finite and >= 0, got {c_p_n_s_m}",
                                field="c", fix="give a non-negative value in N*s/m")
    out = c / _ratio(i) ** 2
    return float(out) if out.ndim == 0 else out


def _series(lower, pin, upper, i):
    i = _ratio(i)
    return 1.0 / (i * i / lower + (1.0 + i) ** 2 / pin + 1.0 / upper)


def lever_series_stiffness(k2p_n_m, k2pp_n_m, k2ppp_n_m, i):
    """Reduced lever stiffness between x1 and x2 [N/m].

    Eq. (2), Dalpiaz & Maggiore 1992:
    ``1/k2 = i^2/k2' + (1 + i)^2/k2'' + 1/k2'''``.

    Parameters
    ----------
    k2p_n_m : float
        k2', lower part of the lever and roller pins, on the lower arc [N/m].
    k2pp_n_m : float
        k2'', bending stiffness of the lever (pivot) pin [N/m].
    k2ppp_n_m : float
        k2''', upper part of the lever and lever-rod pin, on the upper arc [N/m].
    i : float
        Lever ratio R2/R1.

    Returns
    -------
    float
        k2 [N/m].
    """
    return float(_series(_positive(k2p_n_m, "k2p"), _positive(k2pp_n_m, "k2pp"),
                         _positive(k2ppp_n_m, "k2ppp"), i))


def lever_series_damping(c2p, c2pp, c2ppp, i):
    """Reduced lever damping between x1 and x2 [N s/m].

    Eq. (2), Dalpiaz & Maggiore 1992: ``1/c2 = i^2/c2' + (1 + i)^2/c2'' + 1/c2'''``
    (the same series rule as the stiffness; with ``c = q k`` for every element it gives
    exactly ``c2 = q k2``).

    Parameters
    ----------
    c2p, c2pp, c2ppp : float
        Damping coefficients of the three elements [N s/m] (> 0).
    i : float
        Lever ratio R2/R1.
    """
    return float(_series(_positive(c2p, "c2p"), _positive(c2pp, "c2pp"),
                         _positive(c2ppp, "c2ppp"), i))


def reduce_dalpiaz1992(*tables: Mapping) -> dict:
    """All reduced quantities of the Dalpiaz & Maggiore 1992 model from Table 1 values.

    Usable as a model file's ``derive: machdyn.models.reduction:reduce_dalpiaz1992``
    (called with every loaded table, in order; a later table's symbol replaces an
    earlier one, e.g. params/dalpiaz1992_model_adjustments.yaml after Table 1).

    Parameters
    ----------
    *tables : Mapping
        SI values keyed by the Table 1 symbols (e.g. :class:`machdyn.params.ParamTable`
        of ``params/dalpiaz1992_table1.yaml``): ``i, m1p, k1p, k2p, k2pp, k2ppp, q,
        g1p_normal, g1p_increased``.

    Returns
    -------
    dict
        ``m1`` [kg], ``k1``, ``k2`` [N/m], ``c1``, ``c2`` [N s/m] (``c = q k``),
        ``g1_normal``, ``g1_increased`` [m] -- Eq. (2), Dalpiaz & Maggiore 1992.
    """
    table: dict = {}
    for tab in tables:
        table.update({k: tab[k] for k in tab})
    need = ("i", "m1p", "k1p", "k2p", "k2pp", "k2ppp", "q", "g1p_normal", "g1p_increased")
    missing = [k for k in need if k not in table]
    if missing:
        raise MachdynInputError(f"missing Table 1 symbols {missing}", field=missing[0],
                                fix="load params/dalpiaz1992_table1.yaml")
    i = table["i"]
    k1 = reduce_lower_stiffness(table["k1p"], i)
    k2 = lever_series_stiffness(table["k2p"], table["k2pp"], table["k2ppp"], i)
    q = float(table["q"])
    return {"m1": reduce_lower_mass(table["m1p"], i), "k1": k1, "k2": k2,
            "c1": q * k1, "c2": q * k2,
            "g1_normal": reduce_lower_coordinate(table["g1p_normal"], i),
            "g1_increased": reduce_lower_coordinate(table["g1p_increased"], i)}
