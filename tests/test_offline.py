"""The offline pre-booking planners, Insertion (I) and FBO, through one parametrised suite,
plus planner-specific checks and a smoke run of the study tool."""

from __future__ import annotations

import math
import random
from collections import Counter

import pytest

from prebook_sumo.config import FboConfig, InsertionConfig
from prebook_sumo.model import Position, Request, RequestKind, StopKind, VehicleState
from prebook_sumo.network.oracle import SumoNetwork, TravelTimeFactors
from prebook_sumo.planning.offline.fbo import (
    Edge,
    EndState,
    FboPlanner,
    _is_solution,
    batch_bundles,
    connection_edges,
    greedy_chains,
    make_batches,
    solve_window,
)
from prebook_sumo.planning.offline.fbo_graph import EdgeMemo
from prebook_sumo.planning.offline.insertion import InsertionPlanner, VehiclePlan, fast_best_insertion
from prebook_sumo.planning.schedule import best_insertion, evaluate, make_trip

from conftest import DEMO_NET
from fakes import PARAMS, PlaneOracle, pos, random_request, random_vehicle

ORACLE = PlaneOracle(speed=10.0)

PLANNERS = {
    "insertion": lambda: InsertionPlanner(InsertionConfig(n_insert_max_v=25)),
    "insertion_1": lambda: InsertionPlanner(InsertionConfig(n_insert_max_v=1)),
    "fbo": lambda: FboPlanner(FboConfig(n_batch_c=1, n_batch_max_s=4, time_limit=5.0)),
    "fbo_cpsat": lambda: FboPlanner(FboConfig(n_batch_c=1, n_batch_max_s=4, time_limit=5.0, solver="cpsat")),
    "fbo_latest": lambda: FboPlanner(
        FboConfig(n_batch_c=1, n_batch_max_s=4, time_limit=5.0, latest_start=True)
    ),
    "fbo_cpsat_latest": lambda: FboPlanner(
        FboConfig(n_batch_c=1, n_batch_max_s=4, time_limit=5.0, solver="cpsat", latest_start=True)
    ),
    "fbo_one_window": lambda: FboPlanner(FboConfig(n_batch_c=10, n_batch_max_s=3, time_limit=5.0)),
}


def prebooking(rid: str, t_e: float, o: tuple[float, float], d: tuple[float, float]):
    return make_trip(Request(rid, RequestKind.PREBOOKED, 0.0, t_e, pos(*o), pos(*d)), ORACLE, PARAMS)


def random_instance(seed: int, n_requests: int = 16, n_vehicles: int = 3, horizon: float = 1800.0):
    rng = random.Random(seed)
    reqs = [
        random_request(rng, f"r{i:02d}", round(rng.uniform(0, horizon)), kind=RequestKind.PREBOOKED)
        for i in range(n_requests)
    ]
    trips = [make_trip(r, ORACLE, PARAMS) for r in reqs]
    vehicles = [random_vehicle(rng, f"v{k}", 0.0) for k in range(n_vehicles)]
    return trips, vehicles


def check_result(result, trips, vehicles):
    """Independent audit: feasible whole-day schedules, each request at most once."""
    by_id = {t.id: t for t in trips}
    assert set(result.schedules) == {v.id for v in vehicles}
    pickups = Counter()
    total = 0.0
    for v in vehicles:
        stops = result.schedules[v.id]
        ev = evaluate(v, stops, by_id, ORACLE, PARAMS)
        assert ev.feasible, ev.reason
        total += ev.objective
        pickups.update(s.request_id for s in stops if s.kind is StopKind.PICKUP)
    assert all(c == 1 for c in pickups.values())
    assert set(pickups) == result.accepted
    assert result.accepted | result.rejected == set(by_id)
    assert not result.accepted & result.rejected
    assert result.objective == pytest.approx(total)
    assert result.runtime >= 0


# -- the shared suite ------------------------------------------------------------------


