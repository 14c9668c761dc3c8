"""Wall time of the co-simulation per simulated hour, split SUMO / operator (median of N).

    python benchmarks/bench_cosim.py [--repeats 3] [--hours 1] [--background-per-hour N] [--set key=value ...]

Runs the embedded demo scenario (configs/demo.yaml) with both online operators and
prints one row per operator. ``--background-per-hour N`` adds N seeded random private-car
trips per hour (background traffic) and plans on live SUMO times, to measure what the
background costs. Timing lives here, never in tests.
"""

from __future__ import annotations

import argparse
import statistics
import tempfile
from pathlib import Path

from prebook_sumo.config import load_config
from prebook_sumo.simulation.loop import run

ROOT = Path(__file__).resolve().parents[1]


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--hours", type=float, default=1.0)
    ap.add_argument("--background-per-hour", type=float, default=0.0)
    ap.add_argument("--set", dest="overrides", action="append", default=[])
    args = ap.parse_args()
    work = tempfile.TemporaryDirectory()
    if args.background_per_hour > 0:
        args.overrides += [
            f"background.file={_background(Path(work.name), args.background_per_hour, args.hours)}",
            "network.travel_times=live",
        ]
    print(
        f"{'operator':12s} {'wall s/h':>9s} {'sumo s/h':>9s} {'oper s/h':>9s} {'served':>7s} {'rejected':>8s}"
    )
    for online in ("insertion", "alonso_mora"):
        rows = []
        for _ in range(args.repeats):
            cfg = load_config(
                ROOT / "configs" / "demo.yaml",
                [f"simulation.end={3600 * args.hours}", f"operator.online={online}", *args.overrides],
            )
            with tempfile.TemporaryDirectory() as tmp:
                k = run(cfg, Path(tmp), progress=False).kpis
            rows.append(k)
        h = args.hours

        def med(key: str, rows: list[dict] = rows, h: float = h) -> float:
            return statistics.median(r["wall_seconds"][key] for r in rows) / h

        print(
            f"{online:12s} {med('total'):9.2f} {med('sumo'):9.2f} {med('operator'):9.2f} "
            f"{rows[0]['served']:7d} {rows[0]['rejected']:8d}"
        )


def _background(folder: Path, per_hour: float, hours: float) -> Path:
    import random

    from prebook_sumo.data.demand import synthetic_requests, write_requests
    from prebook_sumo.network.oracle import SumoNetwork

    net = SumoNetwork(ROOT / "sumo_net" / "demo" / "demo.net.xml")
    trips = synthetic_requests(
        net.edge_ids, net.length.tolist(), net.distance, start=0.0, end=3600.0 * (hours + 1),
        rate_per_hour=per_hour, min_direct_distance=300.0, rng=random.Random(11),
    )  # fmt: skip
    path = folder / "background.csv"
    write_requests(path, trips)
    return path


if __name__ == "__main__":
    main()
