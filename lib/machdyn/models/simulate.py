"""``simulate``: run a model through the compiled FD kernel or the solve_ivp reference.

A run starts from the model's declared initial positions and velocities at t = 0, or from
a :class:`SimulationState` (``initial_state=``: positions and velocities of every dof at a
time, e.g. the settled state of an earlier run — a *warm start*), and returns its state at
chosen times (``state_times_s=``, in ``result.info["states"]``) to continue from later.
The state is complete: the kernel's element states (gap open/closed, friction stick/slip)
are functions of positions and velocities, nothing else is carried from step to step.
"""
from __future__ import annotations

import dataclasses
import time
from collections import OrderedDict
from dataclasses import dataclass

import numpy as np

from machdyn.errors import MachdynInputError
from machdyn.integrators.decimation import (auto_time_step, block_average, decimation_plan,
                                            fir_decimate)
from machdyn.integrators.fd_kernel import channel_count, implicit_damping_matrix, work_buffer
from machdyn.integrators.specialise import mark_compiled, select_kernel
from machdyn.integrators.reference import integrate_reference
from machdyn.integrators.stability import stable_time_step
from machdyn.models.result import SimulationResult

__all__ = ["simulate", "SAFETY", "SimulationState"]

SAFETY = 0.8  #: automatic dt = SAFETY x the largest stable step (then rounded to the output grid)


@dataclass(frozen=True, eq=False)
class SimulationState:
    """Positions and velocities of a model's dofs at one time: where a run starts or stops.

    Attributes
    ----------
    time_s : float
        Time of the state [s].
    dof_ids : tuple of str
    positions : numpy.ndarray
        ``(n_dof,)`` [m or rad].
    velocities : numpy.ndarray
        ``(n_dof,)`` [m/s or rad/s].
    """

    time_s: float
    dof_ids: tuple
    positions: np.ndarray
    velocities: np.ndarray

    def at_time(self, time_s: float) -> "SimulationState":
        """The same positions and velocities stamped at ``time_s`` [s] (for a periodic
        machine: the state one whole cycle earlier or later)."""
        return dataclasses.replace(self, time_s=float(time_s))

    def for_model(self, model) -> "SimulationState":
        """This state mapped onto ``model``'s dofs (by id).

        A dof of ``model`` that the state does not have (e.g. an added mode) starts at its
        static equilibrium relative to the coordinates it is attached to: the
        stiffness-weighted mean of ``x_other + u0 + preload/k`` over its springs and contacts
        (velocity: the stiffness-weighted mean velocity of the other ends), the model's
        declared initial values if it has no spring to a known coordinate.

        Parameters
        ----------
        model : Model or CompiledModel

        Returns
        -------
        SimulationState
        """
        m = model.model if hasattr(model, "model") and hasattr(model, "w_init") else model
        ids = tuple(d.id for d in m.dofs)
        if ids == tuple(self.dof_ids):
            return self
        known = {d: (float(x), float(v)) for d, x, v in
                 zip(self.dof_ids, self.positions, self.velocities)}
        pos = np.array([known[d.id][0] if d.id in known else float(d.position) for d in m.dofs])
        vel = np.array([known[d.id][1] if d.id in known else float(d.velocity) for d in m.dofs])
        inputs = {i.id: i for i in m.inputs}

        def other_state(cid):
            if cid == "ground":
                return 0.0, 0.0
            if cid in known:
                return known[cid]
            if cid in inputs:
                x, v, _ = inputs[cid].law.evaluate(np.array([self.time_s]))
                return float(np.ravel(x)[0]), float(np.ravel(v)[0])
            return None

        for i, d in enumerate(m.dofs):
            if d.id in known:
                continue
            wsum = xsum = vsum = 0.0
            for e in m.elements:
                if e.type not in ("spring_damper", "gap_contact") or d.id not in (e.a, e.b):
                    continue
                k = e.params.get("stiffness")
                if not isinstance(k, (int, float)) or k <= 0:
                    continue
                other, sign = (e.a, 1.0) if e.b == d.id else (e.b, -1.0)
                st = other_state(other)
                if st is None:
                    continue
                u_eq = (float(e.params.get("offset") or 0.0)
                        + float(e.params.get("preload") or 0.0) / k)
                xsum += k * (st[0] + sign * u_eq)
                vsum += k * st[1]
                wsum += k
            if wsum > 0:
                pos[i], vel[i] = xsum / wsum, vsum / wsum
        return SimulationState(self.time_s, ids, pos, vel)


