"""The Alonso-Mora assigner against an exhaustive brute force, plus behaviour cases.

The brute force is independent of ``prebook_sumo.planning.bundles``: it tries every subset of
assignable requests on every vehicle and every stop order of it (pruning a partial order
only when that prefix itself already breaks a time window, ride time or capacity), scores
complete orders with ``schedule.evaluate``, and combines vehicles by dynamic programming
over the requests served.
"""

from __future__ import annotations

import itertools
import random

import pytest

from prebook_sumo.config import AlonsoMoraConfig
from prebook_sumo.model import Onboard, Request, RequestKind, StopKind, VehicleState
from prebook_sumo.planning.interfaces import OnlineProblem
from prebook_sumo.planning.online.alonso_mora import AlonsoMoraAssigner
from prebook_sumo.planning.schedule import best_insertion, evaluate, make_trip, stops_for

from fakes import PARAMS, PlaneOracle, pos, random_request

ORACLE = PlaneOracle(speed=10.0)
NOW = 600.0
N_INSTANCES = 200


# -- brute force -----------------------------------------------------------------------


def brute_orders(vehicle, stops, trips, params=PARAMS):
    """Every order of ``stops`` (pick-up before drop-off) whose prefixes break no constraint."""
    picks = {s.request_id for s in stops if s.kind is StopKind.PICKUP}

    def rec(rest, pos_, t, ride, order):
        if not rest:
            yield order
            return
        for i, s in enumerate(rest):
            if s.kind is StopKind.DROPOFF and s.request_id in picks and s.request_id not in ride:
                continue
            trip = trips[s.request_id]
            arr = t + ORACLE.travel_time(pos_, s.position, t)
            if s.kind is StopKind.PICKUP:
                start = max(arr, trip.earliest_pickup)
                if start > trip.latest_pickup + 1e-6 or len(ride) + 1 > params.capacity:
                    continue
                nride = {**ride, s.request_id: start}
            else:
                start = arr
                if s.request_id not in ride or start - ride[s.request_id] > trip.max_ride_time + 1e-6:
                    continue
                nride = {k: x for k, x in ride.items() if k != s.request_id}
            yield from rec(
                rest[:i] + rest[i + 1 :], s.position, start + params.boarding_time, nride, (*order, s)
            )

    ride0 = {ob.request_id: ob.pickup_time for ob in vehicle.onboard}
    yield from rec(tuple(stops), vehicle.position, vehicle.time, ride0, ())


def brute_vehicle_costs(problem, vehicle, assignable):
    """Minimum objective of every subset of ``assignable`` the vehicle can serve."""
    trips = problem.trips
    pinned = problem.pinned.get(vehicle.id, frozenset())
    onboard = {ob.request_id for ob in vehicle.onboard}
    fixed = [stops_for(trips[r])[1] for r in onboard]
    fixed += [s for r in pinned - onboard for s in stops_for(trips[r])]
    reachable = [
        r
        for r in assignable
        if vehicle.time + ORACLE.travel_time(vehicle.position, trips[r].request.origin)
        <= trips[r].latest_pickup
    ]
    out = {}
    for k in range(len(reachable) + 1):
        for sub in itertools.combinations(reachable, k):
            stops = fixed + [s for r in sub for s in stops_for(trips[r])]
            best = None
            for order in brute_orders(vehicle, stops, trips):
                ev = evaluate(vehicle, order, trips, ORACLE, PARAMS)
                if ev.feasible and (best is None or ev.objective < best):
                    best = ev.objective
            if best is not None:
                out[frozenset(sub)] = best
    return out


def brute_force(problem):
    """Optimal total objective: accepted requests exactly once, new ones at most once."""
    accepted = {
        s.request_id
        for v, plan in problem.plans.items()
        for s in plan
        if s.kind is StopKind.PICKUP and s.request_id not in problem.pinned.get(v, frozenset())
    }
    assignable = sorted(accepted | set(problem.new))
    best = {frozenset(): 0.0}  # requests served so far -> best cost
    for v in problem.vehicles:
        costs = brute_vehicle_costs(problem, v, assignable)
        nxt = {}
        for served, c0 in best.items():
            for sub, c in costs.items():
                if sub & served:
                    continue
                key = served | sub
                if key not in nxt or c0 + c < nxt[key]:
                    nxt[key] = c0 + c
        best = nxt
    return min(c for served, c in best.items() if accepted <= served)


