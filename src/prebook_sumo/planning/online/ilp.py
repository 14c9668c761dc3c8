"""The assignment ILP of the Alonso-Mora method, solver-agnostic.

One model description, :class:`AssignmentModel` - a set-partitioning problem over
*columns* (a vehicle, the requests it would serve, an integer cost) - solved by any
backend of :data:`BACKENDS` (CP-SAT, HiGHS or SCIP). With a binary ``z_c`` per column::

    minimise   sum_c cost_c * z_c
    subject to sum_{c of v} z_c == 1          for every vehicle v   (one plan each)
               sum_{c covering r} z_c == 1    for every r in ``must`` (accepted requests)
               sum_{c covering r} z_c <= 1    for every r in ``may``  (new requests)

Costs are integers (the caller scales; see
:data:`prebook_sumo.planning.online.alonso_mora.COST_SCALE`) so CP-SAT can take them and every
backend proves optimality with a zero gap. A rejected new request costs nothing here;
the ``-P`` per served request inside each column's cost is what makes serving pay.

When the caller says how much reward per served request the costs contain
(``AssignmentModel.reward``, the scaled ``P``) and that reward dominates (see
:func:`lexicographic_split`), :func:`solve` splits the problem into two well-scaled ones
with the same optimal solutions: first the most new requests served, then the cheapest
plans serving that many. With ``P`` = 10,000 € and costs in 0.0001 €, the one-shot model has
objective coefficients of ~1e9 that must be resolved to a unit; HiGHS then spent up to
30 s at the root of 5,000-column batches without proving the optimum (measured on the demo
hour at 50 % pre-booked), while both parts of the split solve in a few seconds.

Every backend honours the time limit and thread count, can warm-start from the model's
``hint`` (the previous plans; CP-SAT only if asked, see :class:`CpSatBackend`) and, on
time-out, returns its best solution (logged). If a
backend finds no solution at all, :func:`solve` falls back to the hint, which is always
feasible by construction.

The model's data types live in :mod:`~prebook_sumo.planning.online.ilp_model`, the backends
in :mod:`~prebook_sumo.planning.online.ilp_backends`; both are re-exported here.
"""

from __future__ import annotations

import logging
import math
import time
from dataclasses import replace

import numpy as np

from prebook_sumo.planning.online.ilp_backends import BACKENDS, CpSatBackend, HighsBackend, ScipBackend
from prebook_sumo.planning.online.ilp_model import (
    AssignmentModel,
    AssignmentSolution,
    Backend,
    Column,
    SolverOptions,
)

__all__ = [
    "BACKENDS",
    "AssignmentModel",
    "AssignmentSolution",
    "Backend",
    "Column",
    "CpSatBackend",
    "HighsBackend",
    "ScipBackend",
    "SolverOptions",
    "lexicographic_split",
    "solve",
]

log = logging.getLogger(__name__)


def lexicographic_split(model: AssignmentModel) -> tuple[AssignmentModel, AssignmentModel] | None:
    """The two parts of ``model`` if its reward dominates, else ``None``.

    With ``real_c = cost_c + reward * |covers_c|``, every feasible choice ``x`` costs
    ``sum real - reward * (|must| + n_may(x))`` exactly (each vehicle picks one column and
    every ``must`` request is covered once). If ``D = sum over vehicles of (max - min real
    of its columns)`` is below ``reward``, no choice serving fewer ``may`` requests can beat
    one serving more, so the optimal choices of ``model`` are exactly the cheapest-``real``
    choices among those serving the most ``may`` requests. Part one maximises the ``may``
    requests served (costs ``-n_may``); part two (its ``min_may`` set by the caller from
    part one's answer) minimises ``real`` less a per-vehicle constant: small, well-scaled
    coefficients for both."""
    if model.reward <= 0 or model.min_may:
        return None
    real = np.array([c.cost + model.reward * len(c.covers) for c in model.columns], dtype=np.int64)
    spread = 0
    for v in model.vehicles:
        ks = list(model.by_vehicle[v])
        spread += int(real[ks].max() - real[ks].min())
    if spread >= model.reward:
        return None
    base = {v: int(real[list(model.by_vehicle[v])].min()) for v in model.vehicles}
    w = model.may_counts()
    count = tuple(Column(c.vehicle, c.covers, -int(w[k])) for k, c in enumerate(model.columns))
    cheap = tuple(
        Column(c.vehicle, c.covers, int(real[k]) - base[c.vehicle]) for k, c in enumerate(model.columns)
    )
    most = AssignmentModel(model.vehicles, count, model.must, model.may, model.hint)
    cheapest = AssignmentModel(model.vehicles, cheap, model.must, model.may, model.hint)
    return most, cheapest


