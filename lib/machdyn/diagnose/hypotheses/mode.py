"""``unmodelled_mode``: a resonance the model lacks (paper 1's measured 275-290 Hz).

Physics: a structural mode the lumped model does not contain (a frame or case mode) adds a
natural frequency that does not move with the speed: in the residual it is a narrow band
at a fixed frequency, excited by every impact of the cycle (Dalpiaz & Maggiore 1992, Sec.
4: the measured spectra show a resonance at 275-290 Hz that the model lacks). It is
modelled as a single-dof resonator (modal mass ``m_a = mu m_host`` on a spring-damper
``k_a = m_a (2 pi f_a)^2``, ``c_a = 2 zeta m_a 2 pi f_a``) attached to a host dof: the
host then shows two modes around ``f_a`` (the coupled pair) — the modal-mass
representation of an unmodelled mode at a measurement point (Ewins 2000, Sec. 2.6).

Places: every dof times every located narrow band (width <= 9 orders; the band
frequency is the initial ``f_a``, its bounds the band widened by 20 %). Fitted:
``f_a``, the mass ratio ``mu`` and the damping ratio ``zeta``. Fingerprint: fraction of
the residual power within +-2 orders of the band's peak.
"""
from __future__ import annotations

import numpy as np

from machdyn.models.model import Dof, Element

from .base import Hypothesis, Param, Place, band_limit

__all__ = ["UnmodelledMode"]


def _narrow_bands(mismatch, max_width_orders=9):
    out = []
    for b in (mismatch.bands if mismatch is not None else ()):
        if b.lo_order is None or b.hi_order - b.lo_order + 1 <= max_width_orders:
            out.append((float(b.lo_hz), float(b.hi_hz), float(b.peak_hz)))
        else:        # a broad band: its peak order as a narrow candidate
            f0 = (mismatch.cycle_frequency_hz or 1.0)
            out.append((b.peak_hz - 2 * f0, b.peak_hz + 2 * f0, float(b.peak_hz)))
    return out


class UnmodelledMode(Hypothesis):
    """An extra resonance: a modal mass on a spring-damper attached to a dof."""

    effect = "unmodelled_mode"
    coarse_parameters = (0, 1)
    physics = "single-dof resonator (modal mass, f_a, zeta) attached to a dof (Ewins 2000, Sec. 2.6)"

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
                Param("mode_mass_ratio", 0.05, 1e-4, 2.0, "1", log=True,
                      description=f"modal mass / mass of {where.dofs[0]}"),
                Param("mode_damping_ratio", 0.02, 2e-3, 0.3, "1", log=True,
                      description="damping ratio zeta of the added mode")]

    def apply(self, model, where, params):
        host = where.dofs[0]
        m_a = float(params["mode_mass_ratio"]) * model.dof(host).mass
        om = 2 * np.pi * float(params["mode_frequency"])
        new = f"diag_mode_{host}"
        kind = model.dof(host).kind
        return model.with_dof(Dof(new, kind, m_a),
                              Element(f"{new}_spring", "spring_damper", host, new,
                                      {"stiffness": m_a * om * om,
                                       "damping": 2 * float(params["mode_damping_ratio"]) * m_a * om}))

    def signature(self, alignment, mismatch, model, sim, where):
        r = band_limit(alignment.residual_tsa, alignment.max_order,
                       int(alignment.analysis_orders.min()))
        p = np.abs(np.fft.rfft(r)) ** 2
        if p.sum() == 0:
            return 0.0
        k0 = int(round(0.5 * sum(where.band_hz) / alignment.cycle_frequency_hz))
        return float(p[max(k0 - 2, 0):k0 + 3].sum() / p.sum())

    def describe(self, where, params, sim=None):
        return (f"an unmodelled mode at {params['mode_frequency']:.0f} Hz on {where.dofs[0]} "
                "(narrow residual band at a fixed frequency)")
