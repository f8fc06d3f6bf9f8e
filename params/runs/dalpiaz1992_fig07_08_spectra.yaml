notebook: dalpiaz1992_fig07_08_spectra.ipynb
description: Figs 7-8 of Dalpiaz & Maggiore 1992 - one-cycle amplitude spectra to 500 Hz, model / measured (synthetic bench) / recovered, sound and increased backlash
paper: dalpiaz1992
item: Figs 7-8
parameters:            # injected by papermill
  fast: false
  seed: 0
  output_dir: figures/dalpiaz1992_fig07_08_spectra
  speed_rpm: 500.0
  n_revolutions: 20
