"""KPIs: pure functions over a run's tables (requests, stops), SUMO's odometers and
edgeData. No simulation state: a finished run folder is enough, so the same code serves
runs of our operator and of SUMO's own dispatchers.

:func:`compute` gives typed :class:`~prebook_sumo.results.kpi_types.Kpis`;
``kpis.to_json()`` is ``kpis.json``. Definitions:

* wait = pick-up time - earliest pick-up; detour = (in-vehicle time - boarding) /
  direct time - 1;
* fleet km from SUMO's odometers; empty/occupied km split by the occupancy after each
  stop between consecutive stops;
* relative saved distance = (sum of direct km of served - fleet km) / sum of direct km;
* objective (realized) = c_dis * fleet km + c_vot * sum(drop-off - t_e) - P * |served| [€];
* break-even fare f_be [€/km] from C_v * |V| * (simulated days) + c_d * fleet km =
  f_be * sum of direct km of served (C_v = 25 €/vehicle/day, c_d = 0.25 €/km);
* promises: judged by :func:`prebook_sumo.results.promises.judge`, the same judgement
  the audit uses (tolerance: two SUMO steps of ``step_length``). ``kept_share`` = share
  of picked-up customers picked up within [t_e, t_e + max_wait] and riding within the
  detour limit; lateness = how far beyond the window the late ones were;
* ETA error = (realized - planned arrival) / (planned arrival - plan time) at every
  stop, planned at the last plan update before the arrival.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from prebook_sumo.model import ServiceParams
from prebook_sumo.results.kpi_types import (
    BackgroundTrips,
    BusyEdge,
    EdgeTraffic,
    EtaError,
    FleetKm,
    FleetKpis,
    KindKpis,
    KindPromises,
    Kpis,
    PerKind,
    PromiseKpis,
    Stats,
    Traffic,
    WallSeconds,
    plain,
)
from prebook_sumo.results.promises import PromiseRules, judge
from prebook_sumo.results.run_files import open_xml

VEHICLE_COST_PER_DAY = 25.0
DISTANCE_COST_PER_KM = 0.25
ETA_MIN_HORIZON = 1.0  # s: stops planned less than this ahead say nothing about the ETA
KINDS = ("on_demand", "prebooked")


@dataclass(frozen=True)
class RunInfo:
    """What the KPIs need to know about the run beyond its tables. ``step_length`` [s]
    sets the promise tolerance (pass ``cfg.simulation.step_length``)."""

    fleet_size: int
    start: float
    end: float
    wall_seconds: float = math.nan
    sumo_seconds: float = math.nan
    operator_seconds: float = math.nan
    batches: int = 0
    teleports: int = 0
    repositionings: int = 0
    suboptimal_batches: int = 0
    suboptimal_offline_windows: int = 0
    push_errors: int = 0
    interrupted: bool = False
    step_length: float = 1.0


def _stats(values: pd.Series) -> Stats:
    v = values.dropna().to_numpy(dtype=float)
    if not len(v):
        return Stats()
    return Stats(
        mean=float(np.mean(v)),
        median=float(np.median(v)),
        p90=float(np.percentile(v, 90)),
        max=float(np.max(v)),
    )


def _count_if_any(hits: pd.Series) -> int | None:
    """How many are true; None (the key left out of kpis.json) when none is."""
    n = int(hits.sum())
    return n if n else None


def _finite(x: float) -> float | None:
    return x if math.isfinite(x) else None


def distance_split(stops: pd.DataFrame, odometers: Mapping[str, float]) -> dict[str, float]:
    """Fleet km total, empty and occupied, from the odometer at every stop arrival."""
    km = fleet_km(stops, odometers)
    return {"total": km.total, "empty": km.empty, "occupied": km.occupied}


def fleet_km(stops: pd.DataFrame, odometers: Mapping[str, float]) -> FleetKm:
    """Fleet km total, empty and occupied, from the odometer at every stop arrival."""
    empty = occupied = 0.0
    for vid, total in odometers.items():
        vs = stops[stops["vehicle"] == vid].sort_values("arrival")
        prev_odo, prev_occ = 0.0, 0
        for odo, occ in zip(vs["odometer"].astype(float), vs["occupancy_after"].astype(int), strict=True):
            seg = max(0.0, odo - prev_odo)
            if prev_occ > 0:
                occupied += seg
            else:
                empty += seg
            prev_odo, prev_occ = odo, occ
        seg = max(0.0, total - prev_odo)
        if prev_occ > 0:
            occupied += seg
        else:
            empty += seg
    return FleetKm(total=(empty + occupied) / 1000, empty=empty / 1000, occupied=occupied / 1000)


def read_edge_traffic(edgedata: Path, top: int = 10) -> EdgeTraffic:
    """All vehicles' km on the network and the busiest edges (by vehicles entered) from
    SUMO's edgeData (gzip or plain XML)."""
    entered: dict[str, float] = {}  # junction-internal lanes are folded out of the ranking
    vkm = 0.0
    with open_xml(edgedata) as fh:
        for _, el in ET.iterparse(fh):
            if el.tag == "edge":
                eid = el.get("id", "")
                if not eid.startswith(":"):
                    entered[eid] = entered.get(eid, 0.0) + float(el.get("entered", 0) or 0)
                if el.get("distance") is not None:  # driven metres (SUMO >= 1.20)
                    vkm += float(el.get("distance") or 0) / 1000
                else:
                    vkm += float(el.get("speed", 0) or 0) * float(el.get("sampledSeconds", 0) or 0) / 1000
                el.clear()
    busiest = sorted(entered.items(), key=lambda kv: -kv[1])[:top]
    return EdgeTraffic(vkm, tuple(BusyEdge(e, n) for e, n in busiest))


