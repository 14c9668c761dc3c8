"""Large-neighbourhood search (LNS): improves an offline pre-booking plan under a time budget.

The seed study's offline planners fail at high pre-booking shares: Insertion (I) takes
the requests one at a time and never revisits a decision; FBO optimises a window of
batches at a time and cannot move a request across windows. The LNS starts from either
plan (``operator.lns.start``). With ``initial_repair`` it first retries every rejected
pre-booking once, by regret insertion into the start plan: FBO decides a request within
its window, and its final plan can often still take the request (on a Manhattan day with
200 vehicles at 75 % pre-booked, 231 of FBO's 1,286 rejected, in ~20 s; the first ~100
rounds' retries find as many, so within 60 s or more of search the two end level, and
the pass is off by default). Then it repeats a *round*:

1. a destroy operator, drawn by the seeded RNG (see
   :mod:`~prebook_sumo.planning.offline.lns_ops`: random, by time, by space, by vehicle,
   around a rejected pre-booking), uniformly or by adaptive weights
   (``operator_weights``, see :class:`OperatorWeights`),
   removes between ``min_remove`` and ``max_remove`` accepted requests;
2. the removed requests and the ``retry_rejected`` rejected pre-bookings nearest to them in
   time are reinserted by regret-k insertion over each request's nearest vehicles;
3. the round is kept if the plan's objective fell (``acceptance: improve``), or by the
   simulated-annealing rule with the seeded RNG (``acceptance: annealing``); otherwise
   the touched vehicles are rolled back.

The objective is the schedules' own (:func:`~prebook_sumo.planning.schedule.evaluate`):
the reward ``P`` per served request dominates, so a round that serves one more
pre-booking is kept whatever it costs in distance and time. The best plan seen is
returned; it is never worse than the start plan (the start is the first "best") and it
passes the same final audit as I and FBO.

The search stops at ``time_limit``, after ``max_iterations`` rounds, or after
``max_stall`` rounds without a new best plan, whichever comes first.

Determinism: the RNG is seeded by ``operator.lns.seed``; the rounds are the same for a
seed, so the result is reproducible whenever ``max_iterations`` or ``max_stall`` stops
the search before ``time_limit`` does (the time budget is for production runs; tests use
iterations).
"""

from __future__ import annotations

import math
import random
import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field

from prebook_sumo.config import LnsConfig
from prebook_sumo.model import RequestId, ServiceParams, TripSpec, VehicleId, VehicleState
from prebook_sumo.network.oracle import NetworkOracle
from prebook_sumo.planning.interfaces import OfflineResult, PrebookingPlanner
from prebook_sumo.planning.offline.common import audit, check_inputs
from prebook_sumo.planning.offline.insertion import VehiclePlan
from prebook_sumo.planning.offline.lns_ops import (
    DESTROY,
    Context,
    PlanState,
    regret_insert,
    rejected_to_retry,
    remove,
    repair_all,
)
from prebook_sumo.planning.offline.lns_parallel import parallel_search
from prebook_sumo.planning.offline.memo import MemoOracle
from prebook_sumo.planning.schedule import Schedule

IMPROVEMENT_EPS = 1e-6
"""A round must lower the objective by more than this [€] to count as better (float
noise of the incremental sums must not make a plan "better" than itself)."""


@dataclass
class LnsStats:
    """What the last search did (for benchmarks and logs)."""

    start_served: int = 0
    start_objective: float = 0.0
    start_seconds: float = 0.0
    initial_inserted: int = 0  # rejected pre-bookings the initial repair inserted
    search_seconds: float = 0.0
    iterations: int = 0
    accepted_rounds: int = 0
    improvements: int = 0
    tries: dict[str, int] = field(default_factory=dict)  # rounds per destroy operator
    wins: dict[str, int] = field(default_factory=dict)  # new best plans per destroy operator
    weights: dict[str, float] = field(default_factory=dict)  # adaptive weights at the end
    stalled: bool = False  # stopped by max_stall
    epochs: int = 0  # operator.lns.workers > 1: epochs of the groups' searches
    # the search's critical path in budget-clock seconds (after the start plan, the final
    # audit included): what it takes on idle cores; with workers > 1 on a CPU clock each
    # epoch counts this process's part plus its slowest group (epoch_span of epoch_elapsed)
    span: float = 0.0
    epoch_elapsed: float = 0.0
    epoch_span: float = 0.0


