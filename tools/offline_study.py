"""Offline pre-booking study: FBO (N_batch^max,s x N_batch^c) vs Insertion (N_insert^max,v).

Writes offline_study.csv, offline_study_summary.csv and offline_study.png into --out
(columns: see prebook_sumo.studies.offline). Example (the seed study's grid, demo net,
synthetic pre-bookings):

    python tools/offline_study.py --out output/offline_study --requests 300 --vehicles 10

With --config the request sets are a scenario's pre-booked customers (seed -> simulation.seed
and demand.seed), e.g. the seed's Manhattan day (daily factor 2.53) at 50 % pre-booked:

    python tools/offline_study.py --config configs/manhattan_seed.yaml --seeds "42 43 44" \
        --set demand.prebooking_share=0.5 --set fleet.size=415 --out results/offline_study/daily

A stopped study started again with the same --out skips the rows its table already holds.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from prebook_sumo.errors import PrebookSumoError
from prebook_sumo.network.oracle import SumoNetwork
from prebook_sumo.studies.offline import (
    SEED_FBO_GRID,
    SEED_INSERTION_GRID,
    run_study,
    scenario_instances,
    summarize,
)


def _pairs(text: str) -> tuple[tuple[int, int], ...]:
    try:
        return tuple((int(a), int(b)) for a, b in (p.split(",") for p in text.split()))
    except ValueError:
        raise argparse.ArgumentTypeError(
            f"{text!r}: expected pairs 's,c' separated by spaces, e.g. '10,1 20,2'"
        ) from None


def _ints(text: str) -> tuple[int, ...]:
    try:
        return tuple(int(x) for x in text.split())
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r}: expected whole numbers separated by spaces") from None


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--net", type=Path, default=Path("sumo_net/demo/demo.net.xml"), help="SUMO .net.xml")
    ap.add_argument("--out", type=Path, default=Path("output/offline_study"), help="output folder")
    ap.add_argument(
        "--config", type=Path, help="scenario YAML whose pre-booked customers are the request sets"
    )
    ap.add_argument(
        "--set",
        dest="overrides",
        action="append",
        default=[],
        metavar="KEY=VALUE",
        help="config override (with --config)",
    )
    ap.add_argument("--seeds", type=_ints, default=(0, 1, 2), help="request-set seeds, e.g. '0 1 2'")
    ap.add_argument("--requests", type=int, default=300, help="mean number of pre-bookings per set")
    ap.add_argument("--vehicles", type=int, default=10, help="fleet size")
    ap.add_argument("--horizon", type=float, default=3 * 3600.0, help="t_e spread over [0, horizon) [s]")
    ap.add_argument("--time-limit", type=float, default=10.0, help="CP-SAT time limit per FBO window [s]")
    ap.add_argument(
        "--fbo",
        type=_pairs,
        default=SEED_FBO_GRID,
        help="FBO variants 's,c' (first = reference); default: the seed's 3x3 grid from 10,1",
    )
    ap.add_argument("--insertion", type=_ints, default=SEED_INSERTION_GRID, help="N_insert^max,v values")
    args = ap.parse_args(argv)
    if args.overrides and args.config is None:
        ap.error("--set needs --config")
    if args.config is None and not args.net.is_file():
        ap.error(f"--net {args.net} does not exist")
    try:
        table = run_study(
            None if args.config is not None else SumoNetwork(args.net),
            instances=scenario_instances(args.config, args.overrides) if args.config is not None else None,
            out_dir=args.out,
            seeds=args.seeds,
            n_requests=args.requests,
            n_vehicles=args.vehicles,
            horizon=args.horizon,
            fbo_grid=args.fbo,
            insertion_grid=args.insertion,
            time_limit=args.time_limit,
            progress=True,
        )
    except PrebookSumoError as exc:
        ap.exit(2, f"error: {exc}\n")
    print(summarize(table).to_string(index=False, float_format=lambda x: f"{x:.4f}"))
    print(f"wrote {args.out}/offline_study.csv, offline_study_summary.csv, offline_study.png")


if __name__ == "__main__":
    main()
