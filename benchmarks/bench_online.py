"""Benchmark of the online Alonso-Mora assignment on the demo network.

A rolling sequence of batches (every ``--delta-t`` s) with a fleet of ``--vehicles`` and
Poisson on-demand requests (``--rate`` per minute) on the real demo net oracle. Between
batches a minimal fleet model executes the chosen plans (stops whose service starts before
the next batch are done: pick-ups board, drop-offs alight). A vehicle's next state is its
last executed stop (at that stop's departure time); a vehicle still driving to its next
stop keeps its previous state, so its plan's timing is unchanged. This is cruder than the
SUMO coupling but keeps every accepted plan feasible and the number of open requests
realistic.

After ``--warmup`` batches, each measured batch's ILP is solved by every solver variant
``--repeats`` times on the same model (median wall time reported), and the objectives are
compared. The fleet follows the decisions of ``--driver`` (HiGHS by default, so the
trajectory does not depend on another solver's time-outs). Run::

    python benchmarks/bench_online.py                 # 200 vehicles, 20 requests/min
    python benchmarks/bench_online.py --candidate-vehicles 20 --batches 5
"""

from __future__ import annotations

import argparse
import random
import statistics
from dataclasses import dataclass, replace
from pathlib import Path

from prebook_sumo.config import AlonsoMoraConfig
from prebook_sumo.data.demand import synthetic_requests
from prebook_sumo.model import Onboard, Position, RequestId, ServiceParams, StopKind, TripSpec, VehicleState
from prebook_sumo.network.oracle import SumoNetwork
from prebook_sumo.planning.interfaces import OnlineProblem
from prebook_sumo.planning.online.alonso_mora import AlonsoMoraAssigner
from prebook_sumo.planning.online.ilp import CpSatBackend, HighsBackend, ScipBackend, SolverOptions, solve
from prebook_sumo.planning.schedule import Schedule, evaluate, make_trip

ROOT = Path(__file__).resolve().parents[1]


@dataclass
class Fleet:
    vehicles: dict[str, VehicleState]
    plans: dict[str, Schedule]
    trips: dict[RequestId, TripSpec]


def advance(fleet: Fleet, until: float, oracle: SumoNetwork, params: ServiceParams) -> None:
    """Execute every planned stop whose service starts before ``until``."""
    for vid, v in list(fleet.vehicles.items()):
        plan = fleet.plans[vid]
        if not plan:
            fleet.vehicles[vid] = replace(v, time=max(v.time, until))
            continue
        ev = evaluate(v, plan, fleet.trips, oracle, params, with_timings=True)
        if not ev.feasible:
            raise RuntimeError(f"vehicle {vid}: plan became infeasible ({ev.reason})")
        onboard = {ob.request_id: ob for ob in v.onboard}
        done = 0
        for stop, timing in zip(plan, ev.timings, strict=True):
            if timing.service_start >= until:
                break
            if stop.kind is StopKind.PICKUP:
                onboard[stop.request_id] = Onboard(stop.request_id, timing.service_start)
            else:
                onboard.pop(stop.request_id)
            done += 1
        if done:
            last = ev.timings[done - 1]
            t = max(until, last.departure) if done == len(plan) else last.departure
            fleet.vehicles[vid] = VehicleState(vid, plan[done - 1].position, t, tuple(onboard.values()))
            fleet.plans[vid] = plan[done:]


def solver_variants(workers: int) -> dict[str, object]:
    return {
        "cpsat-tuned": (CpSatBackend(tuned=True), workers),
        "cpsat-tuned-1w": (CpSatBackend(tuned=True), 1),
        "cpsat-tuned+hint": (CpSatBackend(tuned=True, use_hint=True), workers),
        "cpsat-default": (CpSatBackend(tuned=False), workers),
        "highs": (HighsBackend(), workers),
        "scip": (ScipBackend(), 1),
    }


