"""The explicit FD kernel and the solve_ivp reference: order, agreement, energy, stick,
stability rule, decimation, no recompilation."""
from pathlib import Path

import numpy as np
import pytest
import yaml

from machdyn.errors import MachdynInputError
from machdyn.integrators import decimation_response
from machdyn.integrators.fd_kernel import fd_kernel
from machdyn.models import load_model, simulate, stable_time_step
from machdyn.models.laws import ConstantLaw

ROOT = Path(__file__).resolve().parents[1]
OSC = ROOT / "params" / "models" / "demo_oscillator_1dof.yaml"
GAP = ROOT / "params" / "models" / "demo_gap_friction_2dof.yaml"


def exact_base_excited(t, m, k, c, amp, f_hz):
    """Exact x(t) of m x'' + c (x' - x0') + k (x - x0) = 0, x0 = A sin(w t), x(0) = x'(0) = 0."""
    w = 2 * np.pi * f_hz
    h = (k + 1j * c * w) * amp / (k - m * w * w + 1j * c * w)
    xp = np.imag(h * np.exp(1j * w * t))
    xp0 = np.imag(h)
    vp0 = np.imag(1j * w * h)
    wn = np.sqrt(k / m)
    z = c / (2 * np.sqrt(k * m))
    wd = wn * np.sqrt(1 - z * z)
    c1 = -xp0
    c2 = (-vp0 + z * wn * c1) / wd
    return xp + np.exp(-z * wn * t) * (c1 * np.cos(wd * t) + c2 * np.sin(wd * t))


def test_fd_converges_with_order_two_to_the_exact_solution():
    # smooth model (no gap, no friction): m = 1 kg, k = 1e4 N/m, c = 5 N s/m, A = 1 mm, 7.3 Hz
    m = load_model(OSC)
    lim = stable_time_step(m)
    errors = []
    steps = [lim.dt_max_s / 4, lim.dt_max_s / 8, lim.dt_max_s / 16]
    for dt in steps:
        r = simulate(m, 1.0, dt_s=dt)
        exact = exact_base_excited(r.time_s, 1.0, 1e4, 5.0, 1e-3, 7.3)
        errors.append(np.max(np.abs(r.coordinate("x1") - exact)))
    orders = np.log2(np.array(errors[:-1]) / np.array(errors[1:]))
    # second-order scheme (backward-difference velocity O(dt^2), central acceleration O(dt^2)):
    # measured order within 0.2 of 2 once in the asymptotic range
    assert np.all(np.abs(orders - 2.0) < 0.2), orders


def test_reference_matches_exact_solution():
    m = load_model(OSC)
    r = simulate(m, 1.0, dt_s=1e-3, method="reference", rtol=1e-10)
    exact = exact_base_excited(r.time_s, 1.0, 1e4, 5.0, 1e-3, 7.3)
    # tight solve_ivp: 1e-6 of the amplitude is far above its tolerance, far below FD errors
    assert np.max(np.abs(r.coordinate("x1") - exact)) < 1e-6 * np.max(np.abs(exact))


def test_fd_and_reference_agree_on_gap_hertz_squeeze_friction_model():
    # all non-linearities of paper 1 in a 2-dof demo. Accelerations jump at every friction
    # reversal (2 (mu N + Fls)/m = 12 m/s^2 here, 2.7 % of max|a|), and a jump's sample
    # timing differs by O(dt) between the methods, so point samples never agree better than
    # the jump; both are compared at a 10 kHz output rate through the same anti-alias
    # decimation (block mean + FIR), which turns a timing error into an O(dt) error.
    # Measured over 0.13 s: 0.94 % at dt = 2.8 us (dt_max/10); bound 1.5 % over 0.05 s.
    m = load_model(GAP)
    dt = 1 / (10000.0 * 36)
    fd = simulate(m, 0.05, dt_s=dt, output_rate_hz=10000.0)
    ref = simulate(m, 0.05, dt_s=dt, output_rate_hz=10000.0, method="reference", rtol=1e-8)
    a_fd, a_ref = fd.coordinate("x2", "acceleration"), ref.coordinate("x2", "acceleration")
    assert np.max(np.abs(a_fd - a_ref)) / np.max(np.abs(a_ref)) < 0.015
    # both see the same stick phases (fraction of samples stuck within 2 %)
    assert abs(fd.state("slide_friction").mean() - ref.state("slide_friction").mean()) < 0.02


