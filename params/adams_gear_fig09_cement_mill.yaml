# Paper 3, Sect. 9 / Fig. 9: the "normal spectrum" of vibration velocity on the output shaft of
# a 3-stage cement (raw) mill gearbox. The paper lists seven peaks and the mesh family of each;
# it gives no tooth counts, no speeds, no amplitudes. machdyn reconstructs a train whose mesh
# frequencies fit the listed peaks (docs/reconstruction-adams-gear.md, Sect. 7):
#   1. fundamentals GMF_i by least squares over each family's listed harmonics
#      (machdyn.signal.fundamental_from_harmonics);
#   2. z1 = round(GMF1 / f_motor) for a nominal 6-pole 50 Hz motor speed; then f_in = GMF1 / z1;
#   3. per later stage, the ratio z_driver/z_driven = GMF_{i+1} / GMF_i, taken as the pair with
#      the smallest wheel (z_driver >= 17, no undercut on a 20 deg full-depth rack) within
#      ratio_rel_tol of the fitted ratio (machdyn.studies.adams_gear.smallest_wheel_ratio);
#   4. the output wheel z6 is not constrained by the listed peaks (only its shaft line and the
#      GMF3 sidebands at f_out depend on it).
table: adams_gear_fig09_cement_mill
paper: adams-gear
title: "Fig. 9 - Normal FFT spectrum of a raw mill gearbox (listed peaks) and the reconstructed 3-stage train"
citation: "Use of MSC.ADAMS software product in modelling vibration sources (spur gear virtual prototype, gearbox normal spectrum); shared/papers/002_b0cb2074a3aa76cb.txt"
notes: >-
  Peak tables: x is the harmonic order k of the family's mesh frequency, y the listed peak
  frequency. The orders are the paper's reading ("multiples of f_GMF3 (40.4 Hz, 120 Hz,
  160.4 Hz)"): 120 and 160.4 Hz are read as k = 3 and 4 of a ~40.1 Hz mesh (the 2nd harmonic
  is not listed). The listed values deviate from exact multiples by up to 0.8 % (40.4 vs
  40.08 Hz), which is the reading accuracy of the printed spectrum.
values:
  f_GMF1_peaks:
    value: {x: [1, 2], y: [513.3, 1026.6]}
    x_unit: "1"
    unit: Hz
    symbol: "f_GMF1"
    description: "listed peaks of the input-stage mesh family (input gear)"
    source: "Sect. 9: 'significant multiples of the tooth frequency f_GMF1 (513.3Hz and 1026.6Hz, input gear)'"
  f_GMF2_peaks:
    value: {x: [1, 2], y: [130.4, 259.7]}
    x_unit: "1"
    unit: Hz
    symbol: "f_GMF2"
    description: "listed peaks of the middle-stage mesh family"
    source: "Sect. 9: 'two dominant peaks at multiples of f_GMF2 (130.4Hz, 259.7Hz)'"
  f_GMF3_peaks:
    value: {x: [1, 3, 4], y: [40.4, 120.0, 160.4]}
    x_unit: "1"
    unit: Hz
    symbol: "f_GMF3"
    description: "listed peaks of the output-stage mesh family (output gear)"
    source: "Sect. 9: 'lower, but significant multiples of f_GMF3 (40.4Hz, 120Hz, 160.4Hz, output gear)'; orders 1, 3, 4 reconstructed - 120/40.4 = 2.97 and 160.4/40.4 = 3.97 are the nearest integers"
  f_motor:
    value: 16.5
    unit: Hz
    description: "nominal input (motor) speed used only to pick z1"
    source: "reconstructed - not printed; a 6-pole 50 Hz induction motor at about 1 % slip (990 rpm), the usual drive of a mill gearbox of this ratio"
  ratio_rel_tol:
    value: 5.0e-4
    unit: "1"
    description: "largest relative error of a stage ratio z_driver/z_driven against the fitted GMF ratio"
    source: "reconstructed - chosen an order below the 0.5 % line tolerance of diagnose_gear, so the reconstructed mesh lines sit on the fitted fundamentals"
  z1:
    value: 31
    unit: "1"
    description: "stage-1 driver (input pinion) teeth"
    source: "reconstructed - round(GMF1 / f_motor) = round(513.3 / 16.5) = 31, f_in = 16.558 Hz (993.5 rpm)"
  z2:
    value: 79
    unit: "1"
    description: "stage-1 driven wheel teeth"
    source: "reconstructed - smallest wheel with z3/z2 within ratio_rel_tol of GMF2/GMF1 = 129.96/513.3 = 0.25319: 20/79 = 0.25316"
  z3:
    value: 20
    unit: "1"
    description: "stage-2 driver teeth"
    source: "reconstructed - see z2"
  z4:
    value: 94
    unit: "1"
    description: "stage-2 driven wheel teeth"
    source: "reconstructed - smallest wheel with z5/z4 within ratio_rel_tol of GMF3/GMF2 = 40.077/129.96 = 0.30838: 29/94 = 0.30851"
  z5:
    value: 29
    unit: "1"
    description: "stage-3 driver teeth"
    source: "reconstructed - see z4"
  z6:
    value: 97
    unit: "1"
    description: "stage-3 driven (output) wheel teeth"
    source: "reconstructed - not constrained by the listed peaks; 97 (prime) gives an output of 0.413 Hz (24.8 rpm), of the order of a vertical raw-mill table speed"
