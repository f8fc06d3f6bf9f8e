"""Case structure of the virtual bench: a small linear modal model, force -> acceleration.

The machine case of Dalpiaz & Maggiore (1992) is excited by the bearing forces of the
mechanism ("forces are transmitted to the case and excite the case structure, whose
response depends on its dynamic properties", Section 1) and is watched by the case
accelerometer mounted "next to the lever bearing" (Section 4.1). The paper does not
describe the case; the bench models it as ``N`` uncoupled, viscously damped modes with
real mode shapes. Mode ``r`` has natural frequency ``f_r``, damping ratio ``zeta_r``,
modal mass ``m_r`` and dimensionless shape values ``psi_r(p)`` at the force points and
at the response points ``p``:

.. math::

    m_r \\ddot q_r + 2\\zeta_r\\omega_r m_r \\dot q_r + \\omega_r^2 m_r q_r
        = \\sum_j \\psi_r(j) F_j(t), \\qquad a_o(t) = \\sum_r \\psi_r(o)\\,\\ddot q_r(t).

Its accelerance (force -> acceleration FRF) is

.. math::

    H_{oj}(f) = \\sum_r \\frac{\\psi_r(o)\\psi_r(j)}{m_r}
                \\frac{-\\omega^2}{\\omega_r^2 - \\omega^2 + 2 i \\zeta_r \\omega_r \\omega},
    \\qquad \\omega = 2\\pi f,

which tends to the *mass line* ``H_oj(inf) = sum_r psi_r(o) psi_r(j) / m_r`` at high
frequency and to 0 at DC (a static force gives no acceleration).

Time integration is the exact first-order-hold (FOH) discretisation of every mode
(``scipy.signal.cont2discrete(..., method="foh")``): the sampled response is exactly
the continuous response to the piecewise-linear interpolation of the force samples, so
the poles (frequency and damping) are exact for any time step. For a sampled sine of
frequency ``f`` the only deviation from ``H(f)`` comes from that interpolation:

.. math::

    |H_d(f) - H(f)| \\approx \\bigl(1 - \\mathrm{sinc}^2(f\\,\\Delta t)\\bigr)
                    \\,|H(f) - H(\\infty)| \\approx \\frac{(\\pi f \\Delta t)^2}{3}
                    \\,|H(f) - H(\\infty)|,

i.e. a relative error of about ``(omega_r dt)^2 / 12`` near mode ``r`` (1.9e-4 for a
150 Hz mode at 20 kHz; 2.1e-3 for a 2.6 kHz mode at 102.4 kHz). See
``docs/virtual-bench.md``.
"""
from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np
from scipy import signal as _sig

from machdyn.errors import MachdynInputError

__all__ = ["CaseMode", "CaseStructure", "foh_frf_error_bound"]


def _finite_positive(value, field: str, what: str) -> float:
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise MachdynInputError(f"{what} must be a number, got {value!r}", field=field,
                                fix="give a finite positive number") from None
    if not math.isfinite(v) or v <= 0:
        raise MachdynInputError(f"{what} must be finite and > 0, got {value!r}", field=field,
                                fix="give a finite positive number")
    return v


@dataclass(frozen=True)
class CaseMode:
    """One mode of the case structure.

    Parameters
    ----------
    frequency_hz : float
        Undamped natural frequency ``f_r``, Hz (> 0).
    damping_ratio : float
        Viscous damping ratio ``zeta_r`` (0 < zeta < 1).
    modal_mass_kg : float
        Modal mass ``m_r`` for the given shape scaling, kg (> 0).
    input_shape : mapping of str to float
        Dimensionless shape value ``psi_r(j)`` at each force input point ``j``
        (its modal participation for a force applied there, along the force direction).
    output_shape : mapping of str to float
        Dimensionless shape value ``psi_r(o)`` at each response point ``o`` (along the
        accelerometer axis).
    """

    frequency_hz: float
    damping_ratio: float
    modal_mass_kg: float
    input_shape: Mapping[str, float]
    output_shape: Mapping[str, float]

    def __post_init__(self):
        _finite_positive(self.frequency_hz, "frequency_hz", "case mode natural frequency")
        _finite_positive(self.modal_mass_kg, "modal_mass_kg", "case modal mass")
        z = float(self.damping_ratio)
        if not math.isfinite(z) or not 0.0 < z < 1.0:
            raise MachdynInputError(
                f"case mode damping ratio must be in (0, 1), got {self.damping_ratio!r}",
                field="damping_ratio",
                fix="give an underdamped ratio, e.g. 0.02-0.05 for a cast machine case")
        for name, shape in (("input_shape", self.input_shape),
                            ("output_shape", self.output_shape)):
            if not shape:
                raise MachdynInputError(f"{name} is empty", field=name,
                                        fix="give one shape value per point")
            for point, v in shape.items():
                if not math.isfinite(float(v)):
                    raise MachdynInputError(f"shape value at '{point}' is not finite",
                                            field=f"{name}.{point}", fix="give a number")


