"""Background traffic (private cars routed by SUMO) and live operator travel times."""

from __future__ import annotations

import json
import math
import random
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from prebook_sumo.config import load_config
from prebook_sumo.data.demand import synthetic_requests, write_requests
from prebook_sumo.errors import ConfigError, DemandError, SimulationError
from prebook_sumo.model import Position
from prebook_sumo.network.live_times import MAX_SLOWDOWN, EdgeTimeSmoother, EtaCorrector
from prebook_sumo.network.oracle import SumoNetwork, TravelTimeFactors
from prebook_sumo.results.audit import audit_run
from prebook_sumo.results.run_files import open_xml
from prebook_sumo.simulation.loop import run
from prebook_sumo.sumo.background import ROUTE_FILE, prepare_background
from prebook_sumo.sumo.session import EDGEDATA_FLEET

from conftest import DEMO_CONFIG, DEMO_NET


def _lengths(net: SumoNetwork) -> dict[str, float]:
    return dict(zip(net.edge_ids, net.length.tolist(), strict=True))


def _background_csv(path: Path, net: SumoNetwork, per_hour: float, seed: int = 5) -> Path:
    rng = random.Random(seed)
    trips = synthetic_requests(
        net.edge_ids, net.length.tolist(), net.distance, start=0.0, end=3600.0, rate_per_hour=per_hour,
        min_direct_distance=300.0, rng=rng,
    )  # fmt: skip
    write_requests(path, trips)
    return path


def test_csv_background_becomes_sorted_sumo_trips_in_the_window(tmp_path: Path, demo_network) -> None:
    src = _background_csv(tmp_path / "bg.csv", demo_network, per_hour=600)
    cfg = load_config(
        DEMO_CONFIG,
        [f"background.file={src}", "simulation.start=600", "simulation.end=1200", "simulation.drain=600"],
    )
    bg = prepare_background(cfg, _lengths(demo_network), tmp_path / "out")
    assert bg is not None and bg.route_file == tmp_path / "out" / ROUTE_FILE
    trips = [el.attrib for el in ET.parse(bg.route_file).getroot().iter("trip")]
    departs = [float(t["depart"]) for t in trips]
    assert departs == sorted(departs) and all(600 <= d < 1800 for d in departs)
    total = len(src.read_text().splitlines()) - 1
    assert bg.trips == len(trips) > 0 and bg.trips + bg.outside_window == total and bg.outside_window > 0
    assert all(t["id"].startswith("bg_") and t["type"] == "background" for t in trips)


def test_background_errors_name_the_file_and_the_key(tmp_path: Path, demo_network) -> None:
    bad = tmp_path / "bad.csv"
    _background_csv(bad, demo_network, per_hour=60)
    text = bad.read_text().splitlines()
    first_edge = text[1].split(",")[4] if "," in text[1] else ""
    bad.write_text("\n".join([text[0], text[1].replace(first_edge, "no_such_edge", 1), *text[2:]]) + "\n")
    cfg = load_config(DEMO_CONFIG, [f"background.file={bad}"])
    with pytest.raises(DemandError, match=r"background.file: .*bad.csv"):
        prepare_background(cfg, _lengths(demo_network), tmp_path / "out")
    with pytest.raises(ConfigError, match=r"background.file = .*missing.csv does not exist"):
        load_config(DEMO_CONFIG, [f"background.file={tmp_path / 'missing.csv'}"])
    other = tmp_path / "trips.txt"
    other.write_text("x")
    with pytest.raises(ConfigError, match="must be a request CSV"):
        load_config(DEMO_CONFIG, [f"background.file={other}"])
    empty = tmp_path / "empty.rou.xml"
    empty.write_text("<routes/>")
    with pytest.raises(DemandError, match="has no <vehicle>, <trip> or <flow>"):
        prepare_background(load_config(DEMO_CONFIG, [f"background.file={empty}"]), {}, tmp_path)
    with pytest.raises(ConfigError, match=r"network\.live_smoothing"):
        load_config(DEMO_CONFIG, ["network.live_smoothing=0"])


def test_smoother_clips_snapshots_and_forgets_geometrically() -> None:
    free = np.array([10.0, 20.0, 5.0])
    s = EdgeTimeSmoother(free, weight=0.5)
    s.add(np.array([30.0, 1.0, np.inf]))  # slow, faster than free flow, stopped queue
    assert s.value.tolist() == [20.0, 20.0, 5.0 * (1 + MAX_SLOWDOWN) / 2]
    for _ in range(30):
        s.add(free)
    assert np.allclose(s.value, free) and s.samples == 31 and math.isclose(s.slowdown(), 1.0, rel_tol=1e-6)


