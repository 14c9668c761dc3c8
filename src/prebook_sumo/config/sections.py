"""The configuration's schema: one frozen dataclass per YAML section, every key with its
default, its doc string (the README key table is generated from it) and its allowed range.

Every parameter of the seed study exists with its base value as default, so a config only
states what differs. :mod:`prebook_sumo.config.loader` reads YAML into these classes.
"""

from __future__ import annotations

import dataclasses
import typing
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Literal

from prebook_sumo.config.fields import DAY, WEEK, _f, _range
from prebook_sumo.config.planners import (
    AlonsoMoraConfig,
    FboConfig,
    ForecastConfig,
    InsertionConfig,
    LnsConfig,
)
from prebook_sumo.model import ServiceParams


@dataclass(frozen=True)
class SimulationConfig:
    start: float = _f(0.0, "simulation start [s of day]", **_range(0, WEEK))
    end: float = _f(3600.0, "simulation end [s of day]; requests after it are not loaded", **_range(0, WEEK))
    step_length: float = _f(1.0, "SUMO step length [s]", **_range(0.1, 10))
    seed: int = _f(
        42,
        "seed of the run's random choices: the fleet's start positions, SUMO, and the demand "
        "(request set, pre-booking split) unless demand.seed is set; one stream per purpose",
        **_range(0, 2**31 - 1),
    )
    drain: float = _f(
        3600.0,
        "extra simulated time after `end` in which accepted customers are still served [s]",
        **_range(0, WEEK),
    )


