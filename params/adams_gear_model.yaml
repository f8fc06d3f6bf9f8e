# Paper 3 (adams-gear): the values of machdyn's lumped gear-pair model that the paper does not
# print (masses, inertias, load, backlash, contact exponent and damping, nominal bushings).
# Design and reasons: docs/reconstruction-adams-gear.md Sect. 8. Used by
# params/models/adams_gear_pair.yaml (with adams_gear_geometry.yaml and adams_gear_table1.yaml).
table: adams_gear_model
paper: adams-gear
title: "Reconstructed values of the lumped spur-gear-pair model (not printed in the paper)"
citation: "Use of MSC.ADAMS software product in modelling vibration sources (spur gear virtual prototype, gearbox normal spectrum); shared/papers/002_b0cb2074a3aa76cb.txt"
notes: >-
  Steel (7850 kg/m^3) solid discs of the reconstructed pitch radii (34.5, 54 mm) and face
  width 30 mm on solid shafts of diameter 25 mm and length 200 mm. The gear sits midway
  between its shaft's two bushings, so the shaft does not tilt and the two bushings of a
  shaft act in parallel (2K, 2C per radial direction).
values:
  m1:
    value: 1.651
    unit: kg
    description: "pinion + input shaft mass (lateral dofs y1, z1)"
    source: "reconstructed - steel disc r = 34.5 mm, b = 30 mm (0.881 kg) + shaft 25 x 200 mm (0.771 kg)"
  m2:
    value: 2.928
    unit: kg
    description: "wheel + output shaft mass (lateral dofs y2, z2)"
    source: "reconstructed - steel disc r = 54 mm, b = 30 mm (2.157 kg) + shaft 25 x 200 mm (0.771 kg)"
  J2:
    value: 3.206e-3
    unit: kg*m^2
    description: "wheel + output shaft polar inertia (dof theta2)"
    source: "reconstructed - 1/2 m r^2 of the disc (3.145e-3) and of the shaft (6.0e-5)"
  T_load:
    value: 10.0
    unit: N*m
    description: "load torque on the output shaft, opposing its rotation"
    source: "reconstructed - not printed; a nominal 1 kW at 1500 rpm laboratory rig: pinion 6.37 N m, wheel 6.37 x 36/23 = 9.97 N m; tooth force 197 N along the line of action"
  j_backlash:
    value: 0.1
    unit: mm
    description: "circumferential backlash along the line of action"
    source: "reconstructed - not printed; of the order of DIN 3967 backlash for m = 3 mm at a = 88.5 mm (0.08-0.15 mm)"
  e_contact:
    value: 2.2
    unit: "1"
    description: "ADAMS IMPACT force exponent"
    source: "reconstructed - the ADAMS contact default; the paper changed only the stiffness and the penetration depth (Sect. 10)"
  cmax_contact:
    value: 10.0
    unit: N*s/mm
    description: "ADAMS IMPACT maximum damping"
    source: "reconstructed - the ADAMS contact default (Sect. 10: other parameters almost the same)"
  K_nominal:
    value: 1.0e+6
    unit: N/mm
    description: "bushing radial stiffness of the nominal (stiff) model, per bushing"
    source: "reconstructed - a stiff Table 1 level (1e5 ... 1e9 N/mm all give the target speed in the paper); the design study sweeps it"
  C_nominal:
    value: 1.0e+3
    unit: N*s/mm
    description: "bushing radial damping of the nominal model, per bushing"
    source: "Sect. 7: the design study holds C = 1e3 N s/mm"
