"""Refit: simulate an edited model, fit the hypothesis' parameters on training cycles, score
on held-out cycles.

* **Prediction** (:class:`CyclePredictor`): the model is simulated with the compiled FD
  kernel until its cycle is stationary, and the compared history (a coordinate's
  position/velocity/acceleration, an input's reaction force, an element's force) is cut to
  that cycle, resampled to the alignment's angle grid, band-limited to its orders and
  shifted by the alignment's angle offset. From rest this takes long: paper 1 with Table
  1's rod backlash g2 = 60 um changes by 4.3 % after one cycle and 0.47 % after ten (two
  fixed warm-up cycles left a 1.5 % error and a false alarm on a null recording).
  **Warm start** (:meth:`CyclePredictor.run_warm`): the base model is settled from rest
  once (:meth:`CyclePredictor.with_warm_state`); a run then starts from a settled state
  (positions and velocities, ``machdyn.models.simulate.SimulationState``; an added dof at
  its static equilibrium) and simulates cycles until the cycle-to-cycle change is below
  ``warm_fraction`` (2 %) of the noise floor — 2-6 cycles per evaluation instead of 10-40.
  A stationary motion that repeats every 2-4 cycles is compared through the mean of its
  period (what a recording's cycle average shows).
* **Fit** (:func:`fit_candidate`): the TSA of the *training* cycles (even-numbered recorded
  cycles) is fitted by bounded, scaled least squares (``scipy.optimize.least_squares``,
  ``trf``, ``x_scale="jac"``; log parameters in ``ln``; central-difference Jacobian
  with a fixed 2 % step, :data:`FD_STEP_Z`), after a coarse scan of the
  hypothesis' main parameter(s) over their bounds (7 values, or a 7 x 7 grid for two,
  in serpentine order) — coarse-to-fine, so a resonance frequency or a clearance is not
  trapped in a local minimum. The time step is fixed per candidate (stable at its
  parameter bounds) and the base model is re-simulated at the same step, so
  discretisation never counts as improvement. Every evaluation starts from the settled
  state of the nearest parameter point evaluated before (the first from the base
  model's). The scored predictions (base model and fitted candidate) are settled to 1 %
  of the noise floor (:data:`FINAL_FRACTION`); the candidate both from the fit's motion
  and from rest, because a machine with clearances can have coexisting periodic motions
  (see ``fit_candidate``, :data:`ATTRACTOR_FRACTION`).
* **Uncertainty**: the linearised sandwich over cycles, ``Cov(z) = A^-1 (cov_r(g_r)/N) A^-1``
  with ``A = J^T J`` and ``g_r = J^T (R_r - mean R)`` the projection of each training cycle's
  deviation — the cycle-to-cycle scatter itself, whatever the correlation within a cycle
  (no effective sample size needed; equal to ``s^2 (J^T J)^-1`` for white noise).
* **BIC** with the effective sample size: ``BIC = n_eff ln(RSS/n) + p ln(n_eff)``, ``n_eff``
  from :func:`effective_sample_size` (``kind="variance"``, circular) of the pure-noise
  difference ``TSA_train - TSA_heldout`` (the model cancels, the noise's correlation
  remains), the same for every candidate; ``bic_delta = BIC(candidate) - BIC(base)``.
* **Significance**: held-out improvement per cycle ``d_r = mean[(R_r - S_base)^2 -
  (R_r - S_cand)^2]`` over the held-out (odd) cycles; p-value of ``mean d_r`` against random
  sign flips of whole cycles (B = 1999), ``p = (1 + #{mean(eps d) >= mean d}) / (B + 1)``.
"""
from __future__ import annotations

import copyreg
import dataclasses
import hashlib
import time
from collections import OrderedDict
from dataclasses import dataclass, field
from types import MappingProxyType

import numpy as np
from scipy.optimize import least_squares

from machdyn.errors import MachdynInputError
from machdyn.integrators.decimation import auto_time_step
from machdyn.integrators.stability import stable_time_step
from machdyn.models.simulate import SAFETY, SimulationState, simulate
from machdyn.units import dimension_of

from ._align import _resample_cycle, _shift_cycles, refine_offset
from ._metrics import effective_sample_size, nrmse
from ._unwind import unwind_spinning_dofs
from .hypotheses import HYPOTHESES
from .hypotheses.base import CycleSimulation, band_limit

__all__ = ["Target", "resolve_target", "CyclePredictor", "FitData", "CandidateFit",
           "fit_candidate", "prepare_fit_data", "N_SIGN_FLIPS", "simulated_recording"]

# Models hold MappingProxyType parameter maps; make them picklable for worker processes.
def _mapping_proxy(d):
    return MappingProxyType(d)


copyreg.pickle(MappingProxyType, lambda m: (_mapping_proxy, (dict(m),)))

N_SIGN_FLIPS = 1999
#: bound of the per-candidate re-alignment, deg (:func:`fit_candidate`)
REFIT_OFFSET_DEG = 3.0
_QUANTITY_WHAT = {"acceleration": "acceleration", "angular_acceleration": "acceleration",
                  "velocity": "velocity", "angular_velocity": "velocity",
                  "length": "position", "angle": "position",
                  "force": "force", "torque": "force"}


@dataclass(frozen=True)
class Target:
    """What the compared channel is in the model.

    Attributes
    ----------
    channel : str
    coordinate : str
        Model id the channel's ``dof`` names (a dof, coupled coordinate, input or element).
    what : str
        ``position``, ``velocity``, ``acceleration`` (coordinates), ``reaction`` (input
        force), ``force`` (element force).
    unit : str
        SI unit of the channel.
    """

    channel: str
    coordinate: str
    what: str
    unit: str

    def extract(self, result) -> np.ndarray:
        """The compared history of a :class:`SimulationResult`."""
        if self.what == "reaction":
            return result.reaction(self.coordinate)
        if self.what == "force":
            return result.force(self.coordinate)
        return result.coordinate(self.coordinate, self.what)


