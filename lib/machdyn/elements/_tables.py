"""Piecewise-linear lookup tables flattened into arrays (compiled-kernel friendly).

A table ``t`` occupies ``tab_x[off:off+n]``, ``tab_y[off:off+n]`` with ``off =
tab_off[t]``, ``n = tab_len[t]``; ``tab_z`` holds the exact running integral
``Z(x) = \\int_{x_0}^{x} y dx`` at the nodes (piecewise-quadratic between nodes), used
for a coupling ``Y = \\int T dx`` and for the energy of a tabulated force-deflection
curve. Outside the node range a table is held constant (``mode 0``: T, k(s), N(s)),
extrapolated with its end slope (``mode 1``: force-deflection curves) or repeated
(``mode 2``, *periodic*: the nodes cover exactly one period ``P = x_last - x_first`` with
equal end values; a lookup wraps ``x`` into ``[x_first, x_last)`` and the integral adds
``Z(x_last)`` per whole period, so a coupling over a shaft that turns many revolutions
stays exact).

A table of mode 3 (*root nodes*) is not a curve: it is the start table of the power-law
Hertz solve of a gap contact (:func:`machdyn.elements.hertz.series_root_nodes`: ``tab_x``
the total deflections ``d_j``, ``tab_y`` the exact contact approaches ``h_j``, ``tab_z``
their powers ``h_j^(n-1)``), read only by that solve, never by :func:`table_lookup`.
"""
from __future__ import annotations

import numpy as np
from numba import njit

__all__ = ["table_lookup", "table_integral", "build_tables", "HELD", "EXTRAPOLATED",
           "PERIODIC", "ROOT_NODES"]

HELD = 0          #: held constant outside the nodes
EXTRAPOLATED = 1  #: extrapolated with the end slopes
PERIODIC = 2      #: one period tabulated, repeated (last x - first x = period)
ROOT_NODES = 3    #: not a curve: (d_j, h_j, h_j^(n-1)) of a Hertz series solve (tab_z given)


@njit(cache=True, _nrt=False)
def _wrap(tab_x, off, n, x):
    """``(x wrapped into [x_first, x_last), number of whole periods)`` of a periodic table
    (a called, not inlined, function: it keeps the inlined kernels small)."""
    x0 = tab_x[off]
    period = tab_x[off + n - 1] - x0
    turns = np.floor((x - x0) / period)
    xw = x - turns * period
    if xw >= tab_x[off + n - 1]:  # rounding at the upper end
        xw -= period
        turns += 1.0
    elif xw < x0:
        xw = x0
    return xw, turns


@njit(cache=True, _nrt=False, inline="always")
def _segment(tab_x, off, n, x):
    """Index i (0 <= i <= n-2) of the segment [x_i, x_{i+1}] used for x.

    Inside the range it is the ``i`` with ``x_i <= x < x_{i+1}``: first guessed by linear
    interpolation of ``x`` between the end nodes and checked against its neighbours (a
    table on an even grid, e.g. every stroke table of paper 1, is found in one step), a
    bisection otherwise; the same ``i`` either way.
    """
    x_lo = tab_x[off]
    x_hi = tab_x[off + n - 1]
    if x <= x_lo:
        return 0
    if x >= x_hi:
        return n - 2
    g = int((x - x_lo) / (x_hi - x_lo) * (n - 1))
    if g > n - 2:
        g = n - 2
    elif g < 0:     # not a number: the bisection below (segment 0, as before)
        g = 0
    if tab_x[off + g] <= x:
        if x < tab_x[off + g + 1]:
            return g
        if g + 2 <= n - 1 and x < tab_x[off + g + 2]:
            return g + 1
    elif g >= 1 and tab_x[off + g - 1] <= x:
        return g - 1
    lo = 0
    hi = n - 1
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if tab_x[off + mid] <= x:
            lo = mid
        else:
            hi = mid
    return lo


