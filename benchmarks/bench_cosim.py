"""Wall time of the co-simulation per simulated hour, split SUMO / operator (median of N).

    python benchmarks/bench_cosim.py [--repeats 3] [--hours 1] [--set key=value ...]

Runs the embedded demo scenario (configs/demo.yaml) with both online operators and
prints one row per operator. Timing lives here, never in tests.
"""

from __future__ import annotations

import argparse
import statistics
import tempfile
from pathlib import Path

from prebook_sumo.config import load_config
from prebook_sumo.simulation import run

ROOT = Path(__file__).resolve().parents[1]


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--hours", type=float, default=1.0)
    ap.add_argument("--set", dest="overrides", action="append", default=[])
    args = ap.parse_args()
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


if __name__ == "__main__":
    main()
