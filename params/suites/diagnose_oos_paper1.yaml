# Out-of-sample suite of the diagnosis (issue 13), paper 1's mechanism. REGISTERED BEFORE TUNING.
#
# This file fixes the cases, their seeds, their split and the scoring rule BEFORE any change
# to the diagnoser made for issue 13 (committed on its own; `git log -- params/suites/` is the
# record). The `test` part is scored once per diagnoser change and reported as
# `out_of_sample` whatever the score is; the `dev` part may be looked at while developing.
# Changing a `test` case, seed or the scoring rule after its first score is a new suite
# version (bump `version`, keep the old scores in the report history) — never an edit.
#
# How a recording is made (the generator must be written independently of
# lib/machdyn/diagnose/hypotheses/: effects as Model edits or the generator's own force
# code, never a hypothesis class):
#   1. truth model = paper 1's 3-dof model (params/models/dalpiaz1992_3dof.yaml) with the
#      `base_perturbation` of the case (a model is never exact) and the case's `effects`;
#   2. integrated with the REFERENCE path (solve_ivp, method: LSODA, rtol 1e-9) at output
#      rate `acquisition.rate_hz`, after `settle_cycles` whole cycles;
#   3. channel y3 acceleration through the acquisition chain of machdyn.bench (anti-alias
#      low-pass, ADC of `adc_bits` over `adc_range`), plus coloured noise (PSD ~ 1/f^alpha,
#      scaled to `noise.snr_per_cycle` against the effect's RMS = truth minus truth-without-
#      effect, per sample) and the non-synchronous interference tones (amplitude ratio to
#      the effect RMS, frequency not a multiple of the cycle frequency);
#   4. the diagnosis is run with the BASE model (paper 1's model, unperturbed; for cases
#      with `base_without` that element removed) and the full vocabulary.
#
# Scoring (fixed here): a case is
#   - `correct`   if the verdict is missing_physics and the first effect named is in
#                 `accept` (for an `ambiguous` verdict: if every listed name is in `accept`
#                 or `accept_ambiguous_with`), at the `place` if one is given;
#   - `ambiguous_ok` counted separately if the verdict is ambiguous and lists an accepted
#                 name among at most 3;
#   - `missed`    if no_significant_mismatch on an effect case;
#   - `wrong`     otherwise (a different name, or an invented effect on a null).
#   Null cases (family no_effect / null_param_off) are correct iff the verdict is no_significant_mismatch, or a name in `accept`.
#   Refit gain: reported per case (held-out NRMSE base vs refit); within-family cases must
#   reach >= 50 % lower held-out NRMSE (issue 13 item 3) — a miss is reported with its residual.
version: 1
registered: "2026-12-16, before any issue-13 change to lib/machdyn/diagnose/"
model: params/models/dalpiaz1992_3dof.yaml
channel: y3.acceleration
cycles: 40                  # recorded cycles (issue 13: a 40-cycle recording)
settle_cycles: 30
acquisition: {rate_hz: 20000, antialias_hz: 5000, adc_bits: 16, adc_range_m_s2: 2000}
noise_defaults: {alpha: 1.0, snr_per_cycle: 0.7, null_noise_rms_relative_to_cycle_rms: 0.01}
# no_effect / null_param_off cases have no effect RMS to scale to: their noise RMS is 1 % of
# the channel's cycle RMS (the order of the effect cases' noise: a 1-5 % effect at SNR 0.7)
truth_integration:
  settle: fd_kernel           # the settle_cycles before the record: the compiled FD kernel
  recorded: reference         # the recorded cycles: solve_ivp (LSODA, rtol 1e-9) from the settled state
  reference_cycles: 3         # simulated by the reference path, then repeated to `cycles`: the
                              # settled truth is cycle-periodic (period 3 kept: the friction-free
                              # model's period-3 motion); noise and interference are drawn per sample
  null_truth_pool: 10         # the 300 nulls use 10 perturbed truths (seeds seed_start..+9), each
                              # recording its own noise seed (seed_start + k)
