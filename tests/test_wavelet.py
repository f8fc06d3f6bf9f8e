"""Complex Morlet scalogram: tone frequency and amplitude, chirp ridge, cone of influence.

References are analytic: a tone's frequency/amplitude, a linear chirp's instantaneous
frequency f_a + beta t, and the e-folding time sqrt(B) C / f derived in machdyn.signal._wavelet.
"""
import numpy as np
import pytest

from machdyn.errors import MachdynInputError
from machdyn.signal._wavelet import (cone_of_influence_s, ridge_frequency, scalogram,
                                     wavelet_frequency_resolution)

FS = 2000.0
T = 2.0
TIME = np.arange(0, T, 1 / FS)


@pytest.mark.parametrize("amp,f0", [(1.7, 20.3), (1.7, 123.4), (0.3, 401.7)])
def test_tone_frequency_and_amplitude(amp, f0):
    # tone between grid nodes (grid step 0.5 % of f0); ridge = nearest node; amplitude A within
    # 0.1 % (pywt tabulation jitter < 0.03 %). At 401.7 Hz the one-sample averaging of pywt
    # attenuates by sinc(f/fs) = 0.935: without the correction this would fail by 6.5 %; a
    # scale-dependent correction would move the ridge off the nearest node.
    x = amp * np.sin(2 * np.pi * f0 * TIME + 0.3)
    grid = f0 * np.linspace(0.8, 1.2, 81) * 1.0013
    sc = scalogram(x, FS, grid)
    ridge, mag = ridge_frequency(sc)
    mid = (TIME > 0.5) & (TIME < 1.5)
    nearest = grid[np.argmin(np.abs(grid - f0))]
    # the median ridge is the nearest node; at every time the ridge is one of the two nodes
    # around f0 (magnitudes of neighbours differ by only ~2e-4 there, so ripple may flip them)
    assert np.median(ridge[mid]) == pytest.approx(nearest, rel=1e-12)
    assert np.all(np.abs(ridge[mid] - f0) <= (grid[1] - grid[0]) * (1 + 1e-9))
    # magnitude on the ridge: the Gaussian response at the node offset (< 0.3 % of f0, i.e.
    # 0.014 sigma_f) costs < 0.01 %; 0.1 % bound
    assert np.nanmax(np.abs(mag[mid] / amp - 1)) < 1e-3


def test_chirp_ridge_follows_instantaneous_frequency():
    fa, fb = 50.0, 400.0
    beta = (fb - fa) / T                                       # 175 Hz/s
    x = np.cos(2 * np.pi * (fa * TIME + beta / 2 * TIME ** 2))
    grid = np.geomspace(30, 600, 400)                           # step ratio 1.0075
    wav = "cmor1.5-1.0"
    sc = scalogram(x, FS, grid, wavelet=wav)
    ridge, mag = ridge_frequency(sc)
    f_inst = fa + beta * TIME
    # tolerance: half the grid step + 2 beta sigma_t, with sigma_t = sqrt(B/2) C / f the wavelet's
    # time spread (the sweep it sees); 9.5 % at 57 Hz, 2.0 % at 137 Hz, 0.56 % at 400 Hz, i.e.
    # 0.52 .. 0.03 of the wavelet's own frequency resolution sigma_f = 18 % of f. The measured
    # ridge error stays below 0.78 of this tolerance and below 0.2 sigma_f.
    sigma_t = np.sqrt(1.5 / 2) * 1.0 / f_inst
    tol = 0.5 * (grid[1] / grid[0] - 1) * f_inst + 2 * beta * sigma_t
    tau = cone_of_influence_s(f_inst, wav)
    edge = np.minimum(TIME, TIME[-1] - TIME)
    well_inside = edge >= 2 * tau
    assert np.all(np.abs(ridge[well_inside] - f_inst[well_inside]) <= tol[well_inside])
    sig_f = wavelet_frequency_resolution(f_inst[well_inside], wav)
    assert np.all(np.abs(ridge[well_inside] - f_inst[well_inside]) < 0.2 * sig_f)
    # between 1 and 2 tau from the ends the edge still contributes up to e^-1: looser, 5 %
    ok = np.isfinite(ridge)
    assert np.all(np.abs(ridge[ok] / f_inst[ok] - 1) < 0.05)
    # every kept ridge point lies outside the COI at its own frequency
    assert np.all(edge[ok] >= cone_of_influence_s(ridge[ok], wav))
    assert np.all(np.isnan(ridge[edge < cone_of_influence_s(600.0, wav)]))
    assert ok.mean() > 0.97
    # amplitude on the ridge of the unit chirp, well inside: > 0.98 (sweep loss) and < 1.001
    assert 0.98 < np.nanmin(mag[well_inside]) and np.nanmax(mag[well_inside]) < 1.001


def test_coi_is_e_folding_time_of_impulse_power():
    # delta at the centre: power half-width at e^-2 of the peak must equal tau = sqrt(B) C / f
    # (derived in the module). Half-width measured from both sides to cancel the +-2 sample
    # alignment; threshold crossing quantised to 1 sample on each side, plus the pywt
    # tabulation -> tolerance 2 samples (1 ms; 1 % of tau at 20 Hz, 5 % at 120 Hz).
    n = 4001
    x = np.zeros(n)
    x[n // 2] = 1.0
    for wav in ("cmor1.5-1.0", "cmor2-1.5"):
        freqs = np.array([20.0, 50.0, 120.0])
        sc = scalogram(x, FS, freqs, wavelet=wav)
        b, c = (float(v) for v in wav[4:].split("-"))
        for i, f in enumerate(freqs):
            p = sc.power[i]
            above = np.nonzero(p >= np.exp(-2) * p.max())[0]
            half_width_s = (above[-1] - above[0]) / 2 / FS
            assert sc.coi_s[i] == pytest.approx(np.sqrt(b) * c / f, rel=1e-12)
            assert half_width_s == pytest.approx(sc.coi_s[i], abs=2.0 / FS)


def test_cycle_angle_axis_and_frequency_axis():
    f_rev = 500.0 / 60.0
    sc = scalogram(np.sin(2 * np.pi * 100 * TIME[:1000]), FS, [80.0, 100.0, 125.0],
                   revolution_frequency_hz=f_rev)
    np.testing.assert_allclose(sc.angle_deg, 360.0 * f_rev * TIME[:1000])
    np.testing.assert_allclose(sc.frequency_hz, [80.0, 100.0, 125.0], rtol=1e-10)
    assert sc.angle_deg[-1] == pytest.approx(360 * f_rev * 999 / FS)


def test_bad_inputs():
    x = np.zeros(100)
    with pytest.raises(MachdynInputError) as e:
        scalogram(x, FS, [10.0, 1000.0])
    assert e.value.field == "frequency_hz" and "Nyquist" in e.value.fix
    with pytest.raises(MachdynInputError) as e:
        scalogram(x, FS, [10.0], wavelet="morl")
    assert e.value.field == "wavelet"
    bad = x.copy()
    bad[3] = np.inf
    with pytest.raises(MachdynInputError) as e:
        scalogram(bad, FS, [10.0])
    assert e.value.field == "x"
