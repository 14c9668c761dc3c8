"""SUMO session: start → step → close, and the fleet commands the co-simulation needs.

This is the only module that imports libsumo or traci. Headless runs use libsumo (one
simulation per process, ~10x faster than traci); ``gui=True`` drives sumo-gui over traci
with the same API.

Fleet vehicles are plain SUMO vehicles of a vType with ``personCapacity=4``. Every
planned stop is a *parking* stop (so a waiting vehicle does not block its lane) with a
very long duration: the co-simulation itself ends each stop with :meth:`resume` when
boarding/alighting is over, so service times follow the schedule core's rules exactly,
and an idle vehicle simply stays parked at its last stop instead of reaching the end of
its route (where SUMO would remove it).
"""

from __future__ import annotations

import logging
import os
import shutil
from collections.abc import Collection, Iterable
from dataclasses import dataclass
from pathlib import Path

from prebook_sumo.errors import SimulationError
from prebook_sumo.sumo.process import FLEET_VCLASS, SumoProcess, allows_cars, net_is_geo, run_output_options

log = logging.getLogger(__name__)

FLEET_VTYPE = "fleet"
# edgeData of all vehicles and of the fleet alone: gzip (SUMO compresses any output whose
# name ends in .gz; a Manhattan day is ~300 MB of XML each, ~10x less compressed). Readers
# also accept the uncompressed .xml of older run folders (results.run_files.run_xml).
EDGEDATA_ALL = "edgedata.xml.gz"
EDGEDATA_FLEET = "edgedata_fleet.xml.gz"
EMISSIONS_ALL = "edgedata_emissions.xml.gz"
EMISSIONS_FLEET = "edgedata_emissions_fleet.xml.gz"
EMISSIONS_PERIOD = 3600.0  # s: hourly, what traffic-impact studies report
HOLD = 1.0e7  # "forever": stops are ended by resume()
STOP_LENGTH = 8.0  # parking stop area before the stop position [m]
RUN_OUT = 1000.0  # m of edges appended to a teleporting fleet vehicle's route
RUN_OUT_EDGES = 30  # at most this many
RUN_OUT_TRIES = 4  # first edges of a run-out tried before the vehicle keeps its route
PARKING = 1  # stop flag
DECEL = 4.5  # m/s^2 of the fleet vType, used to find a point the vehicle can still brake for
FCD_FILE = "fcd_fleet.xml.gz"  # fleet-only FCD (output.fcd_period > 0)
# options every session starts with: a state saved then keeps the RNGs and exact values
# (see prebook_sumo.sumo.state); they change nothing else
STATE_OPTIONS = ("--save-state.rng", "true", "--save-state.precision", "17")


@dataclass(frozen=True, slots=True)
class SumoState:
    """A fleet vehicle as SUMO sees it now."""

    road: str
    lane_position: float
    speed: float
    stopped: bool
    next_edge: str | None  # the route's edge after the current one (for internal edges)
    odometer: float


@dataclass(frozen=True, slots=True)
class StopPlacement:
    edge: str
    offset: float


