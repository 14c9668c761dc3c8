"""Forward Batch Optimization (FBO): the seed study's offline pre-booking planner.

1. **Batches.** Requests sorted by earliest pick-up ``t_e`` are cut into consecutive
   batches of at most ``N_batch^max,s`` requests.
2. **Bundles** per batch (:func:`batch_bundles`, built on
   :func:`prebook_sumo.planning.bundles.grow_bundles` with ``vehicle=None``): every feasible set of
   the batch's requests with its best *vehicle-independent* schedule, i.e. the schedule a
   vehicle standing at its first stop (a pick-up) at that request's ``t_e`` performs best.
   Bundle objective ``φ`` = that schedule's :func:`~prebook_sumo.planning.schedule.evaluate`
   objective; planned start ``t^start`` = the first request's ``t_e``; planned end
   ``t^end`` = the schedule's end (after the last alighting).
3. **Connection graph** (:func:`connection_edges`). Nodes: one per bundle ``(φ, o, d,
   t^start, t^end)``, one per vehicle ``(0, p, p, t, t)`` at its current end state, and the
   sink/source ``ν``. Edge ``m → n`` if a vehicle that has finished ``m`` reaches ``o_n``
   in time for ``n``'s planned start::

       t_m^end + tt(d_m, o_n, t_m^end) <= t_n^start

   (the seed prints the inequality the other way round; this form is the one that keeps
   ``n``'s planned times). Cost ``c_dis · dist(d_m, o_n) + φ_n``. A vehicle arriving early
   waits at the first pick-up until its ``t_e`` - exactly what ``evaluate`` does - so the
   bundle then runs with *the same timings* as on its own: a chained schedule is feasible
   and its objective is the sum of the edge costs (the audit re-checks both).
4. **ILP** (:func:`solve_window`, HiGHS or CP-SAT, ``solver``): a binary ``z`` per edge, minimise ``Σ c z``.
   The edges into and out of ``ν`` cost 0, so they are left implicit: a vehicle starts at
   most one path (``Σ_out z <= 1`` = the flow ``ν → vehicle``), a bundle is used iff one
   edge enters it (``u_n = Σ_in z <= 1``), at most ``u_n`` edges leave it (the rest of
   its flow goes to ``ν``), and each request lies in at most one used bundle. Flow
   conservation holds by construction and at most ``|V|`` paths exist because each starts
   at a distinct vehicle. Times strictly increase along edges, so there are no cycles.
5. **Rolling horizon.** Window ``j`` holds batches ``L[j..j+N_batch^c]``; after solving it
   the bundles of batch ``L[j]`` on each vehicle's path are fixed, the vehicle's end state
   becomes the last fixed bundle's (``d``, ``t^end``), and the requests of ``L[j]`` in no
   fixed bundle are rejected. The previous window's choice is the hint of the next.

Integer costs: :data:`COST_SCALE` units per euro (1 unit = 0.1 ct).

**Latest start** (``latest_start``, on by default). Without it a bundle must start
*exactly* at its first ``t_e`` (the vehicle has to be there by then), while Insertion may
use the whole waiting window ``[t_e, t_e + max_wait]``; on small, busy instances this cost
FBO served requests against Insertion even with every window solved to optimality. With
it each bundle also has start copies every ``start_step`` seconds up to its first
pick-up's latest time (:mod:`~prebook_sumo.planning.offline.fbo_graph`): a vehicle that
arrives late still serves it, at the copy's (later) times and cost. A fixed bundle's
true end (re-evaluated from the vehicle's state; never later than planned) becomes the
vehicle's next end state. A vehicle's next bundle still starts only after its previous
one ended. Windows of thousands of bundles may not be solved to optimality within the
time limit; then the best solution found (at worst :func:`greedy_chains`) is used.
"""

from __future__ import annotations

import itertools
import logging
import math
import time
from collections.abc import Sequence
from dataclasses import dataclass, replace

