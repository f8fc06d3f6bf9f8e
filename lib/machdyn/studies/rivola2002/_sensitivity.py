"""Rivola, Carlini & Dalpiaz (c. 2002): sensitivity of the reported numbers to the readings.

Almost every Table 1 value is one reading of a damaged token (the extraction lost the digits
0-4; ``docs/reconstruction-rivola2002.md``). The run file ``params/runs/rivola2002_sensitivity.yaml``
lists, for every reconstructed value, the other physically possible readings. This module
rebuilds the 12-dof model with one alternative reading at a time -- from a modified copy of
the table values in memory, through the model file's own ``derive:`` hook
(:func:`derive_12dof`) and the public :class:`machdyn.models.Model` API -- and recomputes the
numbers the figure notebooks report, with the figure modules' own functions
(:func:`phase_peaks`, :func:`closure_events`, :func:`oscillation_period_deg`,
:meth:`ContactForceCycle.share_in_positive_acceleration`,
:meth:`PulleySpeedCycle.excursion_percent`, :func:`with_constant_rocker_stiffness`).

The virtual bench (SYNTHETIC) stands for the measurement: it is simulated once, with the
chosen readings, and the model with an alternative reading is compared with it.

Values are arrays of the compiled kernel, so every alternative of one structure reuses its
kernel (:func:`machdyn.integrators.specialise.kernel_signature_count` stays put).
"""
from __future__ import annotations

import dataclasses
from collections.abc import Mapping
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from machdyn.errors import MachdynInputError
from machdyn.params import Tabulated, load_run_file, load_table, load_yaml
from machdyn.paths import resolve

__all__ = ["SENSITIVITY_RUN_FILE", "Reading", "ReadingAlternatives", "ReportedNumber",
           "REPORTED_NUMBERS", "load_sensitivity_alternatives", "table_values",
           "with_reading", "rivola2002_12dof_from_values", "reported_numbers",
           "bench_reference", "sensitivity_table", "flagged_pairs", "sensitivity_matrix",
           "write_sensitivity_table", "criterion"]

#: the run file that lists the alternative readings
SENSITIVITY_RUN_FILE = "params/runs/rivola2002_sensitivity.yaml"
#: the model values described but not printed (the 12-dof file's second values table)
_MODEL_VALUES_FILE = "params/rivola2002_model.yaml"
#: output rate of every model run [Hz] (that of the Figs. 4-7, 9, 10, 12, 13 notebooks)
MODEL_OUTPUT_RATE_HZ = 200000.0
#: rocker-stiffness range symbol -> its FEM table (Table 1)
_RANGE_TABLES = {"k4s": "k4s_fem", "k4ps": "k4ps_fem", "k6s": "k6s_fem", "k6ps": "k6ps_fem"}
#: (nominal, increased) backlash symbols of the four joints
_BACKLASHES = (("delta4", "delta4_increased"), ("delta4p", "delta4p_increased"),
               ("delta6p", "delta6p_increased"), ("delta6", "delta6_increased"))
#: Figs. 4-6 phases of the reconstructed law (as in the Figs. 4-6 notebook)
PHASES = {"opening (positive)": (113.0, 154.0, 1), "negative": (154.0, 252.0, -1),
          "closure (positive)": (252.0, 293.0, 1)}
_FIG_OF_SPEED = {2500.0: "Fig. 4", 5500.0: "Fig. 5", 6500.0: "Fig. 6"}


# ---------------------------------------------------------------------- the alternatives
@dataclass(frozen=True)
class Reading:
    """One alternative reading of a damaged token.

    Attributes
    ----------
    value : float or tuple of float
        SI value (a range ``(low, high)`` for the range entries).
    why : str
        One line: why it is physically possible.
    printed : dict
        How the paper would print it where that differs from the chosen value's format
        (``decimals``, ``exponent``, or the literal ``text``).
    """

    value: float | tuple
    why: str
    printed: dict


@dataclass(frozen=True)
class ReadingAlternatives:
    """The alternative readings of one Table 1 symbol (and of the symbols printed equal)."""

    symbol: str
    also: tuple
    row: str
    readings: tuple
    reason: str
    applies_to: dict


def _err(what, field, fix, path=SENSITIVITY_RUN_FILE):
    return MachdynInputError(what, file=resolve(path), field=field, fix=fix)


