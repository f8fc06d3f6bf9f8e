"""Figures of a discrepancy diagnosis (``machdyn.diagnose.diagnose``): recording vs model
before/after, the residual scalogram with the located windows and bands, the candidate
ranking. Titles say "[synthetic]" for synthetic recordings."""
from __future__ import annotations

import numpy as np

from . import SYNTHETIC_TAG, new_figure

__all__ = ["plot_fit_before_after", "plot_residual_scalogram", "plot_candidate_ranking",
           "plot_suite_scores", "plot_confusion_matrix", "draw_confusion"]


def _title(text, synthetic):
    return f"{text} {SYNTHETIC_TAG}" if synthetic else text


def plot_fit_before_after(angle_deg, recorded_tsa, before, after, *, unit="", label_after="",
                          synthetic=False):
    """Cycle-averaged recording with the base model and the refitted model (deg, unit)."""
    fig, axes = new_figure(2, 1, figsize=(9, 6), sharex=True)
    axes[0].plot(angle_deg, recorded_tsa, color="k", lw=1.0, label="recording (TSA)")
    axes[0].plot(angle_deg, before, color="tab:red", lw=0.9, label="model before")
    if after is not None:
        axes[0].plot(angle_deg, after, color="tab:blue", lw=0.9, label=f"model after {label_after}")
    axes[0].set_ylabel(f"signal [{unit}]")
    axes[0].legend(loc="upper right")
    axes[1].plot(angle_deg, recorded_tsa - before, color="tab:red", lw=0.8, label="residual before")
    if after is not None:
        axes[1].plot(angle_deg, recorded_tsa - after, color="tab:blue", lw=0.8, label="residual after")
    axes[1].set_xlabel("cycle angle [deg]")
    axes[1].set_ylabel(f"residual [{unit}]")
    axes[1].legend(loc="upper right")
    axes[0].set_title(_title("machdyn demo: diagnosis, recording vs model before/after", synthetic))
    return fig


def plot_residual_scalogram(scalogram, mismatch=None, *, unit="", synthetic=False):
    """|W| of the TSA residual over cycle angle and frequency; windows and bands marked."""
    fig, ax = new_figure(figsize=(9, 4.5))
    mesh = ax.pcolormesh(scalogram.angle_deg, scalogram.frequency_hz, scalogram.magnitude,
                         shading="auto", cmap="viridis")
    fig.colorbar(mesh, ax=ax, label=f"|W| [{unit}]")
    if scalogram.significant.any():
        ax.contour(scalogram.angle_deg, scalogram.frequency_hz, scalogram.significant.astype(float),
                   levels=[0.5], colors="w", linewidths=0.8)
    if mismatch is not None:
        for w in mismatch.windows:
            if w.start_deg is not None:
                ax.axvspan(w.start_deg, min(w.end_deg, 360.0), color="w", alpha=0.12, lw=0)
        for b in mismatch.bands:
            ax.axhline(b.lo_hz, color="tab:orange", lw=0.6, ls="--")
            ax.axhline(b.hi_hz, color="tab:orange", lw=0.6, ls="--")
    ax.set_yscale("log")
    ax.set_xlabel("cycle angle [deg]")
    ax.set_ylabel("frequency [Hz]")
    ax.set_title(_title("machdyn demo: residual scalogram, located windows (shaded) and bands (dashed)",
                        synthetic))
    return fig


def plot_candidate_ranking(labels, heldout_before, heldout_after, bic_delta, *, chosen=None,
                           synthetic=False, top=15):
    """Held-out NRMSE after each candidate's refit (bars) against the base model's (line)."""
    n = min(len(labels), top)
    fig, ax = new_figure(figsize=(9, 0.35 * n + 1.5))
    y = np.arange(n)[::-1]
    colors = ["tab:green" if labels[i] == chosen else "tab:gray" for i in range(n)]
    ax.barh(y, heldout_after[:n], color=colors)
    ax.axvline(float(np.nanmax(heldout_before[:n])) if n else 0, color="tab:red", lw=1,
               label="base model")
    ax.set_yticks(y, [f"{labels[i]}  (dBIC {bic_delta[i]:.0f})" for i in range(n)], fontsize=7)
    ax.set_xlabel("held-out NRMSE [-]")
    ax.legend(loc="upper left", bbox_to_anchor=(1.0, 1.0), fontsize=8)   # clear of the bars
    ax.set_title(_title("machdyn demo: candidate ranking (held-out NRMSE after refit)", synthetic))
    return fig


