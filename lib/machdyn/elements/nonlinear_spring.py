"""A nonlinear (polynomial or tabulated) spring with a viscous damper.

``F = -(k1 d + k2 d^2 + k3 d^3) - c d'`` on endpoint b, ``d = u - u0`` (the cubic
"Duffing" spring; Nayfeh & Mook, *Nonlinear Oscillations*, 1979, Sect. 4.1), or
``F = -f(d)`` with ``f`` a piecewise-linear force-deflection table (extrapolated with its
end slopes). Potential energy exact: ``k1 d^2/2 + k2 d^3/3 + k3 d^4/4``, or the exact
integral of the table. The damper is ``c`` (given) or ``q k_t`` with the tangent stiffness
``k_t = k1 + 2 k2 d + 3 k3 d^2`` (floored at 0).
"""
from __future__ import annotations

from numba import njit

__all__ = ["polynomial_spring", "duffing_frequency_shift"]


@njit(cache=True)
def polynomial_spring(d, k1, k2, k3):
    """Restoring force magnitude, tangent stiffness and energy of the polynomial spring.

    Parameters
    ----------
    d : float
        Deflection ``u - u0`` [m].
    k1, k2, k3 : float
        Coefficients [N/m], [N/m^2], [N/m^3].

    Returns
    -------
    (float, float, float)
        ``f = k1 d + k2 d^2 + k3 d^3`` [N] (the force on b is ``-f``), ``k_t = df/dd``
        [N/m], ``V = k1 d^2/2 + k2 d^3/3 + k3 d^4/4`` [J].
    """
    d2 = d * d
    return (k1 * d + k2 * d2 + k3 * d2 * d, k1 + 2.0 * k2 * d + 3.0 * k3 * d2,
            0.5 * k1 * d2 + k2 * d2 * d / 3.0 + 0.25 * k3 * d2 * d2)


def duffing_frequency_shift(omega0, mass, k3, amplitude):
    """First-order (Lindstedt-Poincare) frequency of the free Duffing oscillator [rad/s].

    ``m x'' + k1 x + k3 x^3 = 0`` oscillating with amplitude ``A``:
    ``omega = omega0 (1 + 3 k3 A^2 / (8 k1))``, ``k1 = m omega0^2`` (Nayfeh & Mook 1979,
    Eq. (4.1.17)).
    """
    k1 = mass * omega0 * omega0
    return omega0 * (1.0 + 3.0 * k3 * amplitude * amplitude / (8.0 * k1))
