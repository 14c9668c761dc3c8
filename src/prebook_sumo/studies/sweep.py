"""Sweeps: every run of a study (:mod:`prebook_sumo.studies.spec`), each in its own folder.

Every grid point's config is built with :func:`prebook_sumo.config.load_config` *before*
any run starts (:func:`plan_runs`), so a bad key or value fails in seconds, not after hours
of runs. Relative paths in ``set``/``grid`` values (e.g. ``demand.file``) are relative to
the base config, as in a ``--set`` override.

A run is *complete* when its folder has a ``kpis.json`` that is not ``interrupted``;
:func:`sweep` skips complete runs, so an interrupted study resumes where it stopped. With
``results:`` it also skips runs recorded there (:mod:`prebook_sumo.studies.record`: small
files only, meant to be committed), and records each run as it finishes, so a study resumes
from a fresh checkout too. ``only`` runs a part of the grid first (e.g. one seed). A run
that raises writes ``error.txt`` in its folder and does not stop the others.
"""

from __future__ import annotations

import enum
import json
import shutil
import time
import traceback
from collections.abc import Callable, Iterable, Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path

from tqdm import tqdm

from prebook_sumo.config import load_config
from prebook_sumo.errors import ConfigError, RunFolderError
from prebook_sumo.results.report import write_run_report
from prebook_sumo.results.run_dir import RunState, read_marker, running_elsewhere
from prebook_sumo.simulation.loop import run
from prebook_sumo.studies.record import Provenance, is_recorded, record_run, write_audit
from prebook_sumo.studies.spec import (
    RESERVED_KEYS,
    SEED_KEYS,
    STUDY_KEYS,
    GridAxis,
    GridValue,
    Selection,
    StudySpec,
    expected_runs,
    grid_labels,
    load_study,
    override_text,
    parse_only,
    run_name,
)

__all__ = [  # the study-file names are re-exported: sweep is where users look for them
    "RESERVED_KEYS",
    "SEED_KEYS",
    "STUDY_KEYS",
    "GridAxis",
    "GridValue",
    "StudySpec",
    "expected_runs",
    "load_study",
    "parse_only",
    "run_name",
]

ERROR_FILE = "error.txt"
POINT_FILE = "point.json"
KPI_FILE = "kpis.json"
RUNS_DIR = "runs"
SPEC_COPY = "study.yaml"
SPEC_RESOLVED = "study.resolved.json"


@dataclass(frozen=True)
class RunTask:
    """One run of a study: everything a worker process needs (picklable, no open state)."""

    name: str
    base: Path
    overrides: tuple[str, ...]
    run_dir: Path
    point: tuple[tuple[str, GridValue], ...]
    seed: int
    record_dir: Path | None = None  # <results>/runs/<name> when the study keeps a record


class RunStatus(enum.Enum):
    DONE = "done"
    SKIPPED = "skipped"  # complete before this sweep started
    FAILED = "failed"


@dataclass(frozen=True)
class RunOutcome:
    name: str
    status: RunStatus
    error: str | None = None
    wall_seconds: float = 0.0


def plan_runs(spec: StudySpec) -> list[RunTask]:
    """Every run of the study, each config validated by the scenario loader before any run."""
    labels = grid_labels(spec.grid)
    fixed = [f"{k}={override_text(v)}" for k, v in spec.fixed]
    tasks: list[RunTask] = []
    seen: dict[str, tuple[tuple[str, GridValue], ...]] = {}
    for values in spec.points():
        point = tuple((a.key, v) for a, v in zip(spec.grid, values, strict=True))
        for seed in spec.seeds:
            seeded = (f"{k}={seed}" for k in spec.seed_keys)
            overrides = (*fixed, *(f"{k}={override_text(v)}" for k, v in point), *seeded)
            try:
                load_config(spec.base, overrides)
            except ConfigError as exc:
                where = ", ".join(f"{k}={override_text(v)}" for k, v in point)
                raise ConfigError(f"{spec.source}: grid point {where} (seed {seed}): {exc}") from None
            name = run_name(point, seed, labels)
            if name in seen:
                raise ConfigError(
                    f"{spec.source}: grid points {dict(seen[name])} and {dict(point)} get the same run "
                    f"folder name {name!r}; make the values distinguishable"
                )
            seen[name] = point
            record = spec.results / RUNS_DIR / name if spec.results is not None else None
            tasks.append(
                RunTask(name, spec.base, overrides, spec.output / RUNS_DIR / name, point, seed, record)
            )
    return tasks


