"""Mixed operation through the operator: pre-bookings inside the online assignment."""

from __future__ import annotations

import pytest

from prebook_sumo.config import load_config
from prebook_sumo.model import Request, RequestKind, StopKind, VehicleState
from prebook_sumo.planning.operator import Operator
from prebook_sumo.planning.schedule import evaluate, make_trip, stops_for

from conftest import DEMO_CONFIG
from fakes import PlaneOracle, pos

ORACLE = PlaneOracle(speed=10.0)


def _operator(*overrides: str) -> Operator:
    cfg = load_config(DEMO_CONFIG, ["operator.online=alonso_mora", *overrides])
    return Operator(cfg, ORACLE, cfg.service_params)


def _trip(op: Operator, rid: str, kind: RequestKind, t_e: float, o, d):
    r = Request(rid, kind, 0.0 if kind is RequestKind.PREBOOKED else t_e, t_e, pos(*o), pos(*d))
    return make_trip(r, ORACLE, op.params)


def test_prebooking_entering_t_short_moves_to_a_better_vehicle():
    """(a) A pre-booked request within T_short may move to another vehicle if cheaper."""
    op = _operator("operator.t_short=720", "operator.t_rev=720")
    p = _trip(op, "p", RequestKind.PREBOOKED, 600.0, (3000, 0), (3500, 0))
    op.add_trips([p])
    far = VehicleState("far", pos(0, 0), 0.0)  # holds p from the offline plan, 300 s away
    near = VehicleState("near", pos(3000, 100), 0.0)  # 10 s away, idle
    plans = {"far": stops_for(p), "near": ()}
    decision = op.batch(0.0, [far, near], plans, [])
    assert [s.request_id for s in decision.plans["near"]] == ["p", "p"]
    assert decision.plans["far"] == ()


def test_prebooking_beyond_t_short_stays_pinned():
    """The same request between T_short and T_rev is revealed but stays on its vehicle."""
    op = _operator("operator.t_short=300", "operator.t_rev=720")
    p = _trip(op, "p", RequestKind.PREBOOKED, 600.0, (3000, 0), (3500, 0))
    op.add_trips([p])
    far, near = VehicleState("far", pos(0, 0), 0.0), VehicleState("near", pos(3000, 100), 0.0)
    decision = op.batch(0.0, [far, near], {"far": stops_for(p), "near": ()}, [])
    assert [s.request_id for s in decision.plans["far"]] == ["p", "p"]


def test_on_demand_inserted_before_revealed_prebooked_stop():
    """(b) An on-demand trip is served before a revealed (pinned) pre-booked pick-up."""
    op = _operator("operator.t_short=300", "operator.t_rev=1080")
    p = _trip(op, "p", RequestKind.PREBOOKED, 900.0, (2000, 0), (2500, 0))
    od = _trip(op, "od", RequestKind.ON_DEMAND, 0.0, (100, 0), (1500, 0))
    op.add_trips([p, od])
    v = VehicleState("v", pos(0, 0), 0.0)
    decision = op.batch(0.0, [v], {"v": stops_for(p)}, ["od"])
    assert decision.accepted == {"od"}
    order = [(s.request_id, s.kind) for s in decision.plans["v"]]
    assert order == [
        ("od", StopKind.PICKUP),
        ("od", StopKind.DROPOFF),
        ("p", StopKind.PICKUP),
        ("p", StopKind.DROPOFF),
    ]
    assert evaluate(v, decision.plans["v"], op.trips, ORACLE, op.params).feasible


def test_nothing_inserted_after_end_constraint_stop():
    """Stops beyond T_rev stay exactly as planned; new stops only go before them."""
    op = _operator("operator.t_short=300", "operator.t_rev=600")
    p = _trip(op, "p", RequestKind.PREBOOKED, 3000.0, (2000, 0), (2500, 0))
    od = _trip(op, "od", RequestKind.ON_DEMAND, 0.0, (100, 0), (900, 0))
    late = _trip(op, "late", RequestKind.ON_DEMAND, 0.0, (2600, 0), (2700, 0))
    op.add_trips([p, od, late])
    v = VehicleState("v", pos(0, 0), 0.0)
    decision = op.batch(0.0, [v], {"v": stops_for(p)}, ["od", "late"])
    plan = decision.plans["v"]
    assert plan[-2:] == stops_for(p)  # the hidden tail is untouched and last
    assert "od" in decision.accepted
    # serving `late` after p's drop-off would be cheapest but lies beyond the end constraint
    assert all(s.request_id != "late" for s in plan[-2:])


def test_accepted_requests_are_never_dropped():
    """An accepted request whose window SUMO already broke stays planned (limits widened)."""
    op = _operator()
    a = _trip(op, "a", RequestKind.ON_DEMAND, 0.0, (5000, 0), (6000, 0))
    op.add_trips([a])
    v = VehicleState("v", pos(0, 0), 100.0)  # 500 s away: the window is already missed
    decision = op.batch(100.0, [v], {"v": stops_for(a)}, [])
    assert [s.request_id for s in decision.plans["v"]] == ["a", "a"]


def test_t_rev_below_t_short_is_rejected():
    from prebook_sumo.errors import ConfigError

    with pytest.raises(ConfigError, match="t_rev"):
        load_config(DEMO_CONFIG, ["operator.t_short=900", "operator.t_rev=600"])