from prebook_sumo.config import FboConfig
from prebook_sumo.model import RequestId, ServiceParams, TripSpec, VehicleState
from prebook_sumo.network.oracle import NetworkOracle
from prebook_sumo.planning.interfaces import OfflineResult
from prebook_sumo.planning.offline.common import audit, check_inputs
from prebook_sumo.planning.offline.fbo_flow import (
    BACKENDS,
    COST_SCALE,
    TUNED_SUBSOLVERS,
    WindowSolution,
    greedy_chains,
    is_solution,
    paths_of,
    solve_window,
)
from prebook_sumo.planning.offline.fbo_graph import (
    Bundle,
    Edge,
    EdgeMemo,
    EndState,
    batch_bundles,
    connection_edges,
    make_batches,
)
from prebook_sumo.planning.schedule import Schedule, evaluate

__all__ = [
    "BACKENDS",
    "COST_SCALE",
    "TUNED_SUBSOLVERS",
    "Bundle",
    "Edge",
    "EndState",
    "FboPlanner",
    "WindowSolution",
    "WindowStats",
    "batch_bundles",
    "connection_edges",
    "greedy_chains",
    "is_solution",
    "make_batches",
    "paths_of",
    "solve_window",
]

_is_solution = is_solution  # the name the first tests used
_paths = paths_of


log = logging.getLogger(__name__)


@dataclass(frozen=True, slots=True)
class WindowStats:
    """What a rolling-horizon window cost, for benchmarks."""

    first_batch: int
    n_bundles: int
    n_edges: int
    status: str
    solve_seconds: float
    objective: float
    graph_seconds: float = 0.0  # building the connection graph [s]
    dropped: int = 0  # fixed bundles dropped because their true timing was infeasible


