"""What the loop tells SUMO about a fleet vehicle, and what it reads back.

* :func:`divertible_state`: the vehicle's *divertible state* for the operator — moving: the
  first point on its current edge it can still brake for (on a junction: the start of the
  edge it is heading into), or the stop it is braking for when that lies before this point;
  at a stop: the stop, at the end of the service in progress.
* :func:`push_plan`: the vehicle's queue as SUMO route (the oracle's fastest edges) to the
  next stop plus that stop. If SUMO refuses the stop (e.g. too close to brake), the vehicle
  is routed around the block instead; if SUMO refuses that route too (an edge closed to
  cars since the oracle was built), SUMO's own router for the fleet vType is asked. If SUMO
  refuses all three because an edge the plan needs (the stop's, or one on every way to it) is
  closed to the fleet in SUMO, that is traffic, not an error: the vehicle keeps its course
  and the plan is pushed again every ``CLOSED_RETRY`` s until it goes through. A plan whose
  next stop is the one the vehicle is braking for leaves SUMO's route and stop as they are.
"""

from __future__ import annotations

import logging
import math
from collections.abc import Callable, Iterable
from pathlib import Path

from prebook_sumo.config import Config
from prebook_sumo.errors import SimulationError
from prebook_sumo.model import Position, VehicleId, VehicleState
from prebook_sumo.network.oracle import SumoNetwork
from prebook_sumo.planning.online.repositioning import RepositionMove
from prebook_sumo.simulation.fleet import Leg, Vehicle, groups
from prebook_sumo.sumo import StopPlacement, SumoSession
from prebook_sumo.sumo.background import BackgroundDemand
from prebook_sumo.sumo.session import DECEL

log = logging.getLogger(__name__)

BRAKE_MARGIN = 3.0  # m beyond the braking distance where a new stop may be placed
MAX_PUSH_RETRIES = 30
INSERT_STEPS = 600  # steps SUMO gets to insert and park the whole fleet
MOVED = 0.5  # m of odometer since its release that tell "left the stop" from "still there"
CLOSED_RETRY = 30.0  # s between pushes of a plan SUMO refuses for an edge closed to the fleet
AT_STOP = 0.01  # m: a vehicle this close before or past its stop's offset is at it


def divertible_state(veh: Vehicle, t: float, session: SumoSession, network: SumoNetwork) -> VehicleState:
    """Where and when the vehicle can next follow a new plan."""
    onboard = veh.onboard_state()
    if veh.phase.at_stop:
        assert veh.stop_pos is not None
        return VehicleState(veh.id, veh.stop_pos, veh.divertible_time(t), onboard)
    st = session.state(veh.id)
    if st.road == "":
        # off the lane: either just released from its parking stop (has not moved
        # since) or pulling into the next one (SUMO reports the stop next step)
        if st.odometer <= veh.released_odometer + MOVED or veh.target is None:
            assert veh.stop_pos is not None
            return VehicleState(veh.id, veh.stop_pos, t + 1.0, onboard)
        return VehicleState(veh.id, veh.target.position, t + 1.0, onboard)
    if st.road.startswith(":"):
        if st.next_edge is None:
            raise SimulationError(f"vehicle {veh.id} is on {st.road} with no next edge")
        return VehicleState(veh.id, Position(st.next_edge, 0.0), t + 1.0, onboard)
    length = network.edge_length(st.road)
    ahead = min(st.lane_position + st.speed**2 / (2 * DECEL) + BRAKE_MARGIN, length)
    braking_for = _braking_for(veh, st.road, st.lane_position, ahead)
    if braking_for is not None and not session.passes_again(veh.id, st.road):
        # the point it could divert at lies beyond its own stop: seen from there the stop
        # is a loop around the block away, but SUMO is already braking for it
        eta = t + network.time_on_edge(st.road, max(0.0, braking_for.offset - st.lane_position), t)
        return VehicleState(veh.id, braking_for, eta, onboard)
    eta = t + network.time_on_edge(st.road, ahead - st.lane_position, t)
    return VehicleState(veh.id, Position(st.road, round(ahead, 2)), eta, onboard)


