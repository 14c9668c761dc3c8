"""The compiled stop-order search decides exactly like the Python reference.

Same bundle set, same schedules, bit-identical objectives: on the brute-force instances
of ``test_bundles.py`` / ``test_alonso_mora.py`` (plane oracle) and on the demo net's
oracle (hourly factors, leg overhead, same-edge legs).
"""

from __future__ import annotations

import random
from dataclasses import replace

import numpy as np
import pytest

from prebook_sumo.config import AlonsoMoraConfig
from prebook_sumo.model import Onboard, Position, Request, RequestKind, Stop, StopKind, VehicleState
from prebook_sumo.network.oracle import SumoNetwork, TravelTimeFactors
from prebook_sumo.planning import bundles as bundles_module
from prebook_sumo.planning import kernel
from prebook_sumo.planning.bundles import best_schedule, grow_bundles, shareable_pairs
from prebook_sumo.planning.kernel import BatchLegs
from prebook_sumo.planning.online.alonso_mora import AlonsoMoraAssigner
from prebook_sumo.planning.operator import _planned_start
from prebook_sumo.planning.schedule import evaluate, make_trip, relaxed_arrivals, stops_for

from conftest import DEMO_NET
from fakes import PARAMS, PlaneOracle, pos
from test_alonso_mora import random_problem
from test_bundle_bounds import HourlyPlane, random_waiting_case, search_for
from test_bundles import random_case

ORACLE = PlaneOracle(speed=10.0)


def legs_for(oracle, veh, trips):
    positions = [veh.position]
    positions += [p for t in trips.values() for p in (t.request.origin, t.request.destination)]
    if veh.end_constraint is not None:
        positions.append(veh.end_constraint.position)
    return BatchLegs.build(oracle, positions)


def same_pool(a, b):
    assert a.keys() == b.keys()
    for bundle, (sched, ev) in a.items():
        sched2, ev2 = b[bundle]
        assert sched == sched2, bundle
        assert ev == ev2, bundle  # objective, distance, times: bit for bit


@pytest.mark.parametrize("seed", range(60))
def test_best_schedule_compiled_equals_python(seed):
    """Same order and evaluation on the best_schedule brute-force instances (and more requests)."""
    rng = random.Random(1000 + seed)
    veh, fixed, add, trips = random_case(rng, rng.randint(1, 4), rng.random() < 0.5)
    legs = legs_for(ORACLE, veh, trips)
    want = best_schedule(veh, fixed, add, trips, ORACLE, PARAMS)
    got = best_schedule(veh, fixed, add, trips, ORACLE, PARAMS, legs=legs)
    assert got == want


@pytest.mark.parametrize("seed", range(25))
def test_grow_bundles_compiled_equals_python(seed):
    """Same bundle family with the same schedules on the grow_bundles brute-force instances."""
    rng = random.Random(2000 + seed)
    veh, fixed, add, trips = random_case(rng, 4 + seed % 3, rng.random() < 0.5, extent=700.0)
    legs = legs_for(ORACLE, veh, trips)
    want = grow_bundles(veh, fixed, add, trips, ORACLE, PARAMS, max_grade=4)
    got = grow_bundles(veh, fixed, add, trips, ORACLE, PARAMS, max_grade=4, legs=legs)
    same_pool(got, want)


def test_grow_bundles_compiled_equals_python_under_every_rule():
    """The compiled grades (bit masks) follow each closure rule and the bundle cap as the
    Python generator does: same bundles, same order, same schedules; on pick-ups that
    wait (lenient closure) and on plain cases, with hourly factors."""
    big, capped = 0, 0
    for seed in range(40):
        rng = random.Random(3000 + seed)
        oracle = HourlyPlane(rng)
        if seed % 2:
            veh, fixed, add, trips = random_waiting_case(rng, oracle, 7 + seed % 3)
        else:
            veh, fixed, add, trips = random_case(rng, 5 + seed % 3, seed % 4 == 0, extent=700.0)
        _, legs = search_for(veh, fixed, add, trips, oracle)
        for strict in (None, True, False):
            cap = None if seed % 3 else 4 + seed % 7
            kw = dict(max_grade=4, strict_closure=strict, max_bundles=cap)
            want = grow_bundles(veh, fixed, add, trips, oracle, PARAMS, **kw)
            got = grow_bundles(veh, fixed, add, trips, oracle, PARAMS, legs=legs, **kw)
            same_pool(got, want)
            assert list(got) == list(want)  # the pool's order is the order of the ILP's columns
            big += any(len(b) >= 3 for b in want)
            capped += cap is not None and len(want) == cap
    assert big >= 10 and capped >= 3  # the cases grow past pairs and meet the cap


