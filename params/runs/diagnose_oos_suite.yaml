notebook: diagnose_oos_suite.ipynb
description: "the registered out-of-sample suite of issue 13 (paper 1's mechanism, SYNTHETIC reference-path truths): the committed re-score of the test part with the diagnoser of 2026-12-17 (screen + refit, the gear and cubic vocabulary; all 12 cases), read and reported (no scoring in the notebook); confusion matrix; evidence out_of_sample"
paper: machdyn
item: "out-of-sample suite (issue 13), test part"
parameters:            # injected by papermill
  fast: false
  seed: 0
  output_dir: figures/diagnose_oos_suite
  suite_file: params/suites/diagnose_oos_paper1.yaml
  score_file: data/synthetic/oos_paper1/scores/test_v1.json
  score_label: "re-score of 2026-12-17 (screen + refit; vocabulary with the gear family and nonlinear_stiffness)"
  refit_gain_target: 0.5
