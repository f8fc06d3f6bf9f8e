model: dalpiaz1992_3dof
description: >
  Reduced 3-dof model of the cam mechanism of Dalpiaz & Maggiore 1992 (Fig. 4(b), Eq. (3)):
  x0 prescribed by the cam, x1 lower lever extremity + rollers, x2 upper lever extremity,
  y2 = Y(x2) with T = dy2/dx2, y3 translating member. Unreduced values from Table 1
  (params/dalpiaz1992_table1.yaml), reconstructed ones from
  params/dalpiaz1992_model_adjustments.yaml (loaded second: its T, k3 replace Table 1's),
  reduced with Eq. (2) by machdyn.models.reduction.reduce_dalpiaz1992.
notes: >
  The cam law, T(x2), k3(x2) and the rod angle (N = |F_rod| tan psi) are the
  reconstruction of docs/reconstruction-dalpiaz1992.md. The Hertz line-contact law of the
  cam-roller contact (Palmgren) and the minimum film thickness of the squeeze film are
  the model core's choices (marked 'model core' below): the paper gives neither.
values: [../dalpiaz1992_table1.yaml, ../dalpiaz1992_model_adjustments.yaml]
derive: machdyn.models.reduction:reduce_dalpiaz1992
dofs:
  - id: x1
    description: "lower lever extremity and rollers, reduced m1 = m1'/i^2 (Eq. (2))"
    mass: {ref: m1}
  - id: x2
    description: "upper lever extremity, m2"
    mass: {ref: m2}
  - id: y3
    description: "translating output member, m3"
    mass: {ref: m3}
inputs:
  - id: x0
    description: "cam-imposed displacement reduced to the upper arc (x0 = z0 i), 500 rpm"
    motion:
      law: function
      function: "machdyn.kinematics:dalpiaz1992_cam_input"
      args: {speed_rpm: 500.0, deviation_rms_um: 0.0}
couplings:
  - id: y2
    master: x2
    description: "x2 reduced to the translating member axis, y2 = integral of T dx2, y2(0) = 0"
    ratio: {ref: T_of_x2, over: x2}
elements:
  - id: cam_roller
    type: gap_contact
    description: >
      cam rib - roller backlash g1 = g1' i, rib stiffness k1 = k1'/i^2 in series with the
      roller line contact, c1 = q k (tangent k), squeeze film of Eq. (1) while open
    between: [x0, x1]
    clearance_total: {ref: g1_normal}
    stiffness: {ref: k1}
    damping_q: {ref: q}
    hertz:
      # model core: Palmgren steel line contact d' = 3.84e-5 Q^0.9 / l^0.8 (mm, N, mm) with
      # l = b' = 13.2 mm: d' = 2.443 um at Q = 1 kN (machdyn.elements.palmgren_line_deflection)
      law: power
      exponent: 1.11111111111
      force: {value: 1000, unit: N}
      deflection: {value: 2.443, unit: um}
      reduction_ratio: {ref: i}          # physical (F', d') -> reduced F = F'/i, d = d' i
    squeeze_film:
      viscosity: {ref: eta_p}
      length: {ref: b_p}
      diameter: {ref: d_p}
      min_film_thickness: {value: 1, unit: um}   # model core: floor h_min' (surface roughness scale)
      reduction_ratio: {ref: i}                  # Eq. (2): h' = h / i, c1 = c1'/i^2
  - id: lever
    type: spring_damper
    description: "condensed lever spring k2 (Eq. (2): 1/k2 = i^2/k2' + (1+i)^2/k2'' + 1/k2'''), c2 = q k2"
    between: [x1, x2]
    stiffness: {ref: k2}
    damping_q: {ref: q}
  - id: rod
    type: gap_contact
    description: "connecting-rod bearings backlash g2, position-dependent k3(x2), c3 = q k3"
    between: [y2, y3]
    clearance_total: {ref: g2}
    stiffness: {ref: k3_of_x2, over: x2}
    damping_q: {ref: q}
  - id: guide_friction
    type: coulomb_friction
    description: "prismatic pair + lip seals, Ff = -sign(y3') (mu N + Fls), N = |F_rod| tan(psi(x2))"
    between: [ground, y3]
    mu: {ref: mu}
    seal_force: {ref: Fls}
    normal_from: rod
    normal_ratio: {ref: tan_rod_angle_of_x2, over: x2}
