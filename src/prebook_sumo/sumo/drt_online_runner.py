"""Runs SUMO's ``tools/drt/drtOnline.py`` in this process and logs what SUMO did.

Started by :class:`prebook_sumo.sumo.drt_online.DrtOnlineProcess` as::

    LIBSUMO_AS_TRACI=1 SUMO_HOME=... python -m prebook_sumo.sumo.drt_online_runner \\
        EVENTS.jsonl OBSERVE.json -- <drtOnline.py arguments>

``LIBSUMO_AS_TRACI=1`` makes drtOnline's ``import traci`` load libsumo, so SUMO runs
inside this process and no TraCI socket is opened at all (drtOnline's own
``traci.start`` would open one on a free port). drtOnline.py itself is run unchanged
(``runpy``); around it this module only

* **observes**: its ``traci.simulationStep(t)`` calls are carried out as single SUMO
  steps up to ``t`` (the same simulation: SUMO runs the same steps either way), and
  after each step the fleet's stops, boardings, alightings and odometers are written
  as JSON lines to ``EVENTS.jsonl``; its ``dispatchTaxi`` calls (= the answer to a
  customer) and ``person.removeStages`` calls (= a rejection) are logged on their way
  through;
* **hides SUMO's idle stops from it**: SUMO 1.28 gives an idle taxi a stop with
  ``actType="idling"``, which drtOnline.py cannot parse (an ``IndexError`` in its main
  loop the first time an idle taxi gets a new route). ``vehicle.getStops`` as seen by
  drtOnline leaves those stops out, which is what it expects of an idle taxi;
* applies the hourly travel-time calibration of the scenario as a speed factor (as the
  other SUMO baselines do), if ``OBSERVE.json`` lists factors.
"""

from __future__ import annotations

import json
import runpy
import sys
import time
from pathlib import Path
from typing import Any, TextIO

import traci

IDLE_ACT = "idling"


class Observer:
    """Writes one JSON line per event SUMO reports for the fleet."""

    def __init__(self, out: TextIO, fleet: list[str], speed_factors: list[tuple[float, float]]) -> None:
        self.out = out
        self.fleet = list(fleet)
        self.fleet_set = set(fleet)
        self.speed_factors = sorted(speed_factors)
        self.passengers: dict[str, set[str]] = {v: set() for v in fleet}
        self.odometer: dict[str, float] = {}
        self.lost: set[str] = set()
        self.sumo_seconds = 0.0
        self.observer_seconds = 0.0
        self.teleports = 0
        self._factor_index = 0

    def emit(self, **event: Any) -> None:
        self.out.write(json.dumps(event) + "\n")

    def after_step(self) -> None:
        v = traci.vehicle
        sim = traci.simulation
        t = float(sim.getTime())
        self.teleports += int(sim.getStartingTeleportNumber())
        for vid in sorted(set(sim.getArrivedIDList()) & self.fleet_set):
            self.lost.add(vid)
            self.emit(e="lost", t=t, v=vid, odo=self.odometer.get(vid, 0.0))
        active = [vid for vid in self.fleet if vid not in self.lost]
        for vid in active:
            odo = float(v.getDistance(vid))
            if odo >= 0:  # libsumo gives a large negative "invalid" value off the road
                self.odometer[vid] = odo
        for vid in sim.getStopStartingVehiclesIDList():
            if vid in self.fleet_set:
                self.emit(
                    e="stop_start",
                    t=t,
                    v=vid,
                    edge=str(v.getRoadID(vid)),
                    pos=float(v.getLanePosition(vid)),
                    odo=self.odometer.get(vid, 0.0),
                )
        for vid in active:
            now = set(v.getPersonIDList(vid))
            before = self.passengers[vid]
            if now == before:
                continue
            where = {"edge": str(v.getRoadID(vid)), "pos": float(v.getLanePosition(vid))}
            for pid in sorted(now - before):
                self.emit(e="board", t=t, v=vid, p=pid, odo=self.odometer.get(vid, 0.0), **where)
            for pid in sorted(before - now):
                self.emit(e="alight", t=t, v=vid, p=pid, odo=self.odometer.get(vid, 0.0), **where)
            self.passengers[vid] = now
        for vid in sim.getStopEndingVehiclesIDList():
            if vid in self.fleet_set:
                self.emit(e="stop_end", t=t, v=vid)
        while self._factor_index < len(self.speed_factors) and self.speed_factors[self._factor_index][0] <= t:
            factor = self.speed_factors[self._factor_index][1]
            for vid in active:
                v.setSpeedFactor(vid, factor)
            self._factor_index += 1

    def finish(self) -> None:
        t = float(traci.simulation.getTime())
        for vid in self.fleet:
            if vid not in self.lost:
                odo = float(traci.vehicle.getDistance(vid))
                if odo >= 0:
                    self.odometer[vid] = odo
        self.emit(
            e="end",
            t=t,
            odometers=self.odometer,
            teleports=self.teleports,
            sumo_seconds=self.sumo_seconds,
            observer_seconds=self.observer_seconds,
        )
        self.out.flush()