def models_equal(problem, oracle, params):
    fast = AlonsoMoraAssigner(AlonsoMoraConfig(kernel="compiled")).build(problem, oracle, params)
    ref = AlonsoMoraAssigner(AlonsoMoraConfig(kernel="python")).build(problem, oracle, params)
    assert fast[0] == ref[0]  # columns: vehicle, bundle, integer cost; hint
    assert fast[1] == ref[1]  # schedules


@pytest.mark.parametrize("pinned", [False, True])
def test_assignment_model_compiled_equals_python(pinned):
    """The ILP of every Alonso-Mora brute-force instance is the same with either search."""
    for seed in range(200 if not pinned else 40):
        problem = random_problem(random.Random(seed if not pinned else 10_000 + seed), with_pinned=pinned)
        models_equal(problem, ORACLE, PARAMS)


@pytest.fixture(scope="module")
def hourly_net():
    factors = TravelTimeFactors(tuple(1.0 + 0.37 * h for h in range(24)))
    return SumoNetwork(DEMO_NET, factors, leg_overhead=3.25)


@pytest.mark.parametrize("stored", [False, True])
def test_leg_matrices_match_the_oracle(hourly_net, stored, tmp_path):
    """Every matrix entry is the oracle's own answer, bit for bit (incl. same-edge legs
    ahead, behind and equal), with rows computed in memory or read from the row store."""
    net = hourly_net
    if stored:
        net = SumoNetwork(DEMO_NET, hourly_net.factors, leg_overhead=3.25)
        net.use_row_cache(tmp_path)
        assert net._store is not None
    rng = random.Random(5)
    edges = [net.edge_ids[rng.randrange(len(net.edge_ids))] for _ in range(25)]
    positions = [Position(e, rng.uniform(0, net.edge_length(e))) for e in edges]
    positions += [Position(edges[0], 0.0), Position(edges[0], net.edge_length(edges[0]))]
    positions += [Position(edges[3], x * net.edge_length(edges[3])) for x in (0.9, 0.2, 0.2, 0.6)]
    free, dist = net.leg_matrices(positions)
    for i, a in enumerate(positions):
        for j, b in enumerate(positions):
            assert free[i, j] == net.free_flow_time(a, b)
            assert dist[i, j] == net.distance(a, b)


def test_compiled_search_on_the_demo_net(hourly_net):
    """With hourly factors (batches across an hour change) and a leg overhead: same pools."""
    rng = random.Random(7)
    net = hourly_net
    checked = 0
    for case in range(30):
        t0 = 3600.0 * (case % 3) + rng.choice([0.0, 3300.0, 3550.0])
        edges = [net.edge_ids[rng.randrange(len(net.edge_ids))] for _ in range(12)]
        veh = VehicleState("v", Position(edges[0], 0.5 * net.edge_length(edges[0])), t0)
        trips = {}
        for k in range(5):
            o, d = edges[1 + 2 * k], edges[2 + 2 * k]
            if o == d:
                continue
            kind = RequestKind.PREBOOKED if k % 2 else RequestKind.ON_DEMAND
            r = Request(f"r{k}", kind, 0.0, t0 + rng.uniform(-100, 300), Position(o, 1.0), Position(d, 2.0))
            trips[r.id] = make_trip(r, net, PARAMS)
        add = list(trips.values())
        legs = legs_for(net, veh, trips)
        want = grow_bundles(veh, (), add, trips, net, PARAMS, max_grade=3)
        got = grow_bundles(veh, (), add, trips, net, PARAMS, max_grade=3, legs=legs)
        same_pool(got, want)
        checked += len(want)
    assert checked > 30  # the instances are not all empty


def test_reachable_is_the_oracle_arrival_test(hourly_net):
    """VehicleSearch.reachable (all candidates at once, from the leg matrices) says what
    ``vehicle.time + travel_time(...)`` against the latest pick-up says, candidate by
    candidate, also right at the limit and for a pick-up where the vehicle stands."""
    from prebook_sumo.planning.compiled import VehicleSearch
    from prebook_sumo.planning.schedule import TIME_EPS

    net = hourly_net
    rng = random.Random(9)
    checked = 0
    outcomes: set[bool] = set()
    for case in range(20):
        t0 = 3600.0 * (case % 3) + rng.choice([0.0, 3550.0])
        edges = [net.edge_ids[rng.randrange(len(net.edge_ids))] for _ in range(9)]
        veh = VehicleState("v", Position(edges[0], 0.5 * net.edge_length(edges[0])), t0)
        trips = {}
        for k in range(4):
            o = veh.position if k == 0 else Position(edges[1 + 2 * k], 1.0)
            d = Position(edges[2 + 2 * k], 2.0)
            if o.edge == d.edge:
                continue
            r = Request(f"r{k}", RequestKind.ON_DEMAND, 0.0, t0 + rng.uniform(-400, 100), o, d)
            trip = make_trip(r, net, PARAMS)
            if k == 1:  # exactly at the limit
                arrival = t0 + net.travel_time(veh.position, o, t0)
                trip = replace(trip, latest_pickup=arrival - TIME_EPS)
            trips[r.id] = trip
        add = list(trips.values())
        legs = legs_for(net, veh, trips)
        search = VehicleSearch(veh, (), add, trips, net, PARAMS, legs, best_schedule)
        want = [
            max(t0 + net.travel_time(veh.position, t.request.origin, t0), t.earliest_pickup)
            <= t.latest_pickup + TIME_EPS
            for t in add
        ]
        assert search.reachable().tolist() == want
        checked += len(want)
        outcomes.update(want)
    assert checked > 40 and outcomes == {True, False}


