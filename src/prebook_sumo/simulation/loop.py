"""The co-simulation loop: SUMO state → operator → SUMO, with an event log.

SUMO moves the fleet; this module keeps the customers' side of the truth. A customer
boards or alights only when SUMO reports that the vehicle has reached the stop (all
times are SUMO's). Service then follows the schedule core's rules: a pick-up starts at
``max(arrival, t_e)``, each boarding or alighting takes ``boarding_time``, and only then
is the vehicle released (``resume``) towards its next stop. Consecutive stops at the
same position are served as one SUMO stop.

Every ``Δt`` the operator gets the new requests and each vehicle's *divertible state*:

* moving: the first point on its current edge it can still brake for (on a junction:
  the start of the edge it is heading into);
* at a stop: the stop, at the end of the service in progress (that service is locked).

Changed plans are pushed to SUMO as the route (the oracle's fastest edges) to the next stop plus that stop; a
vehicle busy at a stop gets its new plan when the service ends. If SUMO refuses a stop
(e.g. too close to brake), the vehicle is routed around the block instead; a customer is
never lost.
"""

from __future__ import annotations

import logging
import math
import random
import sys
import time
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from prebook_sumo.config import Config
from prebook_sumo.data.demand import read_requests, split_prebooked, synthetic_requests
from prebook_sumo.errors import DemandError, SimulationError
from prebook_sumo.model import (
    Onboard,
    Position,
    Request,
    RequestId,
    RequestKind,
    Stop,
    StopKind,
    TripSpec,
    VehicleId,
    VehicleState,
)
from prebook_sumo.network.calibration import calibrate
from prebook_sumo.network.live_times import EdgeTimeSmoother, EtaCorrector
from prebook_sumo.network.oracle import SumoNetwork, TravelTimeFactors, read_travel_time_factors
from prebook_sumo.planning.operator import Operator
from prebook_sumo.planning.schedule import Schedule, evaluate, make_trip
from prebook_sumo.results.emissions import emission_kpis
from prebook_sumo.results.writers import RequestRecord, RunOutputs, StopRecord
from prebook_sumo.sumo import StopPlacement, SumoSession
from prebook_sumo.sumo.background import BackgroundDemand, prepare_background
from prebook_sumo.sumo.session import EMISSIONS_ALL, EMISSIONS_FLEET

log = logging.getLogger(__name__)

BRAKE_MARGIN = 3.0  # m beyond the braking distance where a new stop may be placed
MAX_PUSH_RETRIES = 30


@dataclass
class _Vehicle:
    """Mutable bookkeeping of one fleet vehicle (private to the loop)."""

    id: VehicleId
    onboard: dict[RequestId, float] = field(default_factory=dict)
    queue: list[Stop] = field(default_factory=list)
    sumo_groups: list[list[Stop]] = field(default_factory=list)  # pushed, not yet reached
    sumo_group_pos: list[Position] = field(default_factory=list)
    at_stop: bool = True
    stop_pos: Position | None = None
    serving: list[Stop] = field(default_factory=list)
    service_end: float = 0.0
    service_logged: bool = True
    arrival: float = 0.0
    arrival_odometer: float = 0.0
    dirty: bool = False
    push_failures: int = 0
    released_odometer: float = -1.0
    holding: bool = False  # parked with no service (idle or repositioned): plans apply at once
    leave_by: float | None = None  # repositioned: latest departure for its next pre-booking
    early_arrival: tuple[float, float] | None = None  # (time, odometer) it reached a stop early
    planned_arrival: dict[tuple[RequestId, StopKind], tuple[float, float]] = field(default_factory=dict)
    boarded: list[RequestId] = field(default_factory=list)
    alighted: list[RequestId] = field(default_factory=list)
    # live ETA correction: the first plan of the drive to the next stop (key, time, arrival)
    leg_plan: tuple[tuple[RequestId, StopKind], float, float] | None = None


