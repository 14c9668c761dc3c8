"""SUMO's own taxi device as a peer baseline: the libsumo/traci part.

SUMO dispatches and routes the fleet itself (``--device.taxi.dispatch-algorithm``);
this module only sets the scenario up and reports what happened:

* fleet vehicles of a vType with ``has.taxi.device=true``, ``personCapacity`` = the
  fleet's capacity and the taxi device's ``pickUpDuration`` / ``dropOffDuration`` = the
  boarding time (customers' own ``boardingDuration`` is 0, so a pick-up stop lasts
  exactly the boarding time, as in our schedule core);
* customers as SUMO persons with one ``<ride lines="taxi"/>``, loaded from a route file
  and departing (= making their reservation) at their earliest pick-up time;
* :meth:`TaxiSession.remove_customer` lets the caller enforce the max-wait deadline
  (SUMO has no such option: ``--time-to-teleport.ride`` teleports waiting persons to
  their destination instead of rejecting them).

Like :class:`~prebook_sumo.sumo.session.SumoSession` it has an explicit lifecycle
(``start`` → ``step`` → ``close``, ``close`` safe twice, a context manager) and uses
libsumo (one simulation per process).
"""

from __future__ import annotations

import logging
import shutil
from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path
from xml.sax.saxutils import quoteattr

from prebook_sumo.errors import SimulationError

# DECEL: as our fleet
from prebook_sumo.sumo.process import SumoProcess, run_output_options
from prebook_sumo.sumo.session import DECEL, EDGEDATA_ALL

log = logging.getLogger(__name__)

TAXI_VTYPE = "taxi_fleet"
CUSTOMER_VTYPE = "taxi_customer"
ROUTING_ALGORITHMS = ("dijkstra", "astar", "CH", "CHWrapper")
DISPATCHERS = ("greedy", "greedyClosest", "greedyShared", "routeExtension")
RESERVATION_ASSIGNED = 4
IDLE_HOLD = 1.0e7  # duration of a repaired idle stop ("until dispatched")
PARKING = 1  # stop flag  # reservation state flag of person.getTaxiReservations


@dataclass(frozen=True, slots=True)
class Customer:
    """One customer for SUMO: appears at ``depart`` on ``origin``/``origin_pos`` and rides
    a taxi to ``destination``/``destination_pos``."""

    id: str
    depart: float
    origin: str
    origin_pos: float
    destination: str
    destination_pos: float


@dataclass(frozen=True, slots=True)
class TaxiSetup:
    """Everything SUMO's taxi scenario needs besides the net."""

    dispatcher: str
    dispatch_period: float
    capacity: int
    boarding_time: float
    speed_factor: float = 1.0
    dispatch_params: str = ""  # KEY:VALUE[,KEY:VALUE], passed to --device.taxi.dispatch-algorithm.params
    # SUMO's --routing-algorithm for the dispatcher's routes; "CH" (hierarchy rebuilt from
    # the edge weights every --weight-period) is ~20x faster than the default on Manhattan
    routing_algorithm: str = "dijkstra"


