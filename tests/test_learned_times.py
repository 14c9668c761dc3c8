"""Travel times learnt from the fleet's drives (``network.travel_times: learned``)."""

from __future__ import annotations

import json
import random
import subprocess
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from prebook_sumo.config import load_config
from prebook_sumo.data.demand import synthetic_requests, write_requests
from prebook_sumo.errors import ConfigError, NetworkError
from prebook_sumo.model import Position, Stop, StopKind
from prebook_sumo.network.learned_times import (
    LEARNED_FILE,
    PRIOR_WEIGHT,
    LearnedTimes,
    Traversal,
    TraversalTracker,
    load_learned,
    net_fingerprint,
    save_learned,
)
from prebook_sumo.network.oracle import SumoNetwork
from prebook_sumo.results.audit import audit_run
from prebook_sumo.simulation.loop import run
from prebook_sumo.simulation.service import departure_leg
from prebook_sumo.simulation.times import LearnedTimesUpdater

from conftest import DEMO_CONFIG, DEMO_NET


def _model(net: SumoNetwork) -> LearnedTimes:
    return LearnedTimes(
        net.free_time, net.speed, net.edge_to_signal, net.arc_of, net.arc_fixed, net.arc_src
    )  # fmt: skip


def test_tracker_counts_only_full_drives_without_service_stops() -> None:
    """A drive counts from entering an edge to entering the next one; the edge a vehicle
    was first seen on, junction lanes and edges with a service stop do not count."""
    tr = TraversalTracker({"a": 0, "b": 1, "c": 2})
    assert tr.step(0, {"v": "a"}) == []  # first seen mid-edge
    assert tr.step(5, {"v": "b"}) == []  # a was not entered: no drive
    assert tr.step(9, {"v": ":j_0"}) == []  # on the junction: still in b
    assert tr.step(12, {"v": "c"}) == [Traversal(1, 2, 5, 7)]
    assert tr.step(13, {"v": "c"}, stopped=["v"]) == []  # serves a customer on c
    assert tr.step(40, {"v": "a"}) == []
    assert tr.step(50, {}) == []  # gone from SUMO
    assert tr.step(51, {"v": "b"}) == []


def test_edge_estimates_shrink_to_the_class_prior_and_carry_turn_waits(demo_network) -> None:
    """An edge driven often gets its own mean and spread; a turn that waits longer gets
    that extra on its arc; unseen edges get the class prior fitted on the others."""
    net = demo_network
    model = _model(net)
    rng = np.random.default_rng(3)
    dst = net.arc_src.copy()
    for (_, b), k in net.arc_of.items():
        dst[k] = b
    i = next(e for e in range(len(net.edge_ids)) if (net.arc_src == e).sum() >= 2)
    j1, j2 = (int(dst[k]) for k in np.nonzero(net.arc_src == i)[0][:2])
    fixed = {j: float(net.arc_fixed[net.arc_of[(i, j)]]) for j in (j1, j2)}
    for _ in range(200):  # edge i: 20 s into j1, 40 s into j2
        model.add(Traversal(i, j1, 100.0, 20.0 + fixed[j1]))
        model.add(Traversal(i, j2, 100.0, 40.0 + fixed[j2]))
    others = [e for e in range(len(net.edge_ids)) if e != i]
    for e in rng.choice(others, 400):  # the rest: 2 x free flow
        k = int(np.nonzero(net.arc_src == e)[0][0])
        model.add(Traversal(int(e), int(dst[k]), 200.0, 2 * net.free_time[e] + float(net.arc_fixed[k])))
    est = model.estimate(300.0, fallback_factor=1.0)
    assert est.mean[i] == pytest.approx(30.0, rel=0.01)
    assert est.var[i] == pytest.approx(100.0, rel=0.05)
    assert est.turn_extra[net.arc_of[(i, j2)]] == pytest.approx(10.0 * 200 / (200 + PRIOR_WEIGHT), rel=0.02)
    assert est.turn_extra[net.arc_of[(i, j1)]] == pytest.approx(-10.0 * 200 / (200 + PRIOR_WEIGHT), rel=0.02)
    u = int(np.nonzero(model.bins[0].n == 0)[0][0])
    assert est.mean[u] == pytest.approx(2 * net.free_time[u], rel=0.05)
    assert est.classes["other"]["drives"] == 800


