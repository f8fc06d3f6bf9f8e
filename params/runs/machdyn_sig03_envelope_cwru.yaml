notebook: machdyn_sig03_envelope_cwru.ipynb
description: squared-envelope spectra of CWRU healthy / inner-race / outer-race recordings, BPFI/BPFO check (measured data)
parameters:            # injected by papermill
  fast: false
  seed: 0
  output_dir: figures/machdyn_sig03_envelope_cwru
  band_selection: resonance
