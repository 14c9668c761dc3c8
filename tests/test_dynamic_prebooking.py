"""Dynamic pre-booking, planner side: lead times, insertion into the standing plan, its
re-optimization, the operator's answers in the batch (fake oracle, no SUMO)."""

from __future__ import annotations

import random
from pathlib import Path

import pytest

from prebook_sumo.config import Config, FboConfig, InsertionConfig, load_config
from prebook_sumo.data.demand import read_requests
from prebook_sumo.data.demand_lead import LeadModel, LeadTimes, with_lead_times
from prebook_sumo.errors import ConfigError, DemandError
from prebook_sumo.model import Request, RequestKind, StopKind, VehicleState
from prebook_sumo.planning.dynamic_prebooking import (
    StandingPlan,
    insert_prebookings,
    reoptimize,
    standing_plan,
)
from prebook_sumo.planning.offline.fbo import FboPlanner
from prebook_sumo.planning.offline.insertion import InsertionPlanner
from prebook_sumo.planning.operator import Operator
from prebook_sumo.planning.schedule import best_insertion, evaluate, make_trip, stops_for
from prebook_sumo.scenario import Purpose, Scenario, stream
from prebook_sumo.simulation.record import Agenda

from conftest import DEMO_CONFIG
from fakes import PARAMS, PlaneOracle, pos, random_request, random_vehicle

ORACLE = PlaneOracle(speed=10.0)


def _prebooked(rng: random.Random, rid: str, t_e: float, t_i: float = 0.0):
    r = random_request(rng, rid, t_e, kind=RequestKind.PREBOOKED)
    return make_trip(Request(r.id, r.kind, t_i, r.earliest_pickup, r.origin, r.destination), ORACLE, PARAMS)


def _day_plan(seed: int, n_requests: int = 14, n_vehicles: int = 3, t0: float = 0.0):
    """Vehicles and an offline insertion plan of pre-bookings between t0 + 900 and t0 + 3600."""
    rng = random.Random(seed)
    trips = [_prebooked(rng, f"p{i:02d}", round(t0 + rng.uniform(900, 3600))) for i in range(n_requests)]
    vehicles = [random_vehicle(rng, f"v{k}", t0) for k in range(n_vehicles)]
    result = InsertionPlanner(InsertionConfig(n_insert_max_v=25))(trips, vehicles, ORACLE, PARAMS)
    by_id = {t.id: t for t in trips}
    return rng, vehicles, result, by_id


# -- lead times ----------------------------------------------------------------------------


@pytest.mark.parametrize("model", [LeadModel.UNIFORM, LeadModel.LOGNORMAL])
def test_lead_times_lie_between_the_bounds(model: LeadModel):
    """A drawn lead time is within [min, max]; request time = t_e - lead, never below 0."""
    rng = random.Random(3)
    reqs = [random_request(rng, f"r{i}", 50_000.0, kind=RequestKind.PREBOOKED) for i in range(300)]
    out = with_lead_times(reqs, LeadTimes(model, 900.0, 43_200.0), random.Random(1))
    leads = [r.earliest_pickup - r.request_time for r in out]
    assert all(900.0 - 0.05 <= x <= 43_200.0 + 0.05 for x in leads)
    assert len({round(x) for x in leads}) > 250  # really drawn, not one value
    early = with_lead_times(
        [random_request(rng, "e", 100.0, kind=RequestKind.PREBOOKED)], LeadTimes(model, 900.0, 1800.0), rng
    )
    assert early[0].request_time == 0.0


def test_lognormal_lead_times_centre_on_the_geometric_mean():
    """Half the lognormal lead times are below sqrt(min * max)."""
    rng = random.Random(5)
    reqs = [random_request(rng, f"r{i}", 90_000.0, kind=RequestKind.PREBOOKED) for i in range(2000)]
    out = with_lead_times(reqs, LeadTimes(LeadModel.LOGNORMAL, 900.0, 43_200.0), random.Random(2))
    below = sum(r.earliest_pickup - r.request_time < (900.0 * 43_200.0) ** 0.5 for r in out)
    assert 900 < below < 1100


