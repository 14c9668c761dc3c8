"""Checkpoints of a long run: SUMO's state and the loop's, saved between two steps.

With ``output.checkpoint_every`` = S (``prebook-sumo run --checkpoint-every S``) the loop
saves, at the first step boundary at or after ``start + k·S``, into ``RUN_DIR/checkpoint/``:

* ``sumo_<t>.xml.gz`` — SUMO's own state (``simulation.saveState``, with its random number
  generators and exact values; see :mod:`prebook_sumo.sumo.state` for what it keeps);
* ``loop_<t>.pkl`` — the loop's Python state, pickled: the config, the fleet's phase
  machines and plans, the request ledger and its events, the stop log so far, the
  operator (its planners, their warm starts and random generators), the batch agenda, the
  travel-time updater, the counters, and the oracle's live edge times where they change;
* ``checkpoint.json`` — the time, the sizes the two append-only logs (``vehicle_stops.csv``,
  ``request_log.csv``) had, and a SHA-256 of each file (a damaged checkpoint is refused).

What is not pickled is rebuilt from the config on resume, the same way the run built it
(the net, the scenario's demand and fleet), or reopened (the run folder's files, SUMO).
The manifest is replaced atomically after both files are written, so a run killed while
saving keeps its previous checkpoint. :mod:`prebook_sumo.simulation.resume` continues a
run from it. A pickle runs code when it is loaded: resume only your own run folders.
"""

from __future__ import annotations

import hashlib
import json
import logging
import math
import pickle
import shutil
import time
from dataclasses import dataclass
from pathlib import Path
from typing import IO, TYPE_CHECKING, Any

from prebook_sumo import __version__
from prebook_sumo.config import Config
from prebook_sumo.errors import CheckpointError
from prebook_sumo.sumo.state import SumoSnapshot, save_state

if TYPE_CHECKING:
    from prebook_sumo.simulation.loop import CoSimulation

log = logging.getLogger(__name__)

CHECKPOINT_DIR = "checkpoint"
MANIFEST = "checkpoint.json"
FORMAT = 1
# the loop's attributes that change during a run (everything else is rebuilt from the config)
LOOP_STATE = (
    "t", "trips", "vehicles", "fleet_ids", "operator", "ledger", "stops", "service", "times",
    "dispatch", "agenda", "count", "lost_vehicles", "background",
)  # fmt: skip
# the oracle's attributes that live or learned travel times change (its row cache is
# dropped and recomputed from them, as after each update in a run)
NETWORK_STATE = ("edge_time", "_eff_speed", "edge_wait", "_run_speed", "_g_time", "factors", "edge_var")
NETWORK_FLAGS = ("_has_var", "z")
NETWORK_CACHES = ("_rows", "_loop")


class Schedule:
    """When checkpoints are due: the first step boundary at or after ``start + k·every``,
    ``every`` rounded up to a multiple of ``period`` (``output.edgedata_period``): SUMO's
    edgeData of a resumed run then continue with the same intervals (see
    :mod:`prebook_sumo.sumo.outputs`)."""

    def __init__(self, start: float, every: float, period: float, now: float | None = None) -> None:
        self.start = start
        self.every = math.ceil(every / period - 1e-9) * period if every > 0 else 0.0
        self.next = self._after(start if now is None else now)

    def _after(self, t: float) -> float:
        if self.every <= 0:
            return math.inf
        return self.start + (math.floor((t - self.start) / self.every + 1e-9) + 1) * self.every

    def due(self, t: float) -> bool:
        if t < self.next:
            return False
        self.next = self._after(t)
        return True


@dataclass(frozen=True)
class Checkpoint:
    """A checkpoint on disk, checked (:func:`read_checkpoint`)."""

    run_dir: Path
    time: float
    sumo_state: Path
    python_state: Path
    log_sizes: dict[str, int]

    def config(self) -> Config:
        """The run's config (the first record of the pickle)."""
        with self.python_state.open("rb") as fh:
            cfg: Config = _header(fh, self.python_state)["cfg"]
        return cfg


def save_checkpoint(sim: CoSimulation) -> Path:
    """Save a checkpoint of ``sim`` (between two steps); its manifest."""
    s0 = time.perf_counter()
    assert sim.session is not None and sim.files is not None
    folder = sim.output_dir / CHECKPOINT_DIR
    folder.mkdir(exist_ok=True)
    tag = f"{sim.t:.0f}" if float(sim.t).is_integer() else f"{sim.t:g}"
    state_file, py_file = folder / f"sumo_{tag}.xml.gz", folder / f"loop_{tag}.pkl"
    snapshot = save_state(sim.session, state_file, sim.vehicles)
    logs = sim.files.log_sizes()
    with py_file.open("wb") as fh:
        pickle.dump({"format": FORMAT, "version": __version__, "cfg": sim.cfg}, fh, protocol=5)
        _Pickler(fh, _refs(sim)).dump(_loop_state(sim, snapshot))
    files = (state_file, py_file)
    sizes = {p.name: p.stat().st_size for p in files}
    manifest = {
        "format": FORMAT,
        "version": __version__,
        "time": sim.t,
        "sumo_state": state_file.name,
        "python_state": py_file.name,
        "sha256": {p.name: _sha256(p) for p in files},
        "bytes": sizes,
        "logs": logs,
        "save_seconds": round(time.perf_counter() - s0, 3),
    }
    tmp = folder / f".{MANIFEST}.tmp"
    tmp.write_text(json.dumps(manifest, indent=2) + "\n")
    tmp.replace(folder / MANIFEST)
    for old in folder.iterdir():  # the previous checkpoint's files
        if old.name not in {MANIFEST, state_file.name, py_file.name}:
            old.unlink()
    log.info(
        "t=%s: checkpoint saved (%s bytes, %.2f s)",
        sim.t,
        sum(sizes.values()),
        manifest["save_seconds"],
    )
    return folder / MANIFEST


