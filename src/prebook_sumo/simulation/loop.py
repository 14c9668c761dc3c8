"""The co-simulation loop: SUMO state → operator → SUMO, with an event log.

SUMO moves the fleet; the loop keeps the customers' side of the truth. A customer boards
or alights only when SUMO reports that the vehicle has reached the stop (all times are
SUMO's), by the service rules of :mod:`prebook_sumo.simulation.fleet`. One step::

    SUMO step → stops reached / services ended / plans re-pushed → every Δt: a batch
    (new requests + each vehicle's divertible state → operator → changed plans to SUMO)

The request ledger (:mod:`~prebook_sumo.simulation.ledger`) and the stop log are the run's
record; both are appended to the run folder as they happen. Whatever stops a run (an
error in SUMO or a planner, a full disk, Ctrl-C or SIGTERM), :meth:`CoSimulation.finish`
still writes the tables and ``kpis.json`` with ``"stopped"``.
"""

from __future__ import annotations

import logging
import sys
import time
from collections.abc import Callable, Sequence
from pathlib import Path
from types import TracebackType
from typing import Any, TypeVar

import pandas as pd

from prebook_sumo.config import Config
from prebook_sumo.errors import PrebookSumoError, RunStopped, SimulationError
from prebook_sumo.model import (
    RequestId,
    StopEvent,
    TripSpec,
    VehicleId,
)
from prebook_sumo.planning.operator import Operator
from prebook_sumo.results.emissions import emission_section
from prebook_sumo.results.repositionings import REPOSITIONINGS_FILE, write_repositionings
from prebook_sumo.results.run_dir import config_inputs, run_folder
from prebook_sumo.results.tables import write_parquet_tables
from prebook_sumo.results.writers import RunFiles, StopReason, requests_frame, stops_frame
from prebook_sumo.scenario import Scenario
from prebook_sumo.simulation.checkpoint import Schedule, discard_checkpoints, save_checkpoint
from prebook_sumo.simulation.commands import current_position, final_odometers, insert_fleet, open_session
from prebook_sumo.simulation.dispatch import Dispatch
from prebook_sumo.simulation.fleet import Vehicle
from prebook_sumo.simulation.interrupts import at_step_boundaries
from prebook_sumo.simulation.ledger import Ledger
from prebook_sumo.simulation.record import (
    Agenda,
    Counters,
    Progress,
    RunResult,
    extra_kpis,
    fleet_frame,
    one_line,
    tripinfo_odometers,
)
from prebook_sumo.simulation.service import StopService
from prebook_sumo.simulation.times import TimesUpdater, times_updater
from prebook_sumo.sumo import SumoSession
from prebook_sumo.sumo.background import BackgroundDemand, write_background

log = logging.getLogger(__name__)

T = TypeVar("T")


