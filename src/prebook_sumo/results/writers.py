"""Run outputs: the per-request table, the stop log, KPIs and the resolved config.

Files in a run folder (columns documented in the README):

* ``requests.csv`` — one row per request, final ``status`` ∈ served | rejected | unfinished;
* ``vehicle_stops.csv`` — every stop SUMO really performed (written as it happens, so an
  interrupted run keeps it);
* ``kpis.json`` — :func:`prebook_sumo.results.kpi.compute_kpis` over the two tables;
* ``config.resolved.yaml`` — the config with every default filled in;
* ``tripinfo.xml``, ``edgedata.xml``, ``sumo.log`` — SUMO's own outputs.
"""

from __future__ import annotations

import csv
import json
import math
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import pandas as pd
import yaml

from prebook_sumo.config import Config, config_to_dict
from prebook_sumo.model import ServiceParams, TripSpec

REQUEST_COLUMNS = (
    "id",
    "kind",
    "request_time",
    "earliest_pickup",
    "latest_pickup",
    "origin_edge",
    "origin_pos",
    "destination_edge",
    "destination_pos",
    "direct_time",
    "direct_distance",
    "status",
    "vehicle",
    "answer_time",
    "pickup_arrival",
    "pickup_time",
    "dropoff_time",
    "wait",
    "in_vehicle_time",
    "detour_ratio",
    "late_pickup",
)
STOP_COLUMNS = (
    "vehicle",
    "edge",
    "offset",
    "arrival",
    "departure",
    "kind",
    "boarded",
    "alighted",
    "occupancy_after",
    "odometer",
    "plan_time",
    "planned_arrival",
)


@dataclass
class RequestRecord:
    """What happened to one request (mutable while the run goes on)."""

    trip: TripSpec
    boarding_time: float
    max_wait: float
    status: str = "pending"  # pending | accepted | rejected | onboard | served
    vehicle: str = ""
    answer_time: float = math.nan
    pickup_arrival: float = math.nan
    pickup_time: float = math.nan
    dropoff_time: float = math.nan

    @classmethod
    def of(cls, trip: TripSpec, params: ServiceParams) -> RequestRecord:
        return cls(trip, params.boarding_time, params.max_wait)

    def accept(self, t: float) -> None:
        if self.status != "pending":
            raise RuntimeError(f"request {self.trip.id} accepted twice or after rejection ({self.status})")
        self.status, self.answer_time = "accepted", t

    def reject(self, t: float) -> None:
        if self.status != "pending":
            raise RuntimeError(f"request {self.trip.id} rejected after it was answered ({self.status})")
        self.status, self.answer_time = "rejected", t

    def pick_up(self, vehicle: str, *, arrival: float, pickup_time: float) -> None:
        if self.status != "accepted":
            raise RuntimeError(f"request {self.trip.id} picked up while {self.status}")
        self.status, self.vehicle = "onboard", vehicle
        self.pickup_arrival, self.pickup_time = arrival, pickup_time

    def drop_off(self, *, dropoff_time: float) -> None:
        if self.status != "onboard":
            raise RuntimeError(f"request {self.trip.id} dropped off while {self.status}")
        self.status, self.dropoff_time = "served", dropoff_time

    @property
    def final_status(self) -> str:
        return {"served": "served", "rejected": "rejected"}.get(self.status, "unfinished")

    def row(self) -> dict[str, Any]:
        r, tr = self.trip.request, self.trip
        ivt = self.dropoff_time - self.pickup_time
        return {
            "id": r.id,
            "kind": r.kind.value,
            "request_time": r.request_time,
            "earliest_pickup": r.earliest_pickup,
            "latest_pickup": r.earliest_pickup + self.max_wait,
            "origin_edge": r.origin.edge,
            "origin_pos": r.origin.offset,
            "destination_edge": r.destination.edge,
            "destination_pos": r.destination.offset,
            "direct_time": round(tr.direct_time, 3),
            "direct_distance": round(tr.direct_distance, 2),
            "status": self.final_status,
            "vehicle": self.vehicle if self.status != "rejected" else "",
            "answer_time": self.answer_time,
            "pickup_arrival": self.pickup_arrival,
            "pickup_time": self.pickup_time,
            "dropoff_time": self.dropoff_time,
            "wait": self.pickup_time - r.earliest_pickup,
            "in_vehicle_time": ivt,
            "detour_ratio": (ivt - self.boarding_time) / tr.direct_time - 1.0
            if tr.direct_time > 0
            else math.nan,
            "late_pickup": (
                max(0.0, self.pickup_time - r.earliest_pickup - self.max_wait)
                if not math.isnan(self.pickup_time)
                else math.nan
            ),
        }