class FboPlanner:
    """FBO behind the :class:`~prebook_sumo.planning.interfaces.PrebookingPlanner` interface.

    From :class:`~prebook_sumo.config.FboConfig`: ``n_batch_c``, ``n_batch_max_s``,
    ``time_limit`` per window, ``solver`` (``highs`` or ``cpsat``), ``latest_start`` and
    ``start_step``; plus (the operator passes the config's values):

    * ``num_workers``: solver threads (CP-SAT: 2 uses subsolvers :data:`TUNED_SUBSOLVERS`,
      1 uses ``linearization_level=2``);
    * ``max_grade``: largest bundle in requests (3: on the demo net a batch of 20 has
      ~850 bundles at grade 3 and ~1,400 at grade 4, which takes 6x longer to enumerate
      and gives windows the solver does not close);
    * ``max_bundles``: cap on bundles per batch (passed to ``grow_bundles``);
    * ``max_in_edges``: cheapest edges kept into each bundle node (``None`` = all).

    The last three can lose optimality; with ``None``/large values and one window the
    result is the ILP optimum (tested against enumeration). After a call,
    ``last_stats`` lists one :class:`WindowStats` per window.
    """

    def __init__(
        self,
        config: FboConfig | None = None,
        *,
        num_workers: int = 2,
        max_grade: int = 3,
        max_bundles: int | None = 5000,
        max_in_edges: int | None = 25,
    ) -> None:
        self.config = config or FboConfig()
        if max_grade < 1:
            raise ValueError(f"max_grade must be >= 1, got {max_grade}")
        if self.config.solver not in BACKENDS:
            raise ValueError(f"solver must be one of {sorted(BACKENDS)}, got {self.config.solver!r}")
        self.num_workers = num_workers
        self.max_grade = max_grade
        self.max_bundles = max_bundles
        self.max_in_edges = max_in_edges
        self.start_step = self.config.start_step if self.config.latest_start else None
        self.last_stats: list[WindowStats] = []

    def __repr__(self) -> str:
        c = self.config
        late = f"{c.start_step:g} s" if c.latest_start else "off"
        return (
            f"FboPlanner(n_batch_max_s={c.n_batch_max_s}, n_batch_c={c.n_batch_c}, solver={c.solver}, "
            f"latest_start={late})"
        )

    def __call__(
        self,
        trips: Sequence[TripSpec],
        vehicles: Sequence[VehicleState],
        oracle: NetworkOracle,
        params: ServiceParams,
    ) -> OfflineResult:
        start = time.perf_counter()
        by_id = check_inputs(trips, vehicles)
        for v in vehicles:
            if v.onboard or v.end_constraint is not None:
                raise ValueError(
                    f"FBO plans the day from empty vehicles; vehicle {v.id} has passengers on board "
                    "or an end constraint"
                )
        batches = make_batches(trips, self.config.n_batch_max_s)
        cache: dict[int, list[Bundle]] = {}

        def bundles_of(j: int) -> list[Bundle]:
            if j not in cache:
                cache[j] = batch_bundles(
                    batches[j],
                    j,
                    by_id,
                    oracle,
                    params,
                    max_grade=self.max_grade,
                    max_bundles=self.max_bundles,
                    start_step=self.start_step,
                )
            return cache[j]

        states = [EndState(v.id, v.position, v.time) for v in vehicles]
        schedules: dict[str, Schedule] = {v.id: () for v in vehicles}
        Key = tuple[frozenset[RequestId], float]
        hint: set[tuple[Key, Key | int]] = set()
        memo = EdgeMemo()
        self.last_stats = []
        for j in range(len(batches)):
            cache.pop(j - 1, None)  # no later window uses batch j - 1
            last = min(j + self.config.n_batch_c, len(batches) - 1)
            window = [b for k in range(j, last + 1) for b in bundles_of(k)]
            t0 = time.perf_counter()
            edges = connection_edges(
                states,
                window,
                oracle,
                params,
                max_in_edges=self.max_in_edges,
                memo=memo,
                prune=self.start_step is not None,
            )
            t1 = time.perf_counter()

            def key(n: int, window: list[Bundle] = window) -> Key:
                return window[n].requests, window[n].start

            hint_idx = frozenset(
                i
                for i, e in enumerate(edges)
                if (key(e.head), e.tail if e.from_vehicle else key(e.tail)) in hint
            )
            sol = solve_window(
                states,
                window,
                edges,
                time_limit=self.config.time_limit,
                num_workers=self.num_workers,
                hint=hint_idx,
                solver=self.config.solver,
            )
            t2 = time.perf_counter()
            hint = set()
            new_states = list(states)
            dropped = 0
            for k, path in sol.paths.items():
                fixed = 0
                while fixed < len(path) and window[path[fixed]].batch == j:
                    b = window[path[fixed]]
                    end = self._true_end(new_states[k], b, by_id, oracle, params)
                    if end is None:
                        dropped += len(path) - fixed
                        path = path[:fixed]
                        break
                    schedules[states[k].vehicle] += b.stops
                    new_states[k] = end
                    fixed += 1
                # the rest of the path hints the next window (its vehicle node is k again
                # if nothing was fixed, otherwise the first unfixed bundle starts the path)
                rest = path[fixed:]
                if rest:
                    hint.add((key(rest[0]), k))
                    for prev, succ in itertools.pairwise(rest):
                        hint.add((key(succ), key(prev)))
            self.last_stats.append(
                WindowStats(j, len(window), len(edges), sol.status, t2 - t1, sol.objective, t1 - t0, dropped)
            )
            states = new_states
        result = audit(schedules, by_id, vehicles, oracle, params, time.perf_counter() - start)
        if not math.isfinite(result.objective):
            raise AssertionError("FBO produced a non-finite objective")
        # A window cut by the wall-clock limit keeps its best plan so far, which depends on
        # how much of the machine the process got (the demo at 25 % pre-booked: its first
        # window needs minutes of CPU to prove its optimum, and on a loaded machine 900 s of
        # wall time gave it ~150 s); say so, and count it for kpis.json
        cut = [s for s in self.last_stats if s.status != "OPTIMAL"]
        for s in cut:
            log.warning(
                "FBO: the window from batch %d (%d bundles) stopped at its %.0f s time limit (%s); "
                "the plan depends on the machine's speed",
                s.first_batch,
                s.n_bundles,
                self.config.time_limit,
                s.status,
            )
        return replace(result, windows_at_limit=len(cut)) if cut else result

    def _true_end(
        self,
        state: EndState,
        bundle: Bundle,
        trips: dict[RequestId, TripSpec],
        oracle: NetworkOracle,
        params: ServiceParams,
    ) -> EndState | None:
        """The vehicle's end state after ``bundle``: as planned without start copies (the
        vehicle waits for ``t_e``, so the bundle runs as planned); with them, evaluated
        from the vehicle's true state (``None`` if that is infeasible)."""
        if self.start_step is None:
            return EndState(state.vehicle, bundle.destination, bundle.end)
        ev = evaluate(
            VehicleState(state.vehicle, state.position, state.time), bundle.stops, trips, oracle, params
        )
        if not ev.feasible:
            return None
        return EndState(state.vehicle, bundle.destination, ev.end_time)
