"""Model files: loading, validation messages (file, key, fix), edits, result frames."""
from pathlib import Path

import numpy as np
import pytest

from machdyn.errors import MachdynInputError
from machdyn.models import Element, load_model, simulate

ROOT = Path(__file__).resolve().parents[1]
DEMO = ROOT / "params" / "models" / "demo_gap_friction_2dof.yaml"

BASE = """\
model: t
dofs:
  - {id: x1, mass: {value: 1.0, unit: kg}}
inputs:
  - id: x0
    motion: {law: harmonic, amplitude: {value: 1, unit: mm}, frequency: {value: 5, unit: Hz}}
elements:
  - id: s
    type: spring_damper
    between: [x0, x1]
    stiffness: {value: 1.0e4, unit: N/m}
"""


def _write(tmp_path, text):
    p = tmp_path / "m.yaml"
    p.write_text(text)
    return p


def _err(tmp_path, text):
    p = _write(tmp_path, text)
    with pytest.raises(MachdynInputError) as exc:
        load_model(p)
    msg = str(exc.value)
    assert str(p) in msg and "Fix:" in msg  # every message names the file and a fix
    return msg


def test_base_file_loads_in_si(tmp_path):
    m = load_model(_write(tmp_path, BASE))
    assert m.dof("x1").mass == 1.0
    assert m.element("s").params["stiffness"] == 1.0e4


def test_unknown_key_is_named_with_suggestion(tmp_path):
    msg = _err(tmp_path, BASE.replace("stiffness:", "stifness:"))
    assert "unknown spring_damper element key 'stifness'" in msg
    assert "elements[0].stifness" in msg and "did you mean 'stiffness'" in msg


def test_missing_value(tmp_path):
    msg = _err(tmp_path, BASE.replace("{value: 1.0e4, unit: N/m}", ""))
    assert "missing value" in msg and "stiffness" in msg


def test_unknown_unit(tmp_path):
    msg = _err(tmp_path, BASE.replace("unit: N/m}", "unit: N/furlong}"))
    assert "N/furlong" in msg and "elements[0].stiffness" in msg


def test_wrong_dimension_unit(tmp_path):
    msg = _err(tmp_path, BASE.replace("unit: N/m}", "unit: kg}"))
    assert "expected stiffness" in msg


def test_negative_mass(tmp_path):
    msg = _err(tmp_path, BASE.replace("value: 1.0, unit: kg", "value: -1.0, unit: kg"))
    assert "dofs[0].mass" in msg and "must be > 0" in msg


def test_gap_without_stiffness(tmp_path):
    text = BASE + """\
  - id: g
    type: gap_contact
    between: [x0, x1]
    clearance_total: {value: 30, unit: um}
"""
    msg = _err(tmp_path, text)
    assert "gap_contact 'g' has no stiffness" in msg and "elements[1].stiffness" in msg


def test_coupling_to_unknown_dof(tmp_path):
    text = BASE + """\
couplings:
  - {id: y2, master: x9, ratio: 1.0}
"""
    msg = _err(tmp_path, text)
    assert "coupling 'y2' refers to unknown dof 'x9'" in msg and "couplings[0].master" in msg
    assert "x1" in msg  # the fix lists the dofs


def test_element_to_unknown_coordinate_and_duplicate_id(tmp_path):
    assert "unknown coordinate 'x7'" in _err(tmp_path, BASE.replace("[x0, x1]", "[x7, x1]"))
    text = BASE.replace("- id: s", "- id: x1")
    assert "duplicate id 'x1'" in _err(tmp_path, text)


def test_duplicate_yaml_key_names_lines(tmp_path):
    text = BASE.replace("    stiffness: {value: 1.0e4, unit: N/m}\n",
                        "    stiffness: {value: 1.0e4, unit: N/m}\n    stiffness: {value: 2, unit: N/m}\n")
    assert "duplicate key 'stiffness'" in _err(tmp_path, text)


def test_number_without_unit_is_refused(tmp_path):
    msg = _err(tmp_path, BASE.replace("{value: 1.0e4, unit: N/m}", "1.0e4"))
    assert "a number without unit" in msg


