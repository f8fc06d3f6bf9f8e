"""The hypothesis contract: a named missing physics, where it can act, its parameters, the
model edit that adds it, and a cheap signature test of the located residual.

A :class:`Hypothesis` is generic: :meth:`Hypothesis.places` derives the candidate places
from the model's *structure* (its elements, dofs, inputs) and the located mismatch (its
bands), never from a known answer. :meth:`Hypothesis.apply` edits the model through the
public edit API (:meth:`machdyn.models.Model.with_params` / ``with_element`` /
``without_element`` / ``with_dof``). :meth:`Hypothesis.signature` scores how well the
*located* residual shows the effect's fingerprint; the diagnosis uses it to order and
prune candidates, never to decide (the refit decides, ``machdyn.diagnose._fit``).

Parameters are SI with bounds; ``log=True`` parameters are fitted in ``ln(value)`` (scale
parameters spanning decades). ``nominal=True`` marks a parameter the model already had
(refitted because the effect interacts with it) as opposed to a new one.
"""
from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field

import numpy as np

from machdyn.models.model import PositionTable

__all__ = ["EFFECTS", "Param", "Place", "Hypothesis", "CycleSimulation", "band_limit",
           "template_correlation", "event_concentration", "envelope_correlation",
           "element_force_envelope", "force_envelope_signature",
           "scale_stiffness", "stiffness_range", "near", "dof_mass", "coordinate_history"]

#: The issue's vocabulary (issue 5; the gear effects of issue 12; issue 13's cubic spring).
EFFECTS = ("backlash", "coulomb_friction", "hertz_contact", "squeeze_film",
           "position_dependent_stiffness", "unmodelled_mode", "speed_fluctuation",
           "profile_error", "stiffness_change", "damping_change",
           "mesh_stiffness_variation", "tooth_damage", "misalignment", "eccentricity",
           "nonlinear_stiffness")


@dataclass(frozen=True)
class Param:
    """One fitted parameter.

    Attributes
    ----------
    name : str
        Self-explaining name, e.g. ``"seal_force"``.
    value : float
        Initial value (SI).
    lo, hi : float
        Bounds (SI); ``lo > 0`` when ``log``.
    unit : str
        SI unit (``"1"`` dimensionless).
    log : bool
        Fit ``ln(value)`` (positive scale parameters over decades).
    nominal : bool
        A parameter the model already had (refitted), not a new one.
    description : str
        What it is, for the report.
    """

    name: str
    value: float
    lo: float
    hi: float
    unit: str
    log: bool = False
    nominal: bool = False
    description: str = ""


@dataclass(frozen=True)
class Place:
    """Where a hypothesis acts.

    Attributes
    ----------
    element : str or None
        Element id (an existing element edited, or the element a new one replaces).
    dofs : tuple of str
        Coordinates involved (dof, input or coupled ids).
    band_hz : tuple or None
        The located band the hypothesis explains (``unmodelled_mode``), Hz.
    coordinate : str or None
        Coordinate a position-dependent parameter is tabulated over.
    orders : tuple of int
        Cycle orders a parametrisation uses (``profile_error``).
    window_deg : tuple or None
        Angle window of ``coordinate`` a localised effect acts in, deg (``tooth_damage``:
        the damaged tooth's engagement over the pinion angle).
    """

    element: str | None = None
    dofs: tuple = ()
    band_hz: tuple | None = None
    coordinate: str | None = None
    orders: tuple = ()
    window_deg: tuple | None = None

    @property
    def label(self) -> str:
        """Short human-readable place, e.g. ``"y3"`` or ``"rod over x2"``."""
        parts = [self.element] if self.element else list(self.dofs)
        s = "+".join(p for p in parts if p)
        if self.coordinate:
            s += f" over {self.coordinate}"
        if self.window_deg is not None:
            s += f" {self.window_deg[0]:.0f}-{self.window_deg[1]:.0f} deg"
        if self.band_hz is not None:
            s += f" @{0.5 * (self.band_hz[0] + self.band_hz[1]):.0f} Hz"
        return s

    def to_dict(self) -> dict:
        """The ``where`` object of a report candidate."""
        d = {"element": self.element, "dofs": list(self.dofs), "label": self.label}
        if self.band_hz is not None:
            d["bands_hz"] = [[float(self.band_hz[0]), float(self.band_hz[1])]]
        if self.coordinate is not None:
            d["coordinate"] = self.coordinate
        if self.orders:
            d["orders"] = [int(k) for k in self.orders]
        if self.window_deg is not None:
            d["windows_deg"] = [[float(self.window_deg[0]), float(self.window_deg[1])]]
        return d


