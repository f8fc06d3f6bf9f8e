"""``simulate``: run a model through the compiled FD kernel or the solve_ivp reference."""
from __future__ import annotations

import time

import numpy as np

from machdyn.errors import MachdynInputError
from machdyn.integrators.decimation import (auto_time_step, block_average, decimation_plan,
                                            fir_decimate)
from machdyn.integrators.fd_kernel import channel_count, fd_kernel, work_buffer
from machdyn.integrators.reference import integrate_reference
from machdyn.integrators.stability import stable_time_step
from machdyn.models.result import SimulationResult

__all__ = ["simulate", "SAFETY"]

SAFETY = 0.8  #: automatic dt = SAFETY x the largest stable step (then rounded to the output grid)


def _sample_inputs(cm, t):
    n_in = len(cm.model.inputs)
    x = np.zeros((n_in, t.size))
    v = np.zeros((n_in, t.size))
    for j, inp in enumerate(cm.model.inputs):
        x[j], v[j], _ = inp.law.evaluate(t)
    f = np.zeros((len(cm.ext_laws), t.size))
    for j, law in enumerate(cm.ext_laws):
        f[j] = law.evaluate(t)[0]
    return x, v, f


def simulate(model, t_end_s, *, dt_s=None, output_rate_hz=None, method="fd",
             reference_method="LSODA", rtol=1e-9, atol=None, max_step=None,
             stability=None) -> SimulationResult:
    """Simulate a model from t = 0 to ``t_end_s``.

    Parameters
    ----------
    model : Model or CompiledModel
    t_end_s : float
        End time [s].
    dt_s : float, optional
        Integration step [s] (``method="fd"``) or sampling step of the reference solution.
        Default: ``SAFETY`` x the stability limit, rounded down so that the output period
        is an integer number of steps. A step above the limit is refused.
    output_rate_hz : float, optional
        Output sample rate [Hz]; default every step. Decimation: block average then FIR
        (:mod:`machdyn.integrators.decimation`).
    method : {"fd", "reference"}
        The compiled explicit finite-difference kernel (the paper's scheme) or solve_ivp.
    reference_method, rtol, atol, max_step
        solve_ivp settings of the reference path; ``max_step`` defaults to the output
        period (without it a loose tolerance lets solve_ivp step over a whole dwell and
        past the start of the motion, since every force is zero there).
    stability : StabilityLimit, optional
        Precomputed :func:`stable_time_step` (saves its sweep when simulating many
        variants with the same stiffness).

    Returns
    -------
    SimulationResult

    Raises
    ------
    MachdynInputError
        ``dt_s`` above the stability limit (the message gives the largest safe value), an
        output rate that is not an integer fraction of 1/dt, a non-positive ``t_end_s``.
    """
    if not (np.isfinite(t_end_s) and t_end_s > 0):
        raise MachdynInputError(f"t_end_s must be > 0, got {t_end_s}", field="t_end_s",
                                fix="give the simulated duration in seconds")
    if method not in ("fd", "reference"):
        raise MachdynInputError(f"unknown method {method!r}", field="method",
                                fix="use 'fd' or 'reference'")
    cm = model.compile() if hasattr(model, "compile") else model
    src = cm.model.source
    lim = stability if stability is not None else stable_time_step(cm)
    if dt_s is None:
        if not np.isfinite(lim.dt_max_s):
            raise MachdynInputError("the model has no stiffness or damping that bounds dt",
                                    file=src, field="dt_s", fix="give dt_s explicitly")
        dt = auto_time_step(lim.dt_max_s, output_rate_hz, SAFETY)
    else:
        dt = float(dt_s)
        if method == "fd" and dt > lim.dt_max_s:
            rule = "0.31/Omega_max" if lim.dt_stiffness_s <= lim.dt_damping_s \
                else "0.25/lambda_max(M^-1 C) (= 0.25/(q Omega_max^2))"
            raise MachdynInputError(
                f"time step {dt:.6g} s exceeds the stability limit {lim.dt_max_s:.6g} s "
                f"(rule dt < {rule}; Omega_max = {lim.omega_max_rad_s:.6g} rad/s)",
                file=src, field="dt_s",
                fix=f"use dt_s <= {lim.dt_max_s:.6g} s (largest safe value), or dt_s=None")
    block, fir = decimation_plan(dt, output_rate_hz)
    n_samples = int(round(t_end_s / dt)) + 1
    t_full = np.arange(n_samples + 1) * dt
    info = dict(method=method, dt_s=dt, block=block, fir_factor=fir, stability=lim)
    n_dof, n_cp = cm.mass.size, cm.cp_master.size
    n_el, n_in = cm.el_type.size, len(cm.model.inputs)
    t0 = time.perf_counter()
    if method == "fd":
        xin, vin, fext = _sample_inputs(cm, t_full)
        out = np.zeros((n_samples // block, channel_count(n_dof, n_cp, n_el, n_in)))
        if fext.shape[0] == 0:
            fext = np.zeros((0, n_samples + 1))
        rows = fd_kernel(dt, n_samples, block, cm.mass, cm.w_init, cm.v_init, xin, vin, fext,
                         *cm.arrays, out, work_buffer(n_dof, n_cp, n_el, n_in, fext.shape[0]))
        out = out[:rows]
        info["run_s"] = time.perf_counter() - t0
        c = 0
        parts = {}
        for name, width in (("position", n_dof), ("velocity", n_dof), ("acceleration", n_dof),
                            ("coupled_position", n_cp), ("coupled_velocity", n_cp),
                            ("coupled_acceleration", n_cp), ("element_force", n_el),
                            ("element_state", n_el), ("input_position", n_in),
                            ("input_velocity", n_in), ("reaction_force", n_in)):
            parts[name] = out[:, c:c + width]
            c += width
        energy = {k: out[:, c + i] for i, k in enumerate(("kinetic", "potential", "input_work",
                                                           "dissipated", "parametric"))}
    else:
        ref = integrate_reference(cm, t_full[:n_samples], method=reference_method, rtol=rtol,
                                  atol=atol,
                                  max_step=block * fir * dt if max_step is None else max_step)
        info["run_s"] = time.perf_counter() - t0
        info["n_rhs"] = ref["n_rhs"]
        info["n_switches"] = ref["n_switches"]
        pos = ref["positions"]
        parts = dict(position=pos, velocity=ref["velocities"], acceleration=ref["accelerations"],
                     element_force=ref["element_force"], element_state=ref["element_state"],
                     input_position=ref["input_position"], input_velocity=ref["input_velocity"],
                     reaction_force=ref["reaction"])
        parts.update(_coupled_from(cm, pos, ref["velocities"], ref["accelerations"]))
        parts = {k: block_average(v, block) for k, v in parts.items()}
        energy = {k: block_average(ref[k], block) for k in ("kinetic", "potential", "input_work",
                                                            "dissipated", "parametric")}
    time_s = (np.arange(parts["position"].shape[0]) * block + 0.5 * (block - 1)) * dt
    if fir > 1:
        parts = {k: fir_decimate(v, fir) for k, v in parts.items()}
        energy = {k: fir_decimate(v, fir) for k, v in energy.items()}
        time_s = time_s[::fir][:parts["position"].shape[0]]
    m = cm.model
    return SimulationResult(time_s=time_s, dof_ids=tuple(d.id for d in m.dofs),
                            element_ids=tuple(e.id for e in m.elements),
                            input_ids=tuple(i.id for i in m.inputs),
                            coupling_ids=tuple(c.id for c in m.couplings), energy=energy,
                            info=info, **parts)


def _coupled_from(cm, pos, vel, acc):
    from machdyn.elements._tables import table_integral, table_lookup
    off, ln, tx, ty, tz, tm = cm.tables
    n_t, n_cp = pos.shape[0], cm.cp_master.size
    y, yv, ya = np.zeros((n_t, n_cp)), np.zeros((n_t, n_cp)), np.zeros((n_t, n_cp))
    for j in range(n_cp):
        mdof, t = cm.cp_master[j], int(cm.cp_table[j])
        for i in range(n_t):
            x = float(pos[i, mdof])
            ratio, slope = table_lookup.py_func(t, x, off, ln, tx, ty, tm)
            y[i, j] = cm.cp_c0[j] + table_integral.py_func(t, x, off, ln, tx, ty, tz, tm)
            yv[i, j] = ratio * vel[i, mdof]
            ya[i, j] = ratio * acc[i, mdof] + slope * vel[i, mdof] ** 2
    return dict(coupled_position=y, coupled_velocity=yv, coupled_acceleration=ya)
