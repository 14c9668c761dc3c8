"""The seed study's findings side by side with ours: one row per finding, a verdict each.

Every finding of the seed (Engelhardt, Dandl, Bogenberger: pre-booking and on-demand
ride-pooling in Manhattan) is written as a comparison of two cells of the study grid: a
metric in cell ``a`` against the same (or another) metric in cell ``b``, and the direction
the seed found (``b`` above or below ``a``). :func:`findings_table` is a pure function of the
study table (one row per run, :mod:`prebook_sumo.studies.table`): per request set (seed) it
takes the difference ``b - a``, and gives

* ``ours``: the mean of ``a`` and of ``b`` over the request sets, and the spread of the
  difference (min to max over the request sets);
* ``verdict``: ``reproduced`` (every request set goes the seed's way), ``opposite`` (every
  one goes the other way), ``not reproduced`` (they disagree among themselves, or show no
  change), ``missing cells`` (no request set has both cells yet, e.g. a grid still running
  or a dimension the study does not vary; ``note`` lists the missing cells). A verdict
  drawn from fewer request sets than expected says so (``2 of 3``).

The cells are fixed at the grid's middle fleet (the N90 fleet: the fleets are 0.75, 1 and
1.25 x N90) and at the FBO offline planner, unless a finding says otherwise. The seed's
values and directions are transcribed from its paper (abstract: FBO beats insertion in
solution quality and run time; pre-booking serves more customers, pools better, and
shortens waits and detours) and from the study's summary in the project's issue tracker;
they are data (:data:`SEED_FINDINGS`), so a correction is one line.
"""

from __future__ import annotations

import enum
import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import pandas as pd

MID_FLEET = "N90"
"""Placeholder for the middle fleet size of the grid in a cell condition."""


class Direction(enum.Enum):
    UP = "b > a"
    DOWN = "b < a"


@dataclass(frozen=True)
class SeedFinding:
    """One finding: ``metric`` in cell ``a`` vs ``metric_b`` (default: the same) in cell ``b``.

    A cell is a mapping of study-table columns to values (``fleet_size`` may be
    :data:`MID_FLEET`); columns not given take :data:`BASE_CELL`.
    """

    name: str
    seed: str  # the seed's value or direction, as the report shows it
    metric: str
    a: Mapping[str, Any]
    b: Mapping[str, Any]
    expect: Direction
    metric_b: str | None = None
    cells: str = ""  # the two cells in words
    hint: str = ""  # where to look when a grid does not have the cells
    offline: bool = False  # judged on the offline study's plans when the report has them

    def cell(self, which: str) -> dict[str, Any]:
        return {**BASE_CELL, **(self.a if which == "a" else self.b)}


BASE_CELL: Mapping[str, Any] = {"fleet_size": MID_FLEET, "prebooking_method": "fbo"}

_OFFLINE_HINT = (
    "a grid without operator.prebooking: [insertion, fbo] has no I cells; the offline study "
    "(tools/offline_study.py, Fig. off_sol) compares the planners"
)
OFFLINE_PLANNERS: Mapping[str, str] = {"I(25)": "insertion", "FBO(20,2)": "fbo"}
"""The offline study's planners that stand for the grid's two methods: the seed's defaults."""
_NO_REPO = {"repositioning": False}
_REPO = {"repositioning": True}

