"""machdyn.studies.dalpiaz1992 — Dalpiaz & Maggiore (1992), monitoring automatic machines.

Paper-specific code only (the 3-dof model itself is ``params/models/dalpiaz1992_3dof.yaml``
on the shared element library):

- :mod:`._bench`: the virtual bench (SYNTHETIC data): :func:`paper_model`,
  :func:`truth_model`, :func:`run_bench` -> :class:`BenchRun`,
  :func:`bench_case_structure`, :func:`bearing_forces`;
- :mod:`._case_monitoring`: case monitoring (Sect. 2.2, Fig. 3, speed waterfall):
  :func:`fig3_comparison`, :func:`indicator_separation`, :func:`speed_waterfall`,
  :func:`case_psd`, :func:`case_indicators`, :func:`separation_index`;
- :mod:`._table1`: Table 1 (parameters, natural-frequency ranges);
- :mod:`._response`: output-member patterns and spectra (Figs 5-8);
- :mod:`._recovery`: member-to-case FRF and recovery (Figs 10-13);
- :mod:`._oos_scores`: the committed out-of-sample diagnosis scores of the paper-1 suite
  (``python -m machdyn.studies.dalpiaz1992._oos_scores --split test``; ``docs/oos-suite.md``).

Every public name of the first five is re-exported by :mod:`machdyn.studies` too.
"""

from machdyn.studies.dalpiaz1992 import (_bench, _case_monitoring, _recovery, _response,
                                         _table1)
from machdyn.studies.dalpiaz1992._bench import *  # noqa: F401,F403
from machdyn.studies.dalpiaz1992._case_monitoring import *  # noqa: F401,F403
from machdyn.studies.dalpiaz1992._recovery import *  # noqa: F401,F403
from machdyn.studies.dalpiaz1992._response import *  # noqa: F401,F403
from machdyn.studies.dalpiaz1992._table1 import *  # noqa: F401,F403

__all__ = [*_bench.__all__, *_case_monitoring.__all__, *_table1.__all__, *_response.__all__,
           *_recovery.__all__]
