"""Small hand-made run folders for the KPI and audit unit tests (no SUMO).

One vehicle ``v0`` carries three customers one after the other, each with its own
pick-up and drop-off stop (boarding 30 s, max wait 360 s, max detour 0.4, direct time
200 s, so the longest promised ride is 1.4 * 200 + 30 = 310 s):

* ``ok``: picked up 20 s after t_e, rides 280 s: every promise kept;
* ``long``: rides 400 s: its detour is over the limit whatever the step length;
* ``late`` (pre-booked): picked up 6 s after its latest pick-up, rides 280 s: late with
  1-s steps (tolerance 2 s), on time with 5-s steps (tolerance 10 s).
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, replace
from pathlib import Path

import pandas as pd
import yaml

from prebook_sumo.results.run_dir import RunState, write_marker
from prebook_sumo.results.writers import REQUEST_COLUMNS, STOP_COLUMNS

MAX_WAIT = 360.0
MAX_DETOUR = 0.4
BOARDING = 30.0
DIRECT = 200.0


@dataclass(frozen=True)
class Trip:
    id: str
    earliest: float
    pickup: float
    dropoff: float
    kind: str = "on_demand"
    status: str = "served"
    vehicle: str = "v0"


TRIPS = (
    Trip("ok", 100.0, 120.0, 400.0),
    Trip("long", 500.0, 500.0, 900.0),
    Trip("late", 1000.0, 1000.0 + MAX_WAIT + 6.0, 1000.0 + MAX_WAIT + 6.0 + 280.0, kind="prebooked"),
)


def request_rows(trips: tuple[Trip, ...] = TRIPS) -> pd.DataFrame:
    rows = []
    for t in trips:
        picked = not math.isnan(t.pickup)
        ivt = t.dropoff - t.pickup
        rows.append(
            {
                "id": t.id,
                "kind": t.kind,
                "request_time": 0.0,
                "earliest_pickup": t.earliest,
                "latest_pickup": t.earliest + MAX_WAIT,
                "origin_edge": "a",
                "origin_pos": 1.0,
                "destination_edge": "b",
                "destination_pos": 1.0,
                "direct_time": DIRECT,
                "direct_distance": 2000.0,
                "status": t.status,
                "vehicle": t.vehicle if picked else "",
                "answer_time": 0.0,
                "pickup_arrival": t.pickup,
                "pickup_time": t.pickup,
                "dropoff_time": t.dropoff,
                "wait": t.pickup - t.earliest,
                "in_vehicle_time": ivt,
                "detour_ratio": (ivt - BOARDING) / DIRECT - 1.0,
                "late_pickup": max(0.0, t.pickup - t.earliest - MAX_WAIT) if picked else math.nan,
            }
        )
    return pd.DataFrame(rows, columns=list(REQUEST_COLUMNS))


def stop_rows(trips: tuple[Trip, ...] = TRIPS) -> pd.DataFrame:
    rows, odometer = [], 0.0
    for t in trips:
        if math.isnan(t.pickup):
            continue
        for at, boarded, alighted, occ in ((t.pickup, t.id, "", 1), (t.dropoff, "", t.id, 0)):
            odometer += 1000.0
            rows.append(
                {
                    "vehicle": t.vehicle,
                    "edge": "a",
                    "offset": 1.0,
                    "arrival": at,
                    "departure": at + BOARDING,
                    "kind": "pickup" if boarded else "dropoff",
                    "boarded": boarded,
                    "alighted": alighted,
                    "occupancy_after": occ,
                    "odometer": odometer,
                    "plan_time": at - 100.0,
                    "planned_arrival": at - 1.0,
                }
            )
    return pd.DataFrame(rows, columns=list(STOP_COLUMNS))


def write_run(
    folder: Path,
    *,
    requests: pd.DataFrame | None = None,
    stops: pd.DataFrame | None = None,
    step_length: float = 1.0,
    capacity: int = 4,
    interrupted: bool = False,
) -> Path:
    """A run folder as the loop writes it (the files the audit reads)."""
    folder.mkdir(parents=True, exist_ok=True)
    requests = request_rows() if requests is None else requests
    stops = stop_rows() if stops is None else stops
    requests.to_csv(folder / "requests.csv", index=False)
    stops.to_csv(folder / "vehicle_stops.csv", index=False)
    odometers = stops.groupby("vehicle")["odometer"].max()
    pd.DataFrame({"vehicle": odometers.index, "odometer": odometers.to_numpy() + 500.0}).to_csv(
        folder / "vehicle_odometers.csv", index=False
    )
    trips = "".join(
        f'    <tripinfo id="{v}" routeLength="{d + 500.0:.2f}" arrival="-1"/>\n' for v, d in odometers.items()
    )
    (folder / "tripinfo.xml").write_text(f"<tripinfos>\n{trips}</tripinfos>\n")
    cfg = {
        "simulation": {"step_length": step_length},
        "fleet": {"capacity": capacity},
        "service": {"max_wait": MAX_WAIT, "max_detour": MAX_DETOUR, "boarding_time": BOARDING},
    }
    (folder / "config.resolved.yaml").write_text(yaml.safe_dump(cfg))
    (folder / "kpis.json").write_text(json.dumps({"interrupted": interrupted}))
    write_marker(folder, RunState.STOPPED if interrupted else RunState.COMPLETE, command="run")
    return folder


def with_trip(trips: tuple[Trip, ...], trip_id: str, **changes: object) -> tuple[Trip, ...]:
    return tuple(replace(t, **changes) if t.id == trip_id else t for t in trips)  # type: ignore[arg-type]
