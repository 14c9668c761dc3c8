"""Smoothed live edge times: what the operator plans with under ``network.travel_times: live``.

SUMO's ``edge.getTraveltime`` is a snapshot (edge length over the mean speed of the cars
on it now). At a traffic light it swings between free flow (green, or nobody there) and
very long (a stopped queue), so single samples make poor plans. Samples taken every Δt
are smoothed exponentially per edge and clipped to a sane range; the operator gets the
smoothed times every ``network.live_interval`` seconds.

Snapshots still miss what happens between them, above all the wait at red lights of
edges that are empty when sampled, so live edge times alone run fast (measured on the
Manhattan morning peak with background traffic: SUMO 72 % slower than planned, median).
:class:`EtaCorrector` closes that gap from the fleet's own drives: the median ratio of
realized to planned time of its recent legs becomes a factor on the live times.
"""

from __future__ import annotations

import bisect
from collections import deque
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


MIN_HORIZON = 60.0  # s: shorter legs are dominated by stop and start noise


@dataclass
class EtaCorrector:
    """Online factor on the operator's live travel times, from planned vs realized legs.

    A leg planned at ``plan_time`` to arrive at ``planned`` and realized at ``arrival``
    gives ``(arrival - plan_time) / (planned - plan_time)``, times the factor that was in
    force when it was planned (so the estimate is of realized over *uncorrected* time and
    does not chase its own correction). The factor is the median of the last ``window``
    legs, clipped to ``[lo, hi]``; 1 until ``min_legs`` legs are known.
    """

    window: int = 300
    min_legs: int = 30
    lo: float = 0.5
    hi: float = 5.0
    _ratios: deque[float] = field(init=False)
    _history: list[tuple[float, float]] = field(init=False, default_factory=list)

    def __post_init__(self) -> None:
        self._ratios = deque(maxlen=self.window)
        self._history = [(float("-inf"), 1.0)]

    def factor_at(self, t: float) -> float:
        """The factor the plans made at time ``t`` used."""
        k = bisect.bisect_right(self._history, (t, float("inf"))) - 1
        return self._history[k][1]

    def add(self, plan_time: float, planned: float, arrival: float) -> None:
        horizon = planned - plan_time
        if not horizon >= MIN_HORIZON or not arrival >= plan_time:
            return
        self._ratios.append((arrival - plan_time) / horizon * self.factor_at(plan_time))

    @property
    def legs(self) -> int:
        return len(self._ratios)

    def update(self, t: float) -> float:
        """The factor from now on (recorded for :meth:`factor_at`)."""
        f = 1.0
        if len(self._ratios) >= self.min_legs:
            f = min(self.hi, max(self.lo, float(np.median(self._ratios))))
        self._history.append((t, f))
        return f
