"""When a pre-booking is made: the lead-time models of ``demand.prebooking_lead``.

The seed study knows every pre-booking the day before (request time 0); here a pre-booking
may also be made minutes to hours ahead of its earliest pick-up ``t_e``, so the operator
learns of it during the day and must answer it then (see
:mod:`prebook_sumo.planning.dynamic_prebooking`).

* ``day_before``: request time 0 (the seed's behaviour);
* ``uniform``: a lead time ``L ~ U[min, max]``;
* ``lognormal``: ``ln L ~ N(mu, sigma)`` with ``exp(mu) = sqrt(min * max)`` (the median is the
  bounds' geometric mean) and ``sigma = ln(max / min) / 4`` (the bounds are ``mu +- 2 sigma``),
  clipped to ``[min, max]``: most bookings a few hours ahead, few at the extremes;
* ``file``: the request file's own ``request_time`` (read and checked by
  :func:`prebook_sumo.data.demand.read_requests`).

For the drawn models the request time is ``max(0, t_e - L)`` rounded to 0.1 s. One lead
time is drawn for *every* request in order (an on-demand one's draw is discarded), so a
request's lead time does not depend on who else pre-books: at a larger pre-booking share the
pre-bookers of the smaller share keep their request times.
"""

from __future__ import annotations

import math
import random
from collections.abc import Sequence
from dataclasses import dataclass, replace
from enum import StrEnum

from prebook_sumo.model import Request, RequestKind


class LeadModel(StrEnum):
    DAY_BEFORE = "day_before"
    UNIFORM = "uniform"
    LOGNORMAL = "lognormal"
    FILE = "file"

    @property
    def drawn(self) -> bool:
        """The lead times come from the random stream (not the day before, not the file)."""
        return self in (LeadModel.UNIFORM, LeadModel.LOGNORMAL)


@dataclass(frozen=True)
class LeadTimes:
    """A lead-time distribution between ``low`` and ``high`` seconds (see module docstring)."""

    model: LeadModel
    low: float
    high: float

    def draw(self, rng: random.Random) -> float:
        if self.model is LeadModel.UNIFORM:
            return rng.uniform(self.low, self.high)
        if self.model is LeadModel.LOGNORMAL:
            mu = 0.5 * (math.log(self.low) + math.log(self.high))
            sigma = (math.log(self.high) - math.log(self.low)) / 4.0
            return min(self.high, max(self.low, rng.lognormvariate(mu, sigma)))
        raise ValueError(f"lead model {self.model} draws no lead times")  # a bug, not user input


def with_lead_times(requests: Sequence[Request], lead: LeadTimes, rng: random.Random) -> list[Request]:
    """The requests with each pre-booking's request time set ``lead`` before its earliest
    pick-up (never before 0); on-demand requests unchanged."""
    out = []
    for r in requests:
        lead_time = lead.draw(rng)
        if r.kind is RequestKind.PREBOOKED:
            r = replace(r, request_time=max(0.0, round(r.earliest_pickup - lead_time, 1)))
        out.append(r)
    return out


def dynamic_prebookings(requests: Sequence[Request], known_by: float) -> int:
    """How many pre-bookings are made after ``known_by`` (the start of the run): those the
    operator answers during the day rather than in the offline plan."""
    return sum(r.kind is RequestKind.PREBOOKED and r.request_time > known_by for r in requests)
