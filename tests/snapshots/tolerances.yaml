# Tolerances of the fast-mode snapshot check (machdyn.snapshot, `make test`): how far a row's
# reproduced_value may move before it counts as a regression. Verdict, evidence class and unit
# must match exactly; a row appearing or disappearing is always a difference.
#
# Every run is seeded, so on one machine the values repeat to the last bit. What the
# tolerances absorb is round-off between machines and numba/BLAS builds (FMA contraction,
# summation order), amplified by the impact dynamics.

# default: simulations of paper 1's mechanism (model and virtual bench). Backlash impacts amplify
# a last-bit difference into a small change of impact timing; measured seed-to-seed spread of the
# Fig. 3 band means is ~7 %, so 2 % is a real change yet far above round-off (~1e-12 on one machine).
default: {rel: 0.02, abs: 1.0e-9}

# signal-layer demonstrations: pure numpy/scipy on seeded noise, no time stepping; their exact
# answers are method checks, round-off only
machdyn_sig01_spectrum_psd: {rel: 1.0e-6, abs: 1.0e-9}
machdyn_sig02_tsa: {rel: 1.0e-6, abs: 1.0e-9}
machdyn_sig04_frf_estimators: {rel: 1.0e-6, abs: 1.0e-6}
machdyn_sig05_scalogram_chirp: {rel: 1.0e-6, abs: 1.0e-6}
# real CWRU recordings through the SES (FFT only): round-off only; dB values near 0 need an
# absolute bound
machdyn_sig03_envelope_cwru: {rel: 1.0e-6, abs: 1.0e-6}

# Table 1: linear algebra (eigenvalues over the stroke), deterministic
dalpiaz1992_table1_parameters: {rel: 1.0e-6, abs: 1.0e-12}

# diagnosis: least-squares refits stop at a tolerance and the sign-flip statistics are
# seeded; an optimiser path can move with round-off, 5 % of a fitted value or held-out score is
# still far below the tests' own acceptance (EMPS 5-10 %, suite >= 50 % gain)
diagnose: {rel: 0.05, abs: 1.0e-6}
diagnose_real_data: {rel: 0.05, abs: 1.0e-6}
diagnose_concealed_suite: {rel: 0.05, abs: 1.0e-6}
# one-call bearing diagnosis of the CWRU recordings (FFT, kurtogram, medians): round-off only
machdyn_cwru_benchmark: {rel: 1.0e-6, abs: 1.0e-6}

# paper 2 (Rivola et al.): 12-dof model vs virtual bench, impact dynamics amplify round-off
# like paper 1's mechanism; ratios of phase peaks of the normalised valve acceleration
rivola2002_fig04_06_acceleration: {rel: 0.02, abs: 1.0e-6}
# Fig. 11: driveline speeds of the 12-dof model (smooth, but the valve impacts feed the torque)
rivola2002_fig11_pulley_speed: {rel: 0.02, abs: 1.0e-6}
# Figs. 7, 13: closure angles and bounce heights of the 12-dof model and its bench (impacts)
rivola2002_fig07_closure: {rel: 0.02, abs: 1.0e-6}
rivola2002_fig09_constant_stiffness: {rel: 0.02, abs: 1.0e-6}
# Fig. 8: impact angles and phase resonances read from the wavelet maps (model and bench)
rivola2002_fig08_wavelet: {rel: 0.02, abs: 1.0e-6}
rivola2002_fig13_broken_spring: {rel: 0.02, abs: 1.0e-6}
# the paper-2 diagnosis, fast mode: the locate step only on the bench recording (seeded): the
# located-window count, exact up to round-off of the 12-dof runs
rivola2002_diagnosis: {rel: 1.0e-6, abs: 1.0e-6}
# Figs. 10, 12: contact-force shares and peak rises of the 12-dof model (impacts)
rivola2002_fig10_contact_force: {rel: 0.02, abs: 1.0e-6}
rivola2002_fig12_increased_backlash: {rel: 0.05, abs: 0.05}
# adams-gear Figs. 1, 9: synthetic line records through diagnose_gear (FFT, medians), round-off only
adams_gear_fig01_09_normal_spectrum: {rel: 1.0e-6, abs: 1.0e-6}
# adams-gear Table 1 and Figs. 6-8: gear-pair simulations with IMPACT flanks (contact
# switching amplifies round-off like paper 1's impacts): the simulation default
adams_gear_table1_design_study: {rel: 0.02, abs: 1.0e-6}
adams_gear_fig06_08_housing_velocity: {rel: 0.02, abs: 1.0e-6}
# adams-gear Table 2 DOE: the same gear-pair simulations (bushing dampers implicit); RMS omega2
# and the GMF change in dB (-120 dB at the fast points): the simulation default
adams_gear_table2_doe: {rel: 0.02, abs: 1.0e-6}
# adams-gear faults: the same gear-pair simulations, TSA + indicator ratios on seeded noise
adams_gear_faults_tsa: {rel: 0.02, abs: 1.0e-6}
# issue 12 diagnosis on a gear: fast mode diagnoses one null and one case on 3 candidates
adams_gear_diagnosis: {rel: 0.05, abs: 1.0e-6}

# issue 13 out-of-sample suite: the notebook reads a committed score file (no simulation): exact
diagnose_oos_suite: {rel: 1.0e-9, abs: 1.0e-9}

# issue 13 §5 null suite: the notebook reads committed score files (its live re-runs are only asserted): exact
diagnose_null_rate: {rel: 1.0e-9, abs: 1.0e-9}
# Table 1 sensitivity (fast: kb1, delta4/delta6 increased): the Fig. 12 rise with an alternative
# reading (contact-force peaks, impacts: as Fig. 12) and the count of flagged pairs
rivola2002_sensitivity: {rel: 0.05, abs: 0.05}
