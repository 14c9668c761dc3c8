"""The exact stop-order search compiled with numba, on integer ids and leg matrices.

:class:`~prebook_sumo.planning.best_order._OrderSearch` is the reference: this module does
the same depth-first search, with the same visiting order, the same pruning tests and the
same floating-point operations in the same order, so it finds the same order with the
same cost bit for bit. What changes is the representation: positions are indices into
the travel-time and distance matrices of one planning batch (:class:`BatchLegs`),
requests are small integers, the set of remaining stops is a bit mask plus a copy of
the slot layout CPython gives the reference's frozenset (it fixes the order of a sum;
emulated in :mod:`prebook_sumo.planning.set_layout`), and the ride starts are an array
(NaN: not on board). If a future CPython lays out sets differently,
``tests/test_kernel.py`` says so (it checks the emulation against the running interpreter).

Travel times follow :class:`~prebook_sumo.network.oracle.SumoNetwork`'s rule: 0 between
equal positions, else free-flow time times the factor of the departure hour plus the leg
overhead. An oracle qualifies if it offers ``leg_matrices(positions)`` (free-flow times
and distances between the positions, computed as its own ``free_flow_time`` /
``distance`` would), ``factors`` and ``leg_overhead``; others keep the pure-Python search.

Why numba: the search is a tight loop over floats and small arrays, which numba compiles
from this same Python source (no build step; ``pip install .`` just works), and the
compiled functions are cached on disk after the first run.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass

import numpy as np
from numba import njit

from prebook_sumo.model import Position, Stop, TripSpec, VehicleState
from prebook_sumo.planning.set_layout import TABLE, set_difference, set_layout, set_range

__all__ = ["MAX_STOPS", "BatchLegs", "order_search", "order_search_many", "order_search_sel", "set_layout"]

MAX_STOPS = 62
"""Stop sets larger than this (a bit mask of int64) use the Python search."""


@dataclass(frozen=True)
class BatchLegs:
    """Leg matrices between the positions one planning batch can ask about."""

    index: dict[Position, int]
    free_time: np.ndarray  # [s], (P, P) float64, without the hourly factor
    dist: np.ndarray  # [m], (P, P) float64
    factors: np.ndarray  # (24,) float64, hour of day -> travel-time factor
    overhead: float
    metric: bool = True
    """Whether ``free_time`` obeys the triangle inequality (fastest paths do; a quantile
    of learned times need not), which the bundle bounds rely on."""

    @classmethod
    def build(cls, oracle: object, positions: Iterable[Position]) -> BatchLegs | None:
        """The legs between ``positions`` (deduplicated), or ``None`` if the oracle does
        not offer matrices (see the module docstring)."""
        matrices = getattr(oracle, "leg_matrices", None)
        if matrices is None:
            return None
        index: dict[Position, int] = {}
        for p in positions:
            if p not in index:
                index[p] = len(index)
        free, dist = matrices(list(index))
        factors = np.asarray(oracle.factors.hourly, dtype=np.float64)  # type: ignore[attr-defined]
        metric = not getattr(oracle, "plans_on_quantile", False)
        return cls(index, free, dist, factors, float(oracle.leg_overhead), metric)  # type: ignore[attr-defined]

    def covers_vehicle(
        self, vehicle: VehicleState, stops: Sequence[Stop], trips: Sequence[TripSpec] = ()
    ) -> bool:
        """Whether every position a search of ``vehicle`` over ``stops`` and the stops of
        ``trips`` asks about has an index (else the caller uses the Python search)."""
        index = self.index
        end = vehicle.end_constraint
        return (
            vehicle.position in index
            and (end is None or end.position in index)
            and all(s.position in index for s in stops)
            and all(t.request.origin in index and t.request.destination in index for t in trips)
        )


@njit(cache=True)
def _tt(free: np.ndarray, fac: np.ndarray, overhead: float, a: int, b: int, t: float) -> float:
    if a == b:
        return 0.0
    return free[a, b] * fac[int(t // 3600) % 24] + overhead


@njit(cache=True)
def order_search(
    free: np.ndarray,
    dist_m: np.ndarray,
    fac: np.ndarray,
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
    capacity: int,
    boarding: float,
    c_dis: float,
    c_vot: float,
    eps: float,
    vpos: int,
    vtime: float,
    bound: float,
) -> tuple[float, np.ndarray, float, float]:
    """``_OrderSearch.run(bound)`` for a real vehicle: returns (best cost, [length,
    order...], its distance, its end time); length -1 if no order is cheaper than
    ``bound``. The distance and the end time (the last stop's departure, the vehicle's
    time if there are no stops) are summed as :func:`~prebook_sumo.planning.schedule.evaluate`
    sums them, so with the cost they make its result bit for bit (cost = c_dis·distance +
    c_vot·lateness, the objective less ``P`` per drop-off). ``ride[r]``: pick-up time
    of request ``r`` if on board at the start, else NaN (changed in place and restored).
    ``latest`` / ``max_ride`` include ``eps``.

    The recursion ``_expand`` -> ``_step`` -> ``_expand`` of the reference is unrolled
    into an explicit stack (numba cannot cache recursive functions): frame ``d`` holds
    the state after ``d`` stops and its children sorted by (arrival, stop index);
    ``_step``'s tests run when a child is taken, after its elder siblings' subtrees, as
    in the reference.
    """
    n = spos.shape[0]
    best_cost = bound
    best_order = np.full(n + 1, -1, dtype=np.int64)
    best_dist = 0.0
    best_end = vtime
    n_on = 0
    for r in range(ride.shape[0]):
        if not np.isnan(ride[r]):
            n_on += 1
    if n_on > capacity:
        return best_cost, best_order, best_dist, best_end
    depth_max = n + 1
    f_pos = np.empty(depth_max, dtype=np.int64)
    f_t = np.empty(depth_max)
    f_dist = np.empty(depth_max)
    f_late = np.empty(depth_max)
    f_rem = np.empty(depth_max, dtype=np.int64)
    f_m = np.zeros(depth_max, dtype=np.int64)
    f_c = np.zeros(depth_max, dtype=np.int64)
    f_taken = np.zeros(depth_max, dtype=np.bool_)
    f_rid = np.zeros(depth_max, dtype=np.int64)
    f_saved = np.zeros(depth_max)
    f_non = np.zeros(depth_max, dtype=np.int64)
    f_tab = np.empty((depth_max, TABLE), dtype=np.int64)
    f_state = np.zeros((depth_max, 3), dtype=np.int64)
    set_range(f_tab[0], f_state[0], n)
    k_arr = np.empty((depth_max, max(n, 1)))
    k_j = np.empty((depth_max, max(n, 1)), dtype=np.int64)
    order = np.empty(max(n, 1), dtype=np.int64)
    f_pos[0] = vpos
    f_t[0] = vtime
    f_dist[0] = 0.0
    f_late[0] = 0.0
    f_rem[0] = (np.int64(1) << n) - 1
    d = 0
    entering = True
    while d >= 0:
        if entering:  # the reference's _expand (and _complete) at frame d
            entering = False
            f_m[d] = 0
            f_c[d] = 0
            f_taken[d] = False
            pos, t, dist, late, remaining = f_pos[d], f_t[d], f_dist[d], f_late[d], f_rem[d]
            if remaining == 0:
                if n_on == 0:
                    ok = True
                    if has_end:
                        if t + _tt(free, fac, overhead, pos, end_pos, t) > end_latest + eps:
                            ok = False
                        else:
                            dist += dist_m[pos, end_pos]
                    if ok:
                        cost = c_dis * dist + c_vot * late
                        if cost < best_cost:
                            best_cost = cost
                            best_dist = dist
                            best_end = t
                            best_order[0] = d
                            for k in range(d):
                                best_order[k + 1] = order[k]
                continue
            if has_end and t + _tt(free, fac, overhead, pos, end_pos, t) > end_latest + eps:
                continue
            m = 0
            late_lb = late
            cut = False
            tab = f_tab[d]
            for slot in range(f_state[d, 0] + 1):
                j = tab[slot]
                if j < 0:
                    continue
                arr = t + _tt(free, fac, overhead, pos, spos[j], t)
                if is_pick[j]:
                    if arr > latest[j]:
                        cut = True
                        break
                    k_arr[d, m] = arr
                    k_j[d, m] = j
                    m += 1
                else:
                    late_lb += arr - t_e[j]
                    started = ride[srid[j]]
                    if not np.isnan(started):
                        if arr - started > max_ride[j]:
                            cut = True
                            break
                        k_arr[d, m] = arr
                        k_j[d, m] = j
                        m += 1
            if cut:
                continue
            if c_dis * dist + c_vot * late_lb >= best_cost:
                continue
            # insertion sort by (arrival, stop index), as Python sorts the (arr, j) tuples
            for a in range(1, m):
                xa, xj = k_arr[d, a], k_j[d, a]
                b = a - 1
                while b >= 0 and (k_arr[d, b] > xa or (k_arr[d, b] == xa and k_j[d, b] > xj)):
                    k_arr[d, b + 1] = k_arr[d, b]
                    k_j[d, b + 1] = k_j[d, b]
                    b -= 1
                k_arr[d, b + 1] = xa
                k_j[d, b + 1] = xj
            f_m[d] = m
        # back at frame d: undo the child taken last, then take the next one (_step)
        if f_taken[d]:
            ride[f_rid[d]] = f_saved[d]
            n_on = f_non[d]
            f_taken[d] = False
        if f_c[d] >= f_m[d]:
            d -= 1
            continue
        c = f_c[d]
        f_c[d] = c + 1
        i = k_j[d, c]
        arrival = k_arr[d, c]
        p = spos[i]
        r = srid[i]
        late = f_late[d]
        if is_pick[i]:
            start = arrival if arrival > t_e[i] else t_e[i]
            if start > latest[i] or n_on >= capacity:
                continue
            f_saved[d] = ride[r]
            f_non[d] = n_on
            ride[r] = start
            n_on += 1
        else:
            start = arrival
            if start - ride[r] > max_ride[i]:
                continue
            f_saved[d] = ride[r]
            f_non[d] = n_on
            ride[r] = np.nan
            n_on -= 1
            late = late + (start - t_e[i])
        f_taken[d] = True
        f_rid[d] = r
        order[d] = i
        f_pos[d + 1] = p
        f_t[d + 1] = start + boarding
        f_dist[d + 1] = f_dist[d] + dist_m[f_pos[d], p]
        f_late[d + 1] = late
        f_rem[d + 1] = f_rem[d] & ~(np.int64(1) << i)
        set_difference(f_tab[d], f_state[d], i, f_tab[d + 1], f_state[d + 1])
        d += 1
        entering = True
    return best_cost, best_order, best_dist, best_end


@njit(cache=True)
def order_search_sel(
    sel: np.ndarray,
    free: np.ndarray,
    dist_m: np.ndarray,
    fac: np.ndarray,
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
    capacity: int,
    boarding: float,
    c_dis: float,
    c_vot: float,
    eps: float,
    vpos: int,
    vtime: float,
    bound: float,
) -> tuple[float, np.ndarray, float, float]:
    """:func:`order_search` over the stops ``sel`` (in that order) of a vehicle-wide
    stop table: one table per vehicle and batch, one small index array per bundle."""
    return order_search(
        free, dist_m, fac, overhead, spos[sel], is_pick[sel], srid[sel], t_e[sel], latest[sel],
        max_ride[sel], ride.copy(), has_end, end_pos, end_latest, capacity, boarding, c_dis, c_vot,
        eps, vpos, vtime, bound,
    )  # fmt: skip


@njit(cache=True)
def order_search_many(
    sels: np.ndarray,
    lens: np.ndarray,
    free: np.ndarray,
    dist_m: np.ndarray,
    fac: np.ndarray,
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
    capacity: int,
    boarding: float,
    c_dis: float,
    c_vot: float,
    eps: float,
    vpos: int,
    vtime: float,
) -> tuple[np.ndarray, np.ndarray]:
    """:func:`order_search_sel` (bound: none) for many selections at once, row ``k`` of
    ``sels`` holding ``lens[k]`` stop indices: one call per grade of a vehicle's bundles
    instead of one per bundle (the call itself cost more than most searches). Row ``k``
    of the first result is ``[length, order...]`` as :func:`order_search` returns it, of
    the second (cost, distance, end time)."""
    m = sels.shape[0]
    out = np.full((m, sels.shape[1] + 1), -1, dtype=np.int64)
    sums = np.zeros((m, 3))
    for k in range(m):
        sel = sels[k, : lens[k]]
        cost, best, dist, end = order_search(
            free, dist_m, fac, overhead, spos[sel], is_pick[sel], srid[sel], t_e[sel], latest[sel],
            max_ride[sel], ride.copy(), has_end, end_pos, end_latest, capacity, boarding, c_dis, c_vot,
            eps, vpos, vtime, np.inf,
        )  # fmt: skip
        out[k, : best.shape[0]] = best
        sums[k, 0] = cost
        sums[k, 1] = dist
        sums[k, 2] = end
    return out, sums