def test_energy_balance_fd_and_reference():
    # E(t) - E(0) = W_in - D + W_par. Reference integrates the work terms as states (tolerance
    # 1e-8 relative): residual < 1e-6 of the input work. FD (O(dt^2) scheme, trapezoidal power
    # integration, impacts): measured 0.28 % at the automatic step -> bound 1 %.
    m = load_model(GAP)
    fd = simulate(m, 0.25)
    scale = np.max(np.abs(fd.energy["input_work"]))
    assert scale > 0.1  # the input does real work (J)
    assert np.max(np.abs(fd.energy_residual())) < 0.01 * scale
    assert fd.energy["dissipated"][-1] > 0.5 * scale  # damping, squeeze, friction dissipate
    ref = simulate(m, 0.05, dt_s=2e-5, method="reference", rtol=1e-8)
    assert np.max(np.abs(ref.energy_residual())) < 1e-6 * np.max(np.abs(ref.energy["input_work"]))


def test_free_vibration_conserves_energy_with_input_frozen():
    # no damping, no friction, input frozen: E = const. FD: the central-difference scheme
    # conserves a modified energy; E computed with the backward-difference velocity
    # fluctuates by O((W dt)^2): bounded by (W_max dt)^2 (6 % at the automatic step, measured
    # 3.4 %) and shrinking ~dt^2 (at dt/4 below 1/8 of it). Reference (LSODA, rtol 1e-10 per
    # step, ~1e4 steps with contact kinks): measured 1.5e-7, bound 1e-6.
    m = load_model(GAP).without_element("slide_friction")
    m = m.with_params("cam_contact", damping_q=None, squeeze_film=None)
    m = m.with_params("rod", damping_q=None, stiffness=5.0e6)  # constant k: no parametric work
    import dataclasses
    m = dataclasses.replace(m, inputs=(dataclasses.replace(m.inputs[0], law=ConstantLaw(0.0)),))
    m = m.with_params("x1", position=80e-6)  # inside contact: penetration 55 um
    lim = stable_time_step(m)
    dt = lim.dt_max_s * 0.8
    fluct = []
    for step in (dt, dt / 4):
        fd = simulate(m, 0.05, dt_s=step)
        e = fd.energy["kinetic"] + fd.energy["potential"]
        assert e[0] > 0 and np.all(fd.energy["input_work"] == 0.0)
        fluct.append(np.max(np.abs(e - e[0])) / e[0])
    assert fluct[0] < (lim.omega_max_rad_s * dt) ** 2
    assert fluct[1] < fluct[0] / 8
    ref = simulate(m, 0.02, dt_s=1e-5, method="reference", rtol=1e-10)
    e = ref.energy["kinetic"] + ref.energy["potential"]
    assert np.max(np.abs(e - e[0])) < 1e-6 * e[0]


def _dwell_model(tmp_path):
    # slider on ground friction driven through a spring by a rise-dwell-return-dwell law
    th = np.linspace(0.0, 360.0, 721)
    lift = np.zeros_like(th)
    for a0, sgn in ((0.0, 1.0), (180.0, -1.0)):
        s = np.clip((th - a0) / 90.0, 0.0, 1.0)
        seg = s - np.sin(2 * np.pi * s) / (2 * np.pi)  # cycloidal, zero v and a at ends
        lift = lift + sgn * 10.0 * seg * ((th >= a0) if a0 == 0 else (th >= a0))
    lift[-1] = lift[0]
    doc = {"model": "dwell", "dofs": [{"id": "x1", "mass": {"value": 0.5, "unit": "kg"}}],
           "inputs": [{"id": "x0", "motion": {
               "law": "cam_table", "angle": {"values": th.tolist(), "unit": "deg"},
               "values": {"values": lift.tolist(), "unit": "mm"},
               "speed": {"value": 300, "unit": "rpm"}}}],
           "elements": [
               {"id": "spring", "type": "spring_damper", "between": ["x0", "x1"],
                "stiffness": {"value": 2.0e5, "unit": "N/m"},
                "damping": {"value": 20.0, "unit": "N*s/m"}},
               {"id": "fric", "type": "coulomb_friction", "between": ["ground", "x1"],
                "mu": 0.3, "normal_force": {"value": 100.0, "unit": "N"},
                "seal_force": {"value": 20.0, "unit": "N"}}]}
    p = tmp_path / "dwell.yaml"
    p.write_text(yaml.safe_dump(doc))
    return load_model(p)