@dataclass(frozen=True)
class NetworkConfig:
    net_file: Path = _f(Path("../sumo_net/demo/demo.net.xml"), "SUMO .net.xml the fleet drives on")
    travel_time_factor: float = _f(
        1.0, "constant factor on free-flow travel times (ignored if factors_file is set)", **_range(0.1, 10)
    )
    factors_file: Path | None = _f(
        None, "hourly travel-time factor CSV (simulation_time, travel_time_factor)"
    )
    leg_overhead: float = _f(
        5.0,
        "seconds added to every planned drive between stops: a standing start and a stop "
        "cost SUMO's car-following model ~5-6 s (measured on the demo net, benchmarks/bench_oracle.py)",
        **_range(0, 120),
    )
    minor_link_penalty: float = _f(
        1.5, "seconds added per minor (yielding) link, as SUMO's router does", **_range(0, 60)
    )
    calibrate_sumo: bool = _f(
        True,
        "set the fleet's SUMO speed factor, per hour, to the value measured by probe drives at "
        "which SUMO's times match the planned ones (cached next to the net); travel_times=factors only",
    )
    travel_times: Literal["factors", "live", "learned"] = _f(
        "factors",
        "where the operator's online travel times come from: factors = free flow x the hourly factor "
        "(SUMO's speed calibrated to match); live = SUMO's measured edge times, smoothed (for runs "
        "with background traffic, whose congestion the factors do not know); learned = per edge and "
        "turn from the fleet's own drives (junction waits included), hourly, planned on a quantile",
    )
    learned_quantile: float = _f(
        0.9,
        "travel_times=learned: planners see this quantile of each leg's time (mean + z sd, edge "
        "variances summed along the path; z starts at the normal quantile, then is the quantile of "
        "the fleet's standardized errors on its drives) for the pick-up window and detour checks; "
        "ETAs and the direct time of the detour promise use the mean; 0.5 = plan on the mean",
        **_range(0.5, 0.999),
    )
    learned_detour_quantile: float | None = _f(
        None,
        "travel_times=learned: check the detour limit of a request answered during the day on this "
        "quantile of its direct drive instead of learned_quantile (its z follows the fleet's errors "
        "the same way): a ride alone that takes longer than its quantile breaks the detour promise whatever "
        "the planner does, while a late pick-up can still be mended; none = learned_quantile",
        **_range(0.5, 0.999),
    )
    learned_calibrate_quantile: bool = _f(
        True,
        "travel_times=learned: z of the quantile follows the learned_quantile of the fleet's "
        "standardized errors on drives planned on learned times (see learned_z_prior_errors, "
        "learned_z_update; false: z stays at learned_initial_z or the normal distribution's z)",
    )
    learned_min_drives: int = _f(
        2000,
        "travel_times=learned: edge drives of the fleet needed before the learned times replace "
        "the hourly factors (updated every live_interval); ~4 min of 200 vehicles in Manhattan: "
        "the drives that end soon after the start are the fast ones, the long red-light waits "
        "are still running",
        **_range(1, 10_000_000),
    )
    row_cache: Path | None = _f(
        None,
        "folder for the net's shortest-time rows on disk (built by the first run, ~12 bytes per "
        "pair of edges: 1.7 GB for Manhattan), read by every later run on the same net; none: "
        "each run computes the rows it needs",
    )
    learned_warm_start: Path | None = _f(
        None,
        "travel_times=learned: the learned_times.npz an earlier run on the same net wrote into its "
        "output folder; its drives (per hour, per edge and turn) and its calibrated z are known from "
        "the start, so no warm-up on the hourly factors (learned_min_drives counts them)",
    )
    learned_warm_start_z: Literal["saved", "own"] = _f(
        "saved",
        "travel_times=learned with learned_warm_start: saved = the earlier run's standardized "
        "errors stay in the window that sets z (its z carries on); own = z from this run's own "
        "drives only, once 50 of them are done (until then the learned_quantile of the saved errors), "
        "while the saved sums still warm the edge means and variances: for an earlier run under "
        "other traffic (another hour, a lighter background)",
    )
    learned_z_drives: Literal["driving", "all"] = _f(
        "all",
        "travel_times=learned: the drives whose standardized errors set z. driving = only drives "
        "planned while the vehicle was driving (a new plan en route) whose next stop did not change "
        "until it got there: ~40-140 an hour of 200 vehicles, so z moves by +-0.4 from run to run; "
        "all = also every stop-to-stop drive, planned (mean and sd of the leg) when the vehicle "
        "pulls out of a stop, against its realized arrival: ~10x as many, z within minutes of "
        "the first learned times, and a warm start needs no saved errors",
    )
    learned_z_update: Literal["batch", "oracle"] = _f(
        "oracle",
        "travel_times=learned: when z is recalibrated from the fleet's errors. batch = at every "
        "operator batch once learned times are in use (z only scales the spread added to a leg's "
        "mean: no rows are recomputed, so this costs nothing); oracle = only with the edge times "
        "every live_interval (the default: batch changed neither the broken promises nor the served "
        "count of the Manhattan morning peak measurably, benchmarks/results/learned_warm_start.md)",
    )
    learned_initial_z: float | None = _f(
        None,
        "travel_times=learned: z of the quantile until the fleet's own errors calibrate it; none = "
        "the normal distribution's z of learned_quantile (1.28 for 0.9; the Manhattan morning peak "
        "with signals calibrates to ~1.9-2.2). A warm start with learned_warm_start_z own and >= 50 "
        "saved errors starts at their z instead",
        **_range(0, 6),
    )
    learned_z_prior_errors: int = _f(
        0,
        "travel_times=learned: 0 = z stays at its starting z until 50 drives planned on learned times "
        "are done, then is the learned_quantile of their standardized errors; k > 0 = from the first "
        "error on, that quantile shrunk towards the starting z as if k errors had sat there (weight "
        "k / (n + k) of n errors in the 500-error window)",
        **_range(0, 10_000),
    )
    live_interval: float = _f(
        300.0,
        "travel_times=live or learned: seconds between updates of the operator's edge times",
        **_range(1, WEEK),
    )
    live_smoothing: float = _f(
        0.3,
        "travel_times=live: weight of the newest sample (taken every operator.delta_t) in the "
        "exponential smoothing of each edge's time",
        **_range(0, 1, lo_open=True),
    )
    live_correction: bool = _f(
        True,
        "travel_times=live: multiply the live times by the median ratio of realized to planned "
        "time of the fleet's recent legs (what snapshots miss, e.g. red lights on empty edges)",
    )
    signal_timed_etas: bool = _f(
        False,
        "travel_times=learned: time the ETAs (each stop's planned arrival in vehicle_stops.csv and "
        "the ETA error) through "
        "the net's fixed-time signal plans: the oracle's route at each edge's running speed, waiting "
        "at each red light for green (+4 s), plus leg_overhead; the planners, the promises and the "
        "learned z keep the network's own times, so decisions do not change. Manhattan morning peak, "
        "coordinated signals: |abs| median 10.6 -> 4.6 % of the stop-to-stop drives "
        "(benchmarks/results/ride_delays.md); on a net without signals the same as running speeds",
    )


