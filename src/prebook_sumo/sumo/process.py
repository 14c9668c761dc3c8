"""The lifecycle every SUMO run here shares: ``start`` → ``step`` → ``close``.

:class:`SumoProcess` is the base of the co-simulation's :class:`~prebook_sumo.sumo.session.SumoSession`
and of the taxi baselines' sessions; with :func:`run_output_options` (the SUMO outputs every
run writes) and :func:`net_is_geo`.
"""

from __future__ import annotations

import gzip
import importlib
import logging
import re
from pathlib import Path
from types import ModuleType
from typing import Any, Self

from prebook_sumo.errors import SimulationError

log = logging.getLogger(__name__)

FLEET_VCLASS = "passenger"


def net_is_geo(net_file: Path) -> bool:
    """Whether a SUMO net is geo-referenced (its ``<location>`` has a projection), read
    from the file's head without loading the net."""
    opener = gzip.open if str(net_file).endswith(".gz") else open
    with opener(net_file, "rt", encoding="utf-8", errors="replace") as fh:
        head = fh.read(1 << 16)
    m = re.search(r'<location[^>]*projParameter="([^"]*)"', head)
    return m is not None and m.group(1).strip() not in ("", "!")


def run_output_options(output_dir: Path) -> list[str]:
    """SUMO options every run here shares: tripinfo (with vehicles still driving at the
    end), the log file, quiet steps, collisions warned, not fatal."""
    return [
        "--tripinfo-output", str(output_dir / "tripinfo.xml"),
        "--tripinfo-output.write-unfinished", "true",
        "--device.fcd.probability", "0",
        "--no-step-log", "true",
        "--log", str(output_dir / "sumo.log"),
        "--collision.action", "warn",
    ]  # fmt: skip


class SumoProcess:
    """The lifecycle every SUMO run here shares: ``start`` → ``step`` → ``close``.

    Subclasses build the command line in :meth:`_command`; ``close`` is safe to call
    twice and the object is a context manager.
    """

    output_dir: Path
    gui: bool = False

    def __init__(self) -> None:
        self._api: Any = None
        self._closed = False
        self._stop_lanes: dict[str, int] = {}

    def _command(self) -> list[str]:
        raise NotImplementedError

    def start(self) -> Self:
        if self._api is not None:
            raise SimulationError("SUMO session already started")
        self.output_dir.mkdir(parents=True, exist_ok=True)
        cmd = self._command()
        # the backend is chosen per session (libsumo headless, traci for sumo-gui)
        api: ModuleType = importlib.import_module("traci" if self.gui else "libsumo")
        try:
            api.start(cmd)
        except Exception as exc:  # libsumo raises its own exception type on bad input
            log_file = self.output_dir / "sumo.log"
            raise SimulationError(f"SUMO could not start ({exc}); see {log_file}") from None
        self._api = api
        return self

    def close(self) -> None:
        if self._api is not None and not self._closed:
            try:
                self._api.close()
            finally:
                self._closed = True

    def __enter__(self) -> Self:
        return self.start()

    def __exit__(self, *exc: object) -> None:
        self.close()

    @property
    def api(self) -> Any:
        if self._api is None or self._closed:
            raise SimulationError("SUMO session is not running (call start() first)")
        return self._api

    def step(self) -> float:
        """One SUMO step; the new time. SUMO's own errors (a bad route in a loaded file, a
        vehicle it cannot insert) become a SimulationError with SUMO's message."""
        api = self.api
        try:
            api.simulationStep()
        except (api.TraCIException, api.FatalTraCIError) as exc:
            message = " ".join(str(exc).split())
            raise SimulationError(f"SUMO: {message} (see {self.output_dir / 'sumo.log'})") from None
        return float(api.simulation.getTime())

    @property
    def time(self) -> float:
        return float(self.api.simulation.getTime())

    def stops_started(self) -> tuple[str, ...]:
        return tuple(self.api.simulation.getStopStartingVehiclesIDList())

    def stop_lane(self, edge: str) -> int:
        """Index of the rightmost lane of ``edge`` that passenger cars may use: where fleet
        vehicles stop. Lane 0 is not always it: a guessed sidewalk is lane 0 and refuses
        cars ("not allowed to stop on lane ..._0")."""
        lane = self._stop_lanes.get(edge)
        if lane is None:
            api = self.api
            n = int(api.edge.getLaneNumber(edge))
            lane = next((k for k in range(n) if allows_cars(api, f"{edge}_{k}")), None)
            if lane is None:
                raise SimulationError(f"edge {edge!r} has no lane that passenger cars may use")
            self._stop_lanes[edge] = lane
        return lane


def allows_cars(api: Any, lane_id: str) -> bool:
    allowed = api.lane.getAllowed(lane_id)  # empty: every class
    return (not allowed or FLEET_VCLASS in allowed) and FLEET_VCLASS not in api.lane.getDisallowed(lane_id)
