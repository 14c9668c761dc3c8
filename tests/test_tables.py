"""Parquet tables (``output.table_format: parquet`` / ``run --format parquet``): the same rows
and values as the CSV files, with lon/lat next to edge/offset on geo-referenced nets."""

from __future__ import annotations

import re
from pathlib import Path

import pandas as pd
import pytest
import sumolib

from prebook_sumo.cli.main import main
from prebook_sumo.results.tables import REQUESTS_PARQUET, STOPS_PARQUET

from conftest import DEMO_CONFIG, DEMO_NET

pytestmark = pytest.mark.sumo

SHORT = ["simulation.end=600", "output.progress=false"]
# the demo grid placed in Manhattan (UTM 18N), as a geo-referenced net would be
GEO_LOCATION = (
    '<location netOffset="-583000.00,-4507000.00" convBoundary="0.00,0.00,2000.00,2400.00" '
    'origBoundary="-74.01,40.70,-73.99,40.73" '
    'projParameter="+proj=utm +zone=18 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>'
)


def _run(out: Path, *extra: str) -> None:
    args = ["run", str(DEMO_CONFIG), "--output", str(out), "--quiet", "--no-report", "--format", "parquet"]
    for s in [*SHORT, *extra]:
        args += ["--set", s]
    assert main(args) == 0


def test_parquet_tables_equal_the_csv_files(tmp_path: Path) -> None:
    """On the x/y demo net the Parquet tables hold the CSV rows, typed, and no lon/lat."""
    out = tmp_path / "xy"
    _run(out)
    req = pd.read_parquet(out / REQUESTS_PARQUET)
    stops = pd.read_parquet(out / STOPS_PARQUET)
    csv_req = pd.read_csv(out / "requests.csv", keep_default_na=False, dtype={"id": str})
    assert list(req.columns) == list(csv_req.columns) and len(req) == len(csv_req)
    assert (req["id"].astype(str) == csv_req["id"]).all()
    assert len(stops) == len(pd.read_csv(out / "vehicle_stops.csv")) > 0
    assert "lon" not in stops.columns


def test_geo_net_adds_lonlat_next_to_edge_and_offset(tmp_path: Path) -> None:
    """On a geo-referenced net every request and stop gets lon/lat that sumolib agrees with."""
    net = tmp_path / "demo_geo.net.xml"
    net.write_text(re.sub(r"<location [^>]*/>", GEO_LOCATION, DEMO_NET.read_text(), count=1))
    out = tmp_path / "geo"
    _run(out, f"network.net_file={net}")
    req = pd.read_parquet(out / REQUESTS_PARQUET)
    cols = list(req.columns)
    assert cols[cols.index("origin_pos") + 1 : cols.index("origin_pos") + 3] == ["origin_lon", "origin_lat"]
    assert req[["origin_lon", "origin_lat", "destination_lon", "destination_lat"]].notna().all().all()
    assert req["origin_lat"].between(40.6, 40.8).all() and req["origin_lon"].between(-74.05, -73.9).all()
    stops = pd.read_parquet(out / STOPS_PARQUET)
    s = stops.iloc[0]
    sumo_net = sumolib.net.readNet(str(net))
    x, y = sumolib.geomhelper.positionAtShapeOffset(
        sumo_net.getEdge(s["edge"]).getLanes()[0].getShape(), float(s["offset"])
    )
    lon, lat = sumo_net.convertXY2LonLat(x, y)
    assert s["lon"] == pytest.approx(lon, abs=1e-6) and s["lat"] == pytest.approx(lat, abs=1e-6)
