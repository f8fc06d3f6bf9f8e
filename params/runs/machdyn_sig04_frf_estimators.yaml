notebook: machdyn_sig04_frf_estimators.ipynb
description: H1/H2/Hv FRF estimators and coherence vs an exact 2-dof model under output, input and both-side noise (synthetic)
parameters:            # injected by papermill
  fast: false
  seed: 0
  output_dir: figures/machdyn_sig04_frf_estimators
  fs_hz: 256.0
  n_averages: 1000
  noise_variance: 0.1