def test_edits_return_new_models_and_change_physics():
    m = load_model(DEMO)
    bigger = m.with_params("cam_contact", clearance_total=150e-6)
    assert m.element("cam_contact").params["clearance_total"] == pytest.approx(50e-6)
    assert bigger.element("cam_contact").params["clearance_total"] == pytest.approx(150e-6)
    assert "slide_friction" not in [e.id for e in m.without_element("slide_friction").elements]
    extra = m.with_element(Element("push", "external_force", "ground", "x2",
                                   {"law": m.inputs[0].law}))
    assert len(extra.elements) == len(m.elements) + 1
    # add a mode: a 0.1 kg dof on a 1e6 N/m spring to x2 -> one more natural frequency
    from machdyn.models import Dof, modal_analysis
    moded = m.with_dof(Dof("case", "translational", 0.1),
                       Element("case_spring", "spring_damper", "x2", "case",
                               {"stiffness": 1.0e6}))
    assert modal_analysis(moded).frequencies_hz.size == 3
    simulate(moded, 0.005)
    with pytest.raises(MachdynInputError, match="unknown gap_contact parameter"):
        m.with_params("cam_contact", clearence=1.0)
    with pytest.raises(MachdynInputError, match="must be > 0"):
        m.with_params("x1", mass=-1.0)


def test_result_dataframe_has_every_history():
    m = load_model(DEMO)
    r = simulate(m, 0.02, output_rate_hz=5000.0)
    df = r.to_dataframe()
    for col in ("x1.position", "x2.acceleration", "y2.velocity", "x0.reaction",
                "cam_contact.force", "slide_friction.state", "energy.dissipated"):
        assert col in df.columns
    # output rate is exactly the requested one (block centres spaced 1/fs)
    assert np.allclose(np.diff(df.index.values), 1 / 5000.0, rtol=1e-9)


def test_recorded_channel_as_prescribed_input(tmp_path):
    # a displacement channel of a recording drives x0: the sampled input equals the data at
    # the recording's sample times (cubic spline through them) and its velocity matches the
    # analytic derivative of the recorded sine to the spline's O(h^3) accuracy
    from machdyn.io import Channel, Recording, write_recording
    fs = 5000.0
    t = np.arange(2000) / fs
    x = 1e-3 * np.sin(2 * np.pi * 13.7 * t)
    rec = Recording(fs_hz=fs, time_s=t, channels={"lift": Channel("lift", "displacement", "m", x)},
                    speed_hz=None, tach_channel=None, synthetic=True, source="machdyn test (synthetic)")
    write_recording(tmp_path / "rec.csv", rec)
    text = BASE.replace("    motion: {law: harmonic, amplitude: {value: 1, unit: mm}, frequency: {value: 5, unit: Hz}}",
                        "    motion: {law: recorded, file: rec.csv, channel: lift}")
    m = load_model(_write(tmp_path, text))
    xs, vs, _ = m.inputs[0].law.evaluate(t[100:110])
    np.testing.assert_allclose(xs, x[100:110], atol=1e-15)
    v_exact = 1e-3 * 2 * np.pi * 13.7 * np.cos(2 * np.pi * 13.7 * t[100:110])
    np.testing.assert_allclose(vs, v_exact, rtol=1e-4, atol=1e-7)
    bad = text.replace("channel: lift", "channel: lfit")
    assert "no channel 'lfit'" in _err(tmp_path, bad)


def test_with_input_and_with_coupling_edits_change_the_kinematics():
    from machdyn.models.laws import HarmonicLaw
    m = load_model(DEMO)
    # a 3 mm, 8 Hz harmonic instead of 5 mm: the prescribed coordinate follows the new law
    # (it is kinematic; the output is the decimated history, whose filter leaves < 0.1 % of
    # the amplitude away from the record's start)
    law = HarmonicLaw(3e-3, 8.0)
    r = simulate(m.with_input("x0", law), 0.05, output_rate_hz=4000.0)
    np.testing.assert_allclose(r.coordinate("x0", "position")[20:-20],
                               law.evaluate(r.time_s)[0][20:-20], atol=3e-6)
    assert m.inputs[0].law is not law                      # the original is untouched
    # a constant ratio T = 2: y2 = offset + T (x1 - reference) exactly
    c = m.with_coupling("y2", ratio_x=np.array([-1.0, 1.0]), ratio=np.array([2.0, 2.0]))
    r = simulate(c, 0.05, output_rate_hz=4000.0)
    np.testing.assert_allclose(r.coordinate("y2", "position")[20:-20],
                               2.0 * r.coordinate("x1", "position")[20:-20], atol=1e-8)
    with pytest.raises(MachdynInputError, match="no input 'x9'"):
        m.with_input("x9", law)
    with pytest.raises(MachdynInputError, match="unknown coupling field"):
        m.with_coupling("y2", gain=2.0)
