"""The local insertion check of the LNS gives the reference's verdicts and objective
changes: every candidate (i, j) it yields is feasible with the same objective change as a
full :func:`evaluate`, every candidate it leaves out is infeasible, and its best insertion
is :func:`fast_best_insertion`'s."""

from __future__ import annotations

import random
from dataclasses import replace

import pytest

from prebook_sumo.config import InsertionConfig
from prebook_sumo.model import EndConstraint, Position, Request, RequestKind, StopKind, TripSpec, VehicleState
from prebook_sumo.planning.offline.insertion import InsertionPlanner, VehiclePlan, fast_best_insertion
from prebook_sumo.planning.offline.local_insert import candidates, local_best_insertion
from prebook_sumo.planning.schedule import evaluate, make_trip, stops_for
from test_offline import ORACLE

from fakes import PARAMS, PlaneOracle, pos, random_request, random_vehicle


class HourlyPlane(PlaneOracle):
    """Plane travel times scaled by a factor that jumps every 10 minutes (up and down):
    not FIFO, so a later departure can arrive earlier, as with hourly factors."""

    FACTORS = (1.0, 1.7, 0.6, 1.3, 0.8, 2.0)

    def travel_time(self, a: Position, b: Position, t: float = 0.0) -> float:
        return self.distance(a, b) / self.speed * self.FACTORS[int(t // 600) % len(self.FACTORS)]


ORACLES = {"plane": ORACLE, "hourly": HourlyPlane(speed=10.0)}


def _plans(seed: int, oracle, n_requests: int, n_vehicles: int):
    """Whole-day plans of I on a random instance, some cut mid-schedule (passengers on
    board) and some with an end constraint; plus requests none of them serves."""
    rng = random.Random(seed)
    reqs = [
        random_request(rng, f"r{k:03d}", round(rng.uniform(0, 7200)), kind=RequestKind.PREBOOKED)
        for k in range(n_requests)
    ]
    trips = {r.id: make_trip(r, oracle, PARAMS) for r in reqs}
    vehicles = [random_vehicle(rng, f"v{k}", 0.0) for k in range(n_vehicles)]
    for k, v in enumerate(vehicles):
        if k % 2:
            end = random_vehicle(rng, "end", 0.0).position
            vehicles[k] = replace(v, end_constraint=EndConstraint(end, rng.uniform(7200, 9000)))
    planned = list(trips.values())[: n_requests * 3 // 4]
    result = InsertionPlanner(InsertionConfig(n_insert_max_v=n_vehicles))(planned, vehicles, oracle, PARAMS)
    plans = []
    for v in vehicles:
        plan = VehiclePlan.build(v, result.schedules[v.id], trips, oracle, PARAMS)
        plans.append(plan)
        if len(plan.stops) > 4:
            k = rng.randrange(1, len(plan.stops) - 1)
            plans.append(VehiclePlan.build(plan.states[k], plan.stops[k:], trips, oracle, PARAMS))
    others = [t for t in trips.values() if t.id not in result.accepted]
    return plans, trips, others


def _reference(plan, trip, trips, oracle):
    """Every (i, j) by full evaluation: objective change of the feasible ones."""
    return _reference_with(plan, trip, trips, oracle, PARAMS)


def _reference_with(plan, trip, trips, oracle, params):
    pickup, dropoff = stops_for(trip)
    out = {}
    n = len(plan.stops)
    for i in range(n + 1):
        for j in range(i, n + 1):
            cand = (*plan.stops[:i], pickup, *plan.stops[i:j], dropoff, *plan.stops[j:])
            ev = evaluate(plan.vehicle, cand, trips, oracle, params)
            if ev.feasible:
                out[i, j] = ev.objective - plan.objective
    return out


@pytest.mark.parametrize("oracle", ORACLES, ids=ORACLES.keys())
@pytest.mark.parametrize("seed", range(6))
def test_candidates_match_full_evaluation(oracle, seed):
    """Same feasible (i, j) and the same objective change as evaluate, on every candidate."""
    net = ORACLES[oracle]
    plans, trips, others = _plans(seed, net, n_requests=48, n_vehicles=3)
    checked = feasible = 0
    for plan in plans:
        for trip in others[:12]:
            ref = _reference(plan, trip, trips, net)
            got = {(i, j): cost for cost, i, j in candidates(plan, trip, trips, net, PARAMS)}
            assert set(got) == set(ref), (plan.vehicle.id, trip.id)
            for key, cost in got.items():
                assert cost == pytest.approx(ref[key], abs=1e-6)
            checked += 1
            feasible += bool(ref)
    assert checked and feasible  # the instances do exercise feasible insertions


@pytest.mark.parametrize("oracle", ORACLES, ids=ORACLES.keys())
@pytest.mark.parametrize("seed", range(10))
def test_best_insertion_is_the_reference(oracle, seed):
    """local_best_insertion returns fast_best_insertion's schedule and delta (or None)."""
    net = ORACLES[oracle]
    plans, trips, others = _plans(100 + seed, net, n_requests=80, n_vehicles=4)
    for plan in plans:
        for trip in others:
            fast = fast_best_insertion(plan, trip, trips, net, PARAMS)
            local = local_best_insertion(plan, trip, trips, net, PARAMS)
            assert (fast is None) == (local is None), (plan.vehicle.id, trip.id)
            if fast is not None:
                assert local.schedule == fast.schedule
                assert local.delta == fast.delta
                assert local.evaluation.feasible


def test_plan_sums_add_up_to_the_objective():
    """The running sums of a plan give evaluate's objective."""
    for oracle in ORACLES.values():
        plans, trips, _ = _plans(7, oracle, n_requests=40, n_vehicles=3)
        for plan in plans:
            sums = plan.sums(trips, oracle)
            served = sum(s.kind is StopKind.DROPOFF for s in plan.stops)
            total = (
                PARAMS.c_dis_per_m * (sums.distance[-1] + sums.end_distance)
                + PARAMS.c_vot_per_s * sums.lateness[-1]
                - PARAMS.penalty * served
            )
            assert total == pytest.approx(plan.objective, abs=1e-6)


def test_an_empty_plan_takes_the_direct_trip():
    """One candidate into an empty plan: (0, 0), whose cost is the direct trip's."""
    rng = random.Random(1)
    v = VehicleState("v", random_vehicle(rng, "v", 0.0).position, 0.0)
    r = random_request(rng, "r", 600.0, kind=RequestKind.PREBOOKED)
    trips = {"r": make_trip(r, ORACLE, PARAMS)}
    plan = VehiclePlan.build(v, (), trips, ORACLE, PARAMS)
    (cost, i, j), *rest = list(candidates(plan, trips["r"], trips, ORACLE, PARAMS))
    assert (i, j, rest) == (0, 0, [])
    assert cost == pytest.approx(local_best_insertion(plan, trips["r"], trips, ORACLE, PARAMS).delta)


class TableOracle(PlaneOracle):
    """Plane distances; travel times from a table (no triangle inequality), 100 s else."""

    def __init__(self, times: dict[tuple[str, str], float]) -> None:
        super().__init__()
        self.times = times

    def travel_time(self, a: Position, b: Position, t: float = 0.0) -> float:
        return 0.0 if a == b else self.times.get((a.edge, b.edge), 100.0)


def test_a_passenger_picked_up_earlier_is_checked_after_the_times_agree():
    """A shortcut (no triangle inequality) picks X up 30 s earlier; the times agree with
    the plan again at Y's pick-up (waited for), but X now rides too long: infeasible."""
    S, P, A, Q, B, C, D = (pos(100 * k, 0) for k in range(7))
    net = TableOracle(
        {
            (S.edge, A.edge): 50.0, (A.edge, B.edge): 10.0, (B.edge, C.edge): 40.0,
            (C.edge, D.edge): 10.0, (S.edge, P.edge): 5.0, (P.edge, A.edge): 5.0,
            (A.edge, Q.edge): 5.0, (Q.edge, B.edge): 5.0,
        }
    )  # fmt: skip
    params = replace(PARAMS, boarding_time=10.0)

    def trip(rid, t_e, o, d, max_ride):
        r = Request(rid, RequestKind.PREBOOKED, 0.0, t_e, o, d)
        return TripSpec(r, 1.0, 1.0, t_e + 360.0, max_ride)

    trips = {
        "X": trip("X", 0.0, A, C, 100.0),
        "Y": trip("Y", 100.0, B, D, 500.0),
        "N": trip("N", 0.0, P, Q, 500.0),
    }
    (xp, xd), (yp, yd) = stops_for(trips["X"]), stops_for(trips["Y"])
    plan = VehiclePlan.build(VehicleState("v", S, 0.0), (xp, yp, xd, yd), trips, net, params)
    assert plan.starts == [50.0, 100.0, 150.0, 170.0]  # X rides exactly 100 s, its limit
    ref = _reference_with(plan, trips["N"], trips, net, params)
    got = {(i, j): cost for cost, i, j in candidates(plan, trips["N"], trips, net, params)}
    assert (0, 1) not in ref  # X picked up at 20 s, dropped off at 150 s
    assert set(got) == set(ref)
    for key, cost in got.items():
        assert cost == pytest.approx(ref[key], abs=1e-6)


def _slow_nearest(self, trip, ctx, n):
    """The uncached rule: every vehicle re-timed at every call."""
    o, t_e = trip.request.origin, trip.earliest_pickup
    key = [(ctx.oracle.travel_time(p.expected_position(t_e), o, t_e), i) for i, p in enumerate(self.plans)]
    return [i for _, i in sorted(key)[:n]]


@pytest.mark.parametrize("oracle", ORACLES, ids=ORACLES.keys())
@pytest.mark.parametrize("seed", range(3))
def test_lns_with_the_fast_paths_is_the_lns_with_the_reference(oracle, seed, monkeypatch):
    """The same rounds, plan and objective as with fast_best_insertion's choices and
    objective changes (evaluated on the whole schedule) and uncached nearest vehicles (the
    slow reference), for a fixed seed and number of rounds."""
    from prebook_sumo.config import LnsConfig
    from prebook_sumo.planning.offline import lns_ops
    from prebook_sumo.planning.offline.lns import LnsPlanner

    net = ORACLES[oracle]
    rng = random.Random(seed)
    reqs = [
        random_request(rng, f"r{k:03d}", round(rng.uniform(0, 5400)), kind=RequestKind.PREBOOKED)
        for k in range(90)
    ]
    trips = [make_trip(r, net, PARAMS) for r in reqs]
    vehicles = [random_vehicle(rng, f"v{k}", 0.0) for k in range(8)]

    def plan():
        config = LnsConfig(time_limit=3600.0, max_iterations=120, seed=seed, candidate_vehicles=3)
        planner = LnsPlanner(config, InsertionPlanner(InsertionConfig(n_insert_max_v=2)))
        return planner(trips, vehicles, net, PARAMS), planner.last_stats

    def reference_choice(plan, trip, ctx):
        """fast_best_insertion's (i, j), with its evaluated objective change."""
        ins = fast_best_insertion(plan, trip, ctx.trips, ctx.oracle, ctx.params)
        if ins is None:
            return None
        j = next(k for k, s in enumerate(ins.schedule) if s.request_id == trip.id and k > ins.unchanged) - 1
        return lns_ops.Option(ins.delta, ins.unchanged, j)

    fast, fast_stats = plan()
    monkeypatch.setattr(lns_ops, "local_choice", reference_choice)
    monkeypatch.setattr(lns_ops.PlanState, "nearest", _slow_nearest)
    slow, slow_stats = plan()
    assert fast.schedules == slow.schedules
    assert fast.objective == slow.objective
    assert (fast_stats.accepted_rounds, fast_stats.improvements) == (
        slow_stats.accepted_rounds,
        slow_stats.improvements,
    )
    assert fast_stats.improvements > 0  # the search did change the plan


@pytest.mark.parametrize("seed", range(4))
def test_cached_nearest_vehicles_follow_changes_and_rollbacks(seed):
    """After any sequence of plan changes and rollbacks the cached nearest vehicles are
    the uncached rule's."""
    from prebook_sumo.planning.offline.lns_ops import Context, PlanState

    net = ORACLES["hourly"]
    plans, trips, _ = _plans(200 + seed, net, n_requests=60, n_vehicles=6)
    plans = [p for p in plans if p.vehicle.time == 0.0]  # whole days only (no request twice)
    ctx = Context.build(trips, net, PARAMS)
    state = PlanState.build(list(plans))
    rng = random.Random(seed)
    asked = list(trips.values())
    for _ in range(60):
        state.begin()
        for _ in range(rng.randint(1, 3)):  # take a random request out of a random vehicle
            i = rng.randrange(len(state.plans))
            picks = [s.request_id for s in state.plans[i].stops if s.kind is StopKind.PICKUP]
            if picks:
                gone = rng.choice(picks)
                stops = tuple(s for s in state.plans[i].stops if s.request_id != gone)
                new = VehiclePlan.build_if_feasible(state.plans[i].vehicle, stops, trips, net, PARAMS)
                if new is not None:
                    state.set_plan(i, new)
            for trip in rng.sample(asked, 5):
                assert state.nearest(trip, ctx, 3) == _slow_nearest(state, trip, ctx, 3)
        if rng.random() < 0.6:
            state.rollback()
        for trip in rng.sample(asked, 5):
            assert state.nearest(trip, ctx, 3) == _slow_nearest(state, trip, ctx, 3)


def _slow_rejected_to_retry(state, ctx, removed, n):
    """The scan of every request of the day (the rule before the rejected index)."""
    import bisect
    import heapq

    if n == 0 or not removed:
        return []
    times = sorted(ctx.trips[r].earliest_pickup for r in removed)
    gone = set(removed)
    rejected = (r for r in ctx.order if r not in state.where and r not in gone)

    def gap(r):
        t = ctx.trips[r].earliest_pickup
        j = bisect.bisect_left(times, t)
        return min(abs(times[m] - t) for m in (j - 1, j) if 0 <= m < len(times)), ctx.rank[r]

    return heapq.nsmallest(n, rejected, key=gap)


@pytest.mark.parametrize("seed", range(4))
def test_rejected_index_follows_changes_and_rollbacks(seed):
    """After any sequence of removals, insertions and rollbacks the kept list of rejected
    requests is the scan's, and the rejected requests retried are the scan's choice, with
    many requests sharing an earliest pick-up (times on a 5-minute grid: ties on both
    sides of a removed request)."""
    from prebook_sumo.planning.offline.lns_ops import (
        Context,
        PlanState,
        regret_insert,
        rejected_to_retry,
        remove,
    )

    net = ORACLES["hourly"]
    rng = random.Random(seed)
    reqs = [
        random_request(rng, f"r{k:03d}", 300 * rng.randrange(0, 24), kind=RequestKind.PREBOOKED)
        for k in range(70)
    ]
    trips = {r.id: make_trip(r, net, PARAMS) for r in reqs}
    vehicles = [random_vehicle(rng, f"v{k}", 0.0) for k in range(4)]
    first = InsertionPlanner(InsertionConfig(n_insert_max_v=2))(list(trips.values()), vehicles, net, PARAMS)
    plans = [VehiclePlan.build(v, first.schedules[v.id], trips, net, PARAMS) for v in vehicles]
    ctx = Context.build(trips, net, PARAMS)
    state = PlanState.build(plans)
    checked = 0
    for _ in range(80):
        state.begin()
        served = sorted(state.where)
        gone = remove(state, ctx, rng.sample(served, min(len(served), rng.randint(1, 4))))
        want = [k for k, r in enumerate(ctx.order) if r not in state.where]
        assert state.rejected(ctx) == want
        for n in (0, 1, 3, 10, 100):
            assert rejected_to_retry(state, ctx, gone, n) == _slow_rejected_to_retry(state, ctx, gone, n)
            checked += 1
        pool = gone + rejected_to_retry(state, ctx, gone, 5)
        regret_insert(state, ctx, pool, 2, 2)
        assert state.rejected(ctx) == [k for k, r in enumerate(ctx.order) if r not in state.where]
        if rng.random() < 0.5:
            state.rollback()
        assert state.rejected(ctx) == [k for k, r in enumerate(ctx.order) if r not in state.where]
    assert checked and len(state.rejected(ctx)) > 5