def load_sensitivity_alternatives(path=SENSITIVITY_RUN_FILE, entries=None,
                                  table=None) -> list[ReadingAlternatives]:
    """The alternatives of the run file (or of ``entries``, the papermill-injected list).

    Checks that every symbol is a Table 1 symbol, each reading has the shape of the chosen
    value (a range for a range), a reading differs from the chosen value, and an empty list
    gives its ``reason``.
    """
    tab = _table1() if table is None else table
    if entries is None:
        entries = load_run_file(resolve(path))["parameters"].get("alternatives")
    if not isinstance(entries, list) or not entries:
        raise _err("no 'alternatives' list", "parameters.alternatives",
                   "list {symbol, row, readings: [{value, why}], reason}", path)
    out = []
    for i, e in enumerate(entries):
        f = f"parameters.alternatives[{i}]"
        if not isinstance(e, Mapping) or "symbol" not in e or "row" not in e:
            raise _err("an entry without symbol/row", f, "give symbol: <Table 1 symbol>, row: "
                       "<recovered-values row>", path)
        sym = str(e["symbol"])
        also = tuple(str(s) for s in e.get("also", ()))
        for s in (sym, *also):
            if s not in tab:
                raise _err(f"'{s}' is not a Table 1 symbol", f"{f}.symbol",
                           "use a symbol of params/rivola2002_table1.yaml", path)
        readings = []
        for j, r in enumerate(e.get("readings") or []):
            if not isinstance(r, Mapping) or "value" not in r or not str(r.get("why", "")).strip():
                raise _err("a reading needs value and why", f"{f}.readings[{j}]",
                           "write {value: <SI>, why: <one line>}", path)
            v = r["value"]
            chosen = tab[sym]
            if isinstance(chosen, tuple) != isinstance(v, list):
                raise _err(f"reading {v!r} of '{sym}' has not the shape of its value {chosen!r}",
                           f"{f}.readings[{j}].value", "a range takes [low, high], a number a number",
                           path)
            v = tuple(float(x) for x in v) if isinstance(v, list) else float(v)
            if np.allclose(np.atleast_1d(v), np.atleast_1d(chosen), rtol=1e-12, atol=0):
                raise _err(f"reading {v!r} of '{sym}' is the chosen value", f"{f}.readings[{j}]",
                           "list the other readings only", path)
            readings.append(Reading(v, str(r["why"]), dict(r.get("print") or {})))
        reason = str(e.get("reason", "")).strip()
        if not readings and not reason:
            raise _err(f"'{sym}' has no alternatives and no reason", f"{f}.reason",
                       "say why no other reading is physically possible", path)
        out.append(ReadingAlternatives(sym, also, str(e["row"]), tuple(readings), reason,
                                       dict(e.get("applies_to") or {})))
    return out


# ---------------------------------------------------------------------- values -> model
@lru_cache(maxsize=1)
def _table1():
    from machdyn.studies.rivola2002._params import load_rivola2002_table1
    return load_rivola2002_table1()


@lru_cache(maxsize=1)
def _model_values():
    return load_table(resolve(_MODEL_VALUES_FILE))


def table_values() -> dict:
    """Table 1 and the model values merged (the 12-dof file's ``values:``), SI, a copy."""
    out = {k: _table1()[k] for k in _table1()}
    out.update({k: _model_values()[k] for k in _model_values()})
    return out


def with_reading(values: Mapping, alt: ReadingAlternatives, reading: Reading) -> dict:
    """A copy of ``values`` with one alternative reading applied.

    A scalar replaces the symbol and its ``also`` symbols; a rocker-stiffness range maps
    its FEM table affinely onto the new ends (interior trend kept: the paper prints no
    interior value); ``applies_to`` maps the ends of a range onto the model file's symbols
    (q -> the per-link q of ``params/rivola2002_model.yaml``).
    """
    out = dict(values)
    v = reading.value
    for sym in (alt.symbol, *alt.also):
        out[sym] = v
        if sym in _RANGE_TABLES:
            lo, hi = values[sym]
            tab = values[_RANGE_TABLES[sym]]
            y = np.asarray(tab.y, float)
            out[_RANGE_TABLES[sym]] = Tabulated(np.asarray(tab.x, float),
                                                v[0] + (y - lo) * (v[1] - v[0]) / (hi - lo))
    for target, end in alt.applies_to.items():
        if target not in values:
            raise MachdynInputError(f"applies_to names '{target}', not a model value",
                                    file=resolve(SENSITIVITY_RUN_FILE),
                                    field=f"alternatives.{alt.symbol}.applies_to",
                                    fix="name symbols of params/rivola2002_model.yaml")
        out[target] = float(np.atleast_1d(v)[int(end)])
    return out


def _fingerprint(v):
    if isinstance(v, Tabulated):
        return ("tab", tuple(np.asarray(v.x, float).tolist()), tuple(np.asarray(v.y, float).tolist()))
    if isinstance(v, tuple):
        return tuple(float(x) for x in v)
    if isinstance(v, (int, float, np.floating)):
        return float(v)
    return repr(v)


def _differs(a, b) -> bool:
    return _fingerprint(a) != _fingerprint(b)


