"""Background traffic: private cars that share the streets with the fleet.

A traffic-impact study asks what the fleet does to the streets, and a fleet in empty
streets answers it badly: its own travel times then come only from the calibration. With
background traffic the fleet drives in SUMO's real interaction with other cars (and the
net's traffic lights), so the operator should plan with SUMO's current edge times
(``network.travel_times: live``).

The trips come from ``background.file``:

* a **request CSV** (the project's request format, e.g. ``prebook-sumo demand --trips ...
  --fraction 0.1 --complement`` for the TLC trips *not* in the ride-pooling sample, or
  ``--empirical ... --n N``): every row is one car from its origin to its destination,
  departing at ``earliest_pickup``. It becomes a SUMO trip file with a vType whose
  rerouting device makes SUMO route each car at its departure on SUMO's smoothed edge
  speeds, i.e. around the congestion of that moment;
* a **SUMO route/trip XML** (duarouter, ``randomTrips.py``, ``routeSampler.py`` output),
  passed through unchanged.

``background.scale`` goes to SUMO's ``--scale`` (seeded dropping or duplicating of the
loaded demand; the fleet, inserted through libsumo, is not scaled). Trips outside the
simulated window ``[simulation.start, simulation.end + simulation.drain)`` are not written;
their number is reported, not silently lost.

This module writes files only; :mod:`prebook_sumo.sumo.session` hands them to SUMO.
"""

from __future__ import annotations

import logging
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

from prebook_sumo.config import Config
from prebook_sumo.data.demand import read_requests
from prebook_sumo.errors import DemandError

log = logging.getLogger(__name__)

BACKGROUND_VTYPE = "background"
ID_PREFIX = "bg_"
ROUTE_FILE = "background.rou.xml"


@dataclass(frozen=True, slots=True)
class BackgroundDemand:
    """What a run hands to SUMO, and what was left out of it."""

    route_file: Path
    trips: int  # trips (before --scale) that depart inside the simulated window
    outside_window: int  # trips of the file departing before start or after end + drain
    scale: float
    source: Path


def prepare_background(
    cfg: Config,
    edge_lengths: dict[str, float],
    output_dir: Path,
    *,
    reserved_ids: frozenset[str] = frozenset(),
) -> BackgroundDemand | None:
    """The background route file of a run (written into ``output_dir`` for a CSV
    source), or None without background traffic. ``reserved_ids`` (the fleet's vehicle
    ids) must not occur in a SUMO file: SUMO would refuse the fleet, or mix the two up."""
    src = cfg.background.file
    if src is None:
        return None
    begin = cfg.simulation.start
    until = cfg.simulation.end + cfg.simulation.drain
    emission = f' emissionClass="{cfg.emissions.background_class}"' if cfg.emissions.enabled else ""
    if src.suffix.lower() == ".xml":
        inside, outside = _count_xml(src, begin, until, reserved_ids)
        return BackgroundDemand(src, inside, outside, cfg.background.scale, src)
    try:
        trips = read_requests(src, edge_lengths=edge_lengths)
    except DemandError as exc:
        raise DemandError(f"background.file: {exc}") from None
    keep = sorted(
        (r for r in trips if begin <= r.earliest_pickup < until), key=lambda r: (r.earliest_pickup, r.id)
    )
    outside = len(trips) - len(keep)
    output_dir.mkdir(parents=True, exist_ok=True)
    path = output_dir / ROUTE_FILE
    with path.open("w") as fh:
        fh.write(
            f"<!-- background traffic: {len(keep)} trips of {src} "
            f"({outside} outside [{begin:g}, {until:g}) s not written) -->\n<routes>\n"
            f'  <vType id="{BACKGROUND_VTYPE}" vClass="passenger"{emission}>\n'
            '    <param key="has.rerouting.device" value="true"/>\n'
            "  </vType>\n"
        )
        for r in keep:
            fh.write(
                f'  <trip id="{ID_PREFIX}{_xml_attr(r.id)}" type="{BACKGROUND_VTYPE}" '
                f'depart="{r.earliest_pickup:.2f}" from="{_xml_attr(r.origin.edge)}" '
                f'to="{_xml_attr(r.destination.edge)}" departPos="{r.origin.offset:.2f}" '
                f'arrivalPos="{r.destination.offset:.2f}" departLane="best" departSpeed="max"/>\n'
            )
        fh.write("</routes>\n")
    if outside:
        log.info("background: %d of %d trips depart outside the simulated window", outside, len(trips))
    return BackgroundDemand(path, len(keep), outside, cfg.background.scale, src)


def _count_xml(path: Path, begin: float, until: float, reserved: frozenset[str]) -> tuple[int, int]:
    """Vehicles/trips of a SUMO route file inside and outside the window (flows count
    once; their departures are SUMO's business)."""
    inside = outside = 0
    try:
        for _, el in ET.iterparse(path):
            if el.tag in ("vehicle", "trip", "flow"):
                if el.get("id") in reserved:
                    raise DemandError(
                        f"background.file = {path}: vehicle id {el.get('id')!r} is also a fleet vehicle's "
                        "id; rename the background vehicles (e.g. randomTrips.py --prefix bg_)"
                    )
                dep = el.get("depart", el.get("begin", "0"))
                try:
                    t = float(dep)
                except ValueError:  # e.g. "triggered": SUMO decides
                    t = begin
                if begin <= t < until:
                    inside += 1
                else:
                    outside += 1
                el.clear()
    except ET.ParseError as exc:
        raise DemandError(f"background.file = {path} is not a readable SUMO route file: {exc}") from None
    if inside + outside == 0:
        raise DemandError(
            f"background.file = {path} has no <vehicle>, <trip> or <flow>; give a SUMO route/trip file "
            "or a request CSV"
        )
    return inside, outside


def _xml_attr(text: str) -> str:
    return text.replace("&", "&amp;").replace('"', "&quot;").replace("<", "&lt;")
