"""Request bundles: which sets of requests one vehicle can serve together, and how best.

Shared by the online Alonso-Mora assignment (vehicle-request bundles, *V2RB*) and the
offline FBO planner (vehicle-independent request bundles). Three public functions:

* :func:`best_schedule` - the minimum-objective feasible stop order for one set of
  requests (exact depth-first search; it lives in :mod:`prebook_sumo.planning.best_order`
  and is re-exported here).
* :func:`grow_bundles` - every feasible bundle up to a grade (number of added requests),
  grown grade by grade and kept *downward closed*, each with its best schedule.
* :func:`shareable_pairs` - the vehicle-independent shareability graph between requests.

:class:`MemoOracle` memoises oracle answers for one planning batch (the searches ask the
same legs many times).

Feasibility and objective are those of :func:`prebook_sumo.planning.schedule.evaluate`; the
returned ``Evaluation`` is its answer (on the compiled path made from the kernel's own sums,
which add the same terms in the same order).

**Vehicle-independent bundles** (``vehicle=None``): the schedule is performed by a
*virtual vehicle* standing at the schedule's first stop (which must be a pick-up) at
``max(t_e, start_time)`` of that request, see :func:`virtual_vehicle`. Its objective thus
excludes the approach drive, so bundles of different requests stay comparable.

**Exactness** (why the pruning below loses nothing). The search and the growth rules
rely on two properties of the oracle: travel times satisfy the triangle inequality
(true for fastest paths) and do not depend on the departure time (true for a constant
travel-time factor; with hourly factors a leg crossing a factor change can make the
bounds slightly optimistic or pessimistic). Under them:

* :func:`best_schedule` is exact: it only prunes partial orders that provably cannot be
  completed feasibly or cheaper than the best order found (lower bounds: drive directly
  to each remaining stop).
* Downward closure (a bundle of grade N is considered only if all its N-1 sub-bundles are
  feasible) and the pair rule are exact **when no pick-up can wait**, i.e. when every
  pick-up of the bundle and of the fixed stops has ``t_e`` at or before the vehicle's
  time: removing a request's stops then makes every remaining stop earlier and every
  remaining ride shorter. If a pick-up may wait for its ``t_e`` (a pre-booking in the
  future), removing stops can turn a ride too long (the vehicle arrives early and waits
  with passengers on board), so for such bundles :func:`grow_bundles` only asks for *one*
  feasible sub-bundle (it is grown from it), and :func:`shareable_pairs` /
  ``unshareable`` are not applied to such pairs by the online assigner. A bundle none of
  whose sub-bundles is feasible is still missed then (the brute-force tests with pinned
  future pre-bookings have not met one).
* Above ``exact_max_stops`` stops a bundle's schedule is the best insertion of the new
  request into the schedules of its sub-bundles (a heuristic; the DFS would be too slow).

**The compiled path** (``legs`` given) decides exactly as the Python one and differs in
two ways that only save time: a bundle holding a request or a pair that
:mod:`prebook_sumo.planning.bundle_bounds` proves infeasible for the vehicle is not
searched (a relaxation that stays valid where downward closure fails), and the
searches of a grade run in chunks of :data:`SEARCH_CHUNK` per compiled call.
"""

from __future__ import annotations

import bisect
import itertools
import math
from collections.abc import Iterator, Mapping, Sequence

import numpy as np

from prebook_sumo.model import Position, RequestId, ServiceParams, Stop, StopKind, TripSpec, VehicleState
from prebook_sumo.network.oracle import NetworkOracle, SumoNetwork
from prebook_sumo.planning.best_order import VIRTUAL_VEHICLE_ID, best_schedule, virtual_vehicle
from prebook_sumo.planning.compiled import VehicleSearch, never_sets
from prebook_sumo.planning.grade_kernel import MAX_CANDIDATES, next_grade
from prebook_sumo.planning.kernel import BatchLegs
from prebook_sumo.planning.schedule import TIME_EPS, Evaluation, Schedule, evaluate, insertions, stops_for

