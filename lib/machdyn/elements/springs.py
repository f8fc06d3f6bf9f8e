"""Linear / position-dependent springs and viscous dampers (component element method).

Force on endpoint ``b`` for relative displacement ``u = w_b - w_a`` and relative velocity
``du`` (see :mod:`machdyn.elements.base`). A *position-dependent* spring takes its
stiffness ``k(s)`` from a table over a coordinate ``s`` (paper 1's ``k3(x2)``); the
model's equations of motion, like the paper's, use ``F = -k(s) u`` without the term
``-1/2 u^2 dk/ds`` on ``s``, so such a spring exchanges the *parametric* power
``1/2 u^2 dk/dt`` with the rest of the system (reported separately in the energy balance).
"""
from __future__ import annotations

from numba import njit

__all__ = ["spring_force", "spring_energy", "damper_force", "damper_power",
           "proportional_damping"]


@njit(cache=True)
def spring_force(u, k, u0):
    """Linear spring force on b, ``Fe = -k (u - u0)`` [N].

    Parameters
    ----------
    u : float
        Relative displacement ``w_b - w_a`` [m] (or rad).
    k : float
        Stiffness [N/m] (or N m/rad).
    u0 : float
        Offset (free length change) [m].

    Notes
    -----
    ``Fe2 = -k2 (x2 - x1)``, Eq. (3), Dalpiaz & Maggiore 1992.
    """
    return -k * (u - u0)


@njit(cache=True)
def spring_energy(u, k, u0):
    """Potential energy ``1/2 k (u - u0)^2`` [J] of a linear spring."""
    d = u - u0
    return 0.5 * k * d * d


@njit(cache=True)
def damper_force(du, c):
    """Viscous damper force on b, ``Fv = -c du`` [N] (``Fv2 = -c2 (x2' - x1')``, Eq. (3))."""
    return -c * du


@njit(cache=True)
def damper_power(du, c):
    """Power dissipated by a viscous damper, ``c du^2`` [W] (always >= 0)."""
    return c * du * du


@njit(cache=True)
def proportional_damping(k, q):
    """Damping proportional to stiffness, ``c = q k`` [N s/m] (Dalpiaz & Maggiore 1992, Sec. 3.1).

    Parameters
    ----------
    k : float
        Stiffness [N/m].
    q : float
        Proportionality constant [s].
    """
    return q * k