def resolve_target(model, recording, channel=None) -> Target:
    """Map a recording channel onto a model output (checks dof, quantity and unit).

    Parameters
    ----------
    model : Model
    recording : machdyn.io.Recording
    channel : str, optional
        Default: the only channel with role ``measure`` that names a ``dof``.

    Raises
    ------
    MachdynInputError
        No/ambiguous channel, unknown channel, a channel without ``dof`` or with a dof the
        model does not have, a unit whose dimension is not a position, velocity,
        acceleration or force, a force channel on a dof.
    """
    label = getattr(recording, "path", None)
    if channel is None:
        cands = [n for n, c in recording.channels.items() if c.role == "measure" and c.dof]
        if len(cands) != 1:
            raise MachdynInputError(
                f"{'no' if not cands else 'several'} measured channel(s) with a dof: "
                f"{', '.join(cands) or '(none)'}", file=label, field="channel",
                fix="name the compared channel (--channel NAME) and give it a dof in the sidecar")
        channel = cands[0]
    if channel not in recording.channels:
        raise MachdynInputError(f"no channel '{channel}' (channels: {', '.join(recording.channels)})",
                                file=label, field="channel", fix="name a recorded channel")
    ch = recording.channels[channel]
    if ch.role == "tach":
        raise MachdynInputError(f"channel '{channel}' is the tach", file=label, field="channel",
                                fix="compare a measured channel, not the once-per-rev signal")
    if not ch.dof:
        raise MachdynInputError(f"channel '{channel}' has no dof: the model output it measures "
                                "is unknown", file=label, field=f"channels.{channel}.dof",
                                fix="add \"dof\": \"<model coordinate id>\" to the channel in the sidecar")
    coords = set(model.coordinate_ids) - {"ground"}
    elements = {e.id for e in model.elements}
    if ch.dof not in coords | elements:
        raise MachdynInputError(
            f"channel '{channel}' measures dof '{ch.dof}', which model '{model.name}' does not have",
            file=label, field=f"channels.{channel}.dof",
            fix=f"use one of the model's coordinates: {', '.join(sorted(coords))}")
    try:
        dim = dimension_of(ch.unit)
    except MachdynInputError:
        dim = None
    what = _QUANTITY_WHAT.get(dim)
    if what is None:
        raise MachdynInputError(
            f"channel '{channel}' is in '{ch.unit}' ({dim}); a model predicts positions, "
            "velocities, accelerations and forces", file=label, field=f"channels.{channel}.unit",
            fix="compare a displacement, velocity, acceleration or force channel (unit m, m/s, "
                "m/s^2, N or the rotational ones)")
    inputs = {i.id for i in model.inputs}
    if what == "force":
        if ch.dof in inputs:
            what = "reaction"
        elif ch.dof not in elements:
            raise MachdynInputError(
                f"channel '{channel}' is a force on '{ch.dof}': the model outputs forces of "
                "elements and drive (reaction) forces of inputs", file=label,
                field=f"channels.{channel}.dof",
                fix=f"give an element id or an input id ({', '.join(sorted(inputs)) or 'none'})")
    elif ch.dof in elements:
        raise MachdynInputError(f"channel '{channel}' ({ch.unit}) names element '{ch.dof}'",
                                file=label, field=f"channels.{channel}.dof",
                                fix="a motion channel names a coordinate (dof, coupling or input)")
    elif what == "acceleration" and ch.dof in inputs:
        raise MachdynInputError(f"channel '{channel}' is the acceleration of the prescribed "
                                f"input '{ch.dof}': the model does not predict it", file=label,
                                field=f"channels.{channel}.dof",
                                fix="compare a free coordinate or the input's reaction force")
    kind_dims = {"acceleration": "acceleration", "velocity": "velocity", "position": "length"}
    rot = {"acceleration": "angular_acceleration", "velocity": "angular_velocity", "position": "angle"}
    kind = None
    for d in model.dofs:
        if d.id == ch.dof:
            kind = d.kind
    if what in kind_dims and kind is not None:
        expected = rot[what] if kind == "rotational" else kind_dims[what]
        if dim != expected:
            raise MachdynInputError(
                f"channel '{channel}' is in {ch.unit} ({dim}) but dof '{ch.dof}' is {kind}",
                file=label, field=f"channels.{channel}.unit",
                fix=f"a {kind} dof's {what} is in {expected}")
    return Target(channel, ch.dof, what, ch.unit)


