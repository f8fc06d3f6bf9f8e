notebook: rivola2002_sensitivity.ipynb
description: "Rivola, Carlini & Dalpiaz (c. 2002): sensitivity of the reported numbers (Figs. 4-7, 9-13) to the other admissible readings of the reconstructed Table 1 values (12-dof model, virtual bench fixed at the chosen readings)"
paper: rivola2002
item: "Table 1 sensitivity"
parameters:            # injected by papermill
  fast: false
  seed: 2002
  output_dir: figures/rivola2002_sensitivity
  speeds_rpm: [2500.0, 5500.0, 6500.0]     # Figs. 4, 5, 6 (bench file readings); 6500 rpm for Figs. 7, 9-13
  n_revolutions: 5
  # Criterion, fixed in this file before the study's first run: a reading 'matters' for a
  # number when it moves it by more than sensitivity_threshold of its reference scale (the
  # issue's 10 %). The reference is |the number with the chosen reading| unless declared in
  # reference_scales (numbers whose zero is arbitrary or whose chosen value is near zero):
  sensitivity_threshold: 0.10
  reference_scales:
    # an angle's origin is arbitrary: the seat angle is measured on the lift event, which
    # lasts ~160 deg from the opening-ramp start (113 deg) to the seat (~272 deg)
    fig7_seat_angle: 160.0
    fig7_seat_minus_bench: 160.0
    # the nominal rise is ~1 %: the scale is the paper's smallest admissible reading (row 4a)
    fig12_rise: 10.0
    # ADDED AFTER the first full result (12:16 UTC): measured on the absolute speed the pulley
    # extremes moved < 5 % while their excursion about the 6500 rpm mean changed by up to 80 %
    # (J1 = 1.65e-3: 6845 -> 6572 rpm); the scale is the excursion |chosen - 6500 rpm|. The rows
    # of these two numbers say criterion_fixed: after_result
    fig11_pulley_max: {about: 6500.0}
    fig11_pulley_min: {about: 6500.0}
  scales_fixed_after_result: [fig11_pulley_max, fig11_pulley_min]
  # symbols of the FAST mode (nbval): their flags lie far from the 10 % line (a stable row set)
  fast_symbols: [kb1, delta4_increased, delta6_increased]
  # ---------------------------------------------------------------------------------------
  # The other admissible readings of every reconstructed Table 1 value (SI, the unit of the
  # table's value). Each reading deletes to the damaged token of its row (checked in
  # tests/test_rivola2002_sensitivity.py with the damage rule of test_rivola2002_params.py;
  # 'print' gives the printed precision / fixed exponent where it differs from the chosen
  # value's). 'why' is one line from the source note / the recovered-values table.
  # 'also': symbols the table prints equal (m7 = m8, k7 = k8), changed together.
  # Ranges (k4*, k4'*, k6*, k6'*) map onto their FEM table affinely (ends -> new ends, the
  # interior trend kept); q maps its ends onto the model file's per-link q (applies_to).
  # alternatives: [] = no other physically possible reading (reason says why).
  alternatives:
    - symbol: Js1
      row: "2.1"
      readings:
        - {value: 1.82e-4, print: {text: "18.2 ×10^-5"}, why: "mantissa 18.d (token '8. 5' keeps no 1): an 80 mm pulley on the driven side of the 4/1 step-up, large but buildable"}
    - symbol: Js2
      row: "2.2"
      readings:
        - {value: 0.0025, print: {decimals: 4}, why: "0.0025 kg m^2: a 2.5 kg flywheel (flywheel mode 112 Hz, onto the first cam order)"}
      reason: "0.25 kg m^2 (a 50 kg disc on a 20 mm intermediate shaft) is not a bench flywheel"
    - symbol: Js3
      row: "2.3"
      readings: []
      reason: "6.0-6.4 x10^-4 move Js3 by < 4 %; 6.x x10^-3 is a flywheel-sized pulley (a 180 mm steel disc) on the small pulley of the second belt; a -5 exponent would have kept its 5"
    - symbol: J1
      row: "2.4"
      readings:
        - {value: 1.65e-4, why: "a lighter exhaust camshaft + pulley; Fig. 11 estimate +5.5 % (fits the axis as well)"}
        - {value: 3.65e-4, why: "a heavier pulley; Fig. 11 estimate +3.8 % (top tick 6800)"}
        - {value: 1.65e-3, why: "the first guess (a steel pulley with the whole exhaust camshaft); Fig. 11 estimate +0.9 %"}
    - symbol: J2
      row: "2.5"
      readings:
        - {value: 1.1e-5, why: "a narrower opening lobe"}
        - {value: 4.1e-5, why: "a lobe of twice the width"}
    - symbol: J3
      row: "2.6"
      readings:
        - {value: 0.9e-5, print: {exponent: -5}, why: "a closing lobe of half the width"}
        - {value: 2.9e-5, why: "a closing lobe heavier than the opening one"}
    - symbol: m1
      row: "2.7"
      readings:
        - {value: 0.010, why: "the valve-top share of the stem only, no adjuster parts"}
        - {value: 0.040, why: "a steel valve's top share + heavier adjuster"}
      reason: "0.1 kg and above is heavier than the whole valve"
    - symbol: m4
      row: "2.8"
      readings:
        - {value: 0.066, print: {decimals: 3}, why: "a 100 g opening rocker (J = 6e-5 kg m^2)"}
      reason: "0.166 and 0.606 kg are heavier than the whole valve train"
    - symbol: m5
      row: "2.9"
      readings:
        - {value: 0.010, why: "a light titanium head share"}
        - {value: 0.040, why: "a steel valve's head share (the k5 note: 0.03-0.04 for a 45 g steel valve)"}
    - symbol: m6
      row: "2.10"
      readings:
        - {value: 0.026, why: "a closing rocker as light as the opening one"}
        - {value: 0.060, why: "a closing rocker of 2.3 x the opening one"}
      reason: "0.016 is lighter than the opening rocker (against the forked lever), 0.26 is 10 x it"
    - symbol: m7
      also: [m8]
      row: "2.11"
      readings:
        - {value: 0.606, print: {decimals: 2}, why: "6.06 x10^-1 kg: the same camshaft, a smaller assumed-mode share"}
        - {value: 0.646, print: {decimals: 2}, why: "6.46 x10^-1 kg"}
      reason: "the literal 6.6 kg is heavier than the whole valve gear of the head; 16.6 x10^-1 a 3.4 kg camshaft"
    - symbol: kb1
      row: "2.12"
      readings:
        - {value: 2.8e3, why: "a stiffer first belt (flywheel mode 48 Hz)"}
        - {value: 0.8e3, print: {exponent: 3}, why: "a softer first belt (flywheel mode 27 Hz)"}
    - symbol: ks1
      row: "2.13"
      readings:
        - {value: 4.765e4, why: "a thicker portion (24 mm over 80 mm)"}
      reason: "1.765 x10^3 N m/rad is an 11 mm shaft over 80 mm, too slender for the 4/1 step-up; an exponent 5 would have kept its 5"
    - symbol: ks2
      row: "2.14"
      readings:
        - {value: 5.6e4, why: "a portion as stiff as ks1 (20 mm over 30 mm)"}
      reason: "5.6 x10^2 N m/rad is a 9 mm shaft over 110 mm"
    - symbol: kb2
      row: "2.15"
      readings:
        - {value: 1.5e3, why: "a softer second belt (Fig. 11 estimate dips to -4.9 %)"}
        - {value: 2.5e3, why: "a softer second belt (Fig. 11 estimate +5.1/-4.1 %, fits as well)"}
        - {value: 4.5e3, why: "a stiffer second belt (Fig. 11 estimate +4.6 %)"}
    - symbol: k1
      row: "2.16"
      readings:
        - {value: 7.6e3, why: "a 330 mm camshaft portion to the positive disc (the cam discs swing +13/-11 % in the estimate)"}
    - symbol: k2
      row: "2.17"
      readings: []
      reason: "2.66-4.66 x10^5 N m/rad need a shaft portion of 4-7 mm between two 10 mm wide lobes; 0.66 x10^5 a 40 mm gap the discs do not leave"
    - symbol: k5
      row: "2.18"
      readings:
        - {value: 62.3e6, why: "a steel stem of 6 mm over 95 mm (goes with a 45 g steel valve)"}
        - {value: 16.3e6, why: "a longer or hollow titanium stem"}
    - symbol: k5p
      row: "2.19"
      readings:
        - {value: 166.8e6, why: "an inserted 1 (seated head mode 15.6 kHz)"}
    - symbol: k6pp
      row: "2.20"
      readings:
        - {value: 6.0e4, why: "6 x10^4 N/m: as stiff as a conventional valve spring"}
    - symbol: k7
      also: [k8]
      row: "2.21"
      readings:
        - {value: 197.2e6, why: "a shorter bearing span (80 mm)"}
    - symbol: k4s
      row: "2.22"
      readings:
        - {value: [40.1e6, 44.8e6], why: "stiffer cam arm (a.b ÷ c.8 with a = c = 4), the candidate of Sect. 12 (early seating)"}
        - {value: [4.2e6, 10.8e6], why: "a softer cam arm (a.b ÷ c.8 with c = 1)"}
    - symbol: k4ps
      row: "2.22"
      readings:
        - {value: [40.1e6, 44.8e6], why: "stiffer adjuster arm"}
        - {value: [14.2e6, 20.8e6], why: "an adjuster arm as soft as the cam arm"}
    - symbol: k6s
      row: "2.22"
      readings:
        - {value: [2.2e6, 5.6e6], why: "a stronger position dependence (ratio 2.5)"}
        - {value: [4.4e6, 5.6e6], why: "a weaker position dependence (ratio 1.3)"}
    - symbol: k6ps
      row: "2.22"
      readings:
        - {value: [28.1e6, 39.4e6], why: "the reading 'x8.x ÷ x9.x': a closing-rocker fork stiffer than the opening rocker's arms"}
    - symbol: delta4
      row: "2.23"
      readings:
        - {value: 0.05e-3, why: "the cold nominal clearance"}
        - {value: 0.25e-3, why: "a larger hot clearance than the 0.2 mm ramp (the valve is picked up on the main rise)"}
    - symbol: delta6
      row: "2.24"
      readings:
        - {value: 0.01e-3, why: "a smaller negative clearance"}
        - {value: 0.04e-3, why: "a larger negative clearance (still below delta4)"}
      reason: "0.1-0.4 mm would exceed delta4 (the text: the negative backlash shrinks hot)"
    - symbol: delta4p
      row: "2.25"
      readings:
        - {value: 0.04e-3, why: "a larger adjuster clearance"}
        - {value: 0.01e-3, why: "a smaller adjuster clearance"}
    - symbol: delta6p
      row: "2.25"
      readings:
        - {value: 0.04e-3, why: "a larger closing-side adjuster clearance"}
    - symbol: delta4_increased
      row: "4b"
      readings:
        - {value: 0.1e-3, why: "0.1 mm: below the nominal positive play (0.17 mm total)"}
        - {value: 0.2e-3, why: "0.2 mm: the ramp height"}
        - {value: 0.4e-3, why: "0.4 mm: the largest 0-4-digit reading"}
    - symbol: delta6_increased
      row: "4b"
      readings:
        - {value: 0.15e-3, why: "0.15 mm: more play on the closing side than the nominal opening side"}
    - symbol: delta4p_increased
      also: [delta6p_increased]
      row: "4b"
      readings: []
      reason: "printed with no digit and no decimal point: 0 mm, or 1-4 mm, which no valve adjuster has"
    - symbol: tau1
      row: "8a"
      readings: []
      reason: "does not enter the 12-dof model (its input phi0 is the motor angle already reduced by tau1): no reported number can move"
    - symbol: tau2
      row: "8a"
      readings: []
      reason: "2/3 (with a 3/4 engine gear) is admissible but NOT varied here: the speed set-up rivola2002_12dof_at_speed reads tau2 from the params file (left open)"
    - symbol: q
      row: "2.28"
      applies_to: {q_shaft: 0, q_stem: 0, q_seat: 0, q_joint: 1, q_spring: 1}
      readings:
        - {value: [1.5e-5, 2.5e-5], why: "lower end 1.5e-5 s: seat zeta 0.5 (no bounce)"}
        - {value: [0.5e-5, 1.5e-5], why: "upper end 1.5e-5 s: lighter joint damping"}
        - {value: [0.5e-5, 4.5e-5], why: "upper end 4.5e-5 s: heavier joint damping"}
    - symbol: q_belt
      row: "2.29"
      readings:
        - {value: 5.0e-3, why: "5 x10^-3 s: an overdamped belt (zeta 6.6)"}
    - symbol: belt_stiffness_factor
      row: "2.26"
      readings: []
      reason: "does not enter the model: Table 1 lists the adjusted values, another factor changes the unprinted preliminary estimate only"
    - symbol: bending_stiffness_factor
      row: "2.27"
      readings: []
      reason: "does not enter the model (Table 1 lists the adjusted k7 = k8)"
    - symbol: positive_rocker_stiffness_factor
      row: "2.27"
      readings: []
      reason: "does not enter the model (Table 1 lists the adjusted rocker stiffness)"
    - symbol: negative_rocker_stiffness_factor
      row: "2.27"
      readings: []
      reason: "does not enter the model (Table 1 lists the adjusted rocker stiffness)"
    - symbol: head_stiffness_factor
      row: "2.27"
      readings: []
      reason: "does not enter the model (Table 1 lists the adjusted k5')"