@lru_cache(maxsize=1)
def _ref_sites():
    """Where the 12-dof file refers to a symbol: symbol -> [(target id, param, scale, over, periodic)].

    Only top-level parameters of dofs and elements ({ref: s} or {ref: s, over: x}); a
    symbol referred to inside a nested block (Hertz, squeeze film, coupling terms) is
    listed with param None and cannot be varied here.
    """
    from machdyn.studies.rivola2002._drive import RIVOLA2002_12DOF_FILE
    doc = load_yaml(resolve(RIVOLA2002_12DOF_FILE))
    sites: dict = {}

    def nested(node, tid):
        if isinstance(node, Mapping):
            if "ref" in node:
                sites.setdefault(str(node["ref"]), []).append((tid, None, 1.0, None, False))
            for v in node.values():
                nested(v, tid)
        elif isinstance(node, list):
            for v in node:
                nested(v, tid)

    for d in doc["dofs"]:
        for key in ("mass", "inertia"):
            if isinstance(d.get(key), Mapping) and "ref" in d[key]:
                sites.setdefault(str(d[key]["ref"]), []).append((d["id"], "mass", 1.0, None,
                                                                 False))
    for e in doc.get("elements") or []:
        for key, node in e.items():
            if isinstance(node, Mapping) and "ref" in node:
                sites.setdefault(str(node["ref"]), []).append(
                    (e["id"], key, float(node.get("scale", 1.0)), node.get("over"),
                     bool(node.get("periodic", False))))
            elif isinstance(node, Mapping):
                nested(node, e["id"])
    for c in doc.get("couplings") or []:
        nested(c, c["id"])
    nested(doc.get("inputs") or [], "inputs")
    return sites


@lru_cache(maxsize=1)
def _base_model():
    from machdyn.models import load_model
    from machdyn.studies.rivola2002._drive import RIVOLA2002_12DOF_FILE
    return load_model(resolve(RIVOLA2002_12DOF_FILE))


@lru_cache(maxsize=1)
def _nominal_derived():
    from machdyn.studies.rivola2002._model import derive_12dof
    return derive_12dof(table_values())


def rivola2002_12dof_from_values(values: Mapping, speed_rpm: float = 6500.0, *,
                                 second_mechanism: bool = True):
    """The 12-dof model built from (modified) table values, at a camshaft speed.

    The values that differ from the files' (and the quantities :func:`derive_12dof` derives
    from them) are set, through :meth:`Model.with_params`, on every dof and element of
    ``params/models/rivola2002_12dof.yaml`` that refers to them; then the second valve and
    the speed as :func:`rivola2002_12dof` does. With the files' values it is that model.

    Raises
    ------
    MachdynInputError
        A changed symbol the model refers to only inside a nested block (Hertz, squeeze
        film, a coupling term), or ``tau2`` (the speed set-up reads it from the file).
    """
    from machdyn.models.model import PositionTable
    from machdyn.studies.rivola2002._drive import (rivola2002_12dof_at_speed,
                                                   with_second_mechanism)
    from machdyn.studies.rivola2002._model import derive_12dof
    nominal = table_values()
    if _differs(values.get("tau2"), nominal["tau2"]):
        raise MachdynInputError("tau2 cannot be varied: rivola2002_12dof_at_speed reads it from "
                                "params/rivola2002_table1.yaml", field="tau2",
                                fix="leave tau2 at its file value")
    changed = {k: v for k, v in values.items() if k not in nominal or _differs(v, nominal[k])}
    model = _base_model()
    if changed:
        derived = derive_12dof(values)
        changed.update({k: v for k, v in derived.items()
                        if _differs(v, _nominal_derived()[k])})
    sites = _ref_sites()
    for sym, val in changed.items():
        for tid, param, scale, over, periodic in sites.get(sym, ()):
            if param is None:
                raise MachdynInputError(f"'{sym}' enters the model only in a nested block of "
                                        f"'{tid}'", field=sym,
                                        fix="vary a value the model refers to directly")
            if over is not None:
                new = PositionTable(np.asarray(val.x, float), scale * np.asarray(val.y, float),
                                    str(over), periodic)
            else:
                new = scale * float(val)
            model = model.with_params(tid, **{param: new})
    if second_mechanism:
        model = with_second_mechanism(model)
    return rivola2002_12dof_at_speed(model, speed_rpm)


# ---------------------------------------------------------------------- reported numbers
@dataclass(frozen=True)
class ReportedNumber:
    """One number a figure notebook reports, and the criterion that notebook applies.

    Attributes
    ----------
    key : str
    item : str
        The paper's figure.
    quantity : str
    unit : str
    run : str
        Which run it comes from: ``nominal`` (per speed), ``increased``, ``broken``,
        ``constant``.
    """

    key: str
    item: str
    quantity: str
    unit: str
    run: str


