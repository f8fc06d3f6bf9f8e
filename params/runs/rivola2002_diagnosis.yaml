notebook: rivola2002_diagnosis.ipynb
description: "issue 11, the paper's own diagnosis by machdyn.diagnose: the constant-rocker-stiffness 12-dof model vs the virtual bench's vibrometer velocity (cycle = camshaft revolution, 6500 rpm, SYNTHETIC), where the mismatch lies (cam angle) vs the phases the paper names, the effect named, held-out NRMSE before/after; the Fig. 12/13 what-ifs as concealed cases and null recordings (self-consistency / in-sample: the recordings come from the same code)"
paper: rivola2002
item: "Diagnosis (Fig. 9 story)"
parameters:            # injected by papermill
  fast: false
  seed: 0
  output_dir: figures/rivola2002_diagnosis
  suite_file: params/suites/diagnose_rivola2002.yaml
  cases: null          # null: every registered case
  null_seeds: null     # null: the registered null seeds
  jobs: 2
  # FAST mode (CI): the locate step only (max_steps = 0) on the Fig. 9 recording: where the
  # mismatch lies and the base model's held-out NRMSE; no candidate fit
  fast_cases: [constant_rocker_stiffness]
  fast_max_steps: 0
  max_steps: 2
