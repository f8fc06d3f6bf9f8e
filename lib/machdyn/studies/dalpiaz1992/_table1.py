"""Table 1 of Dalpiaz & Maggiore 1992: parameters, Eq. (2) reduction, natural frequencies.

The notebook ``dalpiaz1992_table1_parameters`` regenerates Table 1 from the two parameter
files (``params/dalpiaz1992_table1.yaml``: the values as printed;
``params/dalpiaz1992_model_adjustments.yaml``: the re-readings, the one stiffness adjustment
and the reconstructed quantities the paper does not print), the reduced values of Eq. (2)
and the natural frequencies of the linearised model over the stroke (Sec. 3.1: "only
instantaneous values of the natural frequencies can be computed"). The argument for every
reading is docs/reconstruction-dalpiaz1992.md; this module only computes and lists.
"""
from __future__ import annotations

from typing import NamedTuple

import numpy as np

from machdyn.integrators.stability import DAMPING_RULE, STIFFNESS_RULE
from machdyn.models import PositionTable, load_model, natural_frequencies_over_stroke
from machdyn.models.reduction import reduce_dalpiaz1992
from machdyn.params import ParamTable, load_table
from machdyn.paths import resolve

__all__ = ["PAPER_MODEL_FILE", "ParameterEntry",
           "FrequencyRanges", "table1_parameter_listing", "parameter_listing_markdown",
           "reduced_parameter_listing", "natural_frequency_ranges",
           "model_with_linkage_reading", "paper_time_step_rule"]

# one definition of each file path (the bench module owns them)
from machdyn.studies.dalpiaz1992._bench import (  # noqa: E402
    ADJUSTMENTS_FILE, TABLE1_FILE, MODEL_FILE as PAPER_MODEL_FILE)

#: Status of a listed value.
AS_PRINTED = "as printed"
RECONSTRUCTED_READING = "as printed, garbled part reconstructed"
RE_READ = "re-read"
ADJUSTED = "adjusted"
NOT_IN_PAPER = "reconstructed (not in the paper)"


class ParameterEntry(NamedTuple):
    """One line of the parameter listing.

    Attributes
    ----------
    symbol : str
        Paper symbol as printed (``k2'''``), or the file key when the paper has none.
    key : str
        Key in the parameter file (``k2ppp``).
    description : str
        What the value is.
    printed : str
        Table 1's value with its unit as the paper prints it ("" if not in Table 1).
    model : str
        The value the model uses, unit of the file ("" if the model uses Table 1's).
    status : str
        ``"as printed"``, ``"as printed, garbled part reconstructed"``, ``"re-read"``,
        ``"adjusted"`` or ``"reconstructed (not in the paper)"``.
    source : str
        The source note (Table 1 file; for a replaced value, the adjustment's note).
    """

    symbol: str
    key: str
    description: str
    printed: str
    model: str
    status: str
    source: str


class FrequencyRanges(NamedTuple):
    """Natural frequencies of the linearised model over the stroke.

    Attributes
    ----------
    position_m : numpy.ndarray
        Positions of the coordinate carrying the position dependence (paper: x2) [m].
    frequencies_hz : numpy.ndarray
        ``(n_positions, n_dof)`` natural frequencies, ascending per row [Hz].
    ranges_hz : list of (float, float)
        ``(min, max)`` over the stroke per mode [Hz] (fn1, fn2, fn3 for the paper model).
    """

    position_m: np.ndarray
    frequencies_hz: np.ndarray
    ranges_hz: list


def _fmt_number(v) -> str:
    return f"{v:.6g}"


def _fmt_value(entry: dict) -> str:
    """Value of a file entry in the file's own unit, e.g. ``6.5 ÷ 11.1 MN/m``."""
    v = entry["value"]
    unit = entry["unit"]
    unit_txt = "" if unit == "1" else f" {unit}"
    if isinstance(v, dict):
        y = np.asarray(v["y"], float)
        return (f"table over x2 ({len(y)} nodes, {_fmt_number(y.min())} ÷ "
                f"{_fmt_number(y.max())}{unit_txt})")
    if isinstance(v, (list, tuple)):
        return f"{_fmt_number(v[0])} ÷ {_fmt_number(v[1])}{unit_txt}"
    return f"{_fmt_number(v)}{unit_txt}"


def _one_line(text: str) -> str:
    return " ".join(str(text).split())


def _load(table_or_path) -> ParamTable:
    if isinstance(table_or_path, ParamTable):
        return table_or_path
    return load_table(resolve(table_or_path))


