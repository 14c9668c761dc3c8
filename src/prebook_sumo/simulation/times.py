"""How the operator's travel times follow SUMO during a run, chosen once per run.

* :class:`FactorTimes` (``network.travel_times: factor``): the oracle keeps its hourly
  travel-time factors; SUMO's fleet follows them through a calibrated speed factor set
  every hour (none without calibration).
* :class:`LiveTimes` (``network.travel_times: live``): SUMO's edge times are sampled at
  every batch, smoothed, and handed to the oracle every ``network.live_interval``, with an
  optional correction learnt from the fleet's own drives (see
  :mod:`prebook_sumo.network.live_times`).

The loop calls the same three hooks on either: :meth:`hour` when a new hour starts,
:meth:`batch` before each operator batch, :meth:`leg` when a stop is reached.
"""

from __future__ import annotations

import time
from collections import deque
from collections.abc import Collection, Iterable
from dataclasses import replace
from pathlib import Path
from statistics import NormalDist
from typing import Any, Protocol

import numpy as np

from prebook_sumo.config import Config
from prebook_sumo.model import VehicleId
from prebook_sumo.network.calibration import SpeedCalibration
from prebook_sumo.network.learned_times import (
    LEARNED_FILE,
    LearnedTimes,
    TraversalTracker,
    load_learned,
    net_fingerprint,
    save_learned,
)
from prebook_sumo.network.live_times import EdgeTimeSmoother, EtaCorrector
from prebook_sumo.network.oracle import SumoNetwork
from prebook_sumo.network.quantile_z import QUANTILE_MIN_LEGS, QUANTILE_WINDOW, ZRule, calibrated_z
from prebook_sumo.sumo import SumoSession


class TimesUpdater(Protocol):
    sumo_seconds: float
    updates: int  # how often the oracle got new edge times (0: still on the hourly factors)

    def hour(self, t: float, session: SumoSession, fleet: Iterable[VehicleId]) -> None: ...

    def batch(self, t: float, session: SumoSession) -> None: ...

    def step(self, t: float, session: SumoSession, fleet: Collection[VehicleId]) -> None: ...

    @property
    def learns_legs(self) -> bool: ...

    @property
    def learns_departures(self) -> bool:
        """Whether the drive planned when a vehicle pulls out of a stop is a leg too."""
        ...

    def leg(self, plan_time: float, planned: float, arrival: float, sd: float = 0.0) -> None: ...

    def kpis(self) -> dict[str, Any]: ...

    def save(self, output_dir: Path) -> None:
        """Write what a later run can start from (learned times only)."""


class FactorTimes:
    """Hourly factors in the oracle; SUMO's fleet slowed to match them (if calibrated)."""

    def __init__(self, network: SumoNetwork, calibration: SpeedCalibration | None) -> None:
        self.network = network
        self.calibration = calibration
        self.sumo_seconds = 0.0
        self.updates = 0

    def hour(self, t: float, session: SumoSession, fleet: Iterable[VehicleId]) -> None:
        if self.calibration is None:
            return
        s = self.calibration.speed_factor_for(self.network.factors.at(t))
        # every fleet vehicle, not just those on a lane: a vehicle pulling out of a
        # parking stop is missing from SUMO's vehicle list but must get the factor too
        for vid in fleet:
            session.set_speed_factor(vid, s)

    def batch(self, t: float, session: SumoSession) -> None:
        return None

    def step(self, t: float, session: SumoSession, fleet: Collection[VehicleId]) -> None:
        return None

    @property
    def learns_legs(self) -> bool:
        return False

    @property
    def learns_departures(self) -> bool:
        return False

    def leg(self, plan_time: float, planned: float, arrival: float, sd: float = 0.0) -> None:
        return None

    def kpis(self) -> dict[str, Any]:
        return {}

    def save(self, output_dir: Path) -> None:
        return None


class LiveTimes:
    """SUMO's smoothed edge times in the oracle, updated every ``live_interval``."""

    def __init__(self, cfg: Config, network: SumoNetwork) -> None:
        self.network = network
        self.interval = cfg.network.live_interval
        self.smoothing = cfg.network.live_smoothing
        self.smoother = EdgeTimeSmoother(network.free_time, cfg.network.live_smoothing)
        self.corrector = EtaCorrector() if cfg.network.live_correction else None
        self.next_update: float | None = None  # the first batch, after the pre-booking plan
        self.updates = 0
        self.factor = 1.0
        self.sumo_seconds = 0.0

    def hour(self, t: float, session: SumoSession, fleet: Iterable[VehicleId]) -> None:
        return None

    def step(self, t: float, session: SumoSession, fleet: Collection[VehicleId]) -> None:
        return None

    def batch(self, t: float, session: SumoSession) -> None:
        """Sample SUMO's edge times; hand the smoothed times to the oracle when due."""
        s0 = time.perf_counter()
        sample = session.edge_travel_times(self.network.edge_ids)
        self.sumo_seconds += time.perf_counter() - s0
        self.smoother.add(np.asarray(sample))
        if self.next_update is None:
            self.next_update = t
        if t < self.next_update:
            return
        if self.corrector is not None:
            self.factor = self.corrector.update(t)
        self.network.set_live_edge_times(self.smoother.value, self.factor)
        self.updates += 1
        self.next_update += self.interval

    @property
    def learns_legs(self) -> bool:
        """Drives planned on live times teach the correction (not the pre-booking plan)."""
        return self.corrector is not None and self.updates > 0

    @property
    def learns_departures(self) -> bool:
        """The correction keeps learning from drives re-planned en route only."""
        return False

    def leg(self, plan_time: float, planned: float, arrival: float, sd: float = 0.0) -> None:
        if self.corrector is not None:
            self.corrector.add(plan_time, planned, arrival)

    def kpis(self) -> dict[str, Any]:
        return {
            "live_travel_times": {
                "updates": self.updates,
                "samples": self.smoother.samples,
                "interval_s": self.interval,
                "smoothing": self.smoothing,
                "final_slowdown_over_free_flow": self.smoother.slowdown(),
                "correction": self.corrector is not None,
                "final_correction_factor": self.factor,
                "correction_legs": self.corrector.legs if self.corrector else 0,
            }
        }

    def save(self, output_dir: Path) -> None:
        return None


