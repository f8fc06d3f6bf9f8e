"""Each element function against its closed form (Eqs. (1)-(3), Dalpiaz & Maggiore 1992)."""

import numpy as np
import pytest
from scipy.integrate import quad
from scipy.optimize import brentq

from machdyn.elements import (coulomb_step_force, gap_contact_force, gap_penetration,
                              hertz_series_force, series_force_deflection_table,
                              squeeze_film_damping, squeeze_gap_damping)
from machdyn.elements._tables import build_tables, table_integral, table_lookup
from machdyn.paths import resolve


def test_gap_penetration_and_force_follow_eq3_piecewise():
    # Eq. (3): Fe1 = -k1(u + g/2) for u < -g/2, 0 inside, -k1(u - g/2) for u > g/2
    g, k, c = 60e-6, 2.0e7, 0.0
    for u, expected in ((-100e-6, -k * (-100e-6 + 30e-6)), (-29.9e-6, 0.0), (0.0, 0.0),
                        (29.9e-6, 0.0), (45e-6, -k * (45e-6 - 30e-6))):
        assert gap_contact_force(u, 0.0, g, k, c) == pytest.approx(expected, rel=1e-12, abs=1e-12)
    assert gap_penetration(31e-6, g) == pytest.approx(1e-6, rel=1e-9)
    # damper acts only in contact: open gap with velocity gives zero force
    assert gap_contact_force(0.0, 3.0, g, k, 50.0) == 0.0
    assert gap_contact_force(40e-6, 3.0, g, k, 50.0) == pytest.approx(-k * 10e-6 - 150.0)


def test_squeeze_film_eq1_value_and_floor():
    # Eq. (1): c' = 12 eta b (d/(4h))^1.5; eta 0.1 Pa s, b 13.2 mm, d 32 mm, h 10 um
    eta, b, d = 0.1, 13.2e-3, 32e-3
    expected = 12 * eta * b * (d / (4 * 10e-6)) ** 1.5
    assert squeeze_film_damping(10e-6, eta, b, d, 1e-6) == pytest.approx(expected, rel=1e-12)
    # below the floor h_min the coefficient is held at c(h_min)
    assert squeeze_film_damping(1e-9, eta, b, d, 1e-6) == pytest.approx(
        12 * eta * b * (d / 4e-6) ** 1.5, rel=1e-12)
    # c ~ h^-3/2: halving h multiplies c by 2^1.5
    assert squeeze_film_damping(5e-6, eta, b, d, 1e-7) / squeeze_film_damping(
        10e-6, eta, b, d, 1e-7) == pytest.approx(2 ** 1.5, rel=1e-12)


def test_squeeze_gap_uses_approached_side_and_reduction_scales():
    eta, b, d, g = 0.1, 13.2e-3, 32e-3, 100e-6
    i = 0.85
    # u = +20 um moving +: approached side has h = g/2 - u = 30 um (model) -> h' = 30/i um
    c = squeeze_gap_damping(20e-6, 1.0, g, eta, b, d, 1e-7, i, 1 / i ** 2)
    assert c == pytest.approx(squeeze_film_damping(30e-6 / i, eta, b, d, 1e-7) / i ** 2, rel=1e-12)
    # moving - : approached side h = u + g/2 = 70 um
    c = squeeze_gap_damping(20e-6, -1.0, g, eta, b, d, 1e-7, i, 1 / i ** 2)
    assert c == pytest.approx(squeeze_film_damping(70e-6 / i, eta, b, d, 1e-7) / i ** 2, rel=1e-12)


def test_hertz_series_matches_root_of_deflection_split():
    # total deflection d = (F/K)^(2/3) + F/k_r; solve for F independently with brentq
    K, kr = 8.0e9, 5.0e7  # N/m^1.5, N/m
    for d in (1e-8, 1e-6, 2e-5, 1e-4):
        f_ref = brentq(lambda f: (f / K) ** (2 / 3) + f / kr - d, 0.0, kr * d)
        f, kt, en = hertz_series_force(d, K, kr)
        assert f == pytest.approx(f_ref, rel=1e-10)
        # energy = integral of F over the total deflection (quadrature of the inverse)
        en_ref = quad(lambda x: hertz_series_force(x, K, kr)[0], 0.0, d, epsabs=0, epsrel=1e-10)[0]
        assert en == pytest.approx(en_ref, rel=1e-7)
        # tangent = dF/dd by central difference
        h = d * 1e-5
        num = (hertz_series_force(d + h, K, kr)[0] - hertz_series_force(d - h, K, kr)[0]) / (2 * h)
        assert kt == pytest.approx(num, rel=1e-6)
    # series stiffness is always below the rib stiffness
    assert hertz_series_force(1e-4, K, kr)[1] < kr