def foh_frf_error_bound(h, h_inf, frequency_hz, fs_hz):
    """Leading-order error of the FOH-discretised response to a sampled sine.

    Parameters
    ----------
    h : array_like of complex
        Exact continuous FRF ``H(f)`` at ``frequency_hz``.
    h_inf : complex
        High-frequency limit ``H(inf)`` of the same FRF (the mass line of an accelerance).
    frequency_hz : array_like
        Sine frequency ``f``, Hz.
    fs_hz : float
        Sample rate of the input, Hz.

    Returns
    -------
    ndarray
        ``(1 - sinc^2(f / fs)) * |H(f) - H(inf)|``, same unit as ``h``: the deviation
        of the discrete steady-state gain from ``H(f)`` caused by the piecewise-linear
        interpolation of the input samples (the image terms are of higher order in
        ``f / fs`` when ``H`` is smooth above ``fs / 2``).
    """
    f = np.asarray(frequency_hz, dtype=float)
    return (1.0 - np.sinc(f / float(fs_hz)) ** 2) * np.abs(np.asarray(h) - h_inf)


class CaseStructure:
    """Linear modal model of the machine case: bearing forces (N) -> acceleration (m/s^2).

    Parameters
    ----------
    modes : sequence of CaseMode
        The case modes. All modes must name the same input and output points.

    Attributes
    ----------
    input_names : tuple of str
        Force input points, in order.
    output_names : tuple of str
        Response (accelerometer) points, in order.
    frequencies_hz, damping_ratios, modal_masses_kg : ndarray
        Per-mode values, shape ``(n_modes,)``.
    input_shapes : ndarray
        ``psi_r(j)``, shape ``(n_modes, n_inputs)``.
    output_shapes : ndarray
        ``psi_r(o)``, shape ``(n_modes, n_outputs)``.

    Notes
    -----
    See the module docstring for the equations and the discretisation error bound.
    """

    def __init__(self, modes: Sequence[CaseMode]):
        modes = list(modes)
        if not modes:
            raise MachdynInputError("a case structure needs at least one mode", field="modes",
                                    fix="give one CaseMode per case resonance")
        inputs = tuple(modes[0].input_shape)
        outputs = tuple(modes[0].output_shape)
        for r, m in enumerate(modes):
            if not isinstance(m, CaseMode):
                raise MachdynInputError(f"modes[{r}] is {type(m).__name__}, not CaseMode",
                                        field=f"modes[{r}]", fix="build it with CaseMode(...)")
            if set(m.input_shape) != set(inputs) or set(m.output_shape) != set(outputs):
                raise MachdynInputError(
                    f"mode {r + 1} names points {sorted(m.input_shape)}/{sorted(m.output_shape)}"
                    f" but mode 1 names {sorted(inputs)}/{sorted(outputs)}",
                    field=f"modes[{r}]", fix="give every mode a shape value at every point "
                                             "(0 where the mode does not move the point)")
        self.modes = tuple(modes)
        self.input_names = inputs
        self.output_names = outputs
        self.frequencies_hz = np.array([m.frequency_hz for m in modes], dtype=float)
        self.damping_ratios = np.array([m.damping_ratio for m in modes], dtype=float)
        self.modal_masses_kg = np.array([m.modal_mass_kg for m in modes], dtype=float)
        self.input_shapes = np.array([[m.input_shape[j] for j in inputs] for m in modes],
                                     dtype=float)
        self.output_shapes = np.array([[m.output_shape[o] for o in outputs] for m in modes],
                                      dtype=float)
        for arr in (self.frequencies_hz, self.damping_ratios, self.modal_masses_kg,
                    self.input_shapes, self.output_shapes):
            arr.setflags(write=False)

    # ------------------------------------------------------------------ construction
    @classmethod
    def from_params(cls, table) -> "CaseStructure":
        """Build the case structure from the bench parameter table.

        Parameters
        ----------
        table : machdyn.params.ParamTable
            The bench table (``params/dalpiaz1992_bench.yaml``). Mode ``r`` (1, 2, ...)
            is read from ``case{r}_frequency`` (Hz), ``case{r}_damping`` (1),
            ``case{r}_modal_mass`` (kg), ``case{r}_force_<point>`` (shape value at a
            force input point) and ``case{r}_accel_<point>`` (shape value at a response
            point). Modes are read for r = 1, 2, ... until ``case{r}_frequency`` is
            missing.

        Returns
        -------
        CaseStructure

        Raises
        ------
        MachdynInputError
            No mode in the table, or a mode missing its damping, mass or shapes.
        """
        modes = []
        r = 1
        while f"case{r}_frequency" in table:
            pre = f"case{r}_"
            for key in ("damping", "modal_mass"):
                if pre + key not in table:
                    raise MachdynInputError(f"case mode {r} has no {pre + key}",
                                            file=getattr(table, "path", None),
                                            field=f"values.{pre + key}",
                                            fix="add the entry {value, unit, source}")
            ins = {k[len(pre) + 6:]: table[k] for k in table if k.startswith(pre + "force_")}
            outs = {k[len(pre) + 6:]: table[k] for k in table if k.startswith(pre + "accel_")}
            try:
                modes.append(CaseMode(table[pre + "frequency"], table[pre + "damping"],
                                      table[pre + "modal_mass"], ins, outs))
            except MachdynInputError as exc:
                raise MachdynInputError(f"case mode {r}: {exc.what}",
                                        file=getattr(table, "path", None),
                                        field=f"values.{pre}{exc.field}", fix=exc.fix) from None
            r += 1
        if not modes:
            raise MachdynInputError("no case mode (case1_frequency missing)",
                                    file=getattr(table, "path", None), field="values.case1_frequency",
                                    fix="add case1_frequency, case1_damping, case1_modal_mass, "
                                        "case1_force_<point>, case1_accel_<point>")
        return cls(modes)

    # ------------------------------------------------------------------ frequency domain
    def _index(self, name, names, kind):
        if name not in names:
            raise MachdynInputError(f"unknown {kind} point '{name}'", field=kind,
                                    fix=f"use one of {', '.join(names)}")
        return names.index(name)

    def modal_residues(self) -> np.ndarray:
        """Modal residues ``psi_r(o) psi_r(j) / m_r``, 1/kg, shape (n_modes, n_out, n_in)."""
        return (self.output_shapes[:, :, None] * self.input_shapes[:, None, :]
                / self.modal_masses_kg[:, None, None])

    def frf(self, frequency_hz, *, output: str | None = None, input: str | None = None
            ) -> np.ndarray:
        """Exact accelerance H(f): force at ``input`` -> acceleration at ``output``.

        Parameters
        ----------
        frequency_hz : array_like
            Frequencies, Hz (>= 0).
        output, input : str, optional
            Response and force point names. When both are given the result is 1-D.

        Returns
        -------
        ndarray of complex
            (m/s^2)/N, convention ``x(t) = Re(X e^{+i 2 pi f t})``; shape
            ``(n_f,)`` if ``output`` and ``input`` are given, else
            ``(n_f, n_outputs, n_inputs)``.
        """
        f = np.atleast_1d(np.asarray(frequency_hz, dtype=float))
        if not np.all(np.isfinite(f)) or np.any(f < 0):
            raise MachdynInputError("frequencies must be finite and >= 0",
                                    field="frequency_hz", fix="pass frequencies in Hz, >= 0")
        w = 2 * np.pi * f[:, None]
        wr = 2 * np.pi * self.frequencies_hz[None, :]
        modal = -w ** 2 / (wr ** 2 - w ** 2 + 2j * self.damping_ratios[None, :] * wr * w)
        h = np.einsum("fr,roi->foi", modal, self.modal_residues())
        if output is None and input is None:
            return h
        if output is None or input is None:
            raise MachdynInputError("give both output and input, or neither",
                                    field="output" if output is None else "input",
                                    fix=f"outputs: {', '.join(self.output_names)}; inputs: "
                                        f"{', '.join(self.input_names)}")
        o = self._index(output, self.output_names, "output")
        i = self._index(input, self.input_names, "input")
        return h[:, o, i]

    def mass_line(self) -> np.ndarray:
        """High-frequency limit ``H(inf) = sum_r psi_r(o) psi_r(j) / m_r``, 1/kg, (n_out, n_in)."""
        return self.modal_residues().sum(axis=0)

    # ------------------------------------------------------------------ time domain
    def _mode_filters(self, dt: float):
        """FOH-exact (b, a) of s^2 / (s^2 + 2 zeta w s + w^2) for every mode."""
        out = []
        for fr, z in zip(self.frequencies_hz, self.damping_ratios):
            w = 2 * np.pi * fr
            num, den, _ = _sig.cont2discrete(([1.0, 0.0, 0.0], [1.0, 2 * z * w, w * w]), dt,
                                             method="foh")
            out.append((np.ravel(num), np.ravel(den)))
        return out

    def response(self, forces: Mapping[str, np.ndarray], fs_hz: float, *,
                 static_start: bool = True) -> dict[str, np.ndarray]:
        """Case acceleration at every response point for given bearing-force histories.

        Parameters
        ----------
        forces : mapping of str to array_like
            Force input point -> force time history, N, uniformly sampled at ``fs_hz``,
            all the same length. Every input point of the structure must be given.
        fs_hz : float
            Sample rate of the forces (the simulation rate), Hz.
        static_start : bool
            True (default): the case starts in static equilibrium under the first force
            samples (no start-up transient from an initial preload). False: at rest with
            zero force before the first sample.

        Returns
        -------
        dict of str to ndarray
            Response point -> acceleration, m/s^2, same sampling as the forces. Exact for
            piecewise-linear force histories (FOH); see the module docstring for the
            error bound on sampled smooth inputs.

        Raises
        ------
        MachdynInputError
            Missing or unknown force point, non-finite samples, unequal lengths, bad rate.
        """
        fs = _finite_positive(fs_hz, "fs_hz", "sample rate")
        unknown = set(forces) - set(self.input_names)
        if unknown:
            raise MachdynInputError(f"unknown force point(s) {', '.join(sorted(unknown))}",
                                    field="forces", fix=f"use {', '.join(self.input_names)}")
        missing = [j for j in self.input_names if j not in forces]
        if missing:
            raise MachdynInputError(f"no force history for point(s) {', '.join(missing)}",
                                    field="forces",
                                    fix="give every input point (zeros if it is not loaded)")
        arrays = []
        for j in self.input_names:
            a = np.asarray(forces[j], dtype=float)
            if a.ndim != 1 or a.size < 2:
                raise MachdynInputError(f"force '{j}' must be 1-D with >= 2 samples, "
                                        f"got shape {a.shape}", field=f"forces.{j}",
                                        fix="pass one sample per time step")
            bad = ~np.isfinite(a)
            if bad.any():
                raise MachdynInputError(f"force '{j}' is not finite at sample "
                                        f"{int(np.argmax(bad))}", field=f"forces.{j}",
                                        fix="check the mechanism simulation output")
            arrays.append(a)
        if len({a.size for a in arrays}) > 1:
            raise MachdynInputError("force histories have different lengths: " + ", ".join(
                f"{j}={a.size}" for j, a in zip(self.input_names, arrays)), field="forces",
                fix="sample all forces on the same time grid")
        f_mat = np.vstack(arrays)                                   # (n_in, n)
        modal_force = (self.input_shapes @ f_mat) / self.modal_masses_kg[:, None]  # N/kg
        modal_acc = np.empty_like(modal_force)
        for r, (b, a) in enumerate(self._mode_filters(1.0 / fs)):
            zi = _sig.lfilter_zi(b, a) * modal_force[r, 0] if static_start else None
            if zi is None:
                modal_acc[r] = _sig.lfilter(b, a, modal_force[r])
            else:
                modal_acc[r], _ = _sig.lfilter(b, a, modal_force[r], zi=zi)
        acc = self.output_shapes.T @ modal_acc                      # (n_out, n)
        return {o: acc[k] for k, o in enumerate(self.output_names)}

    def __repr__(self) -> str:
        modes = ", ".join(f"{f:g} Hz/{z:g}" for f, z in zip(self.frequencies_hz,
                                                          self.damping_ratios))
        return (f"CaseStructure({len(self.modes)} modes [{modes}], inputs="
                f"{list(self.input_names)}, outputs={list(self.output_names)})")
