"""The run's record besides the ledger: counters, stop events, the result, the fleet table.

Pure helpers of :mod:`prebook_sumo.simulation.loop`, kept apart so the loop reads as the
story of a step.
"""

from __future__ import annotations

import logging
import math
from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

import pandas as pd
from tqdm import tqdm

from prebook_sumo.config import OperatorConfig, SimulationConfig
from prebook_sumo.errors import PrebookSumoError, RunFolderError
from prebook_sumo.model import Position, RequestId, RequestKind, StopEvent, TripSpec, VehicleId
from prebook_sumo.results.kpi_types import Kpis
from prebook_sumo.results.run_files import tripinfo_lengths
from prebook_sumo.results.writers import RunStats, StopReason
from prebook_sumo.simulation.commands import end_state
from prebook_sumo.simulation.fleet import Vehicle
from prebook_sumo.sumo.background import BackgroundDemand
from prebook_sumo.sumo.session import SumoSession

if TYPE_CHECKING:
    from prebook_sumo.planning.dynamic_prebooking import DynamicPrebooking
    from prebook_sumo.scenario import Scenario
    from prebook_sumo.simulation.ledger import Ledger
    from prebook_sumo.simulation.times import TimesUpdater

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class RunResult:
    """A finished (or stopped) run: its folder, KPIs and the two tables as DataFrames
    (the columns of ``requests.csv`` and ``vehicle_stops.csv``)."""

    output_dir: Path
    kpis: Kpis
    requests: pd.DataFrame
    stops: pd.DataFrame
    stopped: StopReason | None = None


