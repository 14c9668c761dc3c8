"""Peer baseline: the same scenario served by SUMO's built-in taxi dispatchers.

The scenario is the one our co-simulation runs (:class:`prebook_sumo.scenario.Scenario`:
same net, requests, fleet ids and seeded start positions; same capacity, boarding time and
max wait), but
SUMO's taxi device plans the fleet (``greedy``, ``greedyClosest``, ``greedyShared`` or
``routeExtension``, called every ``operator.delta_t`` unless ``dispatch_period`` is
given). The outputs are those of our runs (``requests.csv``, ``vehicle_stops.csv``,
``vehicle_odometers.csv``, ``kpis.json`` by :func:`prebook_sumo.results.kpi.compute_kpis`,
``config.resolved.yaml``, ``tripinfo.xml``, ``edgedata.xml.gz``) plus ``baseline.json``
(dispatcher and how the service rules were mapped), so ``prebook-sumo audit`` and
``prebook-sumo compare`` read them.

How our service rules map onto SUMO (also written to ``baseline.json``):

* **Max wait**: SUMO has no deadline for taxi reservations. A customer who has not
  boarded by ``t_e + max_wait`` is removed from SUMO (``person.remove``, its reservation
  goes with it) and counts as *rejected* with ``answer_time`` = that deadline. Removal
  happens at the end of the last step in which boarding is still on time (boarding is
  checked first), so no pick-up is late. Cancelling an assigned reservation can leave
  SUMO's taxi without a stop at the end of its route (SUMO would remove it); such taxis
  are given an idle parking stop on the next edge (:meth:`TaxiSession.keep_in_service`).
* **Pre-booking**: SUMO has none; a pre-booked customer appears (and books) at its
  earliest pick-up time ``t_e`` like an on-demand customer. ``request_time`` stays 0 in
  ``requests.csv``.
* **Boarding**: the taxi device's ``pickUpDuration``/``dropOffDuration`` = boarding time
  per stop (not per customer: a shared pick-up of two customers takes one boarding time).
  ``pickup_time`` = when SUMO puts the customer in the taxi (= arrival at the stop, the
  customers' ``boardingDuration`` is 0); ``dropoff_time`` = arrival at the drop-off stop.
* **Detour**: not enforced by SUMO's dispatchers (``greedyShared`` only bounds the loss of
  customers already on board by its ``absLossThreshold``/``relLossThreshold``
  parameters). Detours are reported as they are, so the audit may flag violations: they
  are a property of the dispatcher, not of the bookkeeping.
* **Answers**: SUMO gives none; ``answer_time`` of a served customer is the first step in
  which SUMO showed its reservation as assigned to a taxi (or the pick-up time if the
  assignment and the pick-up fell in the same step).
* **Plans**: SUMO's plans are not visible, so ``plan_time``/``planned_arrival`` are empty
  and the ETA-error KPIs are null.
"""

from __future__ import annotations

import heapq
import logging
import math
import time
from pathlib import Path
from typing import Any

from tqdm import tqdm

from prebook_sumo.baseline_book import TaxiBook
from prebook_sumo.config import Config
from prebook_sumo.drt_baseline import DRT_ONLINE, run_drt_online  # drtOnline peer (own module)
from prebook_sumo.errors import ConfigError
from prebook_sumo.model import RequestId, RequestKind, RequestStatus, TripSpec, VehicleId
from prebook_sumo.peer_records import OpenStop, PeerStopLog, package_version, write_note
from prebook_sumo.results.run_dir import config_inputs, run_folder
from prebook_sumo.results.writers import RunFiles, RunStats
from prebook_sumo.scenario import Scenario
from prebook_sumo.simulation.ledger import Ledger
from prebook_sumo.simulation.loop import RunResult
from prebook_sumo.sumo.taxi import DISPATCHERS, ROUTING_ALGORITHMS, Customer, TaxiSession, TaxiSetup

log = logging.getLogger(__name__)

WATCH_STEPS = 3  # steps after a cancellation or a stop end in which a taxi is checked


