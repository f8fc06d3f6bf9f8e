"""machdyn — a reproducible workbook for machine dynamics and condition monitoring.

Layers (each a subpackage, one concept per module):

- :mod:`machdyn.signal`      signal processing (spectra, PSD, TSA, statistics, envelope,
                              FRF, filter function, wavelets, rotating-machine helpers)
- :mod:`machdyn.io`          recordings (CSV + JSON sidecar, npz, mat, wav), atomic writes
- :mod:`machdyn.models`      declarative lumped-parameter models (component element method)
- :mod:`machdyn.elements`    the element library (springs, gaps, Hertz, squeeze film, friction)
- :mod:`machdyn.integrators` time stepping (compiled finite-difference kernel, scipy reference)
- :mod:`machdyn.plotting`    figure helpers (the only layer that imports matplotlib)
- :mod:`machdyn.reproduce`   the notebook runner and the reproduction report

Bad input anywhere raises :class:`machdyn.errors.MachdynInputError`.
"""
from .errors import MachdynInputError

__version__ = "0.1.0"
__all__ = ["MachdynInputError", "__version__"]
