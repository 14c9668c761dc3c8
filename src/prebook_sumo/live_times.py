"""Smoothed live edge times: what the operator plans with under ``network.travel_times: live``.

SUMO's ``edge.getTraveltime`` is a snapshot (edge length over the mean speed of the cars
on it now). At a traffic light it swings between free flow (green, or nobody there) and
very long (a stopped queue), so single samples make poor plans. Samples taken every Δt
are smoothed exponentially per edge and clipped to a sane range; the operator gets the
smoothed times every ``network.live_interval`` seconds.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

MAX_SLOWDOWN = 20.0  # a sample above 20x free flow is a stopped queue, not a travel time


@dataclass
class EdgeTimeSmoother:
    """Exponential smoothing of edge times, one value per edge, starting at free flow."""

    free_time: np.ndarray
    weight: float  # of the newest sample, in (0, 1]
    value: np.ndarray = field(init=False)
    samples: int = field(init=False, default=0)

    def __post_init__(self) -> None:
        if not 0 < self.weight <= 1:
            raise ValueError(f"smoothing weight {self.weight} must be in (0, 1]")
        self.value = np.asarray(self.free_time, dtype=np.float64).copy()

    def add(self, sample: np.ndarray) -> None:
        s = np.clip(np.asarray(sample, dtype=np.float64), self.free_time, self.free_time * MAX_SLOWDOWN)
        s = np.where(np.isfinite(s), s, self.free_time * MAX_SLOWDOWN)
        self.value = (1 - self.weight) * self.value + self.weight * s
        self.samples += 1

    def slowdown(self) -> float:
        """Length-free summary: total smoothed time over total free-flow time."""
        return float(self.value.sum() / self.free_time.sum())
