"""The scenario of a run: everything decided before SUMO starts, built once.

Our co-simulation (:mod:`prebook_sumo.simulation`) and SUMO's own dispatchers
(:mod:`prebook_sumo.baseline`) must serve the *same* customers with the *same* fleet, so
both take a :class:`Scenario` instead of rebuilding it from the config (where they stayed in
step only through the order of their random draws).

Building a scenario reads files and draws random numbers, nothing else: no SUMO run, no file
written. SUMO's speed calibration (probe drives, cached next to the net) is the explicit
step :meth:`Scenario.speed_calibration`, which the run calls when it starts.

Random streams, one per purpose, each seeded on its own (:func:`stream`: a named child of
``numpy.random.SeedSequence``), so that no draw of one purpose shifts another:

* the **demand** side, from the demand seed (``demand.seed``, else ``simulation.seed``):
  ``requests`` (the synthetic draw; the sub-sample ``demand.sample_share`` of a request
  file) and ``prebooking`` (who pre-books; nested: the pre-bookers of a larger share include
  those of a smaller one) and ``prebooking_lead`` (when each pre-booking is made, for
  ``demand.prebooking_lead`` uniform / lognormal; one draw per request, so neither the share
  nor the lead model moves any other draw);
* the **supply** side, from ``simulation.seed``: ``fleet`` (the start positions; they depend
  neither on the demand nor on the pre-booking share, so two shares start from the same
  fleet) and SUMO's own ``--seed``.

A study's seeds thus vary the request set when they are written to ``demand.seed`` too
(study key ``seed_keys``), as the seed study's three sub-sampled request sets did.
"""

from __future__ import annotations

import enum
import logging
import random
from collections.abc import Mapping
from dataclasses import dataclass
from types import MappingProxyType
from typing import Any

import numpy as np

from prebook_sumo.config import Config
from prebook_sumo.data.demand import (
    read_requests,
    split_prebooked_nested,
    split_window,
    sub_sample,
    synthetic_requests,
)
from prebook_sumo.data.demand_lead import LeadModel, LeadTimes, dynamic_prebookings, with_lead_times
from prebook_sumo.errors import DemandError
from prebook_sumo.model import Position, Request, RequestId, RequestKind, TripSpec, VehicleId
from prebook_sumo.network.calibration import SpeedCalibration, calibrate
from prebook_sumo.network.factors import TravelTimeFactors, read_travel_time_factors
from prebook_sumo.network.oracle import SumoNetwork
from prebook_sumo.planning.schedule import make_trip
from prebook_sumo.sumo.background import BackgroundTrips, load_background

log = logging.getLogger(__name__)

MIN_START_EDGE = 20.0  # m: shorter edges cannot take a parked fleet vehicle safely


class Purpose(enum.IntEnum):
    """What a random stream is for; the value is its ``SeedSequence`` spawn key (never
    renumber: it would change every run's draws)."""

    REQUESTS = 0
    PREBOOKING = 1
    FLEET = 2
    PREBOOKING_LEAD = 3


def stream(seed: int, purpose: Purpose) -> random.Random:
    """The seeded stream of one purpose: ``SeedSequence(seed).spawn(...)[purpose]``, i.e.
    a child sequence independent of every other purpose's."""
    child = np.random.SeedSequence(seed, spawn_key=(int(purpose),))
    words = child.generate_state(4, dtype=np.uint64)
    return random.Random(int.from_bytes(words.tobytes(), "little"))


def demand_seed(cfg: Config) -> int:
    """The seed of the demand side: ``demand.seed``, else ``simulation.seed``."""
    return cfg.demand.seed if cfg.demand.seed is not None else cfg.simulation.seed


@dataclass(frozen=True)
class DemandSummary:
    """How the run's requests came about, for ``kpis.json`` (section ``demand``): nothing
    the file held goes missing unseen (requests outside the simulated window are counted)."""

    source: str
    seed: int
    loaded: int  # requests read from the file (or drawn by the generator)
    sample_share: float
    sampled: int  # kept by the sub-sample
    before_window: int  # sampled, earliest pick-up before simulation.start
    after_window: int  # sampled, earliest pick-up at or after simulation.end
    simulated: int
    prebooked: int
    prebooking_lead: str = LeadModel.DAY_BEFORE.value
    dynamic_prebooked: int = 0  # pre-bookings made after simulation.start

    def to_json(self) -> dict[str, Any]:
        lead = {}
        if self.prebooking_lead != LeadModel.DAY_BEFORE:
            lead = {"prebooking_lead": self.prebooking_lead, "dynamic_prebooked": self.dynamic_prebooked}
        return lead | {
            "source": self.source,
            "seed": self.seed,
            "loaded": self.loaded,
            "sample_share": self.sample_share,
            "sampled": self.sampled,
            "outside_window": {"before": self.before_window, "after": self.after_window},
            "simulated": self.simulated,
            "prebooked": self.prebooked,
        }


