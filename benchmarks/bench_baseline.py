"""Our operator vs SUMO's taxi dispatchers on the demo scenario (1 h), side by side.

    python benchmarks/bench_baseline.py [--repeats 3] [--shares 0 0.25] [--output output/bench_baseline]
        [--config CONFIG] [--routing-algorithm CH] [--set key=value ...]

drtOnline (SUMO's tools/drt/drtOnline.py, needs PuLP) routes through TraCI, which cannot
use CH: on Manhattan it is far slower than the others, so its rows there were measured on a
15-minute window (``--set simulation.end=26100``).

The Manhattan morning-peak table of the README/issue notes:

    python benchmarks/bench_baseline.py --config configs/manhattan_base.yaml --repeats 1 \
        --routing-algorithm CH --set simulation.start=25200 --set simulation.end=28800 \
        --set operator.repositioning=true --output output/bench_baseline_manhattan

Every run is its own `prebook-sumo` process (libsumo allows one simulation per process),
run one after the other. Each configuration runs ``--repeats`` times; the outputs are
identical across repeats (same seed), only wall times differ: the folder with the median
wall time represents the configuration in ``compare_<share>.{csv,md,png}``, and
``wall_times.csv`` lists every repeat (in-run wall time from kpis.json and the process
time including imports and network loading).
"""

from __future__ import annotations

import argparse
import json
import statistics
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd

from prebook_sumo.results.compare import to_markdown, write_comparison

DISPATCHERS = ("greedy", "greedyClosest", "greedyShared", "routeExtension", "drtOnline")


def _run(cmd: list[str]) -> tuple[int, float]:
    t0 = time.perf_counter()
    rc = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=False).returncode
    return rc, time.perf_counter() - t0


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--shares", type=float, nargs="+", default=[0.0, 0.25])
    ap.add_argument("--output", type=Path, default=Path("output/bench_baseline"))
    ap.add_argument("--config", type=Path, default=None)
    ap.add_argument("--skip-ours", action="store_true", help="only SUMO's dispatchers")
    ap.add_argument(
        "--dispatchers", nargs="+", default=list(DISPATCHERS), choices=DISPATCHERS, help="SUMO peers to run"
    )
    ap.add_argument("--routing-algorithm", default="dijkstra", help="SUMO's router for the dispatchers")
    ap.add_argument(
        "--set", dest="overrides", action="append", default=[], help="config override for all runs"
    )
    a = ap.parse_args()
    out = a.output.resolve()
    exe = [sys.executable, "-m", "prebook_sumo"]
    rows = []
    for share in a.shares:
        tag = f"p{round(share * 100):02d}"
        sets = [
            *(x for o in a.overrides for x in ("--set", o)),
            "--set",
            f"demand.prebooking_share={share}",
            "--quiet",
        ]
        cfg = [str(a.config)] if a.config else []
        variants = {} if a.skip_ours else {"ours": [*exe, "run", *cfg, *sets]}
        for d in a.dispatchers:
            variants[f"sumo_{d}"] = [
                *exe, "baseline", *cfg, "--dispatcher", d, "--routing-algorithm", a.routing_algorithm, *sets,
            ]  # fmt: skip
        for name, cmd in variants.items():
            for r in range(a.repeats):
                folder = out / f"{tag}_{name}_r{r}"
                rc, proc = _run([*cmd, "--output", str(folder)])
                kpi = folder / "kpis.json"
                wall = json.loads(kpi.read_text())["wall_seconds"]["total"] if kpi.is_file() else None
                rows.append(
                    {
                        "share": share,
                        "variant": name,
                        "repeat": r,
                        "rc": rc,
                        "wall_s": wall,
                        "process_s": proc,
                        "folder": str(folder),
                    }
                )
                print(f"{tag} {name} r{r}: rc={rc} wall={wall} process={proc:.1f}s", flush=True)
    df = pd.DataFrame(rows)
    df.to_csv(out / "wall_times.csv", index=False)
    for share, g in df.groupby("share"):
        reps = []
        for _, v in g.groupby("variant", sort=False):
            ok = v[v["wall_s"].notna()]
            if not len(ok):
                continue
            med = statistics.median_low(ok["wall_s"].tolist())
            reps.append(Path(ok[ok["wall_s"] == med]["folder"].iloc[0]))
        tag = f"p{round(float(share) * 100):02d}"
        table, _ = write_comparison(reps, out / f"compare_{tag}")
        print(f"\n## prebooking_share = {share} (median of {a.repeats} wall times)\n")
        print(to_markdown(table))
    summary = df.groupby(["share", "variant"], sort=False)[["wall_s", "process_s"]].median()
    print(summary.to_string())
    return 0


if __name__ == "__main__":
    sys.exit(main())
