"""End-to-end: the real SUMO (libsumo) and the real planners on the demo net, audited."""

from __future__ import annotations

import itertools
import json
import random
import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from prebook_sumo.config import load_config
from prebook_sumo.model import Position
from prebook_sumo.results.audit import audit_run
from prebook_sumo.results.kpi_types import Kpis
from prebook_sumo.simulation.loop import CoSimulation, run
from prebook_sumo.sumo import SumoSession

from conftest import DEMO_CONFIG, DEMO_NET, ROOT

pytestmark = pytest.mark.sumo

SHORT = ["simulation.end=1800", "output.progress=false"]


def test_oracle_matches_sumo_findroute(demo_network, tmp_path: Path):
    """Free-flow times of the oracle agree with SUMO's router (median error <= 5 %)."""
    rng = random.Random(3)
    n = len(demo_network.edge_ids)
    errors = []
    with SumoSession(DEMO_NET, tmp_path, begin=0, step_length=1, seed=1, edgedata_period=900) as s:
        for _ in range(200):
            i, j = rng.randrange(n), rng.randrange(n)
            if i == j:
                continue
            a, b = demo_network.edge_ids[i], demo_network.edge_ids[j]
            sumo_time, _, _ = s.find_route(a, b)
            ours = demo_network.free_flow_time(Position(a, 0.0), Position(b, demo_network.edge_length(b)))
            errors.append(abs(ours - sumo_time) / sumo_time)
    assert np.median(errors) <= 0.05


@pytest.mark.sumo
def test_session_finds_vehicles_removed_between_and_in_steps(demo_network, tmp_path: Path):
    """vanished() names a vehicle removed through the API between two steps (a fault) and
    one SUMO removed in a step (the end of its route), each once; not one pulling out of
    its parking stop, nor the parked ones."""
    from prebook_sumo.sumo import StopPlacement

    edge = max(demo_network.edge_ids, key=demo_network.edge_length)
    fleet = ["a", "b", "c"]
    with SumoSession(DEMO_NET, tmp_path, begin=0, step_length=1, seed=1, edgedata_period=900) as s:
        for k, vid in enumerate(fleet):
            s.add_parked_vehicle(vid, StopPlacement(edge, 20.0 + 15 * k))
        for _ in range(30):
            s.step()
        assert s.vanished(fleet) == []  # the first call checks every vehicle
        s.api.vehicle.remove("a")
        s.step()
        assert s.vanished(fleet) == ["a"]
        fleet.remove("a")
        s.resume("b")  # drives to the end of its one-edge route, where SUMO removes it
        steps = 0
        while not s.vanished(fleet):
            assert steps < 300, "vehicle b never reached the end of its route"
            s.step()
            steps += 1
        assert steps > 1  # pulling out of its stop and driving it was still known
        assert s.vanished(fleet) == ["b"]  # gone stays gone, like "a" before
        s.step()
        assert s.vanished(fleet) == ["b"] and s.vanished(["c"]) == []
        assert s.api.vehicle.getRoadID("c") == edge
        # a teleport that began on a vehicle's last edge may remove it in the same step:
        # the run-out asked for it then is none, not an error, and the vehicle is vanished
        s.api.vehicle.remove("c")
        assert s.extend_beyond_route("c") == []
        s.step()
        assert s.vanished(["c"]) == ["c"]


def test_oracle_route_is_connected(demo_network):
    """Routes are edge sequences SUMO can drive (consecutive edges are connected)."""
    import sumolib

    net = sumolib.net.readNet(str(DEMO_NET))
    rng = random.Random(5)
    for _ in range(50):
        a, b = rng.sample(demo_network.edge_ids, 2)
        route = demo_network.route(Position(a, 5.0), Position(b, 5.0))
        assert route[0] == a and route[-1] == b
        for x, y in itertools.pairwise(route):
            assert net.getEdge(y) in net.getEdge(x).getOutgoing()


@pytest.mark.parametrize("online", ["insertion", "alonso_mora"])
def test_demo_run_passes_audit(tmp_path: Path, online: str):
    """A short demo run serves customers and its outputs pass the audit."""
    cfg = load_config(DEMO_CONFIG, [*SHORT, f"operator.online={online}"])
    result = run(cfg, tmp_path, progress=False)
    report = audit_run(tmp_path)
    assert report.strict_ok, report.summary(strict=True)
    assert isinstance(result.kpis, Kpis) and result.kpis.served > 0  # typed KPIs
    assert result.kpis.to_dict() == json.loads((tmp_path / "kpis.json").read_text())
    req = pd.read_csv(tmp_path / "requests.csv")
    assert set(req["status"]) <= {"served", "rejected", "unfinished"}
    assert len(req) == req["id"].nunique() == result.kpis.requests
    for name in ("vehicle_stops.csv", "kpis.json", "tripinfo.xml", "edgedata.xml.gz", "config.resolved.yaml"):
        assert (tmp_path / name).is_file()
    km = result.kpis["fleet_km"]
    assert km["total"] == pytest.approx(km["empty"] + km["occupied"])


