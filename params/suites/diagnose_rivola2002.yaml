# The paper's own diagnosis (Rivola, Carlini & Dalpiaz c. 2002, issue 11 "The paper's own
# diagnosis, done by machdyn"), run by machdyn.diagnose. REGISTERED BEFORE ANY RESULT: cases,
# truths, seeds, noise and the pass rule are fixed here and committed on their own before the
# first diagnosis of any case (`git log -- params/suites/diagnose_rivola2002.yaml`). A change
# after the first score is a new version (bump `version`), never an edit.
#
# Everything is SYNTHETIC and IN SAMPLE / SELF-CONSISTENT: the recordings are made with the same
# code as the models (the bench truth of machdyn.studies.rivola2002._bench, or the 12-dof model
# with a what-if edit); the vocabulary was written knowing these stories.
#
# Channel: the valve-head velocity x5 (the laser vibrometer's velocity output, m/s), one cycle
# = one camshaft revolution from the camshaft angle (constant speed, 6500 rpm), recorded after
# settle_cycles revolutions at fs_hz with white noise.
#  - case `constant_rocker_stiffness` (the Fig. 9 story): base = the 12-dof model with the four
#    rocker FEM tables held constant (with_constant_rocker_stiffness); recording = the virtual
#    bench truth (position-dependent rocker stiffness, Hertzian seat, distributed stem) + the
#    vibrometer's velocity noise (params/rivola2002_bench.yaml: 5 mm/s rms). The truth also
#    differs at the seat and the stem: the first effect named must still be the rocker one.
#    Pass: missing_physics, first effect position_dependent_stiffness at one of the rocker
#    joints (joint4, joint4p, joint6, joint6p or their second-valve copies *_b), the located
#    windows overlap the negative phase (161-246 deg) or the second positive phase (256-272),
#    the phases the paper names, and the held-out NRMSE at most half the base model's.
#  - concealed what-ifs (base = the nominal 12-dof model; truth = the what-if; the noise sigma
#    is the effect's RMS / snr_per_cycle, below the single-revolution noise):
#    `increased_backlash` (Fig. 12's set, with_backlashes(model, "increased")) -> `backlash` at
#    joint4 (the positive cam-rocker joint: 0.15 -> 0.30 mm, the largest change) or joint4_b;
#    `broken_spring` (Fig. 13: k6'' and its pre-load removed, both valves) -> `stiffness_change`
#    at return_spring or return_spring_b. Pass rule as the paper-1 suite: missing_physics, the
#    right effect at the right place, held-out NRMSE at most half the base model's.
#  - nulls: base = truth = the nominal model, white noise of noise_rms_relative_to_cycle_rms x
#    the channel's RMS; a false alarm is any verdict other than no_significant_mismatch.
version: 1
registered: "2026-12-17, before the first diagnosis of any case"
speed_rpm: 6500.0
channel: {dof: x5, quantity: velocity}
fs_hz: 100000.0               # the bench's sampling (params/rivola2002_bench.yaml, fs)
band_hz: 12500.0              # compared band: half the bench's 25 kHz elliptic cut-off (its phase is
                              # linear there; the rocker modes 1-2.5 kHz, the model's seat mode 10.9 kHz)
cycles: 24                    # recorded revolutions (even: training, odd: held out; >= 16)
settle_cycles: 3              # the 12-dof closure is periodic from revolution 3 (valve3)
snr_per_cycle: 1.0
false_alarm_rate: 0.01
bench_velocity_noise: 0.005   # m/s rms, the bench file's vibrometer velocity noise
seed_bench: 2002
cases:
  - {id: constant_rocker_stiffness, seed: 2201, kind: constant_rocker_stiffness,
     expect: position_dependent_stiffness,
     place: {element: [joint4, joint4p, joint6, joint6p, joint4_b, joint4p_b, joint6_b, joint6p_b]},
     phases_deg: [[161.0, 246.0], [256.0, 272.0]],
     story: "Fig. 9: the constant-rocker-stiffness model vs the bench (position-dependent FEM stiffness)"}
  - {id: increased_backlash, seed: 2202, kind: increased_backlash, expect: backlash,
     place: {element: [joint4, joint4_b]},
     story: "Fig. 12: the backlashes measured hot and increased (delta4 0.15 -> 0.30 mm)"}
  - {id: broken_spring, seed: 2203, kind: broken_spring, expect: stiffness_change,
     place: {element: [return_spring, return_spring_b]},
     story: "Fig. 13: the rocker return spring k6'' broken"}
nulls:
  seeds: [2301, 2302]
  noise_rms_relative_to_cycle_rms: 0.01
