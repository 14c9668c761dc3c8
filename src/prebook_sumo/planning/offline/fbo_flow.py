"""FBO's bundle-chaining ILP of one rolling-horizon window, with two solver backends.

The model (see :mod:`prebook_sumo.planning.offline.fbo`): a binary ``z`` per edge of the
connection graph, minimise ``Σ c z`` subject to

* each vehicle starts at most one path: ``Σ_{out(vehicle)} z <= 1``;
* a bundle node is used iff one edge enters it: ``u_n = Σ_{in(n)} z <= 1``;
* at most ``u_n`` edges leave it: ``Σ_{out(n)} z - u_n <= 0``;
* each request lies in at most one used bundle node.

Both backends get the same rows, the same integer costs (:data:`COST_SCALE` units per €)
and the same warm start (the better of :func:`greedy_chains` from scratch and from the
previous window's plan, passed to HiGHS as a complete point), honour the time limit and
thread count, and return the incumbent if they find nothing better. ``highs`` is highspy's
branch-and-cut with gaps set so the integer optimum is proved, the objective scaled to
HiGHS's liking and presolve off (see :func:`solve_highs`); ``cpsat`` is the original
backend. Measured on the Manhattan day in ``benchmarks/results/fbo_manhattan.md``.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass

import numpy as np
from ortools.sat.python import cp_model

from prebook_sumo.model import RequestId
from prebook_sumo.planning.highs import quiet_highs, run_highs, scale_objective
from prebook_sumo.planning.offline.fbo_graph import Bundle, Edge, EndState

COST_SCALE = 1000
"""Integer cost units per euro in the ILP."""

TUNED_SUBSOLVERS = ("max_lp", "default_lp")
"""CP-SAT subsolvers for 2 workers (the default pair often fails to close gaps here)."""


@dataclass(frozen=True, slots=True)
class WindowSolution:
    """Per vehicle index: the bundle indices of its path, in order."""

    paths: dict[int, list[int]]
    chosen: frozenset[int]  # indices of the chosen edges
    status: str  # OPTIMAL, FEASIBLE (time limit hit), or <solver status>(greedy)
    objective: float  # [€], of the chosen edges


Row = tuple[list[int], list[int], int]
"""One constraint ``Σ z[plus] - Σ z[minus] <= rhs``."""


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
    paths, _ = paths_of(edges, start)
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


def paths_of(edges: Sequence[Edge], chosen: frozenset[int]) -> tuple[dict[int, list[int]], frozenset[int]]:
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


def is_solution(bundles: Sequence[Bundle], edges: Sequence[Edge], chosen: frozenset[int]) -> bool:
    """Whether edges form vertex-disjoint vehicle paths serving each request at most once."""
    paths, kept = paths_of(edges, chosen)
    if kept != chosen:
        return False
    nodes = [n for path in paths.values() for n in path]
    reqs = [r for n in nodes for r in bundles[n].requests]
    return len(set(nodes)) == len(nodes) and len(set(reqs)) == len(reqs)


def flow_rows(n_states: int, bundles: Sequence[Bundle], edges: Sequence[Edge]) -> list[Row]:
    """The constraints of the model (module docstring) in a fixed order: vehicles, then
    per bundle (in <= 1, out <= in), then requests."""
    into: list[list[int]] = [[] for _ in bundles]
    out_b: list[list[int]] = [[] for _ in bundles]
    out_v: list[list[int]] = [[] for _ in range(n_states)]
    for i, e in enumerate(edges):
        into[e.head].append(i)
        (out_v if e.from_vehicle else out_b)[e.tail].append(i)
    rows: list[Row] = [(cols, [], 1) for cols in out_v if len(cols) > 1]
    for n in range(len(bundles)):
        if len(into[n]) > 1:
            rows.append((into[n], [], 1))
        if out_b[n]:  # out <= in: the rest of the flow goes to ν
            rows.append((out_b[n], into[n], 0))
    by_request: dict[RequestId, list[int]] = {}
    for n, b in enumerate(bundles):
        for r in b.requests:
            by_request.setdefault(r, []).extend(into[n])
    rows.extend((terms, [], 1) for terms in by_request.values() if len(terms) > 1)
    return rows


Backend = Callable[[int, list[Row], list[int], frozenset[int], float, int], tuple[str, frozenset[int] | None]]
"""``(n_edges, rows, integer costs, warm start, time limit, threads) -> (status, edges or None)``."""


def solve_cpsat(
    n: int, rows: list[Row], cost: list[int], warm: frozenset[int], time_limit: float, num_workers: int
) -> tuple[str, frozenset[int] | None]:
    """CP-SAT (the original backend): presolve off, tuned subsolvers for 2 workers."""
    model = cp_model.CpModel()
    z = [model.new_bool_var(f"z{i}") for i in range(n)]
    for plus, minus, rhs in rows:
        if minus:
            model.add(sum(z[i] for i in plus) <= sum(z[i] for i in minus))
        else:
            model.add(sum(z[i] for i in plus) <= rhs)
    model.minimize(sum(c * z[i] for i, c in enumerate(cost)))
    for i in range(n):
        model.add_hint(z[i], i in warm)
    solver = cp_model.CpSolver()
    solver.parameters.max_time_in_seconds = time_limit
    solver.parameters.num_workers = num_workers
    # presolve spends the time limit on big windows (probing built 2.7 M clauses in 10 s
    # of 10 s on 11k edges); measured on that window, 10 s: 54 requests served without
    # presolve vs 41 with presolve minus probing vs nothing with the default
    solver.parameters.cp_model_presolve = False
    if num_workers == 2:
        for name in TUNED_SUBSOLVERS:
            solver.parameters.subsolvers.append(name)
    if num_workers == 1:
        solver.parameters.linearization_level = 2
    status = solver.solve(model)
    name = solver.status_name(status)
    if status not in (cp_model.OPTIMAL, cp_model.FEASIBLE):
        return name, None
    return name, frozenset(i for i in range(n) if solver.boolean_value(z[i]))


def solve_highs(
    n: int, rows: list[Row], cost: list[int], warm: frozenset[int], time_limit: float, num_workers: int
) -> tuple[str, frozenset[int] | None]:
    """HiGHS branch-and-cut; gaps set so that the integer optimum is proved (costs are
    integers, so an absolute gap below 1 is optimal)."""
    import highspy

    h = quiet_highs(highspy)
    h.setOptionValue("output_flag", False)
    h.setOptionValue("time_limit", float(time_limit))
    h.setOptionValue("threads", int(num_workers))
    h.setOptionValue("mip_rel_gap", 0.0)
    scale_objective(h, cost, abs_gap=0.5)  # integer costs: a gap below 1 is optimal
    h.setOptionValue("random_seed", 0)
    # HiGHS 1.16's presolve ran for minutes without looking at the time limit on a
    # window of 2,301 bundles / 81k edges (the demo at 25 % pre-booked); without it
    # the limit holds
    h.setOptionValue("presolve", "off")
    empty_i, empty_f = np.array([], np.int32), np.array([], np.float64)
    h.addCols(n, np.asarray(cost, np.float64), np.zeros(n), np.ones(n), 0, empty_i, empty_i, empty_f)
    h.changeColsIntegrality(n, np.arange(n, dtype=np.int32), np.ones(n, dtype=np.uint8))
    starts: list[int] = []
    index: list[int] = []
    value: list[float] = []
    for plus, minus, _ in rows:
        starts.append(len(index))
        index.extend(plus)
        index.extend(minus)
        value.extend([1.0] * len(plus))
        value.extend([-1.0] * len(minus))
    if rows:
        h.addRows(
            len(rows),
            np.full(len(rows), -highspy.kHighsInf),
            np.array([float(rhs) for _, _, rhs in rows]),
            len(index),
            np.asarray(starts, np.int32),
            np.asarray(index, np.int32),
            np.asarray(value, np.float64),
        )
    if warm:  # a complete point: a partial one makes HiGHS solve a sub-MIP to complete it
        sol = highspy.HighsSolution()
        values = np.zeros(n)
        values[sorted(warm)] = 1.0
        sol.col_value = values.tolist()
        h.setSolution(sol)
    run_highs(highspy, h)
    status = h.getModelStatus()
    name = h.modelStatusToString(status)
    if h.getInfo().primal_solution_status != highspy.SolutionStatus.kSolutionStatusFeasible:
        return name, None
    values = np.asarray(h.getSolution().col_value)
    found = frozenset(int(i) for i in np.nonzero(values > 0.5)[0])
    return ("OPTIMAL" if status == highspy.HighsModelStatus.kOptimal else "FEASIBLE"), found


BACKENDS: Mapping[str, Backend] = {"highs": solve_highs, "cpsat": solve_cpsat}
"""The flow-ILP solvers, by the name ``operator.fbo.solver`` uses."""


def solve_window(
    states: Sequence[EndState],
    bundles: Sequence[Bundle],
    edges: Sequence[Edge],
    *,
    time_limit: float,
    num_workers: int = 2,
    hint: frozenset[int] = frozenset(),
    solver: str = "highs",
) -> WindowSolution:
    """The bundle-chaining ILP of one window. ``hint``: indices of edges of a known
    solution (e.g. the previous window's plan). The better of :func:`greedy_chains` from
    scratch and from the hint warm-starts the solver and is returned if the solver finds
    nothing better within ``time_limit``."""
    backend = BACKENDS[solver]
    cost = [round(e.cost * COST_SCALE) for e in edges]
    incumbent = greedy_chains(states, bundles, edges)
    salvaged = paths_of(edges, hint)[1]  # the hint's paths as far as their edges still exist
    if salvaged and is_solution(bundles, edges, salvaged):
        extended = greedy_chains(states, bundles, edges, salvaged)
        if sum(cost[i] for i in extended) < sum(cost[i] for i in incumbent):
            incumbent = extended
    name, found = backend(
        len(edges), flow_rows(len(states), bundles, edges), cost, incumbent, time_limit, num_workers
    )
    chosen = incumbent
    if found is None:
        name += "(greedy)"
    elif sum(cost[i] for i in found) <= sum(cost[i] for i in incumbent):
        chosen = found
    paths, kept = paths_of(edges, chosen)
    if kept != chosen:  # the constraints forbid this; a mismatch is a bug
        raise AssertionError("FBO window solution does not decompose into vehicle paths")
    return WindowSolution(paths, chosen, name, sum(edges[i].cost for i in chosen))