def _numbers(speeds):
    out = []
    for rpm in speeds:
        fig = _FIG_OF_SPEED.get(float(rpm), f"{rpm:.0f} rpm")
        for ph, short in (("opening (positive)", "opening"), ("negative", "negative")):
            out.append(ReportedNumber(f"{fig.replace('. ', '').lower()}_{short}_ratio", fig,
                                      f"{ph} phase peak of the normalised valve acceleration, "
                                      f"model / bench, {rpm:.0f} rpm", "-", "nominal"))
    out += [
        ReportedNumber("fig7_seat_angle", "Fig. 7", "seat impact angle of the valve head (model)",
                       "deg", "nominal"),
        ReportedNumber("fig7_seat_minus_bench", "Fig. 7", "seat impact angle, model - bench", "deg",
                       "nominal"),
        ReportedNumber("fig7_separation_ratio", "Fig. 7",
                       "largest separation of the head from the seat, model / bench", "-", "nominal"),
        ReportedNumber("fig9_constant_period_ratio", "Fig. 9",
                       "negative-phase oscillation period, constant-stiffness model / bench", "-",
                       "constant"),
        ReportedNumber("fig9_constant_peak_ratio", "Fig. 9",
                       "second positive-phase acceleration peak, constant-stiffness model / bench",
                       "-", "constant"),
        ReportedNumber("fig9_position_period_ratio", "Fig. 9",
                       "negative-phase oscillation period, position-dependent model / bench", "-",
                       "nominal"),
        ReportedNumber("fig9_position_peak_ratio", "Fig. 9",
                       "second positive-phase acceleration peak, position-dependent model / bench",
                       "-", "nominal"),
        ReportedNumber("fig10_share", "Fig. 10", "share of the positive cam-rocker force impulse in "
                       "the positive-acceleration phases", "-", "nominal"),
        ReportedNumber("fig11_pulley_max", "Fig. 11", "camshaft pulley speed maximum", "rpm",
                       "nominal"),
        ReportedNumber("fig11_pulley_min", "Fig. 11", "camshaft pulley speed minimum", "rpm",
                       "nominal"),
        ReportedNumber("fig11_oscillation", "Sect. 3.1",
                       "camshaft speed oscillation (half peak-to-peak)", "%", "nominal"),
        ReportedNumber("fig11_flywheel", "Fig. 11", "flywheel speed excursion, max |w/w_mean - 1|",
                       "%", "nominal"),
        ReportedNumber("fig12_rise", "Fig. 12", "rise of the opening-phase positive cam-rocker force "
                       "peak, increased vs nominal backlash", "%", "increased"),
        ReportedNumber("fig13_delay", "Fig. 13", "valve closed for good later with k6'' broken",
                       "deg", "broken"),
        ReportedNumber("fig13_off_seat_more", "Fig. 13",
                       "valve off its seat longer with k6'' broken", "deg", "broken"),
    ]
    return out


#: the reported numbers at the three speeds of Figs. 4-6
REPORTED_NUMBERS = _numbers((2500.0, 5500.0, 6500.0))


def _figure_parameters(stem: str) -> dict:
    return load_run_file(resolve(f"params/runs/{stem}.yaml"))["parameters"]


def criterion(key: str, value: float):
    """The figure notebook's own criterion for a number: (paper_value, tolerance, holds).

    Thresholds are read from the figure notebooks' run files (fixed there before their
    results), the paper intervals as those notebooks give them.
    """
    if key.endswith(("_opening_ratio", "_negative_ratio")):
        tol = float(_figure_parameters("rivola2002_fig04_06_acceleration")["peak_tolerance_rel"])
        return None, {"rel": tol}, abs(value - 1.0) <= tol
    p7 = _figure_parameters("rivola2002_fig07_closure")
    p9 = _figure_parameters("rivola2002_fig09_constant_stiffness")
    p11 = _figure_parameters("rivola2002_fig11_pulley_speed")
    table = {
        "fig7_seat_angle": (float(p7["paper_seat_angle_deg"]),
                            {"abs": float(p7["seat_angle_tolerance_deg"])},
                            abs(value - float(p7["paper_seat_angle_deg"]))
                            <= float(p7["seat_angle_tolerance_deg"])),
        "fig7_seat_minus_bench": (None, {"abs": float(p7["bench_angle_tolerance_deg"])},
                                  abs(value) <= float(p7["bench_angle_tolerance_deg"])),
        "fig7_separation_ratio": (None, {"rel": float(p7["separation_tolerance_rel"])},
                                  abs(value - 1) <= float(p7["separation_tolerance_rel"])),
        "fig9_constant_period_ratio": (None, None,
                                       abs(value - 1) > float(p9["period_error_min_rel"])),
        "fig9_constant_peak_ratio": (None, None,
                                     value > 1 + float(p9["amplitude_excess_min_rel"])),
        "fig9_position_period_ratio": (None, None,
                                       abs(value - 1) <= float(p9["period_error_min_rel"])),
        "fig9_position_peak_ratio": (None, None,
                                     abs(value - 1) <= float(p9["amplitude_excess_min_rel"])),
        "fig10_share": (None, None, value > float(
            _figure_parameters("rivola2002_fig10_contact_force")["mostly_share"])),
        "fig11_pulley_max": ([6800.0, 6900.0], {"abs": 0.0}, 6800.0 <= value <= 6900.0),
        "fig11_pulley_min": ([6000.0, 6400.0], {"abs": 0.0}, 6000.0 <= value <= 6400.0),
        "fig11_oscillation": (4.0, {"rel": 0.3}, abs(value / 4.0 - 1) <= 0.3),
        "fig11_flywheel": (None, None, value < float(p11["flywheel_max_excursion_percent"])),
        "fig12_rise": (None, None, value >= float(
            _figure_parameters("rivola2002_fig12_increased_backlash")["rise_min_percent"])),
        "fig13_delay": (None, None, value > float(
            _figure_parameters("rivola2002_fig13_broken_spring")["min_delay_deg"])),
        "fig13_off_seat_more": (None, None, value > float(
            _figure_parameters("rivola2002_fig13_broken_spring")["min_delay_deg"])),
    }
    return table[key]


