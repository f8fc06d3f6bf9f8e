# The TRUTH of the virtual test bench of Rivola, Carlini & Dalpiaz (c. 2002): what a real
# valve head has and the 12-dof model lacks (docs/reconstruction-rivola2002.md, Sect. 10).
# The paper's finding it stands for (Sect. 5, Fig. 8): the measured valve-head impact has
# HIGHER frequency content than the simulated one. Every value is a machdyn choice (the
# paper has no truth); data made with it are SYNTHETIC. Built by
# machdyn.studies.rivola2002.rivola2002_truth_model from the 12-dof model + these values.
table: rivola2002_truth
paper: rivola2002
title: "Virtual-bench truth: Hertzian head/seat ring contact with seat-insert compliance, distributed valve stem"
citation: "A. Rivola, A. Carlini, G. Dalpiaz, Modelling the elastodynamic behaviour of a desmodromic valve train, c. 2002, Sect. 5 (the head impact's frequency content)"
values:
  seat_hertz_force:
    value: 40.0
    unit: N
    description: "static seating force at which the Hertzian seat law is fixed (the k6'' pre-load)"
    source: >-
      reconstructed - machdyn choice: the seat is fixed where the valve rests, under the
      k6'' pre-load F6pp (params/rivola2002_model.yaml)
  seat_tangent_stiffness_static:
    value: 83.5
    unit: MN/m
    description: "tangent stiffness of the Hertzian head/seat contact at the static seating force"
    source: >-
      reconstructed - the unadjusted FEM head stiffness: Table 1's k5' = 66.8 MN/m is the
      FEM value set to the head factor 80 % (Sect. 3.2), so the FEM gave 66.8 / 0.8 = 83.5;
      the truth has the FEM value at rest and the Hertz stiffening of a conical ring contact
      (F = K h^1.5, tangent 1.5 F / h: x2.9 at 1 kN, x4.2 at 3 kN) on top
  seat_insert_stiffness:
    value: 500.0
    unit: MN/m
    description: "compliance of the pressed-in seat insert and the aluminium around it, in series with the ring contact"
    source: >-
      reconstructed - a bronze/steel seat ring (~40 mm, 6 x 8 mm section) pressed in
      aluminium: radial-axial support stiffness of several hundred MN/m; it bounds the
      Hertz stiffening (series tangent at 3 kN: 1/(1/350 + 1/500) = 206 MN/m, seated head
      mode ~17 kHz, inside the 25 kHz band)
  stem_segments:
    value: 4
    unit: "1"
    description: "number of springs the truth's valve stem is split into (3 interior stem masses)"
    source: >-
      reconstructed - machdyn choice: a uniform rod discretised in 4 elements reproduces its
      first axial modes (fixed-free 1:3:5) within a few per cent up to the third; the model's
      single k5 has only the first
  stem_mass:
    value: 11.0
    unit: gram
    description: "mass of the titanium stem moved from the lumped end masses m1, m5 onto the interior nodes"
    source: >-
      reconstructed - a titanium stem of 5.5 mm and 103 mm (the k5 note of Table 1): 2.45 cm^3
      x 4.5 g/cm^3 = 11 g; half is taken from m1 and half from m5, so the total valve mass
      and the static stem stiffness are those of the model (the slow dynamics agree)
