"""The moves of the large-neighbourhood search (LNS): destroy operators and regret repair.

A round removes a few *related* accepted requests from the plan and reinserts them, with
some rejected pre-bookings, by regret insertion. Related means the requests compete for
the same vehicles, so reinserting them together can find an assignment that one-at-a-time
insertion (I) or FBO's window by window view missed:

* **random**: any accepted requests (diversification);
* **time**: the requests whose earliest pick-up is closest to a seed request's;
* **space**: among the requests within :data:`SPACE_WINDOW` of a seed request's earliest
  pick-up, those whose origin and destination are closest to the seed's;
* **vehicle**: a run of consecutive pick-ups of one vehicle and one of another vehicle
  that serves a request at about the same time (exchanges work between two vehicles);
* **rejected**: a rejected pre-booking and the accepted requests nearest to it in space
  and time (frees the vehicles that could take it; the repair retries it).

Every move goes through :class:`~prebook_sumo.planning.offline.insertion.VehiclePlan`,
i.e. through :func:`~prebook_sumo.planning.schedule.evaluate`: the local check
(:func:`~prebook_sumo.planning.offline.local_insert.candidates`) only picks an insertion
(:class:`Option`), the one applied is evaluated (from its first changed stop on, the same
bits as the whole schedule's), and a schedule is only ever replaced by one that
``evaluate`` found feasible, so no round can make the plan infeasible. A round's
cost depends on the part of the schedules it changes: the local check stops where the
times agree with the plan again, and a request's nearest vehicles are re-timed only for the
vehicles changed since it was last asked (:meth:`PlanState.nearest`).

On a SUMO net (``operator.lns.kernel: compiled``) both run compiled
(:mod:`~prebook_sumo.planning.offline.local_kernel`): the same insertions and the same
nearest vehicles, bit for bit, at a fraction of the cost.
"""

from __future__ import annotations

import bisect
import heapq
import random
from array import array
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass, field

import numpy as np

from prebook_sumo.model import RequestId, ServiceParams, StopKind, TripSpec
from prebook_sumo.network.oracle import NetworkOracle
from prebook_sumo.planning.offline.insertion import VehiclePlan
from prebook_sumo.planning.offline.local_insert import candidates
from prebook_sumo.planning.offline.local_kernel import (
    FleetPositions,
    NetLegs,
    PlanArrays,
    compiled_choice,
)

SPACE_WINDOW = 1800.0
"""Space-related removal looks at requests at most this far apart in earliest pick-up [s]:
requests hours apart never compete for a vehicle, however close their origins are."""


@dataclass(frozen=True)
class Context:
    """What every move reads and never changes: the trips, in earliest pick-up order."""

    trips: Mapping[RequestId, TripSpec]
    order: tuple[RequestId, ...]  # by (earliest pick-up, id)
    times: tuple[float, ...]  # earliest pick-up of order[i]
    rank: Mapping[RequestId, int]
    oracle: NetworkOracle
    params: ServiceParams
    focus_rejected: bool = False  # seeds of time/space/vehicle removal near a rejected request
    legs: NetLegs | None = None  # the compiled local check's network, None: the Python check

    @classmethod
    def build(
        cls,
        trips: Mapping[RequestId, TripSpec],
        oracle: NetworkOracle,
        params: ServiceParams,
        focus_rejected: bool = False,
        kernel: str = "python",
    ) -> Context:
        """The context of one search; ``kernel="compiled"`` checks insertions with the
        compiled walk where ``oracle`` allows (:meth:`NetLegs.of`)."""
        order = tuple(sorted(trips, key=lambda r: (trips[r].earliest_pickup, r)))
        return cls(
            trips,
            order,
            tuple(trips[r].earliest_pickup for r in order),
            {r: i for i, r in enumerate(order)},
            oracle,
            params,
            focus_rejected,
            NetLegs.of(oracle) if kernel == "compiled" else None,
        )


