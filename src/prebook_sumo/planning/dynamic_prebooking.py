"""Dynamic pre-booking: pre-bookings made during the day, answered in their batch (pure).

A pre-booking made before the run is planned offline at its start (insertion / FBO / LNS).
One made during the day (``demand.prebooking_lead``) gets its binding answer in the batch
it arrives in, by where its earliest pick-up ``t_e`` falls:

* ``t_e <= t + T_rev`` (the revealed part of the plans): a new request of the online
  assignment, like an on-demand one (see :mod:`prebook_sumo.planning.operator`);
* later: cheapest insertion into the *standing plan*, the not-yet-revealed part of each
  vehicle's plan (its tail after the horizon cut). The tail starts where the vehicle's
  visible plan, as the online step just decided it, ends: nobody on board, at the last
  visible stop's departure (:func:`standing_plan`). Evaluating from that state is exact for
  the whole plan, so the online step's decision and the tail insertions never interfere.
  The ``n_insert_max_v`` vehicles expected nearest to the origin at ``t_e`` are tried, as by
  the offline insertion planner (:func:`insert_prebookings`).

Every ``operator.reoptimization_period`` after insertions, the configured offline planner
re-plans the whole standing plan from the tails' start states (:func:`reoptimize`): it may
move tail requests between vehicles and reorder them, but its plan replaces the standing
one only if it serves every request of it (a request it drops is first offered to the
insertion; if that fails too, the old plan stays) at a strictly lower objective. Accepted
stays accepted.

Traffic can make a tail late before it is revealed: like the online step
(:func:`~prebook_sumo.planning.schedule.relax_to_plan`), a tail's limits are widened to what
it achieves, so it is a feasible start for insertion and re-optimization; a new request is
judged on its own, unwidened limits.
"""

from __future__ import annotations

import heapq
import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, replace

from prebook_sumo.model import (
    RequestId,
    RequestKind,
    ServiceParams,
    StopKind,
    TripSpec,
    VehicleId,
    VehicleState,
)
from prebook_sumo.network.oracle import NetworkOracle
from prebook_sumo.planning.interfaces import OfflineResult, OnlineDecision, OnlineProblem, PrebookingPlanner
from prebook_sumo.planning.offline.common import PlanningBug
from prebook_sumo.planning.offline.insertion import VehiclePlan
from prebook_sumo.planning.offline.local_insert import exact_best_insertion
from prebook_sumo.planning.schedule import Schedule, evaluate, relax_to_plan

IMPROVEMENT_EPS = 1e-6  # €: a re-optimized plan must be better by more than rounding


@dataclass(frozen=True)
class StandingPlan:
    """The not-yet-revealed part of every vehicle's plan after a batch.

    ``starts[v]``: where and when v's tail starts (the end of its visible plan, nobody on
    board, no end constraint); ``tails[v]``: its stops; ``trips``: every request named in
    the problem, the tails' limits widened where traffic made them late.
    """

    starts: Mapping[VehicleId, VehicleState]
    tails: Mapping[VehicleId, Schedule]
    trips: Mapping[RequestId, TripSpec]

    def requests(self) -> list[RequestId]:
        """The requests of the standing plan, by vehicle and stop order."""
        return [s.request_id for tail in self.tails.values() for s in tail if s.kind is StopKind.PICKUP]

    def objective(self, oracle: NetworkOracle, params: ServiceParams) -> float:
        total = 0.0
        for vid, tail in self.tails.items():
            ev = evaluate(self.starts[vid], tail, self.trips, oracle, params)
            if not ev.feasible:
                raise PlanningBug(f"standing plan of vehicle {vid} is infeasible: {ev.reason}")
            total += ev.objective
        return total


