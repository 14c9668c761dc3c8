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

SUMO's own outputs (``tripinfo.xml``, ``edgedata*.xml.gz``, emissions, FCD, ``sumo.log``)
restart at the checkpoint in the resumed SUMO: those of the stopped process are kept
renamed ``*.before-resume`` (see ``docs/checkpoints.md``).
"""

from __future__ import annotations

import logging
import time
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
from prebook_sumo.sumo.outputs import BEFORE_RESUME, join_output, vehicles_on_edges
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


def resume(run_dir: Path, *, progress: bool | None = None) -> RunResult:
    """Continue the stopped run in ``run_dir`` from its last checkpoint to its end."""
    check_resumable(run_dir)
    ck = read_checkpoint(run_dir)
    cfg = ck.config()
    if cfg.background.file is not None:
        log.warning(
            "background traffic: SUMO's saved state does not reproduce randomly driving cars exactly "
            "(SUMO issues #16765, #17532); the resumed run goes on validly but not as an uninterrupted one"
        )
    with resumed_folder(run_dir) as out:
        with CoSimulation(cfg, out, progress=progress) as sim:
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
    for name in SUMO_OUTPUTS:
        if (out / name).is_file():
            (out / name).replace(out / f"{name}{BEFORE_RESUME}")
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
    placed = {  # read now: the resumed run's own checkpoints replace this one
        EDGEDATA_ALL: vehicles_on_edges(ck.sumo_state),
        EDGEDATA_FLEET: vehicles_on_edges(ck.sumo_state, FLEET_VTYPE),
    }
    sim.after_close.append(lambda: _join_outputs(out, ck.time, placed))
    sim.bar.begin(ck.time, sim.ledger)


def _join_outputs(out: Path, until: float, placed: dict[str, dict[str, int]]) -> None:
    """SUMO's outputs of the whole run, from the stopped process's and the resumed one's."""
    for name in SUMO_OUTPUTS:
        if join_output(out / name, until, placed.get(name)):
            (out / f"{name}{BEFORE_RESUME}").unlink()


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
