notebook: adams_gear_faults_tsa.ipynb
description: "adams-gear fault cases (Sect. 8 next steps) on the lumped gear-pair model: healthy vs damaged tooth vs misalignment vs eccentric pinion, TSA of the Z housing velocity over the pinion revolution with seeded measurement noise, FM0/FM4/NA4/SER and the shaft-order-1 amplitude as ratios to healthy, and which indicator separates which fault"
paper: adams-gear
item: "Faults (Sect. 8)"
parameters:            # injected by papermill
  fast: false
  seed: 20261216
  output_dir: figures/adams_gear_faults_tsa
  n_revolutions: 40
  noise_rms_fraction: 0.5      # measurement noise RMS / healthy record RMS
  separation_ratio: 1.5        # qualitative criterion: an indicator separates a fault beyond this ratio to healthy (fixed after a first look)
