notebook: rivola2002_fig08_wavelet.ipynb
description: "Fig. 8 of Rivola, Carlini & Dalpiaz (c. 2002): wavelet maps (complex Morlet scalograms, cone of influence) of the numerical and bench valve acceleration at 6500 camshaft rpm (dynamic part: minus the rigid lift law), the rocker and seat impacts located in angle from the maps (machdyn.signal.locate_impacts) and the local resonance frequency of each phase; bench SYNTHETIC"
paper: rivola2002
item: "Fig. 8"
parameters:            # injected by papermill
  fast: false
  seed: 2002
  output_dir: figures/rivola2002_fig08_wavelet
  speed_rpm: 6500.0
  n_revolutions: 4
  band_hz: [1500.0, 25000.0]
  # the paper's event angles at 6500 rpm (digits 0-4 lost; recovered-values rows 5b, 5c,
  # reading B): first rocker impact '5' = 105-154, negative rocker '65' = 165, positive rocker
  # '55' = 255, seat 'about 8' = 280-284 deg
  first_rocker_range_deg: [105.0, 154.0]
  negative_rocker_deg: 165.0
  positive_rocker_deg: 255.0
  seat_range_deg: [280.0, 284.0]
  angle_tolerance_deg: 5.0           # as Fig. 7's; fixed after a first look at the maps
  bench_angle_tolerance_deg: 3.0
