# Model-side re-readings, adjustments and reconstructions for the Dalpiaz & Maggiore 1992
# mechanism model. Load AFTER params/dalpiaz1992_table1.yaml: the symbols T and k3 here
# deliberately have the same names as in Table 1 and replace them in a model file that
# lists both tables (values: [dalpiaz1992_table1.yaml, dalpiaz1992_model_adjustments.yaml]).
# Every entry's source starts with "reconstructed"; an adjusted Table 1 value gives the
# original, the factor (|factor - 1| <= 30 %) and the reason in its notes.
# The argument for every choice: docs/reconstruction-dalpiaz1992.md.
table: dalpiaz1992_model_adjustments
paper: dalpiaz1992
title: "Model re-readings, adjustments and reconstructed values (not printed in the paper)"
citation: "G. Dalpiaz, A. Maggiore, Monitoring automatic machines, Mechanical Systems and Signal Processing 6(6), 1992, 517-534"
notes: >-
  Linearised natural frequencies with these values (3-dof reduced model, gaps closed, no
  friction, Hertz contact rigid, k1 = k1'/i^2, k2 from Eq. (2), T and k3 over x2 from the
  tables below): fn1 139.4-151.4 Hz, fn2 967-1321 Hz, fn3 1627-1632 Hz, i.e. within 5 %
  of every end of the Table 1 ranges (135-145, 921-1271, 1693-1700 Hz).
