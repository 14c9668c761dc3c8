"""Serving stops in SUMO: arrivals, boardings and alightings, the end of a service.

:class:`StopService` is the loop's hand on the fleet between SUMO and the phase machine of
:mod:`~prebook_sumo.simulation.fleet`: it reads which stops SUMO reports as reached, lets
each vehicle serve them, books the boardings and alightings in the ledger, logs every stop,
and releases a vehicle (``resume``) with its next leg when a service ends. A vehicle busy
at a stop gets a new plan when the service ends.
"""

from __future__ import annotations

import logging
from collections.abc import Callable, Mapping, Sequence

from prebook_sumo.model import (
    Position,
    RequestId,
    RequestStatus,
    ServiceParams,
    Stop,
    StopEvent,
    StopKind,
    TripSpec,
    VehicleId,
    VehiclePhase,
    VehicleState,
)
from prebook_sumo.network.oracle import SumoNetwork
from prebook_sumo.simulation.commands import divertible_state, push_plan
from prebook_sumo.simulation.fleet import PlannedKey, Vehicle
from prebook_sumo.simulation.ledger import Ledger
from prebook_sumo.simulation.record import Counters, stop_event
from prebook_sumo.simulation.times import TimesUpdater
from prebook_sumo.sumo import SumoSession

log = logging.getLogger(__name__)


class StopService:
    """Serves the fleet's stops in one running SUMO session."""

    def __init__(
        self,
        vehicles: Mapping[VehicleId, Vehicle],
        session: SumoSession,
        network: SumoNetwork,
        trips: Mapping[RequestId, TripSpec],
        params: ServiceParams,
        delta_t: float,
        ledger: Ledger,
        times: TimesUpdater,
        on_stop: Callable[[StopEvent], None],
        count: Counters,
    ) -> None:
        self.vehicles, self.session, self.network = vehicles, session, network
        self.trips, self.params, self.delta_t = trips, params, delta_t
        self.ledger, self.times, self.on_stop, self.count = ledger, times, on_stop, count

    def step(self, t: float) -> None:
        """After a SUMO step: stops reached, services ended, refused plans re-pushed."""
        self.arrivals(t)
        for veh in self.vehicles.values():
            if veh.service_due(t):
                self.end_service(veh, t)
        for veh in self.vehicles.values():
            if veh.plan_pending and not veh.phase.at_stop and t >= veh.retry_at:
                self.push(veh, self.state(veh, t).position)

    def arrivals(self, t: float) -> None:
        for vid in self.session.stops_started():
            veh = self.vehicles.get(vid)
            if veh is None:
                continue
            if veh.target is None:
                log.error("vehicle %s reached a stop it was not given (t=%s)", vid, t)
                continue
            odometer = self.session.odometer(vid)
            self.begin_service(veh, veh.target.stops, veh.target.position, t, odometer)
            veh.target = None

    def begin_service(
        self, veh: Vehicle, group: Sequence[Stop], pos: Position, t: float, odometer: float
    ) -> None:
        boarding = self.params.boarding_time
        done = veh.begin_service(group, pos, t, odometer, self.trips, boarding, self.delta_t)
        if group and veh.phase is VehiclePhase.HOLDING:
            log.info("vehicle %s reached a stop that is no longer planned (t=%s)", veh.id, t)
        for b in done:
            rid = b.stop.request_id
            if b.stop.kind is StopKind.PICKUP:
                self.ledger.pick_up(rid, veh.id, arrival=veh.arrival, pickup_time=b.start)
            else:
                self.ledger.drop_off(rid, b.start)

    def end_service(self, veh: Vehicle, t: float) -> None:
        """The service ends (or a parked vehicle gets its plan): log the stop, then serve
        the next group right here, or release the vehicle towards its next stop."""
        if veh.phase is VehiclePhase.SERVING:
            self.log_stop(veh)
            veh.end_service()
        if not veh.queue:
            return  # idle: stays parked at its stop
        assert veh.stop_pos is not None
        here = veh.next_group_here()
        if here is not None:
            self.begin_service(veh, here, veh.stop_pos, t, veh.arrival_odometer)
            return
        self.release(veh)
        self.push(veh, veh.stop_pos)
        if self.times.learns_departures and not veh.plan_pending:
            veh.leg_plan = departure_leg(veh.queue, veh.stop_pos, t, self.network)

    def release(self, veh: Vehicle) -> None:
        self.session.resume(veh.id)
        veh.release(self.session.odometer(veh.id))

    def log_stop(self, veh: Vehicle) -> None:
        if veh.leg_plan is not None:  # the drive to this stop: live ETA correction, learned z
            key, plan_t, planned_t, sd = veh.leg_plan
            if key in {(s.request_id, s.kind) for s in veh.serving}:
                self.times.leg(plan_t, planned_t, veh.arrival, sd)
            veh.leg_plan = None
        self.on_stop(stop_event(veh))

    def flush(self) -> None:
        """Log the services still in progress (the run ends)."""
        for veh in self.vehicles.values():
            if veh.phase is VehiclePhase.SERVING:
                self.log_stop(veh)
                veh.end_service()

    def lose(self, veh: Vehicle, t: float) -> tuple[list[RequestId], list[RequestId]]:
        """``veh`` vanished from SUMO at ``t``: log the service it was in and end every
        customer on board as ``lost_vehicle``. Those customers, and the accepted ones only
        planned on it, who are still waiting and are left for the operator to place again
        (see :meth:`~prebook_sumo.simulation.dispatch.Dispatch.rehome`)."""
        if veh.phase is VehiclePhase.SERVING:
            self.log_stop(veh)
        planned = (s.request_id for s in (*veh.serving, *veh.queue))
        named = dict.fromkeys([*veh.onboard, *planned])
        onboard = [rid for rid in named if self.ledger.status(rid) is RequestStatus.ONBOARD]
        waiting = [rid for rid in named if self.ledger.status(rid) is RequestStatus.ACCEPTED]
        for rid in onboard:
            self.ledger.lose_vehicle(rid, t)
        return onboard, waiting

    def push(self, veh: Vehicle, start: Position) -> None:
        self.count.push_errors += push_plan(veh, start, self.session, self.network)

    def state(self, veh: Vehicle, t: float) -> VehicleState:
        return divertible_state(veh, t, self.session, self.network)


def departure_leg(
    queue: Sequence[Stop], start: Position, t: float, network: SumoNetwork
) -> tuple[PlannedKey, float, float, float] | None:
    """The drive to the next stop as planned when the vehicle pulls out of ``start`` at
    ``t``: (the stop's key, ``t``, the arrival on the mean, the leg's sd). The errors of
    these drives set the learned times' z (``network.learned_z_drives: all``): every
    stop-to-stop drive is one, where drives re-planned en route are a few per vehicle and
    hour. None without a next stop."""
    if not queue:
        return None
    to = queue[0].position
    with network.expected_times():
        mean = network.travel_time(start, to, t)
    z = network.z
    sd = (network.travel_time(start, to, t) - mean) / z if z > 0 else 0.0
    return (queue[0].request_id, queue[0].kind), t, t + mean, sd
