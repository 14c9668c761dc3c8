"""SUMO's side of a checkpoint: its saved state, and what that state does not keep.

``simulation.saveState`` writes every vehicle (route, stops, position, speed, lane-change
and device state), the vTypes, the insertion queue and (with ``--save-state.rng``) every
random number generator. With ``--save-state.precision 17`` positions, speeds and speed
factors round-trip exactly, and a SUMO started with ``--load-state`` at the saved time then
moves every vehicle as the saved one would have (checked step by step on the demo).

Three things it does not keep are restored here after loading:

* **odometers**: SUMO writes a vehicle's driven distance with 2 decimals whatever the
  precision; the loop reads odometers (stop log, fleet km), so the exact values are kept
  beside the state and the difference is added to every later reading. (Writing them into
  the state file does not help: its value is not what ``getDistance`` returns, which adds
  the way driven on the current lane.) The stop log's odometers (2 decimals) come out
  identical; the final odometers and fleet km can differ in their last bits (~1e-12 m),
  as SUMO then adds the same steps to a different base;
* **subscriptions** (the fleet's roads for learned travel times) are not part of the state:
  they are made again before the first step;
* changes made through the API to the network itself (``lane.setDisallowed``,
  ``edge.setMaxSpeed``: the faults of :mod:`prebook_sumo.sumo.faults`) are not in SUMO's
  state; a resumed run starts on the net as loaded.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path

from prebook_sumo.errors import SimulationError
from prebook_sumo.sumo.session import SumoSession


@dataclass(frozen=True)
class SumoSnapshot:
    """What a saved SUMO state needs beside its file to continue exactly."""

    time: float
    odometers: dict[str, float]  # exact odometer of each fleet vehicle SUMO knows [m]
    subscribed: frozenset[str]  # vehicles whose road was subscribed


def save_state(session: SumoSession, path: Path, fleet: Iterable[str]) -> SumoSnapshot:
    """Write SUMO's state to ``path`` (``.xml.gz``); the rest of the snapshot."""
    api = session.api
    try:
        api.simulation.saveState(str(path))
    except api.TraCIException as exc:
        raise SimulationError(f"SUMO could not save its state to {path}: {exc}") from None
    odometers = {}
    for vid in fleet:
        try:
            odometers[vid] = session.odometer(vid)
        except api.TraCIException:
            continue  # removed by SUMO: the loop knows it is gone
    return SumoSnapshot(session.time, odometers, frozenset(session.subscribed))


def restore_state(session: SumoSession, snapshot: SumoSnapshot) -> None:
    """After SUMO started from the saved state: exact odometers, subscriptions again."""
    api = session.api
    if abs(session.time - snapshot.time) > 1e-9:
        raise SimulationError(f"SUMO resumed at t={session.time:g}, the checkpoint is of t={snapshot.time:g}")
    for vid, exact in snapshot.odometers.items():
        try:
            loaded = float(api.vehicle.getDistance(vid))
        except api.TraCIException:
            raise SimulationError(f"fleet vehicle {vid} is missing from SUMO's saved state") from None
        session.odometer_offset[vid] = exact - loaded
    session.subscribe_roads(snapshot.subscribed)
