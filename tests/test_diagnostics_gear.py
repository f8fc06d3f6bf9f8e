"""diagnose_gear on a synthetic gearbox signal whose content is known line by line.

Paper 3's pair: 23/36 teeth, input 25 Hz (1500 rpm) -> output 15.972 Hz, GMF 575 Hz;
hunting tooth f_HT = 25 gcd(23, 36) / 36 = 0.694 Hz (36 input revolutions). Injected:
GMF x1..3 (1, 0.5, 0.25), sidebands GMF +- 1, 2 f_in (0.1, 0.05) and GMF +- 1 f_out (0.08),
shaft lines f_in (0.2) and f_out (0.15), a ghost at order 31 of the input shaft (0.1, e.g. a
31-tooth index wheel; 31 = 23 + 8 keeps it outside the six SER sidebands), mains 50 Hz (0.3)
and 100 Hz (0.2), white noise 0.3; optionally a hunting-tooth burst once per hunting cycle
or a damaged pinion tooth (a burst once per input revolution).

Known answers: SER of the input-shaft TSA around order 23 = (0.1 + 0.1 + 0.05 + 0.05) / 1 =
0.3 (the f_out sidebands are not synchronous with the input shaft and average out); of the
output-shaft TSA around order 36 = (0.08 + 0.08) / 1 = 0.16.
"""
import numpy as np
import pytest

from machdyn.diagnostics import diagnose_gear, hunting_tooth_hz
from machdyn.errors import MachdynInputError

FS, DUR = 10000.0, 20.0
Z1, Z2 = 23, 36


def _burst(x, t0, fs, amp, n=200):
    i = int(round(t0 * fs))
    k = np.arange(min(n, x.size - i))
    x[i:i + k.size] += amp * np.exp(-k / 40) * np.sin(2 * np.pi * 2000 * k / fs)


def gear_signal(fin=25.0, *, hunting=0.0, damaged=0.0, ghost=0.1, mains=True, extra=(), seed=0,
                fs=FS, dur=DUR):
    t = np.arange(int(fs * dur)) / fs
    fout, gmf = fin * Z1 / Z2, Z1 * fin
    rng = np.random.default_rng(seed)
    x = sum(A * np.cos(2 * np.pi * k * gmf * t) for k, A in ((1, 1.0), (2, 0.5), (3, 0.25)))
    for m, A in ((1, 0.1), (2, 0.05)):
        x += A * np.cos(2 * np.pi * (gmf + m * fin) * t + 0.3) + A * np.cos(2 * np.pi * (gmf - m * fin) * t + 0.7)
    x += 0.08 * np.cos(2 * np.pi * (gmf + fout) * t) + 0.08 * np.cos(2 * np.pi * (gmf - fout) * t + 1)
    x += 0.2 * np.cos(2 * np.pi * fin * t) + 0.15 * np.cos(2 * np.pi * fout * t)
    x += ghost * np.cos(2 * np.pi * 31 * fin * t + 0.4)
    if mains:
        x += 0.3 * np.cos(2 * np.pi * 50 * t) + 0.2 * np.cos(2 * np.pi * 100 * t)
    for f, A in extra:
        x += A * np.cos(2 * np.pi * f * t)
    if hunting:
        for tk in np.arange(0.1, dur - 0.05, 1 / hunting_tooth_hz(fin, Z1, Z2)):
            _burst(x, tk, fs, hunting)
    if damaged:
        for tk in np.arange(0.013, dur - 0.05, 1 / fin):
            _burst(x, tk, fs, damaged)
    return x + 0.3 * rng.standard_normal(t.size)


@pytest.fixture(scope="module")
def diag():
    return diagnose_gear(gear_signal(), (Z1, Z2), 25.0, fs_hz=FS, mains_hz=50,
                         ghost_orders={"f_in": [31]})


