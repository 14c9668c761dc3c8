"""Audit of a finished run folder: does every promise and constraint hold in SUMO?

Pure checks over the outputs (``requests.csv``, ``vehicle_stops.csv``, ``kpis.json``,
``vehicle_odometers.csv``, ``tripinfo.xml``, ``config.resolved.yaml``), so they also work
on runs of SUMO's own dispatchers and on runs made elsewhere. A damaged folder is refused
with one :class:`~prebook_sumo.errors.RunFolderError` naming the file (:mod:`run_files`).

Findings come in two families:

* **integrity** (:attr:`Check.integrity`): a customer lost, a customer in two states, an
  occupancy over capacity, a pick-up before ``t_e``, a stop log that disagrees with the
  requests, fleet km that do not add up. A correct run has none; any fails the audit.
* **promises broken by traffic**: late pick-ups and detours over the limit, judged by
  :func:`prebook_sumo.results.promises.judge` exactly as ``kpis.json`` judges them (same
  tolerance of two SUMO steps), and customers whose vehicle vanished from SUMO (status
  ``lost_vehicle``: accounted for, but not served). The planner only accepts schedules
  that keep every promise, so they appear where SUMO's traffic differs from the plan
  (traffic lights, jams, a closed lane, a vehicle SUMO removed); they fail the audit only
  when it is ``strict``. A detour says whether the ride was shared: on a ride alone (no
  other stop between its pick-up and drop-off) no pooling made it long, the drive itself
  did (e.g. 19 of 19 on the signalled Manhattan morning peak).
"""

from __future__ import annotations

import math
from collections import Counter
from collections.abc import Mapping
from dataclasses import dataclass, field
from enum import Enum
from pathlib import Path

import numpy as np
import pandas as pd

from prebook_sumo.errors import RunFolderError
from prebook_sumo.results import run_files
from prebook_sumo.results.promises import ROUNDING, TOLERANCE_STEPS, PromiseRules, judge
from prebook_sumo.results.run_files import AuditSettings

ODOMETER_REL_TOL = 0.01
ODOMETER_ROUNDING = 0.01  # m: vehicle_stops.csv writes odometers to 0.01 m (a reading can round up)
STATUSES = ("served", "rejected", "unfinished", "lost_vehicle")
SHOWN = 30  # findings of one family listed in the summary


class Check(Enum):
    """What a finding is about."""

    LOST = "customer lost"
    TWO_STATES = "customer in two states"
    EARLY_PICKUP = "picked up before t_e"
    OCCUPANCY = "occupancy"
    RECORD = "inconsistent record"
    STOP_LOG = "stop log disagrees with requests"
    FLEET_KM = "fleet km"
    LATE_PICKUP = "late pick-up"
    DETOUR_OVER = "detour over limit"
    LOST_VEHICLE = "vehicle lost in traffic"

    @property
    def integrity(self) -> bool:
        """True for integrity violations, False for promises broken by traffic."""
        return self not in (Check.LATE_PICKUP, Check.DETOUR_OVER, Check.LOST_VEHICLE)


@dataclass(frozen=True)
class Finding:
    """One finding; ``subject``: the request (or vehicle) it is about, "" for several."""

    check: Check
    message: str
    subject: str = ""
    # a detour over the limit: whether the vehicle stopped for anyone else during the ride
    # (False: the customer rode alone, so the direct drive itself outran the limit)
    shared: bool | None = None


