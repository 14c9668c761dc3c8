"""Probe drives: how long SUMO really takes for given trips at given speed factors.

Used to calibrate the fleet's SUMO speed factor so that SUMO's travel times match the
operator's expected (factor-scaled) ones. Each probe vehicle starts parked, drives its
route and parks at the destination, exactly like a fleet vehicle between two stops; one
SUMO run measures every (trip, speed factor) pair at once.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path

from prebook_sumo.sumo.session import FLEET_VTYPE, HOLD, PARKING, STOP_LENGTH, SumoSession


@dataclass(frozen=True, slots=True)
class ProbeTrip:
    route: tuple[str, ...]
    depart_pos: float
    arrival_pos: float


def probe_travel_times(
    net_file: Path,
    work_dir: Path,
    trips: Sequence[ProbeTrip],
    speed_factors: Sequence[float],
    *,
    seed: int = 1,
    max_seconds: float = 7200.0,
    on_done: Callable[[float], None] | None = None,
) -> dict[float, list[float | None]]:
    """SUMO's realized time of every trip at every speed factor (None: not arrived).

    One SUMO run per speed factor: in a shared run the slow probes would hold up the
    fast ones on single-lane streets. ``on_done(speed_factor)`` is called after each run
    (progress display).
    """
    out = {}
    for s in speed_factors:
        out[s] = _probe_once(net_file, work_dir, trips, s, seed=seed, max_seconds=max_seconds)
        if on_done is not None:
            on_done(s)
    return out


def _probe_once(
    net_file: Path,
    work_dir: Path,
    trips: Sequence[ProbeTrip],
    speed_factor: float,
    *,
    seed: int,
    max_seconds: float,
) -> list[float | None]:
    out: list[float | None] = [None] * len(trips)
    with SumoSession(net_file, work_dir, begin=0, step_length=1.0, seed=seed, edgedata_period=3600) as sess:
        api = sess.api
        index: dict[str, int] = {}
        for k, trip in enumerate(trips):
            vid = f"probe{k}"
            api.route.add(f"r_{vid}", list(trip.route))
            api.vehicle.add(
                vid,
                f"r_{vid}",
                typeID=FLEET_VTYPE,
                depart="now",
                departPos=f"{trip.depart_pos:.2f}",
                departSpeed="0",
            )
            api.vehicle.setSpeedFactor(vid, speed_factor)
            api.vehicle.setStop(
                vid,
                trip.route[-1],
                pos=trip.arrival_pos,
                laneIndex=sess.stop_lane(trip.route[-1]),
                duration=HOLD,
                flags=PARKING,
                startPos=max(0.0, trip.arrival_pos - STOP_LENGTH),
            )
            index[vid] = k
        departed: dict[str, float] = {}
        pending = set(index)
        t = 0.0
        while pending and t < max_seconds:
            t = sess.step()
            for vid in api.simulation.getDepartedIDList():
                departed[vid] = t - 1.0
            for vid in sess.stops_started():
                if vid in pending:
                    out[index[vid]] = t - departed.get(vid, 0.0)
                    pending.discard(vid)
    return out