@dataclass(frozen=True)
class BenchReference:
    """The virtual bench at one speed (SYNTHETIC), simulated with the chosen readings."""

    speed_rpm: float
    angle_deg: np.ndarray
    norm: np.ndarray
    closure: object


def bench_reference(speed_rpm: float, n_revolutions: int, seed: int) -> BenchReference:
    """The bench truth recorded as the Figs. 4-7 and 9 notebooks record it (once per speed)."""
    from machdyn.models import simulate
    from machdyn.studies.rivola2002._acceleration import (_last_revolution,
                                                          theoretical_max_acceleration)
    from machdyn.studies.rivola2002._bench import record_bench, rivola2002_truth_model
    from machdyn.studies.rivola2002._closure import closure_events
    from machdyn.studies.rivola2002._params import load_rivola2002_bench
    bench = load_rivola2002_bench()
    n = int(n_revolutions)
    period = 60.0 / float(speed_rpm)
    truth_run = simulate(rivola2002_truth_model(speed_rpm), n * period,
                         output_rate_hz=float(bench["fs_simulation"]))
    rec = record_bench(truth_run, bench=bench, seed=seed)
    t_rec, acc_rec = rec.acceleration()
    ang, acc = _last_revolution(np.asarray(t_rec) + float(truth_run.time_s[0]), acc_rec, period, n)
    closure = closure_events(truth_run, period, revolution=n - 2)
    return BenchReference(float(speed_rpm), ang, acc / theoretical_max_acceleration(speed_rpm),
                          closure)


def _increased(values: Mapping) -> dict:
    out = dict(values)
    for nominal, increased in _BACKLASHES:
        out[nominal] = values[increased]
    return out


def _model_numbers(run, speed_rpm, n, bench: BenchReference) -> dict:
    """Figs. 4-7, 9 (position-dependent), 10, 11 and the Fig. 12/13 nominal parts of one run."""
    from machdyn.studies.rivola2002._acceleration import (_last_revolution,
                                                          phase_peaks,
                                                          theoretical_max_acceleration)
    from machdyn.studies.rivola2002._closure import closure_events
    from machdyn.studies.rivola2002._constant_stiffness import oscillation_period_deg
    from machdyn.studies.rivola2002._driveline import PulleySpeedCycle
    from machdyn.studies.rivola2002._forces import ContactForceCycle
    from machdyn.studies.rivola2002._params import (load_rivola2002_lift_law,
                                                    rivola2002_cam_pair)
    period = 60.0 / float(speed_rpm)
    w = float(speed_rpm) * np.pi / 30.0
    pair = rivola2002_cam_pair()
    a_max = theoretical_max_acceleration(speed_rpm)
    ang, acc = _last_revolution(run.time_s, run.coordinate("x5", "acceleration"), period, n)
    norm = acc / a_max
    rigid = pair.positive.evaluate(np.radians(ang))[2] * w * w / a_max
    out = {"angle_deg": ang, "norm": norm, "rigid_norm": rigid}
    pm = phase_peaks(ang, norm, PHASES)
    pb = phase_peaks(bench.angle_deg, bench.norm, PHASES)
    fig = _FIG_OF_SPEED.get(float(speed_rpm), f"{speed_rpm:.0f} rpm").replace(". ", "").lower()
    out[f"{fig}_opening_ratio"] = pm["opening (positive)"] / pb["opening (positive)"]
    out[f"{fig}_negative_ratio"] = pm["negative"] / pb["negative"]
    if float(speed_rpm) != 6500.0:
        return out
    ev = closure_events(run, period, revolution=n - 2)
    out["fig7_seat_angle"] = ev.first_impact_deg
    out["fig7_seat_minus_bench"] = ev.first_impact_deg - bench.closure.first_impact_deg
    out["fig7_separation_ratio"] = ev.max_separation_m / bench.closure.max_separation_m
    p9 = _figure_parameters("rivola2002_fig09_constant_stiffness")
    rigid_bench = pair.positive.evaluate(np.radians(bench.angle_deg))[2] * w * w / a_max
    out["_bench_period"] = oscillation_period_deg(bench.angle_deg, bench.norm - rigid_bench,
                                                  p9["negative_window_deg"])
    lo, hi = p9["second_positive_window_deg"]
    selb = (bench.angle_deg >= lo) & (bench.angle_deg < hi)
    out["_bench_peak2"] = float(np.max(bench.norm[selb]))
    period9, peak9 = _fig9(ang, norm, rigid, p9)
    out["fig9_position_period_ratio"] = period9 / out["_bench_period"]
    out["fig9_position_peak_ratio"] = peak9 / out["_bench_peak2"]
    # Fig. 10: the last revolution of joint 4, as contact_force_cycle cuts it
    t = run.time_s
    sel = (t >= (n - 1) * period) & (t < n * period)
    fang = 360.0 * (t[sel] - (n - 1) * period) / period
    facc = pair.positive.evaluate(np.radians(fang))[2] * w * w
    force = ContactForceCycle(float(speed_rpm), "nominal", fang, run.force("joint4")[sel], facc)
    out["fig10_share"] = force.share_in_positive_acceleration()
    out["_opening_peak"] = _opening_peak(force)
    # Fig. 11: pulley and flywheel over the last revolution, as pulley_speed_cycle cuts them
    tau2 = float(_table1()["tau2"])
    to_rpm = 30.0 / np.pi
    cyc = PulleySpeedCycle(float(speed_rpm), 1.0, fang,
                           run.coordinate("theta1", "velocity")[sel] * to_rpm,
                           run.coordinate("phi2", "velocity")[sel] * tau2 * to_rpm)
    up, down = cyc.excursion_percent()
    fly_up, fly_down = cyc.excursion_percent("flywheel")
    out["fig11_pulley_max"] = float(np.max(cyc.pulley_rpm))
    out["fig11_pulley_min"] = float(np.min(cyc.pulley_rpm))
    out["fig11_oscillation"] = (up - down) / 2.0
    out["fig11_flywheel"] = max(fly_up, -fly_down)
    # Fig. 13 nominal closure (the revolution from the opening-ramp start)
    start = float(np.degrees(load_rivola2002_lift_law()["opening_ramp_start"]))
    hold = float(_figure_parameters("rivola2002_fig13_broken_spring")["hold_deg"])
    out["_closure13"] = closure_events(run, period, hold_deg=hold, revolution=n - 2,
                                       start_deg=start)
    return out


