"""Forward Batch Optimization (FBO): the seed study's offline pre-booking planner.

1. **Batches.** Requests sorted by earliest pick-up ``t_e`` are cut into consecutive
   batches of at most ``N_batch^max,s`` requests.
2. **Bundles** per batch (:func:`batch_bundles`, built on
   :func:`prebook_sumo.planning.bundles.grow_bundles` with ``vehicle=None``): every feasible set of
   the batch's requests with its best *vehicle-independent* schedule, i.e. the schedule a
   vehicle standing at its first stop (a pick-up) at that request's ``t_e`` performs best.
   Bundle objective ``φ`` = that schedule's :func:`~prebook_sumo.planning.schedule.evaluate`
   objective; planned start ``t^start`` = the first request's ``t_e``; planned end
   ``t^end`` = the schedule's end (after the last alighting).
3. **Connection graph** (:func:`connection_edges`). Nodes: one per bundle ``(φ, o, d,
   t^start, t^end)``, one per vehicle ``(0, p, p, t, t)`` at its current end state, and the
   sink/source ``ν``. Edge ``m → n`` if a vehicle that has finished ``m`` reaches ``o_n``
   in time for ``n``'s planned start::

       t_m^end + tt(d_m, o_n, t_m^end) <= t_n^start

   (the seed prints the inequality the other way round; this form is the one that keeps
   ``n``'s planned times). Cost ``c_dis · dist(d_m, o_n) + φ_n``. A vehicle arriving early
   waits at the first pick-up until its ``t_e`` - exactly what ``evaluate`` does - so the
   bundle then runs with *the same timings* as on its own: a chained schedule is feasible
   and its objective is the sum of the edge costs (the audit re-checks both).
4. **ILP** (:func:`solve_window`, CP-SAT): a binary ``z`` per edge, minimise ``Σ c z``.
   The edges into and out of ``ν`` cost 0, so they are left implicit: a vehicle starts at
   most one path (``Σ_out z <= 1`` = the flow ``ν → vehicle``), a bundle is used iff one
   edge enters it (``u_n = Σ_in z <= 1``), at most ``u_n`` edges leave it (the rest of
   its flow goes to ``ν``), and each request lies in at most one used bundle. Flow
   conservation holds by construction and at most ``|V|`` paths exist because each starts
   at a distinct vehicle. Times strictly increase along edges, so there are no cycles.
5. **Rolling horizon.** Window ``j`` holds batches ``L[j..j+N_batch^c]``; after solving it
   the bundles of batch ``L[j]`` on each vehicle's path are fixed, the vehicle's end state
   becomes the last fixed bundle's (``d``, ``t^end``), and the requests of ``L[j]`` in no
   fixed bundle are rejected. The previous window's choice is the hint of the next.

Integer costs: :data:`COST_SCALE` units per euro (1 unit = 0.1 ct).

Known limits (measured, see the final report of the offline work): a bundle must start
*exactly* at its first ``t_e`` (the vehicle has to be there by then), while Insertion may
use the whole waiting window ``[t_e, t_e + max_wait]``, and a vehicle's next bundle can
only start after its previous one ended; on small, busy instances this costs FBO served
requests against Insertion even when every window is solved to optimality. Windows of
thousands of bundles are not solved to optimality by CP-SAT within seconds; then the
best solution found (at worst :func:`greedy_chains`) is used.
"""

from __future__ import annotations

import itertools
import math
import time
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

from ortools.sat.python import cp_model

from prebook_sumo.config import FboConfig
from prebook_sumo.model import Position, RequestId, ServiceParams, TripSpec, VehicleState
from prebook_sumo.network.oracle import NetworkOracle
from prebook_sumo.planning.bundles import grow_bundles
from prebook_sumo.planning.interfaces import OfflineResult
from prebook_sumo.planning.offline.common import audit, check_inputs, sort_key
from prebook_sumo.planning.schedule import TIME_EPS, Schedule

