"""The fleet operator: requests and fleet states in, plans out (no libsumo here).

It owns the answers given to customers and wraps the pure planners chosen in the config:

* before the day, the pre-booking planner answers every pre-booking (binding) and gives
  each vehicle its offline schedule;
* every Δt the online assigner answers the new on-demand requests. Pre-booked schedules
  enter it through two rolling horizons: requests with earliest pick-up ``<= t +
  T_short`` are reassignable like any accepted request; those in ``(t + T_short, t +
  T_rev]`` are revealed but pinned to their vehicle; the first stop after that is an end
  constraint (a candidate must still reach it by its planned time) and the stops from it
  on are hidden from the online step and stay as planned.

A pre-booking made during the day (``demand.prebooking_lead``) is answered in the batch it
arrives in: by the online assignment if its earliest pick-up falls in the revealed part
(``<= t + T_rev``), else by insertion into the not-yet-revealed tails, which the pre-booking
planner re-optimizes every ``operator.reoptimization_period`` after such insertions (see
:mod:`prebook_sumo.planning.dynamic_prebooking`).

Before planning, the limits of accepted requests whose promise SUMO's real traffic has
already broken are widened to what their current plan achieves (see
:func:`~prebook_sumo.planning.schedule.relax_to_plan`) and such requests are pinned to their
vehicle, so the current plan is always a feasible candidate, no accepted customer is ever
dropped, and no other vehicle may use the widened window; the outcome is checked after
every batch.
"""

from __future__ import annotations

import functools
import logging
import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field, replace
from typing import Any

from prebook_sumo.config import Config
from prebook_sumo.model import (
    EndConstraint,
    Position,
    RequestId,
    RequestKind,
    ServiceParams,
    StopKind,
    TripSpec,
    VehicleId,
    VehicleState,
)
from prebook_sumo.network.oracle import NetworkOracle
from prebook_sumo.planning.dynamic_prebooking import DynamicPrebooking
from prebook_sumo.planning.interfaces import (
    OfflineResult,
    OnlineAssigner,
    OnlineDecision,
    OnlineProblem,
    PrebookingPlanner,
)
from prebook_sumo.planning.offline.fbo import FboPlanner
from prebook_sumo.planning.offline.forecast import ForecastPlanner, forecast_section, with_forecast
from prebook_sumo.planning.offline.insertion import InsertionPlanner
from prebook_sumo.planning.offline.lns import LnsPlanner
from prebook_sumo.planning.offline.travel_times import offline_oracle
from prebook_sumo.planning.online.alonso_mora import AlonsoMoraAssigner
from prebook_sumo.planning.online.insertion import InsertionAssigner
from prebook_sumo.planning.online.repositioning import (
    RepositionCandidate,
    RepositionMove,
    assign_repositioning,
)
from prebook_sumo.planning.schedule import Schedule, relax_to_plan

log = logging.getLogger(__name__)


def _alonso_mora(cfg: Config) -> OnlineAssigner:
    return AlonsoMoraAssigner(cfg.operator.alonso_mora)


def _insertion_online(cfg: Config) -> OnlineAssigner:
    return InsertionAssigner()


def _fbo(cfg: Config) -> PrebookingPlanner:
    f = cfg.operator.fbo
    return FboPlanner(
        f,
        num_workers=f.num_workers,
        max_grade=f.max_grade,
        max_bundles=f.max_bundles,
        max_in_edges=f.max_in_edges,
    )


def _insertion_offline(cfg: Config) -> PrebookingPlanner:
    return InsertionPlanner(cfg.operator.insertion)


ONLINE: Mapping[str, Callable[[Config], OnlineAssigner]] = {
    "alonso_mora": _alonso_mora,
    "insertion": _insertion_online,
}


def _lns(cfg: Config) -> PrebookingPlanner:
    start = {"fbo": _fbo, "insertion": _insertion_offline}[cfg.operator.lns.start](cfg)
    return LnsPlanner(cfg.operator.lns, start)


