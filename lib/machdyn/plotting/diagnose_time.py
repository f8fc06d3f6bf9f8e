"""Figures of a diagnosis of a record without a cycle (``machdyn.diagnose`` on a recording
with no speed/tach): recording vs model before and after over time, the residual's
short-time spectra with the located windows and bands marked, the candidate ranking.

Titles start with the result's ``titles`` text (e.g. ``"measured (EMPS benchmark)"``) and
say "[synthetic]" for synthetic recordings."""
from __future__ import annotations

import numpy as np

from . import SYNTHETIC_TAG, new_figure, save_figure

__all__ = ["plot_time_fit", "plot_time_residual_spectrogram", "plot_time_ranking",
           "time_diagnosis_figures"]


def _title(prefix, text, synthetic):
    t = f"{prefix}: {text}" if prefix else f"machdyn ({'synthetic' if synthetic else 'measured'}): {text}"
    return f"{t} {SYNTHETIC_TAG}" if synthetic else t


def plot_time_fit(time_s, recorded, before, after, *, unit="", prefix="", synthetic=False,
                  zoom_s=None, label_after="model after", quantity="compared channel"):
    """Band-limited recording, refitted base model and final model over time (s, unit).

    Top: the whole record; bottom: a zoom (``zoom_s`` = (t0, t1), default the first 10 %)
    with the residuals before and after."""
    fig, axes = new_figure(2, 1, figsize=(10, 6.5))
    ax = axes[0]
    ax.plot(time_s, recorded, color="k", lw=0.7, label="recording (band-limited)")
    ax.plot(time_s, before, color="tab:red", lw=0.6, label="base model (refitted)")
    if after is not None:
        ax.plot(time_s, after, color="tab:green", lw=0.6, label=label_after)
    ax.set_xlabel("time [s]")
    ax.set_ylabel(f"{quantity} [{unit}]")
    ax.legend(loc="upper right", fontsize=8)
    ax.set_title(_title(prefix, "recording vs model before and after", synthetic))
    t0, t1 = zoom_s or (time_s[0], time_s[0] + 0.1 * (time_s[-1] - time_s[0]))
    m = (time_s >= t0) & (time_s <= t1)
    ax = axes[1]
    ax.plot(time_s[m], recorded[m] - before[m], color="tab:red", lw=0.7, label="residual before")
    if after is not None:
        ax.plot(time_s[m], recorded[m] - after[m], color="tab:green", lw=0.7,
                label="residual after")
    ax.set_xlabel("time [s]")
    ax.set_ylabel(f"residual [{unit}]")
    ax.legend(loc="upper right", fontsize=8)
    ax.set_title(f"zoom {t0:.2f}-{t1:.2f} s", fontsize=9)
    return fig


def plot_time_residual_spectrogram(mismatch, *, unit="", prefix="", synthetic=False):
    """Short-time PSD of the residual (dB re the measurement-noise floor) with the located
    windows (white bars) and bands (dashed lines); right: Welch PSD and the floor."""
    ex = mismatch.extra
    fig, axes = new_figure(1, 2, figsize=(11, 4.5), gridspec_kw={"width_ratios": [3, 1]})
    ax = axes[0]
    t, f, p = ex["segment_times_s"], ex["stft_freq_hz"], ex["stft"]
    # the floor is white (a constant) or coloured (with the noise carried in by the drives)
    floor = np.broadcast_to(np.asarray(ex["psd_floor"], float), np.shape(ex["psd_hz"]))
    db = 10 * np.log10(np.maximum(p.T / np.interp(f, ex["psd_hz"], floor)[:, None], 1e-3))
    mesh = ax.pcolormesh(t, f, db, shading="auto", cmap="viridis")
    fig.colorbar(mesh, ax=ax, label="PSD / noise floor [dB]")
    for w in mismatch.windows:
        ax.axvspan(w.start_s, w.end_s, ymin=0.97, ymax=1.0, color="w")
    for b in mismatch.bands:
        for edge in (b.lo_hz, b.hi_hz):
            ax.axhline(edge, color="w", ls="--", lw=0.6)
    ax.set_xlabel("time [s]")
    ax.set_ylabel("frequency [Hz]")
    ax.set_title(_title(prefix, "residual short-time spectra", synthetic))
    ax = axes[1]
    fr, ps = ex["psd_hz"], ex["psd"]
    keep = (fr > 0) & (fr <= f.max())
    ax.semilogx(ps[keep], fr[keep], color="k", lw=0.8, label="residual (Welch)")
    ax.semilogx(floor[keep], fr[keep], color="tab:red", lw=1, label="noise floor")
    for b in mismatch.bands:
        if b.lo_order is None:
            ax.axhline(b.peak_hz, color="tab:orange", lw=0.8, ls=":")
    ax.set_xlabel(f"PSD [{unit}^2/Hz]")
    ax.set_ylabel("frequency [Hz]")
    ax.legend(loc="upper right", fontsize=7)
    return fig