def _groups(stops: Sequence[Stop]) -> list[list[Stop]]:
    out: list[list[Stop]] = []
    for s in stops:
        if out and out[-1][0].position == s.position:
            out[-1].append(s)
        else:
            out.append([s])
    return out


def load_requests(cfg: Config, network: SumoNetwork, rng: random.Random) -> list[Request]:
    sim, dem = cfg.simulation, cfg.demand
    if dem.source == "file":
        assert dem.file is not None  # checked by the config loader
        lengths = {e: float(network.length[i]) for i, e in enumerate(network.edge_ids)}
        requests = read_requests(dem.file, edge_lengths=lengths)
        inside = [r for r in requests if sim.start <= r.earliest_pickup < sim.end]
        if len(inside) < len(requests):
            log.warning(
                "%s: %d of %d requests have an earliest pick-up outside [%g, %g) and are not simulated",
                dem.file,
                len(requests) - len(inside),
                len(requests),
                sim.start,
                sim.end,
            )
        if dem.prebooking_share > 0:
            if any(r.kind is RequestKind.PREBOOKED for r in inside):
                raise DemandError(
                    f"{dem.file} already contains pre-booked requests, and demand.prebooking_share = "
                    f"{dem.prebooking_share} would split it again; set demand.prebooking_share: 0 to use "
                    "the file's kinds, or use an all on-demand file"
                )
            inside = split_prebooked(inside, dem.prebooking_share, rng)
        return inside
    requests = synthetic_requests(
        network.edge_ids,
        network.length.tolist(),
        network.distance,
        start=sim.start,
        end=sim.end,
        rate_per_hour=dem.synthetic.requests_per_hour,
        min_direct_distance=dem.synthetic.min_direct_distance,
        rng=rng,
    )
    return split_prebooked(requests, dem.prebooking_share, rng)


def build_network(cfg: Config) -> SumoNetwork:
    """The oracle of a scenario: its net, travel-time factors and calibration terms."""
    factors = (
        read_travel_time_factors(cfg.network.factors_file)
        if cfg.network.factors_file is not None
        else TravelTimeFactors.constant(cfg.network.travel_time_factor)
    )
    return SumoNetwork(
        cfg.network.net_file,
        factors,
        minor_link_penalty=cfg.network.minor_link_penalty,
        leg_overhead=cfg.network.leg_overhead,
    )


def initial_positions(network: SumoNetwork, n: int, rng: random.Random) -> list[Position]:
    out = []
    for _ in range(n):
        i = rng.randrange(len(network.edge_ids))
        length = float(network.length[i])
        if length < 20.0:
            i = int(network.length.argmax())
            length = float(network.length[i])
        out.append(Position(network.edge_ids[i], round(length * rng.uniform(0.3, 0.7), 2)))
    return out


@dataclass(frozen=True)
class RunResult:
    output_dir: Path
    kpis: dict[str, object]