def test_kernel_is_compiled():
    """The tests above ran numba's compiled code, not a Python fallback."""
    assert kernel.order_search.signatures, "order_search was never compiled"


def test_ties_and_many_stops_equal_python():
    """Requests sharing origins (equal-cost orders) and 10-12 stops (where the reference's
    set order differs from the kernel's): still the same pools."""
    rng = random.Random(11)
    largest = 0
    for _case in range(6):
        spots = [pos(100 * rng.randint(0, 4), 100 * rng.randint(0, 4)) for _ in range(3)]
        ob = Request("ob", RequestKind.ON_DEMAND, 0.0, 0.0, pos(0, 0), spots[0])
        trips = {"ob": make_trip(ob, ORACLE, PARAMS)}
        veh = VehicleState("v", pos(0, 0), 100.0, (Onboard("ob", 95.0),))
        fixed = (stops_for(trips["ob"])[1],)
        for k in range(6):
            o = spots[k % 2]
            d = spots[2] if o != spots[2] else pos(900, 900)
            r = Request(f"r{k}", RequestKind.ON_DEMAND, 100.0, 100.0 + 10 * (k % 3), o, d)
            trips[r.id] = make_trip(r, ORACLE, PARAMS)
        add = [t for t in trips.values() if t.id != "ob"]
        legs = legs_for(ORACLE, veh, trips)
        want = grow_bundles(veh, fixed, add, trips, ORACLE, PARAMS, max_grade=6)
        got = grow_bundles(veh, fixed, add, trips, ORACLE, PARAMS, max_grade=6, legs=legs)
        same_pool(got, want)
        largest = max(largest, *map(len, want))
    assert largest >= 4  # schedules of 9+ stops were compared


def test_planned_start_equals_relaxed_evaluation():
    """The horizon split's shortcut gives evaluate's (relaxed) service start, or None where
    that evaluation is infeasible (broken structure or capacity)."""
    rng = random.Random(3)
    n_feasible = n_infeasible = 0
    for _ in range(300):
        veh, fixed, add, trips = random_case(rng, rng.randint(1, 4), rng.random() < 0.5)
        stops = [*fixed, *(s for t in add for s in stops_for(t))]
        rng.shuffle(stops)
        if rng.random() < 0.2 and stops:
            stops.append(stops[0])  # a stop twice
        plan = tuple(stops)
        for k in range(len(plan)):
            ev = evaluate(veh, plan, trips, ORACLE, PARAMS, with_timings=True, relaxed=True)
            want = ev.timings[k].service_start if ev.feasible else None
            assert _planned_start(veh, plan, k, trips, ORACLE, PARAMS) == want
            n_feasible += ev.feasible
            n_infeasible += not ev.feasible
    assert n_feasible > 50 and n_infeasible > 50


def test_relaxed_arrivals_equal_relaxed_evaluation():
    """The loop's record of a plan's arrivals is evaluate's (relaxed) arrivals, or None
    where that evaluation is infeasible (broken structure or capacity)."""
    rng = random.Random(4)
    n_feasible = n_infeasible = 0
    for _ in range(600):
        veh, fixed, add, trips = random_case(rng, rng.randint(1, 4), rng.random() < 0.5)
        stops = [*fixed, *(s for t in add for s in stops_for(t))]
        rng.shuffle(stops)
        if rng.random() < 0.2 and stops:
            stops.append(stops[0])  # a stop twice
        if rng.random() < 0.1:
            stops.append(Stop(StopKind.PICKUP, "unknown", stops[0].position if stops else veh.position))
        ev = evaluate(veh, stops, trips, ORACLE, PARAMS, with_timings=True, relaxed=True)
        want = [timing.arrival for timing in ev.timings] if ev.feasible else None
        assert relaxed_arrivals(veh, stops, trips, ORACLE, PARAMS) == want
        n_feasible += ev.feasible
        n_infeasible += not ev.feasible
    assert n_feasible > 50 and n_infeasible > 50


