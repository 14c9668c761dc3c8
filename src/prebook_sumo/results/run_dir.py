"""Output-folder safety: which folders a run may write to, and the ``run.json`` marker.

A run (``prebook-sumo run``, ``baseline``, a sweep's run) *claims* its output folder
before it writes anything:

* a folder that holds files refuses the run, unless ``overwrite`` (``--overwrite``) — then
  it is cleared first, so no stale file of an earlier run (``background.rou.xml``,
  ``baseline.json``) is left to be mixed with the new one; only a folder that looks like a
  run folder is ever cleared;
* a folder that holds one of the run's inputs (config, net, factors, demand or background
  file) is refused always: the run would overwrite or clear its own input;
* ``run.json`` says ``running`` while the run goes on and ``complete`` or ``stopped`` (with
  the reason) when it ends. A folder killed hard (SIGKILL, power loss) stays ``running``.

Readers of run folders (``audit``, ``compare``, ``report``, ``sweep``) call
:func:`check_run_folder`, which refuses a folder without the marker or still marked
``running`` with one clear message.
"""

from __future__ import annotations

import datetime as dt
import json
import os
import shutil
import socket
import sys
from collections.abc import Iterator, Sequence
from contextlib import contextmanager
from enum import StrEnum
from pathlib import Path
from typing import Any

import yaml

from prebook_sumo import __version__
from prebook_sumo.errors import OutputError, RunFolderError

MARKER = "run.json"
# written into a sweep's run folder before the run starts: not a trace of an earlier run
BOOKKEEPING = frozenset({"point.json"})
# files of which one marks a folder as a run folder (also runs older than the marker)
RUN_FILES = frozenset({MARKER, "config.resolved.yaml", "kpis.json", "requests.csv", "vehicle_stops.csv"})


class RunState(StrEnum):
    RUNNING = "running"
    COMPLETE = "complete"
    STOPPED = "stopped"


def config_inputs(cfg: Any) -> list[tuple[str, Path]]:
    """The files a run of ``cfg`` reads, named as in its config (for error messages)."""
    out = [("config file", Path(cfg.source))] if Path(cfg.source).is_file() else []
    candidates = [
        ("network.net_file", cfg.network.net_file),
        ("network.factors_file", cfg.network.factors_file),
        ("background.file", cfg.background.file),
        ("demand.file", cfg.demand.file if cfg.demand.source == "file" else None),
    ]
    return out + [(k, Path(p)) for k, p in candidates if p is not None]


def claim(output_dir: Path, inputs: Sequence[tuple[str, Path]], *, overwrite: bool, command: str) -> Path:
    """Make ``output_dir`` a fresh run folder marked ``running`` (see the module doc)."""
    out = Path(output_dir).expanduser().resolve()
    if out.exists() and not out.is_dir():
        raise OutputError(f"output folder {output_dir} is a file; choose a folder for --output")
    for what, path in inputs:
        p = Path(path).resolve()
        if p == out or out in p.parents:
            raise OutputError(
                f"output folder {output_dir} contains the run's input {what} = {path}; a run clears "
                "and writes its output folder, so choose an --output outside the inputs"
            )
    if out.is_dir():
        pid = running_elsewhere(out)
        if pid is not None:
            raise OutputError(
                f"output folder {output_dir} is in use: its {MARKER} marks it running by process {pid}, "
                "which still runs; stop that run or choose another --output"
            )
        content = sorted(c.name for c in out.iterdir() if c.name not in BOOKKEEPING)
        if content and not overwrite:
            raise OutputError(
                f"output folder {output_dir} is not empty ({len(content)} entries, e.g. {content[0]}); "
                "pass --overwrite to clear it first, or choose another --output"
            )
        if content:
            if not RUN_FILES & set(content):
                raise OutputError(
                    f"--overwrite: {output_dir} does not look like a run folder (no {MARKER}, kpis.json or "
                    "requests.csv); it is not cleared: remove it yourself or choose another --output"
                )
            _clear(out, content)
    try:
        out.mkdir(parents=True, exist_ok=True)
        write_marker(out, RunState.RUNNING, command=command)
    except OSError as exc:
        raise OutputError(f"output folder {output_dir} cannot be written: {exc.strerror or exc}") from None
    return out


