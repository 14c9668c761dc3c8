"""Bundle enumeration against brute force over all stop orders (via schedule.evaluate)."""

from __future__ import annotations

import itertools
import random

import pytest

from prebook_sumo.model import EndConstraint, Onboard, Request, RequestKind, StopKind, VehicleState
from prebook_sumo.planning.bundles import best_schedule, grow_bundles, shareable_pairs, virtual_vehicle
from prebook_sumo.planning.schedule import evaluate, make_trip, stops_for

from fakes import PARAMS, PlaneOracle, pos, random_request, random_vehicle

ORACLE = PlaneOracle(speed=10.0)


def orders(stops):
    """Every order of ``stops`` with each pick-up before its drop-off (brute force)."""
    picks = {s.request_id for s in stops if s.kind is StopKind.PICKUP}
    for perm in itertools.permutations(stops):
        seen: set[str] = set()
        ok = True
        for s in perm:
            if s.kind is StopKind.PICKUP:
                seen.add(s.request_id)
            elif s.request_id in picks and s.request_id not in seen:
                ok = False
                break
        if ok:
            yield perm


def brute_best(vehicle, stops, trips):
    best = None
    for perm in orders(stops):
        veh = virtual_vehicle(perm, trips) if vehicle is None else vehicle
        ev = evaluate(veh, perm, trips, ORACLE, PARAMS)
        if ev.feasible and (best is None or ev.objective < best - 1e-9):
            best = ev.objective
    return best


def random_case(rng, n_req, with_onboard, extent=1500.0):
    """A vehicle (maybe with one passenger on board and an end constraint) and requests."""
    veh = random_vehicle(rng, "v", 200.0, extent=extent)
    trips = {}
    fixed = ()
    if with_onboard:
        r = random_request(rng, "ob", 100.0, extent=extent)
        trips["ob"] = make_trip(r, ORACLE, PARAMS)
        veh = VehicleState("v", veh.position, 200.0, (Onboard("ob", 150.0),))
        fixed = (stops_for(trips["ob"])[1],)
    if rng.random() < 0.3:
        veh = VehicleState(veh.id, veh.position, veh.time, veh.onboard, EndConstraint(pos(0, 0), 1500.0))
    add = [
        make_trip(random_request(rng, f"r{i}", rng.uniform(0, 200), extent=extent), ORACLE, PARAMS)
        for i in range(n_req)
    ]
    trips.update({t.id: t for t in add})
    return veh, fixed, add, trips


@pytest.mark.parametrize("seed", range(60))
def test_best_schedule_equals_brute_force(seed):
    """The DFS finds the optimum over all precedence-respecting orders, or none if none is feasible."""
    rng = random.Random(seed)
    veh, fixed, add, trips = random_case(rng, rng.randint(1, 3), rng.random() < 0.5)
    got = best_schedule(veh, fixed, add, trips, ORACLE, PARAMS)
    want = brute_best(veh, [*fixed, *(s for t in add for s in stops_for(t))], trips)
    if want is None:
        assert got is None
    else:
        assert got is not None
        assert got[1].objective == pytest.approx(want, abs=1e-7)
        assert evaluate(veh, got[0], trips, ORACLE, PARAMS).feasible


@pytest.mark.parametrize("seed", range(30))
def test_virtual_vehicle_best_schedule_equals_brute_force(seed):
    """With vehicle=None the schedule starts at a pick-up and is optimal over all orders."""
    rng = random.Random(1000 + seed)
    _, _, add, trips = random_case(rng, rng.randint(1, 3), False)
    got = best_schedule(None, (), add, trips, ORACLE, PARAMS)
    want = brute_best(None, [s for t in add for s in stops_for(t)], trips)
    assert (got is None) == (want is None)
    if got is not None:
        assert got[0][0].kind is StopKind.PICKUP
        assert got[1].objective == pytest.approx(want, abs=1e-7)