@dataclass(frozen=True, slots=True)
class Option:
    """The cheapest insertion of a request into one vehicle's current plan, as the local
    check finds it: the pick-up before stop ``i``, the drop-off before stop ``j``, and
    ``delta``, the objective change from the check's running sums (``evaluate``'s up to
    rounding, tested). Why not an evaluated :class:`~prebook_sumo.planning.schedule.
    Insertion`: a round asks for ~1,000 options and applies a few, and evaluating each
    option's whole schedule was a quarter of a round; the option applied is evaluated
    (:meth:`VehiclePlan.insert_at`), so no plan is ever taken unchecked."""

    delta: float
    i: int
    j: int


def local_choice(plan: VehiclePlan, trip: TripSpec, ctx: Context) -> Option | None:
    """The local check's cheapest insertion of ``trip`` into ``plan``, ties by ``(i, j)``
    (:func:`~prebook_sumo.planning.offline.local_insert.candidates`, or its compiled twin,
    the same bits)."""
    if ctx.legs is None:
        found = min(candidates(plan, trip, ctx.trips, ctx.oracle, ctx.params), default=None)
    else:
        found = compiled_choice(plan, trip, ctx.trips, ctx.oracle, ctx.params, ctx.legs)
    return None if found is None else Option(*found)


@dataclass
class PlanState:
    """The current plan: one :class:`VehiclePlan` per vehicle, who serves whom, and an undo
    log so that a rejected round costs only the vehicles it touched."""

    plans: list[VehiclePlan]
    where: dict[RequestId, int]  # accepted request -> index of its vehicle
    objective: float
    _undo: dict[int, VehiclePlan] = field(default_factory=dict)
    _undo_where: dict[RequestId, int | None] = field(default_factory=dict)
    _undo_objective: float = 0.0
    # vehicle -> its last two plans, each with the best insertion of every request tried
    # into it: a rejected pre-booking retried in many rounds is re-checked only against
    # changed vehicles, and a rolled-back vehicle gets its old memo back
    _insertions: dict[int, list[tuple[VehiclePlan, dict[RequestId, Option | None]]]] = field(
        default_factory=dict
    )
    # every vehicle whose plan was replaced (set_plan, rollback), in order; and per request
    # the travel time from each vehicle's expected position to its origin, with the length
    # of that log when they were right: a request's nearest vehicles are then re-timed
    # only for the vehicles changed since (each round changes a few of hundreds)
    _changed: list[int] = field(default_factory=list)
    _near: dict[RequestId, tuple[int, array[float]]] = field(default_factory=dict)
    # with the compiled check: every vehicle's states, synchronised up to _changed[:_fleet_seen]
    _fleet: FleetPositions | None = None
    _fleet_seen: int = 0
    # the ranks (Context.rank) of the requests not in ``where``, sorted, right as of the
    # requests in _moved (changed in ``where`` since): built on first use (see rejected)
    _rejected: list[int] | None = None
    _rejected_of: tuple[RequestId, ...] | None = None  # the Context.order of those ranks
    _rejected_set: set[RequestId] = field(default_factory=set)
    _moved: set[RequestId] = field(default_factory=set)

    @classmethod
    def build(cls, plans: list[VehiclePlan]) -> PlanState:
        where = {s.request_id: i for i, p in enumerate(plans) for s in p.stops if s.kind is StopKind.PICKUP}
        return cls(plans, where, sum(p.objective for p in plans))

    def begin(self) -> None:
        self._undo, self._undo_where, self._undo_objective = {}, {}, self.objective

    def changed_in_round(self) -> list[int]:
        """The vehicles whose plan was replaced since :meth:`begin`, ascending."""
        return sorted(self._undo)

    def set_plan(self, i: int, plan: VehiclePlan) -> None:
        self._undo.setdefault(i, self.plans[i])
        old = {s.request_id for s in self.plans[i].stops if s.kind is StopKind.PICKUP}
        new = {s.request_id for s in plan.stops if s.kind is StopKind.PICKUP}
        # sorted: a set of strings iterates in a per-process order (hash randomisation),
        # and the order of ``where`` feeds the seeded choices of the destroy operators
        for r in sorted(old - new):
            self._undo_where.setdefault(r, self.where.pop(r))
        for r in sorted(new - old):
            self._undo_where.setdefault(r, self.where.get(r))
            self.where[r] = i
        if self._rejected is not None:
            self._moved |= old ^ new
        self.objective += plan.objective - self.plans[i].objective
        self.plans[i] = plan
        self._changed.append(i)

    def _memo(self, i: int) -> dict[RequestId, Option | None]:
        """The insertions tried into vehicle ``i``'s current plan."""
        plan = self.plans[i]
        recent = self._insertions.setdefault(i, [])
        for p, m in recent:
            if p is plan:
                return m
        memo: dict[RequestId, Option | None] = {}
        recent[:] = [(plan, memo), *recent[:1]]
        return memo

    def best_insertion(self, i: int, trip: TripSpec, ctx: Context) -> Option | None:
        """:func:`local_choice` of ``trip`` into vehicle ``i``'s current plan, memoised per
        plan object (plans are never changed in place, only replaced)."""
        memo = self._memo(i)
        if trip.id not in memo:
            memo[trip.id] = local_choice(self.plans[i], trip, ctx)
        return memo[trip.id]

    def best_insertions(self, vehicles: Sequence[int], trip: TripSpec, ctx: Context) -> dict[int, Option]:
        """The feasible ones of :meth:`best_insertion` of ``trip`` into each of ``vehicles``
        (in their order), with the compiled check the ones not memoised in one call
        (:meth:`~prebook_sumo.planning.offline.local_kernel.FleetPositions.best_of`)."""
        rid = trip.id
        memos = [self._memo(i) for i in vehicles]
        if ctx.legs is not None:
            todo = [k for k, m in enumerate(memos) if rid not in m]
            if todo:
                fleet = self._synced_fleet(ctx, ctx.legs)
                found = fleet.best_of(trip, [vehicles[k] for k in todo], ctx.legs, ctx.params)
                for k, got in zip(todo, found, strict=True):
                    memos[k][rid] = None if got is None else Option(*got)
        out: dict[int, Option] = {}
        for i, memo in zip(vehicles, memos, strict=True):
            if rid not in memo:
                memo[rid] = local_choice(self.plans[i], trip, ctx)
            option = memo[rid]
            if option is not None:
                out[i] = option
        return out

    def nearest(self, trip: TripSpec, ctx: Context, n: int) -> list[int]:
        """The ``n`` vehicles closest to ``trip``'s origin by expected position at its
        earliest pick-up, ties by index (see :func:`nearest_vehicles`)."""
        if ctx.legs is not None:
            return self._nearest_compiled(trip, ctx, n, ctx.legs)
        origin, t_e = trip.request.origin, trip.earliest_pickup
        tt, plans = ctx.oracle.travel_time, self.plans
        cached = self._near.get(trip.id)
        if cached is None or len(self._changed) - cached[0] > len(plans):
            times = array("d", (tt(p.expected_position(t_e), origin, t_e) for p in plans))
        else:
            seen, times = cached
            for i in set(self._changed[seen:]):
                times[i] = tt(plans[i].expected_position(t_e), origin, t_e)
        self._near[trip.id] = (len(self._changed), times)
        return heapq.nsmallest(n, range(len(plans)), key=times.__getitem__)  # stable: ties by index

    def _nearest_compiled(self, trip: TripSpec, ctx: Context, n: int, legs: NetLegs) -> list[int]:
        """:meth:`nearest` with the times of the whole fleet from one compiled call (the same
        times: see :class:`FleetPositions`); a stable sort keeps the ties by index."""
        times = self._synced_fleet(ctx, legs).times_to(trip, legs)
        return [int(i) for i in np.argsort(times, kind="stable")[:n]]

    def _synced_fleet(self, ctx: Context, legs: NetLegs) -> FleetPositions:
        """The compiled store of every vehicle's current plan."""
        if self._fleet is None:
            self._fleet = FleetPositions(len(self.plans))
            todo: Iterable[int] = range(len(self.plans))
        else:
            todo = set(self._changed[self._fleet_seen :])
        for i in todo:
            self._fleet.set(i, PlanArrays.of(self.plans[i], ctx.trips, ctx.oracle, legs))
        self._fleet_seen = len(self._changed)
        return self._fleet

    def rejected(self, ctx: Context) -> list[int]:
        """The ranks of the requests no vehicle serves now, ascending: ``[ctx.rank[r] for r
        in ctx.order if r not in self.where]``, kept up to date with the few requests each
        change moves in or out (a scan of the day's requests was a tenth of a round). The
        list is the state's own: do not change it."""
        if self._rejected is None or self._rejected_of is not ctx.order:
            self._rejected_of = ctx.order
            self._rejected = [k for k, r in enumerate(ctx.order) if r not in self.where]
            self._rejected_set = {ctx.order[k] for k in self._rejected}
        else:
            ranks, known = self._rejected, self._rejected_set
            for r in self._moved:
                out = r not in self.where
                if out and r not in known:
                    bisect.insort(ranks, ctx.rank[r])
                    known.add(r)
                elif not out and r in known:
                    del ranks[bisect.bisect_left(ranks, ctx.rank[r])]
                    known.discard(r)
        self._moved = set()
        return self._rejected

    def rollback(self) -> None:
        if self._rejected is not None:
            self._moved.update(self._undo_where)
        for i, plan in self._undo.items():
            self.plans[i] = plan
            self._changed.append(i)
        for r, was in self._undo_where.items():
            if was is None:
                self.where.pop(r, None)
            else:
                self.where[r] = was
        self.objective = self._undo_objective
        self.begin()


