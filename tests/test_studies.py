"""Studies: study-file validation, sweeps (local processes and Ray), resumability, failure
isolation, the study table, figures and the report."""

from __future__ import annotations

import json
import os
from collections.abc import Iterator, Sequence
from pathlib import Path

import pandas as pd
import pytest
import yaml

from prebook_sumo.errors import ConfigError
from prebook_sumo.studies import figures
from prebook_sumo.studies.engine import LocalEngine, RayEngine
from prebook_sumo.studies.report import make_report
from prebook_sumo.studies.sweep import (
    ERROR_FILE,
    RunOutcome,
    RunStatus,
    RunTask,
    expected_runs,
    is_complete,
    load_study,
    plan_runs,
    sweep,
)
from prebook_sumo.studies.table import gather, write_table

from conftest import DEMO_CONFIG, ROOT

FAST = {"simulation.end": 900, "operator.online": "insertion", "simulation.drain": 900}


def _study(tmp: Path, grid: dict, seeds: list[int], *, fixed: dict | None = None, **extra: object) -> Path:
    data = {
        "name": "t",
        "base": str(DEMO_CONFIG),
        "output": str(tmp / "out"),
        "set": {**FAST, **(fixed or {})},
        "grid": grid,
        "seeds": seeds,
        **extra,
    }
    path = tmp / "study.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    return path


def _never(tasks: Sequence[RunTask]) -> Iterator[RunOutcome]:
    raise AssertionError("no run may start")
    yield  # pragma: no cover


# -- validation (no SUMO) --------------------------------------------------------------------


@pytest.mark.parametrize(
    ("change", "message"),
    [
        ({"grids": {"fleet.size": [5]}}, "unknown key 'grids'"),
        ({"grid": {}}, "non-empty mapping"),
        ({"grid": {"fleet.size": []}}, "non-empty list"),
        ({"grid": {"fleet.size": 5}}, "non-empty list"),
        ({"grid": {"simulation.seed": [1, 2]}}, "seeds"),
        ({"grid": {"fleet.size": [5, 5]}}, "twice"),
        ({"seeds": []}, "seeds must be a non-empty list"),
        ({"seeds": [1, "x"]}, "not a whole number"),
        ({"base": "nowhere.yaml"}, "does not exist"),
        ({"grid": {"fleet": [5]}}, "not a dotted config key"),
    ],
)
def test_study_file_is_validated_strictly(tmp_path: Path, change: dict, message: str) -> None:
    """Unknown keys, empty grids, reserved keys and bad seeds are refused at load."""
    data = {"base": str(DEMO_CONFIG), "grid": {"fleet.size": [5]}, "seeds": [1]}
    data.update(change)
    path = tmp_path / "s.yaml"
    path.write_text(yaml.safe_dump(data))
    with pytest.raises(ConfigError, match=message):
        load_study(path)


@pytest.mark.parametrize(
    ("grid", "message"),
    [({"fleet.sizes": [5, 10]}, "unknown key"), ({"fleet.size": [5, 0]}, "out of range")],
)
def test_every_grid_point_is_validated_before_any_run(tmp_path: Path, grid: dict, message: str) -> None:
    """A key or value the scenario loader rejects fails the sweep before a run starts."""
    spec = load_study(_study(tmp_path, grid, [1]))
    with pytest.raises(ConfigError, match=message):
        sweep(spec, _never, progress=False)
    assert not (tmp_path / "out" / "runs").exists()


def test_run_names_are_stable_and_unique(tmp_path: Path) -> None:
    """Run folders are named from grid values and seed, in grid order; one per run."""
    spec = load_study(
        _study(tmp_path, {"fleet.size": [5, 10], "operator.repositioning": [False, True]}, [1, 2])
    )
    tasks = plan_runs(spec)
    assert spec.n_runs == len(tasks) == 8
    assert len({t.run_dir for t in tasks}) == 8
    assert tasks[0].name == "size=5__repositioning=false__seed=1"
    assert "simulation.seed=2" in tasks[1].overrides
    assert [t.name for t in plan_runs(spec)] == [t.name for t in tasks]


HORIZONS = {"operator.t_short": [360, 540, 720], "operator.t_rev": [360, 540, 720]}


