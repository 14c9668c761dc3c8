"""Figures of a study table (matplotlib, Agg backend, PNG), as in the seed study.

Figures are drawn on :class:`matplotlib.figure.Figure` objects rendered by Agg, without
pyplot: no global figure state, no backend switch, no display needed.

Every function takes the study table (:func:`prebook_sumo.studies.table.gather`), draws the
mean over seeds (error bars: min-max over seeds when there are several) against the
pre-booking share, with one line per *group* (fleet size x repositioning x any other grid
key that varies), and returns the PNG path, or ``None`` when the table has no completed
run. A dimension that does not vary simply gives one group / one panel.

:func:`scatter_from_csv` and :func:`heatmap_from_csv` draw the tables of other tools
(offline-planner comparison, horizon sweeps) when their CSV exists.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Any

import pandas as pd
from matplotlib.figure import Figure

X = "prebooking_share"
KINDS = ("on_demand", "prebooked")
_FIXED = ("run", "status", "error", "seed", "busiest_edges", X, "demand.prebooking_share")
_GROUP_CANDIDATES = ("fleet_size", "repositioning", "online", "prebooking_method")


def _done(table: pd.DataFrame) -> pd.DataFrame:
    if table.empty or "status" not in table:
        return table.iloc[0:0]
    return table[table["status"] == "done"]


def group_columns(table: pd.DataFrame) -> list[str]:
    """Columns that split the runs into lines: scenario columns and grid keys that vary."""
    t = _done(table)
    scenario = [c for c in _GROUP_CANDIDATES if c in t and t[c].nunique(dropna=False) > 1]
    aliases = {"fleet.size", "operator.repositioning", "operator.online", "operator.prebooking"}
    grid = [
        c
        for c in t.columns
        if "." in c and c not in _FIXED and c not in aliases and t[c].nunique(dropna=False) > 1
    ]
    return scenario + grid


def _label(keys: Sequence[str], values: Any) -> str:
    if not keys:
        return "all runs"
    vals = values if isinstance(values, tuple) else (values,)
    short = {"fleet_size": "|V|", "repositioning": "repo"}
    return ", ".join(f"{short.get(k, k.rsplit('.', 1)[-1])}={v}" for k, v in zip(keys, vals, strict=True))


def _mean_by_x(t: pd.DataFrame, col: str) -> pd.DataFrame:
    g = pd.to_numeric(t[col], errors="coerce").groupby(t[X])
    return pd.DataFrame({"mean": g.mean(), "lo": g.min(), "hi": g.max(), "n": g.count()}).sort_index()


def _lines(
    ax: Any, t: pd.DataFrame, col: str, groups: list[str], style: str = "o-", suffix: str = ""
) -> None:
    parts = [(None, t)] if not groups else list(t.groupby(groups, dropna=False))
    for key, sub in parts:
        m = _mean_by_x(sub, col).dropna(subset=["mean"])
        if m.empty:
            continue
        yerr = None
        if (m["n"] > 1).any():
            yerr = [m["mean"] - m["lo"], m["hi"] - m["mean"]]
        ax.errorbar(m.index, m["mean"], yerr=yerr, fmt=style, capsize=3, label=_label(groups, key) + suffix)


def _save(fig: Figure, path: Path) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    return path


def _prepared(table: pd.DataFrame) -> tuple[pd.DataFrame, list[str]] | None:
    t = _done(table)
    if t.empty or X not in t:
        return None
    return t, group_columns(t)


def objective_and_break_even(table: pd.DataFrame, path: Path) -> Path | None:
    """Objective [€] and break-even fare [€/km] vs pre-booking share."""
    prep = _prepared(table)
    if prep is None:
        return None
    t, groups = prep
    fig = Figure(figsize=(11, 4))
    axes = fig.subplots(1, 2)
    for ax, col, ylabel in (
        (axes[0], "objective_eur", "objective [€] (lower is better)"),
        (axes[1], "break_even_fare_eur_per_km", "break-even fare f_be [€/km]"),
    ):
        _lines(ax, t, col, groups)
        ax.set_xlabel("pre-booking share")
        ax.set_ylabel(ylabel)
        ax.grid(alpha=0.3)
    axes[1].legend(fontsize=8)
    return _save(fig, path)


def served_rejected(table: pd.DataFrame, path: Path) -> Path | None:
    """Stacked served / rejected by kind per share; one panel per fleet size x repositioning."""
    prep = _prepared(table)
    if prep is None:
        return None
    t, _ = prep
    rows = sorted(t["fleet_size"].dropna().unique()) if "fleet_size" in t else [None]
    cols = sorted(t["repositioning"].dropna().unique()) if "repositioning" in t else [None]
    rows, cols = rows or [None], cols or [None]
    fig = Figure(figsize=(4.5 * len(cols), 3.2 * len(rows)))
    axes = fig.subplots(len(rows), len(cols), squeeze=False)
    parts = [
        ("served_on_demand", "served on-demand", "tab:blue"),
        ("served_prebooked", "served pre-booked", "tab:green"),
        ("rejected_on_demand", "rejected on-demand", "tab:orange"),
        ("rejected_prebooked", "rejected pre-booked", "tab:red"),
    ]
    for i, fleet in enumerate(rows):
        for j, repo in enumerate(cols):
            ax = axes[i][j]
            sub = t
            if fleet is not None:
                sub = sub[sub["fleet_size"] == fleet]
            if repo is not None:
                sub = sub[sub["repositioning"] == repo]
            means = {c: _mean_by_x(sub, c)["mean"].fillna(0.0) for c, _, _ in parts}
            xs = [f"{x:g}" for x in means[parts[0][0]].index]
            bottom = pd.Series(0.0, index=means[parts[0][0]].index)
            for c, label, color in parts:
                ax.bar(xs, means[c], bottom=bottom, label=label, color=color)
                bottom = bottom + means[c]
            title = []
            if fleet is not None:
                title.append(f"|V|={fleet:g}")
            if repo is not None:
                title.append(f"repositioning={repo}")
            ax.set_title(", ".join(title) or "all runs", fontsize=9)
            ax.set_xlabel("pre-booking share")
            ax.set_ylabel("requests (mean over seeds)")
    axes[0][-1].legend(fontsize=7)
    return _save(fig, path)


def distances(table: pd.DataFrame, path: Path) -> Path | None:
    """Fleet km (total, empty) and relative saved distance vs share."""
    prep = _prepared(table)
    if prep is None:
        return None
    t, groups = prep
    fig = Figure(figsize=(11, 4))
    axes = fig.subplots(1, 2)
    _lines(axes[0], t, "fleet_km_total", groups, "o-", " total")
    _lines(axes[0], t, "fleet_km_empty", groups, "s--", " empty")
    axes[0].set_ylabel("fleet km")
    _lines(axes[1], t, "relative_saved_distance", groups)
    axes[1].set_ylabel("relative saved distance")
    for ax in axes:
        ax.set_xlabel("pre-booking share")
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=7)
    return _save(fig, path)


def wait_and_detour(table: pd.DataFrame, path: Path) -> Path | None:
    """Mean wait [s] and mean detour by kind vs share (rows: wait, detour; columns: kind)."""
    prep = _prepared(table)
    if prep is None:
        return None
    t, groups = prep
    fig = Figure(figsize=(11, 7))
    axes = fig.subplots(2, 2, squeeze=False)
    for j, kind in enumerate(KINDS):
        for i, (col, ylabel) in enumerate(
            ((f"wait_mean_s_{kind}", "mean wait [s]"), (f"detour_mean_{kind}", "mean detour"))
        ):
            ax = axes[i][j]
            if col in t:
                _lines(ax, t, col, groups)
            ax.set_title(kind.replace("_", "-"), fontsize=9)
            ax.set_xlabel("pre-booking share")
            ax.set_ylabel(ylabel)
            ax.grid(alpha=0.3)
    axes[0][0].legend(fontsize=7)
    return _save(fig, path)


HORIZON_KEYS = ("operator.t_short", "operator.t_rev")


def horizons(table: pd.DataFrame, path: Path) -> Path | None:
    """The seed's horizon figure: objective [€], operator time [s] and on-demand service
    rate over T_short x T_rev (means over the request sets, each cell labelled), for a
    study whose grid has both horizons."""
    t = _done(table)
    if t.empty or not set(HORIZON_KEYS) <= set(t.columns):
        return None
    short, rev = HORIZON_KEYS
    if t[short].nunique() < 2 and t[rev].nunique() < 2:
        return None
    t, sets = _complete_sets(t, [short, rev])
    panels = [
        (c, label)
        for c, label in (
            ("objective_eur", "objective [€] (lower is better)"),
            ("operator_seconds", "operator time [s]"),
            ("service_rate_on_demand", "on-demand served"),
        )
        if c in t
    ]
    fig = Figure(figsize=(5.2 * len(panels), 4.2))
    for ax, (col, label) in zip(fig.subplots(1, len(panels), squeeze=False)[0], panels, strict=True):
        values = pd.to_numeric(t[col], errors="coerce")
        pivot = values.groupby([t[rev], t[short]]).mean().unstack(short).sort_index(ascending=False)
        im = ax.imshow(pivot.to_numpy(dtype=float), cmap="viridis", aspect="auto")
        ax.set_xticks(range(len(pivot.columns)), [f"{c:g}" for c in pivot.columns])
        ax.set_yticks(range(len(pivot.index)), [f"{r:g}" for r in pivot.index])
        ax.set_xlabel("T_short [s]")
        ax.set_ylabel("T_rev [s]")
        for (i, j), v in pd.DataFrame(pivot.to_numpy(dtype=float)).stack().items():
            text = f"{v:.3f}" if abs(v) < 10 else f"{v:,.0f}"
            ax.text(j, i, text, ha="center", va="center", color="w", fontsize=7)
        fig.colorbar(im, ax=ax, label=label)
        ax.set_title(label)
    if sets:
        fig.suptitle(f"mean of request set{'s' if len(sets) > 1 else ''} {', '.join(map(str, sets))}")
    return _save(fig, path)


def _complete_sets(t: pd.DataFrame, keys: list[str]) -> tuple[pd.DataFrame, list[Any]]:
    """Only the request sets (``seed``) that have a run in every cell any set has: while a
    study is being filled in, a mean over the sets a cell happens to have would compare
    cells of different sets. Without a ``seed`` column, the table as it is."""
    if "seed" not in t:
        return t, []
    cells = t[keys].drop_duplicates()
    per_set = t.groupby("seed")[keys].apply(lambda g: len(g.drop_duplicates()))
    full = sorted(per_set.index[per_set == len(cells)])
    if not full:  # no set has every cell: show what there is
        return t, sorted(t["seed"].unique())
    return t[t["seed"].isin(full)], full


STUDY_FIGURES = (
    ("objective_break_even.png", objective_and_break_even),
    ("served_rejected.png", served_rejected),
    ("fleet_km.png", distances),
    ("wait_detour.png", wait_and_detour),
    ("horizons.png", horizons),
)


def study_figures(table: pd.DataFrame, out_dir: Path) -> list[Path]:
    """Every study figure into ``out_dir``; figures without data are left out."""
    out = []
    for name, fn in STUDY_FIGURES:
        p = fn(table, Path(out_dir) / name)
        if p is not None:
            out.append(p)
    return out


# -- hooks for the tables of other tools ----------------------------------------------------


def scatter_from_csv(csv: Path, x: str, y: str, path: Path, *, hue: str | None = None) -> Path | None:
    """Scatter of two columns of a CSV (e.g. the offline planners' objective vs time);
    ``None`` if the file or a column is absent."""
    if not Path(csv).is_file():
        return None
    df = pd.read_csv(csv)
    if x not in df or y not in df or (hue is not None and hue not in df):
        return None
    fig = Figure(figsize=(6, 4.5))
    ax = fig.subplots()
    for key, sub in [(None, df)] if hue is None else list(df.groupby(hue)):
        ax.scatter(sub[x], sub[y], label=None if key is None else f"{hue}={key}", alpha=0.8)
    ax.set_xlabel(x)
    ax.set_ylabel(y)
    ax.grid(alpha=0.3)
    if hue is not None:
        ax.legend(fontsize=8)
    return _save(fig, path)


def heatmap_from_csv(csv: Path, rows: str, cols: str, value: str, path: Path) -> Path | None:
    """Heat map of ``value`` (mean) over ``rows`` x ``cols`` of a CSV (e.g. T_short x T_rev);
    ``None`` if the file or a column is absent."""
    if not Path(csv).is_file():
        return None
    df = pd.read_csv(csv)
    if not {rows, cols, value} <= set(df.columns):
        return None
    pivot = df.pivot_table(index=rows, columns=cols, values=value, aggfunc="mean").sort_index()
    fig = Figure(figsize=(6, 4.5))
    ax = fig.subplots()
    im = ax.imshow(pivot.to_numpy(), origin="lower", aspect="auto", cmap="viridis")
    ax.set_xticks(
        range(len(pivot.columns)), [f"{c:g}" if isinstance(c, float) else str(c) for c in pivot.columns]
    )
    ax.set_yticks(
        range(len(pivot.index)), [f"{r:g}" if isinstance(r, float) else str(r) for r in pivot.index]
    )
    ax.set_xlabel(cols)
    ax.set_ylabel(rows)
    fig.colorbar(im, ax=ax, label=value)
    return _save(fig, path)
