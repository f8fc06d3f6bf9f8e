"""machdyn.studies.adams_gear — the spur-gear virtual-prototype paper (paper id ``adams-gear``).

Paper-specific orchestration only (no element physics, no plotting):

- Figs. 1 and 9, the gearbox normal spectrum on synthetic records, the Fig. 9 train
  reconstructed from the listed peaks: :mod:`._normal_spectrum`;
- the lumped gear-pair model's derived values and result statistics: :mod:`._pair_model`;
- one point of the Table 1 design study / Table 2 DOE: :mod:`._design_study`;
- Figs. 6-8 housing velocities, their spectrum and the paper's aliasing: :mod:`._housing`;
- fault cases as model edits (tooth damage, misalignment, eccentricity): :mod:`._faults`;
- fault cases through the pinion TSA and the gear indicators: :mod:`._fault_tsa`;
- the concealed gear-effect suite of the diagnosis: :mod:`._diagnosis_suite`.
"""
from machdyn.studies.adams_gear import (_design_study, _diagnosis_suite, _fault_tsa, _faults, _housing,
                                       _normal_spectrum, _pair_model)
from machdyn.studies.adams_gear._normal_spectrum import *  # noqa: F401,F403
from machdyn.studies.adams_gear._pair_model import *  # noqa: F401,F403
from machdyn.studies.adams_gear._design_study import *  # noqa: F401,F403
from machdyn.studies.adams_gear._housing import *  # noqa: F401,F403
from machdyn.studies.adams_gear._faults import *  # noqa: F401,F403
from machdyn.studies.adams_gear._fault_tsa import *  # noqa: F401,F403
from machdyn.studies.adams_gear._diagnosis_suite import *  # noqa: F401,F403

__all__ = [*_normal_spectrum.__all__, *_pair_model.__all__, *_design_study.__all__,
           *_housing.__all__, *_faults.__all__, *_fault_tsa.__all__,
           *_diagnosis_suite.__all__]
