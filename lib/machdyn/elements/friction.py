"""Coulomb friction with a normal force and a seal force, with a stick phase.

Paper 1 (Dalpiaz & Maggiore 1992, Sec. 3.1): ``Ff = -sign(y3') (mu N + Fls)``, N the
instantaneous normal force in the prismatic pair, Fls the seal friction force.

Stick in an explicit step (:func:`coulomb_step_force`): the friction force is the force
``F_req`` that makes the next relative velocity exactly zero, saturated at the capacity
``mu |N| + Fls``. While slipping fast ``|F_req| >> capacity``, so the force is the
kinetic ``-sign(v) (mu N + Fls)``; when the capacity would reverse the velocity within
one step, the member sticks instead (``v = 0`` exactly), so the velocity can change sign
only through a stick state.
"""
from __future__ import annotations

from numba import njit

__all__ = ["coulomb_capacity", "coulomb_slip_force", "coulomb_step_force"]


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