def test_stick_through_every_dwell_at_largest_allowed_step(tmp_path):
    m = _dwell_model(tmp_path)
    lim = stable_time_step(m)
    r = simulate(m, 0.4, dt_s=lim.dt_max_s)  # two revolutions of 0.2 s at the largest step
    v = r.coordinate("x1", "velocity")
    x0v = r.coordinate("x0", "velocity")
    theta = np.mod(r.time_s * 300 / 60 * 360.0, 360.0)
    dwell = ((theta > 90) & (theta < 180)) | (theta > 270)
    # in the second half of each dwell the slider is stuck: velocity exactly 0
    late = dwell & (((theta > 135) & (theta < 180)) | (theta > 315))
    assert np.all(np.abs(x0v[late]) < 1e-6)
    # eps = 1e-9 m/s: far below the slider's speeds (~0.3 m/s), far above the rounding noise
    # of a backward difference of stuck positions (~1e-15 m/s)
    eps = 1e-9
    assert np.max(np.abs(v[late])) < eps
    assert np.all(r.state("fric")[late] == 1.0)
    # no velocity sign reversal anywhere in a dwell: signs change only through v = 0 (stick)
    s = np.where(np.abs(v) < eps, 0.0, np.sign(v))
    flips = (s[1:] * s[:-1] < 0) & dwell[1:]
    assert flips.sum() == 0
    # the member did move (rise/return) and stuck: not a trivially-stuck model
    assert np.max(np.abs(v)) > 0.1 and r.state("fric").mean() > 0.2


def test_stability_rule_refuses_too_large_step_with_safe_value():
    m = load_model(GAP)
    lim = stable_time_step(m)
    with pytest.raises(MachdynInputError) as exc:
        simulate(m, 0.01, dt_s=1.01 * lim.dt_max_s)
    assert f"dt_s <= {lim.dt_max_s:.6g}" in str(exc.value) and "largest safe" in str(exc.value)
    # the stiffness rule uses the stiffest state: rib 40 MN/m on 0.4 kg plus the rod
    assert lim.omega_max_rad_s > np.sqrt(40e6 / 0.4)


def test_paper_rules_bound_the_spectral_radius_of_the_scheme():
    # 1-dof recurrence of the scheme: w+ = (2 - a - 1.5 b) w + (2 b - 1) w- - 0.5 b w--,
    # a = (W dt)^2, b = c dt / m. Inside the paper's rules (W dt <= 0.31, b <= 0.25) every
    # root has |z| <= 1; the explicit scheme does become unstable beyond W dt = 2.
    def rho(a, b):
        return np.max(np.abs(np.roots([1.0, -(2 - a - 1.5 * b), 1 - 2 * b, 0.5 * b])))
    for wdt in np.linspace(0.0, 0.31, 12):
        for b in np.linspace(0.0, 0.25, 11):
            assert rho(wdt ** 2, b) <= 1.0 + 1e-9
    assert rho(2.05 ** 2, 0.0) > 1.01


