# Null recordings of the diagnosis (issue 13 section 5), paper 1's mechanism. REGISTERED BEFORE ANY NULL WAS RUN.
#
# This file fixes the nulls' perturbations, seeds, recording chain, alpha and the decision
# rule BEFORE the first null of it was diagnosed (committed on its own; `git log --
# params/suites/diagnose_nulls_paper1.yaml` is the record). Changing a perturbation, a
# seed, the chain or the rule after the first result is a new version (bump `version`),
# never an edit. Nothing under lib/machdyn/diagnose/ is changed for this suite: the
# diagnoser is measured as it is.
#
# How one null recording is made (lib/machdyn/studies/dalpiaz1992/_null_suite.py):
#   1. truth = paper 1's 3-dof model (params/models/dalpiaz1992_3dof.yaml) with EVERY
#      parameter of `perturbations` drawn independently from its `distribution` within its
#      stated uncertainty `u` (uniform: value * (1 + u * U(-1, 1)), or + u * U(-1, 1) for an
#      absolute `u`), through the public Model API (Model.with_params / with_input);
#   2. integrated with the COMPILED FD kernel (machdyn.models.simulate, default method)
#      for settle_cycles + cycles whole cycles at acquisition.rate_hz * 2 (the nulls need
#      no independent integrator: the question is whether the diagnoser calls a model
#      that is right within its uncertainty wrong; the out-of-sample suite's reference-
#      path truths cost ~10-15 s per cycle and 300 of them are not affordable);
#   3. channel y3 acceleration, the last `cycles` cycles, through the acquisition chain of
#      machdyn.bench (AcquisitionChain: elliptic anti-alias low-pass at antialias_hz,
#      decimation), plus coloured noise (PSD ~ 1/f^alpha, RMS = noise.rms_relative_to_cycle_rms
#      x the channel's RMS) and `noise.interference_tones` non-synchronous tones, then the
#      ADC (adc_bits over +- adc_range) -- the out-of-sample suite's chain and null noise
#      level (params/suites/diagnose_oos_paper1.yaml, noise_defaults);
#   4. seeds: null k (k = 0 .. count-1) draws everything (perturbation, then tone
#      frequencies and phases, then noise) from numpy.random.default_rng([seed_start, k]);
#   5. diagnosed with the BASE model (paper 1's model, unperturbed), detection stage only:
#      machdyn.diagnose.diagnose(model, recording, max_steps=0, seed=diagnose_seed,
#      false_alarm_rate=alpha), default everything else.
#
# Decision rule (fixed here): a null is a FALSE ALARM iff its verdict is anything other
# than `no_significant_mismatch`. Reported: false-alarm count k of N, rate k/N, two-sided
# 95 % Clopper-Pearson interval, and the rate split by the perturbation that was largest
# relative to its own uncertainty (|draw| / u).
#
# Section 5b `base_off` cases: the base model with ONE parameter off (no other
# perturbation), the same chain and noise, the FULL diagnosis (full vocabulary, default
# settings, jobs 1, seed diagnose_seed). Outcome:
#   - `correct`      verdict no_significant_mismatch, or missing_physics whose first effect
#                    is in `accept` at `place`;
#   - `ambiguous_ok` verdict ambiguous listing an accepted name at `place` among <= 3 (not
#                    counted correct);
#   - `unexplained`  verdict unexplained_mismatch (nothing invented, nothing answered);
#   - `wrong`        anything else (an invented effect, or the right name elsewhere).
version: 1
registered: "2026-12-17, before any null of this suite was run"
model: params/models/dalpiaz1992_3dof.yaml
channel: y3.acceleration
cycles: 40                  # recorded cycles: the out-of-sample suite's
settle_cycles: 30           # the out-of-sample suite's
acquisition: {rate_hz: 20000, antialias_hz: 5000, adc_bits: 16, adc_range_m_s2: 2000}   # the out-of-sample suite's
truth_integration: {kernel: fd_compiled, output_rate_factor: 2}
noise:
  alpha: 1.0                          # PSD ~ 1/f (the out-of-sample suite's)
  rms_relative_to_cycle_rms: 0.01     # the out-of-sample suite's null noise level
  interference_tones: 1               # tones per null
  tone_ratio_to_cycle_rms: 0.05       # amplitude (the out-of-sample suite's dev_null_b)
  tone_hz: [100.0, 1000.0]            # frequency drawn uniformly in this band ...
  tone_min_distance_to_harmonic: 0.25 # ... redrawn while within 0.25 x f_cycle of a cycle harmonic (non-synchronous)
diagnose_seed: 0
alpha: 0.01                           # machdyn.diagnose.diagnose's default false_alarm_rate
nulls:
  count: 300
  seed_start: 1700000
  rule: "false alarm iff verdict != no_significant_mismatch (detection stage, max_steps 0)"
  interval: clopper_pearson_95
