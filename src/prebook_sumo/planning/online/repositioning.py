"""Reactive repositioning: send idle vehicles towards origins of rejected requests.

Every repositioning period the origins of on-demand requests rejected since the last
round become targets. Candidates are idle vehicles (nothing on board, no on-demand work
planned). A vehicle whose next stop is a pre-booked pick-up at ``p_b`` starting at
``t_b`` qualifies for target ``p_r`` only if ``t_b > t + T_repo + tt(p_v, p_r) +
tt(p_r, p_b)`` (it has T_repo of slack at the target), and its effective cost is the
detour ``tt(p_v, p_r) + tt(p_r, p_b) - tt(p_v, p_b)``; a vehicle with nothing planned
costs ``tt(p_v, p_r)``. Vehicles are assigned to targets minimising the total (effective)
travel time, each vehicle and each target at most once (a linear assignment problem,
solved exactly by scipy's ``linear_sum_assignment``).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from scipy.optimize import linear_sum_assignment

from prebook_sumo.model import Position, VehicleId, VehicleState
from prebook_sumo.network.oracle import NetworkOracle

INELIGIBLE = 1e12


@dataclass(frozen=True, slots=True)
class RepositionCandidate:
    """An idle vehicle; ``next_prebooked`` is its next pre-booked pick-up (position,
    planned start) if it has one."""

    vehicle: VehicleState
    next_prebooked: tuple[Position, float] | None = None


@dataclass(frozen=True, slots=True)
class RepositionMove:
    vehicle: VehicleId
    target: Position
    leave_by: float | None  # latest departure from the target to make the next pre-booking


def eligible_cost(
    c: RepositionCandidate, target: Position, t: float, t_repo: float, oracle: NetworkOracle
) -> float | None:
    """Effective cost of sending ``c`` to ``target``, or ``None`` if it is not eligible."""
    v = c.vehicle
    to_target = oracle.travel_time(v.position, target, v.time)
    if c.next_prebooked is None:
        return to_target
    p_b, t_b = c.next_prebooked
    onward = oracle.travel_time(target, p_b, v.time + to_target)
    if t_b <= t + t_repo + to_target + onward:
        return None
    return to_target + onward - oracle.travel_time(v.position, p_b, v.time)


def assign_repositioning(
    t: float,
    candidates: Sequence[RepositionCandidate],
    targets: Sequence[Position],
    oracle: NetworkOracle,
    *,
    t_repo: float,
) -> list[RepositionMove]:
    """Optimal vehicle-to-target assignment among eligible pairs."""
    if not candidates or not targets:
        return []
    cost = np.full((len(candidates), len(targets)), INELIGIBLE)
    for i, c in enumerate(candidates):
        for j, p in enumerate(targets):
            e = eligible_cost(c, p, t, t_repo, oracle)
            if e is not None:
                cost[i, j] = e
    rows, cols = linear_sum_assignment(cost)
    moves = []
    for i, j in zip(rows, cols, strict=True):
        if cost[i, j] >= INELIGIBLE:
            continue
        c, p = candidates[i], targets[j]
        leave_by = None
        if c.next_prebooked is not None:
            p_b, t_b = c.next_prebooked
            leave_by = t_b - oracle.travel_time(p, p_b, t)
        moves.append(RepositionMove(c.vehicle.id, p, leave_by))
    return sorted(moves, key=lambda m: m.vehicle)
