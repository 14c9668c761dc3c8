"""The seed study's offline comparison: FBO over (N_batch^max,s × N_batch^c) and Insertion
over N_insert^max,v on the same pre-booked request sets.

Output table ``offline_study.csv`` (one row per seed and planner):

====================  =================================================================
column                meaning
====================  =================================================================
seed                  seed of the request set and the initial vehicle positions
planner               ``FBO(s,c)`` (s = N_batch^max,s, c = N_batch^c) or ``I(v)``
                      (v = N_insert^max,v)
n_batch_max_s, ...    the planner's parameters (empty where they do not apply)
n_requests            pre-bookings in the set; ``n_vehicles`` fleet size
served                accepted requests; ``served_share`` = served / n_requests
objective             sum of the schedule objectives [€] (lower is better)
relative_objective    objective / objective of the reference planner (the first FBO
                      variant, FBO(10,1) by default) on the same seed; objectives are
                      negative (reward per served request), so > 1 is *better* than it
runtime_s             planner wall time [s]; ``relative_runtime`` = / reference's
windows               FBO: rolling-horizon windows; ``optimal_windows`` of them solved
                      to proven optimality; ``solver_s`` CP-SAT time (empty for I)
====================  =================================================================

``offline_study_summary.csv`` holds the mean per planner; ``offline_study.png`` plots mean
computation time against mean relative objective.

Two sources of request sets: synthetic pre-bookings on any net (:func:`synthetic_instances`,
cheap, for tests and small nets), or a scenario config (:func:`scenario_instances`: the
pre-booked customers of a run, e.g. the seed's Manhattan day, its 10 % request set chosen by
the seed, its fleet's start positions and its oracle with the config's travel-time factors).
Whole-day instances take hours per seed, so the table is rewritten after every planner and
a study started again skips the (seed, planner) rows its table already holds.
"""

from __future__ import annotations

import random
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

import pandas as pd
from matplotlib.figure import Figure

from prebook_sumo.config import FboConfig, InsertionConfig, load_config
from prebook_sumo.data.demand import split_prebooked, synthetic_requests
from prebook_sumo.model import Position, RequestKind, ServiceParams, TripSpec, VehicleState
from prebook_sumo.network.oracle import SumoNetwork
from prebook_sumo.planning.interfaces import PrebookingPlanner
from prebook_sumo.planning.offline.fbo import FboPlanner
from prebook_sumo.planning.offline.insertion import InsertionPlanner
from prebook_sumo.planning.schedule import make_trip
from prebook_sumo.scenario import Scenario

SEED_FBO_GRID = tuple((s, c) for s in (10, 20, 30) for c in (1, 2, 3))
SEED_INSERTION_GRID = (5, 10, 25, 50)

Instance = tuple[list[TripSpec], list[VehicleState], SumoNetwork, ServiceParams]
"""One request set: the pre-bookings, the fleet at the start, the oracle, the promises."""


def make_instance(
    net: SumoNetwork,
    seed: int,
    *,
    n_requests: int,
    n_vehicles: int,
    horizon: float,
    params: ServiceParams,
    min_direct_distance: float = 400.0,
) -> tuple[list[TripSpec], list[VehicleState]]:
    """A seeded pre-booked request set (Poisson over ``[0, horizon)`` at a rate giving
    ``n_requests`` on average, all pre-booked) and a fleet at random edge midpoints."""
    rng = random.Random(seed)
    requests = synthetic_requests(
        net.edge_ids,
        net.length.tolist(),
        net.distance,
        start=0.0,
        end=horizon,
        rate_per_hour=n_requests / horizon * 3600.0,
        min_direct_distance=min_direct_distance,
        rng=rng,
    )
    requests = split_prebooked(requests, 1.0, rng)
    trips = [make_trip(r, net, params) for r in requests]
    vehicles = []
    for k in range(n_vehicles):
        i = rng.randrange(len(net.edge_ids))
        vehicles.append(VehicleState(f"v{k:03d}", Position(net.edge_ids[i], float(net.length[i]) / 2), 0.0))
    return trips, vehicles


