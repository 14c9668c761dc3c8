"""Immediate insertion, the online baseline operators are compared against.

Each new request, in order of request time, goes into the feasible position of
whichever vehicle raises the objective least; already accepted requests stay where they
are. No feasible insertion → rejected (binding).
"""

from __future__ import annotations

import time

from prebook_sumo.model import ServiceParams
from prebook_sumo.network.oracle import NetworkOracle
from prebook_sumo.planning.interfaces import BatchStats, OnlineDecision, OnlineProblem
from prebook_sumo.planning.schedule import Insertion, best_insertion, evaluate


class InsertionAssigner:
    """Greedy cheapest insertion (no reassignment)."""

    def __call__(
        self, problem: OnlineProblem, oracle: NetworkOracle, params: ServiceParams
    ) -> OnlineDecision:
        t0 = time.perf_counter()
        plans = dict(problem.plans)
        base = {
            v.id: evaluate(v, plans[v.id], problem.trips, oracle, params).objective for v in problem.vehicles
        }
        accepted, rejected = set(), set()
        new = sorted(problem.new, key=lambda r: (problem.trips[r].request.request_time, r))
        for rid in new:
            trip = problem.trips[rid]
            best: tuple[Insertion, str] | None = None
            for v in problem.vehicles:
                if base[v.id] == float("inf"):
                    continue
                if v.time + oracle.travel_time(v.position, trip.request.origin, v.time) > trip.latest_pickup:
                    continue  # cannot reach the pick-up in time whatever the order
                ins = best_insertion(
                    v, plans[v.id], trip, problem.trips, oracle, params, base_objective=base[v.id]
                )
                if ins is not None and (best is None or ins.delta < best[0].delta):
                    best = (ins, v.id)
            if best is None:
                rejected.add(rid)
                continue
            ins, vid = best
            plans[vid] = ins.schedule
            base[vid] = ins.evaluation.objective
            accepted.add(rid)
        return OnlineDecision(
            plans,
            frozenset(accepted),
            frozenset(rejected),
            BatchStats(build_seconds=time.perf_counter() - t0),
        )