@dataclass(frozen=True)
class CyclePredictor:
    """Simulates a model until its cycle is stationary and maps that cycle onto the grid.

    From rest (:meth:`run` with ``n_warm``/adaptive :meth:`settling`) or, faster, from a
    settled state (:meth:`run_warm`, :attr:`warm_state`).

    Attributes
    ----------
    target : Target
    cycle_frequency_hz : float
    samples_per_cycle, max_order, min_order : int
    offset_rad : float
        Alignment offset (``recorded(theta) ~ simulated(theta - offset)``), rad.
    n_warm : int or None
        Warm-up cycles; None (default): adaptive, see :meth:`settling`. Paper 1's model
        with Table 1's rod backlash g2 = 60 um settles slowly: the cycle-to-cycle RMS change
        of y3's acceleration is 4.3 % of its RMS after the first cycle, 0.47 % after 10,
        0.03 % after 13, < 0.001 % after 19 (so 2 fixed warm-up cycles left a 1.5 % error).
    min_warm, max_warm : int
        Bounds of the adaptive warm-up (default 2 and 40; 40 cycles of paper 1 simulate in
        ~0.1 s).
    settle_fraction : float
        Settling tolerance relative to the TSA noise floor (default 0.05: the unsettled
        remainder adds < 1 % to the residual's variance even at a few times the last change).
    settle_rel : float
        Settling tolerance relative to the cycle's RMS when no noise floor is given
        (default 1e-3; paper 1 without guide friction keeps a period-3 wobble of 0.02-0.04 %
        and never meets 1e-4).
    output_samples : int
        Model output samples per cycle.
    warm_state : SimulationState or None
        A settled state of the base model (:meth:`run_warm`), stamped at the *anchor*
        ``T - pad`` (``T`` the period, ``pad`` = :data:`PAD_SAMPLES` output samples): runs
        start there instead of from rest (:meth:`run_warm`). ``run`` uses it when set.
    warm_fraction : float
        Settling tolerance of a warm-started evaluation relative to the noise floor
        (default 0.02; see :meth:`run_warm`).
    max_warm_cycles : int
        Most cycles one warm-started evaluation simulates (default 16).
    warm : bool
        False: :meth:`run_warm` ignores every state and starts from rest (the cold-start
        reference of ``benchmarks/diagnose_runtime.py``).
    """

    target: Target
    cycle_frequency_hz: float
    samples_per_cycle: int
    max_order: int
    min_order: int = 1
    offset_rad: float = 0.0
    n_warm: int | None = None
    output_samples: int = 2048
    min_warm: int = 2
    max_warm: int = 40
    settle_fraction: float = 0.05
    settle_rel: float = 1e-3
    warm_state: object = None
    warm_fraction: float = 0.02
    max_warm_cycles: int = 16
    warm: bool = True

    @property
    def output_rate_hz(self) -> float:
        """Model output rate, Hz."""
        return self.output_samples * self.cycle_frequency_hz

    @property
    def anchor_s(self) -> float:
        """Time at which warm states are stamped, ``T - pad`` [s] (cycle 1 starts at T)."""
        return 1.0 / self.cycle_frequency_hz - PAD_SAMPLES / self.output_rate_hz

    def _chunk(self, model, state, n_cycles, dt_s, stability):
        """Simulate ``n_cycles`` whole cycles from ``state`` (None: from rest at t = 0).

        Returns the run, the indices of its whole cycles and the state ``pad`` before the
        end of the last one, stamped at :attr:`anchor_s` (so the next chunk's cycle 1
        continues it).
        """
        period, pad = 1.0 / self.cycle_frequency_hz, PAD_SAMPLES / self.output_rate_hz
        first = 0 if state is None else 1
        t_state = (first + n_cycles) * period - pad
        res = simulate(model, (first + n_cycles) * period + pad, dt_s=dt_s,
                       output_rate_hz=self.output_rate_hz, stability=stability,
                       initial_state=None if state is None else state.at_time(self.anchor_s),
                       state_times_s=[t_state] if first + n_cycles < 2 or (first and n_cycles == 1)
                       or not any(d.kind == "rotational" for d in model.dofs)
                       else [t_state - period, t_state])
        # restamped (first + n_cycles - 1) cycles back: spinning dofs unwound (._unwind)
        sts = res.info["states"]
        before = sts[0] if len(sts) == 2 else (state.at_time(t_state - period).for_model(model)
                                                if state is not None else sts[-1])
        end = unwind_spinning_dofs(sts[-1], before, model,
                                   first + n_cycles - 1).at_time(self.anchor_s)
        return res, range(first, first + n_cycles), end

    def run_warm(self, model, state=None, *, dt_s=None, stability=None, noise_floor=None,
                 fraction=None, max_cycles=None):
        """The settled cycle of ``model`` started from a (settled) state, and its end state.

        Starts from ``state`` (default :attr:`warm_state`; None: from rest, the first
        ``min_warm - 1`` cycles discarded) and simulates whole cycles (two, then one at a
        time) until the cycle-to-cycle change of the compared channel (analysis orders) is
        below the tolerance ``fraction x noise_floor`` (default :attr:`warm_fraction`; no
        noise floor: ``settle_rel x`` the cycle's RMS). The change is tested for a
        period of P = 1, 2, 3 and 4 cycles (cycle k against cycle k - P): a model whose
        stationary motion repeats every P cycles (paper 1 without guide friction has a
        period-3 component of 0.02 %; with a 10 N seal friction on y3 it repeats every 4
        cycles, consecutive cycles 8 % apart) is compared through the mean of its last P
        cycles (for P = 4 the mean of 2 is within 0.003 % of the RMS) — what the cycle
        average of a recording of that machine shows, and continuous in the parameters
        across a period doubling (one branch is not: which one depends on the history). With
        two successive changes ``d_{k-1}, d_k`` the remainder is estimated as
        ``d_k r / (1 - r)``, ``r = d_k / d_{k-1}`` (geometric convergence) and must be
        below the tolerance too, unless ``d_k`` is below a quarter of it (the change
        then sits at the level of a non-decaying sub-cycle wobble). At most
        ``max_cycles`` (default :attr:`max_warm_cycles`; from rest :attr:`max_warm`)
        cycles; then the P with the smallest change is used.

        Parameters
        ----------
        model : Model
        state : SimulationState, optional
            Stamped at :attr:`anchor_s` (as returned); dofs it lacks start at their static
            equilibrium (:meth:`SimulationState.for_model`).
        dt_s : float, optional
        stability : StabilityLimit, optional
        noise_floor : float, optional
            RMS TSA noise floor, channel unit.
        fraction : float, optional
        max_cycles : int, optional

        Returns
        -------
        (CycleSimulation, SimulationState)
            The settled (period-averaged) cycle, ``.cycles_simulated`` and ``.period``
            set on it, and the end state (for the next warm start).
        """
        off = self.offset_rad
        state = self.warm_state if state is None else state
        if not self.warm:
            state = None
        cold = state is None
        frac = self.warm_fraction if fraction is None else fraction
        cap = int(max_cycles if max_cycles is not None else
                  (self.max_warm if cold else self.max_warm_cycles))
        sims, chans, total = [], [], 0
        cap = max(cap, 2)
        skip = max(self.min_warm - 1, 0) if cold else 0
        best = None
        while True:
            n = skip + 2 if total == 0 else 1
            res, idx, state = self._chunk(model, state, n, dt_s, stability)
            for k in idx:
                if total >= skip:
                    sim = self._cycle(res, k, off)
                    sims.append(sim)
                    chans.append(band_limit(sim.channel, self.max_order, self.min_order))
                total += 1
            sims, chans = sims[-8:], chans[-8:]
            if len(chans) >= 2:
                tol = (frac * noise_floor if noise_floor else
                       self.settle_rel * np.sqrt(np.mean(chans[-1] ** 2)))
                best = _period_settled(chans, tol)
                if best[2] or total - skip >= cap:
                    break
            elif total - skip >= cap:
                break
        period = best[0] if best is not None else 1
        out = sims[-1]
        if period > 1:
            out.channel = np.mean([s.channel for s in sims[-period:]], axis=0)
        out.cycles_simulated = total
        out.period = period
        return out, state

    def with_warm_state(self, model, *, dt_s=None, stability=None, noise_floor=None):
        """This predictor with :attr:`warm_state` = ``model``'s settled state (from rest)."""
        sim, st = dataclasses.replace(self, warm_state=None).run_warm(
            model, None, dt_s=dt_s, stability=stability, noise_floor=noise_floor,
            fraction=self.settle_fraction if noise_floor else None)
        return dataclasses.replace(self, warm_state=st), sim

    def time_step(self, models) -> tuple:
        """(dt, StabilityLimit) stable for every model of ``models`` (the smallest limit)."""
        lims = [stable_time_step(m) for m in models]
        lim = min(lims, key=lambda x: x.dt_max_s)
        return auto_time_step(lim.dt_max_s, self.output_rate_hz, SAFETY), lim

    def _simulate(self, model, n_cycles, dt_s, stability):
        return simulate(model, n_cycles / self.cycle_frequency_hz + 24.0 / self.output_rate_hz,
                        dt_s=dt_s, output_rate_hz=self.output_rate_hz, stability=stability)

    def _cycle(self, res, k, off):
        """Cycle ``k`` of a run on the angle grid (band-limited, offset applied)."""
        period = 1.0 / self.cycle_frequency_hz
        n = self.output_samples
        t0 = float(res.time_s[0])
        start = int(np.ceil((k * period - t0) * self.output_rate_hz - 1e-9))
        shift = t0 + start / self.output_rate_hz - k * period
        sim = CycleSimulation(res, start, n, shift, self.samples_per_cycle, off,
                              self.max_order, self.cycle_frequency_hz)
        seg = np.asarray(self.target.extract(res), float)[start:start + n]
        if seg.size < n or not np.all(np.isfinite(seg)):
            raise MachdynInputError("the simulation diverged or ended early", field="model",
                                    fix="check the edited parameters")
        cyc = _resample_cycle(seg[None, :], self.samples_per_cycle)
        # sample j sits at model angle 2 pi (j / m + shift f): c(theta) = x(theta + delta), and
        # recorded(phi) = x(phi - off) = c(phi - off - delta): shift by off + delta
        cyc = _shift_cycles(cyc, 2 * np.pi * shift * self.cycle_frequency_hz + off)[0]
        sim.channel = band_limit(cyc, self.max_order)
        return sim

    def settling(self, model, *, dt_s=None, stability=None, noise_floor=None):
        """Warm-up cycles the model needs to reach its stationary cycle, and the run.

        Simulates 9 cycles (``max_warm + 1`` if the model has not settled by then) and
        returns the first ``k >= min_warm`` whose
        compared channel (analysis orders) differs from cycle ``k - 1`` by an RMS below the
        tolerance: ``settle_fraction x noise_floor`` (the TSA noise floor, channel unit) when
        given, else ``settle_rel x`` the cycle's RMS; ``max_warm`` if never (a model that
        does not settle is compared on its ``max_warm``-th cycle).

        Returns
        -------
        (int, CycleSimulation)
            Warm-up cycles, and the settled cycle of the run.
        """
        off = self.offset_rad
        # a short run first (most models settle in a few cycles), the full one if needed
        for n_sim in sorted({min(self.max_warm, max(self.min_warm, 8)), self.max_warm}):
            res = self._simulate(model, n_sim + 1, dt_s, stability)
            prev = self._cycle(res, self.min_warm - 1, off)
            for k in range(self.min_warm, n_sim + 1):
                cur = self._cycle(res, k, off)
                x = band_limit(cur.channel, self.max_order, self.min_order)
                dx = x - band_limit(prev.channel, self.max_order, self.min_order)
                tol = (self.settle_fraction * noise_floor if noise_floor
                       else self.settle_rel * np.sqrt(np.mean(x ** 2)))
                if np.sqrt(np.mean(dx ** 2)) <= tol:
                    return k, cur
                prev = cur
        return self.max_warm, cur

    def settled_for(self, models, *, dt_s=None, stability=None, noise_floor=None):
        """This predictor with ``n_warm`` fixed to the largest warm-up of ``models``.

        A fit uses a fixed count (an adaptive count per evaluation would make the
        residual jump as the parameters move); the models are the base model and the
        candidate at its initial value and bound corners. Models that fail to simulate
        are skipped.
        """
        ks = [self.min_warm]
        for m in models:
            try:
                ks.append(self.settling(m, dt_s=dt_s, stability=stability,
                                        noise_floor=noise_floor)[0])
            except (MachdynInputError, ValueError, FloatingPointError):
                continue
        return dataclasses.replace(self, n_warm=int(max(ks)))

    def run(self, model, *, dt_s=None, stability=None, offset_rad=None) -> CycleSimulation:
        """Simulate and return the settled cycle (``.channel`` on the angle grid).

        With ``n_warm=None`` the warm-up is adaptive: from :attr:`warm_state` when set
        (:meth:`run_warm`), else from rest (:meth:`settling`, relative tolerance);
        otherwise ``n_warm`` warm-up cycles are simulated from rest.

        Parameters
        ----------
        model : Model
        dt_s : float, optional
            Integration step (default: automatic).
        stability : StabilityLimit, optional
        offset_rad : float, optional
            Override of :attr:`offset_rad` (0 for the un-aligned base cycle).
        """
        off = self.offset_rad if offset_rad is None else offset_rad
        if self.n_warm is None and self.warm_state is not None:
            return dataclasses.replace(self, offset_rad=off).run_warm(
                model, dt_s=dt_s, stability=stability)[0]
        if self.n_warm is None:
            sim = dataclasses.replace(self, offset_rad=off).settling(
                model, dt_s=dt_s, stability=stability)[1]
            return sim
        res = self._simulate(model, self.n_warm + 1, dt_s, stability)
        return self._cycle(res, self.n_warm, off)