COST_SCALE = 1000
"""Integer cost units per euro in the ILP."""

TUNED_SUBSOLVERS = ("max_lp", "default_lp")
"""CP-SAT subsolvers for 2 workers (the default pair often fails to close gaps here)."""


@dataclass(frozen=True, slots=True)
class Bundle:
    """A vehicle-independent request bundle: a node of the connection graph."""

    requests: frozenset[RequestId]
    stops: Schedule
    objective: float  # φ [€]
    origin: Position
    destination: Position
    start: float  # planned start at the first pick-up (its t_e) [s]
    end: float  # planned end: departure after the last stop [s]
    batch: int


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


@dataclass(frozen=True, slots=True)
class WindowStats:
    """What a rolling-horizon window cost, for benchmarks."""

    first_batch: int
    n_bundles: int
    n_edges: int
    status: str
    solve_seconds: float
    objective: float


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
) -> list[Bundle]:
    """All feasible bundles of one batch (see the module docstring), in a fixed order."""
    pool = grow_bundles(
        None, (), list(batch), trips, oracle, params, max_grade=max_grade, max_bundles=max_bundles
    )
    out = []
    for ids, (stops, ev) in pool.items():
        if not ids:
            continue
        first = trips[stops[0].request_id]
        out.append(
            Bundle(
                requests=ids,
                stops=stops,
                objective=ev.objective,
                origin=stops[0].position,
                destination=stops[-1].position,
                start=first.earliest_pickup,
                end=ev.end_time,
                batch=batch_index,
            )
        )
    out.sort(key=lambda b: (b.start, len(b.requests), sorted(b.requests)))
    return out


def connection_edges(
    states: Sequence[EndState],
    bundles: Sequence[Bundle],
    oracle: NetworkOracle,
    params: ServiceParams,
    *,
    max_in_edges: int | None = None,
) -> list[Edge]:
    """The edges of the connection graph between vehicle nodes and bundle nodes.

    ``max_in_edges``: keep only this many cheapest edges from vehicles and this many from
    bundles into each bundle (``None``: all).
    A cap can lose optimality; it keeps windows of thousands of bundles solvable.
    """
    c = params.c_dis_per_m
    edges: list[Edge] = []
    for n, b in enumerate(bundles):
        into: list[Edge] = []
        for k, s in enumerate(states):
            if s.time + oracle.travel_time(s.position, b.origin, s.time) <= b.start + TIME_EPS:
                into.append(Edge(k, n, True, c * oracle.distance(s.position, b.origin) + b.objective))
        for m, a in enumerate(bundles):
            if m == n or a.end > b.start + TIME_EPS or a.requests & b.requests:
                continue
            if a.end + oracle.travel_time(a.destination, b.origin, a.end) <= b.start + TIME_EPS:
                into.append(Edge(m, n, False, c * oracle.distance(a.destination, b.origin) + b.objective))
        if max_in_edges is not None:
            # vehicle and bundle predecessors are capped separately: bundles that share
            # their last stop are all equally close and would crowd out every vehicle
            into = _cheapest([e for e in into if e.from_vehicle], max_in_edges, bundles) + _cheapest(
                [e for e in into if not e.from_vehicle], max_in_edges, bundles
            )
        edges.extend(into)
    return edges


def _cheapest(edges: list[Edge], k: int, bundles: Sequence[Bundle]) -> list[Edge]:
    """The ``k`` cheapest edges; among equally cheap ones from bundles, bigger tails first."""
    if len(edges) <= k:
        return edges

    def key(e: Edge) -> tuple[float, int, int]:
        return (e.cost, 0 if e.from_vehicle else -len(bundles[e.tail].requests), e.tail)

    return sorted(edges, key=key)[:k]


