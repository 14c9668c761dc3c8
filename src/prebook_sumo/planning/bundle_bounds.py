"""Lower-bound tests that rule out bundles before their stop-order search (compiled).

Why: with pre-bookings in the future, a vehicle's bundle family is not downward closed
(see :mod:`prebook_sumo.planning.bundles`), so :func:`~prebook_sumo.planning.bundles.grow_bundles`
tries every candidate on top of every feasible bundle, and almost all of those tries are
infeasible: on the demo hour at 50 % pre-booked, 3.5 million of 3.7 million searches
found nothing. This module proves most of them infeasible from a pair of requests alone,
for the cost of one small table per vehicle and batch.

**The relaxation.** For a vehicle and a set of requests, replace every travel time by its
lower bound ``free · f_min + overhead`` (``f_min``: the smallest hourly factor between
the vehicle's time and the last deadline, see ``compiled._smallest_factor``; 0 between
equal positions) and the ride limit by two weaker ones: a drop-off deadline ``latest
pick-up + max ride`` and a ride *without waiting* (the legs and boardings between the
request's pick-up and drop-off along the stops considered) of at most ``max ride``. If
some feasible schedule of the vehicle serves the requests (with any other stops in
between), then the order its stops of these requests take passes the relaxed test:
by the triangle inequality and ``f_min``, every relaxed arrival is at or before the real
one (waiting for ``t_e`` keeps that order), so pick-ups and drop-offs meet their limits
earlier still; and the real ride of a request contains the wait-free legs between its
stops, each at least its lower bound. Unlike the real constraints the relaxed ones are
monotone, which is why they hold for pairs even where downward closure does not.

The test runs on the vehicle's fixed stops (passengers on board: their real ride limit,
a deadline; pinned pre-bookings) plus one or two candidates, by a small depth-first
search over their orders. A pair for which no order passes, or a single request, can be
in no feasible bundle of this vehicle: skipping the search of such a bundle
changes nothing, the search would have found no order. The test assumes travel times
``free · f(hour) + overhead`` with ``free`` obeying the triangle inequality, as the
compiled search's leg matrices do unless the oracle plans on a quantile of learned times
(:attr:`~prebook_sumo.planning.kernel.BatchLegs.metric`); ``MARGIN`` absorbs rounding.
"""

from __future__ import annotations

import numpy as np
from numba import njit

__all__ = ["MARGIN", "NODE_BUDGET", "pair_table", "relaxed_feasible", "relaxed_many"]

MARGIN = 1e-3
"""Seconds a relaxed time must exceed its limit by before a bundle is ruled out."""

NODE_BUDGET = 4000
"""Steps a relaxed search may take; past them it gives up and rules nothing out."""


@njit(cache=True)
def _lb(free: np.ndarray, fmin: float, overhead: float, a: int, b: int) -> float:
    if a == b:
        return 0.0
    return free[a, b] * fmin + overhead


@njit(cache=True)
def relaxed_feasible(
    rows: np.ndarray,
    free: np.ndarray,
    fmin: float,
    overhead: float,
    spos: np.ndarray,
    is_pick: np.ndarray,
    srid: np.ndarray,
    t_e: np.ndarray,
    latest: np.ndarray,
    max_ride: np.ndarray,
    ride: np.ndarray,
    has_end: bool,
    end_pos: int,
    end_latest: float,
    boarding: float,
    vpos: int,
    vtime: float,
) -> bool:
    """Whether some order of the stop-table ``rows`` passes the relaxed test (module
    docstring), by depth-first search; ``True`` also when the search exceeds
    :data:`NODE_BUDGET` (nothing proven). A drop-off whose request is on board
    (``ride`` not NaN) has its real ride limit, a deadline; any other drop-off's pick-up
    is the row before it and must come first. ``latest`` / ``max_ride`` include ``eps``."""
    n = rows.shape[0]
    pos = np.empty(n + 1, dtype=np.int64)
    t = np.empty(n + 1)
    u = np.empty(n + 1)  # the wait-free clock: legs and boardings only
    nxt = np.zeros(n + 1, dtype=np.int64)  # next row index to try at each depth
    taken = np.zeros(n + 1, dtype=np.int64)
    used = np.zeros(n, dtype=np.bool_)
    u_pick = np.zeros(n)
    pos[0], t[0], u[0] = vpos, vtime, 0.0
    d = 0
    nodes = 0
    while d >= 0:
        if d == n:
            if not has_end or t[d] + _lb(free, fmin, overhead, pos[d], end_pos) <= end_latest + MARGIN:
                return True
            d -= 1
            used[taken[d]] = False
            continue
        k = nxt[d]
        if k >= n:
            nxt[d] = 0
            d -= 1
            if d >= 0:
                used[taken[d]] = False
            continue
        nxt[d] = k + 1
        if used[k]:
            continue
        s = rows[k]
        onboard = not np.isnan(ride[srid[s]])
        pick_k = -1
        if not is_pick[s] and not onboard:
            for q in range(n):
                if rows[q] == s - 1:
                    pick_k = q
            if pick_k >= 0 and not used[pick_k]:
                continue
        nodes += 1
        if nodes > NODE_BUDGET:
            return True
        leg = _lb(free, fmin, overhead, pos[d], spos[s])
        arr = t[d] + leg
        uu = u[d] + leg
        if is_pick[s]:
            start = arr if arr > t_e[s] else t_e[s]
            if start > latest[s] + MARGIN:
                continue
            u_pick[k] = uu
        else:
            start = arr
            if onboard:
                if arr - ride[srid[s]] > max_ride[s] + MARGIN:
                    continue
            else:
                if arr > latest[s] + max_ride[s] + MARGIN:
                    continue
                if pick_k >= 0 and uu - u_pick[pick_k] > max_ride[s] + MARGIN:
                    continue
        used[k] = True
        taken[d] = k
        pos[d + 1] = spos[s]
        t[d + 1] = start + boarding
        u[d + 1] = uu + boarding
        d += 1
        nxt[d] = 0
    return False


