"""Recorded online batches: real problems with their travel times, for replay tests.

A run's batches are the strongest test of the compiled search: real vehicle states,
pre-bookings, end constraints and widened limits, which random instances seldom meet.
:class:`BatchRecorder` (an ``Operator.record`` hook, used by ``benchmarks/bench_day.py
--record``) keeps a few vehicles of each batch (those with the most stops), their plans
and the new requests, and the leg matrices between all their positions, so a test can
replay the batch without the road network (:class:`MatrixOracle` answers exactly as the
network did). :func:`load_batches` reads the file back.

The file is a compressed ``.npz``: ``meta`` (JSON: parameters, factors, batches) and per
batch ``free_<k>`` / ``dist_<k>`` (float64 matrices, rows: from).
"""

from __future__ import annotations

import json
from collections.abc import Mapping, Sequence
from dataclasses import asdict, dataclass, fields
from pathlib import Path
from typing import Any

import numpy as np

from prebook_sumo.model import (
    EndConstraint,
    Onboard,
    Position,
    Request,
    RequestKind,
    ServiceParams,
    Stop,
    StopKind,
    TripSpec,
    VehicleState,
)
from prebook_sumo.network.factors import TravelTimeFactors
from prebook_sumo.planning.interfaces import OnlineProblem

MAX_NEW = 4
"""New requests kept per recorded batch (the earliest), to keep the fixture small."""


class MatrixOracle:
    """Answers travel times and distances from recorded leg matrices the way
    :class:`~prebook_sumo.network.oracle.SumoNetwork` did (0 between equal positions,
    else free-flow time times the hour's factor plus the leg overhead)."""

    def __init__(
        self,
        positions: Sequence[Position],
        free: np.ndarray,
        dist: np.ndarray,
        factors: TravelTimeFactors,
        leg_overhead: float,
    ) -> None:
        self.index = {p: k for k, p in enumerate(positions)}
        self.free, self.dist = free, dist
        self.factors = factors
        self.leg_overhead = leg_overhead

    def free_flow_time(self, a: Position, b: Position) -> float:
        return self.free[self.index[a], self.index[b]]

    def travel_time(self, a: Position, b: Position, t: float = 0.0) -> float:
        if a == b:
            return 0.0
        return self.free_flow_time(a, b) * self.factors.at(t) + self.leg_overhead

    def distance(self, a: Position, b: Position) -> float:
        return self.dist[self.index[a], self.index[b]]

    def leg_matrices(self, positions: Sequence[Position]) -> tuple[np.ndarray, np.ndarray]:
        k = np.array([self.index[p] for p in positions], dtype=np.int64)
        return self.free[np.ix_(k, k)], self.dist[np.ix_(k, k)]


@dataclass(frozen=True)
class RecordedBatch:
    problem: OnlineProblem
    oracle: MatrixOracle


class BatchRecorder:
    """Collects reduced copies of a run's batches (see the module docstring)."""

    def __init__(
        self,
        network: Any,
        params: ServiceParams,
        n_vehicles: int,
        max_batches: int = 60,
        max_positions: int = 40,
        max_new: int = MAX_NEW,
    ) -> None:
        self.network = network
        self.max_new = max_new
        self.params = params
        self.n_vehicles = n_vehicles
        self.max_batches = max_batches
        self.max_positions = max_positions
        self.batches: list[tuple[dict[str, Any], np.ndarray, np.ndarray]] = []

    def __call__(self, problem: OnlineProblem) -> None:
        if len(self.batches) >= self.max_batches:
            return
        sub = reduce_problem(problem, self.n_vehicles, self.max_new)
        if not sub.new and not any(sub.plans.values()):
            return  # nothing to decide: not worth a fixture slot
        positions = _positions(sub)
        if len(positions) > self.max_positions:
            return  # keeps the fixture small (the matrices grow with its square)
        free, dist = self.network.leg_matrices(positions)
        self.batches.append((_encode_problem(sub, positions), free, dist))

    def save(self, path: Path) -> None:
        meta = {
            "params": asdict(self.params),
            "factors": list(self.network.factors.hourly),
            "leg_overhead": float(self.network.leg_overhead),
            "batches": [b[0] for b in self.batches],
        }
        arrays: dict[str, Any] = {"meta": np.frombuffer(json.dumps(meta).encode(), dtype=np.uint8)}
        for k, (_, free, dist) in enumerate(self.batches):
            arrays[f"free_{k}"], arrays[f"dist_{k}"] = free, dist
        np.savez_compressed(path, **arrays)


