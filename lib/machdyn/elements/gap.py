"""Gap / backlash contact with lift-off, storing the TOTAL clearance g (contact at +-g/2).

Eq. (3), Dalpiaz & Maggiore 1992, for ``u = x1 - x0`` (force on x1)::

    Fe1 = -k1 (u + g1/2)   if u < -g1/2
    Fe1 = 0                if |u| <= g1/2
    Fe1 = -k1 (u - g1/2)   if u > g1/2

In contact the damper acts with ``c = q k`` (or a given c) on the relative velocity; while
the gap is open the contact force is zero and, optionally, the squeeze film of the
lubricant damps the relative motion (:mod:`machdyn.elements.squeeze`).
"""
from __future__ import annotations

from numba import njit

__all__ = ["gap_penetration", "one_sided_penetration", "gap_contact_force"]


@njit(cache=True)
def gap_penetration(u, clearance_total):
    """Signed penetration of a gap contact [m].

    Parameters
    ----------
    u : float
        Relative displacement ``w_b - w_a`` [m].
    clearance_total : float
        Total clearance ``g`` [m]; the contact closes at ``u = +-g/2``.

    Returns
    -------
    float
        ``u - g/2`` if ``u > g/2``, ``u + g/2`` if ``u < -g/2``, else ``0``.
    """
    half = 0.5 * clearance_total
    if u > half:
        return u - half
    if u < -half:
        return u + half
    return 0.0


@njit(cache=True)
def one_sided_penetration(u, side, clearance):
    """Signed penetration of a one-sided contact with a free clearance [m].

    Parameters
    ----------
    u : float
        Relative displacement ``w_b - w_a`` [m].
    side : float
        ``+1``: closes when ``u > clearance``; ``-1``: when ``u < -clearance``.
    clearance : float
        Free gap before contact [m] (>= 0).

    Returns
    -------
    float
        ``side (side u - clearance)`` while that is closed (``side u > clearance``), else 0:
        the same sign convention as :func:`gap_penetration` (positive on the + side).
    """
    pen = side * u - clearance
    if pen > 0.0:
        return side * pen
    return 0.0


@njit(cache=True)
def gap_contact_force(u, du, clearance_total, k, c):
    """Linear gap contact force on b: spring + damper in contact, zero when open [N].

    Parameters
    ----------
    u, du : float
        Relative displacement [m] and velocity [m/s], ``b - a``.
    clearance_total : float
        Total clearance g [m] (contact at ``|u| = g/2``).
    k : float
        Contact stiffness [N/m].
    c : float
        Contact damping [N s/m] (``q k`` in paper 1).

    Returns
    -------
    float
        ``Fe + Fv`` of Eq. (3), Dalpiaz & Maggiore 1992 (``Fv = -c du`` only in contact).
    """
    pen = gap_penetration(u, clearance_total)
    if pen == 0.0:
        return 0.0
    return -k * pen - c * du
