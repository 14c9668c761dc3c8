"""The schedule core: feasibility and objective of a vehicle's stop sequence (pure).

A schedule is an ordered tuple of :class:`~prebook_sumo.model.Stop` that a vehicle
performs from its :class:`~prebook_sumo.model.VehicleState`. Timing rules (the same the
SUMO coupling executes):

* the vehicle drives from stop to stop along the oracle's fastest path;
* at a pick-up it waits until the earliest pick-up ``t_e`` if early; boarding starts at
  ``max(arrival, t_e)`` (the *pick-up time*) and lasts ``boarding_time``;
* at a drop-off alighting starts on arrival (the *drop-off time*) and lasts
  ``boarding_time``.

Feasible means all four constraints hold: no pick-up before ``t_e`` (by construction),
none after ``t_e + max_wait``; ride time (drop-off time - pick-up time) at most
``max_ride_time``; occupancy never above capacity; plus structure (each pick-up before its
drop-off, every passenger on board dropped off) and, if the vehicle has an
:class:`~prebook_sumo.model.EndConstraint`, arrival there in time.

Objective [€] = ``c_dis * distance + c_vot * sum(drop-off time - t_e) - P * |served|``
over the requests dropped off in the schedule (on-board ones included); the drive to an
end constraint counts in the distance.
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping, Sequence
from dataclasses import dataclass, replace

from prebook_sumo.model import (
    Position,
    Request,
    RequestId,
    ServiceParams,
    Stop,
    StopKind,
    TripSpec,
    VehicleState,
)
from prebook_sumo.network.oracle import NetworkOracle

Schedule = tuple[Stop, ...]
TIME_EPS = 1e-6


def make_trip(request: Request, oracle: NetworkOracle, params: ServiceParams) -> TripSpec:
    """Derive a request's limits from its direct trip (departing at ``t_e``), less the
    planning buffer."""
    direct_time = oracle.travel_time(request.origin, request.destination, request.earliest_pickup)
    return TripSpec(
        request=request,
        direct_time=direct_time,
        direct_distance=oracle.distance(request.origin, request.destination),
        latest_pickup=request.earliest_pickup + params.max_wait - params.planning_buffer,
        max_ride_time=(1.0 + params.max_detour) * direct_time + params.boarding_time - params.planning_buffer,
    )


def stops_for(trip: TripSpec) -> tuple[Stop, Stop]:
    """The pick-up and drop-off stop of a request."""
    r = trip.request
    return Stop(StopKind.PICKUP, r.id, r.origin), Stop(StopKind.DROPOFF, r.id, r.destination)


@dataclass(frozen=True, slots=True)
class StopTiming:
    arrival: float
    service_start: float
    departure: float


@dataclass(frozen=True, slots=True)
class Evaluation:
    """Result of :func:`evaluate`. For an infeasible schedule ``reason`` says which
    constraint broke first and the other fields are meaningless."""

    feasible: bool
    reason: str = ""
    objective: float = float("inf")
    distance: float = 0.0
    end_time: float = 0.0
    end_position: Position | None = None
    timings: tuple[StopTiming, ...] = ()
    served: tuple[RequestId, ...] = ()


@dataclass(frozen=True, slots=True)
class Prefix:
    """What :func:`evaluate` has summed over a schedule's first stops: their distance, the
    drop-offs' lateness (drop-off - earliest pick-up) and the requests dropped off, in
    order. With the vehicle's state after those stops, an evaluation of the rest resumes
    from it and gives the whole schedule's result bit for bit (the same additions in the
    same order), walking only the rest (the offline planners' local insertion check)."""

    distance: float
    lateness: float
    served: tuple[RequestId, ...]


def evaluate(
    vehicle: VehicleState,
    stops: Sequence[Stop],
    trips: Mapping[RequestId, TripSpec],
    oracle: NetworkOracle,
    params: ServiceParams,
    *,
    with_timings: bool = False,
    relaxed: bool = False,
    prefix: Prefix | None = None,
) -> Evaluation:
    """Check a schedule from the vehicle's state and compute its objective.

    ``relaxed=True`` ignores the time limits (latest pick-up, ride time, end constraint)
    and checks only structure and capacity: used to measure how late an already accepted
    plan has become under real traffic (see :func:`relax_to_plan`). With ``prefix``,
    ``stops`` continue a schedule whose first stops brought the vehicle to ``vehicle``
    (see :class:`Prefix`).
    """
    pos, t = vehicle.position, vehicle.time
    pickup_time = {ob.request_id: ob.pickup_time for ob in vehicle.onboard}
    load = len(pickup_time)
    if load > params.capacity:
        return Evaluation(False, f"vehicle {vehicle.id} starts with {load} on board > capacity")
    picked: set[RequestId] = set()
    if prefix is None:
        dropped: list[RequestId] = []
        distance = 0.0
        lateness_sum = 0.0
    else:
        dropped, distance, lateness_sum = list(prefix.served), prefix.distance, prefix.lateness
    timings: list[StopTiming] = []
    for stop in stops:
        trip = trips.get(stop.request_id)
        if trip is None:
            return Evaluation(False, f"stop of unknown request {stop.request_id}")
        arrival = t + oracle.travel_time(pos, stop.position, t)
        distance += oracle.distance(pos, stop.position)
        if stop.kind is StopKind.PICKUP:
            if stop.request_id in pickup_time or stop.request_id in picked:
                return Evaluation(False, f"request {stop.request_id} picked up twice")
            start = max(arrival, trip.earliest_pickup)
            if start > trip.latest_pickup + TIME_EPS and not relaxed:
                return Evaluation(False, f"request {stop.request_id} picked up after its latest pick-up")
            picked.add(stop.request_id)
            pickup_time[stop.request_id] = start
            load += 1
            if load > params.capacity:
                return Evaluation(False, f"capacity exceeded at pick-up of {stop.request_id}")
        else:
            start = arrival
            p = pickup_time.pop(stop.request_id, None)
            if p is None:
                return Evaluation(False, f"request {stop.request_id} dropped off before pick-up")
            if start - p > trip.max_ride_time + TIME_EPS and not relaxed:
                return Evaluation(False, f"request {stop.request_id} rides longer than allowed")
            load -= 1
            dropped.append(stop.request_id)
            lateness_sum += start - trip.earliest_pickup
        t = start + params.boarding_time
        pos = stop.position
        if with_timings:
            timings.append(StopTiming(arrival, start, t))
    if pickup_time:
        return Evaluation(False, f"request(s) {sorted(pickup_time)} never dropped off")
    end = vehicle.end_constraint
    if end is not None:
        arrival = t + oracle.travel_time(pos, end.position, t)
        if arrival > end.latest_arrival + TIME_EPS and not relaxed:
            return Evaluation(False, f"vehicle {vehicle.id} misses its end constraint")
        distance += oracle.distance(pos, end.position)
    objective = (
        params.c_dis_per_m * distance + params.c_vot_per_s * lateness_sum - params.penalty * len(dropped)
    )
    return Evaluation(True, "", objective, distance, t, pos, tuple(timings), tuple(dropped))


def relaxed_arrivals(
    vehicle: VehicleState,
    stops: Sequence[Stop],
    trips: Mapping[RequestId, TripSpec],
    oracle: NetworkOracle,
    params: ServiceParams,
) -> list[float] | None:
    """``[t.arrival for t in evaluate(..., with_timings=True, relaxed=True).timings]``, or
    ``None`` where that evaluation is infeasible (structure or capacity), with the same
    operations but no distances and no objective: the loop records a new plan's arrival
    times (whole-day pre-booked plans, at every batch) with it."""
    pos, t = vehicle.position, vehicle.time
    open_ = {ob.request_id for ob in vehicle.onboard}
    if len(open_) > params.capacity:
        return None
    picked: set[RequestId] = set()
    arrivals: list[float] = []
    for stop in stops:
        trip = trips.get(stop.request_id)
        if trip is None:
            return None
        arrival = t + oracle.travel_time(pos, stop.position, t)
        start = arrival
        if stop.kind is StopKind.PICKUP:
            if stop.request_id in open_ or stop.request_id in picked:
                return None
            start = max(arrival, trip.earliest_pickup)
            picked.add(stop.request_id)
            open_.add(stop.request_id)
            if len(open_) > params.capacity:
                return None
        else:
            if stop.request_id not in open_:
                return None
            open_.discard(stop.request_id)
        t = start + params.boarding_time
        pos = stop.position
        arrivals.append(arrival)
    return None if open_ else arrivals


def insertions(stops: Schedule, pickup: Stop, dropoff: Stop, first: int = 0) -> Iterator[Schedule]:
    """Every schedule that inserts ``pickup`` and later ``dropoff`` into ``stops`` without
    reordering them, pick-up not before index ``first`` (stops before it are fixed)."""
    n = len(stops)
    for i in range(first, n + 1):
        head = stops[:i] + (pickup,)
        for j in range(i, n + 1):
            yield head + stops[i:j] + (dropoff,) + stops[j:]


@dataclass(frozen=True, slots=True)
class Insertion:
    """A schedule with one request inserted, its evaluation and its objective change.
    ``unchanged``: how many of its first stops are the schedule it was inserted into (its
    pick-up's position; 0 if unknown), so that the plan of it can be rebuilt from there
    (:meth:`~prebook_sumo.planning.offline.insertion.VehiclePlan.replaced`)."""

    schedule: Schedule
    evaluation: Evaluation
    delta: float
    unchanged: int = 0


def best_insertion(
    vehicle: VehicleState,
    stops: Schedule,
    trip: TripSpec,
    trips: Mapping[RequestId, TripSpec],
    oracle: NetworkOracle,
    params: ServiceParams,
    *,
    base_objective: float | None = None,
    first: int = 0,
) -> Insertion | None:
    """The feasible insertion of ``trip`` into ``stops`` that raises the objective least
    (``None`` if there is none). ``trips`` must contain ``trip``."""
    if base_objective is None:
        base = evaluate(vehicle, stops, trips, oracle, params)
        if not base.feasible:
            return None
        base_objective = base.objective
    pickup, dropoff = stops_for(trip)
    best: Insertion | None = None
    for cand in insertions(stops, pickup, dropoff, first):
        ev = evaluate(vehicle, cand, trips, oracle, params)
        if ev.feasible and (best is None or ev.objective < best.evaluation.objective - 1e-9):
            best = Insertion(cand, ev, ev.objective - base_objective)
    return best


def relax_to_plan(
    vehicle: VehicleState,
    stops: Sequence[Stop],
    trips: Mapping[RequestId, TripSpec],
    oracle: NetworkOracle,
    params: ServiceParams,
) -> tuple[VehicleState, dict[RequestId, TripSpec]]:
    """Widen the limits of accepted requests just enough that the vehicle's current plan
    is feasible again.

    SUMO's travel times differ from the plan, so a plan accepted as feasible can become
    late. Accepted customers are never dropped: the operator keeps serving them, and
    planners must see the current plan as a feasible candidate. This returns the
    vehicle (with a widened end constraint, if needed) and the TripSpecs whose latest
    pick-up / max ride time were widened to what the current plan achieves; lateness is
    counted in the KPIs from SUMO's real times, not here.
    """
    ev = evaluate(vehicle, stops, trips, oracle, params, with_timings=True, relaxed=True)
    if not ev.feasible:  # structure/capacity broken: a bug upstream, not traffic
        raise ValueError(f"plan of vehicle {vehicle.id} is structurally invalid: {ev.reason}")
    widened: dict[RequestId, TripSpec] = {}
    pickup_time = {ob.request_id: ob.pickup_time for ob in vehicle.onboard}
    for stop, timing in zip(stops, ev.timings, strict=True):
        trip = widened.get(stop.request_id, trips[stop.request_id])
        if stop.kind is StopKind.PICKUP:
            pickup_time[stop.request_id] = timing.service_start
            if timing.service_start > trip.latest_pickup:
                widened[stop.request_id] = replace(trip, latest_pickup=timing.service_start)
        else:
            ride = timing.service_start - pickup_time[stop.request_id]
            if ride > trip.max_ride_time:
                widened[stop.request_id] = replace(trip, max_ride_time=ride)
    end = vehicle.end_constraint
    if end is not None:
        arrival = ev.end_time + oracle.travel_time(
            ev.end_position or vehicle.position, end.position, ev.end_time
        )
        if arrival > end.latest_arrival:
            vehicle = replace(vehicle, end_constraint=replace(end, latest_arrival=arrival))
    return vehicle, widened
