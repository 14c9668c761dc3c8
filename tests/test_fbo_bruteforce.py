"""FBO's bundle-chaining ILP against exhaustive enumeration of bundle chains on tiny
instances: given the same bundles and connection graph, the ILP optimum equals the best
set of vehicle-disjoint chains serving each request at most once. Every test runs for
both solver backends and with and without the later start copies of bundles."""

from __future__ import annotations

import random

import pytest

from prebook_sumo.config import FboConfig
from prebook_sumo.model import RequestKind
from prebook_sumo.planning.offline.fbo import (
    EndState,
    FboPlanner,
    batch_bundles,
    connection_edges,
    make_batches,
    solve_window,
)
from prebook_sumo.planning.schedule import evaluate, make_trip

from fakes import PARAMS, PlaneOracle, random_request, random_vehicle

ORACLE = PlaneOracle(speed=10.0)
SOLVERS = ("highs", "cpsat")
START_STEPS = {"t_e_only": None, "latest_start": 60.0}


def tiny_instance(seed: int, n_requests: int, n_vehicles: int):
    rng = random.Random(seed)
    reqs = [
        random_request(rng, f"r{i}", round(rng.uniform(0, 1200)), extent=2000.0, kind=RequestKind.PREBOOKED)
        for i in range(n_requests)
    ]
    trips = [make_trip(r, ORACLE, PARAMS) for r in reqs]
    vehicles = [random_vehicle(rng, f"v{k}", 0.0, extent=2000.0) for k in range(n_vehicles)]
    return trips, vehicles


def enumerate_best(states, bundles, edges) -> float:
    """Cheapest total edge cost over all sets of vehicle-disjoint chains (exhaustive)."""
    out: dict[tuple[bool, int], list] = {}
    for e in edges:
        out.setdefault((e.from_vehicle, e.tail), []).append(e)
    best = 0.0  # serving nothing

    def extend(vehicle: int, node: tuple[bool, int], used: frozenset, cost: float) -> None:
        nonlocal best
        # either this vehicle's chain ends here (the next vehicle starts) ...
        if vehicle + 1 < len(states):
            extend(vehicle + 1, (True, vehicle + 1), used, cost)
        else:
            best = min(best, cost)
        # ... or it goes on to a bundle with free requests
        for e in out.get(node, []):
            b = bundles[e.head]
            if not b.requests & used:
                extend(vehicle, (False, e.head), used | b.requests, cost + e.cost)

    extend(0, (True, 0), frozenset(), 0.0)
    return best


def all_bundles(trips, by_id, start_step):
    return [
        b
        for j, batch in enumerate(make_batches(trips, 3))
        for b in batch_bundles(
            batch, j, by_id, ORACLE, PARAMS, max_grade=3, max_bundles=None, start_step=start_step
        )
    ]


@pytest.mark.parametrize("start_step", START_STEPS.values(), ids=START_STEPS.keys())
@pytest.mark.parametrize("solver", SOLVERS)
@pytest.mark.parametrize("seed", range(8))
def test_ilp_equals_enumeration(seed, solver, start_step):
    """Same bundle set, same graph: ILP optimum == exhaustive best chaining."""
    trips, vehicles = tiny_instance(seed, n_requests=6, n_vehicles=2)
    by_id = {t.id: t for t in trips}
    bundles = all_bundles(trips, by_id, start_step)
    states = [EndState(v.id, v.position, v.time) for v in vehicles]
    edges = connection_edges(states, bundles, ORACLE, PARAMS)
    sol = solve_window(states, bundles, edges, time_limit=10.0, solver=solver)
    assert sol.status == "OPTIMAL"
    expected = enumerate_best(states, bundles, edges)
    # integer scaling rounds each chosen edge to 0.001 €
    assert sol.objective == pytest.approx(expected, abs=1e-3 * len(trips))
    assert expected < 0  # something is served, so the comparison has teeth


