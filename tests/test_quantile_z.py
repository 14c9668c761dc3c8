"""The width z of the learned times' quantile at the start of a run (``network.quantile_z``)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from prebook_sumo.config import load_config
from prebook_sumo.errors import ConfigError, NetworkError
from prebook_sumo.model import Position
from prebook_sumo.network.learned_times import Traversal
from prebook_sumo.network.oracle import SumoNetwork
from prebook_sumo.network.quantile_z import QUANTILE_MIN_LEGS, ZRule, calibrated_z
from prebook_sumo.simulation.times import LearnedTimesUpdater

from conftest import DEMO_CONFIG, DEMO_NET

Z90 = 1.2816


def test_without_a_prior_z_is_the_start_until_enough_errors_then_their_quantile() -> None:
    """No prior errors: the starting z holds for 49 errors, the 50th makes it their quantile."""
    rule = ZRule.of(0.9, 2.0, 0, True)
    errors = list(np.linspace(0.0, 1.0, QUANTILE_MIN_LEGS))
    assert rule.z(errors[:-1]) == 2.0 and not rule.calibrated(errors[:-1])
    assert rule.calibrated(errors) and rule.z(errors) == pytest.approx(float(np.quantile(errors, 0.9)))
    assert ZRule.of(0.9, None, 0, True).z([]) == pytest.approx(Z90, abs=1e-4)  # none: the normal z


def test_a_prior_shrinks_the_first_errors_quantile_towards_the_start() -> None:
    """k prior errors: z = (n q + k start) / (n + k) from the first error on, so 10 errors
    move it a little and 500 almost all the way."""
    rule = ZRule.of(0.9, 2.0, 25, True)
    few = [0.5] * 10
    assert rule.calibrated(few)
    assert rule.z(few) == pytest.approx((10 * 0.5 + 25 * 2.0) / 35)
    many = [0.5] * 500
    assert rule.z(many) == pytest.approx((500 * 0.5 + 25 * 2.0) / 525)
    assert rule.z([]) == 2.0 and not rule.calibrated([])


def test_without_calibration_z_stays_at_the_start() -> None:
    """learned_calibrate_quantile false: errors never move z."""
    rule = ZRule.of(0.9, 1.7, 25, False)
    assert rule.z([5.0] * 500) == 1.7 and not rule.calibrated([5.0] * 500)


def test_calibrated_z_is_clipped() -> None:
    """A run whose drives are all early (or absurdly late) cannot plan below the mean or on 6+ sd."""
    assert calibrated_z([-3.0] * 60, 0.9) == 0.0
    assert calibrated_z([50.0] * 60, 0.9) == 6.0


def test_a_z_only_update_keeps_the_rows_and_scales_the_spread(demo_network) -> None:
    """set_quantile_z changes the quantile the planners see without recomputing rows; the
    mean stays; a negative or non-finite z is refused."""
    net = SumoNetwork(DEMO_NET, leg_overhead=0.0)
    mean = 1.5 * net.free_time
    net.set_learned_edge_times(mean, (0.3 * mean) ** 2, None, Z90)
    a, b = Position(net.edge_ids[0], 1.0), Position(net.edge_ids[-1], 1.0)
    q1 = net.travel_time(a, b)
    with net.expected_times():
        m = net.travel_time(a, b)
    rows = dict(net._rows)
    net.set_quantile_z(2 * Z90)
    assert net._rows == rows  # nothing recomputed
    assert net.travel_time(a, b) == pytest.approx(m + 2 * (q1 - m))
    with net.expected_times():
        assert net.travel_time(a, b) == pytest.approx(m)
    for bad in (-0.1, math.nan, math.inf):
        with pytest.raises(NetworkError, match="quantile z"):
            net.set_quantile_z(bad)


def _updater(net: SumoNetwork, *sets: str) -> LearnedTimesUpdater:
    cfg = load_config(DEMO_CONFIG, ["network.travel_times=learned", "network.learned_min_drives=10", *sets])
    upd = LearnedTimesUpdater(cfg, net)
    k = 0
    i, j = int(net.arc_src[k]), next(b for (_, b), kk in net.arc_of.items() if kk == k)
    for _ in range(20):
        upd.model.add(Traversal(i, j, 0.0, 3 * net.free_time[i] + float(net.arc_fixed[k])))
    return upd


@pytest.mark.parametrize(("update", "z_at_120"), [("batch", "wide"), ("oracle", "start")])
def test_z_follows_the_errors_at_every_batch_or_only_at_oracle_updates(update: str, z_at_120: str) -> None:
    """Errors twice as wide as the oracle's sd, in by the second batch: with learned_z_update
    batch the oracle plans on their z from that batch (60 s after the first learned times),
    with oracle only from the next edge-time update (300 s)."""
    net = SumoNetwork(DEMO_NET, leg_overhead=0.0)
    upd = _updater(net, f"network.learned_z_update={update}", "network.learned_initial_z=1.6")
    upd.batch(0.0, None)  # type: ignore[arg-type]  # the learned updater reads no SUMO here
    assert net.z == pytest.approx(1.6)  # the configured start, not the normal 1.28
    errors = np.random.default_rng(4).normal(0.0, 2.0, 400)
    for e in errors:
        upd.leg(10.0, 100.0, 100.0 + 10.0 * e, 10.0)
    upd.batch(60.0, None)  # type: ignore[arg-type]
    upd.batch(120.0, None)  # type: ignore[arg-type]
    wide = float(np.quantile(errors, 0.9))
    assert net.z == pytest.approx(wide if z_at_120 == "wide" else 1.6)
    info = upd.kpis()["learned_travel_times"]
    assert info["z_calibrated_at_s"] == (60.0 if update == "batch" else None)
    assert info["z_batch_changes"] == (1 if update == "batch" else 0)  # 120 s: no new error
    assert [t for t, _ in info["z_at_updates"]] == [0.0]
    upd.batch(300.0, None)  # type: ignore[arg-type]
    assert net.z == pytest.approx(wide) and info["z_start"] == pytest.approx(1.6)


def test_a_prior_gives_z_from_the_first_errors() -> None:
    """With learned_z_prior_errors the oracle's z moves from the starting z with the first
    errors (fewer than the 50 that calibrate z without a prior)."""
    net = SumoNetwork(DEMO_NET, leg_overhead=0.0)
    upd = _updater(
        net,
        "network.learned_initial_z=2.0",
        "network.learned_z_prior_errors=25",
        "network.learned_z_update=batch",
    )
    upd.batch(0.0, None)  # type: ignore[arg-type]
    for _ in range(25):
        upd.leg(10.0, 100.0, 100.0, 10.0)  # on time: error 0
    upd.batch(60.0, None)  # type: ignore[arg-type]
    assert net.z == pytest.approx(1.0)  # halfway: 25 errors at 0, 25 pseudo-errors at 2


@pytest.mark.parametrize(
    ("key", "value"),
    [("learned_initial_z", "-1"), ("learned_initial_z", "7"), ("learned_z_prior_errors", "-3"),
     ("learned_z_update", "sometimes")],
)  # fmt: skip
def test_bad_z_keys_are_refused(key: str, value: str) -> None:
    """A negative or huge starting z, negative prior errors or an unknown update mode: refused."""
    with pytest.raises(ConfigError, match=key):
        load_config(DEMO_CONFIG, ["network.travel_times=learned", f"network.{key}={value}"])
