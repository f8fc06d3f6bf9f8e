model: demo_belt_cam_impact_2dof
description: >
  Demonstration (no paper): a motor at constant speed drives a cam pulley through a belt
  (two pre-loaded spans that may go slack); the cam lifts a follower that rests on it through
  a one-sided impact contact (ADAMS IMPACT law, it may lift off), held down by a hardening
  cubic return spring and stopped by a Hertz-type seat (exponent 1.5) below its rest
  position. Covers the belt, impact and nonlinear_spring element types with a periodic cam
  coupling (tests/test_specialise.py, tests/test_new_elements.py).
dofs:
  - id: cam
    kind: rotational
    inertia: {value: 4.0e-4, unit: kg*m^2}
    velocity: {value: 30, unit: rad/s}
  - id: x
    kind: translational
    mass: {value: 0.1, unit: kg}
inputs:
  - id: motor
    kind: rotational
    motion: {law: constant_speed, speed: {value: 60, unit: rad/s}}
couplings:
  - id: lift
    kind: translational
    terms:
      - master: cam
        ratio:
          over: cam
          periodic: true
          table:
            x: {values: [0, 45, 90, 135, 180, 225, 270, 315, 360], unit: deg}
            y: {values: [0, 2.8284271, 4.0, 2.8284271, 0, -2.8284271, -4.0, -2.8284271, 0], unit: mm/rad}
elements:
  - id: belt
    type: belt
    between: [motor, cam]
    radius_a: {value: 30, unit: mm}
    radius_b: {value: 60, unit: mm}
    span_stiffness: {value: 2.0e5, unit: N/m}
    preload: {value: 150, unit: N}
    damping_q: {value: 50, unit: us}
  - id: cam_follower
    type: impact
    between: [lift, x]
    side: negative              # closes when x - lift < 0 (the follower presses into the cam)
    stiffness: {value: 5.0e6, unit: N/m}
    damping: {value: 60, unit: N*s/m}
    penetration_depth: {value: 5, unit: um}
  - id: return_spring
    type: nonlinear_spring
    between: [ground, x]
    coefficients: {values: [3, 0, 2.0e-3], force_unit: N, length_unit: mm}
    offset: {value: -10, unit: mm}
    damping: {value: 2, unit: N*s/m}
    stability_deflection: {value: 20, unit: mm}
  - id: seat
    type: impact
    between: [ground, x]
    side: negative
    clearance: {value: 0.5, unit: mm}
    stiffness: {value: 1.0e4, unit: N/mm}
    exponent: 1.5
    damping_q: {value: 10, unit: us}
    stability_force: {value: 500, unit: N}
