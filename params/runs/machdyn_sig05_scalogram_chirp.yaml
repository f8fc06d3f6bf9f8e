notebook: machdyn_sig05_scalogram_chirp.ipynb
description: complex Morlet scalogram of a linear chirp with ridge, instantaneous frequency and cone of influence (synthetic)
parameters:            # injected by papermill
  fast: false
  seed: 0
  output_dir: figures/machdyn_sig05_scalogram_chirp
  fs_hz: 2000.0
  duration_s: 2.0
  f_start_hz: 50.0
  f_end_hz: 400.0
  wavelet: cmor1.5-1.0
  n_frequencies: 400
  revolution_frequency_hz: 8.333333333333334
