"""The config sections of the planners (``operator.alonso_mora``, ``operator.fbo``,
``operator.insertion``, ``operator.lns``, ``operator.forecast``), part of the schema of
:mod:`prebook_sumo.config.sections`."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Literal

from prebook_sumo.config.fields import DAY, _f, _range


@dataclass(frozen=True)
class AlonsoMoraConfig:
    max_grade: int = _f(8, "largest number of new/reassignable requests in one bundle", **_range(1, 64))
    max_bundles_per_vehicle: int = _f(
        100_000,
        "cap on bundles per vehicle (a cap below the true count can lose optimality)",
        **_range(1, 1e9),
    )
    candidate_vehicles: int = _f(
        0,
        "consider only this many nearest vehicles per request (0: all that can reach it)",
        **_range(0, 100_000),
    )
    solver: Literal["cpsat", "highs", "scip"] = _f(
        "highs", "solver of the assignment ILP (highs: fastest in benchmarks/bench_online.py)"
    )
    time_limit: float = _f(10.0, "solver time limit per batch [s]", **_range(0, DAY, lo_open=True))
    num_workers: int = _f(2, "solver threads", **_range(1, 64))
    kernel: Literal["compiled", "python"] = _f(
        "compiled",
        "stop-order search: compiled (numba, fast) or python (the reference); both decide identically",
    )


@dataclass(frozen=True)
class FboConfig:
    n_batch_c: int = _f(2, "N_batch^c: batches in a rolling window after the fixed one", **_range(0, 1000))
    n_batch_max_s: int = _f(20, "N_batch^max,s: requests per batch", **_range(1, 100_000))
    time_limit: float = _f(30.0, "solver time limit per window [s]", **_range(0, DAY, lo_open=True))
    num_workers: int = _f(2, "solver threads", **_range(1, 64))
    solver: Literal["cpsat", "highs"] = _f(
        "highs", "flow-ILP solver per window: HiGHS (6x less solver time on Manhattan) or CP-SAT"
    )
    latest_start: bool = _f(
        False, "a bundle may also start later than its first t_e (start copies every start_step s)"
    )
    start_step: float = _f(
        60.0, "spacing of a bundle's later start copies [s]", **_range(0, DAY, lo_open=True)
    )
    max_grade: int = _f(
        3, "largest request bundle (requests); larger can be better but slower", **_range(1, 64)
    )
    max_bundles: int = _f(5000, "cap on bundles per batch (a cap can lose optimality)", **_range(1, 1e9))
    max_in_edges: int = _f(
        25,
        "connection-graph edges kept into each bundle (cheapest; a cap can lose optimality)",
        **_range(1, 1e6),
    )


@dataclass(frozen=True)
class InsertionConfig:
    n_insert_max_v: int = _f(
        25, "N_insert^max,v: nearest vehicles tried per pre-booking", **_range(1, 100_000)
    )


@dataclass(frozen=True)
class LnsConfig:
    start: Literal["insertion", "fbo"] = _f(
        "insertion",
        "plan the large-neighbourhood search starts from: insertion (I, seconds on a Manhattan "
        "day) or fbo (its settings in operator.fbo)",
    )
    time_limit: float = _f(
        300.0,
        "wall-time budget of the search after the start plan [s]; runs are reproducible only "
        "when max_iterations binds first",
        **_range(0, DAY),
    )
    max_iterations: int = _f(
        1_000_000, "destroy-and-repair rounds at most (0: return the start plan)", **_range(0, 1e9)
    )
    max_stall: int = _f(
        1000,
        "stop after this many rounds without a new best plan (0: never; a small instance is "
        "then not searched for the whole time_limit)",
        **_range(0, 1e9),
    )
    seed: int = _f(0, "seed of the search's random choices", **_range(0, 2**31 - 1))
    initial_repair: bool = _f(
        False,
        "before the rounds, retry every rejected pre-booking once by regret insertion into the "
        "start plan (FBO's windows reject requests that its final plan can still take; the first "
        "rounds' retries find them too)",
    )
    min_remove: int = _f(2, "fewest accepted requests removed per round", **_range(1, 10_000))
    max_remove: int = _f(6, "most accepted requests removed per round (>= min_remove)", **_range(1, 10_000))
    retry_rejected: int = _f(
        30,
        "rejected pre-bookings (closest in time to the removed ones) retried in each round",
        **_range(0, 100_000),
    )
    regret_k: int = _f(
        2,
        "repair by regret-k insertion: the request whose best insertion beats its k-1 next "
        "vehicles' best by most goes first (1: cheapest first)",
        **_range(1, 100),
    )
    candidate_vehicles: int = _f(
        50, "nearest vehicles (by expected position) tried per request in a repair", **_range(1, 100_000)
    )
    acceptance: Literal["improve", "annealing"] = _f(
        "improve",
        "keep a round's plan only if it lowers the objective (improve), or also a worse one with "
        "probability exp(-increase / temperature) (annealing; the best plan is returned)",
    )
    focus: Literal["uniform", "rejected"] = _f(
        "uniform",
        "where the time, space and vehicle removals draw their seed request: any accepted one "
        "(uniform), or the accepted one nearest in time to a random rejected pre-booking (rejected: "
        "the rounds go to the hours where requests are still refused)",
    )
    operator_weights: Literal["uniform", "adaptive"] = _f(
        "uniform",
        "how a round draws its destroy operator: uniformly, or adaptive (ALNS: every "
        "weight_segment rounds each operator's weight moves towards its recent success per round, "
        "scored 3 for a new best plan and 1 for a kept round)",
    )
    weight_segment: int = _f(50, "operator_weights=adaptive: rounds between weight updates", **_range(1, 1e9))
    weight_reaction: float = _f(
        0.3,
        "operator_weights=adaptive: share of a weight replaced by the last segment's score per round",
        **_range(0, 1, lo_open=True),
    )
    temperature: float = _f(
        50.0, "acceptance=annealing: start temperature [€]", **_range(0, 1e9, lo_open=True)
    )
    cooling: float = _f(
        0.999, "acceptance=annealing: temperature factor per round", **_range(0, 1, lo_open=True)
    )
    kernel: Literal["compiled", "python"] = _f(
        "compiled",
        "local insertion check of the repair: compiled (numba; the check was half of a round's "
        "time on a Manhattan day) or python (the reference); both choose the same insertions bit "
        "for bit; compiled needs a SUMO net with a row store (or a small net), else python runs",
    )
    workers: int = _f(
        1,
        "processes searching at once: 1 = one search; w > 1 splits the fleet at random into w "
        "groups each epoch, searches each group (its vehicles, their requests, the rejected "
        "pre-bookings whose nearest vehicle is in it) in its own process and merges them (never "
        "worse than the epoch's start); time_limit is then spent on the epochs' critical path "
        "(the split and merge plus the slowest group), the wall time of w idle cores",
        **_range(1, 256),
    )
    epoch: float = _f(
        60.0,
        "workers > 1: budget-clock seconds of the groups' searches between two splits of the fleet",
        **_range(0, DAY, lo_open=True),
    )
    epoch_rounds: int = _f(
        100_000, "workers > 1: rounds of a group's search per epoch at most", **_range(1, 1e9)
    )


@dataclass(frozen=True)
class ForecastConfig:
    method: Literal["none", "ghosts"] = _f(
        "none",
        "on-demand forecast in offline planning: none, or ghosts (on-demand customers sampled from "
        "the forecast are planned with the pre-bookings, then removed; the real pre-bookings keep "
        "the shaped schedules, and every pre-booking the plain plan accepts stays accepted)",
    )
    file: Path | None = _f(
        None,
        "method=ghosts: request CSV the forecast is sampled from, another day than the simulated one "
        "(e.g. `prebook-sumo demand --empirical` with another --seed: the month's hour x zone OD "
        "distribution); none = the synthetic generator with forecast.seed (demand.source synthetic)",
    )
    ghost_share: float = _f(
        0.5,
        "method=ghosts: ghosts per on-demand customer the forecast expects in the simulated window "
        "(its trips x (1 - demand.prebooking_share) x demand.sample_share)",
        **_range(0, 10),
    )
    seed: int = _f(1, "method=ghosts: seed of the ghost sample", **_range(0, 2**31 - 1))
    require_plain_answers: bool = _f(
        True,
        "method=ghosts: use the shaped plan only if it accepts every pre-booking the plain plan "
        "accepts (false: if it accepts at least as many, with an offline objective no worse)",
    )
    shaping: Literal["joint", "plain"] = _f(
        "joint",
        "method=ghosts: joint (the ghosts planned with the pre-bookings by the planner, then what "
        "they displaced put back) or plain (the ghosts fitted around the plain plan by LNS rounds "
        "that never leave one of its pre-bookings out; for a fleet the pre-bookings saturate, "
        "where joint loses pre-bookings; the moves are operator.lns's)",
    )
    shape_rounds: int = _f(
        10_000,
        "method=ghosts, shaping=plain: rounds of the search that fits the ghosts (Manhattan day, "
        "200 vehicles, 50 % pre-booked: ~13,000 rounds in 600 s on a loaded 2-core machine)",
        **_range(0, 1e9),
    )
    shape_time_limit: float = _f(
        3600.0,
        "method=ghosts, shaping=plain: wall-time budget of that search [s], a safety: the run is "
        "reproducible only when shape_rounds binds first",
        **_range(0, DAY),
    )
    reinsert_vehicles: int = _f(
        50,
        "method=ghosts: nearest vehicles (by expected position) tried when a pre-booking the ghosts "
        "displaced is inserted back",
        **_range(1, 100_000),
    )
    repair_rounds: int = _f(
        0,
        "method=ghosts: rounds at most of the repair that makes room for pre-bookings the plain plan "
        "accepts and the shaped one lost (each: free the requests nearest to one of them, reinsert "
        "all by regret insertion, keep if more of them are served; 0: no repair)",
        **_range(0, 10_000_000),
    )
