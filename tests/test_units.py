"""machdyn.units: exact conversion factors and the error messages for bad units.

Reference factors are the legal definitions (exact numbers, so the tolerance is a few
float64 ulps, ``rel=1e-15``):
  1 in  = 0.0254 m                     (international yard and pound agreement, 1959)
  1 lbf = 0.45359237 kg * 9.80665 m/s^2 = 4.4482216152605 N (avoirdupois pound x g_n)
  1 kip = 1000 lbf
  g_n   = 9.80665 m/s^2                (3rd CGPM, 1901)
  1 rpm = 2*pi/60 rad/s                (one revolution = 2*pi rad, one minute = 60 s)
  1 cP  = 1 mPa*s
"""
import math

import numpy as np
import pytest

from machdyn.errors import MachdynInputError
from machdyn.units import (accepted_units, dimension_of, dimensions, si_unit, to_rev_per_s,
                           to_si)

EXACT = 1e-15  # relative: the factors are exact decimal definitions, only float rounding


@pytest.mark.parametrize("value, unit, expected", [
    (1.0, "in", 0.0254),
    (1.0, "lbf", 4.4482216152605),
    (1.0, "kip", 4448.2216152605),
    (1.0, "g", 9.80665),
    (60.0, "rpm", 2 * math.pi),          # 60 rpm = 1 rev/s = 2*pi rad/s
    (9000.0, "deg/s", 50 * math.pi),     # Adams gear paper: omega1 = 9000 deg/s = 25 rev/s
    (50.0, "MN/m", 50.0e6),
    (1.0e7, "N/mm", 1.0e10),             # Adams gear paper contact stiffness 1e7 N/mm
    (1.0e3, "N*s/mm", 1.0e6),            # Adams gear paper damping C = 1e3 N*s/mm
    (30.0, "um", 30e-6),                 # Dalpiaz backlash 30 um
    (30.0, "µm", 30e-6),
    (30.0, "μm", 30e-6),                 # Greek mu, as a PDF extraction gives it
    (1.0, "lbf/in", 4.4482216152605 / 0.0254),
    (2.5, "cP", 2.5e-3),
    (6.0, "bar", 6.0e5),                 # Rivola oil pressure 6 bar
    (1.0, "kg*mm^2", 1e-6),
    (1.0, "N*m/deg", 180 / math.pi),
])
def test_exact_factors(value, unit, expected):
    assert to_si(value, unit) == pytest.approx(expected, rel=EXACT)


@pytest.mark.parametrize("spelling", ["m/s^2", "m/s2", "m/s²", " m/s^2 "])
def test_acceleration_spellings_equal(spelling):
    assert to_si(3.0, spelling, dimension="acceleration") == 3.0


@pytest.mark.parametrize("a, b", [("N*m", "N m"), ("N*m", "Nm"), ("N*m", "N·m"),
                                  ("kg*m^2", "kg m^2"), ("kg*m^2", "kg m2"),
                                  ("N*m/rad", "Nm/rad"), ("N*s/m", "Ns/m"),
                                  ("rpm", "r/min")])
def test_equivalent_spellings(a, b):
    assert to_si(1.7, a) == to_si(1.7, b)
    assert dimension_of(a) == dimension_of(b)


def test_array_keeps_shape_and_scalar_gives_float():
    arr = np.array([[1.0, 2.0], [3.0, 4.0]])
    out = to_si(arr, "mm")
    assert out.shape == (2, 2)
    np.testing.assert_array_equal(out, arr * 1e-3)
    assert type(to_si(2, "mm")) is float
    assert to_si([1, 2], "kN").tolist() == [1000.0, 2000.0]


def test_rev_per_s_from_rpm_and_hz():
    # CWRU IR007_0: 1797 rpm -> 29.95 rev/s exactly (1797/60)
    assert to_rev_per_s(1797, "rpm") == pytest.approx(29.95, rel=EXACT)
    assert to_rev_per_s(25.0, "Hz") == 25.0
    assert to_rev_per_s(9000.0, "deg/s") == pytest.approx(25.0, rel=EXACT)
    with pytest.raises(MachdynInputError, match="expected a rotational speed, got 'mm'"):
        to_rev_per_s(1.0, "mm")


