model: demo_cam_rotating_2dof
description: >
  Demonstration (no paper): a cam disc on a rotating dof, driven through an elastic shaft by a
  motor at constant speed, lifts a follower mass. The follower's contact point is a coupled
  coordinate with two terms: the cam lift L(theta) = integral of the periodic transmission
  ratio T(theta) = h/2 sin(theta) over the disc angle (one period tabulated, the disc turns
  many revolutions), plus the vertical shake of the frame (a prescribed input, ratio 1). The
  follower spring and a constant load torque close the model. Covers multi-term couplings
  with a rotating dof master and an input master, periodic tables, constant_speed and a
  constant external torque (tests/test_specialise.py, tests/test_couplings.py).
dofs:
  - id: theta
    kind: rotational
    inertia: {value: 2.0e-4, unit: kg*m^2}
    velocity: {value: 60, unit: rad/s}
  - id: x
    kind: translational
    mass: {value: 0.2, unit: kg}
inputs:
  - id: motor
    kind: rotational
    motion: {law: constant_speed, speed: {value: 60, unit: rad/s}, start_angle: {value: 0, unit: deg}}
  - id: frame
    kind: translational
    motion: {law: harmonic, amplitude: {value: 0.1, unit: mm}, frequency: {value: 35, unit: Hz}}
couplings:
  - id: cam_contact
    kind: translational
    terms:
      - master: theta
        ratio:
          over: theta
          periodic: true
          table:
            x: {values: [0, 45, 90, 135, 180, 225, 270, 315, 360], unit: deg}
            y: {values: [0, 2.8284271, 4.0, 2.8284271, 0, -2.8284271, -4.0, -2.8284271, 0], unit: mm/rad}
      - {master: frame, ratio: 1}
    offset: {value: 0, unit: mm}
elements:
  - id: shaft
    type: spring_damper
    between: [motor, theta]
    stiffness: {value: 500, unit: N*m/rad}
    damping: {value: 0.02, unit: N*m*s/rad}
  - id: follower_contact
    type: spring_damper
    between: [cam_contact, x]
    stiffness: {value: 2.0e5, unit: N/m}
    damping_q: {value: 20, unit: us}
  - id: return_spring
    type: spring_damper
    between: [ground, x]
    stiffness: {value: 4000, unit: N/m}
    preload: {value: -20, unit: N}
  - id: load_torque
    type: external_force
    on: theta
    law: {law: constant, value: {value: -0.05, unit: N*m}}
