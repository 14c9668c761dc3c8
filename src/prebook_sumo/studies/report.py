"""One self-contained HTML page of a study: parameters, tables, figures, software versions.

:func:`make_report` gathers the study table from the run folders, writes it (parquet,
CSV), draws the study figures into ``figures/`` and writes ``report.html`` with every
PNG embedded as base64 (the page can be mailed alone). PNGs that other tools put in the
study folder's ``extra/`` (offline-planner scatter, horizon heat maps, ...) are included
too, and so are CSVs found there (as tables).

The page says which cells of the grid are still missing (a study whose record is filled
run by run is reported long before it is complete), and sets the seed study's findings
side by side with ours (:mod:`prebook_sumo.studies.findings`; also written as
``findings.csv``).
"""

from __future__ import annotations

import base64
import datetime as dt
import html
import json
import platform
from dataclasses import dataclass
from importlib import metadata
from pathlib import Path

import pandas as pd
import yaml

from prebook_sumo.config import config_to_dict, load_config
from prebook_sumo.errors import ConfigError
from prebook_sumo.studies.figures import study_figures
from prebook_sumo.studies.findings import findings_table
from prebook_sumo.studies.sweep import RUNS_DIR, SPEC_COPY, SPEC_RESOLVED, expected_runs
from prebook_sumo.studies.table import mean_over_seeds, write_table

REPORT_FILE = "report.html"
FINDINGS_FILE = "findings.csv"
MISSING_FILE = "missing_cells.txt"
EXTRA_DIR = "extra"
OFFLINE_STUDY_FILE = "offline_study.csv"  # in extra/: judges FBO vs I (studies.findings)
FIGURES_DIR = "figures"

# columns of the summary table in the page (the full table is in study_table.csv)
SUMMARY_COLUMNS = (
    "status",
    "seed",
    "objective_eur",
    "break_even_fare_eur_per_km",
    "served_on_demand",
    "rejected_on_demand",
    "served_prebooked",
    "rejected_prebooked",
    "fleet_km_total",
    "fleet_km_empty",
    "fleet_km_occupied",
    "relative_saved_distance",
    "wait_mean_s_on_demand",
    "wait_mean_s_prebooked",
    "detour_mean_on_demand",
    "detour_mean_prebooked",
    "promises_kept_share",
    "audit",
    "repositionings",
    "operator_seconds",
    "wall_seconds",
    "fleet_share_of_vkt",
    "busiest_edges",
)


@dataclass(frozen=True)
class Report:
    path: Path
    runs: int
    done: int
    failed: int
    figures: tuple[Path, ...]
    missing: tuple[str, ...] = ()  # expected runs of the grid not done yet


def software_versions() -> dict[str, str]:
    """Versions of the software a study's numbers depend on."""
    out = {"python": platform.python_version()}
    for dist in ("prebook-sumo", "eclipse-sumo", "libsumo", "ortools", "highspy", "numpy", "pandas", "ray"):
        try:
            out[dist] = metadata.version(dist)
        except metadata.PackageNotFoundError:
            out[dist] = "not installed"
    return out


def _img(path: Path) -> str:
    data = base64.b64encode(path.read_bytes()).decode("ascii")
    return (
        f'<figure><img src="data:image/png;base64,{data}" alt="{html.escape(path.name)}">'
        f"<figcaption>{html.escape(path.name)}</figcaption></figure>"
    )


def _pre(text: str) -> str:
    return f"<pre>{html.escape(text)}</pre>"


def _table_html(df: pd.DataFrame) -> str:
    return df.to_html(index=False, na_rep="–", float_format=lambda v: f"{v:.4g}", border=0, classes="t")


