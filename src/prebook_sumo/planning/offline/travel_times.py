"""Which travel times the day-before pre-booking plan is made on (``operator.offline_travel_times``).

The offline planners take whatever oracle they are given and plan on its time-of-day
factors. To measure what those factors buy, a run can give the plan made before the day a
view of the same network with one factor all day, while SUMO's speeds keep following the
hourly factors (the speed calibration of :mod:`prebook_sumo.simulation.times`) and the online
operator keeps the run's oracle: the broken promises in ``kpis.json`` then show what a plan
without time-of-day times costs. The planners stay pure: only their input changes.
"""

from __future__ import annotations

from prebook_sumo.config import OperatorConfig
from prebook_sumo.network.oracle import NetworkOracle, SumoNetwork, TravelTimeFactors


def offline_oracle(op: OperatorConfig, oracle: NetworkOracle) -> NetworkOracle:
    """The oracle the day-before pre-booking plan is made on (``operator.offline_travel_times``).

    ``hourly``: the run's oracle itself, with its time-of-day factors. ``constant``: the same
    network with one factor all day (``offline_travel_time_factor``, else the day's mean of
    the oracle's hourly factors). Only the plan made before the day sees it: SUMO's speeds
    follow the hourly factors and the online operator keeps the run's oracle, so the run
    shows how many offline promises a plan without time-of-day times lets SUMO break.
    """
    if op.offline_travel_times == "hourly":
        return oracle
    if not isinstance(oracle, SumoNetwork):
        raise TypeError(
            "operator.offline_travel_times = constant needs a SumoNetwork oracle, "
            f"got {type(oracle).__name__}"
        )
    factor = op.offline_travel_time_factor
    if factor is None:
        factor = oracle.factors.daily_mean
    return oracle.with_factors(TravelTimeFactors.constant(factor))