def pct(values: list[float], q: float) -> float:
    values = sorted(values)
    return values[min(len(values) - 1, round(q * (len(values) - 1)))]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--net", type=Path, default=ROOT / "sumo_net/demo/demo.net.xml")
    ap.add_argument("--vehicles", type=int, default=200)
    ap.add_argument("--rate", type=float, default=20.0, help="new requests per minute")
    ap.add_argument("--delta-t", type=float, default=60.0)
    ap.add_argument("--warmup", type=int, default=6)
    ap.add_argument("--batches", type=int, default=8)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--time-limit", type=float, default=10.0)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--max-grade", type=int, default=8)
    ap.add_argument("--max-bundles", type=int, default=100_000)
    ap.add_argument("--candidate-vehicles", type=int, default=0)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument(
        "--solvers", default="", help="comma-separated subset of the solver variants (default: all)"
    )
    ap.add_argument(
        "--driver",
        choices=("cpsat", "highs", "scip"),
        default="highs",
        help="solver whose decisions drive the fleet from batch to batch",
    )
    args = ap.parse_args()

    rng = random.Random(args.seed)
    params = ServiceParams()
    net = SumoNetwork(args.net)
    edges = list(net.edge_ids)
    lengths = [net.edge_length(e) for e in edges]
    horizon = (args.warmup + args.batches + 1) * args.delta_t
    requests = synthetic_requests(
        edges,
        lengths,
        net.distance,
        start=0.0,
        end=horizon,
        rate_per_hour=args.rate * 60,
        min_direct_distance=400.0,
        rng=rng,
    )
    fleet = Fleet({}, {}, {})
    for i in range(args.vehicles):
        e = rng.choice(edges)
        vid = f"veh{i:03d}"
        fleet.vehicles[vid] = VehicleState(vid, Position(e, round(net.edge_length(e) / 2, 2)), 0.0)
        fleet.plans[vid] = ()
    cfg = AlonsoMoraConfig(
        max_grade=args.max_grade,
        max_bundles_per_vehicle=args.max_bundles,
        candidate_vehicles=args.candidate_vehicles,
        solver=args.driver,
        time_limit=args.time_limit,
        num_workers=args.workers,
    )
    assigner = AlonsoMoraAssigner(cfg)
    variants = solver_variants(args.workers)
    if args.solvers:
        variants = {n: variants[n] for n in args.solvers.split(",")}
    rows = []
    served_total = rejected_total = 0
    for b in range(args.warmup + args.batches):
        now = (b + 1) * args.delta_t
        new = [r for r in requests if now - args.delta_t < r.request_time <= now]
        for r in new:
            fleet.trips[r.id] = make_trip(r, net, params)
        vehicles = tuple(
            replace(v, time=max(v.time, now)) if not fleet.plans[v.id] else v for v in fleet.vehicles.values()
        )
        fleet.vehicles = {v.id: v for v in vehicles}
        problem = OnlineProblem(now, vehicles, dict(fleet.plans), tuple(r.id for r in new), dict(fleet.trips))
        n_onboard = sum(v.occupancy for v in vehicles)
        n_waiting = sum(1 for p in fleet.plans.values() for s in p if s.kind is StopKind.PICKUP)
        decision = assigner(problem, net, params)
        served_total += len(decision.accepted)
        rejected_total += len(decision.rejected)
        row = {
            "batch": b,
            "new": len(new),
            "open": n_waiting + len(new),
            "onboard": n_onboard,
            "bundles": decision.stats.n_bundles,
            "build": decision.stats.build_seconds,
            "accepted": len(decision.accepted),
        }
        if b >= args.warmup:
            model = assigner.last_model
            for name, (backend, workers) in variants.items():
                times, objs, opt = [], set(), True
                for _ in range(args.repeats):
                    sol = solve(model, backend, SolverOptions(args.time_limit, workers))
                    times.append(sol.seconds)
                    objs.add(sol.objective)
                    opt &= sol.optimal
                row[name] = (statistics.median(times), min(objs), opt)
            rows.append(row)
        fleet.plans.update(decision.plans)
        for r in decision.rejected:
            fleet.trips.pop(r, None)
        advance(fleet, now + args.delta_t, net, params)
        print(
            f"batch {b:2d} t={now:5.0f}s new={len(new):2d} open={row['open']:3d} onboard={n_onboard:3d} "
            f"V2RB={row['bundles']:6d} build={row['build']:6.2f}s accepted={len(decision.accepted)}",
            flush=True,
        )

    print()
    print(
        f"net {args.net.name}: {len(edges)} edges; {args.vehicles} vehicles; {args.rate:g} requests/min; "
        f"max_grade={args.max_grade} candidate_vehicles={args.candidate_vehicles} workers={args.workers}; "
        f"{args.batches} measured batches, solve time = median of {args.repeats}"
    )
    head = f"{'batch':>5} {'new':>4} {'open':>5} {'onbrd':>5} {'V2RB':>7} {'build s':>8}"
    head += "".join(f" {n:>16}" for n in variants)
    print(head)
    for r in rows:
        line = f"{r['batch']:>5} {r['new']:>4} {r['open']:>5} {r['onboard']:>5} {r['bundles']:>7}"
        line += f" {r['build']:>8.2f}"
        best = min(r[n][1] for n in variants)
        for n in variants:
            t, obj, opt = r[n]
            flag = "" if opt else "*"
            flag += "" if obj == best else "!"
            line += f" {t:>15.3f}{flag or ' '}"
        print(line)
    print("-" * len(head))
    for label, q in (("median", 0.5), ("p95", 0.95)):
        line = f"{label:>5} {'':>4} {pct([r['open'] for r in rows], q):>5} {'':>5} "
        line += f"{pct([r['bundles'] for r in rows], q):>7} {pct([r['build'] for r in rows], q):>8.2f}"
        line += "".join(f" {pct([r[n][0] for r in rows], q):>15.3f} " for n in variants)
        print(line)
    print("solve seconds per solver; * = not proved optimal within the time limit; ! = worse objective")
    print(f"served/accepted {served_total}, rejected {rejected_total}")


if __name__ == "__main__":
    main()
