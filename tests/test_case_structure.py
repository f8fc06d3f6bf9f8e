"""Case structure of the virtual bench: exact FRF, FOH time response, bench case modes.

References are analytic (single-mode accelerance, impulse response of s^2/(s^2+2 zeta w s
+ w^2), half-power bandwidth) or the paper's own numbers (130-220 Hz band, Sec. 2.2;
275-290 Hz mechanism resonance, Sec. 3.2; 1-4 kHz vibrations, Sec. 3.2).
"""
import numpy as np
import pytest
from scipy.optimize import brentq

from machdyn.bench import CaseMode, CaseStructure, foh_frf_error_bound, load_bench_params
from machdyn.errors import MachdynInputError

# three modes over the range the bench uses (case band, panel mode, 1-4 kHz band)
MODES = [(150.0, 0.02, 30.0, {"a": 1.0, "b": 0.4}, {"acc": 1.0}),
         (700.0, 0.03, 20.0, {"a": 0.6, "b": -0.7}, {"acc": 0.8}),
         (2500.0, 0.02, 10.0, {"a": 0.3, "b": 0.5}, {"acc": -0.5})]


def _structure(modes=MODES):
    return CaseStructure([CaseMode(f, z, m, dict(i), dict(o)) for f, z, m, i, o in modes])


def _analytic_accelerance(f_hz, modes, inp="a", out="acc"):
    """sum_r psi_o psi_j / m_r * (-w^2) / (w_r^2 - w^2 + 2 i zeta w_r w): the definition."""
    w = 2 * np.pi * np.asarray(f_hz, dtype=float)
    h = np.zeros(w.shape, dtype=complex)
    for fr, z, m, i, o in modes:
        wr = 2 * np.pi * fr
        h += o[out] * i[inp] / m * (-w ** 2) / (wr ** 2 - w ** 2 + 2j * z * wr * w)
    return h


def _fit_sine(y, t, f):
    """Least-squares complex amplitude c with y ~ Re(c e^{i w t}) (any number of periods)."""
    w = 2 * np.pi * f
    basis = np.column_stack([np.cos(w * t), -np.sin(w * t)])
    re, im = np.linalg.lstsq(basis, y, rcond=None)[0]
    return complex(re, im)


def _steady_state_gain(cs, f, fs, settle_s=1.0, fit_s=0.2):
    n = int(round((settle_s + fit_s) * fs))
    t = np.arange(n) / fs
    force = np.cos(2 * np.pi * f * t)                # Re(1 * e^{iwt})
    acc = cs.response({"a": force, "b": np.zeros(n)}, fs)["acc"]
    m = t >= settle_s
    return _fit_sine(acc[m], t[m], f)


def test_frf_equals_modal_sum():
    # the library FRF against the defining modal sum (independent einsum-free code)
    cs = _structure()
    f = np.linspace(0.0, 4000.0, 801)
    np.testing.assert_allclose(cs.frf(f, output="acc", input="b"),
                               _analytic_accelerance(f, MODES, inp="b"), rtol=1e-12, atol=0)
    assert cs.frf([0.0], output="acc", input="a")[0] == 0   # static force -> no acceleration
    # mass line: high-frequency limit sum psi psi / m
    assert cs.mass_line()[0, 0] == pytest.approx(1 / 30 + 0.48 / 20 - 0.15 / 10, rel=1e-14)


@pytest.mark.parametrize("f_hz", [47.3, 149.1, 151.7, 433.9, 1210.3, 2488.7])
def test_sine_steady_state_matches_frf_within_foh_bound(f_hz):
    # Reference: exact H(f). The FOH response is exact for the piecewise-linear
    # interpolation of the sampled sine, whose fundamental is scaled by sinc^2(f dt);
    # leading-order deviation (1 - sinc^2(f dt)) |H(f) - H(inf)| (module docstring).
    # The leading-order term is the whole story: measured/bound = 0.993-1.004 at these
    # frequencies (next terms are O((f dt)^4) and image sums ~ (f dt)^2 |H(fs-f) - H(inf)|
    # with H flat above fs/2). Tolerance: error within [0.95, 1.05] x bound, +1e-7 |H| for
    # the residual transient (e^{-zeta w T} < 1e-8 after 1 s) and the fit. A ZOH or
    # bilinear discretisation (different error law) or a wrong bound fails.
    cs = _structure()
    fs = 20000.0
    h = _analytic_accelerance(f_hz, MODES)
    h_inf = cs.mass_line()[0, 0]
    bound = float(foh_frf_error_bound(h, h_inf, f_hz, fs))
    err = abs(_steady_state_gain(cs, f_hz, fs) - h)
    assert 0.95 * bound - 1e-7 * abs(h) <= err <= 1.05 * bound + 1e-7 * abs(h)


