"""The large-neighbourhood search (LNS) offline planner: feasible, never worse than its
start plan, deterministic for a seed, and at the enumerated optimum of tiny instances."""

from __future__ import annotations

import itertools
import os
import random
import subprocess
import sys
from dataclasses import replace
from pathlib import Path

import pandas as pd
import pytest

from prebook_sumo.config import FboConfig, InsertionConfig, LnsConfig, load_config
from prebook_sumo.errors import ConfigError
from prebook_sumo.model import Position, Request, RequestKind, Stop, StopKind, VehicleState
from prebook_sumo.network.oracle import SumoNetwork, TravelTimeFactors
from prebook_sumo.planning.offline.fbo import FboPlanner
from prebook_sumo.planning.offline.insertion import InsertionPlanner, VehiclePlan, fast_best_insertion
from prebook_sumo.planning.offline.lns import (
    SCORE_BEST,
    WEIGHT_FLOOR,
    LnsPlanner,
    OperatorWeights,
)
from prebook_sumo.planning.offline.lns_ops import (
    DESTROY,
    Context,
    PlanState,
    pick_seed,
    remove,
    repair_all,
)
from prebook_sumo.planning.offline.memo import MemoOracle
from prebook_sumo.planning.operator import PREBOOKING
from prebook_sumo.planning.schedule import evaluate, make_trip, stops_for
from prebook_sumo.results.audit import audit_run
from prebook_sumo.simulation.loop import run
from test_offline import ORACLE, check_result, myopic_case, random_instance

from conftest import DEMO_CONFIG
from fakes import PARAMS, random_request, random_vehicle

FBO = FboConfig(n_batch_c=1, n_batch_max_s=4, time_limit=5.0)
STARTS = {
    "from_insertion": lambda: InsertionPlanner(InsertionConfig(n_insert_max_v=25)),
    "from_insertion_1": lambda: InsertionPlanner(InsertionConfig(n_insert_max_v=1)),
    "from_fbo": lambda: FboPlanner(FBO),
}
SEARCH = LnsConfig(time_limit=3600.0, max_iterations=150, seed=3)


def lns(start: str = "from_insertion", **changes) -> LnsPlanner:
    return LnsPlanner(replace(SEARCH, **changes), STARTS[start]())


@pytest.mark.parametrize("start", STARTS)
@pytest.mark.parametrize(
    "variant",
    [
        {"acceptance": "improve"},
        {"acceptance": "annealing", "temperature": 2000.0},
        {"operator_weights": "adaptive", "weight_segment": 10, "focus": "rejected"},
        {"initial_repair": True},
    ],
    ids=["improve", "annealing", "adaptive_focus", "initial_repair"],
)
@pytest.mark.parametrize("seed", [0, 1, 2])
def test_never_infeasible_never_worse(start, variant, seed):
    """Every schedule passes evaluate; objective and served count never worse than the start."""
    trips, vehicles = random_instance(seed, n_requests=30, n_vehicles=3, horizon=3600.0)
    first = STARTS[start]()(trips, vehicles, ORACLE, PARAMS)
    planner = lns(start, **variant)
    result = planner(trips, vehicles, ORACLE, PARAMS)
    check_result(result, trips, vehicles)
    assert result.objective <= first.objective + 1e-6
    assert len(result.accepted) >= len(first.accepted)  # P dominates the objective
    st = planner.last_stats
    assert (st.start_served, st.start_objective) == (len(first.accepted), pytest.approx(first.objective))
    assert st.iterations == SEARCH.max_iterations
    assert sum(st.tries.values()) == st.iterations and set(st.tries) <= set(DESTROY)


def test_improves_on_random_instances():
    """On loaded instances the search lowers insertion's objective on every seed and serves
    more on most (a search that never moves would fail both)."""
    more = 0
    for seed in range(6):
        trips, vehicles = random_instance(seed, n_requests=30, n_vehicles=3, horizon=3600.0)
        first = InsertionPlanner()(trips, vehicles, ORACLE, PARAMS)
        result = lns()(trips, vehicles, ORACLE, PARAMS)
        assert result.objective < first.objective - 0.1
        more += len(result.accepted) > len(first.accepted)
    assert more >= 4


def test_adaptive_weights_follow_the_paying_operator():
    """An operator that scores in every round gains weight over one that never does; an
    operator untried in a segment keeps its weight; none falls below the floor; a seed
    draws the same operators."""
    w = OperatorWeights(["a", "b", "c"], segment=4, reaction=0.5)
    for _ in range(20):
        w.record(0, SCORE_BEST)
        w.record(1, 0.0)
    assert w.weights[0] > 2.5 and w.weights[1] == WEIGHT_FLOOR and w.weights[2] == 1.0
    draws = [w.draw(random.Random(7)) for _ in range(3)]
    assert len(set(draws)) == 1
    many = random.Random(1)
    picked = [w.draw(many) for _ in range(2000)]
    assert picked.count(0) > 10 * picked.count(1)


