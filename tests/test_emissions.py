"""Emissions: SUMO's HBEFA model on the fleet and the background, totals in kpis.json."""

from __future__ import annotations

import json
import random
from pathlib import Path

import pytest

from prebook_sumo.config import load_config
from prebook_sumo.data.demand import synthetic_requests, write_requests
from prebook_sumo.errors import ConfigError
from prebook_sumo.network.oracle import SumoNetwork
from prebook_sumo.results.emissions import read_emissions
from prebook_sumo.simulation.loop import run
from prebook_sumo.sumo.session import EMISSIONS_ALL, EMISSIONS_FLEET

from conftest import DEMO_CONFIG

pytestmark = pytest.mark.sumo

SHORT = ["simulation.end=1200", "simulation.drain=600", "output.progress=false", "emissions.enabled=true"]


def _background(path: Path, net: SumoNetwork) -> Path:
    trips = synthetic_requests(
        net.edge_ids, net.length.tolist(), net.distance, start=0.0, end=3600.0, rate_per_hour=600,
        min_direct_distance=300.0, rng=random.Random(9),
    )  # fmt: skip
    write_requests(path, trips)
    return path


def test_fleet_and_city_emissions_with_background(tmp_path: Path, demo_network) -> None:
    """A petrol fleet among background cars: both emit, the fleet's share is between 0 and
    1, hourly rows add up to the totals, and the fleet's CO2 per km is that of a car."""
    bg = _background(tmp_path / "bg.csv", demo_network)
    out = tmp_path / "petrol"
    run(load_config(DEMO_CONFIG, [*SHORT, f"background.file={bg}"]), out)
    k = json.loads((out / "kpis.json").read_text())["emissions"]
    assert k["fleet_class"] == "HBEFA4/PC_petrol_Euro-6ab"
    assert 0 < k["fleet"]["co2_kg"] < k["all"]["co2_kg"]
    assert 0 < k["fleet_share_co2"] < 1 and 0 < k["fleet_share_nox"] < 1
    assert sum(r["fleet"]["co2_kg"] for r in k["per_hour"]) == pytest.approx(k["fleet"]["co2_kg"], rel=1e-3)
    fleet_km = json.loads((out / "kpis.json").read_text())["fleet_km"]["total"]
    assert 80 < 1000 * k["fleet"]["co2_kg"] / fleet_km < 400  # g CO2 per km of a petrol car
    assert (out / EMISSIONS_ALL).is_file() and (out / EMISSIONS_FLEET).is_file()


def test_battery_electric_fleet_emits_no_co2_but_uses_electricity(tmp_path: Path) -> None:
    """With a BEV class the fleet's tailpipe CO2 and NOx are zero and its electricity is not."""
    out = tmp_path / "bev"
    run(load_config(DEMO_CONFIG, [*SHORT, "emissions.fleet_class=HBEFA4/PC_BEV"]), out)
    k = json.loads((out / "kpis.json").read_text())["emissions"]
    assert k["fleet"]["co2_kg"] == 0 and k["fleet"]["nox_g"] == 0
    assert k["fleet"]["electricity_kwh"] > 0
    hours = read_emissions(out / EMISSIONS_FLEET)
    assert list(hours) == [0.0]


def test_emissions_off_by_default_and_bad_class_refused(tmp_path: Path) -> None:
    """No emission files unless asked; an unknown class is a config error naming the key."""
    out = tmp_path / "off"
    run(load_config(DEMO_CONFIG, ["simulation.end=300", "output.progress=false"]), out)
    assert "emissions" not in json.loads((out / "kpis.json").read_text())
    assert not (out / EMISSIONS_ALL).exists()
    with pytest.raises(ConfigError, match=r"emissions\.fleet_class"):
        load_config(DEMO_CONFIG, ["emissions.fleet_class=diesel"])