MIN_LEG_SD = 1.0  # s: drives with less spread (all on free roads) say nothing about it


class LearnedTimesUpdater:
    """Edge and turn times learnt from the fleet's drives (:mod:`prebook_sumo.network.learned_times`),
    in the oracle every ``live_interval`` once ``learned_min_drives`` drives are known
    (until then the hourly factors, as for the pre-booking plan).

    The planners see mean + z sd of each leg. z starts at ``learned_initial_z`` (none: the
    normal distribution's z of ``learned_quantile``) and, with ``learned_calibrate_quantile``,
    follows the ``learned_quantile`` of the fleet's standardized errors ((realized - planned)
    / sd) by the rule of :mod:`prebook_sumo.network.quantile_z`: the quantile then holds for
    the fleet's real drives even where edge times are not independent or not normal (signals
    in a green wave). A warm start's saved errors join that window
    (``learned_warm_start_z: saved``) or only give the starting z until the run has its own
    (``own``: z then follows this run's traffic, not the earlier run's).

    When z changes (``learned_z_update``): ``batch`` = at every operator batch once learned
    times are in use, ``oracle`` = only with the edge times every ``live_interval``. z only
    scales the spread the oracle adds to a leg's mean when asked (no shortest-path rows
    depend on it), so a z-only update costs nothing; at 300-s updates a cold start planned
    ~10 min on the normal z while the errors that would have widened it were already in.

    Which drives are errors (``learned_z_drives``): a drive re-planned en route whose next
    stop stayed the same until it got there is rare (a few dozen an hour of 200 vehicles, so
    z was a noisy quantile of a heavy tail); with ``all`` every stop-to-stop drive also
    counts, planned at the moment the vehicle pulls out of its stop (see
    :func:`prebook_sumo.simulation.service.departure_leg`): about ten times as many.
    """

    def __init__(self, cfg: Config, network: SumoNetwork) -> None:
        self.network = network
        self.interval = cfg.network.live_interval
        self.min_drives = cfg.network.learned_min_drives
        self.quantile = cfg.network.learned_quantile
        self.rule = ZRule.of(
            self.quantile, cfg.network.learned_initial_z, cfg.network.learned_z_prior_errors,
            cfg.network.learned_calibrate_quantile,
        )  # fmt: skip
        self.z = self.rule.start
        # learned_detour_quantile: the detour limit's own z, from the same errors (its start
        # is the planners' start shifted as the normal quantiles are)
        self.detour_rule: ZRule | None = None
        q_d = cfg.network.learned_detour_quantile
        if q_d is not None:
            shift = NormalDist().inv_cdf(q_d) - NormalDist().inv_cdf(self.quantile)
            self.detour_rule = replace(self.rule, quantile=q_d, start=max(0.0, self.rule.start + shift))
        self.detour_z = self.detour_rule.start if self.detour_rule else 0.0
        self.z_every_batch = cfg.network.learned_z_update == "batch"
        self.z_drives = cfg.network.learned_z_drives
        self.z_calibrated_at: float | None = None  # when z first came from the fleet's errors
        self.z_batch_changes = 0  # z-only updates between the oracle updates
        self.legs_seen = 0  # standardized errors added since the start (window or not)
        self.prior_factors = network.factors
        self.tracker = TraversalTracker(network.index)
        self.model = LearnedTimes(
            network.free_time, network.speed, network.edge_to_signal, network.arc_of,
            network.arc_fixed, network.arc_src,
        )  # fmt: skip
        self.next_update: float | None = None
        self.updates = 0
        self.classes: dict[str, dict[str, float]] = {}
        self.sumo_seconds = 0.0
        # realized minus planned time of the fleet's drives to their next stop, in units of
        # the sd the oracle gave them: their q-quantile is the z that makes a quantile hold
        self.residuals: deque[float] = deque(maxlen=QUANTILE_WINDOW)
        # learned_warm_start_z own: the saved errors, kept out of the window (and saved again)
        self.carried: list[float] = []
        self.z_history: list[list[float]] = []  # [t, z] at each update, for the KPIs
        self.fingerprint = net_fingerprint(network.edge_ids, network.arc_src)
        self.warm_drives = 0
        if cfg.network.learned_warm_start is not None:
            saved = load_learned(cfg.network.learned_warm_start, self.model, self.fingerprint)
            self.warm_drives = self.model.drives
            if cfg.network.learned_warm_start_z == "own":
                self.carried = saved[-QUANTILE_WINDOW:]
                if self.rule.calibrate and len(self.carried) >= QUANTILE_MIN_LEGS:
                    # the saved errors' z is this run's start (and the prior it shrinks to)
                    self.rule = replace(self.rule, start=calibrated_z(self.carried, self.quantile))
                    self.z = self.rule.start
                    if self.detour_rule is not None:
                        q_d = self.detour_rule.quantile
                        self.detour_rule = replace(self.detour_rule, start=calibrated_z(self.carried, q_d))
                        self.detour_z = self.detour_rule.start
            else:
                self.residuals.extend(saved)

    def hour(self, t: float, session: SumoSession, fleet: Iterable[VehicleId]) -> None:
        return None

    def step(self, t: float, session: SumoSession, fleet: Collection[VehicleId]) -> None:
        s0 = time.perf_counter()
        roads = session.fleet_roads(fleet)
        stopped = session.stops_started()
        self.sumo_seconds += time.perf_counter() - s0
        for drive in self.tracker.step(t, roads, stopped):
            self.model.add(drive)

    def batch(self, t: float, session: SumoSession) -> None:
        if self.next_update is None:
            self.next_update = t
        if t < self.next_update or self.model.drives < self.min_drives:
            if self.z_every_batch and self.updates > 0:
                self._recalibrate(t)
                if self.network.z != self.z:
                    self.network.set_quantile_z(self.z)
                    self.z_batch_changes += 1
                self.network.set_detour_z(self.detour_z)
            return
        est = self.model.estimate(t, self.prior_factors.at(t))
        self._recalibrate(t)
        self.network.set_learned_edge_times(est.mean, est.var, est.turn_extra, self.z, est.wait)
        self.network.set_detour_z(self.detour_z)
        self.z_history.append([t, round(self.z, 4)])
        self.classes = est.classes
        self.updates += 1
        self.next_update = t + self.interval

    @property
    def learns_legs(self) -> bool:
        """Drives planned on learned times teach the width of the quantile."""
        return self.updates > 0

    @property
    def learns_departures(self) -> bool:
        """With ``learned_z_drives: all``, so do the drives planned at departure from a stop."""
        return self.updates > 0 and self.z_drives == "all"

    def leg(self, plan_time: float, planned: float, arrival: float, sd: float = 0.0) -> None:
        if sd > MIN_LEG_SD and arrival >= plan_time:
            self.residuals.append((arrival - planned) / sd)
            self.legs_seen += 1

    def _recalibrate(self, t: float) -> None:
        """z of the errors in the window now (the starting z until the rule calibrates)."""
        self.z = self.rule.z(self.residuals)
        if self.detour_rule is not None:
            self.detour_z = self.detour_rule.z(self.residuals)
        if self.z_calibrated_at is None and self.rule.calibrated(self.residuals):
            self.z_calibrated_at = t

    def kpis(self) -> dict[str, Any]:
        return {
            "learned_travel_times": {
                "z_normal": NormalDist().inv_cdf(self.quantile),
                "z_start": self.rule.start,
                "z_prior_errors": self.rule.prior_errors,
                "z_update": "batch" if self.z_every_batch else "oracle",
                "z_calibrated_at_s": self.z_calibrated_at,
                "z_batch_changes": self.z_batch_changes,
                "quantile_legs": len(self.residuals),
                "z_drives": self.z_drives,
                "z_legs_seen": self.legs_seen,
                "updates": self.updates,
                "drives": self.model.drives,
                "interval_s": self.interval,
                "quantile": self.quantile,
                "z": self.z,
                "classes_at_last_update": self.classes,
                "warm_start_drives": self.warm_drives,
                "warm_start_errors_carried": len(self.carried),
                "z_at_updates": self.z_history,
                "detour_quantile": self.detour_rule.quantile if self.detour_rule else None,
                "detour_z": self.detour_z if self.detour_rule else None,
            }
        }

    def save(self, output_dir: Path) -> None:
        errors = [*self.carried, *self.residuals][-QUANTILE_WINDOW:]
        save_learned(output_dir / LEARNED_FILE, self.model, self.fingerprint, errors)


def times_updater(cfg: Config, network: SumoNetwork, calibration: SpeedCalibration | None) -> TimesUpdater:
    """The updater of ``network.travel_times``."""
    if cfg.network.travel_times == "live":
        return LiveTimes(cfg, network)
    if cfg.network.travel_times == "learned":
        return LearnedTimesUpdater(cfg, network)
    return FactorTimes(network, calibration)