def test_adaptive_search_is_deterministic_and_shifts_its_rounds():
    """With adaptive weights the same seed gives the same plan, and the rounds are no longer
    spread evenly: the weights at the end differ from the start's."""
    trips, vehicles = random_instance(5, n_requests=30, n_vehicles=3, horizon=3600.0)
    runs = [lns(seed=11, operator_weights="adaptive", weight_segment=10) for _ in range(2)]
    a, b = (p(trips, vehicles, ORACLE, PARAMS) for p in runs)
    assert a.schedules == b.schedules and a.objective == b.objective
    st = runs[0].last_stats
    assert set(st.weights) == set(DESTROY) and any(abs(v - 1.0) > 1e-9 for v in st.weights.values())
    assert runs[0].last_stats.tries == runs[1].last_stats.tries


@pytest.mark.parametrize("seed", [0, 1, 2, 3])
def test_initial_repair_leaves_no_rejected_request_insertable(seed):
    """After the repair pass over the start plan no rejected request has a feasible
    insertion into any vehicle (checked by the reference insertion), every schedule stays
    feasible, and the pass inserted exactly the difference in served requests."""
    trips, vehicles = random_instance(seed, n_requests=40, n_vehicles=3, horizon=3600.0)
    start = InsertionPlanner(InsertionConfig(n_insert_max_v=1))(trips, vehicles, ORACLE, PARAMS)
    by_id = {t.id: t for t in trips}
    plans = [VehiclePlan.build(v, start.schedules[v.id], by_id, ORACLE, PARAMS) for v in vehicles]
    state, ctx = PlanState.build(plans), Context.build(by_id, ORACLE, PARAMS)
    inserted = repair_all(state, ctx, k=2, n_vehicles=len(vehicles))
    assert len(state.where) == len(start.accepted) + inserted
    for p in state.plans:
        assert evaluate(p.vehicle, p.stops, by_id, ORACLE, PARAMS).feasible
    for r in set(by_id) - set(state.where):
        assert all(fast_best_insertion(p, by_id[r], by_id, ORACLE, PARAMS) is None for p in state.plans), r


def test_initial_repair_counts_in_the_search():
    """The search with the pass reports what it inserted; both plans pass the audit."""
    trips, vehicles = random_instance(2, n_requests=40, n_vehicles=3, horizon=3600.0)
    runs = {on: lns("from_insertion_1", initial_repair=on, max_iterations=20) for on in (True, False)}
    results = {on: p(trips, vehicles, ORACLE, PARAMS) for on, p in runs.items()}
    for r in results.values():
        check_result(r, trips, vehicles)
    assert runs[True].last_stats.initial_inserted > 0 and runs[False].last_stats.initial_inserted == 0


def test_focused_seeds_sit_next_to_a_rejected_request():
    """With focus on rejected requests the seed of a removal is accepted and no accepted
    request lies nearer in earliest pick-up to some rejected one; without, any accepted."""
    trips, vehicles = random_instance(4, n_requests=40, n_vehicles=2, horizon=3600.0)
    start = InsertionPlanner(InsertionConfig(n_insert_max_v=1))(trips, vehicles, ORACLE, PARAMS)
    by_id = {t.id: t for t in trips}
    plans = [VehiclePlan.build(v, start.schedules[v.id], by_id, ORACLE, PARAMS) for v in vehicles]
    state = PlanState.build(plans)
    ctx = Context.build(by_id, ORACLE, PARAMS, focus_rejected=True)
    rejected = [r for r in ctx.order if r not in state.where]
    assert rejected and state.where
    t = {r: by_id[r].earliest_pickup for r in by_id}
    rng = random.Random(0)
    for _ in range(30):
        seed = pick_seed(rng, state, ctx)
        assert seed in state.where
        gaps = {r: min(abs(t[a] - t[r]) for a in state.where) for r in rejected}
        assert any(abs(t[seed] - t[r]) == gaps[r] for r in rejected)
    plain = Context.build(by_id, ORACLE, PARAMS)
    assert {pick_seed(rng, state, plain) for _ in range(200)} == set(state.where)