SEED_FINDINGS: tuple[SeedFinding, ...] = (
    SeedFinding(
        "FBO vs I: objective",
        "FBO better (lower cost) than insertion",
        "objective_eur",
        {"prebooking_method": "insertion", "prebooking_share": 0.5, **_NO_REPO},
        {"prebooking_method": "fbo", "prebooking_share": 0.5, **_NO_REPO},
        Direction.DOWN,
        cells="I → FBO, 50 % pre-booked, no repositioning",
        hint=_OFFLINE_HINT,
        offline=True,
    ),
    SeedFinding(
        "FBO vs I: computation time",
        "FBO faster than insertion",
        "operator_seconds",
        {"prebooking_method": "insertion", "prebooking_share": 0.5, **_NO_REPO},
        {"prebooking_method": "fbo", "prebooking_share": 0.5, **_NO_REPO},
        Direction.DOWN,
        cells="I → FBO, 50 % pre-booked, no repositioning",
        hint=_OFFLINE_HINT,
        offline=True,
    ),
    SeedFinding(
        "objective vs share up to 50 %",
        "improves (falls) with the share",
        "objective_eur",
        {"prebooking_share": 0.0, **_NO_REPO},
        {"prebooking_share": 0.5, **_NO_REPO},
        Direction.DOWN,
        cells="0 → 50 %, no repositioning",
    ),
    SeedFinding(
        "objective vs share above 50 % (to 75 %)",
        "worsens (rises) again above 50 %",
        "objective_eur",
        {"prebooking_share": 0.5, **_NO_REPO},
        {"prebooking_share": 0.75, **_NO_REPO},
        Direction.UP,
        cells="50 → 75 %, no repositioning",
    ),
    SeedFinding(
        "objective vs share above 50 %",
        "worsens (rises) again above 50 %",
        "objective_eur",
        {"prebooking_share": 0.5, **_NO_REPO},
        {"prebooking_share": 1.0, **_NO_REPO},
        Direction.UP,
        cells="50 → 100 %, no repositioning",
    ),
    SeedFinding(
        "break-even fare vs share up to 50 %",
        "falls with the share",
        "break_even_fare_eur_per_km",
        {"prebooking_share": 0.0, **_NO_REPO},
        {"prebooking_share": 0.5, **_NO_REPO},
        Direction.DOWN,
        cells="0 → 50 %, no repositioning",
    ),
    SeedFinding(
        "break-even fare vs share above 50 % (to 75 %)",
        "rises again above 50 %",
        "break_even_fare_eur_per_km",
        {"prebooking_share": 0.5, **_NO_REPO},
        {"prebooking_share": 0.75, **_NO_REPO},
        Direction.UP,
        cells="50 → 75 %, no repositioning",
    ),
    SeedFinding(
        "break-even fare vs share above 50 %",
        "rises again above 50 %",
        "break_even_fare_eur_per_km",
        {"prebooking_share": 0.5, **_NO_REPO},
        {"prebooking_share": 1.0, **_NO_REPO},
        Direction.UP,
        cells="50 → 100 %, no repositioning",
    ),
    SeedFinding(
        "break-even fare: base → repositioning + 50 % pre-booked",
        "33.9 → 31.4 ct/km (200 vehicles)",
        "break_even_fare_eur_per_km",
        {"prebooking_share": 0.0, **_NO_REPO},
        {"prebooking_share": 0.5, **_REPO},
        Direction.DOWN,
        cells="0 %, no repositioning → 50 %, repositioning",
    ),
    SeedFinding(
        "pre-booking cannot replace repositioning",
        "repositioning still improves the objective at 50 % pre-booked",
        "objective_eur",
        {"prebooking_share": 0.5, **_NO_REPO},
        {"prebooking_share": 0.5, **_REPO},
        Direction.DOWN,
        cells="50 %: no repositioning → repositioning",
    ),
    SeedFinding(
        "served customers vs share",
        "more customers served with more pre-booking",
        "served",
        {"prebooking_share": 0.0, **_NO_REPO},
        {"prebooking_share": 0.5, **_NO_REPO},
        Direction.UP,
        cells="0 → 50 %, no repositioning",
    ),
    SeedFinding(
        "served by kind",
        "pre-booked served at a higher rate than on-demand",
        "service_rate_on_demand",
        {"prebooking_share": 0.5, **_NO_REPO},
        {"prebooking_share": 0.5, **_NO_REPO},
        Direction.UP,
        metric_b="service_rate_prebooked",
        cells="50 %, no repositioning: on-demand → pre-booked",
    ),
    SeedFinding(
        "fleet km with repositioning",
        "repositioning adds (empty) fleet km",
        "fleet_km_total",
        {"prebooking_share": 0.0, **_NO_REPO},
        {"prebooking_share": 0.0, **_REPO},
        Direction.UP,
        cells="0 %: no repositioning → repositioning",
    ),
    SeedFinding(
        "relative saved distance with repositioning",
        "lower with repositioning (empty km)",
        "relative_saved_distance",
        {"prebooking_share": 0.0, **_NO_REPO},
        {"prebooking_share": 0.0, **_REPO},
        Direction.DOWN,
        cells="0 %: no repositioning → repositioning",
    ),
    SeedFinding(
        "relative saved distance vs share",
        "pooling efficiency rises with the share",
        "relative_saved_distance",
        {"prebooking_share": 0.0, **_NO_REPO},
        {"prebooking_share": 0.5, **_NO_REPO},
        Direction.UP,
        cells="0 → 50 %, no repositioning",
    ),
    SeedFinding(
        "pre-booked wait below on-demand wait",
        "pre-booked customers wait less",
        "wait_mean_s_on_demand",
        {"prebooking_share": 0.5, **_NO_REPO},
        {"prebooking_share": 0.5, **_NO_REPO},
        Direction.DOWN,
        metric_b="wait_mean_s_prebooked",
        cells="50 %, no repositioning: on-demand → pre-booked",
    ),
    SeedFinding(
        "on-demand wait vs share",
        "falls with the share",
        "wait_mean_s_on_demand",
        {"prebooking_share": 0.0, **_NO_REPO},
        {"prebooking_share": 0.5, **_NO_REPO},
        Direction.DOWN,
        cells="0 → 50 %, no repositioning",
    ),
    SeedFinding(
        "on-demand detour vs share",
        "falls with the share",
        "detour_mean_on_demand",
        {"prebooking_share": 0.0, **_NO_REPO},
        {"prebooking_share": 0.5, **_NO_REPO},
        Direction.DOWN,
        cells="0 → 50 %, no repositioning",
    ),
)

