"""Run outputs: the per-request table, the stop log, KPIs and the resolved config.

Files in a run folder (columns documented in the README):

* ``requests.csv`` — one row per request, final ``status`` ∈ served | rejected | unfinished | lost_vehicle;
* ``request_log.csv`` — every change of a request's state (time, id, status, vehicle,
  pick-up arrival), appended as it happens;
* ``vehicle_stops.csv`` — every stop SUMO really performed (appended as it happens);
* ``kpis.json`` — :func:`prebook_sumo.results.kpi.compute` over the two tables, from
  the run's event log in memory (nothing is read back); a run that did not end normally
  says why and when in ``"stopped": {"reason": ..., "time": ...}``;
* ``config.resolved.yaml`` — the config with every default filled in;
* ``tripinfo.xml``, ``edgedata.xml.gz``, ``edgedata_fleet.xml.gz``, ``sumo.log`` — SUMO's own outputs.
"""

from __future__ import annotations

import csv
import logging
import math
import time
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import IO, Any

import pandas as pd
import yaml

from prebook_sumo.config import Config, config_to_dict
from prebook_sumo.model import RequestEvent, RequestRecord, RequestStatus, ServiceParams, StopEvent
from prebook_sumo.results.kpi import RunInfo, compute, read_background_trips, read_edge_traffic
from prebook_sumo.results.kpi_types import Kpis
from prebook_sumo.results.run_files import run_xml
from prebook_sumo.sumo.session import EDGEDATA_ALL

log = logging.getLogger(__name__)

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


REQUEST_LOG_COLUMNS = ("time", "id", "status", "vehicle", "pickup_arrival")
REQUEST_LOG = "request_log.csv"
STOP_LOG = "vehicle_stops.csv"


def request_row(rec: RequestRecord, params: ServiceParams) -> dict[str, Any]:
    """One row of ``requests.csv``."""
    r, tr = rec.trip.request, rec.trip
    ivt = rec.dropoff_time - rec.pickup_time
    return {
        "id": r.id,
        "kind": r.kind.value,
        "request_time": r.request_time,
        "earliest_pickup": r.earliest_pickup,
        "latest_pickup": r.earliest_pickup + params.max_wait,
        "origin_edge": r.origin.edge,
        "origin_pos": r.origin.offset,
        "destination_edge": r.destination.edge,
        "destination_pos": r.destination.offset,
        "direct_time": round(tr.direct_time, 3),
        "direct_distance": round(tr.direct_distance, 2),
        "status": rec.status.outcome,
        "vehicle": rec.vehicle if rec.status is not RequestStatus.REJECTED else "",
        "answer_time": rec.answer_time,
        "pickup_arrival": rec.pickup_arrival,
        "pickup_time": rec.pickup_time,
        "dropoff_time": rec.dropoff_time,
        "wait": rec.pickup_time - r.earliest_pickup,
        "in_vehicle_time": ivt,
        "detour_ratio": (ivt - params.boarding_time) / tr.direct_time - 1.0
        if tr.direct_time > 0
        else math.nan,
        "late_pickup": (
            max(0.0, rec.pickup_time - r.earliest_pickup - params.max_wait)
            if not math.isnan(rec.pickup_time)
            else math.nan
        ),
    }


def requests_frame(records: Iterable[RequestRecord], params: ServiceParams) -> pd.DataFrame:
    """The table of ``requests.csv``."""
    return pd.DataFrame([request_row(r, params) for r in records], columns=list(REQUEST_COLUMNS))


def stop_fields(s: StopEvent) -> list[str]:
    """One row of ``vehicle_stops.csv``, as written (its rounding is part of the format)."""
    return [
        s.vehicle,
        s.edge,
        f"{s.offset:.2f}",
        f"{s.arrival:g}",
        f"{s.departure:g}",
        s.kind,
        ";".join(s.boarded),
        ";".join(s.alighted),
        str(s.occupancy_after),
        f"{s.odometer:.2f}",
        f"{s.plan_time:g}",
        f"{s.planned_arrival:.2f}",
    ]


_FLOAT_STOP_COLUMNS = frozenset(
    {"offset", "arrival", "departure", "odometer", "plan_time", "planned_arrival"}
)


def stops_frame(stops: Sequence[StopEvent]) -> pd.DataFrame:
    """The table of ``vehicle_stops.csv`` with the values as written (so KPIs from memory
    equal KPIs from the file)."""
    rows = [stop_fields(s) for s in stops]
    cols: dict[str, list[Any]] = {c: [r[k] for r in rows] for k, c in enumerate(STOP_COLUMNS)}
    for c in _FLOAT_STOP_COLUMNS:
        cols[c] = [float(v) for v in cols[c]]
    cols["occupancy_after"] = [int(v) for v in cols["occupancy_after"]]
    frame = pd.DataFrame(cols, columns=list(STOP_COLUMNS))
    return frame.astype({c: float for c in _FLOAT_STOP_COLUMNS} | {"occupancy_after": int})


def request_log_fields(e: RequestEvent) -> list[str]:
    status = e.status.value if e.status is not None else "assigned"
    return [f"{e.time:g}", e.request_id, status, e.vehicle, f"{e.pickup_arrival:g}"]


@dataclass(frozen=True)
class RunStats:
    """Counters and timers of a run that go into ``kpis.json`` beside the tables."""

    wall_seconds: float
    sumo_seconds: float
    operator_seconds: float
    batches: int
    teleports: int
    repositionings: int
    suboptimal_batches: int
    push_errors: int
    interrupted: bool
    suboptimal_offline_windows: int = 0


@dataclass(frozen=True)
class StopReason:
    """Why and when a run ended before its end (an error, a signal)."""

    reason: str
    time: float | None

    def to_json(self) -> dict[str, Any]:
        return {"reason": self.reason, "time": self.time}