PREBOOKING: Mapping[str, Callable[[Config], PrebookingPlanner]] = {
    "fbo": _fbo,
    "insertion": _insertion_offline,
    "lns": _lns,
}


@dataclass(frozen=True)
class HorizonSplit:
    """A vehicle's plan cut by the rolling horizons at one batch."""

    visible: Schedule
    tail: Schedule
    pinned: frozenset[RequestId]
    end: EndConstraint | None


def split_by_horizon(
    vehicle: VehicleState,
    plan: Schedule,
    trips: Mapping[RequestId, TripSpec],
    oracle: NetworkOracle,
    params: ServiceParams,
    *,
    t: float,
    t_short: float,
    t_rev: float,
) -> HorizonSplit:
    """Cut ``plan`` at the first stop of a request with earliest pick-up after ``t +
    t_rev`` (moved earlier so no request straddles the cut). Requests of the visible part
    with earliest pick-up after ``t + t_short`` (not on board) are pinned."""
    onboard = {ob.request_id for ob in vehicle.onboard}
    hidden = {
        s.request_id
        for s in plan
        if s.kind is StopKind.PICKUP and trips[s.request_id].earliest_pickup > t + t_rev
    }
    cut = len(plan)
    for k, s in enumerate(plan):
        if s.request_id in hidden:
            cut = k
            break
    # a request picked up before the cut but dropped off after it belongs to the tail
    while True:
        head_picks = {s.request_id for s in plan[:cut] if s.kind is StopKind.PICKUP}
        straddling = [
            k
            for k, s in enumerate(plan[:cut])
            if s.request_id in head_picks and any(x.request_id == s.request_id for x in plan[cut:])
        ]
        if not straddling:
            break
        cut = min(straddling)
    visible, tail = plan[:cut], plan[cut:]
    if any(s.request_id in onboard for s in tail if s.kind is StopKind.DROPOFF):
        # a passenger on board whose drop-off lies behind the cut: keep everything visible
        visible, tail = plan, ()
    pinned = frozenset(
        s.request_id
        for s in visible
        if s.kind is StopKind.PICKUP and trips[s.request_id].earliest_pickup > t + t_short
    )
    end = None
    if tail:
        first = tail[0]
        planned = _planned_start(vehicle, plan, cut, trips, oracle, params)
        if planned is None:
            planned = trips[first.request_id].earliest_pickup
        latest = (
            max(planned, trips[first.request_id].earliest_pickup)
            if first.kind is StopKind.PICKUP
            else planned
        )
        end = EndConstraint(first.position, latest)
    return HorizonSplit(visible, tail, pinned, end)


@dataclass
class OperatorTimings:
    """Where the operator's wall time went (counters for ``benchmarks/bench_day.py``).

    ``batch_seconds`` holds each online batch's whole time (horizon split and widening
    included); ``build_seconds`` / ``solve_seconds`` sum the assigners' own split of it
    (bundle building, ILP) from :class:`~prebook_sumo.planning.interfaces.BatchStats`.
    """

    offline_seconds: float = 0.0
    reposition_seconds: float = 0.0
    dynamic_seconds: float = 0.0  # pre-bookings made during the day: insertion + re-optimization
    build_seconds: float = 0.0
    solve_seconds: float = 0.0
    batch_seconds: list[float] = field(default_factory=list)
    columns: list[int] = field(default_factory=list)
    suboptimal: int = 0