COLUMNS = (
    "finding",
    "cells",
    "metric",
    "seed",
    "ours_a",
    "ours_b",
    "delta_mean",
    "delta_min",
    "delta_max",
    "request_sets",
    "verdict",
    "note",
)

REL_TOL = 1e-9  # a difference this small (relative) is no change


@dataclass(frozen=True)
class _Cells:
    """The done runs of the table and the grid's middle fleet."""

    done: pd.DataFrame
    mid_fleet: int | None
    seeds: tuple[int, ...]


def _matches(value: Any, wanted: Any) -> bool:
    if isinstance(wanted, bool) or isinstance(value, bool):
        return str(value).lower() == str(wanted).lower()
    if isinstance(wanted, int | float) and not isinstance(value, str):
        try:
            return math.isclose(float(value), float(wanted), rel_tol=0, abs_tol=1e-9)
        except (TypeError, ValueError):
            return False
    return bool(value == wanted)


def _describe(cell: Mapping[str, Any], mid: int | None) -> str:
    shown = {k: (mid if v == MID_FLEET and mid is not None else v) for k, v in cell.items()}
    return ", ".join(f"{k}={v}" for k, v in shown.items())


def _row(cells: _Cells, cell: Mapping[str, Any], seed: int) -> pd.Series | None:
    d = cells.done
    if d.empty:
        return None
    mask = d["seed"] == seed
    for col, wanted in cell.items():
        if col not in d:
            return None
        if wanted == MID_FLEET:
            if cells.mid_fleet is None:
                return None
            wanted = cells.mid_fleet
        mask &= d[col].map(lambda v, w=wanted: _matches(v, w))
    hit = d[mask]
    return None if hit.empty else hit.iloc[0]


def _value(row: pd.Series | None, metric: str) -> float | None:
    if row is None or metric not in row.index:
        return None
    v = row[metric]
    try:
        v = float(v)
    except (TypeError, ValueError):
        return None
    return v if math.isfinite(v) else None