def test_require_keeps_only_the_grid_points_that_meet_it(tmp_path: Path) -> None:
    """``require`` drops the horizon pairs the config refuses (T_rev < T_short) from the
    study: not planned, not counted, not missing in the report; without it the sweep
    refuses the grid before any run."""
    with pytest.raises(ConfigError, match="must be >="):
        sweep(load_study(_study(tmp_path, HORIZONS, [1])), _never, progress=False)
    spec = load_study(_study(tmp_path, HORIZONS, [1, 2], require=["operator.t_rev >= operator.t_short"]))
    tasks = plan_runs(spec)
    pairs = [(dict(t.point)["operator.t_short"], dict(t.point)["operator.t_rev"]) for t in tasks]
    assert spec.n_runs == len(tasks) == 12  # 6 pairs x 2 seeds
    assert sorted(set(pairs)) == [(s, r) for s in (360, 540, 720) for r in (360, 540, 720) if r >= s]
    names = expected_runs(
        {k: list(v) for k, v in HORIZONS.items()}, [1, 2], [str(r) for r in spec.require], dict(spec.fixed)
    )
    assert names == [t.name for t in tasks]
    fixed_rule = load_study(
        _study(tmp_path, {"fleet.size": [5, 10, 20]}, [1], require=["fleet.size < 15", "fleet.size != 5"])
    )
    assert [dict(t.point)["fleet.size"] for t in plan_runs(fixed_rule)] == [10]


@pytest.mark.parametrize(
    ("require", "message"),
    [
        (["operator.t_rev => operator.t_short"], "must be 'KEY OP KEY'"),
        (["operator.t_rev >= operator.t_long"], "operator.t_long .* is not a key of grid or set"),
        (["operator.t_rev < 100"], "no grid point meets require"),
        ("operator.t_rev >= operator.t_short", "must be a list"),
    ],
)
def test_a_bad_require_is_refused_at_load(tmp_path: Path, require: object, message: str) -> None:
    with pytest.raises(ConfigError, match=message):
        load_study(_study(tmp_path, HORIZONS, [1], require=require))


# -- figures and report on a synthetic table (no SUMO) ------------------------------------


def _fake_table(fleets: list[int], repos: list[bool] | None) -> pd.DataFrame:
    rows = []
    for f in fleets:
        for r in repos or [None]:
            for share in (0.0, 0.5):
                for seed in (1, 2):
                    row = {
                        "run": f"{f}{r}{share}{seed}",
                        "status": "done",
                        "seed": seed,
                        "prebooking_share": share,
                        "fleet_size": f,
                        "objective_eur": -share - seed,
                        "break_even_fare_eur_per_km": 1 + share,
                    }
                    if r is not None:
                        row["repositioning"] = r
                    for col in (
                        "served_on_demand",
                        "served_prebooked",
                        "rejected_on_demand",
                        "rejected_prebooked",
                        "fleet_km_total",
                        "fleet_km_empty",
                        "relative_saved_distance",
                        "wait_mean_s_on_demand",
                        "wait_mean_s_prebooked",
                        "detour_mean_on_demand",
                        "detour_mean_prebooked",
                    ):
                        row[col] = 10 * share + seed
                    rows.append(row)
    return pd.DataFrame(rows)


