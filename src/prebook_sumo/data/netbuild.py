"""Build the SUMO road network of a case study from real map data.

Three sources, one post-processing:

* an OSM file (``--osm``): XML, e.g. an Overpass export, or a PBF extract, e.g. from
  Geofabrik (its roads are first written as XML by :mod:`.osm_pbf`);
* a MATSim network XML (``--matsim``); its coordinates are in a projected CRS (for the
  Manhattan file EPSG:2263, US survey feet), so the nodes are re-projected to lon/lat
  with pyproj and written as SUMO plain XML (``.nod.xml``/``.edg.xml``) that netconvert
  projects to UTM; edge lengths then come from the geometry in metres. The file's
  ``length`` attributes are used to check the CRS (the straight-line distance of the
  re-projected nodes must match them), not copied: SUMO cuts every edge at its junctions
  and adds internal lanes, so copying them would count each junction twice;
* a place name (``--place``) downloaded with osmnx (optional extra ``[osm]``, needs
  internet), saved as OSM XML and converted as above.

Post-processing for all: passenger-car roads only, isolated edges removed, then the
largest *strongly* connected component of the turn-aware edge graph (the graph the
network oracle routes on) is kept. ``netconvert --keep-edges.components`` keeps weakly
connected parts only, so the strong component is computed here with scipy and the rest
removed by a second netconvert pass (repeated until one component remains).

Every build writes ``<name>.net.xml``, ``manifest.json`` (source, date, counts, total
km, the exact netconvert commands, what was filtered and why) and ``netconvert.log``
into the output folder and returns the :class:`Manifest`.
"""

from __future__ import annotations

import datetime as dt
import hashlib
import json
import shlex
import shutil
import subprocess
import time
from collections.abc import Sequence
from dataclasses import asdict, dataclass, field
from pathlib import Path

import sumolib

from prebook_sumo.data import signals as tls
from prebook_sumo.data.matsim import matsim_to_plain
from prebook_sumo.data.net_check import VEHICLE_CLASS, ComponentStats, check_net, component_stats
from prebook_sumo.data.net_sources import SourceKind, check_osm, download_place, existing_source, guess_kind
from prebook_sumo.data.osm_pbf import is_pbf, pbf_to_osm_xml
from prebook_sumo.errors import NetworkError

__all__ = ["COMMON_OPTIONS", "ComponentStats", "Manifest", "SourceKind", "build_net", "check_net"]

MAX_SCC_PASSES = 4

# Options shared by every source.
COMMON_OPTIONS: tuple[str, ...] = (
    "--remove-edges.isolated",
    "true",
    "--no-turnarounds.except-deadend",
    "true",
    "--junctions.corner-detail",
    "5",
    "--output.street-names",
    "true",
)
# OSM: passenger roads only (no parking aisles / driveways / tracks), joined junction
# clusters (dual carriageways), ramps, OSM signals kept and merged, simple ones dropped.
OSM_OPTIONS: tuple[str, ...] = (
    "--keep-edges.by-vclass",
    VEHICLE_CLASS,
    "--remove-edges.by-type",
    "highway.service,highway.track,highway.services,highway.raceway",
    "--geometry.remove",
    "true",
    "--ramps.guess",
    "true",
    "--junctions.join",
    "true",
    "--tls.guess-signals",
    "true",
    "--tls.discard-simple",
    "true",
    "--tls.join",
    "true",
    "--keep-edges.components",
    "1",
)
# MATSim: links are already junction-to-junction; it has no signal data, so guess them.
MATSIM_OPTIONS: tuple[str, ...] = (
    "--proj.utm",
    "true",
    "--keep-edges.by-vclass",
    VEHICLE_CLASS,
    "--tls.guess",
    "true",
    "--keep-edges.components",
    "1",
)
COORDINATION_SEED = 42  # seed of the random trips whose routes the green waves follow
TRAFFIC_LIGHTS = ("default", "guess", "coordinated", "none")
_TLS_FLAGS = ("--tls.guess", "--tls.guess-signals", "--tls.discard-simple", "--tls.join")


def _with_traffic_lights(options: tuple[str, ...], mode: str, cycle: int) -> tuple[str, ...]:
    """The netconvert options of a source with its traffic-light flags replaced."""
    if mode == "default":
        return options
    out: list[str] = []
    it = iter(options)
    for opt in it:
        if opt in _TLS_FLAGS:
            next(it)  # drop the flag's value
            continue
        out.append(opt)
    if mode == "guess":
        out += ["--tls.guess", "true", "--tls.join", "true"]
    elif mode == "coordinated":
        out += tls.guess_options(cycle)
    else:
        out += ["--tls.discard-loaded", "true", "--tls.guess", "false"]
    return tuple(out)


