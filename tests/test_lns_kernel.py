"""The compiled local insertion check chooses the Python check's insertion bit for bit, on
the demo net with hourly factors that change within the plans and a leg overhead, and the
LNS searches identically with either."""

from __future__ import annotations

import random
from dataclasses import replace

import numpy as np
import pytest

from prebook_sumo.config import InsertionConfig, LnsConfig
from prebook_sumo.model import EndConstraint, Position, Request, RequestKind, StopKind, VehicleState
from prebook_sumo.network.oracle import SumoNetwork, TravelTimeFactors
from prebook_sumo.planning.offline import local_kernel
from prebook_sumo.planning.offline.insertion import InsertionPlanner, VehiclePlan
from prebook_sumo.planning.offline.lns import LnsPlanner
from prebook_sumo.planning.offline.local_insert import candidates, local_best_insertion
from prebook_sumo.planning.offline.local_kernel import (
    FleetPositions,
    NetLegs,
    PlanArrays,
    compiled_best_insertion,
    compiled_choice,
)
from prebook_sumo.planning.offline.memo import MemoOracle
from prebook_sumo.planning.schedule import make_trip, stops_for

from conftest import DEMO_NET
from fakes import PARAMS, PlaneOracle

FACTORS = TravelTimeFactors(tuple((1.0, 1.9, 0.6, 1.4, 0.8, 2.2)[h % 6] for h in range(24)))
"""Up and down from hour to hour (a later departure can arrive earlier)."""

# tight windows so that the plans' hours change within a few stops
TIGHT = replace(PARAMS, max_wait=420.0, boarding_time=30.0)


@pytest.fixture(scope="module", params=["memory", "store", "learned"])
def net(request, tmp_path_factory):
    """The demo net with hourly factors and a leg overhead; its rows all in memory (a small
    net), read from a row store (the production case), or of learned mean times with waits
    at the edges' ends and extra turn times (no spread)."""
    net = SumoNetwork(DEMO_NET, FACTORS, leg_overhead=2.5)
    if request.param == "store":
        net.use_row_cache(tmp_path_factory.mktemp("rows"))
        assert net._store is not None
    if request.param == "learned":
        rng = np.random.default_rng(4)
        mean = net.free_time * (1 + rng.random(len(net.edge_ids)))
        turns = rng.uniform(0, 4, len(net.arc_src))
        net.set_learned_edge_times(mean, np.zeros(len(mean)), turns, wait=0.3 * mean)
        net.factors = FACTORS  # learned times set a constant factor; keep the hourly one
    return net


def _positions(net: SumoNetwork, rng: random.Random, k: int) -> list[Position]:
    """``k`` positions, some on one edge (legs ahead and behind on it) and some equal."""
    out: list[Position] = []
    while len(out) < k:
        e = net.edge_ids[rng.randrange(len(net.edge_ids))]
        length = net.edge_length(e)
        out += [Position(e, round(rng.uniform(0, length), 2)) for _ in range(rng.choice((1, 1, 2, 3)))]
    return out[:k]


def _instance(net: SumoNetwork, seed: int, n_requests: int, n_vehicles: int, params=TIGHT):
    """Requests over three hours around hour changes, on a pool of positions (so stops
    share positions), some vehicles with an end constraint."""
    rng = random.Random(seed)
    pool = _positions(net, rng, 30)
    memo = MemoOracle(net)
    reqs = []
    for k in range(n_requests):
        o, d = rng.sample(pool, 2)
        t = round(rng.choice((3600.0, 7200.0, 10_800.0)) + rng.uniform(-2400, 1200))
        reqs.append(Request(f"r{k:03d}", RequestKind.PREBOOKED, 0.0, t, o, d))
    trips = {r.id: make_trip(r, memo, params) for r in reqs}
    vehicles = []
    for k in range(n_vehicles):
        v = VehicleState(f"v{k}", rng.choice(pool), 0.0)
        if k % 2:
            end = EndConstraint(rng.choice(pool), rng.uniform(4 * 3600, 5 * 3600))
            v = replace(v, end_constraint=end)
        vehicles.append(v)
    return trips, vehicles, memo


