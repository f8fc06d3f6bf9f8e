"""``unmodelled_mode``: a resonance the model lacks (paper 1's measured 275-290 Hz).

Physics: a structural mode the lumped model does not contain (a flexibly mounted part, a
frame or case mode) adds a natural frequency that does not move with the speed: the
recording then has response at a fixed frequency that the model lacks, excited by every
impact of the cycle (Dalpiaz & Maggiore 1992, Sec. 4: the measured spectra show a
resonance at 275-290 Hz that the model lacks). It is modelled as a single-dof resonator
*split off* the host dof: modal mass ``m_a = mu m_host`` taken out of the host (``m_host
-> (1 - mu) m_host``) on a spring-damper ``k_a = m_a (2 pi f_a)^2``, ``c_a = 2 zeta m_a
2 pi f_a`` — the modal-mass representation of a local mode at a measurement point (Ewins
2000, Sec. 2.6). The split conserves the host's total (rigid-body) mass, which the lumped
model already has right — a lumped mass is the mass of the whole body, including the
part that resonates — so the quasi-static response the model matches is unchanged and
only the dynamics near and above ``f_a`` move (the host's own modes shift by the part's
effective mass ``m_a r^2 / (1 - r^2)``, ``r = f / f_a``).

Places: every dof times every band where the recording has significantly more content
than the model (:attr:`Mismatch.excess_peaks`: a missing resonance *adds* response; this
finds it even when a larger shifted-mode residual makes the located band span the whole
spectrum), plus every located narrow band (width <= 9 orders). The band frequency is the
initial ``f_a``, its bounds the band widened by 20 % and 10 % of ``f_a``. Fitted:
``f_a``, the mass ratio ``mu`` and the damping ratio ``zeta``. Fingerprint: fraction of
the recording's excess power over the model (``max(|R_k| - |S_k|, 0)^2`` of the TSAs)
within +-2 orders of the band's centre (of the residual power when only the residual is
given).
"""
from __future__ import annotations

import numpy as np

from machdyn.models.model import Dof, Element

from .base import Hypothesis, Param, Place, band_limit

__all__ = ["UnmodelledMode"]


def _narrow_bands(mismatch, max_width_orders=9):
    """(lo_hz, hi_hz, peak_hz) of the candidate resonance bands of a mismatch (no duplicates)."""
    out = []
    if mismatch is None:
        return out
    for b in getattr(mismatch, "excess_peaks", ()):
        out.append((float(b.lo_hz), float(b.hi_hz), float(b.peak_hz)))
    for b in mismatch.bands:
        if b.lo_order is None or b.hi_order - b.lo_order + 1 <= max_width_orders:
            out.append((float(b.lo_hz), float(b.hi_hz), float(b.peak_hz)))
    if not out:
        # no excess anywhere and only broad bands: the broad band's peak order (a mode the
        # model lacks would add response, so this is the weakest candidate)
        f0 = (mismatch.cycle_frequency_hz or 1.0)
        for b in mismatch.bands[:1]:
            out.append((b.peak_hz - 2 * f0, b.peak_hz + 2 * f0, float(b.peak_hz)))
    uniq = []
    for band in out:
        if all(abs(band[2] - u[2]) > 1e-9 for u in uniq):
            uniq.append(band)
    return uniq


class UnmodelledMode(Hypothesis):
    """An extra resonance: a modal mass split off a dof on a spring-damper."""

    effect = "unmodelled_mode"
    #: the coarse grid scans (f_a, mu): the frequency and the modal mass set where the
    #: resonance is and how far it pulls the host's own modes; zeta is refined by least squares
    coarse_parameters = (0, 1)
    physics = "single-dof resonator (modal mass split off a dof, f_a, zeta; Ewins 2000, Sec. 2.6)"

    def places(self, model, mismatch=None, sim=None):
        out = []
        for lo, hi, _pk in _narrow_bands(mismatch):
            for d in model.dofs:
                if d.id.startswith("diag_mode"):
                    continue
                out.append(Place(dofs=(d.id,), band_hz=(lo, hi)))
        return out

    def parameters(self, model, where, sim=None):
        lo, hi = where.band_hz
        f0 = 0.5 * (lo + hi)
        return [Param("mode_frequency", f0, max(lo - 0.2 * (hi - lo) - 0.1 * f0, 0.3 * f0),
                      hi + 0.2 * (hi - lo) + 0.1 * f0, "Hz",
                      description="natural frequency f_a of the added mode"),
                Param("mode_mass_ratio", 0.05, 1e-4, 0.5, "1", log=True,
                      description=f"modal mass split off {where.dofs[0]} / its mass"),
                Param("mode_damping_ratio", 0.02, 2e-3, 0.3, "1", log=True,
                      description="damping ratio zeta of the added mode")]

    def apply(self, model, where, params):
        host = where.dofs[0]
        mass = model.dof(host).mass
        m_a = float(params["mode_mass_ratio"]) * mass
        om = 2 * np.pi * float(params["mode_frequency"])
        new = f"diag_mode_{host}"
        kind = model.dof(host).kind
        return model.with_params(host, mass=mass - m_a).with_dof(Dof(new, kind, m_a),
                              Element(f"{new}_spring", "spring_damper", host, new,
                                      {"stiffness": m_a * om * om,
                                       "damping": 2 * float(params["mode_damping_ratio"]) * m_a * om}))

    def signature(self, alignment, mismatch, model, sim, where):
        lo = int(alignment.analysis_orders.min())
        rec = getattr(alignment, "recorded_tsa", None)
        mod = getattr(alignment, "simulated_tsa", None)
        if rec is not None and mod is not None:
            # the recording's excess over the model: a missing resonance adds response
            ex = (np.abs(np.fft.rfft(band_limit(rec, alignment.max_order, lo)))
                  - np.abs(np.fft.rfft(band_limit(mod, alignment.max_order, lo))))
            p = np.clip(ex, 0.0, None) ** 2
        else:
            r = band_limit(alignment.residual_tsa, alignment.max_order, lo)
            p = np.abs(np.fft.rfft(r)) ** 2
        if p.sum() == 0:
            return 0.0
        k0 = int(round(0.5 * sum(where.band_hz) / alignment.cycle_frequency_hz))
        return float(p[max(k0 - 2, 0):k0 + 3].sum() / p.sum())

    def describe(self, where, params, sim=None):
        return (f"an unmodelled mode on {where.dofs[0]}: a resonator of uncoupled frequency "
                f"{params['mode_frequency']:.0f} Hz carrying {100 * params['mode_mass_ratio']:.0f} % "
                f"of its mass (the recording has more response than the model near "
                f"{0.5 * (where.band_hz[0] + where.band_hz[1]):.0f} Hz)")
