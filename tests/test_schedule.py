"""The schedule core against hand-computed cases and brute force over stop orders."""

from __future__ import annotations

import itertools
import random

import pytest

from prebook_sumo.model import (
    EndConstraint,
    Onboard,
    Request,
    RequestKind,
    ServiceParams,
    Stop,
    StopKind,
    VehicleState,
)
from prebook_sumo.planning.schedule import best_insertion, evaluate, make_trip, stops_for

from fakes import PARAMS, PlaneOracle, pos, random_request, random_vehicle

ORACLE = PlaneOracle(speed=10.0)


def trip_of(rid: str, t_e: float, o: tuple[float, float], d: tuple[float, float], params=PARAMS):
    return make_trip(Request(rid, RequestKind.ON_DEMAND, t_e, t_e, pos(*o), pos(*d)), ORACLE, params)


def test_single_trip_hand_computed():
    """One request: wait for t_e, board 30 s, drive, objective as by hand."""
    trip = trip_of("r", 100.0, (500, 0), (1500, 0))
    veh = VehicleState("v", pos(0, 0), 0.0)
    ev = evaluate(veh, stops_for(trip), {"r": trip}, ORACLE, PARAMS, with_timings=True)
    assert ev.feasible
    # arrive at 50 s, wait to 100, board to 130, 100 s drive -> drop-off at 230, alight to 260
    assert [t.arrival for t in ev.timings] == [50.0, 230.0]
    assert ev.timings[0].service_start == 100.0
    assert ev.end_time == 260.0
    expected = 0.25 * 1.5 + 16.2 / 3600 * (230 - 100) - 10_000
    assert ev.objective == pytest.approx(expected)


def test_late_pickup_is_infeasible():
    """Arriving after t_e + max wait breaks the schedule."""
    trip = trip_of("r", 0.0, (3700, 0), (3800, 0))
    veh = VehicleState("v", pos(0, 0), 0.0)  # 370 s away, max wait 360 s
    assert not evaluate(veh, stops_for(trip), {"r": trip}, ORACLE, PARAMS).feasible
    close = VehicleState("v", pos(100, 0), 0.0)  # 360 s away: just in time
    assert evaluate(close, stops_for(trip), {"r": trip}, ORACLE, PARAMS).feasible


def test_detour_limit():
    """A second pick-up that makes the first rider's trip too long is infeasible."""
    a = trip_of("a", 0.0, (0, 0), (1000, 0))  # direct 100 s, max ride 140 + 30 = 170 s
    b = trip_of("b", 0.0, (1000, 300), (1000, 400))
    veh = VehicleState("v", pos(0, 0), 0.0)
    trips = {"a": a, "b": b}
    pa, da = stops_for(a)
    pb, db = stops_for(b)
    # a rides 30 (board) + 130 (to b) + 30 (board b) + 30 (to a's dest) = 220 s > 170 s
    assert not evaluate(veh, (pa, pb, da, db), trips, ORACLE, PARAMS).feasible
    assert evaluate(veh, (pa, da, pb, db), trips, ORACLE, PARAMS).feasible


def test_capacity():
    """A fifth passenger does not fit into a vehicle of capacity 4."""
    trips = {f"r{i}": trip_of(f"r{i}", 0.0, (0, 0), (5000, 0)) for i in range(5)}
    veh = VehicleState("v", pos(0, 0), 0.0)
    pick = tuple(stops_for(t)[0] for t in trips.values())
    drop = tuple(stops_for(t)[1] for t in trips.values())
    assert not evaluate(veh, pick + drop, trips, ORACLE, PARAMS).feasible
    assert evaluate(veh, pick[:4] + drop[:4], trips, ORACLE, PARAMS).feasible
    small = ServiceParams(capacity=2)
    assert not evaluate(veh, pick[:3] + drop[:3], trips, ORACLE, small).feasible


