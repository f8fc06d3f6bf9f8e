# The virtual bench's "truth" mechanism for Dalpiaz & Maggiore (1992): the paper's reduced
# 3-dof model (params/models/dalpiaz1992_3dof.yaml, loaded unchanged) plus what the paper
# reports the real machine has and its model lacks (Sect. 3.2). This file holds ONLY the
# differences; machdyn.studies.truth_model() loads the 3-dof model and applies them with
# Model.with_params / Model.with_dof (no copy of the model file). Every value is a
# reconstruction (the paper does not say where the measured 275-290 Hz resonance or the
# 1-4 kHz vibrations come from). Data produced with it are SYNTHETIC.
table: dalpiaz1992_truth
paper: dalpiaz1992
title: "machdyn virtual bench truth mechanism: edits applied to the paper's 3-dof model"
citation: "G. Dalpiaz, A. Maggiore, Monitoring automatic machines, Mechanical Systems and Signal Processing 6(6), 1992, 517-534 (truth mechanism reconstructed by machdyn; not in the paper)"
notes: >-
  Base model: params/models/dalpiaz1992_3dof.yaml. Edits (machdyn.studies.truth_model):
  (1) the tooling carried by the translating member is taken out of the rigid m3 and
  attached to y3 through a flexible mount (new dof 'tool', element 'tool_mount',
  spring_damper y3 -> tool, c = q k with the model's q): m3 -> m3 - tool_mass. This
  gives the measured second resonance at 275-290 Hz (Sect. 3.2, Figs 7(b), 8(b)) while
  the total translating mass, hence fn1 ~ 140 Hz, is kept. (2) the truth cam profile
  carries its own machining deviations, of the model's size (deviation_rms 1 um in
  dalpiaz1992_model_adjustments.yaml) but drawn from an independent seed stream: the
  paper's model reproduces the measured high-frequency vibrations with such 'small random
  deviations' (Sect. 3.2); a larger waviness makes the roller chatter across the sound
  backlash (see deviation_rms). (3) a stiff local mode of the member tip (new dof
  'member_tip', element 'tip_mount') inside 1-4 kHz, where the output-member
  accelerometer sits, so the measured member acceleration has 1-4 kHz content of its
  own, as in the measured spectra. (4) the two lubricated connecting-rod journal bearings
  do not rattle across their clearance g2 (60 um in the paper's model, Table 1, kept
  there): the oil squeeze film of a conformal pin-in-bushing joint locks them on the
  time scale of the 140 Hz mode, so the truth's rod element keeps only the play of the
  film floor (rod_clearance_effective). Modal check: tests/test_study_bench.py.
