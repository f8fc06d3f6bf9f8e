notebook: dalpiaz1992_fig03_psd.ipynb
description: "Fig. 3 of Dalpiaz & Maggiore 1992 on the virtual bench (synthetic): case-acceleration PSD, 18 averages, 500 rpm, sound vs increased backlash (g1' 30 -> 125 um, bench frozen), band mean 130-220 Hz and ratio over 10 seeds"
paper: dalpiaz1992
item: "Fig. 3"
parameters:            # injected by papermill
  fast: false
  seed: 0
  output_dir: figures/dalpiaz1992_fig03_psd
  speed_rpm: 500.0
  n_seeds: 10
  n_revolutions: 20
  n_averages: 18
