notebook: rivola2002_fig13_broken_spring.ipynb
description: "Fig. 13 of Rivola, Carlini & Dalpiaz (c. 2002): rocker spring broken (k6'' = 0, no pre-load) vs nominal, 6500 camshaft rpm, 12-dof model: the valve stays open longer - by how many degrees"
paper: rivola2002
item: "Fig. 13"
parameters:            # injected by papermill
  fast: false
  seed: 0
  output_dir: figures/rivola2002_fig13_broken_spring
  speed_rpm: 6500.0
  n_revolutions: 5
  hold_deg: 30.0                       # 'closed for good' = seat closed for >= 30 deg
  min_delay_deg: 0.0                   # qualitative criterion, fixed before the first run: later than nominal