def plot_suite_scores(names, heldout_before, heldout_after, passed, *, null_text=""):
    """Concealed-effect suite: held-out NRMSE of each case before and after the diagnosis.

    Parameters
    ----------
    names : list of str
        Case names.
    heldout_before, heldout_after : array_like
        Held-out NRMSE (-) of the base model and of the model with the named effect.
    passed : array_like of bool
        Right effect and place and >= 50 % improvement.
    null_text : str
        A line on the null recordings, shown under the title.
    """
    n = len(names)
    fig, ax = new_figure(figsize=(9, 0.42 * n + 1.8))
    y = np.arange(n)[::-1]
    before = np.asarray(heldout_before, float)
    after = np.asarray(heldout_after, float)
    ax.barh(y + 0.18, before, height=0.36, color="tab:gray", label="base model")
    ax.barh(y - 0.18, after, height=0.36,
            color=["tab:green" if ok else "tab:red" for ok in passed],
            label="with the named effect (green: right effect and place, >= 50 % better)")
    ax.plot(0.5 * before, y, "k|", ms=9, label="50 % of the base")
    ax.set_yticks(y, list(names), fontsize=8)
    ax.set_xlabel("held-out NRMSE of the cycle average [-]")
    ax.legend(loc="lower right", fontsize=7)
    title = _title("machdyn: concealed-effect suite over paper 1's model, full vocabulary", True)
    ax.set_title(title + (f"\n{null_text}" if null_text else ""), fontsize=9)
    return fig


def draw_confusion(ax, rows, cols, counts, *, xlabel="answer of the diagnosis (effect named) [-]",
                   ylabel="concealed effect (truth) [-]"):
    """Draw truth x answer counts on ``ax``: a "Blues" image, each non-zero cell annotated
    with its count in black or white, whichever contrasts with the cell's colour.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    rows, cols : list of str
        Truth effects and answers.
    counts : array_like of int, shape (len(rows), len(cols))
    xlabel, ylabel : str

    Returns
    -------
    matplotlib.image.AxesImage
        The image (for a colour bar).
    """
    c = np.asarray(counts, dtype=float).reshape(len(rows), len(cols))
    im = ax.imshow(c, cmap="Blues", vmin=0, vmax=max(1.0, float(c.max())), aspect="auto")
    for i in range(len(rows)):
        for j in range(len(cols)):
            if c[i, j]:
                r, g, b, _ = im.cmap(im.norm(c[i, j]))
                dark = 0.2126 * r + 0.7152 * g + 0.0722 * b < 0.5     # relative luminance
                ax.text(j, i, f"{int(c[i, j])}", ha="center", va="center", fontsize=9,
                        color="white" if dark else "black")
    ax.set_xticks(range(len(cols)), list(cols), rotation=30, ha="right", fontsize=8)
    ax.set_yticks(range(len(rows)), list(rows), fontsize=8)
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    return im


def plot_confusion_matrix(rows, cols, counts, *, title, synthetic=True):
    """Truth effect x named effect counts of a scored suite (cells annotated with counts).

    Parameters
    ----------
    rows : list of str
        Truth effects (the accepted names of each case; ``none`` for nulls).
    cols : list of str
        Answers (effect named, ``ambiguous(...)``, ``no mismatch``, ``not_generated``...).
    counts : list of list of int
        ``counts[i][j]``: cases of truth ``rows[i]`` answered ``cols[j]``.
    title : str
        Title (names the suite and its split); "[synthetic]" is appended if ``synthetic``.
    """
    fig, ax = new_figure(figsize=(1.2 * len(cols) + 3.5, 0.6 * len(rows) + 2.6))
    im = draw_confusion(ax, rows, cols, counts)
    fig.colorbar(im, ax=ax, label="cases [count]")
    ax.set_title(_title(title, synthetic), fontsize=9)
    return fig
