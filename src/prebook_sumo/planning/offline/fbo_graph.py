"""FBO's nodes and edges: vehicle-independent bundles (with optional later starts) and the
connection graph between them (see :mod:`prebook_sumo.planning.offline.fbo`).

**Later starts** (``start_step``). A bundle evaluated from its first pick-up's ``t_e``
can only be reached by a vehicle that is there by ``t_e``, although the pick-up may
happen until ``t_e + max_wait``. With a ``start_step`` each bundle also gets a *start
copy* at ``t_e + k · start_step`` (k = 1, 2, ... up to the first pick-up's latest time)
whose schedule, evaluated from a vehicle standing there at that time, is feasible; its
``φ`` and ``t^end`` are those of that evaluation. A copy with start ``s_k`` is entered by
the edges that arrive in ``(s_{k-1}, s_k]`` (``s_{k-1}``: the previous feasible copy's
start, ``-inf`` for ``t_e``'s own node), so every predecessor reaches at most one copy and
the copies of one bundle share its requests (the ILP uses at most one). A vehicle that
arrives at ``a <= s_k`` starts at ``max(a, t_e)``, i.e. no later than planned: with
travel times that do not fall with a later departure the bundle ends no later and costs
no more than planned, so the plan stays feasible and its true objective is at most the
ILP's. (Hourly factors can break that at an hour boundary; the planner re-evaluates each
fixed bundle from the vehicle's true state and drops it if it became infeasible.)

**Speed.** :func:`connection_edges` asks for each tail's legs once per distinct origin
instead of once per bundle and does the comparisons with numpy. On a
:class:`~prebook_sumo.network.oracle.SumoNetwork` a tail's legs to all origins are one
compiled row (:class:`~prebook_sumo.network.leg_matrices.LegTargets`); other oracles are
asked leg by leg, and ``memo`` carries their answers from one window to the next
(consecutive windows share two of three batches and most vehicle states). The edges,
their order and their costs are those of the plain double loop (tested).
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field

import numpy as np

from prebook_sumo.model import Position, RequestId, ServiceParams, TripSpec, VehicleState
from prebook_sumo.network.leg_matrices import LegTargets
from prebook_sumo.network.oracle import NetworkOracle, SumoNetwork
from prebook_sumo.planning.best_order import VIRTUAL_VEHICLE_ID
from prebook_sumo.planning.bundles import grow_bundles
from prebook_sumo.planning.offline.common import sort_key
from prebook_sumo.planning.schedule import TIME_EPS, Schedule, evaluate


@dataclass(frozen=True, slots=True)
class Bundle:
    """A vehicle-independent request bundle (or a later start copy of one): a node of
    the connection graph."""

    requests: frozenset[RequestId]
    stops: Schedule
    objective: float  # φ [€], from a vehicle standing at the first stop at ``start``
    origin: Position
    destination: Position
    start: float  # planned start at the first pick-up (its t_e, or later for a copy) [s]
    end: float  # planned end: departure after the last stop [s]
    batch: int
    after: float = -math.inf  # edges arriving at or before this enter an earlier copy [s]


@dataclass(frozen=True, slots=True)
class EndState:
    """Where and when a vehicle is free for its next bundle (a graph's vehicle node)."""

    vehicle: str
    position: Position
    time: float


@dataclass(frozen=True, slots=True)
class Edge:
    """``tail`` is an :class:`EndState` index (``from_vehicle``) or a bundle index."""

    tail: int
    head: int
    from_vehicle: bool
    cost: float  # [€]


def make_batches(trips: Sequence[TripSpec], size: int) -> list[list[TripSpec]]:
    """Requests sorted by ``t_e`` cut into consecutive batches of at most ``size``."""
    if size < 1:
        raise ValueError(f"batch size must be >= 1, got {size}")
    order = sorted(trips, key=sort_key)
    return [order[k : k + size] for k in range(0, len(order), size)]


def batch_bundles(
    batch: Sequence[TripSpec],
    batch_index: int,
    trips: Mapping[RequestId, TripSpec],
    oracle: NetworkOracle,
    params: ServiceParams,
    *,
    max_grade: int,
    max_bundles: int | None,
    start_step: float | None = None,
) -> list[Bundle]:
    """All feasible bundles of one batch, in a fixed order; with ``start_step`` also
    their later start copies (module docstring)."""
    if start_step is not None and not start_step > 0:
        raise ValueError(f"start_step must be > 0, got {start_step}")
    pool = grow_bundles(
        None, (), list(batch), trips, oracle, params, max_grade=max_grade, max_bundles=max_bundles
    )
    out = []
    for ids, (stops, ev) in pool.items():
        if not ids:
            continue
        first = trips[stops[0].request_id]
        origin, destination = stops[0].position, stops[-1].position
        out.append(
            Bundle(
                ids, stops, ev.objective, origin, destination, first.earliest_pickup, ev.end_time, batch_index
            )
        )
        if start_step is None:
            continue
        after = first.earliest_pickup
        k = 1
        while (s := first.earliest_pickup + k * start_step) <= first.latest_pickup + TIME_EPS:
            late = evaluate(VehicleState(VIRTUAL_VEHICLE_ID, origin, s), stops, trips, oracle, params)
            if late.feasible:
                out.append(
                    Bundle(
                        ids, stops, late.objective, origin, destination, s, late.end_time, batch_index, after
                    )
                )
                after = s
            k += 1
    out.sort(key=lambda b: (b.start, len(b.requests), sorted(b.requests)))
    return out


@dataclass
class EdgeMemo:
    """Oracle answers of the previous window, reused by the next one (see the module
    docstring); only the entries a window used are kept for the next."""

    arrival: dict[tuple[Position, float, Position], float] = field(default_factory=dict)
    distance: dict[tuple[Position, Position], float] = field(default_factory=dict)


def connection_edges(
    states: Sequence[EndState],
    bundles: Sequence[Bundle],
    oracle: NetworkOracle,
    params: ServiceParams,
    *,
    max_in_edges: int | None = None,
    memo: EdgeMemo | None = None,
    prune: bool = False,
) -> list[Edge]:
    """The edges of the connection graph between vehicle nodes and bundle nodes.

    ``m -> n`` exists if a vehicle free at ``m``'s end reaches ``n``'s origin in
    ``(n.after, n.start]`` (for a bundle tail: ``m`` also ends by ``n``'s start and shares
    no request with it); cost ``c_dis · dist + φ_n``. Per head, vehicle edges come first
    (in state order), then bundle edges (in bundle order).

    ``max_in_edges``: keep only this many cheapest edges from vehicles and this many from
    bundles into each bundle (``None``: all).
    A cap can lose optimality; it keeps windows of thousands of bundles solvable.

    ``prune``: no edges leave a bundle node that no edge (before the cap) enters; such a
    node can never be on a path, and start copies make many of them.
    """
    if not bundles:
        return []
    memo = memo if memo is not None else EdgeMemo()
    used = EdgeMemo()
    c = params.c_dis_per_m
    origin_index: dict[Position, int] = {}
    o_of = np.array([origin_index.setdefault(b.origin, len(origin_index)) for b in bundles], dtype=np.int64)
    origins = list(origin_index)
    start = np.array([b.start for b in bundles]) + TIME_EPS
    after = np.array([b.after for b in bundles]) + TIME_EPS
    latest_at = np.full(len(origins), -math.inf)  # latest planned start per origin
    np.maximum.at(latest_at, o_of, start)
    phi = np.array([b.objective for b in bundles])

    net = oracle if isinstance(oracle, SumoNetwork) else None
    legs_to = LegTargets(net, origins) if net is not None else None

    def arrivals(pos: Position, t: float) -> tuple[np.ndarray, np.ndarray]:
        """Arrival time and distance from ``pos`` (free at ``t``) to each origin that some
        bundle there could still use (``inf`` for the others)."""
        live = latest_at >= t
        if net is not None and legs_to is not None:
            # one compiled row instead of a look-up per origin; the same operations as
            # SumoNetwork.travel_time (0 to the own position, else free x factor + overhead)
            free, to = legs_to.rows([pos])
            leg = free[0] * net.factors.at(t) + net.leg_overhead
            own = origin_index.get(pos)
            if own is not None:
                leg[own] = 0.0
            return np.where(live, t + leg, math.inf), np.where(live, to[0], 0.0)
        arr = np.full(len(origins), math.inf)
        dist = np.zeros(len(origins))
        for u in np.nonzero(live)[0]:
            o = origins[u]
            key = (pos, t, o)
            a = memo.arrival.get(key)
            if a is None:
                a = t + oracle.travel_time(pos, o, t)
            used.arrival[key] = a
            d = memo.distance.get((pos, o))
            if d is None:
                d = oracle.distance(pos, o)
            used.distance[(pos, o)] = d
            arr[u], dist[u] = a, d
        return arr, dist

    n_b = len(bundles)
    # vehicle -> bundle: arrival must fall in (after, start]
    v_edges: list[tuple[np.ndarray, np.ndarray, np.ndarray]] = []
    reached = np.zeros(n_b, dtype=bool)
    for k, s in enumerate(states):
        arr, dist = arrivals(s.position, s.time)
        a = arr[o_of]
        heads = np.nonzero((a <= start) & (a > after))[0]
        reached[heads] = True
        v_edges.append((np.full(len(heads), k), heads, c * dist[o_of[heads]] + phi[heads]))
    # bundle -> bundle: also the tail ends by the head's start, and no request in common
    req_index: dict[RequestId, int] = {}
    pairs = [(m, req_index.setdefault(r, len(req_index))) for m, b in enumerate(bundles) for r in b.requests]
    incidence = np.zeros((n_b, len(req_index)), dtype=np.float32)
    rows, cols = zip(*pairs, strict=True)
    incidence[list(rows), list(cols)] = 1.0
    end = np.array([b.end for b in bundles])
    b_edges: list[tuple[np.ndarray, np.ndarray, np.ndarray]] = []
    # in order of start: a tail's in-edges all come from bundles that start earlier
    for m in np.argsort(start, kind="stable"):
        b = bundles[m]
        candidates = end[m] <= start
        if (prune and not reached[m]) or not candidates.any():
            continue
        arr, dist = arrivals(b.destination, b.end)
        a = arr[o_of]
        ok = candidates & (a <= start) & (a > after) & ((incidence @ incidence[m]) < 0.5)
        ok[m] = False
        heads = np.nonzero(ok)[0]
        reached[heads] = True
        b_edges.append((np.full(len(heads), m), heads, c * dist[o_of[heads]] + phi[heads]))
    memo.arrival, memo.distance = used.arrival, used.distance
    size = np.array([-len(b.requests) for b in bundles])
    tv, hv, cv = _concat(v_edges)
    tb, hb, cb = _concat(b_edges)
    pos_v = _positions(tv, hv, cv, np.zeros(len(tv), np.int64), n_b, max_in_edges)
    pos_b = _positions(tb, hb, cb, size[tb], n_b, max_in_edges)
    tail = np.concatenate([tv, tb])
    head = np.concatenate([hv, hb])
    cost = np.concatenate([cv, cb])
    src = np.concatenate([np.zeros(len(tv), np.int64), np.ones(len(tb), np.int64)])
    pos = np.concatenate([pos_v, pos_b])
    keep = pos >= 0
    order = np.nonzero(keep)[0][np.lexsort((pos[keep], src[keep], head[keep]))]
    return [Edge(int(tail[i]), int(head[i]), not src[i], float(cost[i])) for i in order]


def _concat(
    parts: list[tuple[np.ndarray, np.ndarray, np.ndarray]],
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    if not parts:
        return np.zeros(0, np.int64), np.zeros(0, np.int64), np.zeros(0)
    return (
        np.concatenate([p[0] for p in parts]).astype(np.int64),
        np.concatenate([p[1] for p in parts]).astype(np.int64),
        np.concatenate([p[2] for p in parts]),
    )


def _positions(
    tail: np.ndarray, head: np.ndarray, cost: np.ndarray, tie: np.ndarray, n_heads: int, cap: int | None
) -> np.ndarray:
    """Each edge's place among the edges into its head, ``-1`` if the cap drops it.

    A head with at most ``cap`` edges keeps them in tail order; one with more keeps its
    ``cap`` cheapest (ties: ``tie``, then tail), in that order: the cheapest predecessors
    are kept, as :func:`_cheapest` does.
    """
    pos = np.full(len(tail), -1, dtype=np.int64)
    if not len(tail):
        return pos
    count = np.bincount(head, minlength=n_heads)
    by_tail = np.lexsort((tail, head))
    first = np.concatenate([[0], np.cumsum(count)[:-1]])
    rank = np.arange(len(tail)) - first[head[by_tail]]
    pos[by_tail] = rank
    if cap is None:
        return pos
    over = count[head] > cap
    if over.any():
        idx = np.nonzero(over)[0]
        by_key = idx[np.lexsort((tail[idx], tie[idx], cost[idx], head[idx]))]
        sub_count = np.bincount(head[idx], minlength=n_heads)
        sub_first = np.concatenate([[0], np.cumsum(sub_count)[:-1]])
        key_rank = np.arange(len(by_key)) - sub_first[head[by_key]]
        pos[by_key] = np.where(key_rank < cap, key_rank, -1)
    return pos