@pytest.mark.parametrize(("fleets", "repos"), [([5, 10], [False, True]), ([5], None)])
def test_figures_degrade_when_a_dimension_is_absent(
    tmp_path: Path, fleets: list[int], repos: list | None
) -> None:
    """Every study figure of a share grid is drawn with or without fleet/repositioning
    dimensions (the horizon figure only for a grid of both horizons)."""
    paths = figures.study_figures(_fake_table(fleets, repos), tmp_path)
    assert [p.name for p in paths] == [name for name, _ in figures.STUDY_FIGURES if name != "horizons.png"]
    assert all(p.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" for p in paths)
    assert figures.group_columns(_fake_table(fleets, repos)) == (
        ["fleet_size", "repositioning"] if repos else []
    )


def test_horizon_figure_of_a_horizon_grid(tmp_path: Path) -> None:
    """A T_short x T_rev grid (pairs with T_rev >= T_short, two seeds) gets the horizon
    heat maps, the means over the seeds in their cells; a grid without them does not."""
    rows = [
        {
            "run": f"{s}-{r}-{seed}",
            "status": "done",
            "seed": seed,
            "prebooking_share": 0.25,
            "operator.t_short": s,
            "operator.t_rev": r,
            "objective_eur": -1000.0 * (s + r) - seed,
            "operator_seconds": 10.0 + seed,
            "service_rate_on_demand": 0.9,
        }
        for s in (360, 540)
        for r in (360, 540)
        if r >= s
        for seed in (1, 2)
    ]
    path = figures.horizons(pd.DataFrame(rows), tmp_path / "horizons.png")
    assert path is not None and path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert figures.horizons(_fake_table([5], None), tmp_path / "none.png") is None


def test_horizon_means_leave_out_a_request_set_still_being_filled_in() -> None:
    """Set 3 has only one of the three cells: the means are those of sets 1 and 2, so no
    cell is a mean of other sets than its neighbours'."""
    rows = [
        {"seed": seed, "operator.t_short": s, "operator.t_rev": r}
        for seed in (1, 2, 3)
        for s in (360, 540)
        for r in (360, 540)
        if r >= s and (seed < 3 or s == r == 360)
    ]
    table = pd.DataFrame(rows)
    kept, sets = figures._complete_sets(table, ["operator.t_short", "operator.t_rev"])
    assert sets == [1, 2] and sorted(kept["seed"].unique()) == [1, 2] and len(kept) == 6
    alone = table[table["seed"] == 3]
    assert figures._complete_sets(alone, ["operator.t_short", "operator.t_rev"])[1] == [3]


def test_figures_without_completed_runs_are_skipped(tmp_path: Path) -> None:
    """A table of failed runs gives no figures instead of an error."""
    t = pd.DataFrame([{"run": "a", "status": "failed", "prebooking_share": 0.0}])
    assert figures.study_figures(t, tmp_path) == []


def test_csv_hooks_draw_or_skip(tmp_path: Path) -> None:
    """The hooks for other tools' tables draw when the CSV has the columns, else skip."""
    csv = tmp_path / "h.csv"
    pd.DataFrame({"t_short": [0, 0, 600, 600], "t_rev": [0, 600, 0, 600], "obj": [1, 2, 3, 4]}).to_csv(csv)
    assert figures.heatmap_from_csv(csv, "t_short", "t_rev", "obj", tmp_path / "h.png") is not None
    assert figures.scatter_from_csv(csv, "t_short", "obj", tmp_path / "s.png", hue="t_rev") is not None
    assert figures.heatmap_from_csv(csv, "t_short", "nope", "obj", tmp_path / "x.png") is None
    assert figures.scatter_from_csv(tmp_path / "absent.csv", "a", "b", tmp_path / "y.png") is None


def test_report_of_a_folder_without_runs_is_a_user_error(tmp_path: Path) -> None:
    """`report` on a folder that is not a study says so."""
    with pytest.raises(ConfigError, match="not a study folder"):
        make_report(tmp_path)


def test_a_sweep_never_clears_a_run_folder_a_live_process_writes_into(tmp_path: Path) -> None:
    """A worker left running by a sweep killed hard still marks its folder running: a second
    sweep refuses with one line (exit 2 from the CLI), and a worker that finds the folder
    taken returns a failure without clearing it."""
    import socket
    import subprocess
    import sys

    from prebook_sumo.cli.main import main
    from prebook_sumo.errors import RunFolderError
    from prebook_sumo.studies.sweep import execute_task

    study = _study(tmp_path, {"fleet.size": [5, 10]}, [1])
    task = plan_runs(load_study(study))[1]
    live = subprocess.Popen([sys.executable, "-c", "import time; time.sleep(120)"])
    try:
        task.run_dir.mkdir(parents=True)
        marker = {"status": "running", "pid": live.pid, "host": socket.gethostname()}
        (task.run_dir / "run.json").write_text(json.dumps(marker))
        (task.run_dir / "requests.csv").write_text("id\n")
        with pytest.raises(RunFolderError, match=rf"process {live.pid}, which still runs .*1 run folder"):
            sweep(load_study(study), _never, progress=False)
        assert main(["sweep", str(study), "--quiet"]) == 2
        outcome = execute_task(task)
        assert outcome.status is RunStatus.FAILED and "in use by process" in (outcome.error or "")
        assert (task.run_dir / "requests.csv").is_file()
    finally:
        live.kill()
        live.wait()


# -- real sweeps (SUMO in worker processes) ---------------------------------------------------


GRID_4 = {"fleet.size": [5, 10]}
SEEDS_2 = [1, 2]


@pytest.fixture(scope="module")
def local_study(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, object]:
    tmp = tmp_path_factory.mktemp("local")
    spec = load_study(_study(tmp, GRID_4, SEEDS_2))
    return tmp, sweep(spec, LocalEngine(workers=2), progress=False)


def _check_four_runs(out: Path) -> pd.DataFrame:
    table = write_table(out).runs
    assert len(table) == 4 and (table["status"] == "done").all()
    assert sorted(zip(table["fleet.size"], table["seed"], strict=True)) == [(5, 1), (5, 2), (10, 1), (10, 2)]
    assert (table["fleet_size"] == table["fleet.size"]).all()
    assert (table["served"] > 0).all() and (table["fleet_km_total"] > 0).all()
    assert table["break_even_fare_eur_per_km"].notna().all()
    assert (table["served_on_demand"] + table["served_prebooked"] == table["served"]).all()
    # the seed reaches the simulation: different seeds give different demand
    assert table.groupby("fleet.size")["requests"].nunique().max() == 2
    assert pd.read_parquet(out / "study_table.parquet").shape == table.shape
    return table


@pytest.mark.sumo
def test_local_sweep_runs_every_grid_point(local_study: tuple[Path, object]) -> None:
    """A 4-run sweep in local worker processes fills the study table."""
    tmp, result = local_study
    assert [o.status for o in result.outcomes] == [RunStatus.DONE] * 4
    _check_four_runs(tmp / "out")


@pytest.mark.sumo
def test_report_embeds_table_figures_and_versions(local_study: tuple[Path, object]) -> None:
    """report.html holds the runs, the figures (base64), extra/ PNGs and the versions."""
    tmp, _ = local_study
    out = tmp / "out"
    (out / "extra").mkdir(exist_ok=True)
    figures.scatter_from_csv(_hook_csv(tmp), "a", "b", out / "extra" / "offline_scatter.png")
    report = make_report(out)
    page = report.path.read_text()
    assert report.done == 4 and len(report.figures) == 4
    assert page.count("data:image/png;base64,") == 5 and "offline_scatter.png" in page
    assert "size=10__seed=2" in page and "libsumo" in page and "ortools" in page
    assert "fleet.size" in page  # the grid
    assert "Mean over seeds" in page
    # each run wrote its own page, and the study page links all four
    assert page.count("/report.html'") == 4
    assert all((out / "runs" / name / "report.html").is_file() for name in table_runs(out))
    means = pd.read_csv(out / "study_table_mean.csv")
    assert list(means["fleet.size"]) == [5, 10] and (means["n_seeds"] == 2).all()


def table_runs(out: Path) -> list[str]:
    return list(write_table(out).runs["run"])


def _hook_csv(tmp: Path) -> Path:
    csv = tmp / "hook.csv"
    pd.DataFrame({"a": [1, 2], "b": [3, 4]}).to_csv(csv, index=False)
    return csv


@pytest.mark.sumo
def test_completed_runs_are_skipped_on_rerun(local_study: tuple[Path, object]) -> None:
    """A re-run skips complete runs and redoes only an interrupted one."""
    tmp, _ = local_study
    spec = load_study(tmp / "study.yaml")
    tasks = plan_runs(spec)
    again = sweep(spec, _never, progress=False)
    assert [o.status for o in again.outcomes] == [RunStatus.SKIPPED] * 4
    victim = tasks[2].run_dir / "kpis.json"
    kpis = json.loads(victim.read_text())
    victim.write_text(json.dumps({**kpis, "interrupted": True}))
    assert not is_complete(tasks[2].run_dir)
    stamp = {t.name: (t.run_dir / "kpis.json").stat().st_mtime_ns for t in tasks}
    third = sweep(spec, LocalEngine(workers=1), progress=False)
    assert [o.status for o in third.outcomes] == [RunStatus.SKIPPED] * 2 + [RunStatus.DONE] + [
        RunStatus.SKIPPED
    ]
    after = {t.name: (t.run_dir / "kpis.json").stat().st_mtime_ns for t in tasks}
    assert [after[t.name] == stamp[t.name] for t in tasks] == [True, True, False, True]
    assert is_complete(tasks[2].run_dir)


@pytest.mark.sumo
def test_a_failing_run_does_not_stop_the_others(tmp_path: Path) -> None:
    """A run that raises inside its worker is reported with its error; the others complete."""
    from prebook_sumo.cli.main import main

    bad = tmp_path / "bad_requests.csv"
    bad.write_text("id,kind\nr1,on_demand\n")  # exists (the loader is happy), unreadable at run time
    study = _study(tmp_path, {"demand.source": ["file", "synthetic"]}, [1], fixed={"demand.file": str(bad)})
    assert main(["sweep", str(study), "--workers", "2", "--quiet"]) == 1
    out = tmp_path / "out"
    table = gather(out).runs
    assert dict(zip(table["demand.source"], table["status"], strict=True)) == {
        "file": "failed",
        "synthetic": "done",
    }
    err = (out / "runs" / "source=file__seed=1" / ERROR_FILE).read_text()
    assert "DemandError" in err and "bad_requests.csv" in err
    assert "DemandError" in table.set_index("demand.source").loc["file", "error"]
    assert (out / "report.html").is_file() and (out / "study_table.parquet").is_file()


@pytest.mark.sumo
def test_ray_sweep_runs_every_grid_point(tmp_path: Path) -> None:
    """The same 4-run sweep as Ray tasks on a local Ray instance."""
    ray = pytest.importorskip("ray")
    ray.init(num_cpus=2, include_dashboard=False, log_to_driver=False)
    try:
        spec = load_study(_study(tmp_path, GRID_4, SEEDS_2))
        result = sweep(spec, RayEngine(), progress=False)
        assert ray.is_initialized()  # the engine leaves a Ray instance it did not start alone
    finally:
        ray.shutdown()
    assert [o.status for o in result.outcomes] == [RunStatus.DONE] * 4
    _check_four_runs(tmp_path / "out")


def _crash(task: RunTask) -> None:
    os._exit(3)  # a worker that dies without a word (as a segfault of SUMO would)


def test_a_crashed_worker_process_is_reported(tmp_path: Path) -> None:
    """A run whose process dies is a failed run with the exit code; the sweep goes on."""
    spec = load_study(_study(tmp_path, {"fleet.size": [5, 10]}, [1]))
    result = sweep(spec, LocalEngine(workers=2, target=_crash), progress=False)
    assert [o.status for o in result.outcomes] == [RunStatus.FAILED] * 2
    assert all("exited with code 3" in (o.error or "") for o in result.outcomes)
    for task in plan_runs(spec):
        assert "exited with code 3" in (task.run_dir / ERROR_FILE).read_text()
    table = gather(tmp_path / "out").runs
    assert list(table["status"]) == ["failed", "failed"] and table["error"].str.contains("code 3").all()


def test_studies_shipped_with_the_repository_are_valid() -> None:
    """configs/studies/*.yaml load; the demo study's runs validate (Manhattan needs its data)."""
    demo = load_study(ROOT / "configs" / "studies" / "demo_share.yaml")
    assert demo.n_runs == len(plan_runs(demo)) == 6
    share = load_study(ROOT / "configs" / "studies" / "prebooking_share.yaml")
    assert share.n_runs == 108
    assert [a.key for a in share.grid] == ["demand.prebooking_share", "fleet.size", "operator.repositioning"]
    assert share.grid[0].values == (0.0, 0.1, 0.25, 0.5, 0.75, 1.0)  # the seed's shares
    grid = load_study(ROOT / "configs" / "studies" / "seed_grid.yaml")
    assert grid.n_runs == 108 and grid.seed_keys == ("simulation.seed", "demand.seed")
    assert grid.results == ROOT / "results" / "seed_study"
    assert grid.grid[0].values == share.grid[0].values and len(grid.grid[1].values) == 3
    horizons = load_study(ROOT / "configs" / "studies" / "seed_horizons.yaml")
    # 15 horizon pairs (T_rev >= T_short) x the seed's 3 request sets
    assert horizons.n_runs == 45 and horizons.results == ROOT / "results" / "seed_horizons"