def test_on_demand_requests_keep_their_request_time():
    """Lead times move pre-bookings only; each request's draw does not depend on the others' kinds."""
    rng = random.Random(4)
    reqs = [random_request(rng, f"r{i}", 10_000.0 + i) for i in range(40)]
    mixed = [
        Request(r.id, RequestKind.PREBOOKED, 0.0, r.earliest_pickup, r.origin, r.destination) if i % 3 else r
        for i, r in enumerate(reqs)
    ]
    lead = LeadTimes(LeadModel.UNIFORM, 900.0, 5000.0)
    out = with_lead_times(mixed, lead, random.Random(7))
    all_pb = with_lead_times(
        [Request(r.id, RequestKind.PREBOOKED, 0.0, r.earliest_pickup, r.origin, r.destination) for r in reqs],
        lead,
        random.Random(7),
    )
    for r, a, b in zip(mixed, out, all_pb, strict=True):
        if r.kind is RequestKind.ON_DEMAND:
            assert a == r
        else:
            assert a.request_time == b.request_time > 0


def test_lead_times_do_not_move_the_other_streams():
    """With a lead model the requests, pre-bookers and start positions stay; only request times move."""
    base = Scenario.from_config(
        load_config(DEMO_CONFIG, ["simulation.end=900", "demand.prebooking_share=0.5"])
    )
    lead = Scenario.from_config(
        load_config(
            DEMO_CONFIG,
            ["simulation.end=900", "demand.prebooking_share=0.5", "demand.prebooking_lead=uniform"],
        )
    )
    assert base.start_positions == lead.start_positions
    assert [(r.id, r.kind, r.earliest_pickup, r.origin) for r in base.requests] == [
        (r.id, r.kind, r.earliest_pickup, r.origin) for r in lead.requests
    ]
    assert all(r.request_time == 0 for r in base.requests if r.kind is RequestKind.PREBOOKED)
    assert Purpose.PREBOOKING_LEAD not in (Purpose.REQUESTS, Purpose.PREBOOKING, Purpose.FLEET)
    assert stream(42, Purpose.PREBOOKING_LEAD).random() != stream(42, Purpose.PREBOOKING).random()


# -- the request file and the config ---------------------------------------------------------

HEADER = "id,kind,request_time,earliest_pickup,origin_edge,origin_pos,destination_edge,destination_pos\n"


def test_file_request_times_of_prebookings(tmp_path: Path):
    """With prebooking_times a pre-booked row keeps its request time; after its pick-up it is refused."""
    f = tmp_path / "r.csv"
    f.write_text(HEADER + "p,prebooked,400,1000,A,5,B,5\n")
    assert read_requests(f, prebooking_times=True)[0].request_time == 400.0
    with pytest.raises(DemandError, match=r"needs request_time 0, got 400.*prebooking_lead: file"):
        read_requests(f)
    f.write_text(HEADER + "p,prebooked,1200,1000,A,5,B,5\n")
    with pytest.raises(DemandError, match="line 2: earliest_pickup 1000 is before request_time 1200"):
        read_requests(f, prebooking_times=True)
    f.write_text(HEADER + "p,prebooked,nan,1000,A,5,B,5\n")
    with pytest.raises(DemandError, match="request_time = 'nan' must be a finite number >= 0"):
        read_requests(f, prebooking_times=True)


@pytest.mark.parametrize(
    ("sets", "message"),
    [
        (
            ["demand.prebooking_lead=weekly"],
            r"demand\.prebooking_lead = 'weekly' is not allowed; choose one of",
        ),
        (
            ["demand.prebooking_lead=uniform", "demand.prebooking_lead_max=100"],
            r"demand\.prebooking_lead_max = 100 must be >= demand\.prebooking_lead_min = 900",
        ),
        (
            ["demand.prebooking_lead=lognormal", "demand.prebooking_lead_min=0"],
            r"lognormal needs demand\.prebooking_lead_min > 0",
        ),
        (["demand.prebooking_lead=file"], r"demand\.prebooking_lead = file .* needs demand\.source: file"),
        (["demand.prebooking_lead_min=-5"], r"demand\.prebooking_lead_min = -5 is out of range"),
        (["operator.reoptimization_period=-1"], r"operator\.reoptimization_period = -1 is out of range"),
    ],
)
def test_bad_lead_keys_are_refused(sets: list[str], message: str):
    """A lead-time key with a wrong value gives one clear message naming the key."""
    with pytest.raises(ConfigError, match=message):
        load_config(DEMO_CONFIG, sets)


