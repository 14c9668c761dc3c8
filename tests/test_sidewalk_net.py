"""Nets whose lane 0 is a sidewalk: the fleet stops on the rightmost lane cars may use."""

from __future__ import annotations

import shutil
import subprocess
from pathlib import Path

import pandas as pd
import pytest

from prebook_sumo.baseline import run_baseline
from prebook_sumo.config import load_config
from prebook_sumo.results.audit import audit_run
from prebook_sumo.simulation.loop import run

from conftest import DEMO_CONFIG

SHORT = [
    "simulation.end=600",
    "fleet.size=3",
    "demand.synthetic.min_direct_distance=100",
    "operator.online=insertion",
]


@pytest.fixture(scope="module")
def sidewalk_net(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A 4x4 grid of one-lane streets with guessed sidewalks (lane 0 pedestrian-only)."""
    if shutil.which("netgenerate") is None:
        pytest.fail("netgenerate is not on PATH (pip install eclipse-sumo)")
    net = tmp_path_factory.mktemp("sidewalk") / "sidewalk.net.xml"
    subprocess.run(
        [
            "netgenerate",
            "--grid",
            "--grid.number",
            "4",
            "--grid.length",
            "150",
            "--default.lanenumber",
            "1",
            "--sidewalks.guess",
            "true",
            "--seed",
            "1",
            "-o",
            str(net),
        ],
        check=True,
        capture_output=True,
    )
    text = net.read_text()
    assert 'index="0" allow="pedestrian"' in text, "the generated net has no sidewalk lane 0"
    return net


def test_run_on_sidewalk_net_stops_on_car_lane(sidewalk_net: Path, tmp_path: Path):
    """Calibration, fleet insertion and every stop work when lane 0 is a sidewalk."""
    cfg = load_config(DEMO_CONFIG, [*SHORT, f"network.net_file={sidewalk_net}"])
    k = run(cfg, tmp_path, progress=False).kpis
    assert k["served"] > 0
    assert audit_run(tmp_path).ok
    stops = pd.read_csv(tmp_path / "vehicle_stops.csv")
    assert len(stops) > 0


def test_baseline_on_sidewalk_net(sidewalk_net: Path, tmp_path: Path):
    """SUMO's own dispatcher runs on the same net (idle taxis park on the car lane)."""
    cfg = load_config(DEMO_CONFIG, [*SHORT, f"network.net_file={sidewalk_net}"])
    k = run_baseline(cfg, "greedy", tmp_path, progress=False).kpis
    assert k["requests"] > 0
    assert audit_run(tmp_path).ok
