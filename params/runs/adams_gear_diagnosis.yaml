notebook: adams_gear_diagnosis.ipynb
description: "issue 12, diagnosis on a gear: the registered concealed gear-effect suite (tooth damage, misalignment, eccentricity, mesh-stiffness variation hidden below the single-cycle noise of the Z housing velocity, SYNTHETIC, full vocabulary) and its null recordings on the constant-speed adams-gear pair; score table, confusion matrix, held-out NRMSE before/after (in-sample)"
paper: adams-gear
item: "Diagnosis on a gear"
parameters:            # injected by papermill
  fast: false
  seed: 0
  output_dir: figures/adams_gear_diagnosis
  suite_file: params/suites/diagnose_adams_gear.yaml
  cases: null
  null_seeds: null
  jobs: 2