def test_best_schedule_prefers_pooling_order_by_hand():
    """Two riders along one line: pick both up, then drop both (the only feasible, cheapest order)."""
    a = make_trip(Request("a", RequestKind.ON_DEMAND, 0, 0, pos(0, 0), pos(2000, 0)), ORACLE, PARAMS)
    b = make_trip(Request("b", RequestKind.ON_DEMAND, 0, 0, pos(100, 0), pos(1900, 0)), ORACLE, PARAMS)
    veh = VehicleState("v", pos(0, 0), 0.0)
    sched, _ = best_schedule(veh, (), [a, b], {"a": a, "b": b}, ORACLE, PARAMS)
    assert [(s.kind.value, s.request_id) for s in sched] == [
        ("pickup", "a"),
        ("pickup", "b"),
        ("dropoff", "b"),
        ("dropoff", "a"),
    ]


def test_best_schedule_rejects_unknown_request():
    """A stop of a request without TripSpec is a caller error, not an infeasible bundle."""
    a = make_trip(Request("a", RequestKind.ON_DEMAND, 0, 0, pos(0, 0), pos(200, 0)), ORACLE, PARAMS)
    with pytest.raises(ValueError, match="lacks"):
        best_schedule(VehicleState("v", pos(0, 0), 0.0), (), [a], {}, ORACLE, PARAMS)


def all_feasible_subsets(veh, fixed, add, trips, max_grade):
    out = {}
    for k in range(max_grade + 1):
        for sub in itertools.combinations(add, k):
            b = brute_best(veh, [*fixed, *(s for t in sub for s in stops_for(t))], trips)
            if b is not None:
                out[frozenset(t.id for t in sub)] = b
    return out


@pytest.mark.parametrize("seed", range(25))
def test_grow_bundles_equals_all_feasible_subsets(seed):
    """Without waiting pick-ups the grown family is exactly the feasible subsets, each at its optimum."""
    rng = random.Random(2000 + seed)
    veh, fixed, add, trips = random_case(rng, 4, rng.random() < 0.5, extent=700.0)
    pool = grow_bundles(veh, fixed, add, trips, ORACLE, PARAMS, max_grade=3)
    want = all_feasible_subsets(veh, fixed, add, trips, 3)
    assert set(pool) == set(want)
    for bundle, (sched, ev) in pool.items():
        assert ev.objective == pytest.approx(want[bundle], abs=1e-7)
        assert {s.request_id for s in sched} == bundle | {s.request_id for s in fixed}
        assert evaluate(veh, sched, trips, ORACLE, PARAMS).feasible


