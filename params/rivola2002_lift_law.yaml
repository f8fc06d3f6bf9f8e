# Reconstructed desmodromic lift law of Rivola, Carlini & Dalpiaz (c. 2002). The paper
# prints NO cam law, lift or duration (recovered-values row 7a): every value here is
# machdyn's reconstruction, argued in docs/reconstruction-rivola2002.md Sect. 4, built by
# machdyn.studies.rivola2002_cam_pair into a machdyn.kinematics.DesmodromicCamPair.
# Angles are cam-disc angles (one revolution = 360 deg), lifts are the displacement imposed
# in the valve direction (reduced coordinates x2 = x2(theta2), x3 = x3(theta3)).
#
# Layout over one revolution (deg), acceleration and jerk continuous everywhere:
#   dwell | opening ramp (4-5-6-7) | main rise (asymmetric cycloidal) | main return (mirrored) | closing ramp (4-5-6-7) | dwell
#         113                    133                                203                      273                      293
table: rivola2002_lift_law
paper: rivola2002
title: "Reconstructed desmodromic lift law (positive cam; the negative cam is its conjugate)"
citation: "A. Rivola, A. Carlini, G. Dalpiaz, Modelling the elastodynamic behaviour of a desmodromic valve train, c. 2002 (lift law not published; reconstructed by machdyn)"
values:
  opening_ramp_start:
    value: 113.0
    unit: deg
    description: "cam angle where the opening ramp begins (end of the dwell)"
    source: >-
      reconstructed - places the events where the damaged text of Sect. 5 admits them
      (recovered-values rows 5a-5c, reading B): the positive rocker takes up delta4 on the
      ramp at ~126 deg ('5' = 105-154), the acceleration changes sign at 154 and 252 deg
      (rocker impacts just after, '65' = 165, '55' = 255) and the valve seats at ~280 deg
      (Fig. 7 'about 75' = 275, Fig. 8 'about 8' = 280-284)
  ramp_duration:
    value: 20.0
    unit: deg
    description: "duration of each (opening and closing) ramp"
    source: >-
      reconstructed - 20 deg 4-5-6-7 polynomial ramps (zero acceleration and jerk at both
      ends, no jerk step to ring the valve train): with ramp_height and the positive play
      delta4 + delta4' = 0.17 mm the valve seats at 0.56 m/s at 6500 rpm (rigid links);
      0.2 mm over 15 deg would give ~1 m/s
  ramp_height:
    value: 0.20
    unit: mm
    description: "lift of each ramp (takes up the positive backlash delta4 = 0.15 mm)"
    source: >-
      reconstructed - must exceed delta4 (Table 1, 0.15 mm) so the ramp, not the main rise,
      picks up and sets down the valve; 0.2 mm is a usual desmodromic ramp height
  main_lift:
    value: 11.0
    unit: mm
    description: "lift of the main rise (valve lift = main_lift + ramp_height = 11.2 mm)"
    source: >-
      reconstructed - a racing 4-valve Ducati intake of c. 2002 lifts ~11-12 mm (head of
      ~40 mm, lift/diameter ~0.28); the paper states no lift. 11.0 + 0.2 mm keeps the peak
      valve velocity at 6500 rpm (9.6 m/s) and at the bench maximum 10000 rpm (14.7 m/s)
      inside the vibrometer's 20 m/s range (bench file)
  rise_duration:
    value: 70.0
    unit: deg
    description: "duration of the main rise (= of the main return)"
    source: >-
      reconstructed - the event spans 113-293 cam deg with its ramps; the first and last
      contacts are at ~127 and ~279 deg (152 deg; row 7a infers 125-175), and the
      duration at 1 mm lift is 114 cam deg = 227 crank deg, short for a racing intake
      (Ducati timings of the period are ~260-280 crank deg at 1 mm): the 98 deg negative
      phase between the impacts the text places at ~165 and ~255 deg bounds it; a longer
      rise would move the changes of sign away from those impacts
  return_duration:
    value: 85.571
    unit: deg
    description: "duration of the main return"
    source: >-
      reconstructed - set by return_positive_fraction and the continuity of the acceleration
      over the nose: the rise ends at its negative extreme -A(u1) k(u1) h / beta^2 (k =
      u1/(1-u1)), the mirrored return starts at -A(u1r) k(u1r) h / beta_r^2, equal for
      beta_r = 70 deg x sqrt(A(0.5) k(0.5) / (A(0.3) k(0.3))) = 85.571 deg (checked in
      tests/test_desmodromic.py). Was 70 deg (symmetric law) before valve3: see
      return_positive_fraction
  positive_fraction:
    value: 0.30
    unit: "1"
    description: "share of the main rise in positive acceleration"
    source: >-
      reconstructed - valve lift laws have a short positive and a long negative phase; the
      main law is the jerk-continuous asymmetric cycloidal law
      (machdyn.kinematics.asymmetric_cycloidal_law); 0.30 gives a negative/positive peak
      ratio of 0.43 and puts the changes of sign (where the
      valve passes from one cam to the other) at 154 deg on the rise, 7 deg before the
      negative-rocker pick-up of the 12-dof model at 161 deg (the text: an impact at about
      165 deg; the valve crosses the backlash first)
  return_positive_fraction:
    value: 0.50
    unit: "1"
    description: "share of the main return in positive acceleration (the closing deceleration, mirrored to the end of the return)"
    source: >-
      reconstructed - placed by the positive-rocker pick-up on the return, which the text
      puts at about 255 deg (row 5c, reading B: '55' = 255). The 12-dof model picks the valve
      up 9-11 deg AFTER the change of sign of the acceleration, not 'a few degrees' (the
      cycloidal pulse opens the relative displacement as t^4 and the valve must cross the
      0.17 mm positive play delta4 + delta4' from the top of its band): with the symmetric
      law (u1r = 0.30, sign change at 252 deg) the pick-up came at 261-262 deg, half of the
      closing deceleration was lost and the head hit the seat at 264.4 deg at 8.0 m/s
      (valve3, 5 revolutions at 6500 rpm). 0.50 puts the sign change at 245.7 deg and the
      pick-up at 256 deg (model, 6500 rpm); the head then seats at 271.6 deg at 2.8 m/s.
      Scan (same run): u1r 0.40 -> sign change 249, seat 267.0 deg at 4.9 m/s; 0.60 ->
      sign change 242, the valve stays off the seat until 321 deg. Fixed on the 255 deg
      pick-up, not on the seat angle of Fig. 7 (whose row stays 'calibrated': the event was
      placed with the seat reading too)