def _planned_start(
    vehicle: VehicleState,
    plan: Schedule,
    k: int,
    trips: Mapping[RequestId, TripSpec],
    oracle: NetworkOracle,
    params: ServiceParams,
) -> float | None:
    """``evaluate(vehicle, plan, relaxed=True, with_timings=True).timings[k].service_start``,
    or ``None`` where that evaluation is infeasible, without timing the stops after ``k``.

    A relaxed evaluation fails only on structure or capacity, which needs no travel
    times; the timings up to ``k`` are computed with :func:`evaluate`'s operations. (An
    offline plan runs to the end of the day: timing all of it for every vehicle at every
    batch was a large share of a batch.)
    """
    load = len(vehicle.onboard)
    if load > params.capacity:
        return None
    open_: set[RequestId] = {ob.request_id for ob in vehicle.onboard}
    picked: set[RequestId] = set()
    for stop in plan:
        if stop.request_id not in trips:
            return None
        if stop.kind is StopKind.PICKUP:
            if stop.request_id in open_ or stop.request_id in picked:
                return None
            picked.add(stop.request_id)
            open_.add(stop.request_id)
            load += 1
            if load > params.capacity:
                return None
        else:
            if stop.request_id not in open_:
                return None
            open_.discard(stop.request_id)
            load -= 1
    if open_:
        return None
    pos, t = vehicle.position, vehicle.time
    start = t
    for stop in plan[: k + 1]:
        arrival = t + oracle.travel_time(pos, stop.position, t)
        start = arrival
        if stop.kind is StopKind.PICKUP:
            start = max(arrival, trips[stop.request_id].earliest_pickup)
        t = start + params.boarding_time
        pos = stop.position
    return start


