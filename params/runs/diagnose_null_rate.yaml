notebook: diagnose_null_rate.ipynb
description: "issue 13 §5: false-alarm rate of the diagnosis' detection stage on the 300 registered null recordings of paper 1's mechanism (base parameters perturbed within their stated uncertainty, SYNTHETIC FD-kernel truths, the out-of-sample chain), with its Clopper-Pearson interval and the split by the largest perturbation; §5b: one base stiffness/damping off by 5-10 %, full diagnosis; diagnostic controls run after the result. Reads the committed keyed score files; re-runs the first nulls live"
paper: machdyn
item: "null recordings (issue 13 §5)"
parameters:            # injected by papermill
  fast: false
  seed: 0
  output_dir: figures/diagnose_null_rate
  suite_file: params/suites/diagnose_nulls_paper1.yaml
  null_score_file: data/synthetic/nulls_paper1/scores/nulls_v1.json
  base_off_score_file: data/synthetic/nulls_paper1/scores/base_off_v1.json
  controls_files: [data/synthetic/nulls_paper1/scores/controls_v1.json, data/synthetic/nulls_paper1/scores/controls_band3000Hz_v1.json, data/synthetic/nulls_paper1/scores/controls_band500Hz_v1.json]
  n_live_fast: 2
  n_live_full: 20