def test_time_constant_accepts_time_units():
    # q in c = q*k (Dalpiaz): a time constant, given e.g. in ms
    assert to_si(0.05, "ms", dimension="time_constant") == pytest.approx(5e-5, rel=EXACT)
    assert si_unit("time_constant") == "s"
    assert accepted_units("time_constant") == accepted_units("time")


def test_dimension_and_si_unit():
    assert dimension_of("MN/m") == "stiffness"
    assert dimension_of("g") == "acceleration"
    assert dimension_of("rpm") == "angular_velocity"
    assert dimension_of("Hz") == "frequency"
    assert si_unit("rotational_damping") == "N*m*s/rad"
    # every dimension's SI unit is itself accepted and has factor exactly 1
    for dim in dimensions():
        assert to_si(1.0, si_unit(dim), dimension=dim) == 1.0


def test_unknown_unit_lists_units_of_expected_dimension():
    with pytest.raises(MachdynInputError) as exc:
        to_si(1.0, "MN/mm", dimension="stiffness", file="params/x.yaml", field="k3.unit")
    e = exc.value
    assert e.file == "params/x.yaml" and e.field == "k3.unit"
    assert "unknown unit 'MN/mm'" in e.what
    assert "N/m" in e.fix and "MN/m" in e.fix
    assert "kg" not in e.fix.split(": ", 1)[1].split(", ")   # only stiffness units listed


def test_unknown_unit_without_dimension_lists_all():
    with pytest.raises(MachdynInputError) as exc:
        to_si(1.0, "furlong")
    assert "unknown unit 'furlong'" in str(exc.value)
    assert "N*m/rad" in exc.value.fix and "kg" in exc.value.fix


def test_case_typo_is_suggested():
    with pytest.raises(MachdynInputError, match="did you mean 'MN/m'"):
        to_si(1.0, "mn/m", dimension="stiffness")


def test_dimension_mismatch_message():
    with pytest.raises(MachdynInputError) as exc:
        to_si(1.0, "mm", dimension="stiffness", file="f.yaml", field="k1")
    assert "expected stiffness, got 'mm' (length)" in str(exc.value)
    assert "N/m" in exc.value.fix


def test_g_is_gravity_not_gram():
    with pytest.raises(MachdynInputError, match="write grams as 'gram'"):
        to_si(500.0, "g", dimension="mass")
    assert to_si(500.0, "gram", dimension="mass") == pytest.approx(0.5, rel=EXACT)


def test_hz_is_not_an_angular_velocity():
    # a speed written in Hz must never be taken as rad/s (factor 2*pi error)
    with pytest.raises(MachdynInputError, match="expected angular_velocity, got 'Hz'"):
        to_si(25.0, "Hz", dimension="angular_velocity")


@pytest.mark.parametrize("bad", [float("nan"), float("inf"), -float("inf")])
def test_non_finite_scalar(bad):
    with pytest.raises(MachdynInputError, match="not finite") as exc:
        to_si(bad, "m", file="f.yaml", field="x")
    assert exc.value.field == "x"


def test_non_finite_in_array_gives_index():
    with pytest.raises(MachdynInputError, match=r"at index \(2,\)"):
        to_si([1.0, 2.0, np.nan], "m")


@pytest.mark.parametrize("bad", ["5e6", True, None, [], ["a"]])
def test_non_numeric_rejected(bad):
    # a quoted "5e6" would otherwise be silently parsed by numpy
    with pytest.raises(MachdynInputError, match="not a number"):
        to_si(bad, "N/m")


def test_unknown_dimension():
    with pytest.raises(MachdynInputError, match="unknown dimension 'stifness'"):
        to_si(1.0, "N/m", dimension="stifness")