def test_mesh_family_and_exactly_the_injected_sidebands(diag):
    m = diag.mesh.set_index("family").loc["GMF1"]
    assert m.gmf_hz == 575.0 and m.harmonics_found == [1, 2, 3] and m.prominence_db > 30
    assert set(m.sidebands_found) == {"GMF1×1+1×f_in", "GMF1×1-1×f_in", "GMF1×1+2×f_in",
                                      "GMF1×1-2×f_in", "GMF1×1+1×f_out", "GMF1×1-1×f_out"}
    assert m.sideband_shafts == ["f_in", "f_out"]
    assert diag.to_frame() is diag.mesh


def test_tsa_indicators_known_ser(diag):
    g = diag.gears.set_index("gear")
    assert g.loc["stage1 driver", "SER"] == pytest.approx(0.3, abs=0.02)
    assert g.loc["stage1 driven", "SER"] == pytest.approx(0.16, abs=0.02)
    assert g.loc["stage1 driver", "n_revolutions"] == 499 and g.loc["stage1 driven", "teeth"] == 36
    assert {"FM0", "FM4", "M6A", "M8A", "NA4", "NB4"} <= set(g.columns)


def test_ghost_found_and_mains_synchronous_line_not_called_a_ghost(diag):
    gh = diag.ghosts.set_index(["shaft", "order"])
    assert gh.loc[("f_in", 31), "expected"] and gh.loc[("f_in", 31), "prominence_db"] > 20
    assert gh.loc[("f_in", 31), "amplitude"] == pytest.approx(0.1, rel=0.05)
    # 100 Hz mains is order 4 of a 25 Hz shaft: synchronous, but it coincides with mains×2
    assert "mains×2" in gh.loc[("f_in", 4), "coincides_with"]
    # in the spectrum the expected ghost is labelled as such, nothing is unexplained
    p = diag.peaks.set_index("label")
    assert p.loc["ghost f_in×31", "family"] == "ghost"
    assert len(diag.unexplained) == 0


@pytest.mark.parametrize("fin, ambiguous", [(25.0, True), (23.5, False)])
def test_mains_labelled_and_ambiguous_when_on_a_shaft_harmonic(fin, ambiguous):
    d = diagnose_gear(gear_signal(fin), (Z1, Z2), fin, fs_hz=FS, mains_hz=50)
    near50 = d.peaks.iloc[int(np.argmin(np.abs(d.peaks.frequency_hz - 50.0)))]
    assert abs(near50.frequency_hz - 50.0) < 1.0
    assert bool(near50.ambiguous) is ambiguous
    assert "mains×1" in {near50.label, *near50.alternatives.split(", ")}
    if not ambiguous:                         # 2 x 23.5 = 47 Hz is 6 % away: plain mains
        assert near50.label == "mains×1" and near50.family == "mains"
    else:
        assert "f_in" in (near50.family, *[a.split("×")[0] for a in near50.alternatives.split(", ")])


def test_hunting_tooth_component_present_only_when_injected():
    assert hunting_tooth_hz(25.0, 23, 36) == pytest.approx(25 / 36)
    assert hunting_tooth_hz(25.0, 24, 36) == pytest.approx(25 * 12 / 36)
    with_ht = diagnose_gear(gear_signal(hunting=8.0), (Z1, Z2), 25.0, fs_hz=FS).mesh.iloc[0]
    without = diagnose_gear(gear_signal(), (Z1, Z2), 25.0, fs_hz=FS).mesh.iloc[0]
    assert with_ht.hunting_verdict == "present" and with_ht.hunting_db > 9
    assert without.hunting_verdict == "absent" and abs(without.hunting_db) < 2
    short = diagnose_gear(gear_signal(dur=2.5), (Z1, Z2), 25.0, fs_hz=FS).mesh.iloc[0]
    assert short.hunting_verdict.startswith("record too short")