@dataclass
class Manifest:
    """What was built, from what, how; written as ``manifest.json`` next to the net."""

    name: str
    source_kind: str
    source: str
    net_file: str
    created_utc: str
    sumo_version: str
    junctions: int
    edges: int
    total_km: float
    lane_km: float
    traffic_lights: int
    bounds_lonlat: list[float]
    source_sha256: str = ""
    netconvert_commands: list[str] = field(default_factory=list)
    filtered: dict[str, int] = field(default_factory=dict)
    seconds: float = 0.0
    net_size_bytes: int = 0
    signals: dict[str, object] = field(default_factory=dict)

    def write(self, path: Path) -> None:
        path.write_text(json.dumps(asdict(self), indent=2) + "\n")

    @classmethod
    def read(cls, path: Path) -> Manifest:
        return cls(**json.loads(Path(path).read_text()))

    def summary(self) -> str:
        lines = [
            f"net {self.net_file}",
            f"  from {self.source_kind} {self.source}",
            f"  {self.junctions} junctions, {self.edges} passenger edges, {self.total_km:.1f} km "
            f"({self.lane_km:.1f} lane-km), {self.traffic_lights} traffic lights",
            f"  {self.net_size_bytes / 1e6:.1f} MB, built in {self.seconds:.1f} s",
        ]
        if self.signals.get("mode") == "coordinated":
            lines.append(
                f"  signals: {self.signals['programs']} fixed-time plans on a {self.signals['cycle_s']} s "
                f"cycle, {self.signals['programs_with_offset']} with a green-wave offset"
            )
        for why, n in self.filtered.items():
            lines.append(f"  filtered: {n} {why}")
        return "\n".join(lines)


def build_net(
    source: str | Path,
    output_dir: Path,
    *,
    kind: SourceKind | None = None,
    name: str | None = None,
    crs: str | None = None,
    extra_options: Sequence[str] = (),
    traffic_lights: str = "default",
    signal_cycle: int = tls.DEFAULT_CYCLE,
    verbose: bool = False,
) -> Manifest:
    """Build ``output_dir/<name>.net.xml`` from an OSM file, a MATSim file or a place name.

    ``kind`` is guessed from the file's root element when not given (a string that is no
    existing file needs ``kind="place"``). ``name`` defaults to the output folder's name.
    ``crs`` overrides the MATSim file's CRS (default: its ``coordinateReferenceSystem``
    attribute, else EPSG:2263). ``extra_options`` are appended to the first netconvert
    call. ``traffic_lights``: ``default`` (OSM: the mapped signals; MATSim: guessed),
    ``guess`` (netconvert guesses them), ``coordinated`` (guessed static plans on one
    ``signal_cycle`` with green-wave offsets along the main flows, see
    :mod:`prebook_sumo.data.signals`), or ``none`` (priority junctions only — SUMO's
    travel times then vary far less around the plan, see the README).
    """
    if traffic_lights not in TRAFFIC_LIGHTS:
        raise NetworkError(f"traffic lights {traffic_lights!r}: choose one of {', '.join(TRAFFIC_LIGHTS)}")
    if traffic_lights == "coordinated":
        tls.check_cycle(signal_cycle)
    t0 = time.perf_counter()
    output_dir = Path(output_dir)
    name = name or output_dir.name
    if kind is None:
        kind = guess_kind(source)
    output_dir.mkdir(parents=True, exist_ok=True)
    work = output_dir / "build"
    work.mkdir(exist_ok=True)
    net_file = output_dir / f"{name}.net.xml"
    filtered: dict[str, int] = {}
    if kind == "place":
        osm_file = download_place(str(source), output_dir / f"{name}.osm")
        src_path: Path | None = osm_file
        inputs = ["--osm-files", str(osm_file)]
        options = OSM_OPTIONS
    elif kind == "osm":
        src_path = existing_source(source)
        osm_xml = src_path
        if is_pbf(src_path):  # netconvert reads XML only; kept in build/ for the manifest's commands
            roads = pbf_to_osm_xml(src_path, work / f"{name}.roads.osm")
            osm_xml = roads.xml
            filtered["OSM PBF: nodes on no highway=* way (not converted to XML)"] = roads.nodes_left_out
        check_osm(osm_xml)
        inputs = ["--osm-files", str(osm_xml)]
        options = OSM_OPTIONS
    elif kind == "matsim":
        src_path = existing_source(source)
        nod, edg, filtered = matsim_to_plain(src_path, work / name, crs=crs)
        inputs = ["--node-files", str(nod), "--edge-files", str(edg)]
        options = MATSIM_OPTIONS
    else:
        raise NetworkError(f"unknown network source kind {kind!r}; use osm, matsim or place")

    options = _with_traffic_lights(options, traffic_lights, signal_cycle)
    raw = work / f"{name}.raw.net.xml"
    log: list[str] = []
    first = ["netconvert", *inputs, *options, *COMMON_OPTIONS, *extra_options, "--output-file", str(raw)]
    commands = [first]
    _netconvert(first, src_path or Path(str(source)), log, verbose)
    stats = component_stats(raw)
    if stats.n_edges == 0:
        raise NetworkError(
            f"{source}: netconvert produced no road a passenger car may use; check that the file "
            "covers a road network (OSM ways with highway=* tags / MATSim links with mode car)"
        )
    current = raw
    removed_total = 0
    for k in range(MAX_SCC_PASSES):
        if not stats.outside:
            break
        remove = work / f"scc_remove_{k}.txt"
        remove.write_text("\n".join(stats.outside) + "\n")
        removed_total += len(stats.outside)
        nxt = work / f"{name}.scc{k}.net.xml"
        cmd = [
            "netconvert",
            "--sumo-net-file",
            str(current),
            "--remove-edges.input-file",
            str(remove),
            # removing edges leaves unused signal states behind; rebuild the programs
            "--tls.rebuild",
            "true",
            *COMMON_OPTIONS,
            "--output-file",
            str(nxt),
        ]
        commands.append(cmd)
        _netconvert(cmd, current, log, verbose)
        current = nxt
        stats = component_stats(current)
    if stats.outside:
        raise NetworkError(
            f"{source}: the passenger network still has {stats.n_components} strongly connected parts "
            f"after {MAX_SCC_PASSES} passes; inspect {current} (e.g. with netedit)"
        )
    shutil.move(str(current), net_file)
    signal_info: dict[str, object] = {"mode": traffic_lights}
    if traffic_lights == "coordinated":
        done = tls.coordinate(net_file, work, cycle=signal_cycle, seed=COORDINATION_SEED, log=log)
        commands += done.commands
        signal_info |= {
            "cycle_s": done.cycle,
            "coordinated_by": "tlsCoordinator.py on randomTrips.py routes",
            "programs": done.programs,
            "programs_with_offset": done.nonzero_offsets,
        }
    if removed_total:
        filtered["edges outside the largest strongly connected component (removed)"] = removed_total
    (output_dir / "netconvert.log").write_text("\n".join(log) + "\n")
    manifest = _manifest(name, kind, source, src_path, net_file, commands, filtered, time.perf_counter() - t0)
    manifest.signals = signal_info
    manifest.write(output_dir / "manifest.json")
    for p in work.glob("*.net.xml"):
        p.unlink()
    return manifest


