"""Forecast-aware offline planning (ghost requests): ghosts never reach the result, the
real schedules are feasible, no pre-booking the plain planner accepts is refused, the
sample is seeded, and the shaped plan holds in SUMO."""

from __future__ import annotations

import json
import random

import pandas as pd
import pytest

from prebook_sumo.config import FboConfig, InsertionConfig, LnsConfig, load_config
from prebook_sumo.data.forecast import GHOST_PREFIX, ghost_requests, is_ghost, sample_ghosts
from prebook_sumo.errors import ConfigError
from prebook_sumo.model import Request, RequestKind, Stop, StopKind, VehicleState
from prebook_sumo.network.oracle import SumoNetwork, TravelTimeFactors
from prebook_sumo.planning.offline.fbo import FboPlanner
from prebook_sumo.planning.offline.forecast import ForecastPlanner, _strip, with_forecast
from prebook_sumo.planning.offline.ghost_search import SearchSettings, fit_ghosts
from prebook_sumo.planning.offline.insertion import InsertionPlanner
from prebook_sumo.planning.offline.lns import LnsPlanner
from prebook_sumo.planning.operator import PREBOOKING
from prebook_sumo.planning.schedule import evaluate, make_trip
from prebook_sumo.results.audit import audit_run
from prebook_sumo.simulation.loop import run
from test_offline import ORACLE, check_result, random_instance

from conftest import DEMO_CONFIG
from fakes import PARAMS, pos, random_request

BASES = {
    "insertion": lambda: InsertionPlanner(InsertionConfig(n_insert_max_v=25)),
    "fbo": lambda: FboPlanner(FboConfig(n_batch_c=1, n_batch_max_s=4, time_limit=30.0)),
    "lns": lambda: LnsPlanner(
        LnsConfig(time_limit=3600.0, max_iterations=40, seed=0), InsertionPlanner(InsertionConfig())
    ),
}


def ghosts_on_plane(n: int, seed: int, horizon: float = 3600.0):
    """A source of ``n`` seeded on-demand ghosts on the fake plane."""
    rng = random.Random(seed)
    forecast = [random_request(rng, f"f{i:03d}", round(rng.uniform(0, horizon))) for i in range(3 * n)]
    sample = sample_ghosts(forecast, n, random.Random(seed + 1))
    return lambda oracle: sample


def loaded_instance(seed: int):
    """Few vehicles, many pre-bookings: ghosts compete with them for capacity."""
    return random_instance(seed, n_requests=24, n_vehicles=3, horizon=3600.0)


@pytest.mark.parametrize("base", BASES)
@pytest.mark.parametrize("seed", [0, 1, 2])
def test_ghosts_never_in_result_and_plan_feasible(base, seed):
    """No ghost in any schedule or answer; every schedule is feasible over the day."""
    trips, vehicles = loaded_instance(seed)
    planner = ForecastPlanner(BASES[base](), ghosts_on_plane(20, seed))
    result = planner(trips, vehicles, ORACLE, PARAMS)
    check_result(result, trips, vehicles)
    stops = [s for plan in result.schedules.values() for s in plan]
    assert not any(is_ghost(s.request_id) for s in stops)
    assert not any(is_ghost(r) for r in result.accepted | result.rejected)
    st = planner.last_stats
    assert st.ghosts == 20 and st.ghosts_planned > 0  # the ghosts were really planned


@pytest.mark.parametrize("base", BASES)
@pytest.mark.parametrize("seed", [0, 1, 2, 3])
def test_no_pre_booking_lost_that_plain_accepts(base, seed):
    """Every pre-booking the plain planner accepts is accepted with the forecast too."""
    trips, vehicles = loaded_instance(seed)
    plain = BASES[base]()(trips, vehicles, ORACLE, PARAMS)
    planner = ForecastPlanner(BASES[base](), ghosts_on_plane(30, seed))
    result = planner(trips, vehicles, ORACLE, PARAMS)
    assert plain.accepted <= result.accepted
    assert planner.last_stats.plain_accepted == len(plain.accepted)


def test_ghosts_change_the_plan():
    """On some instance the ghosts shape the real schedules (a wrapper that ignores
    them would pass the other tests)."""
    changed = 0
    for seed in range(4):
        trips, vehicles = loaded_instance(seed)
        plain = BASES["insertion"]()(trips, vehicles, ORACLE, PARAMS)
        planner = ForecastPlanner(BASES["insertion"](), ghosts_on_plane(30, seed))
        result = planner(trips, vehicles, ORACLE, PARAMS)
        changed += planner.last_stats.used == "shaped" and result.schedules != plain.schedules
    assert changed >= 2


