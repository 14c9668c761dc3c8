"""The divertible state of a vehicle braking for its own stop (real SUMO, demo net).

A moving vehicle is planned from the first point it can still brake for. When its next
stop lies before that point, SUMO is already braking for it: planning from beyond it made
the stop look a loop around the block away (~60 s on the demo), the operator moved its
customers to other vehicles or widened their promises for nothing, and a re-sent plan
routed the vehicle around the block.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pandas as pd

from prebook_sumo.config import load_config
from prebook_sumo.model import VehicleState
from prebook_sumo.results.audit import audit_run
from prebook_sumo.simulation.commands import BRAKE_MARGIN
from prebook_sumo.simulation.fleet import Vehicle
from prebook_sumo.simulation.loop import CoSimulation
from prebook_sumo.sumo.session import DECEL

from conftest import DEMO_CONFIG


def test_a_vehicle_braking_for_its_stop_is_planned_from_that_stop(tmp_path: Path):
    cfg = load_config(DEMO_CONFIG, ["simulation.end=1800", "output.progress=false"])
    sim = CoSimulation(cfg, tmp_path, progress=False)
    seen: list[dict[str, Any]] = []
    with sim:
        sim.run(until=1.0)
        assert sim.service is not None
        service = sim.service
        state = service.state

        def recorded(veh: Vehicle, t: float) -> VehicleState:
            out = state(veh, t)
            if veh.phase.at_stop or veh.target is None:
                return out
            st = sim.session.state(veh.id)
            stop = veh.target.position
            reach = st.lane_position + st.speed**2 / (2 * DECEL) + BRAKE_MARGIN
            if st.road == stop.edge and st.lane_position <= stop.offset < reach - 1.0:
                seen.append(dict(t=t, veh=veh, stop=stop, state=out.position, eta=out.time))
            return out

        def kept(t: float) -> None:  # after the batch: is that stop still the next one?
            for case in seen:
                if "kept" not in case and t > case["t"]:
                    target = case["veh"].target
                    case["kept"] = target is not None and target.position == case["stop"]

        service.state = recorded  # type: ignore[method-assign]
        sim.step_hooks.append(kept)
        sim.run()
        sim.finish()
    assert len(seen) >= 3, "too few vehicles braking for their stop at a batch to test anything"
    for case in seen:
        assert case["state"] == case["stop"], case  # not the braking point beyond it
    # each of these stops that the next plan kept is reached straight away (a loop around a
    # demo block takes > 40 s)
    stops = pd.read_csv(tmp_path / "vehicle_stops.csv")
    kept_cases = [case for case in seen if case["kept"]]
    assert kept_cases, seen
    for case in kept_cases:
        mine = stops[(stops["vehicle"] == case["veh"].id) & (stops["arrival"] >= case["t"])]
        first = mine.sort_values("arrival").iloc[0]
        stop = case["stop"]
        assert (first["edge"], round(first["offset"], 2)) == (stop.edge, round(stop.offset, 2))
        assert first["arrival"] <= case["eta"] + 10.0, (case, first.to_dict())
    report = audit_run(tmp_path)
    assert report.ok, report.summary()
