"""Sweeps as Slurm jobs (submitit): the same engine, run through submitit's local executor
(the jobs become local processes, with the job pickles, scripts and logs of a real cluster)."""

from __future__ import annotations

import os
import shutil
from pathlib import Path

import pytest
import yaml

from prebook_sumo.cli.main import main
from prebook_sumo.errors import ConfigError
from prebook_sumo.studies import engine as engine_module
from prebook_sumo.studies.engine import SlurmEngine
from prebook_sumo.studies.sweep import ERROR_FILE, RunStatus, RunTask, load_study, plan_runs, sweep
from prebook_sumo.studies.table import write_table

from conftest import DEMO_CONFIG

submitit = pytest.importorskip("submitit", reason="submitit (extra `slurm`) is not installed")

FAST = {"simulation.end": 600, "operator.online": "insertion", "simulation.drain": 600}


def _study(tmp: Path, grid: dict, seeds: list[int], fixed: dict | None = None) -> Path:
    data = {
        "name": "slurm",
        "base": str(DEMO_CONFIG),
        "output": str(tmp / "out"),
        "set": {**FAST, **(fixed or {})},
        "grid": grid,
        "seeds": seeds,
    }
    path = tmp / "study.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    return path


@pytest.mark.sumo
def test_slurm_engine_runs_a_sweep_through_submitit(tmp_path: Path) -> None:
    """A 3-run sweep on the demo net as submitit jobs: every run done, one job folder per run."""
    spec = load_study(_study(tmp_path, {"fleet.size": [5, 10, 15]}, [1]))
    engine = SlurmEngine(tmp_path / "jobs", cluster="local", timeout_min=20, poll_seconds=0.5)
    result = sweep(spec, engine, progress=False)
    assert [o.status for o in result.outcomes] == [RunStatus.DONE] * 3
    table = write_table(spec.output).runs
    assert sorted(table["fleet.size"]) == [5, 10, 15] and (table["served"] > 0).all()
    assert (table["fleet_size"] == table["fleet.size"]).all()
    jobs = [d for d in (tmp_path / "jobs").iterdir() if d.is_dir() and d.name != "%j"]
    assert len(jobs) == 3  # one job (process, log folder) per run
    assert all(list(d.glob("*_result.pkl")) for d in jobs)


@pytest.mark.sumo
def test_a_failing_slurm_run_does_not_stop_the_others(tmp_path: Path) -> None:
    """A run that fails inside its job is reported with its error; the other job completes."""
    bad = tmp_path / "bad_requests.csv"
    bad.write_text("id,kind\nr1,on_demand\n")  # exists (the loader is happy), unreadable at run time
    study = _study(tmp_path, {"demand.source": ["file", "synthetic"]}, [1], fixed={"demand.file": str(bad)})
    spec = load_study(study)
    result = sweep(spec, SlurmEngine(tmp_path / "jobs", cluster="local", poll_seconds=0.5), progress=False)
    status = {o.name: o.status for o in result.outcomes}
    assert status == {"source=file__seed=1": RunStatus.FAILED, "source=synthetic__seed=1": RunStatus.DONE}
    failed = next(o for o in result.outcomes if o.status is RunStatus.FAILED)
    assert "DemandError" in (failed.error or "")
    assert "DemandError" in (spec.output / "runs" / failed.name / ERROR_FILE).read_text()


def test_a_killed_slurm_job_is_a_failed_run(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """A job whose process dies without a word (as on a SUMO segfault) is a failed run naming the job."""
    monkeypatch.setattr(engine_module, "_slurm_task", _die)  # pickled by reference: the job imports it
    monkeypatch.setenv("PYTHONPATH", str(Path(__file__).parent))
    spec = load_study(_study(tmp_path, {"fleet.size": [5]}, [1]))
    (task,) = plan_runs(spec)
    (outcome,) = SlurmEngine(tmp_path / "jobs", cluster="local", poll_seconds=0.5)([task])
    assert (task.run_dir / "died").is_file()  # the job really ran, and died
    assert outcome.status is RunStatus.FAILED and "Slurm job" in (outcome.error or "")
    assert "Slurm job" in (task.run_dir / ERROR_FILE).read_text()


def _die(task: RunTask) -> None:
    task.run_dir.mkdir(parents=True, exist_ok=True)
    (task.run_dir / "died").write_text("")
    os._exit(3)


def test_slurm_flags_are_checked(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """--slurm with --workers, a bad --slurm-option or a bad time limit: one line, exit code 2."""
    study = _study(tmp_path, {"fleet.size": [5]}, [1])
    assert main(["sweep", str(study), "--slurm", "--workers", "2"]) == 2
    assert "--slurm" in capsys.readouterr().err
    assert main(["sweep", str(study), "--slurm", "--slurm-option", "account"]) == 2
    assert "KEY=VALUE" in capsys.readouterr().err
    assert main(["sweep", str(study), "--slurm", "--slurm-time", "0"]) == 2
    assert "at least 1 minute" in capsys.readouterr().err
    assert main(["sweep", str(study), "--slurm", "--slurm-cpus", "0"]) == 2
    assert "--slurm-cpus 0" in capsys.readouterr().err
    with pytest.raises(ConfigError, match="max-parallel"):
        SlurmEngine(tmp_path, max_parallel=0)


@pytest.mark.skipif(shutil.which("sbatch") is not None, reason="a real Slurm is installed here")
def test_slurm_without_sbatch_says_so(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """On a machine without Slurm, --slurm fails with one line saying the runs could not be submitted."""
    study = _study(tmp_path, {"fleet.size": [5]}, [1])
    assert main(["sweep", str(study), "--slurm", "--quiet"]) == 2
    err = capsys.readouterr().err
    assert "could not submit the runs to Slurm" in err and "Traceback" not in err