@pytest.mark.parametrize("make", PLANNERS.values(), ids=PLANNERS.keys())
@pytest.mark.parametrize("seed", [0, 1, 2])
def test_random_instance_is_feasible(make, seed):
    """Every output schedule passes evaluate over the whole day; requests at most once."""
    trips, vehicles = random_instance(seed)
    result = make()(trips, vehicles, ORACLE, PARAMS)
    check_result(result, trips, vehicles)
    assert result.accepted  # a planner that serves nothing would pass the audit too


@pytest.mark.parametrize("make", PLANNERS.values(), ids=PLANNERS.keys())
def test_no_requests(make):
    """No pre-bookings: empty schedules, objective 0."""
    vehicles = [VehicleState("v0", pos(0, 0), 0.0)]
    result = make()([], vehicles, ORACLE, PARAMS)
    assert result.schedules == {"v0": ()}
    assert result.objective == 0.0
    assert not result.accepted and not result.rejected


@pytest.mark.parametrize("make", PLANNERS.values(), ids=PLANNERS.keys())
def test_single_request_is_served(make):
    """One reachable request is accepted, with its pick-up and drop-off."""
    trip = prebooking("r", 600.0, (1000, 0), (2000, 0))
    vehicles = [VehicleState("v0", pos(0, 0), 0.0), VehicleState("v1", pos(5000, 5000), 0.0)]
    result = make()([trip], vehicles, ORACLE, PARAMS)
    check_result(result, [trip], vehicles)
    assert result.accepted == {"r"}
    assert result.objective == pytest.approx(
        evaluate(vehicles[0], result.schedules["v0"], {"r": trip}, ORACLE, PARAMS).objective
    )
    assert result.schedules["v1"] == ()  # the far vehicle drives more for the same customer


@pytest.mark.parametrize("make", PLANNERS.values(), ids=PLANNERS.keys())
def test_unreachable_request_is_rejected(make):
    """A request no vehicle reaches before its latest pick-up is rejected."""
    far = prebooking("far", 10.0, (9000, 0), (9500, 0))  # 900 s away, latest pick-up at 370 s
    ok = prebooking("ok", 100.0, (500, 0), (900, 0))
    vehicles = [VehicleState("v0", pos(0, 0), 0.0)]
    result = make()([far, ok], vehicles, ORACLE, PARAMS)
    check_result(result, [far, ok], vehicles)
    assert result.rejected == {"far"}
    assert result.accepted == {"ok"}


@pytest.mark.parametrize("make", PLANNERS.values(), ids=PLANNERS.keys())
def test_pooling_with_one_vehicle(make):
    """Two simultaneous similar trips both fit one vehicle."""
    a = prebooking("a", 300.0, (1000, 0), (3000, 0))
    b = prebooking("b", 310.0, (1100, 0), (3100, 0))
    vehicles = [VehicleState("v0", pos(0, 0), 0.0)]
    result = make()([a, b], vehicles, ORACLE, PARAMS)
    check_result(result, [a, b], vehicles)
    assert result.accepted == {"a", "b"}


@pytest.mark.parametrize("make", PLANNERS.values(), ids=PLANNERS.keys())
def test_duplicate_request_ids_raise(make):
    """Bad input is rejected with a message instead of a wrong plan."""
    a = prebooking("a", 300.0, (1000, 0), (3000, 0))
    with pytest.raises(ValueError, match="duplicate request id"):
        make()([a, a], [VehicleState("v0", pos(0, 0), 0.0)], ORACLE, PARAMS)


# -- Insertion -------------------------------------------------------------------------


