"""Insertion (I): the seed study's baseline pre-booking planner.

Requests are taken in order of earliest pick-up time ``t_e``. Each is tried in the
current whole-day schedule of the ``N_insert^max,v`` vehicles closest to its origin at
its ``t_e`` by *expected position* (a vehicle with no stop planned before ``t_e``: its
initial position; otherwise the position of its last stop with arrival at or before
``t_e``; closeness = travel time from there to the origin departing at ``t_e``). The
feasible insertion that raises the objective least is kept; none feasible: rejected.

Speed without changing the answer (:func:`fast_best_insertion`): a day schedule has
dozens of stops and a full re-check of every (pick-up, drop-off) position pair is
quadratic in positions times linear in checking. Instead

* the state after every prefix of the schedule (position, departure time, who is on
  board since when) is kept, so a candidate is checked by
  :func:`~prebook_sumo.planning.schedule.evaluate` on the *suffix* only, from that state —
  timing and feasibility of the prefix do not change when stops are added after it, and
  the objective change equals the change of the suffix's objective from that state;
* positions that cannot be feasible are skipped by sound bounds only: every stop after
  the new pick-up starts at or after ``t_e + boarding`` (times never decrease along a
  schedule), so a pick-up position is impossible once a later stop is a pick-up whose
  latest pick-up is before that, or a passenger on board would ride too long; it is
  impossible once the vehicle leaves the previous stop after the latest pick-up; a
  drop-off position is impossible when the stops in between would exceed the capacity
  or take (each stop at least ``boarding_time``) longer than the allowed ride time.

The bounds need no triangle inequality and no FIFO travel times, so the result equals
:func:`prebook_sumo.planning.schedule.best_insertion` on the whole schedule (tested).

The planner itself calls :func:`~prebook_sumo.planning.offline.local_insert.
exact_best_insertion`, which returns exactly :func:`fast_best_insertion`'s insertion
(tested bit for bit) but evaluates only the local check's near-ties on the suffix.
"""

from __future__ import annotations

import bisect
import heapq
import time
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import overload

from prebook_sumo.config import InsertionConfig
from prebook_sumo.model import (
    Onboard,
    Position,
    RequestId,
    ServiceParams,
    StopKind,
    TripSpec,
    VehicleState,
)
from prebook_sumo.network.oracle import NetworkOracle
from prebook_sumo.planning.interfaces import OfflineResult
from prebook_sumo.planning.offline.common import PlanningBug, audit, check_inputs, sort_key
from prebook_sumo.planning.schedule import (
    TIME_EPS,
    Evaluation,
    Insertion,
    Prefix,
    Schedule,
    evaluate,
    stops_for,
)


@dataclass(frozen=True, slots=True)
class PlanSums:
    """A plan's running sums for the local insertion check of the large-neighbourhood
    search (:mod:`~prebook_sumo.planning.offline.local_insert`): ``distance[k]`` and
    ``lateness[k]`` (drop-off time - earliest pick-up, over the drop-offs) after the first
    ``k`` stops, and ``end_distance``, the drive from the last stop to the end constraint
    (0 without one). An insertion's objective change is then the change of the part of
    the schedule it touches. ``distance[k]`` and ``lateness[k]`` are bit for bit
    :func:`~prebook_sumo.planning.schedule.evaluate`'s running sums after ``k`` stops (the
    same additions in the same order), so an evaluation of a changed schedule can resume
    from them. ``served``: the drop-offs' requests in order, ``served_before[k]`` of them
    among the first ``k`` stops; ``abs_lateness``: the sum of the drop-offs' absolute
    lateness (a magnitude for rounding bounds)."""

    distance: tuple[float, ...]
    lateness: tuple[float, ...]
    end_distance: float
    served: tuple[RequestId, ...] = ()
    served_before: tuple[int, ...] = (0,)
    abs_lateness: float = 0.0
    abs_before: tuple[float, ...] = (0.0,)  # abs_lateness's running sum after k stops