def plot_time_ranking(labels, heldout_before, heldout_after, bic_delta, *, chosen=None,
                      prefix="", synthetic=False, top=15):
    """Held-out NRMSE after each candidate's refit (bars) against the base model's (line)."""
    n = min(len(labels), top)
    fig, ax = new_figure(figsize=(9, 0.35 * n + 1.5))
    y = np.arange(n)[::-1]
    colors = ["tab:green" if labels[i] == chosen else "tab:gray" for i in range(n)]
    ax.barh(y, heldout_after[:n], color=colors)
    if n:
        ax.axvline(float(np.nanmax(heldout_before[:n])), color="tab:red", lw=1,
                   label="base model (refitted)")
    ax.set_yticks(y, [f"{labels[i]}  (dBIC {bic_delta[i]:.0f})" for i in range(n)], fontsize=7)
    ax.set_xlabel("held-out raw-sample NRMSE [-]")
    ax.legend(loc="upper left", bbox_to_anchor=(1.0, 1.0), fontsize=8)   # clear of the bars
    ax.set_title(_title(prefix, "candidate ranking, first step", synthetic))
    return fig


def time_diagnosis_figures(result, out) -> dict:
    """Draw and save (PNG + SVG) the three figures of a TimeDiagnosisResult into ``out``."""
    d = result.data
    syn = bool(result.report.get("recording", {}).get("synthetic"))
    unit = result.report.get("recording", {}).get("unit", "")
    prefix = result.titles
    t = np.arange(d.recorded.size) / d.predictor.fs_hz
    s = d.scored
    accepted = [st for st in result.steps if st.decision.best is not None]
    final = result.final_prediction if accepted else None
    figs = {}
    fig = plot_time_fit(t[s], d.recorded[s], result.base.predicted[s],
                        None if final is None else final[s], unit=unit, prefix=prefix,
                        synthetic=syn,
                        quantity=f"channel '{result.report.get('recording', {}).get('channel', '')}'",
                        label_after="model after: " + " + ".join(st.decision.best.effect
                                                                 for st in accepted))
    figs["fig_fit"] = save_figure(fig, out, "diagnose_fit")
    figs["fig_spectrogram"] = save_figure(
        plot_time_residual_spectrogram(result.mismatch, unit=unit, prefix=prefix, synthetic=syn),
        out, "diagnose_residual_spectra")
    if result.steps and result.steps[0].decision.ranked:
        r = [f for f in result.steps[0].decision.ranked if f.error is None]
        chosen = result.steps[0].decision.best.label if result.steps[0].decision.best else None
        figs["fig_ranking"] = save_figure(plot_time_ranking(
            [f.label for f in r], np.array([f.heldout_nrmse_before for f in r]),
            np.array([f.heldout_nrmse_after for f in r]), np.array([f.bic_delta for f in r]),
            chosen=chosen, prefix=prefix, synthetic=syn), out, "diagnose_ranking")
    return figs