@dataclass(frozen=True)
class StopRecord:
    vehicle: str
    edge: str
    offset: float
    arrival: float
    departure: float
    kind: str
    boarded: tuple[str, ...]
    alighted: tuple[str, ...]
    occupancy_after: int
    odometer: float
    plan_time: float
    planned_arrival: float


class RunOutputs:
    """Writes one run folder. ``io_seconds`` counts the time spent writing (for
    ``benchmarks/bench_day.py``)."""

    def __init__(self, output_dir: Path, cfg: Config, params: ServiceParams) -> None:
        self.io_seconds = 0.0
        self.dir = Path(output_dir)
        self.dir.mkdir(parents=True, exist_ok=True)
        self.cfg = cfg
        self.params = params
        self._stops_fh = (self.dir / "vehicle_stops.csv").open("w", newline="", buffering=1)
        self._stops = csv.writer(self._stops_fh)
        self._stops.writerow(STOP_COLUMNS)
        (self.dir / "config.resolved.yaml").write_text(yaml.safe_dump(config_to_dict(cfg), sort_keys=False))

    def close(self) -> None:
        """Close the stop log without writing the rest (a run that failed)."""
        self._stops_fh.close()

    def add_stop(self, s: StopRecord) -> None:
        t0 = time.perf_counter()
        self._stops.writerow(
            [
                s.vehicle,
                s.edge,
                f"{s.offset:.2f}",
                f"{s.arrival:g}",
                f"{s.departure:g}",
                s.kind,
                ";".join(s.boarded),
                ";".join(s.alighted),
                s.occupancy_after,
                f"{s.odometer:.2f}",
                f"{s.plan_time:g}",
                f"{s.planned_arrival:.2f}",
            ]
        )
        self.io_seconds += time.perf_counter() - t0

    def write(
        self,
        *,
        records: dict[str, RequestRecord],
        odometers: dict[str, float],
        wall_seconds: float,
        sumo_seconds: float,
        operator_seconds: float,
        batches: int,
        teleports: int,
        repositionings: int,
        suboptimal_batches: int = 0,
        push_errors: int,
        interrupted: bool,
        network: Any,
        extra: dict[str, Any] | None = None,
        fleet_ids: frozenset[str] | None = None,
    ) -> dict[str, Any]:
        """Write the tables and ``kpis.json``; ``extra`` adds sections (live travel
        times, background demand) to the KPIs."""
        from prebook_sumo.results.kpi import RunInfo, background_trips, compute_kpis

        t0 = time.perf_counter()
        self._stops_fh.close()
        requests = pd.DataFrame([rec.row() for rec in records.values()], columns=list(REQUEST_COLUMNS))
        requests.to_csv(self.dir / "requests.csv", index=False)
        pd.DataFrame({"vehicle": list(odometers), "odometer": list(odometers.values())}).to_csv(
            self.dir / "vehicle_odometers.csv", index=False
        )
        stops = read_stops(self.dir / "vehicle_stops.csv")
        info = RunInfo(
            fleet_size=self.cfg.fleet.size,
            start=self.cfg.simulation.start,
            end=self.cfg.simulation.end,
            wall_seconds=wall_seconds,
            sumo_seconds=sumo_seconds,
            operator_seconds=operator_seconds,
            batches=batches,
            teleports=teleports,
            repositionings=repositionings,
            suboptimal_batches=suboptimal_batches,
            push_errors=push_errors,
            interrupted=interrupted,
        )
        edgedata = self.dir / "edgedata.xml"
        kpis = compute_kpis(
            requests, stops, odometers, self.params, info, edgedata=edgedata if edgedata.is_file() else None
        )
        kpis.update(extra or {})
        tripinfo = self.dir / "tripinfo.xml"
        if self.cfg.background.file is not None and tripinfo.is_file():
            fleet = set(fleet_ids or ()) | set(odometers) | set(stops["vehicle"].astype(str))
            kpis["background_trips"] = background_trips(tripinfo, fleet)
        (self.dir / "kpis.json").write_text(
            json.dumps(kpis, indent=2, allow_nan=False, default=_json_default)
        )
        self.io_seconds += time.perf_counter() - t0
        return kpis


def _json_default(o: Any) -> Any:
    if hasattr(o, "item"):
        return o.item()
    raise TypeError(type(o))


def read_stops(path: Path) -> pd.DataFrame:
    return pd.read_csv(
        path,
        dtype={"boarded": str, "alighted": str},
        keep_default_na=False,
        na_values={"plan_time": ["nan"], "planned_arrival": ["nan"]},
    )