def test_budget_counts_on_the_given_clock():
    """time_limit is measured on the planner's budget clock (wall time unless a benchmark
    passes another, e.g. CPU time): a clock that ticks once per reading stops the search
    after time_limit - 1 rounds, whatever the wall time."""
    ticks = itertools.count()
    trips, vehicles = random_instance(3, n_requests=30, n_vehicles=3, horizon=3600.0)
    config = replace(SEARCH, time_limit=10.0, max_iterations=1_000_000, max_stall=0)
    planner = LnsPlanner(config, STARTS["from_insertion"](), budget_clock=lambda: float(next(ticks)))
    check_result(planner(trips, vehicles, ORACLE, PARAMS), trips, vehicles)
    assert planner.last_stats.iterations == 9


def test_deterministic_for_a_seed():
    """The same seed gives the same plan; the run is bounded by iterations, not time."""
    trips, vehicles = random_instance(5, n_requests=30, n_vehicles=3, horizon=3600.0)
    a = lns(seed=11)(trips, vehicles, ORACLE, PARAMS)
    b = lns(seed=11)(trips, vehicles, ORACLE, PARAMS)
    assert a.schedules == b.schedules and a.objective == b.objective


RUN_IN_CHILD = """
import sys
sys.path[:0] = [{tests!r}]
from test_lns import lns, random_instance, ORACLE, PARAMS
trips, vehicles = random_instance(5, n_requests=30, n_vehicles=3, horizon=3600.0)
planner = lns(seed=11)
result = planner(trips, vehicles, ORACLE, PARAMS)
print(sorted((v, [(s.kind.value, s.request_id) for s in st]) for v, st in result.schedules.items()))
print(planner.last_stats.accepted_rounds, planner.last_stats.wins)  # the search's path
"""


def test_deterministic_across_processes():
    """The plan does not depend on the process's string-hash seed (set iteration order)."""
    code = RUN_IN_CHILD.format(tests=str(Path(__file__).parent))
    out = [
        subprocess.run(
            [sys.executable, "-c", code],
            env={**os.environ, "PYTHONHASHSEED": seed},
            capture_output=True,
            text=True,
            check=True,
        ).stdout
        for seed in ("1", "2")
    ]
    assert out[0] == out[1] and "r" in out[0]


def test_zero_iterations_returns_the_start_plan():
    """max_iterations = 0 hands back the start plan unchanged."""
    trips, vehicles = random_instance(1, n_requests=20, n_vehicles=2)
    first = InsertionPlanner()(trips, vehicles, ORACLE, PARAMS)
    result = lns(max_iterations=0)(trips, vehicles, ORACLE, PARAMS)
    assert result.schedules == first.schedules and result.accepted == first.accepted


def test_stops_after_rounds_without_a_new_best():
    """max_stall ends the search of a small instance long before its iteration cap."""
    trips, vehicles = myopic_case()
    planner = lns(max_iterations=100_000, max_stall=40)
    result = planner(trips, vehicles, ORACLE, PARAMS)
    check_result(result, trips, vehicles)
    st = planner.last_stats
    assert st.improvements >= 1 and 40 <= st.iterations <= 40 * (st.improvements + 1)


def test_repairs_the_myopic_insertion_plan():
    """Insertion takes the far trip and rejects two near ones; the search retries the
    rejected and serves both (the plan FBO finds)."""
    trips, vehicles = myopic_case()
    result = lns(max_iterations=20)(trips, vehicles, ORACLE, PARAMS)
    check_result(result, trips, vehicles)
    assert result.accepted == {"b", "c"}


def test_no_requests_and_no_vehicles_with_work():
    """No pre-bookings: empty schedules and no round crashes on an empty plan."""
    vehicles = [VehicleState("v0", Position("0,0", 0.0), 0.0)]
    result = lns(max_iterations=5)([], vehicles, ORACLE, PARAMS)
    assert result.schedules == {"v0": ()} and result.objective == 0.0


# -- against the enumerated optimum --------------------------------------------------


def tiny_instance(seed: int, n_requests: int = 4, n_vehicles: int = 2):
    rng = random.Random(seed)
    reqs = [
        random_request(rng, f"r{i}", round(rng.uniform(0, 900)), extent=2000.0, kind=RequestKind.PREBOOKED)
        for i in range(n_requests)
    ]
    trips = [make_trip(r, ORACLE, PARAMS) for r in reqs]
    return trips, [random_vehicle(rng, f"v{k}", 0.0, extent=2000.0) for k in range(n_vehicles)]


def sequences(requests):
    """Every stop order of ``requests`` with each pick-up before its drop-off."""
    stops = [s for r in requests for s in stops_for(r)]
    for perm in itertools.permutations(stops):
        seen: set[str] = set()
        ok = True
        for s in perm:
            if s.kind is StopKind.PICKUP:
                seen.add(s.request_id)
            elif s.request_id not in seen:
                ok = False
                break
        if ok:
            yield perm