# -- run state -------------------------------------------------------------------------------


def is_complete(run_dir: Path) -> bool:
    """A run folder whose ``run.json`` says complete, with a readable kpis.json of a run
    that was not interrupted (a folder killed mid-run stays marked running)."""
    f = run_dir / KPI_FILE
    if not f.is_file() or (run_dir / ERROR_FILE).exists():
        return False
    if (read_marker(run_dir) or {}).get("status") != RunState.COMPLETE:
        return False
    try:
        kpis = json.loads(f.read_text())
    except (OSError, json.JSONDecodeError):
        return False
    return isinstance(kpis, dict) and not kpis.get("interrupted", False)


def _write_point(task: RunTask) -> None:
    """``point.json``: the run's grid values, seed and overrides (read by the study table)."""
    point = {
        "run": task.name,
        "point": dict(task.point),
        "seed": task.seed,
        "overrides": list(task.overrides),
    }
    (task.run_dir / POINT_FILE).write_text(json.dumps(point, indent=2))


def execute_task(task: RunTask) -> RunOutcome:
    """Run one task in the current process: a failure is written to ``error.txt`` and returned,
    never raised (a KeyboardInterrupt is: the run's partial outputs say ``interrupted``)."""
    busy = running_elsewhere(task.run_dir)
    if busy is not None:  # started after the sweep's own check (another sweep got there first)
        reason = f"{task.run_dir} is in use by process {busy}, which still runs; not cleared"
        return RunOutcome(task.name, RunStatus.FAILED, reason)
    if task.run_dir.exists():
        shutil.rmtree(task.run_dir)  # an incomplete or failed earlier attempt
    task.run_dir.mkdir(parents=True)
    _write_point(task)
    t0 = time.perf_counter()
    try:
        cfg = load_config(task.base, task.overrides)
        run(cfg, task.run_dir, progress=False)
        write_run_report(task.run_dir)  # the run's own page, linked from the study's
        write_audit(task.run_dir)  # the verdict travels with the record
    except Exception as exc:  # isolate the run: report it, let the others go on
        (task.run_dir / ERROR_FILE).write_text(traceback.format_exc())
        return RunOutcome(
            task.name, RunStatus.FAILED, f"{type(exc).__name__}: {exc}", time.perf_counter() - t0
        )
    return RunOutcome(task.name, RunStatus.DONE, None, time.perf_counter() - t0)


def failure_of(task: RunTask, reason: str) -> RunOutcome:
    """Outcome of a run whose worker died without writing its own error (crash, kill)."""
    err = task.run_dir / ERROR_FILE
    if err.is_file():
        lines = err.read_text().strip().splitlines()
        return RunOutcome(task.name, RunStatus.FAILED, lines[-1] if lines else reason)
    try:
        task.run_dir.mkdir(parents=True, exist_ok=True)
        err.write_text(reason + "\n")
        if not (task.run_dir / POINT_FILE).is_file():
            _write_point(task)
    except OSError as exc:  # keep the sweep going; the outcome still says what happened
        reason = f"{reason} (and {err} could not be written: {exc})"
    return RunOutcome(task.name, RunStatus.FAILED, reason)


Engine = Callable[[Sequence[RunTask]], Iterator[RunOutcome]]
"""Runs tasks (each in its own process) and yields their outcomes as they finish."""


@dataclass(frozen=True)
class SweepResult:
    spec: StudySpec
    outcomes: tuple[RunOutcome, ...]

    @property
    def failed(self) -> tuple[RunOutcome, ...]:
        return tuple(o for o in self.outcomes if o.status is RunStatus.FAILED)


