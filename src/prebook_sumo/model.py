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


class RequestStatus(StrEnum):
    """Where a request stands. Moves only forward: pending → accepted → onboard → served,
    or pending → rejected (see :mod:`prebook_sumo.simulation.ledger`). ``LOST_VEHICLE``: the
    customer was on board or assigned to a fleet vehicle that vanished from SUMO (removed
    by SUMO or through libsumo); a final status with its reason in its name, so a fault in
    traffic never makes a customer disappear."""

    PENDING = "pending"
    ACCEPTED = "accepted"
    REJECTED = "rejected"
    ONBOARD = "onboard"
    SERVED = "served"
    LOST_VEHICLE = "lost_vehicle"

    @property
    def is_open(self) -> bool:
        """The operator still owes this customer something."""
        return self in (RequestStatus.PENDING, RequestStatus.ACCEPTED, RequestStatus.ONBOARD)

    @property
    def outcome(self) -> str:
        """The ``status`` column of ``requests.csv``: served | rejected | unfinished |
        lost_vehicle."""
        if self in (RequestStatus.SERVED, RequestStatus.REJECTED, RequestStatus.LOST_VEHICLE):
            return self.value
        return "unfinished"


class VehiclePhase(StrEnum):
    """What a fleet vehicle is doing (see :mod:`prebook_sumo.simulation.fleet`).

    * ``DRIVING``: released from its last stop (or just inserted), driving to the stop SUMO
      was given; its plan can change at the first point it can still brake for.
    * ``SERVING``: boarding/alighting at a stop until ``service_end``; the service is locked,
      a new plan applies when it ends; the stop is logged when it ends.
    * ``EARLY``: parked at a (pre-booked) pick-up more than Δt before its earliest pick-up;
      open to new plans until Δt before it, then it serves the stop it waited at.
    * ``HOLDING``: parked with nothing to serve (at its start, a repositioning target or a
      stop that is no longer planned); a new plan applies at once.
    * ``IDLE``: parked where its last service ended, nothing left to do; a new plan applies
      at once, and repositioning may send it off at once.
    """

    DRIVING = "driving"
    SERVING = "serving"
    EARLY = "early"
    HOLDING = "holding"
    IDLE = "idle"

    @property
    def at_stop(self) -> bool:
        return self is not VehiclePhase.DRIVING

    @property
    def parked(self) -> bool:
        """At a stop without a service in progress: plans apply at once."""
        return self in (VehiclePhase.EARLY, VehiclePhase.HOLDING)


@dataclass(frozen=True, slots=True)
class RequestEvent:
    """One change of a request's state, at SUMO time ``time``.

    ``vehicle``: the vehicle planned for (``assigned``) or carrying (``onboard``,
    ``served``) the customer. ``pickup_arrival``: when that vehicle reached the pick-up
    (``onboard`` only; boarding may start later, at the earliest pick-up).
    """

    time: float
    request_id: RequestId
    status: RequestStatus | None  # None: the planned vehicle changed, not the status
    vehicle: VehicleId = ""
    pickup_arrival: float = float("nan")


@dataclass(frozen=True, slots=True)
class StopEvent:
    """A stop SUMO really performed: arrival, service, and who boarded / alighted."""

    vehicle: VehicleId
    edge: EdgeId
    offset: float
    arrival: float
    departure: float
    boarded: tuple[RequestId, ...]
    alighted: tuple[RequestId, ...]
    occupancy_after: int
    odometer: float
    plan_time: float  # when the plan that predicted this arrival was made (nan: none)
    planned_arrival: float

    @property
    def kind(self) -> str:
        """``pickup``, ``dropoff`` or ``pickup+dropoff`` (the ``kind`` column of the stop log)."""
        kinds = (StopKind.PICKUP, bool(self.boarded)), (StopKind.DROPOFF, bool(self.alighted))
        return "+".join(k.value for k, present in kinds if present)


@dataclass(frozen=True, slots=True)
class RequestRecord:
    """What happened to one request so far (a snapshot; the ledger replaces it on every
    change). Times are SUMO's; nan: not (yet) happened."""

    trip: TripSpec
    status: RequestStatus = RequestStatus.PENDING
    vehicle: VehicleId = ""  # planned (accepted) or carrying (onboard, served) vehicle
    answer_time: float = float("nan")
    pickup_arrival: float = float("nan")
    pickup_time: float = float("nan")
    dropoff_time: float = float("nan")
