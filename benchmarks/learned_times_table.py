"""Table of learned-travel-time runs (cold and warm starts), one row per run folder
(Markdown on stdout), as in the README's learned-times section.

Columns: customers served of those requested (and in percent of ``--reference``, the
same fleet's served count on the no-signal net), promises kept (all / pre-booked /
on-demand, and how many broken), the ETA error (median / |abs| median / |abs| p90,
relative to the planned drive), z of the quantile at the end and at its updates
(``learned_travel_times.z_at_updates``, when the run wrote them), the standardized errors
that set it over the run (``z_legs_seen`` and ``network.learned_z_drives``; older runs: those
in the window of 500), the warm start's drives,
the wall time and the audit outcome (``prebook-sumo audit`` of the folder). With
``--broken``, a line per run after the table: the broken promises by the minute after the
start at which the request was answered (``p``: pre-booked, answered by the plan at the
start) and when z was first calibrated (``z_calibrated_at_s``, runs that wrote it).

    python benchmarks/learned_times_table.py output/t16/I output/t16/J --reference 660
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import pandas as pd
import yaml

from prebook_sumo.results.audit import audit_run


def _pct(x: float | None) -> str:
    return "-" if x is None else f"{100 * x:.1f}%"


def _z_errors(learned: dict) -> str:
    """Errors that set z over the run; runs before ``z_legs_seen``: those in its window."""
    if "z_legs_seen" in learned:
        return f"{learned['z_legs_seen']} ({learned['z_drives']})"
    return f"{learned['quantile_legs']} (window)" if "quantile_legs" in learned else "-"


def row(folder: Path, reference: int) -> str:
    k = json.loads((folder / "kpis.json").read_text())
    p, e = k["promises"], k["eta_error"]
    learned = k.get("learned_travel_times", {})
    kinds = p["by_kind"]
    broken = p["late_pickups"] + p["detour_violations"]
    zs = learned.get("z_at_updates", [])
    z_path = " ".join(f"{z:.2f}" for _, z in zs[:: max(1, len(zs) // 6)]) if zs else ""
    z = learned.get("z")
    cells = [
        folder.name,
        f"{k['served']}/{k['requests']} ({100 * k['served'] / reference:.0f}%)",
        f"{_pct(p['kept_share'])} / {_pct(kinds['prebooked']['kept_share'])} / "
        f"{_pct(kinds['on_demand']['kept_share'])} ({broken} broken)",
        f"{100 * e['relative_median']:+.1f}% / {_pct(e['relative_abs_median'])} / "
        f"{100 * e['relative_abs_p90']:.0f}%",
        ("-" if z is None else f"{z:.2f}") + (f" ({z_path})" if z_path else ""),
        _z_errors(learned),
        str(learned.get("warm_start_drives", "-")),
        f"{k['wall_seconds']['total']:.0f}",
        "passed" if audit_run(folder).ok else "FAILED",
    ]
    return "| " + " | ".join(cells) + " |"


def broken(folder: Path) -> str:
    """The run's broken promises by answer minute after its start, and z's first calibration."""
    k = json.loads((folder / "kpis.json").read_text())
    t0 = float(yaml.safe_load((folder / "config.resolved.yaml").read_text())["simulation"]["start"])
    ids = {f.subject for f in audit_run(folder).findings if f.check.name in ("LATE_PICKUP", "DETOUR_OVER")}
    req = pd.read_csv(folder / "requests.csv").set_index("id")
    cells = []
    for rid in sorted(ids, key=lambda r: float(req.at[r, "answer_time"])):
        minute = int((float(req.at[rid, "answer_time"]) - t0) // 60)
        cells.append(f"{minute}p" if req.at[rid, "kind"] == "prebooked" else str(minute))
    cal = k.get("learned_travel_times", {}).get("z_calibrated_at_s")
    when = "-" if cal is None else f"{int((cal - t0) // 60)} min"
    return f"{folder.name}: {len(ids)} broken, by answer minute: {' '.join(cells)}; z calibrated at {when}"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("folders", nargs="+", type=Path)
    ap.add_argument("--reference", type=int, default=660, help="served on the no-signal net")
    ap.add_argument("--broken", action="store_true", help="list the broken promises by answer minute")
    args = ap.parse_args()
    print(
        "| run | served | promises kept all / pre-booked / on-demand | ETA error median / \\|abs\\| "
        "median / \\|abs\\| p90 | z at the end (at updates) | z errors (drives) | warm-start drives "
        "| wall s | audit |"
    )
    print("|---|---|---|---|---|---|---|---|---|")
    for folder in args.folders:
        print(row(folder, args.reference))
    if args.broken:
        print()
        for folder in args.folders:
            print(broken(folder))


if __name__ == "__main__":
    main()
