"""Hertzian contact stiffness that depends on the contact force.

Paper 1 (Dalpiaz & Maggiore 1992, Sec. 3.1): "k1' represents the stiffness of the cam rib
and the Hertzian contact; the last depends on the contact force [9] and must be evaluated
instantaneously". Two laws are supported, both **in series** with the linear rib
stiffness ``k_r``:

* power law ``F = K d_h^n``: the Hertz point contact ``n = 3/2`` (Johnson, *Contact
  Mechanics*, 1985, Ch. 4) or, for a roller on a cam rib (a line contact, "nearly linear",
  Johnson pp. 129-131), Palmgren's empirical line-contact law ``d = 3.84e-5 Q^0.9 / l^0.8``
  (mm, N, mm; steel), i.e. ``n = 1/0.9``; total deflection ``d = d_h + F/k_r`` solved for F by
  Newton (:func:`hertz_series_force`).
* tabulated law: a linearised, force-dependent contact stiffness ``k_h(F)`` (e.g. the
  nearly linear line-contact law of a roller, Johnson pp. 129-131) is integrated once at
  load time to a force-deflection curve and folded in series with ``k_r`` exactly
  (:func:`series_force_deflection_table`); the kernel then only looks the curve up.
"""
from __future__ import annotations

import math

import numpy as np
from numba import njit

__all__ = ["hertz_point_force", "hertz_series_force", "hertz_point_coefficient",
           "palmgren_line_deflection", "series_force_deflection_table"]


@njit(cache=True)
def hertz_point_force(deflection, coefficient):
    """Hertz point-contact force ``F = K d^{3/2}`` [N] (0 for ``d <= 0``).

    Parameters
    ----------
    deflection : float
        Hertzian approach ``d_h`` [m].
    coefficient : float
        ``K`` [N/m^1.5].
    """
    if deflection <= 0.0:
        return 0.0
    return coefficient * deflection * math.sqrt(deflection)


@njit(cache=True)
def hertz_series_force(deflection, coefficient, rib_stiffness, exponent=1.5):
    """Force, tangent stiffness and energy of a power-law contact in series with a rib.

    Parameters
    ----------
    deflection : float
        Total deflection ``d = d_h + F/k_r`` [m] (>= 0).
    coefficient : float
        Contact coefficient ``K`` of ``F = K d_h^n`` [N/m^n].
    rib_stiffness : float
        Linear rib stiffness ``k_r`` [N/m].
    exponent : float
        ``n >= 1``: 1.5 for a Hertz point contact; 1/0.9 = 1.111 for Palmgren's roller
        line contact (nearly linear).

    Returns
    -------
    force : float
        Contact force [N] (>= 0).
    tangent : float
        ``dF/dd`` [N/m] = ``1/(1/k_h + 1/k_r)`` with ``k_h = n K d_h^{n-1}``.
    energy : float
        Stored energy ``K d_h^{n+1}/(n+1) + F^2/(2 k_r)`` [J].

    Notes
    -----
    Solved for the contact approach ``h = d_h``, the root of ``f(h) = h + a h^n - d``
    (``a = K/k_r``), by fourth-order steps: with ``s = h^(n-1)``, ``q = a s`` and the
    relative step ``z`` (``h -> h (1 + z)``), ``f`` is expanded to third order in ``z``,
    ``(1 + z) + q (1 + n z + C(n,2) z^2 + C(n,3) z^3) = d/h``, and inverted by series
    reversion, ``z = u - A u^2 + (2 A^2 - B) u^3`` with ``u = (d/h - 1 - q)/(1 + n q)``,
    ``A = q C(n,2)/(1 + n q)``, ``B = q C(n,3)/(1 + n q)`` (error O(z^4)). All derivatives
    of ``h^n`` come from the one power ``s``, so a step costs one ``pow`` and one
    division. Start: ``h0 = min(d, (k_r d / K)^{1/n})``, the smaller of two upper bounds
    of the root, with ``s0 = (d/a)/h0`` free when the second is the smaller (a first
    step without any new power). Stop after a step ``|z| <= 1e-4`` (the error left is
    O(z^4) ~ 1e-16 relative); ``s`` is then carried through that step by its binomial
    series to third order in ``z`` (error ~C(n-1,4) z^4 < 1e-17) instead of a new power.
    Paper 1's element (n = 1/0.9, rib-dominated) needs two powers per call in all but
    the smallest forces (the former Newton iteration: three to four); accuracy against a
    50-digit root: <= ~1e-15 relative in force, tangent and energy
    (``tests/test_elements.py::test_hertz_series_force_to_round_off_against_50_digit_root``).
    """
    if deflection <= 0.0:
        return 0.0, 0.0, 0.0
    n = exponent
    k = rib_stiffness
    a = coefficient / k
    p = n - 1.0
    b2 = 0.5 * n * p                     # C(n, 2)
    b3 = b2 * (n - 2.0) / 3.0            # C(n, 3)
    c2 = 0.5 * p * (p - 1.0)             # C(n-1, 2)
    c3 = c2 * (p - 2.0) / 3.0            # C(n-1, 3)
    h = (deflection / a) ** (1.0 / n)
    if h < deflection:
        s = deflection / (a * h)         # h^(n-1) = h^n / h with a h^n = d: no second power
    else:
        h = deflection
        s = h ** p
    for _ in range(50):
        q = a * s
        inv = 1.0 / (h * (1.0 + n * q))
        u = (deflection - h * (1.0 + q)) * inv
        qh = q * h * inv                 # q / (1 + n q)
        z = u * (1.0 - b2 * qh * u + (2.0 * b2 * b2 * qh * qh - b3 * qh) * u * u)
        h = h + h * z
        if abs(z) <= 1e-4:
            s = s * (1.0 + z * (p + z * (c2 + z * c3)))
            break
        s = h ** p
    q = a * s
    force = k * q * h                    # K h^n
    tangent = n * k * q / (1.0 + n * q)  # 1/(1/k_h + 1/k_r), k_h = n K h^(n-1) = n k q
    energy = force * (h / (n + 1.0) + 0.5 * force / k)
    return force, tangent, energy


