"""The findings table (seed vs ours): verdicts from synthetic study tables (a pure function)."""

from __future__ import annotations

import itertools

import pandas as pd
import pytest

from prebook_sumo.studies.findings import (
    COLUMNS,
    SEED_FINDINGS,
    Direction,
    SeedFinding,
    findings_table,
    middle_fleet,
)

SHARES = (0.0, 0.1, 0.25, 0.5, 0.75, 1.0)
FLEETS = (300, 400, 500)
SEEDS = (42, 43, 44)


def _kpis(share: float, repo: bool, fleet: int, seed: int, method: str = "fbo") -> dict:
    """KPIs that behave as the seed found: better with the share up to 50 %, worse above."""
    u = share if share <= 0.5 else 1.0 - share  # rises to 50 %, falls after
    noise = (seed - 43) * 1e-3
    return {
        "objective_eur": -1000.0 * (1 + u) - (50.0 if repo else 0.0) - fleet * 0.01 + noise,
        "break_even_fare_eur_per_km": 0.34 - 0.05 * u - (0.01 if repo else 0.0) + noise * 1e-3,
        "served": 900 + 100 * u + (10 if repo else 0),
        "service_rate_on_demand": 0.85 + 0.02 * u,
        "service_rate_prebooked": 0.99 if share > 0 else None,
        "fleet_km_total": 5000.0 + (400.0 if repo else 0.0) - 100 * u,
        "relative_saved_distance": 0.2 + 0.1 * u - (0.05 if repo else 0.0),
        "wait_mean_s_on_demand": 200.0 - 50 * u,
        "wait_mean_s_prebooked": 60.0 if share > 0 else None,
        "detour_mean_on_demand": 0.2 - 0.05 * u,
        "operator_seconds": 100.0 if method == "fbo" else 300.0,
    }


def _table(
    *, drop: set[tuple] = frozenset(), methods: tuple[str, ...] = ("fbo",), flip: str = ""
) -> pd.DataFrame:
    rows = []
    for share, repo, fleet, seed, method in itertools.product(SHARES, (False, True), FLEETS, SEEDS, methods):
        if (share, repo, fleet, seed) in drop:
            continue
        k = _kpis(share, repo, fleet, seed, method)
        if flip:
            k[flip] = -k[flip] if seed != 44 else k[flip]
        if method == "insertion":
            k["objective_eur"] += 100.0
        rows.append(
            {
                "run": f"{share}-{repo}-{fleet}-{seed}-{method}",
                "status": "done",
                "seed": seed,
                "fleet_size": fleet,
                "prebooking_share": share,
                "repositioning": repo,
                "prebooking_method": method,
                **k,
            }
        )
    return pd.DataFrame(rows)


def _verdicts(table: pd.DataFrame, **kw) -> dict[str, str]:
    out = findings_table(table, **kw)
    assert list(out.columns) == list(COLUMNS) and len(out) == len(SEED_FINDINGS)
    return dict(zip(out["finding"], out["verdict"], strict=True))


def test_a_grid_that_behaves_as_the_seed_reproduces_every_finding() -> None:
    """Every finding with both planners in the table is reproduced in all 3 request sets."""
    out = findings_table(_table(methods=("fbo", "insertion")))
    assert set(out["verdict"]) == {"reproduced"}, out[["finding", "verdict", "note"]]
    assert (out["request_sets"] == "3 of 3").all()
    fare = out.set_index("finding").loc["break-even fare vs share up to 50 %"]
    assert fare["delta_min"] <= fare["delta_mean"] <= fare["delta_max"] < 0
    assert fare["ours_a"] == pytest.approx(0.34) and fare["ours_b"] == pytest.approx(0.315)


def test_the_middle_fleet_is_n90() -> None:
    """Cells are taken at the middle fleet of the grid (0.75 / 1 / 1.25 x N90)."""
    assert middle_fleet([500, 300, 400, 400]) == 400 and middle_fleet([]) is None
    base = {"prebooking_share": 0.0, "repositioning": False}
    f = SeedFinding(
        "fleet", "bigger is cheaper", "objective_eur", base, {**base, "fleet_size": 500}, Direction.DOWN
    )
    (row,) = findings_table(_table(), findings=[f]).to_dict("records")
    assert row["verdict"] == "reproduced" and row["delta_mean"] == pytest.approx(-1.0)
    assert "fleet_size=400" in row["cells"] and "fleet_size=500" in row["cells"]


def test_findings_without_their_cells_say_which_are_missing() -> None:
    """No insertion runs: FBO vs I is 'missing cells' and names the cells; the rest is judged."""
    out = findings_table(_table()).set_index("finding")
    row = out.loc["FBO vs I: objective"]
    assert row["verdict"] == "missing cells" and row["request_sets"] == "0 of 3"
    assert "prebooking_method=insertion" in row["note"] and "fleet_size=400" in row["note"]
    assert "offline study" in row["note"]
    assert (
        out.drop(index=["FBO vs I: objective", "FBO vs I: computation time"])["verdict"] == "reproduced"
    ).all()