def standing_plan(
    states: Sequence[VehicleState],
    visible: Mapping[VehicleId, Schedule],
    tails: Mapping[VehicleId, Schedule],
    trips: Mapping[RequestId, TripSpec],
    oracle: NetworkOracle,
    params: ServiceParams,
) -> StandingPlan:
    """The tails of ``states``' plans (``visible[v]`` then ``tails[v]``) with their start
    states (see :class:`StandingPlan`); ``trips`` as the online step saw them."""
    out_trips = dict(trips)
    starts: dict[VehicleId, VehicleState] = {}
    for v in states:
        plan = visible[v.id]
        if plan:
            ev = evaluate(v, plan, out_trips, oracle, params, with_timings=True, relaxed=True)
            if not ev.feasible:
                raise PlanningBug(f"visible plan of vehicle {v.id} is structurally invalid: {ev.reason}")
            start = VehicleState(v.id, plan[-1].position, ev.timings[-1].departure)
        else:
            start = VehicleState(v.id, v.position, v.time, v.onboard)
        if start.onboard:  # a passenger on board and nothing visible: cannot happen, see split
            raise PlanningBug(f"vehicle {v.id}: tail starts with passengers on board")
        _, widened = relax_to_plan(start, tails[v.id], out_trips, oracle, params)
        out_trips.update(widened)
        starts[v.id] = start
    return StandingPlan(starts, {v.id: tuple(tails[v.id]) for v in states}, out_trips)


@dataclass(frozen=True)
class Insertions:
    """The standing plan after the insertions and the answers given."""

    plan: StandingPlan
    accepted: frozenset[RequestId]
    rejected: frozenset[RequestId]


def insert_prebookings(
    plan: StandingPlan,
    new: Sequence[TripSpec],
    oracle: NetworkOracle,
    params: ServiceParams,
    *,
    n_vehicles: int,
) -> Insertions:
    """Insert ``new`` (by earliest pick-up, then id) one at a time at their cheapest
    feasible place in the tails of the ``n_vehicles`` vehicles expected nearest to their
    origin at their earliest pick-up; a request with no feasible place is rejected."""
    trips = dict(plan.trips)
    trips.update((t.id, t) for t in new)
    vids = sorted(plan.tails)
    plans = {vid: VehiclePlan.build(plan.starts[vid], plan.tails[vid], trips, oracle, params) for vid in vids}
    accepted: set[RequestId] = set()
    rejected: set[RequestId] = set()
    k = min(n_vehicles, len(vids))
    for trip in sorted(new, key=lambda tr: (tr.earliest_pickup, tr.id)):
        origin, t_e = trip.request.origin, trip.earliest_pickup
        near = heapq.nsmallest(
            k,
            vids,
            key=lambda vid: (oracle.travel_time(plans[vid].expected_position(t_e), origin, t_e), vid),
        )
        best = None
        for vid in near:
            ins = exact_best_insertion(plans[vid], trip, trips, oracle, params)
            if ins is not None and (best is None or (ins.delta, vid) < (best[1].delta, best[0])):
                best = (vid, ins)
        if best is None:
            rejected.add(trip.id)
            continue
        vid, ins = best
        plans[vid] = VehiclePlan.build(plan.starts[vid], ins.schedule, trips, oracle, params)
        accepted.add(trip.id)
    tails = {vid: plans[vid].stops for vid in vids}
    return Insertions(replace(plan, tails=tails, trips=trips), frozenset(accepted), frozenset(rejected))


def reoptimize(
    plan: StandingPlan,
    planner: PrebookingPlanner,
    oracle: NetworkOracle,
    params: ServiceParams,
    *,
    n_vehicles: int,
) -> StandingPlan | None:
    """The standing plan re-planned by ``planner`` from the tails' start states, or
    ``None`` where the old one stays (the new one loses a request or is not better)."""
    ids = plan.requests()
    if not ids:
        return None
    vids = sorted(plan.tails)
    trips = [plan.trips[r] for r in sorted(ids)]
    result: OfflineResult = planner(trips, [plan.starts[v] for v in vids], oracle, params)
    candidate = replace(plan, tails={v: tuple(result.schedules.get(v, ())) for v in vids})
    if result.rejected:  # offer what the planner dropped to the insertion before giving up
        repaired = insert_prebookings(
            replace(candidate, trips={r: t for r, t in plan.trips.items() if r not in result.rejected}),
            [plan.trips[r] for r in sorted(result.rejected)],
            oracle,
            params,
            n_vehicles=n_vehicles,
        )
        if repaired.rejected:
            return None
        candidate = repaired.plan
    if sorted(candidate.requests()) != sorted(ids):
        raise PlanningBug("re-optimization changed the set of accepted pre-bookings")
    if candidate.objective(oracle, params) < plan.objective(oracle, params) - IMPROVEMENT_EPS:
        return candidate
    return None


