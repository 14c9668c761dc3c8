"""Two processes with different string hashing (``PYTHONHASHSEED``) write the same run.

Python randomizes the hash of strings per process, so the order of a set of request ids
differs between two runs of the same config. Nothing the run writes may follow that order.
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

from conftest import ROOT

FILES = ("requests.csv", "vehicle_stops.csv", "request_log.csv")


def _run(out: Path, hash_seed: str) -> None:
    env = {**os.environ, "PYTHONHASHSEED": hash_seed}
    argv = [
        sys.executable, "-m", "prebook_sumo", "run", "--quiet", "--no-report", "--no-audit",
        "--output", str(out), "--set", "simulation.end=900", "--set", "demand.prebooking_share=0.25",
    ]  # fmt: skip
    done = subprocess.run(argv, cwd=ROOT, env=env, capture_output=True, text=True, timeout=900)
    assert done.returncode == 0, done.stderr[-2000:]


@pytest.mark.sumo
def test_outputs_do_not_depend_on_string_hashing(tmp_path: Path) -> None:
    _run(tmp_path / "a", "1")
    _run(tmp_path / "b", "2")
    for name in FILES:
        assert (tmp_path / "a" / name).read_bytes() == (tmp_path / "b" / name).read_bytes(), name