def synthetic_instances(
    net: SumoNetwork, *, n_requests: int, n_vehicles: int, horizon: float, params: ServiceParams
) -> Callable[[int], Instance]:
    """Request sets of :func:`make_instance` by seed."""

    def at(seed: int) -> Instance:
        trips, vehicles = make_instance(
            net, seed, n_requests=n_requests, n_vehicles=n_vehicles, horizon=horizon, params=params
        )
        return trips, vehicles, net, params

    return at


def scenario_instances(config: Path, overrides: Sequence[str] = ()) -> Callable[[int], Instance]:
    """Request sets of a scenario config by seed: the seed goes to ``simulation.seed`` (start
    positions) and ``demand.seed`` (which requests, who pre-books), as in the seed grid's
    ``seed_keys``; the instance is the run's pre-booked customers and its fleet at the start."""
    network: SumoNetwork | None = None

    def at(seed: int) -> Instance:
        nonlocal network
        cfg = load_config(config, [*overrides, f"simulation.seed={seed}", f"demand.seed={seed}"])
        sc = Scenario.from_config(cfg)
        network = sc.network if network is None else network  # the net is the same for every seed
        pre = [t for t in sc.trips.values() if t.request.kind is RequestKind.PREBOOKED]
        t0 = cfg.simulation.start
        vehicles = [VehicleState(v, p, t0) for v, p in zip(sc.fleet_ids, sc.start_positions, strict=True)]
        return pre, vehicles, network, cfg.service_params

    return at


def planner_variants(
    fbo_grid: Sequence[tuple[int, int]],
    insertion_grid: Sequence[int],
    time_limit: float,
    num_workers: int = 2,
) -> list[tuple[str, dict[str, int], PrebookingPlanner]]:
    out: list[tuple[str, dict[str, int], PrebookingPlanner]] = []
    for s, c in fbo_grid:
        cfg = FboConfig(n_batch_c=c, n_batch_max_s=s, time_limit=time_limit)
        out.append(
            (f"FBO({s},{c})", {"n_batch_max_s": s, "n_batch_c": c}, FboPlanner(cfg, num_workers=num_workers))
        )
    for v in insertion_grid:
        out.append((f"I({v})", {"n_insert_max_v": v}, InsertionPlanner(InsertionConfig(n_insert_max_v=v))))
    return out


def run_study(
    net: SumoNetwork | None = None,
    *,
    out_dir: Path,
    seeds: Sequence[int] = (0, 1, 2),
    n_requests: int = 500,
    n_vehicles: int = 20,
    horizon: float = 3 * 3600.0,
    fbo_grid: Sequence[tuple[int, int]] = SEED_FBO_GRID,
    insertion_grid: Sequence[int] = SEED_INSERTION_GRID,
    time_limit: float = 30.0,
    params: ServiceParams | None = None,
    instances: Callable[[int], Instance] | None = None,
    progress: bool = False,
) -> pd.DataFrame:
    """Run every planner variant on every seed's request set; write the table and plot
    (see the module docstring) into ``out_dir`` and return the table.

    The request sets come from ``instances`` (e.g. :func:`scenario_instances`), else are
    synthetic on ``net``. Rows already in ``out_dir/offline_study.csv`` are kept, not rerun."""
    if not fbo_grid:
        raise ValueError("the study needs at least one FBO variant: the first is the reference")
    if instances is None:
        if net is None:
            raise ValueError("run_study needs a net or an instance source")
        instances = synthetic_instances(
            net,
            n_requests=n_requests,
            n_vehicles=n_vehicles,
            horizon=horizon,
            params=params or ServiceParams(),
        )
    out_dir.mkdir(parents=True, exist_ok=True)
    table_path = out_dir / "offline_study.csv"
    previous = pd.read_csv(table_path) if table_path.is_file() else pd.DataFrame(columns=["seed", "planner"])
    rows: list[dict[str, Any]] = [{str(k): v for k, v in r.items()} for r in previous.to_dict("records")]
    done = set(zip(previous["seed"].astype(int), previous["planner"].astype(str), strict=True))
    for seed in seeds:
        variants = planner_variants(fbo_grid, insertion_grid, time_limit)
        if all((seed, name) in done for name, _, _ in variants):
            continue
        trips, vehicles, oracle, service = instances(seed)
        for name, knobs, planner in variants:
            if (seed, name) in done:
                continue
            result = planner(trips, vehicles, oracle, service)
            rows.append(
                {
                    "seed": seed,
                    "planner": name,
                    **knobs,
                    "n_requests": len(trips),
                    "n_vehicles": len(vehicles),
                    "served": len(result.accepted),
                    "served_share": len(result.accepted) / max(1, len(trips)),
                    "objective": result.objective,
                    "runtime_s": result.runtime,
                    **_solver_columns(planner),
                }
            )
            pd.DataFrame(rows).to_csv(table_path, index=False)  # a stopped study keeps its rows
            if progress:
                r = rows[-1]
                print(
                    f"seed {seed} {name}: served {r['served']}/{r['n_requests']}, "
                    f"objective {r['objective']:.1f}, {r['runtime_s']:.2f} s",
                    flush=True,
                )
    table = pd.DataFrame(rows)
    table = table[table["seed"].isin(seeds)].reset_index(drop=True)
    reference = f"FBO({fbo_grid[0][0]},{fbo_grid[0][1]})"
    ref = table[table["planner"] == reference].set_index("seed")
    table["relative_objective"] = table["objective"] / table["seed"].map(ref["objective"])
    table["relative_runtime"] = table["runtime_s"] / table["seed"].map(ref["runtime_s"])
    table.to_csv(table_path, index=False)
    summary = summarize(table)
    summary.to_csv(out_dir / "offline_study_summary.csv", index=False)
    plot(summary, out_dir / "offline_study.png", reference)
    return table


