"""KPIs: pure functions over a run's tables (requests.csv, vehicle_stops.csv) and
SUMO's odometers / edgeData. No simulation state: a finished run folder is enough, so
the same code serves runs of our operator and of SUMO's own dispatchers.

Definitions (all in ``kpis.json``):

* wait = pick-up time - earliest pick-up; detour = (in-vehicle time - boarding) /
  direct time - 1 (the promise is detour <= max_detour);
* fleet km from SUMO's odometers; empty/occupied km split by the occupancy after each
  stop between consecutive stops;
* relative saved distance = (sum of direct km of served - fleet km) / sum of direct km;
* objective (realized) = c_dis * fleet km + c_vot * sum(drop-off - t_e) - P * |served| [€];
* break-even fare f_be [€/km] from C_v * |V| * (simulated days) + c_d * fleet km =
  f_be * sum of direct km of served (C_v = 25 €/vehicle/day, c_d = 0.25 €/km);
* promises kept = share of accepted customers picked up within [t_e, t_e + max_wait]
  (one SUMO step of tolerance); lateness = how far beyond;
* ETA error = (realized - planned arrival) / (planned arrival - plan time) at every
  stop, planned at the last plan update before the arrival.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from prebook_sumo.model import ServiceParams

VEHICLE_COST_PER_DAY = 25.0
DISTANCE_COST_PER_KM = 0.25
STEP_TOLERANCE = 1.0


@dataclass(frozen=True)
class RunInfo:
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
    push_errors: int = 0
    interrupted: bool = False


def _stats(values: pd.Series) -> dict[str, float | None]:
    v = values.dropna().to_numpy(dtype=float)
    if not len(v):
        return {"mean": None, "median": None, "p90": None, "max": None}
    return {
        "mean": float(np.mean(v)),
        "median": float(np.median(v)),
        "p90": float(np.percentile(v, 90)),
        "max": float(np.max(v)),
    }


def distance_split(stops: pd.DataFrame, odometers: dict[str, float]) -> dict[str, float]:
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
    return {"total": (empty + occupied) / 1000, "empty": empty / 1000, "occupied": occupied / 1000}


def edge_traffic(edgedata: Path, top: int = 10) -> dict[str, Any]:
    """All vehicles' km on the network and the busiest edges (by vehicles entered) from
    SUMO's edgeData."""
    entered: dict[str, float] = {}  # junction-internal lanes are folded out of the ranking
    vkm = 0.0
    for _, el in ET.iterparse(edgedata):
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
    return {"all_vehicles_km": vkm, "busiest_edges": [{"edge": e, "entered": n} for e, n in busiest]}


def background_trips(tripinfo: Path, fleet: set[str]) -> dict[str, Any]:
    """What the cars that are not ours did, from SUMO's tripinfo (unfinished ones are
    written with ``arrival`` -1 at the end of the run)."""
    n = done = 0
    km = duration = time_loss = depart_delay = 0.0
    for _, el in ET.iterparse(tripinfo):
        if el.tag == "tripinfo" and el.get("id", "") not in fleet:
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
    return {
        "inserted": n,
        "arrived": done,
        "km": km,
        "mean_duration_s": duration / done if done else None,
        "mean_time_loss_s": time_loss / done if done else None,
        "mean_depart_delay_s": depart_delay / n if n else None,
    }