#: Sampled input histories, reused while the same law is sampled on the same time grid
#: (a fit simulates one model family hundreds of times; the cam law of paper 1 costs as
#: much to sample as the kernel costs to integrate). Laws are immutable (frozen dataclasses);
#: an entry holds its law, so its id cannot be reused while cached.
_INPUT_CACHE: "OrderedDict[tuple, tuple]" = OrderedDict()
_INPUT_CACHE_SIZE = 16


def _sample_law(law, t0, dt, n):
    """(x, v, a) of ``law`` at ``t0 + k dt``, k = 0..n-1 (cached)."""
    key = (id(law), float(t0), float(dt))
    hit = _INPUT_CACHE.get(key)
    if hit is not None and hit[0] is law and hit[1].size >= n:
        _INPUT_CACHE.move_to_end(key)
        return hit[1][:n], hit[2][:n], hit[3][:n]
    x, v, a = law.evaluate(t0 + np.arange(n) * dt)
    x = np.ascontiguousarray(np.broadcast_to(np.asarray(x, float), (n,)))
    v = np.ascontiguousarray(np.broadcast_to(np.asarray(v, float), (n,)))
    a = np.ascontiguousarray(np.broadcast_to(np.asarray(a, float), (n,)))
    _INPUT_CACHE[key] = (law, x, v, a)
    _INPUT_CACHE.move_to_end(key)
    while len(_INPUT_CACHE) > _INPUT_CACHE_SIZE:
        _INPUT_CACHE.popitem(last=False)
    return x, v, a


def _sample_inputs_full(cm, t0, dt, n):
    """Input positions/velocities/accelerations and external forces at ``t0 + k dt``.

    The stacked arrays are cached as well (key: the laws, ``t0``, ``dt``), so a model
    family simulated again on the same grid reuses them without any copy; the kernels
    only read them.
    """
    laws = tuple(inp.law for inp in cm.model.inputs) + tuple(cm.ext_laws)
    key = ("stack",) + tuple(id(law) for law in laws) + (float(t0), float(dt))
    hit = _INPUT_CACHE.get(key)
    if hit is not None and hit[1].shape[1] >= n and all(a is b for a, b in zip(hit[0], laws)):
        _INPUT_CACHE.move_to_end(key)
        return tuple(arr[:, :n] for arr in hit[1:])
    out = _stack_inputs(cm, t0, dt, n)
    _INPUT_CACHE[key] = (laws,) + out
    _INPUT_CACHE.move_to_end(key)
    while len(_INPUT_CACHE) > _INPUT_CACHE_SIZE:
        _INPUT_CACHE.popitem(last=False)
    return out


def _stack_inputs(cm, t0, dt, n):
    """:func:`_sample_inputs_full` without its cache of the stacked arrays."""
    n_in = len(cm.model.inputs)
    x = np.zeros((n_in, n))
    v = np.zeros((n_in, n))
    a = np.zeros((n_in, n))
    for j, inp in enumerate(cm.model.inputs):
        x[j], v[j], a[j] = _sample_law(inp.law, t0, dt, n)
    f = np.zeros((len(cm.ext_laws), n))
    for j, law in enumerate(cm.ext_laws):
        f[j] = _sample_law(law, t0, dt, n)[0]
    return x, v, a, f


def _sample_inputs(cm, t0, dt, n):
    """Input positions/velocities and external forces at ``t0 + k dt``, k = 0..n-1."""
    x, v, _, f = _sample_inputs_full(cm, t0, dt, n)
    return x, v, f


