notebook: dalpiaz1992_table1_parameters.ipynb
description: Table 1 of Dalpiaz & Maggiore 1992 - parameters as printed / re-read / adjusted, Eq. (2) reduction, natural frequencies over the stroke vs the table's ranges, FD time step
paper: dalpiaz1992
item: Table 1
parameters:            # injected by papermill
  fast: false
  seed: 0
  output_dir: figures/dalpiaz1992_table1_parameters
  n_positions: 161
