"""OSM PBF extracts (the format of the usual regional downloads, e.g. Geofabrik) as OSM XML.

netconvert reads OSM XML only, so ``build-net --osm file.osm.pbf`` first writes the part of
the extract a road network needs as XML with pyosmium (``osmium`` on PyPI): every way
tagged ``highway=*``, every turn-restriction relation, and all nodes these reference, with
their tags (traffic signals, stop signs). Everything else (buildings, land use, POIs) is
left out: netconvert would drop it anyway, and a regional extract is mostly that, so the
XML stays a fraction of the size it would have in full. The way and relation filters run
inside libosmium; the nodes are matched against a Python set of ids (libosmium's own id
sets are dense bitmaps: 1.3 GB for the ~10,000 nodes of a Midtown extract, whose ids
reach 1.3e10).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

from prebook_sumo.errors import NetworkError

PBF_MAGIC = b"OSMHeader"  # the type of the first blob header of every PBF file


def is_pbf(path: Path) -> bool:
    """Whether ``path`` is an OSM PBF file (by its first blob header, whatever its name)."""
    try:
        with path.open("rb") as fh:
            head = fh.read(32)
    except OSError:
        return False
    return PBF_MAGIC in head[4:20]


@dataclass(frozen=True)
class PbfRoads:
    """The OSM XML written from a PBF extract, with what it holds and what was left out."""

    xml: Path
    nodes: int
    ways: int
    restrictions: int
    nodes_left_out: int


def pbf_to_osm_xml(pbf: Path, xml: Path) -> PbfRoads:
    """Write the roads of the PBF extract ``pbf`` as OSM XML to ``xml`` (see the module doc)."""
    try:
        import osmium  # a dependency; imported here as only PBF input needs it
    except ImportError:
        raise NetworkError(
            f"{pbf} is an OSM PBF file, which needs pyosmium: pip install osmium (or convert it to "
            "OSM XML yourself, e.g. `osmium cat FILE.osm.pbf -o FILE.osm`)"
        ) from None
    xml.parent.mkdir(parents=True, exist_ok=True)
    src = str(pbf)
    try:
        road_nodes: set[int] = set()
        for way in _roads(osmium, src):
            road_nodes.update(n.ref for n in way.nodes)
        nodes = ways = rels = left_out = 0
        with osmium.SimpleWriter(str(xml), overwrite=True) as out:  # nodes, ways, relations: sorted
            for node in osmium.FileProcessor(src, osmium.osm.NODE):
                if node.id in road_nodes:
                    out.add(node)
                    nodes += 1
                else:
                    left_out += 1
            for way in _roads(osmium, src):
                out.add(way)
                ways += 1
            restrictions = osmium.filter.TagFilter(("type", "restriction"))
            for rel in osmium.FileProcessor(src, osmium.osm.RELATION).with_filter(restrictions):
                out.add(rel)
                rels += 1
    except RuntimeError as exc:  # libosmium's errors on a damaged or truncated file
        raise NetworkError(f"OSM PBF file {pbf} cannot be read ({exc}); download the extract again") from None
    if not road_nodes:
        raise NetworkError(
            f"OSM PBF file {pbf} has no ways tagged highway=*; it contains no road network "
            "(download a larger area)"
        )
    return PbfRoads(xml, nodes, ways, rels, left_out)


def _roads(osmium: Any, src: str) -> Any:
    """The extract's ``highway=*`` ways (filtered inside libosmium)."""
    return osmium.FileProcessor(src, osmium.osm.WAY).with_filter(osmium.filter.KeyFilter("highway"))
