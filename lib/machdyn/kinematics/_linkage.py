"""Lever - connecting rod - translating member linkage (an offset slider-crank).

Geometry (plane): the lever pivots at the origin; its upper extremity P is at radius R2
and lever angle alpha, ``P = R2 (cos alpha, sin alpha)``; the translating member moves
along the line ``x = e`` (axis offset e); a rod of length L joins P to the member pin
``S = (e, y_s)`` with ``y_s = R2 sin alpha + sqrt(L^2 - u^2)``, ``u = e - R2 cos alpha``.
The lever coordinate is the arc ``x2 = R2 (alpha - alpha0)``. Then

* rod angle from the member axis: ``tan psi = u / sqrt(L^2 - u^2)``,
* coupling ratio (Table 1 "T = dy2/dx2", Dalpiaz & Maggiore 1992):
  ``T = cos alpha - sin alpha tan psi = cos(alpha + psi) / cos psi``,
* the guide reaction (normal force of the prismatic pair) for an axial rod-force
  component F: ``N = |F| |tan psi|``.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from machdyn.errors import MachdynInputError

__all__ = ["LeverRodSlider", "OverhangStiffness", "tabulate_linkage"]


@dataclass(frozen=True)
class LeverRodSlider:
    """Exact kinematics of the lever upper arm, connecting rod and translating member.

    Attributes
    ----------
    lever_radius_m : float
        R2, pivot to lever-rod pin [m].
    rod_length_m : float
        L, lever-rod pin to rod-member pin [m].
    axis_offset_m : float
        e, distance of the member axis from the lever pivot [m].
    start_angle_rad : float
        alpha0, lever angle at x2 = 0 [rad] (0 = lever perpendicular to the member axis).
    stroke_m : float
        x2 stroke (arc of radius R2) the linkage was laid out for [m].
    """

    lever_radius_m: float
    rod_length_m: float
    axis_offset_m: float
    start_angle_rad: float
    stroke_m: float

    @classmethod
    def fit(cls, T_start: float, T_end: float = 1.0, *, stroke_m: float,
            lever_radius_m: float, rod_length_m: float) -> "LeverRodSlider":
        """Lay out the linkage so that T goes from ``T_start`` (x2 = 0) to ``T_end = 1``.

        The stroke ends with the lever perpendicular to the member axis (alpha = 0, where
        T = 1 exactly for any rod angle), so ``alpha0 = -stroke / R2``; the rod angle at the
        start follows in closed form from ``T_start = cos(alpha0 + psi0) / cos psi0``:
        ``tan psi0 = (T_start - cos alpha0) / (-sin alpha0)``, and the axis offset is
        ``e = R2 cos alpha0 + L sin psi0``.

        Parameters
        ----------
        T_start : float
            Coupling ratio dy2/dx2 at x2 = 0 (>= 1; Table 1 of Dalpiaz & Maggiore 1992: the
            larger end of the T range).
        T_end : float
            Must be 1 (the only value this layout gives).
        stroke_m, lever_radius_m, rod_length_m : float
            x2 stroke, R2 and L [m].

        Returns
        -------
        LeverRodSlider

        Raises
        ------
        MachdynInputError
            T_end != 1, T_start < 1, a geometry that cannot be assembled, or a T(x2) that
            is not monotone over the stroke.
        """
        if abs(T_end - 1.0) > 1e-12:
            raise MachdynInputError(f"T_end must be 1 for this layout, got {T_end}",
                                    field="T_end", fix="T_end = 1.0 (lever perpendicular "
                                                       "to the member axis at stroke end)")
        for name, v in (("stroke_m", stroke_m), ("lever_radius_m", lever_radius_m),
                        ("rod_length_m", rod_length_m)):
            if not np.isfinite(v) or v <= 0:
                raise MachdynInputError(f"{name} must be > 0, got {v}", field=name,
                                        fix="give a positive length in metres")
        if not np.isfinite(T_start) or T_start < 1.0:
            raise MachdynInputError(f"T_start must be >= 1, got {T_start}", field="T_start",
                                    fix="give the larger end of the T range")
        a0 = -stroke_m / lever_radius_m
        if a0 <= -np.pi / 2:
            raise MachdynInputError("stroke longer than a quarter turn of the lever",
                                    field="stroke_m", fix="use a longer lever radius")
        tan_psi0 = (T_start - np.cos(a0)) / (-np.sin(a0))
        psi0 = np.arctan(tan_psi0)
        e = lever_radius_m * np.cos(a0) + rod_length_m * np.sin(psi0)
        link = cls(float(lever_radius_m), float(rod_length_m), float(e), float(a0),
                   float(stroke_m))
        x = np.linspace(0.0, stroke_m, 2001)
        T = link.T(x)
        if not np.all(np.isfinite(T)):
            raise MachdynInputError("the rod cannot reach the member axis over the stroke",
                                    field="rod_length_m", fix="use a longer rod")
        d = np.diff(T)
        if not (np.all(d <= 1e-13) or np.all(d >= -1e-13)):
            raise MachdynInputError(
                f"T(x2) is not monotone over the stroke (range {T.min():.4f}..{T.max():.4f})",
                field="rod_length_m", fix="change the rod length or the lever radius")
        return link

    # -- geometry ------------------------------------------------------------------
    def lever_angle(self, x2_m):
        """Lever angle alpha [rad] at lever-arc coordinate ``x2_m`` [m]."""
        return self.start_angle_rad + np.asarray(x2_m, float) / self.lever_radius_m

    def _uh(self, alpha):
        u = self.axis_offset_m - self.lever_radius_m * np.cos(alpha)
        h = np.sqrt(self.rod_length_m ** 2 - u * u)
        return u, h

    def _pin_height(self, alpha):
        u, h = self._uh(alpha)
        return self.lever_radius_m * np.sin(alpha) + h

    def y2(self, x2_m):
        """Member-axis displacement y2(x2) [m], zero at x2 = 0 (y2 = integral of T dx2)."""
        return self._pin_height(self.lever_angle(x2_m)) - self._pin_height(self.start_angle_rad)

    def tan_rod_angle(self, x2_m):
        """tan psi, rod angle from the member axis (dimensionless)."""
        u, h = self._uh(self.lever_angle(x2_m))
        return u / h

    def rod_angle(self, x2_m):
        """Rod angle psi from the member axis [rad]."""
        return np.arctan(self.tan_rod_angle(x2_m))

    def T(self, x2_m):
        """Coupling ratio T = dy2/dx2 (dimensionless), Table 1 / Eq. (3), Dalpiaz & Maggiore 1992."""
        a = self.lever_angle(x2_m)
        u, h = self._uh(a)
        return np.cos(a) - np.sin(a) * u / h

    def dT_dx2(self, x2_m):
        """dT/dx2 [1/m] (enters the kinematic acceleration d2y2/dt2 = T a2 + T' v2^2)."""
        a = self.lever_angle(x2_m)
        u, h = self._uh(a)
        r, L = self.lever_radius_m, self.rod_length_m
        dT_da = -np.sin(a) - np.cos(a) * u / h - np.sin(a) ** 2 * r * L * L / h ** 3
        return dT_da / r

    def output_motion(self, x2_m, v2_m_s, a2_m_s2):
        """Rigid-linkage motion of the member from the lever motion.

        Parameters
        ----------
        x2_m, v2_m_s, a2_m_s2 : array_like
            Lever-arc position [m], velocity [m/s], acceleration [m/s^2].

        Returns
        -------
        (y2, v, a) : tuple of numpy.ndarray
            [m], [m/s] (= T v2), [m/s^2] (= T a2 + dT/dx2 v2^2).
        """
        x2, v2, a2 = (np.asarray(z, float) for z in (x2_m, v2_m_s, a2_m_s2))
        T = self.T(x2)
        return self.y2(x2), T * v2, T * a2 + self.dT_dx2(x2) * v2 * v2

    def normal_force(self, x2_m, axial_force_n):
        """Normal force in the prismatic pair, ``N = |F_axial| |tan psi|`` [N].

        The rod force has an axial component F (the force the k3 spring/damper transmits,
        Eq. (3)) and a transverse one ``F tan psi`` that the guide reacts; this N enters
        the Coulomb friction ``Ff = -sign(dy3/dt) (mu N + F_ls)``, Dalpiaz & Maggiore 1992.

        Parameters
        ----------
        x2_m : array_like
            Lever-arc coordinate [m].
        axial_force_n : array_like
            Axial (member-axis) component of the rod force [N].
        """
        return np.abs(np.asarray(axial_force_n, float)) * np.abs(self.tan_rod_angle(x2_m))


@dataclass(frozen=True)
class OverhangStiffness:
    """k3 as a function of the member position: pin compliance + cantilever bending.

    ``1/k3(y) = c_pin + c_bend ((L0 + y) / (L0 + h))^3`` -- the member bends as a
    cantilever between its guide and the rod pin, compliance proportional to the overhang
    cubed (``L^3 / 3EI``), the overhang growing from ``L0`` at the bottom of the stroke to
    ``L0 + h`` at the top; ``c_pin`` (pin + rod) is constant. ``c_pin`` and ``c_bend`` are
    fixed by the end values, so k3 spans exactly ``[k_top, k_bottom]``.

    Attributes
    ----------
    k_bottom_n_m, k_top_n_m : float
        k3 at y = 0 and at y = h [N/m].
    overhang_bottom_m : float
        L0 [m].
    stroke_m : float
        h, the member stroke [m].
    """

    k_bottom_n_m: float
    k_top_n_m: float
    overhang_bottom_m: float
    stroke_m: float

    def __post_init__(self):
        for name in ("k_bottom_n_m", "k_top_n_m", "overhang_bottom_m", "stroke_m"):
            v = getattr(self, name)
            if not np.isfinite(v) or v <= 0:
                raise MachdynInputError(f"{name} must be > 0, got {v}", field=name,
                                        fix="give a positive value in SI")
        if self.compliance_pin < 0:
            raise MachdynInputError(
                "end stiffnesses need a negative pin compliance with this overhang",
                field="overhang_bottom_m", fix="use a shorter bottom overhang")

    @property
    def compliance_bend(self) -> float:
        """c_bend, bending compliance at the top of the stroke [m/N]."""
        rho3 = (self.overhang_bottom_m / (self.overhang_bottom_m + self.stroke_m)) ** 3
        return (1.0 / self.k_top_n_m - 1.0 / self.k_bottom_n_m) / (1.0 - rho3)

    @property
    def compliance_pin(self) -> float:
        """c_pin, position-independent compliance [m/N]."""
        return 1.0 / self.k_top_n_m - self.compliance_bend

    def __call__(self, y_m):
        """k3 [N/m] at member position ``y_m`` [m] (0 = bottom of the stroke)."""
        ratio = (self.overhang_bottom_m + np.asarray(y_m, float)) / (
            self.overhang_bottom_m + self.stroke_m)
        return 1.0 / (self.compliance_pin + self.compliance_bend * ratio ** 3)


def tabulate_linkage(linkage: LeverRodSlider, k3_law: OverhangStiffness, n: int = 41):
    """Linkage quantities on an even x2 grid over the stroke (for a model file).

    Parameters
    ----------
    linkage : LeverRodSlider
    k3_law : OverhangStiffness
        Evaluated at y2(x2).
    n : int
        Number of grid points (>= 2).

    Returns
    -------
    dict of numpy.ndarray
        ``x2`` [m], ``y2`` [m], ``T`` [1], ``dT_dx2`` [1/m], ``tan_rod_angle`` [1],
        ``k3`` [N/m].
    """
    if int(n) < 2:
        raise MachdynInputError(f"need at least 2 grid points, got {n}", field="n",
                                fix="n >= 2")
    x2 = np.linspace(0.0, linkage.stroke_m, int(n))
    y2 = linkage.y2(x2)
    return {"x2": x2, "y2": y2, "T": linkage.T(x2), "dT_dx2": linkage.dT_dx2(x2),
            "tan_rod_angle": linkage.tan_rod_angle(x2), "k3": k3_law(y2)}