def test_deterministic_for_a_seed():
    """The same seeds give the same ghosts and the same plan; another seed other ghosts."""
    trips, vehicles = loaded_instance(5)
    a = ForecastPlanner(BASES["fbo"](), ghosts_on_plane(20, 7))(trips, vehicles, ORACLE, PARAMS)
    b = ForecastPlanner(BASES["fbo"](), ghosts_on_plane(20, 7))(trips, vehicles, ORACLE, PARAMS)
    assert a.schedules == b.schedules and a.accepted == b.accepted
    assert ghosts_on_plane(20, 7)(ORACLE) == ghosts_on_plane(20, 7)(ORACLE)
    assert ghosts_on_plane(20, 7)(ORACLE) != ghosts_on_plane(20, 8)(ORACLE)


@pytest.mark.parametrize("seed", [0, 1, 2, 3])
def test_the_fast_insertion_check_plans_what_the_reference_plans(monkeypatch, seed):
    """Re-inserting pre-bookings with the local check gives the plan the reference check
    (:func:`fast_best_insertion`) gives, stop for stop (the I base too)."""
    from prebook_sumo.planning.offline import forecast, local_insert
    from prebook_sumo.planning.offline.insertion import fast_best_insertion

    trips, vehicles = loaded_instance(seed)
    fast = ForecastPlanner(BASES["insertion"](), ghosts_on_plane(30, seed))(trips, vehicles, ORACLE, PARAMS)
    monkeypatch.setattr(forecast, "exact_best_insertion", fast_best_insertion)
    monkeypatch.setattr(local_insert, "exact_best_insertion", fast_best_insertion)
    ref = ForecastPlanner(BASES["insertion"](), ghosts_on_plane(30, seed))(trips, vehicles, ORACLE, PARAMS)
    assert fast.schedules == ref.schedules and fast.accepted == ref.accepted
    assert fast.objective == ref.objective


def test_no_ghosts_returns_the_plain_plan():
    """An empty forecast leaves the plain plan as it is."""
    trips, vehicles = loaded_instance(0)
    plain = BASES["fbo"]()(trips, vehicles, ORACLE, PARAMS)
    result = ForecastPlanner(BASES["fbo"](), lambda oracle: [])(trips, vehicles, ORACLE, PARAMS)
    assert result.schedules == plain.schedules and result.accepted == plain.accepted


def test_ghost_id_clash_raises():
    """A ghost whose id is a pre-booking's (or lacks the prefix) is refused loudly."""
    trips, vehicles = loaded_instance(0)
    bad = [Request("r00", RequestKind.ON_DEMAND, 10.0, 10.0, pos(0, 0), pos(500, 0))]
    with pytest.raises(ValueError, match="clash"):
        ForecastPlanner(BASES["insertion"](), lambda oracle: bad)(trips, vehicles, ORACLE, PARAMS)


def _pre(rid: str, t_e: float, o, d) -> Request:
    return Request(rid, RequestKind.PREBOOKED, 0.0, t_e, pos(*o), pos(*d))


def test_stripped_schedule_that_breaks_is_rebuilt():
    """Removing a ghost before a pick-up makes the passenger ride longer (picked up early,
    then waiting on board at the next pick-up): the vehicle is rebuilt feasibly."""
    # r: 0 -> 2000 m (200 s direct); s picked up at 1000 m at t_e=300. With the ghost first,
    # r is picked up at ~250 s and rides ~300 s; without it at 0 s and would ride 530 s.
    r = make_trip(_pre("r", 0.0, (0, 0), (2000, 0)), ORACLE, PARAMS)
    s = make_trip(_pre("s", 330.0, (1000, 0), (1500, 0)), ORACLE, PARAMS)
    g = make_trip(
        Request(f"{GHOST_PREFIX}0", RequestKind.ON_DEMAND, 0.0, 0.0, pos(0, 0), pos(0, 1000)), ORACLE, PARAMS
    )
    trips = {t.id: t for t in (r, s, g)}
    v = VehicleState("v0", pos(0, 0), 0.0)
    joint = (
        Stop(StopKind.PICKUP, g.id, g.request.origin),
        Stop(StopKind.DROPOFF, g.id, g.request.destination),
        Stop(StopKind.PICKUP, "r", r.request.origin),
        Stop(StopKind.PICKUP, "s", s.request.origin),
        Stop(StopKind.DROPOFF, "s", s.request.destination),
        Stop(StopKind.DROPOFF, "r", r.request.destination),
    )
    assert evaluate(v, joint, trips, ORACLE, PARAMS).feasible
    stripped = tuple(x for x in joint if not is_ghost(x.request_id))
    assert not evaluate(v, stripped, trips, ORACLE, PARAMS).feasible
    plans, rebuilt, left_out = _strip({"v0": joint}, [v], trips, ORACLE, PARAMS)
    assert rebuilt == 1
    assert evaluate(v, plans[0].stops, trips, ORACLE, PARAMS).feasible
    served = {x.request_id for x in plans[0].stops}
    assert served | left_out == {"r", "s"} and not any(is_ghost(x) for x in served)


