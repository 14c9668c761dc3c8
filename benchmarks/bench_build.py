"""The online assignment's CPU time on recorded batches, without SUMO: bundle building and ILP.

A whole run's timing (``bench_day.py``) swings by ±15 % on this shared machine, more than
most single speed-ups. Replaying the same recorded batches in one process, several times,
is steadier, and a checksum of every batch's ILP (columns, costs, hint, schedules) says
whether two versions of the code built the same models and chose the same plans.

    python benchmarks/bench_day.py configs/demo.yaml --set demand.prebooking_share=0.5 \\
        --set operator.prebooking=insertion --record-all --record /tmp/pb50.npz
    python benchmarks/bench_build.py /tmp/pb50.npz [--repeats 5] [--no-solve]

Prints per repeat the seconds of ``AlonsoMoraAssigner.build`` and of the ILP over all
batches, their medians, and the checksum.
"""

from __future__ import annotations

import argparse
import hashlib
import statistics
import time
from pathlib import Path

from prebook_sumo.config import AlonsoMoraConfig
from prebook_sumo.planning.online.alonso_mora import AlonsoMoraAssigner
from prebook_sumo.planning.online.ilp import HighsBackend, SolverOptions, solve
from prebook_sumo.planning.recording import load_batches


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("recording", type=Path, help="a .npz of bench_day.py --record-all")
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--no-solve", action="store_true", help="time the bundle building only")
    args = ap.parse_args()
    params, batches = load_batches(args.recording)
    assigner = AlonsoMoraAssigner(AlonsoMoraConfig())
    options = SolverOptions(time_limit=60.0, num_workers=1)
    builds, solves = [], []
    digest = ""
    for rep in range(args.repeats):
        h = hashlib.sha256()
        t_build = t_solve = 0.0
        columns = 0
        for b in batches:
            t0 = time.process_time()
            model, schedules = assigner.build(b.problem, b.oracle, params)
            t1 = time.process_time()
            t_build += t1 - t0
            columns += len(model.columns)
            # sorted covers: a frozenset's repr follows the per-process string hash
            cols = [(c.vehicle, sorted(c.covers), c.cost) for c in model.columns]
            h.update(repr((cols, model.hint, schedules)).encode())
            if not args.no_solve:
                sol = solve(model, HighsBackend(), options)
                t_solve += time.process_time() - t1
                h.update(repr(sol.chosen).encode())
        builds.append(t_build)
        solves.append(t_solve)
        digest = h.hexdigest()[:16]
        print(
            f"repeat {rep + 1}: build {t_build:.2f} s, ILP {t_solve:.2f} s "
            f"({len(batches)} batches, {columns} columns)"
        )
    build, ilp = statistics.median(builds), statistics.median(solves)
    print(f"median: build {build:.2f} s, ILP {ilp:.2f} s; models {digest}")


if __name__ == "__main__":
    main()
