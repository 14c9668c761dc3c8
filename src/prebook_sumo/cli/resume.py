"""``prebook-sumo resume RUN_DIR``: continue a stopped run from its last checkpoint.

Registered by :func:`prebook_sumo.cli.main.build_parser` (``register(subparsers)``); see
:mod:`prebook_sumo.simulation.resume` and ``docs/checkpoints.md``.
"""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path
from typing import Any

from prebook_sumo.cli.common import interrupted_message, report_run
from prebook_sumo.errors import CheckpointError


def checkpoint_every(text: str) -> float:
    """``--checkpoint-every S``: a finite number of simulated seconds >= 0."""
    try:
        value = float(text)
    except ValueError:
        value = math.nan
    if not math.isfinite(value) or value < 0:
        raise argparse.ArgumentTypeError(
            f"{text!r} is not a number of simulated seconds >= 0 (e.g. 3600; 0 = no checkpoints)"
        )
    return value


def register(sub: Any) -> None:
    p = sub.add_parser(
        "resume",
        help="continue a stopped run (started with --checkpoint-every) from its last checkpoint",
        description="Continue the run in RUN_DIR, stopped by Ctrl-C, SIGTERM, an error or SIGKILL, "
        "from the checkpoint its --checkpoint-every saved last: the logs are cut back to it, SUMO "
        "restarts from its saved state with the run's config, and the run goes on to its end.",
    )
    p.add_argument("run_dir", type=Path, help="the stopped run's output folder")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.add_argument("--no-audit", action="store_true", help="skip the audit of the outputs")
    p.add_argument("--strict", action="store_true", help="a broken promise fails the audit too")
    p.add_argument("--no-report", action="store_true", help="do not write report.html (plots and maps)")
    p.set_defaults(func=_cmd_resume)


def _cmd_resume(args: argparse.Namespace) -> int:
    # heavy (pandas, SUMO, solvers): not at CLI start-up
    from prebook_sumo.simulation.resume import resume

    if not args.run_dir.is_dir():
        raise CheckpointError(f"{args.run_dir} is not a folder; give the output folder of a stopped run")
    try:
        result = resume(args.run_dir, progress=False if args.quiet else None)
    except KeyboardInterrupt:
        print(interrupted_message(args.run_dir), file=sys.stderr)
        return 130
    code = report_run(result.output_dir, result.kpis, label="", audit=not args.no_audit, strict=args.strict)
    if not args.no_report:
        from prebook_sumo.results.report import write_run_report  # matplotlib: not at CLI start-up

        print(f"report: {write_run_report(result.output_dir).path}")
    return code
