sweep: adams_gear_table1_ds
description: "adams-gear Table 1 design study: bushing K = 1e3 ... 1e9 N/mm (per bushing) at C = 1e3 N s/mm, RMS and mean of omega2 after 2.5 s of 5 s, on the lumped gear-pair model"
function: machdyn.studies.adams_gear:design_point
seed: 20261216
grid:                                   # K in N/m: the paper's 1e3 ... 1e9 N/mm
  K_n_per_m: [1.0e+6, 1.0e+7, 1.0e+8, 1.0e+9, 1.0e+10, 1.0e+11, 1.0e+12]
constants:
  C_ns_per_m: 1.0e+6                    # the paper's C = 1e3 N s/mm
  t_end_s: 5.0
  t_stable_s: 2.5
  output_rate_hz: 2000.0                # the paper's 0.5 ms output step
output: build/sweeps/adams_gear_table1_ds.csv
