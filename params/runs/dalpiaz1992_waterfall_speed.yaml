notebook: dalpiaz1992_waterfall_speed.ipynb
description: "beyond Dalpiaz & Maggiore 1992 (virtual bench, synthetic): case-PSD colour map over the 7 test speeds 260-500 rpm; resonance bands stay put while revolution orders move"
paper: dalpiaz1992
item: "Sect. 2.2 (speed waterfall)"
parameters:            # injected by papermill
  fast: false
  seed: 0
  output_dir: figures/dalpiaz1992_waterfall_speed
  condition: sound
  speeds_rpm: [260, 300, 340, 380, 420, 460, 500]
  n_revolutions: 20
