"""The net's rows on disk: the same rows as computed, reused, never stale, never for live times."""

from __future__ import annotations

import numpy as np
import pytest

from prebook_sumo.config import load_config
from prebook_sumo.errors import NetworkError
from prebook_sumo.model import Position
from prebook_sumo.network.oracle import SumoNetwork
from prebook_sumo.scenario import build_network

from conftest import DEMO_CONFIG, DEMO_NET


def test_rows_from_the_store_equal_computed_rows(tmp_path):
    ref = SumoNetwork(DEMO_NET, precompute=False)
    net = SumoNetwork(DEMO_NET, precompute=False)
    net.use_row_cache(tmp_path)
    (store,) = tmp_path.glob("rows-*")
    assert (store / "done.json").is_file()
    for i in range(0, len(ref.edge_ids), 7):
        a, b = ref._row(i), net._row(i)
        assert np.array_equal(a.time, b.time) and np.array_equal(a.dist, b.dist)
        assert np.array_equal(a.pred, b.pred)
    p, q = Position(ref.edge_ids[3], 1.0), Position(ref.edge_ids[-5], 2.0)
    assert net.travel_time(p, q, 8 * 3600) == ref.travel_time(p, q, 8 * 3600)
    assert net.route(p, q) == ref.route(p, q)
    # a second oracle reads the same store, without building it again
    mtime = (store / "time.npy").stat().st_mtime_ns
    again = SumoNetwork(DEMO_NET, precompute=False)
    again.use_row_cache(tmp_path)
    assert (store / "time.npy").stat().st_mtime_ns == mtime
    assert len(list(tmp_path.glob("rows-*"))) == 1


def test_another_penalty_gets_its_own_store(tmp_path):
    SumoNetwork(DEMO_NET, precompute=False).use_row_cache(tmp_path)
    other = SumoNetwork(DEMO_NET, precompute=False, minor_link_penalty=7.0)
    other.use_row_cache(tmp_path)
    assert len(list(tmp_path.glob("rows-*"))) == 2
    ref = SumoNetwork(DEMO_NET, precompute=False, minor_link_penalty=7.0)
    assert np.array_equal(other._row(5).time, ref._row(5).time)


def test_live_times_leave_the_store(tmp_path):
    """Live edge times replace the graph: rows are computed for them, not read from disk."""
    net = SumoNetwork(DEMO_NET, precompute=False)
    net.use_row_cache(tmp_path)
    slow = net.free_time * 1.7
    net.set_live_edge_times(slow)
    ref = SumoNetwork(DEMO_NET, precompute=False)
    ref.set_live_edge_times(slow)
    assert np.array_equal(net._row(4).time, ref._row(4).time)
    assert not np.array_equal(net._row(4).time, SumoNetwork(DEMO_NET, precompute=False)._row(4).time)
    with pytest.raises(NetworkError, match="free-flow"):
        net.use_row_cache(tmp_path)


def test_config_key_builds_and_reads_the_store(tmp_path):
    cfg = load_config(DEMO_CONFIG, [f"network.row_cache={tmp_path / 'rows'}"])
    net = build_network(cfg)
    assert len(list((tmp_path / "rows").glob("rows-*/done.json"))) == 1
    ref = SumoNetwork(DEMO_NET)
    p, q = Position(ref.edge_ids[0], 0.0), Position(ref.edge_ids[9], 3.0)
    assert net.distance(p, q) == ref.distance(p, q)


def test_unwritable_cache_folder_is_one_clear_error(tmp_path):
    blocker = tmp_path / "file"
    blocker.write_text("not a folder")
    with pytest.raises(NetworkError, match=r"network\.row_cache: cannot write"):
        SumoNetwork(DEMO_NET, precompute=False).use_row_cache(blocker / "rows")
