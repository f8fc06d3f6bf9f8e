"""The MSC.ADAMS STEP and IMPACT functions: cubic step and penetration contact with ramped damping.

Paper 3 (MSC.ADAMS spur-gear virtual prototype, Sect. 6) starts the input shaft with
``STEP(time, 0, 0, 1, 157)`` and models tooth contact with ADAMS' impact-type contact
force (stiffness 1e7 N/mm, penetration depth 1e-3 mm). The definitions, as given in the
ADAMS function reference (Adams Solver/View function builder: STEP and IMPACT; the same
definitions are printed in the SOLIDWORKS Motion and Altair MotionSolve references of the
ADAMS-compatible functions):

``STEP(x, x0, h0, x1, h1)`` -- ``h0`` for ``x <= x0``, ``h1`` for ``x >= x1``, between them
``h0 + (h1 - h0) D^2 (3 - 2 D)`` with ``D = (x - x0) / (x1 - x0)``: continuous value and
first derivative, second derivative discontinuous at ``x0`` and ``x1``.

``IMPACT(x, xdot, x1, k, e, cmax, d)`` -- ``0`` for ``x >= x1``; for ``x < x1``
``max(0, k (x1 - x)^e - STEP(x, x1 - d, cmax, x1, 0) xdot)``: a stiffness term in the
penetration ``x1 - x`` and a damping term whose coefficient ramps from 0 at first touch
to ``cmax`` at penetration ``d`` (so the force is continuous at contact onset even at a
non-zero approach speed), clipped so the contact never pulls.

In the penetration ``delta = x1 - x`` (``delta_dot = -xdot``) the force is
``max(0, k delta^e + STEP(delta, 0, 0, d, cmax) delta_dot)``
(:func:`impact_contact_force`); ``STEP(x, x1 - d, cmax, x1, 0) = STEP(delta, 0, 0, d, cmax)``
because the cubic is point-symmetric about its midpoint.

Units: ADAMS applies ``k delta^e`` in its model units. A stiffness printed as
"1e7 N/mm" with a force exponent ``e != 1`` is ``1e7 N/mm^e``; in SI it is
``k_SI = k_mm 1000^e N/m^e`` (:func:`impact_stiffness_si`).

All functions are scalar ``@njit`` functions like the rest of the element library (usable
inside the compiled kernel); not wired into the assembly yet.
"""
from __future__ import annotations

import numpy as np
from numba import njit

__all__ = ["adams_step", "adams_step_slope", "adams_step_integral", "adams_step_profile",
           "adams_impact",
           "impact_contact_force",
           "impact_damping_coefficient", "impact_stiffness_si"]


@njit(cache=True)
def adams_step(x, x0, h0, x1, h1):
    """ADAMS ``STEP(x, x0, h0, x1, h1)``: cubic step from ``h0`` at ``x0`` to ``h1`` at ``x1``.

    Parameters
    ----------
    x : float
        Independent variable (time [s] for a speed ramp; penetration [m] for damping).
    x0, x1 : float
        Start and end of the step (``x1 > x0``), same unit as ``x``.
    h0, h1 : float
        Values before and after the step (any unit).

    Returns
    -------
    float
        ``h0 + (h1 - h0) D^2 (3 - 2 D)``, ``D = (x - x0)/(x1 - x0)``, held outside.
    """
    if x <= x0:
        return h0
    if x >= x1:
        return h1
    d = (x - x0) / (x1 - x0)
    return h0 + (h1 - h0) * d * d * (3.0 - 2.0 * d)


@njit(cache=True)
def adams_step_slope(x, x0, h0, x1, h1):
    """``d STEP / dx`` [unit of h per unit of x]: ``6 (h1 - h0) D (1 - D) / (x1 - x0)``, 0 outside."""
    if x <= x0 or x >= x1:
        return 0.0
    d = (x - x0) / (x1 - x0)
    return 6.0 * (h1 - h0) * d * (1.0 - d) / (x1 - x0)