#: Settling tolerance (x noise floor) of the scored predictions of a fit (the base model and
#: the fitted candidate): their remaining transient adds < 0.01 % to the residual variance.
FINAL_FRACTION = 0.01

#: Settling tolerance (x noise floor) of the screen's scan points (``fit_candidate(...,
#: screen=True)``): they only rank grid points whose costs differ by far more than the
#: remaining transient (5x looser than :data:`CyclePredictor.warm_fraction`).
SCREEN_FRACTION = 0.1

#: A fitted candidate whose settled motion from rest differs from the warm-started fit's by
#: more than this fraction of the noise floor (RMS) is refitted from the motion from rest.
ATTRACTOR_FRACTION = 0.1

#: Output samples simulated past a cycle's end (and before a warm start's first cycle):
#: the FIR stage of the output decimation feels ~10 samples at each edge of a run.
PAD_SAMPLES = 24


#: The base model's settled cycle per (model, warm state, step, noise floor, grid): every
#: candidate of a step whose bounds keep the base step re-settles the same base model from
#: the same state at the same step - the same numbers, computed once per process (the fork
#: workers of ``diagnose(jobs=...)`` inherit the parent's entry, ``_diagnose._run_fits``).
#: Keyed by object identity (the entry keeps the objects alive, so an id is never reused).
_BASE_SETTLE_CACHE: "OrderedDict[tuple, tuple]" = OrderedDict()
_BASE_SETTLE_CACHE_SIZE = 8


def _settled_base(predictor, model, dt, lim, sigma):
    """(CycleSimulation, SimulationState, fresh) of ``model`` settled from the predictor's
    warm state at step ``dt`` to :data:`FINAL_FRACTION` of ``sigma`` (memoised,
    :data:`_BASE_SETTLE_CACHE`; ``fresh``: simulated by this call)."""
    key = (id(model), id(predictor.warm_state), predictor.target, predictor.cycle_frequency_hz,
           predictor.samples_per_cycle, predictor.max_order, predictor.min_order,
           predictor.offset_rad, predictor.output_samples, predictor.warm, predictor.max_warm,
           predictor.settle_rel, float(dt), float(sigma))
    hit = _BASE_SETTLE_CACHE.get(key)
    if hit is not None:
        _BASE_SETTLE_CACHE.move_to_end(key)
        return hit[2], hit[3], False
    sim, state = predictor.run_warm(model, dt_s=dt, stability=lim, noise_floor=sigma,
                                    fraction=FINAL_FRACTION, max_cycles=predictor.max_warm)
    _BASE_SETTLE_CACHE[key] = (model, predictor.warm_state, sim, state)
    while len(_BASE_SETTLE_CACHE) > _BASE_SETTLE_CACHE_SIZE:
        _BASE_SETTLE_CACHE.popitem(last=False)
    return sim, state, True


def prewarm_base(model, predictor, data):
    """Settle the base model at its own step once (:func:`_settled_base`), before the fits
    fork: every candidate whose bounds keep that step then finds it in the cache."""
    try:
        lim = _stability_of(model)
        dt = auto_time_step(lim.dt_max_s, predictor.output_rate_hz, SAFETY)
        _settled_base(predictor, model, dt, lim, data.sigma)
    except (MachdynInputError, ValueError, FloatingPointError):
        pass


def _period_settled(chans, tol):
    """(P, change, converged) of the last cycles (see :meth:`CyclePredictor.run_warm`).

    The smallest P that passes, unless 2P also passes with less than a quarter of its
    change (a period-4 motion also passes the period-2 test, its pairs' means differ).
    """
    best, passed = None, {}
    for period in (1, 2, 3, 4):
        if len(chans) < period + 1:
            break
        d = float(np.sqrt(np.mean((chans[-1] - chans[-1 - period]) ** 2)))
        ok = d <= tol
        if ok and d > 0.25 * tol and len(chans) >= period + 2:
            d_prev = float(np.sqrt(np.mean((chans[-2] - chans[-2 - period]) ** 2)))
            r = min(d / d_prev, 0.95) if d_prev > 0 else 0.0
            ok = d * r / (1.0 - r) <= tol
        if ok:
            passed[period] = d
        if best is None or d < best[1]:
            best = (period, d, False)
    if not passed:
        return best
    period = min(passed)
    if period == 2 and 4 in passed and passed[4] < 0.25 * passed[2]:
        period = 4
    return period, passed[period], True
@dataclass
class FitData:
    """Training / held-out data of one alignment (all on the angle grid, analysis band).

    Attributes
    ----------
    train_cycles, heldout_cycles : ndarray (n, M)
    train_tsa, heldout_tsa : ndarray (M,)
    sigma : float
        RMS noise floor of the training TSA (normalises the least-squares residual).
    n_eff : float
        Effective sample size (variance kind) of the TSA noise.
    max_order, min_order : int
    """

    train_cycles: np.ndarray
    heldout_cycles: np.ndarray
    train_tsa: np.ndarray
    heldout_tsa: np.ndarray
    sigma: float
    n_eff: float
    max_order: int
    min_order: int

    def band(self, x):
        """Analysis band (orders min_order ... max_order) of one or more cycles."""
        x = np.asarray(x, float)
        if x.ndim == 1:
            return band_limit(x, self.max_order, self.min_order)
        spec = np.fft.rfft(x, axis=-1)
        spec[..., self.max_order + 1:] = 0
        spec[..., :self.min_order] = 0
        return np.fft.irfft(spec, n=x.shape[-1], axis=-1)


def prepare_fit_data(alignment) -> FitData:
    """Split the recorded cycles: even -> training, odd -> held-out (interleaved, so slow
    drifts affect both alike)."""
    n = alignment.n_cycles
    tr, ho = np.arange(0, n, 2), np.arange(1, n, 2)
    mo, lo = int(alignment.max_order), int(alignment.analysis_orders.min())
    d = FitData(alignment.recorded_cycles[tr], alignment.recorded_cycles[ho],
                alignment.recorded_cycles[tr].mean(0), alignment.recorded_cycles[ho].mean(0),
                1.0, 1.0, mo, lo)
    dev = d.band(d.train_cycles - d.train_tsa)
    d.sigma = float(np.sqrt(np.mean(dev.var(axis=0, ddof=1) / tr.size))) or 1.0
    noise = d.band(d.train_tsa - d.heldout_tsa)
    d.n_eff = effective_sample_size(noise, kind="variance", circular=True) if np.any(noise) \
        else float(alignment.samples_per_cycle)
    return d


