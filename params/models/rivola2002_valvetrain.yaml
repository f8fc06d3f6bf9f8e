model: rivola2002_valvetrain
description: >
  The valve train of the 12-dof model of Rivola, Carlini & Dalpiaz (c. 2002) on a RIGID
  camshaft at constant speed: the conjugate cam lifts x2(theta), x3(theta) are prescribed
  inputs (machdyn.studies.rivola2002.rivola2002_cam_input), the four valve-train dofs are
  the positive rocker x4, the negative rocker x6, the adjuster/valve top x1 and the valve
  head x5 (valve direction, positive = opening). Joints: delta4 (positive cam - rocker),
  delta4' (rocker - adjuster), delta6' (adjuster - negative rocker fork), delta6 (negative
  rocker - negative cam), each with the FEM rocker stiffness over the valve lift x1 in
  series with the instantaneous Hertz (Palmgren) stiffness, c = q k_tangent, squeeze film
  while open; stem k5; valve head on the seat k5' (one-sided); k6'' with its pre-load.
  The limit of the 12-dof model (params/models/rivola2002_12dof.yaml) with the camshaft and
  the driveline made rigid. Speed: rivola2002_valvetrain_at_speed(model, rpm).
notes: >
  One-sided joints: the core's one-sided gap_contact (side: negative, clearance = the
  printed backlash; valve3 replaced the far-gap workaround of valve2, same results).
  Values: params/rivola2002_table1.yaml (paper), params/rivola2002_model.yaml (described,
  not printed), derived by machdyn.studies.rivola2002:derive_12dof.
values: [../rivola2002_table1.yaml, ../rivola2002_model.yaml]
derive: machdyn.studies.rivola2002:derive_12dof
dofs:
  - id: x4
    description: "positive (opening) rocker reduced to the valve direction, m4"
    mass: {ref: m4}
  - id: x6
    description: "negative (closing) rocker reduced to the valve direction, m6"
    mass: {ref: m6}
  - id: x1
    description: "valve top + backlash adjuster, m1 (the index is lost in the extraction)"
    mass: {ref: m1}
  - id: x5
    description: "valve head (the vibrometer's measured point), m5"
    mass: {ref: m5}
inputs:
  - id: cam_positive
    description: "positive cam lift x2(theta), rigid camshaft"
    motion:
      law: function
      function: "machdyn.studies.rivola2002:rivola2002_cam_input"
      args: {speed_rpm: 6500.0, side: positive, start_deg: 0.0, offset_m: 0.0}
  - id: cam_negative
    description: "negative cam lift x3(theta) (= x2: conjugate), rigid camshaft"
    motion:
      law: function
      function: "machdyn.studies.rivola2002:rivola2002_cam_input"
      args: {speed_rpm: 6500.0, side: negative, start_deg: 0.0, offset_m: 0.0}
