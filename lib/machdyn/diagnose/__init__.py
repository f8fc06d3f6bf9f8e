"""machdyn.diagnose — discrepancy diagnosis between a simulation and a recording.

Stage 1 (this package so far): align the two signals to the machine cycle
(:func:`align_to_cycle`, :func:`align_recording`; :func:`align_in_time` without a cycle),
locate where in the cycle and in which bands the residual stands above the noise floor at a
stated family-wise false-alarm rate (:func:`locate_mismatch`, :func:`residual_scalogram`),
check that rate on null recordings (:func:`calibrate_false_alarms`), and the metrics
(:func:`nrmse`, :func:`effective_sample_size`). The report format is
``docs/diagnose.schema.json`` (:func:`build_report`, :func:`validate_report`); the method is
``docs/diagnose.md``.
"""
from ._metrics import *  # noqa: F401,F403
from ._align import *  # noqa: F401,F403
from ._locate import *  # noqa: F401,F403
from ._calibration import *  # noqa: F401,F403
from ._report import *  # noqa: F401,F403
from ._synthetic import *  # noqa: F401,F403
