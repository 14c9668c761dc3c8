"""The ``prebook-sumo`` command line.

User errors (bad config, network, demand file or flag) end with one clear message on
stderr and exit code 2, never a traceback; an interrupted run leaves its partial
outputs and exits 130.
"""

from __future__ import annotations

import argparse
import logging
import os
import signal
import sys
import threading
from collections.abc import Sequence
from pathlib import Path
from typing import NoReturn

from prebook_sumo import __version__
from prebook_sumo.cli import baseline, data, resume, scenario, studies
from prebook_sumo.cli.common import audit_folder, interrupted_message, report_run
from prebook_sumo.config import describe_keys, load_config
from prebook_sumo.errors import PrebookSumoError, RunStopped

log = logging.getLogger("prebook_sumo")


class _Parser(argparse.ArgumentParser):
    def error(self, message: str) -> NoReturn:  # argparse's own exit code 2, with our wording
        self.print_usage(sys.stderr)
        self.exit(2, f"error: {message}\n")


def build_parser() -> argparse.ArgumentParser:
    p = _Parser(
        prog="prebook-sumo", description="Ride-pooling with on-demand and pre-booking customers in SUMO"
    )
    p.add_argument("--version", action="version", version=f"prebook-sumo {__version__}")
    p.add_argument("-v", "--verbose", action="count", default=0, help="more log output (-vv: debug)")
    sub = p.add_subparsers(dest="command", required=True, parser_class=_Parser)

    run = sub.add_parser("run", help="run one co-simulation (default: the embedded demo scenario)")
    run.add_argument("config", nargs="?", type=Path, help="scenario YAML (default: configs/demo.yaml)")
    run.add_argument("--output", type=Path, help="output folder (default: output.dir of the config)")
    run.add_argument(
        "--set",
        dest="overrides",
        action="append",
        default=[],
        metavar="KEY=VALUE",
        help="override a config key by its dotted path, e.g. --set fleet.size=30 (repeatable)",
    )
    run.add_argument(
        "--overwrite", action="store_true", help="clear a non-empty output folder of an earlier run first"
    )
    run.add_argument("--quiet", action="store_true", help="no progress bar")
    run.add_argument(
        "--checkpoint-every",
        type=resume.checkpoint_every,
        metavar="S",
        help="save a checkpoint every S simulated seconds, for `prebook-sumo resume` "
        "(output.checkpoint_every)",
    )
    run.add_argument("--gui", action="store_true", help="run in sumo-gui over traci (needs a display)")
    run.add_argument("--no-audit", action="store_true", help="skip the audit of the outputs")
    run.add_argument("--strict", action="store_true", help="a broken promise fails the audit too")
    run.add_argument("--no-report", action="store_true", help="do not write report.html (plots and maps)")
    run.add_argument(
        "--format",
        choices=("csv", "parquet"),
        help="parquet: also write requests.parquet and vehicle_stops.parquet (output.table_format)",
    )
    run.set_defaults(func=_cmd_run)

    audit = sub.add_parser("audit", help="check a run folder: constraints, promises, fleet km")
    audit.add_argument("run_dir", type=Path)
    audit.add_argument("--strict", action="store_true", help="a broken promise fails the audit too")
    audit.set_defaults(func=_cmd_audit)

    keys = sub.add_parser("config-keys", help="list every config key with its default and meaning")
    keys.set_defaults(func=_cmd_keys)

    for group in (data, baseline, studies, scenario, resume):
        group.register(sub)
    return p


def _cmd_run(args: argparse.Namespace) -> int:
    from prebook_sumo.simulation.loop import run  # heavy (pandas, SUMO, solvers): not at CLI start-up

    formats = [f"output.table_format={args.format}"] if args.format else []
    if args.checkpoint_every is not None:
        formats.append(f"output.checkpoint_every={args.checkpoint_every!r}")
    cfg = load_config(args.config, [*args.overrides, *formats])
    out = args.output or cfg.output.dir
    try:
        result = run(
            cfg,
            out,
            progress=not args.quiet and cfg.output.progress,
            gui=args.gui,
            overwrite=args.overwrite,
        )
    except KeyboardInterrupt:
        print(interrupted_message(out), file=sys.stderr)
        return 130
    code = report_run(result.output_dir, result.kpis, label="", audit=not args.no_audit, strict=args.strict)
    if not args.no_report:
        from prebook_sumo.results.report import write_run_report  # matplotlib: not at CLI start-up

        print(f"report: {write_run_report(result.output_dir).path}")
    return code


def _cmd_audit(args: argparse.Namespace) -> int:
    report = audit_folder(args.run_dir)
    print(report.summary(strict=args.strict))
    return 0 if (report.strict_ok if args.strict else report.ok) else 1


def _cmd_keys(args: argparse.Namespace) -> int:
    for key, default, doc in describe_keys():
        print(f"{key:45s} {default:28s} {doc}")
    return 0


def _stop_on_sigterm(signum: int, frame: object) -> None:
    """``kill``/``timeout`` stop a run like Ctrl-C, so it still writes partial outputs."""
    raise KeyboardInterrupt


def main(argv: Sequence[str] | None = None) -> int:
    if threading.current_thread() is threading.main_thread():
        signal.signal(signal.SIGTERM, _stop_on_sigterm)
    parser = build_parser()
    args = parser.parse_args(argv)
    level = [logging.WARNING, logging.INFO, logging.DEBUG][min(args.verbose, 2)]
    logging.basicConfig(level=level, format="%(levelname)s %(name)s: %(message)s")
    try:
        return int(args.func(args))
    except KeyboardInterrupt:  # before a run claimed its folder (e.g. while loading the net)
        print("interrupted before any output was written", file=sys.stderr)
        return 130
    except PrebookSumoError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return exc.exit_code if isinstance(exc, RunStopped) else 2
    except BrokenPipeError:  # output piped into `head` and the like: not an error
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 0


if __name__ == "__main__":
    sys.exit(main())