def _braking_for(veh: Vehicle, road: str, lane_position: float, ahead: float) -> Position | None:
    """The stop SUMO was given (``veh.target``) if it lies on ``road`` between the vehicle
    and ``ahead``, the first point it could brake for a new stop (unless the route passes
    ``road`` again, where SUMO may have placed the stop): the vehicle reaches it whatever
    the next plan says (measured on the demo: 9 batches in 11 vehicle-hours met a vehicle
    like this, and planning from ``ahead`` made its next stop look ~60 s away)."""
    target = veh.target
    if target is None or target.position.edge != road:
        return None
    if lane_position - AT_STOP <= target.position.offset <= ahead:
        return target.position
    return None


def push_plan(veh: Vehicle, start: Position, session: SumoSession, network: SumoNetwork) -> int:
    """Send the vehicle's next stop to SUMO, starting at ``start``; the number of refusals
    by SUMO (0 to 3). A vehicle that cannot take it now keeps ``plan_pending``."""
    st = session.state(veh.id)
    if st.road == "" and st.odometer > veh.released_odometer + MOVED:
        veh.plan_pending = True  # pulling into a stop: re-plan once SUMO reports the arrival
        return 0
    # SUMO gets only the next stop: it matches a stop to the first occurrence of its
    # edge in the route, so a later stop on an edge the route passes earlier would be
    # served too early. The next leg is pushed when this stop's service ends.
    nxt = groups(veh.queue)[:1]
    stops, position = (tuple(nxt[0]), nxt[0][0].position) if nxt else ((), start)
    leave_by = veh.target.leave_by if veh.target is not None else None
    if (
        veh.target is not None
        and st.road == position.edge
        and position == veh.target.position == start
        and not session.passes_again(veh.id, st.road)
    ):
        # braking for this very stop (see divertible_state): SUMO keeps its route and stop;
        # replacing the stop now could be refused as too close to brake for
        veh.target = Leg(stops, position, leave_by)
        veh.plan_pending = False
        veh.push_failures, veh.retry_at = 0, -1.0
        return 0
    refusals = 0

    def sumo_route(start: Position, to: Position, network: SumoNetwork) -> list[str]:
        return list(session.find_route(start.edge, to.edge)[2])

    tried: list[str] = [position.edge]
    for routing in (_route, _around_the_block, sumo_route):
        route = routing(start, position, network)
        tried += route
        try:
            session.apply_plan(veh.id, route, [StopPlacement(position.edge, position.offset)])
        except SimulationError as exc:
            log.info("vehicle %s: SUMO refused the plan (%s) routed by %s", veh.id, exc, routing.__name__)
            refusals += 1
            continue
        veh.target = Leg(stops, position, leave_by)
        veh.plan_pending = False
        veh.push_failures, veh.retry_at = 0, -1.0
        return refusals
    veh.plan_pending = True
    closed = session.closed_to_fleet(tried)
    if closed:  # closed in SUMO since the oracle was built: retry later, not a failure of ours
        if veh.retry_at < 0:
            log.warning(
                "vehicle %s: its plan needs %s, closed to the fleet in SUMO; retrying", veh.id, closed
            )
        veh.retry_at = session.time + CLOSED_RETRY
        return refusals
    veh.push_failures += 1
    if veh.push_failures > MAX_PUSH_RETRIES:
        raise SimulationError(f"vehicle {veh.id}: SUMO refused its plan {MAX_PUSH_RETRIES} times in a row")
    return refusals


def _route(start: Position, to: Position, network: SumoNetwork) -> list[str]:
    return network.route(start, to)


def _around_the_block(start: Position, to: Position, network: SumoNetwork) -> list[str]:
    """From the end of the current edge (a stop it can no longer brake for is reached on
    the next pass); to a stop right where it stands: once around and back."""
    origin = Position(start.edge, network.edge_length(start.edge))
    if to == start:
        return [start.edge, *network.route(origin, Position(start.edge, 0.0))[1:]]
    return network.route(origin, to)


