"""Faults in SUMO's traffic on the demo (real SUMO via libsumo), injected mid-run through the
loop's step hooks (:mod:`prebook_sumo.sumo.faults`): a closed edge, an edge slowed to a crawl,
a fleet vehicle teleported ahead, one removed while carrying a customer. No accepted customer
disappears: each ends served, rejected or ``lost_vehicle`` (with its vehicle) in
``requests.csv`` and ``kpis.json``, and the audit finds no integrity violation while it
reports what the traffic broke."""

from __future__ import annotations

import json
from collections.abc import Callable
from pathlib import Path
from typing import Any

import pandas as pd
import pytest

from prebook_sumo.config import load_config
from prebook_sumo.results.audit import AuditReport, Check, audit_run
from prebook_sumo.results.report import write_run_report
from prebook_sumo.simulation.fleet import Vehicle
from prebook_sumo.simulation.loop import CoSimulation
from prebook_sumo.sumo import faults

from conftest import DEMO_CONFIG

pytestmark = pytest.mark.sumo

SETTINGS = ["simulation.end=1200", "output.progress=false", "operator.online=insertion"]
FAULT_AT = 400.0
Fault = Callable[[CoSimulation, Vehicle, dict[str, Any]], None]


def _busy(sim: CoSimulation) -> Vehicle:
    """A driving vehicle with a customer on board (one with a pick-up planned too, if any)."""
    driving = [
        v for v in sorted(sim.vehicles.values(), key=lambda v: v.id) if v.onboard and not v.phase.at_stop
    ]
    assert driving, "no driving vehicle with a customer on board at the fault time"
    with_pickup = [v for v in driving if any(s.request_id not in v.onboard for s in v.queue)]
    return (with_pickup or driving)[0]


def _carrying_and_awaited(sim: CoSimulation) -> Vehicle | None:
    """A driving vehicle with a customer on board and another one waiting for it, if any."""
    for v in sorted(sim.vehicles.values(), key=lambda v: v.id):
        if v.onboard and not v.phase.at_stop and any(s.request_id not in v.onboard for s in v.queue):
            return v
    return None


def _run(
    out: Path, fault: Fault, pick: Callable[[CoSimulation], Vehicle | None] = _busy
) -> tuple[CoSimulation, dict[str, Any]]:
    """Run the demo with ``fault`` injected on the vehicle ``pick`` names before the first
    step at or after FAULT_AT at which it names one."""
    sim = CoSimulation(load_config(DEMO_CONFIG, SETTINGS), out, progress=False)
    hit: dict[str, Any] = {}

    def inject(t: float) -> None:
        if hit or t < FAULT_AT:
            return
        veh = pick(sim)
        if veh is None:
            return
        route = sim.session.api.vehicle.getRoute(veh.id)
        ahead = list(route[sim.session.api.vehicle.getRouteIndex(veh.id) :])
        planned = list(dict.fromkeys(s.request_id for s in veh.queue if s.request_id not in veh.onboard))
        hit.update(vehicle=veh.id, onboard=list(veh.onboard), planned=planned, ahead=ahead, t=sim.t)
        fault(sim, veh, hit)

    sim.step_hooks.append(inject)
    sim.run()
    sim.finish()
    assert hit, "the fault was never injected"
    return sim, hit


def _nothing_lost(sim: CoSimulation, out: Path) -> tuple[pd.DataFrame, dict[str, Any], AuditReport]:
    """Every request has its row and a final status; the KPIs count each; no integrity violation."""
    req = pd.read_csv(out / "requests.csv")
    kpis = json.loads((out / "kpis.json").read_text())
    assert sorted(req["id"]) == sorted(sim.trips)
    assert set(req["status"]) <= {"served", "rejected", "lost_vehicle"}
    assert kpis["requests"] == len(req)
    assert kpis["served"] + kpis["rejected"] + kpis["unfinished"] + kpis.get("lost_vehicle", 0) == len(req)
    report = audit_run(out)
    assert report.ok, report.violations
    return req, kpis, report


def _lost_customers_are_accounted_for(req: pd.DataFrame, kpis: dict[str, Any], report: AuditReport) -> None:
    lost = req[req["status"] == "lost_vehicle"]
    assert set(lost["vehicle"]) <= set(kpis.get("lost_vehicles", {}))
    assert kpis.get("lost_vehicle", 0) == len(lost) == report.count(Check.LOST_VEHICLE)
    assert lost["dropoff_time"].isna().all()


