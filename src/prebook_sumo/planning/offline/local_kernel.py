"""The local insertion check of the LNS compiled with numba: the same choice, bit for bit.

:func:`~prebook_sumo.planning.offline.local_insert.candidates` is the reference: this
module walks the same candidates ``(i, j)`` with the same bounds, the same early exits and
the same floating-point operations in the same order, and keeps the smallest ``(objective
change, i, j)``, so it picks the insertion
:func:`~prebook_sumo.planning.offline.local_insert.local_best_insertion` picks; the
returned :class:`~prebook_sumo.planning.schedule.Insertion` is still built by
:func:`~prebook_sumo.planning.schedule.evaluate` on the whole schedule.

Why: on a whole Manhattan day (200 vehicles, ~140 stops each) half of a search round was
that double loop in Python. What changes is only the representation:

* a plan is a few arrays (:class:`PlanArrays`), built once per
  :class:`~prebook_sumo.planning.offline.insertion.VehiclePlan` (plans are replaced, never
  changed in place) and kept on it: per state its time, position and running sums, per
  stop its request's limits and its plan leg (time without the hourly factor, distance);
  requests are small integers, the set of shifted passengers a flag per request;
* the legs that touch the new request (every stop position to and from its origin and
  destination) are computed inside the kernel from the net's full matrix of shortest-time
  rows (:class:`NetLegs`: the row store of a big net, or all rows of a small one), with the
  operations of :meth:`~prebook_sumo.network.oracle.SumoNetwork.free_flow_time` /
  ``distance`` (as :mod:`prebook_sumo.network.leg_matrices` does). Asking the memo for them
  in Python would cost as much as the walk: on that day a check reads ~6 leg times and ~5
  distances of the new request (early exits keep the walk short), ~1.5 µs each from the
  memo, and the whole compiled check costs ~7 µs; prefilled arrays would need more, as the
  walk's reach is only known while walking;
* a leg's time is ``0`` between equal positions, else ``free * factor(hour of the
  departure) + leg_overhead``, as :class:`~prebook_sumo.planning.offline.memo.MemoOracle`
  computes it (the factor table is the network's hourly table, indexed as
  :meth:`~prebook_sumo.network.oracle.TravelTimeFactors.at` does).

:class:`FleetPositions` does the same for the other per-request cost of a round, the
travel time from every vehicle's expected position to the request's origin
(:meth:`~prebook_sumo.planning.offline.lns_ops.PlanState.nearest`).

Only a :class:`~prebook_sumo.planning.offline.memo.MemoOracle` over a
:class:`~prebook_sumo.network.oracle.SumoNetwork` without a learned spread qualifies
(:meth:`NetLegs.of`); any other oracle keeps the Python check. ``tests/test_lns_kernel.py``
compares the two on the demo net.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np
from numba import njit

from prebook_sumo.model import RequestId, ServiceParams, StopKind, TripSpec
from prebook_sumo.network.oracle import FULL_MATRIX_MAX_EDGES, NetworkOracle, SumoNetwork
from prebook_sumo.planning.offline.insertion import VehiclePlan
from prebook_sumo.planning.offline.local_insert import insertion_at
from prebook_sumo.planning.offline.memo import MemoOracle
from prebook_sumo.planning.schedule import TIME_EPS, Insertion

__all__ = ["FleetPositions", "NetLegs", "PlanArrays", "compiled_best_insertion", "compiled_choice"]

# rows of NetLegs.edges
_LENGTH, _SPEED, _WAIT, _TIME, _LOOP_T, _LOOP_D = range(6)
# rows of PlanArrays.f (indexed by state k = 0..n, or by stop k = 0..n-1)
_ST_TIME, _SUM_D, _SUM_L, _ST_X, _START, _MIN_LATEST, _LEG_T, _LEG_D, _ARRIVAL = range(9)
# rows of PlanArrays.i
_ST_E, _KIND, _SLOT, _LOAD, _LEG_SAME = range(5)


class NetLegs:
    """A network's leg arithmetic as arrays: the full matrix of shortest-time rows (time and
    distance to the end of every edge), per edge its length, running speed, wait at its end,
    time and the way around the block back onto it (found by the kernel on first use), the
    hourly factors and the leg overhead. Lives for one planner call, as its memo does."""

    def __init__(self, net: SumoNetwork, t_rows: np.ndarray, d_rows: np.ndarray) -> None:
        self.net = net
        self.t_rows, self.d_rows = t_rows, d_rows
        self.edges = np.full((6, len(net.edge_ids)), np.nan)
        self.edges[_LENGTH] = net.length
        self.edges[_SPEED] = net._run_speed
        self.edges[_WAIT] = net.edge_wait
        self.edges[_TIME] = net.edge_time
        # the turns out of each edge in SumoNetwork._loop_of's order, with its time and
        # distance: the kernel finds the way around the block of an edge when a leg needs it
        succ = net._successors
        self.arc_ptr = np.zeros(len(succ) + 1, dtype=np.int64)
        self.arc_ptr[1:] = np.cumsum([len(s) for s in succ])
        self.arc_to = np.concatenate(succ).astype(np.int64)
        src = np.repeat(np.arange(len(succ)), np.diff(self.arc_ptr))
        self.arc_td = np.array(
            [
                np.asarray(net._g_time[src, self.arc_to]).ravel(),
                np.asarray(net._g_dist[src, self.arc_to]).ravel(),
            ],
            dtype=np.float64,
        )
        self.factors = np.asarray(net.factors.hourly, dtype=np.float64)
        self.overhead = float(net.leg_overhead)
        # what every leg computation of the kernel reads (see _leg)
        self.arrays = (self.t_rows, self.d_rows, self.edges, self.arc_ptr, self.arc_to, self.arc_td)
        self._trips: dict[RequestId, tuple[np.ndarray, np.ndarray]] = {}
        self._params: tuple[ServiceParams, np.ndarray] | None = None
        # (order, edges, offsets) of every request's origin and destination, for closest_pairs
        self._ends: tuple[Sequence[RequestId], np.ndarray, np.ndarray] | None = None

    @classmethod
    def of(cls, oracle: NetworkOracle) -> NetLegs | None:
        """The legs of the network behind ``oracle``, or ``None`` where the compiled check
        does not apply: not a memo over a :class:`SumoNetwork`, times on a quantile of
        learned spreads (a square root per leg the kernel does not repeat), or a big net
        without a row store (its rows are computed on demand)."""
        net = oracle._net if isinstance(oracle, MemoOracle) else None
        if net is None or net.plans_on_quantile:
            return None
        store = net._store
        if store is not None:
            return cls(net, store.time, store.dist)
        n = len(net.edge_ids)
        if n > FULL_MATRIX_MAX_EDGES:
            return None
        net.warm(range(n))
        rows = [net._row(i) for i in range(n)]
        return cls(net, np.stack([r.time for r in rows]), np.stack([r.dist for r in rows]))

    def trip(self, trip: TripSpec) -> tuple[np.ndarray, np.ndarray]:
        """The kernel's view of a request: offsets and limits, and its two edges."""
        got = self._trips.get(trip.id)
        if got is None:
            r, index = trip.request, self.net._idx
            qi = np.array([index(r.origin.edge), index(r.destination.edge)], dtype=np.int64)
            qf = np.array(
                [
                    r.origin.offset,
                    r.destination.offset,
                    trip.earliest_pickup,
                    trip.latest_pickup,
                    trip.max_ride_time,
                ],
                dtype=np.float64,
            )
            got = self._trips[trip.id] = (qf, qi)
        return got

    def closest_pairs(
        self,
        order: Sequence[RequestId],
        trips: Mapping[RequestId, TripSpec],
        seed: int,
        ranks: np.ndarray,
        n: int,
    ) -> np.ndarray:
        """The ``n`` of ``ranks`` (positions in ``order``) whose request's origin and
        destination are closest to those of ``order[seed]``: by the distance between the
        origins plus the one between the destinations (each the network's, bit for bit),
        ties by rank; the space-related removal's rule, for the ~1,000 requests of an hour
        in one compiled call."""
        if self._ends is None or self._ends[0] is not order:
            index = self.net._idx
            req = [trips[r].request for r in order]
            e = np.array([[index(q.origin.edge), index(q.destination.edge)] for q in req], dtype=np.int64)
            x = np.array([[q.origin.offset, q.destination.offset] for q in req], dtype=np.float64)
            self._ends = (order, e, x)
        _, e, x = self._ends
        d = _pair_distances(e, x, seed, ranks, *self.arrays)
        return ranks[np.lexsort((ranks, d))[:n]]

    def params(self, params: ServiceParams) -> np.ndarray:
        """The kernel's parameters (kept for the last ``params`` asked: one per search)."""
        if self._params is None or self._params[0] is not params:
            par = [params.boarding_time, params.c_dis_per_m, params.c_vot_per_s, params.penalty, TIME_EPS]
            self._params = (params, np.array([*par, self.overhead], dtype=np.float64))
        return self._params[1]