@dataclass(frozen=True)
class FleetConfig:
    size: int = _f(20, "number of vehicles", **_range(1, 100_000))
    capacity: int = _f(4, "seats per vehicle", **_range(1, 20))


@dataclass(frozen=True)
class SyntheticDemandConfig:
    requests_per_hour: float = _f(240.0, "mean request rate of the synthetic generator", **_range(0, 1e6))
    min_direct_distance: float = _f(400.0, "shortest trip the generator emits [m]", **_range(0, 1e6))


@dataclass(frozen=True)
class DemandConfig:
    source: Literal["synthetic", "file"] = _f("synthetic", "synthetic generator or a request CSV")
    file: Path | None = _f(None, "request CSV (see README, 'Request file'); needed when source=file")
    prebooking_share: float = _f(
        0.0,
        "share of requests that are pre-booked (seeded by the demand seed; the pre-booked set of a "
        "larger share contains that of a smaller one)",
        **_range(0, 1),
    )
    seed: int | None = _f(
        None,
        "seed of the request set (the synthetic draw, or the sub-sample of demand.file) and of the "
        "pre-booking split; none = simulation.seed. A study varies request sets per seed with "
        "`seed_keys: [simulation.seed, demand.seed]`",
        **_range(0, 2**31 - 1),
    )
    sample_share: float = _f(
        1.0,
        "share of the requests kept, a sub-sample drawn by the demand seed before the simulated "
        "window is applied (e.g. 0.1 of a whole day's trips: one of the seed study's 10 % request sets)",
        **_range(0, 1, lo_open=True),
    )
    prebooking_lead: Literal["day_before", "uniform", "lognormal", "file"] = _f(
        "day_before",
        "when a pre-booking is made: day_before = known before the run (request time 0, planned "
        "offline at the start); uniform / lognormal = a lead time drawn per request between "
        "prebooking_lead_min and prebooking_lead_max before its earliest pick-up (by its own stream "
        "of the demand seed; lognormal: median = their geometric mean, +-2 sigma = the bounds, "
        "clipped to them); file = the request_time column of demand.file (needs "
        "prebooking_share: 0). A pre-booking made after simulation.start is answered in the batch "
        "it arrives in",
    )
    prebooking_lead_min: float = _f(
        900.0, "shortest lead time of prebooking_lead uniform / lognormal [s]", **_range(0, WEEK)
    )
    prebooking_lead_max: float = _f(
        43_200.0,
        "longest lead time of prebooking_lead uniform / lognormal [s]; >= prebooking_lead_min",
        **_range(0, WEEK),
    )
    synthetic: SyntheticDemandConfig = field(default_factory=SyntheticDemandConfig)


@dataclass(frozen=True)
class BackgroundConfig:
    file: Path | None = _f(
        None,
        "private-car trips that share the streets with the fleet, routed by SUMO: a request CSV "
        "(one car per row from origin to destination, departing at earliest_pickup; `prebook-sumo "
        "demand` writes one) or a SUMO route/trip XML; none = no background traffic",
    )
    scale: float = _f(
        1.0,
        "demand factor on the background trips (SUMO --scale: seeded dropping or duplicating)",
        **_range(0, 100),
    )
    hourly_scale_file: Path | None = _f(
        None,
        "CSV with columns hour (0-23) and scale: a factor per hour of departure on the trips of a "
        "request-CSV background (seeded thinning and duplicating, on top of scale), e.g. to make its "
        "time loss follow the hourly TLC factor; `python -m prebook_sumo.data.background_scale RUN_DIR` "
        "proposes one from a run",
    )
    warmup: float = _f(
        0.0,
        "with background.file: SUMO starts this long before simulation.start with the background "
        "alone (its trips departing from start - warmup on), so that the fleet meets streets as full "
        "as the hour's and not empty ones; SUMO's per-edge outputs begin at simulation.start, and the "
        "background's trip statistics count cars departing from then on [s]; <= simulation.start",
        **_range(0, DAY),
    )


