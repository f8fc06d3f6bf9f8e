"""Impact localisation on a wavelet map (machdyn.signal.locate_impacts).

Reference: a synthetic acceleration built from known physics -- at each impact instant
t_k a single-dof resonance (f_k, zeta = 3 %) receives a velocity step dv_k, so the
acceleration is the band-limited pulse dv_k delta(t - t_k) followed by the ringdown
-dv_k w_k exp(-zeta w_k tau) sin(w_d tau) -- on top of a smooth low-frequency "cam law"
and white noise, sampled at 100 kHz over one camshaft revolution at 6500 rpm (9.23 ms),
as in the Fig. 8 case of Rivola et al. The impacts, their instants, angles and the
resonance of each phase must come out of the map alone.
"""
import numpy as np
import pytest

from machdyn.errors import MachdynInputError
from machdyn.signal import impact_statistic, locate_impacts, phase_resonance, scalogram

FS = 100e3
F_REV = 6500 / 60
ZETA = 0.03
# (instant [s], resonance [Hz], velocity step [m/s]): the second-to-last arrives while the
# 2.2 kHz one still rings (its level is lifted), the last is an 11 kHz "seat" ringing
EVENTS = [(1.5e-3, 3000.0, 1.0), (4.0e-3, 5200.0, 0.8), (6.3e-3, 2200.0, 1.2),
          (7.3e-3, 11000.0, 0.9)]
BAND = (1500.0, 25000.0)
FREQS = np.geomspace(800.0, 30000.0, 120)


def _signal(events, seed=0, noise=300.0, pulse_s=15e-6):
    t = np.arange(int(FS / F_REV)) / FS
    x = 3e3 * np.sin(2 * np.pi * 3 * F_REV * t) + 2e3 * np.cos(2 * np.pi * 5 * F_REV * t)
    for t0, f, dv in events:
        tau = t - t0
        w = 2 * np.pi * f
        x += dv * np.exp(-0.5 * (tau / pulse_s) ** 2) / (pulse_s * np.sqrt(2 * np.pi))
        x += np.where(tau >= 0, -dv * w * np.exp(-ZETA * w * tau)
                      * np.sin(w * np.sqrt(1 - ZETA ** 2) * tau), 0.0)
    x += np.random.default_rng(seed).normal(0.0, noise, t.size)
    return x


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_impacts_instants_angles_and_phase_resonances(seed):
    sc = scalogram(_signal(EVENTS, seed), FS, FREQS, revolution_frequency_hz=F_REV)
    imps = locate_impacts(sc, band_hz=BAND)
    assert len(imps) == len(EVENTS)
    for imp, (t0, f, _) in zip(imps, EVENTS):
        # instant within 0.05 ms = 2 cam degrees at 6500 rpm (the ringdown's own maximum
        # trails the pulse by a fraction of the wavelet time resolution)
        assert imp.time_s == pytest.approx(t0, abs=5e-5)
        assert imp.angle_deg == pytest.approx(360 * F_REV * t0, abs=2.0)
        # resonance of the phase that follows, within 4 % (grid + leakage of the
        # previous, still decaying ringdowns)
        assert imp.frequency_hz == pytest.approx(f, rel=0.04)
    # phases tile the record from each impact to the next
    ends = [i.phase_end_s for i in imps]
    np.testing.assert_allclose(ends[:-1], [i.time_s for i in imps[1:]])
    # damping of the isolated first ringdown (no earlier ringing under it): 3 % within 30 %
    assert imps[0].damping_ratio == pytest.approx(ZETA, rel=0.3)


def test_no_impact_in_noise_and_smooth_motion():
    # the same record without impacts: the cam law (below the band) and noise only
    sc = scalogram(_signal([], seed=3), FS, FREQS, revolution_frequency_hz=F_REV)
    assert locate_impacts(sc, band_hz=BAND) == []
    d = impact_statistic(sc, band_hz=BAND)
    assert np.nanmedian(d) == pytest.approx(1.0, rel=0.1)   # background normalisation
    # a steady narrow-band component in the band is normalised away, not an impact
    t = np.arange(int(FS / F_REV)) / FS
    steady = _signal([], seed=4) + 5e3 * np.sin(2 * np.pi * 4000 * t)
    assert locate_impacts(scalogram(steady, FS, FREQS), band_hz=BAND) == []


def test_the_band_matters():
    # with the band reaching down to the cam-law harmonics, its smooth motion is part of
    # the rows' background and the impacts are still found (robustness), but a band that
    # holds fewer than 3 analysed frequencies is refused
    sc = scalogram(_signal(EVENTS), FS, FREQS)
    assert len(locate_impacts(sc, band_hz=(800.0, 29000.0))) == len(EVENTS)
    with pytest.raises(MachdynInputError, match="fewer than 3"):
        locate_impacts(sc, band_hz=(5000.0, 5100.0))
    with pytest.raises(MachdynInputError, match="threshold"):
        locate_impacts(sc, threshold=1.0)
    with pytest.raises(MachdynInputError, match="rise_factor"):
        locate_impacts(sc, rise_factor=0.5)


def test_phase_resonance_of_a_single_ringdown():
    sc = scalogram(_signal([(2e-3, 6000.0, 1.0)], noise=30.0), FS, FREQS)
    f, decay = phase_resonance(sc, 2.2e-3, 8e-3, band_hz=BAND)
    assert f == pytest.approx(6000.0, rel=0.01)
    assert decay == pytest.approx(ZETA * 2 * np.pi * 6000.0, rel=0.1)
    # a window holding no sample gives NaN, not an error
    assert np.isnan(phase_resonance(sc, 1.0, 2.0)[0])


