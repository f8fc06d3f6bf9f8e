"""machdyn.studies.rivola2002 — Rivola, Carlini & Dalpiaz (c. 2002), the desmodromic valve train.

Paper-specific code only (no element physics; the model itself is the file
``params/models/rivola2002_12dof.yaml`` on the shared element library):

- :mod:`._params`: loaders of the three paper tables, the reconstructed cam pair
  (:func:`rivola2002_cam_pair`) and the position-dependent rocker stiffness
  (:class:`RockerStiffness`);
- :mod:`._model`: the values the paper describes but does not print (transmission ratios
  of the camshaft bending, Hertz and squeeze-film geometry, belt spans, spring pre-load,
  damping assignment): :func:`derive_12dof`, the ``derive:`` hook of the model files;
- :mod:`._drive`: the camshaft drive (:func:`rivola2002_cam_input`, the rigid-camshaft
  limit of ``params/models/rivola2002_valvetrain.yaml``), the 12-dof model at a speed
  (:func:`rivola2002_12dof`), the camshaft's second valve (:func:`with_second_mechanism`);
- :mod:`._bench`: the virtual bench truth (:func:`rivola2002_truth_model`, SYNTHETIC);
- :mod:`._acceleration`: Figs. 4-6, model vs bench valve acceleration
  (:func:`valve_acceleration_comparison`);
- :mod:`._driveline`: Fig. 11, camshaft-pulley speed and the stiffer-belt what-if
  (:func:`pulley_speed_cycle`);
- :mod:`._closure`: Figs. 7 and 13, seat impact, bounces, final closure (:func:`closure_events`);
- :mod:`._forces`: Figs. 10 and 12, the positive cam-rocker contact force, nominal and
  increased backlashes (:func:`contact_force_cycle`);
- :mod:`._constant_stiffness`: Fig. 9, the constant-rocker-stiffness variant
  (:func:`with_constant_rocker_stiffness`) and the oscillation period of a phase;
- :mod:`._diagnosis`: the paper's own diagnosis and the concealed what-ifs
  (:func:`run_rivola2002_suite`, registered in ``params/suites/diagnose_rivola2002.yaml``);
- :mod:`._wavelet_map`: Fig. 8, the dynamic part of the valve acceleration, model and bench
  (:func:`dynamic_valve_acceleration`) for the wavelet maps.

Every name is re-exported by :mod:`machdyn.studies` too.
"""

from machdyn.studies.rivola2002 import (_acceleration, _bench, _closure, _constant_stiffness,
                                        _diagnosis, _drive, _driveline, _forces, _model, _params,
                                        _wavelet_map)
from machdyn.studies.rivola2002._wavelet_map import *  # noqa: F401,F403
from machdyn.studies.rivola2002._diagnosis import *  # noqa: F401,F403
from machdyn.studies.rivola2002._constant_stiffness import *  # noqa: F401,F403
from machdyn.studies.rivola2002._forces import *  # noqa: F401,F403
from machdyn.studies.rivola2002._closure import *  # noqa: F401,F403
from machdyn.studies.rivola2002._driveline import *  # noqa: F401,F403
from machdyn.studies.rivola2002._acceleration import *  # noqa: F401,F403
from machdyn.studies.rivola2002._bench import *  # noqa: F401,F403
from machdyn.studies.rivola2002._drive import *  # noqa: F401,F403
from machdyn.studies.rivola2002._model import *  # noqa: F401,F403
from machdyn.studies.rivola2002._params import *  # noqa: F401,F403

__all__ = [*_params.__all__, *_model.__all__, *_drive.__all__, *_bench.__all__,
           *_acceleration.__all__, *_driveline.__all__, *_closure.__all__,
           *_forces.__all__, *_constant_stiffness.__all__,
           *_wavelet_map.__all__, *_diagnosis.__all__]