# -- instances -------------------------------------------------------------------------


def trip_at(rid, t_e, o, d, kind=RequestKind.ON_DEMAND):
    t_i = 0.0 if kind is RequestKind.PREBOOKED else t_e
    return make_trip(Request(rid, kind, t_i, t_e, o, d), ORACLE, PARAMS)


def random_problem(rng, *, with_pinned=False):
    """≤ 4 vehicles, ≤ 7 requests: some on board, some accepted in plans, some new."""
    extent = 1000.0
    n_veh = rng.randint(1, 4)
    trips = {}
    vehicles, plans, pinned = [], {}, {}
    n_req = rng.randint(3, 7)
    k = 0
    for i in range(n_veh):
        vid = f"v{i}"
        vpos = pos(round(rng.uniform(0, extent), -2), round(rng.uniform(0, extent), -2))
        vt = NOW + rng.choice([0.0, 0.0, 12.0, 30.0])
        onboard = ()
        plan = ()
        if k < n_req and rng.random() < 0.4:
            r = random_request(rng, f"b{k}", NOW - 120.0, extent=extent)
            r = Request(r.id, r.kind, r.request_time, r.earliest_pickup, vpos, r.destination)
            trips[r.id] = make_trip(r, ORACLE, PARAMS)
            onboard = (Onboard(r.id, NOW - 40.0),)
            plan = (stops_for(trips[r.id])[1],)
            k += 1
        veh = VehicleState(vid, vpos, vt, onboard)
        if not evaluate(veh, plan, trips, ORACLE, PARAMS).feasible:
            trips.pop(f"b{k - 1}")
            veh, plan = VehicleState(vid, vpos, vt), ()
            k -= 1
        if with_pinned and k < n_req and rng.random() < 0.5:
            r = random_request(
                rng, f"p{k}", NOW + rng.uniform(60, 300), extent=extent, kind=RequestKind.PREBOOKED
            )
            trips[r.id] = make_trip(r, ORACLE, PARAMS)
            ins = best_insertion(veh, plan, trips[r.id], trips, ORACLE, PARAMS)
            if ins is None:
                trips.pop(r.id)
            else:
                plan = ins.schedule
                pinned[vid] = frozenset((r.id,))
                k += 1
        vehicles.append(veh)
        plans[vid] = plan
    new = []
    while k < n_req:
        t_e = NOW - rng.uniform(0, 150)
        r = random_request(rng, f"r{k}", t_e, extent=extent)
        trip = make_trip(r, ORACLE, PARAMS)
        trips[r.id] = trip
        if rng.random() < 0.5:  # accepted: insert into some vehicle's plan
            order = list(range(n_veh))
            rng.shuffle(order)
            for i in order:
                ins = best_insertion(vehicles[i], plans[f"v{i}"], trip, trips, ORACLE, PARAMS)
                if ins is not None:
                    plans[f"v{i}"] = ins.schedule
                    break
            else:
                new.append(r.id)
        else:
            new.append(r.id)
        k += 1
    return OnlineProblem(NOW, tuple(vehicles), plans, tuple(new), trips, pinned)


def decision_objective(problem, decision):
    total = 0.0
    for v in problem.vehicles:
        ev = evaluate(v, decision.plans[v.id], problem.trips, ORACLE, PARAMS)
        assert ev.feasible, ev.reason
        total += ev.objective
    return total


def check_decision(problem, decision):
    """Every vehicle has a feasible plan; accepted, on-board and pinned requests are kept."""
    assert set(decision.plans) == {v.id for v in problem.vehicles}
    served = {}
    for v in problem.vehicles:
        plan = decision.plans[v.id]
        assert evaluate(v, plan, problem.trips, ORACLE, PARAMS).feasible
        for s in plan:
            if s.kind is StopKind.PICKUP:
                assert s.request_id not in served, "request served twice"
                served[s.request_id] = v.id
        for ob in v.onboard:
            assert any(s.request_id == ob.request_id for s in plan)
        for r in problem.pinned.get(v.id, frozenset()):
            assert served.get(r) == v.id, f"pinned {r} left {v.id}"
    accepted_before = {
        s.request_id for plan in problem.plans.values() for s in plan if s.kind is StopKind.PICKUP
    }
    assert accepted_before <= served.keys(), "an accepted request was dropped"
    assert decision.accepted == frozenset(r for r in problem.new if r in served)
    assert decision.rejected == frozenset(problem.new) - decision.accepted


