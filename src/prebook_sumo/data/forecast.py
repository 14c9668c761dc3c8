"""An on-demand forecast for offline planning: *ghost requests* sampled from other days.

The forecast is never the simulated day's own requests: it is a request file of another
day (e.g. ``prebook-sumo demand --empirical ../shared/data/nyc_tlc/trips_sample_2019-03.csv
--seed 7``, another draw from the month's empirical hour x pick-up zone x drop-off zone
distribution that also generated the simulated day), or, for synthetic demand, the same
generator with a seed of its own. Ghosts are a seeded random sample of its trips in the
simulated window, ``ghost_share`` per on-demand customer the forecast expects there.
"""

from __future__ import annotations

import random
from collections.abc import Sequence
from dataclasses import replace

from prebook_sumo.config import Config
from prebook_sumo.data.demand import read_requests, synthetic_requests
from prebook_sumo.errors import ConfigError
from prebook_sumo.model import Request, RequestKind
from prebook_sumo.network.oracle import NetworkOracle, SumoNetwork

GHOST_PREFIX = "ghost:"
"""Ghost ids start with this (a real request with such an id is refused by the planner)."""


def is_ghost(request_id: str) -> bool:
    return request_id.startswith(GHOST_PREFIX)


def forecast_trips(cfg: Config, network: SumoNetwork, rng: random.Random) -> list[Request]:
    """The forecast's trips in the simulated window: ``operator.forecast.file``'s rows, or
    a synthetic day drawn from ``rng`` (same generator and rate as the simulated one)."""
    sim, fc = cfg.simulation, cfg.operator.forecast
    if fc.file is not None:
        lengths = {e: float(network.length[i]) for i, e in enumerate(network.edge_ids)}
        loaded = read_requests(fc.file, edge_lengths=lengths)
        return [r for r in loaded if sim.start <= r.earliest_pickup < sim.end]
    if cfg.demand.source != "synthetic":
        raise ConfigError(
            "operator.forecast.method = ghosts with demand.source = file needs operator.forecast.file"
        )
    syn = cfg.demand.synthetic
    return synthetic_requests(
        network.edge_ids,
        network.length.tolist(),
        network.distance,
        start=sim.start,
        end=sim.end,
        rate_per_hour=syn.requests_per_hour,
        min_direct_distance=syn.min_direct_distance,
        rng=rng,
    )


def sample_ghosts(forecast: Sequence[Request], n: int, rng: random.Random) -> list[Request]:
    """``n`` of the forecast's trips (seeded, in time order) as on-demand ghosts with ids
    ``ghost:<k>`` (request time = earliest pick-up: a ghost is an on-demand customer)."""
    n = min(n, len(forecast))
    chosen = sorted(rng.sample(range(len(forecast)), n))
    picked = sorted((forecast[i] for i in chosen), key=lambda r: (r.earliest_pickup, r.id))
    return [
        replace(r, id=f"{GHOST_PREFIX}{k:06d}", kind=RequestKind.ON_DEMAND, request_time=r.earliest_pickup)
        for k, r in enumerate(picked)
    ]


def ghost_requests(cfg: Config, oracle: NetworkOracle) -> list[Request]:
    """The ghosts of a run: ``ghost_share x (1 - prebooking_share) x sample_share x`` the
    forecast's trips in the window, drawn with ``operator.forecast.seed``."""
    if not isinstance(oracle, SumoNetwork):
        raise TypeError("ghosts from the config need the SUMO network oracle (edge ids and lengths)")
    fc, dem = cfg.operator.forecast, cfg.demand
    rng = random.Random(fc.seed)
    forecast = forecast_trips(cfg, oracle, rng)
    expected = len(forecast) * (1.0 - dem.prebooking_share) * dem.sample_share
    return sample_ghosts(forecast, round(fc.ghost_share * expected), rng)