class Operator:
    """Answers requests and keeps every vehicle's plan (see module docstring).

    ``record``: if set, called with every batch's :class:`OnlineProblem` before it is
    solved (to dump real batches as test fixtures, see ``benchmarks/bench_day.py``).
    """

    def __init__(self, config: Config, oracle: NetworkOracle, params: ServiceParams) -> None:
        self.config = config
        self.oracle = oracle
        self.params = params
        self.online = ONLINE[config.operator.online](config)
        self._prebooking_factory = with_forecast(PREBOOKING[config.operator.prebooking])
        self.trips: dict[RequestId, TripSpec] = {}
        self.timings = OperatorTimings()
        self.record: Callable[[OnlineProblem], None] | None = None
        # operator.forecast.method ghosts: what shaping the pre-booking plan did (kpis.json)
        self.forecast: dict[str, Any] | None = None
        self.dynamic = DynamicPrebooking(
            functools.partial(self._prebooking_factory, config),  # not a lambda: checkpoints pickle it
            oracle,
            params,
            n_vehicles=config.operator.insertion.n_insert_max_v,
            period=config.operator.reoptimization_period,
        )

    def add_trips(self, trips: Sequence[TripSpec]) -> None:
        for trip in trips:
            self.trips[trip.id] = trip

    def prebook(self, trips: Sequence[TripSpec], vehicles: Sequence[VehicleState]) -> OfflineResult:
        self.add_trips(trips)
        t0 = time.perf_counter()
        planner = self._prebooking_factory(self.config)
        result = planner(trips, vehicles, offline_oracle(self.config.operator, self.oracle), self.params)
        self.timings.offline_seconds += time.perf_counter() - t0
        if isinstance(planner, ForecastPlanner):  # which plan was used, and why
            self.forecast = forecast_section(planner)
        log.info(
            "pre-booking: %d accepted, %d rejected in %.1f s",
            len(result.accepted),
            len(result.rejected),
            result.runtime,
        )
        return result

    def reposition(
        self,
        t: float,
        vehicles: Sequence[VehicleState],
        plans: Mapping[VehicleId, Schedule],
        targets: Sequence[Position],
    ) -> list[RepositionMove]:
        """Reactive repositioning of idle vehicles (nothing on board, no on-demand stop
        planned; a planned pre-booked pick-up next is allowed, see the eligibility rule)."""
        t0 = time.perf_counter()
        candidates = []
        for v in vehicles:
            plan = plans[v.id]
            if v.onboard or any(self.trips[s.request_id].request.kind is RequestKind.ON_DEMAND for s in plan):
                continue
            nxt = None
            if plan:
                first = plan[0]
                nxt = (first.position, self.trips[first.request_id].earliest_pickup)
            candidates.append(RepositionCandidate(v, nxt))
        moves = assign_repositioning(t, candidates, targets, self.oracle, t_repo=self.config.operator.t_repo)
        self.timings.reposition_seconds += time.perf_counter() - t0
        return moves

    def batch(
        self,
        t: float,
        vehicles: Sequence[VehicleState],
        plans: Mapping[VehicleId, Schedule],
        new: Sequence[RequestId],
    ) -> OnlineDecision:
        t0 = time.perf_counter()
        op = self.config.operator
        # pre-bookings made now for beyond the revealed part go to the standing plan
        later = [r for r in new if self.dynamic.beyond(self.trips[r], t + op.t_rev)]
        if later:
            new = [r for r in new if r not in set(later)]
        trips = dict(self.trips)
        states: list[VehicleState] = []
        visible: dict[VehicleId, Schedule] = {}
        tails: dict[VehicleId, Schedule] = {}
        pinned: dict[VehicleId, frozenset[RequestId]] = {}
        for v in vehicles:
            split = split_by_horizon(
                v, plans[v.id], trips, self.oracle, self.params, t=t, t_short=op.t_short, t_rev=op.t_rev
            )
            state = replace(v, end_constraint=split.end)
            state, widened = relax_to_plan(state, split.visible, trips, self.oracle, self.params)
            trips.update(widened)
            states.append(state)
            visible[v.id] = split.visible
            tails[v.id] = split.tail
            # a request that real traffic already made late keeps its vehicle: its widened
            # limit describes this vehicle's plan, not a licence for any other vehicle
            late = frozenset(widened) - {ob.request_id for ob in v.onboard}
            if split.pinned or late:
                pinned[v.id] = split.pinned | late
        problem = OnlineProblem(t, tuple(states), visible, tuple(new), trips, pinned)
        if self.record is not None:
            self.record(problem)
        decision = self.online(problem, self.oracle, self.params)
        full = {vid: tuple(decision.plans[vid]) + tails[vid] for vid in visible}
        _check_decision(problem, decision, full)
        if later or self.dynamic.reoptimization_due(t):
            t1 = time.perf_counter()
            decision, full = self.dynamic.answer(t, problem, decision, tails, [self.trips[r] for r in later])
            self.timings.dynamic_seconds += time.perf_counter() - t1
        st, tm = decision.stats, self.timings
        tm.build_seconds += st.build_seconds
        tm.solve_seconds += st.solve_seconds
        tm.columns.append(st.n_bundles)
        tm.suboptimal += not st.optimal
        tm.batch_seconds.append(time.perf_counter() - t0)
        return replace(decision, plans=full)


def _check_decision(
    problem: OnlineProblem, decision: OnlineDecision, full: Mapping[VehicleId, Schedule]
) -> None:
    """Invariants every assigner must keep; a violation is a bug, so fail loudly."""
    before = {s.request_id for plan in problem.plans.values() for s in plan if s.kind is StopKind.PICKUP}
    after: dict[RequestId, VehicleId] = {}
    for vid, plan in full.items():
        for s in plan:
            if s.kind is StopKind.PICKUP:
                if s.request_id in after:
                    raise RuntimeError(f"request {s.request_id} planned on two vehicles")
                after[s.request_id] = vid
    lost = before - after.keys()
    if lost:
        raise RuntimeError(f"online assigner dropped accepted request(s) {sorted(lost)}")
    for vid, reqs in problem.pinned.items():
        moved = [r for r in reqs if after.get(r) != vid]
        if moved:
            raise RuntimeError(f"pinned request(s) {moved} left vehicle {vid}")
    if set(decision.accepted) | set(decision.rejected) != set(problem.new):
        raise RuntimeError("online assigner did not answer every new request exactly once")
    missing = set(decision.accepted) - after.keys()
    if missing:
        raise RuntimeError(f"accepted request(s) {sorted(missing)} are in no plan")
