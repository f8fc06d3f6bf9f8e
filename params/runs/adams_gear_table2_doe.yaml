notebook: adams_gear_table2_doe.ipynb
description: "adams-gear Table 2 DOE on the lumped gear-pair model through machdyn.sweep: the full 7 x 7 grid of bushing K = 1e1 ... 1e7 N/mm and C = 1e3 ... 1e9 N s/mm (dampers implicit in the FD step), RMS omega2 after 2.5 s of 5 s against the paper's nine printed trials, the trial nearest the target, and the change of the housing GMF harmonics between the lowest and the highest damping"
paper: adams-gear
item: "Table 2"
parameters:            # injected by papermill
  fast: false
  seed: 20261216
  output_dir: figures/adams_gear_table2_doe
  jobs: 2
  damping_suppression_db_min: 3.0   # qualitative criterion fixed before the result: GMF >= 3 dB lower at C = 1e9 than at 1e3 N s/mm