def install(obs: Observer, step_length: float) -> None:
    """Wrap the traci calls drtOnline makes (see the module docstring)."""
    step, close = traci.simulationStep, traci.close
    get_stops, dispatch = traci.vehicle.getStops, traci.vehicle.dispatchTaxi
    remove_stages = traci.person.removeStages

    def simulation_step(target: float = 0.0) -> Any:
        result: Any = ()
        while True:
            s0 = time.perf_counter()
            result = step()
            s1 = time.perf_counter()
            obs.after_step()
            obs.sumo_seconds += s1 - s0
            obs.observer_seconds += time.perf_counter() - s1
            if target <= 0 or traci.simulation.getTime() >= target - step_length / 2:
                return result

    def visible_stops(vid: str, limit: int = 0) -> Any:
        return tuple(s for s in get_stops(vid, limit) if s.actType != IDLE_ACT)

    def dispatch_taxi(vid: str, reservations: list[str]) -> Any:
        persons = {r.id: list(r.persons) for r in traci.person.getTaxiReservations(0)}
        ids = sorted({p for rid in reservations for p in persons.get(rid, [])})
        obs.emit(e="dispatch", t=float(traci.simulation.getTime()), v=vid, p=ids)
        return dispatch(vid, reservations)

    def reject(pid: str, *args: Any) -> Any:
        obs.emit(e="reject", t=float(traci.simulation.getTime()), p=pid)
        return remove_stages(pid, *args)

    def close_sumo(*args: Any, **kwargs: Any) -> Any:
        obs.finish()
        return close(*args, **kwargs)

    traci.simulationStep = simulation_step
    traci.close = close_sumo
    traci.vehicle.getStops = visible_stops
    traci.vehicle.dispatchTaxi = dispatch_taxi
    traci.person.removeStages = reject


def main(argv: list[str]) -> int:
    if len(argv) < 3 or argv[2] != "--":
        print("usage: drt_online_runner EVENTS.jsonl OBSERVE.json -- DRTONLINE_ARGS", file=sys.stderr)
        return 2
    events, observe, args = Path(argv[0]), json.loads(Path(argv[1]).read_text()), argv[3:]
    script = Path(observe["script"])
    sys.path.insert(0, str(script.parent))  # drtOnline imports darpSolvers from its folder
    with events.open("w", buffering=1) as out:
        obs = Observer(out, observe["fleet"], [tuple(x) for x in observe.get("speed_factors", [])])
        close = traci.close
        install(obs, float(observe["step_length"]))
        sys.argv = [str(script), *args]
        try:
            runpy.run_path(str(script), run_name="__main__")
        except KeyboardInterrupt:  # stopped by the caller: close SUMO so its outputs are complete
            obs.finish()
            close()
            return 130
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
