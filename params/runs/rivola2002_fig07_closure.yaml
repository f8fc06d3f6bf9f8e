notebook: rivola2002_fig07_closure.ipynb
description: "Fig. 7 of Rivola, Carlini & Dalpiaz (c. 2002): valve displacement at closure, 6500 camshaft rpm, 12-dof model vs the virtual bench (SYNTHETIC): seat impact angle (paper 'about 75' read 275 deg), bounces, separation"
paper: rivola2002
item: "Fig. 7"
parameters:            # injected by papermill
  fast: false
  seed: 2002
  output_dir: figures/rivola2002_fig07_closure
  speed_rpm: 6500.0
  n_revolutions: 5
  paper_seat_angle_deg: 275.0          # row 5a reading B
  seat_angle_tolerance_deg: 5.0
  bench_angle_tolerance_deg: 3.0
  separation_tolerance_rel: 0.3