@pytest.mark.parametrize("seed", range(6))
def test_fast_insertion_equals_full_check(seed):
    """The suffix-checked, pruned insertion equals schedule.best_insertion on long schedules."""
    rng = random.Random(seed)
    trips, vehicles = random_instance(seed, n_requests=40, n_vehicles=1, horizon=7200.0)
    by_id = {t.id: t for t in trips}
    plan = VehiclePlan.build(vehicles[0], (), by_id, ORACLE, PARAMS)
    checked = 0
    for trip in sorted(trips, key=lambda t: (t.earliest_pickup, rng.random())):
        fast = fast_best_insertion(plan, trip, by_id, ORACLE, PARAMS)
        full = best_insertion(plan.vehicle, plan.stops, trip, by_id, ORACLE, PARAMS)
        assert (fast is None) == (full is None)
        if fast is not None:
            assert fast.evaluation.objective == pytest.approx(full.evaluation.objective, abs=1e-6)
            plan = VehiclePlan.build(plan.vehicle, fast.schedule, by_id, ORACLE, PARAMS)
            checked += 1
    assert checked >= 5 and len(plan.stops) >= 10


def test_insertion_tries_only_nearest_vehicles():
    """With N_insert = 1 only the vehicle expected nearest to the origin is tried."""
    a = prebooking("a", 300.0, (1000, 0), (1500, 0))
    b = prebooking("b", 320.0, (1200, 0), (1700, 0))  # shares with a, but v0 is nearest either way
    vehicles = [VehicleState("v0", pos(900, 0), 0.0), VehicleState("v1", pos(0, 2000), 0.0)]
    result = InsertionPlanner(InsertionConfig(n_insert_max_v=1))([a, b], vehicles, ORACLE, PARAMS)
    assert result.schedules["v1"] == ()
    assert result.accepted == {"a", "b"}


# -- FBO -------------------------------------------------------------------------------


def myopic_case():
    """Insertion takes the earliest request, a long trip far away, and then cannot serve
    the two later short trips next to the vehicle; FBO sees all three."""
    far = prebooking("far", 300.0, (3000, 0), (6000, 0))
    b = prebooking("b", 310.0, (0, 0), (0, 500))
    c = prebooking("c", 320.0, (0, 100), (0, 700))
    return [far, b, c], [VehicleState("v0", pos(0, 0), 0.0)]


def test_fbo_beats_insertion_on_a_myopic_case():
    """FBO serves two requests where Insertion's first-come choice serves one."""
    trips, vehicles = myopic_case()
    ins = InsertionPlanner()(trips, vehicles, ORACLE, PARAMS)
    fbo = FboPlanner(FboConfig(n_batch_c=2, n_batch_max_s=20, time_limit=5.0))(
        trips, vehicles, ORACLE, PARAMS
    )
    check_result(ins, trips, vehicles)
    check_result(fbo, trips, vehicles)
    assert ins.accepted == {"far"}
    assert fbo.accepted == {"b", "c"}
    assert fbo.objective < ins.objective


def test_bundles_run_identically_when_chained():
    """A chained schedule's objective is the sum of the connection-graph edge costs."""
    trips, vehicles = random_instance(3, n_requests=10, n_vehicles=2)
    by_id = {t.id: t for t in trips}
    (batch,) = make_batches(trips, 10)
    bundles = batch_bundles(batch, 0, by_id, ORACLE, PARAMS, max_grade=3, max_bundles=None)
    states = [EndState(v.id, v.position, v.time) for v in vehicles]
    edges = connection_edges(states, bundles, ORACLE, PARAMS)
    sol = solve_window(states, bundles, edges, time_limit=5.0)
    assert sol.status == "OPTIMAL"
    total = 0.0
    for k, path in sol.paths.items():
        stops = tuple(s for n in path for s in bundles[n].stops)
        ev = evaluate(vehicles[k], stops, by_id, ORACLE, PARAMS)
        assert ev.feasible, ev.reason
        total += ev.objective
    assert total == pytest.approx(sol.objective, abs=1e-6)