@dataclass
class CandidateFit:
    """The refit of one (hypothesis, place): fitted values, scores, predictions."""

    effect: str
    where: object
    params: dict = field(default_factory=dict)      # name -> dict(value, std, unit, ...)
    nrmse_before: float = float("nan")
    nrmse_after: float = float("nan")
    heldout_nrmse_before: float = float("nan")
    heldout_nrmse_after: float = float("nan")
    bic_delta: float = float("inf")
    p_value: float = 1.0
    p_family: float | None = None                   # max-T adjusted over the step (decide)
    n_eff: float = float("nan")
    n_params: int = 0
    signature: float = 0.0
    improvement: np.ndarray | None = None          # d_r per held-out cycle
    heldout_sq_error: np.ndarray | None = None     # per held-out cycle, candidate
    predicted: np.ndarray | None = None
    base_predicted: np.ndarray | None = None
    model: object = None
    description: str = ""
    nfev: int = 0
    runtime_s: float = 0.0
    cycles_simulated: int = 0
    kernel_signatures: int = 0
    restarts: int = 0                               # fits repeated on the motion from rest
    screened: bool = False                          # scored by the screen (fit_candidate)
    start: dict | None = None                       # what a refit continues from (screen)
    offset_deg: float | None = None                 # angle offset re-estimated for the fit
    base_offset_deg: float | None = None            # ... and for the base model
    error: str | None = None

    @property
    def label(self) -> str:
        """``effect@place``."""
        return f"{self.effect}@{self.where.label}"

    @property
    def significant_vs_base(self) -> bool:
        """Held-out better than the base model (p below the level is checked by the decision)."""
        return self.error is None and self.heldout_nrmse_after < self.heldout_nrmse_before

    def _significance(self, fin) -> dict:
        n = 0 if self.improvement is None else self.improvement.size
        method = (f"sign-flip over {n} held-out cycles of the per-cycle improvement, "
                  f"B={N_SIGN_FLIPS}")
        if self.p_family is None:
            return {"p_value": float(self.p_value), "method": method, "n_eff": fin(self.n_eff)}
        return {"p_value": float(self.p_family),
                "method": f"family-wise (max-T over the step's candidates, same sign flips of "
                          f"the {n} held-out cycles); this candidate alone: p = "
                          f"{self.p_value:.3g} ({method})", "n_eff": fin(self.n_eff)}

    def to_report(self) -> dict:
        """The schema's ``candidate`` object (``significance.p_value``: the family-wise p the
        decision uses when computed, :func:`machdyn.diagnose._decide.family_wise_p`)."""
        fin = lambda v: float(v) if np.isfinite(v) else None  # noqa: E731
        return {"effect": self.effect, "where": self.where.to_dict(),
                "params": {k: {kk: vv for kk, vv in v.items() if kk in ("value", "std", "unit", "source")}
                           for k, v in self.params.items()},
                "nrmse_before": float(self.nrmse_before) if np.isfinite(self.nrmse_before) else 0.0,
                "nrmse_after": float(self.nrmse_after) if np.isfinite(self.nrmse_after) else 0.0,
                "heldout_nrmse_before": fin(self.heldout_nrmse_before),
                "heldout_nrmse_after": fin(self.heldout_nrmse_after),
                "bic_delta": float(self.bic_delta) if np.isfinite(self.bic_delta) else 1e300,
                "significance": self._significance(fin),
                "signature": float(self.signature), "n_params": int(self.n_params),
                "description": self.description, "error": self.error,
                "fit": {"nfev": int(self.nfev), "runtime_s": float(self.runtime_s),
                        "cycles_simulated": int(self.cycles_simulated),
                        "restarts_from_rest": int(self.restarts),
                        "offset_deg": self.offset_deg, "base_offset_deg": self.base_offset_deg}}


def _to_z(p, v):
    return np.log(v) if p.log else v / _lin_scale(p)


def _from_z(p, z):
    return float(np.exp(z)) if p.log else float(z * _lin_scale(p))


def _lin_scale(p):
    return max(abs(p.value), (p.hi - p.lo) / 20.0, 1e-300)


def _corners(params, free):
    lo = {p.name: (p.lo if i in free else p.value) for i, p in enumerate(params)}
    hi = {p.name: (p.hi if i in free else p.value) for i, p in enumerate(params)}
    return lo, hi


#: A candidate's time step may be at most this much smaller than the base model's: bounds
#: that would need a smaller step (a very stiff contact, a huge film damping) are narrowed
#: toward the initial value (bisection, :data:`BOUND_BISECTIONS`). 0.1: paper 1's cam-roller
#: squeeze film at 8x its damping (a more viscous oil) needs 0.2x the base step; 0.25 cut
#: the fit's bound to 6x and the film was named as friction elsewhere.
MIN_DT_RATIO = 0.1
#: bisections of an unstable bound toward the start (2^-6 of the range in the fitted coordinate)
BOUND_BISECTIONS = 6


#: Stability limits by the compiled model's values (:func:`_stability_of`): the base model
#: recurs in every candidate's bounds and a hypothesis' start value often equals it.
_STABILITY_CACHE: "OrderedDict[bytes, object]" = OrderedDict()
_STABILITY_CACHE_SIZE = 512


def _values_digest(model) -> bytes:
    """Digest of every array of the compiled ``model`` (masses, initial positions,
    element/coupling/table arrays, the swept coordinates): equal digests, equal models,
    whichever Model object holds them (a model pickled to a worker process included)."""
    from machdyn.models.simulate import _compiled
    cm = _compiled(model)
    h = hashlib.sha1()
    for arr in (cm.mass, cm.w_init) + tuple(cm.arrays) + (cm.imp_ab, cm.imp_c):
        a = np.ascontiguousarray(arr)
        h.update(repr((a.dtype.str, a.shape)).encode())
        h.update(a.tobytes())
    h.update(repr((cm.table_coords, len(cm.model.inputs))).encode())
    return h.digest()


#: Element types the stability sweep skips (``machdyn.models.modal.linearised_matrices``:
#: friction and external forces have no tangent stiffness or damping). Every other type,
#: a future one included, is part of the digest.
_UNSWEPT_TYPES = None


def _stability_digest(cm) -> bytes:
    """Digest of what :func:`stable_time_step` reads: masses, initial positions, the rows
    of the elements it linearises (all but :data:`_UNSWEPT_TYPES`), couplings, tables, implicit
    dampers, swept coordinates. A model that differs from another only by a friction or
    an external force (``coulomb_friction`` hypothesis) has the same limit."""
    global _UNSWEPT_TYPES
    from machdyn.elements import base as B
    if _UNSWEPT_TYPES is None:
        _UNSWEPT_TYPES = np.array([B.COULOMB_FRICTION, B.EXTERNAL_FORCE])
    rows = ~np.isin(cm.el_type, _UNSWEPT_TYPES)
    h = hashlib.sha1()
    el = (cm.el_type, cm.ea_kind, cm.ea_idx, cm.eb_kind, cm.eb_idx, cm.el_fp, cm.el_ip)
    for arr in (cm.mass, cm.w_init) + tuple(a[rows] for a in el) + \
            (cm.cp_master, cm.cp_table, cm.cp_c0) + tuple(cm.tables) + (cm.imp_ab, cm.imp_c):
        a = np.ascontiguousarray(arr)
        h.update(repr((a.dtype.str, a.shape)).encode())
        h.update(a.tobytes())
    h.update(repr((cm.table_coords, len(cm.model.inputs), np.flatnonzero(rows).tolist()
                   if cm.imp_c.size else None)).encode())
    return h.digest()


def _stability_of(model):
    """:func:`stable_time_step` of ``model``, memoised on :func:`_stability_digest` (the
    values the sweep reads): the same values give the same limit, whichever Model object
    holds them."""
    from machdyn.models.simulate import _compiled
    cm = _compiled(model)
    key = _stability_digest(cm)
    lim = _STABILITY_CACHE.get(key)
    if lim is None:
        lim = stable_time_step(cm)
        _STABILITY_CACHE[key] = lim
        while len(_STABILITY_CACHE) > _STABILITY_CACHE_SIZE:
            _STABILITY_CACHE.popitem(last=False)
    else:
        _STABILITY_CACHE.move_to_end(key)
    return lim