class CoSimulation:
    """One run: builds everything from a config, then :meth:`run`."""

    def __init__(
        self, cfg: Config, output_dir: Path | None = None, *, progress: bool | None = None, gui: bool = False
    ) -> None:
        self.cfg = cfg
        self.output_dir = Path(output_dir or cfg.output.dir)
        self.progress = cfg.output.progress if progress is None else progress
        self.gui = gui
        self.params = cfg.service_params
        self.network = build_network(cfg)
        self.live = cfg.network.travel_times == "live"
        # live times come from SUMO itself: nothing to calibrate SUMO against
        self.calibration = calibrate(self.network) if cfg.network.calibrate_sumo and not self.live else None
        self.smoother = (
            EdgeTimeSmoother(self.network.free_time, cfg.network.live_smoothing) if self.live else None
        )
        self.eta_corrector = EtaCorrector() if self.live and cfg.network.live_correction else None
        self.live_updates = 0
        self.live_factor = 1.0
        self.rng = random.Random(cfg.simulation.seed)
        requests = load_requests(cfg, self.network, self.rng)
        self.trips: dict[RequestId, TripSpec] = {
            r.id: make_trip(r, self.network, self.params) for r in requests
        }
        self.records = {rid: RequestRecord.of(trip, self.params) for rid, trip in self.trips.items()}
        self.start_positions = initial_positions(self.network, cfg.fleet.size, self.rng)
        self.vehicles = {f"v{k:03d}": _Vehicle(f"v{k:03d}") for k in range(cfg.fleet.size)}
        self.fleet_ids = frozenset(self.vehicles)
        self.background: BackgroundDemand | None = None
        self.background_pending = 0
        self.stopped_at = math.nan
        self.operator = Operator(cfg, self.network, self.params)
        self.outputs = RunOutputs(self.output_dir, cfg, self.params)
        self.session: SumoSession | None = None
        self.operator_seconds = 0.0
        self.sumo_seconds = 0.0
        self.batches = 0
        self.push_errors = 0
        self.teleports = 0
        self.repositionings = 0
        self.suboptimal_batches = 0
        self._repositioned_for: set[RequestId] = set()

    # -- main loop -----------------------------------------------------------------------
    def run(self) -> RunResult:
        cfg = self.cfg
        sim = cfg.simulation
        wall0 = time.perf_counter()
        self.background = prepare_background(
            cfg,
            dict(zip(self.network.edge_ids, self.network.length.tolist(), strict=True)),
            self.output_dir,
            reserved_ids=self.fleet_ids,
        )
        self.session = SumoSession(
            cfg.network.net_file,
            self.output_dir,
            begin=sim.start,
            step_length=sim.step_length,
            seed=sim.seed,
            edgedata_period=cfg.output.edgedata_period,
            route_files=(self.background.route_file,) if self.background else (),
            scale=self.background.scale if self.background else 1.0,
            emission_class=cfg.emissions.fleet_class if cfg.emissions.enabled else None,
            gui=self.gui,
        )
        online = sorted(
            (t for t in self.trips.values() if t.request.kind is RequestKind.ON_DEMAND),
            key=lambda t: (t.request.request_time, t.id),
        )
        interrupted = False
        bar = None
        try:
            self.session.start()
            t = self._insert_fleet()
            self._prebook(t)
            if self.progress:
                from tqdm import tqdm

                bar = tqdm(total=sim.end + sim.drain - sim.start, unit="sim s", mininterval=1.0)
            next_batch = t
            next_live = t  # switch to live times at the first batch, after the pre-booking plan
            next_reposition = t + cfg.operator.repositioning_period
            cursor = 0
            last_factor_hour = -1
            horizon = sim.end + sim.drain
            while t < horizon:
                if t >= sim.end and not self._open_customers():
                    break
                hour = int(t // 3600)
                if hour != last_factor_hour:
                    self._calibrate_speed(t)
                    last_factor_hour = hour
                s0 = time.perf_counter()
                t = self.session.step()
                self.sumo_seconds += time.perf_counter() - s0
                self.teleports += self.session.teleports(self.fleet_ids)
                self._handle_arrivals(t)
                self._handle_service_ends(t)
                self._retry_pushes(t)
                if t >= next_batch:
                    if self.smoother is not None:
                        next_live = self._sample_live_times(t, next_live)
                    new = []
                    while cursor < len(online) and online[cursor].request.request_time <= t:
                        new.append(online[cursor].id)
                        cursor += 1
                    self._batch(t, new)
                    next_batch += cfg.operator.delta_t
                    if cfg.operator.repositioning and t >= next_reposition:
                        self._reposition(t)
                        next_reposition += cfg.operator.repositioning_period
                if bar is not None:
                    bar.n = min(t - sim.start, bar.total)
                    bar.set_postfix(self._counts(), refresh=False)
                    bar.update(0)
        except KeyboardInterrupt:
            interrupted = True
            log.warning(
                "interrupted at t=%s: writing partial outputs", self.session.time if self.session else "?"
            )
        except Exception:
            self.outputs.close()  # the error goes to the user; no half-written file stays open
            raise
        finally:
            if bar is not None:
                bar.close()
            for veh in self.vehicles.values():  # services still in progress at the end
                if veh.at_stop and not veh.service_logged:
                    self._log_stop(veh)
                    veh.service_logged = True
            end_odometers = self._final_odometers()
            if self.session is not None:
                if self.background is not None:
                    try:
                        self.background_pending = self.session.pending_vehicles()
                        self.stopped_at = self.session.time
                    except SimulationError:  # SUMO never started: keep its own error
                        pass
                self.session.close()
        wall = time.perf_counter() - wall0
        kpis = self.outputs.write(
            records=self.records,
            odometers=end_odometers,
            wall_seconds=wall,
            sumo_seconds=self.sumo_seconds,
            operator_seconds=self.operator_seconds,
            batches=self.batches,
            teleports=self.teleports,
            repositionings=self.repositionings,
            suboptimal_batches=self.suboptimal_batches,
            push_errors=self.push_errors,
            interrupted=interrupted,
            network=self.network,
            extra=self._extra_kpis(),
            fleet_ids=self.fleet_ids,
        )
        if interrupted:
            raise KeyboardInterrupt
        return RunResult(self.output_dir, kpis)

    # -- setup -------------------------------------------------------------------------
    def _insert_fleet(self) -> float:
        """Insert every vehicle parked at its seeded start position; step until all of them
        have really reached that parking stop in SUMO."""
        session = self._s()
        for (vid, veh), p in zip(self.vehicles.items(), self.start_positions, strict=True):
            session.add_parked_vehicle(vid, StopPlacement(p.edge, p.offset))
            veh.stop_pos = p
            veh.sumo_groups = [[]]
            veh.sumo_group_pos = [p]
            veh.at_stop = False
        t = session.time
        for _ in range(600):
            t = session.step()
            self._handle_arrivals(t)
            if all(v.at_stop for v in self.vehicles.values()):
                return t
        missing = sorted(vid for vid, v in self.vehicles.items() if not v.at_stop)
        raise SimulationError(
            f"SUMO could not insert and park fleet vehicles {missing[:5]} within 600 steps; "
            "check that their start edges are long enough and allow passenger cars"
        )

    def _prebook(self, t: float) -> None:
        pre = [tr for tr in self.trips.values() if tr.request.kind is RequestKind.PREBOOKED]
        if not pre:
            return
        states = [self._state(v, t) for v in self.vehicles.values()]
        if self.progress:  # this can take minutes on a big day: say what is going on
            print(
                f"pre-booking: planning {len(pre)} requests with {self.cfg.operator.prebooking} ...",
                file=sys.stderr,
                flush=True,
            )
        o0 = time.perf_counter()
        result = self.operator.prebook(pre, states)
        self.operator_seconds += time.perf_counter() - o0
        if self.progress:
            print(
                f"pre-booking: {len(result.accepted)} accepted, {len(result.rejected)} rejected "
                f"in {time.perf_counter() - o0:.1f} s",
                file=sys.stderr,
                flush=True,
            )
        for rid in result.accepted:
            self.records[rid].accept(t)
        for rid in result.rejected:
            self.records[rid].reject(t)
        plans = {v.id: tuple(self.vehicles[v.id].queue) for v in states}
        plans.update({vid: tuple(s) for vid, s in result.schedules.items()})
        self._apply(t, states, plans)

    # -- per step ----------------------------------------------------------------------
    def _handle_arrivals(self, t: float) -> None:
        session = self._s()
        for vid in session.stops_started():
            veh = self.vehicles.get(vid)
            if veh is None:
                continue
            if not veh.sumo_groups:
                log.error("vehicle %s reached a stop it was not given (t=%s)", vid, t)
                continue
            group = veh.sumo_groups.pop(0)
            pos = veh.sumo_group_pos.pop(0)
            self._begin_service(veh, group, pos, t, session.odometer(vid))

    def _begin_service(
        self, veh: _Vehicle, group: list[Stop], pos: Position, t: float, odometer: float
    ) -> None:
        veh.at_stop = True
        veh.stop_pos = pos
        veh.boarded, veh.alighted = [], []
        if (
            group
            and group[0].kind is StopKind.PICKUP
            and veh.queue[: len(group)] == group
            and self.trips[group[0].request_id].earliest_pickup - t > self.cfg.operator.delta_t
        ):
            # early for a (pre-booked) pick-up: wait parked at it, but stay available to
            # the operator (holding) until one batch interval before t_e
            veh.early_arrival = (t, odometer)
            veh.serving = []
            veh.holding = True
            veh.leave_by = None
            veh.service_end = self.trips[group[0].request_id].earliest_pickup - self.cfg.operator.delta_t
            veh.service_logged = True
            return
        if veh.early_arrival is not None:  # the wait is over: service of the stop it waited at
            t, odometer = veh.early_arrival
            veh.early_arrival = None
        veh.serving = group
        veh.arrival = t
        veh.arrival_odometer = odometer
        clock = t
        if veh.queue[: len(group)] != group:
            # a stale SUMO stop (the plan changed but could not be pushed yet): serve
            # nobody here, release the vehicle and push the current plan
            log.info("vehicle %s reached a stop that is no longer planned (t=%s)", veh.id, t)
            group = []
            veh.serving = []
            veh.dirty = True
        for stop in group:
            veh.queue.pop(0)
            rec = self.records[stop.request_id]
            if stop.kind is StopKind.PICKUP:
                start = max(clock, self.trips[stop.request_id].earliest_pickup)
                veh.onboard[stop.request_id] = start
                rec.pick_up(veh.id, arrival=t, pickup_time=start)
                veh.boarded.append(stop.request_id)
            else:
                start = clock
                veh.onboard.pop(stop.request_id)
                rec.drop_off(dropoff_time=start)
                veh.alighted.append(stop.request_id)
            clock = start + self.params.boarding_time
        veh.holding = not group
        if veh.holding and veh.leave_by is not None:
            clock = max(clock, veh.leave_by)
        veh.leave_by = None
        veh.service_end = clock
        veh.service_logged = not group

    def _handle_service_ends(self, t: float) -> None:
        for veh in self.vehicles.values():
            if veh.at_stop and veh.service_end <= t and (veh.queue or not veh.service_logged):
                self._end_service(veh, t)

    def _end_service(self, veh: _Vehicle, t: float) -> None:
        if not veh.service_logged:
            self._log_stop(veh)
            veh.service_logged = True
        if not veh.queue:
            return  # idle: stays parked at its stop
        assert veh.stop_pos is not None
        if veh.queue[0].position == veh.stop_pos:  # next stop right here: keep serving
            group = _groups(veh.queue)[0]
            self._begin_service(veh, group, veh.stop_pos, t, veh.arrival_odometer)
            return
        self._s().resume(veh.id)
        veh.released_odometer = self._s().odometer(veh.id)
        veh.at_stop = False
        veh.early_arrival = None
        self._push(veh, veh.stop_pos, t)

    def _log_stop(self, veh: _Vehicle) -> None:
        assert veh.stop_pos is not None
        kinds = {s.kind for s in veh.serving}
        kind = "+".join(k.value for k in (StopKind.PICKUP, StopKind.DROPOFF) if k in kinds)
        planned = [veh.planned_arrival.get((s.request_id, s.kind)) for s in veh.serving]
        plan = next((p for p in planned if p is not None), None)
        if self.eta_corrector is not None and veh.leg_plan is not None:
            key, plan_t, planned_t = veh.leg_plan
            if key in {(s.request_id, s.kind) for s in veh.serving}:
                self.eta_corrector.add(plan_t, planned_t, veh.arrival)
            veh.leg_plan = None
        self.outputs.add_stop(
            StopRecord(
                vehicle=veh.id,
                edge=veh.stop_pos.edge,
                offset=veh.stop_pos.offset,
                arrival=veh.arrival,
                departure=veh.service_end,
                kind=kind,
                boarded=tuple(veh.boarded),
                alighted=tuple(veh.alighted),
                occupancy_after=len(veh.onboard),
                odometer=veh.arrival_odometer,
                plan_time=plan[0] if plan else math.nan,
                planned_arrival=plan[1] if plan else math.nan,
            )
        )

    def _retry_pushes(self, t: float) -> None:
        for veh in self.vehicles.values():
            if veh.dirty and not veh.at_stop:
                self._push(veh, self._state(veh, t).position, t)

    # -- batches -----------------------------------------------------------------------
    def _batch(self, t: float, new: list[RequestId]) -> None:
        states = [self._state(v, t) for v in self.vehicles.values()]
        plans = {v.id: tuple(v.queue) for v in self.vehicles.values()}
        for rid in new:
            if self.live:
                # the detour promise is made now, on the times the operator plans with now
                # (not the factor-based estimate made when the demand was loaded)
                self.trips[rid] = make_trip(self.trips[rid].request, self.network, self.params)
                self.records[rid] = RequestRecord.of(self.trips[rid], self.params)
            self.operator.add_trips([self.trips[rid]])
        o0 = time.perf_counter()
        decision = self.operator.batch(t, states, plans, new)
        self.operator_seconds += time.perf_counter() - o0
        self.batches += 1
        if not decision.stats.optimal:  # time limit hit: results may depend on machine load
            self.suboptimal_batches += 1
        for rid in decision.accepted:
            self.records[rid].accept(t)
        for rid in decision.rejected:
            self.records[rid].reject(t)
        self._apply(t, states, decision.plans)

    def _reposition(self, t: float) -> None:
        """Send idle vehicles towards origins of on-demand requests rejected since the
        last round (see :mod:`prebook_sumo.planning.online.repositioning`)."""
        targets = [
            rec.trip.request.origin
            for rid, rec in self.records.items()
            if rec.status == "rejected"
            and rec.trip.request.kind is RequestKind.ON_DEMAND
            and rid not in self._repositioned_for
        ]
        self._repositioned_for.update(rid for rid, rec in self.records.items() if rec.status == "rejected")
        if not targets:
            return
        states = {v.id: self._state(v, t) for v in self.vehicles.values()}
        plans = {v.id: tuple(v.queue) for v in self.vehicles.values()}
        o0 = time.perf_counter()
        moves = self.operator.reposition(t, list(states.values()), plans, targets)
        self.operator_seconds += time.perf_counter() - o0
        for move in moves:
            veh = self.vehicles[move.vehicle]
            if veh.at_stop:
                if not veh.holding:
                    continue
                self._s().resume(veh.id)
                veh.released_odometer = self._s().odometer(veh.id)
                veh.at_stop = False
            start = states[veh.id].position
            try:
                self._s().apply_plan(
                    veh.id,
                    self.network.route(start, move.target),
                    [StopPlacement(move.target.edge, move.target.offset)],
                )
            except SimulationError as exc:
                log.info("vehicle %s: repositioning refused by SUMO (%s); plan re-pushed", veh.id, exc)
                veh.dirty = True
                continue
            veh.sumo_groups, veh.sumo_group_pos = [[]], [move.target]
            veh.leave_by = move.leave_by
            self.repositionings += 1

    def _apply(self, t: float, states: Sequence[VehicleState], plans: dict[VehicleId, Schedule]) -> None:
        by_id = {s.id: s for s in states}
        for vid, plan in plans.items():
            veh = self.vehicles[vid]
            for s in plan:
                if s.kind is StopKind.PICKUP:
                    self.records[s.request_id].vehicle = vid
            if list(plan) == veh.queue and not veh.dirty:
                continue
            veh.queue = list(plan)
            self._remember_eta(veh, by_id[vid], t)
            if veh.at_stop and veh.service_end > t and not veh.holding:
                veh.dirty = True  # applied when the service in progress ends
            elif veh.at_stop:
                self._end_service(veh, t)
            else:
                self._push(veh, by_id[vid].position, t)

    def _remember_eta(self, veh: _Vehicle, state: VehicleState, t: float) -> None:
        ev = evaluate(
            state, veh.queue, self.operator.trips, self.network, self.params, with_timings=True, relaxed=True
        )
        if ev.feasible:
            for s, timing in zip(veh.queue, ev.timings, strict=True):
                veh.planned_arrival[(s.request_id, s.kind)] = (t, timing.arrival)
            if self.eta_corrector is not None and veh.queue and not veh.at_stop and self.live_updates > 0:
                # a pure drive to the next stop, planned on live times: what the correction
                # learns from (not spans over several stops, not the pre-booking plan)
                key = (veh.queue[0].request_id, veh.queue[0].kind)
                if veh.leg_plan is None or veh.leg_plan[0] != key:
                    veh.leg_plan = (key, t, ev.timings[0].arrival)

    def _push(self, veh: _Vehicle, start: Position, t: float) -> None:
        """Send the vehicle's queue to SUMO as route + stops, starting at ``start``."""
        session = self._s()
        st = session.state(veh.id)
        if st.road == "" and st.odometer > veh.released_odometer + 0.5:
            veh.dirty = True  # pulling into a stop: re-plan once SUMO reports the arrival
            return
        # SUMO gets only the next stop: it matches a stop to the first occurrence of its
        # edge in the route, so a later stop on an edge the route passes earlier would be
        # served too early. The next leg is pushed when this stop's service ends.
        groups = _groups(veh.queue)[:1]
        positions = [g[0].position for g in groups]
        if not groups:  # nothing to do: park where it can stop
            groups, positions = [[]], [start]
        for attempt in range(2):
            origin = start if attempt == 0 else Position(start.edge, self.network.edge_length(start.edge))
            route: list[str] = []
            cur = origin
            for p in positions:
                leg = self.network.route(cur, p)
                route.extend(leg if not route else leg[1:])
                cur = p
            if attempt == 1 and positions[0] == start:
                route = [start.edge, *self.network.route(origin, Position(start.edge, 0.0))[1:]]
            try:
                session.apply_plan(veh.id, route, [StopPlacement(p.edge, p.offset) for p in positions])
            except SimulationError as exc:
                log.info("vehicle %s: SUMO refused the plan (%s); routing around the block", veh.id, exc)
                self.push_errors += 1
                continue
            veh.sumo_groups = groups
            veh.sumo_group_pos = positions
            veh.dirty = False
            veh.push_failures = 0
            return
        veh.dirty = True
        veh.push_failures += 1
        if veh.push_failures > MAX_PUSH_RETRIES:
            raise SimulationError(
                f"vehicle {veh.id}: SUMO refused its plan {MAX_PUSH_RETRIES} times in a row"
            )

    def _state(self, veh: _Vehicle, t: float) -> VehicleState:
        onboard = tuple(Onboard(r, p) for r, p in veh.onboard.items())
        if veh.at_stop:
            assert veh.stop_pos is not None
            return VehicleState(veh.id, veh.stop_pos, t if veh.holding else max(t, veh.service_end), onboard)
        st = self._s().state(veh.id)
        if st.road == "":
            # off the lane: either just released from its parking stop (has not moved
            # since) or pulling into the next one (SUMO reports the stop next step)
            if st.odometer <= veh.released_odometer + 0.5 or not veh.sumo_group_pos:
                assert veh.stop_pos is not None
                return VehicleState(veh.id, veh.stop_pos, t + 1.0, onboard)
            return VehicleState(veh.id, veh.sumo_group_pos[0], t + 1.0, onboard)
        if st.road.startswith(":"):
            if st.next_edge is None:
                raise SimulationError(f"vehicle {veh.id} is on {st.road} with no next edge")
            return VehicleState(veh.id, Position(st.next_edge, 0.0), t + 1.0, onboard)
        length = self.network.edge_length(st.road)
        ahead = min(st.lane_position + st.speed**2 / (2 * 4.5) + BRAKE_MARGIN, length)
        eta = t + self.network.time_on_edge(st.road, ahead - st.lane_position, t)
        return VehicleState(veh.id, Position(st.road, round(ahead, 2)), eta, onboard)

    # -- helpers -----------------------------------------------------------------------
    def _calibrate_speed(self, t: float) -> None:
        """Set the fleet's SUMO speed factor of this hour (measured, see calibration.py)."""
        if self.calibration is None:
            return
        s = self.calibration.speed_factor_for(self.network.factors.at(t))
        # every fleet vehicle, not just those on a lane: a vehicle pulling out of a
        # parking stop is missing from SUMO's vehicle list but must get the factor too
        for vid in self.vehicles:
            self._s().set_speed_factor(vid, s)

    def _sample_live_times(self, t: float, next_update: float) -> float:
        """Sample SUMO's edge times into the smoother; hand the smoothed times to the
        operator when an update is due. Returns the time of the next update."""
        assert self.smoother is not None
        s0 = time.perf_counter()
        sample = self._s().edge_travel_times(self.network.edge_ids)
        self.sumo_seconds += time.perf_counter() - s0
        self.smoother.add(np.asarray(sample))
        if t < next_update:
            return next_update
        if self.eta_corrector is not None:
            self.live_factor = self.eta_corrector.update(t)
        self.network.set_live_edge_times(self.smoother.value, self.live_factor)
        self.live_updates += 1
        return next_update + self.cfg.network.live_interval

    def _extra_kpis(self) -> dict[str, object]:
        out: dict[str, object] = {}
        if self.smoother is not None:
            out["live_travel_times"] = {
                "updates": self.live_updates,
                "samples": self.smoother.samples,
                "interval_s": self.cfg.network.live_interval,
                "smoothing": self.cfg.network.live_smoothing,
                "final_slowdown_over_free_flow": self.smoother.slowdown(),
                "correction": self.cfg.network.live_correction,
                "final_correction_factor": self.live_factor,
                "correction_legs": self.eta_corrector.legs if self.eta_corrector else 0,
            }
        if self.background is not None:
            out["background_demand"] = {
                "source": str(self.background.source),
                "trips_in_window": self.background.trips,
                "trips_outside_window": self.background.outside_window,
                "scale": self.background.scale,
                "not_inserted_at_end": self.background_pending,
                # trips departing after this were never loaded: the run ended before them
                "simulation_stopped_at": self.stopped_at,
            }
        if self.cfg.emissions.enabled:
            all_file, fleet_file = self.output_dir / EMISSIONS_ALL, self.output_dir / EMISSIONS_FLEET
            if all_file.is_file() and fleet_file.is_file():
                out["emissions"] = emission_kpis(
                    all_file,
                    fleet_file,
                    fleet_class=self.cfg.emissions.fleet_class,
                    background_class=self.cfg.emissions.background_class,
                )
        return out

    def _open_customers(self) -> bool:
        return any(r.status in ("pending", "accepted", "onboard") for r in self.records.values())

    def _counts(self) -> dict[str, int]:
        served = sum(r.status == "served" for r in self.records.values())
        rejected = sum(r.status == "rejected" for r in self.records.values())
        return {"served": served, "rejected": rejected}

    def _final_odometers(self) -> dict[VehicleId, float]:
        if self.session is None:
            return {}
        try:
            present = self.session.present()
            return {vid: self.session.odometer(vid) for vid in self.vehicles if vid in present}
        except SimulationError:
            return {}

    def _s(self) -> SumoSession:
        if self.session is None:
            raise SimulationError("SUMO session not started")
        return self.session


def run(
    cfg: Config, output_dir: Path | None = None, *, progress: bool | None = None, gui: bool = False
) -> RunResult:
    return CoSimulation(cfg, output_dir, progress=progress, gui=gui).run()