def compute_kpis(
    requests: pd.DataFrame,
    stops: pd.DataFrame,
    odometers: dict[str, float],
    params: ServiceParams,
    info: RunInfo,
    *,
    edgedata: Path | None = None,
) -> dict[str, Any]:
    out: dict[str, Any] = {}
    served = requests[requests["status"] == "served"]
    by_kind: dict[str, Any] = {}
    for kind in ("on_demand", "prebooked"):
        k = requests[requests["kind"] == kind]
        ks = k[k["status"] == "served"]
        by_kind[kind] = {
            "requests": len(k),
            "served": int((k["status"] == "served").sum()),
            "rejected": int((k["status"] == "rejected").sum()),
            "unfinished": int((k["status"] == "unfinished").sum()),
            "service_rate": float((k["status"] == "served").mean()) if len(k) else None,
            "wait_s": _stats(ks["wait"]),
            "detour": _stats(ks["detour_ratio"]),
        }
    out["requests"] = len(requests)
    out["served"] = len(served)
    out["rejected"] = int((requests["status"] == "rejected").sum())
    out["unfinished"] = int((requests["status"] == "unfinished").sum())
    out["by_kind"] = by_kind
    out["wait_s"] = _stats(served["wait"])
    out["detour"] = _stats(served["detour_ratio"])

    km = distance_split(stops, odometers)
    direct_km = float(served["direct_distance"].sum()) / 1000
    out["fleet_km"] = km
    out["direct_km_served"] = direct_km
    out["relative_saved_distance"] = (direct_km - km["total"]) / direct_km if direct_km > 0 else None
    lateness_sum = float((served["dropoff_time"] - served["earliest_pickup"]).sum())
    out["objective_eur"] = (
        params.c_dis_per_km * km["total"] + params.c_vot_per_s * lateness_sum - params.penalty * len(served)
    )
    days = (info.end - info.start) / 86400
    out["break_even_fare_eur_per_km"] = (
        (VEHICLE_COST_PER_DAY * info.fleet_size * days + DISTANCE_COST_PER_KM * km["total"]) / direct_km
        if direct_km > 0
        else None
    )

    picked = requests[requests["pickup_time"].notna()]
    late = picked["pickup_time"] - picked["latest_pickup"]
    early = picked["earliest_pickup"] - picked["pickup_time"]
    kept = (late <= STEP_TOLERANCE) & (early <= 1e-6)
    out["promises"] = {
        "picked_up": len(picked),
        "kept_share": float(kept.mean()) if len(picked) else None,
        "late_pickups": int((late > STEP_TOLERANCE).sum()),
        "lateness_s": _stats(late[late > STEP_TOLERANCE]),
        "detour_violations": int((served["detour_ratio"] > params.max_detour + 1e-6).sum()),
        "by_kind": {
            kind: {
                "picked_up": int((picked["kind"] == kind).sum()),
                "kept_share": float(kept[picked["kind"] == kind].mean())
                if (picked["kind"] == kind).any()
                else None,
            }
            for kind in ("on_demand", "prebooked")
        },
    }

    planned = stops.dropna(subset=["planned_arrival", "plan_time"])
    horizon = planned["planned_arrival"] - planned["plan_time"]
    ok = horizon > 1.0
    rel = (planned["arrival"][ok] - planned["planned_arrival"][ok]) / horizon[ok]
    out["eta_error"] = {
        "stops": int(ok.sum()),
        "relative_median": float(rel.median()) if len(rel) else None,
        "relative_abs_median": float(rel.abs().median()) if len(rel) else None,
        "relative_abs_p90": float(rel.abs().quantile(0.9)) if len(rel) else None,
        "seconds_median": float((planned["arrival"] - planned["planned_arrival"]).median())
        if len(planned)
        else None,
    }
    out["fleet"] = {
        "size": info.fleet_size,
        "teleports": info.teleports,
        "sumo_plan_refusals": info.push_errors,
        "repositionings": info.repositionings,
    }
    hours = (info.end - info.start) / 3600
    out["wall_seconds"] = {
        "total": info.wall_seconds,
        "sumo": info.sumo_seconds,
        "operator": info.operator_seconds,
        "per_simulated_hour": info.wall_seconds / hours if hours > 0 else None,
        "operator_batches": info.batches,
        # batches whose solver stopped at its time limit: their result can depend on load
        "suboptimal_batches": info.suboptimal_batches,
    }
    if edgedata is not None:
        traffic = edge_traffic(edgedata)
        traffic["fleet_share_of_vkt"] = (
            km["total"] / traffic["all_vehicles_km"] if traffic["all_vehicles_km"] > 0 else None
        )
        # everything that is not the fleet: background traffic (0 without it)
        traffic["background_km"] = max(0.0, traffic["all_vehicles_km"] - km["total"])
        out["traffic"] = traffic
    out["interrupted"] = info.interrupted
    return _clean(out)


def _clean(o: Any) -> Any:
    if isinstance(o, dict):
        return {k: _clean(v) for k, v in o.items()}
    if isinstance(o, list):
        return [_clean(v) for v in o]
    if isinstance(o, float) and not math.isfinite(o):
        return None
    if isinstance(o, np.generic):
        return _clean(o.item())
    return o