# -- tests -----------------------------------------------------------------------------


@pytest.mark.parametrize("chunk", range(4))
def test_optimum_equals_brute_force(chunk):
    """On random small instances the ILP optimum equals the exhaustive optimum."""
    assigner = AlonsoMoraAssigner(AlonsoMoraConfig(solver="cpsat", time_limit=30.0))
    per = N_INSTANCES // 4
    for seed in range(chunk * per, (chunk + 1) * per):
        problem = random_problem(random.Random(seed))
        decision = assigner(problem, ORACLE, PARAMS)
        check_decision(problem, decision)
        assert decision.stats.optimal
        assert decision_objective(problem, decision) == pytest.approx(brute_force(problem), abs=1e-2), seed


def test_optimum_equals_brute_force_with_pinned_prebookings():
    """Pinned future pre-bookings (pick-ups that may wait) stay on their vehicle; still optimal."""
    assigner = AlonsoMoraAssigner(AlonsoMoraConfig(solver="cpsat", time_limit=30.0))
    n_pinned = 0
    for seed in range(40):
        problem = random_problem(random.Random(10_000 + seed), with_pinned=True)
        n_pinned += sum(len(p) for p in problem.pinned.values())
        decision = assigner(problem, ORACLE, PARAMS)
        check_decision(problem, decision)
        assert decision_objective(problem, decision) == pytest.approx(brute_force(problem), abs=1e-2), seed
    assert n_pinned >= 10


def test_instances_are_not_trivial():
    """The random instances contain on-board, accepted and new requests and real pooling."""
    n_onboard = n_accepted = n_new = n_shared = 0
    for seed in range(50):
        problem = random_problem(random.Random(seed))
        n_onboard += sum(v.occupancy for v in problem.vehicles)
        n_accepted += sum(1 for p in problem.plans.values() for s in p if s.kind is StopKind.PICKUP)
        n_new += len(problem.new)
        decision = AlonsoMoraAssigner()(problem, ORACLE, PARAMS)
        n_shared += sum(1 for p in decision.plans.values() if sum(s.kind is StopKind.PICKUP for s in p) >= 2)
    assert min(n_onboard, n_accepted, n_new, n_shared) >= 10


def test_moves_accepted_request_to_a_better_vehicle():
    """An accepted, not yet picked-up request moves to a vehicle that now stands next to it."""
    trip = trip_at("a", NOW - 30, pos(1000, 0), pos(2000, 0))
    far = VehicleState("far", pos(0, 2000), NOW)  # 300 s away: feasible but slow
    near = VehicleState("near", pos(1000, 100), NOW)  # 10 s away
    trips = {"a": trip}
    plan_far = stops_for(trip)
    assert evaluate(far, plan_far, trips, ORACLE, PARAMS).feasible
    problem = OnlineProblem(NOW, (far, near), {"far": plan_far, "near": ()}, (), trips)
    for solver in ("cpsat", "highs", "scip"):
        decision = AlonsoMoraAssigner(AlonsoMoraConfig(solver=solver))(problem, ORACLE, PARAMS)
        check_decision(problem, decision)
        assert decision.plans["far"] == ()
        assert [s.request_id for s in decision.plans["near"]] == ["a", "a"]
        before = sum(evaluate(v, problem.plans[v.id], trips, ORACLE, PARAMS).objective for v in (far, near))
        assert decision_objective(problem, decision) < before


def test_pinned_request_stays_even_if_another_vehicle_is_better():
    """A pinned request is not moved although the other vehicle would serve it more cheaply."""
    trip = trip_at("p", NOW + 200, pos(1000, 0), pos(2000, 0), RequestKind.PREBOOKED)
    far = VehicleState("far", pos(0, 2000), NOW)
    near = VehicleState("near", pos(1000, 100), NOW)
    trips = {"p": trip}
    problem = OnlineProblem(
        NOW, (far, near), {"far": stops_for(trip), "near": ()}, (), trips, {"far": frozenset({"p"})}
    )
    decision = AlonsoMoraAssigner()(problem, ORACLE, PARAMS)
    check_decision(problem, decision)
    assert [s.request_id for s in decision.plans["far"]] == ["p", "p"]