def test_series_force_deflection_table_of_constant_stiffness_is_series_spring():
    # constant k_h in series with k_r: d = F (1/k_h + 1/k_r) exactly
    f = np.linspace(0, 1000.0, 5)
    d, ff = series_force_deflection_table(f, np.full(5, 2e8), 5e7)
    np.testing.assert_allclose(d, f * (1 / 2e8 + 1 / 5e7), rtol=1e-13)


def test_table_lookup_and_exact_integral():
    x = np.array([0.0, 1.0, 3.0])
    y = np.array([1.0, 3.0, 2.0])
    off, ln, tx, ty, tz, tm = build_tables([(x, y, 0), (x, y, 1)])
    assert table_lookup(0, 2.0, off, ln, tx, ty, tm) == pytest.approx((2.5, -0.5))
    assert table_lookup(0, 5.0, off, ln, tx, ty, tm) == pytest.approx((2.0, 0.0))  # held
    assert table_lookup(1, 5.0, off, ln, tx, ty, tm) == pytest.approx((1.0, -0.5))  # extrapolated
    # integral of the piecewise-linear y from 0 to 2: 2 (trapezoid 0..1) + 2.75 (1..2)
    assert table_integral(0, 2.0, off, ln, tx, ty, tz, tm) == pytest.approx(2.0 + 2.75, rel=1e-14)
    # held table integrates the held end value outside
    assert table_integral(0, 4.0, off, ln, tx, ty, tz, tm) == pytest.approx(2 + 5.0 + 2.0, rel=1e-14)


def test_coulomb_step_force_sticks_only_within_capacity():
    gain = 1.5e-5 / 2.0  # 1.5 dt/m, dt = 1e-5 s, m = 2 kg
    cap = 10.0
    # slow free velocity: the holding force is within capacity -> stick, v_next = 0
    f, st = coulomb_step_force(1e-5, gain, cap)
    assert st == 1 and 1e-5 + gain * f == pytest.approx(0.0, abs=1e-18)
    # fast slip: kinetic force -sign(v) cap
    assert coulomb_step_force(0.2, gain, cap) == (-cap, 0)
    assert coulomb_step_force(-0.2, gain, cap) == (cap, 0)


def test_power_law_contact_in_series_matches_root_for_palmgren_exponent():
    # Palmgren line contact n = 1/0.9: d = (F/K)^(1/n) + F/k_r solved independently
    from machdyn.elements.hertz import palmgren_line_deflection
    n = 1 / 0.9
    d1 = palmgren_line_deflection(1000.0, 13.2e-3)
    # Palmgren: 3.84e-5 * 1000^0.9 / 13.2^0.8 mm = 2.443 um
    assert d1 == pytest.approx(2.4427e-6, rel=1e-4)
    K, kr = 1000.0 / d1 ** n, 5.0e7
    for d in (1e-7, 5e-6, 4e-5):
        f_ref = brentq(lambda f: (f / K) ** (1 / n) + f / kr - d, 0.0, kr * d)
        f, kt, en = hertz_series_force(d, K, kr, n)
        assert f == pytest.approx(f_ref, rel=1e-10)
        en_ref = quad(lambda x: hertz_series_force(x, K, kr, n)[0], 0.0, d, epsrel=1e-10)[0]
        assert en == pytest.approx(en_ref, rel=1e-7)


