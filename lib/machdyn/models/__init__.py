"""Declarative lumped-parameter models (component element method).

A model is a YAML file (docs/model-format.md): dofs, prescribed inputs, couplings with a
position-dependent ratio, and elements from :mod:`machdyn.elements`. Public API:

- :func:`load_model` (file -> :class:`Model`), edits ``Model.with_element /
  without_element / with_params / with_dof / with_input / with_coupling`` (each returns a new model)
- :func:`simulate` -> :class:`SimulationResult` (``.to_dataframe()``); a run may start
  from a :class:`SimulationState` (warm start) and return states at chosen times
- :func:`modal_analysis`, :func:`natural_frequencies_over_stroke`
- :func:`stable_time_step`
"""
from machdyn.integrators.stability import StabilityLimit, stable_time_step
from machdyn.models._loader import load_model
from machdyn.models.modal import (ModalResult, linearised_matrices, modal_analysis,
                                  natural_frequencies_over_stroke)
from machdyn.models.model import (CompiledModel, Coupling, Dof, Element, Input, Model,
                                  PositionTable)
from machdyn.models.result import SimulationResult
from machdyn.models.simulate import SimulationState, simulate

__all__ = ["load_model", "Model", "CompiledModel", "Dof", "Input", "Coupling", "Element",
           "PositionTable", "simulate", "SimulationState", "SimulationResult", "modal_analysis",
           "natural_frequencies_over_stroke", "linearised_matrices", "ModalResult",
           "stable_time_step", "StabilityLimit"]