WEIGHT_FLOOR = 0.05
"""No adaptive weight falls below this (an operator that failed for a while keeps being
tried: which neighbourhood pays changes as the plan improves)."""

SCORE_BEST, SCORE_KEPT = 3.0, 1.0
"""Adaptive weights: a round's score for a new best plan, and for a kept round that is not
one (with ``improve`` acceptance every kept round lowers the objective)."""


class OperatorWeights:
    """Adaptive destroy-operator weights, the rule of Ropke and Pisinger's ALNS (2006).

    Why: the operators do not pay alike, and which pays changes during a search. On a
    whole Manhattan day most rounds find nothing, and a round costs the same whichever
    operator drew it, so rounds drawn more often from the operators that recently found
    better plans buy more per second. Every ``segment`` rounds each operator tried in the
    segment moves its weight towards its mean score per round there (``reaction`` of the
    way); untried ones keep theirs. Deterministic: the weights depend only on the rounds'
    outcomes, and the draw is the seeded RNG's.
    """

    def __init__(self, names: Sequence[str], segment: int, reaction: float) -> None:
        self.names = list(names)
        self.weights = [1.0] * len(self.names)
        self.segment, self.reaction = segment, reaction
        self._score = [0.0] * len(self.names)
        self._tries = [0] * len(self.names)
        self._rounds = 0

    def draw(self, rng: random.Random) -> int:
        return rng.choices(range(len(self.names)), weights=self.weights)[0]

    def record(self, k: int, score: float) -> None:
        self._score[k] += score
        self._tries[k] += 1
        self._rounds += 1
        if self._rounds % self.segment:
            return
        r = self.reaction
        for m, n in enumerate(self._tries):
            if n:
                mean = self._score[m] / n
                self.weights[m] = max(WEIGHT_FLOOR, (1 - r) * self.weights[m] + r * mean)
        self._score = [0.0] * len(self.names)
        self._tries = [0] * len(self.names)


