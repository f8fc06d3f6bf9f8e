"""Command line: ``python -m machdyn <command> --help``.

Commands
--------
reproduce   run the notebooks (papermill) and rebuild figures/report.json + REPORT.md
report      validate figures/report.json against its schema and re-render REPORT.md
check       validate a params table, model file, run file or recording, and say what it holds
diagnose    locate where a model and a recording differ, name the missing physics, refit
sweep       run or resume a parameter sweep (local processes or a Dask cluster)
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

from .errors import MachdynInputError

__all__ = ["main", "build_parser"]


def _cmd_reproduce(args) -> int:
    from .runner import discover, reproduce

    if args.list:
        for stem in discover(only=args.only):
            print(stem)
        return 0
    code, outcomes = reproduce(only=args.only, fast=args.fast, jobs=args.jobs,
                               progress=not args.no_progress, allow_dirty=args.allow_dirty)
    for o in outcomes:
        status = "ok    " if o.ok else "FAILED"
        print(f"{status} {o.stem:45s} {o.seconds:7.1f} s  {len(o.rows)} rows")
        if not o.ok:
            print("       " + (o.error or "").replace("\n", "\n       "), file=sys.stderr)
    print("report: figures/report.json, figures/REPORT.md")
    return code


def _cmd_report(args) -> int:
    from . import report
    from .paths import resolve

    path = resolve(args.path)
    rep = report.load_report(path)
    if rep is None:
        raise MachdynInputError("no report yet", file=path, fix="run `make reproduce` first")
    if not args.validate_only:
        report.write_report(rep["rows"], path.parent)
    counts = {v: sum(r["verdict"] == v for r in rep["rows"]) for v in report.VERDICTS}
    print(f"{path}: valid; {len(rep['rows'])} rows: " +
          ", ".join(f"{v} {n}" for v, n in counts.items()))
    return 0


def _cmd_snapshot(args) -> int:
    from . import snapshot

    if args.update:
        diffs = snapshot.update_snapshot(args.build)
        print(f"wrote {snapshot.SNAPSHOT_FILE}; changes against the previous snapshot:")
        print(snapshot.format_diff(diffs))
        return 0
    diffs = snapshot.compare(snapshot.collect_fast_rows(args.build), snapshot.load_snapshot(),
                             snapshot.load_tolerances())
    print(f"fast-mode rows vs {snapshot.SNAPSHOT_FILE}: {len(diffs)} difference(s)")
    print(snapshot.format_diff(diffs))
    return 1 if diffs else 0


def _cmd_check(args) -> int:
    path = Path(args.path)
    suffix = path.suffix.lower()
    if suffix in {".csv", ".npz", ".mat", ".wav"}:
        from .io import load_recording

        rec = load_recording(path)
        print(f"{path}: recording, {len(rec.time_s)} samples at {rec.fs_hz:g} Hz, "
              f"synthetic={rec.synthetic}")
        for ch in rec.channels.values():
            print(f"  {ch.name}: {ch.quantity} [{ch.unit}] dof={ch.dof} role={ch.role}")
        return 0
    from .params import load_yaml

    data = load_yaml(path)
    if isinstance(data, dict) and ("function" in data or path.parent.name == "sweeps"):
        from .sweep import load_sweep_file

        spec = load_sweep_file(path)
        print(f"{path}: sweep '{spec.sweep_id}', {len(spec)} points over "
              f"{', '.join(spec.parameters)} -> {spec.function}; output {spec.output}")
        return 0
    if isinstance(data, dict) and "parameters" in data and "notebook" in data:
        from .runner import _load_run_file

        _load_run_file(path)
        print(f"{path}: run file for {data['notebook']}: {sorted(data['parameters'])}")
    elif isinstance(data, dict) and "values" in data and not ("model" in data and "dofs" in data):
        # a model file may also have `values:` (its paper tables): model + dofs decide
        from .params import load_table

        table = load_table(path)
        print(f"{path}: params table, {len(table)} values (SI)")
        for key in table:
            print(f"  {key} = {table[key]!r}")
    else:
        from .models import load_model

        model = load_model(path)
        print(f"{path}: model '{getattr(model, 'name', '?')}'")
        print(model.summary() if hasattr(model, "summary") else model)
    return 0


def _cmd_sweep(args) -> int:
    from .sweep import run_sweep

    out = run_sweep(args.runfile, scheduler=args.scheduler, jobs=args.jobs,
                    restart=args.restart, progress=not args.no_progress)
    print(f"{out.path}: {len(out.table)} points; computed {out.computed}, "
          f"skipped {out.skipped} (finished earlier), failed {out.failed}")
    for _, row in out.table[out.table["status"] == "error"].iterrows():
        print(f"  point {row['point']}: {row['error']}", file=sys.stderr)
    return 1 if out.failed else 0


_DIAGNOSE_HELP = "diagnose model-recording discrepancies"


def build_parser(*, with_diagnose: bool = False) -> argparse.ArgumentParser:
    """The argparse tree of ``python -m machdyn``.

    Parameters
    ----------
    with_diagnose : bool
        Build the ``diagnose`` sub-command's full options (imports :mod:`machdyn.diagnose`,
        numba and scipy: ~2 s). Default: a stub that only lists the command, so
        ``python -m machdyn --help`` and the other commands start without that import;
        :func:`main` builds the full tree when the command is ``diagnose``.
    """
    p = argparse.ArgumentParser(
        prog="python -m machdyn",
        description="machdyn — reproducible workbook for machine dynamics and condition "
                    "monitoring. Regenerates the figures and tables of three papers and "
                    "checks them against the papers' numbers.",
        epilog="Start with `make reproduce` (all figures + report) or `make test`.")
    p.add_argument("--version", action="version", version=_version())
    sub = p.add_subparsers(dest="command", metavar="<command>")
    if with_diagnose:
        from .diagnose._cli import add_diagnose_parser

        add_diagnose_parser(sub)
    else:
        sub.add_parser("diagnose", help=_DIAGNOSE_HELP, add_help=False)

    r = sub.add_parser(
        "reproduce", help="run notebooks and rebuild figures/report.json + REPORT.md",
        description="Execute notebooks with papermill using params/runs/<notebook>.yaml. "
                    "Executed copies go to build/notebooks/ (sources are never overwritten); "
                    "figures land in figures/<notebook>/; report rows of notebooks not run "
                    "are kept. A failing notebook is reported (notebook, cell, error) with "
                    "verdict 'failed', the others still run, and the exit code is 1. "
                    "A tree with uncommitted changes is refused (see --allow-dirty).",
        epilog="examples:\n  python -m machdyn reproduce --jobs 2\n"
               "  python -m machdyn reproduce --only 'dalpiaz1992_fig0*' --fast",
        formatter_class=argparse.RawDescriptionHelpFormatter)
    r.add_argument("--only", metavar="GLOB", help="run only notebooks whose stem matches GLOB")
    r.add_argument("--fast", action="store_true",
                   help="inject fast=True: CI-sized runs (fewer averages, seeds, cycles)")
    r.add_argument("--jobs", type=int, default=1, metavar="N",
                   help="notebooks run in N parallel processes (default 1)")
    r.add_argument("--list", action="store_true", help="list the notebooks and exit")
    r.add_argument("--no-progress", action="store_true", help="no progress bar")
    r.add_argument("--allow-dirty", action="store_true",
                   help="run from a tree with uncommitted changes (refused by default); the "
                        "report is then marked UNCOMMITTED CHANGES")
    r.set_defaults(func=_cmd_reproduce)

    rp = sub.add_parser("report", help="validate and re-render the reproduction report",
                        description="Validate figures/report.json against "
                                    "docs/report.schema.json and re-render figures/REPORT.md.")
    rp.add_argument("path", nargs="?", default="figures/report.json",
                    help="report file (default figures/report.json)")
    rp.add_argument("--validate-only", action="store_true", help="do not re-render REPORT.md")
    rp.set_defaults(func=_cmd_report)

    sn = sub.add_parser(
        "snapshot", help="compare (or --update) the fast-mode report rows with the snapshot",
        description="Compare the report rows that the fast notebook runs of `make test` wrote "
                    "(build/nbval/<notebook>/rows.json) with tests/snapshots/fast_rows.json, "
                    "within the tolerances of tests/snapshots/tolerances.yaml. Exit 1 on any "
                    "difference. --update writes the current rows as the snapshot and prints "
                    "the diff (the only way the snapshot changes).",
        epilog="example:\n  make test && python -m machdyn snapshot --update",
        formatter_class=argparse.RawDescriptionHelpFormatter)
    sn.add_argument("--update", action="store_true", help="write the current rows as snapshot")
    sn.add_argument("--build", metavar="DIR", default=None,
                    help="where the fast runs wrote their rows (default build/nbval)")
    sn.set_defaults(func=_cmd_snapshot)

    c = sub.add_parser("check", help="validate a params/model/run file or a recording",
                       description="Load a file the way machdyn does and print what it holds; "
                                   "bad input gives one clear error naming file, field and fix.")
    c.add_argument("path", help="a YAML file in params/ or a recording (.csv/.npz/.mat/.wav)")
    c.set_defaults(func=_cmd_check)

    s = sub.add_parser(
        "sweep", help="run or resume a parameter sweep (local processes or a Dask cluster)",
        description="Run the function of a sweep run file (params/sweeps/*.yaml) on every "
                    "point of its grid and write the results table (CSV, atomically) with "
                    "each point's parameters, results, seed, wall time and status. A re-run "
                    "skips the finished points and retries failed ones; a run file whose "
                    "grid, constants, seed or function signature changed is refused unless "
                    "--restart. Format: docs/sweeps.md.",
        epilog="examples:\n  python -m machdyn sweep params/sweeps/demo.yaml --jobs 2\n"
               "  python -m machdyn sweep params/sweeps/demo.yaml --scheduler tcp://host:8786",
        formatter_class=argparse.RawDescriptionHelpFormatter)
    s.add_argument("runfile", metavar="RUNFILE", help="sweep run file (YAML)")
    s.add_argument("--scheduler", metavar="ADDRESS",
                   help="Dask distributed scheduler address (tcp://host:port); default: "
                        "local processes")
    s.add_argument("--jobs", type=int, default=None, metavar="N",
                   help="local worker processes (default: all cores; 1 = in this process)")
    s.add_argument("--restart", action="store_true",
                   help="discard earlier results of this sweep's output and start again")
    s.add_argument("--no-progress", action="store_true", help="no progress bar")
    s.set_defaults(func=_cmd_sweep)
    return p


def _version() -> str:
    from . import __version__

    return f"machdyn {__version__}"


def main(argv: list[str] | None = None) -> int:
    """Entry point; returns the exit code (2 for bad input, with the error on stderr)."""
    tokens = sys.argv[1:] if argv is None else list(argv)
    command = next((t for t in tokens if not t.startswith("-")), None)
    parser = build_parser(with_diagnose=command == "diagnose")
    args = parser.parse_args(argv)
    if not getattr(args, "func", None):
        parser.print_help()
        return 0
    try:
        return int(args.func(args) or 0)
    except MachdynInputError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
