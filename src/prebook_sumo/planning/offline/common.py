"""What both offline pre-booking planners share: input checks and the final audit.

Every planner ends with :func:`audit`: each vehicle's whole-day schedule is re-checked by
:func:`prebook_sumo.planning.schedule.evaluate` from the vehicle's *initial* state (the only
feasibility and objective authority), each request may appear in at most one schedule,
and ``accepted``/``rejected`` partition the input. A planner bug therefore fails loudly
instead of handing the simulation an unservable plan.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

from prebook_sumo.model import RequestId, ServiceParams, StopKind, TripSpec, VehicleId, VehicleState
from prebook_sumo.network.oracle import NetworkOracle
from prebook_sumo.planning.interfaces import OfflineResult
from prebook_sumo.planning.schedule import Schedule, evaluate


class PlanningBug(RuntimeError):
    """A planner produced an output that breaks its own contract (never user input)."""


def check_inputs(trips: Sequence[TripSpec], vehicles: Sequence[VehicleState]) -> dict[RequestId, TripSpec]:
    """Validate the planner input; return the trips by id."""
    by_id: dict[RequestId, TripSpec] = {}
    for t in trips:
        if t.id in by_id:
            raise ValueError(f"duplicate request id {t.id!r} in the pre-bookings; request ids must be unique")
        by_id[t.id] = t
    seen: set[VehicleId] = set()
    for v in vehicles:
        if v.id in seen:
            raise ValueError(f"duplicate vehicle id {v.id!r}; vehicle ids must be unique")
        seen.add(v.id)
    return by_id


def sort_key(trip: TripSpec) -> tuple[float, RequestId]:
    """Both planners handle requests in order of earliest pick-up time (ties: by id)."""
    return trip.earliest_pickup, trip.id


def audit(
    schedules: Mapping[VehicleId, Schedule],
    trips: Mapping[RequestId, TripSpec],
    vehicles: Sequence[VehicleState],
    oracle: NetworkOracle,
    params: ServiceParams,
    runtime: float,
) -> OfflineResult:
    """Check every schedule from its vehicle's initial state and build the result."""
    objective = 0.0
    served: set[RequestId] = set()
    for v in vehicles:
        stops = schedules.get(v.id, ())
        ev = evaluate(v, stops, trips, oracle, params)
        if not ev.feasible:
            raise PlanningBug(f"schedule of vehicle {v.id} is infeasible: {ev.reason}")
        for s in stops:
            if s.kind is StopKind.PICKUP:
                if s.request_id in served:
                    raise PlanningBug(f"request {s.request_id} is served twice")
                served.add(s.request_id)
        objective += ev.objective
    unknown = set(schedules) - {v.id for v in vehicles}
    if unknown:
        raise PlanningBug(f"schedules for unknown vehicles {sorted(unknown)}")
    out = {v.id: tuple(schedules.get(v.id, ())) for v in vehicles}
    return OfflineResult(
        schedules=out,
        accepted=frozenset(served),
        rejected=frozenset(trips) - served,
        objective=objective,
        runtime=runtime,
    )