def test_rejects_unservable_and_accepts_servable_new_request():
    """A new request no vehicle can reach in time is rejected; a reachable one accepted."""
    ok = trip_at("ok", NOW, pos(100, 0), pos(900, 0))
    far = trip_at("far", NOW - 300, pos(5000, 5000), pos(5100, 5000))
    veh = VehicleState("v", pos(0, 0), NOW)
    problem = OnlineProblem(NOW, (veh,), {"v": ()}, ("ok", "far"), {"ok": ok, "far": far})
    decision = AlonsoMoraAssigner()(problem, ORACLE, PARAMS)
    assert decision.accepted == {"ok"} and decision.rejected == {"far"}
    check_decision(problem, decision)


def test_limits_keep_decisions_feasible():
    """With tight limits (grade 1, few bundles, 1 candidate vehicle) decisions stay valid."""
    cfg = AlonsoMoraConfig(max_grade=1, max_bundles_per_vehicle=3, candidate_vehicles=1)
    for seed in range(30):
        problem = random_problem(random.Random(500 + seed))
        decision = AlonsoMoraAssigner(cfg)(problem, ORACLE, PARAMS)
        check_decision(problem, decision)
        assert decision_objective(problem, decision) >= brute_force(problem) - 1e-2


def test_infeasible_current_plan_is_replaced_or_kept_as_fallback():
    """A vehicle that fell behind its plan still gets a plan and its accepted request is served."""
    trip = trip_at("a", NOW - 300, pos(1000, 0), pos(2000, 0))  # latest pick-up NOW + 60
    late = VehicleState("late", pos(0, 2000), NOW)  # 300 s away: too late
    problem = OnlineProblem(NOW, (late,), {"late": stops_for(trip)}, (), {"a": trip})
    decision = AlonsoMoraAssigner()(problem, ORACLE, PARAMS)
    assert decision.plans["late"] == stops_for(trip)
    helper = VehicleState("helper", pos(1000, 200), NOW)  # 20 s away
    problem = OnlineProblem(NOW, (late, helper), {"late": stops_for(trip), "helper": ()}, (), {"a": trip})
    decision = AlonsoMoraAssigner()(problem, ORACLE, PARAMS)
    check_decision(problem, decision)
    assert decision.plans["late"] == ()


def test_problem_validation():
    """A request planned on two vehicles, or without its TripSpec, is a caller error."""
    trip = trip_at("a", NOW, pos(1000, 0), pos(2000, 0))
    v1, v2 = VehicleState("v1", pos(0, 0), NOW), VehicleState("v2", pos(0, 0), NOW)
    problem = OnlineProblem(NOW, (v1, v2), {"v1": stops_for(trip), "v2": stops_for(trip)}, (), {"a": trip})
    with pytest.raises(ValueError, match="both"):
        AlonsoMoraAssigner()(problem, ORACLE, PARAMS)
    # a plan naming a request whose TripSpec is missing (trips holds the rest of the day)
    day = {f"r{k}": trip_at(f"r{k}", NOW + k, pos(1000, 0), pos(2000, 0)) for k in range(50)}
    lost = OnlineProblem(NOW, (v1, v2), {"v1": stops_for(trip), "v2": ()}, (), day)
    with pytest.raises(ValueError, match=r"v1: requests \['a'\] have no TripSpec"):
        AlonsoMoraAssigner()(lost, ORACLE, PARAMS)


def test_backends_agree_on_assignment_ilps():
    """CP-SAT, HiGHS and SCIP reach the same optimum on the assigner's own ILPs."""
    from prebook_sumo.planning.online.ilp import BACKENDS, SolverOptions, solve

    assigner = AlonsoMoraAssigner()
    n_columns = 0
    for seed in range(20):
        model, _ = assigner.build(random_problem(random.Random(700 + seed)), ORACLE, PARAMS)
        n_columns += len(model.columns)
        sols = [solve(model, b, SolverOptions(20.0, 2)) for b in BACKENDS.values()]
        assert all(s.optimal for s in sols)
        assert len({s.objective for s in sols}) == 1
    assert n_columns > 200