def _clear(out: Path, names: Sequence[str]) -> None:
    for name in names:
        p = out / name
        if p.is_dir() and not p.is_symlink():
            shutil.rmtree(p)
        else:
            p.unlink()


def write_marker(out: Path, state: RunState, *, command: str = "", reason: str | None = None) -> None:
    """Write ``run.json`` atomically (a reader never sees half a marker)."""
    now = dt.datetime.now(dt.UTC).isoformat(timespec="seconds")
    old = read_marker(out) if state is not RunState.RUNNING else None
    data: dict[str, Any] = {
        "status": state.value,
        "command": command or (old or {}).get("command", ""),
        "version": __version__,
        "started": (old or {}).get("started", now),
        "pid": os.getpid(),
        "host": socket.gethostname(),  # a pid means something only on its own host
    }
    if state is not RunState.RUNNING:
        data["finished"] = now
    if reason is not None:
        data["reason"] = reason
    tmp = out / f".{MARKER}.tmp"
    tmp.write_text(json.dumps(data, indent=2) + "\n")
    tmp.replace(out / MARKER)


def read_marker(out: Path) -> dict[str, Any] | None:
    """The marker's data, or None if there is no readable marker."""
    try:
        data = json.loads((Path(out) / MARKER).read_text())
    except (OSError, ValueError):
        return None
    return data if isinstance(data, dict) else None


@contextmanager
def run_folder(
    output_dir: Path, inputs: Sequence[tuple[str, Path]], *, overwrite: bool = False, command: str = "run"
) -> Iterator[Path]:
    """Claim the folder, then mark it ``complete`` or ``stopped`` (with the reason) however
    the run inside the ``with`` block ends."""
    out = claim(output_dir, inputs, overwrite=overwrite, command=command)
    try:
        yield out
    except KeyboardInterrupt:
        _mark_quietly(out, RunState.STOPPED, "interrupted (Ctrl-C or SIGTERM)")
        raise
    except BaseException as exc:
        _mark_quietly(out, RunState.STOPPED, f"{type(exc).__name__}: {exc}".strip())
        raise
    _mark_quietly(out, RunState.COMPLETE, None)


def check_resumable(run_dir: Path) -> None:
    """A run folder that ``resume`` may continue: marked stopped (or running, from a process
    killed hard); :class:`RunFolderError` otherwise."""
    marker = read_marker(Path(run_dir))
    if marker is None:
        raise RunFolderError(f"{run_dir} has no readable {MARKER}: it is not the folder of a run")
    if marker.get("status") == RunState.COMPLETE:
        raise RunFolderError(f"{run_dir} holds a complete run: there is nothing to resume")
    pid = running_elsewhere(Path(run_dir))
    if pid is not None:
        raise RunFolderError(f"{run_dir} is marked running by process {pid}, which still runs: stop it first")


def running_elsewhere(run_dir: Path) -> int | None:
    """The id of another live process of this host that has ``run_dir`` marked running, else
    None. Why: a sweep killed hard (SIGKILL) leaves its worker processes running, and a second
    sweep or ``--overwrite`` must not clear a folder that a live run still writes into. A marker
    written on another host (a cluster's shared file system) cannot be checked and counts as
    not running, as does a process id that no longer exists."""
    marker = read_marker(Path(run_dir))
    if marker is None or marker.get("status") != RunState.RUNNING:
        return None
    pid, host = marker.get("pid"), marker.get("host")
    if not isinstance(pid, int) or pid == os.getpid() or (host is not None and host != socket.gethostname()):
        return None
    return pid if _alive(pid) else None


