"""Figure helpers — the only layer of machdyn that imports matplotlib.

Every figure is saved through :func:`save_figure`: PNG (for the report and README) plus
SVG (vector use), each written atomically, and the figure is closed afterwards so long
runs do not accumulate open figures.
"""
from __future__ import annotations

import os
from pathlib import Path

import matplotlib

if os.environ.get("MPLBACKEND") is None and "ipykernel" not in str(
        matplotlib.get_backend()).lower():  # headless by default, keep inline in Jupyter
    matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from ..io.atomic import atomic_path  # noqa: E402

__all__ = ["save_figure", "new_figure", "SYNTHETIC_TAG"]

#: Text every figure of synthetic (virtual-bench or generated) data carries in its title.
SYNTHETIC_TAG = "[synthetic]"

_RC = {
    "figure.dpi": 100,
    "savefig.dpi": 130,
    "axes.grid": True,
    "grid.alpha": 0.3,
    "axes.titlesize": 11,
    "axes.labelsize": 10,
    "legend.fontsize": 8,
    "svg.hashsalt": "machdyn",      # deterministic SVG ids
}


def new_figure(nrows: int = 1, ncols: int = 1, *, figsize=(8.0, 4.5), **kwargs):
    """``plt.subplots`` with machdyn's style applied (grid, sizes, deterministic SVG).

    Returns
    -------
    fig, axes
        As :func:`matplotlib.pyplot.subplots`.
    """
    with plt.rc_context(_RC):
        fig, axes = plt.subplots(nrows, ncols, figsize=figsize, constrained_layout=True,
                                 **kwargs)
    return fig, axes


#: Artists with more elements than this are rasterised inside the SVG (vector text and axes
#: stay vector); a scalogram as 400 x 20 000 vector quads would make a 75 MB SVG.
_DENSE_ELEMENTS = 20_000


def _rasterize_dense_artists(fig) -> None:
    from matplotlib.collections import Collection, QuadMesh
    from matplotlib.image import AxesImage
    from matplotlib.lines import Line2D

    for ax in fig.axes:
        for art in ax.get_children():
            if isinstance(art, (QuadMesh, AxesImage)):
                art.set_rasterized(True)
            elif isinstance(art, Collection) and len(art.get_paths()) > _DENSE_ELEMENTS:
                art.set_rasterized(True)
            elif isinstance(art, Line2D) and len(art.get_xdata()) > _DENSE_ELEMENTS:
                art.set_rasterized(True)


def save_figure(fig, output_dir: str | os.PathLike, name: str, *, svg: bool = True,
                close: bool = True) -> Path:
    """Save ``fig`` as ``<output_dir>/<name>.png`` (and ``.svg``), atomically.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
        The figure. It should carry a title naming the paper figure (or "machdyn demo")
        and labelled axes with units — checked loosely: a figure without any title or
        suptitle raises ``ValueError``.
    output_dir : path-like
        Folder (created when missing). Use :func:`machdyn.paths.resolve` for repo-relative
        folders.
    name : str
        File stem, without suffix.
    svg : bool
        Also write an SVG next to the PNG.
    close : bool
        Close the figure afterwards.

    Returns
    -------
    Path
        Path of the PNG.
    """
    has_title = bool(fig._suptitle is not None and fig._suptitle.get_text()) or any(
        ax.get_title() for ax in fig.axes)
    if not has_title:
        raise ValueError(f"figure '{name}' has no title: name the paper figure "
                         "(e.g. 'Fig. 3 — ...') or 'machdyn demo — ...'")
    _rasterize_dense_artists(fig)
    out = Path(output_dir)
    out.mkdir(parents=True, exist_ok=True)
    png = out / f"{name}.png"
    with plt.rc_context(_RC):
        with atomic_path(png) as tmp:
            fig.savefig(tmp, format="png", metadata={"Software": "machdyn"})
        if svg:
            with atomic_path(out / f"{name}.svg") as tmp:
                fig.savefig(tmp, format="svg", metadata={"Date": None})
    if close:
        plt.close(fig)
    return png
