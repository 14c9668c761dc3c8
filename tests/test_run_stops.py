"""A run that stops early keeps its record: SUMO errors, planner errors, a full disk, SIGKILL.

Real SUMO on the demo net. The faults are real (a route file SUMO refuses, a killed
process) or injected at one call (a planner that raises, a disk that is full).
"""

from __future__ import annotations

import errno
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd
import pytest

from prebook_sumo.config import load_config
from prebook_sumo.errors import RunStopped
from prebook_sumo.results.writers import REQUEST_LOG, RunFiles
from prebook_sumo.simulation.loop import CoSimulation

from conftest import DEMO_CONFIG, ROOT

pytestmark = pytest.mark.sumo

SHORT = ["simulation.end=1200", "output.progress=false", "operator.online=insertion"]


def _cli(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-m", "prebook_sumo", *args], capture_output=True, text=True, cwd=ROOT, timeout=600
    )


def _bad_background(path: Path) -> Path:
    """Two good background trips, then one whose destination edge does not exist: SUMO
    reads it only when its departure comes near, in the middle of the run."""
    path.write_text(
        "<routes>\n"
        '  <trip id="bg_1" depart="10" from="A0A1" to="A12B12"/>\n'
        '  <trip id="bg_2" depart="600" from="A0A1" to="A12B12"/>\n'
        '  <trip id="bg_3" depart="840" from="A10A11" to="no_such_edge"/>\n'
        "</routes>\n"
    )
    return path


def _boarded_in_log(run_dir: Path) -> set[str]:
    log = pd.read_csv(run_dir / REQUEST_LOG, dtype={"id": str, "vehicle": str})
    return set(log.loc[log["status"] == "onboard", "id"])


def _boarded_in_stops(run_dir: Path) -> set[str]:
    stops = pd.read_csv(run_dir / "vehicle_stops.csv", dtype={"boarded": str}, keep_default_na=False)
    return {rid for cell in stops["boarded"] for rid in cell.split(";") if rid}


def test_sumo_error_mid_run_keeps_every_record(tmp_path: Path):
    """SUMO fails on a bad background route mid-run: one line with SUMO's message, exit 2,
    and the requests, stop log and kpis.json ("stopped") are on disk."""
    bg = _bad_background(tmp_path / "bg.rou.xml")
    out = tmp_path / "out"
    res = _cli(
        "run",
        "--quiet",
        "--output",
        str(out),
        "--set",
        "simulation.end=1200",
        "--set",
        f"background.file={bg}",
    )
    assert res.returncode == 2, res.stderr
    assert "Traceback" not in res.stderr and "closed file" not in res.stderr
    lines = res.stderr.strip().splitlines()
    assert len(lines) == 1 and "no_such_edge" in lines[0] and lines[0].startswith("error: run stopped at t=")
    kpis = json.loads((out / "kpis.json").read_text())
    assert "no_such_edge" in kpis["stopped"]["reason"] and 0 < kpis["stopped"]["time"] < 840
    req = pd.read_csv(out / "requests.csv", dtype={"id": str})
    picked = set(req.loc[req["pickup_time"].notna(), "id"])
    assert len(picked) > 5 and picked == _boarded_in_log(out)
    assert _boarded_in_stops(out) <= picked


def test_planner_exception_keeps_every_record(tmp_path: Path, monkeypatch):
    """An exception in the operator stops the run with its own message (exit code 1),
    after the outputs so far are written."""
    sim = CoSimulation(load_config(DEMO_CONFIG, SHORT), tmp_path, progress=False)
    real = sim.operator.batch
    calls = {"n": 0}

    def batch(*args, **kwargs):
        calls["n"] += 1
        if calls["n"] == 20:
            raise ValueError("planner bug")
        return real(*args, **kwargs)

    monkeypatch.setattr(sim.operator, "batch", batch)
    with pytest.raises(RunStopped, match=r"run stopped at t=\d+: ValueError: planner bug") as info:
        sim.run()
    assert info.value.exit_code == 1
    result = info.value.result
    assert result is not None and result.stopped is not None
    kpis = json.loads((tmp_path / "kpis.json").read_text())
    assert kpis["stopped"] == {"reason": "ValueError: planner bug", "time": result.stopped.time}
    assert len(pd.read_csv(tmp_path / "requests.csv")) == len(result.requests) == kpis["requests"]
    assert _boarded_in_stops(tmp_path) <= _boarded_in_log(tmp_path)


def test_full_disk_reports_the_root_cause(tmp_path: Path, monkeypatch):
    """The disk fills up while the stop log is written: the run stops with that error (not
    a follow-up one), and the request log written so far stays."""
    real = RunFiles.add_stop
    calls = {"n": 0}

    def add_stop(self, s):
        calls["n"] += 1
        if calls["n"] == 10:
            raise OSError(errno.ENOSPC, "No space left on device", str(tmp_path / "vehicle_stops.csv"))
        real(self, s)

    monkeypatch.setattr(RunFiles, "add_stop", add_stop)
    sim = CoSimulation(load_config(DEMO_CONFIG, SHORT), tmp_path, progress=False)
    with pytest.raises(RunStopped, match="No space left on device"):
        sim.run()
    assert "No space left" in json.loads((tmp_path / "kpis.json").read_text())["stopped"]["reason"]
    assert len(_boarded_in_log(tmp_path)) >= 9


def test_sigkill_leaves_every_boarded_customer_on_disk(tmp_path: Path):
    """Even a killed run (no chance to write anything at the end) leaves every boarding in
    request_log.csv, and every stop of the stop log is in it."""
    proc = subprocess.Popen(
        [sys.executable, "-m", "prebook_sumo", "run", "--quiet", "--output", str(tmp_path),
         "--set", "simulation.end=36000", "--set", "operator.online=insertion"],
        cwd=ROOT, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
    )  # fmt: skip
    deadline = time.time() + 300
    try:
        while not (tmp_path / REQUEST_LOG).is_file() or len(_boarded_in_log(tmp_path)) < 20:
            assert time.time() < deadline and proc.poll() is None
            time.sleep(0.5)
    finally:
        os.kill(proc.pid, signal.SIGKILL)
        proc.wait(timeout=60)
    assert not (tmp_path / "kpis.json").exists()
    boarded = _boarded_in_log(tmp_path)
    assert len(boarded) >= 20 and _boarded_in_stops(tmp_path) <= boarded
