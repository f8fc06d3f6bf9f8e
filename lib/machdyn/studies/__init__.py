"""machdyn.studies — paper reproductions built on models, bench and signal (no plotting).

One package per paper; each re-exports its public names here. Dalpiaz & Maggiore (1992),
the package :mod:`.dalpiaz1992`:

- virtual bench (SYNTHETIC data): :func:`paper_model`, :func:`truth_model`,
  :func:`run_bench` -> :class:`BenchRun`,
  :func:`bench_case_structure`, :func:`bearing_forces`;
- case monitoring (Sect. 2.2, Fig. 3, speed waterfall): :func:`fig3_comparison`,
  :func:`indicator_separation`, :func:`speed_waterfall`, :func:`case_psd`,
  :func:`case_indicators`, :func:`separation_index`;
- Table 1 (parameters, natural-frequency ranges): :mod:`.dalpiaz1992._table1`;
- output-member patterns and spectra (Figs 5-8): :mod:`.dalpiaz1992._response`;
- member-to-case FRF and recovery (Figs 10-13): :mod:`.dalpiaz1992._recovery`;
- the out-of-sample diagnosis scores: :mod:`.dalpiaz1992._oos_scores`.

Rivola, Carlini & Dalpiaz (c. 2002): parameter files, the reconstructed desmodromic cam
pair and the position-dependent rocker stiffness: the package :mod:`.rivola2002`.
"""

from machdyn.studies import dalpiaz1992, rivola2002
from machdyn.studies.dalpiaz1992 import *  # noqa: F401,F403
from machdyn.studies.rivola2002 import *  # noqa: F401,F403

__all__ = [*dalpiaz1992.__all__, *rivola2002.__all__]