def test_a_closed_edge_breaks_promises_but_loses_no_customer(tmp_path: Path):
    """Every lane of the edge ahead of a busy vehicle closed to cars: customers end late, on
    long detours or with a vehicle SUMO removed, each with its reason; nobody disappears."""

    def close(sim: CoSimulation, veh: Vehicle, hit: dict[str, Any]) -> None:
        edge = hit["ahead"][1] if len(hit["ahead"]) > 1 else hit["ahead"][0]
        for k in range(sim.session.api.edge.getLaneNumber(edge)):
            faults.close_lane(sim.session, f"{edge}_{k}")

    sim, _ = _run(tmp_path, close)
    req, kpis, report = _nothing_lost(sim, tmp_path)
    assert report.promise_breaks  # the closure is visible as broken promises, not as lost data
    _lost_customers_are_accounted_for(req, kpis, report)


def test_a_closed_stop_edge_does_not_stop_the_run(tmp_path: Path):
    """The edge of a busy vehicle's next stop closed to cars: SUMO refuses every plan to it
    (it used to stop the run after 30 refusals); the plan is retried while the edge stays
    closed, the run goes to its end, and every customer ends with a reason."""

    def close(sim: CoSimulation, veh: Vehicle, hit: dict[str, Any]) -> None:
        edge = veh.queue[0].position.edge
        for k in range(sim.session.api.edge.getLaneNumber(edge)):
            faults.close_lane(sim.session, f"{edge}_{k}")

    sim, _ = _run(tmp_path, close)
    req, kpis, report = _nothing_lost(sim, tmp_path)
    assert kpis["fleet"]["sumo_plan_refusals"] > 0  # SUMO did refuse the plans to the closed edge
    _lost_customers_are_accounted_for(req, kpis, report)


def test_an_edge_at_a_crawl_makes_rides_late_not_lost(tmp_path: Path):
    """The edge ahead of a busy vehicle slowed to 0.3 m/s: its customer rides far longer than
    promised; the audit reports the detour as a promise broken by traffic."""

    def crawl(sim: CoSimulation, veh: Vehicle, hit: dict[str, Any]) -> None:
        edge = hit["ahead"][1] if len(hit["ahead"]) > 1 else hit["ahead"][0]
        faults.slow_edge(sim.session, edge, 0.3)

    sim, hit = _run(tmp_path, crawl)
    req, kpis, report = _nothing_lost(sim, tmp_path)
    rider = req.set_index("id").loc[hit["onboard"][0]]
    assert rider["status"] == "served" and rider["detour_ratio"] > sim.params.max_detour
    assert hit["onboard"][0] in {f.subject for f in report.findings if f.check is Check.DETOUR_OVER}
    assert kpis["promises"]["detour_violations"] >= 1 and "lost_vehicle" not in kpis


def test_a_vehicle_teleported_ahead_still_serves_its_customer(tmp_path: Path):
    """A busy vehicle moved ahead to the last edge of its route (as SUMO's teleports do): it
    reaches its next stop before the planned time, and its customer is still dropped off."""

    def jump(sim: CoSimulation, veh: Vehicle, hit: dict[str, Any]) -> None:
        assert len(hit["ahead"]) > 1, "the vehicle has no edge ahead to be teleported to"
        faults.teleport(sim.session, veh.id, hit["ahead"][-1], 1.0)

    sim, hit = _run(tmp_path, jump)
    req, _, _ = _nothing_lost(sim, tmp_path)
    assert req.set_index("id").loc[hit["onboard"], "status"].eq("served").all()
    stops = pd.read_csv(tmp_path / "vehicle_stops.csv")
    mine = stops[(stops["vehicle"] == hit["vehicle"]) & (stops["arrival"] > hit["t"])]
    first = mine.sort_values("arrival").iloc[0]
    assert first["arrival"] < first["planned_arrival"] - 1.0  # the jump saved driving time


