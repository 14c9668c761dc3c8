"""`prebook-sumo compare`: the side-by-side table and chart of run folders."""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import pandas as pd
import pytest

from prebook_sumo.baseline import run_baseline
from prebook_sumo.config import load_config
from prebook_sumo.errors import PrebookSumoError
from prebook_sumo.results.compare import COLUMNS, compare_row, to_markdown, write_comparison
from prebook_sumo.simulation.loop import run

from conftest import DEMO_CONFIG

pytestmark = pytest.mark.sumo

SHORT = ["simulation.end=300", "output.progress=false"]


@pytest.fixture(scope="module")
def two_runs(tmp_path_factory) -> tuple[Path, Path]:
    """A short run of our operator and one of SUMO's greedyShared on the same scenario."""
    ours = tmp_path_factory.mktemp("ours")
    sumo = tmp_path_factory.mktemp("sumo")
    run(load_config(DEMO_CONFIG, [*SHORT, "operator.online=insertion"]), ours, progress=False)
    run_baseline(load_config(DEMO_CONFIG, SHORT), "greedyShared", sumo, progress=False)
    return ours, sumo


def test_table_has_one_row_per_run_with_labels(two_runs, tmp_path: Path):
    """The table names each operator and carries the KPIs of each folder's kpis.json."""
    ours, sumo = two_runs
    table, files = write_comparison([ours, sumo], tmp_path)
    assert list(table.columns) == list(COLUMNS)
    assert list(table["operator"]) == ["ours:insertion", "sumo:greedyShared"]
    for row, folder in zip(table.to_dict("records"), (ours, sumo), strict=True):
        k = json.loads((folder / "kpis.json").read_text())
        assert row["fleet_km"] == pytest.approx(k["fleet_km"]["total"])
        assert row["requests"] == k["requests"]
        assert row["served_on_demand"] == f"{k['by_kind']['on_demand']['served']}/{k['requests']}"
        assert row["audit"] == "passed"
    assert len(pd.read_csv(files["csv"])) == 2
    md = files["md"].read_text().splitlines()
    assert len(md) == 4 and md[0].startswith("| run | operator")


def test_chart_is_a_png(two_runs, tmp_path: Path):
    """The bar chart is written as a non-trivial PNG file."""
    _, files = write_comparison(list(two_runs), tmp_path)
    data = files["png"].read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 10_000


def test_failed_audit_shows_in_the_table(two_runs, tmp_path: Path):
    """A folder whose outputs fail the audit is marked failed, with the count."""
    src = two_runs[1]
    bad = tmp_path / "bad"
    bad.mkdir()
    for f in src.iterdir():
        if f.is_file():
            (bad / f.name).write_bytes(f.read_bytes())
    req = pd.read_csv(bad / "requests.csv", dtype={"vehicle": str})
    i = req.index[req["status"] == "served"][0]
    req.loc[i, "vehicle"] = "v999"  # not the vehicle that carried the customer
    req.to_csv(bad / "requests.csv", index=False)
    assert compare_row(bad)["audit"].startswith("failed (")


def test_not_a_run_folder_is_a_user_error(tmp_path: Path):
    """A folder without kpis.json is refused with a message naming it."""
    with pytest.raises(PrebookSumoError, match=r"kpis\.json"):
        compare_row(tmp_path)


def test_markdown_rounds_numbers():
    """Markdown cells are rounded for reading; missing values are blank."""
    table = pd.DataFrame([{"a": 0.123456, "b": 1234.5678, "c": None}])
    assert to_markdown(table).splitlines()[2] == "| 0.123 | 1234.6 |  |"


def test_cli_compare(two_runs, tmp_path: Path, capsys):
    """`prebook-sumo compare` prints the table and writes the three files."""
    from prebook_sumo.cli.baseline import register

    parser = argparse.ArgumentParser()
    register(parser.add_subparsers(dest="command", required=True))
    args = parser.parse_args(["compare", *map(str, two_runs), "--output", str(tmp_path)])
    assert args.func(args) == 0
    assert "sumo:greedyShared" in capsys.readouterr().out
    assert {p.name for p in tmp_path.iterdir()} >= {"compare.csv", "compare.md", "compare.png"}
