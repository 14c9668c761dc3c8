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

``demo_pb25`` had a second copy, ``demo_pb25_machine_b``: on AMD EPYC machines (no AVX-512)
the same code gave another day than on the earlier machines that made the first copy, for a
reason never found; and on loaded machines a third day appeared, because FBO's first window
(2,409 bundles, 82,730 edges) needed ~330 s of CPU to prove its optimum and its wall-clock
limit cut it. Both copies were replaced when FBO's HiGHS solve got its objective scaled
(issue 13, :func:`prebook_sumo.planning.highs.scale_objective`): that window now proves
the same optimal objective (-559,909.7386 EUR, equal to 1e-8 EUR) in ~29 s, but HiGHS's
other path ends in another of its equal-cost optima, so the plan and the day differ (the
same 56 pre-bookings accepted, the same 2 refused). The new copy is the same with another
``PYTHONHASHSEED`` and beside a busy process. ``ALTERNATES`` stays for a machine that
makes another day again. The case's FBO limit stays 3,600 s, and the test first checks
that no solver stopped at its limit (``wall_seconds.suboptimal_batches`` and
``suboptimal_offline_windows`` in ``kpis.json``), so a machine too slow for the case says
so instead of showing another day.

Both copies were regenerated when a vehicle braking for its own stop got planned from that
stop instead of from its braking point beyond it (issue 13,
:func:`prebook_sumo.simulation.commands.divertible_state`; ``tests/test_divertible_state.py``):
a change of decisions on purpose (the demo: 229 served instead of 230, the ETA error's
absolute p90 10.3 % -> 8.1 %; ``demo_pb25``: the same 228 served).
``demo`` was regenerated once more when the online ILP's HiGHS solve dropped presolve and
the root's analytic centre (issue 13; the same optimal objective in every batch, 55 % less
ILP time on the demo at 50 % pre-booked): two batches chose another of their equal-cost
optima, so three stops' plan times and planned arrivals differ (the same stops, arrivals
and served; ``demo_pb25`` kept its decisions).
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
    # FBO's first window needed minutes of CPU to prove its optimum before its objective
    # was scaled (~30 s now); 3,600 s holds at a small part of a core.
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
ALTERNATES: dict[str, tuple[str, ...]] = {}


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


def test_demo_with_the_python_search_equals_the_golden_copy(tmp_path: Path):
    """The pure-Python reference search (``operator.alonso_mora.kernel: python``) runs the
    demo to the same requests, stops and KPIs as the compiled default: the golden copy."""
    cfg = load_config(DEMO_CONFIG, ["output.progress=false", "operator.alonso_mora.kernel=python"])
    run(cfg, tmp_path / "python", progress=False)
    assert _equals_copy(tmp_path / "python", GOLDEN / "demo") == []