def _stable_bounds(hyp, model, where, params, free, predictor):
    """Narrow the bounds so every corner keeps dt >= MIN_DT_RATIO x the base model's dt."""
    import dataclasses as dc
    memo = {}

    def lim_of(vals):
        """Stability limit of the candidate at ``vals`` (None: the base model), memoised."""
        key = None if vals is None else tuple(sorted(vals.items()))
        if key not in memo:
            try:
                edited = model if vals is None else hyp.apply(model, where, vals)
                memo[key] = _stability_of(edited)
            except (MachdynInputError, ValueError):
                memo[key] = None
        return memo[key]

    def step(*vals_list):
        lims = [lim for lim in (lim_of(v) for v in (None,) + vals_list) if lim is not None]
        lim = min(lims, key=lambda x: x.dt_max_s)
        return auto_time_step(lim.dt_max_s, predictor.output_rate_hz, SAFETY), lim

    dt_base, _ = step()
    params = list(params)
    for _ in range(8):
        lo_v, hi_v = _corners(params, free)
        dt, lim = step(lo_v, hi_v, {p.name: p.value for p in params})
        if dt >= MIN_DT_RATIO * dt_base:
            return params, dt, lim
        # find the offending side by checking each corner alone, and halve it toward the start
        bad = []
        for side, vals in (("lo", lo_v), ("hi", hi_v)):
            d = step(vals)[0] if lim_of(vals) is not None else 0.0
            if d < MIN_DT_RATIO * dt_base:
                bad.append(side)
        # bisect the offending side between the start (t = 0) and its bound (t = 1), in the
        # fitted coordinate (ln for log parameters), for the largest stable fraction: halving
        # toward the start undershoots by up to the square root of the range (paper 1's film
        # damping: 1000 -> 31.6 -> 5.6, below the 8x of a thicker oil, while 10x is stable)
        for side in bad:
            def corner(t):
                v = {pp.name: pp.value for pp in params}
                for i in free:
                    pp = params[i]
                    b = pp.hi if side == "hi" else pp.lo
                    v[pp.name] = (float(np.exp(np.log(pp.value) + t * (np.log(b) - np.log(pp.value))))
                                  if pp.log else pp.value + t * (b - pp.value))
                return v

            def ok(t):
                v = corner(t)
                return lim_of(v) is not None and step(v)[0] >= MIN_DT_RATIO * dt_base

            t_ok, t_bad = 0.0, 1.0
            for _ in range(BOUND_BISECTIONS):
                t_mid = 0.5 * (t_ok + t_bad)
                if ok(t_mid):
                    t_ok = t_mid
                else:
                    t_bad = t_mid
            v = corner(t_ok)
            for i in free:
                pp = params[i]
                params[i] = (dc.replace(pp, hi=max(v[pp.name], pp.value)) if side == "hi"
                             else dc.replace(pp, lo=min(v[pp.name], pp.value)))
    return params, dt, lim


#: Finite-difference step of the Jacobian in fitted units (ln for log parameters, i.e. 2 %;
#: 2 % of the scale for linear ones). The explicit FD kernel quantises contact timing to its
#: step, so the least-squares cost wiggles on a sub-percent scale (paper 1, cam-roller
#: clearance near 76 um: +-0.3 in chi^2 over 0.1 um); with scipy's default-sized step the
#: Gauss-Newton direction follows the wiggle and stalls (one seed stopped at 72.7 um, 4 sigma
#: from the cost minimum at 77 um). 2 % is ~1.5 sigma of a backlash fitted at single-cycle
#: SNR < 1: it averages the wiggle and still resolves the statistical curvature.
FD_STEP_Z = 0.02


def _central_jacobian(fun, z, zlo, zhi, step=FD_STEP_Z):
    """Central-difference Jacobian with an absolute step (one-sided at a bound)."""
    z = np.asarray(z, float)
    cols = []
    for i in range(z.size):
        hi_z, lo_z = z.copy(), z.copy()
        hi_z[i] = min(z[i] + step, zhi[i])
        lo_z[i] = max(z[i] - step, zlo[i])
        cols.append((fun(hi_z) - fun(lo_z)) / (hi_z[i] - lo_z[i]))
    return np.column_stack(cols) if cols else np.zeros((0, 0))


def _sign_flip_p(d, rng, n_flips=N_SIGN_FLIPS):
    obs = d.mean()
    eps = rng.choice(np.array([-1.0, 1.0]), size=(n_flips, d.size))
    null = eps @ d / d.size
    return float((1 + np.count_nonzero(null >= obs - 1e-15 * abs(obs))) / (n_flips + 1))


def _whitened_cycle_errors(data, base, cand):
    """Per held-out cycle ``sum_k w_k |H_rk - P_k|^2 / sum_k w_k`` for the base and candidate.

    ``w_k = 1 / var_r(T_rk)``: inverse scatter of the training cycles' spectra at order
    ``k`` (analysis orders): the generalised-least-squares (coloured-noise) error, the same
    whitening the locate step uses; the weights come from the training cycles, so the
    held-out test stays independent of them. Units: the channel's, squared (Parseval).
    """
    orders = np.arange(data.min_order, data.max_order + 1)
    t_spec = np.fft.rfft(data.train_cycles, axis=-1)[:, orders]
    var = np.var(t_spec, axis=0, ddof=1).real
    w = 1.0 / np.maximum(var, 1e-12 * max(float(var.max()), 1e-300))
    h = np.fft.rfft(data.heldout_cycles, axis=-1)[:, orders]
    m = data.heldout_cycles.shape[-1]
    scale = 2.0 / m ** 2                  # |X_k|^2 -> mean-square contribution of order k

    def err(pred):
        p = np.fft.rfft(np.asarray(pred, float))[orders]
        return scale * (np.abs(h - p) ** 2 @ w) / w.sum() * w.size

    return err(base), err(cand)


