"""adams-gear fault edits of the gear-pair model, against known answers.

- Tooth damage: over one pinion revolution the edited stiffness equals the healthy mesh table
  (repeated every mesh cycle) except while the damaged pair is engaged; in the single-contact
  zone of the damaged tooth the stiffness is (1 - loss) times the healthy single-pair level.
  Dynamically, the damage repeats once per pinion revolution, so the housing velocity gains
  the sidebands GMF +- 25 Hz that the healthy pair (mesh-periodic only) does not have.
- Misalignment: k(theta1) = k_healthy(theta1) [1 - a (1 - cos theta1) / 2]: unchanged at
  theta1 = 0, reduced by the factor 1 - a at pi.
"""
import math

import numpy as np
import pytest

from machdyn.errors import MachdynInputError
from machdyn.models import load_model, simulate
from machdyn.models.laws import ConstantSpeedLaw
from machdyn.paths import resolve
from machdyn.signal import amplitude_spectrum
from machdyn.studies.adams_gear import (GEAR_PAIR_MODEL, mesh_contact_elements, pair_values,
                                        with_misalignment, with_tooth_damage)

CYCLE = 2 * math.pi / 23


@pytest.fixture(scope="module")
def model():
    return load_model(resolve(GEAR_PAIR_MODEL))


def _k(m):
    return m.element(mesh_contact_elements(m)[0]).params["stiffness"]


def test_tooth_damage_changes_only_the_damaged_pair(model):
    eps = pair_values()["eps_alpha"]
    k0, kd = _k(model), _k(with_tooth_damage(model, 0.4))
    assert kd.periodic and kd.x[0] == 0 and kd.x[-1] == pytest.approx(2 * math.pi)
    healthy = np.interp(np.mod(kd.x, CYCLE), k0.x, k0.y)
    u = kd.x / CYCLE                                  # mesh cycles; tooth 0 engaged for u in [0, eps]
    outside = (u > eps + 0.05) & (u < 23 - 0.05)
    assert np.allclose(kd.y[outside], healthy[outside], rtol=1e-9)
    u_alone = np.linspace(eps - 1 + 0.05, 0.95, 7)          # tooth 0 alone in mesh: u in [eps - 1, 1)
    k_alone = np.interp(u_alone * CYCLE, kd.x, kd.y)
    k_ref = np.interp(np.mod(u_alone * CYCLE, CYCLE), k0.x, k0.y)
    assert np.allclose(k_alone, 0.6 * k_ref, rtol=1e-6)
    with pytest.raises(MachdynInputError):
        with_misalignment(model, 1.2)


def test_misalignment_modulation(model):
    k0, km = _k(model), _k(with_misalignment(model, 0.3))
    healthy = np.interp(np.mod(km.x, CYCLE), k0.x, k0.y)
    assert np.allclose(km.y, healthy * (1 - 0.3 * (1 - np.cos(km.x)) / 2), rtol=1e-9)
    assert km.y[0] == pytest.approx(k0.y[0]) and km.y[0] == pytest.approx(km.y[-1])


def test_tooth_damage_adds_shaft_rate_sidebands(model):
    v = pair_values()
    w1 = 2 * math.pi * 25.0
    base = model.with_input("theta1", ConstantSpeedLaw(w1)).with_params("theta2", velocity=w1 * v["rb1"] / v["rb2"])
    level = {}
    for name, m in (("healthy", base), ("damaged", with_tooth_damage(base, 0.4))):
        r = simulate(m, 0.28, output_rate_hz=20000.0)
        df = r.to_dataframe()
        vz = df["z2.velocity"].to_numpy()[np.asarray(r.time_s) >= 0.08]     # 0.2 s: 5 Hz bins
        sp = amplitude_spectrum(vz - vz.mean(), 20000.0)
        pick = lambda f: sp.amplitude[np.argmin(np.abs(sp.freqs_hz - f))]
        level[name] = (pick(575.0), pick(550.0), pick(600.0))
    g0, l0, u0 = level["healthy"]
    g1, l1, u1 = level["damaged"]
    assert l0 < 1e-3 * g0 and u0 < 1e-3 * g0           # healthy: mesh-periodic, no 25 Hz sidebands
    assert min(l1, u1) > 2e-3 * g1                     # damaged: once-per-revolution sidebands ...
    assert min(l1 / g1, u1 / g1) > 5 * max(l0 / g0, u0 / g0)   # ... well above the healthy level