def test_quantile_times_are_mean_plus_z_sd_and_consistent_with_leg_matrices() -> None:
    """Planners see mean + z sd of a leg (variances summed along the path); the matrix the
    compiled search uses has bit-identical entries; ETAs see the mean."""
    net = SumoNetwork(DEMO_NET, leg_overhead=0.0)
    n = len(net.edge_ids)
    rng = np.random.default_rng(1)
    mean = net.free_time * (1 + rng.random(n))
    var = (0.3 * mean) ** 2
    net.set_learned_edge_times(mean, var, rng.normal(0, 2, len(net.arc_src)), 1.2816, wait=0.4 * mean)
    r = random.Random(2)
    edges = [net.edge_ids[r.randrange(n)] for _ in range(25)]
    pos = [Position(e, round(r.random() * net.edge_length(e), 2)) for e in edges]
    pos += [Position(pos[0].edge, max(0.0, pos[0].offset - 1)), Position(pos[0].edge, pos[0].offset + 0.5)]
    quant, _ = net.leg_matrices(pos)
    with net.expected_times():
        expect, _ = net.leg_matrices(pos)
        mean_ab = net.travel_time(pos[1], pos[2])
    for a in range(len(pos)):
        for b in range(len(pos)):
            if pos[a] != pos[b]:
                assert quant[a, b] == net.free_flow_time(pos[a], pos[b])
    route = net.route(pos[1], pos[2])
    inner = sum(var[net.index[e]] for e in route[1:-1])
    assert inner > 0
    sd = np.sqrt(net._var_between(pos[1], pos[2]))
    assert net.travel_time(pos[1], pos[2]) == pytest.approx(mean_ab + 1.2816 * sd)
    assert np.all(quant[expect > 0] > expect[expect > 0])


def test_saved_sums_give_the_same_estimates_and_only_on_their_own_net(tmp_path: Path, demo_network) -> None:
    """A warm start adds exactly the saved hourly sums (and the standardized errors that set z);
    a file from another net, a damaged file, or the key without learned times are refused."""
    net = demo_network
    model = _model(net)
    dst = net.arc_src.copy()
    for (_, b), k in net.arc_of.items():
        dst[k] = b
    rng = np.random.default_rng(7)
    for e in rng.choice(len(net.edge_ids), 500):
        k = int(np.nonzero(net.arc_src == e)[0][0])
        t = float(rng.uniform(0, 3 * 3600))
        model.add(Traversal(int(e), int(dst[k]), t, float(rng.uniform(1.2, 3.0)) * net.free_time[e] + 3.0))
    fp = net_fingerprint(net.edge_ids, net.arc_src)
    path = tmp_path / LEARNED_FILE
    save_learned(path, model, fp, [0.5, 1.5, -0.2])
    fresh = _model(net)
    assert load_learned(path, fresh, fp) == [0.5, 1.5, -0.2]
    assert fresh.drives == model.drives == 500 and sorted(fresh.bins) == sorted(model.bins)
    for t in (100.0, 5000.0, 9000.0):
        a, b = model.estimate(t, 1.5), fresh.estimate(t, 1.5)
        np.testing.assert_array_equal(a.mean, b.mean)
        np.testing.assert_array_equal(a.var, b.var)
        np.testing.assert_array_equal(a.turn_extra, b.turn_extra)
    with pytest.raises(ConfigError, match="another net"):
        load_learned(path, _model(net), fp + 1)
    bad = tmp_path / "bad.npz"
    bad.write_bytes(path.read_bytes()[:200])
    with pytest.raises(ConfigError, match="learned_warm_start"):
        load_learned(bad, _model(net), fp)
    with pytest.raises(ConfigError, match=r"needs network\.travel_times = learned"):
        load_config(DEMO_CONFIG, [f"network.learned_warm_start={path}"])


def test_learned_quantile_out_of_range_is_refused() -> None:
    """A quantile below the median would plan promises on optimistic times: refused."""
    with pytest.raises(ConfigError, match="learned_quantile"):
        load_config(DEMO_CONFIG, ["network.learned_quantile=0.3"])


