"""Diagnostic controls of the null suite (issue 13 section 5) — NOT registered, run after the result.

The registered nulls (``params/suites/diagnose_nulls_paper1.yaml``) were all false alarms in
their first chunks, so these controls ask *why*, by switching the two ingredients of a null
on and off with everything else as registered (seeds, noise, tones, ADC, detection stage):

* ``perturbed``: the base parameters drawn within their uncertainty (as registered) or exact;
* ``chain``: the recording through the bench's acquisition chain (elliptic anti-alias
  filter at ``antialias_hz``, causal, then decimation; as registered) or an ideal sensor
  (the FD kernel's output at the recording rate, no filter).

They are reported as a diagnosis of the registered result, never in place of it
(``evidence: method_check``, ``criterion_fixed: after_result``).
"""
from __future__ import annotations

import math
import time

import numpy as np

__all__ = ["CONDITIONS", "control_recording", "run_controls"]

#: (name, perturbed, chain)
CONDITIONS = (("exact_ideal", False, False), ("perturbed_ideal", True, False),
              ("exact_chain", False, True), ("perturbed_chain", True, True))


def _ideal_record(suite, truth, rng, label):
    """The registered recording without the acquisition filter: noise, tones, ADC as registered."""
    from machdyn.bench import quantise
    from machdyn.bench._acquisition import _pink
    from machdyn.bench._oos_truth import _channel_parts, _cycle_omega, _fd_signal
    from machdyn.io import Recording
    from ._null_suite import _tones
    acq = suite.acquisition
    fs = float(acq["rate_hz"])
    f_cyc = _cycle_omega(truth) / (2 * math.pi)
    y = _fd_signal(truth, suite, suite.cycles, fs)
    cycle_rms = float(np.sqrt(np.mean(y ** 2)))
    tones = _tones(suite, rng, f_cyc)
    y = y + _pink(rng, y.size, float(suite.noise["rms_relative_to_cycle_rms"]) * cycle_rms,
                  float(suite.noise["alpha"]))
    t = np.arange(y.size) / fs
    amp = float(suite.noise["tone_ratio_to_cycle_rms"]) * cycle_rms
    for f, ph in tones:
        y = y + amp * np.sin(2 * np.pi * f * t + ph)
    y, _, _ = quantise(y, int(acq["adc_bits"]), float(acq["adc_range_m_s2"]))
    dof, _ = _channel_parts(suite)
    return Recording.from_arrays(fs, {"signal": y}, quantities={"signal": suite.channel.split(".")[1]},
                                 dofs={"signal": dof}, synthetic=True, speed_hz=f_cyc,
                                 source=f"machdyn null-suite control {label} (ideal sensor)")


def control_recording(suite, k: int, perturbed: bool, chain: bool):
    """Null ``k``'s recording with the perturbation and/or the chain switched off.

    The random stream is the registered one (``default_rng([seed_start, k])``, the
    perturbation drawn first in every condition), so ``perturbed=True, chain=True`` is the
    registered null ``k`` itself, bit for bit.
    """
    from ._null_suite import _paper1, _record, draw_perturbation, perturbed_model
    rng = np.random.default_rng([suite.seed_start, int(k)])
    z = draw_perturbation(suite, rng)
    base = _paper1(suite)
    truth = perturbed_model(suite, z, base) if perturbed else base
    label = f"null {k} perturbed={perturbed} chain={chain}"
    rec = _record(suite, truth, rng, label)[0] if chain else _ideal_record(suite, truth, rng, label)
    return base, rec


def run_controls(suite, indices, conditions=CONDITIONS, *, band_hz=None, log=None) -> list:
    """Detection stage (as registered; ``band_hz`` passed to diagnose if given, an
    exploratory narrower band of interest) on each condition x null index; one row each."""
    from machdyn.diagnose import diagnose
    rows = []
    for name, pert, chain in conditions:
        for k in indices:
            t0 = time.perf_counter()
            base, rec = control_recording(suite, k, pert, chain)
            res = diagnose(base, rec, max_steps=0, seed=suite.diagnose_seed,
                           false_alarm_rate=suite.alpha, progress=False, figures=False,
                           band_hz=band_hz)
            mm = res.report.get("mismatch") or {}
            rows.append({"condition": name if band_hz is None else f"{name}_band{band_hz:g}Hz",
                         "band_hz": band_hz, "perturbed": pert, "chain": chain, "k": int(k),
                         "verdict": res.verdict,
                         "false_alarm": res.verdict != "no_significant_mismatch",
                         "p_value": mm.get("p_value"), "bands_hz": mm.get("bands_hz"),
                         "seconds": time.perf_counter() - t0})
            if log:
                log(f"{name} {k}: {res.verdict}", flush=True)
    return rows


