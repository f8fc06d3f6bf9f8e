"""Coulomb friction with a normal force and a seal force, with a stick phase.

Paper 1 (Dalpiaz & Maggiore 1992, Sec. 3.1): ``Ff = -sign(y3') (mu N + Fls)``, N the
instantaneous normal force in the prismatic pair, Fls the seal friction force.

Stick in an explicit step (:func:`coulomb_step_force`): the friction force is the force
``F_req`` that makes the next relative velocity exactly zero, saturated at the capacity
``mu |N| + Fls``. While slipping fast ``|F_req| >> capacity``, so the force is the
kinetic ``-sign(v) (mu N + Fls)``; when the capacity would reverse the velocity within
one step, the member sticks instead (``v = 0`` exactly), so the velocity can change sign
only through a stick state.

Stribeck option (:func:`stribeck_slip_magnitude`): the sliding force falls from the static
level ``r Fc`` at rest to the kinetic level ``Fc = mu |N| + Fls`` over the Stribeck
velocity ``v_s``, plus a viscous term: ``|Ff| = Fc (1 + (r - 1) exp(-(v/v_s)^2)) + c_v |v|``
(the common exponential Stribeck curve, e.g. Armstrong-Helouvry, Dupont & Canudas de Wit
1994, Automatica 30(7), Eq. 4 with delta = 2). A member sticks while the holding force is
within the static level ``r Fc``. ``r = 1``, ``c_v = 0`` is the paper's Coulomb law.
"""
from __future__ import annotations

import math

from numba import njit

__all__ = ["coulomb_capacity", "coulomb_slip_force", "coulomb_step_force",
           "stribeck_slip_magnitude", "friction_step_force"]


@njit(cache=True)
def coulomb_capacity(mu, normal_force, seal_force):
    """Friction capacity ``mu |N| + Fls`` [N] (static = kinetic, as in the paper)."""
    return mu * abs(normal_force) + seal_force


@njit(cache=True)
def coulomb_slip_force(velocity, capacity):
    """Kinetic friction ``Ff = -sign(v) (mu N + Fls)`` [N] (0 for v = 0)."""
    if velocity > 0.0:
        return -capacity
    if velocity < 0.0:
        return capacity
    return 0.0


@njit(cache=True)
def coulomb_step_force(free_velocity, velocity_per_force, capacity):
    """Friction force of one explicit step, with stick.

    Parameters
    ----------
    free_velocity : float
        Relative velocity the member would have at the next step without friction [m/s].
    velocity_per_force : float
        ``d v_next / d F`` of the scheme [m/(s N)] (``1.5 dt / m`` for the paper's
        backward-difference velocity).
    capacity : float
        ``mu |N| + Fls`` [N].

    Returns
    -------
    force : float
        Friction force on the member [N].
    stick : int
        1 if the member sticks (next relative velocity exactly 0), else 0.
    """
    required = -free_velocity / velocity_per_force
    if required > capacity:
        return capacity, 0
    if required < -capacity:
        return -capacity, 0
    return required, 1


@njit(cache=True)
def stribeck_slip_magnitude(kinetic_level, static_over_kinetic, stribeck_velocity,
                            viscous, velocity):
    """Magnitude of the sliding friction force on the Stribeck curve [N].

    ``|Ff| = Fc (1 + (r - 1) exp(-(v / v_s)^2)) + c_v |v|``: ``r Fc`` at rest, ``Fc`` in
    fast sliding, plus the viscous part.

    Parameters
    ----------
    kinetic_level : float
        Kinetic (Coulomb) level ``Fc = mu |N| + Fls`` [N].
    static_over_kinetic : float
        ``r = Fs / Fc`` [-] (>= 1 for a Stribeck drop).
    stribeck_velocity : float
        ``v_s`` [m/s] (> 0).
    viscous : float
        ``c_v`` [N s/m].
    velocity : float
        Relative sliding velocity ``v`` [m/s].
    """
    x = velocity / stribeck_velocity
    return kinetic_level * (1.0 + (static_over_kinetic - 1.0) * math.exp(-x * x)) \
        + viscous * abs(velocity)


@njit(cache=True)
def friction_step_force(free_velocity, velocity_per_force, static_capacity, slip_magnitude):
    """Friction force of one explicit step with a static level and a sliding level.

    As :func:`coulomb_step_force`, but the member sticks while the force that stops it is
    within ``static_capacity`` and otherwise slides with ``slip_magnitude`` (the Stribeck
    curve at the present velocity). Equal levels give :func:`coulomb_step_force` exactly.

    Returns
    -------
    force : float
        Friction force on the member [N].
    stick : int
        1 if the member sticks, else 0.
    """
    required = -free_velocity / velocity_per_force
    if required > static_capacity:
        return slip_magnitude, 0
    if required < -static_capacity:
        return -slip_magnitude, 0
    return required, 1
