"""Calibrating SUMO to the operator's travel times.

The operator expects a drive to take ``factor(t) * free-flow time + leg overhead``
(:mod:`prebook_sumo.network.oracle`). SUMO's fleet is slowed by a vehicle speed factor; with
traffic lights, turns and accelerations SUMO's times are not simply ``free-flow /
speed factor``, so the speed factor for a travel-time factor ``f`` is *measured*: probe
drives of random trips at a grid of speed factors (one SUMO run), and for each ``f`` the
speed factor at which the median of (SUMO time / expected time) is 1, interpolated on
the grid. The result is cached next to the net (or, where the net's folder is read-only,
as for the demo net inside an installed package, in the user's cache folder), keyed by
what it depends on (one file holds the calibrations of every key). The measurement takes
one SUMO run per grid point (~54 s on Manhattan), so it shows a progress bar.
"""

from __future__ import annotations

import contextlib
import hashlib
import json
import logging
import math
import os
import random
import statistics
import tempfile
from collections.abc import Callable, Iterator, Sequence
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

import numpy as np
from tqdm import tqdm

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


def calibrate(
    network: SumoNetwork, *, seed: int = 7, cache: bool = True, progress: bool = False
) -> SpeedCalibration:
    """Measure (or read from the cache) the speed factor of every hourly travel-time factor
    of ``network.factors``; ``progress`` shows a bar over the SUMO probe runs."""
    factors = sorted(set(round(f, 3) for f in network.factors.hourly))
    key = _cache_key(network, factors, seed)
    cache_files = _cache_files(network.net_file, key)
    for cache_file in cache_files if cache else ():
        cached = _read_cache(cache_file, key)
        if cached is not None:
            return cached

    rng = random.Random(seed)
    trips: list[ProbeTrip] = []
    free: list[float] = []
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
    log.info(
        "calibrating SUMO's speed factor on %s: %d probe runs of %d trips (once per net and factors, "
        "then cached)",
        network.net_file.name,
        len(SPEED_GRID),
        N_TRIPS,
    )
    with tempfile.TemporaryDirectory() as tmp, _progress_bar(progress) as bar:
        realized = probe_travel_times(network.net_file, Path(tmp), trips, SPEED_GRID, seed=seed, on_done=bar)
    cal = fit_speed_factors(factors, SPEED_GRID, realized, free, network.leg_overhead)
    log.info("SUMO speed calibration: %s", dict(zip(cal.factors, cal.speed_factors, strict=True)))
    if cache:
        _write_cache(cache_files, key, cal)
    return cal


@contextlib.contextmanager
def _progress_bar(show: bool) -> Iterator[Callable[[float], None]]:
    """A callback per finished probe run: a tqdm bar, or a log line at INFO."""
    if not show:
        yield lambda s: log.info("calibration probe run at speed factor %.2f done", s)
        return
    with tqdm(total=len(SPEED_GRID), unit="probe run", desc="SUMO speed calibration (once per net)") as bar:

        def advance(_speed_factor: float) -> None:
            bar.update(1)

        yield advance


def _cache_files(net_file: Path, key: str) -> tuple[Path, ...]:
    """Where the calibration of ``net_file`` is cached: next to the net, else the user's cache."""
    base = Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache") / "prebook-sumo"
    return (net_file.with_suffix(".calibration.json"), base / f"{net_file.stem}.{key[:16]}.calibration.json")


def _read_cache(cache_file: Path, key: str) -> SpeedCalibration | None:
    c = _cached_entries(cache_file).get(key)
    if c is None:
        return None
    try:
        return SpeedCalibration(
            tuple(c["factors"]), tuple(c["speed_factors"]), tuple(c["median_ratio_after"])
        )
    except (TypeError, KeyError):
        return None


def _cached_entries(cache_file: Path) -> dict[str, Any]:
    """The calibrations a cache file holds, by key. One file per net holds every key, not
    the latest only: runs of two configs with different factors on one net (e.g. hourly
    and constant) each replaced the other's entry, so every other run probed SUMO again
    (~55 s on Manhattan). Files of the older one-key layout are read too."""
    if not cache_file.is_file():
        return {}
    try:
        data = json.loads(cache_file.read_text())
    except (OSError, ValueError):
        return {}
    if not isinstance(data, dict):
        return {}
    if isinstance(data.get("calibrations"), dict):
        return data["calibrations"]
    if isinstance(data.get("key"), str) and isinstance(data.get("calibration"), dict):
        return {data["key"]: data["calibration"]}
    return {}


def _write_cache(cache_files: Sequence[Path], key: str, cal: SpeedCalibration) -> None:
    for cache_file in cache_files:
        entries = _cached_entries(cache_file) | {key: asdict(cal)}
        # "key"/"calibration": the one-key layout of older versions (they read those)
        data = {"key": key, "calibration": asdict(cal), "calibrations": entries}
        text = json.dumps(data, indent=1, default=float)
        try:  # atomic: parallel runs may calibrate the same net
            cache_file.parent.mkdir(parents=True, exist_ok=True)
            tmp_file = cache_file.with_suffix(f".{os.getpid()}.tmp")
            tmp_file.write_text(text)
            os.replace(tmp_file, cache_file)
            return
        except OSError:
            continue
    log.warning("could not write the calibration cache to any of %s", ", ".join(map(str, cache_files)))


def _cache_key(network: SumoNetwork, factors: Sequence[float], seed: int) -> str:
    h = hashlib.sha256()
    with network.net_file.open("rb") as fh:
        for chunk in iter(lambda: fh.read(1 << 20), b""):
            h.update(chunk)
    h.update(json.dumps([list(factors), network.leg_overhead, list(SPEED_GRID), N_TRIPS, seed, 1]).encode())
    return h.hexdigest()
