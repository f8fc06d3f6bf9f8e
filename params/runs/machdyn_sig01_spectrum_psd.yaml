notebook: machdyn_sig01_spectrum_psd.ipynb
description: amplitude spectrum scalloping, Welch PSD averages and Parseval checks (synthetic demo)
parameters:            # injected by papermill
  fast: false
  seed: 0
  output_dir: figures/machdyn_sig01_spectrum_psd
