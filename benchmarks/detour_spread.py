"""Does the learned spread of a ride's direct drive foresee the rides that break their
detour promise? One table per run folder of a learned-times run (Markdown on stdout).

The detour promise of a ride alone breaks when its drive takes longer than
(1 + max detour) x the mean direct time; planning a quantile (mean + z sd) can only
prevent that if the rides that turn out slow are the ones with a wide sd. This script
rebuilds the run's learned times at the middle of its window from the ``learned_times.npz``
it wrote (its drives of the whole run: the sd the planners saw near its end), gives every
served ride the coefficient of variation (sd / mean) of its direct drive, and counts the
broken detours per fifth of that coefficient, and per fifth of the direct time.

    python benchmarks/detour_spread.py output/t16/base
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
import pandas as pd
import yaml

from prebook_sumo.model import Position
from prebook_sumo.network.learned_times import LEARNED_FILE, LearnedTimes, load_learned, net_fingerprint
from prebook_sumo.network.oracle import SumoNetwork


def learned_net(run: Path) -> tuple[SumoNetwork, dict]:
    """The run's net on the learned times at the middle of its window, with z = 1 (a
    time asked for is mean + 1 sd; ``expected_times`` gives the mean) and the run's leg
    overhead, and its config."""
    cfg = yaml.safe_load((run / "config.resolved.yaml").read_text())
    net = SumoNetwork(Path(cfg["network"]["net_file"]), leg_overhead=float(cfg["network"]["leg_overhead"]))
    model = LearnedTimes(net.free_time, net.speed, net.edge_to_signal, net.arc_of, net.arc_fixed, net.arc_src)
    load_learned(run / LEARNED_FILE, model, net_fingerprint(net.edge_ids, net.arc_src))
    t_mid = (cfg["simulation"]["start"] + cfg["simulation"]["end"]) / 2
    est = model.estimate(t_mid, net.factors.at(t_mid))
    net.set_learned_edge_times(est.mean, est.var, est.turn_extra, 1.0, est.wait)  # z = 1: + 1 sd
    return net, cfg


def spreads(run: Path) -> pd.DataFrame:
    """Every served ride of ``run`` with the mean and sd of its direct drive."""
    net, cfg = learned_net(run)
    served = pd.read_csv(run / "requests.csv")
    served = served[served["status"] == "served"]
    rows = []
    for r in served.itertuples():
        a, b = Position(r.origin_edge, r.origin_pos), Position(r.destination_edge, r.destination_pos)
        with net.expected_times():
            mean = net.travel_time(a, b, r.earliest_pickup)
        rows.append(
            (
                r.id,
                r.kind,
                mean,
                net.travel_time(a, b, r.earliest_pickup) - mean,
                r.direct_time,
                r.detour_ratio,
            )
        )
    d = pd.DataFrame(rows, columns=["id", "kind", "mean", "sd", "direct_time", "detour_ratio"])
    d["cv"] = d["sd"] / d["mean"]
    limit = cfg["service"]["max_detour"]
    tol = cfg["simulation"].get("step_length", 1.0) * 2  # the audit's tolerance: 2 steps
    d["broken"] = d["detour_ratio"] > limit + tol / d["direct_time"]
    return d


def table(d: pd.DataFrame, by: str, label: str) -> str:
    g = d.groupby(pd.qcut(d[by], 5), observed=True).agg(
        rides=("id", "size"),
        broken=("broken", "sum"),
        p90=("detour_ratio", lambda s: float(np.quantile(s, 0.9))),
    )
    lines = [f"| {label} | rides | broken detours | detour p90 |", "|---|---|---|---|"]
    for iv, row in g.iterrows():
        span = f"{iv.left:.3g}–{iv.right:.3g}"
        lines.append(f"| {span} | {int(row.rides)} | {int(row.broken)} | {row.p90:.2f} |")
    return "\n".join(lines)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("runs", nargs="+", type=Path)
    args = ap.parse_args()
    for run in args.runs:
        d = spreads(run)
        print(f"## {run}: {len(d)} served, {int(d['broken'].sum())} detours over the limit\n")
        print(table(d, "cv", "sd / mean of the direct drive"), "\n")
        print(table(d, "direct_time", "direct time [s]"), "\n")


if __name__ == "__main__":
    main()
