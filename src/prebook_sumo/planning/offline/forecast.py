"""Forecast-aware offline planning: ghost requests shape the pre-booking plan.

:class:`ForecastPlanner` wraps any :class:`~prebook_sumo.planning.interfaces.PrebookingPlanner`
(insertion, FBO, LNS). Ghosts — on-demand customers sampled from a forecast (see
:mod:`prebook_sumo.data.forecast`) — are planned *together with* the pre-bookings, so the
real pre-bookings are assigned and ordered as if the fleet also had to serve the demand
expected around them; then the ghosts are removed and the real schedules kept.

Why ghosts rather than reserved capacity per zone and hour: a reservation can only refuse
pre-bookings (the binding answers would get worse) and needs a capacity model per zone;
ghosts change only *how* the accepted pre-bookings are served, any planner can take them
unchanged, and removing them cannot make the planner's own answers worse (see below).

Why the real pre-bookings keep priority although every planner pays one reward ``P`` per
served request (the planners' objective has no per-request reward, and the FBO bundles' cost
is shared with the online step): the wrapper enforces it instead of the objective.

1. The plain plan (the wrapped planner on the pre-bookings alone) is the reference.
2. The joint plan (pre-bookings + ghosts) is stripped of its ghosts and of the pre-bookings
   the plain plan refuses (they are tried again last). Removing stops can, in
   rare cases, make a schedule infeasible (a passenger picked up earlier may then wait
   longer on board at a later pick-up); such a vehicle is rebuilt by insertion of its own
   pre-bookings, in order of earliest pick-up.
3. Every pre-booking not in the stripped plan (rejected for a ghost, or left out by the
   rebuild) is inserted back at its cheapest feasible place, the plain plan's accepted ones
   first.
4. If some pre-booking the plain plan accepts is still out, a repair makes room for it
   (``repair_rounds``): a round takes one such pre-booking, removes the accepted requests
   nearest to it in space and time and reinserts them with it by regret insertion (the
   LNS's own moves, :mod:`~prebook_sumo.planning.offline.lns_ops`); the round is kept
   only if the plan then serves more of the plain plan's pre-bookings (or as many, and
   more in all), so the ghosts' shaping survives everywhere the repair does not touch.
5. The shaped plan is used only if it accepts every pre-booking the plain plan accepts;
   otherwise the plain plan is returned (``require_plain_answers=False``: if it accepts at
   least as many, with an offline objective no worse). Either way the result passes the offline audit
   (:func:`~prebook_sumo.planning.offline.common.audit`): never an infeasible plan, never a
   pre-booking refused that the plain planner accepts.

With ``search`` set (``operator.forecast.shaping: plain``) step 2 is different: the ghosts
are not planned with the pre-bookings but fitted around the plain plan by a search that
never leaves one of its pre-bookings out (:mod:`~prebook_sumo.planning.offline.ghost_search`),
and then stripped; steps 3-5 are the same (step 3 only for what a stripped, rebuilt schedule
left out). That is the shaping for a fleet the pre-bookings alone saturate.
"""

from __future__ import annotations

import functools
import heapq
import logging
import random
import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import asdict, dataclass
from typing import Any

from prebook_sumo.config import Config, ForecastConfig
from prebook_sumo.data.forecast import ghost_requests, is_ghost
from prebook_sumo.model import Request, RequestId, ServiceParams, StopKind, TripSpec, VehicleState
from prebook_sumo.network.oracle import NetworkOracle
from prebook_sumo.planning.interfaces import OfflineResult, PrebookingPlanner
from prebook_sumo.planning.offline.common import audit, check_inputs, sort_key
from prebook_sumo.planning.offline.ghost_search import SearchSettings, SearchStats, fit_ghosts
from prebook_sumo.planning.offline.insertion import VehiclePlan
from prebook_sumo.planning.offline.lns_ops import Context, PlanState, nearest_in_space, regret_insert, remove
from prebook_sumo.planning.offline.local_insert import exact_best_insertion
from prebook_sumo.planning.schedule import Insertion, Schedule, evaluate, make_trip

log = logging.getLogger(__name__)

GhostSource = Callable[[NetworkOracle], Sequence[Request]]
"""Gives the ghosts for a planning call (from the oracle's network, e.g. its edges)."""


