"""adams-gear Figs. 1, 9: the Fig. 9 train reconstructed from the seven listed peaks, and
diagnose_gear naming every line of synthetic records from tooth counts and input speed alone.

Known answers: the least-squares fundamentals of the listed families (hand: 1026.6 = 2 x 513.3;
(130.4 + 2 x 259.7) / 5 = 129.96; (40.4 + 3 x 120 + 4 x 160.4) / 26 = 40.0769); the smallest-wheel
pairs 20/79 and 29/94 (checked by brute force here); every listed peak within 1 % of its
reconstructed line; and the exact identity GMF1 = z2 f_s1 = (4 z3 - 1) f_s1 = 4 GMF2 - f_s1 of
this train, which the labeller must report as ambiguous rather than misname.
"""
import numpy as np
import pytest

from machdyn.diagnostics import diagnose_gear
from machdyn.errors import MachdynInputError
from machdyn.params import load_table
from machdyn.paths import resolve
from machdyn.signal import gear_train_vibration
from machdyn.studies.adams_gear import (CEMENT_MILL_TABLE, cement_mill_teeth, cement_mill_train,
                                        fitted_mesh_hz, injected_lines_named, listed_peaks,
                                        paper_pair_train, smallest_wheel_ratio)

FS = 6400.0


def test_listed_peaks_and_fitted_fundamentals():
    p = listed_peaks()
    assert len(p) == 7 and sorted(p.frequency_hz) == [40.4, 120.0, 130.4, 160.4, 259.7, 513.3, 1026.6]
    g = fitted_mesh_hz()
    assert g["GMF1"] == pytest.approx(513.3)
    assert g["GMF2"] == pytest.approx((130.4 + 2 * 259.7) / 5)
    assert g["GMF3"] == pytest.approx((40.4 + 3 * 120.0 + 4 * 160.4) / 26)


def test_smallest_wheel_rule_against_brute_force():
    for ratio in (129.96 / 513.3, 40.0769 / 129.96, 23 / 36):
        best = None
        for zd in range(17, 301):
            ok = [zn for zn in range(17, zd + 1) if abs(zn / zd - ratio) <= 5e-4 * ratio]
            if ok:
                best = (min(ok, key=lambda z: abs(z / zd - ratio)), zd)
                break
        assert smallest_wheel_ratio(ratio, 5e-4) == best
    assert smallest_wheel_ratio(23 / 36, 1e-9) == (23, 36)
    with pytest.raises(MachdynInputError, match="no tooth pair"):
        smallest_wheel_ratio(0.123456789, 1e-12, z_max=50)


def test_reconstructed_train_fits_every_listed_peak():
    assert cement_mill_teeth() == [(31, 79), (20, 94), (29, 97)]
    tr = cement_mill_train()
    assert tr.shaft_hz[0] == pytest.approx(513.3 / 31)
    for r in listed_peaks().itertuples():
        line = r.order * tr.mesh_hz[int(r.family[-1]) - 1]
        assert abs(line / r.frequency_hz - 1) < 0.01, (r.family, r.order)
    t = load_table(resolve(CEMENT_MILL_TABLE))
    assert all(t.is_reconstructed(z) for z in ("z1", "z2", "z3", "z4", "z5", "z6", "f_motor"))


def test_stored_teeth_must_follow_the_rule(tmp_path):
    text = resolve(CEMENT_MILL_TABLE).read_text().replace("value: 94", "value: 95")
    bad = tmp_path / "bad.yaml"
    bad.write_text(text)
    with pytest.raises(MachdynInputError, match="differ from the rule"):
        cement_mill_train(bad)


@pytest.fixture(scope="module")
def fig9():
    tr = cement_mill_train()
    _, x, lines = gear_train_vibration(tr, FS, 60.0, [{1: 0.6, 2: 0.3}, {1: 1.0, 2: 0.8},
                                                      {1: 0.5, 3: 0.35, 4: 0.3}],
                                       sideband_ratio=0.15, shaft_amplitudes={"f_out": 0.2},
                                       noise_rms=0.1, seed=5)
    d = diagnose_gear(x, tr.teeth, tr.shaft_hz[0], fs_hz=FS, n_harmonics=4, n_sidebands=1)
    return tr, d, injected_lines_named(d, lines)


def test_fig9_every_family_and_line_named(fig9):
    tr, d, named = fig9
    m = d.mesh.set_index("family")
    assert 3 in m.loc["GMF3", "harmonics_found"] and 4 in m.loc["GMF3", "harmonics_found"]
    assert {1, 2} <= set(m.loc["GMF2", "harmonics_found"]) and 2 in m.loc["GMF1", "harmonics_found"]
    assert m.loc["GMF3", "sideband_shafts"] == ["f_out", "f_s2"]
    missed = named[~named.named]
    assert list(missed.label) == ["GMF1×1"]          # the one exact coincidence, nothing else


def test_fig9_exact_coincidence_is_flagged_ambiguous(fig9):
    tr, d, named = fig9
    (z1, z2), (z3, _) = tr.teeth[0], tr.teeth[1]
    assert z2 == 4 * z3 - 1
    assert 4 * tr.mesh_hz[1] - tr.shaft_hz[1] == pytest.approx(tr.mesh_hz[0], rel=1e-12)
    p = d.peaks.iloc[int(np.argmin(np.abs(d.peaks.frequency_hz - tr.mesh_hz[0])))]
    assert p.ambiguous and {p.label, *[a.strip() for a in p.alternatives.split(",")]} >= \
        {"GMF1×1", "GMF2×4-1×f_s1"}


def test_fig1_pair_all_lines_named():
    pair = paper_pair_train()
    assert pair.mesh_hz == (575.0,) and pair.shaft_hz[1] == pytest.approx(25 * 23 / 36)
    _, x, lines = gear_train_vibration(pair, FS, 8.0, [{1: 1.0, 2: 0.5, 3: 0.25}], sideband_ratio=0.15,
                                       shaft_amplitudes={"f_in": 0.3, "f_out": 0.2}, noise_rms=0.1, seed=2)
    d = diagnose_gear(x, pair.teeth, 25.0, fs_hz=FS, n_harmonics=3, n_sidebands=1)
    named = injected_lines_named(d, lines)
    assert named.named.all(), named[~named.named]
    assert d.mesh.iloc[0].harmonics_found == [1, 2, 3]
