"""Calibrating SUMO to the operator's travel times.

The operator expects a drive to take ``factor(t) * free-flow time + leg overhead``
(:mod:`prebook_sumo.network.oracle`). SUMO's fleet is slowed by a vehicle speed factor; with
traffic lights, turns and accelerations SUMO's times are not simply ``free-flow /
speed factor``, so the speed factor for a travel-time factor ``f`` is *measured*: probe
drives of random trips at a grid of speed factors (one SUMO run), and for each ``f`` the
speed factor at which the median of (SUMO time / expected time) is 1, interpolated on
the grid. The result is cached next to the net, keyed by what it depends on.
"""

from __future__ import annotations

import hashlib
import json
import logging
import math
import os
import random
import statistics
import tempfile
from collections.abc import Sequence
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np

from prebook_sumo.model import Position
from prebook_sumo.network.oracle import SumoNetwork
from prebook_sumo.sumo.probe import ProbeTrip, probe_travel_times

log = logging.getLogger(__name__)

SPEED_GRID = (0.25, 0.3, 0.35, 0.4, 0.45, 0.5, 0.6, 0.7, 0.85, 1.0, 1.15, 1.3, 1.6, 2.0)
N_TRIPS = 40
MIN_TRIP_M = 600.0


@dataclass(frozen=True)
class SpeedCalibration:
    """Speed factor per travel-time factor (both sorted by factor)."""

    factors: tuple[float, ...]
    speed_factors: tuple[float, ...]
    median_ratio_after: tuple[float, ...]  # SUMO / expected at the chosen speed factor (≈ 1)

    def speed_factor_for(self, factor: float) -> float:
        return float(np.interp(factor, self.factors, self.speed_factors))


def fit_speed_factors(
    factors: Sequence[float],
    grid: Sequence[float],
    realized: dict[float, list[float | None]],
    free_flow: Sequence[float],
    leg_overhead: float,
) -> SpeedCalibration:
    """For each travel-time factor the speed factor with median(SUMO / expected) = 1.

    ``realized[s][k]``: SUMO's time of trip k at speed factor s; ``free_flow[k]``: the
    oracle's free-flow time of trip k. Pure, so it is tested without SUMO.
    """
    grid = sorted(grid)
    out_s, out_q = [], []
    fs = sorted(set(round(f, 3) for f in factors))
    for f in fs:
        q = []
        for s in grid:
            ratios = [
                r / (f * ff + leg_overhead)
                for r, ff in zip(realized[s], free_flow, strict=True)
                if r is not None
            ]
            q.append(float(statistics.median(ratios)) if ratios else math.inf)
        # q decreases with s; find q(s) = 1 by interpolation in log space
        logq = np.log(np.array(q))
        if logq[0] <= 0:  # even the slowest probe is fast enough
            s_best, q_best = grid[0], float(q[0])
        elif logq[-1] >= 0:  # even the fastest probe is too slow
            s_best, q_best = grid[-1], float(q[-1])
        else:
            k = int(np.nonzero(logq <= 0)[0][0])
            w = float(logq[k - 1] / (logq[k - 1] - logq[k]))
            s_best = math.exp(math.log(grid[k - 1]) + w * (math.log(grid[k]) - math.log(grid[k - 1])))
            q_best = 1.0
        out_s.append(s_best)
        out_q.append(q_best)
    return SpeedCalibration(tuple(fs), tuple(out_s), tuple(out_q))


def calibrate(network: SumoNetwork, *, seed: int = 7, cache: bool = True) -> SpeedCalibration:
    """Measure (or read from the cache next to the net) the speed factor of every hourly
    travel-time factor of ``network.factors``."""
    factors = sorted(set(round(f, 3) for f in network.factors.hourly))
    key = _cache_key(network, factors, seed)
    cache_file = network.net_file.with_suffix(".calibration.json")
    if cache and cache_file.is_file():
        try:
            data = json.loads(cache_file.read_text())
            if data.get("key") == key:
                c = data["calibration"]
                return SpeedCalibration(
                    tuple(c["factors"]), tuple(c["speed_factors"]), tuple(c["median_ratio_after"])
                )
        except (ValueError, KeyError):
            pass
    rng = random.Random(seed)
    trips, free = [], []
    while len(trips) < N_TRIPS:
        i, j = rng.randrange(len(network.edge_ids)), rng.randrange(len(network.edge_ids))
        li, lj = float(network.length[i]), float(network.length[j])
        if i == j or li < 20 or lj < 20:
            continue
        a = Position(network.edge_ids[i], round(li * 0.5, 2))
        b = Position(network.edge_ids[j], round(lj * 0.5, 2))
        if network.distance(a, b) < MIN_TRIP_M:
            continue
        trips.append(ProbeTrip(tuple(network.route(a, b)), a.offset, b.offset))
        free.append(network.free_flow_time(a, b))
    with tempfile.TemporaryDirectory() as tmp:
        realized = probe_travel_times(network.net_file, Path(tmp), trips, SPEED_GRID, seed=seed)
    cal = fit_speed_factors(factors, SPEED_GRID, realized, free, network.leg_overhead)
    log.info("SUMO speed calibration: %s", dict(zip(cal.factors, cal.speed_factors, strict=True)))
    if cache:
        try:  # atomic: parallel runs may calibrate the same net
            tmp_file = cache_file.with_suffix(f".{os.getpid()}.tmp")
            tmp_file.write_text(json.dumps({"key": key, "calibration": asdict(cal)}, indent=1, default=float))
            os.replace(tmp_file, cache_file)
        except OSError:
            log.warning("could not write the calibration cache %s", cache_file)
    return cal


def _cache_key(network: SumoNetwork, factors: Sequence[float], seed: int) -> str:
    h = hashlib.sha256()
    with network.net_file.open("rb") as fh:
        for chunk in iter(lambda: fh.read(1 << 20), b""):
            h.update(chunk)
    h.update(json.dumps([list(factors), network.leg_overhead, list(SPEED_GRID), N_TRIPS, seed, 1]).encode())
    return h.hexdigest()