@dataclass(frozen=True)
class Scenario:
    """Net and oracle, customers (as trips with their promises), fleet and background.

    ``trips`` keep the order of the demand (file order, or generation order); ``fleet_ids``
    and ``start_positions`` are aligned. The oracle ``network`` is the one mutable part:
    a run with live travel times changes its edge times, so such a run needs a scenario of
    its own.
    """

    cfg: Config
    network: SumoNetwork
    trips: Mapping[RequestId, TripSpec]
    fleet_ids: tuple[VehicleId, ...]
    start_positions: tuple[Position, ...]
    background: BackgroundTrips | None
    demand: DemandSummary | None = None

    @classmethod
    def from_config(cls, cfg: Config) -> Scenario:
        network = build_network(cfg)
        requests, summary = load_demand(cfg, network)
        params = cfg.service_params
        trips = {r.id: make_trip(r, network, params) for r in requests}
        starts = initial_positions(network, cfg.fleet.size, stream(cfg.simulation.seed, Purpose.FLEET))
        fleet_ids = fleet_vehicle_ids(cfg.fleet.size)
        lengths = dict(zip(network.edge_ids, network.length.tolist(), strict=True))
        background = load_background(cfg, lengths, reserved_ids=frozenset(fleet_ids))
        return cls(cfg, network, MappingProxyType(trips), fleet_ids, tuple(starts), background, summary)

    @property
    def requests(self) -> tuple[Request, ...]:
        return tuple(t.request for t in self.trips.values())

    def speed_calibration(self, *, progress: bool = False) -> SpeedCalibration | None:
        """SUMO's speed factors for the oracle's travel-time factors (``network.calibrate_sumo``),
        measured by probe drives in SUMO on first use and cached next to the net; None when
        not wanted. Live and learned travel times come from SUMO itself: nothing to calibrate against."""
        net_cfg = self.cfg.network
        if not net_cfg.calibrate_sumo or net_cfg.travel_times != "factors":
            return None
        return calibrate(self.network, progress=progress)


def fleet_vehicle_ids(size: int) -> tuple[VehicleId, ...]:
    return tuple(f"v{k:03d}" for k in range(size))


def build_network(cfg: Config) -> SumoNetwork:
    """The oracle of a scenario: its net, travel-time factors and calibration terms."""
    factors = (
        read_travel_time_factors(cfg.network.factors_file)
        if cfg.network.factors_file is not None
        else TravelTimeFactors.constant(cfg.network.travel_time_factor)
    )
    network = SumoNetwork(
        cfg.network.net_file,
        factors,
        minor_link_penalty=cfg.network.minor_link_penalty,
        leg_overhead=cfg.network.leg_overhead,
        precompute=False if cfg.network.row_cache is not None else None,
    )
    if cfg.network.row_cache is not None:
        network.use_row_cache(cfg.network.row_cache)
    return network


def load_requests(cfg: Config, network: SumoNetwork) -> list[Request]:
    """The run's requests (see :func:`load_demand`)."""
    return load_demand(cfg, network)[0]


def load_demand(cfg: Config, network: SumoNetwork) -> tuple[list[Request], DemandSummary]:
    """The run's requests and how they came about: from ``demand.file`` or synthetic (the
    ``requests`` stream), then the sub-sample ``demand.sample_share`` (same stream), then
    those with an earliest pick-up inside the simulated window, then the pre-booked share
    (the ``prebooking`` stream). Both streams come from the demand seed."""
    sim, dem = cfg.simulation, cfg.demand
    seed = demand_seed(cfg)
    rng = stream(seed, Purpose.REQUESTS)
    if dem.source != "file":
        loaded = synthetic_requests(
            network.edge_ids,
            network.length.tolist(),
            network.distance,
            start=sim.start,
            end=sim.end,
            rate_per_hour=dem.synthetic.requests_per_hour,
            min_direct_distance=dem.synthetic.min_direct_distance,
            rng=rng,
        )
    elif dem.file is None:
        raise DemandError("demand.source is 'file' but demand.file is not set; give the request CSV")
    else:
        lengths = {e: float(network.length[i]) for i, e in enumerate(network.edge_ids)}
        loaded = read_requests(
            dem.file, edge_lengths=lengths, prebooking_times=LeadModel(dem.prebooking_lead) is LeadModel.FILE
        )
    sampled = sub_sample(loaded, dem.sample_share, rng)
    window = split_window(sampled, sim.start, sim.end)
    if window.outside:
        log.warning(
            "%s: %d of %d requests have an earliest pick-up outside [%g, %g) and are not simulated "
            "(counted in kpis.json, demand.outside_window)",
            dem.file if dem.source == "file" else "synthetic demand",
            window.outside,
            len(sampled),
            sim.start,
            sim.end,
        )
    inside = window.inside
    if dem.prebooking_share > 0:
        if any(r.kind is RequestKind.PREBOOKED for r in inside):
            raise DemandError(
                f"{dem.file} already contains pre-booked requests, and demand.prebooking_share = "
                f"{dem.prebooking_share} would split it again; set demand.prebooking_share: 0 to use "
                "the file's kinds, or use an all on-demand file"
            )
        inside = split_prebooked_nested(inside, dem.prebooking_share, stream(seed, Purpose.PREBOOKING))
    lead = LeadModel(dem.prebooking_lead)
    if lead.drawn:
        times = LeadTimes(lead, dem.prebooking_lead_min, dem.prebooking_lead_max)
        inside = with_lead_times(inside, times, stream(seed, Purpose.PREBOOKING_LEAD))
    summary = DemandSummary(
        source=dem.source,
        seed=seed,
        loaded=len(loaded),
        sample_share=dem.sample_share,
        sampled=len(sampled),
        before_window=window.before,
        after_window=window.after,
        simulated=len(inside),
        prebooked=sum(r.kind is RequestKind.PREBOOKED for r in inside),
        prebooking_lead=lead.value,
        dynamic_prebooked=dynamic_prebookings(inside, sim.start),
    )
    return inside, summary


def initial_positions(network: SumoNetwork, n: int, rng: random.Random) -> list[Position]:
    """``n`` seeded start positions, 30-70 % along a random edge (the longest edge of the
    net instead of one too short to park on)."""
    out = []
    for _ in range(n):
        i = rng.randrange(len(network.edge_ids))
        length = float(network.length[i])
        if length < MIN_START_EDGE:
            i = int(network.length.argmax())
            length = float(network.length[i])
        out.append(Position(network.edge_ids[i], round(length * rng.uniform(0.3, 0.7), 2)))
    return out