def _plans(net: SumoNetwork, seed: int, n_requests: int = 70, n_vehicles: int = 3, params=TIGHT):
    """Whole plans of I, and each cut at a random stop (passengers on board), with the
    requests they do not serve."""
    trips, vehicles, memo = _instance(net, seed, n_requests, n_vehicles, params)
    rng = random.Random(seed)
    planned = list(trips.values())[: n_requests * 3 // 4]
    result = InsertionPlanner(InsertionConfig(n_insert_max_v=n_vehicles))(planned, vehicles, memo, params)
    plans = []
    for v in vehicles:
        plan = VehiclePlan.build(v, result.schedules[v.id], trips, memo, params)
        plans.append(plan)
        if len(plan.stops) > 4:
            k = rng.randrange(1, len(plan.stops) - 1)
            plans.append(VehiclePlan.build(plan.states[k], plan.stops[k:], trips, memo, params))
    others = [t for t in trips.values() if t.id not in result.accepted]
    return plans, trips, others, memo


def test_the_compiled_check_applies_to_a_sumo_net_only(net):
    """A memo over a SUMO net gets the compiled check; the plane and the bare net do not."""
    assert NetLegs.of(MemoOracle(net)) is not None
    assert NetLegs.of(net) is None
    assert NetLegs.of(MemoOracle(PlaneOracle())) is None


def test_a_quantile_of_learned_times_or_a_big_net_without_store_keep_python(monkeypatch):
    """Times on a quantile (a square root per leg) and rows computed on demand: no kernel."""
    from prebook_sumo.planning.offline.lns_ops import Context

    net = SumoNetwork(DEMO_NET, FACTORS)
    mean = net.free_time * 1.5
    net.set_learned_edge_times(mean, (0.3 * mean) ** 2, None, 1.2816)
    assert net.plans_on_quantile
    assert NetLegs.of(MemoOracle(net)) is None
    assert Context.build({}, MemoOracle(net), PARAMS, kernel="compiled").legs is None
    monkeypatch.setattr(local_kernel, "FULL_MATRIX_MAX_EDGES", 10)
    assert NetLegs.of(MemoOracle(SumoNetwork(DEMO_NET, FACTORS))) is None


@pytest.mark.parametrize("seed", range(12))
def test_compiled_choice_is_the_python_choice(net, seed):
    """The same (i, j) and the same bits of the objective change as min(candidates), for
    every request not served, into whole and cut plans."""
    plans, trips, others, memo = _plans(net, seed)
    legs = NetLegs.of(memo)
    assert legs is not None
    checked = found = 0
    for plan in plans:
        for trip in others:
            ref = min(candidates(plan, trip, trips, memo, TIGHT), default=None)
            got = compiled_choice(plan, trip, trips, memo, TIGHT, legs)
            assert (got is None) == (ref is None), (plan.vehicle.id, trip.id)
            if ref is not None:
                assert got[1:] == ref[1:], (plan.vehicle.id, trip.id)
                assert got[0].hex() == ref[0].hex(), (plan.vehicle.id, trip.id)
                found += 1
            checked += 1
    assert checked and found  # feasible insertions were exercised


@pytest.mark.parametrize("seed", range(4))
def test_the_fleet_stores_choices_are_each_plans_choice(net, seed):
    """best_of over the fleet's padded rows gives, per vehicle asked, compiled_choice's
    answer for the plan last set on it, to the bit, also after a row was overwritten by
    a shorter or a longer plan and for vehicles asked in any order or twice."""
    plans, trips, others, memo = _plans(net, 80 + seed)
    legs = NetLegs.of(memo)
    rng = random.Random(seed)
    fleet = FleetPositions(4)
    current = {}
    for _ in range(3):
        for v in range(4):
            plan = rng.choice(plans)
            fleet.set(v, PlanArrays.of(plan, trips, memo, legs))
            current[v] = plan
        asked = [rng.randrange(4) for _ in range(6)]
        found = 0
        for trip in others:
            got = fleet.best_of(trip, asked, legs, TIGHT)
            ref = [compiled_choice(current[v], trip, trips, memo, TIGHT, legs) for v in asked]
            assert [None if g is None else (g[0].hex(), *g[1:]) for g in got] == [
                None if r is None else (r[0].hex(), *r[1:]) for r in ref
            ]
            found += sum(g is not None for g in got)
        assert found


@pytest.mark.parametrize("seed", range(3))
def test_a_rebuilt_plans_arrays_and_sums_are_the_built_plans(net, seed):
    """A plan made by replaced() resumes its sums and its states' positions from the plan
    it was made from (with or without that plan's arrays built): the same arrays and sums,
    to the bit, as the plan built from scratch."""
    plans, trips, others, memo = _plans(net, 120 + seed, params=PARAMS)
    legs = NetLegs.of(memo)
    rng = random.Random(seed)
    made = 0
    for plan in plans:
        for trip in others[:12]:
            if rng.random() < 0.5:
                PlanArrays.of(plan, trips, memo, legs)
            found = compiled_choice(plan, trip, trips, memo, PARAMS, legs)
            if found is None:
                continue
            _, i, j = found
            pickup, dropoff = stops_for(trip)
            stops = (*plan.stops[:i], pickup, *plan.stops[i:j], dropoff, *plan.stops[j:])
            got = plan.replaced(stops, i, trips, memo, PARAMS)
            ref = VehiclePlan.build(plan.vehicle, stops, trips, memo, PARAMS)
            a, b = PlanArrays.of(got, trips, memo, legs), PlanArrays.of(ref, trips, memo, legs)
            for x, y in ((a.f, b.f), (a.i, b.i), (a.slot_f, b.slot_f), (a.slot_i, b.slot_i), (a.end, b.end)):
                assert np.array_equal(x, y, equal_nan=True)
            assert got.sums(trips, memo) == ref.sums(trips, memo)
            assert got._base is None  # both used: the base is dropped
            plan = got
            made += 1
    assert made


@pytest.mark.parametrize("seed", range(4))
def test_compiled_best_insertion_is_the_python_one(net, seed):
    """The returned insertion (schedule, evaluation, delta) equals local_best_insertion's."""
    plans, trips, others, memo = _plans(net, 50 + seed, params=PARAMS)
    legs = NetLegs.of(memo)
    for plan in plans:
        for trip in others:
            ref = local_best_insertion(plan, trip, trips, memo, PARAMS)
            got = compiled_best_insertion(plan, trip, trips, memo, PARAMS, legs)
            assert got == ref


@pytest.mark.parametrize("seed", range(3))
def test_lns_with_the_compiled_check_is_the_lns_with_python(net, seed, monkeypatch):
    """The same rounds, plan and objective with kernel compiled and python, for a fixed
    seed and number of rounds on the demo net; the compiled check did run."""
    trips, vehicles, _ = _instance(net, 300 + seed, n_requests=90, n_vehicles=5, params=PARAMS)
    calls = []

    def counted(real):
        def call(*args):
            calls.append(1)
            return real(*args)

        return call

    for kernel in ("_best", "_best_of"):  # the compiled check's entries
        monkeypatch.setattr(local_kernel, kernel, counted(getattr(local_kernel, kernel)))

    def plan(kernel: str):
        config = LnsConfig(
            time_limit=3600.0, max_iterations=80, seed=seed, candidate_vehicles=3, kernel=kernel
        )
        planner = LnsPlanner(config, InsertionPlanner(InsertionConfig(n_insert_max_v=2)))
        return planner(list(trips.values()), vehicles, net, PARAMS), planner.last_stats

    fast, fast_stats = plan("compiled")
    assert calls  # the compiled check chose the insertions
    n_calls = len(calls)
    slow, slow_stats = plan("python")
    assert len(calls) == n_calls  # and the python run did not use it
    assert fast.schedules == slow.schedules
    assert fast.objective == slow.objective
    assert (fast_stats.accepted_rounds, fast_stats.improvements) == (
        slow_stats.accepted_rounds,
        slow_stats.improvements,
    )
    assert fast_stats.improvements > 0  # the search did change the plan


def _slow_nearest(state, trip, ctx, n):
    """The rule in Python: every vehicle timed at every call, ties by index."""
    o, t_e = trip.request.origin, trip.earliest_pickup
    key = [(ctx.oracle.travel_time(p.expected_position(t_e), o, t_e), i) for i, p in enumerate(state.plans)]
    return [i for _, i in sorted(key)[:n]]


@pytest.mark.parametrize("seed", range(4))
def test_compiled_nearest_vehicles_follow_changes_and_rollbacks(net, seed):
    """After any sequence of plan changes and rollbacks the compiled nearest vehicles are
    the Python rule's, with the same times bit for bit."""
    from prebook_sumo.planning.offline.lns_ops import Context, PlanState

    plans, trips, _, memo = _plans(net, 200 + seed, n_vehicles=6)
    plans = [p for p in plans if p.vehicle.time == 0.0]  # whole days only (no request twice)
    ctx = Context.build(trips, memo, TIGHT, kernel="compiled")
    assert ctx.legs is not None
    state = PlanState.build(list(plans))
    rng = random.Random(seed)
    asked = list(trips.values())

    def check():
        for trip in rng.sample(asked, 5):
            assert state.nearest(trip, ctx, 3) == _slow_nearest(state, trip, ctx, 3)
            times = state._fleet.times_to(trip, ctx.legs)
            o, t_e = trip.request.origin, trip.earliest_pickup
            assert times.tolist() == [memo.travel_time(p.expected_position(t_e), o, t_e) for p in state.plans]

    for _ in range(40):
        state.begin()
        for _ in range(rng.randint(1, 3)):  # take a random request out of a random vehicle
            i = rng.randrange(len(state.plans))
            picks = [s.request_id for s in state.plans[i].stops if s.kind is StopKind.PICKUP]
            if picks:
                gone = rng.choice(picks)
                stops = tuple(s for s in state.plans[i].stops if s.request_id != gone)
                new = VehiclePlan.build_if_feasible(state.plans[i].vehicle, stops, trips, memo, TIGHT)
                if new is not None:
                    state.set_plan(i, new)
            check()
        if rng.random() < 0.6:
            state.rollback()
        check()


def test_plan_arrays_hold_the_plans_sums_and_the_nets_loops(net):
    """A plan's arrays carry its running sums bit for bit, and the ways around the block
    the kernel found are the network's."""
    from prebook_sumo.planning.offline.local_kernel import _LOOP_D, _LOOP_T, _SUM_D, _SUM_L, PlanArrays

    plans, trips, others, memo = _plans(net, 3)
    legs = NetLegs.of(memo)
    for plan in plans:
        arrays = PlanArrays.of(plan, trips, memo, legs)
        sums = plan.sums(trips, memo)
        assert arrays.f[_SUM_D].tolist() == list(sums.distance)
        assert arrays.f[_SUM_L].tolist() == list(sums.lateness)
        assert arrays.end[3] == sums.end_distance
        for trip in others:
            compiled_choice(plan, trip, trips, memo, TIGHT, legs)
    found = np.flatnonzero(~np.isnan(legs.edges[_LOOP_T]))
    assert len(found)  # legs to a position behind on the same edge were asked
    for e in found.tolist():
        t, d, _ = net._loop_of(e)
        assert (legs.edges[_LOOP_T, e], legs.edges[_LOOP_D, e]) == (t, d)


@pytest.mark.parametrize("seed", range(3))
def test_compiled_space_neighbours_are_the_python_rules(net, seed):
    """The requests closest in space to every request (the space-related removal) are the
    Python rule's, in its order, as requests leave and rejoin the plan (equal positions
    give equal distances: ties by rank)."""
    from prebook_sumo.planning.offline.lns_ops import Context, PlanState, nearest_in_space

    plans, trips, _, memo = _plans(net, 300 + seed, n_vehicles=4)
    plans = [p for p in plans if p.vehicle.time == 0.0]  # whole days only (no request twice)
    fast = Context.build(trips, memo, TIGHT, kernel="compiled")
    slow = Context.build(trips, memo, TIGHT, kernel="python")
    assert fast.legs is not None and slow.legs is None
    state = PlanState.build(list(plans))
    rng = random.Random(seed)
    compared = 0
    for _ in range(12):
        state.begin()
        i = rng.randrange(len(state.plans))
        picks = [s.request_id for s in state.plans[i].stops if s.kind is StopKind.PICKUP]
        if picks:
            gone = rng.choice(picks)
            stops = tuple(s for s in state.plans[i].stops if s.request_id != gone)
            new = VehiclePlan.build_if_feasible(state.plans[i].vehicle, stops, trips, memo, TIGHT)
            if new is not None:
                state.set_plan(i, new)
        for r in rng.sample(list(trips), 10):
            for n in (1, 3, 10, 100):
                got = nearest_in_space(state, fast, r, n)
                assert got == nearest_in_space(state, slow, r, n)
                compared += len(got)
        if rng.random() < 0.5:
            state.rollback()
    assert compared
    # every request served: no rejected one to leave out
    served = {r: trips[r] for r in state.where}
    fast, slow = (Context.build(served, memo, TIGHT, kernel=k) for k in ("compiled", "python"))
    assert not state.rejected(fast)
    for r in served:
        assert nearest_in_space(state, fast, r, 5) == nearest_in_space(state, slow, r, 5)
