# Model values of Rivola, Carlini & Dalpiaz (c. 2002) that the paper DESCRIBES but never
# prints (Sect. 3: "Hertz stiffness evaluated instantaneously", "squeeze film", "the belt
# can lose its pre-load", "a properly preloaded helical spring", "c = q k, q within a narrow
# range, higher for the belts", the transmission ratios tau7, tau8 of the camshaft bending).
# EVERY value here is a machdyn reconstruction ("reconstructed - <why>"); none is a paper
# number, none is a reading of a damaged token (so the admissible-reading test of Table 1
# does not apply: there is no token). The physics that picked each value is checked in
# tests/test_rivola2002_model_values.py; the argument: docs/reconstruction-rivola2002.md §9.
#
# Symbols: the paper's where it has one (tau7, tau7', tau8, tau8' -> tau7p, tau8p; k6''
# pre-load -> F6pp); otherwise descriptive names. Coordinates as in rivola2002_table1.yaml
# (valve direction, positive = opening).
table: rivola2002_model
paper: rivola2002
title: "Model values described but not printed (Sect. 3): bending ratios, Hertz and squeeze-film geometry, belt spans, spring pre-load, damping assignment"
citation: "A. Rivola, A. Carlini, G. Dalpiaz, Modelling the elastodynamic behaviour of a desmodromic valve train, c. 2002, Sect. 3"
values:
  # ------------------------------------------------------------------ camshaft bending -> valve direction
  tau7:
    value: 1.2
    unit: "1"
    symbol: "τ7"
    description: "dx2/dx7: camshaft bending in the valve direction (at the positive cam) moved to the valve"
    source: >-
      reconstructed - the paper defines tau7 = dx2/dx7 (position dependent) and prints no
      value. A deflection of the camshaft towards the rocker pad moves the positive contact
      by the same amount along the pad normal, and the rocker multiplies it by its lever
      ratio valve arm / cam arm = 30 mm / 25 mm = 1.2 (the 30 mm valve arm is the one m4 is
      reduced to, Table 1 m4 note). Taken constant: the pad normal stays within ~30 deg of the
      bending direction (pressure angle), cos 30 = 0.87, a +-13 % variation the constant
      ignores
  tau7p:
    value: -1.0
    unit: "1"
    symbol: "τ7'"
    description: "dx3/dx7: the same camshaft bending moved to the valve through the negative (closing) rocker"
    source: >-
      reconstructed - no value printed. Both rockers sit on the same side of the camshaft;
      the closing rocker is a lever pivoted between its cam pad and its fork, so a camshaft
      deflection towards the rockers pushes the closing pad and pulls the valve CLOSED
      (negative valve direction) while the positive rocker pushes it open: the bending
      squeezes the valve between the two rockers (the desmodromic load path). Magnitude 1.0:
      the forked lever has equal arms (~28 mm)
  tau8:
    value: 0.0
    unit: "1"
    symbol: "τ8"
    description: "dx2/dx8: camshaft bending across the valve direction moved to the valve (positive cam)"
    source: >-
      reconstructed - no value printed. The across-bending enters through the pressure angle:
      tau8 = tau7 tan(phi(theta)), phi changing sign between rise and return (|phi| up to ~30
      deg on the reconstructed law: tau 14 mm/rad on an 18 mm base circle), so its mean over
      the event is ~0. The model core's coupling terms take a constant ratio over their own
      master only, so tau8 = 0 here (x8 is then decoupled); a ratio over the cam angle times
      x8 is requested from the core (/work/wt/_prompts/requests_valve2.md, item 2)
  tau8p:
    value: 0.0
    unit: "1"
    symbol: "τ8'"
    description: "dx3/dx8 (negative cam)"
    source: "reconstructed - as tau8: zero mean over the event, no position-dependent product term in the core yet"
  # ------------------------------------------------------------------ Hertz contacts (steel line contacts, Palmgren)
  hertz_length_cam:
    value: 10.0
    unit: mm
    description: "contact length of both cam-rocker line contacts (cam width)"
    source: >-
      reconstructed - the paper evaluates the Hertz stiffness instantaneously but prints no
      geometry. 10 mm = the lobe width of the J2/J3 readings (steel lobe 40 x 10 mm, Table 1
      note). Steel line contact: Palmgren d = 3.84e-5 Q^0.9 / l^0.8 (mm, N, mm), the law the
      model core already uses for paper 1 (machdyn.elements.palmgren_line_deflection): 8.2 um
      at the 3 kN peak, i.e. a tangent stiffness ~16x the positive rocker's, so Hertz changes
      the joint stiffness by ~6 % (checked in the test)
  hertz_length_adjuster_positive:
    value: 6.0
    unit: mm
    description: "contact length of the positive rocker pad on the valve-top adjuster cap"
    source: >-
      reconstructed - a rocker tip of 6 mm width on the adjuster cap of a 5.5 mm stem (the
      cap is ~8 mm across); curved pad on a flat: a line contact, Palmgren
  hertz_length_adjuster_negative:
    value: 3.0
    unit: mm
    description: "contact length of EACH finger of the negative (forked) rocker under the closing collar"
    source: >-
      reconstructed - the closing rocker's fork has two fingers under the half-ring collar,
      3 mm each (hertz_contacts_adjuster_negative = 2 contacts in parallel, each carrying half
      the force)
  hertz_contacts_adjuster_negative:
    value: 2
    unit: "1"
    description: "number of parallel line contacts at the negative rocker - collar joint (the two fork fingers)"
    source: "reconstructed - a forked closing rocker (Sect. 2: the negative rocker ends in a fork around the stem)"
  hertz_reference_force:
    value: 1000.0
    unit: N
    description: "force at which the (F, d) pair of each Palmgren law is quoted in the model file"
    source: "reconstructed - machdyn choice: the kernel's power law is fixed by one (F, d) pair; 1 kN is inside the working range (0-3.6 kN at 6500 rpm)"
  # ------------------------------------------------------------------ squeeze film (open joints closing)
  eta_oil:
    value: 10.0
    unit: mPa*s
    symbol: "η"
    description: "dynamic viscosity of the oil in the joints"
    source: >-
      reconstructed - the paper names the squeeze film and a racing oil fed at 6 bar (bench
      file) but prints no viscosity (the oil temperature lost every digit, row 6b: 30-144 C).
      A 10W-40 / 15W-50 racing oil at ~110 C has ~12 mm^2/s and 840 kg/m^3: 10 mPa*s
  film_diameter_cam:
    value: 19.0
    unit: mm
    description: "equivalent diameter of the cylinder-on-plane squeeze film at the cam-rocker joints"
    source: >-
      reconstructed - the joints open and close on the ramps, i.e. on the base circle: an
      18 mm base-circle radius on a 20 mm convex pad, R = 1/(1/18 + 1/20) = 9.5 mm, d = 2R
  film_diameter_adjuster_positive:
    value: 30.0
    unit: mm
    description: "equivalent diameter at the positive rocker - adjuster joint"
    source: "reconstructed - a 15 mm pad radius (the rocker tip) on the flat adjuster cap, cylinder on plane: d = 2R"
  film_diameter_adjuster_negative:
    value: 10.0
    unit: mm
    description: "equivalent diameter at each fork finger - collar contact"
    source: "reconstructed - each fork finger ends in a 5 mm radius on the flat half-ring collar, cylinder on plane: d = 2R"
  film_min_thickness:
    value: 1.0
    unit: um
    description: "floor of the film thickness in the squeeze law (keeps c finite)"
    source: "reconstructed - the roughness scale of ground steel (Ra 0.2-0.4 um, composite ~0.5-1 um); the same floor as paper 1's model core"
  # ------------------------------------------------------------------ belts (two spans, pre-load)
  belt1_radius:
    value: 30.0
    unit: mm
    description: "pitch radius of the intermediate-shaft pulley of belt 1 (the motor pulley reduced by tau1 has the same radius in the reduced coordinate phi0)"
    source: "reconstructed - the radius used for kb1 in Table 1's note (30 mm pitch radius, 2 x 6e5 N/m spans -> 1.1e3 N m/rad before the adjustment)"
  belt2_radius_camshaft:
    value: 55.0
    unit: mm
    description: "pitch radius of the camshaft pulley (belt 2); the intermediate pulley is tau2 x 55 = 27.5 mm"
    source: "reconstructed - the radius used for kb2 in Table 1's note (55 mm camshaft pulley)"
  belt1_preload:
    value: 300.0
    unit: N
    symbol: "T0 (belt 1)"
    description: "static tension of each span of belt 1"
    source: >-
      reconstructed - the paper says a belt can lose its pre-load under dynamic load, no
      value. Belt 1 drives the flywheel side: the cam torque is filtered by the 40 Hz
      flywheel mode, so a modest installation tension (300 N, a 20 mm timing belt) keeps it
      taut (checked in the test: the cam torque reduced to the intermediate shaft, tau2 x 64
      N m, would need to pass through the flywheel to unload it)
  belt2_preload:
    value: 500.0
    unit: N
    symbol: "T0 (belt 2)"
    description: "static tension of each span of belt 2 (the engine belt loop)"
    source: >-
      reconstructed - installation tension of a 25-30 mm timing belt is 400-600 N. 500 N:
      the rigid-valve cam torque of the two valves swings a span by T/(2 r) = 586 N at
      6500 rpm and 420 N at 5500 rpm, so the span goes slack (the stiffness halves) at
      6500 rpm only - the paper's loss of pre-load 'under dynamic load' at the top speed
  # ------------------------------------------------------------------ negative rocker return spring
  F6pp:
    value: 40.0
    unit: N
    symbol: "k6'' pre-load"
    description: "pre-load of the small helical spring on the negative rocker pin at the closed valve, reduced to the valve direction (pulls the valve closed)"
    source: >-
      reconstructed - 'properly preloaded', no value. It holds the closed valve on its seat
      through the negative rocker at rest: 40 N holds m1 + m5 + m6 (76 g) against 530 m/s^2
      (54 g, 1.5 % of the 6500 rpm opening peak) of residual vibration, and with k6'' it
      stays < 4 % of the 3.6 kN peak opening force (a 'small' spring: the cams, not the
      spring, close the valve)
  # ------------------------------------------------------------------ damping assignment (c = q k)
  q_shaft:
    value: 0.5e-5
    unit: s
    description: "q of the steel shafts: intermediate shaft ks1, ks2, camshaft torsion k1, k2, camshaft bending k7, k8"
    source: >-
      reconstructed - Table 1 gives q only as a range (0.5-2.5e-5 s) and does not say which
      link takes which value. Monolithic steel members have the least damping: the low end;
      zeta = q omega / 2 = 0.04 on the 2.5 kHz shaft mode, 0.3 on the 21.7 kHz disc-disc mode
  q_stem:
    value: 0.5e-5
    unit: s
    description: "q of the valve stem k5"
    source: "reconstructed - a monolithic titanium stem, as the shafts: low end of the range (zeta 0.13 at the 8.2 kHz stem mode)"
  q_seat:
    value: 0.5e-5
    unit: s
    description: "q of the valve head - seat contact k5'"
    source: >-
      reconstructed - the low end, so the valve can bounce (Fig. 7): zeta 0.17 at the 10.8 kHz
      seated-head mode (the argument of Table 1's q note)
  q_joint:
    value: 2.5e-5
    unit: s
    description: "q of the four rocker joints (rocker FEM stiffness + Hertz in series, oil in the contact)"
    source: >-
      reconstructed - the high end: the rocker links hold the Hertz contacts, the oil film and
      the pins, the most dissipative links; zeta ~0.2 on the 1-2.5 kHz rocker modes
  q_spring:
    value: 2.5e-5
    unit: s
    description: "q of the k6'' return spring"
    source: "reconstructed - the high end (a helical spring rubbing on its pin); with k6'' = 6 kN/m it damps nothing that matters"