def write_spec(spec: StudySpec) -> None:
    """Keep the study file and its resolved form next to the runs and in the record (for
    the report)."""
    resolved = json.dumps(
        {
            "name": spec.name,
            "source": str(spec.source),
            "base": str(spec.base),
            "set": dict(spec.fixed),
            "grid": {a.key: list(a.values) for a in spec.grid},
            "seeds": list(spec.seeds),
            "seed_keys": list(spec.seed_keys),
            "require": [str(r) for r in spec.require],
            "runs": spec.n_runs,
        },
        indent=2,
    )
    for folder in (spec.output, spec.results):
        if folder is None:
            continue
        folder.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(spec.source, folder / SPEC_COPY)
        (folder / SPEC_RESOLVED).write_text(resolved)


def selected(task: RunTask, only: Selection) -> bool:
    point = dict(task.point)
    return all((task.seed if k == "seed" else point.get(k)) == v for k, v in only)


def _done_before(task: RunTask, provenance: Provenance | None) -> bool:
    """Recorded in the study's record, or complete in its output folder (then recorded now)."""
    if task.record_dir is not None and is_recorded(task.record_dir, task.overrides):
        return True
    if not is_complete(task.run_dir):
        return False
    if task.record_dir is not None and provenance is not None:
        record_run(task.run_dir, task.record_dir, provenance)
    return True


def sweep(spec: StudySpec, engine: Engine, *, progress: bool = True, only: Selection = ()) -> SweepResult:
    """Run every run of the study (those matching ``only``) that is neither complete nor
    recorded on ``engine``; with ``results:`` each finished run is recorded at once."""
    tasks = [t for t in plan_runs(spec) if selected(t, only)]
    write_spec(spec)
    provenance = Provenance.of_checkout() if spec.results is not None else None
    done_before = {t.name for t in tasks if _done_before(t, provenance)}
    todo = [t for t in tasks if t.name not in done_before]
    busy = [(t, pid) for t in todo if (pid := running_elsewhere(t.run_dir)) is not None]
    if busy:
        t, pid = busy[0]
        raise RunFolderError(
            f"{t.run_dir}: marked running by process {pid}, which still runs (another sweep of this "
            f"study, or a worker of one that was killed); stop it first ({len(busy)} run folder(s) in use)"
        )
    outcomes = [RunOutcome(t.name, RunStatus.SKIPPED) for t in tasks if t.name in done_before]
    by_name = {t.name: t for t in tasks}
    bar = None
    if progress:
        bar = tqdm(total=len(tasks), initial=len(outcomes), unit="run", desc=spec.name)
    try:
        for outcome in _iterate(engine, todo):
            outcome = _recorded(outcome, by_name[outcome.name], provenance)
            outcomes.append(outcome)
            if bar is not None:
                n_failed = sum(o.status is RunStatus.FAILED for o in outcomes)
                bar.set_postfix(failed=n_failed, refresh=False)
                bar.update(1)
                if outcome.status is RunStatus.FAILED:
                    bar.write(f"run {outcome.name} failed: {outcome.error}")
    finally:
        if bar is not None:
            bar.close()
    order = {t.name: i for i, t in enumerate(tasks)}
    return SweepResult(spec, tuple(sorted(outcomes, key=lambda o: order[o.name])))


def _recorded(outcome: RunOutcome, task: RunTask, provenance: Provenance | None) -> RunOutcome:
    """Record a finished run in the study's record; a record that cannot be written fails
    the run (it would be run again by the next sweep)."""
    if outcome.status is not RunStatus.DONE or task.record_dir is None or provenance is None:
        return outcome
    try:
        record_run(task.run_dir, task.record_dir, provenance)
    except OSError as exc:
        reason = f"could not record the run in {task.record_dir}: {exc}"
        return RunOutcome(task.name, RunStatus.FAILED, reason)
    return outcome


def _iterate(engine: Engine, todo: Sequence[RunTask]) -> Iterable[RunOutcome]:
    if not todo:
        return ()
    return engine(todo)
