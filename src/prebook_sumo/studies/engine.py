"""Engines that execute the runs of a sweep, every run in a process of its own.

libsumo holds one simulation per process, and a crash of SUMO must not take other runs
with it, so:

* :class:`LocalEngine` starts one fresh ``spawn`` process per run, at most ``workers`` at a
  time; a run that raises writes ``error.txt`` itself, a process that dies (segfault,
  kill) is reported from its exit code;
* :class:`RayEngine` submits each run as a Ray task (``max_calls=1``: a fresh worker
  process per run, ``max_retries=0``) to the cluster at ``address`` (``"auto"``,
  ``"ray://host:port"``; ``None`` starts a local Ray instance, or uses the one already
  initialised by the caller). The run folders must be on a file system all nodes share.
"""

from __future__ import annotations

import multiprocessing
import os
import sys
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass
from multiprocessing.connection import wait

from prebook_sumo.errors import ConfigError
from prebook_sumo.studies.sweep import RunOutcome, RunStatus, RunTask, execute_task, failure_of

GRACE_SECONDS = 30.0  # how long an interrupted sweep waits for its runs to write their outputs


def default_workers() -> int:
    """Number of cores this process may use."""
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # not on Linux
        return os.cpu_count() or 1


def _child(task: RunTask) -> None:
    try:
        outcome = execute_task(task)
    except KeyboardInterrupt:  # partial outputs are written, kpis.json says interrupted
        sys.exit(130)
    sys.exit(0 if outcome.status is RunStatus.DONE else 1)


@dataclass(frozen=True)
class LocalEngine:
    """At most ``workers`` runs at a time, each in a new spawned process.

    ``target`` is the process entry point (a module-level function of one
    :class:`RunTask`; its exit code 0 means done, 130 interrupted, anything else failed).
    """

    workers: int
    target: Callable[[RunTask], None] = _child

    def __post_init__(self) -> None:
        if self.workers < 1:
            raise ConfigError(f"--workers {self.workers}: must be at least 1")

    def __call__(self, tasks: Sequence[RunTask]) -> Iterator[RunOutcome]:
        ctx = multiprocessing.get_context("spawn")
        pending = list(reversed(tasks))
        active: dict[int, tuple[multiprocessing.process.BaseProcess, RunTask]] = {}
        try:
            while pending or active:
                while pending and len(active) < self.workers:
                    task = pending.pop()
                    proc = ctx.Process(target=self.target, args=(task,), name=f"run-{task.name}")
                    proc.start()
                    active[proc.sentinel] = (proc, task)
                for sentinel in wait(list(active)):
                    proc, task = active.pop(sentinel)  # type: ignore[call-overload]
                    proc.join()
                    yield _outcome(task, proc.exitcode)
        finally:
            for proc, _ in active.values():  # interrupted or the consumer stopped early
                proc.join(timeout=GRACE_SECONDS)  # on Ctrl-C a run writes its partial outputs
                if proc.is_alive():
                    proc.terminate()
                    proc.join()


def _outcome(task: RunTask, exitcode: int | None) -> RunOutcome:
    from prebook_sumo.studies.sweep import is_complete

    if exitcode == 0 and is_complete(task.run_dir):
        return RunOutcome(task.name, RunStatus.DONE)
    if exitcode == 130:
        raise KeyboardInterrupt
    return failure_of(task, f"worker process exited with code {exitcode}")


def _ray_task(task: RunTask) -> RunOutcome:
    return execute_task(task)


@dataclass(frozen=True)
class RayEngine:
    """Runs as Ray tasks of one CPU each on the cluster at ``address``."""

    address: str | None = None

    def __call__(self, tasks: Sequence[RunTask]) -> Iterator[RunOutcome]:
        try:
            import ray
        except ImportError:
            raise ConfigError(
                "--ray needs Ray: pip install 'prebook-sumo[ray]' (or pip install 'ray[default]')"
            ) from None
        owned = not ray.is_initialized()
        if owned:
            try:
                ray.init(address=self.address, include_dashboard=False, log_to_driver=False)
            except (ConnectionError, ValueError, RuntimeError) as exc:
                raise ConfigError(f"--ray {self.address}: cannot connect to a Ray cluster: {exc}") from None
        remote = ray.remote(num_cpus=1, max_calls=1, max_retries=0)(_ray_task)
        refs = {remote.remote(t): t for t in tasks}
        waiting = list(refs)
        try:
            while waiting:
                done, waiting = ray.wait(waiting, num_returns=1)
                for ref in done:
                    try:
                        yield ray.get(ref)
                    except ray.exceptions.RayError as exc:  # the worker died or Ray failed
                        yield failure_of(refs[ref], f"Ray task failed: {type(exc).__name__}: {exc}")
        finally:
            for ref in waiting:  # interrupted or the consumer stopped early
                ray.cancel(ref, force=True)
            if owned:
                ray.shutdown()
