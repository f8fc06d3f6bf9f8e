notebook: dalpiaz1992_fig05_06_acceleration.ipynb
description: Figs 5-6 of Dalpiaz & Maggiore 1992 - output-member acceleration over one cycle, model / measured (synthetic bench) / recovered, sound and increased backlash
paper: dalpiaz1992
item: Figs 5-6
parameters:            # injected by papermill
  fast: false
  seed: 0
  output_dir: figures/dalpiaz1992_fig05_06_acceleration
  speed_rpm: 500.0
  n_revolutions: 20