def table1_parameter_listing(table1=TABLE1_FILE, adjustments=ADJUSTMENTS_FILE
                             ) -> list[ParameterEntry]:
    """Every Table 1 value as printed, with the model's re-reading or adjustment, then the
    reconstructed values the paper does not print.

    Parameters
    ----------
    table1 : str, Path or ParamTable
        Table 1 as printed (default ``params/dalpiaz1992_table1.yaml``).
    adjustments : str, Path or ParamTable
        Re-readings / adjustments / reconstructions, loaded after Table 1 (default
        ``params/dalpiaz1992_model_adjustments.yaml``): a symbol present in both replaces
        Table 1's value in the model.

    Returns
    -------
    list of ParameterEntry
        Table 1 symbols in file order, then the adjustment-only symbols. A replaced value
        is ``"re-read"`` when its source note calls it a re-reading, ``"adjusted"``
        otherwise (the note then gives the factor and the reason).
    """
    t1, adj = _load(table1), _load(adjustments)
    out = []
    for key in t1:
        e = t1.entry(key)
        printed = _fmt_value(e)
        if key in adj:
            a = adj.entry(key)
            status = RE_READ if "re-reading" in a["source"].lower() else ADJUSTED
            note = a["source"] + (f" [{a['notes']}]" if a.get("notes") else "")
            out.append(ParameterEntry(e.get("symbol", key), key, _one_line(e.get("description", "")),
                                      printed, _fmt_value(a), status, _one_line(note)))
        else:
            status = RECONSTRUCTED_READING if t1.is_reconstructed(key) else AS_PRINTED
            out.append(ParameterEntry(e.get("symbol", key), key, _one_line(e.get("description", "")),
                                      printed, "", status, _one_line(e["source"])))
    for key in adj:
        if key in t1:
            continue
        a = adj.entry(key)
        out.append(ParameterEntry(a.get("symbol", key), key, _one_line(a.get("description", "")),
                                  "", _fmt_value(a), NOT_IN_PAPER, _one_line(a["source"])))
    return out


def _md_cell(text: str) -> str:
    return str(text).replace("|", "\\|")


def parameter_listing_markdown(entries, *, title: str | None = None,
                               printed_header: str = "Table 1 (as printed)") -> str:
    """A markdown table of :func:`table1_parameter_listing` (or reduced) entries.

    Parameters
    ----------
    entries : sequence of ParameterEntry
    title : str, optional
        A heading line placed above the table.
    printed_header : str
        Header of the ``printed`` column (``"Eq. (2)"`` for the reduced listing).

    Returns
    -------
    str
        Markdown text (columns symbol, key, Table 1 as printed, model value, status,
        description, source).
    """
    head = ["symbol", "key", printed_header, "model value", "status", "description",
            "source"]
    lines = [] if title is None else [f"## {title}", ""]
    lines.append("| " + " | ".join(head) + " |")
    lines.append("|" + "---|" * len(head))
    for e in entries:
        cells = [e.symbol, e.key, e.printed, e.model or "(Table 1)", e.status, e.description,
                 e.source]
        lines.append("| " + " | ".join(_md_cell(c) for c in cells) + " |")
    return "\n".join(lines) + "\n"


_REDUCED = (  # key, symbol, Eq. (2) expression, unit, description
    ("m1", "m1", "m1'/i^2", "kg", "lower lever + rollers reduced to the upper arc"),
    ("k1", "k1", "k1'/i^2", "N/m", "cam rib (Hertz excluded) reduced"),
    ("k2", "k2", "1/(i^2/k2' + (1+i)^2/k2'' + 1/k2''')", "N/m", "condensed lever stiffness"),
    ("c1", "c1", "q k1", "N s/m", "cam-roller damper while in contact (c = q k)"),
    ("c2", "c2", "q k2", "N s/m", "lever damper (series rule of Eq. (2) with c = q k)"),
    ("g1_normal", "g1 (normal)", "g1' i", "m", "cam-roller backlash reduced, sound"),
    ("g1_increased", "g1 (increased)", "g1' i", "m", "cam-roller backlash reduced, increased"),
)