def reference_edges(states, bundles, oracle, params, max_in_edges=None, prune=False):
    """The connection graph by the plain double loop (what the fast version must equal)."""
    c = params.c_dis_per_m
    eps = 1e-6
    reached = set()
    by_head = {}
    for n in sorted(range(len(bundles)), key=lambda n: bundles[n].start):
        b = bundles[n]
        into = []
        for k, s in enumerate(states):
            a = s.time + oracle.travel_time(s.position, b.origin, s.time)
            if b.after + eps < a <= b.start + eps:
                into.append(Edge(k, n, True, c * oracle.distance(s.position, b.origin) + b.objective))
        for m, t in enumerate(bundles):
            if m == n or t.end > b.start + eps or t.requests & b.requests or (prune and m not in reached):
                continue
            a = t.end + oracle.travel_time(t.destination, b.origin, t.end)
            if b.after + eps < a <= b.start + eps:
                into.append(Edge(m, n, False, c * oracle.distance(t.destination, b.origin) + b.objective))
        if into:
            reached.add(n)
        if max_in_edges is not None:
            cut = []
            for from_vehicle in (True, False):
                part = [e for e in into if e.from_vehicle is from_vehicle]
                if len(part) > max_in_edges:
                    part = sorted(
                        part,
                        key=lambda e: (
                            e.cost,
                            0 if e.from_vehicle else -len(bundles[e.tail].requests),
                            e.tail,
                        ),
                    )[:max_in_edges]
                cut += part
            into = cut
        by_head[n] = into
    return [e for n in range(len(bundles)) for e in by_head[n]]