def test_damaged_pinion_tooth_raises_fm4_and_na4_on_its_shaft_only():
    # no ghost, no mains (100 Hz is order 4 of the input shaft, a sine in the difference signal)
    healthy = diagnose_gear(gear_signal(ghost=0.0, mains=False), (Z1, Z2), 25.0,
                            fs_hz=FS).gears.set_index("gear")
    damaged = diagnose_gear(gear_signal(ghost=0.0, mains=False, damaged=3.0), (Z1, Z2), 25.0,
                            fs_hz=FS).gears.set_index("gear")
    # healthy difference signal: the second-order sidebands (orders 21, 25, amplitude 0.05 each,
    # not regular) plus little TSA noise. Two equal sines of unrelated phase have kurtosis
    # (3/8 + 3/8 + 6/4) / 1 = 2.25
    assert healthy.loc["stage1 driver", "FM4"] == pytest.approx(2.25, abs=0.05)
    assert damaged.loc["stage1 driver", "FM4"] > 6 and damaged.loc["stage1 driver", "NA4"] > 6
    assert damaged.loc["stage1 driven", "FM4"] < 4          # averaged out on the other shaft


def test_unexplained_peaks_ranked_by_prominence():
    d = diagnose_gear(gear_signal(extra=((333.3, 0.1), (444.4, 0.05))), (Z1, Z2), 25.0,
                      fs_hz=FS, mains_hz=50, ghost_orders={"f_in": [31]})
    u = d.unexplained
    # 333.3 Hz first, then 444.4 Hz (found within a bin, df = 2 Hz)
    assert np.allclose(u.frequency_hz[:2], [333.3, 444.4], atol=d.resolution_hz)
    assert u.prominence_db.iloc[0] > u.prominence_db.iloc[1]


def test_bad_inputs_say_what_is_needed():
    x = gear_signal(fs=FS, dur=DUR)
    with pytest.raises(MachdynInputError) as e:
        diagnose_gear(x[::4], (Z1, Z2), 25.0, fs_hz=FS / 4)     # 2.5 kHz < 2 (3 x 575 + 75)
    assert e.value.field == "fs_hz" and "needs a sample rate above 3600" in e.value.what
    with pytest.raises(MachdynInputError) as e:
        diagnose_gear(x[:int(FS)], (Z1, Z2), 25.0, fs_hz=FS)    # 1 s < 2.5 / 2 Hz
    assert e.value.field == "resolution_hz" and "needs at least 1.25" in e.value.what
    with pytest.raises(MachdynInputError) as e:
        diagnose_gear(x, (Z1, 36.5), 25.0, fs_hz=FS)
    assert e.value.field == "teeth[0]"
    with pytest.raises(MachdynInputError) as e:
        diagnose_gear(x, (Z1, Z2), None, fs_hz=FS)
    assert e.value.field == "speed"
    for bad in (0.0, 1.0, -0.01, 5.0):
        with pytest.raises(MachdynInputError) as e:
            diagnose_gear(x, (Z1, Z2), 25.0, fs_hz=FS, false_alarm=bad)
        assert e.value.field == "false_alarm" and "(0, 1)" in e.value.what


def test_two_stage_train_other_mesh_removed_before_the_indicators():
    # 23/36 then 17/51: the intermediate shaft carries the 36- and the 17-tooth gear. Two pure
    # meshes + noise: each gear's difference signal on that shaft is TSA noise (kurtosis 3,
    # +-0.3 for 256 samples per revolution) once the other mesh is removed; left in, it is a
    # sine (1.5).
    from machdyn.signal import gear_train
    fs, dur = 20000.0, 20.0
    t = np.arange(int(fs * dur)) / fs
    tr = gear_train(25.0, [(23, 36), (17, 51)])
    x = sum(np.cos(2 * np.pi * g * t) for g in tr.mesh_hz)
    x = x + 0.2 * np.random.default_rng(0).standard_normal(t.size)
    d = diagnose_gear(x, [(23, 36), (17, 51)], 25.0, fs_hz=fs)
    g = d.gears.set_index("gear")
    assert list(d.mesh.family) == ["GMF1", "GMF2"]
    assert d.mesh.gmf_hz.iloc[1] == pytest.approx(17 * 25.0 * 23 / 36)
    for gear in ("stage1 driven", "stage2 driver"):
        assert g.loc[gear, "shaft"] == "f_s1"
        assert 2.0 < g.loc[gear, "FM4"] < 4.5, g