class PlanStates(Sequence[VehicleState]):
    """The vehicle's state after each prefix of a plan's stops (``states[k]``: after the
    first ``k``), made on first access and kept. Why lazy: the searches rebuild a changed
    plan from its change on and then read the state at one or two places of it; making
    every state of every rebuilt plan (a frozen object with its passengers on board) was a
    tenth of a search round. ``times[k]`` is ``states[k].time`` without making the state.
    A state equals the one made eagerly: the passengers on board in boarding order, each
    with the service start of their pick-up."""

    __slots__ = ("_built", "_starts", "_stops", "times")

    def __init__(
        self, built: list[VehicleState], stops: Schedule, times: list[float], starts: list[float]
    ) -> None:
        # built: the states made so far, a prefix (at least the start); times: every
        # state's time (len(stops) + 1); starts: each stop's service start
        self._built, self._stops, self.times, self._starts = built, stops, times, starts

    def __len__(self) -> int:
        return len(self.times)

    @overload
    def __getitem__(self, k: int) -> VehicleState: ...

    @overload
    def __getitem__(self, k: slice) -> list[VehicleState]: ...

    def __getitem__(self, k: int | slice) -> VehicleState | list[VehicleState]:
        if isinstance(k, slice):
            return [self[m] for m in range(*k.indices(len(self.times)))]
        if k < 0:
            k += len(self.times)
        if not 0 <= k < len(self.times):
            raise IndexError(k)
        built = self._built
        if k >= len(built):
            self._make(k)
        return built[k]

    def prefix(self, keep: int) -> list[VehicleState]:
        """The states made so far among the first ``keep + 1`` (a new list), for a plan
        that shares this one's first ``keep`` stops."""
        return self._built[: keep + 1]

    def _make(self, k: int) -> None:
        built, stops, times, starts = self._built, self._stops, self.times, self._starts
        last = built[-1]
        onboard = {ob.request_id: ob for ob in last.onboard}
        vid, end = last.id, last.end_constraint
        for m in range(len(built) - 1, k):
            stop = stops[m]
            if stop.kind is StopKind.PICKUP:
                onboard[stop.request_id] = Onboard(stop.request_id, starts[m])
            else:
                del onboard[stop.request_id]
            built.append(VehicleState(vid, stop.position, times[m + 1], tuple(onboard.values()), end))


