"""Hertzian contact stiffness that depends on the contact force.

Paper 1 (Dalpiaz & Maggiore 1992, Sec. 3.1): "k1' represents the stiffness of the cam rib
and the Hertzian contact; the last depends on the contact force [9] and must be evaluated
instantaneously". Two laws are supported, both **in series** with the linear rib
stiffness ``k_r``:

* power law ``F = K d_h^n``: the Hertz point contact ``n = 3/2`` (Johnson, *Contact
  Mechanics*, 1985, Ch. 4) or, for a roller on a cam rib (a line contact, "nearly linear",
  Johnson pp. 129-131), Palmgren's empirical line-contact law ``d = 3.84e-5 Q^0.9 / l^0.8``
  (mm, N, mm; steel), i.e. ``n = 1/0.9``; total deflection ``d = d_h + F/k_r`` solved for F
  to round-off by fourth-order steps (:func:`hertz_series_force`, two powers per call), or
  without any power from the nearest node of a table of exact roots built once
  (:func:`series_root_nodes`, :func:`hertz_series_force_tabulated`).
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
           "palmgren_line_deflection", "series_force_deflection_table",
           "series_contact_approach", "series_root_nodes", "series_node_index",
           "hertz_series_force_near", "hertz_series_force_tabulated", "NODES_PER_OCTAVE",
           "series_root_table_range"]

#: Nodes per octave of the total deflection in a :func:`series_root_nodes` table: node
#: ``j`` sits at ``d_j = (1/2 + (j mod N)/(2 N)) 2^(e_0 + j div N)`` (``N`` this number),
#: i.e. evenly in the mantissa of each binade, so :func:`series_node_index` finds the
#: nearest node from the float's exponent and mantissa (``math.frexp``) without a log. The
#: nearest node is within 1/(2 N) = 0.8 % of any ``d`` in the table's range.
NODES_PER_OCTAVE = 64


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
    h, s = series_contact_approach(deflection, coefficient, rib_stiffness, exponent)
    return _series_outputs(h, s, coefficient / rib_stiffness, rib_stiffness, exponent)


@njit(cache=True)
def series_contact_approach(deflection, coefficient, rib_stiffness, exponent=1.5):
    """Contact approach ``h = d_h`` [m] and ``h^(n-1)`` of a power-law contact in series
    with a rib, at the total deflection ``d = h + K h^n / k_r`` (``d > 0``); the root solve
    of :func:`hertz_series_force` (see its Notes).

    Parameters
    ----------
    deflection : float
        Total deflection ``d`` [m] (> 0).
    coefficient, rib_stiffness, exponent : float
        ``K`` [N/m^n], ``k_r`` [N/m], ``n``.

    Returns
    -------
    h : float
        Contact approach [m].
    s : float
        ``h^(n-1)`` [m^(n-1)].
    """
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
    return h, s


@njit(cache=True, inline="always")
def _series_outputs(h, s, a, k, n):
    """(force, tangent, energy) of the series contact from its approach ``h`` and
    ``s = h^(n-1)`` (``a = K/k_r``, ``k = k_r``)."""
    q = a * s
    force = k * q * h                    # K h^n
    tangent = n * k * q / (1.0 + n * q)  # 1/(1/k_h + 1/k_r), k_h = n K h^(n-1) = n k q
    energy = force * (h / (n + 1.0) + 0.5 * force / k)
    return force, tangent, energy


def series_root_nodes(coefficient, rib_stiffness, exponent=1.5, d_min_m=1e-13, d_max_m=1e-2):
    """Exact roots ``(h_j, h_j^(n-1))`` of the series contact at tabulated total deflections.

    The start table of :func:`hertz_series_force_near`, built once per element (at load
    time): from the nearest node a call needs no power at all.

    Parameters
    ----------
    coefficient, rib_stiffness, exponent : float
        ``K`` [N/m^n], ``k_r`` [N/m], ``n``.
    d_min_m, d_max_m : float
        Range of total deflection covered [m] (whole binades around it); outside it
        :func:`hertz_series_force_tabulated` solves from scratch.

    Returns
    -------
    deflection_m, approach_m, approach_pow : numpy.ndarray
        ``d_j`` [m] (layout: :data:`NODES_PER_OCTAVE`), ``h_j`` [m] and ``h_j^(n-1)``.
    """
    key = (float(coefficient), float(rib_stiffness), float(exponent), float(d_min_m),
           float(d_max_m))
    hit = _ROOT_NODE_CACHE.get(key)
    if hit is None:
        n_oct = NODES_PER_OCTAVE
        e0 = math.frexp(key[3])[1]
        e1 = math.frexp(key[4])[1]
        j = np.arange((e1 - e0 + 1) * n_oct)
        d = (0.5 + (j % n_oct) / (2.0 * n_oct)) * np.ldexp(1.0, e0 + j // n_oct)
        h = np.empty_like(d)
        _fill_series_roots(d, key[0], key[1], key[2], h)
        hit = (d, h, h ** (key[2] - 1.0))
        for a in hit:
            a.setflags(write=False)
        if len(_ROOT_NODE_CACHE) >= 64:
            _ROOT_NODE_CACHE.pop(next(iter(_ROOT_NODE_CACHE)))
        _ROOT_NODE_CACHE[key] = hit
    return hit


#: Tables of :func:`series_root_nodes` by (K, k_r, n, d_min, d_max): a fit recompiles
#: the same contact hundreds of times; a table is built once (read-only arrays).
_ROOT_NODE_CACHE: dict = {}


@njit(cache=True)
def _fill_series_roots(deflection, coefficient, rib_stiffness, exponent, out):
    """``out[j]`` = the contact approach at ``deflection[j]`` (:func:`series_contact_approach`)."""
    for j in range(deflection.size):
        out[j] = series_contact_approach(deflection[j], coefficient, rib_stiffness,
                                         exponent)[0]


def series_root_table_range(clearance_m):
    """Total-deflection range ``(d_min, d_max)`` [m] of the root-node table of a gap
    contact with this clearance: 1e-13 m (below it the solve from scratch is as cheap)
    to ``max(1e-2, 100 clearance)`` (beyond any physical contact deflection)."""
    return 1e-13, max(1e-2, 100.0 * float(clearance_m))


@njit(cache=True)
def series_node_index(deflection, first_node_m, n_nodes):
    """Index of the node of a :func:`series_root_nodes` table nearest to ``deflection``
    [m] (``first_node_m`` its first node), -1 outside the table."""
    m, e = math.frexp(deflection)
    e0 = math.frexp(first_node_m)[1]
    j = (e - e0) * NODES_PER_OCTAVE + int((m - 0.5) * (2.0 * NODES_PER_OCTAVE) + 0.5)
    return j if 0 <= j < n_nodes else -1


@njit(cache=True)
def hertz_series_force_near(deflection, coefficient, rib_stiffness, exponent, h0, s0):
    """:func:`hertz_series_force` from a nearby exact root, without any power.

    Parameters
    ----------
    deflection : float
        Total deflection ``d`` [m] (> 0).
    coefficient, rib_stiffness, exponent : float
        ``K`` [N/m^n], ``k_r`` [N/m], ``n``.
    h0, s0 : float
        An exact pair ``h0`` [m], ``s0 = h0^(n-1)`` close to the root (within ~2 %), e.g.
        the nearest node of :func:`series_root_nodes`.

    Returns
    -------
    force, tangent, energy : float
        As :func:`hertz_series_force` (the same values to round-off).

    Notes
    -----
    One fourth-order step from ``h0`` (the series reversion of
    :func:`hertz_series_force`, Notes; relative step ``z``, error ~z^4, 4e-9 at the 0.8 %
    of the nearest node); ``h^(n-1)`` carried to the new point by its binomial series to
    degree 8 (truncation ~C(n-1, 9) z^9 < 1e-17 for |z| <= 2 %); then a third-order step
    (error ~(4e-9)^3) with ``s`` carried to second order. No ``pow``: about half the cost
    of the solve from scratch. A start more than 2 % away falls back to
    :func:`hertz_series_force`.
    """
    if deflection <= 0.0:
        return 0.0, 0.0, 0.0
    n = exponent
    k = rib_stiffness
    a = coefficient / k
    p = n - 1.0
    b2 = 0.5 * n * p
    b3 = b2 * (n - 2.0) * (1.0 / 3.0)   # products by constant reciprocals: no division chain
    h = h0
    s = s0
    q = a * s
    inv = 1.0 / (h * (1.0 + n * q))
    u = (deflection - h * (1.0 + q)) * inv
    qh = q * h * inv
    z = u * (1.0 - b2 * qh * u + (2.0 * b2 * b2 * qh * qh - b3 * qh) * u * u)
    if not (h0 > 0.0 and abs(z) <= 0.02):
        return hertz_series_force(deflection, coefficient, rib_stiffness, exponent)
    h = h + h * z
    c1 = p                               # C(n-1, j), j = 1 ... 8
    c2 = c1 * (p - 1.0) * 0.5
    c3 = c2 * (p - 2.0) * (1.0 / 3.0)
    c4 = c3 * (p - 3.0) * 0.25
    c5 = c4 * (p - 4.0) * 0.2
    c6 = c5 * (p - 5.0) * (1.0 / 6.0)
    c7 = c6 * (p - 6.0) * (1.0 / 7.0)
    c8 = c7 * (p - 7.0) * 0.125
    s = s * (1.0 + z * (c1 + z * (c2 + z * (c3 + z * (c4 + z * (c5 + z * (c6 + z * (
        c7 + z * c8))))))))
    q = a * s
    inv = 1.0 / (h * (1.0 + n * q))
    u = (deflection - h * (1.0 + q)) * inv
    z = u * (1.0 - b2 * q * h * inv * u)
    h = h + h * z
    s = s * (1.0 + z * (c1 + z * c2))
    return _series_outputs(h, s, a, k, n)


@njit(cache=True)
def hertz_series_force_tabulated(deflection, coefficient, rib_stiffness, exponent,
                                 node_deflection, node_approach, node_pow):
    """:func:`hertz_series_force` started from the nearest node of a
    :func:`series_root_nodes` table (from scratch outside it).

    Parameters
    ----------
    deflection, coefficient, rib_stiffness, exponent : float
        As :func:`hertz_series_force`.
    node_deflection, node_approach, node_pow : numpy.ndarray
        The table of :func:`series_root_nodes` for these ``K``, ``k_r``, ``n``.

    Returns
    -------
    force, tangent, energy : float
    """
    if deflection <= 0.0:
        return 0.0, 0.0, 0.0
    j = series_node_index(deflection, node_deflection[0], node_deflection.size)
    if j < 0:
        return hertz_series_force(deflection, coefficient, rib_stiffness, exponent)
    return hertz_series_force_near(deflection, coefficient, rib_stiffness, exponent,
                                   node_approach[j], node_pow[j])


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
