notebook: machdyn_sig02_tsa.ipynb
description: time-synchronous average under 6 % speed drift, noise reduction vs N with chi2 band (synthetic demo)
parameters:            # injected by papermill
  fast: false
  seed: 0
  output_dir: figures/machdyn_sig02_tsa