@dataclass
class VehiclePlan:
    """A vehicle's current schedule with the state after each prefix (a cache)."""

    vehicle: VehicleState
    stops: Schedule
    objective: float
    arrivals: list[float]
    states: PlanStates  # states[k]: the vehicle after its first k stops
    loads: list[int]  # loads[k]: passengers on board after the first k stops
    _suffix_objective: dict[int, float] = field(default_factory=dict)
    starts: list[float] = field(default_factory=list)  # service start of each stop
    _sums: PlanSums | None = None
    # the compiled local check's arrays of this plan (local_kernel.PlanArrays), built on
    # first use: plans are replaced, never changed in place
    compiled: object = field(default=None, repr=False, compare=False)
    # a plan made by replaced(): its first ``keep`` stops, and the sums and compiled
    # arrays of the plan it was made from, to resume from (not the plan itself: a chain
    # of plans would keep the search's whole history alive); dropped once used
    _base: tuple[int, PlanSums | None, object] | None = field(default=None, repr=False, compare=False)

    @classmethod
    def build(
        cls,
        vehicle: VehicleState,
        stops: Schedule,
        trips: Mapping[RequestId, TripSpec],
        oracle: NetworkOracle,
        params: ServiceParams,
    ) -> VehiclePlan:
        plan = cls.build_if_feasible(vehicle, stops, trips, oracle, params)
        if plan is None:
            ev = evaluate(vehicle, stops, trips, oracle, params)
            raise PlanningBug(f"vehicle {vehicle.id}: schedule became infeasible ({ev.reason})")
        return plan

    @classmethod
    def build_if_feasible(
        cls,
        vehicle: VehicleState,
        stops: Schedule,
        trips: Mapping[RequestId, TripSpec],
        oracle: NetworkOracle,
        params: ServiceParams,
    ) -> VehiclePlan | None:
        """:meth:`build`, or ``None`` where ``evaluate`` finds the schedule infeasible (one
        evaluation where checking first would take two)."""
        ev = evaluate(vehicle, stops, trips, oracle, params, with_timings=True)
        if not ev.feasible:
            return None
        arrivals = [t.arrival for t in ev.timings]
        starts = [t.service_start for t in ev.timings]
        times = [vehicle.time, *(t.departure for t in ev.timings)]
        states = PlanStates([vehicle], stops, times, starts)
        loads = cls._loads(len(vehicle.onboard), stops)
        return cls(vehicle, stops, ev.objective, arrivals, states, loads, starts=starts)

    @staticmethod
    def _loads(load: int, stops: Schedule) -> list[int]:
        """The loads from ``load`` on, after each of ``stops``."""
        loads = [load]
        for stop in stops:
            load += 1 if stop.kind is StopKind.PICKUP else -1
            loads.append(load)
        return loads

    def evaluate_from(
        self,
        keep: int,
        rest: Schedule,
        trips: Mapping[RequestId, TripSpec],
        oracle: NetworkOracle,
        params: ServiceParams,
        *,
        with_timings: bool = False,
    ) -> Evaluation:
        """``evaluate(self.vehicle, self.stops[:keep] + rest, ...)``, bit for bit, walking
        ``rest`` only: it resumes from the state after the first ``keep`` stops and from
        :meth:`sums` (the same additions in the same order as ``evaluate``'s; timings, if
        asked, of ``rest`` only). Why: the searches change a day schedule of ~70 stops
        somewhere in its middle, and re-walking its unchanged start was a third of the
        LNS's time. The one check it cannot repeat, a request picked up again after a
        drop-off among the first ``keep`` stops, cannot arise from inserting a request no
        vehicle serves or from removing stops; the final audit walks every schedule whole."""
        if keep == 0:
            return evaluate(self.vehicle, rest, trips, oracle, params, with_timings=with_timings)
        sums = self.sums(trips, oracle)
        prefix = Prefix(sums.distance[keep], sums.lateness[keep], sums.served[: sums.served_before[keep]])
        return evaluate(
            self.states[keep], rest, trips, oracle, params, with_timings=with_timings, prefix=prefix
        )

    def replaced(
        self,
        stops: Schedule,
        keep: int,
        trips: Mapping[RequestId, TripSpec],
        oracle: NetworkOracle,
        params: ServiceParams,
    ) -> VehiclePlan | None:
        """:meth:`build_if_feasible` of ``stops``, whose first ``keep`` stops are this
        plan's: the same plan, bit for bit, rebuilt from stop ``keep`` on (see
        :meth:`evaluate_from`)."""
        if keep == 0:
            return VehiclePlan.build_if_feasible(self.vehicle, stops, trips, oracle, params)
        ev = self.evaluate_from(keep, stops[keep:], trips, oracle, params, with_timings=True)
        if not ev.feasible:
            return None
        old = self.states
        starts = self.starts[:keep] + [t.service_start for t in ev.timings]
        times = old.times[: keep + 1] + [t.departure for t in ev.timings]
        return VehiclePlan(
            self.vehicle,
            stops,
            ev.objective,
            self.arrivals[:keep] + [t.arrival for t in ev.timings],
            PlanStates(old.prefix(keep), stops, times, starts),
            self.loads[:keep] + self._loads(self.loads[keep], stops[keep:]),
            starts=starts,
            _base=(keep, self._sums, self.compiled),
        )

    def inserted(
        self,
        ins: Insertion,
        trips: Mapping[RequestId, TripSpec],
        oracle: NetworkOracle,
        params: ServiceParams,
    ) -> VehiclePlan:
        """The plan of ``ins``, an insertion into this plan, rebuilt from its pick-up on
        (:meth:`replaced`); an infeasible one is a bug of whoever found it."""
        return self._checked(ins.schedule, ins.unchanged, trips, oracle, params)

    def insert_at(
        self,
        trip: TripSpec,
        i: int,
        j: int,
        trips: Mapping[RequestId, TripSpec],
        oracle: NetworkOracle,
        params: ServiceParams,
    ) -> VehiclePlan:
        """The plan with ``trip``'s pick-up before stop ``i`` and its drop-off before stop
        ``j``, evaluated from stop ``i`` on (:meth:`replaced`); an infeasible one is a bug
        of the check that chose it."""
        pickup, dropoff = stops_for(trip)
        stops = self.stops
        return self._checked((*stops[:i], pickup, *stops[i:j], dropoff, *stops[j:]), i, trips, oracle, params)

    def _checked(
        self,
        stops: Schedule,
        keep: int,
        trips: Mapping[RequestId, TripSpec],
        oracle: NetworkOracle,
        params: ServiceParams,
    ) -> VehiclePlan:
        plan = self.replaced(stops, keep, trips, oracle, params)
        if plan is None:
            ev = evaluate(self.vehicle, stops, trips, oracle, params)
            raise PlanningBug(f"vehicle {self.vehicle.id}: schedule became infeasible ({ev.reason})")
        return plan

    def expected_position(self, t: float) -> Position:
        """Where the vehicle is expected at ``t``: its last stop arrived at by ``t``."""
        k = bisect.bisect_right(self.arrivals, t)
        return self.vehicle.position if k == 0 else self.stops[k - 1].position

    def suffix_objective(
        self, k: int, trips: Mapping[RequestId, TripSpec], oracle: NetworkOracle, params: ServiceParams
    ) -> float:
        if k not in self._suffix_objective:
            ev = evaluate(self.states[k], self.stops[k:], trips, oracle, params)
            self._suffix_objective[k] = ev.objective
        return self._suffix_objective[k]

    def sums(self, trips: Mapping[RequestId, TripSpec], oracle: NetworkOracle) -> PlanSums:
        """The plan's :class:`PlanSums` (computed once: plans are replaced, never changed)."""
        if self._sums is None:
            keep, base = (0, None) if self._base is None else self._base[:2]
            if base is None:
                keep, dist, late, served, before, mag = 0, [0.0], [0.0], [], [0], [0.0]
                pos = self.vehicle.position
            else:  # the same sums, resumed after the unchanged first ``keep`` stops
                dist, late = list(base.distance[: keep + 1]), list(base.lateness[: keep + 1])
                served = list(base.served[: base.served_before[keep]])
                before, mag = list(base.served_before[: keep + 1]), list(base.abs_before[: keep + 1])
                pos = self.stops[keep - 1].position if keep else self.vehicle.position
            d, lateness, magnitude = dist[-1], late[-1], mag[-1]
            for stop, start in zip(self.stops[keep:], self.starts[keep:], strict=True):
                d += oracle.distance(pos, stop.position)
                if stop.kind is StopKind.DROPOFF:
                    term = start - trips[stop.request_id].earliest_pickup
                    lateness += term
                    magnitude += abs(term)
                    served.append(stop.request_id)
                dist.append(d)
                late.append(lateness)
                before.append(len(served))
                mag.append(magnitude)
                pos = stop.position
            end = self.vehicle.end_constraint
            end_d = oracle.distance(pos, end.position) if end is not None else 0.0
            self._sums = PlanSums(
                tuple(dist), tuple(late), end_d, tuple(served), tuple(before), magnitude, tuple(mag)
            )
            self._drop_base()
        return self._sums

    def _drop_base(self) -> None:
        """Forget the base once the sums and the compiled arrays no longer need it."""
        if self._base is not None and self._sums is not None and self.compiled is not None:
            self._base = None


