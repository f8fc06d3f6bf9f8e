"""Piecewise-linear lookup tables flattened into arrays (compiled-kernel friendly).

A table ``t`` occupies ``tab_x[off:off+n]``, ``tab_y[off:off+n]`` with ``off =
tab_off[t]``, ``n = tab_len[t]``; ``tab_z`` holds the exact running integral
``Z(x) = \\int_{x_0}^{x} y dx`` at the nodes (piecewise-quadratic between nodes), used
for a coupling ``Y = \\int T dx`` and for the energy of a tabulated force-deflection
curve. Outside the node range a table is held constant (``mode 0``: T, k(s), N(s)) or
extrapolated with its end slope (``mode 1``: force-deflection curves).
"""
from __future__ import annotations

import numpy as np
from numba import njit

__all__ = ["table_lookup", "table_integral", "build_tables"]


@njit(cache=True, _nrt=False, inline="always")
def _segment(tab_x, off, n, x):
    """Index i (0 <= i <= n-2) of the segment [x_i, x_{i+1}] used for x."""
    if x <= tab_x[off]:
        return 0
    if x >= tab_x[off + n - 1]:
        return n - 2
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

    Consistent with :func:`table_lookup` outside the range (held or extrapolated).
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
    i = _segment(tab_x, off, n, x)
    x0 = tab_x[off + i]
    y0 = tab_y[off + i]
    slope = (tab_y[off + i + 1] - y0) / (tab_x[off + i + 1] - x0)
    d = x - x0
    return tab_z[off + i] + y0 * d + 0.5 * slope * d * d


def build_tables(tables):
    """Flatten a list of ``(x, y, mode)`` tables into the kernel arrays.

    Parameters
    ----------
    tables : list of (array_like, array_like, int)
        Node abscissae (strictly increasing), ordinates and extrapolation mode.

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
    for x, y, mode in tables:
        x = np.asarray(x, float)
        y = np.asarray(y, float)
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
