"""Time integration of compiled models (know nothing of a particular machine).

- :mod:`~machdyn.integrators.fd_kernel`  the paper's explicit finite-difference scheme,
  one generic ``@njit(cache=True)`` kernel (the reference)
- :mod:`~machdyn.integrators.specialise` the same kernel specialised to a model's
  structure (generated, compiled once per structure, cached on disk)
- :mod:`~machdyn.integrators.reference`  scipy solve_ivp with friction switching events
- :mod:`~machdyn.integrators.stability`  the paper's stability rules over the stroke
- :mod:`~machdyn.integrators.decimation` block-average + FIR output decimation
- :mod:`~machdyn.integrators.convergence` the FD step's accuracy band by band against the
  reference path (``step_convergence``)
"""
from machdyn.integrators.decimation import decimation_plan, decimation_response
from machdyn.integrators.fd_kernel import fd_kernel
from machdyn.integrators.reference import integrate_reference
from machdyn.integrators.stability import StabilityLimit, stable_time_step

__all__ = ["fd_kernel", "integrate_reference", "stable_time_step", "StabilityLimit",
           "decimation_plan", "decimation_response"]
