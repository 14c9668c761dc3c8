"""The large-neighbourhood search on several cores: the fleet split into groups, one search
per group in its own process, the groups' plans merged, then split again.

Why: a round touches a few vehicles of one part of the day, and the search is limited by
how many rounds it can afford (on a whole Manhattan day at 75 % pre-booked it was still
finding a new best plan every few rounds when its 10 minutes ran out), while it used one
core of the machine's. Python threads would share one core (the GIL), so the groups run in
worker processes (forked: they share the network's row store with the planner, copy on
write, and nothing big is pickled).

``operator.lns.workers`` = w > 1 searches in *epochs* (:func:`parallel_search`):

1. the vehicles are split at random (seeded) into w groups of equal size (±1), and every
   rejected pre-booking goes to the group of its nearest vehicle (by expected position at
   its earliest pick-up: on a Manhattan day at 75 %, a random share reached +4.88 % over FBO
   where the same budget on one core reached +4.50 %);
2. each group runs the one-core search (:meth:`~prebook_sumo.planning.offline.lns.
   LnsPlanner.search_rounds`: the same rounds, operators and acceptance) on its vehicles,
   the requests they serve and its rejected pre-bookings, for ``epoch`` seconds of the
   budget clock or ``epoch_rounds`` rounds, whichever ends first;
3. each group's best plan replaces its vehicles' schedules.

The groups share no vehicle and no request, so the merged plan serves every request at most
once and only through schedules its group evaluated feasible, and its objective is the sum
of the groups' objectives, each never worse than its start: the merged plan is never worse
than the plan the epoch started from (and the final audit checks it whole). A new split
lets a request move to any vehicle over the epochs. Each epoch's groups and searches are
seeded from ``operator.lns.seed`` and the epoch's number, so runs whose epochs end on
rounds (``epoch_rounds``, ``max_iterations``) are reproducible, as the one-core search.
"""

from __future__ import annotations

import multiprocessing
import random
import time
from collections.abc import Callable, Mapping, Sequence
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass, replace
from typing import TYPE_CHECKING

from prebook_sumo.config import LnsConfig
from prebook_sumo.model import RequestId, ServiceParams, StopKind, TripSpec, VehicleId, VehicleState
from prebook_sumo.network.oracle import NetworkOracle
from prebook_sumo.planning.interfaces import OfflineResult
from prebook_sumo.planning.offline.insertion import VehiclePlan
from prebook_sumo.planning.offline.lns_ops import Context, PlanState
from prebook_sumo.planning.schedule import Schedule

if TYPE_CHECKING:
    from prebook_sumo.planning.offline.lns import LnsStats


@dataclass(frozen=True)
class Shared:
    """What every group's search reads and never changes, inherited by the forked workers."""

    config: LnsConfig
    trips: Mapping[RequestId, TripSpec]
    oracle: NetworkOracle  # the planner's memo over the network
    params: ServiceParams
    budget_clock: Callable[[], float]


@dataclass(frozen=True)
class GroupTask:
    """One group's search in one epoch."""

    seed: int
    vehicles: tuple[VehicleState, ...]
    schedules: tuple[Schedule, ...]
    rejected: tuple[RequestId, ...]
    time_limit: float
    max_iterations: int


@dataclass(frozen=True)
class GroupResult:
    """A group's best schedules (in its task's vehicle order) and what its search did."""

    schedules: tuple[Schedule, ...]
    objective: float
    iterations: int
    accepted_rounds: int
    improvements: int
    stalled: bool
    tries: Mapping[str, int]
    wins: Mapping[str, int]
    seconds: float  # budget-clock seconds of the whole task, setup included


# The shared inputs of the worker processes of one parallel search: set in the parent just
# before the pool forks them (so they inherit it, nothing is pickled), cleared after.
# A process-wide slot is what a forked pool's workers can read; it is never used otherwise.
_SHARED: Shared | None = None


def run_group(task: GroupTask) -> GroupResult:
    """A group's search (in a worker process; also callable in-process, e.g. in tests)."""
    from prebook_sumo.planning.offline.lns import LnsPlanner, LnsStats

    shared = _SHARED
    if shared is None:
        raise RuntimeError("run_group outside a parallel search: its shared inputs are not set")
    c = shared.config
    t0 = shared.budget_clock()
    mine: set[RequestId] = set(task.rejected)
    for stops in task.schedules:
        mine.update(s.request_id for s in stops if s.kind is StopKind.PICKUP)
    trips = {r: shared.trips[r] for r in sorted(mine)}
    plans = [
        VehiclePlan.build(v, stops, trips, shared.oracle, shared.params)
        for v, stops in zip(task.vehicles, task.schedules, strict=True)
    ]
    state = PlanState.build(plans)
    ctx = Context.build(trips, shared.oracle, shared.params, c.focus == "rejected", c.kernel)
    config = replace(
        c,
        seed=task.seed,
        time_limit=task.time_limit,
        max_iterations=task.max_iterations,
        initial_repair=False,
        workers=1,
    )
    searcher = LnsPlanner(config, start=_no_start, budget_clock=shared.budget_clock)
    stats = LnsStats()
    best = [p.stops for p in state.plans]
    objective = searcher.search_rounds(state, ctx, stats, best, state.objective)
    return GroupResult(
        tuple(best),
        objective,
        stats.iterations,
        stats.accepted_rounds,
        stats.improvements,
        stats.stalled,
        dict(stats.tries),
        dict(stats.wins),
        shared.budget_clock() - t0,
    )


