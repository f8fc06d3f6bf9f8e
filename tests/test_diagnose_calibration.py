"""Diagnosis stage 1, false-alarm calibration: on 20+ null recordings (model + noise +
non-synchronous interference + speed drift, no effect) the locate step raises no more false
alarms than its nominal rate allows; the calibration itself can fail (an effect in the
"null" is flagged inconsistent); the binomial bounds are exact.

Why "<= 3 of 20" at 5 %: X ~ B(20, 0.05) has P(X <= 2) = 0.9245 and P(X <= 3) = 0.9841, so
3 is the largest count consistent with the nominal rate at 95 % one-sided confidence; a
correctly calibrated detector fails this test with probability 1.6 %, and every seed is
fixed, so the outcome is reproducible.
"""
import numpy as np
import pytest
from scipy import stats

from machdyn.diagnose import (align_in_time, align_to_cycle, calibrate_false_alarms,
                              clopper_pearson, max_consistent_false_alarms,
                              synthetic_cycle_record)

F0 = 24.7
SPC = 128
ALPHA = 0.05


def _null_cycle_alignment(seed):
    """Null: model + white noise + a non-synchronous sine 1.5x the noise sigma (at 13.61
    orders) + +-5 % speed drift followed by the tach."""
    rec = synthetic_cycle_record(seed=seed, drift=0.05, n_cycles=150.4,
                                 interference_amplitude=1.5, interference_hz=13.61 * F0)
    return align_to_cycle(rec.recorded, rec.model_cycle, rec.fs_hz, tach=rec.tach,
                          samples_per_cycle=SPC, simulated_domain="cycle")


def test_binomial_bounds():
    # Clopper-Pearson with k = 0: upper bound solves (1 - p)**n = a/2 -> 1 - 0.025**(1/20)
    lo, hi = clopper_pearson(0, 20, 0.95)
    assert lo == 0.0 and hi == pytest.approx(1 - 0.025 ** (1 / 20), rel=1e-10)
    # k = n mirrors it
    assert clopper_pearson(20, 20, 0.95)[0] == pytest.approx(0.025 ** (1 / 20), rel=1e-10)
    # a k = 3 bound is the p where P(X >= 3 | p) = 0.025 (definition)
    lo3, hi3 = clopper_pearson(3, 20, 0.95)
    assert stats.binom.sf(2, 20, lo3) == pytest.approx(0.025, rel=1e-6)
    assert stats.binom.cdf(3, 20, hi3) == pytest.approx(0.025, rel=1e-6)
    assert max_consistent_false_alarms(20, 0.05, 0.95) == 3


def test_null_cycle_recordings_false_alarms_within_binomial_bound():
    cal = calibrate_false_alarms(_null_cycle_alignment, n_seeds=20, false_alarm_rate=ALPHA)
    assert cal.n_seeds == 20
    assert cal.max_consistent == 3
    assert cal.n_false_alarms <= 3, cal
    assert cal.consistent
    # the global p-values of null recordings are not skewed small: with a calibrated test
    # they are uniform, mean 0.5 (sd of a mean of 20: 0.065) -> above 0.3 (3 sd)
    assert cal.p_values.mean() > 0.3


@pytest.mark.slow  # ~25 s: make validate
def test_hardest_null_case_over_100_seeds_is_at_the_nominal_rate():
    # The 20-seed test above sits at 3/20, the binomial limit; 100 seeds resolve the rate:
    # measured 5/100 (and 20/400 = 5.0 %, Clopper-Pearson 3.1-7.6 %, in session 2).
    # B(100, 0.05): 9 is the largest count consistent with 5 % at 95 % one-sided confidence;
    # the interval must contain the nominal rate and the p-values must not be skewed small.
    cal = calibrate_false_alarms(_null_cycle_alignment, n_seeds=100, false_alarm_rate=ALPHA)
    assert cal.max_consistent == int(stats.binom.ppf(0.95, 100, ALPHA)) == 9
    assert cal.n_false_alarms <= 9, cal
    assert cal.interval[0] <= ALPHA <= cal.interval[1]
    # the p-values are valid at the other small levels too (a detector used at alpha = 0.01
    # or 0.10 keeps its rate): counts within the binomial 95 % bound of each level. (They
    # are NOT uniform near 1 -- the max statistic's p-values bunch below ~0.8, 200 seeds --
    # so their mean is not a valid check; only the lower tail matters for false alarms.)
    p = np.asarray(cal.p_values)
    for level in (0.01, 0.10, 0.20):
        assert np.sum(p <= level) <= stats.binom.ppf(0.95, 100, level), (level, np.sum(p <= level))


def test_model_run_to_run_scatter_enters_the_noise_floor():
    # the model itself is stochastic: 30 model cycles with white scatter sigma 0.6 per angle
    # sample; its mean carries noise sd 0.6/sqrt(30) = 0.11, 1.7x the recording's TSA noise
    # (0.77/sqrt(150) = 0.063). Accounting for it keeps the false alarms within the bound;
    # passing only the model's mean (as if it were deterministic) does not -- the check can fail.
    def make(seed, deterministic=False):
        rec = synthetic_cycle_record(seed=seed, n_cycles=150.3)
        sim = rec.model_cycle + np.random.default_rng(seed + 500).normal(0, 0.6, (30, SPC))
        if deterministic:
            sim = sim.mean(axis=0)
        return align_to_cycle(rec.recorded, sim, rec.fs_hz, speed_hz=F0, samples_per_cycle=SPC,
                              simulated_domain="cycle", estimate_offset=False)

    cal = calibrate_false_alarms(make, n_seeds=20, false_alarm_rate=ALPHA)
    assert cal.n_false_alarms <= cal.max_consistent == 3, cal
    wrong = calibrate_false_alarms(lambda s: make(s, True), n_seeds=10, false_alarm_rate=ALPHA)
    assert wrong.n_false_alarms >= 8 and not wrong.consistent


def test_calibration_flags_a_null_that_is_not_null():
    # the same generator with a hidden effect (SNR 0.3, 300 cycles) "alarms" nearly always:
    # the calibration reports it inconsistent with 5 %
    def make(seed):
        rec = synthetic_cycle_record(seed=seed, effect_amplitude=0.3, effect_order=40.0)
        return align_to_cycle(rec.recorded, rec.model_cycle, rec.fs_hz, speed_hz=F0,
                              samples_per_cycle=SPC, simulated_domain="cycle")

    cal = calibrate_false_alarms(make, n_seeds=10, false_alarm_rate=ALPHA)
    assert cal.n_false_alarms >= 9 and not cal.consistent
    assert cal.interval[0] > ALPHA


def test_null_time_records_false_alarms_within_binomial_bound():
    # no cycle: model + coloured noise (AR(1), rho 0.7) -- the phase-randomised surrogates
    # keep its spectrum
    from scipy.signal import lfilter
    fs, n = 1000.0, 8000
    t = np.arange(n) / fs
    model = np.sin(2 * np.pi * 3.1 * t)

    def make(seed):
        noise = lfilter([1.0], [1.0, -0.7], np.random.default_rng(seed).normal(size=n))
        return align_in_time(model + noise, model, fs)

    cal = calibrate_false_alarms(make, n_seeds=20, false_alarm_rate=ALPHA)
    assert cal.n_false_alarms <= 3, cal