class RunFiles:
    """One run folder: the logs appended while the run goes on, the tables at the end.

    The two logs are line-buffered: every row reaches the OS when it is written, so a
    killed process leaves them complete up to its last event. ``io_seconds`` counts the
    time spent writing (for ``benchmarks/bench_day.py``).
    """

    def __init__(self, output_dir: Path, cfg: Config, params: ServiceParams, *, append: bool = False) -> None:
        """``append``: continue the logs already in the folder (a resumed run; see
        :mod:`prebook_sumo.simulation.resume`) instead of starting them."""
        self.dir = Path(output_dir)
        self.dir.mkdir(parents=True, exist_ok=True)
        self.cfg = cfg
        self.params = params
        (self.dir / "config.resolved.yaml").write_text(yaml.safe_dump(config_to_dict(cfg), sort_keys=False))
        self._stops_fh = self._open_log(STOP_LOG, STOP_COLUMNS, append)
        self._requests_fh = self._open_log(REQUEST_LOG, REQUEST_LOG_COLUMNS, append)
        self._stops = csv.writer(self._stops_fh)
        self._requests = csv.writer(self._requests_fh)
        self.io_seconds = 0.0

    def _open_log(self, name: str, columns: Sequence[str], append: bool) -> IO[str]:
        fh = (self.dir / name).open("a" if append else "w", newline="", buffering=1)
        if not append:
            csv.writer(fh).writerow(columns)
        return fh

    def log_sizes(self) -> dict[str, int]:
        """The bytes written so far to each append-only log (all of them on disk: the logs
        are line-buffered)."""
        return {STOP_LOG: self._stops_fh.tell(), REQUEST_LOG: self._requests_fh.tell()}

    def add_stop(self, s: StopEvent) -> None:
        t0 = time.perf_counter()
        self._stops.writerow(stop_fields(s))
        self.io_seconds += time.perf_counter() - t0

    def add_request_event(self, e: RequestEvent) -> None:
        t0 = time.perf_counter()
        self._requests.writerow(request_log_fields(e))
        self.io_seconds += time.perf_counter() - t0

    def close(self) -> None:
        """Close both logs (safe to call twice, and after a write failed)."""
        for fh in (self._stops_fh, self._requests_fh):
            try:
                fh.close()
            except OSError as exc:  # e.g. a full disk: the buffered tail is lost, say so
                log.warning("could not close %s: %s", fh.name, exc)

    def write(
        self,
        *,
        records: Iterable[RequestRecord],
        stops: Sequence[StopEvent],
        odometers: dict[str, float],
        stats: RunStats,
        extra: dict[str, Any] | None = None,
        fleet_ids: frozenset[str] = frozenset(),
        stopped: StopReason | None = None,
    ) -> tuple[Kpis, pd.DataFrame, pd.DataFrame]:
        """Close the logs; write ``requests.csv``, ``vehicle_odometers.csv`` and
        ``kpis.json``; return the typed KPIs and the two tables. ``extra`` adds sections
        (live travel times, background demand) to the KPIs, ``stopped`` one more."""
        t0 = time.perf_counter()
        self.close()
        requests = requests_frame(records, self.params)
        requests.to_csv(self.dir / "requests.csv", index=False)
        pd.DataFrame({"vehicle": list(odometers), "odometer": list(odometers.values())}).to_csv(
            self.dir / "vehicle_odometers.csv", index=False
        )
        table = stops_frame(stops)
        sections = dict(extra or {})
        if stopped is not None:
            sections["stopped"] = stopped.to_json()
        kpis = self._kpis(requests, table, odometers, stats, fleet_ids).with_sections(**sections)
        (self.dir / "kpis.json").write_text(kpis.to_json())
        self.io_seconds += time.perf_counter() - t0
        return kpis, requests, table

    def _kpis(
        self,
        requests: pd.DataFrame,
        stops: pd.DataFrame,
        odometers: dict[str, float],
        stats: RunStats,
        fleet_ids: frozenset[str],
    ) -> Kpis:
        """The one call into :mod:`prebook_sumo.results.kpi`."""
        cfg = self.cfg
        info = RunInfo(
            fleet_size=cfg.fleet.size,
            start=cfg.simulation.start,
            end=cfg.simulation.end,
            wall_seconds=stats.wall_seconds,
            sumo_seconds=stats.sumo_seconds,
            operator_seconds=stats.operator_seconds,
            batches=stats.batches,
            teleports=stats.teleports,
            repositionings=stats.repositionings,
            suboptimal_batches=stats.suboptimal_batches,
            suboptimal_offline_windows=stats.suboptimal_offline_windows,
            push_errors=stats.push_errors,
            interrupted=stats.interrupted,
            step_length=cfg.simulation.step_length,
        )
        edgedata = run_xml(self.dir, EDGEDATA_ALL)
        traffic = read_edge_traffic(edgedata) if edgedata.is_file() else None
        kpis = compute(requests, stops, odometers, self.params, info, traffic=traffic)
        tripinfo = self.dir / "tripinfo.xml"
        if cfg.background.file is not None and tripinfo.is_file():
            fleet = set(fleet_ids) | set(odometers) | set(stops["vehicle"].astype(str))
            since = cfg.simulation.start  # not the cars of a background warm-up
            kpis = kpis.with_background_trips(read_background_trips(tripinfo, fleet, since))
        return kpis


def read_stops(path: Path) -> pd.DataFrame:
    return pd.read_csv(
        path,
        dtype={"boarded": str, "alighted": str},
        keep_default_na=False,
        na_values={"plan_time": ["nan"], "planned_arrival": ["nan"]},
    )
