"""Faults in SUMO's traffic, injected into a running co-simulation (for tests and what-ifs).

A fault is a change SUMO's traffic could bring by itself: a lane closed, an edge slowed to
a crawl, an edge blocked by a stopped vehicle (a jam), a vehicle moved elsewhere (a
teleport), a vehicle removed. Each helper makes one
such change through the session's libsumo API; :func:`at` turns it into a step hook of
:class:`~prebook_sumo.simulation.loop.CoSimulation` (``on_step``, called with the time
before every SUMO step) that fires once::

    sim = CoSimulation(cfg, out)
    sim.step_hooks.append(faults.at(600, lambda: faults.close_lane(sim.session, "E1_0")))
    sim.run()

The loop is not told: it must notice what SUMO does (late arrivals, a vehicle gone) as it
would in a real run, and every accepted customer still ends in a status with its reason.
"""

from __future__ import annotations

from collections.abc import Callable

from prebook_sumo.sumo.process import allows_cars
from prebook_sumo.sumo.session import FLEET_VCLASS, SumoSession


def at(time: float, fault: Callable[[], object]) -> Callable[[float], None]:
    """A step hook that calls ``fault()`` once, before the first step at or after ``time``."""
    fired = False

    def hook(t: float) -> None:
        nonlocal fired
        if not fired and t >= time:
            fired = True
            fault()

    return hook


def close_lane(session: SumoSession, lane: str) -> None:
    """Close ``lane`` to the fleet's vehicle class (vehicles on it may finish crossing)."""
    api = session.api
    api.lane.setDisallowed(lane, [*api.lane.getDisallowed(lane), FLEET_VCLASS])


def slow_edge(session: SumoSession, edge: str, speed: float) -> None:
    """Set every lane of ``edge`` to the speed limit ``speed`` [m/s] (e.g. 0.5: a crawl)."""
    session.api.edge.setMaxSpeed(edge, speed)


def teleport(session: SumoSession, vehicle: str, edge: str, offset: float) -> None:
    """Move ``vehicle`` ahead to ``offset`` on ``edge`` of its current route (on the lane
    the fleet stops on), as SUMO's own teleports move a vehicle stuck in a jam."""
    session.api.vehicle.moveTo(vehicle, f"{edge}_{session.stop_lane(edge)}", offset)


def remove_vehicle(session: SumoSession, vehicle: str) -> None:
    """Remove ``vehicle`` from the simulation, as SUMO does after a failed teleport."""
    session.api.vehicle.remove(vehicle)


def block_edge(session: SumoSession, edge: str, duration: float) -> list[str]:
    """Fill every car lane of ``edge`` with one long vehicle that stands still for
    ``duration`` s: a jam no one can enter (e.g. a broken-down truck). A fleet vehicle
    heading into it waits at the junction until SUMO teleports it; the blockers' ids."""
    api = session.api
    vtype = "fault_blocker"
    if vtype not in api.vehicletype.getIDList():
        api.vehicletype.copy("DEFAULT_VEHTYPE", vtype)
        api.vehicletype.setMinGap(vtype, 0.0)
    route = f"fault_route_{edge}"
    if route not in api.route.getIDList():
        api.route.add(route, [edge])
    ids = []
    for k in range(int(api.edge.getLaneNumber(edge))):
        lane = f"{edge}_{k}"
        if not allows_cars(api, lane):
            continue
        end = float(api.lane.getLength(lane)) - 0.5
        vid = f"fault_blocker_{edge}_{k}"
        # a type per length: the blocker covers the whole lane but its first metre
        api.vehicletype.copy(vtype, vid)
        api.vehicletype.setLength(vid, end - 1.0)
        api.vehicle.add(
            vid, route, typeID=vid, depart="now", departLane=str(k), departPos=f"{end:.2f}", departSpeed="0"
        )
        api.vehicle.setStop(vid, edge, pos=end, laneIndex=k, duration=duration)
        ids.append(vid)
    return ids