class DynamicPrebooking:
    """The operator's part for pre-bookings made during the day beyond the revealed part:
    insertion into the standing plan in their batch, and its periodic re-optimization
    (``period`` s after the first insertion since the last one; 0 = never) by the planner
    ``make_planner`` builds. Counts what it did (see :meth:`counts`)."""

    def __init__(
        self,
        make_planner: Callable[[], PrebookingPlanner],
        oracle: NetworkOracle,
        params: ServiceParams,
        *,
        n_vehicles: int,
        period: float,
    ) -> None:
        self.make_planner, self.oracle, self.params = make_planner, oracle, params
        self.n_vehicles, self.period = n_vehicles, period
        self.inserted = self.rejected = self.reoptimizations = self.improved = 0
        self._due = math.inf  # the next re-optimization; inf: nothing inserted since the last

    @staticmethod
    def beyond(trip: TripSpec, revealed_until: float) -> bool:
        """A pre-booking whose earliest pick-up lies beyond the revealed part of the plans."""
        return trip.request.kind is RequestKind.PREBOOKED and trip.earliest_pickup > revealed_until

    def reoptimization_due(self, t: float) -> bool:
        return self.period > 0 and t >= self._due

    def counts(self) -> dict[str, int]:
        return {
            "inserted": self.inserted,
            "rejected": self.rejected,
            "reoptimizations": self.reoptimizations,
            "improved": self.improved,
        }

    def answer(
        self,
        t: float,
        problem: OnlineProblem,
        decision: OnlineDecision,
        tails: Mapping[VehicleId, Schedule],
        later: Sequence[TripSpec],
    ) -> tuple[OnlineDecision, dict[VehicleId, Schedule]]:
        """After the online step's ``decision`` on ``problem``: insert ``later`` into the
        tails, re-optimize them if due; the decision with their answers and the full plans."""
        plan = standing_plan(problem.vehicles, decision.plans, tails, problem.trips, self.oracle, self.params)
        accepted, rejected = frozenset[RequestId](), frozenset[RequestId]()
        if later:
            ins = insert_prebookings(plan, later, self.oracle, self.params, n_vehicles=self.n_vehicles)
            plan, accepted, rejected = ins.plan, ins.accepted, ins.rejected
            self.inserted += len(accepted)
            self.rejected += len(rejected)
            if accepted and self._due == math.inf:
                self._due = t + self.period
        if self.reoptimization_due(t):
            self._due = math.inf
            self.reoptimizations += 1
            better = reoptimize(
                plan, self.make_planner(), self.oracle, self.params, n_vehicles=self.n_vehicles
            )
            if better is not None:
                self.improved += 1
                plan = better
        full = {vid: tuple(decision.plans[vid]) + plan.tails[vid] for vid in decision.plans}
        out = replace(decision, accepted=decision.accepted | accepted, rejected=decision.rejected | rejected)
        _check_standing(problem, tails, [tr.id for tr in later], out, full)
        return out, full


def _check_standing(
    problem: OnlineProblem,
    tails: Mapping[VehicleId, Schedule],
    later: Sequence[RequestId],
    decision: OnlineDecision,
    full: Mapping[VehicleId, Schedule],
) -> None:
    """Every accepted request is still planned, each of ``later`` answered once; a
    violation is a bug, so fail loudly."""
    planned = {s.request_id for plan in full.values() for s in plan if s.kind is StopKind.PICKUP}
    before = {s.request_id for tail in tails.values() for s in tail if s.kind is StopKind.PICKUP}
    lost = (before | decision.accepted) - planned
    if lost:
        raise PlanningBug(f"standing-plan step dropped accepted request(s) {sorted(lost)}")
    if decision.accepted & decision.rejected or set(decision.accepted | decision.rejected) != set(
        problem.new
    ) | set(later):
        raise PlanningBug("standing-plan step did not answer every new pre-booking exactly once")
