"""Tables for other tools: Parquet copies of ``requests.csv`` and ``vehicle_stops.csv``
(``output.table_format: parquet``), with lon/lat columns next to edge/offset on
geo-referenced nets.

The CSV files stay the run's record (the audit, ``compare`` and the report read them, and
their columns do not change); Parquet keeps the column types (no re-parsing of ids like
``007`` or of empty strings) and is what pandas, geopandas, DuckDB and kepler.gl load
fastest. Positions are ``offset`` metres along the edge's first lane, where the fleet stops
(:meth:`~prebook_sumo.results.report.netgeo.NetGeometry.positions`, via sumolib).
"""

from __future__ import annotations

from pathlib import Path

import pandas as pd

from prebook_sumo.results.report.netgeo import NetGeometry, load_net

REQUESTS_PARQUET = "requests.parquet"
STOPS_PARQUET = "vehicle_stops.parquet"


def _with_lonlat(frame: pd.DataFrame, geo: NetGeometry, edge: str, pos: str, prefix: str) -> pd.DataFrame:
    lon, lat = geo.positions(frame[edge].astype(str).tolist(), frame[pos].to_numpy(float))
    at = frame.columns.get_loc(pos) + 1
    frame.insert(at, f"{prefix}lon", lon.round(7))
    frame.insert(at + 1, f"{prefix}lat", lat.round(7))
    return frame


def write_parquet_tables(
    run_dir: Path, net_file: Path, requests: pd.DataFrame, stops: pd.DataFrame
) -> list[Path]:
    """Write the two Parquet tables (lon/lat added on a geo-referenced net); their paths."""
    run_dir = Path(run_dir)
    requests, stops = requests.copy(), stops.copy()
    geo = load_net(net_file)
    if geo.geo:
        requests = _with_lonlat(requests, geo, "origin_edge", "origin_pos", "origin_")
        requests = _with_lonlat(requests, geo, "destination_edge", "destination_pos", "destination_")
        stops = _with_lonlat(stops, geo, "edge", "offset", "")
    paths = [run_dir / REQUESTS_PARQUET, run_dir / STOPS_PARQUET]
    requests.to_parquet(paths[0], index=False)
    stops.to_parquet(paths[1], index=False)
    return paths