def fit_candidate(effect, where, params, model, predictor: CyclePredictor, data: FitData, *,
                  signature=0.0, seed=0, max_nfev=40, n_coarse=7, describe_sim=None,
                  refit_offset_deg=REFIT_OFFSET_DEG, coarse_levels=2,
                  whiten_heldout=True, screen=False, start=None) -> CandidateFit:
    """Fit one candidate and score it (see the module docstring).

    Parameters
    ----------
    effect : str
        Hypothesis name (a key of ``HYPOTHESES``).
    where : Place
    params : list of Param
        From ``hypothesis.parameters(model, where, sim)`` (lo == hi: fixed).
    model : Model
        The base model.
    predictor : CyclePredictor
    data : FitData
    signature : float
        The hypothesis' signature score (reported).
    seed : int
        Seed of the sign flips.
    max_nfev : int
        Least-squares evaluations per free parameter.
    n_coarse : int
        Values of the coarse scan.
    whiten_heldout : bool
        True (default): the per-cycle held-out errors of the significance test (and of the
        tie test) weight each order by ``1 / var_k``, the scatter of the *training* cycles'
        spectra at that order (:func:`_whitened_cycle_errors`; white noise: the plain mean
        square up to a constant). A strong non-synchronous component then does not swamp
        the per-cycle improvement (a 4x sine at 147.3 Hz left p = 0.03 for a 66 %
        held-out improvement); False: plain mean squares.
    coarse_levels : int
        2 (default): a one-parameter coarse scan is followed by a second one of
        ``n_coarse - 2`` values between the best value's neighbours; 1: one scan.
    screen : bool
        True: the cheap **screen** of the two-stage diagnosis (``_diagnose``): the coarse
        scan alone, each point settled to :data:`SCREEN_FRACTION` of the noise floor, no
        least squares and no settled-from-rest check; the candidate is scored (held-out
        improvement, BIC, p) on the best scan point's warm-started cycle, ``std`` is None,
        and :attr:`CandidateFit.start` holds what a refit continues from.
    start : dict, optional
        A screen's :attr:`CandidateFit.start` (narrowed bounds, step, best scan point):
        the fit skips the bound sweep and the coarse scan and runs the least squares and
        the scored predictions from that point — the fit it would have made after the
        same scan.
    refit_offset_deg : float or None
        Every prediction (base model, each evaluation, the fitted candidate) is re-aligned
        to the training TSA within +- this bound (:func:`refine_offset`, the alignment's
        own estimator): the alignment's offset was estimated against the base model, which
        a missing effect biases (0.3-1.4 deg in the concealed-effect suite, 16 deg of phase
        at order 34 for the 283 Hz tool). A nuisance parameter of base and candidate alike,
        so it adds nothing to the parameter difference. None: the alignment's offset.

    Returns
    -------
    CandidateFit
        ``error`` set (and scores left at "no improvement") when the candidate cannot be
        simulated.
    """
    t_start = time.perf_counter()
    hyp = HYPOTHESES[effect]
    out = CandidateFit(effect, where, signature=float(signature))
    fit_orders = np.arange(data.min_order, data.max_order + 1)

    def realign(cycle, record=None):
        if not refit_offset_deg:
            return cycle
        shift = refine_offset(data.train_tsa, cycle, fit_orders, float(refit_offset_deg))
        if record is not None:      # reported: the alignment's offset + this re-estimate
            setattr(out, record, float(np.rad2deg(predictor.offset_rad + shift)))
        return _shift_cycles(cycle[None, :], shift)[0]

    free = [i for i, p in enumerate(params) if p.hi > p.lo]
    out.n_params = len(free)
    fixed = {p.name: p.value for p in params}
    nfev, cycles = [0], [0]
    try:
        if start is None:
            params, dt, lim = _stable_bounds(hyp, model, where, params, free, predictor)
        else:
            params, dt, lim = list(start["params"]), start["dt"], start["lim"]
        fixed = {p.name: p.value for p in params}
        sigma = data.sigma
        # warm starts (CyclePredictor.run_warm): the base model from the predictor's warm
        # state (its settled state; from rest when there is none), re-settled at this
        # candidate's step; every evaluation from the settled state of the nearest point
        # evaluated before (fitted coordinates z; the first from the base model's), settled
        # again to warm_fraction x the noise floor - 2-6 cycles instead of 10-40 from rest
        base_sim, base_state, fresh = _settled_base(predictor, model, dt, lim, sigma)
        cycles[0] += base_sim.cycles_simulated if fresh else 0
        base = realign(base_sim.channel, "base_offset_deg")
        y_tr = data.band(data.train_tsa)
        chain = {"state": base_state}
        states, channels = {}, {}

        def values(z):
            v = dict(fixed)
            for zi, i in zip(z, free):
                v[params[i].name] = float(np.clip(_from_z(params[i], zi), params[i].lo, params[i].hi))
            return v

        def nearest_state(z):
            """Settled state of the point evaluated so far nearest to z (the base model's)."""
            if not states:
                return chain["state"]
            pts = np.array(list(states))
            return states[tuple(pts[int(np.argmin(np.sum((pts - z) ** 2, axis=1)))])]

        last_sim = [None]

        def predict(z):
            nfev[0] += 1
            last_sim[0] = None
            z = np.asarray(z, float)
            if tuple(z) in channels:     # the same point again (the least-squares start is
                return realign(channels[tuple(z)])  # the scan's best, a bound's one-sided FD)
            sim, st = predictor.run_warm(hyp.apply(model, where, values(z)), nearest_state(z),
                                         dt_s=dt, stability=lim, noise_floor=sigma,
                                         fraction=SCREEN_FRACTION if screen else None)
            cycles[0] += sim.cycles_simulated
            states[tuple(z)] = st
            channels[tuple(z)] = sim.channel
            last_sim[0] = sim
            return realign(sim.channel)

        big = None

        def resid(z):
            nonlocal big
            try:
                r = (y_tr - data.band(predict(z))) / sigma
            except (MachdynInputError, ValueError, FloatingPointError):
                r = None
            if r is None or not np.all(np.isfinite(r)):
                if big is None:
                    big = np.full(y_tr.size, 10.0 * np.sqrt(np.mean(((y_tr - data.band(base)) /
                                                                      sigma) ** 2)) + 10.0)
                return big
            return r

        z0 = np.array([_to_z(params[i], params[i].value) for i in free])
        zlo = np.array([_to_z(params[i], params[i].lo) for i in free])
        zhi = np.array([_to_z(params[i], params[i].hi) for i in free])
        best_sim, scanned = None, False
        if free and start is not None:
            best_z = np.asarray(start["z"], float)
        elif free:
            best_z, best_c = z0, float(np.sum(resid(z0) ** 2))
            best_sim = last_sim[0]
            axes = [free.index(i) for i in hyp.coarse_parameters if i in free][:2]
            scanned = bool(axes and n_coarse > 1)
            if axes and n_coarse > 1:
                grids = [np.linspace(zlo[j], zhi[j], n_coarse)
                         for a, j in enumerate(axes)]
                pts = np.array(np.meshgrid(*grids, indexing="ij")).reshape(len(axes), -1).T
                if len(axes) == 2:      # serpentine order: each point next to the previous
                    pts = pts.reshape(n_coarse, n_coarse, 2)
                    pts[1::2] = pts[1::2, ::-1]
                    pts = pts.reshape(-1, 2)
                for point in pts:
                    z = z0.copy()
                    z[axes] = point
                    c = float(np.sum(resid(z) ** 2))
                    if c < best_c:
                        best_z, best_c, best_sim = z, c, last_sim[0]
                if len(axes) == 1 and coarse_levels > 1:
                    # a second, finer scan between the best point's neighbours: the cost of
                    # a ringing mismatch oscillates with the natural frequency (the phase
                    # wraps after a few periods), so a grid step of 0.46 in ln k (7 values
                    # over 0.25-4) leaves the LSQ in the wrong valley (paper 1's lever at
                    # 0.75 k2: stuck at the grid value 0.63)
                    j, step = axes[0], (zhi[axes[0]] - zlo[axes[0]]) / (n_coarse - 1)
                    for zj in np.linspace(max(best_z[j] - step, zlo[j]),
                                          min(best_z[j] + step, zhi[j]), n_coarse)[1:-1]:
                        z = best_z.copy()
                        z[j] = zj
                        c = float(np.sum(resid(z) ** 2))
                        if c < best_c:
                            best_z, best_c, best_sim = z, c, last_sim[0]
        if free and screen:
            if best_sim is None:
                raise MachdynInputError("no point of the coarse scan could be simulated",
                                        field="model", fix="check the hypothesis' bounds")
            z_hat, jac = best_z, None
        elif free:
            z_start = np.clip(best_z, zlo + 1e-9 * (zhi - zlo), zhi - 1e-9 * (zhi - zlo))
            ls = least_squares(resid, z_start, bounds=(zlo, zhi), x_scale="jac",
                               jac=lambda z: _central_jacobian(resid, z, zlo, zhi),
                               method="trf", max_nfev=max_nfev * len(free), xtol=1e-6, ftol=1e-8)
            z_hat, jac = ls.x, ls.jac
        else:
            z_hat, jac = np.zeros(0), np.zeros((y_tr.size, 0))
        out.start = {"params": list(params), "dt": dt, "lim": lim,
                     "z": np.asarray(best_z if free else z_hat, float), "scanned": scanned}
        out.screened = bool(screen)
        # the scored prediction. A machine with clearances can have coexisting periodic
        # motions (paper 1 with twice the cam-roller clearance: two, 2.9 % of the RMS apart,
        # one reached from rest, one from the base model's settled motion); the
        # warm-started fit follows the one it started on. The fitted candidate is settled
        # (FINAL_FRACTION of the noise floor) both from the fit's motion and from rest, as
        # the machine - and every synthetic recording - started; when they differ by more
        # than ATTRACTOR_FRACTION of the noise floor the one closer to the *training*
        # cycles is scored (which motion the machine is on is a discrete nuisance, chosen on
        # training cycles like the parameters, scored on held-out ones), and if that is the
        # motion from rest the fit is first repeated, continued from it.
        cold = dataclasses.replace(predictor, warm_state=None)

        def train_rss(sim):
            return float(np.sum((y_tr - data.band(realign(sim.channel))) ** 2))

        for attempt in range(0 if screen and free else 2):
            vals = values(z_hat)
            out.model = hyp.apply(model, where, vals)
            key = tuple(np.asarray(z_hat, float))
            c_rest, st_rest = cold.run_warm(out.model, None, dt_s=dt, stability=lim,
                                            noise_floor=sigma, fraction=FINAL_FRACTION)
            cycles[0] += c_rest.cycles_simulated
            cand = c_rest
            if not free:
                break
            c_fit, _ = predictor.run_warm(out.model, nearest_state(np.asarray(z_hat, float)),
                                          dt_s=dt, stability=lim, noise_floor=sigma,
                                          fraction=FINAL_FRACTION, max_cycles=predictor.max_warm)
            cycles[0] += c_fit.cycles_simulated
            gap = np.sqrt(np.mean(data.band(c_rest.channel - c_fit.channel) ** 2)) / sigma
            if gap <= ATTRACTOR_FRACTION:
                break
            if train_rss(c_fit) <= train_rss(c_rest):
                cand = c_fit
                break
            if attempt == 1:
                break
            out.restarts += 1
            states.clear()
            channels.clear()
            states[key] = st_rest
            ls = least_squares(resid, z_hat, bounds=(zlo, zhi), x_scale="jac",
                               jac=lambda z: _central_jacobian(resid, z, zlo, zhi),
                               method="trf", max_nfev=max_nfev * len(free), xtol=1e-6, ftol=1e-8)
            z_hat, jac = ls.x, ls.jac
        if screen and free:         # scored on the best scan point's warm-started cycle
            vals = values(z_hat)
            out.model = hyp.apply(model, where, vals)
            cand = best_sim
        s_c = realign(cand.channel, "offset_deg")
        dev = data.band(data.train_cycles - data.train_tsa) / data.sigma     # (N, M)
        std_z = np.full(len(free), np.nan)
        if free and jac is not None:
            a = jac.T @ jac
            g = dev @ jac                                                     # (N, p)
            meat = np.cov(g, rowvar=False, ddof=1).reshape(len(free), len(free)) / dev.shape[0]
            a_inv = np.linalg.pinv(a)
            std_z = np.sqrt(np.clip(np.diag(a_inv @ meat @ a_inv), 0, None))
        for i, p in enumerate(params):
            if i in free:
                k = free.index(i)
                v = vals[p.name]
                sd = v * std_z[k] if p.log else std_z[k] * _lin_scale(p)
                at_bound = abs(z_hat[k] - zlo[k]) < 1e-6 * (zhi[k] - zlo[k]) or \
                    abs(z_hat[k] - zhi[k]) < 1e-6 * (zhi[k] - zlo[k])
                out.params[p.name] = {"value": float(v), "std": float(sd) if np.isfinite(sd) else None,
                                      "unit": p.unit, "source": p.description + (" [at bound]" if at_bound else ""),
                                      "nominal": p.nominal, "initial": p.value}
        # scores
        out.predicted, out.base_predicted = s_c, base
        full = lambda x: band_limit(x, data.max_order)  # noqa: E731  (orders 0..max, NRMSE)
        out.nrmse_before = nrmse(full(data.train_tsa), full(base))
        out.nrmse_after = nrmse(full(data.train_tsa), full(s_c))
        out.heldout_nrmse_before = nrmse(full(data.heldout_tsa), full(base))
        out.heldout_nrmse_after = nrmse(full(data.heldout_tsa), full(s_c))
        rss_b = float(np.sum((y_tr - data.band(base)) ** 2))
        rss_c = float(np.sum((y_tr - data.band(s_c)) ** 2))
        out.n_eff = data.n_eff
        out.bic_delta = data.n_eff * np.log(max(rss_c, 1e-300) / max(rss_b, 1e-300)) + \
            out.n_params * np.log(data.n_eff)
        if whiten_heldout:
            e_b, e_c = _whitened_cycle_errors(data, base, s_c)
        else:
            ho = data.band(data.heldout_cycles)
            e_b = np.mean((ho - data.band(base)) ** 2, axis=1)
            e_c = np.mean((ho - data.band(s_c)) ** 2, axis=1)
        out.improvement, out.heldout_sq_error = e_b - e_c, e_c
        out.p_value = _sign_flip_p(out.improvement, np.random.default_rng(seed))
        out.description = hyp.describe(where, vals, cand)
    except Exception as exc:  # noqa: BLE001 - a candidate that cannot run is reported, not fatal
        out.error = f"{type(exc).__name__}: {exc}"
    out.nfev, out.runtime_s = nfev[0], time.perf_counter() - t_start
    out.cycles_simulated = cycles[0]
    from machdyn.integrators.specialise import max_kernel_signatures
    out.kernel_signatures = max_kernel_signatures()
    return out