@njit(cache=True)
def pair_table(
    n_fixed: int,
    n_cand: int,
    free: np.ndarray,
    fmin: float,
    overhead: float,
    spos: np.ndarray,
    is_pick: np.ndarray,
    srid: np.ndarray,
    t_e: np.ndarray,
    latest: np.ndarray,
    max_ride: np.ndarray,
    ride: np.ndarray,
    has_end: bool,
    end_pos: int,
    end_latest: float,
    boarding: float,
    vpos: int,
    vtime: float,
) -> tuple[np.ndarray, np.ndarray]:
    """``(single, pair)`` for a vehicle's stop table (its ``n_fixed`` fixed stops first,
    then candidate ``a``'s pick-up and drop-off at rows ``n_fixed + 2a``, ``+ 1``):
    ``single[a]`` False if the fixed stops and ``a`` fail the relaxed test in every
    order, ``pair[a, b]`` False if the fixed stops, ``a`` and ``b`` do."""
    single = np.zeros(n_cand, dtype=np.bool_)
    pair = np.zeros((n_cand, n_cand), dtype=np.bool_)
    rows = np.empty(n_fixed + 4, dtype=np.int64)
    for k in range(n_fixed):
        rows[k] = k
    args = (free, fmin, overhead, spos, is_pick, srid, t_e, latest, max_ride, ride, has_end, end_pos,
            end_latest, boarding, vpos, vtime)  # fmt: skip
    for a in range(n_cand):
        rows[n_fixed] = n_fixed + 2 * a
        rows[n_fixed + 1] = n_fixed + 2 * a + 1
        single[a] = relaxed_feasible(rows[: n_fixed + 2], *args)
    for a in range(n_cand):
        if not single[a]:
            continue
        rows[n_fixed] = n_fixed + 2 * a
        rows[n_fixed + 1] = n_fixed + 2 * a + 1
        for b in range(a + 1, n_cand):
            if single[b]:
                rows[n_fixed + 2] = n_fixed + 2 * b
                rows[n_fixed + 3] = n_fixed + 2 * b + 1
                ok = relaxed_feasible(rows, *args)
                pair[a, b] = ok
                pair[b, a] = ok
    return single, pair


@njit(cache=True)
def relaxed_many(
    table: np.ndarray,
    free: np.ndarray,
    fmin: float,
    overhead: float,
    spos: np.ndarray,
    is_pick: np.ndarray,
    srid: np.ndarray,
    t_e: np.ndarray,
    latest: np.ndarray,
    max_ride: np.ndarray,
    ride: np.ndarray,
    has_end: bool,
    end_pos: int,
    end_latest: float,
    boarding: float,
    vpos: int,
    vtime: float,
) -> np.ndarray:
    """:func:`relaxed_feasible` of every row of ``table`` (stop-table rows, one bundle
    each). The relaxed test is monotone: a bundle that fails it has no feasible superset,
    which :func:`~prebook_sumo.planning.bundles.grow_bundles` uses to skip the next
    grade's searches of its supersets."""
    out = np.empty(table.shape[0], dtype=np.bool_)
    for k in range(table.shape[0]):
        out[k] = relaxed_feasible(
            table[k], free, fmin, overhead, spos, is_pick, srid, t_e, latest, max_ride, ride, has_end,
            end_pos, end_latest, boarding, vpos, vtime,
        )  # fmt: skip
    return out