def _fig9(ang, norm, rigid, p9):
    from machdyn.studies.rivola2002._constant_stiffness import oscillation_period_deg
    period = oscillation_period_deg(ang, norm - rigid, p9["negative_window_deg"])
    lo, hi = p9["second_positive_window_deg"]
    sel = (ang >= lo) & (ang < hi)
    return period, float(np.max(norm[sel]))


#: the opening phase of the Fig. 12 notebook (where the force peak is compared) [deg]
FIG12_OPENING_DEG = (100.0, 160.0)


def _opening_peak(force) -> float:
    sel = (force.angle_deg >= FIG12_OPENING_DEG[0]) & (force.angle_deg < FIG12_OPENING_DEG[1])
    return float(np.max(force.force_n[sel]))


def _simulate(model, speed_rpm, n):
    from machdyn.models import simulate
    return simulate(model, int(n) * 60.0 / float(speed_rpm), output_rate_hz=MODEL_OUTPUT_RATE_HZ)


def reported_numbers(values: Mapping, *, speeds_rpm=(6500.0,), n_revolutions: int = 5,
                     benches: Mapping, cache: dict | None = None) -> dict:
    """Every reported number with the given table values.

    Parameters
    ----------
    values : Mapping
        Table 1 + model values (:func:`table_values`, :func:`with_reading`).
    speeds_rpm : sequence of float
        Figs. 4-6 speeds (6500 rpm must be among them: Figs. 7, 9-13).
    n_revolutions : int
        Revolutions per run (>= 3; the last analysed, as the figure notebooks).
    benches : Mapping
        speed -> :class:`BenchReference`.
    cache : dict, optional
        Run results keyed by the effective values of each run; a run whose values equal a
        cached one (e.g. the nominal run of an increased-backlash alternative) is reused.
    """
    from machdyn.studies.rivola2002._constant_stiffness import with_constant_rocker_stiffness
    from machdyn.studies.rivola2002._forces import ContactForceCycle
    if 6500.0 not in [float(s) for s in speeds_rpm]:
        raise MachdynInputError("speeds_rpm must include 6500 (Figs. 7, 9-13)",
                                field="speeds_rpm", fix="add 6500.0")
    n = int(n_revolutions)
    if n < 3:
        raise MachdynInputError(f"n_revolutions must be >= 3, got {n}", field="n_revolutions",
                                fix="give 3 (fast) or 5")
    cache = {} if cache is None else cache

    def key(kind, vals, rpm):
        return (kind, float(rpm), n, tuple(sorted((k, _fingerprint(v)) for k, v in vals.items())))

    def cached(kind, vals, rpm, compute):
        k = key(kind, vals, rpm)
        if k not in cache:
            cache[k] = compute()
        return cache[k]

    out = {}
    for rpm in speeds_rpm:
        rpm = float(rpm)
        nums = cached("nominal", values, rpm, lambda: _model_numbers(
            _simulate(rivola2002_12dof_from_values(values, rpm), rpm, n), rpm, n, benches[rpm]))
        out.update({k: v for k, v in nums.items() if not k.startswith("_")
                    and k not in ("angle_deg", "norm", "rigid_norm")})
        if rpm == 6500.0:
            nominal = nums
    period = 60.0 / 6500.0
    w = 6500.0 * np.pi / 30.0
    p9 = _figure_parameters("rivola2002_fig09_constant_stiffness")

    def constant():
        from machdyn.studies.rivola2002._acceleration import (_last_revolution,
                                                              theoretical_max_acceleration)
        model = with_constant_rocker_stiffness(rivola2002_12dof_from_values(values, 6500.0),
                                               table=values)
        run = _simulate(model, 6500.0, n)
        ang, acc = _last_revolution(run.time_s, run.coordinate("x5", "acceleration"), period, n)
        a_max = theoretical_max_acceleration(6500.0)
        from machdyn.studies.rivola2002._params import rivola2002_cam_pair
        rigid = rivola2002_cam_pair().positive.evaluate(np.radians(ang))[2] * w * w / a_max
        return _fig9(ang, acc / a_max, rigid, p9)

    period9, peak9 = cached("constant", values, 6500.0, constant)
    out["fig9_constant_period_ratio"] = period9 / nominal["_bench_period"]
    out["fig9_constant_peak_ratio"] = peak9 / nominal["_bench_peak2"]

    inc_values = _increased(values)

    def increased():
        from machdyn.studies.rivola2002._params import rivola2002_cam_pair
        run = _simulate(rivola2002_12dof_from_values(inc_values, 6500.0), 6500.0, n)
        t = run.time_s
        sel = (t >= (n - 1) * period) & (t < n * period)
        ang = 360.0 * (t[sel] - (n - 1) * period) / period
        acc = rivola2002_cam_pair().positive.evaluate(np.radians(ang))[2] * w * w
        return _opening_peak(ContactForceCycle(6500.0, "increased", ang,
                                               run.force("joint4")[sel], acc))

    peak_inc = cached("increased", inc_values, 6500.0, increased)
    out["fig12_rise"] = 100.0 * (peak_inc / nominal["_opening_peak"] - 1.0)

    def broken():
        from machdyn.studies.rivola2002._closure import closure_events
        from machdyn.studies.rivola2002._params import load_rivola2002_lift_law
        model = rivola2002_12dof_from_values(values, 6500.0)
        model = model.without_element("return_spring").without_element("return_spring_b")
        run = _simulate(model, 6500.0, n)
        start = float(np.degrees(load_rivola2002_lift_law()["opening_ramp_start"]))
        hold = float(_figure_parameters("rivola2002_fig13_broken_spring")["hold_deg"])
        return closure_events(run, period, hold_deg=hold, revolution=n - 2, start_deg=start)

    # k6'' does not enter the broken-spring model: its value is left out of that run's key
    broken_values = {k: v for k, v in values.items() if k != "k6pp"}
    ev_b = cached("broken", broken_values, 6500.0, broken)
    ev_n = nominal["_closure13"]
    out["fig13_delay"] = ev_b.final_closure_deg - ev_n.final_closure_deg
    out["fig13_off_seat_more"] = ev_b.off_seat_deg - ev_n.off_seat_deg
    return out