@dataclass(frozen=True)
class AuditReport:
    """The findings of one audit. ``kept_share``: the share of picked-up customers whose
    promises held (the same number as ``kpis.json`` ``promises.kept_share``)."""

    run_dir: Path
    findings: tuple[Finding, ...] = ()
    checked: Mapping[str, float] = field(default_factory=dict)
    rules: PromiseRules | None = None
    kept_share: float | None = None

    @property
    def violations(self) -> tuple[str, ...]:
        """Integrity violations (messages)."""
        return tuple(f.message for f in self.findings if f.check.integrity)

    @property
    def promise_breaks(self) -> tuple[str, ...]:
        """Promises broken by traffic (messages)."""
        return tuple(f.message for f in self.findings if not f.check.integrity)

    @property
    def ok(self) -> bool:
        return not self.violations

    @property
    def strict_ok(self) -> bool:
        return not self.findings

    def count(self, check: Check) -> int:
        return sum(f.check is check for f in self.findings)

    @property
    def detours_alone(self) -> int:
        """Detours over the limit on rides without another stop between pick-up and
        drop-off: not pooling but the drive itself (traffic, signals) made them too long."""
        return sum(f.check is Check.DETOUR_OVER and f.shared is False for f in self.findings)

    def summary(self, *, strict: bool = False) -> str:
        passed = self.strict_ok if strict else self.ok
        lines = [f"audit of {self.run_dir}: {'PASSED' if passed else 'FAILED'}"]
        lines += [f"  checked {k}: {v}" for k, v in self.checked.items()]
        lines += self._integrity_lines() + self._promise_lines(strict)
        return "\n".join(lines)

    def _integrity_lines(self) -> list[str]:
        if self.ok:
            return [
                "  integrity: no violation (no customer lost or in two states, occupancy within "
                "capacity, nobody picked up before t_e, stop log and fleet km consistent)"
            ]
        counts = Counter(f.check.value for f in self.findings if f.check.integrity)
        lines = [
            f"  integrity: {len(self.violations)} violation(s), failing the audit: "
            + ", ".join(f"{k} {n}" for k, n in counts.items())
        ]
        lines += [f"  VIOLATION: {v}" for v in self.violations[:SHOWN]]
        if len(self.violations) > SHOWN:
            lines.append(f"  ... and {len(self.violations) - SHOWN} more")
        return lines

    def _promise_lines(self, strict: bool) -> list[str]:
        tol = (
            f"tolerance {self.rules.tolerance:g} s = {TOLERANCE_STEPS} steps of {self.rules.step_length:g} s"
            if self.rules
            else "tolerance unknown"
        )
        if not self.promise_breaks:
            return [f"  promises: every promise kept (pick-up windows and detour limits, {tol})"]
        kept = "n/a" if self.kept_share is None else f"{self.kept_share:.1%}"
        effect = "failing the audit (--strict)" if strict else "not failing the audit without --strict"
        lost = self.count(Check.LOST_VEHICLE)
        lines = [
            f"  promises broken by traffic: {self.count(Check.LATE_PICKUP)} late pick-up(s), "
            f"{self.count(Check.DETOUR_OVER)} detour(s) over the limit"
            + (f" ({self.detours_alone} on rides alone)" if self.count(Check.DETOUR_OVER) else "")
            + f" ({tol})"
            + (f", {lost} customer(s) of a vehicle SUMO removed" if lost else "")
            + f"; kept share {kept}; {effect}; e.g."
        ]
        return lines + [f"    {v}" for v in self.promise_breaks[: SHOWN if strict else 5]]


def audit_run(run_dir: Path) -> AuditReport:
    """Audit the run folder ``run_dir``; a damaged folder raises RunFolderError."""
    run_dir = Path(run_dir)
    if not run_dir.is_dir():
        raise RunFolderError(f"{run_dir}: no such run folder")
    settings = run_files.read_settings(run_dir / "config.resolved.yaml")
    requests = run_files.read_requests(run_dir / "requests.csv")
    stops = run_files.read_stop_log(run_dir / "vehicle_stops.csv")
    interrupted = bool(run_files.read_kpis(run_dir / "kpis.json").get("interrupted", False))
    odo_file, trip_file = run_dir / "vehicle_odometers.csv", run_dir / "tripinfo.xml"
    odometers = run_files.read_odometers(odo_file) if odo_file.exists() else None
    trip_km = None
    if odometers is not None and trip_file.exists():
        trip_km = run_files.tripinfo_km(trip_file, set(odometers) | set(stops["vehicle"]))
    return audit_tables(
        run_dir, requests, stops, settings, interrupted=interrupted, odometers=odometers, tripinfo_km=trip_km
    )


def audit_tables(
    run_dir: Path,
    requests: pd.DataFrame,
    stops: pd.DataFrame,
    settings: AuditSettings,
    *,
    interrupted: bool = False,
    odometers: Mapping[str, float] | None = None,
    tripinfo_km: float | None = None,
) -> AuditReport:
    """The audit over tables already read (columns and types as :mod:`run_files` gives
    them); pure. ``tripinfo_km``: the fleet's km by SUMO's tripinfo, if known."""
    rules = PromiseRules(settings.max_detour, settings.boarding_time, settings.step_length)
    served = requests[requests["status"] == "served"]
    findings = [
        *_statuses(requests, settings, interrupted),
        *_promises(requests, rules, stops),
        *_stop_log(requests, stops, settings.capacity),
    ]
    checked: dict[str, float] = {"requests": len(requests), "served": len(served), "stops": len(stops)}
    if odometers is not None:
        findings += _fleet_km(stops, odometers, tripinfo_km)
        if tripinfo_km is not None:
            checked["fleet_km_tripinfo"] = round(tripinfo_km, 3)
    return AuditReport(run_dir, tuple(findings), checked, rules, judge(requests, rules).kept_share())


