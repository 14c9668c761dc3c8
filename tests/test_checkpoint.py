"""Checkpoints and ``resume``: a stopped and resumed demo run equals the uninterrupted one.

Real SUMO through libsumo on the demo. The uninterrupted run is the golden copy of
``tests/test_golden.py`` (checkpoints do not change a run: the first test shows it), so a
resumed run must write the same ``requests.csv``, ``vehicle_stops.csv`` and
``request_log.csv`` byte for byte.
"""

from __future__ import annotations

import json
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from prebook_sumo.config import load_config
from prebook_sumo.errors import CheckpointError, RunStopped
from prebook_sumo.results.audit import audit_run
from prebook_sumo.results.run_dir import config_inputs, read_marker, run_folder
from prebook_sumo.simulation.checkpoint import CHECKPOINT_DIR, MANIFEST, Schedule, read_checkpoint
from prebook_sumo.simulation.loop import CoSimulation, run
from prebook_sumo.simulation.resume import resume

from conftest import DEMO_CONFIG, ROOT

pytestmark = pytest.mark.sumo

GOLDEN = ROOT / "tests" / "golden" / "demo"
TABLES = ("requests.csv", "vehicle_stops.csv")


def _kpis_without_wall_times(path: Path) -> dict:
    kpis = json.loads(path.read_text())
    kpis.pop("wall_seconds", None)
    return kpis


def _stop_at(t_stop: float):
    def fault(t: float) -> None:
        if t >= t_stop:
            raise RuntimeError(f"a planner failed at t={t:g}")

    return fault


def _run_and_fail(cfg, out: Path, t_stop: float) -> None:
    """A run in ``out`` that an exception stops at ``t_stop`` (as a failing planner would)."""
    with (
        pytest.raises(RunStopped, match="a planner failed"),
        run_folder(out, config_inputs(cfg)),
        CoSimulation(cfg, out, progress=False, on_step=[_stop_at(t_stop)]) as sim,
    ):
        sim.run()


def test_checkpoints_do_not_change_the_run(tmp_path: Path):
    """A run saving checkpoints writes the golden copy's tables and KPIs, and drops its
    checkpoints once complete."""
    cfg = load_config(DEMO_CONFIG, ["output.progress=false", "output.checkpoint_every=600"])
    run(cfg, tmp_path, progress=False)
    for name in TABLES:
        assert (tmp_path / name).read_bytes() == (GOLDEN / name).read_bytes(), name
    assert _kpis_without_wall_times(tmp_path / "kpis.json") == _kpis_without_wall_times(GOLDEN / "kpis.json")
    assert not (tmp_path / CHECKPOINT_DIR).exists()


def test_resume_after_a_failure_gives_the_uninterrupted_run(tmp_path: Path):
    """Stopped by an exception at t=1500 (checkpoint_every 600 is rounded up to the edgeData
    period, 900 s: the last checkpoint is of t=900), resumed: the same tables and KPIs as the
    uninterrupted run, and run.json says complete."""
    cfg = load_config(DEMO_CONFIG, ["output.progress=false", "output.checkpoint_every=600"])
    _run_and_fail(cfg, tmp_path, 1500)
    assert read_checkpoint(tmp_path).time == 900
    assert read_marker(tmp_path)["status"] == "stopped"
    result = resume(tmp_path, progress=False)
    assert result.stopped is None
    for name in TABLES:
        assert (tmp_path / name).read_bytes() == (GOLDEN / name).read_bytes(), name
    assert read_marker(tmp_path)["status"] == "complete"
    assert not (tmp_path / CHECKPOINT_DIR).exists()
    assert audit_run(tmp_path).ok
    # the KPIs too (SUMO's edgeData joined across the checkpoint give the same traffic); the
    # fleet km are summed from odometers SUMO continues from a rounded base (~1e-12 m off)
    kpis, golden = (_kpis_without_wall_times(d / "kpis.json") for d in (tmp_path, GOLDEN))
    assert kpis.keys() == golden.keys()
    assert _flat(kpis) == pytest.approx(_flat(golden), rel=1e-12)
    assert [p.name for p in tmp_path.glob("*.before-resume")] == ["sumo.log.before-resume"]


def _flat(d: object, key: str = "") -> dict[str, object]:
    """Nested dicts and lists as one flat dict (for approximate comparison)."""
    if isinstance(d, dict):
        return {k: v for name, sub in d.items() for k, v in _flat(sub, f"{key}.{name}").items()}
    if isinstance(d, list):
        return {k: v for i, sub in enumerate(d) for k, v in _flat(sub, f"{key}[{i}]").items()}
    return {key: d}