def test_same_seed_same_results(tmp_path: Path):
    """Determinism: the same config and seed give identical outputs."""
    cfg = load_config(DEMO_CONFIG, ["simulation.end=900", "operator.online=insertion"])
    run(cfg, tmp_path / "a", progress=False)
    run(cfg, tmp_path / "b", progress=False)
    for name in ("requests.csv", "vehicle_stops.csv"):
        assert (tmp_path / "a" / name).read_text() == (tmp_path / "b" / name).read_text()


def test_interrupted_run_leaves_partial_outputs(tmp_path: Path, monkeypatch):
    """Stopping a run (Ctrl-C) still writes usable, auditable outputs."""
    cfg = load_config(DEMO_CONFIG, ["simulation.end=1800", "operator.online=insertion"])
    sim = CoSimulation(cfg, tmp_path, progress=False)
    real_batch = sim.operator.batch
    calls = {"n": 0}

    def batch(*args, **kwargs):
        calls["n"] += 1
        if calls["n"] == 12:
            raise KeyboardInterrupt
        return real_batch(*args, **kwargs)

    monkeypatch.setattr(sim.operator, "batch", batch)
    with pytest.raises(KeyboardInterrupt):
        sim.run()
    kpis = (tmp_path / "kpis.json").read_text()
    assert '"interrupted": true' in kpis
    assert json.loads(kpis)["stopped"]["reason"] == "interrupted"
    assert audit_run(tmp_path).ok


def _cli(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-m", "prebook_sumo", *args], capture_output=True, text=True, cwd=ROOT, timeout=300
    )


@pytest.mark.parametrize(
    "args",
    [
        ["run", "--set", "fleet.size=-3"],
        ["run", "--set", "fleet.wheels=3"],
        ["run", "--set", "operator.online=bogus"],
        ["run", "no/such/config.yaml"],
        ["run", "--set", "demand.source=file", "--set", "demand.file=missing.csv"],
    ],
)
def test_cli_bad_input_one_message_no_traceback(args):
    """Bad CLI input: one clear message on stderr, exit code 2, no traceback."""
    res = _cli(*args)
    assert res.returncode == 2
    assert "Traceback" not in res.stderr
    assert res.stderr.startswith("error: ")
    assert len(res.stderr.strip().splitlines()) == 1


def test_cli_bad_request_file(tmp_path: Path):
    """A malformed request file is reported with file, line and column."""
    bad = tmp_path / "req.csv"
    bad.write_text(
        "id,kind,request_time,earliest_pickup,origin_edge,origin_pos,destination_edge,destination_pos\n"
        "a,on_demand,10,10,A6A7,5,C20C21,5\n"
        "b,on_demand,zz,10,A6A7,5,C20C21,5\n"
    )
    res = _cli(
        "run",
        "--quiet",
        "--set",
        "demand.source=file",
        "--set",
        f"demand.file={bad}",
        "--output",
        str(tmp_path / "out"),
    )
    assert res.returncode == 2 and "Traceback" not in res.stderr
    assert "line 3" in res.stderr and "request_time" in res.stderr


def test_only_the_sumo_package_imports_libsumo():
    """libsumo/traci are imported only inside prebook_sumo/sumo/."""
    src = ROOT / "src" / "prebook_sumo"
    offenders = []
    for f in src.rglob("*.py"):
        if "sumo" in f.relative_to(src).parts[:-1]:
            continue
        text = f.read_text()
        if "import libsumo" in text or "import traci" in text or "from traci" in text:
            offenders.append(str(f))
    assert not offenders


def test_mixed_operation_day_keeps_every_prebooking(tmp_path: Path):
    """FBO + Alonso-Mora + repositioning with 25 % pre-booked: every accepted pre-booking
    is served in SUMO and the audit passes."""
    cfg = load_config(
        DEMO_CONFIG,
        [
            "simulation.end=1800",
            "demand.prebooking_share=0.25",
            "operator.prebooking=fbo",
            "operator.online=alonso_mora",
            "operator.repositioning=true",
            "operator.fbo.time_limit=5",
        ],
    )
    result = run(cfg, tmp_path, progress=False)
    report = audit_run(tmp_path)
    assert report.strict_ok, report.summary(strict=True)
    req = pd.read_csv(tmp_path / "requests.csv")
    pre = req[req["kind"] == "prebooked"]
    assert len(pre) > 0
    accepted = pre[pre["status"] != "rejected"]
    assert (accepted["status"] == "served").all()
    assert result.kpis["by_kind"]["prebooked"]["served"] == len(accepted)
    assert result.kpis["promises"]["by_kind"]["prebooked"]["kept_share"] == 1.0


