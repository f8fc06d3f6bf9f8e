"""Normalised cam motion laws s(u) for u in [0, 1] (rise of unit height in unit time).

Each law returns the normalised displacement s and its first three derivatives with
respect to u. A rise of stroke ``h`` over a cam interval ``beta`` is then
``x = h s(u)``, ``dx/dtheta = h s'(u) / beta``, ``d2x/dtheta2 = h s''(u) / beta**2`` with
``u = (theta - theta_start) / beta``.

The piecewise-harmonic laws (modified trapezoid, modified sine) are built from segments of
acceleration ``s'' = A (p + q sin(w tau) + r cos(w tau))``, ``tau = u - u_segment``,
integrated analytically; the amplitude ``A`` is fixed by ``s(1) = 1``, so the textbook peak
coefficients (Ca = 4.888, 5.528) come out of the integration rather than being typed in.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from machdyn.errors import MachdynInputError

__all__ = ["MotionLaw", "motion_law", "MOTION_LAW_NAMES", "asymmetric_harmonic_law",
           "asymmetric_cycloidal_law", "mirrored_law"]

_PI = np.pi


@dataclass(frozen=True)
class _Segment:
    u0: float
    u1: float
    p: float
    q: float
    r: float
    w: float


def _segment_values(seg: _Segment, tau, s0, v0):
    """s, s', s'', s''' of one unit-amplitude segment at local time tau (analytic)."""
    p, q, r, w = seg.p, seg.q, seg.r, seg.w
    if w == 0.0:
        acc = p + (r if r else 0.0) + 0.0 * tau
        jerk = 0.0 * tau
        vel = v0 + acc * tau
        pos = s0 + v0 * tau + 0.5 * acc * tau * tau
        return pos, vel, acc, jerk
    sn, cs = np.sin(w * tau), np.cos(w * tau)
    acc = p + q * sn + r * cs
    jerk = q * w * cs - r * w * sn
    vel = v0 + p * tau + q * (1.0 - cs) / w + r * sn / w
    pos = (s0 + v0 * tau + 0.5 * p * tau * tau + q * (tau / w - sn / (w * w))
           + r * (1.0 - cs) / (w * w))
    return pos, vel, acc, jerk


class MotionLaw:
    """A normalised rise law ``s(u)``, ``u`` in [0, 1], ``s(0) = 0``, ``s(1) = 1``.

    Outside [0, 1] the law dwells: ``s = 0`` for ``u < 0``, ``s = 1`` for ``u > 1``,
    derivatives zero.

    Parameters
    ----------
    name : str
        Law name (see :data:`MOTION_LAW_NAMES`).
    """

    def __init__(self, name: str, segments=None, polynomial=None, harmonic=None):
        self.name = name
        self._poly = None if polynomial is None else np.asarray(polynomial, float)
        # derivative coefficients once (the reference integrator evaluates a law per step)
        self._poly_ders = None if polynomial is None else tuple(
            np.polynomial.polynomial.polyder(self._poly, k) for k in (1, 2, 3))
        self._harmonic = harmonic
        self._segments = None
        if segments is not None:
            # integrate unit-amplitude segments, then scale so that s(1) = 1
            segs, starts = [], []
            s0 = v0 = 0.0
            for seg in segments:
                starts.append((s0, v0))
                s0, v0, _, _ = _segment_values(seg, seg.u1 - seg.u0, s0, v0)
                segs.append(seg)
            self._amplitude = 1.0 / s0
            self._segments = segs
            self._starts = starts
            self._edges = np.array([s.u0 for s in segs] + [segs[-1].u1])

    def evaluate(self, u):
        """Normalised displacement and its derivatives.

        Parameters
        ----------
        u : array_like
            Normalised time (cam angle), dimensionless; values outside [0, 1] dwell.

        Returns
        -------
        (s, ds_du, d2s_du2, d3s_du3) : tuple of numpy.ndarray
            Dimensionless displacement and its first three derivatives with respect to u.
        """
        u = np.asarray(u, float)
        uc = np.clip(u, 0.0, 1.0)
        inside = (u >= 0.0) & (u <= 1.0)
        if self._poly is not None:
            c = self._poly                       # s = sum c_k u^k
            pw = np.polynomial.polynomial
            s = pw.polyval(uc, c)
            c1, c2, c3 = self._poly_ders
            s1 = pw.polyval(uc, c1)
            s2 = pw.polyval(uc, c2)
            s3 = pw.polyval(uc, c3)
        elif self._harmonic is not None:         # cycloidal
            a = 2.0 * _PI * uc
            s = uc - np.sin(a) / (2.0 * _PI)
            s1 = 1.0 - np.cos(a)
            s2 = 2.0 * _PI * np.sin(a)
            s3 = 4.0 * _PI * _PI * np.cos(a)
        else:
            idx = np.clip(np.searchsorted(self._edges, uc, side="right") - 1, 0,
                          len(self._segments) - 1)
            s = np.empty_like(uc)
            s1, s2, s3 = np.empty_like(uc), np.empty_like(uc), np.empty_like(uc)
            for k, seg in enumerate(self._segments):
                m = idx == k
                if not np.any(m):
                    continue
                p0, v0 = self._starts[k]
                vals = _segment_values(seg, uc[m] - seg.u0, p0, v0)
                s[m], s1[m], s2[m], s3[m] = vals
            amp = self._amplitude
            s, s1, s2, s3 = s * amp, s1 * amp, s2 * amp, s3 * amp
        s = np.where(u > 1.0, 1.0, np.where(u < 0.0, 0.0, s))
        return s, np.where(inside, s1, 0.0), np.where(inside, s2, 0.0), np.where(inside, s3, 0.0)

    def peak_coefficients(self, n: int = 200001):
        """Peak velocity, acceleration and jerk coefficients Cv, Ca, Cj (dimensionless).

        ``max|s'|``, ``max|s''|``, ``max|s'''|`` over [0, 1] on a grid of ``n`` points
        (textbook values: cycloidal Cv = 2, Ca = 2 pi; modified sine Ca = 5.528; modified
        trapezoid Ca = 4.888; 3-4-5 polynomial Ca = 5.7735; 4-5-6-7 polynomial Cv = 2.1875,
        Ca = 7.5132, Cj = 52.5).
        """
        u = np.linspace(0.0, 1.0, n)
        _, s1, s2, s3 = self.evaluate(u)
        return float(np.max(np.abs(s1))), float(np.max(np.abs(s2))), float(np.max(np.abs(s3)))

    def __repr__(self):
        return f"MotionLaw({self.name!r})"


def _modified_trapezoid():
    w = 4.0 * _PI
    segs = [_Segment(0.0, 0.125, 0.0, 1.0, 0.0, w),       # A sin(4 pi u)
            _Segment(0.125, 0.375, 1.0, 0.0, 0.0, 0.0),   # +A
            _Segment(0.375, 0.625, 0.0, 0.0, 1.0, w),     # A cos(4 pi (u - 3/8))
            _Segment(0.625, 0.875, -1.0, 0.0, 0.0, 0.0),  # -A
            _Segment(0.875, 1.0, 0.0, 0.0, -1.0, w)]      # -A cos(4 pi (u - 7/8))
    return MotionLaw("modified_trapezoid", segments=segs)


def _modified_sine():
    segs = [_Segment(0.0, 0.125, 0.0, 1.0, 0.0, 4.0 * _PI),          # A sin(4 pi u)
            _Segment(0.125, 0.875, 0.0, 0.0, 1.0, 4.0 * _PI / 3.0),  # A cos(4pi/3 (u-1/8))
            _Segment(0.875, 1.0, 0.0, 0.0, -1.0, 4.0 * _PI)]         # -A cos(4 pi (u-7/8))
    return MotionLaw("modified_sine", segments=segs)


_LAWS = {
    "cycloidal": lambda: MotionLaw("cycloidal", harmonic=True),
    "modified_sine": _modified_sine,
    "modified_trapezoid": _modified_trapezoid,
    "polynomial_345": lambda: MotionLaw("polynomial_345",
                                        polynomial=[0, 0, 0, 10.0, -15.0, 6.0]),
    # 4-5-6-7 polynomial s = 35u^4 - 84u^5 + 70u^6 - 20u^7: s', s'', s''' all vanish at
    # both ends, so a dwell-rise-dwell built from it has a continuous jerk (no jerk step
    # to ring the follower's modes)
    "polynomial_4567": lambda: MotionLaw("polynomial_4567",
                                         polynomial=[0, 0, 0, 0, 35.0, -84.0, 70.0, -20.0]),
}
#: Names accepted by :func:`motion_law` (and in a :class:`CamLaw` segment's ``law``).
MOTION_LAW_NAMES = tuple(_LAWS)
_CACHE: dict[str, MotionLaw] = {}


def motion_law(name: str) -> MotionLaw:
    """The normalised rise law called ``name``.

    Parameters
    ----------
    name : str
        One of ``cycloidal``, ``modified_sine``, ``modified_trapezoid``, ``polynomial_345``,
        ``polynomial_4567`` (the only one with zero jerk at both ends).

    Returns
    -------
    MotionLaw

    Raises
    ------
    MachdynInputError
        Unknown name (the accepted names are listed).
    """
    if name not in _LAWS:
        raise MachdynInputError(f"unknown motion law '{name}'", field="law",
                                fix=f"use one of {', '.join(MOTION_LAW_NAMES)}")
    if name not in _CACHE:
        _CACHE[name] = _LAWS[name]()
    return _CACHE[name]


def asymmetric_harmonic_law(positive_fraction: float) -> MotionLaw:
    """Rise with a short positive and a long negative acceleration phase (valve lift law).

    Acceleration (normalised): ``s'' = A sin(pi u / u1)`` for ``0 <= u <= u1`` (a positive
    half-sine) and ``s'' = -A u1 / (1 - u1) sin(pi (u - u1) / (2 (1 - u1)))`` for
    ``u1 <= u <= 1`` (a negative quarter-sine that ends at its extreme with zero jerk), with
    ``u1`` = ``positive_fraction``. The velocity returns to zero at ``u = 1`` because the two
    phases have equal impulse (``A 2 u1 / pi``); ``A`` follows from ``s(1) = 1`` (the
    segment integration of :class:`MotionLaw`). The ratio of negative to positive peak
    acceleration is ``u1 / (1 - u1)``.

    At ``u = 1`` the acceleration is at its negative extreme with zero jerk, so a rise
    followed by its :func:`mirrored_law` return is jerk-continuous over the top of the lift
    (a valve lift with a rounded nose, not a flat dwell); at ``u = 0`` the acceleration is
    zero and the jerk steps to ``A pi / u1`` (valve laws put a ramp before it).

    Parameters
    ----------
    positive_fraction : float
        ``u1`` in (0, 1): share of the rise spent in positive acceleration.

    Returns
    -------
    MotionLaw
        Named ``asymmetric_harmonic(u1)``.

    Raises
    ------
    MachdynInputError
        ``positive_fraction`` not inside (0, 1).
    """
    u1 = _positive_fraction(positive_fraction)
    segs = [_Segment(0.0, u1, 0.0, 1.0, 0.0, _PI / u1),
            _Segment(u1, 1.0, 0.0, -u1 / (1.0 - u1), 0.0, _PI / (2.0 * (1.0 - u1)))]
    return MotionLaw(f"asymmetric_harmonic({u1:g})", segments=segs)


def asymmetric_cycloidal_law(positive_fraction: float) -> MotionLaw:
    """Jerk-continuous rise with a short positive and a long negative acceleration phase.

    Acceleration (normalised): ``s'' = A (1 - cos(2 pi u / u1)) / 2`` for
    ``0 <= u <= u1`` (a cycloidal pulse: zero acceleration *and* zero jerk at both of its
    ends) and ``s'' = -A u1 / (1 - u1) (1 - cos(pi (u - u1) / (1 - u1))) / 2`` for
    ``u1 <= u <= 1`` (a raised half-cosine that ends at its negative extreme with zero
    jerk), ``u1`` = ``positive_fraction``. Equal impulses (``A u1 / 2``) bring the velocity
    back to zero at ``u = 1``; ``A`` follows from ``s(1) = 1``; negative/positive peak
    ratio ``u1 / (1 - u1)``, as for :func:`asymmetric_harmonic_law`.

    Unlike that law, the jerk is continuous everywhere (zero at ``u = 0``, ``u1`` and
    ``1``), so a lift built from this rise, its :func:`mirrored_law` return and
    ``polynomial_4567`` ramps has no jerk step: a jerk step is a broadband excitation
    (its acceleration spectrum falls only as ``1/f^2``) that would ring the valve train and
    show on a wavelet map like an impact. The price: a positive peak about 1.3 x higher
    for the same ``u1``.

    Parameters
    ----------
    positive_fraction : float
        ``u1`` in (0, 1).

    Returns
    -------
    MotionLaw
        Named ``asymmetric_cycloidal(u1)``.

    Raises
    ------
    MachdynInputError
        ``positive_fraction`` not inside (0, 1).
    """
    u1 = _positive_fraction(positive_fraction)
    k = u1 / (1.0 - u1)
    segs = [_Segment(0.0, u1, 0.5, 0.0, -0.5, 2.0 * _PI / u1),
            _Segment(u1, 1.0, -0.5 * k, 0.0, 0.5 * k, _PI / (1.0 - u1))]
    return MotionLaw(f"asymmetric_cycloidal({u1:g})", segments=segs)


def _positive_fraction(value) -> float:
    try:
        u1 = float(value)
    except (TypeError, ValueError):
        u1 = float("nan")
    if not (np.isfinite(u1) and 0.0 < u1 < 1.0):
        raise MachdynInputError(f"positive_fraction must be in (0, 1), got {value!r}",
                                field="positive_fraction",
                                fix="e.g. 0.35 (35 % of the rise in positive acceleration)")
    return u1


class _MirroredLaw(MotionLaw):
    """``1 - s(1 - u)`` of a base law (see :func:`mirrored_law`)."""

    def __init__(self, base: MotionLaw):
        super().__init__(f"mirrored({base.name})")
        self._base = base

    def evaluate(self, u):
        u = np.asarray(u, float)
        s, s1, s2, s3 = self._base.evaluate(1.0 - u)
        return 1.0 - s, s1, -s2, s3


def mirrored_law(law: MotionLaw) -> MotionLaw:
    """The time-reversed law ``m(u) = 1 - s(1 - u)``.

    ``m'(u) = s'(1 - u)``, ``m''(u) = -s''(1 - u)``, ``m'''(u) = s'''(1 - u)``. Used as a
    return (stroke < 0) after a rise built with ``law``, it retraces the rise backwards:
    the return of an :func:`asymmetric_harmonic_law` rise starts in its long negative
    phase (continuous with the rise's end) and ends with the short positive phase.
    For a symmetric law (``s(u) + s(1 - u) = 1``) ``mirrored_law(law)`` equals ``law``.

    Parameters
    ----------
    law : MotionLaw

    Returns
    -------
    MotionLaw
    """
    return _MirroredLaw(law)
