model: emps_mass_viscous
description: >
  EMPS benchmark drive (Janot, Gautier & Brunot 2019; data/real/emps/README.md), the
  inverse-dynamics view: the measured load position prescribes the input `load`; the
  model predicts the motor force (the input's reaction force) as mass x acceleration plus
  viscous friction, tau = M qdd + Fv qd. The carriage mass sits on the ball screw, a stiff
  link (local mode ~100-140 Hz, far above the 20 Hz band of the diagnosis, so it acts
  rigid and is not refitted). Deliberately without Coulomb friction: the diagnosis must
  find it. The values are initial guesses (the diagnosis refits M and Fv), not the
  benchmark's identified parameters.
dofs:
  - id: carriage
    kind: translational
    mass:
      value: 50.0
      unit: kg
      source: >
        initial guess: order of magnitude of a ball-screw carriage with its load (tens of kg);
        refitted by the diagnosis (the benchmark's M is not used)
inputs:
  - id: load
    kind: translational
    motion:
      law: constant
      value: {value: 0, unit: m, source: "placeholder: the recording's drive channel position_m replaces it"}
elements:
  - id: screw
    type: spring_damper
    between: [load, carriage]
    description: ball screw + nut, a stiff link between the measured position and the carriage
    stiffness:
      value: 40.0
      unit: MN/m
      source: >
        modelling choice: a link stiff enough to act rigid in the band (sqrt(k/M)/2pi =
        142 Hz at 50 kg, 103 Hz at 95 kg, > 2 x the 20 Hz band), soft enough for a 0.1 ms step
    damping:
      value: 60000.0
      unit: N*s/m
      source: "modelling choice: damping ratio 0.5-0.7 of the link mode (no ringing in the band)"
  - id: viscous
    type: spring_damper
    between: [ground, carriage]
    description: viscous friction of the guide and screw, Fv qd
    stiffness: {value: 0, unit: N/m, source: "no spring to ground (a free translating load)"}
    damping:
      value: 100.0
      unit: N*s/m
      source: >
        initial guess: order of magnitude of viscous friction of a ball-screw axis
        (10^2 N s/m); refitted by the diagnosis (the benchmark's Fv is not used)