def test_agenda_answers_dynamic_prebookings_in_batches():
    """Pre-bookings with a request time after 0 come out of the agenda with the on-demand ones."""
    rng = random.Random(1)
    trips = [_prebooked(rng, "day", 2000.0), _prebooked(rng, "dyn", 2000.0, 130.0)]
    trips.append(make_trip(random_request(rng, "od", 100.0), ORACLE, PARAMS))
    agenda = Agenda.of(trips, Config().operator)
    agenda.begin(0.0)
    assert agenda.asked_by(60.0) == []
    assert agenda.asked_by(120.0) == ["od"]
    assert agenda.asked_by(180.0) == ["dyn"]


# -- the standing plan ----------------------------------------------------------------------


def _standing(seed: int) -> tuple[random.Random, StandingPlan]:
    rng, vehicles, result, by_id = _day_plan(seed)
    plan = standing_plan(vehicles, {v.id: () for v in vehicles}, result.schedules, by_id, ORACLE, PARAMS)
    return rng, plan


def test_tail_starts_where_the_visible_plan_ends():
    """Evaluating a tail from its start state times it exactly as the whole plan does."""
    _rng, vehicles, result, by_id = _day_plan(11)
    v = next(v for v in vehicles if len(result.schedules[v.id]) >= 4)
    whole = result.schedules[v.id]
    visible, tail = whole[:2], whole[2:]
    plan = standing_plan([v], {v.id: visible}, {v.id: tail}, by_id, ORACLE, PARAMS)
    ev_whole = evaluate(v, whole, by_id, ORACLE, PARAMS, with_timings=True)
    ev_tail = evaluate(plan.starts[v.id], tail, by_id, ORACLE, PARAMS, with_timings=True)
    assert ev_tail.feasible and ev_tail.timings == ev_whole.timings[2:]
    assert plan.starts[v.id].onboard == ()


@pytest.mark.parametrize("seed", range(6))
def test_insertion_into_tails_is_the_cheapest_feasible_one(seed: int):
    """With every vehicle tried, each accepted pre-booking sits at the brute-force cheapest place."""
    rng, plan = _standing(seed)
    trip = _prebooked(rng, "new", round(rng.uniform(1200, 3600)), 60.0)
    trips = dict(plan.trips) | {trip.id: trip}
    out = insert_prebookings(plan, [trip], ORACLE, PARAMS, n_vehicles=len(plan.tails))
    brute = [
        ins
        for vid in sorted(plan.tails)
        if (ins := best_insertion(plan.starts[vid], plan.tails[vid], trip, trips, ORACLE, PARAMS)) is not None
    ]
    if not brute:
        assert out.rejected == {"new"} and out.plan.tails == plan.tails
        return
    assert out.accepted == {"new"}
    assert out.plan.objective(ORACLE, PARAMS) == pytest.approx(
        plan.objective(ORACLE, PARAMS) + min(b.delta for b in brute)
    )
    for vid, tail in out.plan.tails.items():
        assert evaluate(out.plan.starts[vid], tail, out.plan.trips, ORACLE, PARAMS).feasible


def test_infeasible_pre_booking_is_rejected_and_nothing_moves():
    """A pre-booking no vehicle can reach in time is rejected; the standing plan stays."""
    _rng, plan = _standing(2)
    far = make_trip(
        Request("far", RequestKind.PREBOOKED, 60.0, 900.0, pos(99_000, 0), pos(99_500, 0)), ORACLE, PARAMS
    )
    out = insert_prebookings(plan, [far], ORACLE, PARAMS, n_vehicles=3)
    assert out.rejected == {"far"} and not out.accepted
    assert out.plan.tails == plan.tails


@pytest.mark.parametrize(
    "planner",
    [
        InsertionPlanner(InsertionConfig(n_insert_max_v=25)),
        FboPlanner(FboConfig(n_batch_c=1, n_batch_max_s=4, time_limit=5.0)),
    ],
    ids=["insertion", "fbo"],
)
@pytest.mark.parametrize("seed", range(4))
def test_reoptimization_never_drops_and_never_worsens(planner, seed: int):
    """A re-optimized standing plan serves every request of the old one, at a lower objective."""
    rng, vehicles, _, _ = _day_plan(seed)
    trips = [_prebooked(rng, f"q{i:02d}", round(rng.uniform(900, 3600)), 60.0) for i in range(10)]
    # a poor standing plan: every pre-booking appended to the first vehicle that can take it
    by_id = {t.id: t for t in trips}
    tails: dict[str, tuple] = {v.id: () for v in vehicles}
    for trip in sorted(trips, key=lambda t: t.earliest_pickup):
        for v in vehicles:
            cand = tails[v.id] + stops_for(trip)
            if evaluate(v, cand, by_id, ORACLE, PARAMS).feasible:
                tails[v.id] = cand
                break
    plan = standing_plan(vehicles, {v.id: () for v in vehicles}, tails, by_id, ORACLE, PARAMS)
    better = reoptimize(plan, planner, ORACLE, PARAMS, n_vehicles=3)
    assert better is not None  # first-fit appending leaves room to improve
    assert sorted(better.requests()) == sorted(plan.requests())
    assert better.objective(ORACLE, PARAMS) < plan.objective(ORACLE, PARAMS)


