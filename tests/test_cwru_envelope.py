"""Squared-envelope spectrum of real CWRU bearing recordings (12 kHz, drive end, 0 hp).

Issue requirement: the SES of the inner-race file has its strongest line in 3-7x shaft
speed within +-2 % of BPFI, the outer-race file within +-2 % of BPFO, and the healthy
file has no line at either more than 6 dB above the local median.

Definitions used here (and in notebook machdyn_sig03_envelope_cwru):

* SES: :func:`squared_envelope_spectrum` of the drive-end acceleration, 1 s Hann
  segments with 50 % overlap (1 Hz bins; 19 averages for the 10 s fault files), so the
  floor is an averaged spectrum whose max/median spread is small.
* line level at a defect frequency fd: largest SES value within fd +- 2 %;
* local median: median of the SES over fd +- 20 % excluding fd +- 2 %;
* dB: 20 log10 of the amplitude ratio (6 dB = factor 2 in SES amplitude).

Demodulation bands: 2-4 kHz, the structural resonance band the data README names
(DE-channel PSD there is 100-1000x the healthy baseline), and the band of largest
spectral kurtosis (kurtogram, levels of >= 500 Hz bandwidth) - a data-driven choice that
must give the same verdicts.
"""
import numpy as np
import pytest

from machdyn.io import load_recording
from machdyn.paths import resolve
from machdyn.signal import line_prominence_db, spectral_kurtosis_bands, squared_envelope_spectrum

DATA = "data/real/cwru-bearing"

# SKF 6205-2RS (CWRU drive-end bearing): 9 balls, ball diameter 0.3126 in, pitch diameter
# 1.537 in, contact angle 0. BPFO/fr = n/2 (1 - d/D), BPFI/fr = n/2 (1 + d/D):
# 3.5848 and 5.4152, the multiples the CWRU data README quotes.
N_BALLS, BALL_D, PITCH_D = 9, 0.3126, 1.537
BPFO_PER_REV = N_BALLS / 2 * (1 - BALL_D / PITCH_D)
BPFI_PER_REV = N_BALLS / 2 * (1 + BALL_D / PITCH_D)


def _ses(name, band):
    rec = load_recording(resolve(f"{DATA}/{name}.mat"))
    assert rec.synthetic is False and rec.fs_hz == 12000.0
    x = rec["de_accel"]
    if band == "kurtogram":
        band = spectral_kurtosis_bands(x, rec.fs_hz, max_level=6, min_bandwidth_hz=500.0).band_hz
    ses = squared_envelope_spectrum(x, rec.fs_hz, band, segment_length=int(rec.fs_hz))
    return ses.freqs_hz, ses.amplitude, rec.speed_hz


def _line_over_local_median_db(f, a, fd):
    # definitions of the module docstring (checked on a constructed spectrum in test_envelope)
    return line_prominence_db(f, a, fd, line_halfwidth=0.02, floor_halfwidth=0.2)


def test_defect_multiples_match_readme():
    assert BPFI_PER_REV == pytest.approx(5.4152, abs=1e-4)
    assert BPFO_PER_REV == pytest.approx(3.5848, abs=1e-4)


@pytest.mark.parametrize("band", [(2000.0, 4000.0), "kurtogram"])
@pytest.mark.parametrize("name, per_rev", [("IR007_0", BPFI_PER_REV),
                                           ("OR007_centered_at_6_0", BPFO_PER_REV)])
def test_faulty_bearing_strongest_line_is_the_defect_frequency(name, per_rev, band):
    f, a, fr = _ses(name, band)
    assert fr == pytest.approx(1797 / 60, abs=0.05)        # speed from the file's RPM key
    search = (f >= 3 * fr) & (f <= 7 * fr)
    f_line = f[search][np.argmax(a[search])]
    fd = per_rev * fr
    assert abs(f_line / fd - 1) <= 0.02                    # 1 Hz bins: +-0.5 Hz = 0.3-0.5 %
    # and it is a real line, not the top of a flat floor (measured: 25-37 dB)
    assert _line_over_local_median_db(f, a, fd) > 12.0


@pytest.mark.parametrize("band", [(2000.0, 4000.0), "kurtogram"])
def test_healthy_bearing_has_no_defect_line(band):
    f, a, fr = _ses("normal_0", band)
    for per_rev in (BPFI_PER_REV, BPFO_PER_REV):
        assert _line_over_local_median_db(f, a, per_rev * fr) < 6.0
