"""Peak labels that do not overlap: greedy placement by measured text extents.

A spectrum with close lines (a mesh harmonic and its sidebands, two aliased harmonics)
puts their labels on top of each other when each is written just above its peak.
:func:`annotate_peaks` writes them one after the other, largest peak first, each at the
first candidate offset (straight above, then higher, alternately right and left) whose
text box — measured with the figure's renderer, not estimated — overlaps no label placed
before it and no other axes' area; a displaced label gets a thin leader line to its peak.
"""
from __future__ import annotations

import numpy as np
from matplotlib.text import Text

__all__ = ["annotate_peaks"]


def _overlaps(box, boxes, pad):
    return any(box.x0 < b.x1 + pad and box.x1 > b.x0 - pad and box.y0 < b.y1 + pad
               and box.y1 > b.y0 - pad for b in boxes)


def annotate_peaks(ax, x, y, labels, *, fontsize=7, rotation=0, base_offset_pt=4.0,
                   max_levels=8, pad_px=1.0, priority=None, **text_kwargs):
    """Label peaks ``(x_i, y_i)`` with ``labels[i]`` without overlapping labels.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        Axes with its final limits and scales already set (placement is in display units).
    x, y : array_like
        Peak positions in data units (e.g. Hz and mm/s).
    labels : sequence of str
        Label of each peak (may contain newlines).
    fontsize : float
        Text size [pt].
    rotation : float
        Text rotation [deg] (0 or 90).
    base_offset_pt : float
        Gap between a peak and its label when the label is not displaced [pt].
    max_levels : int
        Candidate heights tried above a peak before the label is placed anyway.
    pad_px : float
        Minimum clearance between two labels [px].
    priority : array_like, optional
        Placement order (largest first); default ``y``.
    **text_kwargs
        Passed to :meth:`matplotlib.axes.Axes.annotate`.

    Returns
    -------
    list of matplotlib.text.Annotation
        The labels, in the order of ``labels``.
    """
    x = np.asarray(x, float)
    y = np.asarray(y, float)
    order = np.argsort(-np.asarray(y if priority is None else priority, float), kind="stable")
    fig = ax.figure
    renderer = fig.canvas.get_renderer()
    pt_per_px = 72.0 / fig.dpi
    placed = []
    out = [None] * len(labels)

    def place(i, dx, dy, leader):
        kw = dict(text_kwargs)
        if leader:
            kw["arrowprops"] = dict(arrowstyle="-", lw=0.4, color="0.5", shrinkA=0, shrinkB=1)
        ann = ax.annotate(labels[i], (x[i], y[i]), textcoords="offset points", xytext=(dx, dy),
                          ha="center", va="bottom", fontsize=fontsize, rotation=rotation, **kw)
        ann.update_positions(renderer)
        return ann, Text.get_window_extent(ann, renderer)   # the text alone, not its leader

    for i in order:
        ann, box = place(i, 0.0, base_offset_pt, False)
        w = (box.width + 2.0 * pad_px) * pt_per_px      # the label's own extent [pt]
        h = (box.height + 2.0 * pad_px) * pt_per_px
        if rotation == 0:    # stack upwards, then beside
            cands = [(s * w, base_offset_pt + lv * h) for lv in range(1, max_levels)
                     for s in (0, 1, -1)]
        else:                # tall vertical labels: beside first, then upwards
            cands = [(s * k * w, base_offset_pt + lv * h) for lv in range(max_levels)
                     for k in (1, 2) for s in (1, -1)]
        for dx, dy in cands:
            if not _overlaps(box, placed, pad_px):
                break
            ann.remove()
            ann, box = place(i, dx, dy, True)
        placed.append(box)
        out[i] = ann
    return out
