"""The solver-agnostic assignment ILP: backends agree with each other and with brute force."""

from __future__ import annotations

import itertools
import logging
import random

import pytest

from prebook_sumo.planning.online.ilp import (
    BACKENDS,
    AssignmentModel,
    AssignmentSolution,
    Column,
    CpSatBackend,
    SolverOptions,
    lexicographic_split,
    solve,
)

OPTIONS = SolverOptions(time_limit=20.0, num_workers=2)


def random_model(rng, n_veh=4, n_req=6):
    """Random columns; every vehicle's first column (its 'current plan') forms the hint."""
    vehicles = tuple(f"v{i}" for i in range(n_veh))
    reqs = [f"r{i}" for i in range(n_req)]
    n_must = rng.randint(0, min(n_veh, n_req))
    must, may = frozenset(reqs[:n_must]), frozenset(reqs[n_must:])
    columns, hint = [], []
    for i, v in enumerate(vehicles):
        hint.append(len(columns))
        covers = frozenset([reqs[i]]) if i < n_must else frozenset()
        columns.append(Column(v, covers, rng.randint(-100_000, 100_000)))
        for _ in range(rng.randint(0, 10)):
            sub = frozenset(rng.sample(reqs, rng.randint(0, 3)))
            columns.append(Column(v, sub, rng.randint(-100_000, 100_000) - 1_000_000 * len(sub & may)))
    return AssignmentModel(vehicles, tuple(columns), must, may, tuple(hint))


def brute(model):
    best = None
    for chosen in itertools.product(*(model.by_vehicle[v] for v in model.vehicles)):
        if model.is_feasible(chosen):
            c = model.cost(chosen)
            best = c if best is None else min(best, c)
    return best


@pytest.mark.parametrize("seed", range(40))
def test_backends_agree_with_brute_force(seed):
    """CP-SAT (tuned, default, hinted), HiGHS and SCIP all reach the brute-force optimum."""
    model = random_model(random.Random(seed))
    want = brute(model)
    for backend in (*BACKENDS.values(), CpSatBackend(tuned=False), CpSatBackend(use_hint=True)):
        sol = solve(model, backend, OPTIONS)
        assert sol.optimal, sol.status
        assert model.is_feasible(sol.chosen)
        assert sol.objective == want, (backend, sol.status)


def test_cpsat_single_worker_tuning():
    """The 1-worker tuning (linearization level 2) is also exact."""
    model = random_model(random.Random(99), n_veh=6, n_req=8)
    sol = solve(model, BACKENDS["cpsat"], SolverOptions(time_limit=20.0, num_workers=1))
    assert sol.optimal and sol.objective == brute(model)


def test_new_request_left_out_when_serving_costs_more():
    """A new request is served only if its column is cheaper; leaving it out costs nothing."""
    cols = (Column("v", frozenset(), 0), Column("v", frozenset({"n"}), 5))
    model = AssignmentModel(("v",), cols, frozenset(), frozenset({"n"}), (0,))
    for backend in BACKENDS.values():
        assert solve(model, backend, OPTIONS).chosen == (0,)
    cheap = (Column("v", frozenset(), 0), Column("v", frozenset({"n"}), -5))
    model = AssignmentModel(("v",), cheap, frozenset(), frozenset({"n"}), (0,))
    for backend in BACKENDS.values():
        assert solve(model, backend, OPTIONS).chosen == (1,)


def test_accepted_request_served_exactly_once():
    """An accepted request must be covered once even when dropping it would be cheaper."""
    cols = (
        Column("a", frozenset({"r"}), 100),
        Column("a", frozenset(), 0),
        Column("b", frozenset(), 0),
        Column("b", frozenset({"r"}), 50),
    )
    model = AssignmentModel(("a", "b"), cols, frozenset({"r"}), frozenset(), (0, 2))
    for backend in BACKENDS.values():
        sol = solve(model, backend, OPTIONS)
        assert sol.chosen == (1, 3) and sol.objective == 50


def test_model_validation():
    """Bad models are rejected where they are built, with a message saying what is wrong."""
    with pytest.raises(ValueError, match="no column"):
        AssignmentModel(("a", "b"), (Column("a", frozenset(), 0),), frozenset(), frozenset())
    with pytest.raises(ValueError, match="neither"):
        AssignmentModel(("a",), (Column("a", frozenset({"x"}), 0),), frozenset(), frozenset())
    with pytest.raises(ValueError, match="hint"):
        AssignmentModel(("a",), (Column("a", frozenset(), 0),), frozenset({"r"}), frozenset(), (0,))


def test_falls_back_to_hint_when_backend_finds_nothing(caplog):
    """No solution within the limits: the previous plans (the hint) are kept and logged."""
    model = random_model(random.Random(5))

    def give_up(model, options):
        return None

    with caplog.at_level(logging.WARNING):
        sol = solve(model, give_up, OPTIONS)
    assert sol.chosen == model.hint and not sol.optimal
    assert "keeping the previous plans" in caplog.text