def test_onboard_must_be_dropped_and_ride_time_counts_from_pickup():
    """An on-board passenger must be dropped off; their ride time counts from their pick-up."""
    a = trip_of("a", 0.0, (0, 0), (1000, 0))
    veh = VehicleState("v", pos(500, 0), 100.0, onboard=(Onboard("a", 0.0),))
    assert not evaluate(veh, (), {"a": a}, ORACLE, PARAMS).feasible
    ok = evaluate(veh, (stops_for(a)[1],), {"a": a}, ORACLE, PARAMS)
    assert ok.feasible and ok.served == ("a",)
    late = VehicleState("v", pos(500, 0), 130.0, onboard=(Onboard("a", 0.0),))  # ride 180 s > 170 s
    assert not evaluate(late, (stops_for(a)[1],), {"a": a}, ORACLE, PARAMS).feasible


def test_structure_errors():
    """Drop-off before pick-up and double pick-ups are rejected."""
    a = trip_of("a", 0.0, (0, 0), (1000, 0))
    veh = VehicleState("v", pos(0, 0), 0.0)
    p, d = stops_for(a)
    assert not evaluate(veh, (d, p), {"a": a}, ORACLE, PARAMS).feasible
    assert not evaluate(veh, (p, p, d), {"a": a}, ORACLE, PARAMS).feasible
    assert not evaluate(veh, (p,), {"a": a}, ORACLE, PARAMS).feasible


def test_end_constraint():
    """A schedule must still reach the end-constraint stop in time; its drive counts."""
    a = trip_of("a", 0.0, (0, 0), (1000, 0))
    end = EndConstraint(pos(2000, 0), latest_arrival=260.0)
    veh = VehicleState("v", pos(0, 0), 0.0, end_constraint=end)
    ev = evaluate(veh, stops_for(a), {"a": a}, ORACLE, PARAMS)
    # drop-off at 130, leaves at 160, +100 s -> 260: just in time; distance 2000 m
    assert ev.feasible and ev.distance == pytest.approx(2000.0)
    tight = VehicleState("v", pos(0, 0), 0.0, end_constraint=EndConstraint(pos(2000, 0), 259.0))
    assert not evaluate(tight, stops_for(a), {"a": a}, ORACLE, PARAMS).feasible


def _all_orders(veh, trips, onboard_ids=()):
    stops = [s for t in trips.values() if t.id not in onboard_ids for s in stops_for(t)]
    stops += [stops_for(trips[r])[1] for r in onboard_ids]
    best = None
    for order in itertools.permutations(stops):
        ev = evaluate(veh, order, trips, ORACLE, PARAMS)
        if ev.feasible and (best is None or ev.objective < best):
            best = ev.objective
    return best


@pytest.mark.parametrize("seed", range(30))
def test_insertion_matches_brute_force_for_two_requests(seed):
    """Inserting a request into the optimal one-request schedule finds the best order of
    all those that keep the first request's stop order (checked by enumeration)."""
    rng = random.Random(seed)
    veh = random_vehicle(rng, "v", 0.0, extent=2000)
    r1 = make_trip(random_request(rng, "a", 60.0, extent=2000), ORACLE, PARAMS)
    r2 = make_trip(random_request(rng, "b", 90.0, extent=2000), ORACLE, PARAMS)
    trips = {"a": r1, "b": r2}
    base = stops_for(r1)
    if not evaluate(veh, base, trips, ORACLE, PARAMS).feasible:
        return
    ins = best_insertion(veh, base, r2, trips, ORACLE, PARAMS)
    brute = _all_orders(veh, trips)
    # with two requests every order keeps a's pick-up before its drop-off, so insertion
    # into (pa, da) explores all orders
    if brute is None or brute > -15_000:  # optimum does not serve both
        assert ins is None
    else:
        assert ins is not None and ins.evaluation.objective == pytest.approx(brute)


def test_insertion_respects_fixed_prefix():
    """Stops before `first` keep their place."""
    a = trip_of("a", 0.0, (0, 0), (1000, 0))
    b = trip_of("b", 0.0, (100, 0), (900, 0))
    veh = VehicleState("v", pos(0, 0), 0.0)
    base = stops_for(a)
    ins = best_insertion(veh, base, b, {"a": a, "b": b}, ORACLE, PARAMS, first=1)
    assert ins is not None and ins.schedule[0] == base[0]


def test_stop_kinds():
    p, d = stops_for(trip_of("a", 0.0, (0, 0), (1, 0)))
    assert p.kind is StopKind.PICKUP and d.kind is StopKind.DROPOFF and isinstance(p, Stop)
