notebook: diagnose_concealed_suite.ipynb
description: "issue 5's proof: every concealed-effect case (synthetic, paper 1's model, one hidden effect each, full vocabulary) and 20 null seeds; score table figures/diagnose_suite-style in output_dir"
parameters:            # injected by papermill
  fast: false
  seed: 0
  output_dir: figures/diagnose_concealed_suite
  cases: null
  n_null_seeds: 20
  false_alarm_rate: 0.01
  jobs: 2