def test_factory_hook_wraps_only_when_asked():
    """forecast.method=none gives the plain planner; ghosts wraps it."""
    cfg = load_config(DEMO_CONFIG)
    assert isinstance(with_forecast(PREBOOKING["fbo"])(cfg), FboPlanner)
    cfg = load_config(DEMO_CONFIG, ["operator.forecast.method=ghosts", "operator.prebooking=insertion"])
    planner = with_forecast(PREBOOKING["insertion"])(cfg)
    assert isinstance(planner, ForecastPlanner) and isinstance(planner.base, InsertionPlanner)


def test_ghosts_from_the_demo_config():
    """The demo's ghosts: share x on-demand count of another synthetic draw, in the window,
    seeded by operator.forecast.seed."""
    over = [
        "operator.forecast.method=ghosts",
        "demand.prebooking_share=0.5",
        "operator.forecast.ghost_share=0.4",
    ]
    cfg = load_config(DEMO_CONFIG, over)
    net = SumoNetwork(cfg.network.net_file, TravelTimeFactors.constant(1.0))
    ghosts = ghost_requests(cfg, net)
    assert 0.4 * 0.5 * 200 < len(ghosts) < 0.4 * 0.5 * 300  # ~240 requests per hour
    assert all(is_ghost(g.id) and g.kind is RequestKind.ON_DEMAND for g in ghosts)
    assert all(0 <= g.earliest_pickup < 3600 for g in ghosts)
    assert ghost_requests(cfg, net) == ghosts
    other = ghost_requests(load_config(DEMO_CONFIG, [*over, "operator.forecast.seed=2"]), net)
    assert other != ghosts


def test_file_demand_needs_a_forecast_file(tmp_path):
    """ghosts with demand from a file and no forecast file: one clear config error."""
    csv = tmp_path / "req.csv"
    csv.write_text(
        "id,kind,request_time,earliest_pickup,origin_edge,origin_pos,destination_edge,destination_pos\n"
    )
    over = ["operator.forecast.method=ghosts", "demand.source=file", f"demand.file={csv}"]
    with pytest.raises(ConfigError, match=r"operator\.forecast\.file"):
        load_config(DEMO_CONFIG, over)
    with pytest.raises(ConfigError, match="does not exist"):
        load_config(DEMO_CONFIG, [*over, f"operator.forecast.file={tmp_path / 'none.csv'}"])


