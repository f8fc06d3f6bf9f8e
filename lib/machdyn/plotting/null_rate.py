"""Figures of a false-alarm study: the rate against each perturbation's size, an outcome table."""
from __future__ import annotations

import math

import numpy as np

from . import SYNTHETIC_TAG, new_figure

__all__ = ["plot_rate_vs_perturbation", "plot_outcome_table"]


def plot_rate_vs_perturbation(names, sizes, flags, *, size_unit="% of value", n_bins=4,
                              uncertainties=None, title="", interval=None, synthetic=True):
    """False-alarm rate against the size of each perturbation, one panel per parameter.

    Parameters
    ----------
    names : sequence of str
        Parameter names (panels).
    sizes : array_like, shape (n_null, n_param)
        Each null's perturbation of each parameter (signed), ``size_unit``.
    flags : array_like of bool, shape (n_null,)
        False alarm of each null.
    n_bins : int
        Bins of |size| per panel (equal counts).
    uncertainties : sequence of float, optional
        Each parameter's stated uncertainty (drawn as a dashed line), ``size_unit``.
    interval : callable, optional
        ``interval(k, n) -> (lo, hi)`` (e.g. Clopper-Pearson) for error bars.
    """
    sizes = np.abs(np.asarray(sizes, float))
    flags = np.asarray(flags, bool)
    n = len(names)
    ncol = 6
    nrow = int(math.ceil(n / ncol))
    fig, axes = new_figure(nrow, ncol, figsize=(2.4 * ncol, 2.2 * nrow + 0.6), sharey=True)
    axes = np.atleast_1d(axes).ravel()
    for j, name in enumerate(names):
        ax = axes[j]
        x = sizes[:, j]
        edges = np.quantile(x, np.linspace(0, 1, n_bins + 1))
        idx = np.clip(np.searchsorted(edges, x, side="right") - 1, 0, n_bins - 1)
        mids, rates, lo, hi = [], [], [], []
        for b in range(n_bins):
            m = idx == b
            if not m.any():
                continue
            k, nn = int(flags[m].sum()), int(m.sum())
            mids.append(float(np.mean(x[m])))
            rates.append(k / nn)
            if interval is not None:
                a, c = interval(k, nn)
                lo.append(k / nn - a)
                hi.append(c - k / nn)
        yerr = np.array([lo, hi]) if interval is not None else None
        ax.errorbar(mids, rates, yerr=yerr, fmt="o-", ms=3, lw=1, capsize=2, color="tab:red")
        if uncertainties is not None:
            ax.axvline(float(uncertainties[j]), color="0.5", ls="--", lw=0.8)
        ax.set_title(name, fontsize=9)
        ax.set_ylim(-0.05, 1.05)
        ax.tick_params(labelsize=7)
        if j % ncol == 0:
            ax.set_ylabel("false-alarm rate [1]", fontsize=8)
        if j >= n - ncol:
            ax.set_xlabel(f"|perturbation| [{size_unit}]", fontsize=8)
    for ax in axes[n:]:
        ax.set_visible(False)
    fig.suptitle(f"{title} {SYNTHETIC_TAG}" if synthetic else title, fontsize=10)
    return fig


def plot_outcome_table(header, rows, *, title="", synthetic=True):
    """A table of cases and outcomes (strings) as a figure."""
    fig, ax = new_figure(figsize=(11, 0.3 * (len(rows) + 1) + 0.5))
    ax.axis("off")
    tab = ax.table(cellText=[[str(c) for c in r] for r in rows], colLabels=list(header),
                   loc="center", cellLoc="left")
    tab.auto_set_font_size(False)
    tab.set_fontsize(7)
    tab.auto_set_column_width(list(range(len(header))))
    tab.scale(1.0, 1.2)
    fig.suptitle(f"{title} {SYNTHETIC_TAG}" if synthetic else title, fontsize=10)
    return fig