@dataclass
class CycleSimulation:
    """One settled cycle of a simulation on the alignment's angle grid.

    Attributes
    ----------
    result : machdyn.models.SimulationResult
        The whole run (warm-up included).
    start_index : int
        Output sample where the settled cycle starts.
    samples : int
        Output samples per cycle.
    shift_s : float
        Time of output sample ``start_index`` minus the cycle start, s.
    samples_per_cycle : int
        Angle samples of the alignment grid.
    offset_rad : float
        The alignment's angle offset (recorded(theta) ~ simulated(theta - offset)).
    max_order : int
        Highest order kept.
    cycle_frequency_hz : float
    channel : ndarray
        The compared channel on the angle grid (band-limited, offset applied).
    """

    result: object
    start_index: int
    samples: int
    shift_s: float
    samples_per_cycle: int
    offset_rad: float
    max_order: int
    cycle_frequency_hz: float
    channel: np.ndarray = field(default=None)

    def cycle(self, history, *, band_limit_orders: bool = False) -> np.ndarray:
        """Any output history (e.g. ``result.force("rod")``) as one cycle on the angle grid.

        Parameters
        ----------
        history : ndarray, shape (n_t,)
        band_limit_orders : bool
            Keep only orders ``0 ... max_order`` (default: linear interpolation, no
            ringing at steps — for event detection).

        Returns
        -------
        ndarray, shape (samples_per_cycle,)
            Aligned with the recording's cycle angle (offset applied).
        """
        seg = np.asarray(history, float)[self.start_index:self.start_index + self.samples]
        n = seg.size
        theta_out = (np.arange(n) + self.shift_s * self.cycle_frequency_hz * n) / n
        m = self.samples_per_cycle
        # recorded angle phi corresponds to model angle phi - offset
        grid = (np.arange(m) / m - self.offset_rad / (2 * np.pi)) % 1.0
        out = np.interp(grid, theta_out, seg, period=1.0)
        return band_limit(out, self.max_order) if band_limit_orders else out


def band_limit(x, max_order: int, min_order: int = 0) -> np.ndarray:
    """Keep cycle orders ``min_order ... max_order`` of one periodic cycle (ideal filter)."""
    spec = np.fft.rfft(np.asarray(x, float))
    spec[max_order + 1:] = 0
    spec[:min_order] = 0
    return np.fft.irfft(spec, n=np.asarray(x).size)


def template_correlation(residual, templates, max_order: int, min_order: int = 1) -> float:
    """Fraction of the residual's energy explained by the span of physics templates.

    Both are band-limited to the analysis orders; the templates' least-squares projection
    is used (``R^2`` of the residual regressed on them), in [0, 1].
    """
    r = band_limit(residual, max_order, min_order)
    t = np.atleast_2d([band_limit(x, max_order, min_order) for x in np.atleast_2d(templates)])
    t = t[np.linalg.norm(t, axis=1) > 0]
    den = float(r @ r)
    if t.size == 0 or den == 0:
        return 0.0
    coef, *_ = np.linalg.lstsq(t.T, r, rcond=None)
    fit = t.T @ coef
    return float(np.clip(fit @ fit / den, 0.0, 1.0))


def _envelope(x, max_order, min_order=1):
    spec = np.fft.rfft(band_limit(x, max_order, min_order))
    spec[1:] *= 2
    return np.abs(np.fft.ifft(np.r_[spec, np.zeros(np.asarray(x).size - spec.size)]))


def event_concentration(residual, mask, max_order: int) -> float:
    """How much more of the residual's energy lies inside ``mask`` than its share of the cycle.

    Returns ``(energy fraction inside) - (angle fraction inside)`` in [-1, 1]: 0 for a
    residual spread evenly, near 1 for one confined to the masked angles.
    """
    e = _envelope(residual, max_order) ** 2
    m = np.asarray(mask, bool)
    if e.sum() == 0 or not m.any() or m.all():
        return 0.0
    return float(e[m].sum() / e.sum() - m.mean())


