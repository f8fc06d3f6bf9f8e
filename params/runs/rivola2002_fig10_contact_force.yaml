notebook: rivola2002_fig10_contact_force.ipynb
description: "Fig. 10 of Rivola, Carlini & Dalpiaz (c. 2002): positive cam-rocker contact force over one revolution, 6500 camshaft rpm, 12-dof model (both valves): the force acts mostly in the positive-acceleration phases"
paper: rivola2002
item: "Fig. 10"
parameters:            # injected by papermill
  fast: false
  seed: 0
  output_dir: figures/rivola2002_fig10_contact_force
  speed_rpm: 6500.0
  n_revolutions: 5
  mostly_share: 0.5                    # 'mostly': more than half of the force impulse
