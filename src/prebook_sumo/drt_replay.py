"""The drtOnline peer's event log (written by :mod:`prebook_sumo.sumo.drt_online_runner`)
replayed into our request records and stop log.

The rules are those of :class:`prebook_sumo.baseline.BaselineRun`: a stop SUMO reports
opens a stop record; the customers who board or alight while it lasts are attached to
it (``pickup_time`` = the step SUMO put the customer in the taxi, ``dropoff_time`` =
the arrival at the drop-off stop); stops without boardings or alightings (idle stops)
are not logged. ``answer_time`` of a served customer is the first ``dispatchTaxi`` that
named it; a customer drtOnline removed is rejected at that time.
"""

from __future__ import annotations

import json
import logging
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from prebook_sumo.model import RequestId, ServiceParams, TripSpec, VehicleId
from prebook_sumo.results.writers import RequestRecord, RunOutputs, StopRecord

log = logging.getLogger(__name__)


@dataclass
class _OpenStop:
    edge: str
    offset: float
    arrival: float
    odometer: float
    boarded: list[RequestId] = field(default_factory=list)
    alighted: list[RequestId] = field(default_factory=list)


class DrtReplay:
    """Turns the runner's event log into request records and the stop log."""

    def __init__(
        self,
        trips: dict[RequestId, TripSpec],
        params: ServiceParams,
        vehicle_ids: list[VehicleId],
        start: float,
        outputs: RunOutputs,
    ) -> None:
        self.outputs = outputs
        self.records = {rid: RequestRecord.of(tr, params) for rid, tr in trips.items()}
        self.onboard: dict[VehicleId, set[RequestId]] = {v: set() for v in vehicle_ids}
        self.open: dict[VehicleId, _OpenStop] = {}
        self.dispatched: dict[RequestId, float] = {}
        self.lost: dict[VehicleId, float] = {}
        self.synthesized_stops = 0
        self.early_pickups = 0
        self.odometers: dict[VehicleId, float] = {}  # last reading seen (used if the log has no end)
        self.last_time = start

    def read(self, path: Path) -> dict[str, Any]:
        end: dict[str, Any] = {}
        t = self.last_time
        with path.open() as fh:
            for line in fh:
                if not line.endswith("\n"):
                    break  # a line cut off by an interruption
                ev = json.loads(line)
                t = float(ev.get("t", t))
                kind = ev["e"]
                if "odo" in ev:
                    self.odometers[ev["v"]] = float(ev["odo"])
                if kind == "end":
                    end = ev
                else:
                    getattr(self, f"_on_{kind}")(ev, t)
        self.last_time = t
        for vid, stop in list(self.open.items()):  # services still in progress at the end
            self._log(vid, stop, t)
        return end

    def _on_dispatch(self, ev: dict[str, Any], t: float) -> None:
        for pid in ev["p"]:
            self.dispatched.setdefault(pid, t)

    def _on_reject(self, ev: dict[str, Any], t: float) -> None:
        rec = self.records.get(ev["p"])
        if rec is not None and rec.status == "pending":
            rec.reject(t)

    def _on_stop_start(self, ev: dict[str, Any], t: float) -> None:
        vid = ev["v"]
        if vid in self.open:  # SUMO aborted the previous stop silently
            self._log(vid, self.open.pop(vid), t)
        self.open[vid] = _OpenStop(ev["edge"], float(ev["pos"]), t, float(ev["odo"]))

    def _on_stop_end(self, ev: dict[str, Any], t: float) -> None:
        stop = self.open.pop(ev["v"], None)
        if stop is not None:
            self._log(ev["v"], stop, t)

    def _stop(self, ev: dict[str, Any], t: float) -> _OpenStop:
        vid = ev["v"]
        if vid not in self.open:  # passengers changed outside a stop SUMO reported
            log.warning("vehicle %s changed passengers outside a reported stop (t=%s)", vid, t)
            self.synthesized_stops += 1
            self.open[vid] = _OpenStop(ev["edge"], float(ev["pos"]), t, float(ev["odo"]))
        return self.open[vid]

    def _on_board(self, ev: dict[str, Any], t: float) -> None:
        stop, pid = self._stop(ev, t), ev["p"]
        rec = self.records.get(pid)
        if rec is None:
            return
        if rec.status == "rejected":
            raise RuntimeError(f"drtOnline removed customer {pid}, but SUMO picked it up at t={t}")
        rec.accept(min(self.dispatched.get(pid, t), t))
        rec.pick_up(ev["v"], arrival=stop.arrival, pickup_time=t)
        self.early_pickups += t < rec.trip.request.earliest_pickup
        stop.boarded.append(pid)
        self.onboard[ev["v"]].add(pid)

    def _on_alight(self, ev: dict[str, Any], t: float) -> None:
        stop, pid = self._stop(ev, t), ev["p"]
        rec = self.records.get(pid)
        if rec is None:
            return
        rec.drop_off(dropoff_time=stop.arrival)
        stop.alighted.append(pid)
        self.onboard[ev["v"]].discard(pid)

    def _on_lost(self, ev: dict[str, Any], t: float) -> None:
        log.warning("t=%s: SUMO removed taxi %s; the fleet goes on without it", t, ev["v"])
        self.lost[ev["v"]] = t
        self.open.pop(ev["v"], None)

    def _log(self, vid: VehicleId, stop: _OpenStop, t: float) -> None:
        if not stop.boarded and not stop.alighted:
            return  # an idle stop
        kind = "+".join(k for k, ids in (("pickup", stop.boarded), ("dropoff", stop.alighted)) if ids)
        self.outputs.add_stop(
            StopRecord(
                vehicle=vid,
                edge=stop.edge,
                offset=stop.offset,
                arrival=stop.arrival,
                departure=t,
                kind=kind,
                boarded=tuple(stop.boarded),
                alighted=tuple(stop.alighted),
                occupancy_after=len(self.onboard[vid]),
                odometer=stop.odometer,
                plan_time=math.nan,
                planned_arrival=math.nan,
            )
        )
