"""Network building: MATSim and OSM conversion, strong connectivity, manifest, errors."""

from __future__ import annotations

import json
import random
import sys
import types
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest

from prebook_sumo.cli import data as cli_data
from prebook_sumo.data.netbuild import Manifest, build_net, check_net
from prebook_sumo.errors import NetworkError
from prebook_sumo.model import Position
from prebook_sumo.network.oracle import SumoNetwork

DATA = Path(__file__).resolve().parents[2] / "shared" / "data"
MATSIM = DATA / "manhattan" / "manhattan_matsim_network.xml"
MIDTOWN = DATA / "manhattan" / "midtown_2025-09-02.osm"

needs_data = pytest.mark.skipif(
    not (MATSIM.is_file() and MIDTOWN.is_file()),
    reason=f"shared data {DATA / 'manhattan'} absent (real Manhattan map files are not shipped)",
)


def grid_osm(path: Path, n: int = 4, spacing_deg: float = 0.001) -> Path:
    """A small n x n two-way street grid as OSM XML in osmnx's ``save_graph_xml`` layout
    (every direction its own ``oneway=yes`` way)."""
    lines = ['<?xml version="1.0" encoding="utf-8"?>', '<osm version="0.6" generator="OSMnx">']
    nid = {}
    for i in range(n):
        for j in range(n):
            nid[i, j] = 1000 + i * n + j
            lat, lon = 40.75 + i * spacing_deg, -73.98 + j * spacing_deg
            lines.append(f'<node id="{nid[i, j]}" lat="{lat:.6f}" lon="{lon:.6f}"/>')
    way = 1
    for i in range(n):
        for j in range(n):
            for di, dj in ((0, 1), (1, 0)):
                if i + di < n and j + dj < n:
                    for a, b in ((nid[i, j], nid[i + di, j + dj]), (nid[i + di, j + dj], nid[i, j])):
                        lines.append(
                            f'<way id="{way}"><nd ref="{a}"/><nd ref="{b}"/>'
                            '<tag k="highway" v="residential"/><tag k="oneway" v="yes"/></way>'
                        )
                        way += 1
    lines.append("</osm>")
    path.write_text("\n".join(lines) + "\n")
    return path


@pytest.fixture(scope="module")
def matsim_net(tmp_path_factory: pytest.TempPathFactory) -> Manifest:
    if not MATSIM.is_file():
        pytest.skip(f"shared data {MATSIM} absent")
    return build_net(MATSIM, tmp_path_factory.mktemp("nets") / "manhattan")


@pytest.fixture(scope="module")
def midtown_net(tmp_path_factory: pytest.TempPathFactory) -> Manifest:
    if not MIDTOWN.is_file():
        pytest.skip(f"shared data {MIDTOWN} absent")
    return build_net(MIDTOWN, tmp_path_factory.mktemp("nets") / "midtown")


@pytest.fixture(scope="module")
def matsim_oracle(matsim_net: Manifest) -> SumoNetwork:
    return SumoNetwork(Path(matsim_net.net_file))


def _matsim_lengths() -> dict[str, float]:
    root = ET.parse(MATSIM).getroot()
    return {link.get("id"): float(link.get("length")) for link in root.iter("link")}


@needs_data
def test_matsim_net_is_one_scc_with_the_files_links(matsim_net: Manifest) -> None:
    """The whole-island MATSim net converts to one strongly connected passenger network."""
    stats = check_net(Path(matsim_net.net_file))
    assert stats.n_components == 1 and not stats.outside
    assert 11_500 <= matsim_net.edges <= 11_781
    assert matsim_net.junctions > 6000
    assert matsim_net.source_kind == "matsim"


@needs_data
def test_matsim_route_lengths_match_the_files_length_attributes(matsim_oracle: SumoNetwork) -> None:
    """Route distances (edges + junction-internal lanes) match the sum of the file's link
    lengths: median relative error < 3 % (feet taken as metres would give +228 %)."""
    lengths = _matsim_lengths()
    net = matsim_oracle
    rng = random.Random(3)
    errors = []
    for _ in range(150):
        a, b = rng.sample(net.edge_ids, 2)
        start, end = Position(a, 0.0), Position(b, net.edge_length(b))
        file_length = sum(lengths[e] for e in net.route(start, end))
        errors.append(abs(net.distance(start, end) - file_length) / file_length)
    assert np.median(errors) < 0.03


@needs_data
def test_matsim_edge_lengths_are_metres(matsim_net: Manifest, matsim_oracle: SumoNetwork) -> None:
    """Each SUMO edge is its link cut at the junctions: never much longer than the
    file's length, and not tiny (which a wrong CRS or unit would give)."""
    lengths = _matsim_lengths()
    net = matsim_oracle
    ratio = np.array([net.length[i] / lengths[e] for i, e in enumerate(net.edge_ids)])
    assert np.median(ratio) > 0.7
    assert np.mean(ratio < 1.05) > 0.99
    assert matsim_net.total_km == pytest.approx(sum(lengths[e] for e in net.edge_ids) / 1000, rel=0.25)