@dataclass(frozen=True)
class PlanArrays:
    """One :class:`VehiclePlan` as the kernel reads it (rows: see the ``_`` constants).

    ``f`` / ``i``: per state ``k`` (after ``k`` stops) its departure time, running distance
    and lateness (:class:`~prebook_sumo.planning.offline.insertion.PlanSums`), position
    (edge, offset), and the load; per stop ``k`` its kind, request slot, service start, the
    smallest latest pick-up of the pick-ups from it on, and its plan leg from state ``k``
    (free time, distance, equal positions) and its arrival; column ``n`` holds the leg from
    the last stop to the end constraint (and an infinite arrival). ``slot_f`` / ``slot_i``:
    per request of the plan its earliest and latest pick-up, maximum ride time, pick-up time
    in the plan, and the indices of its pick-up (-1: on board at the start) and drop-off
    stops. ``end``: end edge (-1: none),
    end offset, latest arrival and the plan's drive to it."""

    f: np.ndarray
    i: np.ndarray
    slot_f: np.ndarray
    slot_i: np.ndarray
    end: np.ndarray

    @classmethod
    def of(
        cls, plan: VehiclePlan, trips: Mapping[RequestId, TripSpec], oracle: NetworkOracle, legs: NetLegs
    ) -> PlanArrays:
        """The plan's arrays, built on first use and kept on the plan (the running sums in
        the compiled pass, with :meth:`VehiclePlan.sums`' additions in its order)."""
        cached = plan.compiled
        if isinstance(cached, PlanArrays):
            return cached
        stops, n, index = plan.stops, len(plan.stops), legs.net.index
        slot: dict[RequestId, int] = {}
        s_f: list[tuple[float, float, float, float]] = []
        s_i: list[list[int]] = []
        for ob in plan.vehicle.onboard:
            trip = trips[ob.request_id]
            slot[ob.request_id] = len(s_f)
            s_f.append((trip.earliest_pickup, trip.latest_pickup, trip.max_ride_time, ob.pickup_time))
            s_i.append([-1, -1])
        starts = plan.starts
        kinds, slots = [], []
        for k, s in enumerate(stops):
            r = s.request_id
            if s.kind is StopKind.PICKUP:
                trip = trips[r]
                slot[r] = len(s_f)
                s_f.append((trip.earliest_pickup, trip.latest_pickup, trip.max_ride_time, starts[k]))
                s_i.append([k, -1])
                kinds.append(1)
            else:
                s_i[slot[r]][1] = k
                kinds.append(0)
            slots.append(slot[r])
        positions = [plan.vehicle.position, *(s.position for s in stops)]
        f = np.full((9, n + 1), np.nan)
        i = np.zeros((5, n + 1), dtype=np.int64)
        base = plan._base
        if base is not None and isinstance(base[2], PlanArrays):
            # the states' positions of the unchanged first ``keep`` stops, from the plan
            # this one was made from
            keep, old = base[0], base[2]
            i[_ST_E, : keep + 1] = old.i[_ST_E, : keep + 1]
            f[_ST_X, : keep + 1] = old.f[_ST_X, : keep + 1]
            i[_ST_E, keep + 1 :] = [index[p.edge] for p in positions[keep + 1 :]]
            f[_ST_X, keep + 1 :] = [p.offset for p in positions[keep + 1 :]]
        else:
            i[_ST_E] = [index[p.edge] for p in positions]
            f[_ST_X] = [p.offset for p in positions]
        i[_KIND, :n] = kinds
        i[_KIND, n] = -1
        i[_SLOT, :n] = slots
        i[_LOAD] = plan.loads
        f[_ST_TIME] = plan.states.times
        f[_START, :n] = starts
        f[_ARRIVAL, :n] = plan.arrivals
        f[_ARRIVAL, n] = math.inf
        slot_f = np.array(s_f, dtype=np.float64).reshape(-1, 4).T.copy()
        slot_i = np.array(s_i, dtype=np.int64).reshape(-1, 2).T.copy()
        pick_latest = np.full(n + 1, math.inf)
        picks = i[_KIND, :n] == 1
        pick_latest[:n][picks] = slot_f[1, i[_SLOT, :n][picks]]
        f[_MIN_LATEST] = np.minimum.accumulate(pick_latest[::-1])[::-1]
        ec = plan.vehicle.end_constraint
        end = np.array([-1.0, 0.0, 0.0, 0.0])
        if ec is not None:
            end[:3] = index[ec.position.edge], ec.position.offset, ec.latest_arrival
        end[3] = _plan_legs(f, i, slot_f, int(end[0]), end[1], *legs.arrays)
        arrays = cls(f, i, slot_f, slot_i, end)
        plan.compiled = arrays
        plan._drop_base()
        return arrays


