notebook: adams_gear_fig01_09_normal_spectrum.ipynb
description: "Figs. 1 and 9 of the adams-gear paper on SYNTHETIC records of known line content: the 23/36 pair's normal spectrum and the 3-stage cement-mill spectrum (train reconstructed from the seven listed peaks), every mesh family named by diagnose_gear from tooth counts and input speed alone"
paper: adams-gear
item: "Figs. 1, 9"
parameters:            # injected by papermill
  fast: false
  seed: 20261216
  output_dir: figures/adams_gear_fig01_09_normal_spectrum
  n_seeds: 10