def test_alonso_mora_not_worse_than_insertion(tmp_path: Path):
    """With the same seed, Alonso-Mora serves at least as many customers as insertion and
    its realized objective is not worse."""
    kpis = {}
    for online in ("insertion", "alonso_mora"):
        cfg = load_config(DEMO_CONFIG, [*SHORT, f"operator.online={online}", "fleet.size=12"])
        kpis[online] = run(cfg, tmp_path / online, progress=False).kpis
        assert audit_run(tmp_path / online).strict_ok
    assert kpis["alonso_mora"]["served"] >= kpis["insertion"]["served"]
    assert kpis["alonso_mora"]["objective_eur"] <= kpis["insertion"]["objective_eur"]


def test_speed_calibration_holds_with_prebookings(tmp_path: Path):
    """With a travel-time factor, every fleet vehicle (also those pulling out of a parking
    stop) follows the calibrated speed: SUMO's arrivals match the plan (median within 5 %)."""
    cfg = load_config(
        DEMO_CONFIG,
        [
            "simulation.end=1200",
            "network.travel_time_factor=2.5",
            "demand.prebooking_share=0.25",
            "operator.online=insertion",
            "operator.prebooking=insertion",
        ],
    )
    k = run(cfg, tmp_path, progress=False).kpis
    assert abs(k["eta_error"]["relative_median"]) < 0.05
    assert audit_run(tmp_path).ok


def test_repositioning_moves_idle_vehicles_in_sumo(tmp_path: Path):
    """Reactive repositioning really sends idle vehicles in SUMO; every request, also the
    last minute's, gets an answer and the audit passes."""
    cfg = load_config(
        DEMO_CONFIG,
        [
            "simulation.end=1800",
            "fleet.size=6",
            "demand.synthetic.requests_per_hour=90",
            "service.max_wait=120",
            "operator.repositioning=true",
            "operator.repositioning_period=300",
            "operator.online=insertion",
        ],
    )
    k = run(cfg, tmp_path, progress=False).kpis
    assert k["fleet"]["repositionings"] > 0
    assert k["unfinished"] == 0
    assert audit_run(tmp_path).strict_ok
    # vehicles idle where their last drop-off ended are sent too, not only those parked
    # at their start (once they were skipped, and repositioning all but never ran)
    stops = pd.read_csv(tmp_path / "vehicle_stops.csv")
    moves = pd.read_csv(tmp_path / "repositionings.csv")
    after_service = [
        m for m in moves.itertuples() if (stops[stops.vehicle == m.vehicle].departure <= m.time).any()
    ]
    assert after_service, "no vehicle was repositioned after serving a stop"


def test_vehicle_early_for_a_prebooking_stays_available(tmp_path: Path):
    """Vehicles that reach a pre-booked pick-up before t_e wait there (interruptibly) and
    still board at t_e: every accepted pre-booking is served within its window."""
    cfg = load_config(
        DEMO_CONFIG,
        [
            "simulation.end=1800",
            "demand.prebooking_share=0.25",
            "operator.online=insertion",
            "operator.prebooking=insertion",
        ],
    )
    k = run(cfg, tmp_path, progress=False).kpis
    assert audit_run(tmp_path).strict_ok
    pre = k["by_kind"]["prebooked"]
    assert pre["unfinished"] == 0 and pre["served"] + pre["rejected"] == pre["requests"]
    stops = pd.read_csv(tmp_path / "vehicle_stops.csv")
    req = pd.read_csv(tmp_path / "requests.csv").set_index("id")
    waited = 0
    for _, s in stops[stops["kind"].str.contains("pickup")].iterrows():
        for rid in str(s["boarded"]).split(";"):
            if rid in req.index and req.loc[rid, "kind"] == "prebooked":
                assert s["arrival"] <= req.loc[rid, "pickup_time"] + 1e-6
                waited += req.loc[rid, "pickup_time"] - s["arrival"] > 0
    assert waited > 0  # some vehicles did arrive early and wait for t_e


def test_sigterm_leaves_partial_outputs(tmp_path: Path):
    """A run stopped by SIGTERM (kill, timeout) writes its outputs like Ctrl-C."""
    import signal
    import time

    proc = subprocess.Popen(
        [
            sys.executable,
            "-m",
            "prebook_sumo",
            "run",
            "--quiet",
            "--output",
            str(tmp_path),
            "--set",
            "simulation.end=36000",
            "--set",
            "operator.online=insertion",
        ],
        cwd=ROOT,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    deadline = time.time() + 120
    while (
        not (tmp_path / "vehicle_stops.csv").is_file()
        or (tmp_path / "vehicle_stops.csv").stat().st_size < 400
    ):
        assert time.time() < deadline and proc.poll() is None
        time.sleep(0.5)
    proc.send_signal(signal.SIGTERM)
    _, err = proc.communicate(timeout=120)
    assert proc.returncode == 130, err
    assert '"interrupted": true' in (tmp_path / "kpis.json").read_text()
    assert audit_run(tmp_path).ok
