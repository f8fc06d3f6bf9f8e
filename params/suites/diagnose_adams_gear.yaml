# Concealed gear-effect suite of the diagnosis (issue 12, "Diagnosis on a gear"). REGISTERED
# BEFORE TUNING: cases, truths, seeds, SNR and the pass rule are fixed here, committed on their
# own before any result was looked at (`git log -- params/suites/diagnose_adams_gear.yaml`).
# Changing a case after its first score is a new version (bump `version`), never an edit.
#
# Everything is SYNTHETIC: the truth is the adams-gear diagnosis model
# (params/models/adams_gear_pair_diagnosis.yaml: the paper model's gear pair at a constant
# 1500 rpm) with one fault as a model edit of machdyn.studies.adams_gear._faults (tooth damage,
# misalignment, eccentricity: the faults notebook's edits) or of the element library's mesh
# table (a deeper single/double alternation); the recording is the output bearing's Z housing
# velocity (z2, m/s) at fs_hz after settle_cycles pinion revolutions, plus white Gaussian
# noise (seeded). Concealment: the noise sigma is the effect's RMS (truth minus base, per
# sample) divided by snr_per_cycle (< 1: below single-mesh-cycle noise); the time-synchronous
# average over the pinion revolution (the diagnosis cycle) of the 20 training cycles lifts it
# by sqrt(20).
# The diagnosis runs with the BASE model (the diagnosis model, no fault) and the FULL
# vocabulary (never narrowed to the answer).
#
# Pass rule (as the paper-1 concealed suite, machdyn.diagnose._suite): verdict
# missing_physics, the first effect named is `expect`, at `place` (element / coordinate; for
# tooth_damage the named window must start at the damaged tooth's engagement,
# tooth x 360 / 23 deg of theta1), and the held-out NRMSE at most half the base model's.
# Null recordings (base model = truth, noise only): a false alarm is any verdict other than
# no_significant_mismatch; the count must be consistent with alpha (one-sided 95 %).
# History: v1 (commit f5d1270) was run once on 2 cases + the tooth case: every candidate fit
# failed (a warm-start bug of the diagnoser on spinning dofs, fixed in machdyn.diagnose._unwind),
# and its 10 kHz recordings disagree with the diagnosis predictor's 51.2 kHz simulation by ~1 %
# of the channel in the compared band (the mesh model has strong content above 5 kHz: the output
# FIR and the band edge). A first v2 (c388d81, simulated at 51.2 kHz and splined to 10 kHz)
# aliased that content (null NRMSE 0.22) and was stopped before any case finished. v2 as
# committed here records at fs_hz = 51.2 kHz (2048 samples per revolution, the rate of a
# common DAQ) and compares the band below band_hz = 5 kHz (GMF harmonics 1-8), far inside both
# anti-alias filters; cases, truths, seeds, SNR and the pass rule are v1's.
version: 2
registered: "2026-12-17 (v1: before the first diagnosis of any case; v2: after the v1 failures above, before its first score)"
model: params/models/adams_gear_pair_diagnosis.yaml
channel: {dof: z2, quantity: velocity}
cycle_frequency_hz: 25.0      # one pinion revolution (1500 rpm), 23 mesh cycles
fs_hz: 51200.0                # 2048 samples per pinion revolution
simulation_rate_hz: 51200.0   # the simulation's output rate (its anti-alias FIR) = fs_hz
band_hz: 5000.0               # compared band (diagnose band_hz): GMF harmonics 1-8
cycles: 40                    # recorded revolutions (even: training, odd: held out)
settle_cycles: 3              # the diagnosis model repeats after 1 revolution
snr_per_cycle: 0.6
false_alarm_rate: 0.01
cases:
  - {id: mesh_variation_deeper, seed: 1201, truth: {kind: mesh_double_to_single, ratio: 2.2},
     expect: mesh_stiffness_variation, place: {element: drive_flank, coordinate: theta1},
     story: "double-pair stiffness 2.2 x the single-pair one instead of ISO 6336's 1.75 (mean kept): a deeper alternation"}
  - {id: tooth_damage_t7, seed: 1202, truth: {kind: tooth_damage, tooth: 7, stiffness_loss: 0.3},
     expect: tooth_damage, place: {element: drive_flank, coordinate: theta1, tooth: 7},
     story: "pinion tooth 7 lost 30 % of its pair stiffness (a root crack)"}
  - {id: misalignment_20pct, seed: 1203, truth: {kind: misalignment, depth: 0.2},
     expect: misalignment, place: {element: drive_flank, coordinate: theta1},
     story: "a wobbling pinion: 20 % of the mesh stiffness lost at the worst angle, once per revolution"}
  - {id: eccentricity_5um, seed: 1204, truth: {kind: eccentricity, eccentricity_m: 5.0e-6, phase_rad: 0.7},
     expect: eccentricity, place: {coordinate: theta1},
     story: "pinion eccentricity 5 um at 0.7 rad"}
nulls:
  seeds: [1301, 1302, 1303, 1304, 1305, 1306, 1307, 1308, 1309, 1310]
  noise_rms_relative_to_cycle_rms: 0.01