def _series_root_50_digits(d, K, kr, n):
    """(F, dF/dd, energy) of the power-law contact in series with a rib, to 50 digits:
    Newton on h + (K/kr) h^n = d in decimal arithmetic (an independent second method)."""
    from decimal import Decimal, localcontext
    with localcontext() as ctx:
        ctx.prec = 50
        d, K, kr, n = Decimal(d), Decimal(K), Decimal(kr), Decimal(n)
        a = K / kr
        h = min(d, (d / a) ** (1 / n))
        for _ in range(200):
            step = (h + a * h ** n - d) / (1 + n * a * h ** (n - 1))
            h -= step
            if abs(step) < h * Decimal("1e-45"):
                break
        f = K * h ** n
        kh = n * K * h ** (n - 1)
        return (float(f), float(1 / (1 / kh + 1 / kr)),
                float(f * h / (n + 1) + f * f / (2 * kr)))


@pytest.mark.parametrize("K, kr, n", [
    (2.4246e9, 6.92e7, 1.11111111111),   # paper 1's cam-roller line contact (reduced)
    (8.0e9, 5.0e7, 1.5), (1e9, 1e9, 1.5), (1e12, 1e7, 1.5),  # Hertz point, rib- to contact-soft
    (1e8, 1e9, 1 / 0.9), (1e10, 1e8, 2.0), (5e9, 5e7, 1.0)])
def test_hertz_series_force_to_round_off_against_50_digit_root(K, kr, n):
    # forces from 1 uN to 100 kN: the solve is exact to round-off (a few ulp), not 1e-10
    forces = np.concatenate([np.geomspace(1e-6, 1e5, 23), np.linspace(10.0, 1500.0, 7)])
    for force in forces:
        d = (force / K) ** (1 / n) + force / kr
        ref = _series_root_50_digits(d, K, kr, n)
        got = hertz_series_force(d, K, kr, n)
        for g, r in zip(got, ref):
            assert g == pytest.approx(r, rel=4e-15, abs=0.0), (force, got, ref)


@pytest.mark.parametrize("K, kr, n", [
    (2.4246e9, 6.92e7, 1.11111111111), (8.0e9, 5.0e7, 1.5), (1e12, 1e7, 1.5), (1e10, 1e8, 2.0)])
def test_tabulated_start_gives_the_root_to_round_off(K, kr, n):
    # the solve from the nearest node of a root table (no power) against the 50-digit root,
    # inside the table and outside it (solved from scratch there)
    from machdyn.elements.hertz import (NODES_PER_OCTAVE, hertz_series_force_tabulated,
                                        series_node_index, series_root_nodes)
    nodes = series_root_nodes(K, kr, n, d_min_m=1e-10, d_max_m=1e-3)
    d_nodes, h_nodes, s_nodes = nodes
    # the nodes are exact roots and evenly spaced in each binade's mantissa
    np.testing.assert_allclose(h_nodes + K / kr * h_nodes ** n, d_nodes, rtol=1e-15, atol=0)
    assert np.max(np.diff(np.log2(d_nodes))) <= 1.0 / (NODES_PER_OCTAVE / 2) + 1e-12
    forces = np.concatenate([np.geomspace(1e-6, 1e5, 23), np.linspace(10.0, 1500.0, 7)])
    for force in forces:
        d = (force / K) ** (1 / n) + force / kr
        j = series_node_index(d, d_nodes[0], d_nodes.size)
        if j >= 0:   # the nearest node: within 1/(2 N) of d
            assert abs(d_nodes[j] / d - 1) <= 1.0 / (2 * NODES_PER_OCTAVE) + 1e-12
        ref = _series_root_50_digits(d, K, kr, n)
        got = hertz_series_force_tabulated(d, K, kr, n, *nodes)
        for g, r in zip(got, ref):
            assert g == pytest.approx(r, rel=4e-15, abs=0.0), (force, j, got, ref)


def _paper1_contact_state(cm, e, deflection_m):
    """Positions/inputs/velocities at which element ``e`` (cam_roller: input x0 -> dof x1)
    is closed by ``deflection_m`` beyond its half clearance, at rest (no damping force)."""
    from machdyn.elements import base as B
    w = cm.w_init.copy()
    v = np.zeros_like(w)
    xin, vin = np.zeros(len(cm.model.inputs)), np.zeros(len(cm.model.inputs))
    assert cm.ea_kind[e] == B.END_INPUT and cm.eb_kind[e] == B.END_DOF
    w[cm.eb_idx[e]] = 0.5 * cm.el_fp[e, B.FP_GAP] + deflection_m
    return w, v, xin, vin