@njit(cache=True, _nrt=False, inline="always")
def table_lookup(t, x, tab_off, tab_len, tab_x, tab_y, tab_mode):
    """Value and slope of table ``t`` at ``x``.

    Returns
    -------
    (float, float)
        ``y(x)`` and ``dy/dx`` (0 outside the range for a held table).
    """
    off = tab_off[t]
    n = tab_len[t]
    if n == 1:
        return tab_y[off], 0.0
    if tab_mode[t] == 2:
        x, _ = _wrap(tab_x, off, n, x)
    i = _segment(tab_x, off, n, x)
    x0 = tab_x[off + i]
    x1 = tab_x[off + i + 1]
    y0 = tab_y[off + i]
    y1 = tab_y[off + i + 1]
    slope = (y1 - y0) / (x1 - x0)
    if tab_mode[t] == 0:
        if x <= tab_x[off]:
            return tab_y[off], 0.0
        if x >= tab_x[off + n - 1]:
            return tab_y[off + n - 1], 0.0
    return y0 + slope * (x - x0), slope


@njit(cache=True, _nrt=False, inline="always")
def table_integral(t, x, tab_off, tab_len, tab_x, tab_y, tab_z, tab_mode):
    """Exact integral ``\\int_{x_0}^{x} y(s) ds`` of the piecewise-linear table ``t``.

    Consistent with :func:`table_lookup` outside the range (held, extrapolated or
    periodic: ``turns * Z(x_last) + Z(x wrapped)``).
    """
    off = tab_off[t]
    n = tab_len[t]
    if n == 1:
        return tab_y[off] * (x - tab_x[off])
    if tab_mode[t] == 0:
        if x <= tab_x[off]:
            return tab_y[off] * (x - tab_x[off])
        if x >= tab_x[off + n - 1]:
            return tab_z[off + n - 1] + tab_y[off + n - 1] * (x - tab_x[off + n - 1])
    base = 0.0
    if tab_mode[t] == 2:
        x, turns = _wrap(tab_x, off, n, x)
        base = turns * tab_z[off + n - 1]
    i = _segment(tab_x, off, n, x)
    x0 = tab_x[off + i]
    y0 = tab_y[off + i]
    slope = (tab_y[off + i + 1] - y0) / (tab_x[off + i + 1] - x0)
    d = x - x0
    return base + tab_z[off + i] + y0 * d + 0.5 * slope * d * d


def build_tables(tables):
    """Flatten a list of ``(x, y, mode)`` tables into the kernel arrays.

    Parameters
    ----------
    tables : list of (array_like, array_like, int) or (array_like, array_like, int, array_like)
        Node abscissae (strictly increasing), ordinates and extrapolation mode; a fourth
        item is stored as ``tab_z`` instead of the running integral (mode ``ROOT_NODES``).

    Returns
    -------
    tuple of numpy.ndarray
        ``(tab_off, tab_len, tab_x, tab_y, tab_z, tab_mode)``; with no table, arrays of
        length 1 (a dummy) so the compiled signatures never change.
    """
    if not tables:
        tables = [(np.array([0.0, 1.0]), np.array([0.0, 0.0]), 0)]
    offs, lens, xs, ys, zs, modes = [], [], [], [], [], []
    off = 0
    for x, y, mode, *given_z in tables:
        x = np.asarray(x, float)
        y = np.asarray(y, float)
        if given_z:
            z = np.asarray(given_z[0], float)
        else:
            z = np.concatenate([[0.0], np.cumsum(0.5 * (y[1:] + y[:-1]) * np.diff(x))])
        offs.append(off)
        lens.append(x.size)
        xs.append(x)
        ys.append(y)
        zs.append(z)
        modes.append(int(mode))
        off += x.size
    return (np.array(offs, np.int64), np.array(lens, np.int64), np.concatenate(xs),
            np.concatenate(ys), np.concatenate(zs), np.array(modes, np.int64))