@pytest.fixture(scope="module")
def signal_net(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The demo net with a traffic light at every junction (SUMO's guessed fixed-time plans)."""
    out = tmp_path_factory.mktemp("tls") / "demo_tls.net.xml"
    subprocess.run(
        ["netconvert", "-s", str(DEMO_NET), "--tls.guess", "true", "--tls.guess.threshold", "0",
         "-o", str(out), "--no-warnings"],
        check=True, capture_output=True,
    )  # fmt: skip
    return out


def _run(out: Path, net: Path, background: Path, mode: list[str]) -> dict:
    cfg = load_config(
        DEMO_CONFIG,
        [
            f"network.net_file={net}",
            "simulation.end=2100",
            "simulation.drain=1800",
            f"background.file={background}",
            "operator.online=insertion",
            "output.progress=false",
            *mode,
        ],
    )
    run(cfg, out)
    rep = audit_run(out)
    broken = [f for f in rep.findings if f.check.name not in ("LATE_PICKUP", "DETOUR_OVER")]
    assert not broken, broken[:3]  # promises may break under these signals; nothing else
    return json.loads((out / "kpis.json").read_text())


def test_learned_times_beat_calibrated_factors_under_signals(tmp_path: Path, signal_net: Path) -> None:
    """35 minutes on the demo net with signals and ~800 background cars/h: the ETAs on
    learned edge and turn times miss the realized arrivals by less (|error| median) than
    free flow x factor with SUMO's speed calibrated to it."""
    net = SumoNetwork(signal_net)
    rng = random.Random(5)
    trips = synthetic_requests(
        net.edge_ids, net.length.tolist(), net.distance, start=0.0, end=3000.0, rate_per_hour=800,
        min_direct_distance=300.0, rng=rng,
    )  # fmt: skip
    bg = tmp_path / "bg.csv"
    write_requests(bg, trips)
    factors = _run(tmp_path / "factors", signal_net, bg, ["network.travel_times=factors"])
    learned_mode = ["network.travel_times=learned", "network.learned_min_drives=300"]  # 20 vehicles
    learned = _run(tmp_path / "learned", signal_net, bg, learned_mode)
    info = learned["learned_travel_times"]
    assert info["updates"] > 3 and info["drives"] > 1000
    assert info["classes_at_last_update"]["signal"]["extra_s"] > 0  # the red-light wait
    err_f = factors["eta_error"]["relative_abs_median"]
    err_l = learned["eta_error"]["relative_abs_median"]
    assert err_l < err_f, (err_l, err_f)
    # a second run starting from the first's learned times: no warm-up on the factors
    warm_mode = [*learned_mode, f"network.learned_warm_start={tmp_path / 'learned' / LEARNED_FILE}"]
    warm = _run(tmp_path / "warm", signal_net, bg, warm_mode)["learned_travel_times"]
    assert warm["warm_start_drives"] == info["drives"]
    assert warm["drives"] > 2 * info["drives"] - 100  # its own drives on top
    assert warm["updates"] > info["updates"]  # learned times from the first batch on
    # with pre-bookings: the pre-booking plan is pushed one step before the first batch
    # gives the oracle the learned times; its ETAs are told again on them in that batch
    _run(tmp_path / "warm_pb", signal_net, bg, [*warm_mode, "demand.prebooking_share=0.5"])
    req = pd.read_csv(tmp_path / "warm_pb" / "requests.csv")
    stops = pd.read_csv(tmp_path / "warm_pb" / "vehicle_stops.csv").dropna(subset=["plan_time"])
    t_plan = req.loc[req["kind"] == "prebooked", "answer_time"].min()
    assert (req.loc[req["kind"] == "prebooked", "answer_time"] == t_plan).all()
    assert (stops["plan_time"] > t_plan).all()
    first_batch = stops["plan_time"].min()
    assert first_batch <= t_plan + 60 and (stops["plan_time"] == first_batch).sum() >= 5
    # z from the drives re-planned en route only: far fewer errors than from every drive
    assert info["z_drives"] == "all"
    driving = _run(tmp_path / "driving", signal_net, bg, [*learned_mode, "network.learned_z_drives=driving"])
    seen = driving["learned_travel_times"]["z_legs_seen"], info["z_legs_seen"]
    assert 3 * seen[0] < seen[1], seen
    # the detour limit on the 0.98-quantile: a wider z of the same errors, the run audited
    detour = _run(
        tmp_path / "detour", signal_net, bg, [*learned_mode, "network.learned_detour_quantile=0.98"]
    )
    d = detour["learned_travel_times"]
    assert d["detour_quantile"] == 0.98 and d["detour_z"] > d["z"] > 0


def test_a_drive_from_mid_edge_still_waits_at_its_end(demo_network) -> None:
    """The learned wait at an edge's end is paid in full from anywhere on the edge, and
    not at all by a drive that stops on the edge before its end."""
    net = SumoNetwork(DEMO_NET, leg_overhead=0.0)
    mean = 2 * net.free_time
    net.set_learned_edge_times(mean, np.zeros(len(mean)), wait=net.free_time.copy())
    k = 0
    i, j = int(net.arc_src[k]), next(b for (a, b), kk in net.arc_of.items() if kk == k)
    li, lj = net.length[i], net.length[j]
    a_end = Position(net.edge_ids[i], float(li))
    assert net.travel_time(a_end, Position(net.edge_ids[j], 0.0)) == pytest.approx(
        net.free_time[i] + net.arc_fixed[k]
    )
    half = Position(net.edge_ids[i], float(li / 2))
    assert net.travel_time(Position(net.edge_ids[i], 0.0), half) == pytest.approx(net.free_time[i] / 2)
    assert net.travel_time(half, Position(net.edge_ids[j], float(lj))) == pytest.approx(
        net.free_time[i] / 2 + net.free_time[i] + net.arc_fixed[k] + net.free_time[j]  # j: no wait
    )


def test_quantile_width_is_calibrated_on_the_fleets_drives(demo_network) -> None:
    """Drives that scatter twice as widely as the oracle's sd: z becomes the 0.9-quantile
    of their standardized errors (about 2 x 1.28), and the oracle plans with it."""
    net = SumoNetwork(DEMO_NET, leg_overhead=0.0)
    cfg = load_config(DEMO_CONFIG, ["network.travel_times=learned", "network.learned_min_drives=10"])
    upd = LearnedTimesUpdater(cfg, net)
    k = 0
    i, j = int(net.arc_src[k]), next(b for (_, b), kk in net.arc_of.items() if kk == k)
    for _ in range(20):
        upd.model.add(Traversal(i, j, 0.0, 3 * net.free_time[i] + float(net.arc_fixed[k])))
    upd.batch(60.0, None)  # type: ignore[arg-type]  # the learned updater reads no SUMO here
    assert upd.learns_legs and net.z == pytest.approx(1.2816, abs=1e-3)
    rng = np.random.default_rng(4)
    for e in rng.normal(0.0, 20.0, 2000):
        upd.leg(100.0, 400.0, 400.0 + e, 10.0)
    upd.batch(400.0, None)  # type: ignore[arg-type]
    assert net.z == pytest.approx(2 * 1.2816, rel=0.1)
    assert upd.kpis()["learned_travel_times"]["quantile_legs"] == 500


def test_a_warm_start_sets_z_from_its_own_drives_if_asked(tmp_path: Path, demo_network) -> None:
    """Saved errors twice as wide as this run's: with learned_warm_start_z saved they widen
    this run's z; with own they only give the starting z, and 2,000 of this run's own drives
    bring z back to the normal 1.28, while the saved sums still warm the edge times."""
    net = demo_network
    fp = net_fingerprint(net.edge_ids, net.arc_src)
    path = tmp_path / LEARNED_FILE
    rng = np.random.default_rng(11)
    saved = [float(e) for e in rng.normal(0.0, 2.0, 200)]
    src = _model(net)
    k = 0
    i, j = int(net.arc_src[k]), next(b for (_, b), kk in net.arc_of.items() if kk == k)
    for _ in range(20):
        src.add(Traversal(i, j, 0.0, 3 * net.free_time[i] + float(net.arc_fixed[k])))
    save_learned(path, src, fp, saved)
    z_saved = float(np.quantile(saved, 0.9))
    mode = [
        "network.travel_times=learned",
        "network.learned_min_drives=10",
        f"network.learned_warm_start={path}",
    ]
    own_errors = rng.normal(0.0, 1.0, 2000)
    z = {}
    for choice in ("saved", "own"):
        upd = LearnedTimesUpdater(
            load_config(DEMO_CONFIG, [*mode, f"network.learned_warm_start_z={choice}"]), net
        )
        assert upd.warm_drives == 20
        upd.batch(60.0, None)  # type: ignore[arg-type]  # the learned updater reads no SUMO here
        assert net.z == pytest.approx(z_saved)  # both start from the saved errors' z
        for e in own_errors[:30]:
            upd.leg(100.0, 400.0, 400.0 + 10.0 * e, 10.0)
        upd.batch(400.0, None)  # type: ignore[arg-type]
        z[choice, "30 own"] = net.z
        for e in own_errors[30:]:
            upd.leg(500.0, 800.0, 800.0 + 10.0 * e, 10.0)
        upd.batch(800.0, None)  # type: ignore[arg-type]
        z[choice, "2000 own"] = net.z
        info = upd.kpis()["learned_travel_times"]
        assert [t for t, _ in info["z_at_updates"]] == [60.0, 400.0, 800.0]
    # saved: 200 wide + 30 own errors set z; own: fewer than 50 own drives keep the saved z
    assert z["saved", "30 own"] == pytest.approx(float(np.quantile([*saved, *(own_errors[:30])], 0.9)))
    assert z["own", "30 own"] == pytest.approx(z_saved)
    assert z["own", "2000 own"] == pytest.approx(1.2816, abs=0.1)
    # the saved window is full of this run's errors by then either way (500 newest)
    assert z["saved", "2000 own"] == pytest.approx(z["own", "2000 own"])
    with pytest.raises(ConfigError, match="learned_warm_start_z"):
        load_config(DEMO_CONFIG, [*mode, "network.learned_warm_start_z=both"])


def test_a_departure_plans_the_leg_on_the_mean_with_its_sd() -> None:
    """The drive planned when a vehicle pulls out of a stop: the next stop's key, the
    departure time, the arrival on the mean and the sd of the leg (mean + z sd is what the
    planners see); no next stop, no leg; planning on the mean, no sd."""
    net = SumoNetwork(DEMO_NET, leg_overhead=0.0)
    n = len(net.edge_ids)
    rng = np.random.default_rng(8)
    mean = net.free_time * (1 + rng.random(n))
    net.set_learned_edge_times(mean, (0.3 * mean) ** 2, None, 1.2816)
    r = random.Random(3)
    a, b, c = (Position(e, round(net.edge_length(e) / 2, 2)) for e in r.sample(net.edge_ids, 3))
    queue = [Stop(StopKind.PICKUP, "r1", b), Stop(StopKind.DROPOFF, "r1", c)]
    key, plan_t, planned, sd = departure_leg(queue, a, 500.0, net)  # type: ignore[misc]
    with net.expected_times():
        expected = net.travel_time(a, b, 500.0)
    assert key == ("r1", StopKind.PICKUP) and plan_t == 500.0
    assert planned == pytest.approx(500.0 + expected)
    assert sd > 1.0 and net.travel_time(a, b, 500.0) == pytest.approx(expected + 1.2816 * sd)
    assert departure_leg([], a, 500.0, net) is None
    net.set_learned_edge_times(mean, (0.3 * mean) ** 2, None, 0.0)
    assert departure_leg(queue, a, 500.0, net)[3] == 0.0  # type: ignore[index]


@pytest.mark.parametrize(("drives", "counted"), [("driving", False), ("all", True)])
def test_departures_teach_z_only_with_all_drives_and_learned_times(drives: str, counted: bool) -> None:
    """Drives planned at a departure count for z with learned_z_drives all, and only once
    the planners see learned times (not the pre-booking plan on the hourly factors)."""
    net = SumoNetwork(DEMO_NET, leg_overhead=0.0)
    mode = [
        "network.travel_times=learned",
        "network.learned_min_drives=10",
        f"network.learned_z_drives={drives}",
    ]
    upd = LearnedTimesUpdater(load_config(DEMO_CONFIG, mode), net)
    assert not upd.learns_departures and not upd.learns_legs
    k = 0
    i, j = int(net.arc_src[k]), next(b for (_, b), kk in net.arc_of.items() if kk == k)
    for _ in range(20):
        upd.model.add(Traversal(i, j, 0.0, 3 * net.free_time[i] + float(net.arc_fixed[k])))
    upd.batch(60.0, None)  # type: ignore[arg-type]  # the learned updater reads no SUMO here
    assert upd.learns_legs and upd.learns_departures is counted
    with pytest.raises(ConfigError, match="learned_z_drives"):
        load_config(DEMO_CONFIG, [*mode[:2], "network.learned_z_drives=some"])


def test_the_detour_limit_can_be_checked_on_a_higher_quantile(demo_network) -> None:
    """``learned_detour_quantile``: the detour z is that quantile of the same errors, and a
    ride alone's limit loses (detour z - z) sd of its direct leg, so that checking it on
    the planners' quantile means checking it on the detour's. Off (or not above z): 0."""
    net = SumoNetwork(DEMO_NET, leg_overhead=0.0)
    n = len(net.edge_ids)
    rng = np.random.default_rng(5)
    mean = net.free_time * (1 + rng.random(n))
    net.set_learned_edge_times(mean, (0.3 * mean) ** 2, np.zeros(len(net.arc_src)), 1.2816)
    a = Position(net.edge_ids[0], 0.0)
    b = next(Position(e, 0.0) for e in net.edge_ids[1:] if net.route(a, Position(e, 0.0))[1:-1])
    with net.expected_times():
        m = net.travel_time(a, b, 0.0)
    sd = (net.travel_time(a, b, 0.0) - m) / 1.2816
    assert sd > 0
    assert net.detour_margin(a, b, 0.0) == 0.0  # no detour z: the planners' quantile
    net.set_detour_z(1.0)
    assert net.detour_margin(a, b, 0.0) == 0.0  # below z: never a wider limit
    net.set_detour_z(2.5)
    assert net.detour_margin(a, b, 0.0) == pytest.approx((2.5 - 1.2816) * sd)
    assert m + 1.2816 * sd + net.detour_margin(a, b, 0.0) == pytest.approx(m + 2.5 * sd)
    with net.expected_times():
        assert net.detour_margin(a, b, 0.0) == 0.0
    with pytest.raises(NetworkError, match="detour z"):
        net.set_detour_z(-1.0)

    mode = ["network.travel_times=learned", "network.learned_min_drives=10"]
    fresh = SumoNetwork(DEMO_NET, leg_overhead=0.0)
    upd = LearnedTimesUpdater(
        load_config(DEMO_CONFIG, [*mode, "network.learned_detour_quantile=0.97"]), fresh
    )
    assert upd.detour_z == pytest.approx(1.8808, abs=1e-3)  # the normal z of 0.97 until calibrated
    k = 0
    i, j = int(fresh.arc_src[k]), next(bb for (_, bb), kk in fresh.arc_of.items() if kk == k)
    for _ in range(20):
        upd.model.add(Traversal(i, j, 0.0, 3 * fresh.free_time[i] + float(fresh.arc_fixed[k])))
    errors = rng.standard_t(3, 500) * 10.0  # heavy-tailed: the 0.97-quantile is far out
    for e in errors:
        upd.leg(100.0, 400.0, 400.0 + e, 10.0)
    upd.batch(400.0, None)  # type: ignore[arg-type]  # the learned updater reads no SUMO here
    assert fresh.z == pytest.approx(np.quantile(errors / 10.0, 0.9))
    assert fresh.detour_z == pytest.approx(np.quantile(errors / 10.0, 0.97))
    info = upd.kpis()["learned_travel_times"]
    assert info["detour_quantile"] == 0.97 and info["detour_z"] == fresh.detour_z
    plain = LearnedTimesUpdater(load_config(DEMO_CONFIG, mode), SumoNetwork(DEMO_NET, leg_overhead=0.0))
    assert plain.detour_z == 0.0 and plain.kpis()["learned_travel_times"]["detour_z"] is None


def test_etas_timed_through_the_signal_plans_are_closer_and_change_no_decision(
    tmp_path: Path, signal_net: Path
) -> None:
    """The same 35 minutes with signals and background traffic, once with the ETAs timed
    through the fixed-time signal plans: every stop is reached at the same time (the
    planners, the promises and the learned z keep their times), and the ETAs miss the
    realized arrivals by less than the learned means do."""
    net = SumoNetwork(signal_net)
    trips = synthetic_requests(
        net.edge_ids, net.length.tolist(), net.distance, start=0.0, end=3000.0, rate_per_hour=800,
        min_direct_distance=300.0, rng=random.Random(5),
    )  # fmt: skip
    bg = tmp_path / "bg.csv"
    write_requests(bg, trips)
    learned_mode = ["network.travel_times=learned", "network.learned_min_drives=300"]
    plain = _run(tmp_path / "plain", signal_net, bg, learned_mode)
    timed = _run(tmp_path / "timed", signal_net, bg, [*learned_mode, "network.signal_timed_etas=true"])
    stops = {k: pd.read_csv(tmp_path / k / "vehicle_stops.csv") for k in ("plain", "timed")}
    same = ["vehicle", "edge", "offset", "arrival", "departure", "kind", "boarded", "alighted", "plan_time"]
    pd.testing.assert_frame_equal(stops["plain"][same], stops["timed"][same])
    assert (stops["plain"]["planned_arrival"] != stops["timed"]["planned_arrival"]).mean() > 0.5
    assert plain["learned_travel_times"]["z"] == timed["learned_travel_times"]["z"]
    err_plain = plain["eta_error"]["relative_abs_median"]
    err_timed = timed["eta_error"]["relative_abs_median"]
    assert err_timed < 0.8 * err_plain, (err_timed, err_plain)
