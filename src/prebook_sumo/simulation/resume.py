"""``prebook-sumo resume RUN_DIR``: continue a stopped run from its last checkpoint.

A run started with ``--checkpoint-every`` and stopped afterwards (Ctrl-C, SIGTERM, an
error, SIGKILL) is continued in its own folder:

1. the checkpoint is checked (:func:`~prebook_sumo.simulation.checkpoint.read_checkpoint`);
2. the append-only logs (``vehicle_stops.csv``, ``request_log.csv``) are cut back to what
   they held at the checkpoint (what came after is redone);
3. the scenario is rebuilt from the run's config (the one pickled in the checkpoint), SUMO
   starts from its saved state at the checkpoint's time, and the loop's pickled state
   replaces the fresh one;
4. the run goes on to its end and writes the usual outputs; ``run.json`` says ``complete``.

SUMO's own outputs (``tripinfo.xml``, ``edgedata*.xml.gz``, emissions, FCD) restart at the
checkpoint in the resumed SUMO: the stopped process's part before the checkpoint waits in
``*.before-resume`` and is joined in front once the resumed SUMO has closed (see
:mod:`prebook_sumo.sumo.outputs` and ``docs/reference/checkpoints.md``); the stopped
process's ``sumo.log`` stays as ``sumo.log.before-resume``.
"""

from __future__ import annotations

import json
import logging
import time
from collections.abc import Callable, Sequence
from pathlib import Path

from prebook_sumo.errors import CheckpointError
from prebook_sumo.results.run_dir import check_resumable, resumed_folder
from prebook_sumo.results.writers import RunFiles
from prebook_sumo.simulation.checkpoint import (
    LOOP_STATE,
    Checkpoint,
    Schedule,
    discard_checkpoints,
    load_loop_state,
    read_checkpoint,
    restore_network,
)
from prebook_sumo.simulation.commands import open_session
from prebook_sumo.simulation.loop import CoSimulation
from prebook_sumo.simulation.record import RunResult
from prebook_sumo.sumo.outputs import cut_output, join_output, vehicles_on_edges
from prebook_sumo.sumo.session import (
    EDGEDATA_ALL,
    EDGEDATA_FLEET,
    EMISSIONS_ALL,
    EMISSIONS_FLEET,
    FCD_FILE,
    FLEET_VTYPE,
)
from prebook_sumo.sumo.state import restore_state

log = logging.getLogger(__name__)

STARTED = ".resumed_from.json"  # the state a resumed SUMO started from (until its outputs are joined)

# SUMO's outputs: the resumed SUMO writes them anew from the checkpoint on
SUMO_OUTPUTS = (
    "tripinfo.xml",
    "sumo.log",
    EDGEDATA_ALL,
    EDGEDATA_FLEET,
    EMISSIONS_ALL,
    EMISSIONS_FLEET,
    FCD_FILE,
)


def resume(
    run_dir: Path, *, progress: bool | None = None, on_step: Sequence[Callable[[float], None]] = ()
) -> RunResult:
    """Continue the stopped run in ``run_dir`` from its last checkpoint to its end
    (``on_step``: step hooks, as of :class:`~prebook_sumo.simulation.loop.CoSimulation`)."""
    check_resumable(run_dir)
    ck = read_checkpoint(run_dir)
    cfg = ck.config()
    if cfg.background.file is not None:
        log.warning(
            "background traffic: SUMO's saved state does not reproduce randomly driving cars exactly "
            "(SUMO issues #16765, #17532); the resumed run goes on validly but not as an uninterrupted one"
        )
    with resumed_folder(run_dir) as out:
        with CoSimulation(cfg, out, progress=progress, on_step=on_step) as sim:
            restore(sim, ck)
            sim.run()
            result = sim.finish()
        if result.stopped is None:
            discard_checkpoints(out)
    return result


def restore(sim: CoSimulation, ck: Checkpoint) -> None:
    """Put ``sim`` (fresh, not started) in the state of the checkpoint, SUMO running."""
    if sim.session is not None:
        raise CheckpointError("a checkpoint can only be restored into a run that has not started")
    out = sim.output_dir
    _truncate_logs(out, ck.log_sizes)
    _cut_outputs(out, ck)
    sim.files = RunFiles(out, sim.cfg, sim.params, append=True)
    state, snapshot = load_loop_state(ck, sim)
    for name in LOOP_STATE:
        setattr(sim, name, state[name])
    restore_network(sim, state["network"])
    sim.session = open_session(
        sim.cfg, out, sim.background, gui=sim.gui, load_state=ck.sumo_state.resolve(), begin=ck.time
    )
    sim.service.session = sim.session  # type: ignore[union-attr]
    sim.session.start()
    restore_state(sim.session, snapshot)
    sim._wall0 = time.perf_counter() - state["wall_seconds"]
    out_cfg = sim.cfg.output
    sim.checkpoints = Schedule(
        sim.cfg.simulation.start, out_cfg.checkpoint_every, out_cfg.edgedata_period, ck.time
    )
    sim.after_close.append(lambda: _join_outputs(out, ck.time))
    sim.bar.begin(ck.time, sim.ledger)


def _cut_outputs(out: Path, ck: Checkpoint) -> None:
    """Keep SUMO's outputs up to the checkpoint aside (:func:`~prebook_sumo.sumo.outputs.cut_output`),
    and note which vehicles the resumed SUMO will place on which edges (read now: the resumed
    run's own checkpoints replace this one)."""
    started = _read_started(out)
    for name in SUMO_OUTPUTS:
        cut_output(out / name, ck.time, (started[0], started[1].get(name, {})) if started else None)
    placed = {
        EDGEDATA_ALL: vehicles_on_edges(ck.sumo_state),
        EDGEDATA_FLEET: vehicles_on_edges(ck.sumo_state, FLEET_VTYPE),
    }
    (out / STARTED).write_text(json.dumps({"time": ck.time, "placed": placed}))


def _join_outputs(out: Path, until: float) -> None:
    """SUMO's outputs of the whole run, from the stopped processes' and the resumed one's."""
    started = _read_started(out)
    placed = started[1] if started else {}
    for name in SUMO_OUTPUTS:
        join_output(out / name, until, placed.get(name))
    (out / STARTED).unlink(missing_ok=True)  # the files are whole again


def _read_started(out: Path) -> tuple[float, dict[str, dict[str, int]]] | None:
    """The state the last resumed SUMO of this folder started from, if its outputs were
    never joined (it was killed): its time and the vehicles it placed on each edge."""
    try:
        data = json.loads((out / STARTED).read_text())
        return float(data["time"]), {k: dict(v) for k, v in data["placed"].items()}
    except (OSError, ValueError, KeyError, TypeError, AttributeError):
        return None


def _truncate_logs(out: Path, sizes: dict[str, int]) -> None:
    for name, size in sizes.items():
        path = out / name
        if not path.is_file() or path.stat().st_size < size:
            raise CheckpointError(
                f"{path} is shorter than at the checkpoint ({size} bytes): the run folder was changed "
                "after the run stopped; it cannot be resumed"
            )
        with path.open("r+b") as fh:
            fh.truncate(size)
