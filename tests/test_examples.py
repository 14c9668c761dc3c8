"""The examples run as they are (the quickstart notebook, as a script)."""

from __future__ import annotations

import runpy
from pathlib import Path

import pytest

from conftest import ROOT

pytestmark = pytest.mark.sumo


def test_quickstart_notebook_runs(tmp_path: Path, monkeypatch):
    """examples/quickstart.py (a jupytext notebook) runs from the repository root and
    leaves both run folders."""
    monkeypatch.chdir(ROOT)
    monkeypatch.setenv("QUICKSTART_OUTPUT", str(tmp_path))
    ns = runpy.run_path(str(ROOT / "examples" / "quickstart.py"), run_name="__main__")
    assert ns["result"].kpis["served"] > 0
    assert set(ns["fleet"]["phase"]) <= {"driving", "serving", "early", "holding", "idle"}
    for run in ("stepwise", "one_call"):
        assert (tmp_path / run / "kpis.json").is_file()
