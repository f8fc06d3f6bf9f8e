"""The FD scheme's own stability limit on a linearised model (not the paper's rules).

References: the roots of the scheme's characteristic polynomial of one mode, written out by
hand (cubic with a backward-difference damper, ``np.roots``), the central-difference limit
``Omega dt = 2`` with a central-velocity damper (analytic: the root ``z = -1`` at
``4 - (Omega dt)^2 = 0``), and the compiled kernel itself (decays below, grows above).
"""
from __future__ import annotations

import numpy as np
import pytest

from machdyn.integrators.stability import (scheme_spectral_radius, scheme_time_step_limit,
                                           stable_time_step)
from machdyn.models.model import Dof, Element, Model

M, K = 1.0, 1.0e4
OMEGA = np.sqrt(K / M)


def oscillator(zeta, implicit):
    params = {"stiffness": K, "damping": 2.0 * zeta * OMEGA * M}
    if implicit:
        params["implicit_damping"] = True
    return Model(name="osc", dofs=(Dof("x1", "translational", M, 0.0, 0.0),),
                 elements=(Element("mount", "spring_damper", "ground", "x1", params),))


def cubic_limit(zeta):
    """Largest Omega dt with every root of z^3 - (2 - x^2 - 3 g) z^2 + (1 - 4 g) z + g in
    |z| <= 1, g = zeta x (the one-mode scheme with a backward-difference damper)."""
    for x in np.linspace(0.001, 2.5, 25000):
        g = zeta * x
        if np.max(np.abs(np.roots([1.0, -(2.0 - x * x - 3.0 * g), 1.0 - 4.0 * g, g]))) > 1 + 1e-9:
            return x
    return np.inf


@pytest.mark.parametrize("zeta, printed", [(0.0, 2.0), (0.1, 1.64), (0.3, 1.13), (0.5, 0.83)])
def test_explicit_damper_limit_is_the_characteristic_cubic(zeta, printed):
    lim = scheme_time_step_limit(oscillator(zeta, implicit=False), rel_tol=1e-5) * OMEGA
    assert lim == pytest.approx(cubic_limit(zeta), abs=2e-4)
    assert lim == pytest.approx(printed, abs=0.01)
    # the paper's rules sit far inside it
    assert stable_time_step(oscillator(zeta, implicit=False)).dt_max_s * OMEGA < 0.35 * lim


@pytest.mark.parametrize("zeta", [0.5, 5.0, 500.0])
def test_implicit_damper_leaves_the_central_difference_limit_of_two(zeta):
    lim = scheme_time_step_limit(oscillator(zeta, implicit=True), rel_tol=1e-6) * OMEGA
    assert lim == pytest.approx(2.0, abs=1e-4)   # (|z| = 1 + 1e-7 allowed: both roots near the circle at large zeta)


def test_spectral_radius_matches_the_compiled_kernel_on_either_side_of_the_limit():
    from machdyn.integrators.fd_kernel import (channel_count, fd_kernel, implicit_damping_matrix,
                                               work_buffer)
    zeta = 0.3
    model = oscillator(zeta, implicit=False)
    cm = model.compile()
    lim = scheme_time_step_limit(model, rel_tol=1e-5)
    Mm, Km, Cm = np.array([[M]]), np.array([[K]]), np.array([[2 * zeta * OMEGA * M]])
    for f, grows in ((0.97, False), (1.03, True)):
        dt = f * lim
        assert (scheme_spectral_radius(Mm, Km, Cm, np.zeros((1, 1)), dt) > 1.0) == grows
        n = 4000
        out = np.zeros((n, channel_count(1, 0, 1, 0)))
        fd_kernel(dt, n, 1, cm.mass, np.array([1e-3]), np.zeros(1), np.zeros((0, n + 1)),
                  np.zeros((0, n + 1)), np.zeros((0, n + 1)), np.zeros((0, n + 1)), *cm.fd_arrays,
                  implicit_damping_matrix(cm.mass, cm.imp_ab, cm.imp_c, cm.imp_dofs, dt),
                  out, work_buffer(1, 0, 1, 0, 0))
        assert (not np.all(np.abs(out[-200:, 0]) <= 1.0)) == grows
