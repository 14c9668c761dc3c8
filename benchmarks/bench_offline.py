"""Benchmark of the offline pre-booking planners on a Manhattan-size request set.

The seed study plans ~5,000 pre-bookings over a day for 200 vehicles. No Manhattan SUMO
net ships with the project: by default this runs on the bundled demo net (2 km x 2.4 km
grid) with the same request density per vehicle and hour; pass ``--net
sumo_net/manhattan/manhattan.net.xml`` after ``prebook-sumo build-net`` (README) for the
real island. ``--fraction`` keeps the fleet and
the request rate but shortens the day (e.g. 0.1: 2.4 h, ~500 requests): both planners'
work grows linearly with the number of requests at a fixed rate (Insertion: one request
at a time; FBO: one window per batch of equal size), so the full-day time is
extrapolated as runtime / fraction (printed as such, not measured).

    python benchmarks/bench_offline.py --fraction 0.1
    python benchmarks/bench_offline.py --fraction 1.0   # the full day (slow)
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

from prebook_sumo.config import FboConfig, InsertionConfig
from prebook_sumo.model import ServiceParams
from prebook_sumo.network.oracle import SumoNetwork
from prebook_sumo.planning.offline.fbo import FboPlanner
from prebook_sumo.planning.offline.insertion import InsertionPlanner
from prebook_sumo.studies.offline import make_instance

DAY = 24 * 3600.0


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--net", type=Path, default=Path("sumo_net/demo/demo.net.xml"))
    ap.add_argument("--requests-per-day", type=int, default=5000)
    ap.add_argument("--vehicles", type=int, default=200)
    ap.add_argument("--fraction", type=float, default=0.1, help="share of the day simulated (0, 1]")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--time-limit", type=float, default=30.0, help="FBO CP-SAT limit per window [s]")
    ap.add_argument("--planners", default="I,FBO", help="comma list of I, FBO")
    args = ap.parse_args(argv)
    if not 0 < args.fraction <= 1:
        ap.error("--fraction must be in (0, 1]")
    params = ServiceParams()
    t0 = time.perf_counter()
    net = SumoNetwork(args.net)
    trips, vehicles = make_instance(
        net,
        args.seed,
        n_requests=round(args.requests_per_day * args.fraction),
        n_vehicles=args.vehicles,
        horizon=DAY * args.fraction,
        params=params,
    )
    print(
        f"net {args.net} ({len(net.edge_ids)} edges) and {len(trips)} requests, "
        f"{len(vehicles)} vehicles, horizon {DAY * args.fraction / 3600:.1f} h: "
        f"{time.perf_counter() - t0:.1f} s to set up"
    )
    planners = {
        "I": InsertionPlanner(InsertionConfig()),
        "FBO": FboPlanner(FboConfig(time_limit=args.time_limit)),
    }
    for name in args.planners.split(","):
        planner = planners[name.strip()]
        result = planner(trips, vehicles, net, params)
        extra = ""
        if isinstance(planner, FboPlanner):
            stats = planner.last_stats
            solve = sum(s.solve_seconds for s in stats)
            statuses = sorted({s.status for s in stats})
            extra = (
                f"; {len(stats)} windows, max {max(s.n_bundles for s in stats)} bundles / "
                f"{max(s.n_edges for s in stats)} edges per window, solver {solve:.1f} s, "
                f"statuses {statuses}"
            )
        print(
            f"{planner!r}: served {len(result.accepted)}/{len(trips)}, objective {result.objective:.1f} €, "
            f"runtime {result.runtime:.1f} s (full day extrapolated: {result.runtime / args.fraction:.0f} s)"
            f"{extra}",
            flush=True,
        )


if __name__ == "__main__":
    main()
