notebook: rivola2002_fig11_pulley_speed.ipynb
description: "Fig. 11 of Rivola, Carlini & Dalpiaz (c. 2002): camshaft-pulley speed over one revolution at 6500 rpm (12-dof model with the second valve), flywheel speed, the stiffer-second-belt what-if, and the sensitivity of the pulley speed to the alternative readings of J1 and kb2"
paper: rivola2002
item: "Fig. 11"
parameters:            # injected by papermill
  fast: false
  seed: 0
  output_dir: figures/rivola2002_fig11_pulley_speed
  speed_rpm: 6500.0
  n_revolutions: 8
  stiffer_belt_scale: 4.0
  # qualitative criteria, fixed here before the notebook's first run:
  flywheel_max_excursion_percent: 0.5      # 'practically constant'
  stiffer_belt_max_ratio: 0.7              # the stiffer belt cuts the pulley oscillation by > 30 %
  sensitivity_threshold: 0.10              # report a reading that moves the pulley excursion by > 10 %