@pytest.mark.sumo
@pytest.mark.parametrize("method", ["none", "ghosts", "ghosts-plain"])
def test_forecast_plan_holds_in_sumo(tmp_path, method):
    """Half the demo pre-booked, forecast off and on (both shapings): the run completes,
    every accepted pre-booking is served and the strict audit passes."""
    method, _, shaping = method.partition("-")
    cfg = load_config(
        DEMO_CONFIG,
        [
            "simulation.end=1800",
            "output.progress=false",
            "demand.prebooking_share=0.5",
            f"operator.forecast.method={method}",
            f"operator.forecast.shaping={shaping or 'joint'}",
            "operator.forecast.shape_rounds=300",
        ],
    )
    result = run(cfg, tmp_path, progress=False)
    report = audit_run(tmp_path)
    assert report.strict_ok, report.summary(strict=True)
    req = pd.read_csv(tmp_path / "requests.csv")
    pre = req[req["kind"] == "prebooked"]
    accepted = pre[pre["status"] != "rejected"]
    assert len(accepted) > 0 and (accepted["status"] == "served").all()
    assert not req["id"].astype(str).str.startswith(GHOST_PREFIX).any()
    assert result.kpis["promises"]["by_kind"]["prebooked"]["kept_share"] == 1.0
    # kpis.json says what the ghosts did: which plan was used, what each accepted
    fc = json.loads((tmp_path / "kpis.json").read_text()).get("forecast")
    if method == "none":
        assert fc is None
    else:
        assert fc["used"] in ("shaped", "plain") and fc["ghosts"] > 0
        assert fc["plain_accepted"] == len(accepted) or fc["used"] == "shaped"
        assert fc["shaped_accepted"] == len(accepted) or fc["used"] == "plain"
        assert ("search" in fc) == (shaping == "plain")
        if shaping == "plain":
            assert fc["search"]["rounds"] == 300 and fc["plain_refused"] == 0


@pytest.mark.parametrize("seed", [0, 1, 2, 3])
def test_count_rule_never_serves_fewer(seed):
    """require_plain_answers=False: feasible, ghost-free, never fewer pre-bookings accepted
    and never a worse offline objective than the plain plan."""
    trips, vehicles = loaded_instance(seed)
    plain = BASES["insertion"]()(trips, vehicles, ORACLE, PARAMS)
    planner = ForecastPlanner(BASES["insertion"](), ghosts_on_plane(30, seed), require_plain_answers=False)
    result = planner(trips, vehicles, ORACLE, PARAMS)
    check_result(result, trips, vehicles)
    assert len(result.accepted) >= len(plain.accepted)
    assert result.objective <= plain.objective + 1e-6
    st = planner.last_stats
    assert st.used == "plain" or st.shaped_accepted == len(result.accepted)


def test_the_repair_brings_back_what_the_ghosts_displaced():
    """Where the shaped plan loses a pre-booking the plain plan accepts, the repair (step 4)
    makes room for it on some instances, so the shaped plan is used; it never loses one that
    was in, and its plan passes the same checks."""
    turned = 0
    for seed in range(8):
        trips, vehicles = loaded_instance(seed)
        plain = BASES["insertion"]()(trips, vehicles, ORACLE, PARAMS)
        without = ForecastPlanner(BASES["insertion"](), ghosts_on_plane(30, seed))
        without(trips, vehicles, ORACLE, PARAMS)
        planner = ForecastPlanner(BASES["insertion"](), ghosts_on_plane(30, seed), repair_rounds=200)
        result = planner(trips, vehicles, ORACLE, PARAMS)
        check_result(result, trips, vehicles)
        st, st0 = planner.last_stats, without.last_stats
        assert plain.accepted <= result.accepted
        assert st.plain_refused <= st0.plain_refused and st.repaired == st0.plain_refused - st.plain_refused
        assert (st.repair_rounds > 0) == (st0.plain_refused > 0)
        turned += st0.used == "plain" and st.used == "shaped"
    assert turned >= 1


def test_a_repair_round_that_serves_fewer_is_rolled_back():
    """_repair keeps a round only if it serves more of the kept pre-bookings (or as many
    and more in all): whatever was served before is still served after."""
    from prebook_sumo.planning.offline.forecast import _repair
    from prebook_sumo.planning.offline.insertion import VehiclePlan

    trips, vehicles = loaded_instance(4)
    by_id = {t.id: t for t in trips}
    plain = BASES["insertion"]()(trips, vehicles, ORACLE, PARAMS)
    plans = [VehiclePlan.build(v, plain.schedules[v.id], by_id, ORACLE, PARAMS) for v in vehicles]
    served = {s.request_id for p in plans for s in p.stops if s.kind is StopKind.PICKUP}
    out, rounds, back = _repair(
        plans, set(plain.rejected), frozenset(plain.accepted), by_id, ORACLE, PARAMS,
        rounds=50, max_remove=6, n_vehicles=50, rng=random.Random(0),
    )  # fmt: skip
    after = {s.request_id for p in out for s in p.stops if s.kind is StopKind.PICKUP}
    assert rounds == 50 or back == len(plain.rejected)
    assert set(plain.accepted) <= after and len(after) == len(served) + back
    for v, p in zip(vehicles, out, strict=True):
        assert evaluate(v, p.stops, by_id, ORACLE, PARAMS).feasible


