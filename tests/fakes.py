"""A small fake network oracle for planner unit tests (no SUMO net needed).

Edges are named points ``"x,y"`` on a plane (coordinates in metres); the offset of a
position is ignored. Travel time is the Manhattan distance at a constant speed, so
hand-computed expectations stay simple, and the triangle inequality holds.
"""

from __future__ import annotations

import random

import numpy as np

from prebook_sumo.model import Position, Request, RequestKind, ServiceParams, VehicleState
from prebook_sumo.network.oracle import TravelTimeFactors


def pos(x: float, y: float) -> Position:
    return Position(f"{x:g},{y:g}", 0.0)


def _xy(p: Position) -> tuple[float, float]:
    x, y = p.edge.split(",")
    return float(x), float(y)


class PlaneOracle:
    def __init__(self, speed: float = 10.0, factor: float = 1.0) -> None:
        self.speed = speed
        self.factor = factor

    def distance(self, a: Position, b: Position) -> float:
        (ax, ay), (bx, by) = _xy(a), _xy(b)
        return abs(ax - bx) + abs(ay - by)

    def travel_time(self, a: Position, b: Position, t: float = 0.0) -> float:
        return self.distance(a, b) / self.speed * self.factor

    # what the compiled search needs (see prebook_sumo.planning.kernel): times do not
    # depend on the hour, so the "free-flow" matrix holds the times themselves
    factors = TravelTimeFactors.constant(1.0)
    leg_overhead = 0.0

    def leg_matrices(self, positions: list[Position]) -> tuple[np.ndarray, np.ndarray]:
        time = np.array([[self.travel_time(a, b) for b in positions] for a in positions], dtype=np.float64)
        dist = np.array([[self.distance(a, b) for b in positions] for a in positions], dtype=np.float64)
        return time.reshape(len(positions), len(positions)), dist.reshape(len(positions), len(positions))

    def route(self, a: Position, b: Position) -> list[str]:
        return [a.edge] if a.edge == b.edge else [a.edge, b.edge]


def random_request(
    rng: random.Random,
    rid: str,
    t: float,
    *,
    extent: float = 3000.0,
    kind: RequestKind = RequestKind.ON_DEMAND,
    grid: float = 100.0,
) -> Request:
    def rp() -> Position:
        return pos(round(rng.uniform(0, extent) / grid) * grid, round(rng.uniform(0, extent) / grid) * grid)

    o = rp()
    d = rp()
    while d == o:
        d = rp()
    return Request(rid, kind, 0.0 if kind is RequestKind.PREBOOKED else t, t, o, d)


def random_vehicle(
    rng: random.Random, vid: str, t: float, extent: float = 3000.0, grid: float = 100.0
) -> VehicleState:
    return VehicleState(
        vid, pos(round(rng.uniform(0, extent) / grid) * grid, round(rng.uniform(0, extent) / grid) * grid), t
    )


PARAMS = ServiceParams()
