# Virtual test bench for Dalpiaz & Maggiore (1992): the parts that do not depend on the
# mechanism model (case structure, acquisition chains, tach). EVERYTHING HERE IS
# RECONSTRUCTED: the paper publishes neither its recordings nor its instruments, so every
# value below is a choice made by machdyn, justified in its source note and in
# docs/virtual-bench.md. Data produced with it are SYNTHETIC.
table: dalpiaz1992_bench
paper: dalpiaz1992
title: "machdyn virtual test bench (synthetic) - case structure, acquisition chain, tach"
citation: "G. Dalpiaz, A. Maggiore, Monitoring automatic machines, Mechanical Systems and Signal Processing 6(6), 1992, 517-534 (bench reconstructed by machdyn; not in the paper)"
notes: >-
  Case modes r = 1..4: case{r}_frequency, case{r}_damping, case{r}_modal_mass and the
  dimensionless mode-shape values at the two bearing-force inputs (case{r}_force_lever_pin,
  case{r}_force_guide) and at the case accelerometer (case{r}_accel_case). Channel chains:
  prefix case_acc (case accelerometer next to the lever bearing, Sec. 4.1) and member_acc
  (accelerometer on the translating output member, Sec. 3.2 and 4.1).
values:
  # ------------------------------------------------------------------ sample rates
  fs_simulation:
    value: 102400
    unit: Hz
    source: "reconstructed - recommended mechanism-simulation rate = 8 x fs_recording (integer decimation); dt = 9.77 us meets the paper's stability rule dt < 0.31/Omega_max (Sec. 3.1) for Omega_max up to 2 pi x 5 kHz"
    description: "rate at which the truth model's forces and motions are sampled"
  fs_recording:
    value: 12800
    unit: Hz
    source: "reconstructed - 2.56 x 5000 Hz, the analyser convention for the paper's 0-5000 Hz autopower range (Sec. 4.1)"
    description: "recording (ADC) sample rate of every bench channel"
  # ------------------------------------------------------------------ case structure
  # two modes inside the 130-220 Hz band of high case vibration (Sec. 2.2, Fig. 3), off the
  # mechanism's ~140 Hz first resonance by > 10 % and clear of the mechanism's 275-290 Hz
  # second resonance (Sec. 3.2), one case mode below 1 kHz (structure in the FRF of
  # Fig. 10, 0-1000 Hz) and one in the 1-4 kHz band of high-frequency vibration (Sec. 3.2)
  case1_frequency:
    value: 158
    unit: Hz
    symbol: "f_c1"
    source: "reconstructed - case resonance in the 130-220 Hz band where case vibration is high and backlash-sensitive (Sec. 2.2, Fig. 3); 13 % above the mechanism fn1 ~ 140 Hz so the two stay distinguishable"
  case1_damping:
    value: 0.035
    unit: "1"
    symbol: "zeta_c1"
    source: "reconstructed - 2-4 % is typical of a bolted cast machine case; with mode 2 it gives the broad 130-220 Hz band of Fig. 3"
  case1_modal_mass:
    value: 207
    unit: kg
    symbol: "m_c1"
    source: "reconstructed - CALIBRATED (see case_level_calibration): first guess 40 kg (accelerance peak 1/(2 zeta m) = 0.36 (m/s^2)/N, sized for ~13 N rms of lever-pin force in 130-220 Hz) multiplied by 1/0.1936 = 5.17 (see case_level_calibration); a case mode of a subassembly bolted into the machine frame carries a large share of the frame mass"
  case1_force_lever_pin:
    value: 1.0
    unit: "1"
    source: "reconstructed - mode 1 is a bending of the case wall that carries the lever bearing (reference point of the shape scaling)"
  case1_force_guide:
    value: 0.35
    unit: "1"
    source: "reconstructed - the prismatic guide sits on the same wall, away from its antinode"
  case1_accel_case:
    value: 1.0
    unit: "1"
    source: "reconstructed - the case accelerometer is next to the lever bearing (Sec. 4.1), so it sees mode 1 as the lever pin does"
  case2_frequency:
    value: 196
    unit: Hz
    symbol: "f_c2"
    source: "reconstructed - second case resonance inside 130-220 Hz (Sec. 2.2, Fig. 3); closes the band towards 220 Hz"
  case2_damping:
    value: 0.04
    unit: "1"
    symbol: "zeta_c2"
    source: "reconstructed - typical 2-4 % of a bolted cast case"
  case2_modal_mass:
    value: 284
    unit: kg
    symbol: "m_c2"
    source: "reconstructed - CALIBRATED (see case_level_calibration): first guess 55 kg (a more global case mode than mode 1) x 5.17"
  case2_force_lever_pin:
    value: 0.6
    unit: "1"
    source: "reconstructed - second case mode, moderate motion at the lever bearing"
  case2_force_guide:
    value: -0.8
    unit: "1"
    source: "reconstructed - the guide moves in antiphase to the lever bearing in this mode, so the two force paths interfere (FRF changes with the force mix)"
  case2_accel_case:
    value: 0.7
    unit: "1"
    source: "reconstructed - accelerometer next to the lever bearing (Sec. 4.1), slightly off the bearing's shape value"
  case3_frequency:
    value: 730
    unit: Hz
    symbol: "f_c3"
    source: "reconstructed - a case panel mode below 1 kHz so the output-to-case FRF (Fig. 10, 0-1000 Hz) has structure besides the 130-220 Hz band; clear of the cam harmonics' strong low orders"
  case3_damping:
    value: 0.03
    unit: "1"
    symbol: "zeta_c3"
    source: "reconstructed - typical 2-4 %"
  case3_modal_mass:
    value: 129
    unit: kg
    symbol: "m_c3"
    source: "reconstructed - CALIBRATED (see case_level_calibration): first guess 25 kg (a local panel mode, lighter than modes 1-2) x 5.17"
  case3_force_lever_pin:
    value: 0.5
    unit: "1"
    source: "reconstructed - panel mode shape at the lever bearing"
  case3_force_guide:
    value: 0.7
    unit: "1"
    source: "reconstructed - panel mode shape at the prismatic guide"
  case3_accel_case:
    value: -0.6
    unit: "1"
    source: "reconstructed - sign change between bearing and accelerometer: a node line between them"
  case4_frequency:
    value: 2450
    unit: Hz
    symbol: "f_c4"
    source: "reconstructed - local case mode inside the 1-4 kHz band where the paper sees high-frequency vibrations (Sec. 3.2)"
  case4_damping:
    value: 0.02
    unit: "1"
    symbol: "zeta_c4"
    source: "reconstructed - lightly damped local mode"
  case4_modal_mass:
    value: 62
    unit: kg
    symbol: "m_c4"
    source: "reconstructed - CALIBRATED (see case_level_calibration): first guess 12 kg (local mode, the lightest) x 5.17"
  case4_force_lever_pin:
    value: 0.4
    unit: "1"
    source: "reconstructed - local mode shape at the lever bearing"
  case4_force_guide:
    value: 0.3
    unit: "1"
    source: "reconstructed - local mode shape at the guide"
  case4_accel_case:
    value: 0.5
    unit: "1"
    source: "reconstructed - local mode shape at the accelerometer"
  # ------------------------------------------------------------------ level calibration
  case_level_calibration:
    value: 0.1936
    unit: "1"
    source: "reconstructed - ONE-TIME CALIBRATION of the absolute case level against ONE paper number: the amplitude factor by which every case{r}_modal_mass above was divided (first-guess masses x 6.43) so that the SOUND condition of the bench (truth mechanism, 500 rpm, 20 revolutions, 18 averages) gives the paper's Fig. 3 band mean 0.05 (m/s^2)^2/Hz over 130-220 Hz (Sect. 2.2). Measured before: 18.61 (m/s^2)^2/Hz (mean of seeds 0-3; 17.8-19.0), i.e. power factor 0.05/18.61 = 0.00269, amplitude factor 0.0518. Only the absolute level is fitted; the increased/sound ratio stays a prediction. RE-APPLIED (same procedure) after the truth mechanism changed (jerk-continuous 4-5-6-7 cam law, squeeze-film-locked rod bearings): sound band mean then 0.00555 (m/s^2)^2/Hz (seeds 0-3; 0.0052-0.0062) with the x 19.3 masses, amplitude factor sqrt(0.05/0.00555) = 3.00 more: 0.0518 x 3.00 = 0.1555. RE-APPLIED a third time (same procedure) after the truth cam-profile deviation went from 2 um to the paper model's 1 um rms (params/models/dalpiaz1992_truth.yaml, deviation_rms: the 2 um made the sound roller chatter across its 30 um backlash): recorded sound band mean 0.0323 (m/s^2)^2/Hz (seeds 0-3; 0.0313-0.0334) with the x 6.43 masses, amplitude factor sqrt(0.05/0.0323) = 1.245: 0.1555 x 1.245 = 0.1936 (first-guess masses x 5.17: 207 / 284 / 129 / 62 kg)"
    description: "informational: already applied to case1..case4 modal masses (machdyn.studies, lib/machdyn/studies/dalpiaz1992/_bench.py)"
  # ------------------------------------------------------------------ run-to-run variability
  # Used only when a run asks for it (machdyn.studies.run_bench(variability=True), the
  # Sect. 2.2 comparison across test runs); Fig. 3 keeps the frozen bench (only g1 changes).
  # Each (seed, condition) is its own test run: the backlash change needs the subassembly
  # taken apart and reassembled (new rollers), so run conditions differ between them.
  run_speed_sd:
    value: 0.005
    unit: "1"
    source: "reconstructed - relative standard deviation of the actual cam speed between test runs: the machine's main drive is an induction motor whose speed is not regulated better than its slip (rated slip of a 4-pole motor 3-5 %; IEC 60034-1 tolerance +-20 % of rated slip; mains voltage and load differ between runs), i.e. about +-0.5 % of the nominal 500 rpm (Sect. 2.1 gives only the nominal speed)"
  run_oil_viscosity_log_sd:
    value: 0.18
    unit: "1"
    source: "reconstructed - standard deviation of ln(eta') of the cam-roller squeeze film (Eq. (1), eta' = 30 mPa s of Table 1) between runs: oil temperature sd 5 K (warm-up state, ambient) times the viscosity-temperature slope of an ISO VG 32 oil near 40 C, ln(32/15.5)/20 K = 0.036 per K (VG 32 at 40 and 60 C, viscosity index ~100)"
  run_case_damping_log_sd:
    value: 0.15
    unit: "1"
    source: "reconstructed - standard deviation of ln(zeta) of the case modes between runs: the subassembly is re-bolted between the conditions and the damping of bolted joints depends on preload and contact state; 15 % is a modest spread for a reassembled joint (frequencies kept: the stiffness of a bolted case hardly depends on the preload)"
  run_case_sensitivity_sd:
    value: 0.02
    unit: "1"
    source: "reconstructed - relative standard deviation of the case-accelerometer gain between runs (sensor removed and remounted, field calibration): stud-mount repeatability below 1 kHz and back-to-back calibration uncertainty (ISO 16063-21) are 1-2 %"
  # ------------------------------------------------------------------ case accelerometer chain
  case_acc_sensor_resonance:
    value: 25
    unit: kHz
    source: "reconstructed - stud-mounted general-purpose piezoelectric accelerometer (typ. 20-30 kHz mounted resonance)"
  case_acc_sensor_damping:
    value: 0.02
    unit: "1"
    source: "reconstructed - piezoelectric sensors are nearly undamped (Q ~ 25)"
  case_acc_highpass:
    value: 1.0
    unit: Hz
    source: "reconstructed - AC coupling of the charge/ICP conditioner; below the 4.3 Hz revolution frequency at the lowest test speed 260 rpm (Sec. 4.1)"
  case_acc_antialias_cutoff:
    value: 5000
    unit: Hz
    source: "reconstructed - top of the paper's 0-5000 Hz analysis range (Sec. 4.1); 0.39 x fs_recording"
  case_acc_antialias_order:
    value: 8
    unit: "1"
    source: "reconstructed - 8th-order elliptic: with 0.1 dB / 80 dB its stop band starts at 6.96 kHz < fs_recording - cut-off = 7.8 kHz, so nothing aliases into 0-5 kHz above -80 dB"
  case_acc_antialias_ripple_db:
    value: 0.1
    unit: "1"
    source: "reconstructed - pass-band ripple (dB) of an analyser anti-alias filter"
  case_acc_antialias_stopband_db:
    value: 80
    unit: "1"
    source: "reconstructed - stop-band attenuation (dB), about the dynamic range of a 14-bit acquisition"
  case_acc_noise_rms:
    value: 0.02
    unit: m/s^2
    source: "reconstructed - sensor + conditioner noise (~0.5 mg) plus background vibration of the running machine; PSD 6e-8 (m/s^2)^2/Hz, far below the 0.05 (m/s^2)^2/Hz band mean of Fig. 3"
  case_acc_pink_noise_rms:
    value: 0.01
    unit: m/s^2
    source: "reconstructed - 1/f drift of the conditioner; low-frequency, where the paper's coherence is poor anyway (< 20 Hz, Sec. 4.1)"
  case_acc_adc_bits:
    value: 16
    unit: "1"
    source: "reconstructed - 16-bit ADC"
  case_acc_full_scale:
    value: 50
    unit: g
    source: "reconstructed - +/-50 g range: the case sees a few m/s^2 rms with shocks up to some tens of m/s^2; LSB = 0.015 m/s^2"
  case_acc_seed:
    value: 11
    unit: "1"
    source: "reconstructed - default noise seed of the case channel (a run file may override it)"
  # ------------------------------------------------------------------ output-member accelerometer chain
  member_acc_sensor_resonance:
    value: 40
    unit: kHz
    source: "reconstructed - small lightweight accelerometer on the moving translating member (higher mounted resonance than the case sensor)"
  member_acc_sensor_damping:
    value: 0.02
    unit: "1"
    source: "reconstructed - piezoelectric sensor, Q ~ 25"
  member_acc_highpass:
    value: 1.0
    unit: Hz
    source: "reconstructed - same conditioner as the case channel (the two channels of the Hv FRF estimate of Sec. 4.1 share the chain, so its phase cancels)"
  member_acc_antialias_cutoff:
    value: 5000
    unit: Hz
    source: "reconstructed - same anti-alias filter as the case channel (Sec. 4.1, 0-5000 Hz)"
  member_acc_antialias_order:
    value: 8
    unit: "1"
    source: "reconstructed - same as case channel"
  member_acc_antialias_ripple_db:
    value: 0.1
    unit: "1"
    source: "reconstructed - same as case channel (dB)"
  member_acc_antialias_stopband_db:
    value: 80
    unit: "1"
    source: "reconstructed - same as case channel (dB)"
  member_acc_noise_rms:
    value: 0.05
    unit: m/s^2
    source: "reconstructed - sensor noise plus cable motion on the moving member"
  member_acc_pink_noise_rms:
    value: 0.02
    unit: m/s^2
    source: "reconstructed - 1/f drift of the conditioner"
  member_acc_adc_bits:
    value: 16
    unit: "1"
    source: "reconstructed - 16-bit ADC"
  member_acc_full_scale:
    value: 200
    unit: g
    source: "reconstructed - output acceleration reaches about +/-400 m/s^2 (axes of Figs 5-6) plus shocks; +/-200 g keeps them unclipped, LSB = 0.06 m/s^2"
  member_acc_seed:
    value: 12
    unit: "1"
    source: "reconstructed - default noise seed of the member channel"
  # ------------------------------------------------------------------ tach
  tach_position:
    value: 0
    unit: deg
    source: "reconstructed - rising edge at cam angle 0 = bottom of the output stroke, where the paper's one-cycle patterns begin (Sec. 3.2)"
  tach_pulse_width:
    value: 10
    unit: deg
    source: "reconstructed - once-per-rev target of an inductive proximity probe (Sec. 2.1), 10 deg of cam rotation (3.3 ms at 500 rpm)"
  tach_edge_width:
    value: 1
    unit: deg
    source: "reconstructed - finite switching of the proximity probe (0.33 ms at 500 rpm, ~4 samples at 12.8 kHz)"
  tach_amplitude:
    value: 5
    unit: V
    source: "reconstructed - logic-level tach pulse"