@needs_data
def test_manifest_is_written_next_to_the_net(matsim_net: Manifest) -> None:
    """manifest.json records source, counts, km and the netconvert commands."""
    path = Path(matsim_net.net_file).with_name("manifest.json")
    data = json.loads(path.read_text())
    assert data["edges"] == matsim_net.edges and data["total_km"] > 500
    assert all(c.startswith("netconvert ") for c in data["netconvert_commands"])
    assert (
        data["filtered"]["MATSim links from a node to itself (not converted: SUMO has no self-loop edges)"]
        == 3
    )
    assert Manifest.read(path) == matsim_net
    assert "passenger edges" in matsim_net.summary()


@needs_data
def test_midtown_osm_keeps_the_largest_scc(midtown_net: Manifest) -> None:
    """The Midtown OSM export converts; only its largest strongly connected part stays."""
    stats = check_net(Path(midtown_net.net_file))
    assert stats.n_components == 1 and not stats.outside
    assert 1_400 <= midtown_net.edges <= 2_000
    assert 800 <= midtown_net.junctions <= 1_200
    assert midtown_net.traffic_lights > 100
    assert any("strongly connected" in k for k in midtown_net.filtered)


@needs_data
def test_midtown_oracle_answers_queries(midtown_net: Manifest) -> None:
    """The network oracle loads the built net and every edge reaches every other."""
    net = SumoNetwork(Path(midtown_net.net_file), precompute=False)
    rng = random.Random(0)
    for _ in range(20):
        a, b = rng.sample(net.edge_ids, 2)
        assert 0 < net.travel_time(Position(a, 1.0), Position(b, 1.0)) < 3600


def test_osmnx_style_osm_file_converts(tmp_path: Path) -> None:
    """A saved osmnx-style OSM XML (one-way ways) converts to one SCC."""
    m = build_net(grid_osm(tmp_path / "grid.osm"), tmp_path / "grid")
    assert m.edges >= 20 and check_net(Path(m.net_file)).n_components == 1
    assert Path(m.net_file) == tmp_path / "grid" / "grid.net.xml"


def test_place_without_osmnx_says_how_to_install(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """--place without osmnx fails with a message naming the extra and the --osm way."""
    monkeypatch.setitem(sys.modules, "osmnx", None)
    with pytest.raises(NetworkError, match=r"prebook-sumo\[osm\].*--osm"):
        build_net("Manhattan, New York", tmp_path / "m", kind="place")


def test_place_uses_osmnx_then_the_osm_path(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """--place downloads with osmnx, saves OSM XML and converts it like --osm."""
    calls = {}

    def graph_from_place(place: str, **kw: object) -> str:
        calls["place"] = place
        return "G"

    def save_graph_xml(graph: str, filepath: Path) -> None:
        grid_osm(Path(filepath))

    fake = types.SimpleNamespace(
        settings=types.SimpleNamespace(all_oneway=False),
        graph_from_place=graph_from_place,
        io=types.SimpleNamespace(save_graph_xml=save_graph_xml),
    )
    monkeypatch.setitem(sys.modules, "osmnx", fake)
    m = build_net("Somewhere", tmp_path / "somewhere", kind="place")
    assert calls["place"] == "Somewhere" and fake.settings.all_oneway is True
    assert (tmp_path / "somewhere" / "somewhere.osm").is_file() and m.edges >= 20


@pytest.mark.parametrize(
    ("content", "match"),
    [
        ("", "is empty"),
        ("<osm><node", "not valid XML"),
        ('<osm version="0.6"><node id="1" lat="40" lon="-74"/></osm>', "no road network"),
        ("<foo/>", "neither <osm>"),
        ("<network><nodes/><links/></network>", "0 nodes and 0 links"),
    ],
)
def test_bad_network_file_is_reported(tmp_path: Path, content: str, match: str) -> None:
    """Empty, broken, road-less or unknown files raise NetworkError naming the file."""
    bad = tmp_path / "bad.xml"
    bad.write_text(content)
    with pytest.raises(NetworkError, match=match) as exc:
        build_net(bad, tmp_path / "out")
    assert str(bad) in str(exc.value)


def test_matsim_in_the_wrong_crs_is_reported(tmp_path: Path) -> None:
    """Coordinates whose distances disagree with the length attributes name the CRS."""
    f = tmp_path / "m.xml"
    f.write_text(
        '<network><nodes><node id="a" x="0" y="0"/><node id="b" x="1000" y="0"/></nodes>'
        '<links><link id="l" from="a" to="b" length="304.8" freespeed="10" permlanes="1" modes="car"/>'
        "</links></network>"
    )
    with pytest.raises(NetworkError, match="--crs"):
        build_net(f, tmp_path / "out", crs="EPSG:32618")


def test_missing_file_is_reported(tmp_path: Path) -> None:
    """A source that does not exist says so."""
    with pytest.raises(NetworkError, match="is not a file"):
        build_net(tmp_path / "nope.osm", tmp_path / "out")


def test_cli_build_net_default_output(tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys) -> None:
    """`build-net --osm FILE` writes sumo_net/<name>/ and prints a summary; errors exit 2."""
    osm = grid_osm(tmp_path / "tiny-grid.osm")
    monkeypatch.chdir(tmp_path)
    assert cli_data.main(["build-net", "--osm", str(osm)]) == 0
    assert (tmp_path / "sumo_net" / "tiny_grid" / "tiny_grid.net.xml").is_file()
    assert "passenger edges" in capsys.readouterr().out
    assert cli_data.main(["build-net", "--osm", str(tmp_path / "missing.osm")]) == 2
    assert "does not exist" in capsys.readouterr().err