def test_decimation_response_matches_the_documented_filter():
    # a harmonic input channel goes through block average + FIR: its amplitude at the output
    # equals decimation_response(f) (passband), and a tone above the output Nyquist is
    # attenuated as documented instead of aliasing at full amplitude.
    m = load_model(OSC)
    fs = 2000.0
    for f_hz, expect_pass in ((137.3, True), (1630.7, False)):
        import dataclasses
        from machdyn.models.laws import HarmonicLaw
        mm = dataclasses.replace(m, inputs=(dataclasses.replace(
            m.inputs[0], law=HarmonicLaw(1e-3, f_hz)),))
        r = simulate(mm, 0.5, dt_s=1 / (fs * 40), output_rate_hz=fs)
        assert r.info["block"] == 10 and r.info["fir_factor"] == 4
        x = r.coordinate("x0")[20:-20]  # leave the FIR edge samples out
        amp = np.sqrt(2) * np.std(x)
        h = decimation_response(f_hz, r.info["dt_s"], 10, 4)
        if expect_pass:
            assert amp == pytest.approx(1e-3 * h, rel=0.01) and h > 0.95
        else:
            assert amp < 0.01 * 1e-3 and h < 0.01


def test_one_kernel_specialisation_for_different_models():
    # a new model and an edited model are new array values of the same types: the numba
    # dispatcher keeps a single signature (no recompilation)
    simulate(load_model(OSC), 0.01)
    m = load_model(GAP)
    simulate(m, 0.01)
    simulate(m.with_params("cam_contact", clearance_total=120e-6).without_element("slide_friction"),
             0.01)
    assert len(fd_kernel.signatures) == 1


def _characteristic_limit(zeta):
    """Largest Omega dt for which the scheme's characteristic cubic of one mode (stiffness
    Omega^2, damping 2 zeta Omega, backward-difference velocity) has all roots in |z| <= 1."""
    xs = np.linspace(0.01, 2.5, 2500)
    for x in xs:
        g = zeta * x
        if np.max(np.abs(np.roots([1.0, -(2.0 - x * x - 3.0 * g), 1.0 - 4.0 * g, g]))) > 1 + 1e-9:
            return x
    return np.inf


@pytest.mark.parametrize("zeta, limit", [(0.0, 2.0), (0.1, 1.64), (0.3, 1.13), (0.5, 0.83)])
def test_fd_stability_limit_of_a_damped_mode(zeta, limit):
    # the real explicit limit of the kernel's scheme for one damped mode: the compiled
    # kernel (free vibration of the 1-dof demo, base held) decays just below the limit of
    # the characteristic roots and grows just above it; the paper's rules (0.31 / Omega and
    # 0.25 / (2 zeta Omega)) lie far inside it (paper 1's model: zeta = 0.30 for its top mode,
    # Omega dt = 0.17 at the automatic 16.7 us step, the scheme's limit 1.13): its step is
    # set by accuracy, not stability (benchmarks/README.md).
    from machdyn.integrators.fd_kernel import channel_count, implicit_damping_matrix, work_buffer
    assert _characteristic_limit(zeta) == pytest.approx(limit, abs=0.01)
    k, m = 1.0e4, 1.0
    om = np.sqrt(k / m)
    model = load_model(OSC).with_params("base_spring", damping=2 * zeta * om * m)
    model = model.with_input("x0", ConstantLaw(0.0))
    cm = model.compile()
    rule = min(0.31, 0.25 / (2 * zeta) if zeta > 0 else np.inf)
    assert rule < 0.35 * limit
    for x, grows in ((0.97 * limit, False), (1.03 * limit, True)):
        dt = x / om
        n = 4000
        xin, vin = np.zeros((1, n + 1)), np.zeros((1, n + 1))
        out = np.zeros((n, channel_count(1, 0, 1, 1)))
        w0 = np.array([1e-3])
        fd_kernel(dt, n, 1, cm.mass, w0, np.zeros(1), xin, vin, np.zeros_like(xin),
                  np.zeros((0, n + 1)), *cm.fd_arrays,
                  implicit_damping_matrix(cm.mass, cm.imp_ab, cm.imp_c, cm.imp_dofs, dt),
                  out, work_buffer(1, 0, 1, 1, 0))
        grew = not np.all(np.abs(out[-200:, 0]) <= 1.0)   # 1000x the initial 1 mm (or inf/nan)
        assert grew == grows, (zeta, x, out[-1, 0])
