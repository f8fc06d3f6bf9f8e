"""Decision: which candidate (if any) the data name, and when two are tied.

Rules (``docs/diagnose.md``, section 7):

* A candidate **earns its parameters** when its held-out improvement is significant
  *family-wise* over the candidates of the step (:func:`family_wise_p` ``< alpha``, the
  diagnosis' false-alarm rate), its ``bic_delta < 0`` (BIC with the effective sample size)
  and its held-out NRMSE is below the base model's.
* **Multiple testing.** A step tries many candidates (25 for paper 1's model), each with a
  sign-flip test of its per-held-out-cycle improvement ``d_r``; at ``alpha`` each, a null
  recording would get *some* candidate through far more often than ``alpha``. The
  adjusted p-value is the single-step **max-T** of Westfall & Young (1993): the studentised
  statistic ``t_c = sum_r d_rc / sqrt(sum_r d_rc^2)`` of every candidate under the *same*
  sign flips of whole held-out cycles, ``p_c = P*(max_c' t_c' >= t_c)`` — exact over all
  ``2^n`` flips for ``n <= 16`` held-out cycles, else ``N_FAMILY_FLIPS`` random ones. It
  controls the family-wise error rate strongly and, unlike Bonferroni, uses the strong
  correlation between candidates fitted to the same residual (Bonferroni over 25
  candidates at alpha = 0.01 needs p < 4e-4, below the resolution 1/2^12 of a 24-cycle
  record's 12 held-out cycles).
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

__all__ = ["Decision", "decide", "earns_parameters", "tied_with", "family_wise_p",
           "TIE_BIC", "TIE_Z", "N_FAMILY_FLIPS"]

TIE_BIC = 6.0   #: BIC difference below which two candidates are not strongly separated
TIE_Z = 2.0     #: paired held-out z below which two candidates are not separated
N_FAMILY_FLIPS = 19999  #: random joint sign flips of the max-T test beyond 16 held-out cycles
_EXACT_MAX = 16         #: held-out cycles up to which all 2^n sign flips are enumerated


def _all_flip_sums(d):
    """``sum_r eps_r d[:, r]`` for all 2^n sign patterns eps, shape (m, 2^n), the unflipped
    pattern first (built by doubling: 2^(n+1) m additions, no matrix product)."""
    sums = np.zeros((d.shape[0], 1))
    for r in range(d.shape[1]):
        col = d[:, r:r + 1]
        sums = np.concatenate([sums + col, sums - col], axis=1)
    return sums


def family_wise_p(fits, *, seed: int = 0, n_flips: int = N_FAMILY_FLIPS) -> list:
    """Max-T family-wise adjusted p-values of the candidates' held-out improvements.

    Parameters
    ----------
    fits : list of CandidateFit
        Candidates of one step; those with an error or without per-cycle improvements
        (``improvement``) get None.
    seed : int
        Seed of the random flips (only beyond 16 held-out cycles).
    n_flips : int
        Random flips then.

    Returns
    -------
    list of float or None
        One per fit (same order). Held-out vectors of different lengths: Bonferroni
        ``min(1, m p)`` on the candidates' own p-values instead.
    """
    idx = [i for i, f in enumerate(fits) if f.error is None and f.improvement is not None
           and np.size(f.improvement) > 0 and np.all(np.isfinite(f.improvement))]
    out = [None] * len(fits)
    if not idx:
        return out
    sizes = {np.size(fits[i].improvement) for i in idx}
    if len(sizes) != 1:
        for i in idx:
            out[i] = float(min(1.0, len(idx) * fits[i].p_value))
        return out
    d = np.array([np.asarray(fits[i].improvement, float) for i in idx])      # (m, n)
    n = d.shape[1]
    norm = np.sqrt(np.sum(d ** 2, axis=1))
    norm[norm == 0] = np.inf
    t_obs = d.sum(axis=1) / norm
    if n <= _EXACT_MAX:      # every sign pattern once (the observed one first): exact
        sums, extra = _all_flip_sums(d), 0
    else:
        eps = np.random.default_rng(seed).choice(np.array([-1.0, 1.0]), size=(int(n_flips), n))
        sums, extra = np.einsum("cr,pr->cp", d, eps), 1
    t_max = np.max(sums / norm[:, None], axis=0)            # (patterns,): max over candidates
    tiny = 1e-12 * np.maximum(np.abs(t_obs), 1e-300)
    for k, i in enumerate(idx):
        count = np.count_nonzero(t_max >= t_obs[k] - tiny[k])
        out[i] = float((count + extra) / (t_max.size + extra))
    return out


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
    """Significant held-out improvement (family-wise p < alpha; the candidate's own p when
    no family-wise p was computed), bic_delta < 0, held-out NRMSE lower."""
    p = getattr(fit, "p_family", None)
    p = fit.p_value if p is None else p
    return (fit.error is None and p < alpha and fit.bic_delta < 0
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


def decide(fits, alpha: float, *, seed: int = 0) -> Decision:
    """Apply the decision rules of the module docstring to a list of CandidateFit.

    Sets ``fit.p_family`` (:func:`family_wise_p` over ``fits``) on every fit.
    """
    for f, p in zip(fits, family_wise_p(fits, seed=seed)):
        f.p_family = p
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
