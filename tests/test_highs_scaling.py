"""The objective scaling of the planners' HiGHS solves (:func:`prebook_sumo.planning.highs.scale_objective`):
the power of two, the gap in the unscaled objective, and the integer optimum still proved."""

from __future__ import annotations

import itertools
import random

import highspy
import numpy as np
import pytest

from prebook_sumo.planning.highs import TARGET_COST, quiet_highs, run_highs, scale_objective


class Options:
    """Records setOptionValue calls."""

    def __init__(self) -> None:
        self.values: dict[str, object] = {}

    def setOptionValue(self, key: str, value: object) -> None:  # HiGHS's name
        self.values[key] = value


@pytest.mark.parametrize(
    ("largest", "exponent"), [(0.0, 0), (1000.0, 0), (TARGET_COST, 0), (3e7, -5), (-3e7, -5), (1e12, -20)]
)
def test_the_smallest_power_of_two_that_brings_the_costs_down(largest: float, exponent: int) -> None:
    h = Options()
    assert scale_objective(h, [1.0, largest], abs_gap=0.5) == exponent
    assert ("user_objective_scale" in h.values) == (exponent != 0)
    assert h.values["mip_abs_gap"] == 0.5 * 2.0**exponent
    assert max(1.0, abs(largest)) * 2.0**exponent <= TARGET_COST


def _knapsack_cover(rng: random.Random, n: int) -> tuple[np.ndarray, list[list[int]]]:
    """Integer costs of ~1e7 (as FBO's), rows 'at most one of these columns'."""
    cost = np.array([-rng.randint(10_000_000, 30_000_000) + rng.randint(0, 999) for _ in range(n)], float)
    rows = [rng.sample(range(n), rng.randint(2, 4)) for _ in range(n // 2)]
    return cost, rows


@pytest.mark.parametrize("seed", range(8))
def test_a_scaled_solve_proves_the_integer_optimum(seed: int) -> None:
    """Costs of ~1e7 with small integer differences: the scaled solve ends at the
    brute-force optimum to the unit, as the unscaled one does."""
    rng = random.Random(seed)
    n = 14
    cost, rows = _knapsack_cover(rng, n)
    best = min(
        float(cost @ np.array(x))
        for x in itertools.product((0, 1), repeat=n)
        if all(sum(x[k] for k in row) <= 1 for row in rows)
    )
    for scaled in (False, True):
        h = quiet_highs(highspy)
        h.setOptionValue("output_flag", False)
        h.setOptionValue("mip_rel_gap", 0.0)
        if scaled:
            assert scale_objective(h, cost, abs_gap=0.5) < 0
        else:
            h.setOptionValue("mip_abs_gap", 0.5)
        empty_i = np.array([], np.int32)
        h.addCols(n, cost, np.zeros(n), np.ones(n), 0, empty_i, empty_i, np.array([], float))
        h.changeColsIntegrality(n, np.arange(n, dtype=np.int32), np.ones(n, dtype=np.uint8))
        for row in rows:
            h.addRow(-highspy.kHighsInf, 1.0, len(row), np.array(row, np.int32), np.ones(len(row)))
        run_highs(highspy, h)
        assert h.getModelStatus() == highspy.HighsModelStatus.kOptimal
        got = float(cost @ np.round(np.asarray(h.getSolution().col_value)))
        assert got == best, (scaled, got, best)
