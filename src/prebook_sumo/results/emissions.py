"""Emission totals of a run: the fleet's CO2, NOx, PMx, fuel and electricity, per hour and in
all, next to those of every vehicle on the net (fleet + background traffic).

SUMO computes them with its emission model (HBEFA4 by default) from each vehicle's speed and
acceleration every step and writes them per edge and hour (``edgeData type="emissions"``, see
:class:`~prebook_sumo.sumo.session.SumoSession`); this module only adds the edges up. What a
traffic-impact study reports: the fleet's emissions and its share of the city's.
"""

from __future__ import annotations

import gzip
import xml.etree.ElementTree as ET
from collections import defaultdict
from pathlib import Path
from typing import Any

from prebook_sumo.config import Config
from prebook_sumo.sumo.session import EMISSIONS_ALL, EMISSIONS_FLEET

# SUMO's units: mg for the pollutants and fuel, Wh for electricity
POLLUTANTS = {
    "CO2_abs": ("co2_kg", 1e-6),
    "NOx_abs": ("nox_g", 1e-3),
    "PMx_abs": ("pmx_g", 1e-3),
    "fuel_abs": ("fuel_kg", 1e-6),
    "electricity_abs": ("electricity_kwh", 1e-3),
}


def read_emissions(path: Path) -> dict[float, dict[str, float]]:
    """Totals per interval begin of one emissions edgeData file (gzip or plain XML)."""
    opener = gzip.open if path.suffix == ".gz" else open
    per_hour: dict[float, dict[str, float]] = defaultdict(lambda: dict.fromkeys(_names(), 0.0))
    with opener(path, "rb") as fh:
        begin = 0.0
        for event, el in ET.iterparse(fh, events=("start", "end")):
            if event == "start" and el.tag == "interval":
                begin = float(el.get("begin", "0"))
                per_hour[begin]  # an interval without edges still counts as an hour
            elif event == "end" and el.tag == "edge":
                row = per_hour[begin]
                for attr, (name, scale) in POLLUTANTS.items():
                    row[name] += float(el.get(attr, "0")) * scale
                el.clear()
    return dict(sorted(per_hour.items()))


def _names() -> list[str]:
    return [name for name, _ in POLLUTANTS.values()]


def _share(part: float, whole: float) -> float | None:
    return part / whole if whole > 0 else None


def emission_kpis(
    all_file: Path, fleet_file: Path, *, fleet_class: str, background_class: str
) -> dict[str, Any]:
    """The ``emissions`` section of ``kpis.json``: totals and hourly rows, fleet and all."""
    every = read_emissions(all_file)
    fleet = read_emissions(fleet_file)
    zero = dict.fromkeys(_names(), 0.0)
    hours = sorted(set(every) | set(fleet))
    rows = []
    for h in hours:
        a, f = every.get(h, zero), fleet.get(h, zero)
        rows.append(
            {
                "begin": h,
                "fleet": {k: round(v, 4) for k, v in f.items()},
                "all": {k: round(v, 4) for k, v in a.items()},
                "fleet_share_co2": _share(f["co2_kg"], a["co2_kg"]),
                "fleet_share_nox": _share(f["nox_g"], a["nox_g"]),
            }
        )
    tot_all = {k: sum(every.get(h, zero)[k] for h in hours) for k in _names()}
    tot_fleet = {k: sum(fleet.get(h, zero)[k] for h in hours) for k in _names()}
    return {
        "model": "SUMO edgeData emissions (HBEFA-based unless the class says otherwise)",
        "fleet_class": fleet_class,
        "background_class": background_class,
        "fleet": {k: round(v, 4) for k, v in tot_fleet.items()},
        "all": {k: round(v, 4) for k, v in tot_all.items()},
        "fleet_share_co2": _share(tot_fleet["co2_kg"], tot_all["co2_kg"]),
        "fleet_share_nox": _share(tot_fleet["nox_g"], tot_all["nox_g"]),
        "per_hour": rows,
    }


def emission_section(cfg: Config, output_dir: Path) -> dict[str, Any]:
    """``{"emissions": ...}`` for ``kpis.json`` when the run computed emissions and SUMO
    wrote both files (it does so when it closes); else nothing."""
    all_file, fleet_file = Path(output_dir) / EMISSIONS_ALL, Path(output_dir) / EMISSIONS_FLEET
    if not (cfg.emissions.enabled and all_file.is_file() and fleet_file.is_file()):
        return {}
    kpis = emission_kpis(
        all_file,
        fleet_file,
        fleet_class=cfg.emissions.fleet_class,
        background_class=cfg.emissions.background_class,
    )
    return {"emissions": kpis}
