"""Reference integrator: scipy ``solve_ivp`` (Radau/LSODA, tight tolerance) on the same model.

A second, independent integration method for the same physics: the right-hand side calls
the interpreted force assembly (``assemble_forces.py_func``, the same element functions
the compiled kernel uses) on the state ``[w, v, W_in, W_diss, W_par]`` (the energy terms
are integrated as extra states, i.e. with the integrator's own accuracy).

Every gap contact change (``|u| = g/2``) is a terminal event too, so that within one
solve_ivp segment the right-hand side is continuous (a closing contact switches its damper
on with a jump) — the integrator never steps across a discontinuity and the friction
events are located on continuous functions.

Coulomb friction is resolved *faithfully*, with switching events rather than a smoothed
law: each friction element is in mode +1/-1 (slipping, force ``-mode (mu N + Fls)``) or 0
(stuck: the member follows its base, ``a_b = a_a``, and the friction force is whatever
holds it). Slip -> stick when the relative velocity reaches 0 and the holding force is
within capacity (otherwise slip continues the other way); stick -> slip when the holding
force reaches the capacity. solve_ivp is restarted at every switch.
"""
from __future__ import annotations

import contextlib
import functools

import numpy as np
import scipy.integrate._ivp.ivp as _ivp
from scipy.integrate import solve_ivp

from machdyn.elements import base as B
from machdyn.elements.assembly import assemble_forces, endpoint_state

__all__ = ["integrate_reference"]

_ASSEMBLE = assemble_forces.py_func
_ENDPOINT = endpoint_state.py_func
#: hair steps (of ``_nudge``) a stuck member may be held past a located stick -> slip root
_MAX_HAIRS = 64
#: friction switches in a row at one instant before the integration gives up (chattering)
_MAX_STALLED_SWITCHES = 50
#: friction switches over the whole run before the integration gives up (chattering that
#: advances by hair steps, which the stalled-switch guard does not see)
_MAX_SWITCHES = 100_000


def _event_root(original, event, sol, t_old, t):
    """Root of an event function in the step ``[t_old, t]`` (scipy's
    ``solve_event_equation``), also when the bracket shows no sign change.

    solve_ivp flags an event from the sign of ``g`` at the step's two *states* but
    bisects ``g(sol(t))`` on the step's *dense output*, which LSODA does not make equal
    to the states at the ends. An event function that is a rounding error from zero at a
    step end (issue 13: a gap contact met at ``g = 9e-18 m`` in a run of 3e-14 s steps,
    case ``dev_k3_slope``) can then have one sign on the whole bracket, and scipy's brentq
    raises "f(a) and f(b) must have different signs". The crossing is then at that end,
    within the dense output's error: it is returned (the end of smaller ``|g|``).
    Otherwise scipy's own root.
    """
    g_a = event(t_old, sol(t_old))
    g_b = event(t, sol(t))
    if g_a * g_b > 0.0:
        return t_old if abs(g_a) <= abs(g_b) else t
    return original(event, sol, t_old, t)


@contextlib.contextmanager
def _robust_event_roots():
    """Within the block, solve_ivp locates events with :func:`_event_root` (scipy's
    private ``solve_event_equation`` replaced and restored; left alone if a scipy version
    does not have it)."""
    original = getattr(_ivp, "solve_event_equation", None)
    if original is None:
        yield
        return
    _ivp.solve_event_equation = functools.partial(_event_root, original)
    try:
        yield
    finally:
        _ivp.solve_event_equation = original


