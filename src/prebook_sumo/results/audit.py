"""Audit of a finished run folder: does every promise and constraint hold in SUMO?

Pure checks over the outputs (``requests.csv``, ``vehicle_stops.csv``,
``vehicle_odometers.csv``, ``tripinfo.xml``, ``config.resolved.yaml``), so they also work
on runs of SUMO's own dispatchers and on runs made elsewhere. Tolerances are stated
where they are used: time checks allow ``TIME_STEPS`` SUMO steps because SUMO reports
arrivals and releases vehicles on whole steps.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from collections import defaultdict
from dataclasses import dataclass, field
from pathlib import Path

import pandas as pd
import yaml

from prebook_sumo.errors import PrebookSumoError
from prebook_sumo.results.writers import read_stops

TIME_STEPS = 2  # allowed timing slack, in SUMO steps
ODOMETER_REL_TOL = 0.01
ODOMETER_ROUNDING = 0.01  # m: vehicle_stops.csv writes odometers to 0.01 m (a reading can round up)


@dataclass
class AuditReport:
    """``violations``: integrity failures (lost customers, inconsistent accounting, early
    pick-ups, over capacity, km mismatch) — a correct run has none. ``promise_breaks``:
    customers picked up after their window or riding longer than the detour limit. The
    planner only accepts schedules that keep every promise, so on a net where SUMO's times
    follow the plan (the demo) there are none; where real traffic (e.g. traffic lights)
    makes SUMO slower than planned they measure how often promises break, and ``strict``
    counts them as failures."""

    run_dir: Path
    violations: list[str] = field(default_factory=list)
    promise_breaks: list[str] = field(default_factory=list)
    checked: dict[str, int] = field(default_factory=dict)

    @property
    def ok(self) -> bool:
        return not self.violations

    @property
    def strict_ok(self) -> bool:
        return not self.violations and not self.promise_breaks

    def summary(self, *, strict: bool = False) -> str:
        passed = self.strict_ok if strict else self.ok
        head = f"audit of {self.run_dir}: {'PASSED' if passed else 'FAILED'}"
        lines = [head] + [f"  checked {k}: {v}" for k, v in self.checked.items()]
        lines += [f"  VIOLATION: {v}" for v in self.violations[:30]]
        if len(self.violations) > 30:
            lines.append(f"  ... and {len(self.violations) - 30} more")
        if self.promise_breaks:
            served = max(self.checked.get("served", 0), 1)
            lines.append(
                f"  promises broken by real traffic: {len(self.promise_breaks)} "
                f"({len(self.promise_breaks) / served:.1%} of served); e.g."
            )
            lines += [f"    {v}" for v in self.promise_breaks[:5]]
        else:
            lines.append("  every promise kept (pick-up windows and detour limits)")
        return "\n".join(lines)


def audit_run(run_dir: Path) -> AuditReport:
    run_dir = Path(run_dir)
    for name in ("requests.csv", "vehicle_stops.csv", "config.resolved.yaml"):
        if not (run_dir / name).is_file():
            raise PrebookSumoError(f"{run_dir} is not a complete run folder: {name} is missing")
    cfg = yaml.safe_load((run_dir / "config.resolved.yaml").read_text())
    max_wait = float(cfg["service"]["max_wait"])
    max_detour = float(cfg["service"]["max_detour"])
    boarding = float(cfg["service"]["boarding_time"])
    capacity = int(cfg["fleet"]["capacity"])
    tol = TIME_STEPS * float(cfg["simulation"]["step_length"])
    req = pd.read_csv(
        run_dir / "requests.csv",
        dtype={"id": str, "vehicle": str},
        keep_default_na=False,
        na_values=["", "nan", "NaN"],
    )
    stops = read_stops(run_dir / "vehicle_stops.csv")
    rep = AuditReport(run_dir)
    v = rep.violations

    # every request ends in exactly one status
    dup = req["id"][req["id"].duplicated()].tolist()
    if dup:
        v.append(f"request ids appear more than once: {dup[:5]}")
    bad = req[~req["status"].isin(["served", "rejected", "unfinished"])]
    for _, r in bad.iterrows():
        v.append(f"request {r['id']} has status {r['status']!r}")
    rep.checked["requests"] = len(req)

    served = req[req["status"] == "served"]
    for _, r in served.iterrows():
        if math.isnan(r["pickup_time"]) or math.isnan(r["dropoff_time"]):
            v.append(f"served request {r['id']} lacks pick-up or drop-off time")
            continue
        if r["pickup_time"] < r["earliest_pickup"] - 1e-6:
            v.append(f"request {r['id']} picked up at {r['pickup_time']} before t_e {r['earliest_pickup']}")
        if r["pickup_time"] > r["earliest_pickup"] + max_wait + tol:
            rep.promise_breaks.append(
                f"request {r['id']} picked up at {r['pickup_time']}, after t_e + max wait "
                f"{r['earliest_pickup'] + max_wait} (+{tol:g} s tolerance)"
            )
        limit = (1 + max_detour) * r["direct_time"] + boarding + tol
        if r["in_vehicle_time"] > limit:
            rep.promise_breaks.append(
                f"request {r['id']} rode {r['in_vehicle_time']:.1f} s > limit {limit:.1f} s "
                f"(detour {r['detour_ratio']:.3f} > {max_detour}, tolerance {tol:g} s)"
            )
    rep.checked["served"] = len(served)
    unfinished = req[req["status"] == "unfinished"]
    if len(unfinished) and not _interrupted(run_dir):
        v.append(
            f"{len(unfinished)} accepted or unanswered request(s) never finished, e.g. "
            f"{unfinished['id'].head(5).tolist()} (raise simulation.drain?)"
        )
    rejected = req[req["status"] == "rejected"]
    if rejected["pickup_time"].notna().any():
        v.append("a rejected request has a pick-up time")

    # the stop log: occupancy, boarding/alighting consistency
    boarded_at: dict[str, tuple[str, float, float]] = {}
    alighted_at: dict[str, tuple[str, float, float]] = {}
    for vid, vs in stops.groupby("vehicle"):
        occ = 0
        for _, s in vs.sort_values(["arrival", "departure"]).iterrows():
            b = [x for x in str(s["boarded"]).split(";") if x]
            a = [x for x in str(s["alighted"]).split(";") if x]
            occ += len(b) - len(a)
            if occ != int(s["occupancy_after"]):
                v.append(f"vehicle {vid} at {s['arrival']}: occupancy {s['occupancy_after']} != log {occ}")
                occ = int(s["occupancy_after"])
            if not 0 <= occ <= capacity:
                v.append(f"vehicle {vid} at {s['arrival']}: occupancy {occ} outside 0..{capacity}")
            for rid in b:
                if rid in boarded_at:
                    v.append(f"request {rid} boarded twice")
                boarded_at[rid] = (str(vid), float(s["arrival"]), float(s["departure"]))
            for rid in a:
                if rid in alighted_at:
                    v.append(f"request {rid} alighted twice")
                alighted_at[rid] = (str(vid), float(s["arrival"]), float(s["departure"]))
    rep.checked["stops"] = len(stops)
    for _, r in served.iterrows():
        rid = r["id"]
        if rid not in boarded_at or rid not in alighted_at:
            v.append(f"served request {rid} has no boarding or alighting stop")
            continue
        (vb, arr_b, dep_b), (va, arr_a, _) = boarded_at[rid], alighted_at[rid]
        if vb != va or vb != r["vehicle"]:
            v.append(f"request {rid}: boarded {vb}, alighted {va}, recorded vehicle {r['vehicle']}")
        if not arr_b - 1e-6 <= r["pickup_time"] <= dep_b + 1e-6:
            v.append(f"request {rid}: pick-up time {r['pickup_time']} outside its stop [{arr_b}, {dep_b}]")
        if arr_a < dep_b:
            v.append(f"request {rid}: alighted before its boarding stop ended")
    for rid in set(boarded_at) - set(served["id"]) - set(unfinished["id"]):
        v.append(f"request {rid} boarded but is neither served nor unfinished")

    # fleet km: SUMO's tripinfo vs our odometer readings vs the stop log
    odo_file = run_dir / "vehicle_odometers.csv"
    if odo_file.is_file():
        odo = pd.read_csv(odo_file).set_index("vehicle")["odometer"].to_dict()
        last = stops.groupby("vehicle")["odometer"].max().to_dict()
        for vid, d in last.items():
            if vid in odo and d > odo[vid] + ODOMETER_ROUNDING:
                v.append(
                    f"vehicle {vid}: stop log odometer {d:.1f} m beyond its final odometer {odo[vid]:.1f} m"
                )
        trip_km = _tripinfo_km(run_dir / "tripinfo.xml", set(odo) | set(stops["vehicle"].astype(str)))
        if trip_km is not None:
            ours = sum(odo.values()) / 1000
            if abs(ours - trip_km) > ODOMETER_REL_TOL * max(trip_km, 1e-9):
                v.append(f"fleet km: odometers {ours:.2f} km vs SUMO tripinfo {trip_km:.2f} km")
            rep.checked["fleet_km_tripinfo"] = round(trip_km, 3)
    return rep


def _interrupted(run_dir: Path) -> bool:
    import json

    k = run_dir / "kpis.json"
    return k.is_file() and bool(json.loads(k.read_text()).get("interrupted"))


def _tripinfo_km(path: Path, fleet: set[str]) -> float | None:
    """The fleet's km by SUMO's tripinfo (background cars in the same file are not ours)."""
    if not path.is_file():
        return None
    total = 0.0
    seen: dict[str, float] = defaultdict(float)
    for _, el in ET.iterparse(path):
        if el.tag == "tripinfo":
            vid = el.get("id", "")
            if vid in fleet:
                seen[vid] = float(el.get("routeLength", 0) or 0)
            el.clear()
    total = sum(seen.values())
    return total / 1000