Destroy = Callable[[random.Random, PlanState, Context, int], list[RequestId]]


def remove_random(rng: random.Random, state: PlanState, ctx: Context, q: int) -> list[RequestId]:
    served = list(state.where)
    return rng.sample(served, min(q, len(served)))


def _nearest_in_time(
    ctx: Context, seed: RequestId, keep: Callable[[RequestId], bool], q: int
) -> list[RequestId]:
    """Up to ``q`` requests (``keep`` true) closest in earliest pick-up to ``seed``'s,
    ``seed`` first, scanning outward in earliest pick-up order."""
    k = ctx.rank[seed]
    t0 = ctx.times[k]
    out = [seed]
    lo, hi = k - 1, k + 1
    while len(out) < q and (lo >= 0 or hi < len(ctx.order)):
        take_lo = hi >= len(ctx.order) or (lo >= 0 and t0 - ctx.times[lo] <= ctx.times[hi] - t0)
        r = ctx.order[lo] if take_lo else ctx.order[hi]
        if take_lo:
            lo -= 1
        else:
            hi += 1
        if keep(r):
            out.append(r)
    return out


def pick_seed(rng: random.Random, state: PlanState, ctx: Context) -> RequestId:
    """The accepted request a time, space or vehicle removal is built around: any one, or
    with ``ctx.focus_rejected`` the one nearest in earliest pick-up to a random rejected
    request (so the rounds go where requests are still refused: on a Manhattan day most
    hours have none, the peak hours most). ``state.where`` must not be empty."""
    if ctx.focus_rejected:
        rejected = state.rejected(ctx)
        if rejected:
            near = _nearest_in_time(ctx, ctx.order[rng.choice(rejected)], state.where.__contains__, 2)
            if len(near) == 2:
                return near[1]
    return rng.choice(list(state.where))


