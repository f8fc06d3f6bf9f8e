"""The reconstructed cam law and linkage of the Dalpiaz & Maggiore 1992 mechanism.

The paper publishes neither the cam law nor the linkage geometry; these are the
reconstructions argued in docs/reconstruction-dalpiaz1992.md:

* cam law on x0 (cam-imposed displacement reduced to the upper lever arc, x0 = z0 i):
  dwell at the bottom from 330 to 60 deg, 4-5-6-7 polynomial rise 60-180 deg (centred on
  120 deg = 40 ms at 500 rpm), short top dwell 180-210 deg, 4-5-6-7 polynomial return
  210-330 deg (centred on 270 deg = 90 ms), x0 stroke 80 mm -> peak x0 acceleration
  7.5132 x 0.08 / 0.04^2 = 376 m/s^2; the law is jerk-continuous (zero jerk at the
  dwells), as cam laws of high-speed automatic machines are designed to limit residual
  vibration (source: reconstructed -- a jerk step rings the 140 Hz mode by itself and
  would mask the backlash effect the paper measures, Sect. 3.2);
* lever-rod-slider laid out so that T = dy2/dx2 goes from T_max at the bottom of the
  stroke to 1.00 at the top (R2 = 0.20 m, rod 0.12 m);
* k3 from 11.1 MN/m at the bottom (short overhang) to 6.5 MN/m at the top.
"""
from __future__ import annotations

import functools
import math

import numpy as np

from machdyn.kinematics._cam_profile import CamLaw, ProfileDeviation
from machdyn.kinematics._linkage import LeverRodSlider, OverhangStiffness, tabulate_linkage

__all__ = ["DALPIAZ1992_CAM_SPEC", "DALPIAZ1992_GEOMETRY", "dalpiaz1992_cam_law",
           "dalpiaz1992_cam_input", "dalpiaz1992_linkage", "dalpiaz1992_k3_law",
           "dalpiaz1992_linkage_table"]

#: Reconstructed cam law on x0 [m] (upper-arc coordinate), 500 rpm -> 120 ms cycle.
DALPIAZ1992_CAM_SPEC = {
    "speed_rpm": 500.0,
    "start_angle_deg": 0.0,
    "base_m": 0.0,
    "segments": [
        {"start_deg": 60.0, "end_deg": 180.0, "law": "polynomial_4567", "stroke_m": 0.080},
        {"start_deg": 210.0, "end_deg": 330.0, "law": "polynomial_4567", "stroke_m": -0.080},
    ],
}

#: Reconstructed geometry (lengths in m, stiffness in N/m).
DALPIAZ1992_GEOMETRY = {
    "lever_radius_m": 0.20,         # R2; R1 = R2 / i = 0.235 m
    "rod_length_m": 0.12,
    "x2_stroke_m": 0.080,           # = x0 stroke of the cam law
    "T_max": 1.016,                 # Table 1 re-read, see params/dalpiaz1992_model_adjustments.yaml
    "k3_bottom_n_m": 11.1e6,        # Table 1 k3 range, stiff end at the bottom
    "k3_top_n_m": 6.5e6,
    "overhang_bottom_m": 0.060,     # member overhang guide -> pin at the bottom of the stroke
}


def dalpiaz1992_cam_law(*, speed_rpm: float = 500.0, deviation_rms_m: float = 0.0,
                        correlation_deg: float = 0.25, seed: int = 0,
                        lever_ratio: float = 0.85, min_harmonic: int = 60,
                        max_harmonic: int = 1200) -> CamLaw:
    """The reconstructed cam law x0(t) (optionally with machining deviations).

    Parameters
    ----------
    speed_rpm : float
        Cam speed [rev/min] (paper: 500; tests 260-500).
    deviation_rms_m : float
        RMS of the random profile deviation measured on the cam surface (coordinate z0,
        arc of radius R1) [m]; 0 = nominal profile. It is applied to x0 multiplied by the
        lever ratio i (x0 = z0 i, Eq. (2), Dalpiaz & Maggiore 1992).
    correlation_deg, seed, min_harmonic, max_harmonic
        See :class:`ProfileDeviation`.
    lever_ratio : float
        i = R2/R1 (Table 1: 0.85).

    Returns
    -------
    CamLaw
        Coordinate x0 [m].
    """
    spec = dict(DALPIAZ1992_CAM_SPEC, speed_rpm=float(speed_rpm))
    dev = None
    if deviation_rms_m > 0:
        dev = ProfileDeviation(deviation_rms_m * lever_ratio, correlation_deg, seed,
                               min_harmonic=min_harmonic, max_harmonic=max_harmonic)
    return CamLaw.from_spec(spec, deviation=dev)