def test_kernels_solve_the_paper1_hertz_contact_from_its_root_table_to_round_off():
    # the assembly that both FD kernels inline solves the power-law contact of paper 1's cam
    # roller from the nearest node of the element's root-node table (built at compile time):
    # force and tangent against the 50-digit root of d = h + (K/k_r) h^n, from 1 mN to 30 kN.
    # The assembly's source is run as Python (``py_func``, as the reference path does: the
    # element helpers it calls are the compiled ones); compiling it standalone cost a whole
    # extra cold compile of the assembly in CI (~40 s CPU) for the same arithmetic.
    from machdyn.elements import base as B
    from machdyn.elements._tables import ROOT_NODES
    from machdyn.elements.assembly import assemble_forces
    from machdyn.models import load_model
    cm = load_model(resolve("params/models/dalpiaz1992_3dof.yaml")).compile()
    e = [el.id for el in cm.model.elements].index("cam_roller")
    ht = cm.el_ip[e, B.IP_HERTZ_TABLE]
    assert cm.el_ip[e, B.IP_HERTZ] == B.HERTZ_POINT and ht >= 0
    off, ln, tx, ty, tz, tm = cm.tables
    assert tm[ht] == ROOT_NODES and ln[ht] > 1000
    K, kr, n = cm.el_fp[e, B.FP_HERTZ_K], cm.el_fp[e, B.FP_K], cm.el_fp[e, B.FP_HERTZ_N]
    n_dof, n_el = cm.mass.size, cm.el_type.size

    def contact_force(tables, d):
        w, v, xin, vin = _paper1_contact_state(cm, e, d)
        Q, R, F = np.zeros(n_dof), np.zeros(len(xin)), np.zeros(n_el)
        state, cap = np.zeros(n_el), np.zeros(n_el)
        assemble_forces.py_func(w, v, xin, vin, np.zeros(0), *cm.arrays[:10], *tables, Q, R, F,
                        state, cap)
        return -F[e]

    half = 0.5 * cm.el_fp[e, B.FP_GAP]
    for force in np.concatenate([np.geomspace(1e-3, 3e4, 19), [150.0, 420.0, 999.0]]):
        d = (force / K) ** (1 / n) + force / kr
        d_seen = (half + d) - half      # the penetration the kernel computes from w
        ref = _series_root_50_digits(d_seen, K, kr, n)[0]
        assert contact_force(cm.tables, d) == pytest.approx(ref, rel=4e-15, abs=0.0), force
    # the table is what the kernel reads: an inconsistent start pair (h_j^(n-1) off by 1e-6)
    # moves the force far beyond round-off
    tz_bad = tz.copy()
    tz_bad[off[ht]:off[ht] + ln[ht]] *= 1.0 + 1e-6
    d = (420.0 / K) ** (1 / n) + 420.0 / kr
    bad = contact_force((off, ln, tx, ty, tz_bad, tm), d)
    assert abs(bad / _series_root_50_digits((half + d) - half, K, kr, n)[0] - 1) > 1e-12


def test_table_segment_is_the_bisection_segment_on_even_and_uneven_grids():
    # the interpolated first guess of _segment must give exactly the bisection's segment
    # (x_i <= x < x_{i+1}), so lookups are unchanged to the bit: checked against numpy's
    # searchsorted at random points, at every node and next to it, outside the range
    from machdyn.elements._tables import _segment
    rng = np.random.default_rng(5)
    grids = [np.linspace(-0.04, 0.04, 41), np.linspace(0.0, 1.0, 2),
             np.cumsum(rng.uniform(0.01, 1.0, 60)), np.geomspace(1e-6, 1.0, 50),
             np.concatenate([np.linspace(0, 1, 30), [1.5, 40.0, 41.0]])]
    for x in grids:
        pts = np.concatenate([rng.uniform(x[0] - 1, x[-1] + 1, 2000), x, np.nextafter(x, -np.inf),
                              np.nextafter(x, np.inf)])
        tab = np.concatenate([[7.0, 8.0], x])      # the table at an offset, as flattened
        for v in pts:
            want = int(np.clip(np.searchsorted(x, v, side="right") - 1, 0, x.size - 2))
            assert _segment(tab, 2, x.size, v) == want, (x.size, v)
    assert _segment(grids[0], 0, 41, np.nan) == 0