def test_live_edge_times_reroute_and_retime_the_oracle() -> None:
    net = SumoNetwork(DEMO_NET, TravelTimeFactors.constant(2.0), precompute=False)
    rng = random.Random(1)
    pairs = []
    while len(pairs) < 20:
        i, j = rng.sample(range(len(net.edge_ids)), 2)
        pairs.append((Position(net.edge_ids[i], 1.0), Position(net.edge_ids[j], 2.0)))
    before = [net.travel_time(a, b, 0.0) for a, b in pairs]
    routes = [net.route(a, b) for a, b in pairs]
    # live free-flow times: the same routes, without the factor of 2 (congestion is in the times)
    net.set_live_edge_times(net.free_time.copy())
    assert net.factors.at(0.0) == 1.0
    for (a, b), t0, r in zip(pairs, before, routes, strict=True):
        assert net.route(a, b) == r
        assert math.isclose(net.travel_time(a, b, 0.0), t0 / 2.0, rel_tol=1e-5)
    # jam one middle edge of a long route: the oracle drives around it if it can, and
    # never gets faster
    a, b = max(pairs, key=lambda p: len(net.route(*p)))
    old_route, old_time = net.route(a, b), net.travel_time(a, b, 0.0)
    jam = old_route[len(old_route) // 2]
    times = net.free_time.copy()
    times[net.index[jam]] *= 50
    net.set_live_edge_times(times)
    assert jam not in net.route(a, b)
    assert net.travel_time(a, b, 0.0) >= old_time - 1e-6
    with pytest.raises(Exception, match="expected"):
        net.set_live_edge_times(np.ones(3))


def test_background_traffic_in_sumo_with_live_times(tmp_path: Path, demo_network) -> None:
    """A fleet among ~700 background cars/h on the demo net, the operator on SUMO's
    smoothed edge times: every customer is accounted for, the audit passes (the fleet's
    km come from its own tripinfo entries, not the background's), the background's km are
    reported and the fleet-only edgeData matches the fleet's odometers."""
    src = _background_csv(tmp_path / "bg.csv", demo_network, per_hour=1400)
    out = tmp_path / "run"
    cfg = load_config(
        DEMO_CONFIG,
        [
            "simulation.end=900",
            "simulation.drain=900",
            f"background.file={src}",
            "network.travel_times=live",
            "network.travel_time_factor=2.0",  # the pre-booking estimate; live times replace it
            "network.live_interval=120",
            "operator.online=insertion",
            "output.progress=false",
        ],
    )
    kpis = run(cfg, out).kpis
    rep = audit_run(out)
    assert rep.ok, rep.violations
    k = json.loads((out / "kpis.json").read_text())
    assert k == json.loads(kpis.to_json())
    bg = k["background_trips"]
    assert bg["inserted"] > 100 and bg["km"] > 0
    assert k["background_demand"]["trips_in_window"] > bg["inserted"] * 0.5
    assert k["traffic"]["background_km"] == pytest.approx(bg["km"], rel=0.05)
    assert 0 < k["traffic"]["fleet_share_of_vkt"] < 0.5
    live = k["live_travel_times"]
    assert live["updates"] >= 2 and live["final_slowdown_over_free_flow"] >= 1 and live["correction"]
    assert live["correction_legs"] > 0 and 0.5 <= live["final_correction_factor"] <= 5
    with open_xml(out / EDGEDATA_FLEET) as fh:
        fleet_km = sum(float(el.get("distance", 0)) / 1000 for el in ET.parse(fh).getroot().iter("edge"))
    assert fleet_km == pytest.approx(k["fleet_km"]["total"], rel=0.01)
    assert k["served"] + k["rejected"] == k["requests"]
    # on-demand promises are made on the live times at request time, not on the factor 2
    req = pd.read_csv(out / "requests.csv")
    ff = [
        demo_network.travel_time(
            Position(r.origin_edge, r.origin_pos), Position(r.destination_edge, r.destination_pos)
        )
        for r in req.itertuples()
    ]
    ratio = (req["direct_time"] - cfg.network.leg_overhead) / np.array(ff)
    assert ratio.min() > 0.9 and ratio.median() < 1.3  # the correction may go below 1


def test_scale_zero_runs_without_background_cars(tmp_path: Path, demo_network) -> None:
    src = _background_csv(tmp_path / "bg.csv", demo_network, per_hour=600)
    cfg = load_config(
        DEMO_CONFIG,
        ["simulation.end=300", "simulation.drain=600", f"background.file={src}", "background.scale=0",
         "output.progress=false"],
    )  # fmt: skip
    k = run(cfg, tmp_path / "run").kpis
    assert k["background_trips"]["inserted"] == 0
    assert audit_run(tmp_path / "run").ok


def test_eta_corrector_learns_the_missing_slowdown_without_chasing_itself() -> None:
    c = EtaCorrector(window=50, min_legs=10)
    assert c.update(0.0) == 1.0  # nothing known yet
    for k in range(20):  # SUMO takes 1.7x the planned time; 30 s legs are ignored
        c.add(plan_time=k, planned=k + 100.0, arrival=k + 170.0)
        c.add(plan_time=k, planned=k + 30.0, arrival=k + 300.0)
    assert c.legs == 20
    assert c.update(100.0) == pytest.approx(1.7)
    for k in range(50):  # plans made with the factor now come true: the factor holds
        c.add(plan_time=200.0 + k, planned=200.0 + k + 170.0, arrival=200.0 + k + 170.0)
    assert c.factor_at(150.0) == pytest.approx(1.7) and c.factor_at(50.0) == 1.0
    assert c.update(400.0) == pytest.approx(1.7)
    for k in range(50):  # traffic clears: realized = uncorrected time, factor back to 1
        c.add(plan_time=500.0 + k, planned=500.0 + k + 170.0, arrival=500.0 + k + 100.0)
    assert c.update(700.0) == pytest.approx(1.0)


def test_a_bad_sumo_background_file_keeps_sumos_own_error(tmp_path: Path) -> None:
    """SUMO refuses the file at start; the user sees that, not a follow-up error."""
    bad = tmp_path / "bg.rou.xml"
    bad.write_text('<routes><trip id="x" depart="10" from="no_such_edge" to="also_not"/></routes>')
    cfg = load_config(DEMO_CONFIG, ["simulation.end=300", f"background.file={bad}", "output.progress=false"])
    with pytest.raises(SimulationError, match="could not start"):
        run(cfg, tmp_path / "run")


def test_background_ids_must_not_clash_with_the_fleet(tmp_path: Path) -> None:
    clash = tmp_path / "bg.rou.xml"
    clash.write_text('<routes><trip id="v003" depart="10" from="a" to="b"/></routes>')
    cfg = load_config(DEMO_CONFIG, [f"background.file={clash}"])
    with pytest.raises(DemandError, match="'v003' is also a fleet vehicle's id"):
        prepare_background(cfg, {}, tmp_path, reserved_ids=frozenset({"v003"}))


def test_a_background_warm_up_fills_the_streets_before_the_fleet_enters(tmp_path: Path, demo_network) -> None:
    """``background.warmup``: SUMO starts before ``simulation.start`` with the background
    alone, so that the fleet does not meet empty streets. The fleet enters at the start, the
    per-edge outputs and the background's trip statistics begin there, and the audit holds."""
    src = _background_csv(tmp_path / "bg.csv", demo_network, per_hour=1400)
    out = tmp_path / "run"
    cfg = load_config(
        DEMO_CONFIG,
        ["simulation.start=600", "simulation.end=1200", "simulation.drain=600", f"background.file={src}",
         "background.warmup=600", "operator.online=insertion", "output.progress=false"],
    )  # fmt: skip
    k = run(cfg, out).kpis
    rep = audit_run(out)
    assert rep.ok, rep.violations
    trips = [el.attrib for el in ET.parse(out / "tripinfo.xml").getroot().iter("tripinfo")]
    bg = [t for t in trips if t["id"].startswith("bg_")]
    early = [t for t in bg if float(t["depart"]) < 600]
    assert len(early) > 50  # the warm-up's cars drove before the start ...
    # ... and are not the window's: the statistics count the cars departing from the start on
    assert k["background_trips"]["inserted"] == len(bg) - len(early) > 50
    fleet = [t for t in trips if not t["id"].startswith("bg_")]
    assert fleet and min(float(t["depart"]) for t in fleet) >= 600
    stops = pd.read_csv(out / "vehicle_stops.csv")
    assert stops["arrival"].min() >= 600
    with open_xml(out / "edgedata.xml.gz") as fh:
        begins = [float(el.get("begin")) for el in ET.parse(fh).getroot().iter("interval")]
    assert begins and min(begins) == 600
    # SUMO cannot begin before 0 s
    with pytest.raises(ConfigError, match=r"background\.warmup = 900 s must be <= simulation\.start = 600 s"):
        load_config(DEMO_CONFIG, ["simulation.start=600", f"background.file={src}", "background.warmup=900"])