class TaxiSession(SumoProcess):
    """One SUMO simulation with taxi-device fleet vehicles and taxi customers."""

    def __init__(
        self,
        net_file: Path,
        output_dir: Path,
        setup: TaxiSetup,
        customers: Iterable[Customer],
        *,
        begin: float,
        step_length: float,
        seed: int,
        edgedata_period: float,
    ) -> None:
        if setup.dispatcher not in DISPATCHERS:
            raise SimulationError(
                f"unknown SUMO taxi dispatcher {setup.dispatcher!r}; choose one of {', '.join(DISPATCHERS)}"
            )
        self.net_file = Path(net_file)
        # absolute: SUMO resolves file names in an additional file relative to that file
        self.output_dir = Path(output_dir).resolve()
        self.setup = setup
        self.customers = sorted(customers, key=lambda c: (c.depart, c.id))
        self.begin = begin
        self.step_length = step_length
        self.seed = seed
        self.edgedata_period = edgedata_period
        super().__init__()

    # -- lifecycle ---------------------------------------------------------------------
    def _command(self) -> list[str]:
        additional = self._write_additional()
        routes = self._write_customers()
        s = self.setup
        cmd = [
            shutil.which("sumo") or "sumo",
            "--net-file",
            str(self.net_file),
            "--additional-files",
            str(additional),
            "--route-files",
            str(routes),
            "--begin",
            f"{self.begin:g}",
            "--step-length",
            f"{self.step_length:g}",
            "--seed",
            str(self.seed),
            "--device.taxi.dispatch-algorithm",
            s.dispatcher,
            "--device.taxi.dispatch-period",
            f"{s.dispatch_period:g}",
            "--device.taxi.idle-algorithm",
            "stop",
            *run_output_options(self.output_dir),
            "--time-to-teleport.ride",
            "-1",
        ]
        if s.dispatch_params:
            cmd += ["--device.taxi.dispatch-algorithm.params", s.dispatch_params]
        if s.routing_algorithm != "dijkstra":
            cmd += ["--routing-algorithm", s.routing_algorithm]
        return cmd

    def stops_ended(self) -> tuple[str, ...]:
        return tuple(self.api.simulation.getStopEndingVehiclesIDList())

    def teleports(self) -> int:
        return int(self.api.simulation.getStartingTeleportNumber())

    # -- fleet -------------------------------------------------------------------------
    def add_taxi(self, vid: str, edge: str, offset: float) -> None:
        """Insert a taxi standing at ``offset`` on ``edge`` (it idles there until dispatched)."""
        api = self.api
        api.route.add(f"init_{vid}", [edge])
        api.vehicle.add(
            vid, f"init_{vid}", typeID=TAXI_VTYPE, depart="now", departPos=f"{offset:.2f}", departSpeed="0"
        )

    def arrived(self) -> set[str]:
        """Vehicles SUMO removed from the simulation in the last step."""
        return set(self.api.simulation.getArrivedIDList())

    def present(self) -> set[str]:
        return set(self.api.vehicle.getIDList())

    def position(self, vid: str) -> tuple[str, float]:
        v = self.api.vehicle
        return str(v.getRoadID(vid)), float(v.getLanePosition(vid))

    def passengers(self, vid: str) -> tuple[str, ...]:
        return tuple(self.api.vehicle.getPersonIDList(vid))

    def odometer(self, vid: str) -> float:
        return float(self.api.vehicle.getDistance(vid))

    def is_stopped(self, vid: str) -> bool:
        return bool(self.api.vehicle.isStopped(vid))

    def keep_in_service(self, vid: str) -> bool:
        """Repair a taxi that SUMO's idle algorithm failed to park.

        When a reservation is cancelled (or a taxi becomes idle while it cannot brake for
        an idle stop on its current edge, SUMO: "Idle taxi ... could not stop within"), the
        taxi is left without stops on the last edge of its route and SUMO removes it one
        step later. Here it gets the next edge and an idle parking stop there instead (an
        ``idling`` stop, which the dispatcher ends when it assigns the taxi). Returns True
        if a repair was made.
        """
        v = self.api.vehicle
        if v.isStopped(vid) or v.getStops(vid):
            return False
        route = v.getRoute(vid)
        if v.getRouteIndex(vid) < len(route) - 1:
            return False
        last = route[-1]
        nxt = self._successor(last)
        if nxt is None:
            return False
        lane = self.stop_lane(nxt)
        length = float(self.api.lane.getLength(f"{nxt}_{lane}"))
        pos = min(max(10.0, length / 2), length - 0.5)
        try:
            v.setRoute(vid, [last, nxt])
            v.setStop(
                vid,
                nxt,
                pos=pos,
                laneIndex=lane,
                duration=IDLE_HOLD,
                flags=PARKING,
                startPos=max(0.0, pos - 8.0),
            )
            v.setStopParameter(vid, 0, "actType", "idling")
        except self.api.TraCIException as exc:
            log.warning("could not keep taxi %s in service: %s", vid, exc)
            return False
        return True

    def _successor(self, edge: str) -> str | None:
        """A normal edge a passenger car can enter from ``edge``."""
        lanes = self.api.lane
        for k in range(int(self.api.edge.getLaneNumber(edge))):
            for link in lanes.getLinks(f"{edge}_{k}"):
                succ = str(lanes.getEdgeID(link[0]))
                allowed = lanes.getAllowed(link[0])  # empty: every class
                if not succ.startswith(":") and (not allowed or "passenger" in allowed):
                    return succ
        return None

    def set_speed_factor(self, vid: str, factor: float) -> None:
        self.api.vehicle.setSpeedFactor(vid, factor)

    # -- customers ---------------------------------------------------------------------
    def assigned_customers(self) -> set[str]:
        """Persons whose reservation SUMO's dispatcher has assigned to a taxi (not yet
        picked up)."""
        out: set[str] = set()
        for r in self.api.person.getTaxiReservations(RESERVATION_ASSIGNED):
            out.update(r.persons)
        return out

    def remove_customer(self, pid: str) -> bool:
        """Remove a waiting customer (its reservation goes with it). False if SUMO no
        longer knows the person."""
        try:
            self.api.person.remove(pid)
        except self.api.TraCIException as exc:
            log.info("could not remove customer %s: %s", pid, exc)
            return False
        return True

    # -- files -------------------------------------------------------------------------
    def _write_additional(self) -> Path:
        s = self.setup
        path = self.output_dir / "sumo_taxi.add.xml"
        path.write_text(
            taxi_types_xml(s.capacity, s.boarding_time, s.speed_factor, self.output_dir, self.edgedata_period)
        )
        return path

    def _write_customers(self) -> Path:
        path = self.output_dir / "customers.rou.xml"
        with path.open("w") as fh:
            fh.write("<routes>\n")
            for c in self.customers:
                fh.write(
                    f'  <person id={quoteattr(c.id)} depart="{c.depart:.2f}" departPos="{c.origin_pos:.2f}" '
                    f'type="{CUSTOMER_VTYPE}">\n'
                    f"    <ride from={quoteattr(c.origin)} to={quoteattr(c.destination)} "
                    f'arrivalPos="{c.destination_pos:.2f}" lines="taxi"/>\n'
                    "  </person>\n"
                )
            fh.write("</routes>\n")
        return path


def taxi_types_xml(
    capacity: int, boarding_time: float, speed_factor: float, output_dir: Path, edgedata_period: float
) -> str:
    """The additional file of both SUMO-dispatcher peers (the taxi device's dispatchers and
    drtOnline): the taxi vType (our capacity, boarding time per stop, speed factor), the
    customers' vType and the fleet's edgeData."""
    return (
        "<additional>\n"
        f'  <vType id="{TAXI_VTYPE}" vClass="passenger" personCapacity="{capacity}" speedDev="0" '
        f'sigma="0" decel="{DECEL}" speedFactor="{speed_factor:g}">\n'
        '    <param key="has.taxi.device" value="true"/>\n'
        f'    <param key="device.taxi.pickUpDuration" value="{boarding_time:g}"/>\n'
        f'    <param key="device.taxi.dropOffDuration" value="{boarding_time:g}"/>\n'
        "  </vType>\n"
        f'  <vType id="{CUSTOMER_VTYPE}" vClass="pedestrian" boardingDuration="0"/>\n'
        f'  <edgeData id="fleet_edges" file="{output_dir / EDGEDATA_ALL}" '
        f'period="{edgedata_period:g}" excludeEmpty="true"/>\n'
        "</additional>\n"
    )