def enumerated_optimum(trips, vehicles) -> float:
    """Lowest total objective over every assignment of requests to vehicles (or none) and
    every stop order on each vehicle (exhaustive)."""
    by_id = {t.id: t for t in trips}
    best_of: dict[tuple[int, frozenset[str]], float] = {}
    for k, v in enumerate(vehicles):
        for m in range(len(trips) + 1):
            for subset in itertools.combinations(trips, m):
                costs = [evaluate(v, seq, by_id, ORACLE, PARAMS) for seq in sequences(subset)]
                feasible = [e.objective for e in costs if e.feasible]
                best_of[k, frozenset(t.id for t in subset)] = min(feasible, default=float("inf"))
    best = float("inf")
    for choice in itertools.product(range(len(vehicles) + 1), repeat=len(trips)):
        total = 0.0
        for k in range(len(vehicles)):
            total += best_of[k, frozenset(t.id for t, c in zip(trips, choice, strict=True) if c == k)]
        best = min(best, total)
    return best


@pytest.mark.parametrize("seed", range(8))
def test_reaches_the_enumerated_optimum(seed):
    """On 4 requests and 2 vehicles the annealing search ends at the exhaustive optimum;
    neither the start plan nor the improve-only search is ever below it."""
    trips, vehicles = tiny_instance(seed)
    optimum = enumerated_optimum(trips, vehicles)
    first = InsertionPlanner()(trips, vehicles, ORACLE, PARAMS)
    tiny = {"max_iterations": 200, "min_remove": 1, "max_remove": 4}
    improve = lns(**tiny)(trips, vehicles, ORACLE, PARAMS)
    anneal = lns(**tiny, acceptance="annealing", temperature=5.0, cooling=0.99)(
        trips, vehicles, ORACLE, PARAMS
    )
    check_result(anneal, trips, vehicles)
    assert first.objective >= improve.objective - 1e-6 >= optimum - 2e-6
    assert anneal.objective == pytest.approx(optimum, abs=1e-6)


def test_enumeration_sees_a_worse_plan():
    """The enumeration is not vacuous: a plan that drops a servable request is above it."""
    trips, vehicles = tiny_instance(0)
    optimum = enumerated_optimum(trips, vehicles)
    result = lns(max_iterations=0)(trips[1:], vehicles, ORACLE, PARAMS)
    assert result.objective > optimum + 1.0


# -- the moves ---------------------------------------------------------------------


@pytest.mark.parametrize("name", sorted(DESTROY))
def test_destroy_operators_remove_accepted_requests(name):
    """Each destroy operator picks distinct accepted requests (the rejected one: a
    rejected seed first); removal keeps schedules feasible and rollback restores the plan
    exactly."""
    trips, vehicles = random_instance(2, n_requests=30, n_vehicles=3, horizon=3600.0)
    by_id = {t.id: t for t in trips}
    first = InsertionPlanner()(trips, vehicles, ORACLE, PARAMS)
    plans = [VehiclePlan.build(v, first.schedules[v.id], by_id, ORACLE, PARAMS) for v in vehicles]
    state = PlanState.build(plans)
    ctx = Context.build(by_id, ORACLE, PARAMS)
    before = ([p.stops for p in state.plans], dict(state.where), state.objective)
    state.begin()
    picked = DESTROY[name](random.Random(0), state, ctx, 5)
    assert len(picked) == len(set(picked))
    if name == "rejected":  # a rejected seed, then the accepted requests around it
        assert picked[0] in first.rejected and len(picked) == 6
        picked = picked[1:]
    assert 1 <= len(picked) <= 5 and set(picked) <= first.accepted
    removed = remove(state, ctx, picked)
    assert set(removed) <= set(picked) and not set(removed) & set(state.where)
    for v, p in zip(vehicles, state.plans, strict=True):
        assert evaluate(v, p.stops, by_id, ORACLE, PARAMS).feasible
    state.rollback()
    assert ([p.stops for p in state.plans], state.where, state.objective) == before


