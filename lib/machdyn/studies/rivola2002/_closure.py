"""Rivola, Carlini & Dalpiaz (c. 2002), Figs. 7 and 13: the valve closure.

Seat events of a run over its last revolution: where the head first reaches the seat, the
bounces (separations) that follow and their height, and where it stays closed for good.
Read from the model's own seat contact (its state) and the head coordinate; a bench run is
read the same way from the truth (SYNTHETIC).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from machdyn.errors import MachdynInputError

__all__ = ["ClosureEvents", "closure_events"]


@dataclass(frozen=True)
class ClosureEvents:
    """Valve closure over one revolution.

    Attributes
    ----------
    first_impact_deg : float
        Camshaft angle of the first head/seat contact after the maximum lift [deg].
    final_closure_deg : float
        Angle after which the seat stays closed for at least ``hold_deg`` [deg].
    bounces : list of (float, float)
        (lift-off, re-contact) angles of each separation between the two [deg].
    max_separation_m : float
        Largest head lift between the first impact and the final closure [m].
    closed_at_end : bool
        The seat is closed at the end of the analysed revolution (``start_deg + 360``). False:
        the valve was never closed for good; ``final_closure_deg`` is then the last sample
        and only a lower bound of the closure, bounded by the window.
    off_seat_deg : float
        Camshaft angle the head spends off its seat between the first impact and the end of
        the analysed revolution [deg] (the sum of the bounces' durations and of a final float).
    """

    first_impact_deg: float
    final_closure_deg: float
    bounces: list
    max_separation_m: float
    closed_at_end: bool = True
    off_seat_deg: float = 0.0


def closure_events(result, period_s: float, *, seat: str = "seat", head: str = "x5",
                   revolution: int | None = None, hold_deg: float = 30.0,
                   start_deg: float = 100.0) -> ClosureEvents:
    """Seat events of the valve closure in one revolution of a run.

    Parameters
    ----------
    result : machdyn.models.SimulationResult
    period_s : float
        Camshaft period [s] (the run starts at angle 0).
    seat, head : str
        Ids of the seat contact element and the head coordinate.
    revolution : int, optional
        Which revolution (0-based; default the last complete one).
    hold_deg : float
        How long the seat must stay closed to count as the final closure [deg].
    start_deg : float
        Angle where the analysed revolution starts (default 100 deg, in the dwell before the
        opening ramp, so a valve that floats off its seat in the dwell is followed up to the
        next opening); angles are returned in [start_deg, start_deg + 360). Give the lift
        law's ``opening_ramp_start`` to end the revolution where the cam begins the next
        opening: a valve not closed by then is never closed for good (``closed_at_end``).
    """
    t = np.asarray(result.time_s, float)
    t_start = float(start_deg) / 360.0 * period_s
    n_full = int(np.floor((t[-1] - t_start) / period_s + 1e-9))
    k = n_full - 1 if revolution is None else int(revolution)
    if n_full < 1 or not 0 <= k < n_full:
        raise MachdynInputError(f"the run holds {n_full} complete revolutions, asked {k}",
                                field="revolution", fix="simulate longer or pick another")
    sel = (t >= k * period_s + t_start) & (t < (k + 1) * period_s + t_start)
    ang = float(start_deg) + 360.0 * (t[sel] - k * period_s - t_start) / period_s
    closed = np.asarray(result.state(seat), float)[sel] != 0
    x = np.asarray(result.coordinate(head), float)[sel]
    i_top = int(np.argmax(x))
    after = np.arange(i_top, ang.size)
    hits = after[closed[after]]
    if hits.size == 0:
        raise MachdynInputError("the valve never reaches its seat after the maximum lift",
                                field=seat, fix="check the run (speed, revolution)")
    i0 = int(hits[0])
    step = float(np.median(np.diff(ang)))
    need = max(1, int(round(hold_deg / step)))
    bounces = []
    i_final = None
    i = i0
    while i < ang.size:
        if closed[i]:
            j = i
            while j < ang.size and closed[j]:
                j += 1
            if j - i >= need or j == ang.size:
                i_final = i
                break
            # lift-off at j, next contact at the next closed sample
            nxt = j
            while nxt < ang.size and not closed[nxt]:
                nxt += 1
            bounces.append((float(ang[j]), float(ang[nxt - 1]) if nxt < ang.size else float(ang[-1])))
            i = nxt
        else:
            i += 1
    if i_final is None:
        i_final = ang.size - 1
    sep = float(np.max(x[i0:i_final + 1])) if i_final > i0 else 0.0
    off_seat = float(np.count_nonzero(~closed[i0:])) * step
    return ClosureEvents(float(ang[i0]), float(ang[i_final]), bounces, max(sep, 0.0),
                         bool(closed[-1]), off_seat)