def test_a_resumed_run_killed_and_resumed_again_gives_the_uninterrupted_run(tmp_path: Path):
    """Stopped at 1500 (checkpoint 900), resumed and killed by SIGKILL at 2000 (checkpoint
    1800, SUMO's outputs never joined), resumed again: still the golden tables and KPIs."""
    cfg = load_config(DEMO_CONFIG, ["output.progress=false", "output.checkpoint_every=900"])
    _run_and_fail(cfg, tmp_path, 1500)
    code = (
        "import os, signal, sys\n"
        "from pathlib import Path\n"
        "from prebook_sumo.simulation.resume import resume\n"
        "def die(t):\n"
        "    if t >= 2000:\n"
        "        os.kill(os.getpid(), signal.SIGKILL)\n"
        "resume(Path(sys.argv[1]), progress=False, on_step=[die])\n"
    )
    killed = subprocess.run([sys.executable, "-c", code, str(tmp_path)], cwd=ROOT, timeout=600)
    assert killed.returncode == -signal.SIGKILL
    assert read_checkpoint(tmp_path).time == 1800
    resume(tmp_path, progress=False)
    for name in TABLES:
        assert (tmp_path / name).read_bytes() == (GOLDEN / name).read_bytes(), name
    kpis, golden = (_kpis_without_wall_times(d / "kpis.json") for d in (tmp_path, GOLDEN))
    assert _flat(kpis) == pytest.approx(_flat(golden), rel=1e-12)


@pytest.mark.parametrize("travel_times", ["live", "learned"])
def test_resume_restores_live_and_learned_travel_times(tmp_path: Path, travel_times: str):
    """With travel times that follow SUMO (the oracle's edge times, the fleet's road
    subscriptions), a resumed run still equals the uninterrupted one."""
    sets = ["output.progress=false", f"network.travel_times={travel_times}", "simulation.end=1800"]
    sets.append("network.learned_min_drives=200")  # learned times in use before and after 900 s
    full = load_config(DEMO_CONFIG, sets)
    run(full, tmp_path / "full", progress=False)
    cfg = load_config(DEMO_CONFIG, [*sets, "output.checkpoint_every=900"])
    _run_and_fail(cfg, tmp_path / "resumed", 1300)
    resume(tmp_path / "resumed", progress=False)
    for name in (*TABLES, "request_log.csv"):
        assert (tmp_path / "resumed" / name).read_bytes() == (tmp_path / "full" / name).read_bytes(), name


def _cli_run_until_checkpoint(out: Path) -> subprocess.Popen[str]:
    proc = subprocess.Popen(
        [sys.executable, "-m", "prebook_sumo", "run", "--quiet", "--no-report", "--no-audit"]
        + ["--output", str(out), "--checkpoint-every", "900"],
        cwd=ROOT,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    deadline = time.time() + 300
    while not (out / CHECKPOINT_DIR / MANIFEST).is_file():
        assert time.time() < deadline and proc.poll() is None, proc.stderr.read() if proc.stderr else ""
        time.sleep(0.2)
    return proc


@pytest.mark.parametrize("sig", [signal.SIGTERM, signal.SIGKILL], ids=["sigterm", "sigkill"])
def test_cli_resume_after_a_signal(tmp_path: Path, sig: signal.Signals):
    """`prebook-sumo run --checkpoint-every` stopped by SIGTERM or killed by SIGKILL after
    a checkpoint, then `prebook-sumo resume`: the golden copy's tables."""
    proc = _cli_run_until_checkpoint(tmp_path)
    proc.send_signal(sig)
    proc.communicate(timeout=120)
    assert proc.returncode == (130 if sig == signal.SIGTERM else -signal.SIGKILL)
    done = subprocess.run(
        [sys.executable, "-m", "prebook_sumo", "resume", str(tmp_path), "--quiet", "--no-report"],
        cwd=ROOT,
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert done.returncode == 0, done.stderr  # the audit of the resumed run passed too
    for name in TABLES:
        assert (tmp_path / name).read_bytes() == (GOLDEN / name).read_bytes(), name
    assert read_marker(tmp_path)["status"] == "complete"


def test_resume_refuses_logs_shorter_than_the_checkpoint(tmp_path: Path):
    """A stop log cut after the run stopped cannot be resumed from: one clear error."""
    cfg = load_config(
        DEMO_CONFIG, ["output.progress=false", "output.checkpoint_every=600", "simulation.end=1200"]
    )
    _run_and_fail(cfg, tmp_path, 1000)
    (tmp_path / "vehicle_stops.csv").write_text("vehicle\n")
    with pytest.raises(CheckpointError, match=r"vehicle_stops\.csv is shorter than at the checkpoint"):
        resume(tmp_path, progress=False)


def test_checkpoint_schedule_falls_on_edgedata_periods():
    """Checkpoints are due on the grid of `every` rounded up to the edgeData period."""
    s = Schedule(0.0, 600.0, 900.0)
    assert [t for t in range(0, 4000) if s.due(float(t))] == [900, 1800, 2700, 3600]
    assert Schedule(100.0, 1000.0, 900.0, now=1900.0).next == 3700.0
    assert Schedule(0.0, 0.0, 900.0).next == float("inf")
