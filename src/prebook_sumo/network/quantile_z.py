"""The width z of the quantile the planners see on learned times (mean + z sd of a leg).

z is the ``learned_quantile`` of the fleet's standardized errors ((realized - planned) /
sd of its drives): the quantile then holds for the real drives even where edge times are
neither independent nor normal (signals in a green wave). Until the fleet has driven on
learned times there are no errors, and a quantile of a handful of them is noise; what z
is meanwhile decides how many promises made at the start of a run break:

* ``start``: the z before the fleet's own errors count (``network.learned_initial_z``;
  none = the normal distribution's z of the quantile, 1.28 for 0.9, which the Manhattan
  morning peak with signals needs ~1.9-2.2 instead of);
* ``prior_errors`` (``network.learned_z_prior_errors``) = 0: ``start`` until
  ``QUANTILE_MIN_LEGS`` errors exist, then their quantile; > 0: from the first error on,
  the errors' quantile shrunk towards ``start`` as if ``prior_errors`` of them had sat at
  ``start`` (their weight fades as the window fills: 1/21 of z at 500 errors with 25).

Pure: the updater (:class:`prebook_sumo.simulation.times.LearnedTimesUpdater`) keeps the
errors and hands z to the oracle.
"""

from __future__ import annotations

from collections.abc import Collection
from dataclasses import dataclass
from statistics import NormalDist

import numpy as np

QUANTILE_WINDOW = 500  # the fleet's last drives that set the width of the quantile
QUANTILE_MIN_LEGS = 50  # without a prior: before, z is the starting z
MIN_Z, MAX_Z = 0.0, 6.0


@dataclass(frozen=True, slots=True)
class ZRule:
    """How z follows the fleet's standardized errors (see the module docstring)."""

    quantile: float
    start: float
    prior_errors: float = 0.0
    calibrate: bool = True

    @classmethod
    def of(cls, quantile: float, start: float | None, prior_errors: float, calibrate: bool) -> ZRule:
        """The rule of the config's keys; ``start`` none = the normal quantile's z."""
        z0 = NormalDist().inv_cdf(quantile) if start is None else float(start)
        return cls(quantile, z0, float(prior_errors), calibrate)

    def calibrated(self, errors: Collection[float]) -> bool:
        """Whether z comes (at least in part) from ``errors`` rather than ``start`` alone."""
        if not self.calibrate:
            return False
        return len(errors) >= (1 if self.prior_errors > 0 else QUANTILE_MIN_LEGS)

    def z(self, errors: Collection[float]) -> float:
        """z given the errors in the window (oldest first; only their number and quantile count)."""
        if not self.calibrated(errors):
            return self.start
        zq = calibrated_z(errors, self.quantile)
        n, k = len(errors), self.prior_errors
        return (n * zq + k * self.start) / (n + k)


def calibrated_z(errors: Collection[float], quantile: float) -> float:
    """The ``quantile`` of the fleet's standardized errors: the z at which mean + z sd
    covers that share of its real drives (clipped to [MIN_Z, MAX_Z])."""
    return min(MAX_Z, max(MIN_Z, float(np.quantile(np.fromiter(errors, float), quantile))))
