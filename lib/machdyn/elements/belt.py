"""A belt (or chain) drive between two pulleys: two spans with pre-load that can go slack.

Each span is a linear spring of stiffness ``k`` (``span_stiffness``, N/m of span
elongation) mounted with the pre-load tension ``T0``. With the belt stretch
``s = r_b theta_b - r_a theta_a`` (the tight-side elongation minus its free value) the
span tensions are

    T1 = max(0, T0 + k s),    T2 = max(0, T0 - k s)

(the usual belt-drive model of machine dynamics texts, e.g. the two-span pre-loaded
belt of Shigley's *Mechanical Engineering Design*, Sect. 17-2, and the slack-span
switching of lumped belt models). While both spans are taut the net pull
``N = T1 - T2 = 2 k s`` (torsional stiffness ``2 k r^2``); once a span loses its pre-load
(``|s| > T0/k``) it goes slack and carries nothing, the net pull is
``T0 + k |s|`` with slope ``k``: the stiffness halves. A span damper ``c`` (``c = q k``
or given) acts on ``s'`` while its span is taut. The pulleys receive the torques
``-r_b N`` (on b) and ``+r_a N`` (on a).
"""
from __future__ import annotations

from numba import njit

__all__ = ["belt_force", "belt_potential"]


@njit(cache=True)
def belt_potential(stretch, preload, k):
    """Elastic energy ``V(s) = \\int_0^s N_el ds`` of the two spans (minus its value at s = 0) [J].

    ``k s^2`` while both spans are taut (``|s| <= T0/k``); beyond,
    ``k s0^2 + T0 (|s| - s0) + k (s^2 - s0^2) / 2`` with ``s0 = T0/k``.
    """
    a = abs(stretch)
    s0 = preload / k if k > 0.0 else 0.0
    if a <= s0:
        return k * stretch * stretch
    return k * s0 * s0 + preload * (a - s0) + 0.5 * k * (a * a - s0 * s0)


@njit(cache=True)
def belt_force(stretch, stretch_rate, preload, k, c):
    """Net pull of the two spans, its energy and dissipated power.

    Parameters
    ----------
    stretch : float
        ``s = r_b theta_b - r_a theta_a`` [m] (minus an optional offset).
    stretch_rate : float
        ``s'`` [m/s].
    preload : float
        Pre-load tension ``T0`` >= 0 [N].
    k : float
        Span stiffness [N/m].
    c : float
        Span damping [N s/m] (acts on a taut span only).

    Returns
    -------
    (float, float, float, float)
        ``N = T1 - T2`` [N], potential ``V(s)`` [J], dissipated power
        ``(N - N_el) s'`` [W] (>= 0), state: 0 both spans taut, +1 span 2 slack, -1 span 1
        slack (or both, with zero pre-load at s = 0).
    """
    e1 = preload + k * stretch
    e2 = preload - k * stretch
    t1 = 0.0
    t2 = 0.0
    el = 0.0
    state = 0.0
    if e1 > 0.0:
        el += e1
        t1 = e1 + c * stretch_rate
        if t1 < 0.0:
            t1 = 0.0
    else:
        state = -1.0
    if e2 > 0.0:
        el -= e2
        t2 = e2 - c * stretch_rate
        if t2 < 0.0:
            t2 = 0.0
    else:
        state = 1.0
    net = t1 - t2
    return net, belt_potential(stretch, preload, k), (net - el) * stretch_rate, state
