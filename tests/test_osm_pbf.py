"""OSM PBF extracts: ``build-net --osm x.osm.pbf`` gives the same net as the same data in XML."""

from __future__ import annotations

import json
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

from prebook_sumo.cli import data as cli_data
from prebook_sumo.data.netbuild import Manifest, build_net
from prebook_sumo.data.osm_pbf import is_pbf, pbf_to_osm_xml
from prebook_sumo.errors import NetworkError

osmium = pytest.importorskip("osmium", reason="pyosmium (a dependency) is not installed")

MIDTOWN = Path(__file__).resolve().parents[2] / "shared" / "data" / "manhattan" / "midtown_2025-09-02.osm"
needs_midtown = pytest.mark.skipif(not MIDTOWN.is_file(), reason=f"shared data {MIDTOWN} absent")


def write_pbf(src: Path, pbf: Path) -> Path:
    """``src`` (OSM XML) re-encoded as PBF by pyosmium."""
    with osmium.SimpleWriter(str(pbf), overwrite=True) as out:
        for obj in osmium.FileProcessor(str(src)):
            out.add(obj)
    return pbf


def _edges(net_file: str) -> set[tuple[str, str, str]]:
    root = ET.parse(net_file).getroot()
    return {
        (e.get("id"), e.get("from"), e.get("to"))
        for e in root.iter("edge")
        if e.get("function") != "internal"
    }


@pytest.fixture(scope="module")
def nets(tmp_path_factory: pytest.TempPathFactory) -> tuple[Manifest, Manifest, Path]:
    if not MIDTOWN.is_file():
        pytest.skip(f"shared data {MIDTOWN} absent")
    tmp = tmp_path_factory.mktemp("pbf")
    pbf = write_pbf(MIDTOWN, tmp / "midtown.osm.pbf")
    return build_net(MIDTOWN, tmp / "from_xml"), build_net(pbf, tmp / "from_pbf"), pbf


@needs_midtown
def test_pbf_extract_builds_the_same_net_as_its_xml(nets: tuple[Manifest, Manifest, Path]) -> None:
    """The Midtown extract as .osm.pbf gives the net of the OSM XML: same edges, signals, km."""
    xml_net, pbf_net, pbf = nets
    assert pbf.stat().st_size < MIDTOWN.stat().st_size / 5  # it really is the compact format
    assert pbf_net.source_kind == "osm" and pbf_net.source == str(pbf)
    assert (pbf_net.edges, pbf_net.junctions, pbf_net.traffic_lights) == (
        xml_net.edges,
        xml_net.junctions,
        xml_net.traffic_lights,
    )
    assert pbf_net.total_km == xml_net.total_km
    assert _edges(pbf_net.net_file) == _edges(xml_net.net_file)
    assert pbf_net.source_sha256 != xml_net.source_sha256  # the manifest names the PBF itself
    roads = Path(pbf_net.net_file).parent / "build" / "from_pbf.roads.osm"
    assert any(str(roads) in c for c in pbf_net.netconvert_commands)  # the recorded command can be rerun
    assert roads.is_file()


@needs_midtown
def test_only_roads_are_converted(tmp_path: Path) -> None:
    """Nodes on no highway way are left out of the XML; tags of road nodes (signals) are kept."""
    pbf = write_pbf(MIDTOWN, tmp_path / "m.osm.pbf")
    with osmium.SimpleWriter(str(tmp_path / "plus.osm.pbf"), overwrite=True) as out:
        out.add(osmium.osm.mutable.Node(id=1, location=(-73.98, 40.75), tags={"shop": "bakery"}))
        for obj in osmium.FileProcessor(str(pbf)):
            out.add(obj)
    roads = pbf_to_osm_xml(tmp_path / "plus.osm.pbf", tmp_path / "roads.osm")
    root = ET.parse(roads.xml).getroot()
    ids = {n.get("id") for n in root.iter("node")}
    assert "1" not in ids and roads.nodes_left_out == 1
    source = ET.parse(MIDTOWN).getroot()
    assert roads.nodes == len(ids) == sum(1 for _ in source.iter("node"))
    assert roads.ways == sum(
        1 for w in source.iter("way") if any(t.get("k") == "highway" for t in w.iter("tag"))
    )
    signals = sum(1 for n in root.iter("node") for t in n.iter("tag") if t.get("v") == "traffic_signals")
    assert signals > 100


def test_cli_names_the_net_after_the_extract(tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys) -> None:
    """`build-net --osm street.osm.pbf` writes sumo_net/street/ (no `.osm` in the name)."""
    pbf = write_pbf(_tiny_osm(tmp_path / "street.osm"), tmp_path / "street.osm.pbf")
    monkeypatch.chdir(tmp_path)
    assert cli_data.main(["build-net", "--osm", str(pbf)]) == 0
    manifest = json.loads((tmp_path / "sumo_net" / "street" / "manifest.json").read_text())
    assert manifest["source"] == str(pbf) and manifest["edges"] >= 2
    assert "passenger edges" in capsys.readouterr().out


def test_damaged_pbf_is_a_user_error(tmp_path: Path, capsys) -> None:
    """A truncated extract fails with one line naming the file and the fix, exit code 2."""
    good = write_pbf(_tiny_osm(tmp_path / "tiny.osm"), tmp_path / "tiny.osm.pbf")
    bad = tmp_path / "cut.osm.pbf"
    bad.write_bytes(good.read_bytes()[: good.stat().st_size // 2])
    assert is_pbf(bad) and is_pbf(good) and not is_pbf(tmp_path / "tiny.osm")
    with pytest.raises(NetworkError, match=r"cut\.osm\.pbf cannot be read .*download the extract again"):
        build_net(bad, tmp_path / "out")
    assert cli_data.main(["build-net", "--osm", str(bad), "--output", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err
    assert "cut.osm.pbf" in err and "Traceback" not in err


def test_pbf_without_roads_is_a_user_error(tmp_path: Path) -> None:
    """An extract with no highway ways says so instead of handing netconvert an empty file."""
    pbf = tmp_path / "shops.osm.pbf"
    with osmium.SimpleWriter(str(pbf), overwrite=True) as out:
        out.add(osmium.osm.mutable.Node(id=1, location=(-73.98, 40.75), tags={"shop": "bakery"}))
    with pytest.raises(NetworkError, match=r"shops\.osm\.pbf has no ways tagged highway"):
        build_net(pbf, tmp_path / "out")


def _tiny_osm(path: Path, n: int = 5) -> Path:
    """An n x n grid of two-way residential streets, 100 m apart, as OSM XML."""
    lines = ['<?xml version="1.0" encoding="UTF-8"?>', '<osm version="0.6">']
    for r in range(n):
        for c in range(n):
            lat, lon = 40.75 + r * 9e-4, -73.98 + c * 1.2e-3
            lines.append(f'<node id="{r * n + c + 1}" lat="{lat:.6f}" lon="{lon:.6f}" version="1"/>')
    lines_of = [[r * n + c + 1 for c in range(n)] for r in range(n)] + [
        [r * n + c + 1 for r in range(n)] for c in range(n)
    ]
    for k, refs in enumerate(lines_of):
        nds = "".join(f'<nd ref="{i}"/>' for i in refs)
        lines.append(f'<way id="{k + 1}" version="1">{nds}<tag k="highway" v="residential"/></way>')
    lines.append("</osm>")
    path.write_text("\n".join(lines))
    return path