def greedy_chains(
    states: Sequence[EndState],
    bundles: Sequence[Bundle],
    edges: Sequence[Edge],
    start: frozenset[int] = frozenset(),
) -> frozenset[int]:
    """A quick feasible solution (edge indices): starting from the solution ``start``
    (e.g. the previous window's plan; must be valid), bundles in order of planned start,
    larger first, each appended by its cheapest edge to the end of a path if its requests
    are still free. The ILP's warm start and its fallback."""
    into: list[list[int]] = [[] for _ in bundles]
    for i, e in enumerate(edges):
        into[e.head].append(i)
    paths, _ = _paths(edges, start)
    ends = {(True, k) for k in range(len(states)) if k not in paths}
    ends |= {(False, path[-1]) for path in paths.values()}
    used: set[RequestId] = {r for path in paths.values() for n in path for r in bundles[n].requests}
    chosen: set[int] = set(start)
    order = sorted(range(len(bundles)), key=lambda n: (bundles[n].start, -len(bundles[n].requests), n))
    for n in order:
        b = bundles[n]
        if b.requests & used:
            continue
        options = [i for i in into[n] if (edges[i].from_vehicle, edges[i].tail) in ends]
        if not options:
            continue
        i = min(options, key=lambda i: (edges[i].cost, i))
        ends.discard((edges[i].from_vehicle, edges[i].tail))
        ends.add((False, n))
        used |= b.requests
        chosen.add(i)
    return frozenset(chosen)


@dataclass(frozen=True, slots=True)
class WindowSolution:
    """Per vehicle index: the bundle indices of its path, in order."""

    paths: dict[int, list[int]]
    chosen: frozenset[int]  # indices of the chosen edges
    status: str
    objective: float  # [€], of the chosen edges


def _paths(edges: Sequence[Edge], chosen: frozenset[int]) -> tuple[dict[int, list[int]], frozenset[int]]:
    """The vehicle paths a set of chosen edges forms (edges off such a path are dropped)."""
    nxt: dict[int, tuple[int, int]] = {}
    for i in chosen:
        if not edges[i].from_vehicle:
            nxt.setdefault(edges[i].tail, (edges[i].head, i))
    paths: dict[int, list[int]] = {}
    kept: set[int] = set()
    for i in sorted(chosen):
        e = edges[i]
        if e.from_vehicle and e.tail not in paths:
            path = [e.head]
            kept.add(i)
            while path[-1] in nxt and len(path) <= len(nxt):
                head, j = nxt[path[-1]]
                path.append(head)
                kept.add(j)
            paths[e.tail] = path
    return paths, frozenset(kept)


def _is_solution(bundles: Sequence[Bundle], edges: Sequence[Edge], chosen: frozenset[int]) -> bool:
    """Whether edges form vertex-disjoint vehicle paths serving each request at most once."""
    paths, kept = _paths(edges, chosen)
    if kept != chosen:
        return False
    nodes = [n for path in paths.values() for n in path]
    reqs = [r for n in nodes for r in bundles[n].requests]
    return len(set(nodes)) == len(nodes) and len(set(reqs)) == len(reqs)