def discard_checkpoints(run_dir: Path) -> None:
    """A run that completed needs its checkpoints no more."""
    shutil.rmtree(Path(run_dir) / CHECKPOINT_DIR, ignore_errors=True)


def read_checkpoint(run_dir: Path) -> Checkpoint:
    """The run folder's checkpoint, its files present and intact; :class:`CheckpointError`
    with one clear line otherwise."""
    folder = Path(run_dir) / CHECKPOINT_DIR
    manifest_file = folder / MANIFEST
    if not manifest_file.is_file():
        raise CheckpointError(
            f"{run_dir} has no checkpoint ({CHECKPOINT_DIR}/{MANIFEST} is missing): only a run started with "
            "--checkpoint-every that stopped after its first checkpoint can be resumed"
        )
    try:
        m = json.loads(manifest_file.read_text())
        t = float(m["time"])
        names = (str(m["sumo_state"]), str(m["python_state"]))
        sums, logs = dict(m["sha256"]), {str(k): int(v) for k, v in dict(m["logs"]).items()}
        fmt = m["format"]
    except (OSError, ValueError, KeyError, TypeError) as exc:
        raise CheckpointError(
            f"{manifest_file} is damaged ({type(exc).__name__}: {exc}); it cannot be resumed"
        ) from None
    if fmt != FORMAT:
        raise CheckpointError(
            f"{manifest_file} has format {fmt!r}; this version resumes format {FORMAT} only"
        )
    for name in names:
        path = folder / name
        if not path.is_file():
            raise CheckpointError(f"checkpoint file {path} is missing; the checkpoint cannot be resumed")
        if _sha256(path) != sums.get(name):
            raise CheckpointError(f"checkpoint file {path} is damaged (its SHA-256 differs from {MANIFEST})")
    return Checkpoint(Path(run_dir), t, folder / names[0], folder / names[1], logs)


def load_loop_state(ck: Checkpoint, sim: CoSimulation) -> tuple[dict[str, Any], SumoSnapshot]:
    """The pickled loop state, its references to the rebuilt objects of ``sim`` resolved."""
    with ck.python_state.open("rb") as fh:
        _header(fh, ck.python_state)
        try:
            # SUMO starts after the state is read: the stop service gets the session then
            state: dict[str, Any] = _Unpickler(fh, {**_refs(sim), "session": None}).load()
        except Exception as exc:  # unpickling raises whatever the damaged bytes lead to
            raise CheckpointError(f"checkpoint file {ck.python_state} cannot be read: {exc}") from None
    return state, state.pop("sumo")


def restore_network(sim: CoSimulation, saved: dict[str, Any] | None) -> None:
    """The oracle's live or learned edge times as they were at the checkpoint."""
    if saved is None:
        return
    for name, value in saved.items():
        setattr(sim.network, name, value)
    for name in NETWORK_CACHES:
        getattr(sim.network, name).clear()
    sim.network.detach_row_cache()  # its rows are free-flow ones, not these times'


# -- pickling ------------------------------------------------------------------------
def _loop_state(sim: CoSimulation, snapshot: SumoSnapshot) -> dict[str, Any]:
    state = {name: getattr(sim, name) for name in LOOP_STATE}
    state["sumo"] = snapshot
    state["wall_seconds"] = time.perf_counter() - sim._wall0
    live = sim.cfg.network.travel_times != "factors"
    state["network"] = (
        {n: getattr(sim.network, n) for n in (*NETWORK_STATE, *NETWORK_FLAGS)} if live else None
    )
    return state


def _refs(sim: CoSimulation) -> dict[str, object]:
    """Objects pickled by reference: rebuilt (or reopened) by the resumed run."""
    refs = {
        "sim": sim, "session": sim.session, "network": sim.network, "scenario": sim.scenario,
        "cfg": sim.cfg, "files": sim.files,
    }  # fmt: skip
    return {k: v for k, v in refs.items() if v is not None}


class _Pickler(pickle.Pickler):
    def __init__(self, fh: IO[bytes], refs: dict[str, object]) -> None:
        super().__init__(fh, protocol=5)
        self._ids = {id(obj): key for key, obj in refs.items()}

    def persistent_id(self, obj: object) -> str | None:
        return self._ids.get(id(obj))


class _Unpickler(pickle.Unpickler):
    def __init__(self, fh: IO[bytes], refs: dict[str, object]) -> None:
        super().__init__(fh)
        self._refs = refs

    def persistent_load(self, pid: Any) -> object:
        if pid not in self._refs:
            raise CheckpointError(f"the checkpoint refers to {pid!r}, which the resumed run does not have")
        return self._refs[pid]


def _header(fh: IO[bytes], path: Path) -> dict[str, Any]:
    try:
        head = pickle.load(fh)
    except Exception as exc:
        raise CheckpointError(f"checkpoint file {path} cannot be read: {exc}") from None
    if not isinstance(head, dict) or head.get("format") != FORMAT or not isinstance(head.get("cfg"), Config):
        raise CheckpointError(f"checkpoint file {path} is not a checkpoint of this version")
    return head


def _sha256(path: Path) -> str:
    h = hashlib.sha256()
    with path.open("rb") as fh:
        for block in iter(lambda: fh.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()
