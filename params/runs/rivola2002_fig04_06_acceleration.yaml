notebook: rivola2002_fig04_06_acceleration.ipynb
description: "Figs. 4-6 of Rivola, Carlini & Dalpiaz (c. 2002): valve acceleration over one revolution, normalised to the theoretical maximum, 12-dof model (m5) vs the virtual bench (truth recorded by the laser vibrometer and differentiated numerically; SYNTHETIC), at 2500, 5500 and 6500 camshaft rpm (the damaged speeds read as in params/rivola2002_bench.yaml)"
paper: rivola2002
item: "Figs. 4-6"
parameters:            # injected by papermill
  fast: false
  seed: 2002
  output_dir: figures/rivola2002_fig04_06_acceleration
  speeds_rpm: [2500.0, 5500.0, 6500.0]
  n_revolutions: 4
  peak_tolerance_rel: 0.2