class _System:
    def __init__(self, cm):
        self.cm = cm
        self.n = cm.mass.size
        self.n_el = cm.el_type.size
        self.n_in = len(cm.model.inputs)
        self.laws = [inp.law for inp in cm.model.inputs]
        self.ext = list(cm.ext_laws)
        self.arrays = cm.arrays
        self.fric = [e for e in range(self.n_el) if cm.el_type[e] == B.COULOMB_FRICTION]
        self.gaps = [e for e in range(self.n_el)
                     if cm.el_type[e] in (B.GAP_CONTACT, B.IMPACT)]
        self.Q = np.zeros(self.n)
        self.R = np.zeros(max(self.n_in, 1))
        self.F = np.zeros(self.n_el)
        self.state = np.zeros(self.n_el)
        self.cap = np.zeros(self.n_el)
        self._memo_t = None
        self._memo = None

    def inputs(self, t):
        """Input positions, velocities, accelerations and external forces at time t.

        The last time's values are kept: solve_ivp evaluates the right-hand side and the
        event functions at the same time several times, and a cam law costs far more than
        the force assembly.
        """
        if t == self._memo_t:
            return self._memo
        self._memo = self._inputs(t)
        self._memo_t = t
        return self._memo

    def _inputs(self, t):
        tt = np.array([t])
        xin = np.zeros(max(self.n_in, 1))
        vin = np.zeros(max(self.n_in, 1))
        ain = np.zeros(max(self.n_in, 1))
        for j, law in enumerate(self.laws):
            x, v, a = law.evaluate(tt)
            xin[j], vin[j], ain[j] = x[0], v[0], a[0]
        fext = np.array([law.evaluate(tt)[0][0] for law in self.ext]) if self.ext \
            else np.zeros(1)
        return xin, vin, ain, fext

    def inputs_at(self, times):
        """Inputs at many times at once (vectorised law evaluation), one tuple per time."""
        k = max(self.n_in, 1)
        xs, vs, as_ = (np.zeros((times.size, k)) for _ in range(3))
        for j, law in enumerate(self.laws):
            xs[:, j], vs[:, j], as_[:, j] = law.evaluate(times)
        fs = np.zeros((times.size, max(len(self.ext), 1)))
        for j, law in enumerate(self.ext):
            fs[:, j] = law.evaluate(times)[0]
        return [(xs[i], vs[i], as_[i], fs[i]) for i in range(times.size)]

    def evaluate(self, t, y, modes, inputs=None):
        """Accelerations, powers and all element quantities at (t, y) in the given modes."""
        n = self.n
        w, v = y[:n], y[n:2 * n]
        xin, vin, ain, fext = self.inputs(t) if inputs is None else inputs
        p_ext, p_d, p_par, e_pot = _ASSEMBLE(w, v, xin, vin, fext, *self.arrays, self.Q, self.R,
                                            self.F, self.state, self.cap)
        Q, R, F = self.Q, self.R, self.F
        cm = self.cm
        hold = {}
        for e in self.fric:
            b = cm.eb_idx[e]
            base_in = cm.ea_kind[e] == B.END_INPUT
            a_base = ain[cm.ea_idx[e]] if base_in else 0.0
            v_base = vin[cm.ea_idx[e]] if base_in else 0.0
            required = cm.mass[b] * a_base - Q[b]
            hold[e] = required
            if modes[e] == 0:
                ff = required
            else:
                # sliding magnitude left in F[e] by the assembly (the kinetic level, or the
                # Stribeck curve at this velocity); the static level cap[e] decides stick
                ff = -modes[e] * F[e]
            Q[b] += ff
            if base_in:
                R[cm.ea_idx[e]] -= ff
            F[e] = ff
            self.state[e] = 1.0 if modes[e] == 0 else 0.0
            p_d -= ff * (v[b] - v_base)
        p_in = p_ext - float(np.dot(R[:self.n_in], vin[:self.n_in]))
        a = Q / cm.mass
        for e in self.fric:
            if modes[e] == 0:
                b = cm.eb_idx[e]
                a[b] = ain[cm.ea_idx[e]] if cm.ea_kind[e] == B.END_INPUT else 0.0
        return dict(a=a, p_in=p_in, p_d=p_d, p_par=p_par, e_pot=e_pot, F=F.copy(),
                    state=self.state.copy(), xin=xin[:self.n_in].copy(),
                    vin=vin[:self.n_in].copy(), reaction=-R[:self.n_in].copy(), hold=hold,
                    cap=self.cap.copy())

    def gap_function(self, t, y, e):
        """``|u| - g/2`` of gap element e (negative open, positive closed)."""
        cm = self.cm
        n = self.n
        w, v = y[:n], y[n:2 * n]
        xin, vin, _, _ = self.inputs(t)
        args = (w, v, xin, vin, cm.cp_master, cm.cp_table, cm.cp_c0) + tuple(cm.tables)
        pa = _ENDPOINT(cm.ea_kind[e], cm.ea_idx[e], *args)[0]
        pb = _ENDPOINT(cm.eb_kind[e], cm.eb_idx[e], *args)[0]
        if cm.el_fp[e, B.FP_SIDE] != 0.0:   # one-sided: closes at side u = clearance
            return cm.el_fp[e, B.FP_SIDE] * (pb - pa) - cm.el_fp[e, B.FP_GAP]
        return abs(pb - pa) - 0.5 * cm.el_fp[e, B.FP_GAP]

    def rel_velocity(self, t, y, e):
        cm = self.cm
        b = cm.eb_idx[e]
        v = y[self.n + b]
        if cm.ea_kind[e] == B.END_INPUT:
            v -= self.inputs(t)[1][cm.ea_idx[e]]
        return v


