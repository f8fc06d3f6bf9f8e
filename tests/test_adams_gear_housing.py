"""adams-gear Figs. 6-8 helpers: the paper's 0.5 ms output step folds 1150 / 1725 Hz to 850 / 275 Hz.

Known answer: three tones 575, 1150, 1725 Hz of amplitudes 1, 0.5, 0.25 sampled at 20 kHz on
whole periods: the fast spectrum reads each amplitude at its true frequency; the every-10th-sample
record (2 kHz) reads the same amplitudes at 575, 850 and 275 Hz.
"""
import numpy as np
import pytest

from machdyn.errors import MachdynInputError
from machdyn.studies.adams_gear import mesh_harmonic_lines, point_samples


def test_aliased_harmonics_known_answer():
    t = np.arange(0, 1.0, 1 / 20000.0)
    x = np.cos(2 * np.pi * 575 * t) + 0.5 * np.cos(2 * np.pi * 1150 * t + 1) + 0.25 * np.cos(2 * np.pi * 1725 * t)
    tab = mesh_harmonic_lines(t, x, 575.0, 3, 5e-4)
    assert list(tab.alias_hz) == [575.0, 850.0, 275.0]
    assert list(tab.aliased) == [False, True, True]
    assert np.allclose(tab.amplitude, [1.0, 0.5, 0.25], rtol=1e-3)
    assert np.allclose(tab.paper_amplitude, [1.0, 0.5, 0.25], rtol=1e-3)


def test_point_samples():
    t = np.arange(0, 0.01, 1e-4)
    tp, xp = point_samples(t, t * 2, 5e-4)
    assert np.allclose(np.diff(tp), 5e-4) and np.allclose(xp, 2 * tp)
    with pytest.raises(MachdynInputError, match="multiple"):
        point_samples(t, t, 3.3e-4)
