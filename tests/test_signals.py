"""Coordinated signals: one cycle, green-wave offsets, and fewer stops along the avenues."""

from __future__ import annotations

import itertools
import statistics
import subprocess
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

from prebook_sumo.data.netbuild import Manifest, build_net
from prebook_sumo.errors import NetworkError
from prebook_sumo.network.signal_plans import SignalPlans

pytestmark = pytest.mark.sumo

BLOCK_NS, BLOCK_EW = 80.0, 250.0  # m: Manhattan's short street blocks and long avenue blocks
N_STREETS, N_AVENUES = 12, 4


def manhattan_grid(path: Path) -> Path:
    """A MATSim net of ``N_AVENUES`` one-way avenues (alternating north/south, 4 lanes,
    13.4 m/s) crossed by ``N_STREETS`` two-way streets (11 m/s), in UTM metres."""
    x0, y0 = 585_000.0, 4_511_000.0
    nodes, links = [], []

    def node(i: int, j: int) -> str:
        return f"n{i}_{j}"

    for i in range(N_STREETS):
        for j in range(N_AVENUES):
            nodes.append(f'<node id="{node(i, j)}" x="{x0 + j * BLOCK_EW}" y="{y0 + i * BLOCK_NS}"/>')
    lid = 0

    def link(a: str, b: str, length: float, speed: float, lanes: int, kind: str) -> None:
        nonlocal lid
        lid += 1
        links.append(
            f'<link id="l{lid}" from="{a}" to="{b}" length="{length}" freespeed="{speed}" '
            f'capacity="1000" permlanes="{lanes}" modes="car"><attributes>'
            f'<attribute name="type" class="java.lang.String">{kind}</attribute></attributes></link>'
        )

    for j in range(N_AVENUES):
        for i in range(N_STREETS - 1):
            a, b = (node(i, j), node(i + 1, j)) if j % 2 == 0 else (node(i + 1, j), node(i, j))
            link(a, b, BLOCK_NS, 13.4, 4, "primary")
    for i in range(N_STREETS):
        for j in range(N_AVENUES - 1):
            link(node(i, j), node(i, j + 1), BLOCK_EW, 11.0, 1, "residential")
            link(node(i, j + 1), node(i, j), BLOCK_EW, 11.0, 1, "residential")
    path.write_text(
        '<?xml version="1.0" encoding="UTF-8"?>\n<network><attributes>'
        '<attribute name="coordinateReferenceSystem" class="java.lang.String">EPSG:32618</attribute>'
        "</attributes><nodes>" + "".join(nodes) + "</nodes><links>" + "".join(links) + "</links></network>\n"
    )
    return path


def _avenue_routes(net_file: Path, path: Path) -> Path:
    """One car every 20 s up and down each avenue, from its first to its last block."""
    import sumolib

    net = sumolib.net.readNet(str(net_file))
    avenues: list[list[str]] = []
    for e in net.getEdges():
        if e.getPriority() == max(x.getPriority() for x in net.getEdges()) and not [
            p for p in e.getIncoming() if p.getPriority() == e.getPriority()
        ]:
            chain, cur = [e.getID()], e
            while nxt := [o for o in cur.getOutgoing() if o.getPriority() == cur.getPriority()]:
                cur = nxt[0]
                chain.append(cur.getID())
            avenues.append(chain)
    lines = ["<routes>"]
    k = 0
    for t in range(0, 600, 20):
        for chain in avenues:
            lines.append(f'<vehicle id="v{k}" depart="{t}"><route edges="{" ".join(chain)}"/></vehicle>')
            k += 1
    lines.append("</routes>")
    path.write_text("\n".join(lines) + "\n")
    assert len(avenues) == N_AVENUES
    return path


def _stops_per_trip(net_file: Path, routes: Path, out: Path) -> float:
    tripinfo = out / f"{net_file.stem}.tripinfo.xml"
    subprocess.run(
        ["sumo", "-n", str(net_file), "-r", str(routes), "--tripinfo-output", str(tripinfo)]
        + ["--no-step-log", "true", "--no-warnings", "true", "--seed", "1"],
        check=True,
        capture_output=True,
    )
    trips = ET.parse(tripinfo).getroot().findall("tripinfo")
    return statistics.mean(float(t.get("waitingCount", "0")) for t in trips)


@pytest.fixture(scope="module")
def nets(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Manifest]:
    root = tmp_path_factory.mktemp("signals")
    src = manhattan_grid(root / "grid.xml")
    return {
        mode: build_net(src, root / mode, kind="matsim", traffic_lights=mode)
        for mode in ("guess", "coordinated")
    }


def test_coordinated_plans_share_one_cycle_and_have_offsets(nets: dict[str, Manifest]) -> None:
    """Every plan of a coordinated net runs the common cycle; the manifest says how it was made."""
    m = nets["coordinated"]
    assert m.signals["mode"] == "coordinated" and m.signals["cycle_s"] == 90
    assert m.traffic_lights >= (N_STREETS - 2) * (N_AVENUES - 2)  # every inner crossing
    logics = ET.parse(m.net_file).getroot().findall("tlLogic")
    cycles = {round(sum(float(p.get("duration")) for p in lg.findall("phase"))) for lg in logics}
    assert cycles == {90}
    assert m.signals["programs_with_offset"] >= len(logics) // 2
    assert any("tlsCoordinator.py" in c for c in m.netconvert_commands)


