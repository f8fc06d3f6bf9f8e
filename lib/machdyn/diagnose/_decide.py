"""Decision: which candidate (if any) the data name, and when two are tied.

Rules (``docs/diagnose.md``, section 6):

* A candidate **earns its parameters** when its held-out improvement is significant
  (sign-flip p-value ``p < alpha``, the diagnosis' false-alarm rate), its
  ``bic_delta < 0`` (BIC with the effective sample size) and its held-out NRMSE is below
  the base model's.
* Among those, the ranking is by ``bic_delta`` (most negative first): the held-out test
  protects against over-fitting, BIC against spending parameters on equal fits.
* **Tie**: the runner-up (another effect or place) is tied with the leader when *both*
  (a) the paired held-out comparison does not separate them — per held-out cycle
  ``D_r = e2_r - e1_r`` (squared errors of the two predictions), ``|mean D| < 2 sd(D) /
  sqrt(n)`` — and (b) their BICs differ by less than 6 (Kass & Raftery 1995: below 6 the
  evidence is not "strong"). Any tied candidate makes the verdict ``ambiguous``.
* Nothing earns its parameters -> ``no_significant_mismatch`` (the located mismatch, if
  any, is reported but named by nothing).
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

__all__ = ["Decision", "decide", "earns_parameters", "tied_with", "TIE_BIC", "TIE_Z"]

TIE_BIC = 6.0   #: BIC difference below which two candidates are not strongly separated
TIE_Z = 2.0     #: paired held-out z below which two candidates are not separated


@dataclass
class Decision:
    """Outcome of one decision step.

    Attributes
    ----------
    best : CandidateFit or None
    tied : list of CandidateFit
        The candidates tied with the leader (leader first), empty when not ambiguous.
    ranked : list of CandidateFit
        Every candidate, those that earn their parameters first (by bic_delta), then the
        rest (by bic_delta); failed ones last.
    verdict : str
        ``missing_physics``, ``ambiguous`` or ``no_significant_mismatch``.
    """

    best: object
    tied: list = field(default_factory=list)
    ranked: list = field(default_factory=list)
    verdict: str = "no_significant_mismatch"


def earns_parameters(fit, alpha: float) -> bool:
    """Significant held-out improvement (p < alpha), bic_delta < 0, held-out NRMSE lower."""
    return (fit.error is None and fit.p_value < alpha and fit.bic_delta < 0
            and fit.heldout_nrmse_after < fit.heldout_nrmse_before)


def tied_with(a, b) -> bool:
    """True when candidates ``a`` and ``b`` explain the held-out data equally (see module)."""
    if abs(a.bic_delta - b.bic_delta) >= TIE_BIC:
        return False
    d = np.asarray(b.heldout_sq_error) - np.asarray(a.heldout_sq_error)
    sd = float(np.std(d, ddof=1)) if d.size > 1 else 0.0
    if sd == 0.0:
        return bool(np.all(d == 0))
    return abs(float(d.mean())) < TIE_Z * sd / np.sqrt(d.size)


def decide(fits, alpha: float) -> Decision:
    """Apply the decision rules of the module docstring to a list of CandidateFit."""
    good = sorted([f for f in fits if earns_parameters(f, alpha)], key=lambda f: f.bic_delta)
    rest = sorted([f for f in fits if f.error is None and f not in good], key=lambda f: f.bic_delta)
    failed = [f for f in fits if f.error is not None]
    ranked = good + rest + failed
    if not good:
        return Decision(None, [], ranked, "no_significant_mismatch")
    lead = good[0]
    tied = [f for f in good[1:] if f.label != lead.label and tied_with(lead, f)]
    if tied:
        return Decision(None, [lead] + tied, ranked, "ambiguous")
    return Decision(lead, [], ranked, "missing_physics")