@contextmanager
def resumed_folder(run_dir: Path, *, command: str = "resume") -> Iterator[Path]:
    """Mark a stopped run's folder ``running`` again for its resumption, then ``complete``
    or ``stopped`` as :func:`run_folder` does (after :func:`check_resumable`)."""
    check_resumable(run_dir)
    out = Path(run_dir).expanduser().resolve()
    try:
        write_marker(out, RunState.RUNNING, command=command)
    except OSError as exc:
        raise OutputError(f"run folder {run_dir} cannot be written: {exc.strerror or exc}") from None
    try:
        yield out
    except KeyboardInterrupt:
        _mark_quietly(out, RunState.STOPPED, "interrupted (Ctrl-C or SIGTERM)")
        raise
    except BaseException as exc:
        _mark_quietly(out, RunState.STOPPED, f"{type(exc).__name__}: {exc}".strip())
        raise
    _mark_quietly(out, RunState.COMPLETE, None)


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:  # someone else's process
        return True
    return True


def _mark_quietly(out: Path, state: RunState, reason: str | None) -> None:
    try:
        write_marker(out, state, reason=reason)
    except OSError as exc:  # e.g. a full disk: the run's own error matters more
        print(f"warning: could not update {out / MARKER}: {exc}", file=sys.stderr)


def check_run_folder(run_dir: Path, *, allow_stopped: bool = True) -> dict[str, Any]:
    """The marker of a run folder a reader may use; :class:`RunFolderError` otherwise."""
    run_dir = Path(run_dir)
    if not run_dir.is_dir():
        raise RunFolderError(f"{run_dir} is not a folder")
    if not (run_dir / MARKER).is_file():
        raise RunFolderError(
            f"{run_dir} has no {MARKER}: it is not a run folder, or one written before run markers "
            "existed or never finished; run it again (prebook-sumo run ... --overwrite)"
        )
    marker = read_marker(run_dir)
    if marker is None or marker.get("status") not in {s.value for s in RunState}:
        raise RunFolderError(f"{run_dir / MARKER} is damaged (not a run marker); run it again")
    status = marker["status"]
    if status == RunState.RUNNING:
        raise RunFolderError(
            f"{run_dir} is marked running (started {marker.get('started', '?')}, pid "
            f"{marker.get('pid', '?')}): the run is still going on or was killed; wait for it or run it "
            "again with --overwrite"
        )
    if status == RunState.STOPPED and not allow_stopped:
        raise RunFolderError(f"{run_dir} holds a stopped run ({marker.get('reason', 'no reason')})")
    return marker


def check_run_files(run_dir: Path, names: Sequence[str]) -> None:
    """Each named output file exists and parses (JSON, YAML, CSV header), so that a damaged
    folder gets one clear message instead of a parser's traceback further on."""
    for name in names:
        path = Path(run_dir) / name
        if not path.is_file():
            raise RunFolderError(f"{run_dir} is damaged or incomplete: {name} is missing")
        try:
            text = path.read_text()
            _parse(name, text)
        except (OSError, UnicodeDecodeError, ValueError) as exc:
            raise RunFolderError(f"{run_dir} is damaged: {name} cannot be read ({exc})") from None


def _parse(name: str, text: str) -> None:
    if name.endswith(".json"):
        if not isinstance(json.loads(text), dict):
            raise ValueError("not a JSON object")
    elif name.endswith((".yaml", ".yml")):
        try:
            data = yaml.safe_load(text)
        except yaml.YAMLError as exc:
            raise ValueError(f"not valid YAML: {exc}") from None
        if not isinstance(data, dict):
            raise ValueError("not a YAML mapping")
    elif name.endswith(".csv"):
        header = {h.strip() for h in text.split("\n", 1)[0].split(",")}
        missing = [c for c in _csv_columns().get(name, ()) if c not in header]
        if not text.strip() or missing:
            raise ValueError(f"the header lacks {', '.join(missing) or 'every column'}")
    elif name.endswith(".xml") and "<" not in text[:200]:
        raise ValueError("not XML")


def _csv_columns() -> dict[str, tuple[str, ...]]:
    # the writers pull in pandas: imported only when a folder is checked, not at CLI start-up
    from prebook_sumo.results.writers import REQUEST_COLUMNS, STOP_COLUMNS

    return {"requests.csv": REQUEST_COLUMNS, "vehicle_stops.csv": STOP_COLUMNS}
