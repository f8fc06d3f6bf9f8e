sweep: adams_gear_table2_doe
description: "adams-gear Table 2 DOE: the full 7 x 7 grid of bushing K = 1e1 ... 1e7 N/mm and C = 1e3 ... 1e9 N s/mm (per bushing), RMS and mean of omega2 after 2.5 s of 5 s, bushing dampers implicit in the FD step, step limit with one tooth flank closed at a time and the bushing modes under the scheme's own limit"
function: machdyn.studies.adams_gear:design_point
seed: 20261216
grid:                                   # SI; the paper's levels (params/adams_gear_table2.yaml K_level, C_level)
  K_n_per_m: [1.0e+4, 1.0e+5, 1.0e+6, 1.0e+7, 1.0e+8, 1.0e+9, 1.0e+10]     # 1e1 ... 1e7 N/mm
  C_ns_per_m: [1.0e+6, 1.0e+7, 1.0e+8, 1.0e+9, 1.0e+10, 1.0e+11, 1.0e+12]  # 1e3 ... 1e9 N s/mm (varies fastest: trial = 7 iK + iC + 1)
constants:
  t_end_s: 5.0
  t_stable_s: 2.5
  output_rate_hz: 2000.0                # the paper's 0.5 ms output step
  implicit_damping: true                # C up to 1e12 N s/m on ~3 kg shafts: the explicit rule would need dt < 1e-12 s
  exclusive_flanks: true                # the step limit with one flank closed at a time (the backlash separates them): 2x the step at K <= 1e5 N/mm, converged (benchmarks/README.md)
  bushing_step: scheme                  # the bushings' implicitly damped modes bounded by the scheme's own limit, not the paper's rule: K = 1e6, 1e7 N/mm at 11.4, 6.6 us instead of 6.6, 2.2 us, converged
output: build/sweeps/adams_gear_table2_doe.csv
