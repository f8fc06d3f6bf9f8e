model: brfd_spring_viscous
description: >
  Banded rotary friction damper (BRFD) test (ARTS Lab; data/real/arts-friction-backlash/
  README.md), the inverse-dynamics view: the measured actuator stroke prescribes the input
  `damper`; the model predicts the damper force (the input's reaction force), a linear
  spring + viscous element on the stroke, F = k x + c v. The stroke also carries the
  band/drum (dof `band`, free: no friction yet) through the linkage (clevis, lever and
  band compliance, a spring-damper). Deliberately without friction and without
  clearance: the diagnosis must find them. Values are initial guesses (the diagnosis refits them), not
  fitted to the data.
dofs:
  - id: band
    kind: translational
    mass:
      value: 10.0
      unit: kg
      source: >
        initial guess: drum + band + lever inertia reduced to the stroke, order of 10 kg
        (Downey et al. 2016 describe a drum of a few kg on a lever arm); refitted
inputs:
  - id: damper
    kind: translational
    motion:
      law: constant
      value: {value: 0, unit: m, source: "placeholder: the recording's drive channel displacement_m replaces it"}
elements:
  - id: linkage
    type: spring_damper
    between: [damper, band]
    description: clevis, lever and band compliance between the actuator and the drum
    stiffness:
      value: 2.0
      unit: MN/m
      source: >
        initial guess: a steel linkage + band of a few MN/m (local mode sqrt(k/m)/2pi = 71 Hz
        at 10 kg, inside the 100 Hz band, so it is refitted)
    damping:
      value: 900.0
      unit: N*s/m
      source: "initial guess: damping ratio 0.1 of the linkage mode (lightly damped steel)"
  - id: spring
    type: spring_damper
    between: [ground, damper]
    description: the damper as a linear spring + viscous element to ground
    stiffness:
      value: 0.5
      unit: MN/m
      source: >
        initial guess: peak force over peak stroke of the 1-in tests (about 13 kN over
        25 mm); refitted
    damping:
      value: 80000.0
      unit: N*s/m
      source: >
        initial guess: peak force over peak velocity of the 1-in, 1-Hz test (about 13 kN
        over 0.16 m/s); refitted
