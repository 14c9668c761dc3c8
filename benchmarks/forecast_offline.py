"""The offline plan alone with ``operator.forecast.method: ghosts`` (no SUMO run): what the
ghosts did to a scenario's pre-booking plan.

Prints the wrapper's :class:`~prebook_sumo.planning.offline.forecast.ForecastStats` (ghosts
sampled and planned, pre-bookings accepted by the plain / joint / shaped plan, pre-bookings
inserted back, which plan was used, both offline objectives) and, for the plain and the used
plan, how many vehicles carry pre-bookings and the mean slack per vehicle: the time between
its first and last planned stop not spent driving to or serving a stop, i.e. the time its
pre-booked schedule leaves for on-demand customers. The fleet starts at the scenario's start
positions at ``simulation.start`` (a run starts it in SUMO, a few seconds later).

    python benchmarks/forecast_offline.py configs/manhattan_base.yaml \
        --set simulation.start=28800 --set simulation.end=32400 \
        --set operator.forecast.file=forecast_day_seed7.csv
"""

from __future__ import annotations

import argparse
import statistics
from collections.abc import Mapping
from pathlib import Path

from prebook_sumo.config import load_config
from prebook_sumo.model import RequestKind, VehicleState
from prebook_sumo.planning.offline.forecast import ForecastPlanner, with_forecast
from prebook_sumo.planning.operator import PREBOOKING
from prebook_sumo.planning.schedule import Schedule, evaluate
from prebook_sumo.scenario import Scenario


def slack(schedules: Mapping[str, Schedule], states, trips, oracle, params) -> tuple[int, float]:
    """Vehicles with stops, and their mean time between first and last stop not spent
    driving or serving [s]."""
    gaps = []
    for v in states:
        stops = schedules[v.id]
        if not stops:
            continue
        ev = evaluate(v, stops, trips, oracle, params, with_timings=True)
        busy = len(stops) * params.boarding_time
        pos, t = stops[0].position, ev.timings[0].departure
        for stop, timing in zip(stops[1:], ev.timings[1:], strict=True):
            busy += oracle.travel_time(pos, stop.position, t)
            pos, t = stop.position, timing.departure
        span = ev.timings[-1].departure - ev.timings[0].service_start
        gaps.append(max(0.0, span - busy))
    return len(gaps), statistics.fmean(gaps) if gaps else 0.0


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("config", type=Path)
    ap.add_argument("--set", action="append", default=[], dest="overrides")
    args = ap.parse_args()
    cfg = load_config(args.config, ["operator.forecast.method=ghosts", *args.overrides])
    sc = Scenario.from_config(cfg)
    params = cfg.service_params
    pre = [t for t in sc.trips.values() if t.request.kind is RequestKind.PREBOOKED]
    states = [
        VehicleState(vid, p, cfg.simulation.start)
        for vid, p in zip(sc.fleet_ids, sc.start_positions, strict=True)
    ]
    planner = with_forecast(PREBOOKING[cfg.operator.prebooking])(cfg)
    assert isinstance(planner, ForecastPlanner)
    plain = planner.base(pre, states, sc.network, params)
    shaped = planner(pre, states, sc.network, params)
    print(f"{len(pre)} pre-bookings, {len(states)} vehicles; {planner.last_stats}")
    if planner.search is not None:
        print(f"ghosts fitted around the plain plan: {planner.last_search}")
    for name, res in (("plain", plain), ("forecast", shaped)):
        n, gap = slack(res.schedules, states, sc.trips, sc.network, params)
        print(
            f"{name}: accepted {len(res.accepted)}, objective {res.objective:,.0f} €, "
            f"{n} vehicles with pre-bookings, mean slack {gap:.0f} s, planning {res.runtime:.1f} s"
        )


if __name__ == "__main__":
    main()