def solve(model: AssignmentModel, backend: Backend, options: SolverOptions) -> AssignmentSolution:
    """Solve with ``backend`` (in two parts when :func:`lexicographic_split` allows); fall
    back to the hint if it finds nothing; check the result."""
    t0 = time.perf_counter()
    parts = lexicographic_split(model)
    sol = backend(model, options) if parts is None else _solve_split(model, *parts, backend, options)
    if sol is None:
        if not model.hint:
            raise RuntimeError("the assignment ILP found no solution and the model has no hint")
        log.warning(
            "assignment ILP: no solution within %.1f s; keeping the previous plans", options.time_limit
        )
        return AssignmentSolution(
            model.hint, model.cost(model.hint), False, "no-solution:hint", time.perf_counter() - t0
        )
    if not model.is_feasible(sol.chosen):
        raise RuntimeError(f"assignment ILP backend returned an infeasible solution ({sol.status})")
    if not sol.optimal:
        log.warning(
            "assignment ILP: time limit %.1f s reached, using the best solution found (%s)",
            options.time_limit,
            sol.status,
        )
    return sol


def _left(options: SolverOptions, t0: float) -> SolverOptions:
    """The time left of ``options.time_limit`` since ``t0``, in whole seconds while more than
    one is left: the solver's options then do not carry the machine's speed (a run's
    decisions must not depend on it while the limit does not bind)."""
    left = options.time_limit - (time.perf_counter() - t0)
    return SolverOptions(max(math.floor(left) if left > 1.0 else left, 0.1), options.num_workers)


def _solve_split(
    model: AssignmentModel,
    most: AssignmentModel,
    cheapest: AssignmentModel,
    backend: Backend,
    options: SolverOptions,
) -> AssignmentSolution | None:
    """Part one, then part two restricted to part one's count, within one time limit; the
    answer is in ``model``'s costs. Part one's answer is part two's start."""
    t0 = time.perf_counter()
    first = backend(most, options) if model.may else None
    if model.may and first is None:  # nothing in time: the one-shot model gets what is left
        return backend(model, _left(options, t0))
    k_most = -first.objective if first is not None else 0
    hint = first.chosen if first is not None else model.hint
    second_model = replace(cheapest, hint=hint, min_may=k_most)
    second = backend(second_model, _left(options, t0))
    if second is None:
        if first is None:
            return None
        # part two found nothing in the time left (HiGHS takes no start with a min_may row):
        # part one's plan is feasible in ``model`` and serves the most, so it beats the
        # previous plans, which would turn away every new request of the batch
        log.warning(
            "assignment ILP: the cheapest plan for %d served not found in time; keeping part one's", k_most
        )
        return AssignmentSolution(
            first.chosen, model.cost(first.chosen), False, "split:first-only", time.perf_counter() - t0
        )
    optimal = second.optimal and (first is None or first.optimal)
    status = second.status if first is None or first.optimal else first.status
    return AssignmentSolution(
        second.chosen, model.cost(second.chosen), optimal, status, time.perf_counter() - t0
    )