def edge_traffic(edgedata: Path, top: int = 10) -> dict[str, Any]:
    """:func:`read_edge_traffic` as a plain dict."""
    return dict(plain(read_edge_traffic(edgedata, top)))


def read_background_trips(tripinfo: Path, fleet: set[str], since: float = -math.inf) -> BackgroundTrips:
    """What the cars that are not ours and departed at ``since`` or later did, from SUMO's
    tripinfo (unfinished ones are written with ``arrival`` -1 at the end of the run; cars of
    a background warm-up depart before the simulated window)."""
    n = done = 0
    km = duration = time_loss = depart_delay = 0.0
    for _, el in ET.iterparse(tripinfo):
        if el.tag == "tripinfo" and el.get("id", "") not in fleet:
            if float(el.get("depart", 0) or 0) < since:
                el.clear()
                continue
            n += 1
            km += float(el.get("routeLength", 0) or 0) / 1000
            depart_delay += float(el.get("departDelay", 0) or 0)
            if float(el.get("arrival", -1) or -1) >= 0:
                done += 1
                duration += float(el.get("duration", 0) or 0)
                time_loss += float(el.get("timeLoss", 0) or 0)
            el.clear()
        elif el.tag == "tripinfo":
            el.clear()
    return BackgroundTrips(
        inserted=n,
        arrived=done,
        km=km,
        mean_duration_s=duration / done if done else None,
        mean_time_loss_s=time_loss / done if done else None,
        mean_depart_delay_s=depart_delay / n if n else None,
    )


def background_trips(tripinfo: Path, fleet: set[str]) -> dict[str, Any]:
    """:func:`read_background_trips` as a plain dict (the ``background_trips`` section)."""
    return dict(plain(read_background_trips(tripinfo, fleet)))


def compute(
    requests: pd.DataFrame,
    stops: pd.DataFrame,
    odometers: Mapping[str, float],
    params: ServiceParams,
    info: RunInfo,
    *,
    traffic: EdgeTraffic | None = None,
) -> Kpis:
    """All KPIs of a run from its tables (the columns of ``requests.csv`` and
    ``vehicle_stops.csv``, with the values as written there), the final odometers [m]
    and, if SUMO wrote edgeData, its :func:`read_edge_traffic`. Pure."""
    status = requests["status"]
    served = requests[status == "served"]
    km = fleet_km(stops, odometers)
    direct_km = float(served["direct_distance"].sum()) / 1000
    lateness_sum = float((served["dropoff_time"] - served["earliest_pickup"]).sum())
    days = (info.end - info.start) / 86400
    return Kpis(
        requests=len(requests),
        served=len(served),
        rejected=int((status == "rejected").sum()),
        unfinished=int((status == "unfinished").sum()),
        by_kind=PerKind(*(_kind_kpis(requests[requests["kind"] == kind]) for kind in KINDS)),
        wait=_stats(served["wait"]),
        detour=_stats(served["detour_ratio"]),
        fleet_km=km,
        direct_km_served=direct_km,
        relative_saved_distance=(direct_km - km.total) / direct_km if direct_km > 0 else None,
        objective_eur=_finite(
            params.c_dis_per_km * km.total + params.c_vot_per_s * lateness_sum - params.penalty * len(served)
        ),
        break_even_fare_eur_per_km=(
            (VEHICLE_COST_PER_DAY * info.fleet_size * days + DISTANCE_COST_PER_KM * km.total) / direct_km
            if direct_km > 0
            else None
        ),
        promises=promise_kpis(requests, PromiseRules.of(params, info.step_length)),
        eta_error=eta_error(stops),
        fleet=FleetKpis(
            size=info.fleet_size,
            teleports=info.teleports,
            sumo_plan_refusals=info.push_errors,
            repositionings=info.repositionings,
        ),
        wall_seconds=_wall_seconds(info),
        traffic=_traffic(traffic, km) if traffic is not None else None,
        interrupted=info.interrupted,
        lost_vehicle=_count_if_any(status == "lost_vehicle"),
    )


