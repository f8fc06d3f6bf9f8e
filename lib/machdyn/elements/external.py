"""External force or torque on a dof, given by a law or a table of time.

The law is sampled once per integration step by the model layer (the compiled kernel
only sees the array ``f[k]``); the reference path evaluates the same law object at any
time. The force acts on endpoint b (a must be ``ground``); its power ``F v_b`` counts as
input work in the energy balance.
"""
from __future__ import annotations

from numba import njit

__all__ = ["external_force_power"]


@njit(cache=True)
def external_force_power(force, velocity):
    """Power ``F v`` [W] delivered by an external force acting on a point of velocity v."""
    return force * velocity