@dataclass(frozen=True)
class ForecastStats:
    """What the last call did, for logs, tests and the measurement."""

    ghosts: int = 0
    ghosts_planned: int = 0  # ghosts the joint plan served
    plain_accepted: int = 0
    joint_accepted: int = 0  # real pre-bookings the joint plan served
    rebuilt_vehicles: int = 0  # stripped schedules that were infeasible and rebuilt
    reinserted: int = 0  # pre-bookings inserted back after the ghosts were removed
    repair_rounds: int = 0  # repair rounds run (step 4)
    repaired: int = 0  # pre-bookings of the plain plan the repair brought back
    shaped_accepted: int = 0
    plain_refused: int = 0  # pre-bookings the plain plan accepts that the shaped one refuses
    used: str = "plain"  # "shaped" or "plain"
    plain_objective: float = 0.0
    shaped_objective: float = 0.0


def forecast_section(planner: ForecastPlanner) -> dict[str, Any]:
    """``kpis.json``'s ``forecast``: the last call's :class:`ForecastStats` (which plan was
    used and what each accepted) and, with ``shaping: plain``, its search's
    :class:`~prebook_sumo.planning.offline.ghost_search.SearchStats` under ``search``."""
    out: dict[str, Any] = {
        k: (float(v) if isinstance(v, float) else v) for k, v in asdict(planner.last_stats).items()
    }
    if planner.last_search != SearchStats():
        out["search"] = asdict(planner.last_search)
    return out


