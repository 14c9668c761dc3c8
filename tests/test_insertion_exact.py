"""exact_best_insertion chooses exactly what fast_best_insertion chooses: the same
schedule and the same bits of delta (or None), also where candidates tie exactly and the
local check's own minimum would break the tie otherwise; and the insertion planner built
on it gives the reference planner's whole result."""

from __future__ import annotations

import random
from dataclasses import replace

import pytest

from prebook_sumo.config import InsertionConfig
from prebook_sumo.model import EndConstraint, RequestKind, StopKind
from prebook_sumo.planning.offline import local_insert
from prebook_sumo.planning.offline.insertion import InsertionPlanner, VehiclePlan, fast_best_insertion
from prebook_sumo.planning.offline.local_insert import (
    exact_best_insertion,
    local_best_insertion,
)
from prebook_sumo.planning.schedule import evaluate, make_trip, stops_for
from test_lns_local import ORACLES, _plans

from fakes import PARAMS, random_request, random_vehicle


def _same(got, ref) -> None:
    assert (got is None) == (ref is None)
    if ref is not None:
        assert got.schedule == ref.schedule
        assert got.delta == ref.delta  # bit for bit
        assert got == ref


def _tie_requests(rng: random.Random, oracle, n: int, hours: float):
    """Pre-bookings on a coarse grid (many shared positions, whole-minute times) of which
    about half have an identical twin (same origin, destination and time): candidates
    with exactly equal objective changes abound."""
    grid, extent = rng.choice([(100.0, 3000.0), (500.0, 2000.0), (1000.0, 2000.0)])
    reqs = []
    for k in range(n):
        t = round(rng.uniform(0, hours * 3600) / 60) * 60
        r = random_request(rng, f"b{k:03d}", t, kind=RequestKind.PREBOOKED, extent=extent, grid=grid)
        reqs.append(r)
        if rng.random() < 0.5:
            reqs.append(replace(r, id=f"c{k:03d}"))
    trips = {r.id: make_trip(r, oracle, PARAMS) for r in reqs}
    vehicles = [random_vehicle(rng, f"v{k}", 0.0, extent=extent, grid=grid) for k in range(2)]
    if rng.random() < 0.5:
        end = random_vehicle(rng, "end", 0.0, extent=extent, grid=grid).position
        vehicles[1] = replace(vehicles[1], end_constraint=EndConstraint(end, hours * 3600 + 1800))
    return trips, vehicles


@pytest.mark.parametrize("oracle", ORACLES, ids=ORACLES.keys())
@pytest.mark.parametrize("seed", range(8))
def test_exact_is_the_reference_on_random_plans(oracle, seed):
    """Random whole-day plans, some cut mid-schedule, some with an end constraint."""
    net = ORACLES[oracle]
    plans, trips, others = _plans(300 + seed, net, n_requests=80, n_vehicles=4)
    found = 0
    for plan in plans:
        for trip in others:
            ref = fast_best_insertion(plan, trip, trips, net, PARAMS)
            _same(exact_best_insertion(plan, trip, trips, net, PARAMS), ref)
            found += ref is not None
    assert found


@pytest.mark.parametrize("oracle", ORACLES, ids=ORACLES.keys())
def test_exact_is_the_reference_where_candidates_tie(oracle):
    """Every insertion of a greedy day with twins on a coarse grid, into long plans (50+
    stops): the reference's choice each time, while the local check's own minimum does
    pick another one on some exact ties (so the instances do test the tie-breaking)."""
    net = ORACLES[oracle]
    calls = local_differs = longest = 0
    for seed in range(12):
        rng = random.Random(seed)
        trips, vehicles = _tie_requests(rng, net, n=40, hours=4.0)
        plans = [VehiclePlan.build(v, (), trips, net, PARAMS) for v in vehicles]
        for trip in sorted(trips.values(), key=lambda t: (t.earliest_pickup, t.id)):
            best = None
            for k, plan in enumerate(plans):
                ref = fast_best_insertion(plan, trip, trips, net, PARAMS)
                _same(exact_best_insertion(plan, trip, trips, net, PARAMS), ref)
                local_differs += local_best_insertion(plan, trip, trips, net, PARAMS) != ref
                calls += 1
                if ref is not None and (best is None or (ref.delta, k) < best[:2]):
                    best = (ref.delta, k, ref)
            if best is not None:
                _, k, ins = best
                plans[k] = VehiclePlan.build(plans[k].vehicle, ins.schedule, trips, net, PARAMS)
        longest = max(longest, *(len(p.stops) for p in plans))
    assert calls > 1000 and longest >= 50
    assert local_differs > 0


def test_exact_is_the_reference_into_a_whole_day_plan():
    """One vehicle's plan of 50+ stops (non-FIFO hourly times), every other request of
    the day tried into it and into each of its mid-day cuts."""
    net = ORACLES["hourly"]
    rng = random.Random(5)
    trips, vehicles = _tie_requests(rng, net, n=60, hours=6.0)
    order = sorted(trips.values(), key=lambda t: (t.earliest_pickup, t.id))
    result = InsertionPlanner(InsertionConfig(n_insert_max_v=1))(order[::2], vehicles[:1], net, PARAMS)
    plan = VehiclePlan.build(vehicles[0], result.schedules[vehicles[0].id], trips, net, PARAMS)
    assert len(plan.stops) >= 50
    cuts = [plan] + [
        VehiclePlan.build(plan.states[k], plan.stops[k:], trips, net, PARAMS)
        for k in range(5, len(plan.stops), 15)
    ]
    for p in cuts:
        for trip in order:
            if trip.id not in result.accepted:
                _same(
                    exact_best_insertion(p, trip, trips, net, PARAMS),
                    fast_best_insertion(p, trip, trips, net, PARAMS),
                )