def test_set_layout_matches_the_interpreter():
    """The kernel iterates its remaining-stop sets in the order this Python does: every
    set the search can reach up to 12 stops, and random removal paths up to 40."""

    def check(n, removed):
        s = frozenset(range(n))
        for j in removed:
            s = s - {j}
        assert list(s) == kernel.set_layout(n, np.array(removed, dtype=np.int64)).tolist(), (n, removed)

    def walk(n, s, removed, seen):
        key = tuple(s)
        if key in seen:
            return
        seen.add(key)
        check(n, removed)
        for j in s:
            walk(n, s - {j}, [*removed, j], seen)

    for n in range(13):
        walk(n, frozenset(range(n)), [], set())
    rng = random.Random(1)
    for _ in range(300):
        n = rng.randint(13, 40)
        removed = rng.sample(range(n), rng.randint(1, n))
        check(n, removed)


@pytest.mark.parametrize("start_time", [None, 3590.0, 7000.0])
def test_pair_reach_table_equals_the_pairwise_test(hourly_net, start_time):
    """Rule (b)'s cheap pair test from the leg matrices gives each pair's answer of the
    oracle-based test (across an hour boundary, and for two requests with one origin), so
    the shareable pairs are the same with and without matrices."""
    net = hourly_net
    rng = random.Random(13)
    edges = list(net.edge_ids)
    trips = []
    for k in range(30):
        o, d = rng.sample(edges, 2)
        origin = Position(o, rng.uniform(0.0, net.edge_length(o)))
        if k % 7 == 6:
            origin = trips[k - 1].request.origin
        t_e = rng.uniform(1500.0, 4600.0) if start_time != 7000.0 else rng.uniform(5600.0, 7000.0)
        r = Request(f"r{k:02d}", RequestKind.ON_DEMAND, 0.0, t_e, origin, Position(d, 1.0))
        trips.append(make_trip(r, net, PARAMS))
    legs = BatchLegs.build(net, [p for t in trips for p in (t.request.origin, t.request.destination)])
    starts = {
        t.id: t.earliest_pickup if start_time is None else max(t.earliest_pickup, start_time) for t in trips
    }
    table = bundles_module._reach_table(trips, starts, legs, PARAMS)
    for i, a in enumerate(trips):
        for j, b in enumerate(trips):
            if i != j:
                assert table[i, j] == bundles_module._pair_reachable(a, b, starts, net, PARAMS), (i, j)
    assert table.any()
    if start_time is not None:  # requests waiting since long before it: both orders fail
        assert not table.all()
    plain = shareable_pairs(trips, net, PARAMS, start_time=start_time)
    assert shareable_pairs(trips, net, PARAMS, start_time=start_time, legs=legs) == plain


def _smallest_factor_reference(
    factors, latest, max_ride, ride, srid, is_pick, boarding, vtime, has_end, end_latest
):
    """The numpy version the compiled one replaced."""
    deadline = np.where(np.isnan(ride[srid]), latest + max_ride, ride[srid] + max_ride)
    t_max = float(np.max(deadline[~is_pick], initial=vtime)) + boarding
    if has_end:
        t_max = max(t_max, end_latest)
    first, last = int(vtime // 3600), int(t_max // 3600)
    if last - first >= 23:
        return float(factors.min())
    return float(min(factors[h % 24] for h in range(first, last + 1)))


def test_smallest_factor_equals_the_numpy_version():
    """Over the hours from the vehicle's time to its last deadline (on board: ride start +
    max ride; else latest pick-up + max ride), or the end constraint; a day or more: all."""
    from prebook_sumo.planning.compiled import _smallest_factor_of

    rng = np.random.default_rng(3)
    factors = rng.uniform(1.0, 3.0, 24)
    for _ in range(300):
        n = int(rng.integers(0, 12))
        vtime = float(rng.uniform(0, 3 * 86400))
        latest = vtime + rng.uniform(0, 4 * 3600, n)
        max_ride = rng.uniform(60, 3600, n)
        ride = np.where(rng.random(n) < 0.3, vtime - rng.uniform(0, 600, n), np.nan)
        srid = rng.permutation(n).astype(np.int64)
        is_pick = rng.random(n) < 0.5
        has_end = bool(rng.random() < 0.3)
        end_latest = vtime + float(rng.uniform(0, 30 * 3600))
        args = (factors, latest, max_ride, ride, srid, is_pick, 5.0, vtime, has_end, end_latest)
        assert _smallest_factor_of(*args) == _smallest_factor_reference(*args)