def test_reoptimization_keeps_a_plan_it_cannot_improve():
    """Re-planning the planner's own plan finds nothing better: the old plan stays."""
    _rng, vehicles, result, by_id = _day_plan(7)
    plan = standing_plan(vehicles, {v.id: () for v in vehicles}, result.schedules, by_id, ORACLE, PARAMS)
    assert (
        reoptimize(plan, InsertionPlanner(InsertionConfig(n_insert_max_v=25)), ORACLE, PARAMS, n_vehicles=3)
        is None
    )


# -- the operator ---------------------------------------------------------------------------


def _operator(*sets: str) -> Operator:
    cfg = load_config(DEMO_CONFIG, ["operator.online=insertion", "operator.prebooking=insertion", *sets])
    return Operator(cfg, ORACLE, PARAMS)


@pytest.mark.parametrize("seed", range(4))
def test_operator_answers_every_dynamic_prebooking_in_its_batch(seed: int):
    """Near ones go to the online step, far ones into the tails; every accepted one is planned."""
    rng, vehicles, result, by_id = _day_plan(seed, t0=0.0)
    op = _operator()
    op.add_trips(list(by_id.values()))
    plans = {v.id: result.schedules[v.id] for v in vehicles}
    t = 600.0
    states = [VehicleState(v.id, v.position, t) for v in vehicles]
    near = [_prebooked(rng, f"n{i}", t + 300 + 60 * i, t - 30) for i in range(2)]
    far = [_prebooked(rng, f"f{i}", t + 1500 + 300 * i, t - 30) for i in range(4)]
    op.add_trips(near + far)
    new = [tr.id for tr in near + far]
    decision = op.batch(t, states, plans, new)
    assert decision.accepted | decision.rejected == set(new)
    assert not decision.accepted & decision.rejected
    planned = {s.request_id for p in decision.plans.values() for s in p if s.kind is StopKind.PICKUP}
    assert decision.accepted <= planned
    assert set(by_id) & {s.request_id for p in plans.values() for s in p} <= planned  # accepted stay
    assert op.dynamic.inserted + op.dynamic.rejected == len(far)
    assert op.dynamic.inserted >= 1  # the tail path really ran
    assert {"n0", "n1"} & decision.accepted  # and the online step took near ones
    for v in states:
        assert evaluate(v, decision.plans[v.id], op.trips, ORACLE, PARAMS).feasible


def test_operator_reoptimizes_the_standing_plan_when_due():
    """After an insertion the standing plan is re-optimized once the period has passed, and not before."""
    rng, vehicles, result, by_id = _day_plan(3, n_requests=20, t0=0.0)
    op = _operator("operator.reoptimization_period=120")
    op.add_trips(list(by_id.values()))
    plans = {v.id: result.schedules[v.id] for v in vehicles}
    far = _prebooked(rng, "f", 3000.0, 0.0)
    op.add_trips([far])
    states = [VehicleState(v.id, v.position, 60.0) for v in vehicles]
    d1 = op.batch(60.0, states, plans, ["f"])
    assert op.dynamic.reoptimizations == 0
    d2 = op.batch(120.0, [VehicleState(v.id, v.position, 120.0) for v in vehicles], d1.plans, [])
    assert op.dynamic.reoptimizations == 0
    d3 = op.batch(180.0, [VehicleState(v.id, v.position, 180.0) for v in vehicles], d2.plans, [])
    assert op.dynamic.reoptimizations == 1
    before = {s.request_id for p in d1.plans.values() for s in p}
    assert before == {s.request_id for p in d3.plans.values() for s in p}
    op.batch(900.0, [VehicleState(v.id, v.position, 900.0) for v in vehicles], d3.plans, [])
    assert op.dynamic.reoptimizations == 1  # nothing inserted since: no re-optimization