def _reference(scale, chosen: float) -> float:
    """The scale a change is divided by: |chosen| (None), a fixed number, or
    ``{about: x}`` = |chosen - x| (an excursion about a mean, e.g. the pulley speed about
    the 6500 rpm camshaft speed)."""
    if scale is None:
        return abs(float(chosen))
    if isinstance(scale, Mapping):
        if set(scale) != {"about"}:
            raise MachdynInputError(f"reference scale {dict(scale)!r}", file=resolve(SENSITIVITY_RUN_FILE),
                                    field="parameters.reference_scales",
                                    fix="give a number or {about: <value>}")
        return abs(float(chosen) - float(scale["about"]))
    return float(scale)


def _value_text(v, unit: str) -> str:
    if isinstance(v, tuple):
        return " ÷ ".join(f"{x:.4g}" for x in v) + f" {unit}"
    return f"{v:.4g} {unit}"


def sensitivity_table(alternatives, *, speeds_rpm=(6500.0,), n_revolutions: int = 5,
                      seed: int = 2002, threshold: float = 0.10,
                      reference_scales: Mapping | None = None, progress: bool = True):
    """Each (parameter, alternative reading, reported number): chosen, alternative, change.

    Parameters
    ----------
    alternatives : list of ReadingAlternatives
        :func:`load_sensitivity_alternatives` (possibly a subset).
    speeds_rpm, n_revolutions, seed
        Figs. 4-6 speeds, revolutions per run, bench noise seed.
    threshold : float
        Relative change that flags a reading as mattering (the issue's 10 %).
    reference_scales : Mapping, optional
        number key -> the scale the change is divided by, instead of |the chosen value|:
        a number, or ``{about: x}`` for |chosen - x| (run file).
    progress : bool
        A progress bar (tqdm) over the alternative readings.

    Returns
    -------
    (pandas.DataFrame, dict)
        Columns ``parameter, row, chosen, alternative, why, item, number, key, unit,
        value_chosen, value_alternative, change, reference, relative_change, flag,
        criterion_holds``; and ``info`` (``wall_s``, ``runs``, ``kernel_signatures``
        before/after the alternatives, ``chosen`` numbers).
    """
    import time

    import pandas as pd

    from machdyn.integrators.specialise import kernel_signature_count
    t0 = time.perf_counter()
    scales = dict(reference_scales or {})
    speeds = [float(s) for s in speeds_rpm]
    benches = {s: bench_reference(s, n_revolutions, seed) for s in speeds}
    cache: dict = {}
    base = table_values()
    chosen = reported_numbers(base, speeds_rpm=speeds, n_revolutions=n_revolutions,
                              benches=benches, cache=cache)
    sig_after_chosen = kernel_signature_count()
    # compile the broken-spring / constant structures before counting: done by the chosen run
    todo = [(a, r) for a in alternatives for r in a.readings]
    bar = None
    if progress:
        from tqdm.auto import tqdm
        bar = tqdm(total=len(todo), desc="alternative readings", unit="reading")
    numbers = {n.key: n for n in _numbers(speeds)}
    rows = []
    for alt, reading in todo:
        vals = with_reading(base, alt, reading)
        got = reported_numbers(vals, speeds_rpm=speeds, n_revolutions=n_revolutions,
                               benches=benches, cache=cache)
        unit = _table1().unit_si(alt.symbol)
        for k, num in numbers.items():
            c, a = float(chosen[k]), float(got[k])
            ref = _reference(scales.get(k), c)
            rel = (a - c) / ref if ref > 0 else (0.0 if a == c else float("inf"))
            rows.append({"parameter": " = ".join((alt.symbol, *alt.also)), "symbol": alt.symbol,
                         "row": alt.row, "chosen": _value_text(base[alt.symbol], unit),
                         "alternative": _value_text(reading.value, unit), "why": reading.why,
                         "item": num.item, "number": num.quantity, "key": k, "unit": num.unit,
                         "value_chosen": c, "value_alternative": a, "change": a - c,
                         "reference": ref, "relative_change": rel,
                         "flag": bool(abs(rel) > threshold),
                         "criterion_holds": bool(criterion(k, a)[2])})
        if bar is not None:
            bar.update(1)
    if bar is not None:
        bar.close()
    info = {"wall_s": time.perf_counter() - t0, "runs": len(cache),
            "kernel_signatures_after_chosen": sig_after_chosen,
            "kernel_signatures_after_all": kernel_signature_count(),
            "chosen": {k: float(chosen[k]) for k in numbers}, "readings": len(todo)}
    return pd.DataFrame(rows), info


