notebook: diagnose_real_data.ipynb
description: "diagnosis of measured records without a cycle: EMPS (mass + viscous -> Coulomb friction, published M, Fv, Fc) and both BRFD friction-damper tests (spring + viscous -> Coulomb friction -> backlash ~0.2 in -> ?), whole vocabulary, iterated"
parameters:            # injected by papermill
  fast: false
  seed: 0
  output_dir: figures/diagnose_real_data
  jobs: 2
  emps_band_hz: 20.0
  brfd_band_hz: 100.0
  false_alarm_rate: 0.01