class FleetPositions:
    """Every vehicle's states (arrival at each stop, position after it) in padded rows, for
    the nearest vehicles of a request: the travel time from each vehicle's expected position
    at the request's earliest pick-up (:meth:`VehiclePlan.expected_position`) to its origin,
    as the memo gives it, for the whole fleet in one compiled call. A row is rewritten when
    its vehicle's plan is replaced (:meth:`set`, which counts the row's version); each
    request keeps its times with the versions they are of, and a later call re-times only
    the vehicles whose plan changed since (a time is a random read of the row store)."""

    def __init__(self, n_vehicles: int) -> None:
        self.arrivals = np.full((n_vehicles, 1), math.inf)  # inf past the last stop
        self.edges = np.zeros((n_vehicles, 1), dtype=np.int64)
        self.offsets = np.zeros((n_vehicles, 1))
        self.version = np.zeros(n_vehicles, dtype=np.int64)
        self._times: dict[RequestId, tuple[np.ndarray, np.ndarray]] = {}  # (versions, times)
        # every vehicle's PlanArrays in padded rows (for best_of): f, i to n_stops + 1
        # columns, slot_f, slot_i to n_slots columns
        self.plan_f = np.zeros((n_vehicles, 9, 1))
        self.plan_i = np.zeros((n_vehicles, 5, 1), dtype=np.int64)
        self.slot_f = np.zeros((n_vehicles, 4, 1))
        self.slot_i = np.zeros((n_vehicles, 2, 1), dtype=np.int64)
        self.ends = np.zeros((n_vehicles, 4))
        self.n_stops = np.zeros(n_vehicles, dtype=np.int64)
        self.n_slots = np.zeros(n_vehicles, dtype=np.int64)

    def set(self, v: int, arrays: PlanArrays) -> None:
        """Vehicle ``v`` follows the plan of ``arrays`` from now on."""
        width = arrays.f.shape[1]
        if width > self.arrivals.shape[1]:
            grow = max(width, 2 * self.arrivals.shape[1]) - self.arrivals.shape[1]
            self.arrivals = np.pad(self.arrivals, ((0, 0), (0, grow)), constant_values=math.inf)
            self.edges = np.pad(self.edges, ((0, 0), (0, grow)))
            self.offsets = np.pad(self.offsets, ((0, 0), (0, grow)))
            self.plan_f = np.pad(self.plan_f, ((0, 0), (0, 0), (0, grow)))
            self.plan_i = np.pad(self.plan_i, ((0, 0), (0, 0), (0, grow)))
        slots = arrays.slot_f.shape[1]
        if slots > self.slot_f.shape[2]:
            grow = max(slots, 2 * self.slot_f.shape[2]) - self.slot_f.shape[2]
            self.slot_f = np.pad(self.slot_f, ((0, 0), (0, 0), (0, grow)))
            self.slot_i = np.pad(self.slot_i, ((0, 0), (0, 0), (0, grow)))
        self.arrivals[v, :width] = arrays.f[_ARRIVAL]
        self.arrivals[v, width:] = math.inf
        self.edges[v, :width] = arrays.i[_ST_E]
        self.offsets[v, :width] = arrays.f[_ST_X]
        self.plan_f[v, :, :width] = arrays.f
        self.plan_i[v, :, :width] = arrays.i
        self.slot_f[v, :, :slots] = arrays.slot_f
        self.slot_i[v, :, :slots] = arrays.slot_i
        self.ends[v] = arrays.end
        self.n_stops[v], self.n_slots[v] = width - 1, slots
        self.version[v] += 1

    def best_of(
        self, trip: TripSpec, vehicles: Sequence[int], legs: NetLegs, params: ServiceParams
    ) -> list[tuple[float, int, int] | None]:
        """:func:`compiled_choice` of ``trip`` into each of ``vehicles``' plans as last
        :meth:`set`, in one compiled call: a round asks for ~900 choices, and the call
        into the kernel and its Python wrapper took as long as the check itself."""
        qf, qi = legs.trip(trip)
        vs = np.asarray(vehicles, dtype=np.int64)
        cost, ii, jj = np.empty(len(vs)), np.empty(len(vs), dtype=np.int64), np.empty(len(vs), dtype=np.int64)
        _best_of(
            self.plan_f, self.plan_i, self.slot_f, self.slot_i, self.ends, self.n_stops, self.n_slots,
            vs, qf, qi, *legs.arrays, legs.factors, legs.params(params), params.capacity - 1, cost, ii, jj,
        )  # fmt: skip
        return [
            None if a < 0 else (c, a, b)
            for c, a, b in zip(cost.tolist(), ii.tolist(), jj.tolist(), strict=True)
        ]

    def times_to(self, trip: TripSpec, legs: NetLegs) -> np.ndarray:
        """``[travel_time(plan.expected_position(t_e), origin, t_e) for plan in plans]``
        (the request's own array, updated in place by its next call)."""
        qf, qi = legs.trip(trip)
        got = self._times.get(trip.id)
        if got is None:
            n = len(self.version)
            got = self._times[trip.id] = (np.full(n, -1, dtype=np.int64), np.empty(n))
        seen, times = got
        _fleet_times(
            self.arrivals, self.edges, self.offsets, self.version, seen, times, qi[0], qf[0],
            qf[2], *legs.arrays, legs.factors, legs.overhead,
        )  # fmt: skip
        return times