# -- netconvert and the manifest ---------------------------------------------------


def _netconvert(cmd: list[str], source: Path, log: list[str], verbose: bool) -> None:
    if shutil.which(cmd[0]) is None:
        raise NetworkError("netconvert is not on PATH; install SUMO with `pip install eclipse-sumo`")
    log.append("$ " + shlex.join(cmd))
    if verbose:
        print("$", shlex.join(cmd))
    proc = subprocess.run(cmd, capture_output=True, text=True)
    log.extend([proc.stdout.strip(), proc.stderr.strip()])
    if proc.returncode != 0:
        errors = [ln for ln in proc.stderr.splitlines() if ln.startswith("Error")] or proc.stderr.splitlines()
        raise NetworkError(
            f"netconvert could not convert {source}: "
            + " | ".join(errors[-5:])
            + "; check the input file (the full command and log are above)"
        )


def _manifest(
    name: str,
    kind: str,
    source: str | Path,
    src_path: Path | None,
    net_file: Path,
    commands: list[list[str]],
    filtered: dict[str, int],
    seconds: float,
) -> Manifest:
    net = sumolib.net.readNet(str(net_file))
    edges = [e for e in net.getEdges(withInternal=False) if e.getFunction() == "" and e.allows(VEHICLE_CLASS)]
    xmin, ymin, xmax, ymax = net.getBoundary()
    lo1, la1 = net.convertXY2LonLat(xmin, ymin)
    lo2, la2 = net.convertXY2LonLat(xmax, ymax)
    digest = ""
    if src_path is not None and src_path.is_file():
        h = hashlib.sha256()
        with src_path.open("rb") as fh:
            for chunk in iter(lambda: fh.read(1 << 20), b""):
                h.update(chunk)
        digest = h.hexdigest()
    version = subprocess.run(["netconvert", "--version"], capture_output=True, text=True).stdout
    return Manifest(
        name=name,
        source_kind=kind,
        source=str(source),
        net_file=str(net_file),
        created_utc=dt.datetime.now(dt.UTC).isoformat(timespec="seconds"),
        sumo_version=version.splitlines()[0].strip() if version else "",
        junctions=sum(1 for nd in net.getNodes() if nd.getType() != "internal"),
        edges=len(edges),
        total_km=round(sum(e.getLength() for e in edges) / 1000, 3),
        lane_km=round(sum(e.getLength() * e.getLaneNumber() for e in edges) / 1000, 3),
        traffic_lights=len(net.getTrafficLights()),
        bounds_lonlat=[round(v, 6) for v in (lo1, la1, lo2, la2)],
        source_sha256=digest,
        netconvert_commands=[shlex.join(c) for c in commands],
        filtered=filtered,
        seconds=round(seconds, 2),
        net_size_bytes=net_file.stat().st_size,
    )
