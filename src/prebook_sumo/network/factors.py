"""Travel-time factors by hour of day: how much slower than free flow traffic is.

A module of its own because the factor table is input data (read from the TLC-derived
tables shipped with the data) used well beyond the oracle: the scenario, recorded planning
batches and the background-traffic scaling read it without needing a road graph.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import pandas as pd

from prebook_sumo.errors import NetworkError


@dataclass(frozen=True, slots=True)
class TravelTimeFactors:
    """Multiplier of free-flow travel times by hour of day.

    ``hourly`` holds 24 factors (hour 0..23); times past 24 h wrap around. A constant
    factor is 24 equal values.
    """

    hourly: tuple[float, ...]

    @classmethod
    def constant(cls, factor: float) -> TravelTimeFactors:
        return cls((float(factor),) * 24)

    def at(self, t: float) -> float:
        return self.hourly[int(t // 3600) % 24]

    @property
    def daily_mean(self) -> float:
        return sum(self.hourly) / len(self.hourly)


def read_travel_time_factors(path: Path) -> TravelTimeFactors:
    """Read an hourly factor table with columns ``simulation_time`` [s] and
    ``travel_time_factor`` (the format of the TLC-derived tables shipped with the data)."""
    try:
        table = pd.read_csv(path)
    except (OSError, ValueError) as exc:
        raise NetworkError(f"travel-time factor file {path}: cannot be read ({exc})") from None
    missing = {"simulation_time", "travel_time_factor"} - set(table.columns)
    if missing:
        raise NetworkError(
            f"travel-time factor file {path}: missing column(s) {sorted(missing)}; "
            "expected columns simulation_time [s] and travel_time_factor"
        )
    hours = (table["simulation_time"].astype(float) // 3600).astype(int) % 24
    if sorted(hours) != list(range(24)):
        raise NetworkError(
            f"travel-time factor file {path}: needs exactly one row per hour 0..23 "
            f"(simulation_time 0, 3600, ..., 82800), found hours {sorted(hours.tolist())}"
        )
    factors = dict(zip(hours, table["travel_time_factor"].astype(float), strict=True))
    if any(not (f > 0 and math.isfinite(f)) for f in factors.values()):
        raise NetworkError(f"travel-time factor file {path}: factors must be positive numbers")
    return TravelTimeFactors(tuple(factors[h] for h in range(24)))
