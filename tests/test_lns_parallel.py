"""The large-neighbourhood search on several processes (``operator.lns.workers``): the fleet
split into groups each epoch, searched in forked workers and merged. Feasible, never worse
than its start, every request served at most once, deterministic for a seed."""

from __future__ import annotations

import random
from dataclasses import replace

import pytest

from prebook_sumo.planning.offline.insertion import InsertionPlanner, VehiclePlan
from prebook_sumo.planning.offline.lns import LnsPlanner
from prebook_sumo.planning.offline.lns_ops import Context, PlanState
from prebook_sumo.planning.offline.lns_parallel import nearest_vehicle, split
from test_lns import SEARCH, STARTS
from test_offline import ORACLE, check_result, random_instance

from fakes import PARAMS

GROUPS = replace(SEARCH, workers=2, epoch_rounds=25, max_iterations=150)


def grouped(start: str = "from_insertion", **changes) -> LnsPlanner:
    return LnsPlanner(replace(GROUPS, **changes), STARTS[start]())


@pytest.mark.parametrize("start", ["from_insertion", "from_fbo"])
@pytest.mark.parametrize(
    "variant", [{}, {"workers": 3}, {"initial_repair": True}, {"acceptance": "annealing"}]
)
@pytest.mark.parametrize("seed", [0, 1, 2])
def test_groups_never_infeasible_never_worse(start, variant, seed):
    """Every schedule passes evaluate and serves each request once (check_result); the
    objective and the served count are never worse than the start plan's; the rounds of all
    groups add up to max_iterations over several epochs."""
    trips, vehicles = random_instance(seed, n_requests=60, n_vehicles=4, horizon=3600.0)
    first = STARTS[start]()(trips, vehicles, ORACLE, PARAMS)
    planner = grouped(start, **variant)
    result = planner(trips, vehicles, ORACLE, PARAMS)
    check_result(result, trips, vehicles)
    assert result.objective <= first.objective + 1e-6
    assert len(result.accepted) >= len(first.accepted)
    st = planner.last_stats
    assert st.iterations == GROUPS.max_iterations and st.epochs >= 2
    assert sum(st.tries.values()) == st.iterations


def test_groups_improve_on_insertion():
    """On loaded instances the grouped search lowers insertion's objective on every seed and
    serves more on most (merging the groups' plans must keep what they found)."""
    more = 0
    for seed in range(4):
        trips, vehicles = random_instance(seed, n_requests=60, n_vehicles=4, horizon=3600.0)
        first = InsertionPlanner()(trips, vehicles, ORACLE, PARAMS)
        result = grouped()(trips, vehicles, ORACLE, PARAMS)
        assert result.objective < first.objective - 0.1
        more += len(result.accepted) > len(first.accepted)
    assert more == 4


def test_groups_are_deterministic_for_a_seed():
    """Epochs that end on rounds give the same plan for the same seed, another for another."""
    trips, vehicles = random_instance(5, n_requests=60, n_vehicles=4, horizon=3600.0)
    a = grouped(seed=11)(trips, vehicles, ORACLE, PARAMS)
    b = grouped(seed=11)(trips, vehicles, ORACLE, PARAMS)
    assert a.schedules == b.schedules and a.objective == b.objective


def test_split_deals_every_vehicle_once_and_each_rejected_request_to_its_vehicle():
    """Groups of equal size (±1) that cover the fleet, in its order; each rejected request in
    the group of the vehicle it maps to; another draw, another split."""
    vehicles = [f"v{k:02d}" for k in range(11)]
    rejected = {f"r{k}": vehicles[(7 * k) % 11] for k in range(30)}
    groups, share = split(random.Random(4), vehicles, rejected, 3)
    assert sorted(v for g in groups for v in g) == vehicles
    assert sorted(len(g) for g in groups) == [3, 4, 4]
    assert all(g == sorted(g) for g in groups)
    assert sorted(r for s in share for r in s) == sorted(rejected)
    assert all(rejected[r] in g for g, s in zip(groups, share, strict=True) for r in s)
    assert split(random.Random(5), vehicles, rejected, 3) != (groups, share)


def test_nearest_vehicle_is_the_one_the_repair_tries_first():
    """A rejected request maps to the vehicle whose expected position at its earliest
    pick-up is closest to its origin: the first of the repair's candidates."""
    trips, vehicles = random_instance(1, n_requests=60, n_vehicles=4, horizon=3600.0)
    result = InsertionPlanner()(trips, vehicles, ORACLE, PARAMS)
    by_id = {t.id: t for t in trips}
    plans = [VehiclePlan.build(v, result.schedules[v.id], by_id, ORACLE, PARAMS) for v in vehicles]
    rejected = sorted(result.rejected)
    assert rejected
    state = PlanState.build(plans)
    ctx = Context.build(by_id, ORACLE, PARAMS)
    got = nearest_vehicle(plans, rejected, by_id, ORACLE)
    assert got == {r: vehicles[state.nearest(by_id[r], ctx, 1)[0]].id for r in rejected}


class Ticks:
    """A budget clock that advances 0.01 s per call, in each process on its own: a search's
    time is then a count of its calls, the same on any machine."""

    def __init__(self) -> None:
        self.n = 0

    def __call__(self) -> float:
        self.n += 1
        return self.n * 0.01


def test_groups_spend_the_budget_on_their_critical_path():
    """On a budget clock the epochs end when the critical path (this process's part plus the
    slowest group's task per epoch) has used time_limit, not after time_limit per group, nor
    never: a clock that counts calls makes this exact."""
    trips, vehicles = random_instance(2, n_requests=60, n_vehicles=4, horizon=3600.0)
    config = replace(GROUPS, time_limit=3.0, epoch=1.0, max_iterations=10**9, epoch_rounds=10**6, max_stall=0)
    planner = LnsPlanner(config, STARTS["from_insertion"](), budget_clock=Ticks())
    result = planner(trips, vehicles, ORACLE, PARAMS)
    check_result(result, trips, vehicles)
    st = planner.last_stats
    assert st.epochs == 3 and 2.9 <= st.epoch_span <= 3.0 + 0.1 and st.span < 3.2
    assert st.epoch_elapsed < 0.5 < st.epoch_span  # the workers' ticks are not this process's
    assert 400 <= st.iterations <= 700  # ~1.5 s of rounds per group of two vehicles' plans