def integrate_reference(cm, times_s, *, method="LSODA", rtol=1e-9, atol=None, max_step=None,
                        initial_positions=None, initial_velocities=None):
    """Integrate a compiled model with solve_ivp and sample it at ``times_s``.

    Parameters
    ----------
    cm : CompiledModel
    times_s : numpy.ndarray
        Increasing sample times [s]; the first is the start (0 for the model's declared
        initial state).
    method : str
        solve_ivp method (``"Radau"``, ``"LSODA"``, ``"BDF"``, ``"DOP853"``...).
    rtol : float
        Relative tolerance.
    atol : float or array_like, optional
        Absolute tolerance; default ``rtol * 1e-3`` times a scale of each state
        (1 mm, 1 m/s, 1 J).
    max_step : float, optional
        Largest step [s] (default: unlimited).
    initial_positions, initial_velocities : numpy.ndarray, optional
        State at ``times_s[0]`` (default: the model's declared ``cm.w_init``, ``cm.v_init``).

    Returns
    -------
    dict
        ``positions, velocities, accelerations`` ``(n_t, n_dof)``; ``element_force,
        element_state`` ``(n_t, n_el)``; ``input_position, input_velocity, reaction``
        ``(n_t, n_in)``; ``kinetic, potential, input_work, dissipated, parametric`` ``(n_t,)``;
        ``n_rhs`` (right-hand-side evaluations), ``n_switches`` (friction switches).
    """
    sys = _System(cm)
    n = sys.n
    times = np.asarray(times_s, float)
    w0 = cm.w_init if initial_positions is None else np.asarray(initial_positions, float)
    v0 = cm.v_init if initial_velocities is None else np.asarray(initial_velocities, float)
    y = np.concatenate([w0, v0, np.zeros(3)])
    if atol is None:
        atol = rtol * 1e-3 * np.ones(2 * n + 3)
    modes = {e: 0 for e in sys.fric}
    t_first = float(times[0])
    for e in sys.fric:
        vr = sys.rel_velocity(t_first, y, e)
        if vr != 0.0:
            modes[e] = int(np.sign(vr))
        else:
            d = sys.evaluate(t_first, y, modes)
            if abs(d["hold"][e]) > d["cap"][e]:
                modes[e] = int(-np.sign(d["hold"][e]))
    counter = [0]

    def rhs(t, yy, md):
        counter[0] += 1
        d = sys.evaluate(t, yy, md)
        return np.concatenate([yy[n:2 * n], d["a"], [d["p_in"], d["p_d"], d["p_par"]]])

    def make_events(md):
        evs = []
        for e in sys.fric:
            if md[e] == 0:
                def ev(t, yy, *_args, e=e):
                    d = sys.evaluate(t, yy, md)
                    return d["cap"][e] - abs(d["hold"][e])
                ev.direction = -1
            else:
                def ev(t, yy, *_args, e=e):
                    return sys.rel_velocity(t, yy, e)
                ev.direction = -md[e]
            ev.terminal = True
            evs.append((e, ev))
        for e in sys.gaps:
            def gev(t, yy, *_args, e=e):
                return sys.gap_function(t, yy, e)
            gev.terminal = True
            evs.append((-1 - e, gev))
        return evs

    def _nudge(t):
        return t + max(1e-12, 1e-9 * max(abs(t), 1e-3))

    def _advance(yy, ta, tb, md):
        """Explicit Euler hair step from ``ta`` to ``tb`` in modes ``md``.

        Output samples that fall inside the hair (``ta < t_i < tb``, after the last one
        recorded) are recorded on the same straight line: the next solve_ivp segment
        starts at ``tb`` and would never see them (issue 13: a gap event located a
        rounding error before a sample time lost that sample).
        """
        f = rhs(ta, yy, md)
        lo = np.searchsorted(times, ta, "left")
        if seg_t:
            lo = max(lo, np.searchsorted(times, seg_t[-1][-1], "right"))
        inside = times[lo:np.searchsorted(times, tb, "left")]
        if inside.size:
            seg_t.append(inside)
            seg_y.append(yy + (inside - ta)[:, None] * f)
            seg_modes.append(md)
        return yy + (tb - ta) * f

    n_gap_events = 0
    seg_t, seg_y, seg_modes = [], [], []
    t0 = float(times[0])
    t_end = float(times[-1])
    n_switch = 0
    stalled = 0
    kwargs = {} if max_step is None else {"max_step": max_step}
    while True:
        if t0 >= t_end:
            # a hair step reached the end: the samples inside it are recorded (``_advance``),
            # one exactly at its end is this state
            if t0 == t_end and (not seg_t or seg_t[-1][-1] < t_end):
                seg_t.append(np.array([t_end]))
                seg_y.append(y[None, :].copy())
                seg_modes.append(dict(modes))
            break
        # a segment may start with a stuck element already over capacity (e.g. right after a
        # contact closed and its damper switched on): release it before integrating
        for e in sys.fric:
            if modes[e] == 0:
                d = sys.evaluate(t0, y, modes)
                if abs(d["hold"][e]) > d["cap"][e]:
                    modes[e] = int(-np.sign(d["hold"][e]))
                    n_switch += 1
        md = dict(modes)
        evs = make_events(md)
        teval = times[(times >= t0) & (times <= t_end)]
        if seg_t and teval.size and teval[0] <= seg_t[-1][-1]:
            teval = teval[teval > seg_t[-1][-1]]
        with _robust_event_roots():
            sol = solve_ivp(rhs, (t0, t_end), y, method=method, t_eval=teval, rtol=rtol,
                            atol=atol, events=[ev for _, ev in evs] or None, args=(md,),
                            **kwargs)
        if sol.status < 0:
            raise RuntimeError(f"solve_ivp failed after t = {t0}: "
                               f"{sol.message}")
        ts = np.asarray(sol.t, float)
        if ts.size:
            seg_t.append(ts)
            seg_y.append(np.asarray(sol.y, float).reshape(y.size, ts.size).T)
            seg_modes.append(md)
        if sol.status == 0:
            break
        # an event: a gap contact change (restart only) or a friction switch
        fired = [(sol.t_events[i][0], i) for i in range(len(evs)) if sol.t_events[i].size]
        t_sw, i_ev = min(fired)
        key = evs[i_ev][0]
        y = sol.y_events[i_ev][0].copy()
        if key < 0:
            n_gap_events += 1
            t0 = _nudge(t_sw)
            y = _advance(y, t_sw, t0, md)
            if n_gap_events > 1000000:
                raise RuntimeError("more than 1e6 gap events")
            continue
        e = key
        n_switch += 1
        if md[e] == 0:
            d = sys.evaluate(t_sw, y, md)
            # the located root may sit a rounding error before the crossing (holding force
            # still within capacity): slipping from there would turn the member the wrong
            # way and stick it again at the same instant, forever (issue 13, a mode on the
            # friction dof). Stay stuck a hair longer until the holding force is over.
            k_hair = 0
            while abs(d["hold"][e]) <= d["cap"][e] and k_hair < _MAX_HAIRS:
                t_h = _nudge(t_sw)
                y = _advance(y, t_sw, t_h, md)
                t_sw = t_h
                d = sys.evaluate(t_sw, y, md)
                k_hair += 1
            modes[e] = int(-np.sign(d["hold"][e]))
        else:
            b = cm.eb_idx[e]
            base_v = 0.0
            if cm.ea_kind[e] == B.END_INPUT:
                base_v = sys.laws[cm.ea_idx[e]].evaluate(np.array([t_sw]))[1][0]
            y[n + b] = base_v
            trial = dict(md)
            trial[e] = 0
            d = sys.evaluate(t_sw, y, trial)
            modes[e] = 0 if abs(d["hold"][e]) <= d["cap"][e] else int(-np.sign(d["hold"][e]))
        stalled = stalled + 1 if t_sw <= t0 else 0
        if stalled > _MAX_STALLED_SWITCHES:
            raise RuntimeError(f"friction element {e} switched {stalled} times at t = {t_sw!r} "
                               "without advancing: stick-slip chattering at one instant")
        t0 = t_sw
        if modes[e] == md[e]:
            # event at a boundary where nothing changes (e.g. located exactly at a contact
            # onset): step a hair past it in the old mode and decide again there
            t0 = _nudge(t_sw)
            y = _advance(y, t_sw, t0, md)
        if n_switch > _MAX_SWITCHES:
            raise RuntimeError(f"more than {_MAX_SWITCHES} friction switches: chattering")
    n_t = times.size
    n_el, n_in = sys.n_el, sys.n_in
    out = {k: np.zeros((n_t, n)) for k in ("positions", "velocities", "accelerations")}
    out.update(element_force=np.zeros((n_t, n_el)), element_state=np.zeros((n_t, n_el)),
               input_position=np.zeros((n_t, n_in)), input_velocity=np.zeros((n_t, n_in)),
               reaction=np.zeros((n_t, n_in)))
    for key in ("kinetic", "potential", "input_work", "dissipated", "parametric"):
        out[key] = np.zeros(n_t)
    i = 0
    for ts, ys, md in zip(seg_t, seg_y, seg_modes):
        for t, yy, inp in zip(ts, ys, sys.inputs_at(ts)):
            if i >= n_t:
                break
            d = sys.evaluate(t, yy, md, inp)
            out["positions"][i] = yy[:n]
            out["velocities"][i] = yy[n:2 * n]
            out["accelerations"][i] = d["a"]
            out["element_force"][i] = d["F"]
            out["element_state"][i] = d["state"]
            out["input_position"][i] = d["xin"]
            out["input_velocity"][i] = d["vin"]
            out["reaction"][i] = d["reaction"]
            out["kinetic"][i] = 0.5 * float(np.sum(cm.mass * yy[n:2 * n] ** 2))
            out["potential"][i] = d["e_pot"]
            out["input_work"][i], out["dissipated"][i], out["parametric"][i] = yy[2 * n:]
            i += 1
    if i != n_t:
        raise RuntimeError(f"reference produced {i} of {n_t} samples")
    out["n_rhs"] = counter[0]
    out["n_switches"] = n_switch
    out["n_gap_events"] = n_gap_events
    return out
