"""The polynomial (cubic, Duffing) spring of the core against exact answers.

* Static deflection under a constant force: the real root of ``k1 d + k2 d^2 + k3 d^3 = F``
  (``numpy.roots``), and the linearisation about that static state: the natural frequency
  ``sqrt((k1 + 2 k2 d + 3 k3 d^2) / m)`` (``machdyn.models.modal``).
* The undamped Duffing oscillator conserves ``m v^2/2 + k1 d^2/2 + k3 d^4/4``.
* Backbone: the free-vibration frequency at amplitude ``A`` against the exact period integral
  ``T = 4 int_0^A dx / sqrt(2 (V(A) - V(x)) / m)`` at a large amplitude, and the first-order
  Lindstedt-Poincare result (Nayfeh & Mook 1979, Eq. (4.1.17)) whose error against the
  exact period is second order in ``eps = k3 A^2 / k1``.
* FD kernel vs the solve_ivp reference on a forced, damped Duffing oscillator.
* Specialised kernel == generic kernel (bit for bit).
* Bad input (NaN coefficients) names the field.
"""
from __future__ import annotations

import textwrap

import numpy as np
import pytest
from scipy.integrate import quad

from machdyn.elements.nonlinear_spring import duffing_frequency_shift
from machdyn.errors import MachdynInputError
from machdyn.models import load_model, modal_analysis, simulate

M_KG, K1, K3 = 1.0, 1.0e4, 2.0e9          # omega0 = 100 rad/s; k3 (1 mm)^2 = 0.2 k1


def _model(tmp_path, *, k2=0.0, k3=K3, c=0.0, force=None, x0_mm=0.0, harmonic=None,
           name="duffing"):
    ext = ""
    if force is not None:
        ext = ("  - {id: push, type: external_force, on: x, law: {law: constant, "
               f"value: {{value: {force}, unit: N}}}}}}\n")
    if harmonic is not None:
        amp, f_hz = harmonic
        ext = ("  - {id: push, type: external_force, on: x, law: {law: harmonic, "
               f"amplitude: {{value: {amp}, unit: N}}, frequency: {{value: {f_hz}, unit: Hz}}}}}}\n")
    text = textwrap.dedent(f"""\
        model: {name}
        dofs:
          - {{id: x, mass: {{value: {M_KG}, unit: kg}}, position: {{value: {x0_mm}, unit: mm}}}}
        elements:
          - id: spring
            type: nonlinear_spring
            between: [ground, x]
            coefficients: {{values: [{K1}, {k2}, {k3}], force_unit: N, length_unit: m}}
            damping: {{value: {c}, unit: N*s/m}}
            stability_deflection: {{value: 3, unit: mm}}
        """) + ext
    p = tmp_path / f"{name}.yaml"
    p.write_text(text)
    return load_model(p)


def _cubic_root(k1, k2, k3, force):
    r = np.roots([k3, k2, k1, -force])
    return float(np.real(r[np.argmin(np.abs(np.imag(r)))]))


@pytest.mark.parametrize("k2, force", [(0.0, 30.0), (0.0, -30.0), (4.0e6, 30.0),
                                       (4.0e6, -30.0)])
def test_static_deflection_is_the_root_of_the_cubic(tmp_path, k2, force):
    c = 2 * 0.7 * np.sqrt(K1 * M_KG)                  # zeta = 0.7 at small amplitude
    model = _model(tmp_path, k2=k2, c=c, force=force)
    r = simulate(model, 0.6, dt_s=2e-5)               # every step (no decimation filter)
    d = _cubic_root(K1, k2, K3, force)
    assert abs(d) > 1.4e-3                            # well into the cubic range (k3 d^2 > 0.4 k1)
    assert r.coordinate("x")[-1] == pytest.approx(d, rel=1e-6)
    # the spring carries the force exactly at rest
    assert -r.force("spring")[-1] == pytest.approx(force, rel=1e-6)
    # linearised about the static state: the stiffened tangent
    f_hz = modal_analysis(model, at={"x": d}).frequencies_hz[0]
    assert f_hz == pytest.approx(np.sqrt((K1 + 2 * k2 * d + 3 * K3 * d * d) / M_KG) / (2 * np.pi),
                                 rel=1e-12)


def test_static_deflection_symmetric_without_k2_asymmetric_with(tmp_path):
    assert _cubic_root(K1, 0, K3, 30) == pytest.approx(-_cubic_root(K1, 0, K3, -30), rel=1e-12)
    assert abs(_cubic_root(K1, 4e6, K3, 30) + _cubic_root(K1, 4e6, K3, -30)) > 1e-4


def _exact_omega(m, k1, k3, amplitude):
    """Exact free-vibration angular frequency of m x'' + k1 x + k3 x^3 = 0 at amplitude A.

    ``x = A sin(phi)`` removes the endpoint singularity of the period integral:
    ``V(A) - V(A sin phi) = cos^2(phi) A^2 (k1/2 + k3 A^2 (1 + sin^2 phi) / 4)``.
    """
    def integrand(phi):
        s = np.sin(phi)
        return 1.0 / np.sqrt(2.0 / m * (0.5 * k1 + 0.25 * k3 * amplitude ** 2 * (1 + s * s)))
    period = 4.0 * quad(integrand, 0.0, np.pi / 2, epsabs=0, epsrel=1e-13)[0]
    return 2 * np.pi / period


