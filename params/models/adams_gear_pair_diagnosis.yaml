model: adams_gear_pair_diagnosis
description: >-
  adams-gear: the diagnosis variant of machdyn's lumped 23/36 spur pair
  (params/models/adams_gear_pair.yaml). Identical dofs, line-of-action coupling, IMPACT flanks,
  ISO 6336 mesh-stiffness table, bushings and load; two changes for a cycle-based diagnosis:
  (1) the pinion angle is held at the paper's 1500 rpm from t = 0 (no STEP ramp; the wheel
  starts at the kinematic speed 1500 x 23/36 rpm), so the model is periodic over one pinion
  revolution (40 ms, the diagnosis cycle); (2) the bushing dampers are implicit in the FD step
  (as in machdyn.studies.adams_gear.constant_speed_pair, the fault/TSA study), so the step is set
  by the contact stiffness only. The settled motion repeats after one revolution (RMS
  change of the Z housing velocity between revolutions 2 and 3 below 1e-8 of its RMS).
notes: >-
  Same values as the paper model (docs/reconstruction-adams-gear.md Sect. 8). The diagnosis
  channel is the output bearing's Z housing velocity (z2, m/s), the fault study's channel.
values: [../adams_gear_geometry.yaml, ../adams_gear_table1.yaml, ../adams_gear_model.yaml]
derive: "machdyn.studies.adams_gear:derive_gear_pair"
inputs:
  - id: theta1
    kind: rotational
    motion:
      law: constant_speed
      speed: {value: 1500, unit: rpm}     # the paper's input speed, held (no STEP start)
dofs:
  - {id: y1, kind: translational, mass: {ref: m1}}
  - {id: z1, kind: translational, mass: {ref: m1}}
  - {id: theta2, kind: rotational, inertia: {ref: J2}, velocity: {value: 958.3333333333334, unit: rpm}}   # 1500 x 23/36 rpm: the kinematic wheel speed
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
  - {id: bushing1_y, type: spring_damper, between: [ground, y1], stiffness: {ref: K_pair}, damping: {ref: C_pair}, implicit_damping: true}
  - {id: bushing1_z, type: spring_damper, between: [ground, z1], stiffness: {ref: K_pair}, damping: {ref: C_pair}, implicit_damping: true}
  - {id: bushing2_y, type: spring_damper, between: [ground, y2], stiffness: {ref: K_pair}, damping: {ref: C_pair}, implicit_damping: true}
  - {id: bushing2_z, type: spring_damper, between: [ground, z2], stiffness: {ref: K_pair}, damping: {ref: C_pair}, implicit_damping: true}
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