@dataclass(frozen=True)
class ServiceConfig:
    max_wait: float = _f(360.0, "latest pick-up = earliest pick-up + max_wait [s]", **_range(0, DAY))
    max_detour: float = _f(0.40, "ride time <= (1 + max_detour) * direct time (+ boarding)", **_range(0, 100))
    boarding_time: float = _f(30.0, "time a stop takes to board or alight [s]", **_range(0, 3600))
    c_dis: float = _f(0.25, "distance cost [€/km]", **_range(0, 1e6))
    c_vot: float = _f(16.2, "value of time [€/h] on drop-off - earliest pick-up", **_range(0, 1e6))
    penalty: float = _f(10_000.0, "reward P per served request [€]", **_range(0, 1e9))
    planning_buffer: float = _f(
        10.0,
        "slack [s] the planner keeps on every promise (latest pick-up, ride time) so that "
        "SUMO's travel-time noise does not break them",
        **_range(0, 3600),
    )


@dataclass(frozen=True)
class OperatorConfig:
    online: Literal["alonso_mora", "insertion"] = _f("alonso_mora", "online assignment method")
    prebooking: Literal["fbo", "insertion", "lns"] = _f(
        "fbo", "offline pre-booking planner (lns: a large-neighbourhood search on top of I or FBO)"
    )
    repositioning: bool = _f(False, "reactive repositioning of idle vehicles")
    delta_t: float = _f(
        60.0,
        "Δt: time between operator batches [s]; at most the simulated window",
        **_range(0, DAY, lo_open=True),
    )
    t_short: float = _f(720.0, "T_short: pre-bookings this close are reassignable [s]", **_range(0, WEEK))
    t_rev: float = _f(
        720.0, "T_rev: pre-booked stops this close are revealed [s]; >= t_short", **_range(0, WEEK)
    )
    t_repo: float = _f(
        3600.0, "T_repo: slack a pre-booked vehicle needs to be repositioned [s]", **_range(0, WEEK)
    )
    repositioning_period: float = _f(
        600.0, "time between repositioning rounds [s]", **_range(0, WEEK, lo_open=True)
    )
    reoptimization_period: float = _f(
        3600.0,
        "dynamic pre-booking: seconds between re-optimizations of the not-yet-revealed part of the "
        "day's plan by the configured prebooking planner, run only when pre-bookings made during the "
        "day were inserted into it since the last one (kept only if it serves every accepted request "
        "at a lower objective); 0 = never",
        **_range(0, WEEK),
    )
    offline_travel_times: Literal["hourly", "constant"] = _f(
        "hourly",
        "travel times the day-before pre-booking plan is made on: hourly = the run's time-of-day "
        "factors (network.factors_file), as SUMO and the online operator see them; constant = one "
        "factor all day (offline_travel_time_factor, default the day's mean of the hourly factors). "
        "SUMO's speeds, the online operator and pre-bookings made during the day keep the hourly "
        "times either way, so constant measures what time-of-day offline planning buys",
    )
    offline_travel_time_factor: float | None = _f(
        None,
        "offline_travel_times=constant: the factor on free-flow times the pre-booking plan uses all "
        "day; none = the day's mean of the hourly factors",
        **_range(0.1, 10),
    )
    alonso_mora: AlonsoMoraConfig = field(default_factory=AlonsoMoraConfig)
    fbo: FboConfig = field(default_factory=FboConfig)
    insertion: InsertionConfig = field(default_factory=InsertionConfig)
    lns: LnsConfig = field(default_factory=LnsConfig)
    forecast: ForecastConfig = field(default_factory=ForecastConfig)


@dataclass(frozen=True)
class OutputConfig:
    dir: Path = _f(Path("../output/demo"), "run output folder")
    edgedata_period: float = _f(900.0, "aggregation period of SUMO edgeData [s]", **_range(1, WEEK))
    fcd_period: float = _f(
        0.0,
        "period of the fleet-only FCD output fcd_fleet.xml.gz (positions for the report's animated "
        "fleet map; lon/lat on geo-referenced nets) [s]; 0 = off",
        **_range(0, WEEK),
    )
    table_format: Literal["csv", "parquet"] = _f(
        "csv",
        "parquet: also write requests.parquet and vehicle_stops.parquet (typed; lon/lat columns on "
        "geo-referenced nets) next to the CSV files",
    )
    progress: bool = _f(True, "show a progress bar over simulated time")
    checkpoint_every: float = _f(
        0.0,
        "save a checkpoint (SUMO's state and the operator's) into the run folder's checkpoint/ every "
        "this many simulated seconds, from which `prebook-sumo resume RUN_DIR` continues a stopped "
        "run [s]; 0 = off",
        **_range(0, WEEK),
    )