def test_memo_oracle_is_bit_identical_on_a_real_net():
    """The memo's times (hourly factors, leg overhead) and distances equal the network's."""
    factors = TravelTimeFactors(tuple(1.0 + 0.1 * h for h in range(24)))
    net = SumoNetwork(load_config(DEMO_CONFIG).network.net_file, factors, leg_overhead=5.0)
    memo = MemoOracle(net)
    rng = random.Random(0)
    ids = list(net.edge_ids)
    pts = [
        Position(e, round(rng.uniform(0, float(net.length[net.index[e]])), 2)) for e in rng.sample(ids, 30)
    ]
    for _ in range(2):  # the second pass reads the memo
        for a, b in itertools.product(pts[:12], pts[12:]):
            t = rng.uniform(0, 86_400)
            assert memo.travel_time(a, b, t) == net.travel_time(a, b, t)
            assert memo.distance(a, b) == net.distance(a, b)
    assert memo.travel_time(pts[0], pts[0], 10.0) == 0.0


# -- configuration -------------------------------------------------------------------


def test_config_selects_lns_and_its_start():
    """operator.prebooking = lns builds the LNS on the configured start planner."""
    cfg = load_config(DEMO_CONFIG, ["operator.prebooking=lns", "operator.lns.start=fbo"])
    planner = PREBOOKING[cfg.operator.prebooking](cfg)
    assert isinstance(planner, LnsPlanner) and isinstance(planner.start, FboPlanner)
    cfg = load_config(DEMO_CONFIG, ["operator.prebooking=lns"])
    assert isinstance(PREBOOKING["lns"](cfg).start, InsertionPlanner)


@pytest.mark.parametrize(
    ("override", "needle"),
    [
        (["operator.lns.min_remove=5", "operator.lns.max_remove=3"], "must be >= operator.lns.min_remove"),
        (["operator.lns.start=greedy"], "choose one of insertion, fbo"),
        (["operator.lns.acceptance=always"], "choose one of improve, annealing"),
        (["operator.lns.cooling=0"], "out of range"),
    ],
)
def test_bad_lns_keys_are_named(override, needle):
    """A bad LNS key raises ConfigError naming it and what is allowed."""
    with pytest.raises(ConfigError, match=needle):
        load_config(DEMO_CONFIG, override)


def test_removal_that_breaks_a_schedule_is_refused():
    """remove() keeps a vehicle's requests when the shorter schedule is infeasible."""

    class Detour:
        """Legs into 'x' are slow unless they come from 'a' (no triangle inequality)."""

        def travel_time(self, a, b, t=0.0):
            if a == b:
                return 0.0
            return 100.0 if (b.edge != "x" or a.edge == "a") else 1000.0

        def distance(self, a, b):
            return 0.0 if a == b else 100.0

    oracle = Detour()
    trip_a = make_trip(_req("ra", 0.0, "o", "a"), oracle, PARAMS)
    trip_x = make_trip(_req("rx", 40.0, "x", "y"), oracle, PARAMS)
    by_id = {"ra": trip_a, "rx": trip_x}
    v = VehicleState("v0", Position("o", 0.0), 0.0)
    stops = (
        Stop(StopKind.PICKUP, "ra", Position("o", 0.0)),
        Stop(StopKind.DROPOFF, "ra", Position("a", 0.0)),
        Stop(StopKind.PICKUP, "rx", Position("x", 0.0)),
        Stop(StopKind.DROPOFF, "rx", Position("y", 0.0)),
    )
    assert evaluate(v, stops, by_id, oracle, PARAMS).feasible
    state = PlanState.build([VehiclePlan.build(v, stops, by_id, oracle, PARAMS)])
    ctx = Context.build(by_id, oracle, PARAMS)
    state.begin()
    assert remove(state, ctx, ["ra"]) == []
    assert state.plans[0].stops == stops


def _req(rid, t_e, o, d):
    return Request(rid, RequestKind.PREBOOKED, 0.0, t_e, Position(o, 0.0), Position(d, 0.0))


@pytest.mark.sumo
def test_lns_plan_holds_in_sumo(tmp_path):
    """Half the demo's requests pre-booked and planned by the LNS: every accepted
    pre-booking is served in SUMO, its promises kept, and the audit passes."""
    cfg = load_config(
        DEMO_CONFIG,
        [
            "simulation.end=1800",
            "output.progress=false",
            "demand.prebooking_share=0.5",
            "operator.prebooking=lns",
            "operator.lns.max_iterations=100",
        ],
    )
    result = run(cfg, tmp_path, progress=False)
    report = audit_run(tmp_path)
    assert report.strict_ok, report.summary(strict=True)
    req = pd.read_csv(tmp_path / "requests.csv")
    pre = req[req["kind"] == "prebooked"]
    accepted = pre[pre["status"] != "rejected"]
    assert len(accepted) > 0 and (accepted["status"] == "served").all()
    assert result.kpis["promises"]["by_kind"]["prebooked"]["kept_share"] == 1.0