def test_green_waves_cut_stops_along_the_avenues(nets: dict[str, Manifest], tmp_path: Path) -> None:
    """Cars driving the avenues stop at fewer red lights with coordinated offsets than with
    netconvert's guessed plans (all at offset 0)."""
    coordinated = Path(nets["coordinated"].net_file)
    routes = _avenue_routes(coordinated, tmp_path / "avenues.rou.xml")
    stops_coord = _stops_per_trip(coordinated, routes, tmp_path)
    stops_guess = _stops_per_trip(Path(nets["guess"].net_file), routes, tmp_path)
    assert stops_coord < 0.6 * stops_guess, (stops_coord, stops_guess)


def test_signal_cycle_out_of_range_is_refused(tmp_path: Path) -> None:
    """A cycle outside 30-240 s is a clear error, before any signal is built."""
    src = manhattan_grid(tmp_path / "grid.xml")
    with pytest.raises(NetworkError, match="cycle"):
        build_net(src, tmp_path / "bad", kind="matsim", traffic_lights="coordinated", signal_cycle=500)


def test_signal_plans_say_when_sumo_shows_green(nets: dict[str, Manifest]) -> None:
    """Every signalled turn of the coordinated net is green in the plans exactly when SUMO
    shows it green, over two cycles (offsets included)."""
    import libsumo

    net_file = Path(nets["coordinated"].net_file)
    plans = SignalPlans.from_net(net_file)
    assert len({t.tls for t in plans.turns.values()}) == nets["coordinated"].traffic_lights
    wrong, checked = [], 0
    libsumo.start(["sumo", "-n", str(net_file), "--no-step-log", "true", "--no-warnings", "true"])
    try:
        for _ in range(180):
            libsumo.simulationStep()  # (the first step shows every plan's first phase)
            t = libsumo.simulation.getTime()
            states = {
                tls: libsumo.trafficlight.getRedYellowGreenState(tls)
                for tls in libsumo.trafficlight.getIDList()
            }
            for key, turn in plans.turns.items():
                checked += 1
                if turn.green(t) != (states[turn.tls][turn.link] in "Gg"):
                    wrong.append((t, key))
                if turn.green(t) and turn.wait(t) != 0.0:
                    wrong.append((t, key, "waits on green"))
    finally:
        libsumo.close()
    assert checked > 10_000 and not wrong, wrong[:5]


def _edge(net: object, a: str, b: str) -> str:
    return next(e.getID() for e in net.getNode(a).getOutgoing() if e.getToNode().getID() == b)  # type: ignore[attr-defined]


def test_a_drive_timed_through_the_plans_meets_sumos_red_lights(
    nets: dict[str, Manifest], tmp_path: Path
) -> None:
    """A single car along a street, down an avenue and along another street (7 signals),
    started every 10 s over a cycle: the drive timed through the plans is within seconds
    of SUMO's, where one time for all starts misses by red phases."""
    import sumolib

    net_file = Path(nets["coordinated"].net_file)
    net = sumolib.net.readNet(str(net_file))
    plans = SignalPlans.from_net(net_file)
    nodes = ["n10_0", *(f"n{i}_1" for i in range(10, 4, -1)), "n5_2", "n5_3"]  # avenue 1 runs south
    route = [_edge(net, a, b) for a, b in itertools.pairwise(nodes)]
    assert sum(1 for a, b in itertools.pairwise(route) if (a, b) in plans.turns) >= 7
    departs = list(range(0, 90, 10))
    rou = tmp_path / "car.rou.xml"
    rou.write_text(
        '<routes><vType id="car" speedDev="0" sigma="0"/>'
        + "".join(
            f'<vehicle id="c{d}" type="car" depart="{d}" departPos="0" departSpeed="max" '
            f'arrivalPos="max"><route edges="{" ".join(route)}"/></vehicle>'
            for d in departs
        )
        + "</routes>"
    )
    tripinfo = tmp_path / "car.tripinfo.xml"
    subprocess.run(
        ["sumo", "-n", str(net_file), "-r", str(rou), "--tripinfo-output", str(tripinfo),
         "--no-step-log", "true", "--no-warnings", "true", "--seed", "1"],
        check=True, capture_output=True,
    )  # fmt: skip
    trips = ET.parse(tripinfo).getroot().iter("tripinfo")
    real = {int(t.get("id", "c")[1:]): float(t.get("duration", "nan")) for t in trips}
    speeds = {e.getID(): e.getSpeed() for e in net.getEdges()}
    end = net.getEdge(route[-1]).getLength()
    timed = {d: plans.drive(route, 0.0, end, float(d), speeds.__getitem__) - d for d in departs}
    err_timed = [abs(timed[d] - real[d]) for d in departs]
    err_one = [abs(statistics.mean(real.values()) - real[d]) for d in departs]
    assert max(real.values()) - min(real.values()) > 20.0, real  # the start matters
    assert max(err_timed) < 12.0, (timed, real)
    assert statistics.mean(err_timed) < 0.5 * statistics.mean(err_one), (timed, real)