__all__ = [
    "EXACT_MAX_STOPS",
    "VIRTUAL_VEHICLE_ID",
    "Bundle",
    "BundlePool",
    "MemoOracle",
    "best_schedule",
    "grow_bundles",
    "shareable_pairs",
    "virtual_vehicle",
]

EXACT_MAX_STOPS = 12
"""Bundles with more stops than this get the insertion heuristic instead of the exact DFS."""

SEARCH_CHUNK = 2048
"""Bundles of one grade whose compiled searches run in one call."""

Bundle = frozenset[RequestId]
BundlePool = dict[Bundle, tuple[Schedule, Evaluation]]


# -- oracle memo ------------------------------------------------------------------------


class MemoOracle:
    """An oracle wrapper that memoises answers for one batch of planning.

    The bundle searches ask the same legs thousands of times. ``distance`` has no time
    argument, so it is always memoised. ``travel_time`` is memoised per hour of departure
    only for :class:`~prebook_sumo.network.oracle.SumoNetwork`, whose travel times depend on the
    departure time only through the hourly factor; other oracles are asked every time.
    """

    def __init__(self, oracle: NetworkOracle) -> None:
        self.oracle = oracle
        self._dist: dict[tuple[Position, Position], float] = {}
        self._time: dict[tuple[Position, Position, int], float] = {}
        self._hourly = isinstance(oracle, SumoNetwork)

    def distance(self, a: Position, b: Position) -> float:
        key = (a, b)
        d = self._dist.get(key)
        if d is None:
            d = self._dist[key] = self.oracle.distance(a, b)
        return d

    def travel_time(self, a: Position, b: Position, t: float = 0.0) -> float:
        if not self._hourly:
            return self.oracle.travel_time(a, b, t)
        key = (a, b, int(t // 3600))
        x = self._time.get(key)
        if x is None:
            x = self._time[key] = self.oracle.travel_time(a, b, t)
        return x


# -- bundle growth ---------------------------------------------------------------------


def _can_wait(
    vehicle: VehicleState | None, stops: Sequence[Stop], trips: Mapping[RequestId, TripSpec]
) -> bool:
    """Whether some pick-up might wait for its ``t_e`` (then downward closure may fail)."""
    t0 = -math.inf if vehicle is None else vehicle.time
    return any(s.kind is StopKind.PICKUP and trips[s.request_id].earliest_pickup > t0 for s in stops)


def _insert_best(
    vehicle: VehicleState | None,
    base: Schedule,
    trip: TripSpec,
    trips: Mapping[RequestId, TripSpec],
    oracle: NetworkOracle,
    params: ServiceParams,
    start_time: float | None,
) -> tuple[Schedule, Evaluation] | None:
    """Cheapest feasible insertion of ``trip`` into ``base`` (order of ``base`` kept)."""
    pickup, dropoff = stops_for(trip)
    best: tuple[Schedule, Evaluation] | None = None
    for cand in insertions(base, pickup, dropoff):
        veh = virtual_vehicle(cand, trips, start_time) if vehicle is None else vehicle
        ev = evaluate(veh, cand, trips, oracle, params)
        if ev.feasible and (best is None or ev.objective < best[1].objective - 1e-9):
            best = cand, ev
    return best


def grow_bundles(
    vehicle: VehicleState | None,
    fixed: Schedule,
    candidates: Sequence[TripSpec],
    trips: Mapping[RequestId, TripSpec],
    oracle: NetworkOracle,
    params: ServiceParams,
    *,
    max_grade: int,
    max_bundles: int | None = None,
    unshareable: Mapping[RequestId, frozenset[RequestId]] | None = None,
    start_time: float | None = None,
    exact_max_stops: int = EXACT_MAX_STOPS,
    strict_closure: bool | None = None,
    legs: BatchLegs | None = None,
) -> BundlePool:
    """Every feasible bundle of up to ``max_grade`` candidates with its best schedule.

    A bundle is a frozenset of candidate ids; its schedule serves them plus ``fixed``
    (see :func:`best_schedule`). The key ``frozenset()`` is the fixed-only bundle (present
    if feasible; with ``vehicle=None`` it is the empty schedule). Growth, grade by grade:

    * grade 1: each candidate the vehicle can reach before its latest pick-up;
    * grade N >= 2: ``S | {c}`` for a grade-(N-1) bundle ``S``, only if no ``x`` in ``S``
      is in ``unshareable[c]`` (the requests ``c`` may not share a vehicle with; ``None``
      or a missing key: all allowed) and - downward closure - every
      grade-(N-1) subset is a feasible bundle (only the one it grows from if a pick-up may
      wait, see the module docstring).

    ``max_bundles`` caps the number of bundles (incl. the fixed-only one); growth stops
    when it is reached, which can lose optimality but keeps the family downward closed.
    Bundles of more than ``exact_max_stops`` stops get the best insertion of ``c`` into
    their sub-bundles' schedules (a heuristic) instead of the exact search.

    ``strict_closure``: ``None`` (default) asks for all sub-bundles only where that is
    exact (no pick-up can wait); ``True`` always (the seed study's rule: faster, but for
    a virtual vehicle or future pre-bookings it can miss bundles); ``False`` never.
    Note that with ``vehicle=None`` every later pick-up may wait, so the default is
    lenient there. ``legs``: see :func:`best_schedule`.
    """
    by_id = {t.id: t for t in candidates}
    if len(by_id) != len(candidates):
        raise ValueError("grow_bundles: candidates contain a request twice")
    fixed_ids = {s.request_id for s in fixed}
    if fixed_ids & by_id.keys():
        raise ValueError(f"grow_bundles: candidates {sorted(fixed_ids & by_id.keys())} are also fixed stops")
    cap = math.inf if max_bundles is None else max_bundles
    pool: BundlePool = {}
    fast = None
    if legs is not None and vehicle is not None and legs.covers_vehicle(vehicle, fixed, candidates):
        missing = {s.request_id for s in fixed if s.request_id not in trips}
        missing |= {t.id for t in candidates if t.id not in trips}
        if missing:
            raise ValueError(f"best_schedule: trips lacks the TripSpec of {sorted(missing)}")
        fast = VehicleSearch(vehicle, fixed, candidates, trips, oracle, params, legs, best_schedule)
    if fast is not None:
        base = fast.best(())
    else:
        base = best_schedule(vehicle, fixed, (), trips, oracle, params, start_time=start_time, legs=legs)
    if base is not None:
        pool[frozenset()] = base
    # requests provably in no feasible bundle, alone or with another (bundle_bounds):
    # skipping their searches changes nothing, those searches would find no order
    bounds = fast.bounds() if fast is not None else None
    alone: frozenset[RequestId] = frozenset() if bounds is None else bounds[0]
    never_rows = None if bounds is None else bounds[1]
    order = {rid: k for k, rid in enumerate(by_id)}
    pair_never: Mapping[RequestId, frozenset[RequestId]] = {} if unshareable is None else unshareable
    fixed_waits = _can_wait(vehicle, fixed, trips)  # then every bundle of this vehicle is lenient

    def dfs_sized(bundle: Bundle) -> bool:
        return len(fixed) + 2 * len(bundle) <= exact_max_stops

    def exact(bundle: Bundle) -> tuple[Schedule, Evaluation] | None:
        """The exact DFS (measured: seeding it with an insertion incumbent costs more
        than it saves)."""
        add = [by_id[r] for r in sorted(bundle, key=order.__getitem__)]
        if fast is not None:
            return fast.best(add)
        return best_schedule(vehicle, fixed, add, trips, oracle, params, start_time=start_time)

    def inserted(bundle: Bundle, subs: list[Bundle]) -> tuple[Schedule, Evaluation] | None:
        """Above ``exact_max_stops``: the best insertion of the missing request into any
        feasible sub-bundle's schedule."""
        result = None
        for sub in subs:
            if sub not in pool:
                continue
            (new_id,) = bundle - sub
            ins = _insert_best(vehicle, pool[sub][0], by_id[new_id], trips, oracle, params, start_time)
            if ins is not None and (result is None or ins[1].objective < result[1].objective):
                result = ins
        return result

    def add_one(bundle: Bundle, subs: list[Bundle]) -> None:
        result = exact(bundle) if dfs_sized(bundle) else inserted(bundle, subs)
        if result is not None:
            pool[bundle] = result

    level: list[Bundle] = []
    rank: dict[Bundle, tuple[int, ...]] = {}  # a bundle's candidate positions, ascending
    masks: dict[Bundle, int] = {}  # the same as bits
    in_reach = fast.reachable().tolist() if fast is not None else None
    for k_trip, trip in enumerate(candidates):
        if len(pool) >= cap or max_grade < 1:
            break
        if in_reach is not None:
            if not in_reach[k_trip]:
                continue
        elif vehicle is not None:
            reach = vehicle.time + oracle.travel_time(vehicle.position, trip.request.origin, vehicle.time)
            if max(reach, trip.earliest_pickup) > trip.latest_pickup + TIME_EPS:
                continue
        if trip.id in alone:
            continue
        single = frozenset((trip.id,))
        add_one(single, [frozenset()])
        if single in pool:
            level.append(single)
            rank[single] = (order[trip.id],)
            masks[single] = 1 << order[trip.id]
    ids = list(by_id)
    t0 = -math.inf if vehicle is None else vehicle.time
    waiting = {r for r, t in by_id.items() if t.earliest_pickup > t0}
    c_waits = [c in waiting for c in ids]
    waiting_mask = sum(1 << k for k, w in enumerate(c_waits) if w)
    strict_code = -1 if strict_closure is None else int(strict_closure)
    grade_rules = (waiting_mask, fixed_waits, strict_code)

    def subs_of(bundle: Bundle, sub: Bundle) -> list[Bundle]:
        """The sub-bundles ``bundle`` may be grown from, ``sub`` (the one it was found
        from) first, then the others in the candidates' order, not the set's: the first of
        equally good insertions wins, and a set of ids iterates in per-process hash order."""
        return [sub, *(bundle - {x} for x in sorted(sub, key=order.__getitem__))]

    def tries(
        level: list[Bundle], never: Mapping[RequestId, frozenset[RequestId]]
    ) -> Iterator[tuple[Bundle, Bundle, tuple[int, ...]]]:
        """The next grade's bundles to search, in order, each with the sub-bundle it was
        found from (only insertion above ``exact_max_stops`` needs the others, so they are
        made there) and its candidates' positions in ``candidates``, ascending. Depends
        only on the previous grade's pool, not on this one's."""
        seen: set[Bundle] = set()
        for sub in level:
            sub_waits = fixed_waits or not waiting.isdisjoint(sub)
            top = rank[sub][-1]
            for k, c in enumerate(ids):
                lenient = (sub_waits or c_waits[k]) if strict_closure is None else not strict_closure
                # strict closure grows each bundle once, from the sub-bundle without its last element
                if c in sub or (k < top and not lenient):
                    continue
                if c in never and not never[c].isdisjoint(sub):
                    continue
                if c in pair_never and not pair_never[c].isdisjoint(sub):
                    continue
                bundle = sub | {c}
                if lenient and bundle in seen:
                    continue
                if not lenient and not all(bundle - {x} in pool for x in sub):
                    continue
                seen.add(bundle)
                r = rank[sub]
                at = bisect.bisect(r, k)
                yield bundle, sub, (*r[:at], k, *r[at:])

    # the exclusions of both rules: as bit masks for the compiled grades, as sets for the
    # Python ones (each made once, when a grade first needs it)
    blocked: np.ndarray | None = None
    never: Mapping[RequestId, frozenset[RequestId]] | None = None
    proven = np.zeros(0, dtype=np.int64)  # bundles of the last grade no superset of which is feasible
    for grade in range(2, max_grade + 1):
        nxt: list[Bundle] = []
        # one grade's bundles are all of one size: searched exactly or all by insertion
        searched = fast is not None and len(fixed) + 2 * grade <= exact_max_stops
        if searched and fast is not None and len(ids) <= MAX_CANDIDATES:
            if blocked is None:
                blocked = _blocked_masks(ids, never_rows, pair_never)
            proven = _grow_compiled(
                level, grade, (ids, blocked, grade_rules), rank, masks, fast, pool, cap, nxt, proven
            )
            if not nxt:
                break
            level = nxt
            continue
        if never is None:
            never = {} if never_rows is None else never_sets(ids, never_rows)
        todo = tries(level, never)
        while len(pool) < cap:
            # the compiled searches of a chunk in one call, results taken in order (the
            # cap may stop the chunk early: the searches beyond it are wasted, not used)
            chunk = list(itertools.islice(todo, 1 if fast is None else SEARCH_CHUNK))
            if not chunk:
                break
            found = fast.best_ranked([r for _, _, r in chunk]) if searched and fast is not None else None
            for n, (bundle, sub, r) in enumerate(chunk):
                if len(pool) >= cap:
                    break
                if found is not None:
                    result = found[n]
                else:
                    result = exact(bundle) if dfs_sized(bundle) else inserted(bundle, subs_of(bundle, sub))
                if result is not None:
                    pool[bundle] = result
                    nxt.append(bundle)
                    rank[bundle] = r
                    masks[bundle] = sum(1 << k for k in r)
        if not nxt:
            break
        level = nxt
    return pool


def _blocked_masks(
    ids: list[RequestId],
    never: np.ndarray | None,
    pair_never: Mapping[RequestId, frozenset[RequestId]],
) -> np.ndarray:
    """Per candidate (at most :data:`MAX_CANDIDATES`) the bit mask of the candidates it
    may not be combined with: those the bounds rule out with it (``never``, a
    :meth:`~prebook_sumo.planning.compiled.VehicleSearch.bounds` matrix) and those it
    forms no shareable pair with (``pair_never``)."""
    bits = np.left_shift(np.int64(1), np.arange(len(ids), dtype=np.int64))
    if never is None:
        blocked = np.zeros(len(ids), dtype=np.int64)
    else:
        blocked = np.bitwise_or.reduce(np.where(never, bits[None, :], np.int64(0)), axis=1)
    if pair_never:
        where = {r: k for k, r in enumerate(ids)}
        present = where.keys()
        for k, c in enumerate(ids):
            others = pair_never.get(c)
            if others:
                m = int(blocked[k])
                for x in present & others:
                    m |= 1 << where[x]
                blocked[k] = m
    return blocked


def _grow_compiled(
    level: list[Bundle],
    grade: int,
    rules: tuple[list[RequestId], np.ndarray, tuple[int, bool, int]],
    rank: dict[Bundle, tuple[int, ...]],
    masks: dict[Bundle, int],
    fast: VehicleSearch,
    pool: BundlePool,
    cap: float,
    nxt: list[Bundle],
    proven: np.ndarray,
) -> np.ndarray:
    """One grade of :func:`grow_bundles` on its compiled path: the tries made by
    :func:`~prebook_sumo.planning.grade_kernel.next_grade` (the Python ``tries`` on bit
    masks, same bundles in the same order), searched in chunks; only the bundles found
    become ``frozenset`` keys of ``pool`` (appended to ``nxt``, ``rank`` and ``masks``).
    ``rules``: the candidates' ids, both rules' exclusions as bit masks
    (:func:`_blocked_masks`), and (waiting mask, a fixed stop may wait, closure rule) as
    :func:`next_grade` takes them.
    ``proven``: the previous grade's bundles proven infeasible with all their supersets
    (the relaxed test of :mod:`~prebook_sumo.planning.bundle_bounds`, monotone where the
    real constraints are not); returns this grade's. On the demo hour at 50 % pre-booked
    this skips 1.06 M of 1.82 M searches, all of which would have found nothing."""
    ids, blocked, (waiting_mask, fixed_waits, strict) = rules
    level_masks = np.array([masks[b] for b in level], dtype=np.int64)
    tried, ranks, lost = next_grade(
        level_masks, len(ids), grade, np.int64(waiting_mask), fixed_waits, strict, blocked, proven
    )
    out = [lost]
    for start in range(0, len(tried), SEARCH_CHUNK):
        if len(pool) >= cap:
            break
        part = ranks[start : start + SEARCH_CHUNK]
        found = fast.best_ranked(part)
        misses = np.array([n for n, r in enumerate(found) if r is None], dtype=np.int64)
        if len(misses):  # which of them no superset can help: their supersets are not searched
            out.append(tried[start + misses[fast.relaxed_out(part[misses])]])
        for n, result in enumerate(found):
            if result is None:
                continue
            if len(pool) >= cap:
                break
            row = tuple(part[n].tolist())
            bundle = frozenset(ids[k] for k in row)
            pool[bundle] = result
            nxt.append(bundle)
            rank[bundle] = row
            masks[bundle] = int(tried[start + n])
    return np.concatenate(out)


# -- shareability ----------------------------------------------------------------------


def shareable_pairs(
    trips: Sequence[TripSpec],
    oracle: NetworkOracle,
    params: ServiceParams,
    *,
    start_time: float | None = None,
    legs: BatchLegs | None = None,
) -> set[frozenset[RequestId]]:
    """Pairs of requests one vehicle can serve together, vehicle-independently.

    A pair is shareable if some order of its four stops is feasible for a virtual vehicle
    starting at the first pick-up at ``max(t_e, start_time)`` (see :func:`virtual_vehicle`).
    A cheap necessary test (can the second pick-up be reached in time after the first
    boarding?) filters pairs before the exact check. For a real vehicle arriving later than
    that start, a pair of requests whose ``t_e`` are both at or before ``start_time`` is
    feasible only if it is shareable (see the module docstring); for later ``t_e`` this is
    not guaranteed, so callers should not prune such pairs. With ``legs`` (the batch's
    matrices, from the same oracle) the cheap test runs on all pairs at once.
    """
    lookup = {t.id: t for t in trips}
    out: set[frozenset[RequestId]] = set()
    starts = {
        t.id: t.earliest_pickup if start_time is None else max(t.earliest_pickup, start_time) for t in trips
    }
    reach = _reach_table(trips, starts, legs, params) if legs is not None else None
    for i, a in enumerate(trips):
        for j in range(i + 1, len(trips)):
            b = trips[j]
            if not (reach[i, j] if reach is not None else _pair_reachable(a, b, starts, oracle, params)):
                continue
            if best_schedule(None, (), (a, b), lookup, oracle, params, start_time=start_time) is not None:
                out.add(frozenset((a.id, b.id)))
    return out


def _reach_table(
    trips: Sequence[TripSpec], starts: Mapping[RequestId, float], legs: BatchLegs, params: ServiceParams
) -> np.ndarray | None:
    """:func:`_pair_reachable` of every pair at once from the batch's leg matrices (the
    same operations as the oracle: 0 s between equal positions, else free-flow time x the
    departure hour's factor + overhead); ``None`` if some origin has no index."""
    index = legs.index
    if not all(t.request.origin in index for t in trips):
        return None
    o = np.array([index[t.request.origin] for t in trips], dtype=np.int64)
    dep = np.array([starts[trip.id] for trip in trips]) + params.boarding_time
    hour = (dep // 3600).astype(np.int64) % 24
    leg = legs.free_time[np.ix_(o, o)] * legs.factors[hour][:, None] + legs.overhead
    leg[o[:, None] == o[None, :]] = 0.0
    earliest = np.array([trip.earliest_pickup for trip in trips])
    latest = np.array([trip.latest_pickup for trip in trips]) + TIME_EPS
    ok = np.maximum(dep[:, None] + leg, earliest[None, :]) <= latest[None, :]  # [x, y]: x first
    return ok | ok.T


def _pair_reachable(
    a: TripSpec, b: TripSpec, starts: Mapping[RequestId, float], oracle: NetworkOracle, params: ServiceParams
) -> bool:
    for x, y in ((a, b), (b, a)):
        t = starts[x.id] + params.boarding_time
        arr = t + oracle.travel_time(x.request.origin, y.request.origin, t)
        if max(arr, y.earliest_pickup) <= y.latest_pickup + TIME_EPS:
            return True
    return False
