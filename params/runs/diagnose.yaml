notebook: diagnose.ipynb
description: "discrepancy diagnosis (machdyn.diagnose.diagnose) of a model against a recording; default the measured EMPS benchmark drive, mass + viscous model, every candidate of the vocabulary, iterated"
parameters:            # injected by papermill
  fast: false
  seed: 0
  output_dir: figures/diagnose
  model: params/models/emps_mass_viscous.yaml
  recording: data/real/emps/emps_estimation.csv
  channel: force
  validation: data/real/emps/emps_validation.csv
  effects: null
  jobs: 2
  band_hz: 20.0
  false_alarm_rate: 0.01
  title: "measured (EMPS benchmark)"
