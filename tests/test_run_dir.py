"""Output folders: claimed before a run writes, cleared only with --overwrite, marked in
run.json (running -> complete / stopped), and checked by the readers."""

from __future__ import annotations

import importlib
import json
from pathlib import Path

import pytest

from prebook_sumo.cli import main
from prebook_sumo.config import load_config
from prebook_sumo.errors import OutputError, RunFolderError
from prebook_sumo.results.run_dir import MARKER, RunState, check_run_folder, read_marker, run_folder
from prebook_sumo.simulation.loop import run
from prebook_sumo.studies.sweep import is_complete

from conftest import DEMO_CONFIG

SHORT = ["simulation.end=300", "fleet.size=3", "operator.online=insertion"]


def test_run_marks_complete_and_refuses_reuse(tmp_path: Path):
    """A finished run says complete; a second run needs overwrite, which clears stale files."""
    cfg = load_config(DEMO_CONFIG, SHORT)
    out = tmp_path / "out"
    run(cfg, out, progress=False)
    marker = read_marker(out)
    assert marker is not None and marker["status"] == "complete" and "finished" in marker
    assert is_complete(out)
    (out / "background.rou.xml").write_text("<routes/>\n")  # what an earlier run may leave
    with pytest.raises(OutputError, match="is not empty"):
        run(cfg, out, progress=False)
    run(cfg, out, progress=False, overwrite=True)
    assert not (out / "background.rou.xml").exists()
    assert read_marker(out)["status"] == "complete"


def test_interrupted_block_marks_stopped_with_reason(tmp_path: Path):
    """However the run inside ends, run.json says stopped and why."""
    with pytest.raises(KeyboardInterrupt), run_folder(tmp_path / "a", []):
        raise KeyboardInterrupt
    assert read_marker(tmp_path / "a")["status"] == RunState.STOPPED
    with pytest.raises(RuntimeError), run_folder(tmp_path / "b", []):
        raise RuntimeError("SUMO said no")
    marker = read_marker(tmp_path / "b")
    assert marker["status"] == "stopped" and "SUMO said no" in marker["reason"]
    with pytest.raises(RunFolderError, match="stopped run"):
        check_run_folder(tmp_path / "b", allow_stopped=False)


def test_folder_still_running_is_not_complete(tmp_path: Path):
    """A folder left marked running (killed hard) is neither audited nor skipped by a sweep."""
    out = tmp_path / "killed"
    out.mkdir()
    (out / "kpis.json").write_text(json.dumps({"served": 1}))
    (out / MARKER).write_text(json.dumps({"status": "running", "pid": 12345}))
    assert not is_complete(out)
    with pytest.raises(RunFolderError, match="marked running"):
        check_run_folder(out)


def test_sweep_bookkeeping_does_not_count_as_content(tmp_path: Path):
    """A sweep writes point.json before its run starts: the folder is still fresh."""
    out = tmp_path / "r"
    out.mkdir()
    (out / "point.json").write_text("{}")
    with run_folder(out, []):
        pass
    assert (out / "point.json").is_file() and read_marker(out)["status"] == "complete"


def test_sigterm_during_start_up_claims_nothing(tmp_path: Path, monkeypatch, capsys):
    """Interrupted while the config loads: exit 130, no folder, no 'partial outputs' claim."""

    def interrupted(*args: object, **kwargs: object) -> None:
        raise KeyboardInterrupt

    # the name `run` calls (prebook_sumo.cli.main the attribute is the function main)
    cli_main = importlib.import_module("prebook_sumo.cli.main")
    monkeypatch.setattr(cli_main, "load_config", interrupted)
    out = tmp_path / "never"
    assert main(["run", "--quiet", "--output", str(out)]) == 130
    err = capsys.readouterr().err
    assert "before any output was written" in err and "partial outputs" not in err
    assert not out.exists()


def _live_and_dead_pids():
    """A process that runs for the test, and the id of one that has ended."""
    import subprocess
    import sys

    live = subprocess.Popen([sys.executable, "-c", "import time; time.sleep(120)"])
    dead = subprocess.Popen([sys.executable, "-c", "pass"])
    dead.wait()
    return live, dead.pid


def _mark_running(out: Path, pid: int, host: str | None = None) -> None:
    import socket

    out.mkdir(parents=True, exist_ok=True)
    (out / "requests.csv").write_text("id\n")
    marker = {"status": "running", "pid": pid, "host": host or socket.gethostname()}
    (out / MARKER).write_text(json.dumps(marker))


def test_a_folder_a_live_run_writes_into_is_never_cleared(tmp_path: Path):
    """--overwrite clears a folder left by a dead run, never one a live process still marks
    running (a worker of a sweep killed hard goes on writing there); another host's marker
    cannot be checked and does not block."""
    from prebook_sumo.results.run_dir import claim, running_elsewhere

    live, dead = _live_and_dead_pids()
    try:
        _mark_running(tmp_path / "busy", live.pid)
        assert running_elsewhere(tmp_path / "busy") == live.pid
        with pytest.raises(OutputError, match=rf"busy is in use: .*process {live.pid}, which still runs"):
            claim(tmp_path / "busy", [], overwrite=True, command="run")
        assert (tmp_path / "busy" / "requests.csv").is_file()
        _mark_running(tmp_path / "left", dead)
        assert running_elsewhere(tmp_path / "left") is None
        claim(tmp_path / "left", [], overwrite=True, command="run")
        assert not (tmp_path / "left" / "requests.csv").exists()
        _mark_running(tmp_path / "far", live.pid, host="another-host")
        assert running_elsewhere(tmp_path / "far") is None
    finally:
        live.kill()
        live.wait()
