"""Online batch assignment after Alonso-Mora et al. (2017): V2RB enumeration + ILP.

Each batch (every Δt) considers four kinds of requests:

* *new* requests (``problem.new``), not yet answered: served at most once, or rejected;
* *accepted* requests not yet picked up (a pick-up in some plan, not pinned): served
  exactly once, by any vehicle - they may move;
* requests *on board* and *pinned* requests: fixed to their vehicle, part of every
  schedule of it (its *fixed stops*).

New and accepted-unpinned requests are *assignable*. For every vehicle ``v``
:func:`~prebook_sumo.planning.bundles.grow_bundles` enumerates the feasible vehicle-request
bundles (V2RB): sets ``R`` of assignable requests that ``v`` can serve together with its
fixed stops, each with its minimum-objective stop order. Pruning, grade by grade:

(a) a request is a candidate of ``v`` only if ``v`` can reach its origin before its latest
    pick-up;
(b) ``{l, m}`` only if the vehicle-independent pair is shareable
    (:func:`~prebook_sumo.planning.bundles.shareable_pairs` from the batch time; applied to pairs
    whose ``t_e`` are both at or before the batch time, where it is exact);
(c) grade N only if its grade N-1 sub-bundles are V2RBs (downward closure).

The ILP (:mod:`prebook_sumo.planning.online.ilp`) picks one bundle per vehicle: accepted requests
exactly once, new ones at most once, minimising the sum of schedule objectives (which
include ``-P`` per served request). Each vehicle's *current plan* is always a column, so
the ILP is feasible even if the enumeration is capped; together they are the hint (warm
start, and the fallback if the solver finds nothing in time). New requests the ILP leaves
out are rejected. Travel times and distances are memoised for the batch
(:class:`~prebook_sumo.planning.bundles.MemoOracle`).

Limits (``AlonsoMoraConfig``) and their effect on optimality:

* ``max_grade``: bundles serve at most this many assignable requests per vehicle (on top
  of the fixed stops). Exact if no vehicle can serve more in one schedule.
* ``max_bundles_per_vehicle``: growth stops at this many bundles of a vehicle (the family
  stays downward closed). Exact if never reached; otherwise larger bundles are lost.
* ``candidate_vehicles`` (K): a request is offered only to the K vehicles that reach its
  origin soonest (plus, for an accepted request, its current vehicle). 0 = all vehicles
  that can reach it, exact.
* Stop orders are exact (DFS) up to
  :data:`~prebook_sumo.planning.bundles.EXACT_MAX_STOPS` stops per schedule, then the best
  insertion into the sub-bundles' orders (a heuristic).

With the defaults the assignment is the exact optimum whenever no pick-up can wait (all
assignable and pinned ``t_e`` at or before the batch time) and travel times obey the
triangle inequality and do not change with the time of day (see
:mod:`prebook_sumo.planning.bundles` for why); ``tests/test_alonso_mora.py`` checks it against
brute force.
"""

from __future__ import annotations

import logging
import time
from collections.abc import Callable, Mapping
from dataclasses import dataclass

import numpy as np

from prebook_sumo.config import AlonsoMoraConfig
from prebook_sumo.model import Position, RequestId, ServiceParams, StopKind, TripSpec, VehicleId, VehicleState
from prebook_sumo.network.oracle import NetworkOracle
from prebook_sumo.planning.bundles import EXACT_MAX_STOPS, MemoOracle, grow_bundles, shareable_pairs
from prebook_sumo.planning.interfaces import BatchStats, OnlineDecision, OnlineProblem
from prebook_sumo.planning.kernel import BatchLegs
from prebook_sumo.planning.online.ilp import solve
from prebook_sumo.planning.online.ilp_backends import BACKENDS
from prebook_sumo.planning.online.ilp_model import AssignmentModel, Backend, Column, SolverOptions
from prebook_sumo.planning.schedule import TIME_EPS, Schedule, evaluate, stops_for

log = logging.getLogger(__name__)

COST_SCALE = 10_000
"""ILP cost units per € of schedule objective (1 unit = 0.0001 €, i.e. 0.4 m or 0.02 s)."""


@dataclass(frozen=True)
class _Batch:
    """The problem sorted out: per vehicle its fixed stops and current assignable requests."""

    fixed: Mapping[VehicleId, Schedule]
    current: Mapping[VehicleId, frozenset[RequestId]]
    accepted: frozenset[RequestId]
    new: frozenset[RequestId]


