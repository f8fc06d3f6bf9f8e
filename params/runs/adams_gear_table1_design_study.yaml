notebook: adams_gear_table1_design_study.ipynb
description: "adams-gear Table 1 design study on the lumped gear-pair model through machdyn.sweep: RMS and mean omega2 after 2.5 s of 5 s for bushing K = 1e3 ... 1e9 N/mm at C = 1e3 N s/mm, against the paper's 611.1 ... 5769.1 deg/s, with the centre separation against the eps = 1 limit"
paper: adams-gear
item: "Table 1"
parameters:            # injected by papermill
  fast: false
  seed: 20261216
  output_dir: figures/adams_gear_table1_design_study
  jobs: 2