def middle_fleet(fleets: Sequence[int]) -> int | None:
    """The middle of the grid's fleet sizes (N90 of 0.75 / 1 / 1.25 x N90)."""
    sizes = sorted({int(f) for f in fleets})
    return sizes[len(sizes) // 2] if sizes else None


def offline_runs(offline: pd.DataFrame) -> pd.DataFrame:
    """The offline study's table (:mod:`prebook_sumo.studies.offline`: one row per request set
    and planner) as study-table rows of the seed's two planners (:data:`OFFLINE_PLANNERS`):
    the plan's objective and the planner's wall time as ``objective_eur`` and
    ``operator_seconds``."""
    rows = offline[offline["planner"].isin(list(OFFLINE_PLANNERS))]
    return pd.DataFrame(
        {
            "run": [f"offline {p}, seed {s}" for p, s in zip(rows["planner"], rows["seed"], strict=True)],
            "status": "done",
            "seed": rows["seed"].astype(int).to_numpy(),
            "fleet_size": rows["n_vehicles"].astype(int).to_numpy(),
            "prebooking_method": rows["planner"].map(OFFLINE_PLANNERS).to_numpy(),
            "objective_eur": rows["objective"].astype(float).to_numpy(),
            "operator_seconds": rows["runtime_s"].astype(float).to_numpy(),
        }
    )


def findings_table(
    runs: pd.DataFrame,
    *,
    seeds: Sequence[int] | None = None,
    fleets: Sequence[int] | None = None,
    findings: Sequence[SeedFinding] = SEED_FINDINGS,
    offline: pd.DataFrame | None = None,
) -> pd.DataFrame:
    """One row per finding (columns :data:`COLUMNS`) from the study table ``runs``.

    ``seeds`` are the request sets the study should have (default: those in the table);
    ``fleets`` its fleet sizes (default: those in the table), whose middle is N90.
    ``offline`` is the offline study's table (Fig. off_sol, same request sets and N90 fleet):
    when given, the findings marked ``offline`` (FBO vs I) compare its I(25) and FBO(20,2)
    plans instead of grid cells, since the grid runs FBO only.
    """
    done = runs[runs["status"] == "done"] if len(runs) and "status" in runs else runs.iloc[0:0]
    if seeds is None:
        seeds = sorted({int(s) for s in runs["seed"]}) if "seed" in runs and len(runs) else []
    if fleets is None:
        fleets = [int(f) for f in runs["fleet_size"].dropna()] if "fleet_size" in runs and len(runs) else []
    cells = _Cells(done.reset_index(drop=True), middle_fleet(fleets), tuple(seeds))
    plans = None if offline is None else _Cells(offline_runs(offline), cells.mid_fleet, cells.seeds)
    rows = [
        _judge_offline(f, plans) if f.offline and plans is not None else _judge(f, cells) for f in findings
    ]
    return pd.DataFrame(rows, columns=list(COLUMNS))


def _judge_offline(f: SeedFinding, plans: _Cells) -> dict[str, Any]:
    """``f`` on the offline study's plans: only the planner (and the N90 fleet) tell the
    cells apart; the study ran at one share, without SUMO, so repositioning does not apply."""
    keep = ("fleet_size", "prebooking_method")
    a = {k: v for k, v in f.cell("a").items() if k in keep}
    b = {k: v for k, v in f.cell("b").items() if k in keep}
    named = {v: k for k, v in OFFLINE_PLANNERS.items()}
    cells = f"{named[a['prebooking_method']]} → {named[b['prebooking_method']]}, the offline study's plans"
    plain = SeedFinding(f.name, f.seed, f.metric, a, b, f.expect, f.metric_b, cells, "")
    return _judge(plain, plans, base=False)


def _judge(f: SeedFinding, cells: _Cells, *, base: bool = True) -> dict[str, Any]:
    a_cell, b_cell = (f.cell("a"), f.cell("b")) if base else (dict(f.a), dict(f.b))
    metric_b = f.metric_b or f.metric
    pairs: dict[int, tuple[float, float]] = {}
    missing: dict[str, list[int]] = {}  # missing cell -> the seeds that miss it
    for seed in cells.seeds:
        ra, rb = _row(cells, a_cell, seed), _row(cells, b_cell, seed)
        va, vb = _value(ra, f.metric), _value(rb, metric_b)
        if va is not None and vb is not None:
            pairs[seed] = (va, vb)
            continue
        for which, r, v, cell in (("a", ra, va, a_cell), ("b", rb, vb, b_cell)):
            what = _describe(cell, cells.mid_fleet)
            if r is None:
                missing.setdefault(what, []).append(seed)
            elif v is None:
                missing.setdefault(f"no {f.metric if which == 'a' else metric_b} in {what}", []).append(seed)
    metric = f.metric if f.metric_b is None else f"{f.metric} → {f.metric_b}"
    out: dict[str, Any] = {
        "finding": f.name,
        "cells": f.cells or f"{_describe(a_cell, cells.mid_fleet)} → {_describe(b_cell, cells.mid_fleet)}",
        "metric": metric,
        "seed": f"{f.seed} ({f.expect.value})",
        "ours_a": None,
        "ours_b": None,
        "delta_mean": None,
        "delta_min": None,
        "delta_max": None,
        "request_sets": f"{len(pairs)} of {len(cells.seeds)}",
    }
    lacking = [f"seed {', '.join(map(str, seeds))}: {what}" for what, seeds in missing.items()]
    if not pairs:
        note = "; ".join([*([f.hint] if f.hint else []), *lacking]) or "no runs"
        return {**out, "verdict": "missing cells", "note": note}
    deltas = [b - a for a, b in pairs.values()]
    out |= {
        "ours_a": sum(a for a, _ in pairs.values()) / len(pairs),
        "ours_b": sum(b for _, b in pairs.values()) / len(pairs),
        "delta_mean": sum(deltas) / len(deltas),
        "delta_min": min(deltas),
        "delta_max": max(deltas),
    }
    verdict, note = _verdict(f.expect, pairs)
    if missing:
        note = "; ".join(filter(None, [note, "missing: " + "; ".join(lacking)]))
    return {**out, "verdict": verdict, "note": note}


def _sign(a: float, b: float) -> int:
    scale = max(abs(a), abs(b), 1e-12)
    d = b - a
    return 0 if abs(d) <= REL_TOL * scale else (1 if d > 0 else -1)


def _verdict(expect: Direction, pairs: Mapping[int, tuple[float, float]]) -> tuple[str, str]:
    want = 1 if expect is Direction.UP else -1
    signs = {seed: _sign(a, b) for seed, (a, b) in pairs.items()}
    if all(s == want for s in signs.values()):
        return "reproduced", ""
    if all(s == -want for s in signs.values()):
        return "opposite", "the other way in every request set"
    if all(s == 0 for s in signs.values()):
        return "not reproduced", "no change"
    agree = sorted(seed for seed, s in signs.items() if s == want)
    return "not reproduced", f"request sets disagree (the seed's way: {agree or 'none'})"