class LnsPlanner:
    """The LNS behind the :class:`~prebook_sumo.planning.interfaces.PrebookingPlanner`
    interface; ``start`` computes the plan it improves (I or FBO)."""

    def __init__(
        self,
        config: LnsConfig,
        start: PrebookingPlanner,
        budget_clock: Callable[[], float] = time.perf_counter,
    ) -> None:
        """``budget_clock`` measures ``time_limit``: wall time by default (what a user
        waits for); a benchmark on a shared machine passes ``time.process_time`` so that
        the budget buys the rounds an idle core would do in that wall time."""
        self.config = config
        self.start = start
        self.budget_clock = budget_clock
        self.last_stats = LnsStats()

    def __repr__(self) -> str:
        c = self.config
        return (
            f"LnsPlanner(start={self.start!r}, time_limit={c.time_limit:g}, "
            f"max_iterations={c.max_iterations}, "
            f"seed={c.seed}, remove={c.min_remove}..{c.max_remove}, retry={c.retry_rejected}, "
            f"regret_k={c.regret_k}, acceptance={c.acceptance})"
        )

    def __call__(
        self,
        trips: Sequence[TripSpec],
        vehicles: Sequence[VehicleState],
        oracle: NetworkOracle,
        params: ServiceParams,
    ) -> OfflineResult:
        t0 = time.perf_counter()
        by_id = check_inputs(trips, vehicles)
        first = self.start(trips, vehicles, oracle, params)
        stats = LnsStats(len(first.accepted), first.objective, time.perf_counter() - t0)
        self.last_stats = stats
        c0 = self.budget_clock()
        memo = MemoOracle(oracle)  # the search's legs; the final audit uses ``oracle``
        plans = [VehiclePlan.build(v, first.schedules[v.id], by_id, memo, params) for v in vehicles]
        state = PlanState.build(plans)
        ctx = Context.build(
            by_id, memo, params, focus_rejected=self.config.focus == "rejected", kernel=self.config.kernel
        )
        best = [p.stops for p in state.plans]
        if min(self.config.workers, len(vehicles)) > 1:  # a group per process, at least a vehicle each
            final = self._search_in_groups(state, ctx, stats, vehicles, by_id, memo, params)
        else:
            self.search_rounds(state, ctx, stats, best, state.objective)
            final = {v.id: stops for v, stops in zip(vehicles, best, strict=True)}
        stats.search_seconds = time.perf_counter() - t0 - stats.start_seconds
        result = audit(final, by_id, vehicles, oracle, params, time.perf_counter() - t0)
        stats.span = self.budget_clock() - c0 - stats.epoch_elapsed + stats.epoch_span
        return result

    def _search_in_groups(
        self,
        state: PlanState,
        ctx: Context,
        stats: LnsStats,
        vehicles: Sequence[VehicleState],
        trips: Mapping[RequestId, TripSpec],
        memo: NetworkOracle,
        params: ServiceParams,
    ) -> dict[VehicleId, Schedule]:
        """``operator.lns.workers`` > 1: the initial repair (if on) here, then the epochs of
        :func:`~prebook_sumo.planning.offline.lns_parallel.parallel_search`."""
        c = self.config
        if c.initial_repair and c.max_iterations and c.time_limit:
            state.begin()
            stats.initial_inserted = repair_all(state, ctx, c.regret_k, c.candidate_vehicles)
        start = {v.id: p.stops for v, p in zip(vehicles, state.plans, strict=True)}
        return parallel_search(c, vehicles, start, trips, memo, params, stats, self.budget_clock)

    def search_rounds(
        self,
        state: PlanState,
        ctx: Context,
        stats: LnsStats,
        best: list[Schedule],
        best_objective: float,
    ) -> float:
        """Run the rounds (the budget counts from now); ``best`` is updated in place with
        the best schedules seen; their objective."""
        c = self.config
        rng = random.Random(c.seed)
        names = sorted(DESTROY)
        weights = (
            OperatorWeights(names, c.weight_segment, c.weight_reaction)
            if c.operator_weights == "adaptive"
            else None
        )
        temperature = c.temperature
        clock = self.budget_clock
        deadline = clock() + c.time_limit
        last_best = 0
        if c.initial_repair and c.max_iterations and c.time_limit:
            state.begin()
            stats.initial_inserted = repair_all(state, ctx, c.regret_k, c.candidate_vehicles)
            if state.objective < best_objective - IMPROVEMENT_EPS:
                best_objective = state.objective
                best[:] = [p.stops for p in state.plans]
            else:  # nothing inserted (an insertion always lowers the objective by ~P)
                state.rollback()
        while stats.iterations < c.max_iterations and clock() < deadline:
            if weights:
                stats.weights = dict(zip(names, weights.weights, strict=True))
            if c.max_stall and stats.iterations - last_best >= c.max_stall:
                stats.stalled = True
                break
            stats.iterations += 1
            k = weights.draw(rng) if weights else names.index(rng.choice(names))
            name = names[k]
            q = rng.randint(c.min_remove, c.max_remove)
            stats.tries[name] = stats.tries.get(name, 0) + 1
            before = state.objective
            state.begin()
            picked = DESTROY[name](rng, state, ctx, q)
            removed = remove(state, ctx, picked)
            asked = [r for r in picked if r not in state.where and r not in removed]  # rejected seeds
            pool = asked + removed + rejected_to_retry(state, ctx, [*asked, *removed], c.retry_rejected)
            if not pool:
                if weights:
                    weights.record(k, 0.0)
                continue
            regret_insert(state, ctx, pool, c.regret_k, c.candidate_vehicles)
            increase = state.objective - before
            if c.acceptance == "annealing":
                keep = increase < -IMPROVEMENT_EPS or rng.random() < math.exp(
                    -max(increase, 0.0) / temperature
                )
                temperature *= c.cooling
            else:
                keep = increase < -IMPROVEMENT_EPS
            if not keep:
                state.rollback()
                if weights:
                    weights.record(k, 0.0)
                continue
            stats.accepted_rounds += 1
            new_best = state.objective < best_objective - IMPROVEMENT_EPS
            if weights:
                weights.record(k, SCORE_BEST if new_best else SCORE_KEPT)
            if new_best:
                best_objective = state.objective
                best[:] = [p.stops for p in state.plans]
                last_best = stats.iterations
                stats.improvements += 1
                stats.wins[name] = stats.wins.get(name, 0) + 1
        return best_objective