def solve_window(
    states: Sequence[EndState],
    bundles: Sequence[Bundle],
    edges: Sequence[Edge],
    *,
    time_limit: float,
    num_workers: int = 2,
    hint: frozenset[int] = frozenset(),
    subsolvers: Sequence[str] = (),
) -> WindowSolution:
    """The bundle-chaining ILP of one window (CP-SAT). ``hint``: indices of edges of a
    known solution (e.g. the previous window's plan). The better of :func:`greedy_chains`
    from scratch and from the hint warm-starts the solver and is returned if the solver
    finds nothing better within ``time_limit``."""
    cost = [round(e.cost * COST_SCALE) for e in edges]
    incumbent = greedy_chains(states, bundles, edges)
    salvaged = _paths(edges, hint)[1]  # the hint's paths as far as their edges still exist
    if salvaged and _is_solution(bundles, edges, salvaged):
        extended = greedy_chains(states, bundles, edges, salvaged)
        if sum(cost[i] for i in extended) < sum(cost[i] for i in incumbent):
            incumbent = extended
    model = cp_model.CpModel()
    # -- variables ---------------------------------------------------------------------
    z = [model.new_bool_var(f"z_{'v' if e.from_vehicle else 'b'}{e.tail}_b{e.head}") for e in edges]
    into: list[list[int]] = [[] for _ in bundles]
    out_b: list[list[int]] = [[] for _ in bundles]
    out_v: list[list[int]] = [[] for _ in states]
    for i, e in enumerate(edges):
        into[e.head].append(i)
        (out_v if e.from_vehicle else out_b)[e.tail].append(i)
    # -- constraints -------------------------------------------------------------------
    for k in range(len(states)):  # ν -> vehicle: each vehicle starts at most one path
        if len(out_v[k]) > 1:
            model.add(sum(z[i] for i in out_v[k]) <= 1)
    for n in range(len(bundles)):
        used = sum(z[i] for i in into[n])
        if len(into[n]) > 1:
            model.add(used <= 1)
        if out_b[n]:  # out <= in: the rest of the flow goes to ν
            model.add(sum(z[i] for i in out_b[n]) <= used)
    by_request: dict[RequestId, list[int]] = {}
    for n, b in enumerate(bundles):
        for r in b.requests:
            by_request.setdefault(r, []).extend(into[n])
    for terms in by_request.values():  # each request in at most one used bundle
        if len(terms) > 1:
            model.add(sum(z[i] for i in terms) <= 1)
    # -- objective (integer: COST_SCALE units per €) ------------------------------------
    model.minimize(sum(c * z[i] for i, c in enumerate(cost)))
    for i in range(len(edges)):
        model.add_hint(z[i], i in incumbent)
    # -- solve -------------------------------------------------------------------------
    solver = cp_model.CpSolver()
    solver.parameters.max_time_in_seconds = time_limit
    solver.parameters.num_workers = num_workers
    # presolve spends the time limit on big windows (probing built 2.7 M clauses in 10 s
    # of 10 s on 11k edges); measured on that window, 10 s: 54 requests served without
    # presolve vs 41 with presolve minus probing vs nothing with the default
    solver.parameters.cp_model_presolve = False
    for name in subsolvers:
        solver.parameters.subsolvers.append(name)
    if num_workers == 1:
        solver.parameters.linearization_level = 2
    status = solver.solve(model)
    name = solver.status_name(status)
    chosen = incumbent
    if status in (cp_model.OPTIMAL, cp_model.FEASIBLE):
        found = frozenset(i for i in range(len(edges)) if solver.boolean_value(z[i]))
        if sum(cost[i] for i in found) <= sum(cost[i] for i in incumbent):
            chosen = found
    else:
        name += "(greedy)"
    paths, kept = _paths(edges, chosen)
    if kept != chosen:  # the constraints forbid this; a mismatch is a bug
        raise AssertionError("FBO window solution does not decompose into vehicle paths")
    return WindowSolution(paths, chosen, name, sum(edges[i].cost for i in chosen))


