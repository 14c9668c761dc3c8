"""The assignment ILP's data: columns, the model, solver options, the solution, a backend.

Split out of :mod:`prebook_sumo.planning.online.ilp` so that the model description (what
:mod:`prebook_sumo.planning.online.alonso_mora` builds and every backend reads) is one small
module with no solver import; see :mod:`prebook_sumo.planning.online.ilp` for the
formulation.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Protocol

import numpy as np

from prebook_sumo.model import RequestId, VehicleId


@dataclass(frozen=True, slots=True)
class Column:
    """One candidate plan: ``vehicle`` serves ``covers`` (besides its fixed stops) at ``cost``."""

    vehicle: VehicleId
    covers: frozenset[RequestId]
    cost: int


@dataclass(frozen=True)
class AssignmentModel:
    """The ILP's data. ``hint``: one column index per vehicle (in ``vehicles`` order)
    forming a feasible solution, e.g. every vehicle keeping its current plan.

    ``reward``: the reward per covered request that every column's cost contains (its cost
    is ``real - reward * len(covers)``; 0 = unknown). ``min_may``: a lower bound on the
    number of ``may`` requests covered (an extra constraint row; 0 = none)."""

    vehicles: tuple[VehicleId, ...]
    columns: tuple[Column, ...]
    must: frozenset[RequestId]
    may: frozenset[RequestId]
    hint: tuple[int, ...] = ()
    reward: int = 0
    min_may: int = 0
    by_vehicle: Mapping[VehicleId, tuple[int, ...]] = field(init=False, repr=False)
    by_request: Mapping[RequestId, tuple[int, ...]] = field(init=False, repr=False)

    def __post_init__(self) -> None:
        per_v: dict[VehicleId, list[int]] = {v: [] for v in self.vehicles}
        per_r: dict[RequestId, list[int]] = {r: [] for r in sorted(self.must | self.may)}
        for k, col in enumerate(self.columns):
            if col.vehicle not in per_v:
                raise ValueError(f"column {k} names unknown vehicle {col.vehicle!r}")
            per_v[col.vehicle].append(k)
            for r in col.covers:
                if r not in per_r:
                    raise ValueError(f"column {k} covers {r!r}, which is neither in must nor in may")
                per_r[r].append(k)
        if self.must & self.may:
            raise ValueError(f"requests {sorted(self.must & self.may)} are both in must and may")
        empty = [v for v, cols in per_v.items() if not cols]
        if empty:
            raise ValueError(f"vehicles {empty} have no column; give each at least its current plan")
        object.__setattr__(self, "by_vehicle", {v: tuple(c) for v, c in per_v.items()})
        object.__setattr__(self, "by_request", {r: tuple(c) for r, c in per_r.items()})
        if self.hint and not self.is_feasible(self.hint):
            raise ValueError("the hint is not a feasible solution of the model")

    def is_feasible(self, chosen: tuple[int, ...]) -> bool:
        """Whether ``chosen`` (a column index per vehicle) satisfies every constraint."""
        if len(chosen) != len(self.vehicles):
            return False
        if any(self.columns[k].vehicle != v for k, v in zip(chosen, self.vehicles, strict=True)):
            return False
        counts: dict[RequestId, int] = {}
        for k in chosen:
            for r in self.columns[k].covers:
                counts[r] = counts.get(r, 0) + 1
        if not all(counts.get(r) == 1 for r in self.must):
            return False
        if not all(counts.get(r, 0) <= 1 for r in self.may):
            return False
        return sum(counts.get(r, 0) for r in self.may) >= self.min_may

    def may_counts(self) -> np.ndarray:
        """Per column, how many ``may`` requests it covers (the ``min_may`` row's weights)."""
        return np.array([len(c.covers & self.may) for c in self.columns], dtype=np.int64)

    def cost(self, chosen: tuple[int, ...]) -> int:
        return sum(self.columns[k].cost for k in chosen)


@dataclass(frozen=True)
class SolverOptions:
    time_limit: float = 10.0
    num_workers: int = 2


@dataclass(frozen=True)
class AssignmentSolution:
    """``chosen``: the column index per vehicle (``vehicles`` order)."""

    chosen: tuple[int, ...]
    objective: int
    optimal: bool
    status: str
    seconds: float = 0.0


class Backend(Protocol):
    """Solves a model; ``None`` if it found no solution within the limits."""

    def __call__(self, model: AssignmentModel, options: SolverOptions) -> AssignmentSolution | None: ...