# (cam angle in the 2nd revolution [deg], ringdown frequency [Hz], velocity step [m/s]):
# the positive pick-up, the two hand-overs and the seat of the reconstructed lift law
FIG8_IMPACTS = [(127.0, 2600.0, 0.15), (160.0, 1900.0, 0.3), (256.0, 3400.0, 0.3),
                (279.0, 10900.0, 0.4)]


@pytest.fixture(scope="module")
def fig8_record():
    """Two revolutions at 6500 rpm through the vibrometer of params/rivola2002_bench.yaml.

    The reconstructed lift law plus, in the second revolution, a velocity step dv of the
    valve followed by a ringdown at each of FIG8_IMPACTS; recorded (100 kHz, 25 kHz
    anti-alias, noise) and differentiated as the paper did. Returns the recorded
    acceleration, the rigid-body acceleration through the same anti-alias filter (at the
    recording rate), the recording rate and the revolution frequency.
    """
    from scipy import signal as sg

    from machdyn.bench import LaserVibrometer
    from machdyn.studies import load_rivola2002_bench, rivola2002_cam_pair
    bench = load_rivola2002_bench()
    vib = LaserVibrometer.from_params(bench)
    pair = rivola2002_cam_pair()
    fs_in, om = bench["fs_simulation"], bench["speed_fig6"]
    period = 2 * np.pi / om
    t = np.arange(int(2 * period * fs_in)) / fs_in
    x, tau, dtau = pair.positive_cam(om * t)
    v = tau * om
    for ang, f, dv in FIG8_IMPACTS:
        tau_ = t - (period + np.radians(ang) / om)
        w = 2 * np.pi * f
        ring = np.where(tau_ >= 0, np.exp(-ZETA * w * tau_), 0.0)
        v += dv * ring * np.cos(w * tau_)
        x += dv / w * ring * np.sin(w * tau_)
    rec = vib.record(x, v, fs_in)
    _, acc = rec.acceleration()
    sos = vib.chains()[1].sos(fs_in)
    rigid, _ = sg.sosfilt(sos, dtau * om * om, zi=sg.sosfilt_zi(sos) * dtau[0] * om * om)
    return acc, rigid[::int(round(fs_in / rec.fs_hz))], rec.fs_hz, om / (2 * np.pi)


def test_fig8_path_vibrometer_velocity_to_impact_angles(fig8_record):
    # the whole Fig. 8 path without a model: impacts read back in cam degrees from the map
    # of the *dynamic part* (recorded acceleration minus the rigid-body law through the
    # same filter). The rigid law's acceleration pulses (35 km/s^2 over ~0.5 ms) carry
    # content up to ~5 kHz at 6500 rpm that would outshine the rocker resonances
    acc, rigid, fs, f_rev = fig8_record
    sc = scalogram(acc - rigid, fs, FREQS, revolution_frequency_hz=f_rev)
    all_found = locate_impacts(sc, band_hz=BAND)
    found = [i for i in all_found if 360 <= i.angle_deg < 720]
    assert len(found) == len(FIG8_IMPACTS) == len(all_found)   # nothing in the 1st revolution
    for imp, (ang, f, _) in zip(found, FIG8_IMPACTS):
        # late by the anti-alias filter's group delay (~1 deg) plus the detector's own
        # lag (< 1.4 deg, first test): 0 < error < 3 deg (0.08 ms)
        assert 0.0 < imp.angle_deg - 360 - ang < 3.0
        # the phases last 0.6-0.9 ms, 1.5-2.5 periods of the rocker modes: at the wavelet's
        # resolution (sigma_f / f = 18 %) the resonance comes out within 12 %
        assert imp.frequency_hz == pytest.approx(f, rel=0.12)


def test_fig8_path_on_the_raw_acceleration_rejects_the_cam_law_pulses(fig8_record):
    # the same record mapped raw (rigid law included): the ends of the 35 km/s^2 rigid
    # acceleration pulses lift the rows up to ~5 kHz (two thirds of the band, a quarter of
    # its upper half) near 135 and 307 deg of every revolution. The broadband test (half
    # of the upper half) keeps exactly the four impacts; without it the cam-law pulses
    # pass for impacts
    acc, _, fs, f_rev = fig8_record
    sc = scalogram(acc, fs, FREQS, revolution_frequency_hz=f_rev)
    impacts = [a for a, _, _ in FIG8_IMPACTS]
    found = locate_impacts(sc, band_hz=BAND)
    assert len(found) == 4
    np.testing.assert_allclose([i.angle_deg - 360 for i in found], impacts, atol=3.0)
    loose = locate_impacts(sc, band_hz=BAND, min_broadband_fraction=0.0)
    extra = sorted(i.angle_deg % 360 for i in loose if all(abs(i.angle_deg - 360 - a) > 3
                                                           for a in impacts))
    assert len(extra) >= 2                                # the rigid-pulse ends
    # at the opening ramp / rise join (133 deg) and on the closing ramp (288.6-308.6 deg
    # since the asymmetric return of valve3; 265-280 before): measured 135.1 and 306.6
    assert all(125 < a < 140 or 285 < a < 310 for a in extra)