class FboPlanner:
    """FBO behind the :class:`~prebook_sumo.planning.interfaces.PrebookingPlanner` interface.

    From :class:`~prebook_sumo.config.FboConfig` (``n_batch_c``, ``n_batch_max_s``,
    ``time_limit`` per window) plus knobs the config does not (yet) have:

    * ``num_workers``: CP-SAT threads (2, with subsolvers :data:`TUNED_SUBSOLVERS`; 1 uses
      ``linearization_level=2``);
    * ``max_grade``: largest bundle in requests (3: on the demo net a batch of 20 has
      ~850 bundles at grade 3 and ~1,400 at grade 4, which takes 6x longer to enumerate
      and gives windows CP-SAT does not close);
    * ``max_bundles``: cap on bundles per batch (passed to ``grow_bundles``);
    * ``max_in_edges``: cheapest edges kept into each bundle node (``None`` = all).

    The last three can lose optimality; with ``None``/large values and one window the
    result is the ILP optimum (tested against enumeration). After a call,
    ``last_stats`` lists one :class:`WindowStats` per window.
    """

    def __init__(
        self,
        config: FboConfig | None = None,
        *,
        num_workers: int = 2,
        max_grade: int = 3,
        max_bundles: int | None = 5000,
        max_in_edges: int | None = 25,
    ) -> None:
        self.config = config or FboConfig()
        if max_grade < 1:
            raise ValueError(f"max_grade must be >= 1, got {max_grade}")
        self.num_workers = num_workers
        self.max_grade = max_grade
        self.max_bundles = max_bundles
        self.max_in_edges = max_in_edges
        self.last_stats: list[WindowStats] = []

    def __repr__(self) -> str:
        c = self.config
        return f"FboPlanner(n_batch_max_s={c.n_batch_max_s}, n_batch_c={c.n_batch_c})"

    def __call__(
        self,
        trips: Sequence[TripSpec],
        vehicles: Sequence[VehicleState],
        oracle: NetworkOracle,
        params: ServiceParams,
    ) -> OfflineResult:
        start = time.perf_counter()
        by_id = check_inputs(trips, vehicles)
        for v in vehicles:
            if v.onboard or v.end_constraint is not None:
                raise ValueError(
                    f"FBO plans the day from empty vehicles; vehicle {v.id} has passengers on board "
                    "or an end constraint"
                )
        batches = make_batches(trips, self.config.n_batch_max_s)
        cache: dict[int, list[Bundle]] = {}

        def bundles_of(j: int) -> list[Bundle]:
            if j not in cache:
                cache[j] = batch_bundles(
                    batches[j],
                    j,
                    by_id,
                    oracle,
                    params,
                    max_grade=self.max_grade,
                    max_bundles=self.max_bundles,
                )
            return cache[j]

        states = [EndState(v.id, v.position, v.time) for v in vehicles]
        schedules: dict[str, Schedule] = {v.id: () for v in vehicles}
        hint: set[tuple[frozenset[RequestId], frozenset[RequestId] | int]] = set()
        self.last_stats = []
        for j in range(len(batches)):
            last = min(j + self.config.n_batch_c, len(batches) - 1)
            window = [b for k in range(j, last + 1) for b in bundles_of(k)]
            edges = connection_edges(states, window, oracle, params, max_in_edges=self.max_in_edges)
            hint_idx = frozenset(
                i
                for i, e in enumerate(edges)
                if (window[e.head].requests, e.tail if e.from_vehicle else window[e.tail].requests) in hint
            )
            t0 = time.perf_counter()
            sol = solve_window(
                states,
                window,
                edges,
                time_limit=self.config.time_limit,
                num_workers=self.num_workers,
                hint=hint_idx,
                subsolvers=TUNED_SUBSOLVERS if self.num_workers == 2 else (),
            )
            self.last_stats.append(
                WindowStats(j, len(window), len(edges), sol.status, time.perf_counter() - t0, sol.objective)
            )
            hint = set()
            new_states = list(states)
            for k, path in sol.paths.items():
                fixed = 0
                while fixed < len(path) and window[path[fixed]].batch == j:
                    b = window[path[fixed]]
                    schedules[states[k].vehicle] += b.stops
                    new_states[k] = EndState(states[k].vehicle, b.destination, b.end)
                    fixed += 1
                # the rest of the path hints the next window (its vehicle node is k again
                # if nothing was fixed, otherwise the first unfixed bundle starts the path)
                rest = path[fixed:]
                if rest:
                    hint.add((window[rest[0]].requests, k))
                    for a, b in itertools.pairwise(rest):
                        hint.add((window[b].requests, window[a].requests))
            states = new_states
        result = audit(schedules, by_id, vehicles, oracle, params, time.perf_counter() - start)
        if not math.isfinite(result.objective):
            raise AssertionError("FBO produced a non-finite objective")
        return result