def test_a_vehicle_teleported_out_of_a_jam_past_its_stop_still_serves_its_customers(
    tmp_path: Path, caplog: pytest.LogCaptureFixture
):
    """The edge of a busy vehicle's next stop is blocked (filled by a stopped long vehicle):
    the vehicle waits at the junction until SUMO teleports it. The stop's edge has no room,
    so without a run-out SUMO would remove it ("teleports beyond arrival edge") and its
    customers would end as lost_vehicle. It is put back past its stop instead, sent back,
    and every customer it carried or had planned is served once the blocker leaves."""
    settings = ["simulation.end=2400", "output.progress=false", "operator.online=insertion"]
    cfg = load_config(DEMO_CONFIG, settings)
    sim = CoSimulation(cfg, tmp_path, progress=False)
    hit: dict[str, Any] = {}

    def inject() -> None:
        api = sim.session.api
        for veh in sorted(sim.vehicles.values(), key=lambda v: v.id):
            if not veh.onboard or veh.phase.at_stop or veh.target is None:
                continue
            route = api.vehicle.getRoute(veh.id)
            ahead = route[api.vehicle.getRouteIndex(veh.id) :]
            edge = veh.target.position.edge
            approaching = len(ahead) >= 3 and ahead[-1] == edge and edge not in ahead[:-1]
            if approaching and api.edge.getLastStepVehicleNumber(edge) == 0:
                break
        else:
            pytest.fail("no busy vehicle two edges before an empty stop edge at the fault time")
        planned = list(dict.fromkeys(s.request_id for s in veh.queue if s.request_id not in veh.onboard))
        hit.update(vehicle=veh.id, customers=[*veh.onboard, *planned], edge=edge)
        hit["blockers"] = faults.block_edge(sim.session, edge, duration=600.0)

    sim.step_hooks.append(faults.at(FAULT_AT, inject))
    with caplog.at_level("WARNING", logger="prebook_sumo.simulation.loop"):
        sim.run()
        sim.finish()
    assert hit.get("blockers"), "the fault was never injected"
    warned = [r.getMessage() for r in caplog.records]
    assert any(f"vehicle {hit['vehicle']} was teleported past its stop" in m for m in warned), warned
    req, kpis, _ = _nothing_lost(sim, tmp_path)
    assert kpis["fleet"]["teleports"] >= 1 and "lost_vehicle" not in kpis
    assert req.set_index("id").loc[hit["customers"], "status"].eq("served").all()
    assert hit["vehicle"] in set(sim.fleet()["vehicle"])
    assert "beyond arrival edge" not in (tmp_path / "sumo.log").read_text()


def test_a_vehicle_removed_with_a_customer_on_board_loses_those_and_replans_the_waiting(tmp_path: Path):
    """A busy vehicle removed through libsumo: its customers on board end as lost_vehicle,
    named in requests.csv, request_log.csv, kpis.json, the audit and the report; the ones
    only planned on it are placed on the rest of the fleet in the next batch (the answer
    they got is binding) and served there. The run and the rest of the fleet go on, and its
    km stay in the fleet's total."""

    def remove(sim: CoSimulation, veh: Vehicle, hit: dict[str, Any]) -> None:
        faults.remove_vehicle(sim.session, veh.id)

    sim, hit = _run(tmp_path, remove, _carrying_and_awaited)
    req, kpis, report = _nothing_lost(sim, tmp_path)
    vid, onboard, waiting = hit["vehicle"], hit["onboard"], hit["planned"]
    assert waiting, "the removed vehicle had no customer waiting: nothing to place again"
    lost = req[req["status"] == "lost_vehicle"]
    assert sorted(lost["id"]) == sorted(onboard) and set(lost["vehicle"]) == {vid}
    assert lost.set_index("id").loc[onboard, "pickup_time"].notna().all()
    assert list(kpis["lost_vehicles"]) == [vid] and kpis["lost_vehicles"][vid] > hit["t"]
    assert kpis["rehomed_customers"] == {"placed": len(waiting), "lost": 0}
    again = req.set_index("id").loc[waiting]
    assert again["status"].eq("served").all() and not again["vehicle"].eq(vid).any()
    _lost_customers_are_accounted_for(req, kpis, report)
    assert kpis["promises"]["lost_vehicle"] == len(onboard)
    log = pd.read_csv(tmp_path / "request_log.csv")
    assert sorted(log.loc[log["status"] == "lost_vehicle", "id"]) == sorted(onboard)
    moved = log[log["id"].isin(waiting) & log["status"].isna()]  # assignments: the lost vehicle, then another
    for _, g in moved.groupby("id"):
        assert g["vehicle"].iloc[0] == vid and g["vehicle"].iloc[-1] != vid
    odo = pd.read_csv(tmp_path / "vehicle_odometers.csv").set_index("vehicle")["odometer"]
    assert odo[vid] > 0  # from SUMO's tripinfo: the removed vehicle's km are not dropped
    assert vid not in set(sim.fleet()["vehicle"])
    page = write_run_report(tmp_path)  # the report shows them too
    assert f"lost with their vehicle {len(onboard)}" in page.path.read_text()
