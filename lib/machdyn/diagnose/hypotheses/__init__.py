"""Hypothesis library of the discrepancy diagnosis: one class per missing physics.

The contract is :class:`~machdyn.diagnose.hypotheses.base.Hypothesis` (``base.py``); the
families: :mod:`.friction` (``coulomb_friction``), :mod:`.contact` (``backlash``,
``hertz_contact``, ``squeeze_film``), :mod:`.stiffness` (``stiffness_change``,
``damping_change``, ``position_dependent_stiffness``), :mod:`.mode`
(``unmodelled_mode``), :mod:`.inputs` (``speed_fluctuation``, ``profile_error``), :mod:`.gear`
(``mesh_stiffness_variation``, ``tooth_damage``, ``misalignment``, ``eccentricity``: models
with a gear mesh, found by structure), :mod:`.nonlinear` (``nonlinear_stiffness``, a cubic
spring).
:data:`HYPOTHESES` maps every effect name of the vocabulary to an instance.
"""
from .base import EFFECTS, CycleSimulation, Hypothesis, Param, Place
from .contact import Backlash, HertzContact, SqueezeFilm
from .friction import CoulombFriction
from .gear import Eccentricity, MeshStiffnessVariation, Misalignment, ToothDamage
from .inputs import ProfileError, SpeedFluctuation, with_input_law
from .mode import UnmodelledMode
from .nonlinear import NonlinearStiffness
from .stiffness import DampingChange, PositionDependentStiffness, StiffnessChange

__all__ = ["EFFECTS", "HYPOTHESES", "Hypothesis", "Param", "Place", "CycleSimulation",
           "get_hypotheses", "with_input_law"]

HYPOTHESES = {h.effect: h for h in (Backlash(), CoulombFriction(), HertzContact(), SqueezeFilm(),
                                    PositionDependentStiffness(), UnmodelledMode(),
                                    SpeedFluctuation(), ProfileError(), StiffnessChange(),
                                    DampingChange(), MeshStiffnessVariation(), ToothDamage(),
                                    Misalignment(), Eccentricity(), NonlinearStiffness())}
assert tuple(HYPOTHESES) == EFFECTS


def get_hypotheses(effects=None) -> list:
    """The hypotheses for a list of effect names (None: the whole vocabulary).

    Raises
    ------
    MachdynInputError
        An effect name outside the vocabulary.
    """
    from machdyn.errors import MachdynInputError
    if effects is None:
        return list(HYPOTHESES.values())
    if isinstance(effects, str):
        effects = [e.strip() for e in effects.split(",") if e.strip()]
    bad = [e for e in effects if e not in HYPOTHESES]
    if bad:
        raise MachdynInputError(f"unknown effect(s) {', '.join(bad)}", field="effects",
                                fix=f"use names of the vocabulary: {', '.join(EFFECTS)}")
    return [HYPOTHESES[e] for e in effects]
