model: rivola2002_12dof
description: >
  The 12-dof lumped-parameter model of the desmodromic valve train and its test-bench
  driveline, Rivola, Carlini & Dalpiaz (c. 2002), Sect. 3.1: motor pulley phi0 at constant
  speed (reduced to the intermediate shaft by tau1) -> first timing belt kb1 -> intermediate
  shaft Js1 (phi1) -ks1- flywheel Js2 (phi2) -ks2- Js3 (phi3) -> second timing belt kb2 on
  r_cam theta1 - r_int phi3 -> camshaft pulley J1 (theta1) -k1- positive cam disc J2 (theta2) -k2-
  negative cam disc J3 (theta3); camshaft bending x7, x8 (m7 = m8, k7 = k8) entering the cam
  contacts through tau7, tau7', tau8, tau8'; the valve train of
  params/models/rivola2002_valvetrain.yaml (rockers x4, x6, adjuster x1, head x5, four
  one-sided joints with Hertz + FEM rocker tables + squeeze film, stem k5, seat k5', k6''
  with pre-load) driven by the cam-contact couplings y2 = x2(theta2) + tau7 x7 + tau8 x8,
  y3 = x3(theta3) + tau7' x7 + tau8' x8 (lift = exact integral of the periodic
  transmission-ratio table over the disc angle; the reaction torque tau F on the disc by
  virtual work). Nominal speed 6500 camshaft rpm; rivola2002_12dof_at_speed(model, rpm)
  sets the speed and the initial angular velocities.
notes: >
  Dofs: phi1, phi2, phi3, theta1, theta2, theta3, x7, x8, x4, x6, x1, x5 (12). The paper's
  second valve of the camshaft ('applies the same forces and torques to the camshaft') is
  added by machdyn.studies.rivola2002.rivola2002_12dof(second_mechanism=True) as an exact
  copy of the valve train (4 dofs more) until the core can scale a coupling's reaction
  (requests_valve2.md item 5). Belts: the core's belt element (two pre-loaded spans, slack
  when the pre-load is lost; valve3). tau8 = tau8' = 0 (see
  params/rivola2002_model.yaml). One-sided joints and seat: the core's one-sided gap_contact (valve3; the far-gap
  workaround of valve2 is gone). Values: Table 1 (paper), rivola2002_model.yaml (described, not printed).
values: [../rivola2002_table1.yaml, ../rivola2002_model.yaml]
derive: machdyn.studies.rivola2002:derive_12dof
dofs:
  - id: phi1
    kind: rotational
    description: "first pulley of the intermediate shaft, Js1"
    inertia: {ref: Js1}
    velocity: {value: 13000, unit: rpm}
  - id: phi2
    kind: rotational
    description: "flywheel, Js2"
    inertia: {ref: Js2}
    velocity: {value: 13000, unit: rpm}
  - id: phi3
    kind: rotational
    description: "second pulley of the intermediate shaft, Js3"
    inertia: {ref: Js3}
    velocity: {value: 13000, unit: rpm}
  - id: theta1
    kind: rotational
    description: "camshaft pulley + exhaust camshaft + belt share, J1"
    inertia: {ref: J1}
    velocity: {value: 6500, unit: rpm}
  - id: theta2
    kind: rotational
    description: "positive cam disc, J2"
    inertia: {ref: J2}
    velocity: {value: 6500, unit: rpm}
  - id: theta3
    kind: rotational
    description: "negative cam disc, J3"
    inertia: {ref: J3}
    velocity: {value: 6500, unit: rpm}
  - id: x7
    description: "camshaft bending at the cams in the valve direction, m7"
    mass: {ref: m7}
  - id: x8
    description: "camshaft bending across the valve direction, m8 = m7"
    mass: {ref: m8}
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
  - id: phi0
    kind: rotational
    description: "brushless motor pulley angle reduced to the intermediate shaft (tau1 x motor angle), constant speed = camshaft speed / tau2"
    motion: {law: constant_speed, speed: {value: 13000, unit: rpm}, start_angle: {value: 0, unit: deg}}
couplings:
  - id: cam_positive
    kind: translational
    description: "positive cam contact y2 = x2(theta2) + tau7 x7 + tau8 x8"
    terms:
      - {master: theta2, ratio: {ref: lift_ratio_positive, over: theta2, periodic: true}}
      - {master: x7, ratio: {ref: tau7}}
      - {master: x8, ratio: {ref: tau8}}
    offset: {ref: cam_positive_offset}
  - id: cam_negative
    kind: translational
    description: "negative cam contact y3 = x3(theta3) + tau7' x7 + tau8' x8"
    terms:
      - {master: theta3, ratio: {ref: lift_ratio_negative, over: theta3, periodic: true}}
      - {master: x7, ratio: {ref: tau7p}}
      - {master: x8, ratio: {ref: tau8p}}
    offset: {ref: cam_negative_offset}
elements:
  - id: belt1
    type: belt
    description: >
      first timing belt kb1: two pre-loaded spans (k = kb1 / (2 r^2) each, T0 = belt1_preload)
      on the 30 mm pulley of the intermediate shaft (the motor pulley reduced by tau1 has the
      same radius in phi0), c = q_belt k per span; a span that loses its pre-load goes slack
    between: [phi0, phi1]
    radius_a: {ref: belt1_radius}
    radius_b: {ref: belt1_radius}
    span_stiffness: {ref: belt1_span_stiffness}
    preload: {ref: belt1_preload}
    damping_q: {ref: q_belt}
  - id: shaft1
    type: spring_damper
    description: "intermediate shaft ks1 (first pulley - flywheel)"
    between: [phi1, phi2]
    stiffness: {ref: ks1}
    damping_q: {ref: q_shaft}
  - id: shaft2
    type: spring_damper
    description: "intermediate shaft ks2 (flywheel - second pulley)"
    between: [phi2, phi3]
    stiffness: {ref: ks2}
    damping_q: {ref: q_shaft}
  - id: belt2
    type: belt
    description: >
      second timing belt kb2: intermediate pulley (27.5 mm = tau2 x 55 mm) to the 55 mm
      camshaft pulley, two pre-loaded spans (k = kb2 / (2 r_cam^2) each, T0 = belt2_preload),
      c = q_belt k per span; at 6500 rpm a span loses its pre-load under the cam torque
      (Sect. 3.1: 'the belt can lose its pre-load'), the torsional stiffness then halves
    between: [phi3, theta1]
    radius_a: {ref: belt2_radius_intermediate}
    radius_b: {ref: belt2_radius_camshaft}
    span_stiffness: {ref: belt2_span_stiffness}
    preload: {ref: belt2_preload}
    damping_q: {ref: q_belt}
  - id: camshaft1
    type: spring_damper
    description: "camshaft torsion k1 (pulley - positive cam disc)"
    between: [theta1, theta2]
    stiffness: {ref: k1}
    damping_q: {ref: q_shaft}
  - id: camshaft2
    type: spring_damper
    description: "camshaft torsion k2 (positive - negative cam disc)"
    between: [theta2, theta3]
    stiffness: {ref: k2}
    damping_q: {ref: q_shaft}
  - id: bending7
    type: spring_damper
    description: "camshaft bending stiffness k7 in the valve direction"
    between: [ground, x7]
    stiffness: {ref: k7}
    damping_q: {ref: q_shaft}
  - id: bending8
    type: spring_damper
    description: "camshaft bending stiffness k8 = k7 across the valve direction"
    between: [ground, x8]
    stiffness: {ref: k8}
    damping_q: {ref: q_shaft}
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