def envelope_correlation(residual, weight, max_order: int) -> float:
    """Pearson correlation of the residual's envelope with a non-negative weight (clipped at 0)."""
    e = _envelope(residual, max_order)
    w = np.asarray(weight, float)
    if np.std(e) == 0 or np.std(w) == 0:
        return 0.0
    return float(max(np.corrcoef(e, w)[0, 1], 0.0))


def element_force_envelope(sim, element_id: str) -> np.ndarray:
    """|force| of one element over the simulated cycle [N]: the weight of force-driven signatures.

    An effect that lives in an element (Hertz stiffening, a stiffness or damping change)
    produces a residual whose envelope follows that element's force over the cycle.
    """
    return np.abs(sim.cycle(sim.result.force(element_id)))


def force_envelope_signature(alignment, sim, element_id: str, extra_weight=None) -> float:
    """Correlation of the residual envelope with an element's |force| (optionally weighted)."""
    w = element_force_envelope(sim, element_id)
    if extra_weight is not None:
        w = w * extra_weight
    return envelope_correlation(alignment.residual_tsa, w, alignment.max_order)


def near(mask, halfwidth: int) -> np.ndarray:
    """Dilate a boolean mask on the circle by ``halfwidth`` samples."""
    m = np.asarray(mask, bool)
    out = m.copy()
    for s in range(1, int(halfwidth) + 1):
        out |= np.roll(m, s) | np.roll(m, -s)
    return out


def scale_stiffness(value, factor):
    """A stiffness (constant or :class:`PositionTable`) times ``factor``."""
    if isinstance(value, PositionTable):
        return dataclasses.replace(value, y=np.asarray(value.y) * factor)
    return float(value) * factor


def stiffness_range(value) -> tuple:
    """(min, max) of a stiffness (constant or table), N/m."""
    if isinstance(value, PositionTable):
        return float(np.min(value.y)), float(np.max(value.y))
    return float(value), float(value)


class Hypothesis:
    """Base class of a hypothesis (see the module docstring).

    Subclasses set :attr:`effect` (one of :data:`EFFECTS`), :attr:`physics` (one line
    with the reference) and implement :meth:`places`, :meth:`parameters`, :meth:`apply`,
    :meth:`signature`.
    """

    effect: str = ""
    physics: str = ""
    #: indices of the (at most two) parameters the coarse grid scans (7 x 7 values) before
    #: the least-squares refinement; () for none
    coarse_parameters: tuple = (0,)

    def places(self, model, mismatch=None, sim=None) -> list:
        """Where the effect can apply in this model (list of :class:`Place`)."""
        raise NotImplementedError

    def parameters(self, model, where: Place, sim=None) -> list:
        """Fitted parameters with initial values and bounds (list of :class:`Param`)."""
        raise NotImplementedError

    def apply(self, model, where: Place, params: dict):
        """The model with the effect added at ``where`` (a new :class:`~machdyn.models.Model`).

        Parameters
        ----------
        model : Model
        where : Place
        params : dict
            Parameter name -> SI value, every name of :meth:`parameters`.
        """
        raise NotImplementedError

    def signature(self, alignment, mismatch, model, sim: CycleSimulation, where: Place) -> float:
        """Fingerprint score of the located residual for this effect at ``where``, in [0, 1].

        Orders and prunes candidates; never decides.
        """
        raise NotImplementedError

    def describe(self, where: Place, params: dict, sim: CycleSimulation | None = None) -> str:
        """One engineer's sentence on what the fitted effect is."""
        return f"{self.effect.replace('_', ' ')} at {where.label}"


def dof_mass(model, coordinate: str) -> float | None:
    """Mass of a dof, or of the master of a coupled coordinate (None for ground / inputs)."""
    for d in model.dofs:
        if d.id == coordinate:
            return float(d.mass)
    for c in model.couplings:
        if c.id == coordinate:
            return dof_mass(model, c.master)
    return None


def coordinate_history(sim, coordinate: str, what: str = "position"):
    """History of any coordinate of a SimulationResult (ground: zeros)."""
    r = sim.result if isinstance(sim, CycleSimulation) else sim
    if coordinate == "ground":
        return np.zeros_like(r.time_s)
    return r.coordinate(coordinate, what)
