"""The narrow interfaces between the operator and its planners (pure; no libsumo).

An *online assigner* answers a batch: given the fleet's divertible states, each
vehicle's current plan and the new requests, it returns a new plan per vehicle and
which new requests it accepts. A *pre-booking planner* answers all pre-bookings before
the day starts with one offline schedule per vehicle. Implementations are callables
chosen from the config by a registry (see :mod:`prebook_sumo.planning.operator`).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Protocol

from prebook_sumo.model import RequestId, ServiceParams, TripSpec, VehicleId, VehicleState
from prebook_sumo.network.oracle import NetworkOracle
from prebook_sumo.planning.schedule import Schedule


@dataclass(frozen=True)
class OnlineProblem:
    """One batch of the online assignment at ``time``.

    * ``plans[v]``: v's current stops after its state (accepted requests not yet picked up,
      drop-offs of passengers on board, revealed pre-booked stops).
    * ``pinned[v]``: requests not on board that must stay on v (revealed pre-bookings
      between T_short and T_rev); requests on board are always fixed to their vehicle.
    * Every other request with a pick-up in some plan is *accepted*: it must be served, by
      any vehicle. ``new`` requests may be accepted (at most once) or rejected.
    * ``trips`` holds the TripSpec of every request named anywhere in the problem.
    """

    time: float
    vehicles: tuple[VehicleState, ...]
    plans: Mapping[VehicleId, Schedule]
    new: tuple[RequestId, ...]
    trips: Mapping[RequestId, TripSpec]
    pinned: Mapping[VehicleId, frozenset[RequestId]] = field(default_factory=dict)


@dataclass(frozen=True)
class BatchStats:
    """What a batch cost, for logs and benchmarks."""

    n_bundles: int = 0
    build_seconds: float = 0.0
    solve_seconds: float = 0.0
    optimal: bool = True
    solver_status: str = ""


@dataclass(frozen=True)
class OnlineDecision:
    plans: Mapping[VehicleId, Schedule]
    accepted: frozenset[RequestId]
    rejected: frozenset[RequestId]
    stats: BatchStats = field(default_factory=BatchStats)


class OnlineAssigner(Protocol):
    def __call__(
        self, problem: OnlineProblem, oracle: NetworkOracle, params: ServiceParams
    ) -> OnlineDecision: ...


@dataclass(frozen=True)
class OfflineResult:
    """Offline schedules of all vehicles for the day and the binding answers."""

    schedules: Mapping[VehicleId, Schedule]
    accepted: frozenset[RequestId]
    rejected: frozenset[RequestId]
    objective: float
    runtime: float
    # solves of the plan (FBO windows) that stopped at their wall-clock time limit before
    # proving their optimum: the plan then depends on how fast the machine was at the time
    windows_at_limit: int = 0


class PrebookingPlanner(Protocol):
    def __call__(
        self,
        trips: Sequence[TripSpec],
        vehicles: Sequence[VehicleState],
        oracle: NetworkOracle,
        params: ServiceParams,
    ) -> OfflineResult: ...
