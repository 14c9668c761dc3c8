"""The package runs anywhere: the built wheel, installed into a fresh venv, runs the shipped demo
from an empty folder, and ``init`` makes an editable copy; one version, licence and changelog."""

from __future__ import annotations

import importlib.metadata
import json
import os
import re
import subprocess
import sys
import sysconfig
import tomllib
from pathlib import Path

import pytest

import prebook_sumo
from prebook_sumo import scenarios
from prebook_sumo.config import load_config
from prebook_sumo.errors import ConfigError
from prebook_sumo.network.calibration import SpeedCalibration, _cache_files, _read_cache, _write_cache

from conftest import DEMO_CONFIG, DEMO_NET, ROOT


def _sh(cmd: list[str], cwd: Path, env: dict[str, str] | None = None) -> subprocess.CompletedProcess[str]:
    proc = subprocess.run(cmd, cwd=cwd, env=env, capture_output=True, text=True, timeout=900)
    assert proc.returncode == 0, f"{' '.join(cmd)} exited {proc.returncode}:\n{proc.stdout}\n{proc.stderr}"
    return proc


@pytest.fixture(scope="module")
def wheel_venv(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, dict[str, str]]:
    """The wheel built from this checkout, installed (without deps) into a throwaway venv that
    takes its dependencies from the interpreter running the tests."""
    tmp = tmp_path_factory.mktemp("wheel")
    _sh([sys.executable, "-m", "pip", "wheel", str(ROOT), "-w", str(tmp / "dist"), "--no-deps",
         "--no-build-isolation", "-q"], cwd=tmp)  # fmt: skip
    (wheel,) = (tmp / "dist").glob("prebook_sumo-*.whl")
    venv = tmp / "venv"
    _sh([sys.executable, "-m", "venv", "--system-site-packages", str(venv)], cwd=tmp)
    py = venv / "bin" / "python"
    # when the tests run in a venv themselves, its packages are the dependencies too (a plain
    # path line: the checkout's editable-install hook in that folder is not run)
    here = {sysconfig.get_paths()["purelib"], sysconfig.get_paths()["platlib"]}
    site = Path(
        _sh([str(py), "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"], tmp).stdout.strip()
    )
    (site / "_test_deps.pth").write_text("\n".join(sorted(here)) + "\n")
    # --ignore-installed: where the checkout is installed in the interpreter the tests run in
    # (as in CI), pip would otherwise find it "already satisfied" and not install the wheel
    _sh(
        [str(py), "-m", "pip", "install", "--no-deps", "--no-index", "--ignore-installed", "-q", str(wheel)],
        cwd=tmp,
    )
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "VIRTUAL_ENV")}
    env["PATH"] = f"{venv / 'bin'}{os.pathsep}{env.get('PATH', '')}"
    env["XDG_CACHE_HOME"] = str(tmp / "cache")
    return venv, env


@pytest.mark.sumo
def test_wheel_runs_the_demo_from_an_empty_folder(wheel_venv: tuple[Path, dict[str, str]], tmp_path: Path):
    """`prebook-sumo run` of the installed wheel in an empty folder runs the shipped demo into ./output."""
    venv, env = wheel_venv
    where = _sh([str(venv / "bin" / "python"), "-c", "import prebook_sumo; print(prebook_sumo.__file__)"],
                tmp_path, env).stdout  # fmt: skip
    assert Path(where.strip()).is_relative_to(venv)  # the wheel runs, not this checkout
    proc = _sh(["prebook-sumo", "run", "--quiet"], tmp_path, env)
    assert "audit of" in proc.stdout and "PASSED" in proc.stdout
    kpis = json.loads((tmp_path / "output" / "demo" / "kpis.json").read_text())
    assert kpis["requests"] > 200 and kpis["served"] > 0
    shipped = next(venv.glob("lib/python*/site-packages/prebook_sumo/scenarios/demo"))
    assert not (shipped / "output").exists()  # nothing written into the installed package


@pytest.mark.sumo
def test_wheel_init_makes_an_editable_scenario(wheel_venv: tuple[Path, dict[str, str]], tmp_path: Path):
    """`prebook-sumo init DIR` writes the config and net; in DIR, `run` runs that copy."""
    _venv, env = wheel_venv
    _sh(["prebook-sumo", "init", "proj"], tmp_path, env)
    proj = tmp_path / "proj"
    cfg = proj / "configs" / "demo.yaml"
    assert cfg.read_text() == DEMO_CONFIG.read_text()
    assert (proj / "sumo_net" / "demo" / "demo.net.xml").read_bytes() == DEMO_NET.read_bytes()
    cfg.write_text(cfg.read_text().replace("size: 20", "size: 7"))  # the copy is the user's to edit
    proc = _sh(["prebook-sumo", "run", "--quiet", "--set", "simulation.end=600"], proj, env)
    assert "PASSED" in proc.stdout
    resolved = (proj / "output" / "demo" / "config.resolved.yaml").read_text()
    assert re.search(r"\bsize: 7\b", resolved)
    again = subprocess.run(
        ["prebook-sumo", "init", "proj"], cwd=tmp_path, env=env, capture_output=True, text=True
    )
    assert again.returncode == 2 and "already exists" in again.stderr and "--force" in again.stderr
    assert "Traceback" not in again.stderr