def _statuses(req: pd.DataFrame, settings: AuditSettings, interrupted: bool) -> list[Finding]:
    """Every request ends in exactly one status, with the times that status implies."""
    out: list[Finding] = []
    dup = req["id"][req["id"].duplicated()].tolist()
    if dup:
        out.append(Finding(Check.TWO_STATES, f"request ids appear more than once: {dup[:5]}"))
    for rid, status in req.loc[~req["status"].isin(STATUSES), ["id", "status"]].itertuples(index=False):
        out.append(Finding(Check.TWO_STATES, f"request {rid} has status {status!r}", rid))
    window = req["latest_pickup"] - req["earliest_pickup"]
    for rid in req.loc[(window - settings.max_wait).abs() > ROUNDING, "id"].head(SHOWN):
        out.append(Finding(Check.RECORD, f"request {rid}: latest_pickup - earliest_pickup != max_wait", rid))
    served = req[req["status"] == "served"]
    for r in served.itertuples(index=False):
        if math.isnan(r.pickup_time) or math.isnan(r.dropoff_time):
            out.append(Finding(Check.RECORD, f"served request {r.id} lacks pick-up or drop-off time", r.id))
        elif r.pickup_time < r.earliest_pickup - ROUNDING:
            out.append(
                Finding(
                    Check.EARLY_PICKUP,
                    f"request {r.id} picked up at {r.pickup_time:g} before t_e {r.earliest_pickup:g}",
                    r.id,
                )
            )
    unfinished = req[req["status"] == "unfinished"]
    if len(unfinished) and not interrupted:
        out.append(
            Finding(
                Check.LOST,
                f"{len(unfinished)} accepted or unanswered request(s) never finished, e.g. "
                f"{unfinished['id'].head(5).tolist()} (raise simulation.drain?)",
            )
        )
    if req.loc[req["status"] == "rejected", "pickup_time"].notna().any():
        out.append(Finding(Check.TWO_STATES, "a rejected request has a pick-up time"))
    lost = req[req["status"] == "lost_vehicle"]
    for r in lost.itertuples(index=False):
        if not isinstance(r.vehicle, str) or not r.vehicle:
            out.append(Finding(Check.RECORD, f"request {r.id} lost its vehicle but names none", r.id))
        if not math.isnan(r.dropoff_time):
            out.append(
                Finding(Check.TWO_STATES, f"request {r.id} lost its vehicle but was dropped off", r.id)
            )
    return out


def _promises(req: pd.DataFrame, rules: PromiseRules, stops: pd.DataFrame) -> list[Finding]:
    """Promises broken by traffic, as :func:`judge` (and so kpis.json) sees them; a detour
    says whether the ride was shared (see :func:`_shared`)."""
    j = judge(req, rules)
    out: list[Finding] = []
    tol = f"+{rules.tolerance:g} s tolerance"
    for r in j.picked[j.late].itertuples(index=False):
        out.append(
            Finding(
                Check.LATE_PICKUP,
                f"request {r.id} picked up at {r.pickup_time:g}, after t_e + max wait "
                f"{r.latest_pickup:g} ({tol})",
                r.id,
            )
        )
    for r in req[req["status"] == "lost_vehicle"].itertuples(index=False):
        where = "on board" if not math.isnan(r.pickup_time) else "assigned to it"
        out.append(
            Finding(
                Check.LOST_VEHICLE, f"request {r.id}: vehicle {r.vehicle} vanished from SUMO ({where})", r.id
            )
        )
    over = j.picked[j.detour_over]
    by_vehicle = {
        vid: vs["arrival"].to_numpy()
        for vid, vs in stops[stops["vehicle"].isin(over["vehicle"])].groupby("vehicle")
    }
    for r in over.itertuples(index=False):
        limit = rules.max_ride(r.direct_time)
        shared = _shared(by_vehicle.get(r.vehicle), r.pickup_time, r.dropoff_time)
        out.append(
            Finding(
                Check.DETOUR_OVER,
                f"request {r.id} rode {r.in_vehicle_time:.1f} s > limit {limit:.1f} s "
                f"(detour {r.detour_ratio:.3f} > {rules.max_detour:g}, {tol}"
                + ("" if shared else "; rode alone")
                + ")",
                r.id,
                shared=shared,
            )
        )
    return out


