"""Geo outputs for other tools (GIS, kepler.gl, geopandas), written next to the report on
geo-referenced nets only (GeoJSON is WGS84 by definition; the demo grid has no
projection):

* ``net.geojson`` — one LineString feature per edge (lon/lat, like SUMO's
  ``net2geojson.py``) with properties ``id``, ``length_m``, ``fleet_km``,
  ``fleet_entered``, ``all_km``, ``all_entered`` (summed over every edgeData interval;
  0 on edges no vehicle used);
* ``requests_lonlat.csv`` — ``id``, ``origin_lon``, ``origin_lat``, ``destination_lon``,
  ``destination_lat`` (one row per row of ``requests.csv``);
* ``vehicle_stops_lonlat.csv`` — the stop log's ``vehicle``, ``arrival``, ``edge``,
  ``offset`` with ``lon``, ``lat`` added (one row per row of ``vehicle_stops.csv``).

Positions are ``offset`` metres along the edge's first lane (where the fleet stops).
"""

from __future__ import annotations

import json
from pathlib import Path

import pandas as pd

from prebook_sumo.results.report.netgeo import EdgeKm, NetGeometry

NET_GEOJSON = "net.geojson"
REQUESTS_LONLAT = "requests_lonlat.csv"
STOPS_LONLAT = "vehicle_stops_lonlat.csv"


def write_geo_outputs(
    run_dir: Path,
    g: NetGeometry,
    requests: pd.DataFrame,
    stops: pd.DataFrame,
    fleet_km: EdgeKm | None,
    all_km: EdgeKm | None,
) -> list[Path]:
    """Write the three files (nothing on nets without a projection); their paths."""
    if not g.geo:
        return []
    run_dir = Path(run_dir)
    features = []
    for eid, shape, length in zip(g.ids, g.shapes, g.lengths, strict=True):
        props = {
            "id": eid,
            "length_m": round(float(length), 2),
            "fleet_km": round(fleet_km.km.get(eid, 0.0), 4) if fleet_km else 0.0,
            "fleet_entered": fleet_km.entered.get(eid, 0.0) if fleet_km else 0.0,
            "all_km": round(all_km.km.get(eid, 0.0), 4) if all_km else 0.0,
            "all_entered": all_km.entered.get(eid, 0.0) if all_km else 0.0,
        }
        coords = [[round(float(x), 7), round(float(y), 7)] for x, y in shape]
        features.append(
            {
                "type": "Feature",
                "properties": props,
                "geometry": {"type": "LineString", "coordinates": coords},
            }
        )
    net_path = run_dir / NET_GEOJSON
    net_path.write_text(
        json.dumps({"type": "FeatureCollection", "features": features}, separators=(",", ":"))
    )

    (ox, oy) = g.positions(
        requests["origin_edge"].astype(str).tolist(), requests["origin_pos"].to_numpy(float)
    )
    (dx, dy) = g.positions(
        requests["destination_edge"].astype(str).tolist(), requests["destination_pos"].to_numpy(float)
    )
    req_path = run_dir / REQUESTS_LONLAT
    pd.DataFrame(
        {
            "id": requests["id"],
            "origin_lon": ox.round(7),
            "origin_lat": oy.round(7),
            "destination_lon": dx.round(7),
            "destination_lat": dy.round(7),
        }
    ).to_csv(req_path, index=False)

    sx, sy = g.positions(stops["edge"].astype(str).tolist(), stops["offset"].to_numpy(float))
    stops_path = run_dir / STOPS_LONLAT
    out = stops[["vehicle", "arrival", "edge", "offset"]].copy()
    out["lon"], out["lat"] = sx.round(7), sy.round(7)
    out.to_csv(stops_path, index=False)
    return [net_path, req_path, stops_path]