class CoSimulation:
    """One run of a scenario: :meth:`start` → :meth:`step` / :meth:`run` → :meth:`finish`.

    The constructor only builds the operator and the ledger; SUMO starts with the first
    :meth:`step` (or an explicit :meth:`start`). Also a context manager (SUMO is closed on
    exit). Not reusable: one object, one run.
    """

    def __init__(
        self,
        scenario: Scenario | Config,
        output_dir: Path | None = None,
        *,
        progress: bool | None = None,
        gui: bool = False,
        on_step: Sequence[Callable[[float], None]] = (),
    ) -> None:
        self.scenario = scenario if isinstance(scenario, Scenario) else Scenario.from_config(scenario)
        self.cfg = cfg = self.scenario.cfg
        self.network = self.scenario.network
        self.output_dir = Path(output_dir or cfg.output.dir)
        self.progress = cfg.output.progress if progress is None else progress
        self.gui = gui
        self.params = cfg.service_params
        self.trips: dict[RequestId, TripSpec] = dict(self.scenario.trips)
        self.vehicles = {vid: Vehicle(vid) for vid in self.scenario.fleet_ids}
        self.fleet_ids = frozenset(self.vehicles)
        self.operator = Operator(cfg, self.network, self.params)
        self.files: RunFiles | None = None
        self.ledger = Ledger(self.trips.values())
        self.stops: list[StopEvent] = []
        self.session: SumoSession | None = None
        self.service: StopService | None = None
        self.times: TimesUpdater | None = None
        self.background: BackgroundDemand | None = None
        self.stopped: StopReason | None = None
        self.result: RunResult | None = None
        self.t = cfg.simulation.start
        self.agenda = Agenda.of(self.trips.values(), cfg.operator)
        self.dispatch: Dispatch | None = None
        self.bar = Progress(cfg.simulation, self.progress)
        self._wall0 = time.perf_counter()
        self.count = Counters()
        # called with the time before every SUMO step, e.g. to inject faults into SUMO's
        # traffic in tests (see prebook_sumo.sumo.faults); they must not change our state
        self.step_hooks: list[Callable[[float], None]] = list(on_step)
        self.lost_vehicles: dict[VehicleId, float] = {}  # removed by SUMO: vehicle → time
        # output.checkpoint_every: see prebook_sumo.simulation.checkpoint (and resume)
        out = cfg.output
        self.checkpoints = Schedule(cfg.simulation.start, out.checkpoint_every, out.edgedata_period)
        self.after_close: list[Callable[[], None]] = []  # when SUMO has written its outputs

    # -- the story of a run ------------------------------------------------------------
    def run(self, until: float | None = None) -> float:
        """Advance to ``until`` (default: the end, i.e. ``simulation.end`` once no customer
        is open, at the latest ``end + drain``); the simulation time reached."""
        return self._guarded(self._advance, until)

    def step(self) -> float:
        """One SUMO step and everything it causes; the new simulation time."""
        return self._guarded(self._step)

    def _advance(self, until: float | None) -> float:
        with at_step_boundaries() as check:  # Ctrl-C / SIGTERM: after the step, not inside it
            self._start()
            check()
            while not self.done and (until is None or self.t < until):
                self._step()
                check()
                if self.checkpoints.due(self.t) and not self.done:
                    save_checkpoint(self)
        return self.t

    def _step(self) -> float:
        if self.result is not None:
            raise SimulationError("the run has finished; build a new CoSimulation to run again")
        self._start()
        if self.agenda.new_hour(self.t):
            self._svc().times.hour(self.t, self._svc().session, self.vehicles)
        for hook in self.step_hooks:
            hook(self.t)
        t = self.t = self._sumo_step()
        self._lose_vanished(t)
        self._svc().times.step(t, self._svc().session, self.fleet_ids)
        self._svc().step(t)
        if self.agenda.batch_due(t):
            self._batch(t)
        self.bar.show(t, self.ledger)
        return t

    @property
    def done(self) -> bool:
        sim = self.cfg.simulation
        if self.t >= sim.end + sim.drain:
            return True
        return self.session is not None and self.t >= sim.end and not self.ledger.has_open()

    def start(self) -> float:
        """Calibrate (cached), write the background file, start SUMO, insert the fleet,
        plan the pre-bookings; the simulation time then. Called by the first step."""
        return self._guarded(self._start)

    def _start(self) -> float:
        if self.session is not None:
            return self.t
        cfg = self.cfg
        calibration = self.scenario.speed_calibration(progress=self.progress)
        self.files = RunFiles(self.output_dir, cfg, self.params)
        self.ledger = Ledger(self.trips.values(), sink=self.files.add_request_event)
        if self.scenario.background is not None:
            self.background = write_background(self.scenario.background, self.output_dir)
        self.session = open_session(cfg, self.output_dir, self.background, gui=self.gui)
        self.times = times_updater(cfg, self.network, calibration)
        self.service = StopService(
            self.vehicles,
            self.session,
            self.network,
            self.trips,
            self.params,
            cfg.operator.delta_t,
            self.ledger,
            self.times,
            self._record_stop,
            self.count,
        )
        self.dispatch = Dispatch(
            cfg,
            self.network,
            self.params,
            self.trips,
            self.operator,
            self.ledger,
            self.vehicles,
            self.service,
            self.count,
            self._say,
        )
        self.session.start()
        self._warm_up(self.session, cfg.simulation.start)
        self.t = insert_fleet(
            self.vehicles.values(), self.scenario.start_positions, self.session, self.service.arrivals
        )
        self.dispatch.prebook(self.t)
        self.agenda.begin(self.t)
        self.bar.begin(self.t, self.ledger)
        return self.t

    def _warm_up(self, session: SumoSession, start: float) -> None:
        """Step SUMO with the background alone up to ``start`` (``background.warmup``; no
        step when SUMO begins at the start). The steps count as SUMO's time."""
        s0 = time.perf_counter()
        t = session.time
        while t < start - 1e-9:
            t = session.step()
        self.count.sumo_seconds += time.perf_counter() - s0

    def _sumo_step(self) -> float:
        s0 = time.perf_counter()
        t = self._svc().session.step()
        self.count.sumo_seconds += time.perf_counter() - s0
        self._keep_teleported(t)
        return t

    def _keep_teleported(self, t: float) -> None:
        """A fleet vehicle SUMO starts to teleport out of a jam gets a run-out past its
        route's end, so the teleport cannot remove it with its customers; one put back on a
        lane past its stop (SUMO skipped the stop) is sent back to it at once."""
        session = self._svc().session
        started = session.teleports_started(self.fleet_ids)
        self.count.teleports += len(started)
        ended = session.teleports_ended(self.fleet_ids)
        for vid in started:
            # one put back in the same step (the next edge had room) drives on unchanged
            if vid in self.vehicles and vid not in ended:
                tail = session.extend_beyond_route(vid)  # [] if SUMO removed it in this step
                log.warning("t=%s: SUMO teleports fleet vehicle %s out of a jam (run-out %s)", t, vid, tail)
        for vid in ended:
            veh = self.vehicles.get(vid)
            if veh is not None and not session.has_stop(vid):
                log.warning("t=%s: fleet vehicle %s was teleported past its stop; sent back to it", t, vid)
                veh.plan_pending, veh.retry_at = True, -1.0

    def _lose_vanished(self, t: float) -> None:
        """Fleet vehicles SUMO removed leave the fleet; the customers on board end as
        lost_vehicle, the ones still waiting go back to the operator for another vehicle."""
        for vid in self._svc().session.vanished(self.vehicles):
            veh = self.vehicles.pop(vid)  # the fleet the service and the operator see
            self.lost_vehicles[vid] = t
            onboard, waiting = self._svc().lose(veh, t)
            self._plan().rehome(waiting)
            log.warning(
                "t=%s: SUMO removed fleet vehicle %s; customers on board %s end as lost_vehicle, "
                "waiting ones %s are planned again in the next batch",
                t,
                vid,
                onboard,
                waiting,
            )

    def _batch(self, t: float) -> None:
        self._svc().times.batch(t, self._svc().session)
        self._plan().answer(t, self.agenda.asked_by(t))
        if self.agenda.reposition_due(t):
            self._plan().reposition(t)

    # -- the end -----------------------------------------------------------------------
    def finish(self) -> RunResult:
        """Close SUMO and write the run folder (services in progress are logged as they
        stand); the result. Safe to call twice, and after the run stopped."""
        if self.result is not None:
            return self.result
        self.bar.close()
        if self.files is None:  # never started: nothing ran, nothing to write
            raise SimulationError("the run was never started: call run() or step() first")
        if self.service is not None:
            self.service.flush()  # services still in progress at the end
        odometers = final_odometers(self.session, self.vehicles)
        extra = extra_kpis(
            self.times,
            self.scenario,
            self.lost_vehicles,
            self.background,
            self.session,
            self.operator.dynamic,
            self.dispatch.rehomed if self.dispatch is not None else None,
            self.operator.forecast,
        )
        self.close()
        for done in self.after_close:
            done()
        extra |= emission_section(self.cfg, self.output_dir)  # SUMO writes them when it closes
        unread = (set(self.vehicles) | set(self.lost_vehicles)) - odometers.keys()
        odometers |= tripinfo_odometers(self.output_dir, unread)
        kpis, requests, stops = self.files.write(
            records=list(self.ledger),
            stops=self.stops,
            odometers=odometers,
            stats=self.count.stats(
                time.perf_counter() - self._wall0,
                self.times.sumo_seconds if self.times else 0.0,
                interrupted=self.stopped is not None and self.stopped.reason == "interrupted",
            ),
            extra=extra,
            fleet_ids=self.fleet_ids,
            stopped=self.stopped,
        )
        if self.times is not None:
            self.times.save(self.output_dir)
        if self.dispatch is not None and self.dispatch.reposition_log:
            write_repositionings(self.output_dir / REPOSITIONINGS_FILE, self.dispatch.reposition_log)
        if self.cfg.output.table_format == "parquet":
            write_parquet_tables(self.output_dir, self.cfg.network.net_file, requests, stops)
        self.result = RunResult(self.output_dir, kpis, requests, stops, self.stopped)
        return self.result

    def close(self) -> None:
        """Close SUMO (safe to call twice); the outputs are written by :meth:`finish`."""
        if self.session is not None:
            self.session.close()

    def __enter__(self) -> CoSimulation:
        return self

    def __exit__(
        self, kind: type[BaseException] | None, exc: BaseException | None, tb: TracebackType | None
    ) -> None:
        self.close()

    def _guarded(self, fn: Callable[..., T], *args: Any) -> T:
        """Run ``fn``; if anything stops the run, write what happened so far first."""
        try:
            return fn(*args)
        except KeyboardInterrupt:
            log.warning("interrupted at t=%s: writing partial outputs", self.t)
            self._stop(StopReason("interrupted", self.t))
            raise
        except RunStopped:
            raise
        except Exception as exc:
            reason = one_line(exc)
            self._stop(StopReason(reason, self.t))
            code = 2 if isinstance(exc, PrebookSumoError) else 1
            where = f"; partial outputs in {self.output_dir}" if self.result is not None else ""
            raise RunStopped(
                f"run stopped at t={self.t:g}: {reason}{where}", result=self.result, exit_code=code
            ) from exc

    def _stop(self, reason: StopReason) -> None:
        self.stopped = reason
        if self.files is None:
            return
        try:
            self.finish()
        except Exception as exc:  # e.g. the disk is full: the root cause is reported, not this
            log.warning("could not write the outputs of the stopped run: %s", one_line(exc))
            self.files.close()
            self.close()

    # -- helpers -----------------------------------------------------------------------
    def fleet(self) -> pd.DataFrame:
        """The fleet now: phase, where it is, passengers, plan (one row per vehicle)."""
        live = self.session if self.result is None else None
        return fleet_frame(self.vehicles.values(), lambda veh: current_position(veh, live))

    def requests(self) -> pd.DataFrame:
        """The requests now (the columns of ``requests.csv``)."""
        return requests_frame(self.ledger, self.params)

    def stop_log(self) -> pd.DataFrame:
        """The stops so far (the columns of ``vehicle_stops.csv``)."""
        return stops_frame(self.stops)

    def _say(self, text: str) -> None:
        if self.progress:  # this can take minutes on a big day: say what is going on
            print(text, file=sys.stderr, flush=True)

    def _svc(self) -> StopService:
        if self.service is None:
            raise SimulationError("the run has not started")
        return self.service

    def _plan(self) -> Dispatch:
        if self.dispatch is None:
            raise SimulationError("the run has not started")
        return self.dispatch

    def _record_stop(self, event: StopEvent) -> None:
        self.stops.append(event)
        assert self.files is not None
        self.files.add_stop(event)


def run(
    cfg: Config | Scenario,
    output_dir: Path | None = None,
    *,
    progress: bool | None = None,
    gui: bool = False,
    overwrite: bool = False,
) -> RunResult:
    """Run a scenario (or a config's scenario) to its end in a freshly claimed run folder
    (``run.json`` says ``complete`` or ``stopped``; see :mod:`prebook_sumo.results.run_dir`)."""
    config = cfg.cfg if isinstance(cfg, Scenario) else cfg
    out = Path(output_dir or config.output.dir)
    with (
        run_folder(out, config_inputs(config), overwrite=overwrite, command="run"),
        CoSimulation(cfg, out, progress=progress, gui=gui) as sim,
    ):
        sim.run()
        result = sim.finish()
        if result.stopped is None:
            discard_checkpoints(out)
        return result
