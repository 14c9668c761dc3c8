"""Where does a slow ride lose its time? A run with a per-second trace of the fleet, then a
table of where each served ride's drive stood still.

Under signals and background traffic 2-3 % of the rides alone take more than 1.4 x the mean
direct time and break their detour promise, whatever the planner does. Whether that is the
red lights on the path (which better travel times can foresee), queues behind other cars,
or the drive onto the stop itself (a lane change to the stop's lane in dense traffic,
which no edge time foresees) decides what can fix it. ``run`` runs a config as
``prebook-sumo run`` does, recording every fleet vehicle's lane, position on it and speed
each step into ``fleet_trace.npz`` in the run folder; ``table`` splits each served ride's
drive (from the end of boarding to the arrival at the drop-off) into seconds moving and
seconds standing (speed < 0.5 m/s), the standing ones by where: within 30 m of the end of
a lane whose junction has a traffic light (a red light or its queue), of another lane, on
the drop-off edge (reaching the stop), or elsewhere; and compares the rides that broke the
detour promise with those that kept it.

    python benchmarks/ride_delays.py run configs/manhattan_traffic.yaml \\
        --set simulation.start=25200 --set simulation.end=28800 --output output/t16/trace
    python benchmarks/ride_delays.py table output/t16/trace
    python benchmarks/ride_delays.py tails output/t16/trace
    python benchmarks/ride_delays.py signals output/t16/trace
    python benchmarks/ride_delays.py etas output/t16/trace output/t16/timed --planned-from 25200 25800

``tails`` asks whether the learned spread is calibrated and what it implies for rides
alone. Every stop-to-stop drive planned when the vehicle pulled out of a stop and not
re-planned on the way gets the mean and sd of the learned times at the middle of the run
(:func:`detour_spread.learned_net`); its standardized error (realized - mean) / sd is
counted per class of the mean. A ride alone breaks its detour promise when its error
exceeds 0.4 x mean / sd: the same errors then give every served ride alone its chance of
breaking, summed per fifth of sd / mean against the broken ones counted.

``signals`` times the same drives through the net's fixed-time signal plans
(:class:`~prebook_sumo.network.signal_plans.SignalTimedOracle`, what
``network.signal_timed_etas`` tells customers): on the oracle's route from the moment the
vehicle pulled out of its stop, each edge at its learned running speed, each red light
waited for, plus the leg overhead; the error of that time against the learned mean's, relative to the
mean, per class of the mean (``--lost-time`` seconds lost per stop at a red light).

``etas`` gives the runs' ETA error KPI (``kpis.json``'s ``eta_error``, the same function)
over the stops whose plan was made from each ``--planned-from`` time on: a cold start plans
its first minutes on the hourly factors, before the learned times exist.
"""

from __future__ import annotations

import argparse
from collections.abc import Iterator
from pathlib import Path

import numpy as np
import pandas as pd
import sumolib
import yaml
from detour_spread import learned_net, spreads

from prebook_sumo.config.loader import load_config
from prebook_sumo.model import Position
from prebook_sumo.network.signal_plans import LOST_TIME, SignalPlans, SignalTimedOracle
from prebook_sumo.results.kpi import eta_error
from prebook_sumo.results.run_dir import config_inputs, run_folder
from prebook_sumo.simulation.loop import CoSimulation

TRACE = "fleet_trace.npz"
STANDING = 0.5  # m/s
NEAR_END = 30.0  # m before a lane's end


