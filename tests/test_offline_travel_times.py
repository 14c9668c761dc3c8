"""``operator.offline_travel_times``: the day-before plan on one factor all day, the run hourly.

On the demo net (the real oracle, no SUMO needed): the constant view answers with the
daily mean (or the given factor), the run's oracle keeps its hourly factors, and the
operator's pre-booking plan, by either offline planner, is made on the view. Through real
SUMO: an optimistic constant plan breaks pre-booked promises that the run's times keep.
"""

from __future__ import annotations

from pathlib import Path

import pandas as pd
import pytest

from prebook_sumo.config import load_config
from prebook_sumo.model import Position, Request, RequestKind, VehicleState
from prebook_sumo.network.oracle import SumoNetwork, TravelTimeFactors
from prebook_sumo.planning.offline.travel_times import offline_oracle
from prebook_sumo.planning.operator import Operator
from prebook_sumo.planning.schedule import make_trip
from prebook_sumo.results.audit import audit_run
from prebook_sumo.results.promises import PromiseRules, judge
from prebook_sumo.simulation.loop import run

from conftest import DEMO_CONFIG, DEMO_NET
from fakes import PlaneOracle

FACTORS = TravelTimeFactors((1.0,) * 12 + (5.0,) * 12)  # daily mean 3.0
OVERHEAD = 5.0
T_E = 13 * 3600.0  # in a factor-5 hour


def _net() -> SumoNetwork:
    return SumoNetwork(DEMO_NET, FACTORS, leg_overhead=OVERHEAD)


@pytest.fixture(scope="module")
def net() -> SumoNetwork:
    return _net()


def _mid(net: SumoNetwork, i: int) -> Position:
    return Position(net.edge_ids[i], round(float(net.length[i]) * 0.5, 2))


def _operator_config(*overrides: str):
    return load_config(DEMO_CONFIG, ["output.progress=false", *overrides]).operator


def test_hourly_gives_the_run_oracle_itself(net: SumoNetwork):
    """The default plans on the run's own oracle (and its hourly factors)."""
    assert offline_oracle(_operator_config(), net) is net


def test_constant_plans_on_the_daily_mean_and_leaves_the_run_oracle_hourly(net: SumoNetwork):
    """Constant: free flow x the day's mean + overhead at any hour; the run's oracle unchanged."""
    view = offline_oracle(_operator_config("operator.offline_travel_times=constant"), net)
    a, b = _mid(net, 0), _mid(net, len(net.edge_ids) // 2)
    free = net.free_flow_time(a, b)
    assert free > 0
    for t in (3600.0, T_E):
        assert view.travel_time(a, b, t) == free * 3.0 + OVERHEAD
    assert net.travel_time(a, b, 3600.0) == free * 1.0 + OVERHEAD
    assert net.travel_time(a, b, T_E) == free * 5.0 + OVERHEAD
    assert net.factors == FACTORS and isinstance(view, SumoNetwork)


def test_constant_with_a_given_factor(net: SumoNetwork):
    """operator.offline_travel_time_factor replaces the daily mean."""
    cfg = _operator_config(
        "operator.offline_travel_times=constant", "operator.offline_travel_time_factor=1.5"
    )
    view = offline_oracle(cfg, net)
    assert view.factors.hourly == (1.5,) * 24


def test_view_keeps_its_times_when_the_run_oracle_goes_live():
    """Live edge times set on the run's oracle later do not reach the offline view's rows."""
    net = _net()
    a, b = _mid(net, 1), _mid(net, len(net.edge_ids) - 2)
    before = net.free_flow_time(a, b)
    view = net.with_factors(TravelTimeFactors.constant(2.0))
    net.set_live_edge_times(net.free_time * 2.0)
    assert net.free_flow_time(a, b) > before
    assert view.free_flow_time(a, b) == before


def test_constant_needs_a_network_oracle():
    """A fake oracle has no time-of-day factors to replace: a clear internal error."""
    with pytest.raises(TypeError, match="needs a SumoNetwork"):
        offline_oracle(_operator_config("operator.offline_travel_times=constant"), PlaneOracle())


def _late_only_on_hourly_times(net: SumoNetwork, max_wait: float) -> tuple[VehicleState, Request]:
    """An idle vehicle and a pre-booking at T_E: at the daily mean (3) the vehicle reaches the
    pick-up before T_E, at the hourly factor (5) only after T_E + ``max_wait``."""
    v = _mid(net, 0)
    for i in range(1, len(net.edge_ids)):
        o = _mid(net, i)
        free = net.free_flow_time(v, o)
        if max_wait / 2 + 30 < free < 600:
            leave = T_E - (3.0 * free + OVERHEAD + 10.0)  # at factor 3: 10 s before T_E
            assert T_E + max_wait < leave + 5.0 * free + OVERHEAD
            return VehicleState("v0", v, leave), Request("p", RequestKind.PREBOOKED, 0.0, T_E, o, v)
    raise AssertionError("the demo net has no such pair")


@pytest.mark.parametrize("planner", ["insertion", "fbo"])
def test_prebooking_plan_is_made_on_the_constant_view(net: SumoNetwork, planner: str):
    """A pre-booking the vehicle reaches in time only at the daily mean: rejected on hourly
    times, accepted on constant ones, by insertion and by FBO."""
    accepted = {}
    for mode in ("hourly", "constant"):
        cfg = load_config(
            DEMO_CONFIG,
            [
                "output.progress=false",
                f"operator.prebooking={planner}",
                f"operator.offline_travel_times={mode}",
            ],
        )
        params = cfg.service_params
        vehicle, request = _late_only_on_hourly_times(net, params.max_wait - params.planning_buffer)
        operator = Operator(cfg, net, params)
        result = operator.prebook([make_trip(request, net, params)], [vehicle])
        accepted[mode] = set(result.accepted)
    assert accepted == {"hourly": set(), "constant": {"p"}}


@pytest.mark.sumo
def test_optimistic_constant_offline_plan_breaks_prebooked_promises_in_sumo(tmp_path: Path):
    """Through real SUMO (speeds calibrated to factor 2.5): an offline plan made on free-flow
    times (factor 1) is late for more pre-booked customers than the plan made on the run's
    times, and still loses nobody (the audit's integrity holds)."""
    late, accepted = {}, {}
    for mode, extra in (("hourly", []), ("constant", ["operator.offline_travel_time_factor=1.0"])):
        cfg = load_config(
            DEMO_CONFIG,
            [
                "output.progress=false",
                "simulation.end=1200",
                "network.travel_time_factor=2.5",
                "demand.prebooking_share=0.5",
                "operator.online=insertion",
                "operator.prebooking=insertion",
                f"operator.offline_travel_times={mode}",
                *extra,
            ],
        )
        out = tmp_path / mode
        run(cfg, out, progress=False)
        report = audit_run(out)
        assert report.ok, report.summary()
        req = pd.read_csv(out / "requests.csv")
        pb = req[req.kind == "prebooked"]
        accepted[mode] = int((pb.status != "rejected").sum())
        j = judge(req, PromiseRules.of(cfg.service_params, cfg.simulation.step_length))
        late[mode] = int(j.late[j.picked["kind"] == "prebooked"].sum())
    assert accepted["constant"] >= accepted["hourly"]
    assert late["constant"] > late["hourly"]