def _base_config_text(study_dir: Path) -> str:
    """The base scenario with the study's fixed ``set`` overrides, every default filled in."""
    resolved = study_dir / SPEC_RESOLVED
    if resolved.is_file():
        spec = json.loads(resolved.read_text())
        base = Path(spec["base"])
        overrides = [f"{k}={json.dumps(v)}" for k, v in spec.get("set", {}).items()]
        if base.is_file():
            cfg = load_config(base, overrides)
            return f"# {base} with the study's set: overrides\n" + yaml.safe_dump(
                config_to_dict(cfg), sort_keys=False
            )
    runs = study_dir / RUNS_DIR
    for run_dir in sorted(runs.iterdir()) if runs.is_dir() else []:
        f = run_dir / "config.resolved.yaml"
        if f.is_file():
            return f"# resolved config of run {run_dir.name}\n" + f.read_text()
    return "(no resolved config found)"


_CSS = """
body{font-family:system-ui,sans-serif;margin:2em;max-width:1400px}
table.t{border-collapse:collapse;font-size:12px}
table.t td,table.t th{padding:2px 6px;border-bottom:1px solid #ddd;text-align:right}
figure{display:inline-block;margin:0 1em 1em 0}
img{max-width:100%}
pre{background:#f6f6f6;padding:.6em;font-size:12px;overflow:auto}
.scroll{overflow-x:auto}
"""


def make_report(study_dir: Path) -> Report:
    """Table, figures and ``report.html`` of the study in ``study_dir``."""
    study_dir = Path(study_dir)
    if not (study_dir / RUNS_DIR).is_dir():
        raise ConfigError(
            f"{study_dir} is not a study folder (no {RUNS_DIR}/ inside); "
            "run `prebook-sumo sweep STUDY.yaml` first"
        )
    table = write_table(study_dir).runs
    figures = tuple(study_figures(table, study_dir / FIGURES_DIR))
    spec_text = (study_dir / SPEC_COPY).read_text() if (study_dir / SPEC_COPY).is_file() else "(unknown)"
    spec = (
        json.loads((study_dir / SPEC_RESOLVED).read_text()) if (study_dir / SPEC_RESOLVED).is_file() else {}
    )
    grid_cols = [c for c in spec.get("grid", {}) if c in table]
    n = len(table)
    done = int((table["status"] == "done").sum()) if n else 0
    failed_rows = table[table["status"] != "done"] if n else table
    missing = _missing(spec, table)
    (study_dir / MISSING_FILE).write_text("".join(f"{name}\n" for name in missing))
    findings = _findings(spec, table, _offline_table(study_dir))
    findings.to_csv(study_dir / FINDINGS_FILE, index=False)

    title = html.escape(spec.get("name", study_dir.name))
    parts = [
        "<!doctype html><html><head><meta charset='utf-8'>",
        f"<title>Study {title}</title><style>{_CSS}</style></head><body>",
        f"<h1>Study {title}</h1>",
        f"<p>{done} of {n} runs completed"
        f"{f', {len(failed_rows)} failed or incomplete' if len(failed_rows) else ''}"
        f"{f'; {len(missing)} cells of the grid missing (listed below)' if missing else ''}; "
        f"generated {dt.datetime.now(dt.UTC).strftime('%Y-%m-%d %H:%M UTC')}. Full table: "
        "<a href='study_table.csv'>study_table.csv</a> / study_table.parquet.</p>",
        "<h2>Findings of the seed study side by side</h2>",
        "<p>One row per finding: the seed's value or direction, ours (mean of cell a and b over the "
        "request sets, and the spread of b - a), and the verdict. Also in "
        f"<a href='{FINDINGS_FILE}'>{FINDINGS_FILE}</a>.</p>",
        f"<div class='scroll'>{_table_html(findings)}</div>",
        "<h2>Results</h2>",
    ]
    if n:
        cols = ["run", *grid_cols, *[c for c in SUMMARY_COLUMNS if c in table and c not in grid_cols]]
        parts.append(f"<div class='scroll'>{_table_html(table[cols])}</div>")
    means = mean_over_seeds(table, grid_cols) if n else pd.DataFrame()
    if len(means) and means["n_seeds"].max() > 1:
        means.to_csv(study_dir / "study_table_mean.csv", index=False)
        cols = [*grid_cols, "n_seeds", *[c for c in SUMMARY_COLUMNS if c in means and c not in grid_cols]]
        parts += [
            "<h3>Mean over seeds</h3>",
            f"<div class='scroll'>{_table_html(means[cols])}</div>",
        ]
    pages = sorted((study_dir / RUNS_DIR).glob(f"*/{REPORT_FILE}"))
    if pages:
        links = " · ".join(
            f"<a href='{html.escape(p.relative_to(study_dir).as_posix())}'>{html.escape(p.parent.name)}</a>"
            for p in pages
        )
        parts += ["<h3>Run pages (plots and maps of each run)</h3>", f"<p>{links}</p>"]
    if len(failed_rows):
        parts += ["<h3>Failed / incomplete runs</h3>", _table_html(failed_rows[["run", "status", "error"]])]
    if missing:
        parts += [
            f"<h3>Missing cells ({len(missing)} of {spec.get('runs', len(missing))})</h3>",
            f"<p>Not run yet (also in <a href='{MISSING_FILE}'>{MISSING_FILE}</a>); "
            "run the sweep again to fill them.</p>",
            _pre("\n".join(missing)),
        ]
    parts.append("<h2>Figures</h2>")
    parts += [_img(p) for p in figures] or ["<p>(no completed runs to plot)</p>"]
    extra = study_dir / EXTRA_DIR
    if extra.is_dir():
        pngs, csvs = sorted(extra.glob("*.png")), sorted(extra.glob("*.csv"))
        if pngs or csvs:
            parts.append("<h2>Further analyses (extra/)</h2>")
            parts += [_img(p) for p in pngs]
            for c in csvs:
                parts += [
                    f"<h3>{html.escape(c.name)}</h3>",
                    f"<div class='scroll'>{_table_html(pd.read_csv(c))}</div>",
                ]
    parts += [
        "<h2>Parameters</h2><h3>Study file</h3>",
        _pre(spec_text),
        "<h3>Grid</h3>",
        _pre(json.dumps({k: spec.get(k) for k in ("base", "set", "grid", "seeds", "runs")}, indent=2)),
        "<h3>Base scenario (resolved)</h3>",
        _pre(_base_config_text(study_dir)),
        "<h2>Software</h2>",
        _table_html(pd.DataFrame(sorted(software_versions().items()), columns=["package", "version"])),
        "</body></html>",
    ]
    path = study_dir / REPORT_FILE
    path.write_text("\n".join(parts), encoding="utf-8")
    return Report(path, n, done, n - done, figures, tuple(missing))