def compiled_choice(
    plan: VehiclePlan,
    trip: TripSpec,
    trips: Mapping[RequestId, TripSpec],
    oracle: NetworkOracle,
    params: ServiceParams,
    legs: NetLegs,
) -> tuple[float, int, int] | None:
    """``min(candidates(plan, trip, trips, oracle, params), default=None)``, compiled."""
    a = plan.compiled
    if not isinstance(a, PlanArrays):
        a = PlanArrays.of(plan, trips, oracle, legs)
    qf, qi = legs.trip(trip)
    cost, i, j = _best(
        a.f, a.i, a.slot_f, a.slot_i, a.end, qf, qi, *legs.arrays,
        legs.factors, legs.params(params), params.capacity - 1,
    )  # fmt: skip
    return None if i < 0 else (cost, int(i), int(j))


def compiled_best_insertion(
    plan: VehiclePlan,
    trip: TripSpec,
    trips: Mapping[RequestId, TripSpec],
    oracle: NetworkOracle,
    params: ServiceParams,
    legs: NetLegs,
) -> Insertion | None:
    """:func:`~prebook_sumo.planning.offline.local_insert.local_best_insertion`, with the
    choice made by the compiled walk (``legs`` from :meth:`NetLegs.of` of ``oracle``)."""
    best = compiled_choice(plan, trip, trips, oracle, params, legs)
    if best is None:
        return None
    _, i, j = best
    return insertion_at(plan, trip, i, j, trips, oracle, params)


