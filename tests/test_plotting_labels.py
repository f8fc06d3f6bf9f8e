"""annotate_peaks: labels of close peaks do not overlap (measured text extents)."""
from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

import numpy as np
import pytest
from matplotlib.text import Text

from machdyn.plotting import new_figure
from machdyn.plotting.labels import annotate_peaks


def _boxes(anns):
    r = anns[0].figure.canvas.get_renderer()
    for a in anns:
        a.update_positions(r)
    return [Text.get_window_extent(a, r) for a in anns]     # the text boxes


def _overlapping_pairs(boxes):
    return [(i, j) for i in range(len(boxes)) for j in range(i + 1, len(boxes))
            if boxes[i].overlaps(boxes[j])]


@pytest.mark.parametrize("rotation", [0, 90])
def test_labels_of_close_peaks_do_not_overlap(rotation):
    # a mesh line with its sidebands 1 % of the axis apart: written straight above their
    # peaks (the old placement) the labels overlap
    x = np.array([100.0, 101.0, 102.0, 103.0, 150.0, 151.5])
    y = np.array([1.0, 0.5, 0.8, 0.3, 0.6, 0.6])
    labels = [f"GMF{i}x1\n(123{i} Hz)" if rotation == 0 else f"GMF{i}x1+1xf_s{i}" for i in range(6)]
    fig, ax = new_figure(1, 1)
    ax.semilogy(x, y, "o")
    ax.set_xlim(0, 200)
    ax.set_ylim(1e-3, 1e3)
    naive = [ax.annotate(lab, (xi, yi), textcoords="offset points", xytext=(0, 4), ha="center",
                         fontsize=7, rotation=rotation) for xi, yi, lab in zip(x, y, labels)]
    assert _overlapping_pairs(_boxes(naive))          # the problem is real
    for a in naive:
        a.remove()
    anns = annotate_peaks(ax, x, y, labels, rotation=rotation)
    assert len(anns) == len(labels)
    assert _overlapping_pairs(_boxes(anns)) == []
    # an isolated peak keeps its label straight above it
    far = annotate_peaks(ax, [190.0], [1e-2], ["alone"], rotation=rotation)[0]
    assert far.xyann == (0.0, 4.0)
