"""Wall time of a small sweep on the demo net: per run, and the speed-up of N workers.

    python benchmarks/bench_sweep.py [--runs 4] [--workers 1 2] [--ray] [--set key=value ...]

Sweeps ``fleet.size`` over ``--runs`` values (demo net, 15 simulated minutes, insertion)
with the local engine for each ``--workers`` value (and on a local Ray instance with
``--ray``) and prints the sweep's wall time, the wall time per run and the loop time of a
run (kpis.json). The overhead of a fresh process per run (imports, network oracle) is the
difference. Timing lives here, never in tests.
"""

from __future__ import annotations

import argparse
import statistics
import tempfile
import time
from pathlib import Path

import yaml

from prebook_sumo.studies.engine import LocalEngine, RayEngine
from prebook_sumo.studies.sweep import Engine, load_study, sweep
from prebook_sumo.studies.table import gather

ROOT = Path(__file__).resolve().parents[1]


def _bench(label: str, engine: Engine, runs: int, overrides: dict[str, object]) -> None:
    with tempfile.TemporaryDirectory() as tmp:
        study = Path(tmp) / "bench.yaml"
        study.write_text(
            yaml.safe_dump(
                {
                    "base": str(ROOT / "configs" / "demo.yaml"),
                    "output": str(Path(tmp) / "out"),
                    "set": {"simulation.end": 900, "operator.online": "insertion", **overrides},
                    "grid": {"fleet.size": [10 + k for k in range(runs)]},
                    "seeds": [1],
                }
            )
        )
        t0 = time.perf_counter()
        result = sweep(load_study(study), engine, progress=False)
        wall = time.perf_counter() - t0
        table = gather(Path(tmp) / "out").runs
    loop = statistics.median(table["wall_seconds"].dropna()) if len(table) else float("nan")
    print(
        f"{label:12s} {runs:5d} {wall:9.1f} {wall / runs:9.1f} {loop:9.1f} {len(result.failed):7d}",
        flush=True,
    )


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--runs", type=int, default=4)
    ap.add_argument("--workers", type=int, nargs="+", default=[1, 2])
    ap.add_argument("--ray", action="store_true", help="also on a local Ray instance")
    ap.add_argument("--set", dest="overrides", action="append", default=[], metavar="KEY=VALUE")
    args = ap.parse_args()
    overrides = {k: yaml.safe_load(v) for k, _, v in (s.partition("=") for s in args.overrides)}
    print(f"{'engine':12s} {'runs':>5s} {'sweep s':>9s} {'s/run':>9s} {'loop s':>9s} {'failed':>7s}")
    for n in args.workers:
        _bench(f"local x{n}", LocalEngine(n), args.runs, overrides)
    if args.ray:
        _bench("ray", RayEngine(), args.runs, overrides)


if __name__ == "__main__":
    main()