def fast_best_insertion(
    plan: VehiclePlan,
    trip: TripSpec,
    trips: Mapping[RequestId, TripSpec],
    oracle: NetworkOracle,
    params: ServiceParams,
) -> Insertion | None:
    """The insertion of ``trip`` into ``plan`` that raises the objective least (see the
    module docstring); ``None`` if none is feasible. ``trips`` must contain ``trip``."""
    stops, states, loads = plan.stops, plan.states, plan.loads
    n = len(stops)
    pickup, dropoff = stops_for(trip)
    after_pickup = trip.earliest_pickup + params.boarding_time  # lower bound on later starts
    max_between = params.capacity - 1  # load allowed on the stops between pick-up and drop-off
    best: tuple[float, int, int, Schedule, object] | None = None
    min_later_latest = float("inf")  # min latest pick-up of the pick-ups in stops[i:]
    for i in range(n, -1, -1):
        if i < n and stops[i].kind is StopKind.PICKUP:
            min_later_latest = min(min_later_latest, trips[stops[i].request_id].latest_pickup)
        if min_later_latest + TIME_EPS < after_pickup:
            break  # the same pick-up lies after every earlier position too
        state = states[i]
        if state.time > trip.latest_pickup + TIME_EPS or loads[i] > max_between:
            continue
        if any(
            after_pickup - ob.pickup_time > trips[ob.request_id].max_ride_time + TIME_EPS
            for ob in state.onboard
        ):
            continue
        base = None
        for j in range(i, n + 1):
            if j > i and loads[j] > max_between:
                break  # stop j-1 would carry one passenger too many
            if params.boarding_time * (1 + j - i) > trip.max_ride_time + TIME_EPS:
                break
            cand = (pickup, *stops[i:j], dropoff, *stops[j:])
            ev = evaluate(state, cand, trips, oracle, params)
            if not ev.feasible:
                continue
            if base is None:
                base = plan.suffix_objective(i, trips, oracle, params)
            delta = ev.objective - base
            if best is None or (delta, i, j) < best[:3]:
                best = (delta, i, j, stops[:i] + cand, ev)
    if best is None:
        return None
    delta, i, _, schedule, _ = best
    full = evaluate(plan.vehicle, schedule, trips, oracle, params)
    if not full.feasible:
        raise PlanningBug(f"suffix check accepted an infeasible insertion of {trip.id}: {full.reason}")
    return Insertion(schedule, full, full.objective - plan.objective, unchanged=i)


