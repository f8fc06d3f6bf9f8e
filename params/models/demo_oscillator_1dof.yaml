model: demo_oscillator_1dof
description: >
  machdyn demo (synthetic): one mass on a spring-damper whose base follows a harmonic
  motion. Its exact solution (transient + steady state) is the reference of the
  convergence-order test.
dofs:
  - id: x1
    kind: translational
    mass: {value: 1.0, unit: kg}
inputs:
  - id: x0
    motion:
      law: harmonic
      amplitude: {value: 1.0, unit: mm}
      frequency: {value: 7.3, unit: Hz}
elements:
  - id: base_spring
    type: spring_damper
    between: [x0, x1]
    stiffness: {value: 1.0e4, unit: N/m}
    damping: {value: 5.0, unit: N*s/m}