def remove_by_time(rng: random.Random, state: PlanState, ctx: Context, q: int) -> list[RequestId]:
    if not state.where:
        return []
    seed = pick_seed(rng, state, ctx)
    return _nearest_in_time(ctx, seed, state.where.__contains__, q)


def remove_by_space(rng: random.Random, state: PlanState, ctx: Context, q: int) -> list[RequestId]:
    if not state.where:
        return []
    seed = pick_seed(rng, state, ctx)
    return [seed, *nearest_in_space(state, ctx, seed, q - 1)]


def remove_around_rejected(rng: random.Random, state: PlanState, ctx: Context, q: int) -> list[RequestId]:
    """A rejected request and the accepted ones nearest to it in space (within
    :data:`SPACE_WINDOW`): frees the vehicles that could serve it. The rejected seed is
    returned first; :func:`remove` skips it, the round's repair retries it."""
    rejected = state.rejected(ctx)
    if not rejected:
        return []
    seed = ctx.order[rng.choice(rejected)]
    return [seed, *nearest_in_space(state, ctx, seed, q)]


def nearest_in_space(state: PlanState, ctx: Context, seed: RequestId, n: int) -> list[RequestId]:
    """The ``n`` accepted requests within :data:`SPACE_WINDOW` of ``seed``'s earliest
    pick-up whose origin and destination are closest to ``seed``'s."""
    s = ctx.trips[seed].request
    k = ctx.rank[seed]
    lo = bisect.bisect_left(ctx.times, ctx.times[k] - SPACE_WINDOW)
    hi = bisect.bisect_right(ctx.times, ctx.times[k] + SPACE_WINDOW)
    if ctx.legs is not None:  # the same rule compiled (SUMO nets)
        rejected = state.rejected(ctx)
        keep = np.ones(hi - lo, dtype=bool)
        keep[k - lo] = False
        out = rejected[bisect.bisect_left(rejected, lo) : bisect.bisect_left(rejected, hi)]
        keep[np.asarray(out, dtype=np.int64) - lo] = False
        ranks = np.flatnonzero(keep) + lo
        return [ctx.order[int(r)] for r in ctx.legs.closest_pairs(ctx.order, ctx.trips, k, ranks, n)]
    dist = ctx.oracle.distance

    def far(r: RequestId) -> tuple[float, int]:
        x = ctx.trips[r].request
        return dist(s.origin, x.origin) + dist(s.destination, x.destination), ctx.rank[r]

    near = [r for r in ctx.order[lo:hi] if r != seed and r in state.where]
    return heapq.nsmallest(n, near, key=far)


