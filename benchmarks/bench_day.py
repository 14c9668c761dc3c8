"""Where a co-simulation run's wall time goes: SUMO, bundle building, ILP, offline
planning, repositioning, I/O and the rest; batch times, columns per batch, peak memory.

    python benchmarks/bench_day.py [CONFIG] [--hours H | --stop-after H] [--set key=value ...]
                                   [--output DIR] [--record FILE.npz]

CONFIG defaults to ``configs/manhattan_base.yaml`` (the whole base day; build its net and
demand first, see that file). ``--hours H`` simulates only the first ``H`` hours from
``simulation.start`` (requests outside that window are not loaded, so the plans are
short); ``--stop-after H`` stops the run after ``H`` hours of the configured period instead
(the plans then hold its whole pre-booked day, as a day's run has them). ``--record
FILE.npz`` dumps reduced copies of the online batches (their busiest vehicles, new
requests and travel times) for replay tests, see ``prebook_sumo.planning.recording``.
The split comes from counters in the operator (:class:`OperatorTimings`), the run
outputs (``io_seconds``) and the loop (``sumo_seconds``); timing lives here, never in tests.
"""

from __future__ import annotations

import argparse
import resource
import statistics
import sys
import tempfile
import time
from pathlib import Path

from prebook_sumo.config import Config, load_config
from prebook_sumo.errors import PrebookSumoError
from prebook_sumo.planning.recording import BatchRecorder
from prebook_sumo.results.run_dir import RunState, claim, config_inputs, write_marker
from prebook_sumo.simulation.loop import CoSimulation
from prebook_sumo.simulation.record import RunResult

ROOT = Path(__file__).resolve().parents[1]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("config", nargs="?", type=Path, default=ROOT / "configs" / "manhattan_base.yaml")
    ap.add_argument("--hours", type=float, default=None, help="hours from simulation.start")
    ap.add_argument("--set", dest="overrides", action="append", default=[], metavar="KEY=VALUE")
    ap.add_argument("--stop-after", type=float, default=None, help="stop after H hours (whole-period plans)")
    ap.add_argument(
        "--output",
        type=Path,
        default=None,
        help="a new run folder, marked as `run` marks it (default: a temporary one)",
    )
    ap.add_argument("--overwrite", action="store_true", help="clear an earlier run in --output first")
    ap.add_argument("--record", type=Path, default=None, help="dump every batch's inputs to this file")
    ap.add_argument("--record-vehicles", type=int, default=2, help="vehicles kept per recorded batch")
    ap.add_argument(
        "--record-all",
        action="store_true",
        help="record whole batches (every vehicle and new request, every batch) for bench_build.py",
    )
    args = ap.parse_args()
    overrides = ["output.progress=false", *args.overrides]
    cfg = load_config(args.config, overrides)
    if args.hours is not None:
        end = cfg.simulation.start + 3600 * args.hours
        cfg = load_config(args.config, [f"simulation.end={end}", *overrides])
    tmp = tempfile.TemporaryDirectory()
    # a named --output becomes a run folder as `prebook-sumo run` makes it (a fresh folder,
    # marked by run.json), so that `prebook-sumo audit` and `report` take it
    command = " ".join(["bench_day.py", *sys.argv[1:]])
    out = (
        Path(tmp.name)
        if args.output is None
        else claim(args.output, config_inputs(cfg), overwrite=args.overwrite, command=command)
    )
    t0 = time.perf_counter()
    try:
        result, sim, setup = _run(cfg, out, args)
    except BaseException as exc:
        if args.output is not None:
            write_marker(out, RunState.STOPPED, reason=f"{type(exc).__name__}: {exc}")
        raise
    if args.output is not None:
        write_marker(out, RunState.COMPLETE)
    total = time.perf_counter() - t0
    report(cfg, sim, result.kpis, setup, total)


def _run(cfg: Config, out: Path, args: argparse.Namespace) -> tuple[RunResult, CoSimulation, float]:
    t0 = time.perf_counter()
    with CoSimulation(cfg, out, progress=False) as sim:
        # the SUMO speed calibration belongs to the setup: probed once (~1 min on Manhattan)
        # and cached; the run's start then reads the cache again (its key hashes the net)
        sim.scenario.speed_calibration()
        setup = time.perf_counter() - t0
        recorder = None
        if args.record is not None:
            if args.record_all:
                big = 10**9
                recorder = BatchRecorder(sim.network, sim.params, big, big, big, big)
            else:
                recorder = BatchRecorder(sim.network, sim.params, args.record_vehicles)
            sim.operator.record = recorder
        sim.run(None if args.stop_after is None else cfg.simulation.start + 3600 * args.stop_after)
        result = sim.finish()
    if recorder is not None:
        recorder.save(args.record)
        print(f"recorded {len(recorder.batches)} batches to {args.record}")
    return result, sim, setup


def report(cfg: object, sim: CoSimulation, kpis: dict, setup: float, total: float) -> None:
    tm = sim.operator.timings
    # the loop's steps and pushes, plus the live-time updater's reads of SUMO's edges
    sumo = sim.count.sumo_seconds + (sim.times.sumo_seconds if sim.times else 0.0)
    batch_other = sum(tm.batch_seconds) - tm.build_seconds - tm.solve_seconds
    parts = {
        "SUMO (steps, reads, pushes)": sumo,
        "bundle building (V2RB)": tm.build_seconds,
        "ILP": tm.solve_seconds,
        "online batch, other (horizon split, widening, checks)": batch_other,
        "offline planning": tm.offline_seconds,
        "repositioning": tm.reposition_seconds,
        "I/O (stop log, tables, KPIs)": sim.files.io_seconds if sim.files else 0.0,
        "setup (net, demand, calibration)": setup,
    }
    parts["rest (loop bookkeeping)"] = total - sum(parts.values())
    print(f"{'part':55s} {'s':>9s} {'share':>6s}")
    for name, s in parts.items():
        print(f"{name:55s} {s:9.1f} {100 * s / total:5.1f}%")
    print(f"{'total wall':55s} {total:9.1f}")
    bt = sorted(tm.batch_seconds)
    if bt:
        p95 = bt[min(len(bt) - 1, round(0.95 * (len(bt) - 1)))]
        print(
            f"batches: {len(bt)}, time median {statistics.median(bt):.3f} s, p95 {p95:.3f} s, "
            f"max {bt[-1]:.3f} s; at the time limit: {tm.suboptimal}"
        )
        cols = tm.columns
        print(f"columns per batch: median {statistics.median(cols):.0f}, max {max(cols)}")
    print(f"wall / SUMO: {total / sumo:.2f}" if sumo > 0 else "wall / SUMO: n/a")
    usage = resource.getrusage(resource.RUSAGE_SELF)
    print(f"peak RSS: {usage.ru_maxrss / 1024**2:.2f} GiB")  # ru_maxrss is in kB on Linux
    # on a shared machine wall times swell with the load; the process's CPU time does not
    print(f"CPU time (user + system, all threads): {usage.ru_utime + usage.ru_stime:.1f} s")
    print(f"served {kpis.get('served')}, rejected {kpis.get('rejected')}")
    sys.stdout.flush()


if __name__ == "__main__":
    try:
        main()
    except PrebookSumoError as exc:  # bad config, net or demand: one line, exit code 2
        print(f"error: {exc}", file=sys.stderr)
        sys.exit(2)
