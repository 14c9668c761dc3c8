"""The fleet's phase machine: what each vehicle is doing, and the service rules at a stop.

A vehicle is in one :class:`~prebook_sumo.model.VehiclePhase` at a time. The transitions
(and nothing else) are allowed by :data:`TRANSITIONS`; every change goes through
:meth:`Vehicle.enter`, so an impossible sequence fails at once instead of serving a
customer twice::

    DRIVING ──arrive──▶ SERVING ──service ends──▶ IDLE ──new plan──▶ DRIVING
       │    └─early───▶ EARLY ──Δt before t_e──▶ SERVING
       └─nothing here─▶ HOLDING ──new plan──────▶ DRIVING / SERVING / EARLY

Service follows the schedule core's rules: a pick-up starts at ``max(arrival, t_e)``, each
boarding or alighting takes ``boarding_time``, and consecutive stops at one position are
served as one SUMO stop. This module is pure (no SUMO, no ledger): it returns what
happened, and the loop tells SUMO and the ledger.

Besides its phase a vehicle has one more piece of state, orthogonal to it: ``plan_pending``,
set while SUMO does not yet have the vehicle's current plan (a push SUMO refused, or a plan
that changed during a service); the loop re-pushes it (see :mod:`prebook_sumo.simulation.loop`).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field

from prebook_sumo.model import (
    Onboard,
    Position,
    RequestId,
    Stop,
    StopKind,
    TripSpec,
    VehicleId,
    VehiclePhase,
)

P = VehiclePhase
TRANSITIONS: Mapping[VehiclePhase, frozenset[VehiclePhase]] = {
    P.DRIVING: frozenset({P.SERVING, P.EARLY, P.HOLDING}),
    P.SERVING: frozenset({P.IDLE}),
    P.IDLE: frozenset({P.SERVING, P.EARLY, P.DRIVING}),
    P.EARLY: frozenset({P.SERVING, P.EARLY, P.DRIVING}),
    P.HOLDING: frozenset({P.SERVING, P.EARLY, P.DRIVING}),
}

PlannedKey = tuple[RequestId, StopKind]


class PhaseError(RuntimeError):
    """An impossible phase change: a bug in the loop, never a user error."""


@dataclass(frozen=True, slots=True)
class Leg:
    """What SUMO was given and has not reached yet: a stop and the group served there
    (empty: park only). ``leave_by``: a repositioned vehicle's latest departure from it
    (for its next pre-booking)."""

    stops: tuple[Stop, ...]
    position: Position
    leave_by: float | None = None


@dataclass(frozen=True, slots=True)
class Boarding:
    """One pick-up or drop-off done at a stop; ``start``: when it began."""

    stop: Stop
    start: float


@dataclass
class Vehicle:
    """The bookkeeping of one fleet vehicle (mutable; owned by the loop)."""

    id: VehicleId
    phase: VehiclePhase = VehiclePhase.DRIVING
    onboard: dict[RequestId, float] = field(default_factory=dict)  # request → pick-up time
    queue: list[Stop] = field(default_factory=list)  # the operator's plan, not yet served
    target: Leg | None = None
    stop_pos: Position | None = None  # where it is (or last was) parked
    serving: tuple[Stop, ...] = ()
    service_end: float = 0.0
    arrival: float = 0.0
    arrival_odometer: float = 0.0
    early_since: tuple[float, float] = (0.0, 0.0)  # EARLY: (time, odometer) of its arrival
    plan_pending: bool = False
    push_failures: int = 0
    retry_at: float = -1.0  # a plan refused for an edge closed in SUMO: not re-pushed before
    released_odometer: float = -1.0
    boarded: list[RequestId] = field(default_factory=list)
    alighted: list[RequestId] = field(default_factory=list)
    planned_arrival: dict[PlannedKey, tuple[float, float]] = field(default_factory=dict)
    # live ETA correction: the first plan of the drive to the next stop (key, time, arrival, sd)
    leg_plan: tuple[PlannedKey, float, float, float] | None = None

    def enter(self, phase: VehiclePhase) -> None:
        if phase not in TRANSITIONS[self.phase]:
            raise PhaseError(f"vehicle {self.id}: {self.phase} → {phase} is not a phase change")
        self.phase = phase

    def onboard_state(self) -> tuple[Onboard, ...]:
        return tuple(Onboard(r, p) for r, p in self.onboard.items())

    def is_early_for(
        self, group: Sequence[Stop], t: float, trips: Mapping[RequestId, TripSpec], dt: float
    ) -> bool:
        """Reached its planned pick-up more than one batch interval before ``t_e``."""
        return (
            bool(group)
            and group[0].kind is StopKind.PICKUP
            and self.queue[: len(group)] == list(group)
            and trips[group[0].request_id].earliest_pickup - t > dt
        )

    def begin_service(
        self,
        group: Sequence[Stop],
        pos: Position,
        t: float,
        odometer: float,
        trips: Mapping[RequestId, TripSpec],
        boarding_time: float,
        dt: float,
    ) -> list[Boarding]:
        """The vehicle is at ``pos`` (reached at ``t`` with ``odometer``) to serve ``group``:
        wait there if early, serve it, or hold if the group is no longer planned."""
        self.stop_pos = pos
        self.boarded, self.alighted = [], []
        if self.is_early_for(group, t, trips, dt):
            # wait parked at it, but stay open to new plans until Δt before t_e
            self.enter(P.EARLY)
            self.early_since = (t, odometer)
            self.serving = ()
            self.service_end = trips[group[0].request_id].earliest_pickup - dt
            return []
        if self.phase is P.EARLY:  # the wait is over: serve the stop it waited at
            t, odometer = self.early_since
        leave_by = self.target.leave_by if self.phase is P.DRIVING and self.target is not None else None
        self.arrival, self.arrival_odometer = t, odometer
        if self.queue[: len(group)] != list(group):
            # a stale SUMO stop (the plan changed but could not be pushed yet): serve
            # nobody here, hold, and push the current plan
            self.plan_pending = True
            group = ()
        done = self._serve(group, t, trips, boarding_time)
        clock = done[-1].start + boarding_time if done else t
        self.serving = tuple(group)
        if group:
            self.enter(P.SERVING)
        else:
            self.enter(P.HOLDING)
            if leave_by is not None:
                clock = max(clock, leave_by)
        self.service_end = clock
        return done

    def _serve(
        self, group: Sequence[Stop], t: float, trips: Mapping[RequestId, TripSpec], boarding_time: float
    ) -> list[Boarding]:
        clock, done = t, []
        for stop in group:
            self.queue.pop(0)
            if stop.kind is StopKind.PICKUP:
                start = max(clock, trips[stop.request_id].earliest_pickup)
                self.onboard[stop.request_id] = start
                self.boarded.append(stop.request_id)
            else:
                start = clock
                self.onboard.pop(stop.request_id)
                self.alighted.append(stop.request_id)
            done.append(Boarding(stop, start))
            clock = start + boarding_time
        return done

    def end_service(self) -> None:
        """The service in progress is over (the loop logs the stop first)."""
        self.enter(P.IDLE)

    def release(self, odometer: float) -> None:
        """SUMO let the vehicle go from its stop (``resume``)."""
        self.enter(P.DRIVING)
        self.released_odometer = odometer

    def next_group_here(self) -> tuple[Stop, ...] | None:
        """The next group of the plan if it is served where the vehicle stands."""
        if self.queue and self.queue[0].position == self.stop_pos:
            return tuple(groups(self.queue)[0])
        return None

    def service_due(self, t: float) -> bool:
        """A service ends, or a waiting vehicle must move on with its plan, at ``t``.
        (Asked of every vehicle at every step: plain comparisons, no phase properties.)"""
        phase = self.phase
        return phase is not P.DRIVING and self.service_end <= t and (bool(self.queue) or phase is P.SERVING)

    def remember_plan(
        self,
        t: float,
        arrivals: Sequence[float],
        *,
        learn: bool,
        leg_sd: float = 0.0,
        leg_arrival: float | None = None,
    ) -> None:
        """The arrival times the new plan (made at ``t``) predicts for its queue (the ETAs);
        with ``learn``, a pure drive to the next stop is kept for the live ETA correction
        (not spans over several stops, not the pre-booking plan), with the standard
        deviation ``leg_sd`` the oracle gave it (learned times: the width of their quantile)
        and its arrival on the planners' mean ``leg_arrival`` (default: the ETA)."""
        for s, arrival in zip(self.queue, arrivals, strict=True):
            self.planned_arrival[(s.request_id, s.kind)] = (t, arrival)
        if learn and self.queue and not self.phase.at_stop:
            key = (self.queue[0].request_id, self.queue[0].kind)
            if self.leg_plan is None or self.leg_plan[0] != key:
                mean = arrivals[0] if leg_arrival is None else leg_arrival
                self.leg_plan = (key, t, mean, leg_sd)

    def divertible_time(self, t: float) -> float:
        """At a stop: when it can next follow a new plan (now if parked)."""
        return t if self.phase.parked else max(t, self.service_end)


def groups(stops: Sequence[Stop]) -> list[list[Stop]]:
    """Consecutive stops at the same position, served as one SUMO stop."""
    out: list[list[Stop]] = []
    for s in stops:
        if out and out[-1][0].position == s.position:
            out[-1].append(s)
        else:
            out.append([s])
    return out