def reduced_parameter_listing(table1=TABLE1_FILE, adjustments=ADJUSTMENTS_FILE
                              ) -> list[ParameterEntry]:
    """The reduced quantities of Eq. (2), Dalpiaz & Maggiore 1992, from the two files.

    Parameters
    ----------
    table1, adjustments : str, Path or ParamTable
        As in :func:`table1_parameter_listing`.

    Returns
    -------
    list of ParameterEntry
        ``m1`` [kg], ``k1``, ``k2`` [N/m], ``c1``, ``c2`` [N s/m], ``g1`` [m] (SI values in
        ``model``, the Eq. (2) expression in ``printed``), computed by
        :func:`machdyn.models.reduction.reduce_dalpiaz1992`.
    """
    red = reduce_dalpiaz1992(_load(table1), _load(adjustments))
    return [ParameterEntry(sym, key, desc, expr, f"{red[key]:.6g} {unit}",
                           "Eq. (2)", "Eq. (2), Dalpiaz & Maggiore 1992; machdyn.models.reduction")
            for key, sym, expr, unit, desc in _REDUCED]


def natural_frequency_ranges(model=PAPER_MODEL_FILE, *, n_positions: int = 81) -> FrequencyRanges:
    """Linearised natural frequencies of a model over its stroke and their ranges.

    Sec. 3.1 / Table 1, Dalpiaz & Maggiore 1992: gaps closed, damping and friction
    neglected, parameters at each position of the mechanism.

    Parameters
    ----------
    model : Model or path
        The model (default the paper model ``params/models/dalpiaz1992_3dof.yaml``).
    n_positions : int
        Positions evenly over the stroke of the tabulated coordinate (x2).

    Returns
    -------
    FrequencyRanges
        Positions [m], frequencies [Hz] and the per-mode (min, max) [Hz].
    """
    if not hasattr(model, "compile"):
        model = load_model(resolve(model))
    x, f = natural_frequencies_over_stroke(model, n=n_positions)
    return FrequencyRanges(x, f, [(float(f[:, j].min()), float(f[:, j].max()))
                                  for j in range(f.shape[1])])


def model_with_linkage_reading(model, *, T_max: float, k3_top_n_m: float,
                               k3_bottom_n_m: float | None = None, n_nodes: int = 41):
    """The paper model with another reading of Table 1's T and k3 ranges.

    The coupling ratio T(x2) = dy2/dx2, the rod stiffness k3(x2) and the rod angle (friction
    normal force) are re-tabulated with the reconstructed linkage laid out for
    ``T_max`` -> 1.00 (:func:`machdyn.kinematics.dalpiaz1992_linkage_table`), e.g. the literal
    reading ``T_max = 1.616``, ``k3 = 6.5 ÷ 11.1 MN/m``.

    Parameters
    ----------
    model : Model
        The paper model (its coupling ``y2``, elements ``rod`` and ``guide_friction``).
    T_max : float
        T at the bottom of the stroke (x2 = 0) [-].
    k3_top_n_m : float
        k3 at the top of the stroke [N/m].
    k3_bottom_n_m : float, optional
        k3 at the bottom [N/m] (default the reconstruction's 11.1 MN/m).
    n_nodes : int
        Table nodes over the stroke.

    Returns
    -------
    Model
    """
    from machdyn.kinematics import dalpiaz1992_linkage_table
    tab = dalpiaz1992_linkage_table(n_nodes, T_max=T_max, k_bottom_n_m=k3_bottom_n_m,
                                    k_top_n_m=k3_top_n_m)
    new = model.with_coupling("y2", ratio_x=tab["x2"], ratio=tab["T"])
    new = new.with_params("rod", stiffness=PositionTable(tab["x2"], tab["k3"], "x2"))
    new = new.with_params("guide_friction",
                          normal_ratio=PositionTable(tab["x2"], tab["tan_rod_angle"], "x2"))
    new.validate()
    return new


def paper_time_step_rule(omega_max_rad_s: float, q_s: float) -> tuple[float, float]:
    """The paper's stability conditions of the explicit FD scheme.

    Sec. 3.1, Dalpiaz & Maggiore 1992 (after Levy & Wilkinson):
    ``dt < 0.31 / Omega_max`` and ``dt < 0.25 / (q Omega_max^2)``.

    Parameters
    ----------
    omega_max_rad_s : float
        Highest natural frequency over the stroke [rad/s] (Table 1: 2 pi 1700 Hz).
    q_s : float
        Damping proportionality constant ``c = q k`` [s].

    Returns
    -------
    (float, float)
        The stiffness and the damping limits [s].
    """
    om = float(omega_max_rad_s)
    return STIFFNESS_RULE / om, DAMPING_RULE / (float(q_s) * om * om)