def record(config: Path, overrides: list[str], out: Path) -> None:
    """Run the config into ``out`` with the fleet traced every step."""
    cfg = load_config(config, overrides)
    rows: dict[str, list] = {"t": [], "vehicle": [], "lane": [], "pos": [], "speed": []}
    with (
        run_folder(out, config_inputs(cfg), overwrite=True, command="run"),
        CoSimulation(cfg, out, progress=False) as sim,
    ):

        def trace(t: float) -> None:
            session = sim.session
            if session is None:
                return
            v = session.api.vehicle
            present = session.present()
            for vid in sim.vehicles:
                if vid not in present:
                    continue
                rows["t"].append(t)
                rows["vehicle"].append(vid)
                rows["lane"].append(v.getLaneID(vid))
                rows["pos"].append(v.getLanePosition(vid))
                rows["speed"].append(v.getSpeed(vid))

        sim.step_hooks.append(trace)
        sim.run()
        sim.finish()
        np.savez_compressed(
            out / TRACE,
            t=np.array(rows["t"]),
            vehicle=np.array(rows["vehicle"]),
            lane=np.array(rows["lane"]),
            pos=np.array(rows["pos"]),
            speed=np.array(rows["speed"]),
        )


def table(run: Path) -> pd.DataFrame:
    """Every served ride's drive split by where it stood (one row per ride)."""
    resolved = yaml.safe_load((run / "config.resolved.yaml").read_text())
    net = sumolib.net.readNet(resolved["network"]["net_file"], withInternal=True)
    lane_len, lane_tls = {}, {}
    for edge in net.getEdges(withInternal=True):
        tls = edge.getToNode().getType() == "traffic_light"
        for lane in edge.getLanes():
            lane_len[lane.getID()] = lane.getLength()
            lane_tls[lane.getID()] = tls and not edge.getID().startswith(":")
    z = np.load(run / TRACE)
    trace = pd.DataFrame({k: z[k] for k in ("t", "vehicle", "lane", "pos", "speed")})
    trace["length"] = trace["lane"].map(lane_len).fillna(0.0)
    trace["tls_lane"] = trace["lane"].map(lane_tls).fillna(False).astype(bool)
    trace["edge"] = trace["lane"].str.rsplit("_", n=1).str[0]
    by_vehicle = {vid: g.sort_values("t") for vid, g in trace.groupby("vehicle")}
    req = pd.read_csv(run / "requests.csv", dtype={"vehicle": str, "destination_edge": str})
    served = req[req["status"] == "served"]
    stops = pd.read_csv(run / "vehicle_stops.csv", dtype={"vehicle": str})
    boarding = float(resolved["service"]["boarding_time"])
    limit = float(resolved["service"]["max_detour"])
    out = []
    for r in served.itertuples(index=False):
        g = by_vehicle.get(r.vehicle)
        if g is None:
            continue
        start, end = r.pickup_time + boarding, r.dropoff_time
        d = g[(g["t"] >= start) & (g["t"] < end)]
        still = d["speed"] < STANDING
        near = (d["length"] - d["pos"]) < NEAR_END
        on_dest = d["edge"] == r.destination_edge
        arr = stops[(stops["vehicle"] == r.vehicle) & (stops["arrival"] > r.pickup_time)]
        alone = not ((arr["arrival"] > r.pickup_time) & (arr["arrival"] < r.dropoff_time)).any()
        out.append(
            {
                "id": r.id,
                "alone": alone,
                "direct_time": r.direct_time,
                "ride": r.in_vehicle_time - boarding,
                "broken": r.detour_ratio > limit + 2.0 / r.direct_time,
                "moving": int((~still).sum()),
                "red_or_queue": int((still & near & d["tls_lane"] & ~on_dest).sum()),
                "junction_other": int((still & near & ~d["tls_lane"] & ~on_dest).sum()),
                "at_drop_off_edge": int((still & on_dest).sum()),
                "elsewhere": int((still & ~near & ~on_dest).sum()),
            }
        )
    return pd.DataFrame(out)


def summary(rides: pd.DataFrame) -> str:
    """Markdown: the mean seconds per ride of each part, broken vs kept rides alone."""
    parts = ["moving", "red_or_queue", "junction_other", "at_drop_off_edge", "elsewhere"]
    lines = [
        "| rides | n | direct s | ride s | " + " | ".join(f"{p} s" for p in parts) + " |",
        "|---" * (4 + len(parts)) + "|",
    ]
    for name, sel in (
        ("alone, promise kept", rides["alone"] & ~rides["broken"]),
        ("alone, detour broken", rides["alone"] & rides["broken"]),
        ("shared", ~rides["alone"]),
    ):
        g = rides[sel]
        if g.empty:
            continue
        vals = " | ".join(f"{g[p].mean():.0f}" for p in parts)
        lines.append(
            f"| {name} | {len(g)} | {g['direct_time'].mean():.0f} | {g['ride'].mean():.0f} | {vals} |"
        )
    return "\n".join(lines)