def _kind_kpis(k: pd.DataFrame) -> KindKpis:
    ks = k[k["status"] == "served"]
    return KindKpis(
        requests=len(k),
        served=int((k["status"] == "served").sum()),
        rejected=int((k["status"] == "rejected").sum()),
        unfinished=int((k["status"] == "unfinished").sum()),
        service_rate=float((k["status"] == "served").mean()) if len(k) else None,
        wait=_stats(ks["wait"]),
        detour=_stats(ks["detour_ratio"]),
        lost_vehicle=_count_if_any(k["status"] == "lost_vehicle"),
    )


def promise_kpis(requests: pd.DataFrame, rules: PromiseRules) -> PromiseKpis:
    """The ``promises`` section, from the judgement the audit uses too."""
    j = judge(requests, rules)
    kinds = j.picked["kind"]
    return PromiseKpis(
        picked_up=len(j.picked),
        kept_share=j.kept_share(),
        late_pickups=int(j.late.sum()),
        lateness=_stats(j.lateness[j.late]),
        detour_violations=int(j.detour_over.sum()),
        by_kind=PerKind(*(KindPromises(int((kinds == kind).sum()), j.kept_share(kind)) for kind in KINDS)),
        lost_vehicle=_count_if_any(j.lost_vehicle),
    )


def eta_error(stops: pd.DataFrame) -> EtaError:
    planned = stops.dropna(subset=["planned_arrival", "plan_time"])
    horizon = planned["planned_arrival"] - planned["plan_time"]
    ok = horizon > ETA_MIN_HORIZON
    rel = (planned["arrival"][ok] - planned["planned_arrival"][ok]) / horizon[ok]
    return EtaError(
        stops=int(ok.sum()),
        relative_median=float(rel.median()) if len(rel) else None,
        relative_abs_median=float(rel.abs().median()) if len(rel) else None,
        relative_abs_p90=float(rel.abs().quantile(0.9)) if len(rel) else None,
        seconds_median=(
            float((planned["arrival"] - planned["planned_arrival"]).median()) if len(planned) else None
        ),
    )


def _wall_seconds(info: RunInfo) -> WallSeconds:
    hours = (info.end - info.start) / 3600
    return WallSeconds(
        total=_finite(info.wall_seconds),
        sumo=_finite(info.sumo_seconds),
        operator=_finite(info.operator_seconds),
        per_simulated_hour=_finite(info.wall_seconds / hours) if hours > 0 else None,
        operator_batches=info.batches,
        suboptimal_batches=info.suboptimal_batches,
        suboptimal_offline_windows=info.suboptimal_offline_windows,
    )


def _traffic(edges: EdgeTraffic, km: FleetKm) -> Traffic:
    return Traffic(
        all_vehicles_km=edges.all_vehicles_km,
        busiest_edges=edges.busiest_edges,
        fleet_share_of_vkt=km.total / edges.all_vehicles_km if edges.all_vehicles_km > 0 else None,
        background_km=max(0.0, edges.all_vehicles_km - km.total),
    )


def compute_kpis(
    requests: pd.DataFrame,
    stops: pd.DataFrame,
    odometers: dict[str, float],
    params: ServiceParams,
    info: RunInfo,
    *,
    edgedata: Path | None = None,
) -> dict[str, Any]:
    """:func:`compute` as the plain ``kpis.json`` dict, reading ``edgedata`` if given
    (the entry point of :class:`~prebook_sumo.results.writers.RunOutputs` today)."""
    traffic = read_edge_traffic(edgedata) if edgedata is not None else None
    return compute(requests, stops, odometers, params, info, traffic=traffic).to_dict()