def _no_start(
    trips: Sequence[TripSpec], vehicles: Sequence[VehicleState], oracle: NetworkOracle, params: ServiceParams
) -> OfflineResult:
    raise RuntimeError("a group's search starts from the epoch's plan, not from a start planner")


def split(
    rng: random.Random,
    vehicles: Sequence[VehicleId],
    rejected: Mapping[RequestId, VehicleId],
    workers: int,
) -> tuple[list[list[VehicleId]], list[list[RequestId]]]:
    """The vehicles dealt at random into ``workers`` groups of equal size (±1, in the
    vehicles' order within a group), and each rejected request (in the mapping's order) to
    the group of the vehicle it maps to, its nearest (see :func:`nearest_vehicle`): there it
    can be inserted where it is cheapest."""
    shuffled = list(vehicles)
    rng.shuffle(shuffled)
    rank = {v: k for k, v in enumerate(vehicles)}
    groups = [sorted(shuffled[g::workers], key=rank.__getitem__) for g in range(workers)]
    group_of = {v: g for g, members in enumerate(groups) for v in members}
    share: list[list[RequestId]] = [[] for _ in range(workers)]
    for r, v in rejected.items():
        share[group_of[v]].append(r)
    return groups, share


def nearest_vehicle(
    plans: Sequence[VehiclePlan],
    rejected: Sequence[RequestId],
    trips: Mapping[RequestId, TripSpec],
    oracle: NetworkOracle,
) -> dict[RequestId, VehicleId]:
    """Each rejected request's nearest vehicle by expected position at its earliest pick-up
    (the rule the repair's candidates follow), ties by the plans' order."""
    out: dict[RequestId, VehicleId] = {}
    for r in rejected:
        trip = trips[r]
        origin, t_e = trip.request.origin, trip.earliest_pickup
        times = [oracle.travel_time(p.expected_position(t_e), origin, t_e) for p in plans]
        out[r] = plans[min(range(len(plans)), key=times.__getitem__)].vehicle.id
    return out


def parallel_search(
    config: LnsConfig,
    vehicles: Sequence[VehicleState],
    start: Mapping[VehicleId, Schedule],
    trips: Mapping[RequestId, TripSpec],
    oracle: NetworkOracle,
    params: ServiceParams,
    stats: LnsStats,
    budget_clock: Callable[[], float] = time.perf_counter,
) -> dict[VehicleId, Schedule]:
    """The best schedules the epochs reach from ``start`` (see the module docstring);
    ``stats`` gets the rounds of all groups."""
    global _SHARED
    w = min(config.workers, len(vehicles))  # no empty group
    rng = random.Random(config.seed)
    plan = {v.id: tuple(start.get(v.id, ())) for v in vehicles}
    by_id = {v.id: v for v in vehicles}
    order = [v.id for v in vehicles]
    budget, rounds_left = config.time_limit, config.max_iterations
    _SHARED = Shared(config, trips, oracle, params, budget_clock)
    try:
        context = multiprocessing.get_context("fork")
        with ProcessPoolExecutor(max_workers=w, mp_context=context) as pool:
            epoch, overhead = 0, 0.0  # overhead: the last epoch's span beyond its limit
            while rounds_left > 0 and budget - overhead > 0:
                a = budget_clock()
                served = {s.request_id for stops in plan.values() for s in stops}
                rejected = [r for r in sorted(trips) if r not in served]
                plans = [VehiclePlan.build(v, plan[v.id], trips, oracle, params) for v in vehicles]
                groups, share = split(rng, order, nearest_vehicle(plans, rejected, trips, oracle), w)
                limit = min(config.epoch, budget - overhead)
                per_group = min(config.epoch_rounds, -(-rounds_left // w))
                tasks = [
                    GroupTask(
                        (config.seed * 1_000_003 + epoch * w + g + 1) % (2**31 - 1),
                        tuple(by_id[v] for v in group),
                        tuple(plan[v] for v in group),
                        tuple(share[g]),
                        limit,
                        per_group,
                    )
                    for g, group in enumerate(groups)
                ]
                b = budget_clock()
                results = list(pool.map(run_group, tasks))
                c = budget_clock()
                for group, res in zip(groups, results, strict=True):
                    plan.update(zip(group, res.schedules, strict=True))
                    _add(stats, res)
                d = budget_clock()
                # the epoch's critical path: its wall time, or on a CPU clock (which does not
                # see the workers) this process's part plus the slowest group's task
                span = max(d - a, (b - a) + (d - c) + max(res.seconds for res in results))
                stats.epoch_elapsed += d - a
                stats.epoch_span += span
                budget -= span
                overhead = max(0.0, span - limit)
                rounds_left -= sum(res.iterations for res in results)
                epoch += 1
                if all(res.stalled for res in results):
                    break
    finally:
        _SHARED = None
    stats.epochs = epoch
    return plan


def _add(stats: LnsStats, res: GroupResult) -> None:
    stats.iterations += res.iterations
    stats.accepted_rounds += res.accepted_rounds
    stats.improvements += res.improvements
    for name, n in res.tries.items():
        stats.tries[name] = stats.tries.get(name, 0) + n
    for name, n in res.wins.items():
        stats.wins[name] = stats.wins.get(name, 0) + n