@njit(cache=True)
def _leg(
    t_rows: np.ndarray,
    d_rows: np.ndarray,
    ed: np.ndarray,
    arc_ptr: np.ndarray,
    arc_to: np.ndarray,
    arc_td: np.ndarray,
    i: int,
    xa: float,
    j: int,
    xb: float,
) -> tuple[float, float]:
    """Free-flow time and distance from (edge ``i``, offset ``xa``) to (``j``, ``xb``), the
    operations of :meth:`SumoNetwork._between_mean` in their order; the way around the block
    of edge ``i`` is found on first use, as :meth:`SumoNetwork._loop_of` finds it (the first
    fastest turn out of ``i``, then the stored row back to ``i``), and kept in ``ed``."""
    if i == j and xb >= xa:
        d = xb - xa
        return d / ed[_SPEED, i], d
    rest_t = (ed[_LENGTH, i] - xa) / ed[_SPEED, i] + ed[_WAIT, i]
    rest_d = ed[_LENGTH, i] - xa
    into_t = xb / ed[_SPEED, j]
    if i == j:
        if np.isnan(ed[_LOOP_T, i]):
            best_t, best_d = math.inf, math.inf
            for k in range(arc_ptr[i], arc_ptr[i + 1]):
                s = arc_to[k]
                t = arc_td[0, k] + np.float64(t_rows[s, i])
                if t < best_t:
                    best_t, best_d = t, arc_td[1, k] + np.float64(d_rows[s, i])
            ed[_LOOP_T, i], ed[_LOOP_D, i] = best_t, best_d
        return (
            rest_t + ed[_LOOP_T, i] - ed[_TIME, j] + into_t,
            rest_d + ed[_LOOP_D, i] - ed[_LENGTH, j] + xb,
        )
    return (
        rest_t + np.float64(t_rows[i, j]) - ed[_TIME, j] + into_t,
        rest_d + np.float64(d_rows[i, j]) - ed[_LENGTH, j] + xb,
    )