def _sort_out(problem: OnlineProblem) -> _Batch:
    trips = problem.trips
    new = frozenset(problem.new)
    owner: dict[RequestId, VehicleId] = {}
    fixed: dict[VehicleId, Schedule] = {}
    current: dict[VehicleId, frozenset[RequestId]] = {}
    for v in problem.vehicles:
        plan = problem.plans.get(v.id, ())
        onboard = {ob.request_id for ob in v.onboard}
        pinned = problem.pinned.get(v.id, frozenset())
        named = {s.request_id for s in plan} | onboard | pinned
        # (not `named - trips.keys()`: that copies all of trips, i.e. the whole day, per vehicle)
        missing = {r for r in named if r not in trips}
        if missing:
            raise ValueError(f"vehicle {v.id}: requests {sorted(missing)} have no TripSpec in problem.trips")
        picked = {s.request_id for s in plan if s.kind is StopKind.PICKUP}
        for r in picked | pinned:
            if r in owner:
                raise ValueError(f"request {r} is planned on both {owner[r]} and {v.id}")
            owner[r] = v.id
        if new & (picked | onboard | pinned):
            raise ValueError(f"vehicle {v.id}: new requests {sorted(new & named)} are already planned")
        stops = [stops_for(trips[r])[1] for r in sorted(onboard)]
        stops += [s for r in sorted(pinned - onboard) for s in stops_for(trips[r])]
        fixed[v.id] = tuple(stops)
        current[v.id] = frozenset(picked - pinned - onboard)
    accepted = frozenset(r for cur in current.values() for r in cur)
    return _Batch(fixed, current, accepted, new)


def _candidates(
    problem: OnlineProblem,
    batch: _Batch,
    oracle: NetworkOracle,
    k_nearest: int,
    legs: BatchLegs | None = None,
) -> dict[VehicleId, list[TripSpec]]:
    """Rule (a) and the K-nearest limit: which assignable requests each vehicle may get
    (with ``legs``: every vehicle's arrival at once, the same numbers)."""
    out: dict[VehicleId, list[TripSpec]] = {v.id: [] for v in problem.vehicles}
    owner = {r: v for v, cur in batch.current.items() for r in cur}
    arrivals = _arrival_rows(problem, legs)
    for r in sorted(batch.accepted | batch.new):
        trip = problem.trips[r]
        reach: list[tuple[float, VehicleId]] = []
        if arrivals is not None:
            arr_all = arrivals(trip.request.origin)
            ok = np.maximum(arr_all, trip.earliest_pickup) <= trip.latest_pickup + TIME_EPS
            reach = [(float(arr_all[k]), problem.vehicles[k].id) for k in np.flatnonzero(ok)]
        else:
            for v in problem.vehicles:
                arr = v.time + oracle.travel_time(v.position, trip.request.origin, v.time)
                if max(arr, trip.earliest_pickup) <= trip.latest_pickup + TIME_EPS:
                    reach.append((arr, v.id))
        reach.sort()
        chosen = [vid for _, vid in (reach[:k_nearest] if k_nearest > 0 else reach)]
        if r in owner and owner[r] not in chosen and any(vid == owner[r] for _, vid in reach):
            chosen.append(owner[r])
        for vid in chosen:
            out[vid].append(trip)
    return out