class ForecastPlanner:
    """A pre-booking planner that shapes ``base``'s plan with ghosts (module docstring).

    ``ghosts`` gives the ghost requests (ids must not clash with the pre-bookings');
    ``reinsert_vehicles`` nearest vehicles by expected position are tried per pre-booking
    inserted back. ``require_plain_answers=False`` uses the shaped plan also when it refuses
    some pre-bookings the plain plan accepts, if it accepts at least as many and its offline
    objective is no worse. ``repair_rounds`` bounds the repair of step 4 (0: none); each round
    removes ``repair_remove`` requests at most (at least 2), drawn by a RNG seeded with
    ``repair_seed``. ``search`` fits the ghosts around the plain plan instead of planning them
    with the pre-bookings (module docstring; its stats in ``last_search``). Deterministic when
    ``base`` and ``ghosts`` are (the repair counts rounds, not seconds; the search when its
    rounds end before its time limit).
    """

    def __init__(
        self,
        base: PrebookingPlanner,
        ghosts: GhostSource,
        *,
        reinsert_vehicles: int = 50,
        require_plain_answers: bool = True,
        repair_rounds: int = 0,
        repair_remove: int = 6,
        repair_seed: int = 0,
        search: SearchSettings | None = None,
    ) -> None:
        if repair_rounds < 0 or repair_remove < 2:
            raise ValueError(
                f"repair_rounds {repair_rounds} must be >= 0, repair_remove {repair_remove} >= 2"
            )
        self.base = base
        self.repair_rounds = repair_rounds
        self.repair_remove = repair_remove
        self.repair_seed = repair_seed
        self.require_plain_answers = require_plain_answers
        self.ghosts = ghosts
        self.reinsert_vehicles = reinsert_vehicles
        self.search = search
        self.last_stats = ForecastStats()
        self.last_search = SearchStats()

    def __repr__(self) -> str:
        return (
            f"ForecastPlanner({self.base!r}, reinsert_vehicles={self.reinsert_vehicles}, "
            f"repair_rounds={self.repair_rounds}, search={self.search!r})"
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
        plain = self.base(trips, vehicles, oracle, params)
        ghosts = [make_trip(r, oracle, params) for r in self.ghosts(oracle)]
        clash = sorted(g.id for g in ghosts if g.id in by_id or not is_ghost(g.id))
        if clash:
            raise ValueError(f"ghost id(s) {clash[:3]} clash with pre-bookings or lack the ghost prefix")
        if not ghosts or not trips:
            self.last_stats = ForecastStats(
                plain_accepted=len(plain.accepted), plain_objective=plain.objective
            )
            return _with_runtime(plain, time.perf_counter() - start)
        if self.search is not None:  # shaping "plain": the ghosts fitted around the plain plan
            fitted, found = fit_ghosts(
                plain.schedules, by_id, {g.id: g for g in ghosts}, vehicles, oracle, params, self.search
            )
            self.last_search = found
            in_fit = {s.request_id for stops in fitted.values() for s in stops if s.kind is StopKind.PICKUP}
            joint_real, ghosts_planned = sum(r in by_id for r in in_fit), found.ghosts_served
            plans, rebuilt, left_out = _strip(fitted, vehicles, by_id, oracle, params)
            pool = (set(by_id) - in_fit) | left_out
        else:
            joint = self.base([*trips, *ghosts], vehicles, oracle, params)
            joint_real = sum(r in by_id for r in joint.accepted)
            ghosts_planned = sum(is_ghost(r) for r in joint.accepted)
            # pre-bookings the plain plan refuses leave with the ghosts: they go back in only
            # after every pre-booking the plain plan accepts has its place again
            extra = {r for r in joint.accepted if r in by_id and r not in plain.accepted}
            plans, rebuilt, left_out = _strip(joint.schedules, vehicles, by_id, oracle, params, extra)
            pool = (set(by_id) - {r for r in joint.accepted if r in by_id}) | left_out | extra
        order = sorted(pool, key=lambda r: (r not in plain.accepted, sort_key(by_id[r])))
        reinserted = 0
        for rid in order:
            reinserted += self._insert(plans, by_id[rid], by_id, oracle, params)
        missing = set(plain.accepted) - {
            s.request_id for p in plans for s in p.stops if s.kind is StopKind.PICKUP
        }
        rounds = repaired = 0
        if missing and self.repair_rounds:
            plans, rounds, repaired = _repair(
                plans,
                missing,
                plain.accepted,
                by_id,
                oracle,
                params,
                rounds=self.repair_rounds,
                max_remove=self.repair_remove,
                n_vehicles=self.reinsert_vehicles,
                rng=random.Random(self.repair_seed),
            )
        shaped = audit({p.vehicle.id: p.stops for p in plans}, by_id, vehicles, oracle, params, 0.0)
        refused = len(plain.accepted - shaped.accepted)
        if self.require_plain_answers:
            use_shaped = refused == 0
        else:
            use_shaped = len(shaped.accepted) >= len(plain.accepted) and shaped.objective <= plain.objective
        self.last_stats = ForecastStats(
            ghosts=len(ghosts),
            ghosts_planned=ghosts_planned,
            plain_accepted=len(plain.accepted),
            joint_accepted=joint_real,
            rebuilt_vehicles=rebuilt,
            reinserted=reinserted,
            repair_rounds=rounds,
            repaired=repaired,
            shaped_accepted=len(shaped.accepted),
            plain_refused=refused,
            used="shaped" if use_shaped else "plain",
            plain_objective=plain.objective,
            shaped_objective=shaped.objective,
        )
        log.info("forecast ghosts: %s", self.last_stats)
        return _with_runtime(shaped if use_shaped else plain, time.perf_counter() - start)

    def _insert(
        self,
        plans: list[VehiclePlan],
        trip: TripSpec,
        trips: Mapping[RequestId, TripSpec],
        oracle: NetworkOracle,
        params: ServiceParams,
    ) -> bool:
        """Insert ``trip`` at its cheapest feasible place in the nearest vehicles' plans."""
        origin, t_e = trip.request.origin, trip.earliest_pickup
        near = heapq.nsmallest(
            min(self.reinsert_vehicles, len(plans)),
            range(len(plans)),
            key=lambda i: (oracle.travel_time(plans[i].expected_position(t_e), origin, t_e), i),
        )
        best: tuple[float, int, Insertion] | None = None
        for i in near:
            ins = exact_best_insertion(plans[i], trip, trips, oracle, params)
            if ins is not None and (best is None or (ins.delta, i) < best[:2]):
                best = (ins.delta, i, ins)
        if best is None:
            return False
        _, i, ins = best
        plans[i] = plans[i].inserted(ins, trips, oracle, params)
        return True


def _strip(
    schedules: Mapping[str, Schedule],
    vehicles: Sequence[VehicleState],
    trips: Mapping[RequestId, TripSpec],
    oracle: NetworkOracle,
    params: ServiceParams,
    drop: frozenset[RequestId] | set[RequestId] = frozenset(),
) -> tuple[list[VehiclePlan], int, set[RequestId]]:
    """Each vehicle's joint schedule without its ghosts (and the requests in ``drop``); an
    infeasible one is rebuilt by insertion of its pre-bookings (in order of earliest
    pick-up). Returns the plans, how many were rebuilt, and the pre-bookings a rebuild
    could not place."""
    plans: list[VehiclePlan] = []
    rebuilt = 0
    left_out: set[RequestId] = set()
    for v in vehicles:
        stops = tuple(
            s for s in schedules.get(v.id, ()) if not is_ghost(s.request_id) and s.request_id not in drop
        )
        if evaluate(v, stops, trips, oracle, params).feasible:
            plans.append(VehiclePlan.build(v, stops, trips, oracle, params))
            continue
        rebuilt += 1
        plan = VehiclePlan.build(v, (), trips, oracle, params)
        own = sorted((trips[s.request_id] for s in stops if s.kind is StopKind.PICKUP), key=sort_key)
        for trip in own:
            ins = exact_best_insertion(plan, trip, trips, oracle, params)
            if ins is None:
                left_out.add(trip.id)
            else:
                plan = plan.inserted(ins, trips, oracle, params)
        plans.append(plan)
    return plans, rebuilt, left_out


def _repair(
    plans: list[VehiclePlan],
    missing: set[RequestId],
    keep: frozenset[RequestId] | set[RequestId],
    trips: Mapping[RequestId, TripSpec],
    oracle: NetworkOracle,
    params: ServiceParams,
    *,
    rounds: int,
    max_remove: int,
    n_vehicles: int,
    rng: random.Random,
) -> tuple[list[VehiclePlan], int, int]:
    """Step 4 of the module docstring: make room for the pre-bookings in ``missing`` (the
    plain plan's, set ``keep``, that the shaped plan lost). Returns the plans, the rounds run
    and how many of ``missing`` are back. A round's score is (pre-bookings of ``keep``
    served, pre-bookings served); it is kept only if the score rises."""
    state = PlanState.build(list(plans))
    ctx = Context.build(trips, oracle, params)

    def score() -> tuple[int, int]:
        return sum(r in state.where for r in keep), len(state.where)

    done = 0
    while done < rounds:
        todo = sorted((r for r in missing if r not in state.where), key=ctx.rank.__getitem__)
        if not todo:
            break
        done += 1
        target = rng.choice(todo)
        before = score()
        state.begin()
        removed = remove(state, ctx, nearest_in_space(state, ctx, target, rng.randint(2, max_remove)))
        regret_insert(state, ctx, [target, *removed], 2, n_vehicles)
        if score() <= before:
            state.rollback()
    back = sum(r in state.where for r in missing)
    return state.plans, done, back


def _with_runtime(result: OfflineResult, runtime: float) -> OfflineResult:
    return OfflineResult(result.schedules, result.accepted, result.rejected, result.objective, runtime)


def with_forecast(
    factory: Callable[[Config], PrebookingPlanner],
) -> Callable[[Config], PrebookingPlanner]:
    """The operator's factory hook: ``factory``'s planner, wrapped in a
    :class:`ForecastPlanner` when ``operator.forecast.method`` is ``ghosts``."""
    return ForecastFactory(factory)


@dataclass(frozen=True)
class ForecastFactory:
    """:func:`with_forecast`'s factory: an object, not a closure, because the operator that
    holds it is pickled into a run's checkpoints."""

    factory: Callable[[Config], PrebookingPlanner]

    def __call__(self, cfg: Config) -> PrebookingPlanner:
        base = self.factory(cfg)
        fc: ForecastConfig = cfg.operator.forecast
        if fc.method == "none":
            return base
        lns = cfg.operator.lns
        search = SearchSettings(
            rounds=fc.shape_rounds,
            time_limit=fc.shape_time_limit,
            seed=fc.seed,
            min_remove=lns.min_remove,
            max_remove=lns.max_remove,
            retry_rejected=lns.retry_rejected,
            regret_k=lns.regret_k,
            candidate_vehicles=lns.candidate_vehicles,
            kernel=lns.kernel,
        )
        return ForecastPlanner(
            base,
            functools.partial(ghost_requests, cfg),
            reinsert_vehicles=fc.reinsert_vehicles,
            require_plain_answers=fc.require_plain_answers,
            repair_rounds=fc.repair_rounds,
            search=search if fc.shaping == "plain" else None,
        )