def test_lindstedt_error_is_second_order_in_eps():
    om0 = np.sqrt(K1 / M_KG)
    errs = []
    for eps in (0.04, 0.02, 0.01):
        amp = np.sqrt(eps * K1 / K3)
        exact = _exact_omega(M_KG, K1, K3, amp)
        errs.append(abs(duffing_frequency_shift(om0, M_KG, K3, amp) - exact) / om0)
    # first order exact: the error is O(eps^2), the next term of the expansion being
    # -21/256 eps^2 (omega = omega0 (1 + 3/8 eps - 21/256 eps^2 + ...), Nayfeh & Mook 1979)
    assert errs[0] / errs[1] == pytest.approx(4.0, rel=0.06)
    assert errs[1] / errs[2] == pytest.approx(4.0, rel=0.03)
    assert errs[2] == pytest.approx(21 / 256 * 0.01 ** 2, rel=0.03)


def _zero_crossing_omega(t, x):
    i = np.flatnonzero((x[:-1] > 0) & (x[1:] <= 0))
    tc = t[i] - x[i] * (t[i + 1] - t[i]) / (x[i + 1] - x[i])
    return 2 * np.pi * (tc.size - 1) / (tc[-1] - tc[0])


def test_backbone_and_energy_at_large_amplitude(tmp_path):
    amp = 2.0e-3                                       # eps = k3 A^2 / k1 = 0.8: strongly nonlinear
    model = _model(tmp_path, x0_mm=amp * 1e3)
    r = simulate(model, 1.0, dt_s=1e-5)
    om = _zero_crossing_omega(r.time_s, r.coordinate("x"))
    exact = _exact_omega(M_KG, K1, K3, amp)
    assert exact / np.sqrt(K1 / M_KG) > 1.25               # a large shift ...
    assert om == pytest.approx(exact, rel=2e-4)            # ... reproduced by the kernel
    # the first-order formula is off by O(eps^2) here: the kernel is closer to the exact value
    assert abs(duffing_frequency_shift(np.sqrt(K1), M_KG, K3, amp) - exact) > 10 * abs(om - exact)
    # undamped: energy m v^2/2 + k1 x^2/2 + k3 x^4/4 conserved
    e0 = 0.5 * K1 * amp ** 2 + 0.25 * K3 * amp ** 4
    assert r.energy["potential"][0] == pytest.approx(e0, rel=1e-12)
    assert np.max(np.abs(r.energy_residual())) < 1e-5 * e0
    x, v = r.coordinate("x"), r.coordinate("x", "velocity")
    e = 0.5 * M_KG * v ** 2 + 0.5 * K1 * x ** 2 + 0.25 * K3 * x ** 4
    assert np.max(np.abs(e[5:] / e0 - 1)) < 2e-3          # the backward-difference velocity's O(dt)


def test_fd_matches_reference_on_a_forced_damped_duffing(tmp_path):
    model = _model(tmp_path, c=4.0, harmonic=(25.0, 14.0), k2=2e6)
    fd = simulate(model, 0.5, dt_s=5e-6, output_rate_hz=4000)
    ref = simulate(model, 0.5, dt_s=5e-6, output_rate_hz=4000, method="reference")
    a, b = fd.coordinate("x"), ref.coordinate("x")
    assert np.max(np.abs(b)) > 1.5e-3                     # the cubic matters (k3 x^2 > 0.4 k1)
    assert np.max(np.abs(a - b)) < 2e-3 * np.max(np.abs(b))
    # and the linear spring alone gives a clearly different answer (the check can fail)
    lin = simulate(_model(tmp_path, c=4.0, harmonic=(25.0, 14.0), k2=0.0, k3=0.0, name="lin"),
                   0.5, dt_s=5e-6, output_rate_hz=4000)
    assert np.max(np.abs(lin.coordinate("x") - b)) > 0.1 * np.max(np.abs(b))


@pytest.mark.slow          # compiles a new structure once (minutes on a loaded machine); the
# fast set's tests/test_specialise.py covers nonlinear_spring on demo_belt_cam_impact_2dof
def test_specialised_kernel_equals_generic(tmp_path):
    model = _model(tmp_path, c=4.0, harmonic=(25.0, 14.0), k2=2e6)
    gen = simulate(model, 0.05, dt_s=5e-6, kernel="generic")
    spe = simulate(model, 0.05, dt_s=5e-6, kernel="specialised")
    np.testing.assert_array_equal(gen.coordinate("x"), spe.coordinate("x"))
    np.testing.assert_array_equal(gen.force("spring"), spe.force("spring"))


@pytest.mark.parametrize("line, field", [
    ("coefficients: {values: [1.0e4, .nan, 2.0e9], force_unit: N, length_unit: m}",
     "elements[0].coefficients"),
    ("coefficients: {values: [1.0e4, 0, .inf], force_unit: N, length_unit: m}",
     "elements[0].coefficients"),
])
def test_bad_coefficients_name_the_field(tmp_path, line, field):
    p = tmp_path / "bad.yaml"
    p.write_text(textwrap.dedent(f"""\
        model: bad
        dofs:
          - {{id: x, mass: {{value: 1, unit: kg}}}}
        elements:
          - id: s
            type: nonlinear_spring
            between: [ground, x]
            {line}
        """))
    with pytest.raises(MachdynInputError) as exc:
        load_model(p)
    assert field in str(exc.value) and "bad.yaml" in str(exc.value), str(exc.value)