values:
  tool_mass:
    value: 0.30
    unit: kg
    symbol: "m_t"
    source: >-
      reconstructed - part of the paper's m3 = 2.165 kg ('the translating components',
      Sect. 3.1) that is in reality a flexibly clamped tool/gripper; 14 % of m3 is a
      plausible share for the tooling of an automatic-machine slide. The rigid part
      becomes m3 - m_t = 1.865 kg, so the mass moving with y3 below 275 Hz stays that of
      the paper (fn1 stays near 140 Hz)
  tool_stiffness:
    value: 0.78
    unit: MN/m
    symbol: "k_t"
    source: >-
      reconstructed - chosen so the tool mode of the whole truth mechanism, linearised over
      the stroke (gaps closed, Hertz rigid), lies in 275-290 Hz, the measured second
      resonance the model lacks (Sect. 3.2, Figs 7(b), 8(b)): 282.5-283.6 Hz. The tool
      alone on a rigid member would ring at sqrt(k_t/m_t)/2pi = 257 Hz; coupling with the
      140 Hz member mode below it pushes the mode up by 10 %. fn1 becomes 135.9-146.8 Hz
      (paper model 139.4-151.4 Hz)
  tool_damping_q:
    value: 5.8e-5
    unit: s
    symbol: "q_t"
    source: >-
      reconstructed - the model's own proportionality constant q of Table 1 (c = q k):
      zeta = q omega/2 = 5 % at 280 Hz, the width of the measured 275-290 Hz range
  tip_mass:
    value: 0.04
    unit: kg
    symbol: "m_tip"
    source: >-
      reconstructed - the member tip carrying the output-member accelerometer (Sect. 3.2:
      'mounting an accelerometer on the translating member'), a small local mass
  tip_stiffness:
    value: 9.0
    unit: MN/m
    symbol: "k_tip"
    source: >-
      reconstructed - local bending/axial mode of the member tip at
      sqrt(k/m)/2pi = 2.4 kHz, inside the 1-4 kHz band of the measured high-frequency
      vibrations (Sect. 3.2); lightly damped (see tip_damping_q)
  tip_damping_q:
    value: 2.0e-6
    unit: s
    symbol: "q_tip"
    source: >-
      reconstructed - zeta = q omega/2 = 1.5 % at 2.4 kHz (a local steel mode; the model's
      q = 5.8e-5 s would give 44 %, overdamped, which is why the paper's model does not
      show such a mode)
  deviation_rms:
    value: 1.0
    unit: um
    symbol: "sigma_dev"
    source: >-
      reconstructed - RMS of the random machining deviation of the real cam surface
      (coordinate z0); the SAME as the paper model's 1 um (dalpiaz1992_model_adjustments.yaml):
      the paper says its model's 'small random deviations' give vibrations similar to the
      measured ones (Sect. 3.2), so the real cam carries the model's deviation, drawn from its
      own seed stream. Changed from 2 um (a guess: 'twice the model's' for the 'quite large'
      measured 1-4 kHz vibrations) because of a measured side effect: in the dwells and
      near the reversals nothing preloads the roller against a rib flank, and 2 um rms of
      1-4 kHz waviness (x0 acceleration ~480 m/s^2 rms, above the cam law's 376 m/s^2 peak)
      makes the roller chatter across the SOUND backlash (35 gap closures per revolution
      instead of 9 without deviation, seed 0), which rings fn1 and adds 29 % to the sound
      130-220 Hz case band energy: Fig. 3 ratio 3.24 +- 0.41 with 2 um, 5.50 +- 0.45 with
      1 um, 5.94 +- 0.17 with 0.5 um (10 seeds, docs/dalpiaz1992-reproduction.md §2). The
      cam waviness therefore cannot be the source of the measured 'quite large' 1-4 kHz
      member vibrations without destroying the sound/backlash contrast of Fig. 3; the
      member's 1-4 kHz content now comes from the model-sized deviation through the
      member-tip mode only (bench/model x1.16 sound, x1.73 increased, seed 0: 'similar'
      levels, as the paper says of its model, Figs 7-8 rows)
  deviation_correlation:
    value: 0.25
    unit: deg
    symbol: "l_dev"
    source: >-
      reconstructed - same correlation length as the model's deviation (harmonics 60-1200
      kept, most power at 1-4 kHz at 500 rpm)
  rod_clearance_effective:
    value: 2.0
    unit: um
    symbol: "g2_eff"
    source: >-
      reconstructed - total free play of the two lubricated connecting-rod bearings of the
      real machine: 2 x the squeeze-film floor h_min' = 1 um per bearing (the model core's
      film floor of the cam-roller contact). Why not g2 = 60 um: a pin of radius R = 10 mm
      in a bushing with radial clearance C = 15 um (g2/4, two bearings) is a conformal
      contact; Eq. (1) (Dalpiaz & Maggiore 1992) with the equivalent-cylinder diameter
      d_eq = 2 R^2 / C = 13.3 m (same parabolic gap h + x^2/(2 R_eff), valid for h << C),
      b = 20 mm, eta' = 30 mPa s gives c = 3.8e5 N s/m at mid-clearance and ~1e7 N s/m
      near contact (short-bearing theory, pi eta R L^3 / (2 C^3) = 1.1e6 N s/m, agrees):
      even under the peak inertia force (~800 N = m3 x 376 m/s^2) the pin needs
      60 um / (800 N / 3.8e5 N s/m) ~ 30 ms to cross, a large part of the time between the
      reversals, and the film force rises as h^-1.5 on approach: no free flight, no impact. Resolving that film
      explicitly needs dt ~ 2e-8 s (machdyn.models.stable_time_step, h_min' = 5 um),
      1000x the bench cost, so the truth keeps the locked joint instead. Check (paper
      model, seed 1, y3'' band-passed 100-200 Hz, 4 settled revolutions, RMS sound /
      increased): resolved film (d_eq, h_min' = 5 um) 11.3 / 26.4 m/s^2; this locked
      joint (2 um) 17.6 / 37.5 m/s^2; g2 = 60 um 43.5 / 45.0 m/s^2. The paper's own
      Eq. (1) with the pin's real diameter d = 20 mm (the non-conformal reading) gives
      c ~ 20-1300 N s/m and changes nothing (44.1 / 45.0): it is not the pin's film
