"""Travel-time, distance and route oracle over a SUMO network.

Planners ask thousands of "how long from here to there" questions per batch, so SUMO's
own router (``simulation.findRoute``, ~1 ms) and sumolib (~20-185 ms) are far too slow.
Instead the net is read once with sumolib into an edge graph whose arcs carry the
junction-internal lane times (a plain length/speed graph underestimates SUMO's times by
~20 %), and scipy's Dijkstra fills rows of an edge-to-edge matrix. Small nets are
precomputed whole; big nets compute rows on first use and cache them.

A network position is an edge and an offset on it. The time from ``(e1, x1)`` to
``(e2, x2)`` is: the rest of ``e1``, the fastest edge sequence from the end of ``e1`` to
the start of ``e2`` (internal lanes included), and ``x2`` metres into ``e2``; if both lie
on one edge with ``x2 >= x1`` the vehicle just drives on. Free-flow times are multiplied
by a travel-time factor of the time of day (a constant or an hourly table), or, with
background traffic, replaced by SUMO's measured edge times (:meth:`SumoNetwork.set_live_edge_times`;
the one mutable part of the oracle, changed by the co-simulation between batches).

This module reads the net with sumolib only (through :mod:`prebook_sumo.network.edge_graph`,
which also computes the shortest-time trees): no libsumo, so planners and their tests can
use it without a running simulation. The hourly factors live in
:mod:`prebook_sumo.network.factors` (re-exported here).
"""

from __future__ import annotations

import contextlib
import copy
import math
from collections.abc import Iterable, Iterator, Sequence
from pathlib import Path
from typing import Protocol

import numpy as np
import scipy.sparse as sp
from scipy.sparse import csgraph

from prebook_sumo.errors import NetworkError
from prebook_sumo.model import EdgeId, Position
from prebook_sumo.network.edge_graph import (
    MINOR_LINK_PENALTY,
    MINOR_LINK_STATES,
    VEHICLE_CLASS,
    Row,
    edge_speed,
    read_passenger_edges,
    shortest_rows,
    turn_arcs,
)
from prebook_sumo.network.factors import TravelTimeFactors, read_travel_time_factors
from prebook_sumo.network.leg_matrices import leg_matrices
from prebook_sumo.network.row_cache import RowStore

__all__ = [
    "FULL_MATRIX_MAX_EDGES",
    "MINOR_LINK_PENALTY",
    "MINOR_LINK_STATES",
    "VEHICLE_CLASS",
    "NetworkOracle",
    "SumoNetwork",
    "TravelTimeFactors",
    "read_travel_time_factors",
]

FULL_MATRIX_MAX_EDGES = 4000


class NetworkOracle(Protocol):
    """What planners need of a road network. ``t`` is the departure time [s of day]."""

    def travel_time(self, a: Position, b: Position, t: float = 0.0) -> float: ...

    def distance(self, a: Position, b: Position) -> float: ...


