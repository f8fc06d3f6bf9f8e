"""Squeeze-film damping of the lubricant in an open gap (Eq. (1), Dalpiaz & Maggiore 1992).

``c' = 12 eta' b' (d' / (4 h'))^{3/2}`` for a roller of length b' and diameter d'
approaching a flat surface through a film of thickness h' (ref. [10] of the paper).

Decisions (documented in docs/model-format.md):

* ``h'`` is the gap remaining **on the side being approached** (the direction of the
  relative velocity): ``h = g/2 - u`` if ``du > 0``, ``h = u + g/2`` if ``du < 0``. The
  separating side is taken as cavitated (no tensile film force). The damping force
  ``-c du`` is continuous when du changes sign (it is 0 there).
* ``h'`` is floored at ``h_min'`` so that ``c'`` stays finite (its largest value
  ``c'(h_min')`` enters the stability rule).
* In a reduced model the coordinates are scaled (paper 1: ``x = z i``, Eq. (2)), so the
  physical film thickness is ``h' = h / film_scale`` and the model damping is
  ``c = c' * damping_scale`` (paper 1: ``film_scale = i``, ``damping_scale = 1/i^2``).
"""
from __future__ import annotations

import math

from numba import njit

__all__ = ["squeeze_film_damping", "squeeze_gap_damping"]


@njit(cache=True)
def squeeze_film_damping(film_thickness, viscosity, length, diameter, min_film_thickness):
    """Squeeze-film damping coefficient ``c' = 12 eta' b' (d'/(4 h'))^{3/2}`` [N s/m].

    Eq. (1), Dalpiaz & Maggiore 1992.

    Parameters
    ----------
    film_thickness : float
        Instantaneous minimum film thickness h' [m].
    viscosity : float
        Lubricant dynamic viscosity eta' [Pa s].
    length : float
        Roller length b' [m].
    diameter : float
        Roller diameter d' [m].
    min_film_thickness : float
        Floor h_min' [m] (> 0) applied to h'.
    """
    h = film_thickness
    if h < min_film_thickness:
        h = min_film_thickness
    r = diameter / (4.0 * h)
    return 12.0 * viscosity * length * r * math.sqrt(r)


@njit(cache=True)
def squeeze_gap_damping(u, du, clearance_total, viscosity, length, diameter,
                        min_film_thickness, film_scale, damping_scale):
    """Model damping coefficient of the squeeze film in an open gap [N s/m].

    Parameters
    ----------
    u, du : float
        Relative displacement [m] and velocity [m/s] of the gap (model coordinates).
    clearance_total : float
        Total clearance g [m] (model coordinates).
    viscosity, length, diameter, min_film_thickness : float
        Physical eta' [Pa s], b' [m], d' [m], h_min' [m].
    film_scale : float
        Model length per physical length (h' = h / film_scale).
    damping_scale : float
        Model damping per physical damping (c = c' damping_scale).

    Returns
    -------
    float
        ``c`` with h on the approached side (see module notes).
    """
    half = 0.5 * clearance_total
    if du >= 0.0:
        h = half - u
    else:
        h = u + half
    return damping_scale * squeeze_film_damping(h / film_scale, viscosity, length, diameter,
                                                min_film_thickness)
