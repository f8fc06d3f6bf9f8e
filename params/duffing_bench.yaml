# SYNTHETIC virtual bench of a hardening single-dof oscillator (issue 13, Sec. 7). No measured
# hardening oscillator is in /work/shared/data (its README lists EMPS, the ARTS friction
# damper and the CWRU bearing rig), so every value here is a choice made by machdyn, stated in
# its source note. Data made with it are SYNTHETIC (Recording.synthetic = True).
table: duffing_bench
paper: machdyn
title: "machdyn virtual bench (synthetic): a Duffing oscillator driven by a recorded random force"
citation: "machdyn virtual bench (not from a paper); the Duffing law: A. H. Nayfeh, D. T. Mook, Nonlinear Oscillations, Wiley 1979, Sect. 4.1"
notes: >-
  Truth: m x'' + c x' + k x + k3 x^3 = F(t), k3 = k3_ratio_1mm k / (1 mm)^2 (the core's nonlinear_spring with [k, 0, k3] to
  ground). F(t): white Gaussian noise, zero-phase low-passed at drive_band (4th-order
  Butterworth forward-backward), scaled to drive_rms; one seed per record. The displacement
  channel carries white Gaussian noise displacement_noise, the force channel force_noise.
  The user's first model is linear (k, c, m; no k3) and is driven by the recorded force.
values:
  m:
    value: 1.0
    unit: kg
    source: "reconstructed - a 1 kg oscillator (any scale; chosen for round numbers)"
  k:
    value: 1.0e4
    unit: N/m
    source: "reconstructed - linear natural frequency sqrt(k/m)/2pi = 15.9 Hz, well inside the 0-40 Hz band"
  c:
    value: 20.0
    unit: N*s/m
    source: "reconstructed - damping ratio c/(2 sqrt(k m)) = 0.1 (a damped rig: with 0.03 the linear first model's resonance, 16 Hz against the truth's ~20 Hz, left an NRMSE of 2 and no model to start from); slowest decay rate c/(2m) = 10 1/s"
  k3_ratio_1mm:
    value: 0.25
    unit: "1"
    source: "reconstructed - k3 (1 mm)^2 / k = 0.25, i.e. k3 = 2.5e9 N/m^3: at the record's rms displacement (~1 mm) the tangent stiffness is 1.75 k; a clear, symmetric hardening"
    symbol: "k3 (1 mm)^2 / k"
  drive_rms:
    value: 8.0
    unit: N
    source: "reconstructed - gives a displacement of about 1.5 mm rms on the truth (12 N gave 2 mm rms, 5 mm peak)"
  drive_band:
    value: 40.0
    unit: Hz
    source: "reconstructed - covers the oscillator's resonance (16-25 Hz over the amplitudes) and its third harmonic region"
  fs:
    value: 2000.0
    unit: Hz
    source: "reconstructed - 50 x the drive band: the inverse setup differentiates the recorded displacement twice through its cubic spline, whose second-derivative error (omega h)^2 / 12 is 3 % at the band top for 10 x (400 Hz: the exact model then left a residual rising to the band top) and 0.13 % at 50 x"
  duration:
    value: 40.0
    unit: s
    source: "reconstructed - 20 blocks of 2 s for the held-out split (>= 8 periods of the band top each)"
  displacement_noise:
    value: 2.0
    unit: um
    source: "reconstructed - a displacement sensor noise ~0.2 % of the rms motion"
  force_noise:
    value: 0.05
    unit: N
    source: "reconstructed - load-cell noise ~0.4 % of the drive rms"
  diagnosis_band:
    value: 40.0
    unit: Hz
    source: "reconstructed - top of the band of interest = the drive band"
  seed_estimation:
    value: 1301
    unit: "1"
    source: "seed of the estimation record's drive and noise (fixed here, before any result)"
  seed_validation:
    value: 1302
    unit: "1"
    source: "seed of the validation record's drive and noise (fixed here, before any result)"
