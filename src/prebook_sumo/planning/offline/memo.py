"""A per-call memo of a road network's leg times and distances for the offline search.

The large-neighbourhood search re-checks the same few thousand legs millions of times;
on the Manhattan net each :meth:`~prebook_sumo.network.oracle.SumoNetwork.travel_time`
costs a shortest-path row lookup and arithmetic on edge offsets, ~80 % of the search's
time. :class:`MemoOracle` keeps each pair's free-flow time and distance and applies the
hour's factor and the leg overhead with the same floating-point operations as
``SumoNetwork.travel_time``, so its answers are bit-identical (tested); the plan's final
audit still runs on the network itself. Any other oracle (e.g. the plane of the tests,
whose times need not have that form) is memoised for distances only.

It lives for one planner call: the planner creates it, so no state outlives a plan.
"""

from __future__ import annotations

from prebook_sumo.model import Position
from prebook_sumo.network.oracle import NetworkOracle, SumoNetwork


class MemoOracle:
    """Memoised ``travel_time`` / ``distance`` of ``oracle`` (see the module docstring)."""

    def __init__(self, oracle: NetworkOracle) -> None:
        self.oracle = oracle
        self._net = oracle if isinstance(oracle, SumoNetwork) else None
        self._free: dict[tuple[Position, Position], float] = {}
        self._dist: dict[tuple[Position, Position], float] = {}

    def travel_time(self, a: Position, b: Position, t: float = 0.0) -> float:
        net = self._net
        if net is None:
            return self.oracle.travel_time(a, b, t)
        key = (a, b)
        free = self._free.get(key)
        if free is None:
            if a == b:  # not memoised: compared only on a miss (a dataclass ``==`` is slow)
                return 0.0
            free = self._free[key] = net.free_flow_time(a, b)
        return free * net.factors.at(t) + net.leg_overhead

    def distance(self, a: Position, b: Position) -> float:
        key = (a, b)
        d = self._dist.get(key)
        if d is None:
            d = self._dist[key] = self.oracle.distance(a, b)
        return d