@njit(cache=True)
def adams_step_integral(x, x0, h0, x1, h1):
    """``int_{x0}^{x} STEP(s, x0, h0, x1, h1) ds`` (exact; e.g. the angle of a STEP speed ramp).

    Returns
    -------
    float
        ``h0 (x - x0)`` for ``x <= x0``; ``h0 (x - x0) + (h1 - h0) L (D^3 - D^4 / 2)`` with
        ``L = x1 - x0``, ``D = (x - x0) / L`` inside; ``h0 L + (h1 - h0) L / 2 + h1 (x - x1)``
        after. For paper 3's ``STEP(time, 0, 0, 1, 157)`` the input angle is
        ``157 (t^3 - t^4 / 2)`` rad up to 1 s and ``157 (t - 1/2)`` rad after.
    """
    if x <= x0:
        return h0 * (x - x0)
    span = x1 - x0
    if x >= x1:
        return h0 * span + 0.5 * (h1 - h0) * span + h1 * (x - x1)
    d = (x - x0) / span
    return h0 * (x - x0) + (h1 - h0) * span * d * d * d * (1.0 - 0.5 * d)


@njit(cache=True)
def adams_step_profile(x, x0, h0, x1, h1):
    """Integral, value and slope of ``STEP(x, x0, h0, x1, h1)`` at every ``x`` of an array.

    For a speed ramp ``omega(t) = STEP(t, t0, omega0, t1, omega1)`` these are the angle
    increment ``\\int_{t0}^{t} omega``, the speed and the angular acceleration
    (:func:`adams_step_integral`, :func:`adams_step`, :func:`adams_step_slope`).

    Returns
    -------
    (numpy.ndarray, numpy.ndarray, numpy.ndarray)
    """
    n = x.shape[0]
    integral = np.empty(n)
    value = np.empty(n)
    slope = np.empty(n)
    for i in range(n):
        integral[i] = adams_step_integral(x[i], x0, h0, x1, h1)
        value[i] = adams_step(x[i], x0, h0, x1, h1)
        slope[i] = adams_step_slope(x[i], x0, h0, x1, h1)
    return integral, value, slope


@njit(cache=True)
def impact_damping_coefficient(penetration, cmax, depth):
    """Damping coefficient of the IMPACT law at a penetration [N s/m].

    ``STEP(delta, 0, 0, d, cmax)``: 0 at first touch, ``cmax`` from ``delta >= d``.

    Parameters
    ----------
    penetration : float
        ``delta`` [m] (> 0 in contact).
    cmax : float
        Maximum damping coefficient [N s/m].
    depth : float
        Penetration ``d`` [m] at which ``cmax`` is reached.
    """
    return adams_step(penetration, 0.0, 0.0, depth, cmax)


@njit(cache=True)
def impact_contact_force(penetration, penetration_rate, stiffness, exponent, cmax, depth):
    """Contact force of the ADAMS IMPACT law in the penetration coordinate [N] (>= 0).

    Parameters
    ----------
    penetration : float
        ``delta`` [m]; no contact (zero force) for ``delta <= 0``.
    penetration_rate : float
        ``d delta / dt`` [m/s] (> 0 while approaching).
    stiffness : float
        ``k`` [N/m^e] (SI; :func:`impact_stiffness_si` converts an ADAMS mm value).
    exponent : float
        Force exponent ``e`` (> 0).
    cmax : float
        Maximum damping coefficient [N s/m].
    depth : float
        Penetration [m] at which full damping applies (> 0).

    Returns
    -------
    float
        ``max(0, k delta^e + STEP(delta, 0, 0, d, cmax) delta_dot)`` for ``delta > 0``.
    """
    if penetration <= 0.0:
        return 0.0
    force = (stiffness * penetration ** exponent
             + adams_step(penetration, 0.0, 0.0, depth, cmax) * penetration_rate)
    return force if force > 0.0 else 0.0