def test_shipped_demo_writes_to_the_working_directory(tmp_path: Path, monkeypatch: pytest.MonkeyPatch):
    """Without ./configs/demo.yaml the shipped demo runs, with its outputs in ./output/demo."""
    monkeypatch.chdir(tmp_path)
    cfg = load_config()
    assert scenarios.is_shipped(Path(cfg.source))
    assert cfg.output.dir == tmp_path / "output" / "demo"
    assert cfg.network.net_file.read_bytes() == DEMO_NET.read_bytes()
    assert load_config(None, [f"output.dir={tmp_path / 'x'}"]).output.dir == tmp_path / "x"  # --set wins


def test_checkout_demo_is_the_shipped_one() -> None:
    """configs/demo.yaml and sumo_net/demo/ of the checkout are the shipped files (one copy)."""
    source = ROOT / "src" / "prebook_sumo" / "scenarios" / "demo"
    assert DEMO_CONFIG.resolve() == (source / "configs" / "demo.yaml").resolve()
    assert DEMO_NET.resolve() == (source / "sumo_net" / "demo" / "demo.net.xml").resolve()
    # the installed package (editable or not) ships exactly these files
    assert scenarios.demo_config().read_bytes() == DEMO_CONFIG.read_bytes()
    assert (
        scenarios.scenario_dir() / "sumo_net" / "demo" / "demo.net.xml"
    ).read_bytes() == DEMO_NET.read_bytes()
    assert not scenarios.is_shipped(DEMO_CONFIG)  # the checkout's config writes to the checkout
    assert load_config(DEMO_CONFIG).output.dir == ROOT / "output" / "demo"


def test_init_refuses_to_overwrite(tmp_path: Path) -> None:
    """A second init keeps the user's edits unless forced."""
    (cfg, _net) = scenarios.init_scenario(tmp_path)
    cfg.write_text("# mine\n")
    with pytest.raises(ConfigError, match=r"already exists.*--force"):
        scenarios.init_scenario(tmp_path)
    assert cfg.read_text() == "# mine\n"
    scenarios.init_scenario(tmp_path, force=True)
    assert cfg.read_text() == DEMO_CONFIG.read_text()


def test_calibration_cache_falls_back_to_the_user_cache(tmp_path: Path, monkeypatch: pytest.MonkeyPatch):
    """Where the net's folder cannot be written, the calibration is cached (and found) in the user's cache."""
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "cache"))
    blocked = tmp_path / "blocked"
    blocked.write_text("a file, not a folder")
    files = _cache_files(blocked / "x.net.xml", "k" * 64)
    assert files[1].is_relative_to(tmp_path / "cache" / "prebook-sumo")
    cal = SpeedCalibration((1.0,), (0.8,), (1.0,))
    _write_cache(files, "k" * 64, cal)
    assert not files[0].exists() and files[1].is_file()
    assert _read_cache(files[1], "k" * 64) == cal
    assert _read_cache(files[1], "other key") is None


def test_calibration_cache_keeps_every_key(tmp_path: Path):
    """Two configs on one net (different factors, so different keys) both stay cached: the
    second does not evict the first (which made every other run probe SUMO again)."""
    files = _cache_files(tmp_path / "x.net.xml", "a" * 64)
    hourly, constant = (
        SpeedCalibration((1.6, 3.3), (0.9, 0.4), (1.0, 1.0)),
        SpeedCalibration((2.53,), (0.5,), (1.0,)),
    )
    _write_cache(files, "a" * 64, hourly)
    _write_cache(files, "b" * 64, constant)
    assert _read_cache(files[0], "a" * 64) == hourly
    assert _read_cache(files[0], "b" * 64) == constant
    assert _read_cache(files[0], "c" * 64) is None
    old_reader = json.loads(files[0].read_text())  # what versions before every key read
    assert old_reader["key"] == "b" * 64 and old_reader["calibration"]["speed_factors"] == [0.5]


def test_calibration_cache_reads_the_one_key_layout(tmp_path: Path):
    """Cache files written before every key was kept are still read (and extended)."""
    file = tmp_path / "x.net.calibration.json"
    old = {"factors": [2.0], "speed_factors": [0.6], "median_ratio_after": [1.0]}
    file.write_text(json.dumps({"key": "a" * 64, "calibration": old}))
    assert _read_cache(file, "a" * 64) == SpeedCalibration((2.0,), (0.6,), (1.0,))
    _write_cache((file,), "b" * 64, SpeedCalibration((3.0,), (0.4,), (1.0,)))
    assert _read_cache(file, "a" * 64) == SpeedCalibration((2.0,), (0.6,), (1.0,))
    assert _read_cache(file, "b" * 64) == SpeedCalibration((3.0,), (0.4,), (1.0,))


def test_version_has_one_source() -> None:
    """The installed metadata, the package and the changelog's latest entry agree."""
    meta = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    assert "version" in meta["dynamic"] and "version" not in meta
    assert importlib.metadata.version("prebook-sumo") == prebook_sumo.__version__
    head = re.search(r"^## \[?(\d+\.\d+\.\d+[^\]\s]*)", (ROOT / "CHANGELOG.md").read_text(), re.M)
    assert head is not None and head.group(1) == prebook_sumo.__version__
    assert meta["license"] == "MIT" and "MIT License" in (ROOT / "LICENSE").read_text()
