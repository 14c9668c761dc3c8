"""Best insertion whose cost depends on the part of a schedule it changes, not its length.

:func:`~prebook_sumo.planning.offline.insertion.fast_best_insertion` checks each candidate
(pick-up before stop ``i``, drop-off before stop ``j``) by evaluating the whole suffix from
``i`` to the end of the day. On whole-day schedules (~70 stops per vehicle) that is most of
the large-neighbourhood search's time, and almost all of it re-derives times the plan
already has: the change's delay is absorbed at the first pick-up where the vehicle waited
for its earliest pick-up time, and from then on the new schedule is the old one.

:func:`local_best_insertion` returns the same insertion with two exact shortcuts:

* **shared prefix**: the candidates with the same ``i`` share the walk over
  ``pick-up, stops[i:j]``; it is extended by one stop per ``j``, and once that prefix
  breaks a constraint every larger ``j`` contains it with the same times, so the scan
  stops (the old scan evaluated and refused each);
* **agreement**: after the new drop-off the walk continues on the old stops only until
  the vehicle leaves a stop at exactly (bit for bit) the time of the plan, with every
  passenger on board picked up at exactly the plan's time. Then the rest of the schedule
  has the plan's times, hence its feasibility (the plan is feasible) and its objective
  terms, which the plan's running sums
  (:class:`~prebook_sumo.planning.offline.insertion.PlanSums`) give without a walk.

Neither needs the triangle inequality or FIFO travel times (a leg's time may depend on
its departure hour); both assume only non-negative leg times, as the old bounds did. The
objective change is ``c_dis * (new - old distance) + c_vot * (new - old lateness) - P``
over the changed part. The chosen insertion is re-checked by
:func:`~prebook_sumo.planning.schedule.evaluate` on the whole schedule, which gives the
returned :class:`~prebook_sumo.planning.schedule.Insertion` (so its ``delta`` is the
reference's); the candidate deltas differ from the reference's suffix evaluations only by
floating-point summation order (tests compare the two on random instances).

The large-neighbourhood search on a SUMO net runs the same walk compiled
(:mod:`~prebook_sumo.planning.offline.local_kernel`, ``operator.lns.kernel``), which
chooses the same ``(i, j)`` with the same bits of the objective change.
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping
from dataclasses import dataclass

from prebook_sumo.model import Position, RequestId, ServiceParams, StopKind, TripSpec
from prebook_sumo.network.oracle import NetworkOracle
from prebook_sumo.planning.offline.common import PlanningBug
from prebook_sumo.planning.offline.insertion import PlanSums, VehiclePlan, fast_best_insertion
from prebook_sumo.planning.schedule import (
    TIME_EPS,
    Insertion,
    Schedule,
    evaluate,
    stops_for,
)


@dataclass(frozen=True, slots=True)
class _Walk:
    """Where the walk over ``pick-up, stops[i:j]`` stands before the new drop-off."""

    time: float  # departure from the last stop walked
    position: Position
    distance: float  # driven since state i
    lateness: float  # of the drop-offs walked
    onboard: dict[RequestId, float]  # request -> pick-up time (the new one included)
    shifted: frozenset[RequestId]  # on board, picked up at another time than in the plan


def local_best_insertion(
    plan: VehiclePlan,
    trip: TripSpec,
    trips: Mapping[RequestId, TripSpec],
    oracle: NetworkOracle,
    params: ServiceParams,
) -> Insertion | None:
    """The insertion of ``trip`` into ``plan`` that raises the objective least, as
    :func:`~prebook_sumo.planning.offline.insertion.fast_best_insertion` (same candidates,
    same bounds, ties by ``(i, j)``); ``None`` if none is feasible. ``trips`` must contain
    ``trip`` and ``plan`` must not serve it."""
    best = min(candidates(plan, trip, trips, oracle, params), default=None)
    if best is None:
        return None
    _, i, j = best
    return insertion_at(plan, trip, i, j, trips, oracle, params)


def insertion_at(
    plan: VehiclePlan,
    trip: TripSpec,
    i: int,
    j: int,
    trips: Mapping[RequestId, TripSpec],
    oracle: NetworkOracle,
    params: ServiceParams,
) -> Insertion:
    """The insertion of ``trip`` with its pick-up before stop ``i`` and its drop-off before
    stop ``j`` of ``plan``, evaluated on the whole schedule, resumed after its first ``i``
    stops (:meth:`VehiclePlan.evaluate_from`: the same result bit for bit) (the candidate
    the local check chose: its refusal there is a bug)."""
    pickup, dropoff = stops_for(trip)
    stops = plan.stops
    schedule: Schedule = (*stops[:i], pickup, *stops[i:j], dropoff, *stops[j:])
    full = plan.evaluate_from(i, schedule[i:], trips, oracle, params)
    if not full.feasible:
        raise PlanningBug(f"local check accepted an infeasible insertion of {trip.id}: {full.reason}")
    return Insertion(schedule, full, full.objective - plan.objective, unchanged=i)


def candidates(
    plan: VehiclePlan,
    trip: TripSpec,
    trips: Mapping[RequestId, TripSpec],
    oracle: NetworkOracle,
    params: ServiceParams,
) -> Iterator[tuple[float, int, int]]:
    """``(objective change, i, j)`` of every feasible insertion of ``trip`` with its
    pick-up before stop ``i`` and its drop-off before stop ``j`` of ``plan`` (see the
    module docstring); every candidate left out is infeasible."""
    stops, states, loads = plan.stops, plan.states, plan.loads
    n = len(stops)
    sums = plan.sums(trips, oracle)
    tt, dist = oracle.travel_time, oracle.distance
    boarding, cap_between = params.boarding_time, params.capacity - 1
    c_dis, c_vot = params.c_dis_per_m, params.c_vot_per_s
    origin = trip.request.origin
    t_e, latest, max_ride = trip.earliest_pickup, trip.latest_pickup, trip.max_ride_time
    after_pickup = t_e + boarding
    min_later_latest = float("inf")
    for i in range(n, -1, -1):
        if i < n and stops[i].kind is StopKind.PICKUP:
            min_later_latest = min(min_later_latest, trips[stops[i].request_id].latest_pickup)
        if min_later_latest + TIME_EPS < after_pickup:
            break  # the same pick-up lies after every earlier position too
        state = states[i]
        if state.time > latest + TIME_EPS or loads[i] > cap_between:
            continue
        if any(
            after_pickup - ob.pickup_time > trips[ob.request_id].max_ride_time + TIME_EPS
            for ob in state.onboard
        ):
            continue
        t = state.time
        p_start = max(t + tt(state.position, origin, t), t_e)
        if p_start > latest + TIME_EPS:
            continue  # every candidate with this i picks up this late
        onboard = {ob.request_id: ob.pickup_time for ob in state.onboard}
        onboard[trip.id] = p_start
        t, pos, d, lat = p_start + boarding, origin, dist(state.position, origin), 0.0
        shifted: set[RequestId] = set()  # on board, picked up at another time than in the plan
        for j in range(i, n + 1):
            if j > i:
                if loads[j] > cap_between:
                    break  # stop j-1 would carry one passenger too many
                s = stops[j - 1]  # extend the shared prefix by stop j-1
                arrival = t + tt(pos, s.position, t)
                d += dist(pos, s.position)
                r = s.request_id
                if s.kind is StopKind.PICKUP:
                    start = max(arrival, trips[r].earliest_pickup)
                    if start > trips[r].latest_pickup + TIME_EPS:
                        break
                    onboard[r] = start
                    if start != plan.starts[j - 1]:
                        shifted.add(r)
                else:
                    start = arrival
                    if start - onboard.pop(r) > trips[r].max_ride_time + TIME_EPS:
                        break
                    shifted.discard(r)
                    lat += start - trips[r].earliest_pickup
                t, pos = start + boarding, s.position
                if t - p_start > max_ride + TIME_EPS:
                    break  # the drop-off starts no earlier than t, here and for every later j
            if boarding * (1 + j - i) > max_ride + TIME_EPS:
                break
            walk = _Walk(t, pos, d, lat, onboard, frozenset(shifted))
            change = _after_dropoff(plan, sums, trip, j, walk, trips, oracle, params)
            if change is not None:
                dd, dl = change
                yield c_dis * (dd + sums.distance[i]) + c_vot * (dl + sums.lateness[i]) - params.penalty, i, j


def _after_dropoff(
    plan: VehiclePlan,
    sums: PlanSums,
    trip: TripSpec,
    j: int,
    walk: _Walk,
    trips: Mapping[RequestId, TripSpec],
    oracle: NetworkOracle,
    params: ServiceParams,
) -> tuple[float, float] | None:
    """The new drop-off before stop ``j`` and the old stops after it, walked until the
    times agree with the plan again; ``None`` if a constraint breaks. Returns (new -
    old distance, new - old lateness) from state ``i`` on, less the plan's sums up to
    ``i`` (the caller adds them back)."""
    stops, states = plan.stops, plan.states
    tt, dist, boarding = oracle.travel_time, oracle.distance, params.boarding_time
    t, pos = walk.time, walk.position
    arrival = t + tt(pos, trip.request.destination, t)
    if arrival - walk.onboard[trip.id] > trip.max_ride_time + TIME_EPS:
        return None
    d = walk.distance + dist(pos, trip.request.destination)
    lat = walk.lateness + (arrival - trip.earliest_pickup)
    t, pos = arrival + boarding, trip.request.destination
    onboard = walk.onboard
    shifted = set(walk.shifted)
    pickups: dict[RequestId, float] = {}  # pick-ups after the drop-off (onboard is shared)
    for m in range(j, len(stops)):
        if not shifted and t == states[m].time and pos == states[m].position:
            # from here on the schedule is the plan's: same times, same terms
            return d - sums.distance[m], lat - sums.lateness[m]
        s = stops[m]
        arrival = t + tt(pos, s.position, t)
        d += dist(pos, s.position)
        r = s.request_id
        if s.kind is StopKind.PICKUP:
            start = max(arrival, trips[r].earliest_pickup)
            if start > trips[r].latest_pickup + TIME_EPS:
                return None
            pickups[r] = start
            if start != plan.starts[m]:
                shifted.add(r)
        else:
            start = arrival
            p = pickups[r] if r in pickups else onboard[r]
            if start - p > trips[r].max_ride_time + TIME_EPS:
                return None
            shifted.discard(r)
            lat += start - trips[r].earliest_pickup
        t, pos = start + boarding, s.position
    end = plan.vehicle.end_constraint
    n = len(stops)
    if end is None:
        return d - sums.distance[n], lat - sums.lateness[n]
    if t + tt(pos, end.position, t) > end.latest_arrival + TIME_EPS:
        return None
    return d + dist(pos, end.position) - (sums.distance[n] + sums.end_distance), lat - sums.lateness[n]


TIE_REL = 1e-9
"""Relative width of the near-tie window of :func:`exact_best_insertion` (times the
magnitude of the objective's terms; see there)."""

TIE_ABS = 1e-9
"""Absolute width (EUR) added to it."""


def exact_best_insertion(
    plan: VehiclePlan,
    trip: TripSpec,
    trips: Mapping[RequestId, TripSpec],
    oracle: NetworkOracle,
    params: ServiceParams,
) -> Insertion | None:
    """Exactly :func:`~prebook_sumo.planning.offline.insertion.fast_best_insertion`'s
    insertion (the same schedule and the same bits of ``delta``), at the cost of the local
    check plus one suffix evaluation per near-tie.

    The local :func:`candidates` are the reference's feasible candidates (the same ``(i,
    j)`` pairs: both apply the same bounds, the local walk repeats
    :func:`~prebook_sumo.planning.schedule.evaluate`'s time arithmetic operation for
    operation, and it leaves a candidate out only where that arithmetic breaks a
    constraint, or once the times agree bit for bit with the feasible plan's). Their deltas
    and the reference's are the same exact sum of the same floating-point terms, summed in
    another order, so each is within a rounding bound ``B`` of it; ``B`` is below ``2 (n +
    8) u`` times the sum ``M`` of the magnitudes of the terms (distance and lateness
    costs, penalties) of the old and the new schedule, ``u = 2**-53``. The reference's
    minimum therefore lies within ``4 B`` of the local minimum. With non-negative terms a
    candidate's ``M`` is the plan's plus its change (``delta + P``), so the window
    ``TIE_REL * scale + TIE_ABS`` with ``scale`` = the plan's term magnitudes, ``(n + 4) P``
    and ``|local minimum + P|`` holds every candidate the reference could choose (``M`` is at most twice
    ``scale`` for the candidates near the minimum) with a margin of more than 50 for ``n``
    up to 10,000 stops (5,000 for 100). The candidates in the window
    are re-evaluated with the reference's arithmetic (``evaluate`` of the suffix less the
    plan's suffix objective) and the reference's key ``(delta, i, j)`` picks one; a window
    of one candidate is the reference's choice as it stands (the usual case). The returned
    :class:`~prebook_sumo.planning.schedule.Insertion` is the reference's: its evaluation
    of the whole schedule is resumed from the plan's prefix (:meth:`VehiclePlan.evaluate_from`,
    bit for bit ``evaluate``'s). Should ``evaluate`` refuse a windowed candidate (the
    premise broken), the reference itself answers. ``trips`` must contain ``trip`` and
    ``plan`` must not serve it."""
    found = list(candidates(plan, trip, trips, oracle, params))
    if not found:
        return None
    low = min(found)[0]
    sums = plan.sums(trips, oracle)
    stops = plan.stops
    scale = (
        abs(params.c_dis_per_m) * (sums.distance[-1] + sums.end_distance)
        + abs(params.c_vot_per_s) * sums.abs_lateness
        + abs(params.penalty) * (len(stops) + 4)
        + abs(low + params.penalty)
    )
    window = low + TIE_REL * scale + TIE_ABS
    near = [(i, j) for local, i, j in found if local <= window]
    pickup, dropoff = stops_for(trip)
    if len(near) == 1:  # the reference's choice: no need for its arithmetic
        i, j = near[0]
    else:
        keyed: list[tuple[float, int, int]] = []  # the reference's key of each near-tie
        for i, j in near:
            cand = (pickup, *stops[i:j], dropoff, *stops[j:])
            ev = evaluate(plan.states[i], cand, trips, oracle, params)
            if not ev.feasible:
                return fast_best_insertion(plan, trip, trips, oracle, params)
            keyed.append((ev.objective - plan.suffix_objective(i, trips, oracle, params), i, j))
        _, i, j = min(keyed)
    cand = (pickup, *stops[i:j], dropoff, *stops[j:])
    full = plan.evaluate_from(i, cand, trips, oracle, params)
    if not full.feasible:
        if len(near) == 1:  # the premise broken (evaluate refuses the local check's only choice)
            return fast_best_insertion(plan, trip, trips, oracle, params)
        raise PlanningBug(f"suffix check accepted an infeasible insertion of {trip.id}: {full.reason}")
    return Insertion(stops[:i] + cand, full, full.objective - plan.objective, unchanged=i)