class SumoSession(SumoProcess):
    """An explicit lifecycle around one SUMO simulation: ``start`` → ``step`` → ``close``.

    ``close`` is safe to call twice; the session is also a context manager.
    """

    def __init__(
        self,
        net_file: Path,
        output_dir: Path,
        *,
        begin: float,
        step_length: float,
        seed: int,
        edgedata_period: float,
        fcd_period: float = 0.0,
        extra_additional: tuple[Path, ...] = (),
        route_files: tuple[Path, ...] = (),
        scale: float = 1.0,
        emission_class: str | None = None,
        gui: bool = False,
        load_state: Path | None = None,
        record_from: float | None = None,
    ) -> None:
        self.net_file = Path(net_file)
        # absolute: SUMO resolves file names in an additional file relative to that file
        self.output_dir = Path(output_dir).resolve()
        self.begin = begin
        self.step_length = step_length
        self.seed = seed
        self.edgedata_period = edgedata_period
        self.fcd_period = fcd_period
        self.extra_additional = extra_additional
        self.route_files = route_files
        self.scale = scale
        self.emission_class = emission_class
        self.gui = gui
        self.load_state = load_state  # a saved state to start from (at ``begin``, its time)
        # the per-edge outputs' first interval starts here (a background warm-up before it)
        self.record_from = begin if record_from is None else record_from
        self.subscribed: set[str] = set()  # vehicles whose road is subscribed
        # vehicles SUMO reported removed since the last vanished() (None: not asked yet)
        self._removed: set[str] | None = None
        self._gone: set[str] = set()  # vehicles vanished() found unknown to SUMO
        # added to SUMO's odometers after a state was loaded (it keeps them to 2 decimals)
        self.odometer_offset: dict[str, float] = {}
        super().__init__()

    # -- lifecycle ---------------------------------------------------------------------
    def _command(self) -> list[str]:
        additional = self._write_additional()
        binary = "sumo-gui" if self.gui else "sumo"
        if self.gui and not os.environ.get("DISPLAY"):
            raise SimulationError("--gui needs a display (DISPLAY is not set); run headless instead")
        exe = shutil.which(binary) or binary
        cmd = [
            exe,
            "--net-file",
            str(self.net_file),
            "--additional-files",
            ",".join(str(p) for p in (additional, *self.extra_additional)),
            "--begin",
            f"{self.begin:g}",
            "--step-length",
            f"{self.step_length:g}",
            "--seed",
            str(self.seed),
            *run_output_options(self.output_dir),
            "--ignore-route-errors",
            "false",
            *STATE_OPTIONS,
        ]
        if self.load_state is not None:
            cmd += ["--load-state", str(self.load_state)]
        if self.emission_class:
            cmd += ["--device.emissions.probability", "1"]  # emission totals in tripinfo
        if self.route_files:
            # background traffic; --scale applies to loaded demand only, not to the fleet
            # (inserted through the API)
            cmd += ["--route-files", ",".join(str(p) for p in self.route_files), "--scale", f"{self.scale:g}"]
        if self.fcd_period > 0:
            # fleet only: the fleet vType carries the FCD device (the probability stays 0)
            cmd += [
                "--fcd-output",
                str(self.output_dir / FCD_FILE),
                "--device.fcd.period",
                f"{self.fcd_period:g}",
            ]
            cmd += ["--fcd-output.attributes", "x,y,speed"]
            if net_is_geo(self.net_file):
                cmd += ["--fcd-output.geo", "true"]
        return cmd

    def teleports(self, fleet: Collection[str] | None = None) -> int:
        """Vehicles teleported in the last step (of ``fleet`` only, if given)."""
        if fleet is None:
            return int(self.api.simulation.getStartingTeleportNumber())
        return len(self.teleports_started(fleet))

    def teleports_started(self, fleet: Collection[str]) -> list[str]:
        """The vehicles of ``fleet`` that began a jam teleport in the last step."""
        return [vid for vid in self.api.simulation.getStartingTeleportIDList() if vid in fleet]

    def teleports_ended(self, fleet: Collection[str]) -> list[str]:
        """The vehicles of ``fleet`` that SUMO put back on a lane after a teleport in the
        last step."""
        return [vid for vid in self.api.simulation.getEndingTeleportIDList() if vid in fleet]

    def extend_beyond_route(self, vid: str) -> list[str]:
        """Append a run-out of :data:`RUN_OUT` m of edges to a teleporting vehicle's route;
        the edges appended.

        A fleet vehicle's route ends at its next stop. A vehicle stuck in a jam (at a yield,
        behind a blocked edge) is teleported along its route to the first edge with room;
        if its last edge, the stop's, has none, SUMO removes it ("teleports beyond arrival
        edge") with its customers on board. With a run-out (if SUMO takes one) the
        teleport ends on one of its edges instead: the stop is skipped (SUMO says so), and
        the loop sends the vehicle back to it (:meth:`has_stop`). Only vehicles still in
        a teleport get one, so the driving of every other vehicle stays exactly what it was.

        A vehicle whose teleport began on its last edge may already be gone when this is
        called: SUMO removed it in the same step ("teleports beyond arrival edge", seen on
        a Manhattan day when a vehicle on its stop's edge waited too long for the stop's
        lane). It gets none (``[]``); the loop then loses it like any vehicle SUMO removed
        (:meth:`vanished`), its customers ending as ``lost_vehicle``."""
        v = self.api.vehicle
        try:
            route = list(v.getRoute(vid))
        except self._api.TraCIException:  # raises only for a vehicle SUMO does not know
            return []
        here = max(0, int(v.getRouteIndex(vid)))
        refused: set[str] = set()
        for _ in range(RUN_OUT_TRIES):  # SUMO may refuse a turn (e.g. a lane closed to cars)
            tail = self._run_out(route[-1], set(route) | refused)
            if not tail:
                return []
            try:
                v.setRoute(vid, route[here:] + tail)
            except self._api.TraCIException:
                refused.add(tail[0])
                continue
            return tail
        return []

    def _run_out(self, edge: str, avoid: set[str]) -> list[str]:
        """Successor edges from ``edge`` (straight ahead first, never back onto an edge in
        ``avoid``) until :data:`RUN_OUT` m or a dead end; deterministic."""
        api, length = self.api, 0.0
        tail: list[str] = []
        while length < RUN_OUT and len(tail) < RUN_OUT_EDGES:
            links = []
            for k in range(int(api.edge.getLaneNumber(edge))):
                for link in api.lane.getLinks(f"{edge}_{k}"):
                    lane, direction = link[0], link[6]
                    if allows_cars(api, lane):
                        links.append((direction != "s", lane.rsplit("_", 1)[0], lane))
            nxt = next((n for _, n, _ in sorted(links) if n not in avoid and not n.startswith(":")), None)
            if nxt is None:
                break
            tail.append(nxt)
            avoid.add(nxt)
            length += float(api.lane.getLength(f"{nxt}_0"))
            edge = nxt
        return tail

    def has_stop(self, vid: str) -> bool:
        """Whether the vehicle still has a pending stop in SUMO (a teleport past its stop
        makes SUMO skip it)."""
        return bool(self.api.vehicle.getStops(vid))

    # -- traffic -----------------------------------------------------------------------
    def edge_travel_times(self, edges: tuple[str, ...]) -> list[float]:
        """SUMO's current travel time of each edge: length / mean speed of the vehicles on
        it now (free flow on an empty edge)."""
        get = self.api.edge.getTraveltime
        return [float(get(e)) for e in edges]

    def fleet_roads(self, fleet: Collection[str]) -> dict[str, str]:
        """The road (edge, or ``:``-junction lane's edge) of each fleet vehicle in SUMO now,
        by a subscription per vehicle (one call per step instead of one per vehicle)."""
        api = self.api
        results = api.vehicle.getAllSubscriptionResults()
        road_var = api.constants.VAR_ROAD_ID
        self.subscribe_roads(vid for vid in fleet if vid not in results and vid not in self.subscribed)
        return {vid: r[road_var] for vid, r in results.items() if vid in fleet}

    def subscribe_roads(self, vehicles: Iterable[str]) -> None:
        """Subscribe to the road of each vehicle (those not in SUMO now are skipped)."""
        api = self.api
        for vid in vehicles:
            try:
                api.vehicle.subscribe(vid, [api.constants.VAR_ROAD_ID])
            except api.TraCIException:
                continue  # not (yet) in the simulation
            self.subscribed.add(vid)

    def pending_vehicles(self) -> int:
        """Loaded vehicles still waiting for a gap to be inserted (a jammed net's backlog)."""
        return len(self.api.simulation.getPendingVehicles())

    # -- fleet -------------------------------------------------------------------------
    def add_parked_vehicle(self, vid: str, at: StopPlacement) -> None:
        """Insert a fleet vehicle standing on ``at`` and park it there."""
        api = self.api
        api.route.add(f"init_{vid}", [at.edge])
        api.vehicle.add(
            vid,
            f"init_{vid}",
            typeID=FLEET_VTYPE,
            depart="now",
            departPos=f"{at.offset:.2f}",
            departSpeed="0",
        )
        api.vehicle.setStop(
            vid,
            at.edge,
            pos=at.offset,
            laneIndex=self.stop_lane(at.edge),
            duration=HOLD,
            flags=PARKING,
            startPos=max(0.0, at.offset - STOP_LENGTH),
        )

    def present(self) -> set[str]:
        return set(self.api.vehicle.getIDList())

    def step(self) -> float:
        """One SUMO step (see :meth:`SumoProcess.step`). Once :meth:`vanished` has been
        asked, the vehicles SUMO reports removed ("arrived") before the step (through the
        API, e.g. a fault in a step hook: the step clears that list) and in it are kept
        for the next :meth:`vanished`."""
        removed = self._removed
        if removed is None:
            return super().step()
        arrived = self.api.simulation.getArrivedIDList
        removed.update(arrived())
        t = super().step()
        removed.update(arrived())
        return t

    def vanished(self, fleet: Collection[str]) -> list[str]:
        """The vehicles of ``fleet`` SUMO no longer knows (removed by SUMO, e.g. after a
        failed teleport, or through libsumo), in ``fleet`` order. A vehicle pulling out of
        a parking stop is missing from SUMO's vehicle list for a step but still known.

        The first call checks every vehicle; later ones only those SUMO reported removed
        since the call before (see :meth:`step`): reading the vehicle list every step
        cost ~45 us on Manhattan, the removed list ~1 us (and is empty on most steps)."""
        api = self.api
        removed = self._removed
        if removed is None:
            suspects: Iterable[str] = fleet
            self._removed = set()
        elif not removed:
            suspects = ()
        else:
            suspects = [vid for vid in fleet if vid in removed]
            removed.clear()
        for vid in suspects:
            try:  # raises only for a vehicle SUMO does not know (any more)
                api.vehicle.getRoadID(vid)
            except api.TraCIException:
                self._gone.add(vid)
        return [vid for vid in fleet if vid in self._gone] if self._gone else []

    def state(self, vid: str) -> SumoState:
        v = self.api.vehicle
        road = v.getRoadID(vid)
        next_edge = None
        if road.startswith(":"):
            route = v.getRoute(vid)
            idx = v.getRouteIndex(vid)
            next_edge = route[idx + 1] if idx + 1 < len(route) else None
        return SumoState(
            road=road,
            lane_position=float(v.getLanePosition(vid)),
            speed=float(v.getSpeed(vid)),
            stopped=bool(v.isStopped(vid)),
            next_edge=next_edge,
            odometer=self.odometer(vid),
        )

    def odometer(self, vid: str) -> float:
        return float(self.api.vehicle.getDistance(vid)) + self.odometer_offset.get(vid, 0.0)

    def resume(self, vid: str) -> None:
        """End the stop the vehicle is at."""
        self.api.vehicle.resume(vid)

    def passes_again(self, vid: str, edge: str) -> bool:
        """Whether the vehicle's route comes back to ``edge`` after the edge it is on (a
        loop around the block): SUMO may then hold a stop on ``edge`` for the later pass."""
        v = self.api.vehicle
        return edge in v.getRoute(vid)[int(v.getRouteIndex(vid)) + 1 :]

    def apply_plan(self, vid: str, route: list[str], stops: list[StopPlacement]) -> None:
        """Replace the vehicle's route and pending stops. Raises SimulationError with
        SUMO's message if SUMO refuses (the caller re-plans, e.g. around the block)."""
        v = self.api.vehicle
        try:
            for _ in range(len(v.getStops(vid))):
                v.replaceStop(vid, 0, "")
            v.setRoute(vid, route)
            for s in stops:
                v.setStop(
                    vid,
                    s.edge,
                    pos=s.offset,
                    laneIndex=self.stop_lane(s.edge),
                    duration=HOLD,
                    flags=PARKING,
                    startPos=max(0.0, s.offset - STOP_LENGTH),
                )
        except self._api.TraCIException as exc:
            raise SimulationError(str(exc)) from None

    def closed_to_fleet(self, edges: Iterable[str]) -> list[str]:
        """The edges of ``edges`` none of whose lanes the fleet may use now (closed through
        the API, e.g. ``lane.setDisallowed``); their stop lanes are looked up again."""
        api, out = self.api, []
        for edge in dict.fromkeys(e for e in edges if not e.startswith(":")):
            lanes = range(int(api.edge.getLaneNumber(edge)))
            if not any(allows_cars(api, f"{edge}_{k}") for k in lanes):
                out.append(edge)
                self._stop_lanes.pop(edge, None)
        return out

    def set_speed_factor(self, vid: str, factor: float) -> None:
        self.api.vehicle.setSpeedFactor(vid, factor)

    def find_route(self, from_edge: str, to_edge: str) -> tuple[float, float, tuple[str, ...]]:
        """SUMO's own fastest route for the fleet vType: (travel time, length, edges)."""
        r = self.api.simulation.findRoute(from_edge, to_edge, vType=FLEET_VTYPE)
        return float(r.travelTime), float(r.length), tuple(r.edges)

    # -- files -------------------------------------------------------------------------
    def _write_additional(self) -> Path:
        path = self.output_dir / "sumo_fleet.add.xml"
        emission = f' emissionClass="{self.emission_class}"' if self.emission_class else ""
        path.write_text(
            "<additional>\n"
            f'  <vType id="{FLEET_VTYPE}" vClass="{FLEET_VCLASS}" personCapacity="4" speedDev="0" sigma="0" '
            f'decel="{DECEL}"{emission}>\n'
            + ('    <param key="has.fcd.device" value="true"/>\n' if self.fcd_period > 0 else "")
            + "  </vType>\n"
            f'  <edgeData id="fleet_edges" file="{self.output_dir / EDGEDATA_ALL}" '
            f'period="{self.edgedata_period:g}" begin="{self.record_from:g}" excludeEmpty="true" '
            'withInternal="true"/>\n'
            # the fleet alone, for traffic-impact studies with background traffic
            f'  <edgeData id="fleet_only_edges" file="{self.output_dir / EDGEDATA_FLEET}" '
            f'period="{self.edgedata_period:g}" begin="{self.record_from:g}" excludeEmpty="true" '
            f'withInternal="true" vTypes="{FLEET_VTYPE}"/>\n'
            + (self._emission_data() if self.emission_class else "")
            + "</additional>\n"
        )
        return path

    def _emission_data(self) -> str:
        """Per-edge emissions of all vehicles and of the fleet alone, hourly (gzip: a day
        of 11,735 edges is tens of MB as plain XML)."""
        out = ""
        for ident, name, only in (
            ("emissions_all", EMISSIONS_ALL, ""),
            ("emissions_fleet", EMISSIONS_FLEET, f' vTypes="{FLEET_VTYPE}"'),
        ):
            out += (
                f'  <edgeData id="{ident}" type="emissions" file="{self.output_dir / name}" '
                f'period="{EMISSIONS_PERIOD:g}" begin="{self.record_from:g}" excludeEmpty="true" '
                f'withInternal="true"{only}/>\n'
            )
        return out