base_perturbation_defaults:   # relative, applied to the truth only, seeded per case
  cam_law_amplitude: 0.02     # cam law x0 scaled by 1 +- 2 %
  cam_law_phase_deg: 0.5      # and shifted by up to 0.5 deg of cam angle
  masses: 0.02                # each dof mass scaled by 1 + U(-2 %, 2 %)
  stiffness: 0.03             # every element stiffness by 1 + U(-3 %, 3 %)
  damping_q: 0.05
cases:
  # ---------------------------------------------------------------- dev part
  - {id: dev_backlash_g1, split: dev, seed: 1101, effects: [{kind: clearance_scale, element: cam_roller, factor: 1.9}],
     accept: [backlash], accept_ambiguous_with: [coulomb_friction, hertz_contact], place: {element: cam_roller}, family: within}
  - {id: dev_friction_seal, split: dev, seed: 1102, base_without: guide_friction, effects: [],
     accept: [coulomb_friction], accept_ambiguous_with: [backlash, hertz_contact], place: {dofs: [y3]}, family: within}
  - {id: dev_mode_410hz, split: dev, seed: 1103, effects: [{kind: added_mode, on: y3, frequency_hz: 410.0, mass_ratio: 0.10, damping_ratio: 0.02}],
     accept: [unmodelled_mode], accept_ambiguous_with: [position_dependent_stiffness, stiffness_change], place: {frequency_hz: [380, 440]}, family: within}
  - {id: dev_k3_slope, split: dev, seed: 1104, effects: [{kind: stiffness_table_tilt, element: rod, over: x2, relative_change_over_stroke: 0.45}],
     accept: [position_dependent_stiffness], accept_ambiguous_with: [unmodelled_mode, stiffness_change], place: {element: rod}, family: within}
  - {id: dev_speed_1x, split: dev, seed: 1105, effects: [{kind: speed_ripple, order: 1, amplitude: 0.012, phase_deg: 40}],
     accept: [speed_fluctuation], accept_ambiguous_with: [profile_error], place: {dofs: [x0]}, family: within}
  - {id: dev_lever_softer, split: dev, seed: 1106, effects: [{kind: stiffness_scale, element: lever, factor: 0.8}],
     accept: [stiffness_change], accept_ambiguous_with: [unmodelled_mode, position_dependent_stiffness], place: {element: lever}, family: within}
  - {id: dev_cubic_lever, split: dev, seed: 1107, effects: [{kind: cubic_spring, element: lever, k3_over_k1_at_1mm: 0.6}],
     accept: [nonlinear_stiffness], accept_ambiguous_with: [stiffness_change, position_dependent_stiffness], place: {element: lever}, family: outside}
  - {id: dev_stribeck_guide, split: dev, seed: 1108, base_without: guide_friction, effects: [{kind: stribeck_friction, on: y3, static_over_kinetic: 1.6, stribeck_velocity_m_s: 0.02}],
     accept: [coulomb_friction], accept_ambiguous_with: [backlash, hertz_contact], place: {dofs: [y3]}, family: outside}
  - {id: dev_two_effects, split: dev, seed: 1109, effects: [{kind: clearance_scale, element: cam_roller, factor: 1.7}, {kind: damping_scale, element: lever, factor: 3.0}],
     accept: [backlash, damping_change], accept_ambiguous_with: [coulomb_friction, hertz_contact], family: two_effects}
  - {id: dev_null_a, split: dev, seed: 1110, effects: [], accept: [], family: no_effect}
  - {id: dev_null_b, split: dev, seed: 1111, effects: [], accept: [], family: no_effect, interference: [{hz: 173.7, ratio_to_cycle_rms: 0.05}]}
  - {id: dev_null_lever_off, split: dev, seed: 1112, effects: [{kind: stiffness_scale, element: lever, factor: 0.93}], accept: [stiffness_change], family: null_param_off}
  # ---------------------------------------------------------------- test part (scored once per change)
  - {id: test_backlash_g2, split: test, seed: 2201, effects: [{kind: clearance_scale, element: rod, factor: 2.2}],
     accept: [backlash], accept_ambiguous_with: [coulomb_friction, hertz_contact], place: {element: rod}, family: within}
  - {id: test_hertz_softer, split: test, seed: 2202, effects: [{kind: hertz_coefficient_scale, element: cam_roller, factor: 0.35}],
     accept: [hertz_contact], accept_ambiguous_with: [backlash, coulomb_friction], place: {element: cam_roller}, family: within}
  - {id: test_friction_heavier, split: test, seed: 2203, effects: [{kind: seal_force_scale, element: guide_friction, factor: 2.5}],
     accept: [coulomb_friction], accept_ambiguous_with: [backlash, hertz_contact], place: {dofs: [y3]}, family: within}
  - {id: test_mode_620hz, split: test, seed: 2204, effects: [{kind: added_mode, on: x2, frequency_hz: 620.0, mass_ratio: 0.08, damping_ratio: 0.015}],
     accept: [unmodelled_mode], accept_ambiguous_with: [position_dependent_stiffness, stiffness_change], place: {frequency_hz: [580, 660]}, family: within,
     interference: [{hz: 231.3, ratio_to_effect_rms: 3.0}]}
  - {id: test_k3_constant, split: test, seed: 2205, base_constant_table: {element: rod}, effects: [],
     accept: [position_dependent_stiffness], accept_ambiguous_with: [unmodelled_mode, stiffness_change], place: {element: rod}, family: within}
  - {id: test_profile_order23, split: test, seed: 2206, effects: [{kind: profile_waviness, order: 23, amplitude_m: 1.5e-6, phase_deg: 70}],
     accept: [profile_error], accept_ambiguous_with: [speed_fluctuation], place: {dofs: [x0]}, family: within}
  - {id: test_speed_3x, split: test, seed: 2207, effects: [{kind: speed_ripple, order: 3, amplitude: 0.006, phase_deg: 110}],
     accept: [speed_fluctuation], accept_ambiguous_with: [profile_error], place: {dofs: [x0]}, family: outside}
  - {id: test_cubic_lever, split: test, seed: 2208, effects: [{kind: cubic_spring, element: lever, k3_over_k1_at_1mm: 0.9}],
     accept: [nonlinear_stiffness], accept_ambiguous_with: [stiffness_change, position_dependent_stiffness], place: {element: lever}, family: outside}
  - {id: test_stribeck_heavier, split: test, seed: 2209, effects: [{kind: stribeck_friction, on: y3, static_over_kinetic: 2.0, stribeck_velocity_m_s: 0.01}],
     accept: [coulomb_friction], accept_ambiguous_with: [backlash, hertz_contact], place: {dofs: [y3]}, family: outside}
  - {id: test_two_effects, split: test, seed: 2210, effects: [{kind: added_mode, on: y3, frequency_hz: 520.0, mass_ratio: 0.06, damping_ratio: 0.02}, {kind: seal_force_scale, element: guide_friction, factor: 2.0}],
     accept: [unmodelled_mode, coulomb_friction], accept_ambiguous_with: [position_dependent_stiffness, stiffness_change, backlash, hertz_contact], family: two_effects}
  - {id: test_null_a, split: test, seed: 2211, effects: [], accept: [], family: no_effect, interference: [{hz: 311.9, ratio_to_cycle_rms: 0.08}]}
  - {id: test_null_damping_off, split: test, seed: 2212, effects: [{kind: damping_scale, element: lever, factor: 1.10}], accept: [damping_change], family: null_param_off}
nulls:                        # false-alarm count: >= 300 null recordings (issue 13 item 5)
  count: 300
  seed_start: 900000
  split: test
  stated_false_alarm_rate: 0.01
  interval: clopper_pearson_95
