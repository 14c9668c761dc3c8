"""Fleet state over time, reconstructed from the stop log alone.

``vehicle_stops.csv`` holds every stop SUMO really performed (arrival, departure,
occupancy after it, and ``plan_time``: when the plan that led there was made), and
``repositionings.csv`` every repositioning move. Between two stops a vehicle is

* *occupied by k* if ``k`` = occupancy after the earlier stop is > 0;
* otherwise empty: driving *to pick-up* from ``max(departure, plan_time)`` to the next
  arrival (a vehicle whose next stop was planned only later stood idle until then),
  *repositioning* from a move's time for its planned duration, and *idle* otherwise.

At a stop, service (boarding/alighting, the last ``boarding_time`` seconds before the
departure) counts as occupied by the larger of the occupancies before and after; a
vehicle there early (a pre-booked customer's earliest pick-up is later) is, until
service starts, occupied by those already on board or, if empty, still *to pick-up*.
Before its first stop a vehicle is idle; after its last, idle.
Occupancies of 4 and more are one class (``occupied 4+``). The reconstruction is exact
for occupied time; the split of empty time into idle / to pick-up uses ``plan_time``,
which is the latest re-plan, so a vehicle re-routed while already driving to a pick-up
counts as idle until that re-plan.
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import IntEnum

import numpy as np
import pandas as pd


class FleetState(IntEnum):
    IDLE = 0
    TO_PICKUP = 1
    REPOSITIONING = 2
    OCC1 = 3
    OCC2 = 4
    OCC3 = 5
    OCC4 = 6  # 4 or more

    @property
    def label(self) -> str:
        return STATE_LABELS[self]

    @classmethod
    def occupied(cls, k: int) -> FleetState:
        return cls(cls.OCC1 + min(k, 4) - 1)


STATE_LABELS = {
    FleetState.IDLE: "idle",
    FleetState.TO_PICKUP: "to pick-up",
    FleetState.REPOSITIONING: "repositioning",
    FleetState.OCC1: "1 passenger",
    FleetState.OCC2: "2 passengers",
    FleetState.OCC3: "3 passengers",
    FleetState.OCC4: "4+ passengers",
}
STATE_COLORS = {  # RGB, shared by the stack plot and the animated map
    FleetState.IDLE: (170, 170, 170),
    FleetState.TO_PICKUP: (240, 160, 40),
    FleetState.REPOSITIONING: (160, 80, 200),
    FleetState.OCC1: (140, 200, 250),
    FleetState.OCC2: (60, 140, 230),
    FleetState.OCC3: (20, 80, 190),
    FleetState.OCC4: (10, 30, 120),
}


@dataclass(frozen=True)
class Interval:
    vehicle: str
    start: float
    end: float
    state: FleetState


def _split(stop_list: list[str]) -> int:
    return sum(1 for s in stop_list if s)


def vehicle_intervals(
    stops: pd.DataFrame,
    repositionings: pd.DataFrame,
    vehicles: list[str],
    start: float,
    end: float,
    boarding_time: float,
) -> list[Interval]:
    """Non-idle intervals of every vehicle in [start, end] (idle is the rest)."""
    out: list[Interval] = []
    moves = (
        {v: g.sort_values("time") for v, g in repositionings.groupby("vehicle")}
        if len(repositionings)
        else {}
    )
    by_vehicle = {v: g.sort_values(["arrival", "departure"]) for v, g in stops.groupby("vehicle")}
    for vid in vehicles:
        g = by_vehicle.get(vid)
        free_from = start  # the vehicle is empty and free from here
        occ = 0
        rows = [] if g is None else list(g.itertuples(index=False))
        for r in rows:
            arr, dep = float(r.arrival), float(r.departure)
            boarded = _split(str(r.boarded or "").split(";"))
            alighted = _split(str(r.alighted or "").split(";"))
            after = int(r.occupancy_after)
            before = after - boarded + alighted
            if occ > 0:
                out.append(Interval(vid, free_from, arr, FleetState.occupied(occ)))
            else:
                plan = float(r.plan_time) if pd.notna(r.plan_time) else free_from
                drive_from = min(max(free_from, plan), arr)
                out += _repositioning(vid, moves.get(vid), free_from, drive_from)
                out.append(Interval(vid, drive_from, arr, FleetState.TO_PICKUP))
            service = max(arr, dep - boarding_time)
            early = FleetState.occupied(before) if before > 0 else FleetState.TO_PICKUP
            out.append(Interval(vid, arr, service, early))
            dwell = max(before, after)
            if dwell > 0:
                out.append(Interval(vid, service, dep, FleetState.occupied(dwell)))
            occ, free_from = after, dep
        if occ > 0:
            out.append(Interval(vid, free_from, end, FleetState.occupied(occ)))
        else:
            out += _repositioning(vid, moves.get(vid), free_from, end)
    return [iv for iv in out if iv.end > iv.start]


def _repositioning(vid: str, moves: pd.DataFrame | None, t0: float, t1: float) -> list[Interval]:
    if moves is None:
        return []
    out = []
    for m in moves.itertuples(index=False):
        s = float(m.time)
        if t0 <= s < t1:
            out.append(Interval(vid, s, min(s + float(m.planned_duration), t1), FleetState.REPOSITIONING))
    return out


def state_counts(
    intervals: list[Interval], vehicles: int, start: float, end: float, step: float
) -> pd.DataFrame:
    """Vehicles in each state at times ``start, start+step, ...`` (one column per state
    label, index ``time``); idle = fleet size minus the rest."""
    times = np.arange(start, end + 1e-9, step)
    counts = {s: np.zeros(len(times), dtype=int) for s in FleetState}
    for s in FleetState:
        sel = [iv for iv in intervals if iv.state is s]
        if not sel:
            continue
        st = np.array([iv.start for iv in sel])
        en = np.array([iv.end for iv in sel])
        counts[s] = np.searchsorted(np.sort(st), times, side="right") - np.searchsorted(
            np.sort(en), times, side="right"
        )
    busy = sum(counts[s] for s in FleetState if s is not FleetState.IDLE)
    counts[FleetState.IDLE] = np.maximum(vehicles - busy, 0)
    return pd.DataFrame({s.label: counts[s] for s in FleetState}, index=pd.Index(times, name="time"))


def states_at(intervals: list[Interval], times: np.ndarray) -> np.ndarray:
    """The state at each of ``times`` of the one vehicle whose ``intervals`` these are
    (for colouring its animated trace)."""
    out = np.full(len(times), int(FleetState.IDLE))
    for iv in intervals:
        out[(times >= iv.start) & (times < iv.end)] = int(iv.state)
    return out
