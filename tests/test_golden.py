"""Behaviour is pinned: the demo run's outputs equal a golden copy made before the refactoring
of the loop and the speed work (issues 12 and 13).

``tests/golden/<case>/`` holds ``requests.csv``, ``vehicle_stops.csv`` and ``kpis.json`` of the
run. ``demo`` was pinned on commit fe9b3ea (before the refactoring and the speed work);
``demo_pb25`` was regenerated when FBO's default solver changed from CP-SAT to HiGHS (same model
and objective; CP-SAT stopped at its 30 s limit in 3 of 4 windows, so the old copy depended on
the machine's load), with solver limits that never bind. Both were regenerated when the random
streams were split by purpose (issue 17: the requests, the pre-booking split and the fleet's
start positions each from their own ``SeedSequence`` child; the start positions used to
continue the demand stream after the split, so they changed with the share): with the old
streams patched back in, the new code reproduced the old copies byte for byte, so the streams
are the only change. ``demo`` was regenerated once more for the online ILP's two-part solve
(issue 13): the same optimal objective in every batch (``tests/test_recorded_batches.py``
checks it), but in 4 of the demo's 70 batches a different one of several equal-cost optima
(``demo_pb25`` kept its decisions). ``demo_pb25`` then failed in some processes and not in
others: bundle growth broke ties between equally good insertions in the order of a set of
request ids, which follows Python's per-process string hashing; with that tie-break in the
candidates' order, two processes with different ``PYTHONHASHSEED`` both give this copy
(unchanged). The two tables must be byte-identical;
``kpis.json`` must be identical except for its wall-clock times. Regenerate a golden copy
only for a change that is meant to change decisions, and say so in the commit.

``demo_pb25`` has a second copy, ``demo_pb25_machine_b``: on the machines of a later session
(AMD EPYC, no AVX-512) the commit that made the first copy, aa685be, and every commit since give
this other day, the same in six runs (three commits, fresh and cached speed calibration,
numba's generic CPU target), while the first copy came from, and passed CI on, earlier
machines. Both are days the same code makes; which one depends on the machine, for a reason
not found yet (issue 13's note). A run must equal one of them byte for byte, tables and KPIs
of the same copy; a third day fails.

A third day was seen on loaded machines (a load of 6-9 on 2 cores): FBO's first window
(2,409 bundles, 82,730 edges) needs minutes of CPU to prove its optimum, and its 900 s
wall-clock limit then gave it ~150 s of CPU, so HiGHS returned its best plan so far (one
request fewer in that window) and the day went another way. The case's FBO limit is now
3,600 s, and the test first checks that no solver stopped at its limit
(``wall_seconds.suboptimal_batches`` and ``suboptimal_offline_windows`` in ``kpis.json``), so
a machine too slow for the case says so instead of showing a third day.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from prebook_sumo.config import load_config
from prebook_sumo.simulation.loop import run

from conftest import DEMO_CONFIG, ROOT

pytestmark = pytest.mark.sumo

GOLDEN = ROOT / "tests" / "golden"
CASES = {
    "demo": [],
    # solver limits far above what the solvers need: the decisions must not depend on the
    # machine's speed (with the default 10 s / 30 s limits a loaded machine cut solves short).
    # FBO's first window needs minutes of CPU to prove its optimum (~380 s on a quiet
    # machine); at a load of 6-9 a 900 s wall-clock limit gave it ~150 s and cut it, which
    # was the "third day" seen on loaded machines. 3,600 s holds at a sixth of a core.
    "demo_pb25": [
        "demand.prebooking_share=0.25",
        "operator.fbo.time_limit=3600",
        "operator.alonso_mora.time_limit=900",
    ],
}


def _kpis_without_wall_times(path: Path) -> dict:
    kpis = json.loads(path.read_text())
    kpis.pop("wall_seconds", None)
    return kpis


# cases whose day depends on the machine (see the module docstring): the other copies
ALTERNATES = {"demo_pb25": ("demo_pb25_machine_b",)}


def _equals_copy(run_dir: Path, golden: Path) -> list[str]:
    """The files of ``run_dir`` that differ from the golden copy ``golden``."""
    bad = [
        name
        for name in ("requests.csv", "vehicle_stops.csv")
        if (run_dir / name).read_bytes() != (golden / name).read_bytes()
    ]
    if _kpis_without_wall_times(run_dir / "kpis.json") != _kpis_without_wall_times(golden / "kpis.json"):
        bad.append("kpis.json")
    return bad


@pytest.mark.parametrize("case", sorted(CASES))
def test_demo_outputs_equal_golden_copy(tmp_path: Path, case: str):
    """The demo run writes the same requests, stops and KPIs as the golden copy (or, for
    a case in ``ALTERNATES``, as one of its copies)."""
    cfg = load_config(DEMO_CONFIG, ["output.progress=false", *CASES[case]])
    run(cfg, tmp_path / case, progress=False)
    wall = json.loads((tmp_path / case / "kpis.json").read_text())["wall_seconds"]
    cut = wall["suboptimal_batches"], wall["suboptimal_offline_windows"]
    assert cut == (0, 0), (
        f"a solver stopped at its wall-clock time limit ({cut[0]} online batches, {cut[1]} FBO "
        "windows): the machine was too slow or too loaded for this case to be deterministic"
    )
    diffs = {name: _equals_copy(tmp_path / case, GOLDEN / name) for name in (case, *ALTERNATES.get(case, ()))}
    assert any(not bad for bad in diffs.values()), f"differs from every golden copy: {diffs}"