@dataclass
class Agenda:
    """When the loop does what: a batch every Δt (the on-demand requests asked since the
    last one, and the pre-bookings made since then: those with a request time after 0; the
    dispatch skips the ones it planned offline at the start), repositioning every period,
    the speed factor every hour."""

    online: list[TripSpec]  # trips answered in batches, by request time
    delta_t: float
    repositioning_period: float | None  # None: no repositioning
    cursor: int = 0
    next_batch: float = math.inf
    next_reposition: float = math.inf
    hour: int = -1

    @classmethod
    def of(cls, trips: Iterable[TripSpec], op: OperatorConfig) -> Agenda:
        online = sorted(
            (t for t in trips if t.request.kind is RequestKind.ON_DEMAND or t.request.request_time > 0),
            key=lambda t: (t.request.request_time, t.id),
        )
        return cls(online, op.delta_t, op.repositioning_period if op.repositioning else None)

    def begin(self, t: float) -> None:
        """The fleet is in place and the pre-bookings planned: the first batch is now."""
        self.next_batch = t
        if self.repositioning_period is not None:
            self.next_reposition = t + self.repositioning_period

    def new_hour(self, t: float) -> bool:
        hour = int(t // 3600)
        changed, self.hour = hour != self.hour, hour
        return changed

    def batch_due(self, t: float) -> bool:
        return t >= self.next_batch

    def asked_by(self, t: float) -> list[RequestId]:
        """The requests asked since the last batch; schedules the next batch."""
        new = []
        while self.cursor < len(self.online) and self.online[self.cursor].request.request_time <= t:
            new.append(self.online[self.cursor].id)
            self.cursor += 1
        self.next_batch += self.delta_t
        return new

    def reposition_due(self, t: float) -> bool:
        if self.repositioning_period is None or t < self.next_reposition:
            return False
        self.next_reposition += self.repositioning_period
        return True


@dataclass
class Counters:
    """What a run counts and times besides its events."""

    operator_seconds: float = 0.0
    sumo_seconds: float = 0.0
    batches: int = 0
    suboptimal_batches: int = 0  # solver stopped at its time limit: result may depend on load
    suboptimal_offline_windows: int = 0  # the same for the offline plan's solves (FBO windows)
    push_errors: int = 0
    teleports: int = 0
    repositionings: int = 0

    def stats(self, wall_seconds: float, extra_sumo_seconds: float, interrupted: bool) -> RunStats:
        return RunStats(
            wall_seconds=wall_seconds,
            sumo_seconds=self.sumo_seconds + extra_sumo_seconds,
            operator_seconds=self.operator_seconds,
            batches=self.batches,
            teleports=self.teleports,
            repositionings=self.repositionings,
            suboptimal_batches=self.suboptimal_batches,
            suboptimal_offline_windows=self.suboptimal_offline_windows,
            push_errors=self.push_errors,
            interrupted=interrupted,
        )


def stop_event(veh: Vehicle) -> StopEvent:
    """The stop the vehicle serves (or just served), for the stop log; its planned arrival
    is that of the first stop of the group the last plan predicted."""
    assert veh.stop_pos is not None
    planned = [veh.planned_arrival.get((s.request_id, s.kind)) for s in veh.serving]
    plan = next((p for p in planned if p is not None), None)
    return StopEvent(
        vehicle=veh.id,
        edge=veh.stop_pos.edge,
        offset=veh.stop_pos.offset,
        arrival=veh.arrival,
        departure=veh.service_end,
        boarded=tuple(veh.boarded),
        alighted=tuple(veh.alighted),
        occupancy_after=len(veh.onboard),
        odometer=veh.arrival_odometer,
        plan_time=plan[0] if plan else math.nan,
        planned_arrival=plan[1] if plan else math.nan,
    )


def fleet_frame(vehicles: Iterable[Vehicle], where: Callable[[Vehicle], Position | None]) -> pd.DataFrame:
    """One row per vehicle: phase, position, passengers, plan."""
    rows = []
    for veh in vehicles:
        at = where(veh)
        rows.append(
            {
                "vehicle": veh.id,
                "phase": veh.phase.value,
                "edge": at.edge if at else "",
                "offset": at.offset if at else math.nan,
                "onboard": len(veh.onboard),
                "planned_stops": len(veh.queue),
                "next_stop": f"{veh.queue[0].kind.value} {veh.queue[0].request_id}" if veh.queue else "",
            }
        )
    return pd.DataFrame(rows)


def background_section(bg: BackgroundDemand, pending: int, stopped_at: float) -> dict[str, Any]:
    return {
        "source": str(bg.source),
        "trips_in_window": bg.trips,
        "trips_outside_window": bg.outside_window,
        "scale": bg.scale,
        "not_inserted_at_end": pending,
        # trips departing after this were never loaded: the run ended before them
        "simulation_stopped_at": stopped_at,
    }


def one_line(exc: BaseException) -> str:
    """An error as one line: its message (with its type, unless it is a user error)."""
    text = " ".join(str(exc).split()) or type(exc).__name__
    return text if isinstance(exc, PrebookSumoError) else f"{type(exc).__name__}: {text}"


def extra_kpis(
    times: TimesUpdater | None,
    scenario: Scenario,
    lost_vehicles: Mapping[VehicleId, float],
    background: BackgroundDemand | None,
    session: SumoSession | None,
    dynamic: DynamicPrebooking | None = None,
    rehomed: Mapping[str, int] | None = None,
    forecast: Mapping[str, Any] | None = None,
) -> dict[str, Any]:
    """The sections of ``kpis.json`` besides the tables: travel-time updates, the demand
    loaded, pre-bookings made during the run, vehicles SUMO removed and what became of
    their waiting customers (``rehomed``: placed on another vehicle, or lost), the
    background demand, and what the forecast's ghosts did to the pre-booking plan."""
    out = times.kpis() if times is not None else {}
    dem = scenario.cfg.demand
    if scenario.demand is not None and (
        dem.source == "file" or dem.sample_share < 1 or dem.seed is not None
    ):  # what was loaded, sampled, left outside the window (synthetic runs: nothing to say)
        out["demand"] = scenario.demand.to_json()
    if dem.prebooking_lead != "day_before" and dynamic is not None:  # pre-bookings made during the run
        made = scenario.demand.dynamic_prebooked if scenario.demand is not None else None
        out["dynamic_prebooking"] = {"made_during_run": made} | dynamic.counts()
    if lost_vehicles:  # vehicle → the time SUMO removed it
        out["lost_vehicles"] = dict(lost_vehicles)
        out["rehomed_customers"] = dict(rehomed or {"placed": 0, "lost": 0})
    if background is not None:
        out["background_demand"] = background_section(background, *end_state(session))
    if forecast is not None:
        out["forecast"] = dict(forecast)
    return out


def tripinfo_odometers(output_dir: Path, unread: set[VehicleId]) -> dict[VehicleId, float]:
    """The km of fleet vehicles SUMO did not list at the end, from its tripinfo (written
    when it closes): those SUMO removed, and one in the middle of a teleport when the run
    was stopped (seen after a SIGTERM on the demo: SUMO counted it running, but not in
    its vehicle list)."""
    tripinfo = output_dir / "tripinfo.xml"
    if not unread or not tripinfo.is_file():
        return {}
    try:
        return tripinfo_lengths(tripinfo, unread)
    except RunFolderError as exc:  # SUMO died before closing it: those km stay unknown
        log.warning("km of vehicles SUMO did not list at the end unknown: %s", exc)
        return {}


class Progress:
    """The progress bar over simulated time, with the served and rejected so far (if shown)."""

    def __init__(self, sim: SimulationConfig, shown: bool) -> None:
        self.sim, self.shown = sim, shown
        self._bar: tqdm[Any] | None = None

    def begin(self, t: float, ledger: Ledger) -> None:
        """From simulation time ``t`` on (the start, or a checkpoint)."""
        if self.shown:
            sim = self.sim
            self._bar = tqdm(total=sim.end + sim.drain - sim.start, unit="sim s", mininterval=1.0)
            self.show(t, ledger)

    def show(self, t: float, ledger: Ledger) -> None:
        if self._bar is not None:
            self._bar.n = min(t - self.sim.start, self._bar.total or math.inf)
            self._bar.set_postfix(ledger.counts(), refresh=False)
            self._bar.update(0)

    def close(self) -> None:
        if self._bar is not None:
            self._bar.close()