# Stated uncertainty per parameter. Table 1 of the paper (params/dalpiaz1992_table1.yaml) and
# the model adjustments (params/dalpiaz1992_model_adjustments.yaml) state NO tolerance for any
# value, so every `u` below is reconstructed; the reason is in its `source`. Each target is
# set through the public Model API: `element.param` scales Model.element(...).params[param]
# (a position table: all its y values), `element.group.key` one key of a parameter group
# (hertz, squeeze_film), `dof.mass` a dof's mass, `cam.amplitude` / `cam.phase_deg` the
# cam input law (x(t) = s x_b(t + dt), as the out-of-sample suite's _ScaledShiftedLaw).
perturbations:
  - {id: cam_amplitude, target: cam.amplitude, u: 0.02, relative: true, distribution: uniform,
     source: "reconstructed - the cam law is itself reconstructed (docs/reconstruction-dalpiaz1992.md section 4); 2 % is the out-of-sample suite's registered base perturbation of it"}
  - {id: cam_phase, target: cam.phase_deg, u: 0.5, relative: false, distribution: uniform,
     source: "reconstructed - tach-to-cam keying uncertainty; 0.5 deg of cam angle as in the out-of-sample suite (the diagnoser estimates the offset anyway)"}
  - {id: m1, target: x1.mass, u: 0.02, relative: true, distribution: uniform,
     source: "reconstructed - Table 1 prints 0.501 kg (print resolution 0.1 %); the rollers-plus-lower-lever lumping is a modelling estimate, 2 % as the out-of-sample suite's masses"}
  - {id: m2, target: x2.mass, u: 0.02, relative: true, distribution: uniform,
     source: "reconstructed - Table 1 prints 0.215 kg (resolution 0.2 %); the share of the rod lumped into m2 is an estimate, 2 %"}
  - {id: m3, target: y3.mass, u: 0.02, relative: true, distribution: uniform,
     source: "reconstructed - Table 1 prints 2.165 kg (resolution 0.02 %); the other share of the rod, 2 %"}
  - {id: k1, target: cam_roller.stiffness, u: 0.03, relative: true, distribution: uniform,
     source: "reconstructed - Table 1 prints k1' = 50 MN/m (two digits: 1 %); a computed rib stiffness, 3 % as the out-of-sample suite's stiffnesses"}
  - {id: k2, target: lever.stiffness, u: 0.03, relative: true, distribution: uniform,
     source: "reconstructed - k2 condensed from k2', k2'', k2''' of Table 1 (k2''' = 3.2 MN/m dominates, two digits: 1.6 %); 3 %"}
  - {id: k3, target: rod.stiffness, u: 0.03, relative: true, distribution: uniform,
     source: "reconstructed - the k3(x2) table is itself reconstructed (params/dalpiaz1992_model_adjustments.yaml, soft end moved 23 %); the whole table scaled by 3 %"}
  - {id: q_cam_roller, target: cam_roller.damping_q, u: 0.05, relative: true, distribution: uniform,
     source: "reconstructed - q = 5.8e-5 s has a lost exponent (Table 1 source note); its digits give 1 %, proportional damping per element is a model choice: 5 % as the out-of-sample suite's damping_q"}
  - {id: q_lever, target: lever.damping_q, u: 0.05, relative: true, distribution: uniform,
     source: "reconstructed - as q_cam_roller"}
  - {id: q_rod, target: rod.damping_q, u: 0.05, relative: true, distribution: uniform,
     source: "reconstructed - as q_cam_roller"}
  - {id: g1, target: cam_roller.clearance_total, u: 0.05, relative: true, distribution: uniform,
     source: "reconstructed - Table 1 prints g1' = 30 um (print resolution 1.7 %); a running clearance moves with temperature and wear, 5 % (1.5 um)"}
  - {id: g2, target: rod.clearance_total, u: 0.05, relative: true, distribution: uniform,
     source: "reconstructed - Table 1 prints g2 = 60 um (resolution 0.8 %); 5 % as g1"}
  - {id: mu, target: guide_friction.mu, u: 0.25, relative: true, distribution: uniform,
     source: "reconstructed - Table 1 prints mu = 0.2, one significant digit: half a unit of it is 0.05 = 25 %"}
  - {id: Fls, target: guide_friction.seal_force, u: 0.05, relative: true, distribution: uniform,
     source: "reconstructed - Table 1 prints F_ls = 10 N, two digits: half a unit is 5 %"}
  - {id: hertz, target: cam_roller.hertz.coefficient, u: 0.10, relative: true, distribution: uniform,
     source: "reconstructed - the Palmgren line-contact law is the model core's choice (not the paper's); empirical contact laws of rollers scatter by about 10 % in force at a given deflection"}
  - {id: eta, target: cam_roller.squeeze_film.viscosity, u: 0.10, relative: true, distribution: uniform,
     source: "reconstructed - Table 1's 30 mPa s read as a light oil at running temperature; +-3 C of oil temperature is about +-10 % of its viscosity"}
# Section 5b: one base parameter off by 5-10 %, nothing else perturbed.
base_off:
  - {id: off_k1_m8, seed: 1710001, target: cam_roller.stiffness, factor: 0.92, accept: [stiffness_change], place: {element: cam_roller}}
  - {id: off_k2_p7, seed: 1710002, target: lever.stiffness, factor: 1.07, accept: [stiffness_change], place: {element: lever}}
  - {id: off_k2_m5, seed: 1710003, target: lever.stiffness, factor: 0.95, accept: [stiffness_change], place: {element: lever}}
  - {id: off_k3_m10, seed: 1710004, target: rod.stiffness, factor: 0.90, accept: [stiffness_change], place: {element: rod}}
  - {id: off_q1_p10, seed: 1710005, target: cam_roller.damping_q, factor: 1.10, accept: [damping_change], place: {element: cam_roller}}
  - {id: off_q2_m10, seed: 1710006, target: lever.damping_q, factor: 0.90, accept: [damping_change], place: {element: lever}}
  - {id: off_q3_p8, seed: 1710007, target: rod.damping_q, factor: 1.08, accept: [damping_change], place: {element: rod}}