def remove_by_vehicle(rng: random.Random, state: PlanState, ctx: Context, q: int) -> list[RequestId]:
    if not state.where:
        return []
    seed = pick_seed(rng, state, ctx)
    out = _run_of(state, state.where[seed], seed, (q + 1) // 2)
    # a second vehicle that serves a request at about the seed's time
    other = _nearest_in_time(ctx, seed, lambda r: state.where.get(r, -1) not in (-1, state.where[seed]), 2)
    if len(other) == 2:
        out += _run_of(state, state.where[other[1]], other[1], q - len(out))
    return out


def _run_of(state: PlanState, vehicle: int, seed: RequestId, n: int) -> list[RequestId]:
    """``n`` consecutive pick-ups of ``vehicle``'s schedule around ``seed``'s."""
    picks = [s.request_id for s in state.plans[vehicle].stops if s.kind is StopKind.PICKUP]
    k = picks.index(seed)
    start = max(0, min(k - n // 2, len(picks) - n))
    return picks[start : start + n]


DESTROY: Mapping[str, Destroy] = {
    "random": remove_random,
    "rejected": remove_around_rejected,
    "time": remove_by_time,
    "space": remove_by_space,
    "vehicle": remove_by_vehicle,
}


def remove(state: PlanState, ctx: Context, requests: Sequence[RequestId]) -> list[RequestId]:
    """Take ``requests`` out of their vehicles' schedules (rejected ones are skipped);
    return those removed. A vehicle
    whose shorter schedule ``evaluate`` finds infeasible (possible without the triangle
    inequality, e.g. across an hour's change of travel-time factor) keeps its requests."""
    by_vehicle: dict[int, set[RequestId]] = {}
    for r in requests:
        if r in state.where:
            by_vehicle.setdefault(state.where[r], set()).add(r)
    removed: list[RequestId] = []
    for i, gone in sorted(by_vehicle.items()):
        plan = state.plans[i]
        keep = next(k for k, s in enumerate(plan.stops) if s.request_id in gone)
        stops = plan.stops[:keep] + tuple(s for s in plan.stops[keep:] if s.request_id not in gone)
        shorter = plan.replaced(stops, keep, ctx.trips, ctx.oracle, ctx.params)
        if shorter is None:
            continue
        state.set_plan(i, shorter)
        removed += [r for r in requests if r in gone]
    return removed


def rejected_to_retry(
    state: PlanState, ctx: Context, removed: Sequence[RequestId], n: int
) -> list[RequestId]:
    """The ``n`` rejected requests whose earliest pick-up is closest to a removed one's
    (they compete for the capacity the removal freed)."""
    if n == 0 or not removed:
        return []
    times = sorted(ctx.trips[r].earliest_pickup for r in removed)
    gone = set(removed)
    ranks = state.rejected(ctx)
    # Only the first n rejected ones on either side of each removed request (in earliest
    # pick-up order) can be among the n closest: any rejected request between a removed one
    # and a candidate on its right is closer, or as close and earlier in the order; on its
    # left one as close can be later in the order, so the scan also takes every further one
    # with the n-th's earliest pick-up.
    near: set[int] = set()
    for r in removed:
        p = bisect.bisect_left(ranks, ctx.rank[r])
        for side in (range(p, len(ranks)), range(p - 1, -1, -1)):
            taken, last = 0, None
            for m in side:
                k = ranks[m]
                if ctx.order[k] in gone:
                    continue
                if taken >= n and ctx.times[k] != last:
                    break
                near.add(k)
                taken, last = taken + 1, ctx.times[k]

    def gap(k: int) -> tuple[float, int]:
        t = ctx.times[k]
        j = bisect.bisect_left(times, t)
        return min(abs(times[m] - t) for m in (j - 1, j) if 0 <= m < len(times)), k

    return [ctx.order[k] for k in heapq.nsmallest(n, near, key=gap)]


def nearest_vehicles(state: PlanState, ctx: Context, trip: TripSpec, n: int) -> list[int]:
    """The ``n`` vehicles closest to the origin by expected position at its earliest
    pick-up (the rule of Insertion, I), ties by index; memoised by :meth:`PlanState.nearest`."""
    return state.nearest(trip, ctx, n)


def regret_insert(state: PlanState, ctx: Context, pool: Sequence[RequestId], k: int, n_vehicles: int) -> int:
    """Insert the ``pool`` by regret-k insertion; return how many were inserted.

    Each request's cheapest insertion per candidate vehicle is kept; the request whose
    k-1 next-best vehicles cost most more than its best (a missing option costs 0, i.e.
    leaving it unserved: so a request with one feasible vehicle goes early) is inserted
    first; ties: the cheaper insertion, then the earlier request. After an insertion only
    that vehicle's options are recomputed."""
    cands: dict[RequestId, list[int]] = {}
    options: dict[RequestId, dict[int, Option]] = {}
    for r in pool:
        cands[r] = nearest_vehicles(state, ctx, ctx.trips[r], n_vehicles)
        options[r] = state.best_insertions(cands[r], ctx.trips[r], ctx)
    inserted = 0
    while options:
        best_key: tuple[float, float, int] | None = None
        best_r: RequestId | None = None
        for r, opts in options.items():
            if not opts:
                continue
            deltas = sorted(ins.delta for ins in opts.values())
            deltas += [0.0] * (k - len(deltas))
            regret = sum(d - deltas[0] for d in deltas[1:k])
            key = (regret, -deltas[0], -ctx.rank[r])
            if best_key is None or key > best_key:
                best_key, best_r = key, r
        if best_r is None:
            break  # nothing left can be inserted anywhere
        opts = options.pop(best_r)
        i = min(opts, key=lambda v: (opts[v].delta, v))
        at = opts[i]
        plan = state.plans[i].insert_at(ctx.trips[best_r], at.i, at.j, ctx.trips, ctx.oracle, ctx.params)
        state.set_plan(i, plan)
        inserted += 1
        for r, o in options.items():
            if i in cands[r]:
                ins = state.best_insertion(i, ctx.trips[r], ctx)
                if ins is None:
                    o.pop(i, None)
                else:
                    o[i] = ins
    return inserted


def repair_all(state: PlanState, ctx: Context, k: int, n_vehicles: int) -> int:
    """Retry every rejected request once, by regret-k insertion over its ``n_vehicles``
    nearest vehicles; return how many were inserted. Afterwards no rejected request has a
    feasible insertion into any of those vehicles (the repair stops only when none is
    left), so with ``n_vehicles`` >= the fleet the plan is insertion-maximal."""
    return regret_insert(state, ctx, [r for r in ctx.order if r not in state.where], k, n_vehicles)