def _main(argv=None) -> int:
    import argparse
    import json
    from machdyn.io.atomic import atomic_write_text
    from machdyn.paths import resolve
    from ._null_scores import SCORE_DIR
    from ._null_suite import load_null_suite
    from machdyn.studies._score_store import git_output as _git, json_clean as _clean
    ap = argparse.ArgumentParser(description="null-suite controls (not registered)")
    ap.add_argument("--band-hz", type=float, default=None, help="diagnose band_hz (exploratory)")
    ap.add_argument("--n", type=int, default=20)
    ap.add_argument("--conditions", default="exact_ideal,perturbed_ideal,exact_chain")
    a = ap.parse_args(argv)
    suite = load_null_suite()
    conds = [c for c in CONDITIONS if c[0] in a.conditions.split(",")]
    rows = run_controls(suite, range(a.n), conds, band_hz=a.band_hz, log=print)
    out = {"what": "controls (not registered; run after the registered result)",
           "evidence": "method_check", "criterion_fixed": "after_result",
           "commit": _git("rev-parse", "HEAD"), "indices": list(range(a.n)), "band_hz": a.band_hz, "rows": _clean(rows)}
    from pathlib import Path
    name = "controls_v1.json" if a.band_hz is None else f"controls_band{a.band_hz:g}Hz_v1.json"
    atomic_write_text(Path(resolve(SCORE_DIR)) / name, json.dumps(out, indent=1))
    return 0


if __name__ == "__main__":
    import sys
    sys.exit(_main())


def kernel_output_rate_difference(suite, rate_a_hz=20000.0, rate_b_hz=40000.0, n_cycles=4,
                                  bands_hz=((0, 500), (500, 2000), (2000, 5000), (5000, 8000))):
    """Relative difference of the base model's settled channel simulated at two output rates.

    The compiled kernel picks its step and output block from the output rate, so the same
    model gives slightly different signals at different rates; the diagnoser predicts at its
    own rate. Returns ``{"rms": rel, "bands": {(lo, hi): rel}}`` with ``rel`` =
    ``||Y_a - Y_b|| / ||Y_a||`` over the band (rate b decimated to rate a by
    ``scipy.signal.resample_poly``, i.e. anti-aliased; ``rate_b`` must be an integer
    multiple of ``rate_a``). (Until 2026-12-17 every ``rate_b/rate_a``-th sample was taken
    instead, which folded the 10-20 kHz content into the bands and inflated the figures.)
    How far either is from the converged solution is another question:
    ``benchmarks/step_convergence.py``.
    """
    from scipy.signal import resample_poly
    from machdyn.bench._oos_truth import _fd_signal
    from ._null_suite import _paper1
    step = int(round(rate_b_hz / rate_a_hz))
    base = _paper1(suite)
    a = _fd_signal(base, suite, n_cycles, rate_a_hz)
    b = resample_poly(_fd_signal(base, suite, n_cycles, rate_b_hz), 1, step)[:a.size]
    A, B = np.fft.rfft(a), np.fft.rfft(b)
    fr = np.fft.rfftfreq(a.size, 1.0 / rate_a_hz)
    out = {"rms": float(np.sqrt(np.mean((a - b) ** 2) / np.mean(a ** 2))), "bands": {}}
    for lo, hi in bands_hz:
        m = (fr >= lo) & (fr < hi)
        out["bands"][(lo, hi)] = float(np.sqrt(np.sum(np.abs(A[m] - B[m]) ** 2) / np.sum(np.abs(A[m]) ** 2)))
    return out