def reduce_problem(problem: OnlineProblem, n_vehicles: int, max_new: int = MAX_NEW) -> OnlineProblem:
    """The batch restricted to its ``n_vehicles`` busiest vehicles (most planned stops and
    passengers, then id) and its first ``max_new`` new requests: still a valid
    problem (every accepted request of a kept vehicle stays; the others leave with theirs)."""
    busy = sorted(problem.vehicles, key=lambda v: (-len(problem.plans.get(v.id, ())) - len(v.onboard), v.id))
    keep = sorted(busy[:n_vehicles], key=lambda v: v.id)
    ids = {v.id for v in keep}
    plans = {v: p for v, p in problem.plans.items() if v in ids}
    pinned = {v: p for v, p in problem.pinned.items() if v in ids}
    new = tuple(sorted(problem.new, key=lambda r: (problem.trips[r].earliest_pickup, r))[:max_new])
    named = set(new) | {s.request_id for p in plans.values() for s in p}
    named |= {ob.request_id for v in keep for ob in v.onboard}
    for reqs in pinned.values():
        named |= reqs
    trips = {r: problem.trips[r] for r in sorted(named)}
    return OnlineProblem(problem.time, tuple(keep), plans, new, trips, pinned)


def load_batches(path: Path) -> tuple[ServiceParams, list[RecordedBatch]]:
    with np.load(path) as data:
        meta = json.loads(bytes(data["meta"]).decode())
        factors = TravelTimeFactors(tuple(meta["factors"]))
        params = ServiceParams(**meta["params"])
        out = []
        for k, b in enumerate(meta["batches"]):
            problem, positions = _decode_problem(b)
            free, dist = data[f"free_{k}"], data[f"dist_{k}"]
            oracle = MatrixOracle(positions, free, dist, factors, meta["leg_overhead"])
            out.append(RecordedBatch(problem, oracle))
    return params, out


# -- codec ------------------------------------------------------------------------------


def _positions(problem: OnlineProblem) -> list[Position]:
    out: dict[Position, None] = {}
    for v in problem.vehicles:
        out[v.position] = None
        if v.end_constraint is not None:
            out[v.end_constraint.position] = None
    for t in problem.trips.values():
        out[t.request.origin] = None
        out[t.request.destination] = None
    for plan in problem.plans.values():
        for s in plan:
            out[s.position] = None
    return list(out)


def _encode_problem(p: OnlineProblem, positions: list[Position]) -> dict[str, Any]:
    index = {q: k for k, q in enumerate(positions)}

    def stop(s: Stop) -> list[Any]:
        return [s.kind.value, s.request_id, index[s.position]]

    def trip(t: TripSpec) -> dict[str, Any]:
        r = t.request
        d = {f.name: getattr(t, f.name) for f in fields(t) if f.name != "request"}
        d["request"] = [r.id, r.kind.value, r.request_time, r.earliest_pickup]
        d["request"] += [index[r.origin], index[r.destination]]
        return d

    def vehicle(v: VehicleState) -> dict[str, Any]:
        end = v.end_constraint
        return {
            "id": v.id,
            "position": index[v.position],
            "time": v.time,
            "onboard": [[ob.request_id, ob.pickup_time] for ob in v.onboard],
            "end": None if end is None else [index[end.position], end.latest_arrival],
        }

    return {
        "time": p.time,
        "positions": [[q.edge, q.offset] for q in positions],
        "vehicles": [vehicle(v) for v in p.vehicles],
        "plans": {v: [stop(s) for s in plan] for v, plan in p.plans.items()},
        "new": list(p.new),
        "trips": [trip(t) for t in p.trips.values()],
        "pinned": {v: sorted(r) for v, r in p.pinned.items()},
    }


def _decode_problem(d: Mapping[str, Any]) -> tuple[OnlineProblem, list[Position]]:
    positions = [Position(e, float(x)) for e, x in d["positions"]]
    trips = {}
    for t in d["trips"]:
        rid, kind, t_i, t_e, o, dst = t["request"]
        req = Request(rid, RequestKind(kind), t_i, t_e, positions[o], positions[dst])
        limits = (t["direct_time"], t["direct_distance"], t["latest_pickup"], t["max_ride_time"])
        trips[rid] = TripSpec(req, *limits)
    vehicles = tuple(
        VehicleState(
            v["id"],
            positions[v["position"]],
            v["time"],
            tuple(Onboard(r, pt) for r, pt in v["onboard"]),
            None if v["end"] is None else EndConstraint(positions[v["end"][0]], v["end"][1]),
        )
        for v in d["vehicles"]
    )
    plans = {
        v: tuple(Stop(StopKind(k), r, positions[q]) for k, r, q in plan) for v, plan in d["plans"].items()
    }
    pinned = {v: frozenset(r) for v, r in d["pinned"].items()}
    return OnlineProblem(d["time"], vehicles, plans, tuple(d["new"]), trips, pinned), positions
