"""adams-gear fault cases as edits of the gear-pair model (public ``Model`` API only).

The paper names local tooth damage, misalignment and eccentricity as the next steps. Each is
an edit of the contact stiffness tables over the pinion angle ``theta1`` (the physics stays
in the element library: the contact elements already take a periodic stiffness table):

- **tooth damage** (:func:`with_tooth_damage`): the pair of one pinion tooth loses a fraction
  of its stiffness (:func:`machdyn.elements.gear_mesh.tooth_damage_stiffness_table`), so the
  table covers one pinion revolution (2 pi) instead of one mesh cycle;
- **misalignment** (:func:`with_misalignment`): a tilted (wobbling) pinion carries the load
  on part of the face width, and the part moves with the shaft. This is modelled as a
  stiffness modulation once per pinion revolution,
  ``k(theta1) = k_healthy(theta1) [1 - a (1 - cos theta1) / 2]``, with depth ``a`` in [0, 1).
  It is a modelling choice of this study; no misalignment law is in the element library.

- **eccentricity** (:func:`with_eccentricity`): an eccentric pinion changes the line-of-action
  geometry, not the stiffness: the first term of the coupling ``delta`` (master theta1,
  ratio rb1) becomes ``T(theta1) = rb1 + e cos(theta1 + phi)``, periodic over one pinion
  revolution, so ``delta`` gains ``e (sin(theta1 + phi) - sin phi)`` exactly at the nodes
  (the coupling integrates the piecewise-linear ratio exactly; between nodes the error is
  ``<= e (2 pi / n)^2 / 8``). Edited through ``Model.with_coupling(..., periodic=True)``.
"""
from __future__ import annotations

import numpy as np

from machdyn.elements.gear_mesh import iso6336_single_stiffness, tooth_damage_stiffness_table
from machdyn.errors import MachdynInputError

__all__ = ["mesh_contact_elements", "with_tooth_damage", "with_misalignment", "with_eccentricity"]


def mesh_contact_elements(model, over: str = "theta1") -> list[str]:
    """Ids of the elements whose ``stiffness`` is a periodic table over ``over``."""
    out = []
    for el in model.elements:
        k = el.params.get("stiffness")
        if getattr(k, "over", None) == over and getattr(k, "periodic", False):
            out.append(el.id)
    if not out:
        raise MachdynInputError(f"no element with a periodic stiffness table over '{over}'",
                                field="elements", fix="use params/models/adams_gear_pair.yaml")
    return out


def _edit_tables(model, make_y):
    from machdyn.models.model import PositionTable
    for eid in mesh_contact_elements(model):
        k = model.element(eid).params["stiffness"]
        x, y = make_y(np.asarray(k.x, float), np.asarray(k.y, float))
        model = model.with_params(eid, stiffness=PositionTable(x, y, k.over, True))
    return model


def with_tooth_damage(model, stiffness_loss: float, *, tooth: int = 0, teeth: int = 23,
                      contact_ratio: float | None = None):
    """The model with one pinion tooth's pair weakened by ``stiffness_loss``.

    Parameters
    ----------
    model : Model
        The gear-pair model (contact stiffness tabulated over one mesh cycle of theta1).
    stiffness_loss : float
        Lost fraction of the damaged pair's stiffness, [0, 1).
    tooth : int
        Index of the damaged pinion tooth.
    teeth : int
        Pinion teeth (23).
    contact_ratio : float, optional
        Transverse contact ratio (default: from :func:`pair_values`).

    Returns
    -------
    Model
        Each contact stiffness table now covers one pinion revolution, periodic over 2 pi,
        equal to the healthy table repeated except while the damaged pair is engaged.
    """
    from ._pair_model import pair_values
    eps = pair_values()["eps_alpha"] if contact_ratio is None else float(contact_ratio)
    ks = iso6336_single_stiffness(teeth, 36)        # only the shape matters: rescaled below
    healthy = tooth_damage_stiffness_table(teeth=teeth, damaged_tooth=tooth, stiffness_loss=0.0,
                                           contact_ratio=eps, single_stiffness_n_per_m=ks)
    damaged = tooth_damage_stiffness_table(teeth=teeth, damaged_tooth=tooth,
                                           stiffness_loss=stiffness_loss, contact_ratio=eps,
                                           single_stiffness_n_per_m=ks)
    xd, yd = damaged.as_table()[:2]
    shape = np.asarray(yd, float) / healthy.mean()

    def make(x, y):
        level = np.trapezoid(y, x) / (x[-1] - x[0])          # the element's own mean level
        return np.asarray(xd, float), level * shape
    return _edit_tables(model, make)


def with_misalignment(model, depth: float, *, n_per_revolution: int = 23 * 72):
    """The model with the contact stiffness modulated once per pinion revolution.

    ``k(theta1) = k_healthy(theta1) [1 - depth (1 - cos theta1) / 2]`` (module docstring), on
    a table of one pinion revolution with ``n_per_revolution`` nodes plus the healthy table's
    own nodes.

    Raises
    ------
    MachdynInputError
        ``depth`` outside [0, 1).
    """
    if not 0.0 <= depth < 1.0:
        raise MachdynInputError(f"misalignment depth {depth!r}", field="depth",
                                fix="give the fraction of stiffness lost at the worst angle, in [0, 1)")

    def make(x, y):
        period = x[-1] - x[0]
        n_cycles = int(round(2 * np.pi / period))
        xs = np.unique(np.concatenate([(x[None, :-1] + period * np.arange(n_cycles)[:, None]).ravel(),
                                       np.linspace(0, 2 * np.pi, n_per_revolution + 1)]))
        yk = np.interp(np.mod(xs - x[0], period) + x[0], x, y)
        return xs, yk * (1.0 - depth * (1.0 - np.cos(xs)) / 2.0)
    return _edit_tables(model, make)


def with_eccentricity(model, eccentricity_m: float, *, phase_rad: float = 0.0,
                      coupling: str = "delta", n_per_revolution: int = 23 * 72):
    """The model with an eccentric pinion: ``delta += e (sin(theta1 + phi) - sin phi)``.

    Parameters
    ----------
    model : Model
        The gear-pair model; the first term of ``coupling`` is the pinion angle with a
        constant ratio rb1 (m/rad).
    eccentricity_m : float
        Eccentricity e of the pinion [m], >= 0.
    phase_rad : float
        Angle phi of the eccentricity at theta1 = 0 [rad].
    coupling : str
        Id of the line-of-action coupling.
    n_per_revolution : int
        Nodes of the ratio table over one revolution.

    Returns
    -------
    Model

    Raises
    ------
    MachdynInputError
        A negative eccentricity, or a first term that is not a constant ratio.
    """
    if not eccentricity_m >= 0.0:
        raise MachdynInputError(f"eccentricity {eccentricity_m!r}", field="eccentricity_m",
                                fix="give the pinion eccentricity e >= 0 in metres")
    c = next((c for c in model.couplings if c.id == coupling), None)
    ratio = np.asarray(c.ratio, float) if c is not None else np.array([np.nan, 0.0])
    if c is None or np.ptp(ratio) != 0.0:
        raise MachdynInputError(f"coupling '{coupling}' has no constant first term",
                                field="coupling", fix="use params/models/adams_gear_pair.yaml (delta)")
    theta = np.linspace(0.0, 2.0 * np.pi, int(n_per_revolution) + 1)
    t = ratio[0] + float(eccentricity_m) * np.cos(theta + float(phase_rad))
    t[-1] = t[0]                                   # exactly periodic
    return model.with_coupling(coupling, ratio_x=theta, ratio=t, periodic=True)