class InsertionPlanner:
    """Insertion (I) behind the :class:`~prebook_sumo.planning.interfaces.PrebookingPlanner`
    interface. ``n_insert_max_v`` nearest vehicles (by expected position) are tried."""

    def __init__(self, config: InsertionConfig | None = None) -> None:
        self.config = config or InsertionConfig()

    def __repr__(self) -> str:
        return f"InsertionPlanner(n_insert_max_v={self.config.n_insert_max_v})"

    def __call__(
        self,
        trips: Sequence[TripSpec],
        vehicles: Sequence[VehicleState],
        oracle: NetworkOracle,
        params: ServiceParams,
    ) -> OfflineResult:
        # the local check imports this module (VehiclePlan), hence imported here
        from prebook_sumo.planning.offline.local_insert import exact_best_insertion

        start = time.perf_counter()
        by_id = check_inputs(trips, vehicles)
        plans = [VehiclePlan.build(v, (), by_id, oracle, params) for v in vehicles]
        k = min(self.config.n_insert_max_v, len(plans))
        for trip in sorted(trips, key=sort_key):
            origin, t_e = trip.request.origin, trip.earliest_pickup
            near = heapq.nsmallest(
                k,
                range(len(plans)),
                key=lambda i: (oracle.travel_time(plans[i].expected_position(t_e), origin, t_e), i),
            )
            best: tuple[float, int, Insertion] | None = None
            for i in near:
                ins = exact_best_insertion(plans[i], trip, by_id, oracle, params)
                if ins is not None and (best is None or (ins.delta, i) < best[:2]):
                    best = (ins.delta, i, ins)
            if best is not None:
                _, i, ins = best
                plans[i] = plans[i].inserted(ins, by_id, oracle, params)
        schedules = {p.vehicle.id: p.stops for p in plans}
        return audit(schedules, by_id, vehicles, oracle, params, time.perf_counter() - start)