@pytest.mark.parametrize("start_step", START_STEPS.values(), ids=START_STEPS.keys())
@pytest.mark.parametrize("solver", SOLVERS)
@pytest.mark.parametrize("seed", range(4))
def test_planner_in_one_window_reaches_the_enumerated_optimum(seed, solver, start_step):
    """FboPlanner with every batch in its first window finds the enumerated optimum, and
    the chained schedules' true objective equals it (with start copies: is at most it,
    since a vehicle arriving before a copy's start starts earlier than planned)."""
    trips, vehicles = tiny_instance(seed, n_requests=6, n_vehicles=2)
    by_id = {t.id: t for t in trips}
    config = FboConfig(
        n_batch_c=10,
        n_batch_max_s=3,
        time_limit=10.0,
        solver=solver,
        latest_start=start_step is not None,
        start_step=start_step or 60.0,
    )
    planner = FboPlanner(config, max_grade=3, max_bundles=None, max_in_edges=None)
    result = planner(trips, vehicles, ORACLE, PARAMS)
    bundles = all_bundles(trips, by_id, start_step)
    states = [EndState(v.id, v.position, v.time) for v in vehicles]
    expected = enumerate_best(states, bundles, connection_edges(states, bundles, ORACLE, PARAMS))
    total = sum(evaluate(v, result.schedules[v.id], by_id, ORACLE, PARAMS).objective for v in vehicles)
    assert result.objective == pytest.approx(total)
    if start_step is None:
        assert result.objective == pytest.approx(expected, abs=1e-3 * len(trips))
    else:
        assert result.objective <= expected + 1e-3 * len(trips)
    assert all(s.status == "OPTIMAL" for s in planner.last_stats)


@pytest.mark.parametrize("seed", range(12))
def test_start_copies_never_make_the_optimum_worse(seed):
    """The graph with start copies contains the t_e-only graph: its enumerated optimum is
    at least as good, and on some instances strictly better (the copies have teeth)."""
    trips, vehicles = tiny_instance(seed, n_requests=6, n_vehicles=2)
    by_id = {t.id: t for t in trips}
    states = [EndState(v.id, v.position, v.time) for v in vehicles]
    best = {}
    for name, step in START_STEPS.items():
        bundles = all_bundles(trips, by_id, step)
        best[name] = enumerate_best(states, bundles, connection_edges(states, bundles, ORACLE, PARAMS))
    assert best["latest_start"] <= best["t_e_only"] + 1e-9


def test_start_copies_serve_more_somewhere():
    """Over a few busy tiny instances the copies serve a request the t_e-only graph misses."""
    gained = 0
    for seed in range(20):
        trips, vehicles = tiny_instance(seed, n_requests=6, n_vehicles=1)
        by_id = {t.id: t for t in trips}
        states = [EndState(v.id, v.position, v.time) for v in vehicles]
        best = {}
        for name, step in START_STEPS.items():
            bundles = all_bundles(trips, by_id, step)
            best[name] = enumerate_best(states, bundles, connection_edges(states, bundles, ORACLE, PARAMS))
        gained += best["latest_start"] < best["t_e_only"] - PARAMS.penalty / 2
    assert gained > 0


@pytest.mark.parametrize("solver", SOLVERS)
def test_enumeration_detects_a_worse_solution(solver):
    """The enumeration has teeth: forbidding one served request makes the optimum worse."""
    trips, vehicles = tiny_instance(0, n_requests=6, n_vehicles=2)
    by_id = {t.id: t for t in trips}
    bundles = batch_bundles(trips, 0, by_id, ORACLE, PARAMS, max_grade=3, max_bundles=None)
    states = [EndState(v.id, v.position, v.time) for v in vehicles]
    edges = connection_edges(states, bundles, ORACLE, PARAMS)
    sol = solve_window(states, bundles, edges, time_limit=10.0, solver=solver)
    served = sorted(r for i in sol.chosen for r in bundles[edges[i].head].requests)
    pruned = [e for e in edges if served[0] not in bundles[e.head].requests]
    assert enumerate_best(states, bundles, pruned) > sol.objective + 1.0
