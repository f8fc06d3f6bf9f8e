notebook: dalpiaz1992_fig11_13_recovery.ipynb
description: "Figs 11-13 of Dalpiaz & Maggiore 1992 on the virtual bench (synthetic): output-member acceleration recovered from case vibration with the Fig. 10 FRF, increased backlash, 500 rpm, without and with the low-harmonic copy"
# NRMSE threshold FIXED IN ADVANCE (written before any recovery on the bench was run):
#   nrmse_threshold = 0.30, NRMSE = rms(recovered - measured) / rms(measured) over one cycle
#   (machdyn.diagnose.nrmse, mean not removed), measured = TSA of the bench's member_acc channel.
# Why 0.30: the paper calls the with-copy agreement "very satisfactory", while its recovered
# pattern is "slightly smoother and with less steep steps at the internal shocks" and lower in
# 275-290 Hz (Sect. 4.1, Figs 5-8 (b) vs (c)): a visible but small difference. 0.30 means the
# recovered cycle leaves less than 9 % of the measured cycle's mean square unexplained
# (1 - 0.30^2 = 0.91). Bench noise is not what limits it: member-channel noise 0.05 m/s^2 white
# + 0.02 m/s^2 1/f, divided by sqrt(20) revolutions in the TSA, is ~0.01 m/s^2 rms against a
# cycle of the order of 100 m/s^2 rms; what limits it is that the member -> case path is not
# LTI (the case is driven by bearing forces) and the FRF was estimated in sound condition while
# the recovered run has increased backlash. The same threshold applies in fast mode.
parameters:            # injected by papermill
  fast: false
  seed: 0
  output_dir: figures/dalpiaz1992_fig11_13_recovery
  speed_rpm: 500.0
  condition: increased
  n_revolutions: 20
  frf_speeds_rpm: [260.0, 300.0, 340.0, 380.0, 420.0, 460.0, 500.0]
  frf_averages_per_speed: 20
  copy_up_to_harmonic: 4
  regularisation: 1.0e-3
  nrmse_threshold: 0.30
  # POST-HOC variant, added after the pre-registered result was seen (reported as such):
  # recover only 0-1000 Hz, the range of the paper's Fig. 11
  posthoc_max_frequency_hz: 1000.0
