"""The LNS on a scenario's whole day: I(25), FBO and the LNS on the seed grid's request sets.

The instance is exactly a study cell's offline problem (:func:`prebook_sumo.studies.offline.
scenario_instances`: the config's request set for ``--seed``, chosen by ``demand.seed``, its
pre-booked customers and the fleet's start positions by ``simulation.seed``), e.g. the seed
regime's day at 75 % pre-booked with the N90 fleet:

    python benchmarks/bench_lns_day.py --config configs/manhattan_seed.yaml --seed 42 \\
        --set demand.prebooking_share=0.75 --set fleet.size=420 --planners I,FBO,LNS \\
        --cache output/lns_day --csv benchmarks/results/lns_manhattan_seed_day.csv

Whole-day start plans take minutes, so each start plan (I(25), FBO) is pickled into
``--cache`` under the instance's name and reused: ``LNS`` starts from the better of the two
(more accepted, then lower objective; either is computed if missing) among those that leave
time for a search within ``--planning-limit``, and its planning time is reported as the
start plan's own runtime plus the search's. ``--lns-iterations`` with a
large ``--lns-time-limit`` makes a run reproducible: the round-cost comparison of two code
versions runs the same rounds on the same start plan and must accept the same requests.
CPU seconds (``time.process_time``) are printed beside the wall seconds.
"""

from __future__ import annotations

import argparse
import csv
import dataclasses
import hashlib
import pickle
import resource
import time
from pathlib import Path

from prebook_sumo.config import FboConfig, InsertionConfig, LnsConfig
from prebook_sumo.planning.interfaces import OfflineResult
from prebook_sumo.planning.offline.fbo import FboPlanner
from prebook_sumo.planning.offline.insertion import InsertionPlanner
from prebook_sumo.planning.offline.lns import LnsPlanner
from prebook_sumo.studies.offline import scenario_instances

COLUMNS = [
    *("planner", "config", "overrides", "seed", "n_requests", "n_vehicles", "served"),
    *("objective_eur", "planning_s", "start", "start_served", "start_objective_eur"),
    *("start_s", "search_s", "search_cpu_s", "rounds", "improvements", "lns_seed"),
    *(
        "budget_clock",
        "lns_overrides",
        "initial_inserted",
        "rounds_by_operator",
        "wins_by_operator",
        "weights_at_end",
        "epochs",
        "span_s",
    ),
]


MARGIN = 15.0
"""Seconds of ``--planning-limit`` kept for building the search's plans and the audit."""


class Replay:
    """A start planner that hands back a stored plan (so the search's cost is measured
    alone and two code versions search from the same plan)."""

    def __init__(self, result: OfflineResult, name: str) -> None:
        self.result, self.name = result, name

    def __repr__(self) -> str:
        return f"Replay({self.name})"

    def __call__(self, trips, vehicles, oracle, params) -> OfflineResult:
        return self.result


def _typed(annotation: object, value: str) -> object:
    """A ``--lns-set`` value as the field's type (the dataclass annotations are strings)."""
    name = str(annotation)
    if name == "bool":
        return value.lower() in ("1", "true", "yes")
    if name == "int":
        return int(value)
    if name == "float":
        return float(value)
    return value