def _missing(spec: dict, table: pd.DataFrame) -> list[str]:
    """Expected runs of the study's grid that are not done (none without the resolved spec)."""
    if "grid" not in spec or "seeds" not in spec:
        return []
    done = set(table.loc[table["status"] == "done", "run"]) if len(table) else set()
    expected = expected_runs(spec["grid"], spec["seeds"], spec.get("require", ()), spec.get("set"))
    return [name for name in expected if name not in done]


def _offline_table(study_dir: Path) -> pd.DataFrame | None:
    """The offline study's table placed (copied or linked) at ``extra/offline_study.csv``."""
    path = study_dir / EXTRA_DIR / OFFLINE_STUDY_FILE
    if not path.is_file():
        return None
    try:
        table = pd.read_csv(path)
    except (OSError, ValueError) as exc:
        raise ConfigError(f"{path}: not a readable offline-study table ({exc})") from None
    need = {"seed", "planner", "n_vehicles", "objective", "runtime_s"}
    if not need <= set(table.columns):
        raise ConfigError(
            f"{path}: an offline-study table needs the columns {', '.join(sorted(need))} "
            f"(tools/offline_study.py writes them); missing {', '.join(sorted(need - set(table.columns)))}"
        )
    return table


def _findings(spec: dict, table: pd.DataFrame, offline: pd.DataFrame | None = None) -> pd.DataFrame:
    """The findings table over the study's seeds and, when it has them, its fleet sizes; FBO vs
    I from the offline study's table when there is one."""
    fleets = spec.get("grid", {}).get("fleet.size")
    return findings_table(table, seeds=spec.get("seeds"), fleets=fleets, offline=offline)
