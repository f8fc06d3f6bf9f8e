notebook: rivola2002_diagnosis.ipynb
description: "issue 11, the paper's own diagnosis by machdyn.diagnose: the constant-rocker-stiffness 12-dof model vs the virtual bench's vibrometer velocity (cycle = camshaft revolution, 6500 rpm, SYNTHETIC), where the mismatch lies (cam angle) vs the phases the paper names, the effect named, held-out NRMSE before/after; the Fig. 12/13 what-ifs as concealed cases and null recordings (self-consistency / in-sample: the recordings come from the same code)"
paper: rivola2002
item: "Diagnosis (Fig. 9 story)"
parameters:            # injected by papermill
  fast: false
  seed: 0
  output_dir: figures/rivola2002_diagnosis
  suite_file: params/suites/diagnose_rivola2002.yaml
  # make reproduce runs the detection stage only (max_steps 0) on the Fig. 9 case and the
  # nulls: the full diagnosis of the three registered cases took 37.5 + 6.6 + 12.4 min with
  # jobs 2 on the loaded 2-core machine (valve4, 2026-12-17: 0 of 3 passed, the nulls clean;
  # docs/reconstruction-rivola2002.md). Set max_steps: 2 and cases: null to run it here; the
  # report takes the full result from the stored, keyed score of
  # `python -m machdyn.studies.rivola2002._diagnosis_scores` while its key is current.
  cases: [constant_rocker_stiffness]
  null_seeds: null     # null: the registered null seeds
  jobs: 2
  # FAST mode (CI): the locate step only (max_steps = 0) on the Fig. 9 recording: where the
  # mismatch lies and the base model's held-out NRMSE; no candidate fit
  fast_cases: [constant_rocker_stiffness]
  fast_max_steps: 0
  max_steps: 0
