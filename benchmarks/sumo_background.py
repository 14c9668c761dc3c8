"""SUMO alone on a run's background traffic: the floor of a co-simulation's wall time.

Why: with the Manhattan background (13,000-19,000 cars/h) SUMO takes most of a run's
wall time, so the issue's "wall time <= 2 x the run without background" is bounded below by
what SUMO needs for the background alone. This runs the ``sumo`` binary on the background
route file a run wrote (``background.rou.xml``: the same cars, types and departures) over the
run's SUMO window, without the fleet and without any output but the summary, once per
variant of SUMO options, the variants alternated over ``--repeats`` rounds so that the
load of a shared machine hits them alike. It reports each variant's CPU seconds (user +
system of the SUMO process: less noisy than wall time on a loaded machine) and wall time,
median over the rounds, and the ratio to the first variant measured within each round.

    python benchmarks/sumo_background.py output/t16/K2w --begin 24300 --end 28800 \
        --variant "" --variant "--routing-algorithm astar" --repeats 3
"""

from __future__ import annotations

import argparse
import os
import resource
import shlex
import statistics
import subprocess
import tempfile
import time
from pathlib import Path

import yaml


def run_once(
    net: Path, routes: Path, begin: float, end: float, scale: float, options: list[str]
) -> tuple[float, float]:
    """CPU and wall seconds of one SUMO run."""
    with tempfile.TemporaryDirectory() as tmp:
        cmd = [
            "sumo", "--net-file", str(net), "--route-files", str(routes), "--begin", f"{begin:g}",
            "--end", f"{end:g}", "--scale", f"{scale:g}", "--no-step-log", "true", "--no-warnings", "true",
            "--summary-output", os.path.join(tmp, "summary.xml"), *options,
        ]  # fmt: skip
        before = resource.getrusage(resource.RUSAGE_CHILDREN)
        t0 = time.perf_counter()
        subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
        wall = time.perf_counter() - t0
        after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return cpu, wall


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("run", type=Path, help="a run folder with background.rou.xml and config.resolved.yaml")
    ap.add_argument("--begin", type=float, required=True)
    ap.add_argument("--end", type=float, required=True)
    ap.add_argument("--variant", action="append", default=[], help="extra SUMO options (repeatable)")
    ap.add_argument("--repeats", type=int, default=3)
    a = ap.parse_args()
    cfg = yaml.safe_load((a.run / "config.resolved.yaml").read_text())
    net = Path(cfg["network"]["net_file"])
    scale = float(cfg["background"]["scale"])
    variants = a.variant or [""]
    cpu: dict[str, list[float]] = {v: [] for v in variants}
    wall: dict[str, list[float]] = {v: [] for v in variants}
    ratio: dict[str, list[float]] = {v: [] for v in variants}
    for r in range(a.repeats):
        order = variants if r % 2 == 0 else list(reversed(variants))
        got = {}
        for v in order:
            got[v] = run_once(net, a.run / "background.rou.xml", a.begin, a.end, scale, shlex.split(v))
            cpu[v].append(got[v][0])
            wall[v].append(got[v][1])
            print(
                f"round {r + 1} [{v or 'default'}]: CPU {got[v][0]:.1f} s, wall {got[v][1]:.1f} s", flush=True
            )
        for v in variants:
            ratio[v].append(got[v][0] / got[variants[0]][0])
    print("| SUMO options | CPU s (median) | wall s (median) | CPU ratio to the first (median of rounds) |")
    print("|---|---|---|---|")
    for v in variants:
        print(
            f"| {v or 'default'} | {statistics.median(cpu[v]):.1f} | {statistics.median(wall[v]):.1f} | "
            f"{statistics.median(ratio[v]):.3f} |"
        )


if __name__ == "__main__":
    main()
