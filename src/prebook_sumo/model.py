"""The typed domain core: positions, requests, stops and vehicle states.

Everything here is a small frozen dataclass or enum without behaviour beyond trivial
derived values, and this module imports nothing from the package, so every other
module (planners, SUMO coupling, KPIs) can share it without cycles.

Units: times are seconds since the simulation day's midnight, distances are metres.
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import StrEnum

RequestId = str
VehicleId = str
EdgeId = str


@dataclass(frozen=True, slots=True, order=True)
class Position:
    """A point of the road network: a SUMO edge and an offset [m] from its start."""

    edge: EdgeId
    offset: float


class RequestKind(StrEnum):
    ON_DEMAND = "on_demand"
    PREBOOKED = "prebooked"


@dataclass(frozen=True, slots=True)
class Request:
    """A customer's trip request.

    ``request_time`` is when the operator learns of it (0 for pre-bookings made the day
    before); ``earliest_pickup`` is the earliest time the customer may be picked up (equal
    to ``request_time`` for on-demand customers).
    """

    id: RequestId
    kind: RequestKind
    request_time: float
    earliest_pickup: float
    origin: Position
    destination: Position


@dataclass(frozen=True, slots=True)
class TripSpec:
    """A request with the limits the schedule core checks, computed once per request.

    ``max_ride_time`` is the longest allowed time from the start of boarding at the
    pick-up to the arrival at the drop-off: ``(1 + max_detour) * direct_time +
    boarding_time`` (the boarding itself is not a detour).
    """

    request: Request
    direct_time: float
    direct_distance: float
    latest_pickup: float
    max_ride_time: float

    @property
    def id(self) -> RequestId:
        return self.request.id

    @property
    def earliest_pickup(self) -> float:
        return self.request.earliest_pickup


class StopKind(StrEnum):
    PICKUP = "pickup"
    DROPOFF = "dropoff"


@dataclass(frozen=True, slots=True)
class Stop:
    """One planned stop: a pick-up or drop-off of one request at a network position."""

    kind: StopKind
    request_id: RequestId
    position: Position


@dataclass(frozen=True, slots=True)
class Onboard:
    """A passenger on board and the time their pick-up (boarding) started."""

    request_id: RequestId
    pickup_time: float


@dataclass(frozen=True, slots=True)
class EndConstraint:
    """A fixed stop a schedule must still reach in time (the first stop after T_rev).

    Nothing may be planned after it; a candidate schedule must arrive at ``position`` no
    later than ``latest_arrival``.
    """

    position: Position
    latest_arrival: float


@dataclass(frozen=True, slots=True)
class VehicleState:
    """What a planner knows of a vehicle: where and when it can next follow a new plan.

    ``position``/``time``: the first point at which the vehicle can be diverted (for a
    moving vehicle a point it can still brake for; for a vehicle serving a stop the
    stop's position at the end of that service). ``onboard``: passengers on board at that
    point. ``end_constraint``: see :class:`EndConstraint`.
    """

    id: VehicleId
    position: Position
    time: float
    onboard: tuple[Onboard, ...] = ()
    end_constraint: EndConstraint | None = None

    @property
    def occupancy(self) -> int:
        return len(self.onboard)


@dataclass(frozen=True, slots=True)
class ServiceParams:
    """The service promise and the schedule objective's prices (seed-study base values).

    Objective of a schedule [€]: ``c_dis * distance + c_vot * sum(t_dropoff - t_e)
    - penalty * |served|``. ``planning_buffer`` [s] is slack the planner keeps on every
    promise (latest pick-up, ride time) against the noise of SUMO's travel times.
    """

    max_wait: float = 360.0
    max_detour: float = 0.40
    capacity: int = 4
    boarding_time: float = 30.0
    c_dis_per_km: float = 0.25
    c_vot_per_h: float = 16.2
    penalty: float = 10_000.0
    planning_buffer: float = 0.0

    @property
    def c_dis_per_m(self) -> float:
        return self.c_dis_per_km / 1000.0

    @property
    def c_vot_per_s(self) -> float:
        return self.c_vot_per_h / 3600.0