values:
  T:
    value: [1.00, 1.016]
    unit: "1"
    symbol: "T = dy2/dx2"
    description: "range of the coupling ratio over the stroke (1.016 at the bottom, x2 = 0; 1.00 at the top)"
    source: >-
      reconstructed - re-reading of the garbled Table 1 entry '1-616 1*00t' as
      '1.016 ÷ 1.00†' (one '0' printed/scanned as '6'), because the literal 1.616 is
      incompatible with the table's own fn1 = 135-145 Hz: at T = 1.616 the 3-dof model
      gives fn1 = 103 Hz with the table stiffnesses and at most 117 Hz with every
      stiffness moved 30 % in the favourable direction, whereas T_max <= 1.2 reproduces
      all three fn ranges
    notes: "original reading: [1.00, 1.616]; not an adjustment but a reading of a damaged digit; T_max = 1.616 is still available as dalpiaz1992_linkage(T_max=1.616)"
  k3:
    value: [5.0, 11.1]
    unit: MN/m
    description: "k3 range over the stroke (11.1 MN/m at the bottom, 5.0 MN/m at the top)"
    source: >-
      reconstructed - Table 1 range 6.5 ÷ 11.1 MN/m with the soft end adjusted
      (the paper itself adjusted stiffnesses to match experiment, Section 3.2)
    notes: >-
      original: [6.5e6, 11.1e6] N/m; factor: 0.769 on the low end (6.5 -> 5.0 MN/m), high
      end unchanged; reason: fn1_min and fn2_min both occur at the soft-k3 end of the
      stroke and both come out too high with 6.5 MN/m (fn1 144.8 vs 135 Hz, fn2 1060 vs
      921 Hz); 5.0 MN/m brings them to 139.4 and 967 Hz (+3 %, +5 %). This is the only
      stiffness changed.
  lever_radius_R2:
    value: 0.20
    unit: m
    symbol: "R2"
    description: "lever upper arm radius (pivot to lever-rod pin); R1 = R2 / i = 0.235 m"
    source: "reconstructed - not given; sized so the 80 mm x2 stroke is a 22.9 deg lever swing"
  rod_length:
    value: 0.12
    unit: m
    description: "connecting rod length between the lever-rod pin and the rod-member pin"
    source: "reconstructed - 'a small connecting rod' (Section 2.1); 0.12 m keeps T(x2) monotone for T = 1.016 -> 1.00"
  axis_offset:
    value: 0.212635
    unit: m
    description: "distance of the translating-member axis from the lever pivot"
    source: "reconstructed - solved by LeverRodSlider.fit so that T(x2 = 0) = 1.016 and T(x2 = 80 mm) = 1.00"
  lever_start_angle:
    value: -22.9183
    unit: deg
    description: "lever angle at x2 = 0 (bottom of the stroke), from the perpendicular to the member axis"
    source: "reconstructed - the stroke ends with the lever perpendicular to the member axis (T = 1 there)"
  x2_stroke:
    value: 0.08
    unit: m
    description: "stroke of x2 (and of the cam-imposed x0), arc of radius R2; z0 stroke = 94.1 mm on R1"
    source: "reconstructed - first sized so a modified-sine rise/return over 40 ms gives about 280 m/s^2 at the output; kept with the jerk-continuous 4-5-6-7 law that replaced it (docs/reconstruction-dalpiaz1992.md section 4): 7.5132 x 0.08 / 0.04^2 = 376 m/s^2, +378/-379 m/s^2 at the output (Figs 5-6 reach -400 m/s^2)"
  overhang_bottom:
    value: 0.06
    unit: m
    description: "member overhang guide -> rod pin at the bottom of the stroke (k3 bending law, OverhangStiffness)"
    source: "reconstructed - not given; with it 1/k3 = c_pin + c_bend ((L0 + y)/(L0 + h))^3 spans the k3 range exactly"
  cam_speed:
    value: 500.0
    unit: rpm
    description: "cam speed of all the paper's diagrams (tests 260-500 rpm)"
    source: "reconstructed - from the text (Section 2.1: 'the maximum speed, 500 rpm'), not Table 1"
  deviation_rms:
    value: 1.0
    unit: um
    description: "suggested RMS of the random cam-surface deviation (machining errors), coordinate z0"
    source: "reconstructed - not given ('small random deviations', Section 3.1); a starting value to tune against the 1-4 kHz content of Figs 5(b)-8(b)"
  deviation_correlation:
    value: 0.25
    unit: deg
    description: "correlation length of the deviation along the profile (cam degrees); harmonics 60-1200 of the revolution kept"
    source: "reconstructed - chosen so the deviation's content sits at 1-4 kHz at 500 rpm (harmonics 120-480)"
  E_steel:
    value: 206.0
    unit: GPa
    description: "Young's modulus of roller and cam (Hertz line contact)"
    source: "reconstructed - not given; steel"
  nu_steel:
    value: 0.3
    unit: "1"
    description: "Poisson's ratio of roller and cam"
    source: "reconstructed - not given; steel"
  T_of_x2:
    value:
      x: [0.0000, 0.0020, 0.0040, 0.0060, 0.0080, 0.0100, 0.0120, 0.0140, 0.0160, 0.0180, 0.0200, 0.0220, 0.0240, 0.0260, 0.0280, 0.0300, 0.0320, 0.0340, 0.0360, 0.0380, 0.0400, 0.0420, 0.0440, 0.0460, 0.0480, 0.0500, 0.0520, 0.0540, 0.0560, 0.0580, 0.0600, 0.0620, 0.0640, 0.0660, 0.0680, 0.0700, 0.0720, 0.0740, 0.0760, 0.0780, 0.0800]
      y: [1.01600000, 1.01494528, 1.01399198, 1.01313422, 1.01236622, 1.01168229, 1.01107685, 1.01054438, 1.01007944, 1.00967665, 1.00933069, 1.00903628, 1.00878819, 1.00858124, 1.00841025, 1.00827009, 1.00815566, 1.00806185, 1.00798359, 1.00791582, 1.00785348, 1.00779154, 1.00772495, 1.00764867, 1.00755768, 1.00744696, 1.00731146, 1.00714617, 1.00694605, 1.00670609, 1.00642126, 1.00608652, 1.00569686, 1.00524725, 1.00473267, 1.00414810, 1.00348852, 1.00274893, 1.00192430, 1.00100966, 1.00000000]
    x_unit: m
    unit: "1"
    description: "T = dy2/dx2 over x2"
    source: >-
      reconstructed - generated by machdyn.kinematics.dalpiaz1992_linkage_table(41, k_top_n_m=5.0e6) (lever-rod-slider R2 = 0.20 m, rod 0.12 m, laid out for T = 1.016 -> 1.00; tests/test_linkage.py checks this table against the function)
  y2_of_x2:
    value:
      x: [0.0000, 0.0020, 0.0040, 0.0060, 0.0080, 0.0100, 0.0120, 0.0140, 0.0160, 0.0180, 0.0200, 0.0220, 0.0240, 0.0260, 0.0280, 0.0300, 0.0320, 0.0340, 0.0360, 0.0380, 0.0400, 0.0420, 0.0440, 0.0460, 0.0480, 0.0500, 0.0520, 0.0540, 0.0560, 0.0580, 0.0600, 0.0620, 0.0640, 0.0660, 0.0680, 0.0700, 0.0720, 0.0740, 0.0760, 0.0780, 0.0800]
      y: [0.000000000, 0.002030928, 0.004059849, 0.006086959, 0.008112445, 0.010136480, 0.012159227, 0.014180836, 0.016201449, 0.018221196, 0.020240194, 0.022258553, 0.024276370, 0.026293733, 0.028310719, 0.030327395, 0.032343816, 0.034360031, 0.036376074, 0.038391972, 0.040407741, 0.042423386, 0.044438904, 0.046454280, 0.048469489, 0.050484497, 0.052499260, 0.054513723, 0.056527822, 0.058541481, 0.060554616, 0.062567133, 0.064578926, 0.066589880, 0.068599871, 0.070608764, 0.072616414, 0.074622665, 0.076627353, 0.078630302, 0.080631328]
    x_unit: m
    unit: "m"
    description: "y2 (member-axis displacement, 0 at the bottom) over x2"
    source: >-
      reconstructed - generated by machdyn.kinematics.dalpiaz1992_linkage_table(41, k_top_n_m=5.0e6) (lever-rod-slider R2 = 0.20 m, rod 0.12 m, laid out for T = 1.016 -> 1.00; tests/test_linkage.py checks this table against the function)
  tan_rod_angle_of_x2:
    value:
      x: [0.0000, 0.0020, 0.0040, 0.0060, 0.0080, 0.0100, 0.0120, 0.0140, 0.0160, 0.0180, 0.0200, 0.0220, 0.0240, 0.0260, 0.0280, 0.0300, 0.0320, 0.0340, 0.0360, 0.0380, 0.0400, 0.0420, 0.0440, 0.0460, 0.0480, 0.0500, 0.0520, 0.0540, 0.0560, 0.0580, 0.0600, 0.0620, 0.0640, 0.0660, 0.0680, 0.0700, 0.0720, 0.0740, 0.0760, 0.0780, 0.0800]
      y: [0.24379695, 0.23681999, 0.23004216, 0.22346081, 0.21707349, 0.21087793, 0.20487205, 0.19905392, 0.19342177, 0.18797395, 0.18270898, 0.17762549, 0.17272220, 0.16799798, 0.16345177, 0.15908263, 0.15488967, 0.15087212, 0.14702926, 0.14336044, 0.13986510, 0.13654270, 0.13339278, 0.13041493, 0.12760877, 0.12497398, 0.12251026, 0.12021735, 0.11809504, 0.11614311, 0.11436142, 0.11274979, 0.11130811, 0.11003628, 0.10893419, 0.10800177, 0.10723896, 0.10664572, 0.10622200, 0.10596777, 0.10588303]
    x_unit: m
    unit: "1"
    description: "tan(psi), rod angle from the member axis; prismatic-pair normal force N = |F_axial| tan(psi)"
    source: >-
      reconstructed - generated by machdyn.kinematics.dalpiaz1992_linkage_table(41, k_top_n_m=5.0e6) (lever-rod-slider R2 = 0.20 m, rod 0.12 m, laid out for T = 1.016 -> 1.00; tests/test_linkage.py checks this table against the function)
  k3_of_x2:
    value:
      x: [0.0000, 0.0020, 0.0040, 0.0060, 0.0080, 0.0100, 0.0120, 0.0140, 0.0160, 0.0180, 0.0200, 0.0220, 0.0240, 0.0260, 0.0280, 0.0300, 0.0320, 0.0340, 0.0360, 0.0380, 0.0400, 0.0420, 0.0440, 0.0460, 0.0480, 0.0500, 0.0520, 0.0540, 0.0560, 0.0580, 0.0600, 0.0620, 0.0640, 0.0660, 0.0680, 0.0700, 0.0720, 0.0740, 0.0760, 0.0780, 0.0800]
      y: [11.1000000, 10.9815263, 10.8579201, 10.7293730, 10.5960990, 10.4583328, 10.3163278, 10.1703542, 10.0206968, 9.8676525, 9.7115286, 9.5526398, 9.3913062, 9.2278511, 9.0625987, 8.8958718, 8.7279899, 8.5592676, 8.3900121, 8.2205224, 8.0510876, 7.8819853, 7.7134811, 7.5458273, 7.3792625, 7.2140107, 7.0502811, 6.8882680, 6.7281503, 6.5700920, 6.4142421, 6.2607347, 6.1096896, 5.9612129, 5.8153969, 5.6723211, 5.5320526, 5.3946470, 5.2601487, 5.1285916, 5.0000000]
    x_unit: m
    unit: "MN/m"
    description: "k3 over x2 (OverhangStiffness from 11.1 MN/m at the bottom to 5.0 MN/m at the top)"
    source: >-
      reconstructed - generated by machdyn.kinematics.dalpiaz1992_linkage_table(41, k_top_n_m=5.0e6) (lever-rod-slider R2 = 0.20 m, rod 0.12 m, laid out for T = 1.016 -> 1.00; tests/test_linkage.py checks this table against the function)