class BaselineRun:
    """One run of a SUMO taxi dispatcher on the scenario of a config; then :meth:`run`."""

    def __init__(
        self,
        cfg: Config | Scenario,
        dispatcher: str,
        output_dir: Path | None = None,
        *,
        progress: bool | None = None,
        dispatch_period: float | None = None,
        dispatch_params: str = "",
        routing_algorithm: str = "dijkstra",
    ) -> None:
        scenario = cfg if isinstance(cfg, Scenario) else None
        cfg = scenario.cfg if scenario is not None else cfg
        assert isinstance(cfg, Config)
        if dispatcher not in DISPATCHERS:
            raise ConfigError(
                f"--dispatcher {dispatcher!r} is unknown; choose one of {', '.join(DISPATCHERS)}"
            )
        if dispatch_period is not None and dispatch_period < cfg.simulation.step_length:
            raise ConfigError(
                f"--dispatch-period {dispatch_period:g} must be >= simulation.step_length "
                f"{cfg.simulation.step_length:g}"
            )
        if cfg.background.file is not None:
            raise ConfigError(
                f"{cfg.source}: background.file is set, but the SUMO-dispatcher baseline does not take "
                "background traffic (SUMO's --scale would scale its taxi customers too); compare "
                "without background traffic (--set background.file=null)"
            )
        self.cfg = cfg
        self.dispatcher = dispatcher
        self.dispatch_period = dispatch_period if dispatch_period is not None else cfg.operator.delta_t
        self.dispatch_params = dispatch_params
        if routing_algorithm not in ROUTING_ALGORITHMS:
            raise ConfigError(
                f"--routing-algorithm {routing_algorithm!r} is unknown; "
                f"choose one of {', '.join(ROUTING_ALGORITHMS)}"
            )
        self.routing_algorithm = routing_algorithm
        self.output_dir = Path(output_dir or cfg.output.dir)
        self.progress = cfg.output.progress if progress is None else progress
        self.params = cfg.service_params
        self.scenario = scenario if scenario is not None else Scenario.from_config(cfg)
        self.network = self.scenario.network
        self.trips: dict[RequestId, TripSpec] = dict(self.scenario.trips)
        self.ledger = Ledger(self.trips.values())
        self.start_positions = self.scenario.start_positions
        self.vehicle_ids: list[VehicleId] = list(self.scenario.fleet_ids)
        self.sumo_seconds = 0.0
        self.teleports = 0
        self.idle_repairs = 0
        # taxis SUMO removed (an idle stop it could not brake for, and no stop left) and
        # their last odometer reading, so the fleet km stay complete
        self.lost_taxis: dict[VehicleId, float] = {}
        self.last_odometer: dict[VehicleId, float] = {}

    # -- main loop -----------------------------------------------------------------------
    def run(self) -> RunResult:
        cfg, sim = self.cfg, self.cfg.simulation
        wall0 = time.perf_counter()
        outputs = RunFiles(self.output_dir, cfg, self.params)
        self.ledger = Ledger(self.trips.values(), sink=outputs.add_request_event)
        self.stop_log = PeerStopLog(outputs)
        self._write_note()
        session = TaxiSession(
            cfg.network.net_file,
            self.output_dir,
            TaxiSetup(
                dispatcher=self.dispatcher,
                dispatch_period=self.dispatch_period,
                capacity=cfg.fleet.capacity,
                boarding_time=self.params.boarding_time,
                speed_factor=self._speed_factor(sim.start),
                dispatch_params=self.dispatch_params,
                routing_algorithm=self.routing_algorithm,
            ),
            self._customers(),
            begin=sim.start,
            step_length=sim.step_length,
            seed=sim.seed,
            edgedata_period=cfg.output.edgedata_period,
        )
        deadlines = [(tr.earliest_pickup + self.params.max_wait, rid) for rid, tr in self.trips.items()]
        heapq.heapify(deadlines)
        book = TaxiBook(self.ledger, self.stop_log, self.vehicle_ids, sim.step_length)
        open_stops, onboard, assigned_at = book.open_stops, book.onboard, book.assigned_at
        appear = sorted((tr.earliest_pickup, rid) for rid, tr in self.trips.items())
        cursor = 0
        waiting: set[RequestId] = set()
        watch: dict[VehicleId, int] = {}  # taxis to check for a failed idle stop
        interrupted = False
        bar = None
        t = sim.start
        odometers: dict[VehicleId, float] = {}
        try:
            session.start()
            for vid, p in zip(self.vehicle_ids, self.start_positions, strict=True):
                session.add_taxi(vid, p.edge, p.offset)
            if self.progress:
                bar = tqdm(total=sim.end + sim.drain - sim.start, unit="sim s", mininterval=1.0)
            horizon = sim.end + sim.drain
            last_hour = int(sim.start // 3600)
            while t < horizon:
                if t >= sim.end and not self._open_customers():
                    break
                s0 = time.perf_counter()
                t = session.step()
                self.sumo_seconds += time.perf_counter() - s0
                self.teleports += session.teleports()
                # not getIDList: a taxi pulling out of a parking stop is missing from it
                for vid in sorted(session.arrived() & onboard.keys()):
                    self._lose_taxi(vid, t, book, watch)
                for vid in onboard.keys() - self.lost_taxis.keys():
                    odo = session.odometer(vid)
                    if odo >= 0:  # libsumo gives a large negative "invalid" value off the road
                        self.last_odometer[vid] = odo
                if int(t // 3600) != last_hour:
                    last_hour = int(t // 3600)
                    self._calibrate(session, t)
                for vid in session.stops_started():
                    if vid in onboard:
                        if vid in open_stops:  # SUMO aborted the previous stop silently
                            book.track(session, vid, t)
                            book.close(vid, open_stops.pop(vid), t)
                        edge, pos = session.position(vid)
                        open_stops[vid] = OpenStop(edge, pos, t, session.odometer(vid))
                        log.debug("t=%s %s stop started at %s %.2f", t, vid, edge, pos)
                ended = [
                    vid for vid in session.stops_ended() if vid in onboard and vid not in self.lost_taxis
                ]
                for vid in {*open_stops, *ended}:
                    book.track(session, vid, t)
                for vid in ended:
                    stop = open_stops.pop(vid, None)
                    log.debug("t=%s %s stop ended (%s)", t, vid, stop)
                    if stop is not None:
                        book.close(vid, stop, t)
                while cursor < len(appear) and appear[cursor][0] <= t:
                    waiting.add(appear[cursor][1])
                    cursor += 1
                waiting = {rid for rid in waiting if self.ledger.status(rid) is RequestStatus.PENDING}
                # (not `waiting - assigned_at.keys()`: that copies every assignment of the day, per step)
                if any(rid not in assigned_at for rid in waiting):
                    for pid in session.assigned_customers():
                        assigned_at.setdefault(pid, t)
                if book.enforce_deadlines(session, deadlines, t):
                    watch.update(dict.fromkeys(onboard, WATCH_STEPS))
                watch.update(dict.fromkeys(ended, WATCH_STEPS))
                for vid in list(watch):
                    watch[vid] -= 1
                    if watch[vid] <= 0:
                        del watch[vid]
                    if vid in self.lost_taxis:
                        watch.pop(vid, None)
                        continue
                    if vid not in open_stops or session.is_stopped(vid):
                        pass
                    else:  # a stop SUMO ended without reporting it (cancelled customer)
                        book.track(session, vid, t)
                        book.close(vid, open_stops.pop(vid), t)
                    if vid not in open_stops and session.keep_in_service(vid):
                        self.idle_repairs += 1
                        log.debug("t=%s %s: parked by us (SUMO's idle stop failed)", t, vid)
                if bar is not None:
                    bar.n = min(t - sim.start, bar.total or math.inf)
                    bar.set_postfix(self._counts(), refresh=False)
                    bar.update(0)
        except KeyboardInterrupt:
            interrupted = True
            log.warning("interrupted at t=%s: writing partial outputs", t)
        finally:
            if bar is not None:
                bar.close()
            try:
                for vid, stop in open_stops.items():  # services still in progress at the end
                    if stop.boarded or stop.alighted:
                        book.close(vid, stop, t)
                for vid in self.vehicle_ids:
                    odo = -1.0 if vid in self.lost_taxis else session.odometer(vid)
                    if odo >= 0:
                        self.last_odometer[vid] = odo
            except Exception as exc:  # SUMO may already be gone after an error
                log.warning("could not read the final fleet state from SUMO: %s", exc)
            odometers = dict(self.last_odometer)  # the last valid reading of every taxi
            session.close()
        wall = time.perf_counter() - wall0
        if book.removed_while_assigned:
            log.info(
                "%d customers were removed at their deadline while assigned to a taxi",
                book.removed_while_assigned,
            )
        kpis, requests, stops = outputs.write(
            records=list(self.ledger),
            stops=self.stop_log.stops,
            odometers=odometers,
            stats=RunStats(
                wall_seconds=wall,
                sumo_seconds=self.sumo_seconds,
                operator_seconds=math.nan,  # SUMO's dispatcher runs inside the SUMO step
                batches=int((t - sim.start) // self.dispatch_period),
                teleports=self.teleports,
                repositionings=0,
                suboptimal_batches=0,
                push_errors=0,
                interrupted=interrupted,
            ),
        )
        self._write_note(
            removed_while_assigned=book.removed_while_assigned,
            idle_stop_repairs=self.idle_repairs,
            taxis_removed_by_sumo={vid: t_lost for vid, t_lost in sorted(self.lost_taxis.items())},
        )
        if interrupted:
            raise KeyboardInterrupt
        return RunResult(self.output_dir, kpis, requests, stops)

    # -- helpers -----------------------------------------------------------------------
    def _customers(self) -> list[Customer]:
        return [
            Customer(
                id=rid,
                depart=tr.earliest_pickup,
                origin=tr.request.origin.edge,
                origin_pos=tr.request.origin.offset,
                destination=tr.request.destination.edge,
                destination_pos=tr.request.destination.offset,
            )
            for rid, tr in self.trips.items()
        ]

    def _speed_factor(self, t: float) -> float:
        if not self.cfg.network.calibrate_sumo:
            return 1.0
        return 1.0 / self.network.factors.at(t)

    def _lose_taxi(self, vid: VehicleId, t: float, book: TaxiBook, watch: dict[VehicleId, int]) -> None:
        """SUMO removed a taxi between two steps (e.g. an idle taxi that could not brake for
        its idle stop and had no stop left, before :meth:`TaxiSession.keep_in_service`
        could park it). The baseline goes on with a smaller fleet; the loss is written to
        ``baseline.json``; the stop it was serving is logged and its passengers end as
        ``lost_vehicle`` (as in our co-simulation)."""
        log.warning("t=%s: SUMO removed taxi %s; the fleet goes on without it", t, vid)
        self.lost_taxis[vid] = t
        stop = book.open_stops.pop(vid, None)
        if stop is not None:
            book.close(vid, stop, t)
        book.lose_passengers(vid, t)
        watch.pop(vid, None)

    def _calibrate(self, session: TaxiSession, t: float) -> None:
        """Hourly travel-time factors: the same speed factor as our co-simulation."""
        if self.cfg.network.factors_file is None or not self.cfg.network.calibrate_sumo:
            return
        for vid in session.present() & set(self.vehicle_ids):
            session.set_speed_factor(vid, self._speed_factor(t))

    def _open_customers(self) -> bool:
        # no customer is "accepted" here: SUMO's answer is the pick-up itself
        return self.ledger.has_open()

    def _counts(self) -> dict[str, int]:
        return self.ledger.counts()

    def _write_note(self, **extra: Any) -> None:
        kinds = {k.value: sum(t.request.kind is k for t in self.trips.values()) for k in RequestKind}
        note = {
            "operator": f"sumo:{self.dispatcher}",
            "dispatcher": self.dispatcher,
            "dispatch_period_s": self.dispatch_period,
            "dispatch_params": self.dispatch_params,
            "routing_algorithm": self.routing_algorithm,
            "sumo_version": package_version("eclipse-sumo"),
            "requests_by_kind": kinds,
            "max_wait": "customers not boarded by t_e + max_wait are removed (person.remove) and "
            "count as rejected at that deadline; taxis SUMO then leaves without a stop get an idle "
            "parking stop on the next edge (idle_stop_repairs)",
            "prebooking": "SUMO has no pre-booking: pre-booked customers appear and book at t_e",
            "boarding": "taxi device pickUpDuration = dropOffDuration = service.boarding_time per stop",
            "detour": "not enforced by SUMO's dispatchers; reported as is",
            **extra,
        }
        write_note(self.output_dir, note)


def run_baseline(
    cfg: Config | Scenario,
    dispatcher: str,
    output_dir: Path | None = None,
    *,
    progress: bool | None = None,
    dispatch_period: float | None = None,
    dispatch_params: str = "",
    routing_algorithm: str = "dijkstra",
    overwrite: bool = False,
    prebooking_mode: str = "at_pickup",
) -> RunResult:
    """Run SUMO's ``dispatcher`` on the scenario in the claimed folder ``output_dir``
    (``drtOnline``: SUMO's tools/drt/drtOnline.py, :mod:`prebook_sumo.drt_baseline`)."""
    config = cfg.cfg if isinstance(cfg, Scenario) else cfg
    if dispatcher != DRT_ONLINE and prebooking_mode != "at_pickup":
        raise ConfigError(
            f"--prebooking-mode {prebooking_mode}: SUMO's taxi dispatchers take pre-booked customers "
            "only at their earliest pick-up (at_pickup); 'advance' is for --dispatcher drtOnline"
        )
    out = Path(output_dir or config.output.dir)
    with run_folder(out, config_inputs(config), overwrite=overwrite, command=f"baseline {dispatcher}"):
        if dispatcher == DRT_ONLINE:
            return run_drt_online(
                cfg,
                out,
                dispatch_period=dispatch_period,
                dispatch_params=dispatch_params,
                routing_algorithm=routing_algorithm,
                prebooking_mode=prebooking_mode,
                progress=config.output.progress if progress is None else progress,
            )
        return BaselineRun(
            cfg,
            dispatcher,
            out,
            progress=progress,
            dispatch_period=dispatch_period,
            dispatch_params=dispatch_params,
            routing_algorithm=routing_algorithm,
        ).run()
