notebook: rivola2002_fig12_increased_backlash.ipynb
description: "Fig. 12 of Rivola, Carlini & Dalpiaz (c. 2002): positive cam-rocker contact force with the increased backlashes (Table 1 delta*_increased) vs nominal, 6500 camshaft rpm, 12-dof model: rise of the opening-phase force peak"
paper: rivola2002
item: "Fig. 12"
parameters:            # injected by papermill
  fast: false
  seed: 0
  output_dir: figures/rivola2002_fig12_increased_backlash
  speed_rpm: 6500.0
  n_revolutions: 5
  # valve3: the row is QUALITATIVE (the paper's percentage lost its digits). Criterion fixed
  # in this commit, BEFORE the re-run with the valve3 lift law: every admissible reading of
  # 'about x %' (row 4a: 10, 20, 30, 40 or 100) is >= 10 %, so the paper's claim is reproduced
  # if the opening-phase peak rises by at least rise_min_percent.
  rise_min_percent: 10.0