def flagged_pairs(table):
    """One line per (parameter, number) whose largest |relative change| exceeds the threshold.

    The reading that moves the number most is kept (``table`` from :func:`sensitivity_table`).
    """
    flagged = table[table["flag"]]
    if flagged.empty:
        return flagged
    idx = flagged["relative_change"].abs().groupby([flagged["parameter"], flagged["key"]]).idxmax()
    return flagged.loc[sorted(idx.values)].reset_index(drop=True)


def sensitivity_matrix(table):
    """|relative change| as a (reading x number) matrix: (labels_y, labels_x, keys, values)."""
    readings = list(dict.fromkeys(zip(table["parameter"], table["alternative"], table["row"])))
    keys = list(dict.fromkeys(table["key"]))
    items = dict(zip(table["key"], table["item"]))
    m = np.full((len(readings), len(keys)), np.nan)
    pos = {r: i for i, r in enumerate(readings)}
    col = {k: j for j, k in enumerate(keys)}
    for p, a, r, k, v in zip(table["parameter"], table["alternative"], table["row"], table["key"],
                             table["relative_change"]):
        m[pos[(p, a, r)], col[k]] = abs(float(v))
    ylabels = [f"{p} = {a} (row {r})" for p, a, r in readings]
    xlabels = [f"{items[k]}: {k.split('_', 1)[1].replace('_', ' ')}" for k in keys]
    return ylabels, xlabels, keys, m


def write_sensitivity_table(table, output_dir, name: str = "sensitivity") -> tuple:
    """The table as ``<name>.csv`` and ``<name>.md`` in ``output_dir``, atomically.

    Returns
    -------
    (Path, Path)
    """
    from pathlib import Path

    from machdyn.io.atomic import atomic_write_text
    out = Path(output_dir)
    out.mkdir(parents=True, exist_ok=True)
    cols = ["parameter", "row", "chosen", "alternative", "item", "number", "unit",
            "value_chosen", "value_alternative", "relative_change", "flag"]
    csv = atomic_write_text(out / f"{name}.csv", table.to_csv(index=False, float_format="%.6g"))
    lines = ["| " + " | ".join(cols) + " |", "|" + "---|" * len(cols)]
    for rec in table[cols].itertuples(index=False):
        cells = []
        for c, v in zip(cols, rec):
            if c == "relative_change":
                cells.append(f"{100 * v:+.1f} %")
            elif isinstance(v, float):
                cells.append(f"{v:.4g}")
            elif isinstance(v, (bool, np.bool_)):
                cells.append("**> 10 %**" if v else "")
            else:
                cells.append(str(v).replace("|", "/"))
        lines.append("| " + " | ".join(cells) + " |")
    md = atomic_write_text(out / f"{name}.md", "\n".join(lines) + "\n")
    return csv, md
