"""Table of forecast-aware offline planning: run folders of the same scenario with
``operator.forecast.method`` none vs ghosts, side by side (Markdown on stdout).

Columns: on-demand served (and rate), pre-bookings served of all pre-bookings, the run's
objective from ``kpis.json`` (lower is better; -P per served customer dominates it), fleet
km, wall time and the audit outcome (``prebook-sumo audit`` of the folder). A ``vs`` row
after each ghosts run gives the on-demand change in percent of the plain run's on-demand
served and the objective change, when the folder names differ only in ``none``/``ghosts``.

    python benchmarks/forecast_table.py output/fc_pb0.25_none output/fc_pb0.25_ghosts
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from prebook_sumo.results.audit import audit_run


def row(folder: Path) -> dict:
    k = json.loads((folder / "kpis.json").read_text())
    od, pb = k["by_kind"]["on_demand"], k["by_kind"]["prebooked"]
    return {
        "od": od["served"],
        "od_n": od["requests"],
        "pb": pb["served"],
        "pb_n": pb["requests"],
        "objective": k["objective_eur"],
        "km": k["fleet_km"]["total"],
        "wall": k["wall_seconds"]["total"],
        "audit": "passed" if audit_run(folder).ok else "FAILED",
    }


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("folders", nargs="+", type=Path)
    args = ap.parse_args()
    rows = {f.name: row(f) for f in args.folders}
    print("| run | on-demand served | pre-booked served | objective € | fleet km | wall s | audit |")
    print("|---|---|---|---|---|---|---|")
    for name, r in rows.items():
        rate = r["od"] / r["od_n"] if r["od_n"] else float("nan")
        print(
            f"| {name} | {r['od']}/{r['od_n']} ({rate:.3f}) | {r['pb']}/{r['pb_n']} | "
            f"{r['objective']:,.0f} | {r['km']:.1f} | {r['wall']:.0f} | {r['audit']} |"
        )
        plain = rows.get(name.replace("ghosts", "none"))
        if "ghosts" in name and plain is not None:
            gain = (r["od"] - plain["od"]) / plain["od"] * 100 if plain["od"] else float("nan")
            print(
                f"| ghosts vs none | {gain:+.1f} % | {r['pb'] - plain['pb']:+d} | "
                f"{r['objective'] - plain['objective']:+,.0f} | {r['km'] - plain['km']:+.1f} | | |"
            )


if __name__ == "__main__":
    main()
