"""Fleet calibration finds the smallest fleet reaching the target service rate."""

from __future__ import annotations

from pathlib import Path

import pytest

from prebook_sumo.studies.fleet_size import FleetPoint, smallest_fleet


def _curve(n: int) -> FleetPoint:
    return FleetPoint(n, min(1.0, n / 100), n, 100, Path("."))


@pytest.mark.parametrize(("target", "expected"), [(0.9, 90), (0.05, 5), (0.91, 91)])
def test_bisection_finds_threshold(target, expected):
    best, curve = smallest_fleet(_curve, 1, 200, target)
    assert best == expected
    assert len(curve) <= 10  # log2(200) + 2 evaluations
    assert [p.fleet_size for p in curve] == sorted(p.fleet_size for p in curve)


def test_unreachable_target():
    best, _ = smallest_fleet(lambda n: FleetPoint(n, 0.5, 1, 2, Path(".")), 1, 50, 0.9)
    assert best is None


@pytest.mark.sumo
def test_calibrate_fleet_cli_on_demo(tmp_path):
    """calibrate-fleet runs real simulations and writes the curve."""
    import subprocess
    import sys

    from conftest import ROOT

    def calibrate(hi: int) -> subprocess.CompletedProcess[str]:
        return subprocess.run(
            [
                sys.executable, "-m", "prebook_sumo", "calibrate-fleet", "--min", "2", "--max", str(hi),
                "--target", "0.5", "--set", "simulation.end=600", "--set", "operator.online=insertion",
                "--output", str(tmp_path),
            ],
            capture_output=True, text=True, cwd=ROOT, timeout=600,
        )  # fmt: skip

    res = subprocess.run(
        [
            sys.executable,
            "-m",
            "prebook_sumo",
            "calibrate-fleet",
            "--min",
            "2",
            "--max",
            "8",
            "--target",
            "0.5",
            "--set",
            "simulation.end=600",
            "--set",
            "operator.online=insertion",
            "--output",
            str(tmp_path),
        ],
        capture_output=True,
        text=True,
        cwd=ROOT,
        timeout=600,
    )
    assert res.returncode in (0, 1), res.stderr
    assert (tmp_path / "fleet_curve.csv").is_file()
    assert "fleet_size" in res.stdout
    if res.returncode == 0:  # the fleets of the seed study's grid around the answer
        assert "0.75 / 1 / 1.25 x this fleet: fleet.size: [" in res.stdout
    # started again with a wider range: the complete points are reused, only size 9 is new
    stamps = {d.name: (d / "kpis.json").stat().st_mtime_ns for d in tmp_path.glob("fleet_*") if d.is_dir()}
    assert "fleet_8" in stamps
    again = calibrate(9)
    assert again.returncode in (0, 1), again.stderr
    after = {d.name: (d / "kpis.json").stat().st_mtime_ns for d in tmp_path.glob("fleet_*") if d.is_dir()}
    assert {k: after[k] for k in stamps} == stamps
    if res.returncode == 0:  # 8 reached the target: the bisection's path is the same as before
        assert set(after) - set(stamps) == {"fleet_9"}


def test_a_finished_point_is_reused_only_with_the_same_config(tmp_path):
    """A complete run made with the same config (keys added since aside) is reused; another
    config, a run still marked running, or a stopped run are not."""
    import json

    import yaml

    from prebook_sumo.config import config_to_dict, load_config
    from prebook_sumo.studies.fleet_size import finished_kpis

    from conftest import DEMO_CONFIG

    cfg = load_config(DEMO_CONFIG, ["fleet.size=7"])
    resolved = config_to_dict(cfg)
    del resolved["network"]["learned_warm_start"]  # a key the config got after the run
    resolved["output"]["progress"] = not resolved["output"]["progress"]  # does not change results
    (tmp_path / "config.resolved.yaml").write_text(yaml.safe_dump(resolved))
    (tmp_path / "kpis.json").write_text(json.dumps({"served": 3}))
    (tmp_path / "run.json").write_text(json.dumps({"status": "complete"}))
    assert finished_kpis(tmp_path, cfg) == {"served": 3}
    assert finished_kpis(tmp_path, load_config(DEMO_CONFIG, ["fleet.size=8"])) is None
    (tmp_path / "kpis.json").write_text(json.dumps({"served": 3, "stopped": {"reason": "interrupted"}}))
    assert finished_kpis(tmp_path, cfg) is None
    (tmp_path / "kpis.json").write_text(json.dumps({"served": 3}))
    (tmp_path / "run.json").write_text(json.dumps({"status": "running"}))
    assert finished_kpis(tmp_path, cfg) is None