def test_a_partial_grid_judges_the_request_sets_it_has() -> None:
    """A request set without its cells is left out of the verdict and listed as missing."""
    drop = {(1.0, False, 400, 43)}
    out = findings_table(_table(drop=drop)).set_index("finding")
    row = out.loc["break-even fare vs share above 50 %"]
    assert row["verdict"] == "reproduced" and row["request_sets"] == "2 of 3"
    assert "seed 43" in row["note"] and "prebooking_share=1.0" in row["note"]
    assert out.loc["break-even fare vs share up to 50 %", "request_sets"] == "3 of 3"


def test_a_study_of_one_request_set_still_expects_three() -> None:
    """With the study's seeds given, cells of seeds not run yet count as missing."""
    table = _table()
    out = findings_table(table[table["seed"] == 42], seeds=SEEDS, fleets=FLEETS)
    assert set(out["request_sets"]) == {"1 of 3", "0 of 3"}


def test_disagreeing_request_sets_are_not_reproduced_and_all_against_is_opposite() -> None:
    """Mixed signs over request sets → not reproduced; every set against → opposite."""
    mixed = _verdicts(_table(flip="wait_mean_s_on_demand"))
    assert mixed["on-demand wait vs share"] == "not reproduced"
    table = _table()
    table["detour_mean_on_demand"] = -table["detour_mean_on_demand"]
    assert _verdicts(table)["on-demand detour vs share"] == "opposite"
    table["served"] = 1000
    assert _verdicts(table)["served customers vs share"] == "not reproduced"


def test_failed_runs_do_not_count() -> None:
    """Only runs with status done enter the verdict."""
    table = _table()
    table.loc[table["prebooking_share"] == 0.5, "status"] = "failed"
    out = findings_table(table).set_index("finding")
    assert out.loc["objective vs share up to 50 %", "verdict"] == "missing cells"


def test_an_empty_table_gives_every_finding_missing() -> None:
    """No runs yet: every row is 'missing cells'."""
    out = findings_table(pd.DataFrame(columns=["run", "status", "seed", "fleet_size"]), seeds=SEEDS)
    assert set(out["verdict"]) == {"missing cells"}


def test_above_50_percent_is_judged_at_75_and_at_100_percent_apart() -> None:
    """A bump at 75 % with 100 % best (what the Manhattan grid shows) reads as two verdicts."""
    table = _table()
    full = table["prebooking_share"] == 1.0
    table.loc[full, "objective_eur"] -= 5000.0  # 100 %: far better than 50 %
    table.loc[full, "break_even_fare_eur_per_km"] -= 1.0
    verdicts = _verdicts(table)
    assert verdicts["objective vs share above 50 % (to 75 %)"] == "reproduced"
    assert verdicts["objective vs share above 50 %"] == "opposite"
    assert verdicts["break-even fare vs share above 50 % (to 75 %)"] == "reproduced"
    assert verdicts["break-even fare vs share above 50 %"] == "opposite"


def _offline(i_objective: float = -900.0, fbo_objective: float = -1000.0) -> pd.DataFrame:
    rows = []
    for seed in SEEDS:
        for planner, obj, secs in (
            ("I(25)", i_objective, 300.0),
            ("FBO(20,2)", fbo_objective, 60.0),
            ("FBO(10,1)", -5000.0, 1.0),  # not the seed's default: never compared
        ):
            rows.append(
                {"seed": seed, "planner": planner, "n_vehicles": 400, "objective": obj, "runtime_s": secs}
            )
    return pd.DataFrame(rows)


def test_fbo_vs_i_is_judged_on_the_offline_study_when_there_is_one() -> None:
    """The grid runs FBO only; the offline study's I(25) and FBO(20,2) plans judge FBO vs I."""
    out = findings_table(_table(), offline=_offline()).set_index("finding")
    for name in ("FBO vs I: objective", "FBO vs I: computation time"):
        row = out.loc[name]
        assert row["verdict"] == "reproduced" and row["request_sets"] == "3 of 3"
        assert "I(25) → FBO(20,2)" in row["cells"]
    assert out.loc["FBO vs I: objective", "ours_a"] == -900.0
    worse = findings_table(_table(), offline=_offline(fbo_objective=-800.0)).set_index("finding")
    assert worse.loc["FBO vs I: objective", "verdict"] == "opposite"
    # the other findings are the grid's, unchanged
    grid = findings_table(_table()).set_index("finding")
    assert (
        out.drop(index=list(grid.index[:2]))["verdict"] == grid.drop(index=list(grid.index[:2]))["verdict"]
    ).all()


def test_a_broken_offline_table_in_extra_is_one_clear_error(tmp_path) -> None:
    """A table without the offline study's columns names the file and the missing columns."""
    from prebook_sumo.errors import ConfigError
    from prebook_sumo.studies.report import _offline_table

    assert _offline_table(tmp_path) is None
    (tmp_path / "extra").mkdir()
    (tmp_path / "extra" / "offline_study.csv").write_text("seed,planner\n42,I(25)\n")
    with pytest.raises(ConfigError, match=r"offline_study.csv: .*missing n_vehicles, objective, runtime_s"):
        _offline_table(tmp_path)
    _offline().to_csv(tmp_path / "extra" / "offline_study.csv", index=False)
    assert len(_offline_table(tmp_path)) == 9