def dalpiaz1992_cam_input(t_s, speed_rpm: float = 500.0, deviation_rms_um: float = 0.0,
                          correlation_deg: float = 0.25, seed: int = 0,
                          lever_ratio: float = 0.85, min_harmonic: int = 60,
                          max_harmonic: int = 1200):
    """x0(t) and its derivatives, for a model-file ``law: function`` input.

    Call signature of :class:`machdyn.models.laws.FunctionLaw`:
    ``function: machdyn.kinematics:dalpiaz1992_cam_input`` with ``args`` among the
    keywords below.

    Same law as ``dalpiaz1992_cam_law(...).sample(t_s)`` (the nominal cam law plus the
    seeded :class:`ProfileDeviation` applied to x0 = z0 i, Eq. (2), Dalpiaz & Maggiore
    1992), but fast: the deviation is tabulated once per revolution on a 2^18-point grid
    (exact Fourier coefficients, exact derivatives) and linearly interpolated. Relative
    error at the highest harmonic 1200: (pi/218)^2/8 = 2.6e-5 of its amplitude; some 100x
    faster for a bench run than the direct harmonic sum.

    Parameters
    ----------
    t_s : array_like
        Times [s]; t = 0 is the middle of the bottom dwell's last part (cam at 0 deg, the
        rise starts at 60 deg = 20 ms at 500 rpm).
    speed_rpm : float
        Cam speed [rev/min].
    deviation_rms_um : float
        RMS of the cam-surface deviation [um] (0 = nominal profile).
    correlation_deg, seed, lever_ratio, min_harmonic, max_harmonic
        See :func:`dalpiaz1992_cam_law`.

    Returns
    -------
    (x0, v0, a0) : tuple of numpy.ndarray
        [m], [m/s], [m/s^2].
    """
    t = np.asarray(t_s, float)
    law = _nominal_cam_law(float(speed_rpm))
    x, v, a = (np.asarray(q, float) for q in law.sample(t, nominal=True))
    if deviation_rms_um > 0:
        grids = _deviation_grid(float(deviation_rms_um) * 1e-6 * float(lever_ratio),
                                float(correlation_deg), int(seed), int(min_harmonic),
                                int(max_harmonic))
        om = law.omega_rad_s
        theta = math.radians(law.start_angle_deg) + om * t
        pos = np.mod(theta / (2 * np.pi), 1.0) * _GRID
        k = np.minimum(pos.astype(np.int64), _GRID - 1)
        w = pos - k
        d = [g[k] * (1 - w) + g[k + 1] * w for g in grids]
        x, v, a = x + d[0], v + d[1] * om, a + d[2] * om * om
    return x, v, a


#: points per revolution of the grid on which the profile deviation is tabulated
_GRID = 2 ** 18


@functools.lru_cache(maxsize=8)
def _nominal_cam_law(speed_rpm):
    return dalpiaz1992_cam_law(speed_rpm=speed_rpm)


@functools.lru_cache(maxsize=16)
def _deviation_grid(rms_m, correlation_deg, seed, min_harmonic, max_harmonic):
    """(d, dd/dtheta, d2d/dtheta2) of a ProfileDeviation on a closed uniform grid of one rev.

    The deviation is a trigonometric polynomial of the cam angle with harmonics below
    ``max_harmonic``: sampled on n0 > 2 max_harmonic points its FFT gives the exact
    coefficients, from which the value and the exact derivatives are synthesised on
    ``_GRID`` points (zero padding).
    """
    dev = ProfileDeviation(rms_m, correlation_deg, seed, min_harmonic=min_harmonic,
                           max_harmonic=max_harmonic)
    n0 = 2 * (2 ** int(math.ceil(math.log2(max_harmonic + 1))))       # > 2 max_harmonic
    d0 = dev.evaluate(2 * np.pi * np.arange(n0) / n0)[0]
    c = np.fft.rfft(d0)                   # exact: the deviation is band-limited below n0/2
    n = np.arange(c.size)
    out = []
    for factor in (1.0, 1j * n, -(n * n).astype(float)):
        spec = np.zeros(_GRID // 2 + 1, complex)
        spec[:c.size] = c * factor
        g = np.fft.irfft(spec, _GRID) * (_GRID / n0)
        out.append(np.append(g, g[0]))    # closed grid for interpolation
    return tuple(out)


def dalpiaz1992_linkage(T_max: float | None = None) -> LeverRodSlider:
    """The reconstructed lever-rod-slider, T from ``T_max`` (x2 = 0) to 1.00 (x2 = 80 mm).

    Parameters
    ----------
    T_max : float, optional
        Coupling ratio at the bottom of the stroke (default 1.016, the re-reading of
        Table 1; 1.616 gives the literal reading with the same lever and rod).
    """
    g = DALPIAZ1992_GEOMETRY
    return LeverRodSlider.fit(g["T_max"] if T_max is None else T_max, 1.0,
                              stroke_m=g["x2_stroke_m"], lever_radius_m=g["lever_radius_m"],
                              rod_length_m=g["rod_length_m"])


def dalpiaz1992_k3_law(linkage: LeverRodSlider | None = None, *,
                       k_bottom_n_m: float | None = None,
                       k_top_n_m: float | None = None) -> OverhangStiffness:
    """k3(y2) [N/m] spanning the Table 1 range (or the given end values) over the stroke.

    Parameters
    ----------
    linkage : LeverRodSlider, optional
        Sets the member stroke y2(x2 stroke) (default :func:`dalpiaz1992_linkage`).
    k_bottom_n_m, k_top_n_m : float, optional
        End stiffnesses [N/m] (default 11.1e6 and 6.5e6).
    """
    g = DALPIAZ1992_GEOMETRY
    link = dalpiaz1992_linkage() if linkage is None else linkage
    return OverhangStiffness(g["k3_bottom_n_m"] if k_bottom_n_m is None else k_bottom_n_m,
                             g["k3_top_n_m"] if k_top_n_m is None else k_top_n_m,
                             g["overhang_bottom_m"], float(link.y2(link.stroke_m)))


def dalpiaz1992_linkage_table(n: int = 41, *, T_max: float | None = None,
                              k_bottom_n_m: float | None = None,
                              k_top_n_m: float | None = None):
    """Tabulated reconstruction: x2 grid -> y2, T, dT/dx2, tan(rod angle), k3.

    Returns
    -------
    dict of numpy.ndarray
        See :func:`machdyn.kinematics.tabulate_linkage` (SI units).
    """
    link = dalpiaz1992_linkage(T_max)
    return tabulate_linkage(link, dalpiaz1992_k3_law(link, k_bottom_n_m=k_bottom_n_m,
                                                     k_top_n_m=k_top_n_m), n)