@pytest.mark.parametrize("start_step", [None, 60.0, 45.0])
@pytest.mark.parametrize("max_in_edges", [None, 3, 25])
@pytest.mark.parametrize("seed", range(3))
@pytest.mark.parametrize("prune", [False, True])
def test_connection_edges_equal_the_double_loop(seed, max_in_edges, start_step, prune):
    """The vectorised connection graph has the double loop's edges, order and costs, also
    when a memo from an earlier window is reused."""
    trips, vehicles = random_instance(seed, n_requests=14, n_vehicles=4)
    by_id = {t.id: t for t in trips}
    bundles = [
        b
        for j, batch in enumerate(make_batches(trips, 5))
        for b in batch_bundles(
            batch, j, by_id, ORACLE, PARAMS, max_grade=3, max_bundles=None, start_step=start_step
        )
    ]
    states = [EndState(v.id, v.position, v.time) for v in vehicles]
    memo = EdgeMemo()
    connection_edges(
        states, bundles[: len(bundles) // 2], ORACLE, PARAMS, max_in_edges=max_in_edges, memo=memo
    )
    fast = connection_edges(states, bundles, ORACLE, PARAMS, max_in_edges=max_in_edges, memo=memo)
    expected = reference_edges(states, bundles, ORACLE, PARAMS, max_in_edges)
    assert fast == expected
    assert any(not e.from_vehicle for e in expected) and any(e.from_vehicle for e in expected)


@pytest.mark.parametrize("stored", [False, True])
@pytest.mark.parametrize("start_step", [None, 60.0])
def test_connection_edges_on_a_sumo_network_equal_the_double_loop(start_step, stored, tmp_path):
    """On a real net the legs come from compiled rows (LegTargets); the edges, their order
    and costs are still the double loop's, bit for bit: across an hour boundary, from a
    tail standing at an origin (a leg of 0 s) and from tails behind an origin on its edge
    (the way around the block)."""
    factors = TravelTimeFactors(tuple(1.0 + 0.2 * (h % 5) for h in range(24)))
    net = SumoNetwork(DEMO_NET, factors, leg_overhead=3.25)
    if stored:
        net.use_row_cache(tmp_path)
    rng = random.Random(11)
    edges = list(net.edge_ids)
    trips = []
    for k in range(16):
        o, d = rng.sample(edges, 2)
        request = Request(
            f"r{k:02d}",
            RequestKind.PREBOOKED,
            0.0,
            rng.uniform(3000.0, 4500.0),
            Position(o, rng.uniform(0.0, net.edge_length(o))),
            Position(d, rng.uniform(0.0, net.edge_length(d))),
        )
        trips.append(make_trip(request, net, PARAMS))
    by_id = {t.id: t for t in trips}
    bundles = [
        b
        for j, batch in enumerate(make_batches(trips, 300))
        for b in batch_bundles(
            batch, j, by_id, net, PARAMS, max_grade=3, max_bundles=None, start_step=start_step
        )
    ]
    first = trips[0].request.origin
    states = [
        EndState(f"v{k}", Position(e, 0.5 * net.edge_length(e)), 2900.0) for k, e in enumerate(edges[:4])
    ]
    behind = Position(first.edge, min(first.offset + 0.5, net.edge_length(first.edge)))
    # "at" stands at r00's origin 1 s before its t_e: only a 0 s leg reaches the t_e node
    states += [EndState("at", first, trips[0].earliest_pickup - 1.0), EndState("behind", behind, 2950.0)]
    for cap in (None, 3):
        fast = connection_edges(states, bundles, net, PARAMS, max_in_edges=cap, prune=start_step is not None)
        expected = reference_edges(states, bundles, net, PARAMS, cap, prune=start_step is not None)
        assert fast == expected
    at_start = {n for n, b in enumerate(bundles) if b.origin == first and b.start == trips[0].earliest_pickup}
    assert any(e.from_vehicle and e.tail == 4 and e.head in at_start for e in expected)
    assert any(not e.from_vehicle for e in expected)


def test_start_copies_are_feasible_later_starts():
    """Each start copy lies in its first pick-up's window, after the previous copy of the
    same bundle, and its objective and end are those of evaluate from that start."""
    trips, _ = random_instance(4, n_requests=8)
    by_id = {t.id: t for t in trips}
    bundles = batch_bundles(trips, 0, by_id, ORACLE, PARAMS, max_grade=3, max_bundles=None, start_step=60.0)
    copies = [b for b in bundles if b.after > -math.inf]
    assert copies
    for b in copies:
        first = by_id[b.stops[0].request_id]
        assert first.earliest_pickup <= b.after < b.start <= first.latest_pickup
        assert any(o.requests == b.requests and o.start == b.after for o in bundles)
        ev = evaluate(VehicleState("x", b.origin, b.start), b.stops, by_id, ORACLE, PARAMS)
        assert ev.feasible and ev.objective == pytest.approx(b.objective) and ev.end_time == b.end


def test_latest_start_serves_a_late_reachable_request():
    """A vehicle 100 s too far to be at a pick-up by its t_e still serves it with start
    copies (the pick-up may wait 360 s); without them FBO rejects it."""
    trip = prebooking("r", 0.0, (1000, 0), (2000, 0))  # 100 s away from v0 at 10 m/s
    vehicles = [VehicleState("v0", pos(0, 0), 0.0)]
    off = FboPlanner(FboConfig(latest_start=False))([trip], vehicles, ORACLE, PARAMS)
    on = FboPlanner(FboConfig(latest_start=True))([trip], vehicles, ORACLE, PARAMS)
    check_result(on, [trip], vehicles)
    assert off.accepted == set() and on.accepted == {"r"}


class RushHourOracle(PlaneOracle):
    """Travel times 3x slower before t = 900 s: a later departure can arrive earlier,
    the case in which a start copy's planned times are not an upper bound."""

    def travel_time(self, a, b, t=0.0):
        return super().travel_time(a, b, t) * (3.0 if t < 900.0 else 1.0)


@pytest.mark.parametrize("solver", ["highs", "cpsat"])
def test_latest_start_plans_stay_feasible_when_later_is_faster(solver):
    """With travel times that fall with a later departure, FBO with start copies still
    hands out only feasible plans (the audit inside the planner re-checks them)."""
    oracle = RushHourOracle(speed=10.0)
    for seed in range(6):
        rng = random.Random(seed)
        reqs = [
            random_request(rng, f"r{i:02d}", round(rng.uniform(600, 1200)), kind=RequestKind.PREBOOKED)
            for i in range(14)
        ]
        trips = [make_trip(r, oracle, PARAMS) for r in reqs]
        vehicles = [random_vehicle(rng, f"v{k}", 0.0) for k in range(3)]
        planner = FboPlanner(
            FboConfig(n_batch_c=1, n_batch_max_s=4, time_limit=5.0, solver=solver, latest_start=True)
        )
        result = planner(trips, vehicles, oracle, PARAMS)
        by_id = {t.id: t for t in trips}
        for v in vehicles:
            assert evaluate(v, result.schedules[v.id], by_id, oracle, PARAMS).feasible
        assert result.accepted


@pytest.mark.parametrize("seed", range(4))
def test_backends_reach_the_same_objective(seed):
    """HiGHS and CP-SAT prove the same window optimum (to the integer cost unit)."""
    trips, vehicles = random_instance(seed, n_requests=10, n_vehicles=3)
    by_id = {t.id: t for t in trips}
    bundles = batch_bundles(trips, 0, by_id, ORACLE, PARAMS, max_grade=3, max_bundles=None, start_step=120.0)
    states = [EndState(v.id, v.position, v.time) for v in vehicles]
    edges = connection_edges(states, bundles, ORACLE, PARAMS, max_in_edges=10, prune=True)
    sols = {s: solve_window(states, bundles, edges, time_limit=10.0, solver=s) for s in ("highs", "cpsat")}
    assert {s.status for s in sols.values()} == {"OPTIMAL"}
    assert sols["highs"].objective == pytest.approx(sols["cpsat"].objective, abs=1e-3 * len(edges))


def test_bundle_start_respects_earliest_pickup():
    """A bundle starts at its first request's t_e and every bundle is feasible on its own."""
    trips, _ = random_instance(4, n_requests=8)
    by_id = {t.id: t for t in trips}
    for b in batch_bundles(trips, 0, by_id, ORACLE, PARAMS, max_grade=3, max_bundles=None):
        first = by_id[b.stops[0].request_id]
        assert b.stops[0].kind is StopKind.PICKUP and b.start == first.earliest_pickup
        assert {s.request_id for s in b.stops} == b.requests
        v = VehicleState("x", b.origin, b.start)
        ev = evaluate(v, b.stops, by_id, ORACLE, PARAMS)
        assert ev.feasible and ev.objective == pytest.approx(b.objective) and ev.end_time == b.end


def test_greedy_chains_is_a_solution():
    """The greedy warm start forms vehicle-disjoint paths serving requests at most once."""
    trips, vehicles = random_instance(5, n_requests=12, n_vehicles=2)
    by_id = {t.id: t for t in trips}
    bundles = batch_bundles(trips, 0, by_id, ORACLE, PARAMS, max_grade=3, max_bundles=None)
    states = [EndState(v.id, v.position, v.time) for v in vehicles]
    edges = connection_edges(states, bundles, ORACLE, PARAMS, max_in_edges=5)
    chosen = greedy_chains(states, bundles, edges)
    assert chosen and _is_solution(bundles, edges, chosen)
    broken = chosen | {next(i for i, e in enumerate(edges) if not e.from_vehicle and i not in chosen)}
    assert not _is_solution(bundles, edges, broken)


def test_fbo_rejects_vehicles_with_passengers():
    """FBO plans from empty vehicles; other states are refused with a message."""
    from prebook_sumo.model import Onboard

    trip = prebooking("r", 600.0, (1000, 0), (2000, 0))
    busy = VehicleState("v0", pos(0, 0), 0.0, onboard=(Onboard("r", 0.0),))
    with pytest.raises(ValueError, match="empty vehicles"):
        FboPlanner()([trip], [busy], ORACLE, PARAMS)


# -- study tool ------------------------------------------------------------------------


def test_study_tool_writes_table_and_plot(tmp_path):
    """The study runs all planner variants on the same request sets and writes CSV + PNG."""
    import pandas as pd

    from prebook_sumo.network.oracle import SumoNetwork
    from prebook_sumo.studies.offline import run_study

    from conftest import DEMO_NET

    table = run_study(
        SumoNetwork(DEMO_NET),
        out_dir=tmp_path,
        seeds=(0, 1),
        n_requests=12,
        n_vehicles=2,
        fbo_grid=((3, 1), (4, 0)),
        insertion_grid=(1, 2),
        time_limit=2.0,
        horizon=1800.0,
    )
    csv = pd.read_csv(tmp_path / "offline_study.csv")
    assert (tmp_path / "offline_study.png").stat().st_size > 1000
    assert set(csv["planner"]) == {"FBO(3,1)", "FBO(4,0)", "I(1)", "I(2)"}
    ref = csv[csv["planner"] == "FBO(3,1)"]
    assert ref["relative_objective"].tolist() == pytest.approx([1.0, 1.0])
    assert len(table) == len(csv) == 8


def test_study_on_a_scenario_config_resumes_from_its_table(tmp_path):
    """With a config the request sets are the run's pre-bookings (the seed selects which),
    and a study started again skips the rows its table already holds."""
    import pandas as pd

    from prebook_sumo.config import load_config
    from prebook_sumo.model import RequestKind
    from prebook_sumo.scenario import Scenario
    from prebook_sumo.studies.offline import run_study, scenario_instances

    from conftest import DEMO_CONFIG

    sets = ["demand.prebooking_share=0.5", "simulation.end=1800", "fleet.size=4"]
    instances = scenario_instances(DEMO_CONFIG, sets)
    trips, vehicles, _, _ = instances(3)
    cfg = load_config(DEMO_CONFIG, [*sets, "simulation.seed=3", "demand.seed=3"])
    expected = [
        t.request.id
        for t in Scenario.from_config(cfg).trips.values()
        if t.request.kind is RequestKind.PREBOOKED
    ]
    assert [t.request.id for t in trips] == expected and len(expected) > 5
    assert len(vehicles) == 4
    assert [t.request.id for t in instances(4)[0]] != expected  # another seed, another request set

    kw = dict(out_dir=tmp_path, seeds=(3,), fbo_grid=((3, 1),), insertion_grid=(1,), time_limit=2.0)
    first = run_study(instances=instances, **kw)
    assert set(first["planner"]) == {"FBO(3,1)", "I(1)"} and (first["n_requests"] == len(expected)).all()

    def no_more_runs(seed):
        raise AssertionError(f"seed {seed} is already in the table")

    again = run_study(instances=no_more_runs, **kw)
    pd.testing.assert_frame_equal(again[first.columns], first, check_dtype=False)


@pytest.mark.parametrize("solver", ["highs", "cpsat"])
def test_windows_cut_by_the_time_limit_are_counted(solver, caplog):
    """A window whose solver stops at its wall-clock limit keeps a feasible plan, but the plan
    then depends on the machine's speed: the result counts such windows (for kpis.json) and
    each is logged; windows that prove their optimum count nothing."""
    trips, vehicles = random_instance(3, n_requests=40, n_vehicles=4, horizon=3600.0)
    enough = FboPlanner(FboConfig(n_batch_c=2, n_batch_max_s=8, time_limit=60.0, solver=solver))
    result = enough(trips, vehicles, ORACLE, PARAMS)
    assert all(s.status == "OPTIMAL" for s in enough.last_stats)
    assert result.windows_at_limit == 0
    cut = FboPlanner(FboConfig(n_batch_c=2, n_batch_max_s=8, time_limit=1e-9, solver=solver))
    with caplog.at_level("WARNING", logger="prebook_sumo.planning.offline.fbo"):
        result = cut(trips, vehicles, ORACLE, PARAMS)
    check_result(result, trips, vehicles)  # the greedy or best-so-far plan is still feasible
    n_cut = sum(s.status != "OPTIMAL" for s in cut.last_stats)
    assert n_cut > 0
    assert result.windows_at_limit == n_cut
    assert sum("stopped at its" in r.getMessage() for r in caplog.records) == n_cut
