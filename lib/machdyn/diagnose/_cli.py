"""``python -m machdyn diagnose``: the command-line face of :func:`machdyn.diagnose.diagnose`."""
from __future__ import annotations

__all__ = ["add_diagnose_parser", "run_diagnose"]

_HELP = """\
Locate where a model and a recording differ (cycle angle, band), name the missing physics
from the hypothesis vocabulary, refit it on training cycles, score it on held-out cycles,
iterate, and write DIR/report.json (docs/diagnose.schema.json) and DIR/report.md with
figures. The recording's sidecar maps channels to model coordinates (dof), quantity and
unit and gives the speed or a tach; a channel with role "drive" on a model input
prescribes it.

Exit codes: 0 no_significant_mismatch or missing_physics (the recording is explained);
3 unexplained_mismatch (a mismatch located above the noise floor that no hypothesis
explains; its windows and bands are reported) or ambiguous; 2 bad input.
"""


def add_diagnose_parser(subparsers):
    """Add the ``diagnose`` sub-command to an argparse ``subparsers`` object."""
    from machdyn.cli import _DIAGNOSE_HELP

    from .hypotheses import EFFECTS
    p = subparsers.add_parser("diagnose", help=_DIAGNOSE_HELP, description=_HELP)
    p.add_argument("--model", required=True, metavar="MODEL.yaml",
                   help="model file (docs/model-format.md)")
    p.add_argument("--recording", required=True, metavar="REC.csv",
                   help="recording (CSV/npz/mat/wav + JSON sidecar, docs/recording-format.md)")
    p.add_argument("--channel", metavar="NAME", help="compared channel (default: the only "
                                                     "measured channel with a dof)")
    p.add_argument("--out", metavar="DIR", help="output folder for report.json, report.md, figures")
    p.add_argument("--effects", metavar="LIST",
                   help="comma-separated hypotheses to try (default all: " + ", ".join(EFFECTS) + ")")
    p.add_argument("--jobs", type=int, default=1, metavar="N", help="worker processes (default 1)")
    p.add_argument("--false-alarm-rate", type=float, default=0.01, metavar="ALPHA",
                   help="family-wise false-alarm rate and test level (default 0.01)")
    p.add_argument("--seed", type=int, default=0, help="seed of the sign flips (default 0)")
    p.add_argument("--band", type=float, metavar="HZ", help="top of the band of interest, Hz")
    p.add_argument("--validation", metavar="REC", help="records without a cycle: a second "
                   "recording held out for scoring (default: alternate blocks of --recording); "
                   "its drive channels, and the channels the model's 'recorded' laws read, "
                   "drive its prediction")
    p.add_argument("--hold", metavar="EFFECT.PARAM=VALUE", action="append", default=[],
                   help="fix a hypothesis parameter at a known SI value (repeatable), e.g. "
                        "coulomb_friction.mu=1e-4 for a constant-preload friction")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.set_defaults(func=run_diagnose)
    return p


#: ``python -m machdyn diagnose`` exit code per verdict
EXIT_CODES = {"no_significant_mismatch": 0, "missing_physics": 0, "unexplained_mismatch": 3,
              "ambiguous": 3}


def run_diagnose(args) -> int:
    """Run the sub-command; prints the verdict sentence; returns the exit code.

    Exit codes: 0 ``no_significant_mismatch`` or ``missing_physics`` (the recording is
    explained), 3 ``unexplained_mismatch`` or ``ambiguous`` (a located mismatch stays
    unexplained or undecided), 2 bad input.
    """
    from ._diagnose import diagnose
    from ._write import engineer_summary
    from ._timedomain import TimeDiagnosisResult, time_summary
    hold = {}
    for item in getattr(args, "hold", None) or []:
        key, sep, value = item.partition("=")
        if not sep:
            from machdyn.errors import MachdynInputError
            raise MachdynInputError(f"--hold '{item}' has no '='", field="--hold",
                                    fix="write EFFECT.PARAM=VALUE, e.g. coulomb_friction.mu=1e-4")
        hold[key.strip()] = value.strip()
    res = diagnose(args.model, args.recording, channel=args.channel, effects=args.effects,
                   jobs=args.jobs, false_alarm_rate=args.false_alarm_rate, seed=args.seed,
                   out_dir=args.out, progress=not args.no_progress, band_hz=args.band,
                   validation=getattr(args, "validation", None), hold=hold or None)
    print(f"verdict: {res.verdict}")
    print(time_summary(res) if isinstance(res, TimeDiagnosisResult) else engineer_summary(res))
    if args.out:
        print(f"report: {res.files.get('report.md')}")
    return EXIT_CODES[res.verdict]
