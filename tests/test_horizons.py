"""Rolling horizons: which pre-booked stops are reassignable, pinned or hidden."""

from __future__ import annotations

import pytest

from prebook_sumo.model import Request, RequestKind, VehicleState
from prebook_sumo.planning.operator import split_by_horizon
from prebook_sumo.planning.schedule import evaluate, make_trip, stops_for

from fakes import PARAMS, PlaneOracle, pos

ORACLE = PlaneOracle(speed=10.0)


def pre(rid: str, t_e: float, o: float, d: float):
    return make_trip(Request(rid, RequestKind.PREBOOKED, 0.0, t_e, pos(o, 0), pos(d, 0)), ORACLE, PARAMS)


def test_split_reassignable_pinned_hidden():
    """t_e <= t+T_short: visible, free; (t+T_short, t+T_rev]: visible, pinned; later: hidden."""
    trips = {t.id: t for t in (pre("a", 300, 100, 500), pre("b", 900, 600, 900), pre("c", 2000, 1000, 1500))}
    plan = stops_for(trips["a"]) + stops_for(trips["b"]) + stops_for(trips["c"])
    veh = VehicleState("v", pos(0, 0), 0.0)
    assert evaluate(veh, plan, trips, ORACLE, PARAMS).feasible
    split = split_by_horizon(veh, plan, trips, ORACLE, PARAMS, t=0.0, t_short=600, t_rev=1200)
    assert split.visible == plan[:4] and split.tail == plan[4:]
    assert split.pinned == {"b"}
    assert split.end is not None and split.end.position == pos(1000, 0)
    assert split.end.latest_arrival == pytest.approx(2000.0)  # the planned start of c's pick-up


def test_request_straddling_the_cut_goes_to_the_tail():
    """A visible request whose drop-off lies after the first hidden stop is hidden too."""
    trips = {t.id: t for t in (pre("a", 300, 100, 2000), pre("c", 700, 1000, 1500))}
    pa, da = stops_for(trips["a"])
    pc, dc = stops_for(trips["c"])
    plan = (pa, pc, dc, da)
    veh = VehicleState("v", pos(0, 0), 0.0)
    split = split_by_horizon(veh, plan, trips, ORACLE, PARAMS, t=0.0, t_short=400, t_rev=600)
    assert split.visible == () and split.tail == plan
    assert split.end is not None and split.end.position == pa.position


def test_everything_visible_without_prebookings_beyond_t_rev():
    trips = {t.id: t for t in (pre("a", 300, 100, 500),)}
    plan = stops_for(trips["a"])
    split = split_by_horizon(
        VehicleState("v", pos(0, 0), 0.0), plan, trips, ORACLE, PARAMS, t=0.0, t_short=720, t_rev=720
    )
    assert split.visible == plan and split.tail == () and split.end is None and not split.pinned


def test_horizon_grid_respects_t_rev_ge_t_short():
    from prebook_sumo.studies.horizons import grid

    pairs = grid([360, 720, 1080])
    assert len(pairs) == 6 and all(r >= s for s, r in pairs)


@pytest.mark.sumo
def test_horizon_study_small(tmp_path):
    """The horizon study runs real co-simulations and writes its table and heat maps."""
    from prebook_sumo.studies.horizons import run_horizon_study

    from conftest import DEMO_CONFIG

    table = run_horizon_study(
        DEMO_CONFIG,
        [
            "simulation.end=600",
            "demand.prebooking_share=0.3",
            "operator.online=insertion",
            "operator.prebooking=insertion",
            "fleet.size=6",
        ],
        tmp_path,
        values=(300.0, 600.0),
    )
    assert len(table) == 3 and (tmp_path / "horizon_table.csv").is_file()
    assert (tmp_path / "horizon_objective_eur.png").is_file()
    assert (tmp_path / "horizon_operator_seconds.png").is_file()
    assert table["served"].gt(0).all()
