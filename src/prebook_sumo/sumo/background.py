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

``background.hourly_scale_file`` thins or duplicates the trips of a request CSV per hour
of departure (see :mod:`prebook_sumo.data.background_scale`).
``background.scale`` goes to SUMO's ``--scale`` (seeded dropping or duplicating of the
loaded demand; the fleet, inserted through libsumo, is not scaled). Trips outside the
simulated window ``[simulation.start - background.warmup, simulation.end + simulation.drain)``
are not written; their number is reported, not silently lost.

``background.warmup``: SUMO starts that long before ``simulation.start`` with the background
alone (:class:`~prebook_sumo.simulation.loop.CoSimulation` steps it to the start before the
fleet enters). Without it the streets are empty at the start and fill over the first
minutes: on the Manhattan morning peak with coordinated signals, the fleet's stops planned
in the first five minutes were reached 9-16 % early in the median (|abs| p90 52-55 %; over
the whole hour 25-29 %), on learned times that were right for the rest of the hour.

This module writes files only; :mod:`prebook_sumo.sumo.session` hands them to SUMO.
"""

from __future__ import annotations

import logging
import random
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

from prebook_sumo.config import Config
from prebook_sumo.data.background_scale import read_hourly_scale, scale_by_hour
from prebook_sumo.data.demand import read_requests
from prebook_sumo.errors import DemandError
from prebook_sumo.model import Request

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


@dataclass(frozen=True)
class BackgroundTrips:
    """The background traffic of a scenario, read and checked but not yet written.

    ``cars`` holds the cars of a request CSV inside the window, sorted by departure; a SUMO
    route file (``source`` ending in ``.xml``) is passed through as it is (``cars`` empty).
    """

    source: Path
    cars: tuple[Request, ...]
    inside: int
    outside: int
    scale: float
    begin: float
    until: float
    emission_class: str | None = None  # SUMO emissionClass of the cars (emissions.enabled)
    speed_factors: tuple[tuple[int, float], ...] = ()  # (hour, SUMO speedFactor) of the cars

    @property
    def is_route_file(self) -> bool:
        return self.source.suffix.lower() == ".xml"


def load_background(
    cfg: Config, edge_lengths: dict[str, float], *, reserved_ids: frozenset[str] = frozenset()
) -> BackgroundTrips | None:
    """The background traffic of ``cfg`` (None without it), read and checked. ``reserved_ids``
    (the fleet's vehicle ids) must not occur in a SUMO file: SUMO would refuse the fleet, or
    mix the two up."""
    src = cfg.background.file
    if src is None:
        return None
    begin = cfg.simulation.start - cfg.background.warmup
    until = cfg.simulation.end + cfg.simulation.drain
    scale = cfg.background.scale
    emission = cfg.emissions.background_class if cfg.emissions.enabled else None
    if src.suffix.lower() == ".xml":
        inside, outside = _count_xml(src, begin, until, reserved_ids)
        return BackgroundTrips(src, (), inside, outside, scale, begin, until, emission)
    try:
        trips = read_requests(src, edge_lengths=edge_lengths)
    except DemandError as exc:
        raise DemandError(f"background.file: {exc}") from None
    keep = sorted(
        (r for r in trips if begin <= r.earliest_pickup < until), key=lambda r: (r.earliest_pickup, r.id)
    )
    outside = len(trips) - len(keep)
    speed: tuple[tuple[int, float], ...] = ()
    if cfg.background.hourly_scale_file is not None:
        hourly = read_hourly_scale(cfg.background.hourly_scale_file)
        keep = scale_by_hour(keep, hourly.scale, random.Random(cfg.simulation.seed))
        speed = tuple(sorted(hourly.speed_factor.items()))
    if outside:
        log.info("background: %d of %d trips depart outside the simulated window", outside, len(trips))
    return BackgroundTrips(src, tuple(keep), len(keep), outside, scale, begin, until, emission, speed)


def write_background(bg: BackgroundTrips, output_dir: Path) -> BackgroundDemand:
    """The route file SUMO loads: the source itself, or (for a request CSV) a trip file
    written into ``output_dir``."""
    if bg.is_route_file:
        return BackgroundDemand(bg.source, bg.inside, bg.outside, bg.scale, bg.source)
    output_dir.mkdir(parents=True, exist_ok=True)
    path = output_dir / ROUTE_FILE
    emission = f' emissionClass="{bg.emission_class}"' if bg.emission_class else ""
    # one vType per hour with its own speed factor (background.hourly_scale_file)
    hour_type = {h: f"{BACKGROUND_VTYPE}_h{h}" for h, _ in bg.speed_factors}
    types: dict[str, float | None] = {BACKGROUND_VTYPE: None}
    types.update({hour_type[h]: sf for h, sf in bg.speed_factors})
    with path.open("w") as fh:
        fh.write(
            f"<!-- background traffic: {len(bg.cars)} trips of {bg.source} "
            f"({bg.outside} outside [{bg.begin:g}, {bg.until:g}) s not written) -->\n<routes>\n"
            + "".join(_vtype(vid, emission, sf) for vid, sf in types.items())
        )
        for r in bg.cars:
            vtype = hour_type.get(int(r.earliest_pickup // 3600) % 24, BACKGROUND_VTYPE)
            fh.write(
                f'  <trip id="{ID_PREFIX}{_xml_attr(r.id)}" type="{vtype}" '
                f'depart="{r.earliest_pickup:.2f}" from="{_xml_attr(r.origin.edge)}" '
                f'to="{_xml_attr(r.destination.edge)}" departPos="{r.origin.offset:.2f}" '
                f'arrivalPos="{r.destination.offset:.2f}" departLane="best" departSpeed="max"/>\n'
            )
        fh.write("</routes>\n")
    return BackgroundDemand(path, bg.inside, bg.outside, bg.scale, bg.source)


def _vtype(vid: str, emission: str, speed_factor: float | None) -> str:
    speed = f' speedFactor="normc({speed_factor:.4f},0.1,0.2,2)"' if speed_factor is not None else ""
    return (
        f'  <vType id="{vid}" vClass="passenger"{emission}{speed}>\n'
        '    <param key="has.rerouting.device" value="true"/>\n'
        "  </vType>\n"
    )


def prepare_background(
    cfg: Config,
    edge_lengths: dict[str, float],
    output_dir: Path,
    *,
    reserved_ids: frozenset[str] = frozenset(),
) -> BackgroundDemand | None:
    """:func:`load_background` then :func:`write_background`, in one call."""
    bg = load_background(cfg, edge_lengths, reserved_ids=reserved_ids)
    return None if bg is None else write_background(bg, output_dir)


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
