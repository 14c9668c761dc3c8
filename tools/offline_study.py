"""Offline pre-booking study: FBO (N_batch^max,s x N_batch^c) vs Insertion (N_insert^max,v).

Writes offline_study.csv, offline_study_summary.csv and offline_study.png into --out
(columns: see prebook_sumo.studies.offline). Example (the seed study's grid, demo net):

    python tools/offline_study.py --out output/offline_study --requests 300 --vehicles 10
"""

from __future__ import annotations

import argparse
from pathlib import Path

from prebook_sumo.network.oracle import SumoNetwork
from prebook_sumo.studies.offline import SEED_FBO_GRID, SEED_INSERTION_GRID, run_study, summarize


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
    if not args.net.is_file():
        ap.error(f"--net {args.net} does not exist")
    table = run_study(
        SumoNetwork(args.net),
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
    print(summarize(table).to_string(index=False, float_format=lambda x: f"{x:.4f}"))
    print(f"wrote {args.out}/offline_study.csv, offline_study_summary.csv, offline_study.png")


if __name__ == "__main__":
    main()
