"""machdyn.bench — the virtual test bench (SYNTHETIC data standing in for unpublished measurements).

Dalpiaz & Maggiore (1992) do not publish their recordings. The bench produces synthetic
ones from a richer "truth" mechanism model (:mod:`machdyn.models`) through

* :class:`CaseStructure` — a modal model of the machine case: bearing forces (N) ->
  case acceleration (m/s^2), exact FOH discretisation, exact FRF;
* :class:`AcquisitionChain` — sensor resonance, AC coupling, anti-alias filter,
  decimation, noise, ADC quantisation (seeded);
* :func:`tach_signal` — the once-per-revolution inductive-probe tach;
* :func:`write_bench_recording` — CSV + JSON sidecar with ``synthetic: true``;
* :class:`LaserVibrometer` — velocity + displacement channels of a laser vibrometer
  (Rivola et al. c. 2002), :func:`numerical_acceleration` (the paper's numerical
  derivative) and its exact :func:`derivative_frequency_response`.

Parameters: ``params/dalpiaz1992_bench.yaml`` (:func:`load_bench_params`). Everything the
bench writes says "synthetic". See ``docs/virtual-bench.md``. No plotting here.
"""
from ._acquisition import (AcquisitionChain, AcquisitionInfo, ClippingWarning,
                           decimation_factor, quantise)
from ._bench_recording import BENCH_SOURCE, write_bench_recording
from ._case_structure import CaseMode, CaseStructure, foh_frf_error_bound
from ._params import BENCH_PARAMS_FILE, load_bench_params
from ._oos_truth import OOS_SUITE_FILE, OosCase, OosSuite, load_oos_suite, oos_recording
from ._tach import cam_angle_constant_speed, tach_signal, tach_times_from_angle
from ._vibrometer import (DERIVATIVE_METHODS, LaserVibrometer, VibrometerRecord,
                          derivative_frequency_response, numerical_acceleration)

__all__ = ["AcquisitionChain", "AcquisitionInfo", "ClippingWarning", "decimation_factor",
           "quantise", "BENCH_SOURCE", "write_bench_recording", "CaseMode", "CaseStructure",
           "foh_frf_error_bound", "BENCH_PARAMS_FILE", "load_bench_params",
           "cam_angle_constant_speed", "tach_signal", "tach_times_from_angle",
           "DERIVATIVE_METHODS", "LaserVibrometer", "VibrometerRecord",
           "derivative_frequency_response", "numerical_acceleration",
           "OOS_SUITE_FILE", "OosCase", "OosSuite", "load_oos_suite", "oos_recording"]
