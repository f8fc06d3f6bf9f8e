"""Figures of a discrepancy diagnosis (``machdyn.diagnose.diagnose``): recording vs model
before/after, the residual scalogram with the located windows and bands, the candidate
ranking. Titles say "[synthetic]" for synthetic recordings."""
from __future__ import annotations

import numpy as np

from . import SYNTHETIC_TAG, new_figure

__all__ = ["plot_fit_before_after", "plot_residual_scalogram", "plot_candidate_ranking"]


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
    ax.legend(loc="lower right")
    ax.set_title(_title("machdyn demo: candidate ranking (held-out NRMSE after refit)", synthetic))
    return fig