EMISSION_CLASS = r"(HBEFA2|HBEFA3|HBEFA4|PHEMlight|PHEMlight5)/[A-Za-z0-9_.-]+|Energy(/default)?|MMPEVEM|Zero"
_EMISSION_CLASS_DOC = (
    "give a SUMO emissionClass such as HBEFA4/PC_petrol_Euro-6ab, HBEFA4/PC_diesel_Euro-6ab or "
    "HBEFA4/PC_BEV (see SUMO's HBEFA4 class table)"
)


@dataclass(frozen=True)
class EmissionsConfig:
    enabled: bool = _f(
        False,
        "SUMO's emission model on every vehicle: per-edge emissions of all vehicles and of the fleet "
        "(edgedata_emissions*.xml.gz) and hourly CO2/NOx totals with the fleet's share in kpis.json",
    )
    fleet_class: str = _f(
        "HBEFA4/PC_petrol_Euro-6ab",
        "SUMO emissionClass of the fleet, e.g. HBEFA4/PC_BEV for a battery-electric taxi",
        pattern=EMISSION_CLASS,
        pattern_doc=_EMISSION_CLASS_DOC,
    )
    background_class: str = _f(
        "HBEFA4/PC_petrol_Euro-4",
        "SUMO emissionClass of the background cars (CSV background; a route XML keeps its own vTypes)",
        pattern=EMISSION_CLASS,
        pattern_doc=_EMISSION_CLASS_DOC,
    )


@dataclass(frozen=True)
class Config:
    simulation: SimulationConfig = field(default_factory=SimulationConfig)
    network: NetworkConfig = field(default_factory=NetworkConfig)
    fleet: FleetConfig = field(default_factory=FleetConfig)
    demand: DemandConfig = field(default_factory=DemandConfig)
    background: BackgroundConfig = field(default_factory=BackgroundConfig)
    service: ServiceConfig = field(default_factory=ServiceConfig)
    operator: OperatorConfig = field(default_factory=OperatorConfig)
    output: OutputConfig = field(default_factory=OutputConfig)
    emissions: EmissionsConfig = field(default_factory=EmissionsConfig)
    source: str = field(default="<defaults>", metadata={"internal": True})

    @property
    def service_params(self) -> ServiceParams:
        s = self.service
        return ServiceParams(
            max_wait=s.max_wait,
            max_detour=s.max_detour,
            capacity=self.fleet.capacity,
            boarding_time=s.boarding_time,
            c_dis_per_km=s.c_dis,
            c_vot_per_h=s.c_vot,
            penalty=s.penalty,
            planning_buffer=s.planning_buffer,
        )


def config_to_dict(cfg: Config) -> dict[str, Any]:
    """Plain data of a config (paths as strings), e.g. for the resolved config output."""

    def conv(obj: Any) -> Any:
        if dataclasses.is_dataclass(obj):
            return {
                f.name: conv(getattr(obj, f.name))
                for f in dataclasses.fields(obj)
                if not f.metadata.get("internal")
            }
        if isinstance(obj, Path):
            return str(obj)
        return obj

    return conv(cfg)


def describe_keys() -> list[tuple[str, str, str]]:
    """(dotted key, default, description) of every config key, for the README and --help."""
    out: list[tuple[str, str, str]] = []

    def walk(cls: type, prefix: str) -> None:
        hints = typing.get_type_hints(cls)
        for f in dataclasses.fields(cls):
            if f.metadata.get("internal"):
                continue
            if dataclasses.is_dataclass(hints[f.name]):
                walk(hints[f.name], f"{prefix}{f.name}.")
            else:
                out.append((f"{prefix}{f.name}", str(f.default), f.metadata.get("doc", "")))

    walk(Config, "")
    return out