FIT = SearchSettings(rounds=150, time_limit=3600.0, seed=0, kernel="python")


@pytest.mark.parametrize("base", BASES)
@pytest.mark.parametrize("seed", [0, 1, 2, 3])
def test_fitted_ghosts_never_cost_an_answer(base, seed):
    """shaping=plain: the plan is feasible and ghost-free, accepts every pre-booking the
    plain plan accepts, so the shaped plan is always the one used."""
    trips, vehicles = loaded_instance(seed)
    plain = BASES[base]()(trips, vehicles, ORACLE, PARAMS)
    planner = ForecastPlanner(BASES[base](), ghosts_on_plane(30, seed), search=FIT)
    result = planner(trips, vehicles, ORACLE, PARAMS)
    check_result(result, trips, vehicles)
    assert not any(is_ghost(s.request_id) for plan in result.schedules.values() for s in plan)
    assert plain.accepted <= result.accepted
    st, fit = planner.last_stats, planner.last_search
    assert st.used == "shaped" and st.plain_refused == 0
    assert fit.rounds == FIT.rounds and st.ghosts_planned == fit.ghosts_served > 0
    assert fit.ghosts_served >= fit.ghosts_inserted  # a round never loses what it had


def test_fit_ghosts_keeps_every_served_pre_booking_in_every_kept_round():
    """fit_ghosts directly: the plain plan's pre-bookings are all still in the fitted
    schedules, each served once, every schedule feasible with the ghosts; and the rounds
    fit more ghosts than the first insertion on some instance (the search does something)."""
    gained = 0
    for seed in range(4):
        trips, vehicles = loaded_instance(seed)
        by_id = {t.id: t for t in trips}
        plain = BASES["insertion"]()(trips, vehicles, ORACLE, PARAMS)
        ghosts = {g.id: g for g in (make_trip(r, ORACLE, PARAMS) for r in ghosts_on_plane(30, seed)(ORACLE))}
        fitted, st = fit_ghosts(plain.schedules, by_id, ghosts, vehicles, ORACLE, PARAMS, FIT)
        picks = [s.request_id for stops in fitted.values() for s in stops if s.kind is StopKind.PICKUP]
        assert len(picks) == len(set(picks)) and set(plain.accepted) <= set(picks)
        every = {**by_id, **ghosts}
        for v in vehicles:
            assert evaluate(v, fitted[v.id], every, ORACLE, PARAMS).feasible
        assert st.ghosts_served == sum(is_ghost(r) for r in picks)
        assert st.real_added == len(set(picks) - set(plain.accepted) - set(ghosts))
        gained += st.ghosts_served > st.ghosts_inserted
    assert gained >= 1


def test_fitted_ghosts_change_the_plan_and_are_deterministic():
    """The fitted ghosts move the real schedules on some instance; the same seed gives the
    same plan twice."""
    changed = 0
    for seed in range(4):
        trips, vehicles = loaded_instance(seed)
        plain = BASES["insertion"]()(trips, vehicles, ORACLE, PARAMS)
        a = ForecastPlanner(BASES["insertion"](), ghosts_on_plane(30, seed), search=FIT)(
            trips, vehicles, ORACLE, PARAMS
        )
        b = ForecastPlanner(BASES["insertion"](), ghosts_on_plane(30, seed), search=FIT)(
            trips, vehicles, ORACLE, PARAMS
        )
        assert a.schedules == b.schedules and a.accepted == b.accepted
        changed += a.schedules != plain.schedules
    assert changed >= 2


def test_the_factory_passes_the_plain_shaping():
    """operator.forecast.shaping=plain gives a planner with the search settings of the
    config (rounds, budget, seed, the LNS's moves); joint gives none."""
    over = ["operator.forecast.method=ghosts", "operator.prebooking=insertion"]
    shape = [
        "operator.forecast.shaping=plain",
        "operator.forecast.shape_rounds=7",
        "operator.lns.max_remove=9",
    ]
    cfg = load_config(DEMO_CONFIG, [*over, *shape])
    planner = with_forecast(PREBOOKING["insertion"])(cfg)
    assert planner.search is not None and planner.search.rounds == 7 and planner.search.max_remove == 9
    assert with_forecast(PREBOOKING["insertion"])(load_config(DEMO_CONFIG, over)).search is None