def _initial_vectors(cm, initial_state):
    """(t0, w0, v0) of a run: the model's declared start, or ``initial_state`` mapped on it."""
    if initial_state is None:
        return 0.0, cm.w_init, cm.v_init
    st = initial_state.for_model(cm.model)
    w0 = np.ascontiguousarray(st.positions, dtype=float)
    v0 = np.ascontiguousarray(st.velocities, dtype=float)
    if w0.shape != cm.w_init.shape or not (np.all(np.isfinite(w0)) and np.all(np.isfinite(v0))):
        raise MachdynInputError("initial_state does not fit the model (shape or NaN/inf)",
                                file=cm.model.source, field="initial_state",
                                fix="give finite positions and velocities for every dof")
    return float(st.time_s), w0, v0


def _split_steps(state_times_s, t0, dt, n_samples, block):
    """Step indices (multiples of ``block``, 0 < s <= n_samples) nearest to the times."""
    steps = []
    for t in np.atleast_1d(np.asarray(state_times_s, float)):
        s = int(round((float(t) - t0) / (dt * block))) * block
        if not 0 < s <= n_samples:
            raise MachdynInputError(
                f"state time {float(t):.6g} s is outside the run ({t0:.6g} s ... "
                f"{t0 + n_samples * dt:.6g} s)", field="state_times_s",
                fix="ask for states inside the simulated interval")
        steps.append(s)
    return steps