def departure_legs(run: Path) -> Iterator[tuple[Position, Position, float, float]]:
    """The run's stop-to-stop drives planned when the vehicle pulled out of a stop and not
    re-planned on the way: (from, to, departure, realized seconds)."""
    stops = pd.read_csv(run / "vehicle_stops.csv", dtype={"vehicle": str, "edge": str})
    for _, g in stops.sort_values(["vehicle", "arrival"]).groupby("vehicle"):
        g = g.reset_index(drop=True)
        for k in range(1, len(g)):
            prev, nxt = g.loc[k - 1], g.loc[k]
            if nxt.plan_time > prev.departure + 1:  # re-planned on the way
                continue
            a, b = Position(prev.edge, prev.offset), Position(nxt.edge, nxt.offset)
            if a != b:
                yield a, b, float(prev.departure), float(nxt.arrival - prev.departure)


def leg_errors(run: Path) -> pd.DataFrame:
    """The run's stop-to-stop drives planned at departure: mean, sd, realized [s]."""
    net, _ = learned_net(run)
    rows = []
    for a, b, departure, realized in departure_legs(run):
        with net.expected_times():
            mean = net.travel_time(a, b, departure)
        sd = net.travel_time(a, b, departure) - mean
        rows.append((mean, sd, realized))
    d = pd.DataFrame(rows, columns=["mean", "sd", "realized"])
    d["error"] = (d["realized"] - d["mean"]) / d["sd"]
    return d


def tails(run: Path) -> str:
    """Markdown: standardized errors per class of the mean; rides alone's expected vs
    counted broken detours per fifth of sd / mean."""
    legs = leg_errors(run)
    cls = pd.cut(legs["mean"], [0, 120, 180, 300, 450, 600, 900, 1e9])
    g = legs.groupby(cls, observed=True)["error"]
    lines = [
        "| mean of the drive [s] | drives | sd / mean (median) | error q90 | error q98 |",
        "|---|---|---|---|---|",
    ]
    cv = (legs["sd"] / legs["mean"]).groupby(cls, observed=True).median()
    for iv, n in g.size().items():
        right = "" if iv.right > 1e8 else f"{iv.right:.0f}"
        q90, q98 = g.quantile(0.9)[iv], g.quantile(0.98)[iv]
        lines.append(f"| {iv.left:.0f}–{right} | {n} | {cv[iv]:.3f} | {q90:.2f} | {q98:.2f} |")
    e = legs["error"]
    cv_all = (legs["sd"] / legs["mean"]).median()
    lines.append(f"| all | {len(legs)} | {cv_all:.3f} | {e.quantile(0.9):.2f} | {e.quantile(0.98):.2f} |")
    errors = np.sort(e.to_numpy())
    rides = spreads(run)
    alone = pd.read_csv(run / "ride_delays.csv")[["id", "alone"]]
    rides = rides.merge(alone, on="id")
    rides = rides[rides["alone"]].copy()
    limit = 0.4
    over = limit * rides["mean"] / rides["sd"]
    rides["p"] = 1 - np.searchsorted(errors, over.to_numpy(), side="right") / len(errors)
    fifth = pd.qcut(rides["cv"], 5)
    f = rides.groupby(fifth, observed=True).agg(
        n=("p", "size"), expected=("p", "sum"), broken=("broken", "sum")
    )
    lines += [
        "",
        "| sd / mean of the direct drive (rides alone) | rides | broken expected from the errors | broken |",
        "|---|---|---|---|",
    ]
    for iv, row in f.iterrows():
        lines.append(
            f"| {iv.left:.3f}–{iv.right:.3f} | {int(row.n)} | {row.expected:.1f} | {int(row.broken)} |"
        )
    lines.append(f"| all | {len(rides)} | {rides['p'].sum():.1f} | {int(rides['broken'].sum())} |")
    return "\n".join(lines)