def simulated_recording(model, *, channel_dof, quantity="acceleration", n_cycles,
                        cycle_frequency_hz, fs_hz=10000.0, noise_sigma=0.0, seed=0,
                        settle_cycles=None, simulation_rate_hz=None,
                        source="machdyn.diagnose.simulated_recording") -> "Recording":
    """A **synthetic** recording of a model in stationary operation: one channel + white
    Gaussian noise (seeded).

    The start transient is discarded: the recording begins after ``settle_cycles`` whole
    cycles (cycle angle 0 at its t = 0), as a recording of a running machine does.

    Parameters
    ----------
    model : Model
        The "true" machine.
    channel_dof : str
        Coordinate the channel measures.
    quantity : {"acceleration", "velocity", "displacement"}
    n_cycles : float
        Record length in cycles.
    cycle_frequency_hz : float
        Speed (one cycle per revolution), rev/s; written as the sidecar's speed.
    fs_hz : float
        Sample rate, Hz.
    noise_sigma : float
        Standard deviation of the added noise, SI unit of the channel.
    seed : int
        Seed of the noise (numpy ``default_rng``).
    settle_cycles : int, optional
        Cycles simulated and discarded before the recording starts. Default: until the
        channel's cycle-to-cycle RMS change (cycle orders 1-127) is below 1e-3 of its RMS
        (at most 60 cycles). Paper 1's model with g2 = 60 um needs 12 (its change is 4.3 %
        after the first cycle, 0.47 % after 10); without the guide friction it never
        settles below 2e-4 (a period-3 motion of 0.02-0.04 %), hence 1e-3, not less.
    simulation_rate_hz : float, optional
        Output rate of the simulation before the spline onto ``fs_hz`` (default ``fs_hz``).
        The automatic time step follows the output rate; give the diagnosis predictor's
        (``2048 x cycle_frequency_hz``) so that recording and prediction share a step — a
        stiff contact (the adams-gear mesh) otherwise differs by ~1 % between steps.

    Returns
    -------
    machdyn.io.Recording
        Channel ``"signal"`` with ``dof = channel_dof``, ``synthetic=True``.
    """
    from machdyn.io import Recording
    what = {"acceleration": "acceleration", "velocity": "velocity", "displacement": "position"}[quantity]
    if settle_cycles is None:
        settle_cycles = _settle_count(model, channel_dof, what, cycle_frequency_hz)
    t_settle = int(settle_cycles) / cycle_frequency_hz
    res = simulate(model, t_settle + n_cycles / cycle_frequency_hz + 4.0 / fs_hz,
                   output_rate_hz=float(simulation_rate_hz or fs_hz))
    # output samples sit at block centres; a cubic spline puts them on t_settle + k / fs
    # (whole settle cycles: cycle angle 0 at the recording's t = 0) with negligible loss in
    # the band below 0.4 fs
    from scipy.interpolate import CubicSpline
    n = int(round(n_cycles / cycle_frequency_hz * fs_hz))
    y = CubicSpline(res.time_s, res.coordinate(channel_dof, what))(t_settle + np.arange(n) / fs_hz)
    y = y + np.random.default_rng(seed).normal(0.0, noise_sigma, y.size)
    return Recording.from_arrays(fs_hz, {"signal": y}, quantities={"signal": quantity},
                                 dofs={"signal": channel_dof}, synthetic=True,
                                 source=f"{source}: model {model.name}, noise {noise_sigma:g}, seed {seed}",
                                 speed_hz=cycle_frequency_hz)


def _settle_count(model, dof, what, cycle_frequency_hz, *, rel_tol=1e-3, max_cycles=60):
    """Cycles after which ``dof``'s ``what`` changes by less than ``rel_tol`` x its RMS."""
    probe = CyclePredictor(Target("probe", dof, what, ""), cycle_frequency_hz, 256, 127,
                           1, 0.0, None, 2048, 1, max_cycles, 0.05, rel_tol)
    return probe.settling(model)[0]