class SumoNetwork:
    """The oracle for a SUMO ``.net.xml``: edges usable by passenger cars and the
    turn-aware fastest paths between them (free flow times a :class:`TravelTimeFactors`).
    """

    def __init__(
        self,
        net_file: Path,
        factors: TravelTimeFactors | None = None,
        *,
        precompute: bool | None = None,
        minor_link_penalty: float = MINOR_LINK_PENALTY,
        leg_overhead: float = 0.0,
    ) -> None:
        net_file = Path(net_file)
        net, edges = read_passenger_edges(net_file)
        self.net_file = net_file
        self.factors = factors or TravelTimeFactors.constant(1.0)
        self.leg_overhead = leg_overhead
        self.edge_ids: tuple[EdgeId, ...] = tuple(e.getID() for e in edges)
        self.index = {eid: i for i, eid in enumerate(self.edge_ids)}
        self.length = np.array([e.getLength() for e in edges], dtype=np.float64)
        self.speed = np.array([edge_speed(e) for e in edges], dtype=np.float64)
        self.free_time = self.length / self.speed
        self.edge_from_node = tuple(e.getFromNode().getID() for e in edges)
        self.edge_to_node = tuple(e.getToNode().getID() for e in edges)
        self.edge_to_signal = np.array([e.getToNode().getType() == "traffic_light" for e in edges])
        self.edge_shape_xy = tuple(e.getShape() for e in edges)
        rows, cols, times, dists = [], [], [], []
        best = turn_arcs(net, edges, self.index, self.free_time, self.length, minor_link_penalty)
        for (i, j), (t, d) in best.items():
            rows.append(i)
            cols.append(j)
            times.append(t)
            dists.append(d)
        n = len(edges)
        # an arc's time = its fixed junction part + the time of its target edge, which
        # set_live_edge_times may replace
        self._arc_src = np.array(rows, dtype=np.int64)
        self._arc_dst = np.array(cols, dtype=np.int64)
        self._arc_fixed = np.array(times, dtype=np.float64) - self.free_time[self._arc_dst]
        self.arc_of = {(i, j): k for k, (i, j) in enumerate(zip(rows, cols, strict=True))}
        self.edge_time = self.free_time.copy()
        # learned spread (set_learned_edge_times): variance of each edge's time and the
        # z of the quantile the planners see; z = 0 or no variance: plain expected times
        self.edge_var = np.zeros(n)
        self._has_var = False
        self.z = 0.0
        # z of the detour limit (network.learned_detour_quantile): 0 = the planners' z
        self.detour_z = 0.0
        self._spread_on = True
        self._eff_speed = self.speed.copy()
        # the part of each edge's time spent waiting at its end (learned times only):
        # a drive that starts mid-edge still waits there, one that stops mid-edge does not
        self.edge_wait = np.zeros(n)
        self._run_speed = self._eff_speed
        self._g_time = sp.csr_matrix((times, (rows, cols)), shape=(n, n))
        self._g_dist = sp.csr_matrix((dists, (rows, cols)), shape=(n, n))
        self._successors = [
            self._g_time.indices[self._g_time.indptr[i] : self._g_time.indptr[i + 1]] for i in range(n)
        ]
        _, labels = csgraph.connected_components(self._g_time, directed=True, connection="strong")
        if labels.max() > 0:
            biggest = np.bincount(labels).argmax()
            outside = [self.edge_ids[k] for k in np.nonzero(labels != biggest)[0][:5]]
            raise NetworkError(
                f"network file {net_file}: {int((labels != biggest).sum())} passenger edges lie outside the "
                f"largest strongly connected component (e.g. {', '.join(outside)}), so some trips would "
                "be impossible; rebuild it with `prebook-sumo build-net`, which keeps only that component"
            )
        self._rows: dict[int, Row] = {}
        self._loop: dict[int, tuple[float, float, int]] = {}
        self._store: RowStore | None = None
        if precompute is None:
            precompute = n <= FULL_MATRIX_MAX_EDGES
        if precompute:
            self.warm(range(n))

    # -- queries ---------------------------------------------------------------------
    def travel_time(self, a: Position, b: Position, t: float = 0.0) -> float:
        """Expected driving time from ``a`` (standing) to ``b`` (standing), departing at
        ``t``: free-flow time times the factor of the hour, plus ``leg_overhead`` (the
        time a standing start and a stop cost SUMO's car-following model)."""
        if a == b:
            return 0.0
        return self.free_flow_time(a, b) * self.factors.at(t) + self.leg_overhead

    def with_factors(self, factors: TravelTimeFactors) -> SumoNetwork:
        """This network with other travel-time factors (e.g. one constant factor for an
        offline plan made without time-of-day times, ``operator.offline_travel_times``).

        A shallow copy: it shares the graph, edge times and the shortest-path rows computed
        so far (no recomputation), but holds its own row caches, so a later
        :meth:`set_live_edge_times` on either copy cannot leave the other with rows of edge
        times it does not have.
        """
        view = copy.copy(self)
        view.factors = factors
        view._rows = dict(self._rows)
        view._loop = dict(self._loop)
        return view

    def free_flow_time(self, a: Position, b: Position) -> float:
        """Driving time on the current edge times, without the hourly factor (free flow
        until :meth:`set_live_edge_times` is called)."""
        return self._between(a, b)[0]

    def set_live_edge_times(self, times: np.ndarray, factor: float = 1.0) -> None:
        """Plan from now on with these edge traversal times [s] (SUMO's measured ones,
        smoothed), which already include congestion: the hourly factor becomes ``factor``
        (1, or an online correction of what the snapshots miss, see ``live_times``).

        The junction parts of the arcs (internal lanes, minor-link penalty) stay as they
        are. Cached rows are dropped and recomputed on demand. Times below free flow (a
        faster-than-limit driver) are raised to free flow.
        """
        times = np.asarray(times, dtype=np.float64)
        if times.shape != self.free_time.shape or not np.all(np.isfinite(times)):
            raise NetworkError(
                f"live edge times: expected {len(self.free_time)} finite values, got shape {times.shape}"
            )
        self.edge_time = np.maximum(times, self.free_time)
        self._eff_speed = self.length / self.edge_time
        self.edge_wait = np.zeros(len(self.edge_time))
        self._run_speed = self._eff_speed
        n = len(self.edge_ids)
        data = self._arc_fixed + self.edge_time[self._arc_dst]
        self._g_time = sp.csr_matrix((data, (self._arc_src, self._arc_dst)), shape=(n, n))
        self.factors = TravelTimeFactors.constant(factor)
        self.edge_var = np.zeros(n)
        self._has_var = False
        self._rows.clear()
        self._loop.clear()
        self.detach_row_cache()  # it holds free-flow rows only

    def set_learned_edge_times(
        self,
        mean: np.ndarray,
        var: np.ndarray,
        turn_extra: np.ndarray | None = None,
        z: float = 0.0,
        wait: np.ndarray | None = None,
    ) -> None:
        """Plan with learned edge times: ``mean`` [s] per edge (junction wait included),
        their variance ``var`` [s²], and ``turn_extra`` [s] per arc (in the order of
        :attr:`arc_of`: the extra wait of a turn over its edge's mean). A drive's time
        becomes mean + ``z`` · sd, its variance summed along the fastest mean path (edge
        times taken as independent) and pro rata on partly driven edges; so every planner
        plans on the quantile of ``z`` without knowing (``z`` = 0: on the mean).
        :meth:`expected_times` switches the spread off, for ETAs and promises. ``wait``
        [s] is the part of each mean spent at the edge's end (a red light): a drive from
        mid-edge still waits it in full, one that stops mid-edge not at all.
        """
        var = np.asarray(var, dtype=np.float64)
        if var.shape != self.free_time.shape or not np.all(np.isfinite(var)) or np.any(var < 0):
            raise NetworkError(f"learned edge variances: expected {len(self.free_time)} finite values >= 0")
        extra = np.zeros(len(self._arc_src)) if turn_extra is None else np.asarray(turn_extra, float)
        if extra.shape != self._arc_src.shape or not np.all(np.isfinite(extra)):
            raise NetworkError(f"learned turn times: expected {len(self._arc_src)} finite values")
        self.set_live_edge_times(mean)
        if wait is not None:
            wait = np.asarray(wait, dtype=np.float64)
            if wait.shape != self.free_time.shape or not np.all(np.isfinite(wait)) or np.any(wait < 0):
                raise NetworkError(f"learned waits: expected {len(self.free_time)} finite values >= 0")
            self.edge_wait = np.minimum(wait, self.edge_time - self.free_time)
            self._run_speed = self.length / (self.edge_time - self.edge_wait)
        self.edge_var = var
        self._has_var = bool(var.any())
        self.z = float(z)
        n = len(self.edge_ids)
        data = np.maximum(self._arc_fixed + extra, 0.0) + self.edge_time[self._arc_dst]
        self._g_time = sp.csr_matrix((data, (self._arc_src, self._arc_dst)), shape=(n, n))

    def set_quantile_z(self, z: float) -> None:
        """Plan from now on with ``z`` standard deviations of the learned spread on top of
        each leg's mean, the edge times unchanged. Cheap: the shortest-path rows are of the
        means (and their variances along those paths), z only scales the spread added when
        a time is asked for, so nothing is recomputed."""
        if not math.isfinite(z) or z < 0:
            raise NetworkError(f"quantile z: expected a finite value >= 0, got {z}")
        self.z = float(z)

    def set_detour_z(self, z: float) -> None:
        """Check detour limits from now on as if a ride alone drove ``z`` standard
        deviations above its mean (see :meth:`detour_margin`); 0 = the planners' z."""
        if not math.isfinite(z) or z < 0:
            raise NetworkError(f"detour z: expected a finite value >= 0, got {z}")
        self.detour_z = float(z)

    def detour_margin(self, a: Position, b: Position, t: float) -> float:
        """Seconds to take off a detour limit so that a ride alone from ``a`` to ``b``
        fits it on the detour's quantile (``detour_z``) rather than the planners' one.

        The planners check a ride's time on mean + z sd of its legs against
        (1 + max detour) x the *mean* direct time, so a ride alone on its fastest path is
        accepted when mean + z sd fits; the drive that then takes longer breaks a promise
        no re-planning can mend (there is no detour to cut). Taking (detour_z - z) sd of
        the direct leg off the limit makes that check mean + detour_z sd, for the detour
        promise alone: the pick-up window keeps the planners' z. 0 without learned spread,
        or when ``detour_z`` is not above z."""
        if not self._spread() or self.detour_z <= self.z or a == b:
            return 0.0
        with self.expected_times():
            mean = self.travel_time(a, b, t)
        sd = (self.travel_time(a, b, t) - mean) / self.z
        return (self.detour_z - self.z) * max(sd, 0.0)

    @contextlib.contextmanager
    def expected_times(self) -> Iterator[None]:
        """Within this block, times are expected (mean) times even if planners see a
        quantile: the ETAs told to customers and the direct time a detour is measured on."""
        before, self._spread_on = self._spread_on, False
        try:
            yield
        finally:
            self._spread_on = before

    def _spread(self) -> bool:
        return self._spread_on and self.z != 0.0 and self._has_var

    @property
    def plans_on_quantile(self) -> bool:
        """Whether times now include ``z`` standard deviations of learned spread: sums of
        square roots, which need not obey the triangle inequality."""
        return self._spread()

    def time_on_edge(self, edge: EdgeId, metres: float, t: float) -> float:
        """Expected time to drive ``metres`` on ``edge`` at time ``t`` (current edge
        time, hourly factor included)."""
        return metres / self._eff_speed[self._idx(edge)] * self.factors.at(t)

    def running_speed(self, edge: EdgeId, t: float = 0.0) -> float:
        """Speed of driving ``edge`` [m/s] at ``t`` without the wait at its end (the learned
        times' split of the mean; otherwise the edge's mean speed over the hourly factor):
        what a drive timed through the signal plans
        (:class:`~prebook_sumo.network.signal_plans.SignalPlans`) needs."""
        return float(self._run_speed[self._idx(edge)]) / self.factors.at(t)

    def distance(self, a: Position, b: Position) -> float:
        return self._between(a, b)[1]

    def leg_matrices(self, positions: Sequence[Position]) -> tuple[np.ndarray, np.ndarray]:
        """Free-flow times and distances between all ``positions`` (rows: from), each
        entry computed with the same floating-point operations as
        :meth:`free_flow_time` / :meth:`distance` (the compiled search relies on it; see
        :mod:`prebook_sumo.network.leg_matrices`)."""
        return leg_matrices(self, positions)

    def route(self, a: Position, b: Position) -> list[EdgeId]:
        """Edges a vehicle at ``a`` drives to reach ``b``: from ``a.edge`` to ``b.edge``."""
        i, j = self._idx(a.edge), self._idx(b.edge)
        if i == j and b.offset >= a.offset:
            return [a.edge]
        if i == j:
            _, _, via = self._loop_of(i)
            return [a.edge, *(self.edge_ids[k] for k in self._path(via, i))]
        return [self.edge_ids[k] for k in self._path(i, j)]

    @property
    def arc_src(self) -> np.ndarray:
        """Source edge index of each arc (turn) of the edge graph."""
        return self._arc_src

    @property
    def arc_fixed(self) -> np.ndarray:
        """Fixed junction time of each arc [s] (internal lanes, minor-link penalty)."""
        return self._arc_fixed

    def edge_length(self, edge: EdgeId) -> float:
        return float(self.length[self._idx(edge)])

    def edge_speed(self, edge: EdgeId) -> float:
        return float(self.speed[self._idx(edge)])

    def has_edge(self, edge: EdgeId) -> bool:
        return edge in self.index

    def use_row_cache(self, cache_dir: Path) -> None:
        """Read free-flow rows from the store of this net under ``cache_dir`` (built
        there first if missing; see :mod:`prebook_sumo.network.row_cache`)."""
        if self._has_var or not np.array_equal(self.edge_time, self.free_time):
            raise NetworkError(
                "network.row_cache holds free-flow rows; attach it before live or learned times"
            )
        label = self.net_file.name
        self._store = RowStore.open_or_build(cache_dir, self._g_time, self._g_dist, label=label)
        self._rows.clear()
        self._loop.clear()

    def detach_row_cache(self) -> None:
        """Compute rows in memory from now on (the edge times are no longer free flow)."""
        self._store = None

    def warm(self, sources: Iterable[int]) -> None:
        """Compute (and cache) the rows of the given source edge indices in one go."""
        todo = np.array(sorted({s for s in sources if s not in self._rows}), dtype=np.int64)
        for chunk in np.array_split(todo, max(1, math.ceil(len(todo) / 512))):
            if len(chunk):
                self._compute_rows(chunk)

    # -- internals -------------------------------------------------------------------
    def _idx(self, edge: EdgeId) -> int:
        try:
            return self.index[edge]
        except KeyError:
            raise NetworkError(f"edge {edge!r} is not a passenger-car edge of {self.net_file}") from None

    def _between(self, a: Position, b: Position) -> tuple[float, float]:
        t, d = self._between_mean(a, b)
        if self._spread():
            t = t + self.z * math.sqrt(max(self._var_between(a, b), 0.0))
        return t, d

    def _var_between(self, a: Position, b: Position) -> float:
        """Variance of the time from ``a`` to ``b`` (learned spreads, independent edges)."""
        i, j = self._idx(a.edge), self._idx(b.edge)
        length, ev = self.length, self.edge_var
        if i == j and b.offset >= a.offset:
            return float((b.offset - a.offset) / length[i] * ev[i])
        mid = self._loop_var(i) if i == j else float(self._row(i).var[j])  # type: ignore[index]
        return float((length[i] - a.offset) / length[i] * ev[i] + mid - ev[j] + b.offset / length[j] * ev[j])

    def _loop_var(self, i: int) -> float:
        s = self._loop_of(i)[2]
        return float(self.edge_var[s] + np.float64(self._row(s).var[i]))  # type: ignore[index]

    def _between_mean(self, a: Position, b: Position) -> tuple[float, float]:
        i, j = self._idx(a.edge), self._idx(b.edge)
        speed = self._run_speed
        if i == j and b.offset >= a.offset:
            d = b.offset - a.offset
            return d / speed[i], d
        rest_t = (self.length[i] - a.offset) / speed[i] + self.edge_wait[i]
        rest_d = self.length[i] - a.offset
        into_t = b.offset / speed[j]
        if i == j:
            lt, ld, _ = self._loop_of(i)
            # the loop ends at the end of edge i; drive back to b.offset on it
            return (
                rest_t + lt - self.edge_time[j] + into_t,
                rest_d + ld - self.length[j] + b.offset,
            )
        row = self._row(i)
        if not math.isfinite(row.time[j]):
            raise NetworkError(
                f"edge {b.edge!r} cannot be reached from {a.edge!r} in {self.net_file}; "
                "keep only the largest strongly connected component (prebook-sumo build-net does)"
            )
        return (
            rest_t + float(row.time[j]) - self.edge_time[j] + into_t,
            rest_d + float(row.dist[j]) - self.length[j] + b.offset,
        )

    def _loop_of(self, i: int) -> tuple[float, float, int]:
        """Fastest way from the end of edge ``i`` back to the end of ``i``: (time, dist,
        first successor taken)."""
        if i not in self._loop:
            best = (math.inf, math.inf, -1)
            for s in self._successors[i]:
                row = self._row(int(s))
                t = self._g_time[i, s] + float(row.time[i])
                if t < best[0]:
                    best = (t, self._g_dist[i, s] + float(row.dist[i]), int(s))
            if best[2] < 0:
                raise NetworkError(f"edge {self.edge_ids[i]!r} has no way back to itself in {self.net_file}")
            self._loop[i] = best
        return self._loop[i]

    def _path(self, i: int, j: int) -> list[int]:
        pred = self._row(i).pred
        path = [j]
        while path[-1] != i:
            p = int(pred[path[-1]])
            if p < 0:
                raise NetworkError(f"no route from {self.edge_ids[i]!r} to {self.edge_ids[j]!r}")
            path.append(p)
        return path[::-1]

    def _row(self, i: int) -> Row:
        row = self._rows.get(i)
        if row is None:
            if self._store is not None:
                row = self._rows[i] = self._store.row(i)
                return row
            self._compute_rows(np.array([i]))
            row = self._rows[i]
        return row

    def _compute_rows(self, sources: np.ndarray) -> None:
        if self._store is not None:
            self._rows.update((int(i), self._store.row(int(i))) for i in sources)
            return
        var = self.edge_var if self._has_var else None
        self._rows.update(shortest_rows(self._g_time, self._g_dist, sources, var))
