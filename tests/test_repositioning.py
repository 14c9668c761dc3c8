"""Reactive repositioning: eligibility rule and optimal assignment."""

from __future__ import annotations

import itertools
import random

import pytest

from prebook_sumo.model import VehicleState
from prebook_sumo.planning.online.repositioning import (
    RepositionCandidate,
    assign_repositioning,
    eligible_cost,
)

from fakes import PlaneOracle, pos

ORACLE = PlaneOracle(speed=10.0)
T_REPO = 3600.0


def test_far_future_prebooking_is_repositioned_near_one_is_not():
    """(c) A vehicle whose next pre-booking is far in the future qualifies; one whose
    pre-booking is near does not, even though it is closer to the target."""
    target = pos(1000, 0)
    near = RepositionCandidate(VehicleState("near", pos(900, 0), 0.0), (pos(0, 0), 1000.0))
    far = RepositionCandidate(VehicleState("far", pos(0, 0), 0.0), (pos(0, 0), 5000.0))
    assert eligible_cost(near, target, 0.0, T_REPO, ORACLE) is None
    # 100 s there + 100 s back - 0 s direct
    assert eligible_cost(far, target, 0.0, T_REPO, ORACLE) == pytest.approx(200.0)
    moves = assign_repositioning(0.0, [near, far], [target], ORACLE, t_repo=T_REPO)
    assert [(m.vehicle, m.target) for m in moves] == [("far", target)]
    assert moves[0].leave_by == pytest.approx(5000.0 - 100.0)


def test_eligibility_boundary():
    """Eligible only if t_b > t + T_repo + tt(p_v, p_r) + tt(p_r, p_b)."""
    target = pos(1000, 0)
    at = 100.0 + 3600.0 + 100.0 + 100.0
    c_tight = RepositionCandidate(VehicleState("a", pos(0, 0), 100.0), (pos(0, 0), at))
    c_ok = RepositionCandidate(VehicleState("a", pos(0, 0), 100.0), (pos(0, 0), at + 1))
    assert eligible_cost(c_tight, target, 100.0, T_REPO, ORACLE) is None
    assert eligible_cost(c_ok, target, 100.0, T_REPO, ORACLE) is not None


@pytest.mark.parametrize("seed", range(20))
def test_assignment_is_optimal(seed):
    """The assignment minimises total effective travel time (brute force check)."""
    rng = random.Random(seed)
    cands = [
        RepositionCandidate(
            VehicleState(f"v{i}", pos(rng.randrange(0, 3000, 100), rng.randrange(0, 3000, 100)), 0.0),
            None if rng.random() < 0.5 else (pos(rng.randrange(0, 3000, 100), 0), rng.uniform(0, 8000)),
        )
        for i in range(4)
    ]
    targets = [pos(rng.randrange(0, 3000, 100), rng.randrange(0, 3000, 100)) for _ in range(3)]
    moves = assign_repositioning(0.0, cands, targets, ORACLE, t_repo=T_REPO)
    by_id = {c.vehicle.id: c for c in cands}
    got = sum(eligible_cost(by_id[m.vehicle], m.target, 0.0, T_REPO, ORACLE) for m in moves)
    assert len({m.vehicle for m in moves}) == len(moves) and len({m.target for m in moves}) == len(moves)
    for m in moves:  # only eligible vehicles are picked
        assert eligible_cost(by_id[m.vehicle], m.target, 0.0, T_REPO, ORACLE) is not None
    best_n, best_cost = 0, 0.0
    for perm in itertools.permutations(range(len(cands)), len(targets)):
        pairs = [(cands[i], targets[j]) for j, i in enumerate(perm)]
        costs = [eligible_cost(c, p, 0.0, T_REPO, ORACLE) for c, p in pairs]
        ok = [x for x in costs if x is not None]
        if len(ok) > best_n or (len(ok) == best_n and sum(ok) < best_cost):
            best_n, best_cost = len(ok), sum(ok)
    assert len(moves) == best_n
    assert got == pytest.approx(best_cost)