def test_rejects_infeasible_backend_answer():
    """A backend answer that breaks a constraint is a bug and raises."""
    model = random_model(random.Random(6))

    def wrong(model, options):
        chosen = tuple(model.by_vehicle[v][0] for v in model.vehicles)[:-1]
        return AssignmentSolution(chosen, 0, True, "wrong")

    with pytest.raises(RuntimeError, match="infeasible"):
        solve(model, wrong, OPTIONS)


def rewarded_model(rng, reward, n_veh=4, n_req=7):
    """Columns priced as the assigner prices them: a real cost less ``reward`` per request
    covered (fixed stops' rewards included as a per-vehicle constant)."""
    vehicles = tuple(f"v{i}" for i in range(n_veh))
    reqs = [f"r{i}" for i in range(n_req)]
    n_must = rng.randint(0, min(n_veh, n_req))
    must, may = frozenset(reqs[:n_must]), frozenset(reqs[n_must:])
    columns, hint = [], []
    for i, v in enumerate(vehicles):
        fixed = rng.randint(0, 2)
        hint.append(len(columns))
        covers = frozenset([reqs[i]]) if i < n_must else frozenset()
        extra = [frozenset(rng.sample(reqs, rng.randint(0, 3))) for _ in range(rng.randint(0, 12))]
        for sub in [covers, *extra]:
            real = rng.randint(0, 50_000) + 7_000 * len(sub)
            columns.append(Column(v, sub, real - reward * (len(sub) + fixed)))
    return AssignmentModel(vehicles, tuple(columns), must, may, tuple(hint), reward=reward)


@pytest.mark.parametrize("seed", range(40))
def test_lexicographic_split_keeps_the_optimum(seed):
    """With a dominating reward the two-part solve reaches the brute-force optimum of the
    one-shot model, on every backend; with a small reward (no split) too."""
    rng = random.Random(seed)
    for reward in (10**8, 20_000):
        model = rewarded_model(rng, reward)
        assert (lexicographic_split(model) is not None) == (reward == 10**8)
        want = brute(model)
        for backend in BACKENDS.values():
            sol = solve(model, backend, OPTIONS)
            assert sol.optimal, sol.status
            assert model.is_feasible(sol.chosen)
            assert sol.objective == want, (backend, reward, sol.status)


def test_split_refused_when_reward_does_not_dominate():
    """A per-vehicle cost spread at or above the reward could trade a served request for
    cheaper plans: no split then (the one-shot model decides)."""
    cols = (
        Column("a", frozenset(), 0),
        Column("a", frozenset({"n"}), 150 - 100),  # real 150: spread 150 >= reward 100
    )
    model = AssignmentModel(("a",), cols, frozenset(), frozenset({"n"}), (0,), reward=100)
    assert lexicographic_split(model) is None
    assert solve(model, BACKENDS["highs"], OPTIONS).chosen == (0,)


def test_min_may_row_is_honoured():
    """``min_may`` forces that many new requests in, at a cost, on every backend."""
    cols = (
        Column("a", frozenset(), 0),
        Column("a", frozenset({"n"}), 5),
        Column("b", frozenset(), 0),
        Column("b", frozenset({"m"}), 9),
    )
    model = AssignmentModel(("a", "b"), cols, frozenset(), frozenset({"n", "m"}), min_may=1)
    for backend in BACKENDS.values():
        sol = solve(model, backend, OPTIONS)
        assert sol.chosen == (1, 2) and sol.objective == 5


def test_highs_solves_with_any_thread_count_in_one_process():
    """HiGHS fixes its global scheduler at the first solve; solves with another thread count
    (e.g. FBO and the online ILP configured differently) must still get their answer."""
    model = random_model(random.Random(3))
    want = brute(model)
    for workers in (2, 1, 2, 1):
        sol = solve(model, BACKENDS["highs"], SolverOptions(time_limit=20.0, num_workers=workers))
        assert sol.optimal and sol.objective == want, (workers, sol.status)


def test_split_keeps_part_one_when_part_two_finds_nothing():
    """Part two (cheapest plans for the most served) timing out must not throw away part
    one's answer for the previous plans: the batch still serves the most new requests."""
    rng = random.Random(5)
    model = rewarded_model(rng, 10**8)
    parts = lexicographic_split(model)
    assert parts is not None and model.may
    highs = BACKENDS["highs"]

    def part_two_times_out(m, options):
        return None if m.min_may else highs(m, options)

    sol = solve(model, part_two_times_out, OPTIONS)
    first = highs(parts[0], OPTIONS)
    assert sol.status == "split:first-only" and not sol.optimal
    assert sol.chosen == first.chosen and model.is_feasible(sol.chosen)
    served = lambda chosen: sum(len(model.columns[k].covers & model.may) for k in chosen)  # noqa: E731
    assert served(sol.chosen) == -first.objective > served(model.hint)
