"""machdyn.diagnose — discrepancy diagnosis between a simulation and a recording.

Stage 1: align the two signals to the machine cycle
(:func:`align_to_cycle`, :func:`align_recording`; :func:`align_in_time` without a cycle),
locate where in the cycle and in which bands the residual stands above the noise floor at a
stated family-wise false-alarm rate (:func:`locate_mismatch`, :func:`residual_scalogram`),
check that rate on null recordings (:func:`calibrate_false_alarms`), and the metrics
(:func:`nrmse`, :func:`effective_sample_size`). The report format is
``docs/diagnose.schema.json`` (:func:`build_report`, :func:`validate_report`); the method is
``docs/diagnose.md``.

Stage 2: :func:`diagnose` — the hypothesis library (:mod:`machdyn.diagnose.hypotheses`,
the issue's vocabulary), the refit on training cycles scored on held-out cycles
(:func:`fit_candidate`), the decision (:func:`decide`) and the iteration, with
``report.json`` / ``report.md`` and figures (:class:`DiagnosisResult`).

Stage 3: records without a cycle (real rigs: EMPS, the friction damper) —
:func:`diagnose` dispatches to :func:`diagnose_in_time` (driven simulation over the record,
block-wise training/held-out split or a separate validation recording,
:func:`locate_in_time`, :class:`TimeDiagnosisResult`).

Proof: the concealed-effect suite (:data:`SUITE_CASES`, :func:`run_suite`,
:func:`write_suite`; SYNTHETIC recordings of paper 1's model with one hidden effect each).
"""
from ._metrics import *  # noqa: F401,F403
from ._align import *  # noqa: F401,F403
from ._locate import *  # noqa: F401,F403
from ._calibration import *  # noqa: F401,F403
from ._report import *  # noqa: F401,F403
from ._synthetic import *  # noqa: F401,F403
from ._fit import (CandidateFit, CyclePredictor, FitData, fit_candidate, prepare_fit_data,  # noqa: F401
                   resolve_target, simulated_recording)
from ._decide import Decision, decide  # noqa: F401
from ._diagnose import DiagnosisResult, DiagnosisStep, diagnose  # noqa: F401
from ._timedomain import TimeDiagnosisResult, diagnose_in_time, locate_in_time  # noqa: F401
from ._suite import (CASES as SUITE_CASES, SuiteCase, SuiteTable, run_case,  # noqa: F401
                     run_suite, score_table_markdown, suite_report_rows, write_suite)
from .hypotheses import EFFECTS, HYPOTHESES, Hypothesis, Param, Place  # noqa: F401
