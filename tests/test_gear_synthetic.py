"""machdyn.signal.gear_train_vibration: every injected line has exactly its stated amplitude.

Known answer: on a record holding an integer number of periods of every line, the least-squares
cos/sin projection at a line's frequency returns its amplitude exactly (orthogonality), and the
noise-free record's mean square is sum(A^2 / 2) (Parseval).
"""
import numpy as np
import pytest

from machdyn.errors import MachdynInputError
from machdyn.signal import gear_train, gear_train_vibration

FS, DUR = 4000.0, 36 * 4 / 25.0        # 5.76 s: whole periods of 25 Hz and 25*23/36 Hz


def _amplitude(t, x, f):
    a = np.column_stack([np.cos(2 * np.pi * f * t), np.sin(2 * np.pi * f * t)])
    c, *_ = np.linalg.lstsq(a, x, rcond=None)
    return float(np.hypot(*c))


def test_lines_and_amplitudes_exact():
    train = gear_train(25.0, [(23, 36)])
    t, x, lines = gear_train_vibration(train, FS, DUR, [{1: 1.0, 2: 0.5}], sideband_ratio=0.2,
                                       n_sidebands=2, shaft_amplitudes={"f_out": 0.3}, seed=3)
    labels = {ln.label: ln for ln in lines}
    assert labels["GMF1×1"].frequency_hz == 575.0 and labels["GMF1×2"].amplitude == 0.5
    assert labels["GMF1×1+2×f_in"].frequency_hz == pytest.approx(625.0)
    assert labels["GMF1×2-1×f_out"].amplitude == pytest.approx(0.5 * 0.2)
    assert labels["GMF1×1-2×f_out"].amplitude == pytest.approx(0.04)
    assert len(lines) == 2 * (1 + 2 * 2 * 2) + 1            # carriers, 8 sidebands each, f_out
    for ln in lines:
        assert _amplitude(t, x, ln.frequency_hz) == pytest.approx(ln.amplitude, abs=1e-9)
    assert np.mean(x ** 2) == pytest.approx(sum(ln.amplitude ** 2 / 2 for ln in lines), rel=1e-9)
    assert _amplitude(t, x, 3 * 575.0) < 1e-9               # a harmonic not listed is absent


def test_noise_level_and_seed():
    train = gear_train(25.0, [(23, 36)])
    _, x0, _ = gear_train_vibration(train, FS, DUR, [{1: 1.0}], seed=1)
    _, x1, _ = gear_train_vibration(train, FS, DUR, [{1: 1.0}], noise_rms=0.5, seed=1)
    assert np.std(x1 - x0) == pytest.approx(0.5, rel=0.02)
    _, x2, _ = gear_train_vibration(train, FS, DUR, [{1: 1.0}], noise_rms=0.5, seed=1)
    assert np.array_equal(x1, x2)


def test_bad_input():
    train = gear_train(25.0, [(23, 36)])
    with pytest.raises(MachdynInputError, match="fs/2"):
        gear_train_vibration(train, 1000.0, 1.0, [{1: 1.0}])
    with pytest.raises(MachdynInputError, match="one"):
        gear_train_vibration(train, FS, 1.0, [{1: 1.0}, {1: 1.0}])
    with pytest.raises(MachdynInputError, match="unknown shaft"):
        gear_train_vibration(train, FS, 1.0, [{1: 1.0}], shaft_amplitudes={"f_s1": 1.0})
