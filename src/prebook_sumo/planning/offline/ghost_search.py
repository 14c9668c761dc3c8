"""Ghosts fitted around a finished plan: the ``plain`` shaping of forecast-aware planning.

The ``joint`` shaping (:class:`~prebook_sumo.planning.offline.forecast.ForecastPlanner`)
plans the pre-bookings and the ghosts together and then puts back what the ghosts
displaced. On a saturated fleet that fails: at 50 % pre-booked on a Manhattan day with
200 vehicles the joint FBO plan gives 879 of the plain plan's 9,969 accepted pre-bookings'
places to ghosts, and 133 of them find no place again, so the shaped plan is never used
(``benchmarks/results/forecast.md``). Here the order is the other way round:

1. The plain plan is the start; every pre-booking it accepts (and every one this search
   adds) is *kept*: no round may leave it out.
2. The rejected pre-bookings, then the ghosts, are inserted by regret insertion.
3. Rounds of the LNS's own moves (:mod:`~prebook_sumo.planning.offline.lns_ops`: a destroy
   operator removes a few served requests, real or ghost; they and the rejected ones
   nearest in time are reinserted by regret insertion) move the real pre-bookings between
   vehicles and within their schedules so that more ghosts fit. A round is kept only if no
   kept pre-booking is out, the objective fell, and every vehicle it changed still has a
   feasible schedule without its ghosts (without a ghost's stops a vehicle can reach a
   pick-up early and wait there with a passenger on board past the detour promise; after
   step 2 every schedule without its ghosts is one the plain plan or its insertions had).
   The objective pays the reward ``P`` per served request, so a round that fits one more
   ghost (or one more pre-booking) is kept.
4. The caller strips the ghosts, which leaves every schedule feasible. The real schedules
   are then those of a plan that also served the forecast's customers near them, and the
   answers are at least the plain plan's.

Deterministic for a seed when ``rounds`` stops the search before ``time_limit``.
"""

from __future__ import annotations

import random
import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass

from prebook_sumo.data.forecast import is_ghost
from prebook_sumo.model import RequestId, ServiceParams, TripSpec, VehicleState
from prebook_sumo.network.oracle import NetworkOracle
from prebook_sumo.planning.offline.insertion import VehiclePlan
from prebook_sumo.planning.offline.lns import IMPROVEMENT_EPS
from prebook_sumo.planning.offline.lns_ops import (
    DESTROY,
    Context,
    PlanState,
    regret_insert,
    rejected_to_retry,
    remove,
)
from prebook_sumo.planning.offline.memo import MemoOracle
from prebook_sumo.planning.schedule import Schedule, evaluate


@dataclass(frozen=True)
class SearchSettings:
    """The moves of one search (the LNS's keys in ``operator.lns``, the budget in
    ``operator.forecast``)."""

    rounds: int
    time_limit: float
    seed: int = 0
    min_remove: int = 2
    max_remove: int = 6
    retry_rejected: int = 30
    regret_k: int = 2
    candidate_vehicles: int = 50
    kernel: str = "compiled"


@dataclass(frozen=True)
class SearchStats:
    """What one search did."""

    ghosts_inserted: int = 0  # ghosts in the plan after step 2
    ghosts_served: int = 0  # ghosts in the plan at the end
    real_added: int = 0  # pre-bookings served that the plain plan refuses
    rounds: int = 0
    kept_rounds: int = 0
    seconds: float = 0.0


def fit_ghosts(
    plain: Mapping[str, Schedule],
    trips: Mapping[RequestId, TripSpec],
    ghosts: Mapping[RequestId, TripSpec],
    vehicles: Sequence[VehicleState],
    oracle: NetworkOracle,
    params: ServiceParams,
    settings: SearchSettings,
    clock: Callable[[], float] = time.perf_counter,
) -> tuple[dict[str, Schedule], SearchStats]:
    """Steps 1-3 of the module docstring: the schedules of the plain plan ``plain`` of the
    pre-bookings ``trips`` with as many ``ghosts`` fitted in as the search found, and
    what it did. Every schedule is feasible (each is a :class:`VehiclePlan` built or
    changed by the checked moves); the caller strips the ghosts."""
    t0 = clock()
    memo = MemoOracle(oracle)
    every = {**trips, **ghosts}
    plans = [VehiclePlan.build(v, plain.get(v.id, ()), every, memo, params) for v in vehicles]
    state = PlanState.build(plans)
    ctx = Context.build(every, memo, params, kernel=settings.kernel)
    k, n = settings.regret_k, settings.candidate_vehicles
    plain_served = set(state.where)
    state.begin()
    regret_insert(state, ctx, [r for r in ctx.order if r in trips and r not in state.where], k, n)
    regret_insert(state, ctx, [r for r in ctx.order if r in ghosts], k, n)
    inserted = sum(is_ghost(r) for r in state.where)
    rng = random.Random(settings.seed)
    names = sorted(DESTROY)
    deadline = t0 + settings.time_limit
    done = kept = 0
    while done < settings.rounds and clock() < deadline:
        done += 1
        name = rng.choice(names)
        q = rng.randint(settings.min_remove, settings.max_remove)
        before = state.objective
        state.begin()
        picked = DESTROY[name](rng, state, ctx, q)
        removed = remove(state, ctx, picked)
        asked = [r for r in picked if r not in state.where and r not in removed]
        pool = asked + removed + rejected_to_retry(state, ctx, [*asked, *removed], settings.retry_rejected)
        if not pool:
            continue
        regret_insert(state, ctx, pool, k, n)
        lost = any(r not in state.where and not is_ghost(r) for r in removed)
        if lost or state.objective >= before - IMPROVEMENT_EPS or not _strippable(state, trips, memo, params):
            state.rollback()
            continue
        kept += 1
    schedules = {v.id: p.stops for v, p in zip(vehicles, state.plans, strict=True)}
    served = set(state.where)
    stats = SearchStats(
        ghosts_inserted=inserted,
        ghosts_served=sum(is_ghost(r) for r in served),
        real_added=sum(not is_ghost(r) and r not in plain_served for r in served),
        rounds=done,
        kept_rounds=kept,
        seconds=clock() - t0,
    )
    return schedules, stats


def _strippable(
    state: PlanState, trips: Mapping[RequestId, TripSpec], oracle: NetworkOracle, params: ServiceParams
) -> bool:
    """Whether every vehicle the current round changed is feasible without its ghosts."""
    for i in state.changed_in_round():
        plan = state.plans[i]
        real = tuple(s for s in plan.stops if not is_ghost(s.request_id))
        if len(real) < len(plan.stops) and not evaluate(plan.vehicle, real, trips, oracle, params).feasible:
            return False
    return True
