model: demo_implicit_damping_3dof
description: >
  machdyn demo (synthetic): three masses whose viscous dampers are taken implicitly in the
  FD step (implicit_damping: true, central velocity): a damper to ground, a damper between
  two dofs and a damper to a moving base (an input), next to an explicit damper. The
  implicit dampers are heavy (c dt / m ~ 3-4 at the stiffness-limited step), so the explicit
  damping rule would need a step ~20x smaller. Checked against the solve_ivp reference and
  the generic kernel (tests/test_implicit_damping.py, tests/test_specialise.py).
dofs:
  - {id: x1, kind: translational, mass: {value: 1.0, unit: kg}}
  - {id: x2, kind: translational, mass: {value: 0.5, unit: kg}}
  - {id: x3, kind: translational, mass: {value: 2.0, unit: kg}}
inputs:
  - id: x0
    motion:
      law: harmonic
      amplitude: {value: 1.0, unit: mm}
      frequency: {value: 5.0, unit: Hz}
elements:
  - {id: ground_spring, type: spring_damper, between: [ground, x1],
     stiffness: {value: 4.0e4, unit: N/m}, damping: {value: 2000, unit: N*s/m},
     implicit_damping: true}
  - {id: coupler, type: spring_damper, between: [x1, x2],
     stiffness: {value: 2.0e4, unit: N/m}, damping: {value: 1500, unit: N*s/m},
     implicit_damping: true}
  - {id: base_damper, type: spring_damper, between: [x0, x2],
     stiffness: {value: 1.0e4, unit: N/m}, damping: {value: 800, unit: N*s/m},
     implicit_damping: true}
  - {id: explicit_link, type: spring_damper, between: [x2, x3],
     stiffness: {value: 3.0e4, unit: N/m}, damping: {value: 2.0, unit: N*s/m}}
