"""The bundle bounds rule out only what is infeasible, and the batched search decides as before.

Instances with future pick-ups (the vehicle waits for ``t_e``: no downward closure),
passengers on board, pinned pre-bookings and end constraints; once with a constant
factor, once with hourly factors and a leg overhead where schedules cross the hour (a
later departure can then arrive earlier). Feasibility comes from brute force over every
stop order, checked by ``evaluate``.
"""

from __future__ import annotations

import itertools
import random

import numpy as np
import pytest

from prebook_sumo.model import EndConstraint, Onboard, Request, RequestKind, VehicleState
from prebook_sumo.network.factors import TravelTimeFactors
from prebook_sumo.planning.bundles import best_schedule, grow_bundles
from prebook_sumo.planning.compiled import VehicleSearch
from prebook_sumo.planning.kernel import BatchLegs
from prebook_sumo.planning.schedule import evaluate, make_trip, stops_for

from fakes import PARAMS, PlaneOracle, pos
from test_bundles import orders


class HourlyPlane(PlaneOracle):
    """The plane oracle with a factor per hour and a leg overhead, as SumoNetwork times."""

    def __init__(self, rng: random.Random) -> None:
        super().__init__(speed=10.0)
        self.factors = TravelTimeFactors(tuple(rng.uniform(0.8, 2.0) for _ in range(24)))
        self.leg_overhead = 3.0

    def travel_time(self, a, b, t=0.0):
        if a == b:
            return 0.0
        return self.distance(a, b) / self.speed * self.factors.at(t) + self.leg_overhead

    def leg_matrices(self, positions):
        dist = np.array([[self.distance(a, b) for b in positions] for a in positions], dtype=np.float64)
        return dist / self.speed, dist


def random_waiting_case(rng, oracle, n_req):
    """A vehicle at ``t0`` (just before an hour ends), maybe with a passenger and a pinned
    pre-booking, and requests whose ``t_e`` lie up to 15 min ahead (most will wait)."""
    t0 = 3600.0 - rng.uniform(0, 600)
    extent = 2500.0

    def rp():
        return pos(round(rng.uniform(0, extent) / 100) * 100, round(rng.uniform(0, extent) / 100) * 100)

    def request(rid, t_e, kind=RequestKind.ON_DEMAND):
        o = rp()
        d = rp()
        while d == o:
            d = rp()
        rt = 0.0 if kind is RequestKind.PREBOOKED else t_e
        return make_trip(Request(rid, kind, rt, t_e, o, d), oracle, PARAMS)

    trips = {}
    onboard = ()
    fixed = []
    if rng.random() < 0.5:
        trips["ob"] = request("ob", t0 - 120)
        onboard = (Onboard("ob", t0 - 100),)
        fixed.append(stops_for(trips["ob"])[1])
    if rng.random() < 0.4:
        trips["pin"] = request("pin", t0 + rng.uniform(60, 600), RequestKind.PREBOOKED)
        fixed.extend(stops_for(trips["pin"]))
    end = EndConstraint(rp(), t0 + rng.uniform(900, 2400)) if rng.random() < 0.3 else None
    veh = VehicleState("v", rp(), t0, onboard, end)
    add = [request(f"r{i}", t0 + rng.uniform(-200, 900)) for i in range(n_req)]
    trips.update({t.id: t for t in add})
    return veh, tuple(fixed), add, trips


def feasible(veh, fixed, group, trips, oracle):
    stops = [*fixed, *(s for t in group for s in stops_for(t))]
    return any(evaluate(veh, perm, trips, oracle, PARAMS).feasible for perm in orders(stops))


def search_for(veh, fixed, add, trips, oracle):
    positions = [veh.position, *(s.position for s in fixed)]
    positions += [p for t in add for p in (t.request.origin, t.request.destination)]
    if veh.end_constraint is not None:
        positions.append(veh.end_constraint.position)
    legs = BatchLegs.build(oracle, positions)
    return VehicleSearch(veh, fixed, add, trips, oracle, PARAMS, legs, best_schedule), legs


