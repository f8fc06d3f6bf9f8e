"""The virtual bench of Rivola et al. (c. 2002): the truth model and its vibrometer record.

SYNTHETIC data. The truth (params/rivola2002_truth.yaml, docs Sect. 10) must keep the
model's masses and static stiffnesses (the slow dynamics agree) and differ in the physics
of the seat impact: higher frequency content, the paper's Fig. 8 finding. Comparisons of
the model with this bench are self-consistency checks, not validation.
"""
from __future__ import annotations

import numpy as np
import pytest

from machdyn.models import simulate
from machdyn.studies import (load_rivola2002_bench, load_rivola2002_truth, record_bench,
                             rivola2002_12dof, rivola2002_truth_model, seat_hertz_coefficient)

PERIOD_6500 = 60.0 / 6500.0


def _valve_mass(model, suffix=""):
    return sum(d.mass for d in model.dofs
               if d.id in ("x1", "x5") or d.id.startswith("stem_node")
               and d.id.endswith(suffix) == bool(suffix))


def test_seat_hertz_law_has_the_fem_tangent_at_rest():
    tv = load_rivola2002_truth()
    f0, kt = tv["seat_hertz_force"], tv["seat_tangent_stiffness_static"]
    k = seat_hertz_coefficient(f0, kt)
    h0 = (f0 / k) ** (2 / 3)
    dh = 1e-4 * h0
    tangent = (k * (h0 + dh) ** 1.5 - k * (h0 - dh) ** 1.5) / (2 * dh)
    assert tangent == pytest.approx(kt, rel=1e-6)
    assert kt == pytest.approx(66.8e6 / 0.8)              # unadjusted FEM k5' (head factor 80 %)


def test_truth_keeps_the_model_masses_and_static_stem_stiffness():
    model = rivola2002_12dof(6500.0, second_mechanism=False)
    truth = rivola2002_truth_model(6500.0, second_mechanism=False)
    m_model = model.dof("x1").mass + model.dof("x5").mass
    m_truth = sum(d.mass for d in truth.dofs if d.id in ("x1", "x5")
                  or d.id.startswith("stem_node"))
    assert m_truth == pytest.approx(m_model, rel=1e-12)
    springs = [e for e in truth.elements if e.id.startswith("stem")]
    series = 1.0 / sum(1.0 / e.params["stiffness"] for e in springs)
    assert series == pytest.approx(model.element("stem").params["stiffness"], rel=1e-12)
    assert len(springs) == int(load_rivola2002_truth()["stem_segments"])


@pytest.fixture(scope="module")
def runs():
    out = {}
    for name, make in (("model", rivola2002_12dof), ("truth", rivola2002_truth_model)):
        out[name] = simulate(make(6500.0), 2.0 * PERIOD_6500, output_rate_hz=200000)
    return out


def _closure_spectrum(r):
    t = r.time_s
    th = (t / PERIOD_6500 * 360.0) % 360.0
    sel = (t > PERIOD_6500) & (th > 255.0) & (th < 300.0)      # the valve closure
    a = r.coordinate("x5", "acceleration")[sel]
    a = (a - a.mean()) * np.hanning(a.size)
    f = np.fft.rfftfreq(a.size, t[1] - t[0])
    p = np.abs(np.fft.rfft(a)) ** 2
    return f, p


def test_truth_seat_impact_has_higher_frequency_content(runs):
    # Sect. 5, Fig. 8: the measured head impact has higher frequency content than the model
    cent = {}
    for name, r in runs.items():
        f, p = _closure_spectrum(r)
        cent[name] = float(np.sum(f * p) / np.sum(p))
    assert cent["truth"] > 1.3 * cent["model"], cent
    assert cent["truth"] < 25e3                          # inside the recorded band


def test_truth_slow_dynamics_equal_the_model(runs):
    # the driveline sees the same valve train: the camshaft-pulley speed agrees (Fig. 11)
    n = min(r.time_s.size for r in runs.values())
    w = {k: r.coordinate("theta1", "velocity")[:n] * 30 / np.pi for k, r in runs.items()}
    sel = runs["model"].time_s[:n] > PERIOD_6500
    d = np.max(np.abs(w["truth"][sel] - w["model"][sel]))
    assert d < 0.01 * 6500.0                              # within 1 % of the mean speed
    assert np.ptp(w["model"][sel]) > 0.04 * 6500.0       # while the speed swings > 4 %


def test_vibrometer_record_of_the_truth(runs):
    bench = load_rivola2002_bench()
    r = runs["truth"]
    rec = record_bench(r)
    assert rec.fs_hz == pytest.approx(bench["fs_recording"])
    t, acc = rec.acceleration()
    # the recorded lift and velocity keep the truth's peaks (the anti-alias filter delays
    # them by its group delay, tens of us, so the samples are not compared one by one); the
    # even-order elliptic filter has its 0.1 dB ripple at DC: gain 10^(-0.1/20) = 0.9886
    ripple = 10 ** (-bench["vib_antialias_ripple_db"] / 20)
    assert np.max(rec.displacement_m) == pytest.approx(ripple * np.max(r.coordinate("x5")),
                                                       abs=0.01e-3)
    v_true = r.coordinate("x5", "velocity")
    assert np.max(rec.velocity_m_s) == pytest.approx(np.max(v_true), rel=0.05)
    assert np.max(np.abs(acc)) > 1e5                      # the impacts are in the record
    again = record_bench(r)
    np.testing.assert_array_equal(again.velocity_m_s, rec.velocity_m_s)   # seeded
