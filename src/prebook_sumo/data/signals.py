"""Coordinated fixed-time signals: a common cycle and green waves along the main flows.

Manhattan's signals run fixed-time plans on a common cycle (~90 s) with offsets that give
green waves along the one-way avenues. netconvert's guessed signals share a cycle but start
every plan at offset 0, so a car driving up an avenue meets red lights at random; the
fleet's travel times then scatter far around any plan.

How the waves are made, with SUMO's own tools (no hand-written optimizer):

1. netconvert guesses the signals as static plans with one cycle time
   (``--tls.cycle.time``) and the ``opposites`` layout (both directions of a street green
   together, as on a two-phase Manhattan crossing);
2. ``randomTrips.py`` draws long trips (``--min-distance``, fringe-weighted) and routes them
   with duarouter: on a grid of fast avenues and slow side streets their routes follow the
   avenues in their one-way direction;
3. ``tlsCoordinator.py`` sorts consecutive signal pairs by road priority and by how many of
   those routes pass them, and sets each plan's offset so that a vehicle at the speed
   limit that left the first signal on green arrives at the next one on green;
4. netconvert writes the offsets into the net (``--tllogic-files``), so the net file alone
   carries the plans and every run, the oracle and the audit see the same signals.

Why ``tlsCoordinator.py`` and not netconvert: netconvert has no offset coordination (only
``--tls.half-offset`` / ``--tls.quarter-offset`` by hand); ``tlsCoordinator.py`` is SUMO's
own green-wave tool and needs only a net and routes.
"""

from __future__ import annotations

import shlex
import subprocess
import sys
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

import sumo  # the eclipse-sumo package: SUMO's tools/ (no libsumo)

from prebook_sumo.errors import NetworkError

DEFAULT_CYCLE = 90
ROUTE_PERIOD = 2.0  # s between random trips: 1,800 routes over the hour below
ROUTE_HORIZON = 3600
MIN_TRIP_DISTANCE = 2000.0  # m: long trips, i.e. avenue trips on Manhattan's grid
FRINGE_FACTOR = 5


def guess_options(cycle: int) -> list[str]:
    """netconvert options for guessed static signals on one common cycle."""
    return [
        "--tls.guess",
        "true",
        "--tls.join",
        "true",
        "--tls.default-type",
        "static",
        "--tls.cycle.time",
        str(int(cycle)),
        "--tls.layout",
        "opposites",
    ]


@dataclass(frozen=True)
class Coordination:
    """What :func:`coordinate` did: the commands (for the manifest) and the plans set."""

    commands: list[list[str]]
    programs: int
    nonzero_offsets: int
    cycle: int


def _tool(name: str) -> str:
    path = Path(sumo.SUMO_HOME) / "tools" / name
    if not path.is_file():
        raise NetworkError(f"SUMO tool {name} not found under {path.parent}; reinstall eclipse-sumo")
    return str(path)


def _run(cmd: list[str], what: str, log: list[str]) -> None:
    log.append("$ " + shlex.join(cmd))
    proc = subprocess.run(cmd, capture_output=True, text=True)
    log.extend([proc.stdout.strip(), proc.stderr.strip()])
    if proc.returncode != 0:
        tail = " | ".join((proc.stderr or proc.stdout).strip().splitlines()[-3:])
        raise NetworkError(f"{what} failed: {tail}")


def _offsets(add_file: Path) -> tuple[int, int]:
    programs = nonzero = 0
    for _ev, el in ET.iterparse(add_file):
        if el.tag == "tlLogic":
            programs += 1
            nonzero += float(el.get("offset", "0")) != 0.0
    return programs, nonzero


def check_cycle(cycle: int) -> None:
    """Refuse a cycle no city runs, before anything is built."""
    if not 30 <= cycle <= 240:
        raise NetworkError(f"signal cycle {cycle} s: choose 30-240 s (Manhattan runs ~90 s)")


def coordinate(net_file: Path, work: Path, *, cycle: int, seed: int, log: list[str]) -> Coordination:
    """Set green-wave offsets of every signal plan of ``net_file`` in place (see module doc)."""
    check_cycle(cycle)
    work.mkdir(parents=True, exist_ok=True)
    trips, routes = work / "coordination.trips.xml", work / "coordination.rou.xml"
    offsets = work / "coordination.offsets.add.xml"
    random_trips = [
        sys.executable,
        _tool("randomTrips.py"),
        "-n",
        str(net_file),
        "-o",
        str(trips),
        "-r",
        str(routes),
        "--seed",
        str(seed),
        "-e",
        str(ROUTE_HORIZON),
        "-p",
        str(ROUTE_PERIOD),
        "--min-distance",
        str(MIN_TRIP_DISTANCE),
        "--fringe-factor",
        str(FRINGE_FACTOR),
        "--validate",
    ]
    _run(random_trips, "randomTrips.py (routes for the signal coordination)", log)
    coordinator = [sys.executable, _tool("tlsCoordinator.py"), "-n", str(net_file), "-r", str(routes)]
    coordinator += ["-o", str(offsets)]
    _run(coordinator, "tlsCoordinator.py", log)
    programs, nonzero = _offsets(offsets)
    baked = work / "coordinated.net.xml"
    bake = ["netconvert", "--sumo-net-file", str(net_file), "--tllogic-files", str(offsets)]
    bake += ["--output-file", str(baked), "--no-warnings", "true"]
    _run(bake, "netconvert (writing the signal offsets into the net)", log)
    baked.replace(net_file)
    return Coordination([random_trips, coordinator, bake], programs, nonzero, cycle)