def _arrival_rows(problem: OnlineProblem, legs: BatchLegs | None) -> Callable[[Position], np.ndarray] | None:
    """``arrivals(p)[k]``: when vehicle ``k`` reaches ``p`` driving from its state, as
    ``v.time + oracle.travel_time(v.position, p, v.time)`` computes it, from the leg
    matrices (``None`` without them, or if a vehicle position has no index)."""
    if legs is None or not all(v.position in legs.index for v in problem.vehicles):
        return None
    vpos = np.array([legs.index[v.position] for v in problem.vehicles], dtype=np.int64)
    vtime = np.array([v.time for v in problem.vehicles], dtype=np.float64)
    factor = legs.factors[(vtime // 3600).astype(np.int64) % 24]

    def arrivals(p: Position) -> np.ndarray:
        j = legs.index[p]
        tt = np.where(vpos == j, 0.0, legs.free_time[vpos, j] * factor + legs.overhead)
        return vtime + tt

    return arrivals


class AlonsoMoraAssigner:
    """The online assigner (an :class:`~prebook_sumo.planning.interfaces.OnlineAssigner`).

    ``backend`` overrides the ILP solver chosen by ``config.solver`` (e.g. to compare
    solvers); ``exact_max_stops`` is passed to :func:`~prebook_sumo.planning.bundles.grow_bundles`.
    """

    def __init__(
        self,
        config: AlonsoMoraConfig | None = None,
        *,
        backend: Backend | None = None,
        exact_max_stops: int = EXACT_MAX_STOPS,
    ) -> None:
        self.config = config or AlonsoMoraConfig()
        self.backend = backend or BACKENDS[self.config.solver]
        self.exact_max_stops = exact_max_stops
        self.options = SolverOptions(self.config.time_limit, self.config.num_workers)
        self.last_model: AssignmentModel | None = None  # of the latest batch, for benchmarks

    def __call__(
        self, problem: OnlineProblem, oracle: NetworkOracle, params: ServiceParams
    ) -> OnlineDecision:
        t0 = time.perf_counter()
        model, schedules = self.build(problem, oracle, params)
        t1 = time.perf_counter()
        sol = solve(model, self.backend, self.options)
        t2 = time.perf_counter()
        plans = {v: schedules[k] for v, k in zip(model.vehicles, sol.chosen, strict=True)}
        served = frozenset(r for k in sol.chosen for r in model.columns[k].covers)
        accepted = served & model.may
        stats = BatchStats(len(model.columns), t1 - t0, t2 - t1, sol.optimal, sol.status)
        return OnlineDecision(plans, accepted, model.may - accepted, stats)

    def build(
        self, problem: OnlineProblem, oracle: NetworkOracle, params: ServiceParams
    ) -> tuple[AssignmentModel, tuple[Schedule, ...]]:
        """The ILP of a batch and each column's schedule (public for benchmarks)."""
        cfg = self.config
        batch = _sort_out(problem)  # first: it also checks the problem
        legs = _batch_legs(problem, oracle) if cfg.kernel == "compiled" else None
        oracle = MemoOracle(oracle)
        cand = _candidates(problem, batch, oracle, cfg.candidate_vehicles, legs)
        now = problem.time
        settled = [
            problem.trips[r]
            for r in sorted(batch.accepted | batch.new)
            if problem.trips[r].earliest_pickup <= now
        ]
        pairs = shareable_pairs(settled, oracle, params, start_time=now, legs=legs)
        unshareable = _unshareable(settled, pairs)

        columns: list[Column] = []
        schedules: list[Schedule] = []
        hint: list[int] = []
        for v in problem.vehicles:
            pool = grow_bundles(
                v,
                batch.fixed[v.id],
                cand[v.id],
                problem.trips,
                oracle,
                params,
                max_grade=cfg.max_grade,
                max_bundles=cfg.max_bundles_per_vehicle,
                unshareable=unshareable,
                exact_max_stops=self.exact_max_stops,
                legs=legs,
            )
            current = batch.current[v.id]
            cur_plan = tuple(problem.plans.get(v.id, ()))
            plan_cost = _current_cost(v, cur_plan, problem.trips, oracle, params)
            # None: the enumeration found the current bundle at least as cheaply
            cur_cost: int | None = plan_cost
            if current in pool and round(pool[current][1].objective * COST_SCALE) <= plan_cost:
                cur_cost = None
            for bundle, (sched, ev) in pool.items():
                if bundle == current and cur_cost is None:
                    hint.append(len(columns))
                columns.append(Column(v.id, bundle, round(ev.objective * COST_SCALE)))
                schedules.append(sched)
            if cur_cost is not None:
                hint.append(len(columns))
                columns.append(Column(v.id, current, cur_cost))
                schedules.append(cur_plan)
        model = AssignmentModel(
            tuple(v.id for v in problem.vehicles),
            tuple(columns),
            batch.accepted,
            batch.new,
            tuple(hint),
            reward=round(params.penalty * COST_SCALE),
        )
        self.last_model = model
        return model, tuple(schedules)


def _unshareable(
    settled: list[TripSpec], pairs: set[frozenset[RequestId]]
) -> dict[RequestId, frozenset[RequestId]]:
    """Per settled request the other settled ones it forms no shareable pair with (rule
    (b)); requests not settled are unrestricted. A set per request, so a bundle's test is
    one ``isdisjoint`` instead of a pair look-up per member."""
    partners: dict[RequestId, set[RequestId]] = {t.id: set() for t in settled}
    for pair in pairs:
        a, b = pair
        partners[a].add(b)
        partners[b].add(a)
    ids = frozenset(partners)
    return {r: ids - mates - {r} for r, mates in partners.items()}


def _batch_legs(problem: OnlineProblem, oracle: NetworkOracle) -> BatchLegs | None:
    """Leg matrices between every position the batch's searches can ask about: vehicles,
    their end constraints, and the stops of every request named (``None`` if the oracle
    offers no matrices: the Python search is used then)."""
    named = {s.request_id for plan in problem.plans.values() for s in plan}
    named.update(problem.new)
    for v in problem.vehicles:
        named.update(ob.request_id for ob in v.onboard)
    for reqs in problem.pinned.values():
        named.update(reqs)
    positions = [v.position for v in problem.vehicles]
    positions += [v.end_constraint.position for v in problem.vehicles if v.end_constraint is not None]
    for r in sorted(named):
        req = problem.trips[r].request
        positions += (req.origin, req.destination)
    return BatchLegs.build(oracle, positions)


def _current_cost(
    vehicle: VehicleState,
    plan: Schedule,
    trips: Mapping[RequestId, TripSpec],
    oracle: NetworkOracle,
    params: ServiceParams,
) -> int:
    """ILP cost of keeping the current plan. An infeasible plan (the vehicle fell behind)
    is kept as a last resort at ``+P`` per planned drop-off, so any feasible plan of its
    requests beats it."""
    ev = evaluate(vehicle, plan, trips, oracle, params)
    if ev.feasible:
        return round(ev.objective * COST_SCALE)
    log.warning("vehicle %s: current plan is infeasible (%s); kept only as a fallback", vehicle.id, ev.reason)
    n_drop = sum(1 for s in plan if s.kind is StopKind.DROPOFF)
    return round(params.penalty * (n_drop + 1) * COST_SCALE)