def open_session(
    cfg: Config,
    output_dir: Path,
    background: BackgroundDemand | None,
    *,
    gui: bool,
    load_state: Path | None = None,
    begin: float | None = None,
) -> SumoSession:
    """The SUMO session of a run (not started yet); resumed: from the state ``load_state``
    saved at ``begin``. A fresh run with a background starts ``background.warmup`` before
    ``simulation.start``; its per-edge outputs begin at the start either way."""
    sim = cfg.simulation
    warmup = cfg.background.warmup if background is not None else 0.0
    return SumoSession(
        cfg.network.net_file,
        output_dir,
        begin=sim.start - warmup if begin is None else begin,
        record_from=sim.start if begin is None else None,
        step_length=sim.step_length,
        seed=sim.seed,
        edgedata_period=cfg.output.edgedata_period,
        fcd_period=cfg.output.fcd_period,
        route_files=(background.route_file,) if background else (),
        scale=background.scale if background else 1.0,
        emission_class=cfg.emissions.fleet_class if cfg.emissions.enabled else None,
        gui=gui,
        load_state=load_state,
    )


def current_position(veh: Vehicle, session: SumoSession | None) -> Position | None:
    """Where the vehicle is now: its stop, or (driving) SUMO's road and lane position."""
    if veh.phase.at_stop or session is None:
        return veh.stop_pos
    try:
        st = session.state(veh.id)
    except SimulationError:  # SUMO closed
        return veh.stop_pos
    return Position(st.road, round(st.lane_position, 2))


def final_odometers(session: SumoSession | None, fleet: Iterable[VehicleId]) -> dict[VehicleId, float]:
    """The fleet's odometers at the end ({} if SUMO is gone after its own error)."""
    if session is None:
        return {}
    try:
        present = session.present()
        return {vid: session.odometer(vid) for vid in fleet if vid in present}
    except Exception as exc:  # libsumo raises its own types after a fatal error
        log.warning("could not read the fleet's final odometers from SUMO: %s", exc)
        return {}


def end_state(session: SumoSession | None) -> tuple[int, float]:
    """Vehicles still waiting for insertion, and SUMO's time (0, nan if SUMO is gone)."""
    try:
        assert session is not None
        return session.pending_vehicles(), session.time
    except Exception:  # libsumo raises its own types after a fatal error
        return 0, math.nan


def insert_fleet(
    vehicles: Iterable[Vehicle],
    starts: Iterable[Position],
    session: SumoSession,
    on_step: Callable[[float], None],
) -> float:
    """Insert every vehicle parked at its start position; step SUMO (``on_step`` sees the
    arrivals) until all of them have really reached that parking stop; the time then."""
    fleet = list(vehicles)
    for veh, p in zip(fleet, starts, strict=True):
        session.add_parked_vehicle(veh.id, StopPlacement(p.edge, p.offset))
        veh.stop_pos, veh.target = p, Leg((), p)
    t = session.time
    for _ in range(INSERT_STEPS):
        t = session.step()
        on_step(t)
        if all(v.phase.at_stop for v in fleet):
            return t
    missing = sorted(v.id for v in fleet if not v.phase.at_stop)
    raise SimulationError(
        f"SUMO could not insert and park fleet vehicles {missing[:5]} within {INSERT_STEPS} steps; "
        "check that their start edges are long enough and allow passenger cars"
    )


def send_to(
    veh: Vehicle, start: Position, move: RepositionMove, session: SumoSession, network: SumoNetwork
) -> int:
    """Send a (released) idle vehicle towards a repositioning target; 1 if SUMO took it,
    0 if it refused (the vehicle's plan is then re-pushed)."""
    try:
        route = network.route(start, move.target)
        session.apply_plan(veh.id, route, [StopPlacement(move.target.edge, move.target.offset)])
    except SimulationError as exc:
        log.info("vehicle %s: repositioning refused by SUMO (%s); plan re-pushed", veh.id, exc)
        veh.plan_pending = True
        return 0
    veh.target = Leg((), move.target, move.leave_by)
    return 1
