model: adams_gear_pair
description: >-
  adams-gear paper (MSC.ADAMS spur-gear virtual prototype): machdyn's lumped 23/36 spur pair.
  Pinion angle prescribed (ADAMS STEP start 0 -> 157 rad/s over 1 s); wheel rotation and both
  shaft centres (Y vertical, Z horizontal along the centre line) free; each shaft on two
  bushings (2K, 2C per radial direction); tooth contact by the ADAMS IMPACT law on the
  line-of-action coordinate, drive and coast flank (backlash), stiffness modulated over the
  mesh cycle by the ISO 6336 single/double tooth-pair alternation; viscous load on the wheel.
  Not modelled: tooth skipping (contact on delta mod p_b) and the loss of engagement with the
  centre separation, so soft bushings cannot lose output speed here (Table 1 soft rows).
notes: >-
  Design and reconstructed values: docs/reconstruction-adams-gear.md Sect. 8 and
  params/adams_gear_model.yaml. theta2 is positive in the wheel's driven sense, so the
  kinematic relation is rb1 theta1 = rb2 theta2 and delta = 0 at first contact.
values: [../adams_gear_geometry.yaml, ../adams_gear_table1.yaml, ../adams_gear_model.yaml]
derive: "machdyn.studies.adams_gear:derive_gear_pair"
inputs:
  - id: theta1
    kind: rotational
    motion:
      law: speed_ramp
      speed_start: {value: 0, unit: rad/s}
      speed_end: {ref: omega1_step}
      t_start: {value: 0, unit: s}
      t_end: {ref: t_step}
dofs:
  - {id: y1, kind: translational, mass: {ref: m1}}
  - {id: z1, kind: translational, mass: {ref: m1}}
  - {id: theta2, kind: rotational, inertia: {ref: J2}}
  - {id: y2, kind: translational, mass: {ref: m2}}
  - {id: z2, kind: translational, mass: {ref: m2}}
couplings:
  - id: delta
    description: "line-of-action displacement rb1 theta1 - rb2 theta2 + cos(aw)(y1 - y2) + sin(aw)(z1 - z2), 0 in the middle of the backlash; > j/2 drive-flank penetration, < -j/2 coast flank"
    kind: translational
    terms:
      - {master: theta1, ratio: {ref: rb1}}
      - {master: theta2, ratio: {ref: neg_rb2}}
      - {master: y1, ratio: {ref: cos_aw}}
      - {master: z1, ratio: {ref: sin_aw}}
      - {master: y2, ratio: {ref: neg_cos_aw}}
      - {master: z2, ratio: {ref: neg_sin_aw}}
elements:
  - {id: bushing1_y, type: spring_damper, between: [ground, y1], stiffness: {ref: K_pair}, damping: {ref: C_pair}}
  - {id: bushing1_z, type: spring_damper, between: [ground, z1], stiffness: {ref: K_pair}, damping: {ref: C_pair}}
  - {id: bushing2_y, type: spring_damper, between: [ground, y2], stiffness: {ref: K_pair}, damping: {ref: C_pair}}
  - {id: bushing2_z, type: spring_damper, between: [ground, z2], stiffness: {ref: K_pair}, damping: {ref: C_pair}}
  # Tooth contact: the ADAMS IMPACT law on the line-of-action coordinate, one element per flank
  # (docs/reconstruction-adams-gear.md Sect. 8). delta = 0 in the middle of the backlash j; the drive
  # flank closes at delta = +j/2, the coast flank at -j/2. The stiffness is the paper's 1e7 N/mm^2.2
  # (SI 3.98e13 N/m^2.2) times the ISO 6336 single/double pair alternation over the mesh cycle
  # (mean 1); damping ramped in by a STEP over the paper's penetration depth 1e-3 mm.
  - id: drive_flank
    type: impact
    between: [ground, delta]
    side: positive
    clearance: {ref: j_backlash, scale: 0.5}
    stiffness: {ref: k_impact_of_theta1, over: theta1, periodic: true}
    exponent: {ref: e_contact}
    damping: {ref: cmax_contact}
    penetration_depth: {ref: d_contact}
    stability_force: {value: 2000, unit: N}     # about 10 x the mean tooth force (197 N): the stability rule's tangent
  - id: coast_flank
    type: impact
    between: [ground, delta]
    side: negative
    clearance: {ref: j_backlash, scale: 0.5}
    stiffness: {ref: k_impact_of_theta1, over: theta1, periodic: true}
    exponent: {ref: e_contact}
    damping: {ref: cmax_contact}
    penetration_depth: {ref: d_contact}
    stability_force: {value: 2000, unit: N}
  - {id: load, type: spring_damper, between: [ground, theta2], stiffness: {value: 0, unit: N*m/rad}, damping: {ref: c_load}}