def test_foh_error_is_second_order_in_dt():
    # halving dt must divide the deviation from H(f) by ~4 (sinc^2 deficit ~ (pi f dt)^2/3);
    # tolerance +-10 % covers the next term (~(f dt)^4) and the fit
    cs = _structure()
    f = 151.7
    h = _analytic_accelerance(f, MODES)
    e1 = abs(_steady_state_gain(cs, f, 10000.0) - h)
    e2 = abs(_steady_state_gain(cs, f, 20000.0) - h)
    assert e1 / e2 == pytest.approx(4.0, rel=0.10)


def test_impulse_response_matches_sum_of_damped_sinusoids():
    # Reference: impulse response of m a = psi F filtered by s^2/(s^2 + 2 s w_r z + w_r^2)
    #   g(t) = A delta(t) - sum_r A_r e^{-s_r t} [2 s_r cos(wd t) + (w_r^2 - 2 s_r^2)/wd sin(wd t)]
    # with A_r = psi_o psi_j / m_r, s_r = zeta w_r. A unit-area force sample F = 1/dt is
    # a triangle of half-width dt under FOH, so for t >= 2 dt the sampled response is
    # g convolved with the triangle: g(t) + g''(t) dt^2/12 + O(dt^4). Tolerance per sample:
    # 1.5 x sum_r |A_r| w_r^3 e^{-s_r t} dt^2/12 (|g_r''| <= |A_r| w_r^3 e^{-s_r t}(1+O(zeta))).
    cs = _structure()
    fs = 51200.0
    dt = 1 / fs
    n, k0 = int(0.5 * fs), 10
    force = np.zeros(n)
    force[k0] = 1.0 / dt                                     # 1 N s impulse
    acc = cs.response({"a": force, "b": np.zeros(n)}, fs)["acc"]
    t = (np.arange(n) - k0) * dt
    g = np.zeros(n)
    tol = np.zeros(n)
    for fr, z, m, i, o in MODES:
        a_r = o["acc"] * i["a"] / m
        w = 2 * np.pi * fr
        s = z * w
        wd = w * np.sqrt(1 - z * z)
        g -= a_r * np.exp(-s * t) * (2 * s * np.cos(wd * t) + (w * w - 2 * s * s) / wd * np.sin(wd * t))
        tol += 1.5 * abs(a_r) * w ** 3 * np.exp(-s * t) * dt ** 2 / 12
    late = np.arange(n) >= k0 + 2
    assert np.all(np.abs(acc[late] - g[late]) <= tol[late] + 1e-12)
    assert np.all(acc[:k0] == 0)                              # causal
    # momentum: accelerance is 0 at DC, so the case velocity change integral(a dt)
    # returns to 0 once the ringing has decayed (e^{-s_1 * 0.5 s} = 8e-9): the direct
    # (mass-line) sample A/dt must balance the ringing
    a_direct = cs.mass_line()[0, 0]
    assert abs(acc.sum() * dt) < 1e-4 * abs(a_direct)
    assert acc[k0] * dt == pytest.approx(a_direct, rel=0.05)  # delta weight, O(w dt) error


def test_half_power_bandwidth_150hz_2pct():
    # Reference: half-power bandwidth of a single mode = 2 zeta f_n = 6 Hz (small-damping
    # result); for the accelerance |H|^2 = r^4/((1-r^2)^2+(2 zeta r)^2) the exact value
    # (brentq below) is 6.012 Hz, 0.2 % (O(zeta^2)) above. FRF sampled every 1 mHz and
    # the crossings linearly interpolated: error < 1e-3 Hz.
    zeta, fn = 0.02, 150.0
    cs = CaseStructure([CaseMode(fn, zeta, 1.0, {"a": 1.0}, {"acc": 1.0})])
    f = np.arange(140.0, 160.0, 0.001)
    p = np.abs(cs.frf(f, output="acc", input="a")) ** 2
    k = int(np.argmax(p))
    half = p[k] / 2
    lo = np.flatnonzero(p[:k] < half)[-1]
    hi = k + np.flatnonzero(p[k:] < half)[0]
    f1 = np.interp(half, p[lo:lo + 2], f[lo:lo + 2])
    f2 = np.interp(half, p[hi - 1:hi + 1][::-1], f[hi - 1:hi + 1][::-1])
    bw = f2 - f1

    def p2(r):
        return r ** 4 / ((1 - r * r) ** 2 + (2 * zeta * r) ** 2)

    r0 = f[k] / fn
    r1 = brentq(lambda r: p2(r) - p2(r0) / 2, 0.9, r0)
    r2 = brentq(lambda r: p2(r) - p2(r0) / 2, r0, 1.1)
    assert bw == pytest.approx((r2 - r1) * fn, abs=2e-3)
    assert bw == pytest.approx(2 * zeta * fn, rel=5e-3)       # 6 Hz, the textbook value


