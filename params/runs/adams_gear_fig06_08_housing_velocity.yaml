notebook: adams_gear_fig06_08_housing_velocity.ipynb
description: "adams-gear Figs. 6-8 on the lumped gear-pair model: output-bearing housing velocities Y, Z over the 5 s run, a stable-part detail, the Z spectrum sampled at 20 kHz (true mesh harmonics) and at the paper's 0.5 ms step (where 2x, 3x ... GMF alias)"
paper: adams-gear
item: "Figs. 6-8"
parameters:            # injected by papermill
  fast: false
  seed: 20261216
  output_dir: figures/adams_gear_fig06_08_housing_velocity
  gmf_dominance_db_min: 6.0      # qualitative criterion: GMF stands >= 6 dB over every other line at the paper's sampling
  criterion_commit: "cd907c296a67"      # the commit that fixed gmf_dominance_db_min