def _children_cpu() -> float:
    """CPU seconds of the finished child processes (the LNS's group workers)."""
    ru = resource.getrusage(resource.RUSAGE_CHILDREN)
    return ru.ru_utime + ru.ru_stime


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--config", type=Path, required=True)
    ap.add_argument("--set", dest="overrides", action="append", default=[], metavar="KEY=VALUE")
    ap.add_argument("--seed", type=int, default=42, help="request-set seed (demand.seed, simulation.seed)")
    ap.add_argument("--planners", default="I,FBO,LNS", help="comma list of I, FBO, LNS")
    ap.add_argument("--lns-start", choices=("best", "I", "FBO"), default="best")
    ap.add_argument("--lns-time-limit", type=float, default=300.0)
    ap.add_argument(
        "--planning-limit",
        type=float,
        help="LNS: total planning budget [s]; the search gets it less the start plan's runtime "
        f"and {MARGIN:g} s for the search's set-up and the final audit (overrides --lns-time-limit)",
    )
    ap.add_argument(
        "--budget-clock",
        choices=("wall", "cpu"),
        default="wall",
        help="what --lns-time-limit / --planning-limit count for the search: wall seconds, or "
        "the process's CPU seconds (on a shared machine: the rounds an idle core does in that "
        "wall time; the start plan's runtime is its recorded wall time either way)",
    )
    ap.add_argument("--lns-iterations", type=int, default=1_000_000)
    ap.add_argument("--lns-seed", type=int, default=0)
    ap.add_argument(
        "--lns-set",
        action="append",
        default=[],
        metavar="KEY=VALUE",
        help="an operator.lns key for the search (e.g. operator_weights=adaptive), repeatable",
    )
    ap.add_argument("--cache", type=Path, default=Path("output/lns_day"), help="start-plan pickles")
    ap.add_argument("--csv", type=Path, help="append one row per planner")
    args = ap.parse_args(argv)
    if not args.config.is_file():
        ap.exit(2, f"error: --config {args.config} does not exist\n")
    t0 = time.perf_counter()
    trips, vehicles, oracle, params = scenario_instances(args.config, args.overrides)(args.seed)
    print(f"{len(trips)} pre-bookings, {len(vehicles)} vehicles: {time.perf_counter() - t0:.1f} s to set up")
    key = hashlib.sha1(repr((str(args.config), sorted(args.overrides), args.seed)).encode()).hexdigest()[:10]
    args.cache.mkdir(parents=True, exist_ok=True)

    def start_plan(name: str) -> OfflineResult:
        path = args.cache / f"{args.config.stem}-{args.seed}-{key}-{name}.pkl"
        if path.is_file():
            return pickle.loads(path.read_bytes())
        planner = InsertionPlanner(InsertionConfig()) if name == "I" else FboPlanner(FboConfig())
        result = planner(trips, vehicles, oracle, params)
        path.write_bytes(pickle.dumps(result))
        return result

    def write(row: dict) -> None:
        row |= {"config": str(args.config), "overrides": " ".join(args.overrides), "seed": args.seed}
        row |= {"n_requests": len(trips), "n_vehicles": len(vehicles)}
        print(row, flush=True)
        if args.csv:
            new = not args.csv.exists()
            with args.csv.open("a", newline="") as f:
                writer = csv.DictWriter(f, fieldnames=COLUMNS, restval="")
                if new:
                    writer.writeheader()
                writer.writerow(row)

    for name in (n.strip() for n in args.planners.split(",")):
        if name in ("I", "FBO"):
            r = start_plan(name)
            write(
                {
                    "planner": "I(25)" if name == "I" else "FBO(20,2)",
                    "served": len(r.accepted),
                    "objective_eur": round(r.objective, 3),
                    "planning_s": round(r.runtime, 1),
                }
            )
        elif name == "LNS":
            names = ("I", "FBO") if args.lns_start == "best" else (args.lns_start,)
            starts = {n: start_plan(n) for n in names}
            fit = [
                n
                for n in names
                if args.planning_limit is None or starts[n].runtime + MARGIN < args.planning_limit
            ]
            first = min(fit or names, key=lambda n: (-len(starts[n].accepted), starts[n].objective))
            limit = args.lns_time_limit
            if args.planning_limit is not None:
                limit = max(0.0, args.planning_limit - starts[first].runtime - MARGIN)
            extra = dict(kv.split("=", 1) for kv in args.lns_set)
            types = {f.name: f.type for f in dataclasses.fields(LnsConfig)}
            config = LnsConfig(
                time_limit=limit,
                max_iterations=args.lns_iterations,
                seed=args.lns_seed,
                **{k: _typed(types[k], v) for k, v in extra.items()},
            )
            clock = time.process_time if args.budget_clock == "cpu" else time.perf_counter
            planner = LnsPlanner(config, Replay(starts[first], first), budget_clock=clock)
            c0 = time.process_time() + _children_cpu()
            result = planner(trips, vehicles, oracle, params)
            cpu = time.process_time() + _children_cpu() - c0  # with operator.lns.workers' processes
            st = planner.last_stats
            write(
                {
                    "planner": f"LNS from {first}",
                    "served": len(result.accepted),
                    "objective_eur": round(result.objective, 3),
                    "planning_s": round(starts[first].runtime + result.runtime, 1),
                    "start": first,
                    "start_served": st.start_served,
                    "start_objective_eur": round(st.start_objective, 3),
                    "start_s": round(starts[first].runtime, 1),
                    "search_s": round(st.search_seconds, 1),
                    "search_cpu_s": round(cpu, 1),
                    "rounds": st.iterations,
                    "epochs": st.epochs,
                    # the search's critical path on the budget clock: with --budget-clock cpu,
                    # its time on idle cores (start_s + span_s: the planning there)
                    "span_s": round(st.span, 1),
                    "improvements": st.improvements,
                    "lns_seed": args.lns_seed,
                    "budget_clock": args.budget_clock,
                    "lns_overrides": " ".join(args.lns_set),
                    "initial_inserted": st.initial_inserted,
                    "rounds_by_operator": " ".join(f"{k}={v}" for k, v in sorted(st.tries.items())),
                    "wins_by_operator": " ".join(f"{k}={v}" for k, v in sorted(st.wins.items())),
                    "weights_at_end": " ".join(f"{k}={v:.3f}" for k, v in sorted(st.weights.items())),
                }
            )
        else:
            ap.exit(2, f"error: unknown planner {name!r}; choose from I, FBO, LNS\n")


if __name__ == "__main__":
    main()
