"""The compiled search wired to the planners' types: stop tables and bundle selections.

:mod:`prebook_sumo.planning.kernel` works on integer arrays; this module turns a vehicle,
its stops and the batch's :class:`~prebook_sumo.planning.kernel.BatchLegs` into those
arrays and the kernel's answer back into a schedule with its
:func:`~prebook_sumo.planning.schedule.evaluate` result. Used by
:mod:`prebook_sumo.planning.bundles` and :mod:`prebook_sumo.planning.best_order` when they are
given leg matrices.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence
from typing import Any

import numpy as np
from numba import njit

from prebook_sumo.model import RequestId, ServiceParams, Stop, StopKind, TripSpec, VehicleState
from prebook_sumo.network.oracle import NetworkOracle
from prebook_sumo.planning.bundle_bounds import pair_table, relaxed_many
from prebook_sumo.planning.kernel import (
    MAX_STOPS,
    BatchLegs,
    order_search,
    order_search_many,
    order_search_sel,
)
from prebook_sumo.planning.schedule import TIME_EPS, Evaluation, Schedule, stops_for

Reference = Callable[
    [VehicleState, Schedule, Sequence[TripSpec], Mapping[RequestId, TripSpec], NetworkOracle, ServiceParams],
    "tuple[Schedule, Evaluation] | None",
]
"""``best_schedule(vehicle, fixed, add, trips, oracle, params)``: the reference search."""


def _stop_table(
    vehicle: VehicleState,
    stops: Sequence[Stop],
    trips: Mapping[RequestId, TripSpec],
    params: ServiceParams,
    legs: BatchLegs,
) -> tuple[Any, ...]:
    """The kernel's arguments for ``vehicle`` and a table of ``stops`` (all but the stop
    selection and the bound): positions and requests as integers, limits with
    ``TIME_EPS`` as :class:`~prebook_sumo.planning.best_order._OrderSearch` holds them."""
    index = legs.index
    rid_of: dict[RequestId, int] = {ob.request_id: k for k, ob in enumerate(vehicle.onboard)}
    ride = [ob.pickup_time for ob in vehicle.onboard]
    n = len(stops)
    spos = np.empty(n, dtype=np.int64)
    is_pick = np.empty(n, dtype=np.bool_)
    srid = np.empty(n, dtype=np.int64)
    info = np.empty((3, n))
    for k, s in enumerate(stops):
        trip = trips[s.request_id]
        spos[k] = index[s.position]
        is_pick[k] = s.kind is StopKind.PICKUP
        r = rid_of.get(s.request_id)
        if r is None:
            r = rid_of[s.request_id] = len(ride)
            ride.append(math.nan)
        srid[k] = r
        info[0, k] = trip.earliest_pickup
        info[1, k] = trip.latest_pickup + TIME_EPS
        info[2, k] = trip.max_ride_time + TIME_EPS
    end = vehicle.end_constraint
    return (
        legs.free_time, legs.dist, legs.factors, legs.overhead, spos, is_pick, srid,
        info[0], info[1], info[2], np.array(ride, dtype=np.float64), end is not None,
        index[end.position] if end else -1, end.latest_arrival if end else 0.0, params.capacity,
        params.boarding_time, params.c_dis_per_m, params.c_vot_per_s, TIME_EPS,
        index[vehicle.position], vehicle.time,
    )  # fmt: skip


def _smallest_factor(factors: np.ndarray, args: tuple[Any, ...]) -> float:
    """The smallest hourly factor a feasible schedule of this stop table can drive in:
    every leg departs between the vehicle's time and the last drop-off deadline (latest
    pick-up + max ride, or the ride start + max ride on board) plus a boarding, or the
    end constraint's latest arrival. Over a day or more: the smallest of all."""
    latest, max_ride, ride, srid, is_pick = args[8], args[9], args[10], args[6], args[5]
    return _smallest_factor_of(
        factors, latest, max_ride, ride, srid, is_pick, args[15], args[20], args[11], args[13]
    )