def _solver_columns(planner: PrebookingPlanner) -> dict[str, float]:
    """FBO only: windows solved, how many to proved optimality, total solver time."""
    if not isinstance(planner, FboPlanner):
        return {}
    stats = planner.last_stats
    return {
        "windows": len(stats),
        "optimal_windows": sum(s.status == "OPTIMAL" for s in stats),
        "solver_s": sum(s.solve_seconds for s in stats),
    }


def summarize(table: pd.DataFrame) -> pd.DataFrame:
    """Mean over seeds per planner, in the order the planners first appear."""
    cols = ["served_share", "objective", "relative_objective", "runtime_s", "relative_runtime"]
    cols += [c for c in ("windows", "optimal_windows", "solver_s") if c in table]
    summary = table.groupby("planner", sort=False)[cols].mean().reset_index()
    return summary


def plot(summary: pd.DataFrame, path: Path, reference: str) -> None:
    """Fig. off_sol: objective relative to ``reference`` against computation time, all
    planners (left) and, right, the planners within 0.5 % of the best, with the relative
    objective in per mille: at Manhattan scale the FBO variants differ by less than the
    width of a dot on the left panel."""
    fig = Figure(figsize=(11.0, 4.4))
    full, zoom = fig.subplots(1, 2)
    best = float(summary["relative_objective"].max())
    close = summary[summary["relative_objective"] >= best - 0.005]
    for ax, rows, scale in ((full, summary, 1.0), (zoom, close, 1000.0)):
        for k, (_, row) in enumerate(rows.iterrows()):
            is_fbo = str(row["planner"]).startswith("FBO")
            y = (row["relative_objective"] - (1.0 if scale != 1.0 else 0.0)) * scale
            ax.scatter(
                row["runtime_s"],
                y,
                marker="o" if is_fbo else "s",
                color="tab:blue" if is_fbo else "tab:orange",
            )
            ax.annotate(
                row["planner"],
                (row["runtime_s"], y),
                fontsize=7,
                xytext=(3, 3 if k % 2 == 0 else -9),  # alternate sides: neighbours overlap less
                textcoords="offset points",
            )
        ax.set_xscale("log")
        ax.set_xlabel("computation time [s] (mean over seeds)")
        ax.grid(True, alpha=0.3)
    full.set_ylabel(f"objective relative to {reference} (> 1: better)")
    zoom.set_ylabel(f"(objective / {reference} − 1) × 1000 (> 0: better)")
    zoom.set_title("within 0.5 % of the best", fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