def _run_fd(cm, dt, n_samples, block, xin, vin, ain, fext, w0, v0, splits, kernel):
    """The kernel over ``n_samples`` steps, restarted from (w, v) at each split step.

    Returns the output rows and the states (w, v) at the splits. A restart rebuilds the
    kernel's two-step history from ``(w, v)`` and the acceleration there (the kernel's own
    second-order start): the continuation differs from an uninterrupted run by O(dt^3)
    in position. Splits are multiples of ``block``, so the output blocks run on seamlessly;
    the work integrals (input work, dissipated, parametric) are carried across a split.
    """
    n_dof, n_cp = cm.mass.size, cm.n_couplings
    n_el, n_in = cm.el_type.size, len(cm.model.inputs)
    n_ch = channel_count(n_dof, n_cp, n_el, n_in)
    out = np.zeros((n_samples // block, n_ch))
    work = work_buffer(n_dof, n_cp, n_el, n_in, fext.shape[0])
    arrays = cm.fd_arrays
    imp_G = implicit_damping_matrix(cm.mass, cm.imp_ab, cm.imp_c, cm.imp_dofs, dt)
    bounds = sorted(set(int(s) for s in splits if 0 < s < n_samples)) + [n_samples]
    states, start, row = {}, 0, 0
    w, v = w0, v0
    carry = np.zeros(3)
    for stop in bounds:
        n = stop - start
        seg = out[row:row + n // block]
        cols = slice(start, stop + 1)
        rows = kernel(dt, n, block, cm.mass, w, v,
                         np.ascontiguousarray(xin[:, cols]), np.ascontiguousarray(vin[:, cols]),
                         np.ascontiguousarray(ain[:, cols]),
                         np.ascontiguousarray(fext[:, cols]), *arrays, imp_G, seg, work)
        if rows and carry.any():
            seg[:rows, n_ch - 3:] += carry
        w = work[0, :n_dof].copy()
        v = (3.0 * w - 4.0 * work[12, :n_dof] + work[13, :n_dof]) / (2.0 * dt)
        states[stop] = (w, v)
        if rows >= 2:     # the integrals at the end of the segment (half a block past the last row)
            last, prev = seg[rows - 1, n_ch - 3:], seg[rows - 2, n_ch - 3:]
            carry = last + 0.5 * (last - prev)
        row += rows
        start = stop
    return out[:row], states


def simulate(model, t_end_s, *, dt_s=None, output_rate_hz=None, method="fd",
             reference_method="LSODA", rtol=1e-9, atol=None, max_step=None,
             stability=None, initial_state=None, state_times_s=None,
             kernel=None) -> SimulationResult:
    """Simulate a model from t = 0 (or ``initial_state.time_s``) to ``t_end_s``.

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
    initial_state : SimulationState, optional
        Start from these positions and velocities at ``initial_state.time_s`` instead of
        the model's declared initial values at t = 0 (a warm start; dofs the state lacks
        start at their static equilibrium, :meth:`SimulationState.for_model`). The
        samples are then at ``time_s + k dt``; inputs are evaluated at those times.
    state_times_s : float or sequence of float, optional
        Times at which to return the state (``result.info["states"]``, a list of
        :class:`SimulationState` in the given order), each taken at the end of the
        output block nearest to it (its exact time is stamped on the state). The FD run is
        restarted there from that state (an O(dt^3) change in position, see
        :func:`_run_fd`); the reference path reads its solution at that step.
    kernel : {"auto", "specialised", "generic"}, optional
        Which compiled FD kernel runs (:func:`machdyn.integrators.specialise.select_kernel`;
        default: environment ``MACHDYN_KERNEL``, else ``"auto"``): the kernel specialised
        to the model's structure (same numbers as the generic one, faster; ``"auto"``
        uses it once compiled, ``"specialised"`` compiles it) or the generic reference.

    Returns
    -------
    SimulationResult

    Raises
    ------
    MachdynInputError
        ``dt_s`` above the stability limit (the message gives the largest safe value), an
        output rate that is not an integer fraction of 1/dt, a non-positive ``t_end_s``
        (or one before ``initial_state.time_s``), a state that does not fit the model, a
        state time outside the run.
    """
    if not (np.isfinite(t_end_s) and t_end_s > 0):
        raise MachdynInputError(f"t_end_s must be > 0, got {t_end_s}", field="t_end_s",
                                fix="give the simulated duration in seconds")
    if method not in ("fd", "reference"):
        raise MachdynInputError(f"unknown method {method!r}", field="method",
                                fix="use 'fd' or 'reference'")
    cm = _compiled(model)
    src = cm.model.source
    lim = stability if stability is not None else _stability(cm)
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
    t_start, w0, v0 = _initial_vectors(cm, initial_state)
    if not t_end_s > t_start:
        raise MachdynInputError(f"t_end_s = {t_end_s} s is not after the initial state's time "
                                f"{t_start} s", field="t_end_s", fix="simulate past the start")
    n_samples = int(round((t_end_s - t_start) / dt)) + 1
    splits = [] if state_times_s is None else _split_steps(state_times_s, t_start, dt,
                                                           n_samples, block)
    info = dict(method=method, dt_s=dt, block=block, fir_factor=fir, stability=lim,
                t_start_s=t_start)
    n_dof, n_cp = cm.mass.size, cm.n_couplings
    n_el, n_in = cm.el_type.size, len(cm.model.inputs)
    t0 = time.perf_counter()
    if method == "fd":
        xin, vin, ain, fext = _sample_inputs_full(cm, t_start, dt, n_samples + 1)
        if fext.shape[0] == 0:
            fext = np.zeros((0, n_samples + 1))
        kern, info["kernel"] = select_kernel(cm, kernel)
        out, seg_states = _run_fd(cm, dt, n_samples, block, xin, vin, ain, fext, w0, v0,
                                  splits, kern)
        if info["kernel"] == "specialised":
            mark_compiled(cm)
        if splits:
            ids = tuple(d.id for d in cm.model.dofs)
            info["states"] = [SimulationState(t_start + s * dt, ids, *seg_states[s])
                              for s in splits]
        info["run_s"] = time.perf_counter() - t0
        columns, c = {}, 0
        for name, width in (("position", n_dof), ("velocity", n_dof), ("acceleration", n_dof),
                            ("coupled_position", n_cp), ("coupled_velocity", n_cp),
                            ("coupled_acceleration", n_cp), ("element_force", n_el),
                            ("element_state", n_el), ("input_position", n_in),
                            ("input_velocity", n_in), ("reaction_force", n_in),
                            ("energy", 5)):
            columns[name] = slice(c, c + width)
            c += width
        time_s = t_start + (np.arange(out.shape[0]) * block + 0.5 * (block - 1)) * dt
        if fir > 1:
            time_s = time_s[::fir][:-(-out.shape[0] // fir)]
        m = cm.model
        return SimulationResult(time_s, tuple(d.id for d in m.dofs),
                                tuple(e.id for e in m.elements), tuple(i.id for i in m.inputs),
                                tuple(c.id for c in m.couplings), info=info,
                                lazy=_LazyHistories(out, columns, fir))
    else:
        t_full = t_start + np.arange(n_samples + 1) * dt
        ref = integrate_reference(cm, t_full[:n_samples], method=reference_method, rtol=rtol,
                                  atol=atol,
                                  max_step=block * fir * dt if max_step is None else max_step,
                                  initial_positions=w0, initial_velocities=v0)
        info["run_s"] = time.perf_counter() - t0
        info["n_rhs"] = ref["n_rhs"]
        info["n_switches"] = ref["n_switches"]
        pos = ref["positions"]
        parts = dict(position=pos, velocity=ref["velocities"], acceleration=ref["accelerations"],
                     element_force=ref["element_force"], element_state=ref["element_state"],
                     input_position=ref["input_position"], input_velocity=ref["input_velocity"],
                     reaction_force=ref["reaction"])
        parts.update(_coupled_from(cm, pos, ref["velocities"], ref["accelerations"],
                                   t_full[:n_samples]))
        if splits:
            ids = tuple(d.id for d in cm.model.dofs)
            info["states"] = [SimulationState(t_start + min(s, n_samples - 1) * dt, ids,
                                              pos[min(s, n_samples - 1)].copy(),
                                              ref["velocities"][min(s, n_samples - 1)].copy())
                              for s in splits]
        parts = {k: block_average(v, block) for k, v in parts.items()}
        energy = {k: block_average(ref[k], block) for k in ("kinetic", "potential", "input_work",
                                                            "dissipated", "parametric")}
    time_s = t_start + (np.arange(parts["position"].shape[0]) * block + 0.5 * (block - 1)) * dt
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


class _LazyHistories:
    """Cuts one group of histories out of the kernel's block-averaged rows and
    FIR-decimates it (:func:`fir_decimate`), when a :class:`SimulationResult` first reads it."""

    _ENERGY = ("kinetic", "potential", "input_work", "dissipated", "parametric")

    def __init__(self, rows, columns, fir):
        self.rows, self.columns, self.fir = rows, columns, fir

    def __call__(self, name):
        block = fir_decimate(self.rows[:, self.columns[name]], self.fir)
        if name == "energy":
            return {k: block[:, i] for i, k in enumerate(self._ENERGY)}
        return block


def _compiled(model):
    """``model.compile()``, kept on the (immutable) model: a model simulated many times is
    flattened once."""
    if not hasattr(model, "compile"):
        return model
    cm = model.__dict__.get("_compiled_cache")
    if cm is None:
        cm = model.compile()
        object.__setattr__(model, "_compiled_cache", cm)
    return cm


def _stability(cm):
    """:func:`stable_time_step` of ``cm``, kept on the compiled model (values are fixed)."""
    lim = cm.__dict__.get("_stability_cache")
    if lim is None:
        lim = stable_time_step(cm)
        object.__setattr__(cm, "_stability_cache", lim)
    return lim


def _coupled_from(cm, pos, vel, acc, times_s):
    """Coupled coordinates and their derivatives from dof histories (reference path), by
    the kernel's own :func:`machdyn.elements.assembly.coupled_outputs`."""
    from machdyn.elements.assembly import coupled_outputs
    n_t, n_cp = pos.shape[0], cm.n_couplings
    n_in = len(cm.model.inputs)
    xin, vin, ain = (np.zeros((n_t, max(n_in, 1))) for _ in range(3))
    for j, inp in enumerate(cm.model.inputs):
        xin[:, j], vin[:, j], ain[:, j] = (np.broadcast_to(np.asarray(r, float), (n_t,))
                                           for r in inp.law.evaluate(times_s))
    y, yv, ya = np.zeros((n_t, n_cp)), np.zeros((n_t, n_cp)), np.zeros((n_t, n_cp))
    fn = coupled_outputs.py_func
    for j in range(n_cp):
        for i in range(n_t):
            y[i, j], yv[i, j], ya[i, j] = fn(j, pos[i], vel[i], acc[i], xin[i], vin[i], ain[i],
                                             cm.cp_master, cm.cp_table, cm.cp_c0, *cm.tables)
    return dict(coupled_position=y, coupled_velocity=yv, coupled_acceleration=ya)
