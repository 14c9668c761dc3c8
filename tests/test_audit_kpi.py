"""The audit catches broken promises, and KPIs are computed as documented."""

from __future__ import annotations

import shutil
from pathlib import Path

import pandas as pd
import pytest

from prebook_sumo.config import load_config
from prebook_sumo.results.audit import audit_run
from prebook_sumo.results.kpi import distance_split
from prebook_sumo.simulation.loop import run

from conftest import DEMO_CONFIG


@pytest.fixture(scope="module")
def demo_run(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("run")
    cfg = load_config(DEMO_CONFIG, ["simulation.end=900", "operator.online=insertion"])
    run(cfg, out, progress=False)
    return out


def _tampered(src: Path, dst: Path, edit) -> Path:
    shutil.copytree(src, dst)
    req = pd.read_csv(dst / "requests.csv", dtype={"id": str, "vehicle": str})
    edit(req)
    req.to_csv(dst / "requests.csv", index=False)
    return dst


def test_untouched_run_passes(demo_run):
    assert audit_run(demo_run).strict_ok


@pytest.mark.parametrize(
    ("name", "needle"),
    [
        ("late", "after t_e + max wait"),
        ("early", "before t_e"),
        ("dup", "more than once"),
        ("status", "has status"),
    ],
)
def test_audit_detects_violations(demo_run, tmp_path, name, needle):
    """Tampered outputs fail the audit with a message naming the problem."""

    def apply(req: pd.DataFrame) -> None:
        m = req["status"] == "served"
        if name == "late":
            req.loc[m, "pickup_time"] = req.loc[m, "earliest_pickup"] + 400
        elif name == "early":
            req.loc[m, "pickup_time"] = req.loc[m, "earliest_pickup"] - 5
        elif name == "dup":
            req["id"] = "same"
        else:
            req["status"] = "lost"

    rep = audit_run(_tampered(demo_run, tmp_path / name, apply))
    assert not rep.strict_ok
    found = rep.promise_breaks if name == "late" else rep.violations
    assert any(needle in v for v in found), found[:3]


def test_audit_detects_long_ride(demo_run, tmp_path):
    def apply(req: pd.DataFrame) -> None:
        m = req["status"] == "served"
        req.loc[m, "in_vehicle_time"] = req.loc[m, "direct_time"] * 2 + 60

    rep = audit_run(_tampered(demo_run, tmp_path / "ride", apply))
    assert rep.ok and not rep.strict_ok
    assert any("rode" in v for v in rep.promise_breaks)


def test_audit_detects_over_capacity(demo_run, tmp_path):
    dst = tmp_path / "cap"
    shutil.copytree(demo_run, dst)
    stops = pd.read_csv(dst / "vehicle_stops.csv", dtype=str, keep_default_na=False)
    stops.loc[0, "occupancy_after"] = "9"
    stops.to_csv(dst / "vehicle_stops.csv", index=False)
    rep = audit_run(dst)
    assert any("occupancy" in v for v in rep.violations)


@pytest.mark.parametrize(("below_stop_log", "flagged"), [(0.004, False), (0.5, True)])
def test_final_odometer_below_the_stop_log(demo_run, tmp_path, below_stop_log, flagged):
    """A vehicle parked since its last stop has a final odometer equal to that stop's
    reading, which vehicle_stops.csv rounds to 0.01 m (found on Manhattan: 16236.5 m vs
    16236.5 m flagged); rounding is tolerated, a real gap is not."""
    dst = tmp_path / "odo"
    shutil.copytree(demo_run, dst)
    stops = pd.read_csv(dst / "vehicle_stops.csv")
    vid = stops["vehicle"].iloc[0]
    odo = pd.read_csv(dst / "vehicle_odometers.csv")
    odo.loc[odo["vehicle"] == vid, "odometer"] = (
        stops[stops["vehicle"] == vid]["odometer"].max() - below_stop_log
    )
    odo.to_csv(dst / "vehicle_odometers.csv", index=False)
    rep = audit_run(dst)
    assert any("beyond its final odometer" in v for v in rep.violations) == flagged


def test_distance_split_hand_computed():
    """Empty/occupied km follow the occupancy after each stop."""
    stops = pd.DataFrame(
        {
            "vehicle": ["v", "v", "v"],
            "arrival": [10, 20, 30],
            "odometer": [1000.0, 3000.0, 3500.0],
            "occupancy_after": [1, 0, 1],
        }
    )
    km = distance_split(stops, {"v": 4500.0})
    # 0-1000 empty, 1000-3000 occupied, 3000-3500 empty, 3500-4500 occupied
    assert km == pytest.approx({"total": 4.5, "empty": 1.5, "occupied": 3.0})


def test_kpis_match_tables(demo_run):
    """kpis.json counts agree with requests.csv."""
    import json

    k = json.loads((demo_run / "kpis.json").read_text())
    req = pd.read_csv(demo_run / "requests.csv")
    assert k["served"] == (req["status"] == "served").sum()
    served = req[req["status"] == "served"]
    assert k["wait_s"]["median"] == pytest.approx(served["wait"].median())
    assert k["direct_km_served"] == pytest.approx(served["direct_distance"].sum() / 1000)