@njit(cache=True)
def _time(free: float, same: bool, fac: np.ndarray, overhead: float, t: float) -> float:
    """The memo's leg time departing at ``t``: 0 between equal positions."""
    if same:
        return 0.0
    return free * fac[int(t // 3600) % 24] + overhead


@njit(cache=True)
def _plan_legs(
    f: np.ndarray,
    i: np.ndarray,
    slot_f: np.ndarray,
    end_e: int,
    end_x: float,
    t_rows: np.ndarray,
    d_rows: np.ndarray,
    ed: np.ndarray,
    arc_ptr: np.ndarray,
    arc_to: np.ndarray,
    arc_td: np.ndarray,
) -> float:
    """Fill each stop's leg from the state before it and the running sums after each
    stop (:meth:`VehiclePlan.sums`: distance, and lateness over the drop-offs, summed in
    its order); return the last stop's drive to the end constraint (0 without one)."""
    n = f.shape[1] - 1
    d, lateness = 0.0, 0.0
    f[_SUM_D, 0], f[_SUM_L, 0] = d, lateness
    end_distance = 0.0
    for k in range(n + 1):
        ae, ax = i[_ST_E, k], f[_ST_X, k]
        if k < n:
            be, bx = i[_ST_E, k + 1], f[_ST_X, k + 1]
        elif end_e >= 0:
            be, bx = end_e, end_x
        else:
            break
        f[_LEG_T, k], f[_LEG_D, k] = _leg(t_rows, d_rows, ed, arc_ptr, arc_to, arc_td, ae, ax, be, bx)
        i[_LEG_SAME, k] = 1 if (ae == be and ax == bx) else 0
        if k == n:
            end_distance = f[_LEG_D, k]
            break
        d += f[_LEG_D, k]
        if i[_KIND, k] == 0:
            lateness += f[_START, k] - slot_f[0, i[_SLOT, k]]
        f[_SUM_D, k + 1], f[_SUM_L, k + 1] = d, lateness
    return end_distance


@njit(cache=True)
def _best(
    f: np.ndarray,
    pi: np.ndarray,
    slot_f: np.ndarray,
    slot_i: np.ndarray,
    end: np.ndarray,
    qf: np.ndarray,
    qi: np.ndarray,
    t_rows: np.ndarray,
    d_rows: np.ndarray,
    ed: np.ndarray,
    arc_ptr: np.ndarray,
    arc_to: np.ndarray,
    arc_td: np.ndarray,
    fac: np.ndarray,
    par: np.ndarray,
    cap_between: int,
) -> tuple[float, int, int]:
    """The smallest ``(objective change, i, j)`` of ``candidates``; ``i = -1`` if none.

    The loops of :func:`~prebook_sumo.planning.offline.local_insert.candidates` and its
    ``_after_dropoff``, statement by statement: the prefix's pick-up times are ``ptime``
    (slot ``n_slots`` is the new request), its shifted passengers ``shifted`` (with their
    count); the walk after the new drop-off overlays both with entries stamped by the
    candidate's number, so a candidate never copies them."""
    n = f.shape[1] - 1
    o_e, d_e = qi[0], qi[1]
    o_x, d_x, t_e, latest, max_ride = qf[0], qf[1], qf[2], qf[3], qf[4]
    boarding, c_dis, c_vot, penalty, eps, overhead = par[0], par[1], par[2], par[3], par[4], par[5]
    end_e, end_x, end_latest, end_distance = int(end[0]), end[1], end[2], end[3]
    n_slots = slot_f.shape[1]
    me = n_slots
    ptime = np.empty(n_slots + 1)
    shifted = np.zeros(n_slots + 1, dtype=np.bool_)
    a_ptime = np.empty(n_slots + 1)
    a_stamp = np.full(n_slots + 1, -1, dtype=np.int64)
    s_stamp = np.full(n_slots + 1, -1, dtype=np.int64)
    s_val = np.zeros(n_slots + 1, dtype=np.bool_)
    stamp = 0
    after_pickup = t_e + boarding
    best, best_i, best_j = math.inf, -1, -1
    for i in range(n, -1, -1):
        if f[_MIN_LATEST, i] + eps < after_pickup:
            break  # the same pick-up lies after every earlier position too
        st = f[_ST_TIME, i]
        if st > latest + eps or pi[_LOAD, i] > cap_between:
            continue
        late_rider = False
        for r in range(n_slots):
            on_board = slot_i[0, r] < i <= slot_i[1, r]
            if on_board and after_pickup - slot_f[3, r] > slot_f[2, r] + eps:
                late_rider = True
                break
        if late_rider:
            continue
        se, sx = pi[_ST_E, i], f[_ST_X, i]
        free, d = _leg(t_rows, d_rows, ed, arc_ptr, arc_to, arc_td, se, sx, o_e, o_x)
        arrival = st + _time(free, se == o_e and sx == o_x, fac, overhead, st)
        p_start = t_e if t_e > arrival else arrival
        if p_start > latest + eps:
            continue  # every candidate with this i picks up this late
        for r in range(n_slots):
            shifted[r] = False
            if slot_i[0, r] < i <= slot_i[1, r]:
                ptime[r] = slot_f[3, r]
        ptime[me] = p_start
        n_shifted = 0
        t, pe, px, lat = p_start + boarding, o_e, o_x, 0.0
        for j in range(i, n + 1):
            if j > i:
                if pi[_LOAD, j] > cap_between:
                    break  # stop j-1 would carry one passenger too many
                k = j - 1  # extend the shared prefix by stop k
                ke, kx = pi[_ST_E, j], f[_ST_X, j]
                if k == i:  # from the new pick-up
                    free, dk = _leg(t_rows, d_rows, ed, arc_ptr, arc_to, arc_td, pe, px, ke, kx)
                    same = pe == ke and px == kx
                else:
                    free, dk, same = f[_LEG_T, k], f[_LEG_D, k], pi[_LEG_SAME, k] == 1
                arrival = t + _time(free, same, fac, overhead, t)
                d += dk
                r = pi[_SLOT, k]
                if pi[_KIND, k] == 1:
                    te_r = slot_f[0, r]
                    start = te_r if te_r > arrival else arrival
                    if start > slot_f[1, r] + eps:
                        break
                    ptime[r] = start
                    if start != f[_START, k] and not shifted[r]:
                        shifted[r] = True
                        n_shifted += 1
                else:
                    start = arrival
                    if start - ptime[r] > slot_f[2, r] + eps:
                        break
                    if shifted[r]:
                        shifted[r] = False
                        n_shifted -= 1
                    lat += start - slot_f[0, r]
                t, pe, px = start + boarding, ke, kx
                if t - p_start > max_ride + eps:
                    break  # the drop-off starts no earlier than t, here and for every later j
            if boarding * (1 + j - i) > max_ride + eps:
                break
            # the new drop-off before stop j, then the old stops until the times agree
            stamp += 1
            free, dd = _leg(t_rows, d_rows, ed, arc_ptr, arc_to, arc_td, pe, px, d_e, d_x)
            arrival = t + _time(free, pe == d_e and px == d_x, fac, overhead, t)
            if arrival - ptime[me] > max_ride + eps:
                continue
            d2 = d + dd
            lat2 = lat + (arrival - t_e)
            t2, qe, qx = arrival + boarding, d_e, d_x
            n2 = n_shifted
            feasible, agreed = True, False
            change_d = change_l = 0.0
            for m in range(j, n):
                if n2 == 0 and t2 == f[_ST_TIME, m] and qe == pi[_ST_E, m] and qx == f[_ST_X, m]:
                    change_d, change_l = d2 - f[_SUM_D, m], lat2 - f[_SUM_L, m]
                    agreed = True
                    break
                me_, mx = pi[_ST_E, m + 1], f[_ST_X, m + 1]
                if m == j:  # from the new drop-off
                    free, dm = _leg(t_rows, d_rows, ed, arc_ptr, arc_to, arc_td, qe, qx, me_, mx)
                    same = qe == me_ and qx == mx
                else:
                    free, dm, same = f[_LEG_T, m], f[_LEG_D, m], pi[_LEG_SAME, m] == 1
                arrival = t2 + _time(free, same, fac, overhead, t2)
                d2 += dm
                r = pi[_SLOT, m]
                if pi[_KIND, m] == 1:
                    te_r = slot_f[0, r]
                    start = te_r if te_r > arrival else arrival
                    if start > slot_f[1, r] + eps:
                        feasible = False
                        break
                    a_ptime[r] = start
                    a_stamp[r] = stamp
                    if start != f[_START, m]:
                        now = s_val[r] if s_stamp[r] == stamp else shifted[r]
                        if not now:
                            s_stamp[r], s_val[r] = stamp, True
                            n2 += 1
                else:
                    start = arrival
                    p = a_ptime[r] if a_stamp[r] == stamp else ptime[r]
                    if start - p > slot_f[2, r] + eps:
                        feasible = False
                        break
                    now = s_val[r] if s_stamp[r] == stamp else shifted[r]
                    if now:
                        s_stamp[r], s_val[r] = stamp, False
                        n2 -= 1
                    lat2 += start - slot_f[0, r]
                t2, qe, qx = start + boarding, me_, mx
            if not feasible:
                continue
            if not agreed:
                if end_e < 0:
                    change_d, change_l = d2 - f[_SUM_D, n], lat2 - f[_SUM_L, n]
                else:
                    if j == n:  # from the new drop-off
                        free, de = _leg(t_rows, d_rows, ed, arc_ptr, arc_to, arc_td, qe, qx, end_e, end_x)
                        same = qe == end_e and qx == end_x
                    else:
                        free, de, same = f[_LEG_T, n], f[_LEG_D, n], pi[_LEG_SAME, n] == 1
                    if t2 + _time(free, same, fac, overhead, t2) > end_latest + eps:
                        continue
                    change_d = d2 + de - (f[_SUM_D, n] + end_distance)
                    change_l = lat2 - f[_SUM_L, n]
            cost = c_dis * (change_d + f[_SUM_D, i]) + c_vot * (change_l + f[_SUM_L, i]) - penalty
            if cost < best or (cost == best and (i < best_i or (i == best_i and j < best_j))):
                best, best_i, best_j = cost, i, j
    return best, best_i, best_j


@njit(cache=True)
def _pair_distances(
    e: np.ndarray,
    x: np.ndarray,
    seed: int,
    ranks: np.ndarray,
    t_rows: np.ndarray,
    d_rows: np.ndarray,
    ed: np.ndarray,
    arc_ptr: np.ndarray,
    arc_to: np.ndarray,
    arc_td: np.ndarray,
) -> np.ndarray:
    """Per rank ``k``: distance(origin of ``seed``, origin of ``k``) + distance(destination
    of ``seed``, destination of ``k``), as ``SumoNetwork.distance`` computes them."""
    out = np.empty(len(ranks))
    for m in range(len(ranks)):
        k = ranks[m]
        a = _leg(t_rows, d_rows, ed, arc_ptr, arc_to, arc_td, e[seed, 0], x[seed, 0], e[k, 0], x[k, 0])[1]
        b = _leg(t_rows, d_rows, ed, arc_ptr, arc_to, arc_td, e[seed, 1], x[seed, 1], e[k, 1], x[k, 1])[1]
        out[m] = a + b
    return out


@njit(cache=True)
def _best_of(
    plan_f: np.ndarray,
    plan_i: np.ndarray,
    slot_f: np.ndarray,
    slot_i: np.ndarray,
    ends: np.ndarray,
    n_stops: np.ndarray,
    n_slots: np.ndarray,
    vehicles: np.ndarray,
    qf: np.ndarray,
    qi: np.ndarray,
    t_rows: np.ndarray,
    d_rows: np.ndarray,
    ed: np.ndarray,
    arc_ptr: np.ndarray,
    arc_to: np.ndarray,
    arc_td: np.ndarray,
    fac: np.ndarray,
    par: np.ndarray,
    cap_between: int,
    cost: np.ndarray,
    ii: np.ndarray,
    jj: np.ndarray,
) -> None:
    """:func:`_best` of the request into each of ``vehicles``' rows (their plans' arrays,
    cut to their own widths), into ``cost``, ``ii``, ``jj``."""
    for k in range(len(vehicles)):
        v = vehicles[k]
        w, m = n_stops[v] + 1, n_slots[v]
        cost[k], ii[k], jj[k] = _best(
            plan_f[v, :, :w], plan_i[v, :, :w], slot_f[v, :, :m], slot_i[v, :, :m], ends[v], qf, qi,
            t_rows, d_rows, ed, arc_ptr, arc_to, arc_td, fac, par, cap_between,
        )  # fmt: skip


@njit(cache=True)
def _fleet_times(
    arrivals: np.ndarray,
    edges: np.ndarray,
    offsets: np.ndarray,
    version: np.ndarray,
    seen: np.ndarray,
    out: np.ndarray,
    o_e: int,
    o_x: float,
    t: float,
    t_rows: np.ndarray,
    d_rows: np.ndarray,
    ed: np.ndarray,
    arc_ptr: np.ndarray,
    arc_to: np.ndarray,
    arc_td: np.ndarray,
    fac: np.ndarray,
    overhead: float,
) -> None:
    """Per row whose ``version`` is not the one ``seen`` (then updated): the position after
    the last stop arrived at by ``t`` (``bisect_right`` over the arrivals, as
    :meth:`VehiclePlan.expected_position`), and the leg time from there to the origin
    departing at ``t``, into ``out``."""
    n_rows, width = arrivals.shape
    for v in range(n_rows):
        if seen[v] == version[v]:
            continue
        seen[v] = version[v]
        lo, hi = 0, width
        while lo < hi:
            mid = (lo + hi) // 2
            if t < arrivals[v, mid]:
                hi = mid
            else:
                lo = mid + 1
        e, x = edges[v, lo], offsets[v, lo]
        free, _ = _leg(t_rows, d_rows, ed, arc_ptr, arc_to, arc_td, e, x, o_e, o_x)
        out[v] = _time(free, e == o_e and x == o_x, fac, overhead, t)
