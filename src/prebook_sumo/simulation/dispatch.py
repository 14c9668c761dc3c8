"""The operator's side of the loop: ask it, record its answers, hand its plans to SUMO.

Pre-bookings known at the start are planned once then; on-demand requests and
pre-bookings made during the day (``demand.prebooking_lead``) in the batch every Δt they
arrive in; idle
vehicles repositioned every period. Each answer goes into the request ledger (accepted,
rejected, assigned to a vehicle); a plan that changed goes to SUMO through the stop
service at once, or when the service in progress at its vehicle ends.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import replace
from typing import TypeVar

from prebook_sumo.config import Config
from prebook_sumo.model import (
    Position,
    RequestId,
    RequestKind,
    RequestStatus,
    ServiceParams,
    StopKind,
    TripSpec,
    VehicleId,
    VehiclePhase,
    VehicleState,
)
from prebook_sumo.network.oracle import NetworkOracle, SumoNetwork
from prebook_sumo.network.signal_plans import SignalPlans, SignalTimedOracle
from prebook_sumo.planning.operator import Operator
from prebook_sumo.planning.schedule import Schedule, make_trip, relaxed_arrivals
from prebook_sumo.results.repositionings import RepositionRow
from prebook_sumo.simulation.commands import send_to
from prebook_sumo.simulation.fleet import Vehicle
from prebook_sumo.simulation.ledger import Ledger
from prebook_sumo.simulation.record import Counters
from prebook_sumo.simulation.service import StopService

T = TypeVar("T")


class Dispatch:
    """The operator and what it decided, bound to one run's fleet, ledger and stop service
    (built by :class:`~prebook_sumo.simulation.loop.CoSimulation` when SUMO starts)."""

    def __init__(
        self,
        cfg: Config,
        network: SumoNetwork,
        params: ServiceParams,
        trips: dict[RequestId, TripSpec],
        operator: Operator,
        ledger: Ledger,
        vehicles: Mapping[VehicleId, Vehicle],
        service: StopService,
        count: Counters,
        say: Callable[[str], None],
    ) -> None:
        self.cfg, self.network, self.params, self.trips = cfg, network, params, trips
        self.operator, self.ledger, self.vehicles, self.service = operator, ledger, vehicles, service
        self.count, self.say = count, say
        self.repositioned_for: set[RequestId] = set()
        self.planned_offline: set[RequestId] = set()  # answered at the start, not in a batch
        self.reposition_log: list[RepositionRow] = []  # repositionings.csv (for the report)
        # accepted customers still waiting for a vehicle SUMO removed: offered again to the
        # operator in the next batch (see :meth:`rehome`)
        self.orphans: list[RequestId] = []
        self.rehomed = {"placed": 0, "lost": 0}  # what became of them (kpis.json)
        # vehicles whose ETAs the pre-booking plan gave at the start, and the times' oracle
        # updates then: see :meth:`_retime_offline_etas`
        self.offline_etas: set[VehicleId] = set()
        self.offline_etas_updates = 0
        # the oracle of the ETAs: the network's own times, or timed through the signal plans
        self.eta_oracle: NetworkOracle = network
        if cfg.network.signal_timed_etas:
            self.eta_oracle = SignalTimedOracle(network, SignalPlans.from_net(network.net_file))

    def prebook(self, t: float) -> None:
        """Plan every pre-booking made by ``t`` at the start (the offline planner)."""
        pre = [
            tr
            for tr in self.trips.values()
            if tr.request.kind is RequestKind.PREBOOKED and tr.request.request_time <= t
        ]
        self.planned_offline = {tr.id for tr in pre}
        if not pre:
            return
        states = [self.service.state(v, t) for v in self.vehicles.values()]
        self.say(f"pre-booking: planning {len(pre)} requests with {self.cfg.operator.prebooking} ...")
        o0 = time.perf_counter()
        result = self._timed(lambda: self.operator.prebook(pre, states))
        self.count.suboptimal_offline_windows += result.windows_at_limit
        self.say(
            f"pre-booking: {len(result.accepted)} accepted, {len(result.rejected)} rejected "
            f"in {time.perf_counter() - o0:.1f} s"
        )
        self._answered(t, result.accepted, result.rejected)
        plans = {v.id: tuple(self.vehicles[v.id].queue) for v in states}
        plans.update({vid: tuple(s) for vid, s in result.schedules.items()})
        self._apply(t, states, plans)
        self.offline_etas = {vid for vid, s in result.schedules.items() if s}
        self.offline_etas_updates = self.service.times.updates

    def rehome(self, waiting: Iterable[RequestId]) -> None:
        """Accepted customers not yet picked up whose vehicle SUMO removed: the answer they
        got is binding, so the next batch offers them to the rest of the fleet on their
        original promise (an on-demand one as a new request of the online assignment, a
        pre-booking beyond the revealed part by insertion into the standing plan). One that
        no vehicle can take in time ends as ``lost_vehicle``."""
        self.orphans.extend(rid for rid in waiting if rid not in self.orphans)

    def answer(self, t: float, new: list[RequestId]) -> None:
        """One batch: the requests asked since the last one, on every vehicle's state now,
        and the customers of a vehicle SUMO removed since (see :meth:`rehome`)."""
        new = [rid for rid in new if rid not in self.planned_offline]
        orphans = [rid for rid in self.orphans if self.ledger.status(rid) is RequestStatus.ACCEPTED]
        self.orphans = []
        states = [self.service.state(v, t) for v in self.vehicles.values()]
        plans = {v.id: tuple(v.queue) for v in self.vehicles.values()}
        for rid in new:
            if self.cfg.network.travel_times != "factors":
                # the detour promise is made now, on the times the operator plans with now
                # (not the factor-based estimate made when the demand was loaded), on the
                # expected direct time even where planners see a quantile
                with self.network.expected_times():
                    trip = make_trip(self.trips[rid].request, self.network, self.params)
                # network.learned_detour_quantile: a ride alone must fit on that quantile
                r = trip.request
                margin = self.network.detour_margin(r.origin, r.destination, r.earliest_pickup)
                if margin > 0:
                    trip = replace(trip, max_ride_time=trip.max_ride_time - margin)
                self.trips[rid] = trip
                self.ledger.replace_trip(self.trips[rid])
            self.operator.add_trips([self.trips[rid]])
        offered = new + orphans
        decision = self._timed(lambda: self.operator.batch(t, states, plans, offered))
        self.count.batches += 1
        if not decision.stats.optimal:  # time limit hit: results may depend on machine load
            self.count.suboptimal_batches += 1
        again = set(orphans)  # already accepted: placed again, or lost with their vehicle
        self._answered(t, set(decision.accepted) - again, set(decision.rejected) - again)
        for rid in sorted(again & set(decision.rejected)):
            self.ledger.lose_vehicle(rid, t)
        self.rehomed["placed"] += len(again & set(decision.accepted))
        self.rehomed["lost"] += len(again & set(decision.rejected))
        self._apply(t, states, decision.plans)
        self._retime_offline_etas(t, states)

    def _retime_offline_etas(self, t: float, states: Sequence[VehicleState]) -> None:
        """At the first batch, the ETAs of the pre-booking plan's stops again, on the
        oracle's times now, if the first batch gave it new ones (live or learned times, e.g.
        from ``network.learned_warm_start``): the plan is pushed at the start, one step
        before the first batch hands the oracle its times, so its ETAs were on the hourly
        factors. Measured on the Manhattan morning peak with coordinated signals and a warm
        start: the first stops of vehicles parked at the start were reached 40-60 % earlier
        than those ETAs said (32 of the 43 stops planned in the first ten minutes with an
        |error| above 30 %). ETAs only: the plans and what the times learn stay as they were.
        Plans the batch changed have their new ETAs already."""
        vids, self.offline_etas = self.offline_etas, set()
        if not vids or self.service.times.updates == self.offline_etas_updates:
            return
        for state in states:
            veh = self.vehicles.get(state.id)
            if state.id in vids and veh is not None and veh.queue:
                key = (veh.queue[0].request_id, veh.queue[0].kind)
                if veh.planned_arrival.get(key, (t, 0.0))[0] < t:  # not re-planned in this batch
                    self._remember_eta(veh, state, t, learn=False)

    def _answered(self, t: float, accepted: Iterable[RequestId], rejected: Iterable[RequestId]) -> None:
        """Record the answers in id order: the planners hand them over as sets, whose order
        follows Python's per-process string hashing, and the event log must not."""
        for rid in sorted(accepted):
            self.ledger.accept(rid, t)
        for rid in sorted(rejected):
            self.ledger.reject(rid, t)

    def _apply(self, t: float, states: Sequence[VehicleState], plans: Mapping[VehicleId, Schedule]) -> None:
        by_id = {s.id: s for s in states}
        for vid, plan in plans.items():
            veh = self.vehicles[vid]
            for s in plan:
                if s.kind is StopKind.PICKUP:
                    self.ledger.assign(s.request_id, vid, t)
            if list(plan) == veh.queue and not veh.plan_pending:
                continue
            veh.queue = list(plan)
            self._remember_eta(veh, by_id[vid], t)
            if veh.phase.at_stop and not veh.phase.parked and veh.service_end > t:
                veh.plan_pending = True  # applied when the service in progress ends
            elif veh.phase.at_stop:
                self.service.end_service(veh, t)
            else:
                self.service.push(veh, by_id[vid].position)

    def _remember_eta(
        self, veh: Vehicle, state: VehicleState, t: float, *, learn: bool | None = None
    ) -> None:
        with self.network.expected_times():  # an ETA is the expected arrival, not a quantile
            trips, params = self.operator.trips, self.params
            arrivals = relaxed_arrivals(state, veh.queue, trips, self.network, params)
            etas = arrivals
            if arrivals is not None and self.eta_oracle is not self.network:
                etas = relaxed_arrivals(state, veh.queue, trips, self.eta_oracle, params)
        if arrivals is not None and etas is not None:
            learn = self.service.times.learns_legs if learn is None else learn
            sd = self._leg_sd(state, veh.queue[0].position) if learn and veh.queue else 0.0
            # the learned z is of errors against the mean the planners add z sd to
            veh.remember_plan(t, etas, learn=learn, leg_sd=sd, leg_arrival=arrivals[0] if arrivals else None)

    def _leg_sd(self, state: VehicleState, to: Position) -> float:
        """The standard deviation the oracle gives the drive to the next stop (0 unless
        it plans on a quantile): teaches the learned times how wide their quantile must be."""
        z = self.network.z
        if z <= 0:
            return 0.0
        quantile = self.network.travel_time(state.position, to, state.time)
        with self.network.expected_times():
            mean = self.network.travel_time(state.position, to, state.time)
        return (quantile - mean) / z

    def reposition(self, t: float) -> None:
        """Send idle vehicles towards origins of on-demand requests rejected since the
        last round (see :mod:`prebook_sumo.planning.online.repositioning`)."""
        rejected = self.ledger.with_status(RequestStatus.REJECTED)
        targets = [
            self.ledger[rid].trip.request.origin
            for rid in rejected
            if self.ledger[rid].trip.request.kind is RequestKind.ON_DEMAND
            and rid not in self.repositioned_for
        ]
        self.repositioned_for.update(rejected)
        if not targets:
            return
        # Candidates are the vehicles that can leave now: a service in progress is locked,
        # but a vehicle idle where its last service ended leaves at once (most idle vehicles
        # are: skipping them left repositioning with a few dozen moves a day).
        movable = [v for v in self.vehicles.values() if v.phase is not VehiclePhase.SERVING]
        states = {v.id: self.service.state(v, t) for v in movable}
        plans = {v.id: tuple(v.queue) for v in movable}
        moves = self._timed(lambda: self.operator.reposition(t, list(states.values()), plans, targets))
        for move in moves:
            veh = self.vehicles[move.vehicle]
            if veh.phase.at_stop:
                self.service.release(veh)
            start = states[veh.id].position
            sent = send_to(veh, start, move, self.service.session, self.network)
            self.count.repositionings += sent
            if sent:
                duration = self.network.travel_time(start, move.target, t)
                self.reposition_log.append(
                    RepositionRow(veh.id, t, move.target.edge, move.target.offset, duration)
                )

    def _timed(self, fn: Callable[[], T]) -> T:
        o0 = time.perf_counter()
        try:
            return fn()
        finally:
            self.count.operator_seconds += time.perf_counter() - o0