@pytest.mark.parametrize("hourly", [False, True])
def test_bounds_never_rule_out_a_feasible_single_or_pair(hourly):
    """Every request and pair that some stop order serves feasibly passes the bounds; and
    the bounds do rule out some of the infeasible ones (they are not vacuous)."""
    rng = random.Random(7 + hourly)
    ruled = infeasible = 0
    for _ in range(120):
        oracle = HourlyPlane(rng) if hourly else PlaneOracle(speed=10.0)
        veh, fixed, add, trips = random_waiting_case(rng, oracle, 5)
        search, _ = search_for(veh, fixed, add, trips, oracle)
        alone, never = search.ruled_out()
        for t in add:
            if feasible(veh, fixed, [t], trips, oracle):
                assert t.id not in alone
            else:
                infeasible += 1
                ruled += t.id in alone
        for a, b in itertools.combinations(add, 2):
            if a.id in alone or b.id in alone:
                continue
            if feasible(veh, fixed, [a, b], trips, oracle):
                assert b.id not in never[a.id] and a.id not in never[b.id]
            else:
                infeasible += 1
                ruled += b.id in never[a.id]
    assert infeasible > 100
    assert ruled > infeasible // 5  # hourly: the bounds use the smallest factor, so they are weaker


@pytest.mark.parametrize("seed", range(30))
def test_grow_bundles_with_waiting_compiled_equals_python(seed):
    """The compiled growth (bounds, batched searches, the cap) gives the reference's family."""
    rng = random.Random(300 + seed)
    oracle = HourlyPlane(rng) if seed % 2 else PlaneOracle(speed=10.0)
    veh, fixed, add, trips = random_waiting_case(rng, oracle, 6)
    _, legs = search_for(veh, fixed, add, trips, oracle)
    cap = None if seed % 3 else 6
    want = grow_bundles(veh, fixed, add, trips, oracle, PARAMS, max_grade=4, max_bundles=cap)
    got = grow_bundles(veh, fixed, add, trips, oracle, PARAMS, max_grade=4, max_bundles=cap, legs=legs)
    assert list(got) == list(want)  # the same bundles, found in the same order
    for bundle, (sched, ev) in want.items():
        assert got[bundle][0] == sched
        assert got[bundle][1] == ev


def test_batched_searches_equal_one_by_one():
    rng = random.Random(11)
    oracle = HourlyPlane(rng)
    veh, fixed, add, trips = random_waiting_case(rng, oracle, 6)
    search, _ = search_for(veh, fixed, add, trips, oracle)
    adds = [list(g) for n in (0, 1, 2, 3) for g in itertools.combinations(add, n)]
    assert search.best_many(adds) == [search.best(a) for a in adds]
    assert any(r is not None for r in search.best_many(adds))


def test_no_bounds_when_times_are_a_quantile():
    """A quantile of learned times need not obey the triangle inequality: no bounds then."""
    rng = random.Random(5)
    veh, fixed, add, trips = random_waiting_case(rng, PlaneOracle(speed=10.0), 3)
    oracle = PlaneOracle(speed=10.0)
    oracle.plans_on_quantile = True
    search, legs = search_for(veh, fixed, add, trips, oracle)
    assert not legs.metric
    assert search.ruled_out() is None


@pytest.mark.parametrize("hourly", [False, True])
def test_a_bundle_the_relaxed_test_rules_out_has_no_feasible_superset(hourly):
    """What lets grow_bundles skip the next grade's searches: every bundle of one or two
    candidates the relaxed test proves infeasible has no feasible bundle above it (up to
    four candidates, searched exactly); and the test does prove some (not vacuous)."""
    proven = 0
    for seed in range(25):
        rng = random.Random(500 + seed)
        oracle = HourlyPlane(rng) if hourly else PlaneOracle(speed=10.0)
        veh, fixed, add, trips = random_waiting_case(rng, oracle, 6)
        search, _ = search_for(veh, fixed, add, trips, oracle)
        for size in (1, 2):
            subsets = list(itertools.combinations(range(len(add)), size))
            out = search.relaxed_out(np.array(subsets, dtype=np.int64).reshape(len(subsets), size))
            for sub, gone in zip(subsets, out, strict=True):
                if not gone:
                    continue
                proven += 1
                others = [k for k in range(len(add)) if k not in sub]
                for extra in range(0, 3):
                    for more in itertools.combinations(others, extra):
                        bundle = sorted((*sub, *more))
                        assert search.best([add[k] for k in bundle]) is None, (seed, sub, more)
    assert proven >= 20