def signal_timed(run: Path, lost_time: float) -> str:
    """Markdown: ETA error of the learned mean vs the drive timed through the signal plans."""
    net, cfg = learned_net(run)
    timed_net = SignalTimedOracle(
        net, SignalPlans.from_net(Path(cfg["network"]["net_file"])), lost_time=lost_time
    )
    rows = []
    for a, b, departure, realized in departure_legs(run):
        with net.expected_times():
            rows.append((net.travel_time(a, b, departure), timed_net.travel_time(a, b, departure), realized))
    d = pd.DataFrame(rows, columns=["mean", "timed", "realized"])
    d["e_mean"] = (d["realized"] - d["mean"]) / d["mean"]
    d["e_timed"] = (d["realized"] - d["timed"]) / d["mean"]

    def cell(e: pd.Series) -> str:
        return f"{e.median():+.1%} / {e.abs().median():.1%} / {e.abs().quantile(0.9):.0%}"

    lines = [
        "| mean of the drive [s] | drives | learned mean: median / \\|abs\\| median / \\|p90\\| "
        "| timed through the signal plans |",
        "|---|---|---|---|",
    ]
    cls = pd.cut(d["mean"], [0, 120, 180, 300, 450, 600, 900, 1e9])
    for iv, h in d.groupby(cls, observed=True):
        right = "" if iv.right > 1e8 else f"{iv.right:.0f}"
        lines.append(f"| {iv.left:.0f}–{right} | {len(h)} | {cell(h['e_mean'])} | {cell(h['e_timed'])} |")
    lines.append(f"| all | {len(d)} | {cell(d['e_mean'])} | {cell(d['e_timed'])} |")
    return "\n".join(lines)


def etas(runs: list[Path], planned_from: list[float]) -> str:
    """Markdown: the ETA error KPI of each run over the stops planned from each time on."""
    lines = ["| run | planned from [s of day] | stops | median | \\|abs\\| median | \\|abs\\| p90 |"]
    lines.append("|---|---|---|---|---|---|")
    for run in runs:
        stops = pd.read_csv(run / "vehicle_stops.csv")
        for t0 in planned_from:
            e = eta_error(stops[stops["plan_time"] >= t0])
            if not e.stops or e.relative_median is None:
                continue
            lines.append(
                f"| {run.name} | {t0:.0f} | {e.stops} | {e.relative_median:+.1%} | "
                f"{e.relative_abs_median:.1%} | {e.relative_abs_p90:.1%} |"
            )
    return "\n".join(lines)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = ap.add_subparsers(dest="cmd", required=True)
    r = sub.add_parser("run")
    r.add_argument("config", type=Path)
    r.add_argument("--set", action="append", default=[], dest="overrides")
    r.add_argument("--output", type=Path, required=True)
    t = sub.add_parser("table")
    t.add_argument("run", type=Path)
    q = sub.add_parser("tails")
    q.add_argument("run", type=Path)
    sg = sub.add_parser("signals")
    sg.add_argument("run", type=Path)
    sg.add_argument("--lost-time", type=float, default=LOST_TIME)
    et = sub.add_parser("etas")
    et.add_argument("runs", type=Path, nargs="+")
    et.add_argument("--planned-from", type=float, nargs="+", default=[0.0])
    a = ap.parse_args()
    if a.cmd == "run":
        record(a.config, a.overrides, a.output)
    elif a.cmd == "tails":
        print(tails(a.run))
    elif a.cmd == "signals":
        print(signal_timed(a.run, a.lost_time))
    elif a.cmd == "etas":
        print(etas(a.runs, a.planned_from))
    else:
        rides = table(a.run)
        rides.to_csv(a.run / "ride_delays.csv", index=False)
        print(summary(rides))


if __name__ == "__main__":
    main()