couplings:
elements:
  - id: joint4
    type: gap_contact
    description: >
      positive cam - positive rocker, backlash delta4: closes when x2 - x4 >= delta4; rocker
      cam-side FEM stiffness k4*(x1) in series with the Palmgren cam contact (l = 10 mm,
      physical at the cam arm, reduced by |tau7|), c = q_joint k_tangent, squeeze film
    between: [cam_positive, x4]
    side: negative                       # one-sided (core): closes when b - a < -delta4
    clearance: {ref: delta4}
    stiffness: {ref: k4s_fem, over: x1}
    damping_q: {ref: q_joint}
    hertz:
      law: power
      exponent: 1.11111111111
      force: {ref: hertz_reference_force}
      deflection: {ref: hertz_cam_deflection}
      reduction_ratio: {ref: hertz_ratio_cam_positive}
    squeeze_film:
      viscosity: {ref: eta_oil}
      length: {ref: hertz_length_cam}
      diameter: {ref: film_diameter_cam}
      min_film_thickness: {ref: film_min_thickness}
      reduction_ratio: {ref: hertz_ratio_cam_positive}
  - id: joint4p
    type: gap_contact
    description: >
      positive rocker - adjuster, backlash delta4': closes when x4 - x1 >= delta4'; adjuster-side
      FEM stiffness k4'*(x1) + Palmgren tip contact (l = 6 mm), squeeze film
    between: [x4, x1]
    side: negative                       # one-sided (core): closes when b - a < -delta4p
    clearance: {ref: delta4p}
    stiffness: {ref: k4ps_fem, over: x1}
    damping_q: {ref: q_joint}
    hertz:
      law: power
      exponent: 1.11111111111
      force: {ref: hertz_reference_force}
      deflection: {ref: hertz_adjuster_positive_deflection}
    squeeze_film:
      viscosity: {ref: eta_oil}
      length: {ref: hertz_length_adjuster_positive}
      diameter: {ref: film_diameter_adjuster_positive}
      min_film_thickness: {ref: film_min_thickness}
  - id: joint6p
    type: gap_contact
    description: >
      adjuster (closing collar) - negative rocker fork, backlash delta6': closes when
      x1 - x6 >= delta6' (the fork pulls the valve closed); FEM k6'*(x1) + two Palmgren
      fingers (2 x 3 mm), squeeze film
    between: [x1, x6]
    side: negative                       # one-sided (core): closes when b - a < -delta6p
    clearance: {ref: delta6p}
    stiffness: {ref: k6ps_fem, over: x1}
    damping_q: {ref: q_joint}
    hertz:
      law: power
      exponent: 1.11111111111
      force: {ref: hertz_reference_force}
      deflection: {ref: hertz_adjuster_negative_deflection}
    squeeze_film:
      viscosity: {ref: eta_oil}
      length: {ref: film_length_adjuster_negative}
      diameter: {ref: film_diameter_adjuster_negative}
      min_film_thickness: {ref: film_min_thickness}
  - id: joint6
    type: gap_contact
    description: >
      negative rocker - negative cam, backlash delta6: closes when x6 - x3 >= delta6 (the cam
      pushes the rocker towards closing); FEM k6*(x1) + Palmgren cam contact reduced by
      |tau7'|, squeeze film
    between: [x6, cam_negative]
    side: negative                       # one-sided (core): closes when b - a < -delta6
    clearance: {ref: delta6}
    stiffness: {ref: k6s_fem, over: x1}
    damping_q: {ref: q_joint}
    hertz:
      law: power
      exponent: 1.11111111111
      force: {ref: hertz_reference_force}
      deflection: {ref: hertz_cam_deflection}
      reduction_ratio: {ref: hertz_ratio_cam_negative}
    squeeze_film:
      viscosity: {ref: eta_oil}
      length: {ref: hertz_length_cam}
      diameter: {ref: film_diameter_cam}
      min_film_thickness: {ref: film_min_thickness}
      reduction_ratio: {ref: hertz_ratio_cam_negative}
  - id: stem
    type: spring_damper
    description: "valve stem k5 between the valve top x1 and the head x5, c = q_stem k5"
    between: [x1, x5]
    stiffness: {ref: k5}
    damping_q: {ref: q_stem}
  - id: seat
    type: gap_contact
    description: >
      valve head on the seat k5' (FEM, one-sided: closes at x5 = 0), c = q_seat k5', compressive
      only: the seat face is dry (no oil film that could resist the separation), so the contact
      damper must not pull the head back onto the seat (it pulled up to 0.2 kN before valve3).
      The lubricated rocker joints keep the paper's c = q k, which resists separation as an
      oil film does (see docs/reconstruction-rivola2002.md Sect. 12.0)
    between: [ground, x5]
    side: negative                       # the core's one-sided gap: closes when x5 < 0 (valve3)
    clearance: {value: 0, unit: mm}
    compressive_only: true               # a dry seat cannot pull the head (valve3); see description
    stiffness: {ref: k5p}
    damping_q: {ref: q_seat}
  - id: return_spring
    type: spring_damper
    description: "k6'' on the negative rocker pin with its pre-load F6pp pulling the valve closed"
    between: [ground, x6]
    stiffness: {ref: k6pp}
    damping_q: {ref: q_spring}
    preload: {ref: F6pp, scale: -1.0}