def _shared(arrivals: np.ndarray | None, pickup: float, dropoff: float) -> bool:
    """Whether the vehicle arrived at any stop strictly between a ride's pick-up and
    drop-off (``arrivals``: all its stops' arrival times; its own two stops are at the ends)."""
    if arrivals is None:
        return False
    return bool(((arrivals > pickup) & (arrivals < dropoff)).any())


def _stop_log(req: pd.DataFrame, stops: pd.DataFrame, capacity: int) -> list[Finding]:
    """Occupancy, and boarding/alighting in the stop log consistent with the requests."""
    out: list[Finding] = []
    boarded_at: dict[str, tuple[str, float, float]] = {}
    alighted_at: dict[str, tuple[str, float, float]] = {}
    for vid, vs in stops.groupby("vehicle", sort=True):
        occ = 0
        for s in vs.sort_values(["arrival", "departure"]).itertuples(index=False):
            b = [x for x in s.boarded.split(";") if x]
            a = [x for x in s.alighted.split(";") if x]
            occ += len(b) - len(a)
            if occ != s.occupancy_after:
                msg = f"vehicle {vid} at {s.arrival:g}: occupancy {s.occupancy_after} != log {occ}"
                out.append(Finding(Check.OCCUPANCY, msg, str(vid)))
                occ = s.occupancy_after
            if not 0 <= occ <= capacity:
                msg = f"vehicle {vid} at {s.arrival:g}: occupancy {occ} outside 0..{capacity}"
                out.append(Finding(Check.OCCUPANCY, msg, str(vid)))
            for ids, seen, verb in ((b, boarded_at, "boarded"), (a, alighted_at, "alighted")):
                for rid in ids:
                    if rid in seen:
                        out.append(Finding(Check.TWO_STATES, f"request {rid} {verb} twice", rid))
                    seen[rid] = (str(vid), s.arrival, s.departure)
    served = req[req["status"] == "served"]
    for r in served.itertuples(index=False):
        if r.id not in boarded_at or r.id not in alighted_at:
            out.append(Finding(Check.LOST, f"served request {r.id} has no boarding or alighting stop", r.id))
            continue
        (vb, arr_b, dep_b), (va, arr_a, _) = boarded_at[r.id], alighted_at[r.id]
        if vb != va or vb != r.vehicle:
            msg = f"request {r.id}: boarded {vb}, alighted {va}, recorded vehicle {r.vehicle}"
            out.append(Finding(Check.STOP_LOG, msg, r.id))
        if not arr_b - ROUNDING <= r.pickup_time <= dep_b + ROUNDING:
            msg = f"request {r.id}: pick-up time {r.pickup_time:g} outside its stop [{arr_b:g}, {dep_b:g}]"
            out.append(Finding(Check.STOP_LOG, msg, r.id))
        if arr_a < dep_b:
            out.append(
                Finding(Check.STOP_LOG, f"request {r.id}: alighted before its boarding stop ended", r.id)
            )
    unfinished = set(req.loc[req["status"].isin(("unfinished", "lost_vehicle")), "id"])
    for rid in sorted(set(boarded_at) - set(served["id"]) - unfinished):
        msg = f"request {rid} boarded but is neither served, unfinished nor lost with its vehicle"
        out.append(Finding(Check.LOST, msg, rid))
    return out


def _fleet_km(
    stops: pd.DataFrame, odometers: Mapping[str, float], tripinfo_km: float | None
) -> list[Finding]:
    """SUMO's tripinfo vs our odometer readings vs the stop log."""
    out: list[Finding] = []
    last = stops.groupby("vehicle")["odometer"].max().to_dict()
    for vid, d in last.items():
        if vid in odometers and d > odometers[vid] + ODOMETER_ROUNDING:
            out.append(
                Finding(
                    Check.FLEET_KM,
                    f"vehicle {vid}: stop log odometer {d:.1f} m beyond its final odometer "
                    f"{odometers[vid]:.1f} m",
                )
            )
    if tripinfo_km is not None:
        ours = sum(odometers.values()) / 1000
        if abs(ours - tripinfo_km) > ODOMETER_REL_TOL * max(tripinfo_km, 1e-9):
            msg = f"fleet km: odometers {ours:.2f} km vs SUMO tripinfo {tripinfo_km:.2f} km"
            out.append(Finding(Check.FLEET_KM, msg))
    return out
