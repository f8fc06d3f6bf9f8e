"""Rivola, Carlini & Dalpiaz (c. 2002), Fig. 11: camshaft-pulley speed over one revolution.

The 12-dof model's pulley theta1 and flywheel phi2 (reduced to the camshaft by tau2) over
the last simulated revolution at a camshaft speed, and the what-if of a stiffer second belt
(the span stiffness of belt 2 scaled, the pre-load kept; its damper c = q_belt k scales
with it) that shows the belt compliance as the
cause of the pulley-speed oscillation (Sect. 5).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from machdyn.errors import MachdynInputError
from machdyn.models import simulate
from machdyn.studies.rivola2002._drive import rivola2002_12dof
from machdyn.studies.rivola2002._params import load_rivola2002_table1

__all__ = ["PulleySpeedCycle", "pulley_speed_cycle"]


@dataclass(frozen=True)
class PulleySpeedCycle:
    """Speeds over the last simulated revolution (Fig. 11).

    Attributes
    ----------
    speed_rpm : float
        Mean camshaft speed [rev/min].
    belt2_scale : float
        Factor on kb2 (1: Table 1).
    angle_deg : numpy.ndarray
        Camshaft angle at the mean speed [deg].
    pulley_rpm, flywheel_rpm : numpy.ndarray
        Camshaft pulley theta1 and flywheel phi2 x tau2 speeds [rev/min].
    """

    speed_rpm: float
    belt2_scale: float
    angle_deg: np.ndarray
    pulley_rpm: np.ndarray
    flywheel_rpm: np.ndarray

    def excursion_percent(self, which: str = "pulley") -> tuple:
        """(max, min) of the speed relative to the mean camshaft speed [%]."""
        if which not in ("pulley", "flywheel"):
            raise MachdynInputError(f"unknown speed '{which}'", field="which",
                                    fix="use 'pulley' or 'flywheel'")
        w = self.pulley_rpm if which == "pulley" else self.flywheel_rpm
        return (100.0 * (np.max(w) / self.speed_rpm - 1.0),
                100.0 * (np.min(w) / self.speed_rpm - 1.0))


def pulley_speed_cycle(speed_rpm: float = 6500.0, *, n_revolutions: int = 4,
                       belt2_scale: float = 1.0) -> PulleySpeedCycle:
    """Camshaft-pulley and flywheel speed over one revolution of the 12-dof model.

    Parameters
    ----------
    speed_rpm : float
        Mean camshaft speed [rev/min].
    n_revolutions : int
        Revolutions from the nominal-speed start (>= 2); the last one is returned.
    belt2_scale : float
        Factor on the second belt's stiffness kb2 (> 0), the stiffer-belt what-if.
    """
    if int(n_revolutions) < 2 or not belt2_scale > 0:
        raise MachdynInputError("need n_revolutions >= 2 and belt2_scale > 0",
                                field="n_revolutions/belt2_scale", fix="e.g. 4 and 1.0")
    n = int(n_revolutions)
    model = rivola2002_12dof(speed_rpm)
    if belt2_scale != 1.0:
        k = float(model.element("belt2").params["span_stiffness"])
        model = model.with_params("belt2", span_stiffness=k * float(belt2_scale))
    period = 60.0 / float(speed_rpm)
    r = simulate(model, n * period, output_rate_hz=50000)
    t = r.time_s
    sel = (t >= (n - 1) * period) & (t < n * period)
    tau2 = float(load_rivola2002_table1()["tau2"])
    to_rpm = 30.0 / np.pi
    return PulleySpeedCycle(float(speed_rpm), float(belt2_scale),
                            360.0 * (t[sel] - (n - 1) * period) / period,
                            r.coordinate("theta1", "velocity")[sel] * to_rpm,
                            r.coordinate("phi2", "velocity")[sel] * tau2 * to_rpm)
