notebook: dalpiaz1992_fig10_frf.ipynb
description: "Fig. 10 of Dalpiaz & Maggiore 1992 on the virtual bench (synthetic): coherence and |FRF| output member -> case, Hv from 140 averages (20 at each of 7 speeds 260-500 rpm), sound condition"
parameters:            # injected by papermill
  fast: false
  seed: 0
  output_dir: figures/dalpiaz1992_fig10_frf
  condition: sound
  speeds_rpm: [260.0, 300.0, 340.0, 380.0, 420.0, 460.0, 500.0]
  averages_per_speed: 20
  nperseg: 8192
