"""Accuracy of the FD kernel's step on paper 1's model, band by band (issue 10's step budget).

Paper 1's 3-dof cam mechanism (``params/models/dalpiaz1992_3dof.yaml``, Dalpiaz & Maggiore
1992) at 500 rpm, settled for 12 cycles at the automatic step (20 kHz output), then one
cycle of the output-member acceleration ``y3`` compared, from that state, between the FD
kernel at ``dt, dt/2, ..., dt/16`` (every step kept) and the reference path (solve_ivp
LSODA, rtol 1e-10, located switching events), through one common output path
(:func:`machdyn.integrators.convergence.step_convergence`). The table gives, per band, the
relative error against the reference and, in brackets, against the finest FD step.
``--without-friction`` and ``--without-squeeze-film`` repeat it on the model without the
guide's Coulomb friction / the cam-roller squeeze film (to see which element sets the order
and the gap between the two paths).

Run: ``PYTHONPATH=lib MACHDYN_ROOT=. .venv/bin/python benchmarks/step_convergence.py``
(about 3 min on a quiet core: the reference path is most of it). ``--smoke``: 20 ms and two
steps (tests/test_benchmarks_smoke.py). Not a test: nothing is asserted here.
"""
from __future__ import annotations

import argparse
import dataclasses
import types


def _without_squeeze_film(model):
    e = next(x for x in model.elements if x.id == "cam_roller")
    p = dict(e.params)
    p.pop("squeeze_film", None)
    return model.with_element(dataclasses.replace(e, params=types.MappingProxyType(p)))


def main(argv=None, out=print):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--smoke", action="store_true", help="tiny window, two steps (test mode)")
    ap.add_argument("--without-friction", action="store_true", help="drop guide_friction")
    ap.add_argument("--without-squeeze-film", action="store_true",
                    help="drop the cam-roller squeeze film")
    ap.add_argument("--cycles", type=float, default=1.0, help="compared cycles (default 1)")
    ap.add_argument("--reference-factor", type=int, default=4,
                    help="the reference samples (and steps at most) every dt/N (default 4)")
    args = ap.parse_args(argv)
    from machdyn.integrators.convergence import step_convergence
    from machdyn.models import load_model, simulate
    from machdyn.paths import resolve

    model = load_model(resolve("params/models/dalpiaz1992_3dof.yaml"))
    if args.without_friction:
        model = model.without_element("guide_friction")
    if args.without_squeeze_film:
        model = _without_squeeze_film(model)
    period = 60.0 / 500.0                       # one cam revolution at 500 rpm [s]
    settle = 0.02 if args.smoke else 12 * period
    run = simulate(model, settle, output_rate_hz=20000.0, state_times_s=[settle])
    state, dt = run.info["states"][0], run.info["dt_s"]
    window = 0.01 if args.smoke else args.cycles * period
    conv = step_convergence(model, state, window, dof="y3", quantity="acceleration", dt_s=dt,
                            dt_factors=(1, 2) if args.smoke else (1, 2, 4, 8, 16),
                            reference_factor=args.reference_factor)
    out(f"paper 1's model{' without friction' if args.without_friction else ''}"
        f"{' without squeeze film' if args.without_squeeze_film else ''}: y3 acceleration, "
        f"{window * 1e3:.0f} ms after {settle:.2f} s; automatic dt = {dt * 1e6:.3g} us; "
        f"error vs reference ({conv.reference['method']}, rtol {conv.reference['rtol']:g}, "
        f"max step {conv.reference['max_step_s'] * 1e6:.3g} us) (vs finest FD step); point "
        f"samples on the {1 / dt / 1e3:.0f} kHz grid of dt")
    out(conv.markdown())
    for against in ("reference", "finest"):
        orders = conv.observed_order(against)
        if orders.shape[0]:
            out(f"observed order between neighbouring steps (errors vs {against}), per band: "
                + "; ".join("/".join(f"{o:.2f}" for o in row) for row in orders))
    return conv


if __name__ == "__main__":
    main()