@njit(cache=True)
def _smallest_factor_of(
    factors: np.ndarray,
    latest: np.ndarray,
    max_ride: np.ndarray,
    ride: np.ndarray,
    srid: np.ndarray,
    is_pick: np.ndarray,
    boarding: float,
    vtime: float,
    has_end: bool,
    end_latest: float,
) -> float:
    """:func:`_smallest_factor` compiled (a handful of small numpy calls per vehicle and
    batch cost more than the arithmetic)."""
    t_max = vtime
    for k in range(latest.shape[0]):
        if is_pick[k]:
            continue
        r = ride[srid[k]]
        deadline = latest[k] + max_ride[k] if np.isnan(r) else r + max_ride[k]
        if deadline > t_max or np.isnan(deadline):
            t_max = deadline
    t_max += boarding
    if has_end:
        t_max = max(t_max, end_latest)
    if not np.isfinite(t_max):
        return factors.min()
    first, last = int(vtime // 3600), int(t_max // 3600)
    if last - first >= 23:
        return factors.min()
    best = factors[first % 24]
    for h in range(first + 1, last + 1):
        if factors[h % 24] < best:
            best = factors[h % 24]
    return best


def _order_of(out: np.ndarray) -> list[int] | None:
    if out[0] < 0:
        return None
    return out[1 : 1 + out[0]].tolist()


def compiled_search(
    vehicle: VehicleState,
    stops: Sequence[Stop],
    trips: Mapping[RequestId, TripSpec],
    params: ServiceParams,
    legs: BatchLegs,
    bound: float,
) -> list[int] | None:
    """``_OrderSearch(vehicle, stops, ...).run(bound)`` (see
    :mod:`prebook_sumo.planning.best_order`) done by the compiled kernel: the best order
    (stop indices), ``None`` if none beats ``bound``."""
    _, out, _, _ = order_search(*_stop_table(vehicle, stops, trips, params, legs), bound)
    return _order_of(out)


class VehicleSearch:
    """``best_schedule`` for one real vehicle and many bundles of its candidates, compiled:
    the stop table (fixed stops, then each candidate's pick-up and drop-off) is built
    once, a bundle only selects rows of it. Same results as ``best_schedule``
    (``reference``, i.e. ``best_schedule`` itself, decides above
    :data:`~prebook_sumo.planning.kernel.MAX_STOPS` stops)."""

    def __init__(
        self,
        vehicle: VehicleState,
        fixed: Schedule,
        candidates: Sequence[TripSpec],
        trips: Mapping[RequestId, TripSpec],
        oracle: NetworkOracle,
        params: ServiceParams,
        legs: BatchLegs,
        reference: Reference,
    ) -> None:
        self.reference = reference
        self.vehicle, self.fixed, self.trips, self.oracle, self.params = vehicle, fixed, trips, oracle, params
        self.stops = [*fixed, *(s for t in candidates for s in stops_for(t))]
        self.drop_of = [s.request_id if s.kind is StopKind.DROPOFF else None for s in self.stops]
        self.slot = {t.id: len(fixed) + 2 * k for k, t in enumerate(candidates)}
        self.args = _stop_table(vehicle, self.stops, trips, params, legs)
        self.fixed_sel = list(range(len(fixed)))
        self.candidates = tuple(t.id for t in candidates)
        self.by_rank = tuple(candidates)
        self.metric = legs.metric
        self.fmin = _smallest_factor(legs.factors, self.args)

    def reachable(self) -> np.ndarray:
        """Per candidate whether the vehicle, driving straight to its pick-up, arrives
        by its latest pick-up (``max(arrival, t_e) <= latest + TIME_EPS``), for all
        candidates at once with the operations of ``vehicle.time +
        oracle.travel_time(...)`` (0 between equal positions, else free-flow time times
        the hour's factor plus the leg overhead)."""
        a, nf = self.args, len(self.fixed)
        free, fac, overhead, spos, t_e, latest, vpos, vtime = a[0], a[2], a[3], a[4], a[7], a[8], a[19], a[20]
        picks = spos[nf::2]
        leg = free[vpos, picks] * fac[int(vtime // 3600) % 24] + overhead
        arrival = vtime + np.where(picks == vpos, 0.0, leg)
        return np.maximum(arrival, t_e[nf::2]) <= latest[nf::2]

    def bounds(self) -> tuple[frozenset[RequestId], np.ndarray] | None:
        """Candidates that are in no feasible bundle of this vehicle, and a matrix whose
        row ``i`` marks the candidates that candidate ``i`` can never share a feasible
        bundle with (the relaxed tests of :mod:`prebook_sumo.planning.bundle_bounds`;
        candidates in the order given); ``None`` if the legs do not allow the tests
        (times on a quantile)."""
        if not self.metric:
            return None
        a = self.args
        single, pair = pair_table(
            len(self.fixed), len(self.candidates), a[0], self.fmin, a[3], a[4], a[5], a[6], a[7], a[8],
            a[9], a[10], a[11], a[12], a[13], a[15], a[19], a[20],
        )  # fmt: skip
        ids = self.candidates
        return frozenset(ids[k] for k in np.flatnonzero(~single).tolist()), ~pair

    def ruled_out(self) -> tuple[frozenset[RequestId], dict[RequestId, frozenset[RequestId]]] | None:
        """:meth:`bounds` with the matrix as sets: per candidate the others it can never
        share a feasible bundle with."""
        out = self.bounds()
        if out is None:
            return None
        return out[0], never_sets(self.candidates, out[1])

    def best_many(self, adds: Sequence[Sequence[TripSpec]]) -> list[tuple[Schedule, Evaluation] | None]:
        """:meth:`best` of each of ``adds``, the searches of each size in one compiled call."""
        first = len(self.fixed)
        ranks = [tuple((self.slot[t.id] - first) // 2 for t in add) for add in adds]
        results: list[tuple[Schedule, Evaluation] | None] = [None] * len(adds)
        for size in sorted({len(r) for r in ranks}):
            ks = [k for k, r in enumerate(ranks) if len(r) == size]
            for k, result in zip(ks, self.best_ranked([ranks[k] for k in ks]), strict=True):
                results[k] = result
        return results

    def best_ranked(
        self, ranks: Sequence[tuple[int, ...]] | np.ndarray
    ) -> list[tuple[Schedule, Evaluation] | None]:
        """:meth:`best_many` with each bundle given as the positions of its requests among
        the candidates (in the order the stop table takes them), all of one length (a
        list of tuples or a 2-d array): the stop selections are built as one array, not
        bundle by bundle."""
        if len(ranks) == 0:
            return []
        nf, g = len(self.fixed), len(ranks[0])
        if nf + 2 * g > MAX_STOPS:
            return [self.best([self.by_rank[k] for k in r]) for r in ranks]
        table = self._table(ranks)
        lens = np.full(len(ranks), nf + 2 * g, dtype=np.int64)
        found, sums = order_search_many(table, lens, *self.args)
        results: list[tuple[Schedule, Evaluation] | None] = [None] * len(ranks)
        hits = np.flatnonzero(found[:, 0] >= 0)  # most searches find nothing: skip their rows
        width = nf + 2 * g
        for k, sel, out, sum_ in zip(
            hits.tolist(),
            table[hits].tolist(),
            found[hits, 1 : 1 + width].tolist(),
            sums[hits].tolist(),
            strict=True,
        ):
            results[k] = self._result([sel[j] for j in out], *sum_)
        return results

    def _table(self, ranks: Sequence[tuple[int, ...]] | np.ndarray) -> np.ndarray:
        """The stop-table rows of bundles given by their candidates' positions (one
        length): the fixed stops, then each candidate's pick-up and drop-off."""
        nf, g = len(self.fixed), len(ranks[0])
        table = np.empty((len(ranks), nf + 2 * g), dtype=np.int64)
        table[:, :nf] = np.arange(nf)
        if g:
            slots = nf + 2 * np.array(ranks, dtype=np.int64).reshape(len(ranks), g)
            table[:, nf::2] = slots
            table[:, nf + 1 :: 2] = slots + 1
        return table

    def relaxed_out(self, ranks: np.ndarray) -> np.ndarray:
        """Per bundle (as in :meth:`best_ranked`) whether the relaxed test of
        :mod:`~prebook_sumo.planning.bundle_bounds` proves it and every superset
        infeasible; all ``False`` where the legs do not allow the test."""
        if not self.metric or len(ranks) == 0:
            return np.zeros(len(ranks), dtype=np.bool_)
        a = self.args
        ok = relaxed_many(
            self._table(ranks), a[0], self.fmin, a[3], a[4], a[5], a[6], a[7], a[8], a[9], a[10],
            a[11], a[12], a[13], a[15], a[19], a[20],
        )  # fmt: skip
        return ~ok

    def _result(
        self, rows: Sequence[int], cost: float, dist: float, end: float
    ) -> tuple[Schedule, Evaluation]:
        """The schedule of stop rows ``rows`` and its :func:`evaluate` result, made from
        the kernel's sums: the kernel adds the same terms in the same order as
        ``evaluate``, so this is its result bit for bit (``tests/test_kernel.py`` and
        ``tests/test_recorded_batches.py`` compare whole pools with the Python search's,
        whose evaluations are ``evaluate``'s) without walking the schedule again: that
        second walk was a sixth of the bundle building."""
        stops, drop_of = self.stops, self.drop_of
        schedule = tuple(stops[j] for j in rows)
        served = tuple(r for r in (drop_of[j] for j in rows) if r is not None)
        position = schedule[-1].position if schedule else self.vehicle.position
        objective = cost - self.params.penalty * len(served)
        return schedule, Evaluation(True, "", objective, dist, end, position, (), served)

    def best(self, add: Sequence[TripSpec]) -> tuple[Schedule, Evaluation] | None:
        sel = self.fixed_sel + [k for t in add for k in (self.slot[t.id], self.slot[t.id] + 1)]
        if len(sel) > MAX_STOPS:
            v, f, t, o, p = self.vehicle, self.fixed, self.trips, self.oracle, self.params
            return self.reference(v, f, add, t, o, p)
        cost, out, dist, end = order_search_sel(np.array(sel, dtype=np.int64), *self.args, math.inf)
        found = _order_of(out)
        if found is None:
            return None
        return self._result([sel[k] for k in found], cost, dist, end)


def never_sets(ids: Sequence[RequestId], never: np.ndarray) -> dict[RequestId, frozenset[RequestId]]:
    """Rows of a :meth:`VehicleSearch.bounds` matrix as sets of ids."""
    return {r: frozenset(ids[k] for k in np.flatnonzero(never[i]).tolist()) for i, r in enumerate(ids)}
