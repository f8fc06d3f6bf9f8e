notebook: rivola2002_fig09_constant_stiffness.ipynb
description: "Fig. 9 of Rivola, Carlini & Dalpiaz (c. 2002): valve acceleration at 6500 camshaft rpm of the 12-dof model with CONSTANT rocker stiffness (the four FEM tables replaced by one value each) vs the virtual bench (SYNTHETIC, position-dependent stiffness): the oscillation period in the negative phase and the overestimated amplitude in the second positive phase"
paper: rivola2002
item: "Fig. 9"
parameters:            # injected by papermill
  fast: false
  seed: 2002
  output_dir: figures/rivola2002_fig09_constant_stiffness
  speed_rpm: 6500.0
  n_revolutions: 4
  # windows (cam deg, the valve3 lift law at 6500 rpm): negative phase after the negative
  # rocker pick-up (161) up to the change of sign (245.7); second positive phase from the
  # positive pick-up (256) up to the seat impact (~272)
  negative_window_deg: [165.0, 245.0]
  second_positive_window_deg: [250.0, 270.0]
  # criteria, fixed in this commit BEFORE any Fig. 9 result (the paper gives no number):
  # the constant-stiffness model "gets the period wrong" if its negative-phase period differs
  # from the bench's by more than period_error_min_rel, and "overestimates the amplitude" if
  # its second-positive-phase peak exceeds the bench's by more than amplitude_excess_min_rel;
  # the position-dependent model agrees with the bench within the same bounds
  period_error_min_rel: 0.05
  amplitude_excess_min_rel: 0.10
