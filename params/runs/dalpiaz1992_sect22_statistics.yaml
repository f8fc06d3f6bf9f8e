notebook: dalpiaz1992_sect22_statistics.ipynb
description: "Sect. 2.2 of Dalpiaz & Maggiore 1992 on the virtual bench (synthetic): TSA, APD, std, kurtosis, PSD band mean of the case acceleration, sound vs increased backlash, separation over 10 seeds, each run with seeded run-to-run variability (speed, oil viscosity, case damping, sensor remount); DAE not modelled"
paper: dalpiaz1992
item: "Sect. 2.2"
parameters:            # injected by papermill
  fast: false
  seed: 0
  output_dir: figures/dalpiaz1992_sect22_statistics
  speed_rpm: 500.0
  n_seeds: 10
  n_revolutions: 20
  run_variability: true