# --- the found-line level: calibrated to a false-alarm probability on noise ---------------
def test_welch_degrees_of_freedom_known_values():
    from machdyn.diagnostics._evidence import welch_degrees_of_freedom
    assert welch_degrees_of_freedom(7, 1024, 1024) == pytest.approx(14.0)       # no overlap: 2 K
    # Hann at 50 %: squared overlap correlation 0.1667 (Harris 1978, Table 1: 16.7 %)
    nu = welch_degrees_of_freedom(50, 1024, 512)
    c_squared = (2 * 50 / nu - 1) / (2 * (1 - 1 / 50))
    assert np.sqrt(c_squared) == pytest.approx(0.1667, abs=5e-4)


def test_noise_line_threshold_holds_its_false_alarm_rate_on_gaussian_noise():
    # the largest of N bins of a power-averaged spectrum of white noise over its running
    # median exceeds the threshold with the stated probability (Monte Carlo, 540 windows of
    # 200 bins from few averages, where a fixed 6 dB is exceeded far more often)
    from machdyn.diagnostics._evidence import noise_line_threshold_db, welch_degrees_of_freedom
    from machdyn.signal import averaged_amplitude_spectrum, local_floor
    rng = np.random.default_rng(20261217)
    nseg, n_avg, n_bins, alpha = 4096, 3, 200, 0.1
    n = nseg // 2 * (n_avg + 1)
    dof = welch_degrees_of_freedom(n_avg, nseg, nseg - nseg // 2)
    thr = noise_line_threshold_db(n_bins, dof, alpha)
    hits = fixed = total = 0
    for _ in range(60):
        s = averaged_amplitude_spectrum(rng.standard_normal(n), 1.0, segment_length=nseg)
        assert s.n_averages == n_avg
        db = 20 * np.log10(s.amplitude / local_floor(s.amplitude, 41))
        for w in db[50:50 + 9 * n_bins].reshape(9, n_bins):
            hits += w.max() >= thr
            fixed += w.max() >= 6.0
            total += 1
    sd = np.sqrt(alpha * (1 - alpha) / total)
    assert abs(hits / total - alpha) < 4 * sd + 0.02, (hits, total, thr)
    assert fixed / total > 3 * alpha                     # what the old fixed level did


def test_noise_only_records_show_no_mesh_line_at_the_stated_false_alarm():
    # 20 records of white noise only, fine resolution (0.125 Hz: 2 averages of 8 s in 12 s,
    # windows of ~70 bins at the third GMF harmonic): with false_alarm = 0.01 per record at
    # most one record may show any catalogue mesh line or sideband as found (P(>= 2 of 20)
    # = 0.017); the fixed 6 dB level alone showed one in each of the 20 records
    counts = {}
    for fa in (0.01, None):
        n_any = 0
        for seed in range(20):
            x = 0.3 * np.random.default_rng(seed).standard_normal(int(FS * 12.0))
            d = diagnose_gear(x, (Z1, Z2), 25.0, fs_hz=FS, n_harmonics=3, n_sidebands=2,
                              resolution_hz=0.125, min_averages=2, false_alarm=fa)
            n_any += any(len(m.harmonics_found) or m.n_sidebands_found for m in d.mesh.itertuples())
            assert (d.lines.threshold_db.dropna() >= 6.0).all()
        counts[fa] = n_any
    assert counts[0.01] <= 1, counts
    assert counts[None] >= 10, counts