@pytest.mark.parametrize("oracle", ORACLES, ids=ORACLES.keys())
@pytest.mark.parametrize("seed", range(6))
def test_insertion_planner_is_the_reference_planner(oracle, seed, monkeypatch):
    """The planner's whole result (schedules, accepted set, objective) with the exact
    check equals the result with fast_best_insertion, on tie-rich instances."""
    net = ORACLES[oracle]
    rng = random.Random(40 + seed)
    trips, vehicles = _tie_requests(rng, net, n=50, hours=4.0)
    vehicles = [*vehicles, *(random_vehicle(rng, f"w{k}", 0.0) for k in range(2))]
    planner = InsertionPlanner(InsertionConfig(n_insert_max_v=3))
    new = planner(list(trips.values()), vehicles, net, PARAMS)
    monkeypatch.setattr(local_insert, "exact_best_insertion", fast_best_insertion)
    old = planner(list(trips.values()), vehicles, net, PARAMS)
    assert new.schedules == old.schedules
    assert new.accepted == old.accepted
    assert new.objective == old.objective
    assert max(len(s) for s in new.schedules.values()) >= 20


def test_a_broken_premise_falls_back_to_the_reference(monkeypatch):
    """A (made-up) local candidate that evaluate finds infeasible: the reference answers."""
    net = ORACLES["plane"]
    plans, trips, others = _plans(9, net, n_requests=40, n_vehicles=2)
    plan = max(plans, key=lambda p: len(p.stops))
    trip = next(t for t in others if fast_best_insertion(plan, t, trips, net, PARAMS) is not None)
    real = local_insert.candidates

    def with_a_bogus_one(plan, trip, trips, oracle, params):
        yield -1e12, len(plan.stops), len(plan.stops)  # appended after the end: too late
        yield from real(plan, trip, trips, oracle, params)

    asked = []

    def reference(*args):
        asked.append(args[1].id)
        return fast_best_insertion(*args)

    late = replace(trip, latest_pickup=plan.states[-1].time - 1.0)
    trips = {**trips, late.id: late}
    monkeypatch.setattr(local_insert, "candidates", with_a_bogus_one)
    monkeypatch.setattr(local_insert, "fast_best_insertion", reference)
    got = exact_best_insertion(plan, late, trips, net, PARAMS)
    assert asked == [late.id]
    _same(got, fast_best_insertion(plan, late, trips, net, PARAMS))


@pytest.mark.parametrize("oracle", ORACLES, ids=ORACLES.keys())
@pytest.mark.parametrize("seed", range(3))
def test_resumed_evaluation_is_evaluate(oracle, seed):
    """evaluate's Evaluation of the whole schedule, bit for bit, for every (i, j) of some
    requests into random plans (infeasible ones: the same verdict and reason)."""
    net = ORACLES[oracle]
    plans, trips, others = _plans(500 + seed, net, n_requests=60, n_vehicles=3)
    feasible = 0
    for plan in plans:
        for trip in others[:15]:
            pickup, dropoff = stops_for(trip)
            n = len(plan.stops)
            for i in range(n + 1):
                for j in range(i, n + 1):
                    cand = (pickup, *plan.stops[i:j], dropoff, *plan.stops[j:])
                    ref = evaluate(plan.vehicle, plan.stops[:i] + cand, trips, net, PARAMS)
                    got = plan.evaluate_from(i, cand, trips, net, PARAMS)
                    assert (got.feasible, got.reason) == (ref.feasible, ref.reason)
                    if ref.feasible:
                        assert got == ref
                        assert got.objective == ref.objective
                        feasible += 1
    assert feasible


@pytest.mark.parametrize("oracle", ORACLES, ids=ORACLES.keys())
@pytest.mark.parametrize("seed", range(3))
def test_replaced_plan_is_the_built_plan(oracle, seed):
    """A plan rebuilt from its first changed stop (an insertion or a removal) equals the
    plan built from scratch, field by field and bit for bit; an infeasible change gives
    None both ways."""
    net = ORACLES[oracle]
    plans, trips, others = _plans(700 + seed, net, n_requests=60, n_vehicles=3)
    rng = random.Random(seed)
    built = 0
    for plan in plans:
        changes = []
        for trip in others[:10]:
            pickup, dropoff = stops_for(trip)
            n = len(plan.stops)
            i = rng.randint(0, n)
            j = rng.randint(i, n)
            changes.append(((*plan.stops[:i], pickup, *plan.stops[i:j], dropoff, *plan.stops[j:]), i))
        picks = [s.request_id for s in plan.stops if s.kind is StopKind.PICKUP]
        for gone in rng.sample(picks, min(4, len(picks))):
            k = next(n for n, s in enumerate(plan.stops) if s.request_id == gone)
            changes.append((tuple(s for s in plan.stops if s.request_id != gone), k))
        for stops, keep in changes:
            ref = VehiclePlan.build_if_feasible(plan.vehicle, stops, trips, net, PARAMS)
            # the states are made on first access: rebuild from plans made up to anywhere
            plan.states[rng.randint(0, len(plan.stops))]
            got = plan.replaced(stops, keep, trips, net, PARAMS)
            assert (got is None) == (ref is None)
            if ref is not None:
                assert (got.stops, got.objective, got.arrivals, got.starts) == (
                    ref.stops,
                    ref.objective,
                    ref.arrivals,
                    ref.starts,
                )
                assert (list(got.states), got.states.times, got.loads) == (
                    list(ref.states),
                    ref.states.times,
                    ref.loads,
                )
                assert got.states[-1] == ref.states[len(stops)] and got.states[::2] == ref.states[::2]
                assert got.sums(trips, net) == ref.sums(trips, net)
                built += 1
    assert built
