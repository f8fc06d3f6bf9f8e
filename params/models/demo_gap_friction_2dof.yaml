model: demo_gap_friction_2dof
description: >
  machdyn demo (synthetic): a cam-like harmonic input drives mass x1 through a backlash
  contact (total clearance 50 um, Hertz point law in series with the rib, squeeze film
  while open); x1 drives the slider x2 through a spring whose stiffness depends on x1,
  via a position-dependent coupling y2 = Y(x1); Coulomb friction (mu N + Fls) with
  stick acts on x2. Every non-linearity of paper 1's model in two dofs.
dofs:
  - {id: x1, kind: translational, mass: {value: 0.4, unit: kg}}
  - {id: x2, kind: translational, mass: {value: 1.5, unit: kg}}
inputs:
  - id: x0
    motion:
      law: harmonic
      amplitude: {value: 5.0, unit: mm}
      frequency: {value: 8.0, unit: Hz}
couplings:
  - id: y2
    master: x1
    ratio:
      over: x1
      table:
        x: {values: [-6.0, 0.0, 6.0], unit: mm}
        y: {values: [1.2, 1.0, 0.8], unit: "1"}
elements:
  - id: cam_contact
    type: gap_contact
    between: [x0, x1]
    clearance_total: {value: 50, unit: um}
    stiffness: {value: 40, unit: MN/m}
    hertz: {law: point, force: {value: 500, unit: N}, deflection: {value: 5, unit: um}}
    damping_q: {value: 10, unit: us}
    squeeze_film:
      viscosity: {value: 0.05, unit: Pa*s}
      length: {value: 10, unit: mm}
      diameter: {value: 30, unit: mm}
      min_film_thickness: {value: 2, unit: um}
  - id: rod
    type: spring_damper
    between: [y2, x2]
    stiffness:
      over: x1
      table:
        x: {values: [-6.0, 6.0], unit: mm}
        y: {values: [4.0, 6.0], unit: MN/m}
    damping_q: {value: 10, unit: us}
  - id: slide_friction
    type: coulomb_friction
    between: [ground, x2]
    mu: 0.2
    normal_force: {value: 20, unit: N}
    seal_force: {value: 5, unit: N}
