"""The check of tests/test_specialise.py: a model's specialised kernel gives the generic
kernel's histories bit for bit. A module of its own (``from _specialise_check import
assert_specialised_equals_generic``) so that the large cases live in test files of their
own, which pytest-xdist (``--dist loadfile``) gives to another worker: each case compiles
a new structure cold.
"""
from __future__ import annotations

import numpy as np

from machdyn.models import simulate

HISTORIES = ("position", "velocity", "acceleration", "coupled_position", "coupled_velocity",
             "coupled_acceleration", "element_force", "element_state", "input_position",
             "input_velocity", "reaction_force")


def assert_specialised_equals_generic(name, model, t_end=0.25):
    """Run ``model`` (started off equilibrium) through both kernels for ``t_end`` [s] and
    require identical histories and energies."""
    # a start off equilibrium, so that models driven by a placeholder input (constant) move
    d0 = model.dofs[0]
    model = model.with_params(d0.id, velocity=d0.velocity + 0.05)
    gen = simulate(model, t_end, kernel="generic")
    spe = simulate(model, t_end, kernel="specialised")
    assert gen.info["kernel"] == "generic" and spe.info["kernel"] == "specialised"
    for h in HISTORIES:
        np.testing.assert_array_equal(getattr(spe, h), getattr(gen, h), err_msg=f"{name}.{h}")
    for k in gen.energy:
        np.testing.assert_array_equal(spe.energy[k], gen.energy[k], err_msg=f"{name}.{k}")
    # the run moved: the comparison is not one of zeros
    assert max(np.ptp(getattr(gen, h)) for h in ("position", "reaction_force")
               if getattr(gen, h).size) > 0