def hertz_point_coefficient(force_n, deflection_m, exponent=1.5):
    """Coefficient ``K = F / d^n`` [N/m^n] of a power-law contact from one force-deflection pair.

    Parameters
    ----------
    force_n : float
        Contact force [N].
    deflection_m : float
        Contact approach at that force [m].
    exponent : float
        ``n`` (1.5 Hertz point contact).
    """
    return float(force_n) / float(deflection_m) ** float(exponent)


def palmgren_line_deflection(force_n, length_m):
    """Approach of a steel roller line contact, Palmgren: ``d = 3.84e-5 Q^0.9 / l^0.8``.

    Parameters
    ----------
    force_n : float or array_like
        Contact force Q [N].
    length_m : float
        Effective contact length l [m].

    Returns
    -------
    float or numpy.ndarray
        Approach [m] (the formula is in mm with Q in N and l in mm; steel on steel).

    Notes
    -----
    A. Palmgren, *Ball and Roller Bearing Engineering*, 1959 (as quoted by T. A. Harris,
    *Rolling Bearing Analysis*); force exponent 1/0.9: the nearly linear line-contact law.
    """
    return 3.84e-5 * np.asarray(force_n, float) ** 0.9 / (float(length_m) * 1e3) ** 0.8 * 1e-3


def series_force_deflection_table(force_n, contact_stiffness_n_per_m, rib_stiffness_n_per_m):
    """Fold a force-dependent contact stiffness in series with a rib into F(d).

    Parameters
    ----------
    force_n : array_like
        Forces [N], strictly increasing, starting at 0.
    contact_stiffness_n_per_m : array_like
        Linearised contact stiffness ``k_h(F)`` [N/m] at those forces (> 0).
    rib_stiffness_n_per_m : float
        Rib stiffness ``k_r`` [N/m]; ``inf`` for a rigid rib.

    Returns
    -------
    deflection_m, force_n : numpy.ndarray
        Nodes of the total force-deflection curve: ``d(F) = \\int_0^F dF'/k_h(F') + F/k_r``
        (trapezoidal in 1/k_h, exact for the piecewise-linear compliance).
    """
    f = np.asarray(force_n, float)
    kh = np.asarray(contact_stiffness_n_per_m, float)
    compliance = 1.0 / kh
    dh = np.concatenate([[0.0], np.cumsum(0.5 * (compliance[1:] + compliance[:-1]) * np.diff(f))])
    return dh + f / float(rib_stiffness_n_per_m), f.copy()