def test_grow_bundles_is_downward_closed_and_capped():
    """A capped family keeps every sub-bundle of every member and honours the cap."""
    rng = random.Random(7)
    veh = VehicleState("v", pos(500, 500), 0.0)
    add = [make_trip(random_request(rng, f"r{i}", 0.0, extent=1000), ORACLE, PARAMS) for i in range(6)]
    trips = {t.id: t for t in add}
    full = grow_bundles(veh, (), add, trips, ORACLE, PARAMS, max_grade=4)
    assert max(len(b) for b in full) >= 2
    capped = grow_bundles(veh, (), add, trips, ORACLE, PARAMS, max_grade=4, max_bundles=len(full) // 2)
    assert len(capped) <= len(full) // 2
    for pool in (full, capped):
        for b in pool:
            assert all(b - {x} in pool for x in b)


def test_grow_bundles_respects_pair_rule():
    """A forbidden pair never appears together in a bundle."""
    rng = random.Random(3)
    veh = VehicleState("v", pos(500, 500), 0.0)
    add = [make_trip(random_request(rng, f"r{i}", 0.0, extent=1000), ORACLE, PARAMS) for i in range(5)]
    trips = {t.id: t for t in add}
    free = grow_bundles(veh, (), add, trips, ORACLE, PARAMS, max_grade=3)
    pair = next(b for b in free if len(b) == 2)
    x, y = sorted(pair)
    never = {x: frozenset((y,)), y: frozenset((x,))}
    pool = grow_bundles(veh, (), add, trips, ORACLE, PARAMS, max_grade=3, unshareable=never)
    assert not any(pair <= b for b in pool)
    assert {b for b in free if not pair <= b} == set(pool)  # only those go
    assert len(pool) < len(free)


def test_grow_bundles_virtual_vehicle():
    """Vehicle-independent bundles: every schedule starts with a pick-up and evaluates feasibly."""
    rng = random.Random(11)
    add = [
        make_trip(random_request(rng, f"r{i}", rng.uniform(0, 300), extent=1200), ORACLE, PARAMS)
        for i in range(5)
    ]
    trips = {t.id: t for t in add}
    pool = grow_bundles(None, (), add, trips, ORACLE, PARAMS, max_grade=3)
    assert frozenset() in pool and all(frozenset((t.id,)) in pool for t in add)
    for b, (sched, ev) in pool.items():
        if b:
            assert sched[0].kind is StopKind.PICKUP
            assert (
                evaluate(virtual_vehicle(sched, trips), sched, trips, ORACLE, PARAMS).objective
                == ev.objective
            )


@pytest.mark.parametrize("seed", range(5))
def test_shareable_pairs_equals_brute_force(seed):
    """A pair is shareable iff some order of its four stops is feasible for the virtual vehicle."""
    rng = random.Random(3000 + seed)
    add = [
        make_trip(random_request(rng, f"r{i}", rng.uniform(0, 900), extent=3000), ORACLE, PARAMS)
        for i in range(6)
    ]
    trips = {t.id: t for t in add}
    got = shareable_pairs(add, ORACLE, PARAMS)
    want = {
        frozenset((a.id, b.id))
        for a, b in itertools.combinations(add, 2)
        if brute_best(None, [*stops_for(a), *stops_for(b)], trips) is not None
    }
    assert got == want


def test_memo_oracle_answers_like_the_oracle():
    """Memoised answers equal the wrapped oracle's, across hours of the SUMO net's factors."""
    from pathlib import Path

    from prebook_sumo.model import Position
    from prebook_sumo.network.oracle import SumoNetwork, TravelTimeFactors
    from prebook_sumo.planning.bundles import MemoOracle

    net_file = Path(__file__).resolve().parents[1] / "sumo_net/demo/demo.net.xml"
    factors = TravelTimeFactors(tuple(1.0 + 0.05 * h for h in range(24)))
    net = SumoNetwork(net_file, factors)
    memo = MemoOracle(net)
    rng = random.Random(0)
    edges = list(net.edge_ids)
    points = [Position(e, round(net.edge_length(e) * rng.random(), 2)) for e in rng.sample(edges, 12)]
    for a, b in itertools.product(points, repeat=2):
        for t in (100.0, 3_000.0, 3_700.0, 40_000.0):
            assert memo.travel_time(a, b, t) == net.travel_time(a, b, t)
            assert memo.travel_time(a, b, t) == net.travel_time(a, b, t)  # the memoised answer
        assert memo.distance(a, b) == net.distance(a, b)
    plane = MemoOracle(PlaneOracle(speed=5.0))
    assert plane.travel_time(pos(0, 0), pos(100, 0), 7.0) == 20.0


def test_strict_closure_is_a_downward_closed_subfamily():
    """strict_closure=True keeps only bundles whose every sub-bundle is in the family."""
    rng = random.Random(12)
    add = [
        make_trip(random_request(rng, f"r{i}", rng.uniform(0, 400), extent=1200), ORACLE, PARAMS)
        for i in range(7)
    ]
    trips = {t.id: t for t in add}
    auto = grow_bundles(None, (), add, trips, ORACLE, PARAMS, max_grade=4)
    strict = grow_bundles(None, (), add, trips, ORACLE, PARAMS, max_grade=4, strict_closure=True)
    assert set(strict) <= set(auto)
    assert max(len(b) for b in strict) >= 3
    for b, (_, ev) in strict.items():
        assert all(b - {x} in strict for x in b)
        assert ev.objective == pytest.approx(auto[b][1].objective)
