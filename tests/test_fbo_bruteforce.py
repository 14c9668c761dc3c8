"""FBO's bundle-chaining ILP against exhaustive enumeration of bundle chains on tiny
instances: given the same bundles and connection graph, the ILP optimum equals the best
set of vehicle-disjoint chains serving each request at most once."""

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


@pytest.mark.parametrize("seed", range(8))
def test_ilp_equals_enumeration(seed):
    """Same bundle set, same graph: ILP optimum == exhaustive best chaining."""
    trips, vehicles = tiny_instance(seed, n_requests=6, n_vehicles=2)
    by_id = {t.id: t for t in trips}
    bundles = [
        b
        for j, batch in enumerate(make_batches(trips, 3))
        for b in batch_bundles(batch, j, by_id, ORACLE, PARAMS, max_grade=3, max_bundles=None)
    ]
    states = [EndState(v.id, v.position, v.time) for v in vehicles]
    edges = connection_edges(states, bundles, ORACLE, PARAMS)
    sol = solve_window(states, bundles, edges, time_limit=10.0)
    assert sol.status == "OPTIMAL"
    expected = enumerate_best(states, bundles, edges)
    # integer scaling rounds each chosen edge to 0.001 €
    assert sol.objective == pytest.approx(expected, abs=1e-3 * len(trips))
    assert expected < 0  # something is served, so the comparison has teeth


@pytest.mark.parametrize("seed", range(4))
def test_planner_in_one_window_reaches_the_enumerated_optimum(seed):
    """FboPlanner with every batch in its first window finds the enumerated optimum, and
    the chained schedules' true objective equals it."""
    trips, vehicles = tiny_instance(seed, n_requests=6, n_vehicles=2)
    by_id = {t.id: t for t in trips}
    planner = FboPlanner(
        FboConfig(n_batch_c=10, n_batch_max_s=3, time_limit=10.0),
        max_grade=3,
        max_bundles=None,
        max_in_edges=None,
    )
    result = planner(trips, vehicles, ORACLE, PARAMS)
    bundles = [
        b
        for j, batch in enumerate(make_batches(trips, 3))
        for b in batch_bundles(batch, j, by_id, ORACLE, PARAMS, max_grade=3, max_bundles=None)
    ]
    states = [EndState(v.id, v.position, v.time) for v in vehicles]
    expected = enumerate_best(states, bundles, connection_edges(states, bundles, ORACLE, PARAMS))
    total = sum(evaluate(v, result.schedules[v.id], by_id, ORACLE, PARAMS).objective for v in vehicles)
    assert result.objective == pytest.approx(total)
    assert result.objective == pytest.approx(expected, abs=1e-3 * len(trips))


def test_enumeration_detects_a_worse_solution():
    """The enumeration has teeth: forbidding one served request makes the optimum worse."""
    trips, vehicles = tiny_instance(0, n_requests=6, n_vehicles=2)
    by_id = {t.id: t for t in trips}
    bundles = batch_bundles(trips, 0, by_id, ORACLE, PARAMS, max_grade=3, max_bundles=None)
    states = [EndState(v.id, v.position, v.time) for v in vehicles]
    edges = connection_edges(states, bundles, ORACLE, PARAMS)
    sol = solve_window(states, bundles, edges, time_limit=10.0)
    served = sorted(r for i in sol.chosen for r in bundles[edges[i].head].requests)
    pruned = [e for e in edges if served[0] not in bundles[e.head].requests]
    assert enumerate_best(states, bundles, pruned) > sol.objective + 1.0