@njit(cache=True)
def adams_impact(x, xdot, x1, k, e, cmax, d):
    """ADAMS ``IMPACT(x, xdot, x1, k, e, cmax, d)`` in ADAMS' own argument convention.

    Parameters
    ----------
    x, xdot : float
        Distance variable [m] and its time derivative [m/s].
    x1 : float
        Free length [m]: contact when ``x < x1``.
    k : float
        Stiffness [N/m^e].
    e : float
        Force exponent.
    cmax : float
        Maximum damping coefficient [N s/m].
    d : float
        Penetration [m] at which ``cmax`` applies.

    Returns
    -------
    float
        ``max(0, k (x1 - x)^e - STEP(x, x1 - d, cmax, x1, 0) xdot)`` for ``x < x1``, else 0
        [N]; positive pushes ``x`` back up.
    """
    if x >= x1:
        return 0.0
    force = k * (x1 - x) ** e - adams_step(x, x1 - d, cmax, x1, 0.0) * xdot
    return force if force > 0.0 else 0.0


def impact_stiffness_si(stiffness_adams, exponent, *, length_unit_m=1e-3, force_unit_n=1.0):
    """Convert an ADAMS IMPACT stiffness from model units to SI [N/m^e].

    ADAMS evaluates ``F = k delta^e`` in its model units, so a stiffness given as
    "N/mm" with ``e != 1`` is really N/mm^e: ``k_SI = k force_unit / length_unit^e``.

    Parameters
    ----------
    stiffness_adams : float
        ``k`` as entered in ADAMS (e.g. 1e7 for "1e7 N/mm").
    exponent : float
        Force exponent ``e``.
    length_unit_m : float
        The model length unit in m (1e-3 for mm).
    force_unit_n : float
        The model force unit in N.

    Returns
    -------
    float
        ``k`` in N/m^e.
    """
    return float(stiffness_adams) * float(force_unit_n) / float(length_unit_m) ** float(exponent)


@njit(cache=True)
def impact_element_force(penetration, penetration_rate, stiffness, exponent, cmax, depth, q):
    """The ``impact`` element's contact law: force, energy and dissipated power.

    ``F = max(0, k delta^e + c delta_dot)`` while ``delta > 0`` (0 when separated, never
    adhesive), with the ADAMS IMPACT damping ``c = STEP(delta, 0, 0, d, cmax)``
    (:func:`impact_contact_force`) or, if ``q > 0``, ``c = q k_t`` with the tangent
    stiffness ``k_t = e k delta^(e-1)`` (stiffness-proportional damping as in paper 1).

    Parameters
    ----------
    penetration : float
        ``delta`` [m] (> 0 in contact).
    penetration_rate : float
        ``d delta/dt`` [m/s].
    stiffness : float
        ``k`` [N/m^e].
    exponent : float
        ``e`` (>= 1).
    cmax, depth : float
        ADAMS damping: ``c_max`` [N s/m] reached at penetration ``d`` [m] (> 0).
    q : float
        Damping time constant [s] (``c = q k_t``); 0 selects the ADAMS ramp.

    Returns
    -------
    (float, float, float)
        Compressive force ``F >= 0`` [N], potential energy ``k delta^(e+1)/(e+1)`` [J] and
        dissipated power ``(F - k delta^e) delta_dot`` [W] (>= 0: the damping force, or,
        where the clip at 0 acts, the elastic force the separating contact gives up).
    """
    if penetration <= 0.0:
        return 0.0, 0.0, 0.0
    elastic = stiffness * penetration ** exponent
    if q > 0.0:
        c = q * exponent * stiffness * penetration ** (exponent - 1.0)
    else:
        c = adams_step(penetration, 0.0, 0.0, depth, cmax)
    force = elastic + c * penetration_rate
    if force < 0.0:
        force = 0.0
    energy = elastic * penetration / (exponent + 1.0)
    return force, energy, (force - elastic) * penetration_rate
