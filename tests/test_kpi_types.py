"""Typed KPIs: attributes, the dict/JSON view with exactly the structure of kpis.json."""

from __future__ import annotations

import dataclasses
import json
import math

import pandas as pd
import pytest

from prebook_sumo.model import ServiceParams
from prebook_sumo.results.kpi import RunInfo, compute, compute_kpis
from prebook_sumo.results.kpi_types import BackgroundTrips, BusyEdge, EdgeTraffic, Kpis
from prebook_sumo.results.writers import read_stops
from synthetic_runs import BOARDING, MAX_DETOUR, MAX_WAIT, request_rows, stop_rows

from conftest import ROOT

GOLDEN = ROOT / "tests" / "golden"
PARAMS = ServiceParams(max_wait=MAX_WAIT, max_detour=MAX_DETOUR, boarding_time=BOARDING)
# sections of the golden kpis.json that depend only on requests.csv and vehicle_stops.csv
TABLE_SECTIONS = ("requests", "served", "rejected", "unfinished", "by_kind", "wait_s", "detour")
TABLE_SECTIONS += ("direct_km_served", "promises", "eta_error", "interrupted")


def _synthetic(**info) -> Kpis:
    run = RunInfo(fleet_size=1, start=0.0, end=3600.0, wall_seconds=math.nan, **info)
    return compute(request_rows(), stop_rows(), {"v0": 7000.0}, PARAMS, run)


def _shape(o):
    if isinstance(o, dict):
        return {k: _shape(v) for k, v in o.items()}
    if isinstance(o, list):
        return [_shape(v) for v in o[:1]]
    return None


@pytest.mark.parametrize("case", ["demo", "demo_pb25"])
def test_golden_tables_give_golden_kpis(case):
    """compute() over the golden run's tables gives the golden kpis.json: every section
    that depends on the tables alone is equal, and the structure (keys, their order,
    nesting) is the same throughout."""
    golden = json.loads((GOLDEN / case / "kpis.json").read_text())
    requests = pd.read_csv(GOLDEN / case / "requests.csv", dtype={"id": str, "vehicle": str})
    stops = read_stops(GOLDEN / case / "vehicle_stops.csv")
    odometers = stops.groupby("vehicle")["odometer"].max().to_dict()
    traffic = EdgeTraffic(1000.0, tuple(BusyEdge(f"e{i}", 10.0 - i) for i in range(10)))
    info = RunInfo(fleet_size=20, start=0.0, end=3600.0, wall_seconds=1.0, step_length=1.0)
    kpis = compute(requests, stops, odometers, ServiceParams(), info, traffic=traffic)
    got = kpis.to_dict()
    assert json.dumps(_shape(got)) == json.dumps(_shape(golden))  # same keys in the same order
    for key in TABLE_SECTIONS:
        assert got[key] == golden[key], key


def test_attributes_and_dict_view_agree():
    k = _synthetic()
    d = k.to_dict()
    assert k.served == d["served"] == k["served"] == 3
    assert k.by_kind.prebooked.requests == d["by_kind"]["prebooked"]["requests"] == 1
    assert k.by_kind.of("on_demand").wait.median == d["by_kind"]["on_demand"]["wait_s"]["median"] == 10.0
    assert k.promises.lateness.max == d["promises"]["lateness_s"]["max"] == pytest.approx(6.0)
    assert k.fleet_km.total == d["fleet_km"]["total"] == 7.0
    assert dict(k) == d and list(k) == list(d) and len(k) == len(d)
    assert json.loads(k.to_json()) == d


def test_nan_becomes_null_and_missing_sections_are_left_out():
    """Non-finite numbers are written as null; traffic appears only with edgeData."""
    k = _synthetic()
    assert k.wall_seconds.total is None and k.to_dict()["wall_seconds"]["total"] is None
    assert "traffic" not in k and "background_trips" not in k
    assert "NaN" not in k.to_json()


def test_sections_come_after_interrupted_and_background_trips_last():
    """Sections added by the loop follow "interrupted", as writers always wrote them."""
    trips = BackgroundTrips(3, 2, 1.5, 100.0, 20.0, None)
    k = _synthetic().with_background_trips(trips).with_sections(live_travel_times={"updates": 4})
    keys = list(k.to_dict())
    assert keys[-3:] == ["interrupted", "live_travel_times", "background_trips"]
    assert k["background_trips"]["mean_depart_delay_s"] is None


def test_kpis_are_immutable():
    """Frozen: neither the attributes nor the dict view can change them."""
    k = _synthetic()
    with pytest.raises(dataclasses.FrozenInstanceError):
        k.served = 0  # type: ignore[misc]
    d = k.to_dict()
    d["served"] = 0
    d["by_kind"]["on_demand"]["served"] = 0
    assert k["served"] == 3 and k.to_dict()["by_kind"]["on_demand"]["served"] == 2


def test_compute_kpis_adapter_is_the_dict():
    """The entry point RunOutputs calls returns the same dict as compute().to_dict()."""
    info = RunInfo(fleet_size=1, start=0.0, end=3600.0)
    args = (request_rows(), stop_rows(), {"v0": 7000.0}, PARAMS, info)
    assert compute_kpis(*args) == compute(*args).to_dict()


@pytest.mark.parametrize("case", ["demo", "demo_pb25"])
def test_kpis_json_reads_back_to_the_same_text(case):
    """Kpis.from_dict inverts to_dict: a kpis.json read back and written again is the
    same text, byte for byte (sections the loop added included)."""
    text = (GOLDEN / case / "kpis.json").read_text()
    kpis = Kpis.from_dict(json.loads(text))
    assert kpis.to_json() == text
    assert kpis.traffic is not None and kpis.traffic.busiest_edges[0].entered > 0


def test_from_dict_names_what_is_missing():
    d = _synthetic().to_dict()
    del d["promises"]["by_kind"]["prebooked"]
    with pytest.raises(ValueError, match=r"kpis\.promises\.by_kind: lacks 'prebooked'"):
        Kpis.from_dict(d)
