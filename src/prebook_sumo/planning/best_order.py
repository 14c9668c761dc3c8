"""The exact best stop order for one set of requests: :func:`best_schedule`.

Split out of :mod:`prebook_sumo.planning.bundles` (which grows bundles from it) because the
depth-first search and its timing rules are a concern of their own: the compiled kernel
(:mod:`prebook_sumo.planning.kernel`) mirrors :class:`_OrderSearch` and is tested against it.

Feasibility and objective are those of :func:`prebook_sumo.planning.schedule.evaluate`; every
schedule returned here has been re-checked by it. :func:`best_schedule` is exact under the
oracle properties listed in :mod:`prebook_sumo.planning.bundles` (triangle inequality,
departure-independent travel times): it only prunes partial orders that provably cannot be
completed feasibly or cheaper than the best order found.

**Vehicle-independent schedules** (``vehicle=None``) are performed by a *virtual vehicle*
standing at the schedule's first stop (a pick-up) at ``max(t_e, start_time)`` of that
request, see :func:`virtual_vehicle`.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence

from prebook_sumo.model import Position, RequestId, ServiceParams, Stop, StopKind, TripSpec, VehicleState
from prebook_sumo.network.oracle import NetworkOracle
from prebook_sumo.planning.compiled import compiled_search
from prebook_sumo.planning.kernel import MAX_STOPS, BatchLegs
from prebook_sumo.planning.schedule import TIME_EPS, Evaluation, Schedule, evaluate, stops_for

VIRTUAL_VEHICLE_ID = "<virtual>"


def virtual_vehicle(
    schedule: Schedule, trips: Mapping[RequestId, TripSpec], start_time: float | None = None
) -> VehicleState:
    """The vehicle a vehicle-independent schedule is evaluated with: standing at its first
    stop (a pick-up) at ``max(t_e, start_time)`` of that request."""
    if not schedule:
        return VehicleState(VIRTUAL_VEHICLE_ID, Position("", 0.0), start_time or 0.0)
    first = schedule[0]
    trip = trips[first.request_id]
    t0 = trip.earliest_pickup if start_time is None else max(trip.earliest_pickup, start_time)
    return VehicleState(VIRTUAL_VEHICLE_ID, first.position, t0)


# -- exact best order ------------------------------------------------------------------


class _OrderSearch:
    """Depth-first search over stop orders of one vehicle (the exact core).

    Mirrors :func:`~prebook_sumo.planning.schedule.evaluate`'s timing rules incrementally so a
    partial order can be cut as soon as it breaks a constraint, or as soon as a lower
    bound of its cost (distance so far + value of time of every drop-off if driven to
    directly) reaches the best complete order. The cost compared is the objective
    without the constant ``-P * |served|``.
    """

    def __init__(
        self,
        vehicle: VehicleState,
        stops: Sequence[Stop],
        trips: Mapping[RequestId, TripSpec],
        oracle: NetworkOracle,
        params: ServiceParams,
    ) -> None:
        self.vehicle = vehicle
        self.oracle = oracle
        self.params = params
        # per stop, flattened for speed: (position, is pick-up, request, t_e, latest pick-up, max ride)
        self.info = [
            (
                s.position,
                s.kind is StopKind.PICKUP,
                s.request_id,
                trips[s.request_id].earliest_pickup,
                trips[s.request_id].latest_pickup + TIME_EPS,
                trips[s.request_id].max_ride_time + TIME_EPS,
            )
            for s in stops
        ]
        self.best_cost = math.inf
        self.best_order: tuple[int, ...] | None = None

    def run(self, bound: float = math.inf, first: int | None = None) -> None:
        """Search; only orders cheaper than ``bound`` are kept. ``first``: index of a
        stop that must come first."""
        self.best_cost = min(self.best_cost, bound)
        v, p = self.vehicle, self.params
        ride_start = {ob.request_id: ob.pickup_time for ob in v.onboard}
        if len(ride_start) > p.capacity:
            return
        remaining = frozenset(range(len(self.info)))
        if first is not None:
            arrival = v.time + self.oracle.travel_time(v.position, self.info[first][0], v.time)
            self._step(first, v.position, 0.0, 0.0, ride_start, remaining - {first}, (), arrival)
        else:
            self._expand(v.position, v.time, 0.0, 0.0, ride_start, remaining, ())

    def _step(
        self,
        i: int,
        pos: Position,
        dist: float,
        late: float,
        ride_start: dict[RequestId, float],
        remaining: frozenset[int],
        order: tuple[int, ...],
        arrival: float,
    ) -> None:
        """Serve stop ``i`` next, arriving there at ``arrival``."""
        position, is_pickup, rid, t_e, latest, max_ride = self.info[i]
        dist += self.oracle.distance(pos, position)
        if is_pickup:
            start = arrival if arrival > t_e else t_e
            if start > latest or len(ride_start) >= self.params.capacity:
                return
            ride_start = {**ride_start, rid: start}
        else:
            start = arrival
            if start - ride_start[rid] > max_ride:
                return
            ride_start = {k: x for k, x in ride_start.items() if k != rid}
            late += start - t_e
        self._expand(
            position, start + self.params.boarding_time, dist, late, ride_start, remaining, (*order, i)
        )

    def _expand(
        self,
        pos: Position,
        t: float,
        dist: float,
        late: float,
        ride_start: dict[RequestId, float],
        remaining: frozenset[int],
        order: tuple[int, ...],
    ) -> None:
        if not remaining:
            self._complete(pos, t, dist, late, ride_start, order)
            return
        tt = self.oracle.travel_time
        end = self.vehicle.end_constraint
        if end is not None and t + tt(pos, end.position, t) > end.latest_arrival + TIME_EPS:
            return
        children: list[tuple[float, int]] = []
        late_lb = late
        info = self.info
        for j in remaining:
            position, is_pickup, rid, t_e, latest, max_ride = info[j]
            arr = t + tt(pos, position, t)
            if is_pickup:
                if arr > latest:  # (latest >= t_e) it can only get later
                    return
                children.append((arr, j))
            else:
                late_lb += arr - t_e
                started = ride_start.get(rid)
                if started is not None:
                    if arr - started > max_ride:
                        return
                    children.append((arr, j))
        p = self.params
        if p.c_dis_per_m * dist + p.c_vot_per_s * late_lb >= self.best_cost:
            return
        children.sort()
        for arr, j in children:
            self._step(j, pos, dist, late, ride_start, remaining - {j}, order, arr)

    def _complete(
        self,
        pos: Position,
        t: float,
        dist: float,
        late: float,
        ride_start: dict[RequestId, float],
        order: tuple[int, ...],
    ) -> None:
        if ride_start:
            return  # a drop-off without its pick-up in the stop set
        end = self.vehicle.end_constraint
        if end is not None:
            if t + self.oracle.travel_time(pos, end.position, t) > end.latest_arrival + TIME_EPS:
                return
            dist += self.oracle.distance(pos, end.position)
        cost = self.params.c_dis_per_m * dist + self.params.c_vot_per_s * late
        if cost < self.best_cost:
            self.best_cost = cost
            self.best_order = order


def best_schedule(
    vehicle: VehicleState | None,
    fixed: Schedule,
    add: Sequence[TripSpec],
    trips: Mapping[RequestId, TripSpec],
    oracle: NetworkOracle,
    params: ServiceParams,
    *,
    start_time: float | None = None,
    upper_bound: tuple[Schedule, Evaluation] | None = None,
    legs: BatchLegs | None = None,
) -> tuple[Schedule, Evaluation] | None:
    """The minimum-objective feasible order of ``fixed``'s stops plus the pick-up and
    drop-off of every trip in ``add`` (``None`` if no order is feasible). Exact.

    ``fixed`` is a set of stops in any order (e.g. drop-offs of passengers on board and
    stops of pinned requests); only each pick-up before its drop-off is enforced.
    ``trips`` must hold the TripSpec of every request named. ``vehicle=None`` plans for a
    virtual vehicle at the first pick-up (see :func:`virtual_vehicle`; ``fixed`` must then
    be empty). ``upper_bound``: a known feasible schedule of the same stops (e.g. an
    insertion); the search only looks for cheaper ones, which speeds it up, and returns it
    if none is cheaper. ``legs``: the batch's leg matrices; with them a real vehicle's
    search runs compiled (:mod:`prebook_sumo.planning.kernel`, the same result).
    """
    stops = [*fixed, *(s for trip in add for s in stops_for(trip))]
    # (not `set - trips.keys()`: that copies all of trips, i.e. the whole day, per call)
    missing = {s.request_id for s in stops if s.request_id not in trips}
    if missing:
        raise ValueError(f"best_schedule: trips lacks the TripSpec of {sorted(missing)}")
    fixed_cost = params.penalty * sum(1 for s in stops if s.kind is StopKind.DROPOFF)
    bound = math.inf if upper_bound is None else upper_bound[1].objective + fixed_cost
    best: tuple[Schedule, VehicleState] | None = None
    if vehicle is None:
        if fixed:
            raise ValueError("best_schedule: a virtual vehicle (vehicle=None) cannot have fixed stops")
        for i, stop in enumerate(stops):
            if stop.kind is not StopKind.PICKUP:
                continue
            virt = virtual_vehicle((stop,), trips, start_time)
            search = _OrderSearch(virt, stops, trips, oracle, params)
            search.run(bound, first=i)
            if search.best_order is not None:
                bound = search.best_cost
                best = tuple(stops[k] for k in search.best_order), virt
    else:
        found: Sequence[int] | None
        if legs is not None and len(stops) <= MAX_STOPS and legs.covers_vehicle(vehicle, stops):
            found = compiled_search(vehicle, stops, trips, params, legs, bound)
        else:  # the reference search
            search = _OrderSearch(vehicle, stops, trips, oracle, params)
            search.run(bound)
            found = search.best_order
        if found is not None:
            best = tuple(stops[k] for k in found), vehicle
    if best is None:
        if upper_bound is not None:
            return upper_bound
        if not stops and vehicle is None:
            return (), evaluate(virtual_vehicle((), trips, start_time), (), trips, oracle, params)
        return None
    schedule, veh = best
    ev = evaluate(veh, schedule, trips, oracle, params)
    if not ev.feasible:  # the search mirrors evaluate; a mismatch is a bug
        raise AssertionError(f"best_schedule found an order evaluate rejects: {ev.reason}")
    return schedule, ev