def test_static_start_gives_no_transient_for_a_preload():
    # a constant 100 N bearing preload gives zero case acceleration (H(0) = 0) when the
    # case starts in equilibrium; starting from rest it rings at the modes instead
    cs = _structure()
    fs = 20000.0
    pre = np.full(4000, 100.0)
    acc = cs.response({"a": pre, "b": pre}, fs)["acc"]
    assert np.max(np.abs(acc)) < 1e-9
    ring = cs.response({"a": pre, "b": pre}, fs, static_start=False)["acc"]
    assert np.max(np.abs(ring)) > 1.0


def test_bench_case_modes_follow_the_paper():
    # Sec. 2.2 / Fig. 3: case vibration high and backlash-sensitive in 130-220 Hz
    # -> >= 2 case modes there; Sec. 3.2: 275-290 Hz is a measured *mechanism* resonance
    # -> no case mode within 270-295 Hz; Sec. 3.2: 1-4 kHz vibrations -> one mode there.
    table = load_bench_params()
    cs = CaseStructure.from_params(table)
    f = cs.frequencies_hz
    assert np.count_nonzero((f >= 130) & (f <= 220)) >= 2
    assert not np.any((f >= 270) & (f <= 295))
    assert np.any((f >= 1000) & (f <= 4000))
    assert set(cs.input_names) == {"lever_pin", "guide"}       # >= 2 bearing forces
    assert cs.output_names == ("case",)
    assert all(table.is_reconstructed(s) for s in table)       # nothing passed off as paper data
    # both force paths are amplified in the 130-220 Hz band: the peak accelerance there
    # is >= 3x the largest one in the neighbouring 20-120 Hz and 230-600 Hz ranges
    # (bench values: 0.36 vs 0.075 lever pin, 0.13 vs 0.032 guide)
    band, outside = np.linspace(130, 220, 181), np.r_[np.linspace(20, 120, 201),
                                                      np.linspace(230, 600, 371)]
    for inp in cs.input_names:
        peak_in = np.max(np.abs(cs.frf(band, output="case", input=inp)))
        peak_out = np.max(np.abs(cs.frf(outside, output="case", input=inp)))
        assert peak_in >= 3 * peak_out


@pytest.mark.parametrize("kwargs, field", [
    (dict(frequency_hz=-1.0), "frequency_hz"),
    (dict(damping_ratio=1.0), "damping_ratio"),
    (dict(modal_mass_kg=0.0), "modal_mass_kg"),
    (dict(input_shape={}), "input_shape"),
])
def test_bad_mode_raises(kwargs, field):
    args = dict(frequency_hz=150.0, damping_ratio=0.02, modal_mass_kg=1.0,
                input_shape={"a": 1.0}, output_shape={"acc": 1.0})
    args.update(kwargs)
    with pytest.raises(MachdynInputError) as exc:
        CaseMode(**args)
    assert exc.value.field == field and exc.value.fix


def test_bad_forces_raise():
    cs = _structure()
    with pytest.raises(MachdynInputError, match="no force history for point"):
        cs.response({"a": np.zeros(10)}, 1000.0)
    bad = np.zeros(10)
    bad[3] = np.nan
    with pytest.raises(MachdynInputError, match="not finite at sample 3") as exc:
        cs.response({"a": bad, "b": np.zeros(10)}, 1000.0)
    assert exc.value.field == "forces.a"
    with pytest.raises(MachdynInputError, match="different lengths"):
        cs.response({"a": np.zeros(10), "b": np.zeros(11)}, 1000.0)
