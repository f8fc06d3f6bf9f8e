"""machdyn.studies — paper reproductions built on models, bench and signal (no plotting).

Each study module is private (``_<paper>_<topic>.py``) and re-exports its public names
here. Dalpiaz & Maggiore (1992):

- virtual bench (SYNTHETIC data): :func:`paper_model`, :func:`truth_model`,
  :func:`run_bench` -> :class:`BenchRun`,
  :func:`bench_case_structure`, :func:`bearing_forces`;
- case monitoring (Sect. 2.2, Fig. 3, speed waterfall): :func:`fig3_comparison`,
  :func:`indicator_separation`, :func:`speed_waterfall`, :func:`case_psd`,
  :func:`case_indicators`, :func:`separation_index`;
- Table 1 (parameters, natural-frequency ranges): :mod:`._dalpiaz1992_table1`;
- output-member patterns and spectra (Figs 5-8): :mod:`._dalpiaz1992_response`;
- member-to-case FRF and recovery (Figs 10-13): :mod:`._dalpiaz1992_recovery`.

Rivola, Carlini & Dalpiaz (c. 2002): parameter files, the reconstructed desmodromic cam
pair and the position-dependent rocker stiffness: the package :mod:`.rivola2002`.
"""

from machdyn.studies import (_dalpiaz1992_bench, _dalpiaz1992_case_monitoring,
                             _dalpiaz1992_recovery, _dalpiaz1992_response,
                             _dalpiaz1992_table1, rivola2002)
from machdyn.studies._dalpiaz1992_bench import *  # noqa: F401,F403
from machdyn.studies._dalpiaz1992_case_monitoring import *  # noqa: F401,F403
from machdyn.studies._dalpiaz1992_recovery import *  # noqa: F401,F403
from machdyn.studies._dalpiaz1992_response import *  # noqa: F401,F403
from machdyn.studies._dalpiaz1992_table1 import *  # noqa: F401,F403
from machdyn.studies.rivola2002 import *  # noqa: F401,F403

__all__ = [*_dalpiaz1992_bench.__all__, *_dalpiaz1992_case_monitoring.__all__,
           *_dalpiaz1992_table1.__all__, *_dalpiaz1992_response.__all__,
           *_dalpiaz1992_recovery.__all__, *rivola2002.__all__]
