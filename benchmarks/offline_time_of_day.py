"""Offline plans on time-of-day vs constant travel times: the promises SUMO then breaks.

    python benchmarks/offline_time_of_day.py RUN_DIR [RUN_DIR ...] [--markdown FILE]

Reads finished run folders (``prebook-sumo run ...``, e.g. the same scenario with
``operator.offline_travel_times`` hourly and constant) and prints one markdown row per run:
the offline planner and the travel times its plan was made on, the pre-bookings and how many
the offline plan accepted, the pre-booked customers picked up and their promises (pick-up
window, detour limit) broken in SUMO, the same for on-demand customers, served, objective
and the audit. The promises are judged by :func:`prebook_sumo.results.promises.judge`, the
judgement of ``kpis.json`` and ``prebook-sumo audit``.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import pandas as pd
import yaml

from prebook_sumo.network.factors import read_travel_time_factors
from prebook_sumo.results.audit import audit_run
from prebook_sumo.results.promises import PromiseRules, judge

HEADER = (
    "| run | offline planner | offline travel times | pre-bookings | accepted offline | pre-booked picked up "
    "| late pick-ups | detours over | pre-booked promises kept | on-demand served "
    "| on-demand promises broken | served | objective [€] | audit |"
)


def _offline_times(cfg: dict) -> str:
    op, net = cfg["operator"], cfg["network"]
    if op.get("offline_travel_times", "hourly") == "hourly":
        if net.get("factors_file"):
            return "hourly"
        return f"constant {net['travel_time_factor']:g} (no factors file)"
    factor = op.get("offline_travel_time_factor")
    if factor is None:
        factors = read_travel_time_factors(Path(net["factors_file"])) if net.get("factors_file") else None
        factor = factors.daily_mean if factors else net["travel_time_factor"]
        return f"constant {factor:.2f} (day's mean)"
    return f"constant {factor:g}"


def row(run_dir: Path) -> dict[str, object]:
    cfg = yaml.safe_load((run_dir / "config.resolved.yaml").read_text())
    req = pd.read_csv(run_dir / "requests.csv")
    kpis = json.loads((run_dir / "kpis.json").read_text())
    rules = PromiseRules(
        cfg["service"]["max_detour"], cfg["service"]["boarding_time"], cfg["simulation"]["step_length"]
    )
    j = judge(req, rules)
    kind = j.picked["kind"]
    pb, od = kind == "prebooked", kind == "on_demand"
    report = audit_run(run_dir)
    prebooked = req[req.kind == "prebooked"]
    return {
        "run": run_dir.name,
        "planner": cfg["operator"]["prebooking"],
        "times": _offline_times(cfg),
        "prebookings": len(prebooked),
        "accepted": int((prebooked.status != "rejected").sum()),
        "pb_picked": int(pb.sum()),
        "pb_late": int(j.late[pb].sum()),
        "pb_detour": int(j.detour_over[pb].sum()),
        "pb_kept": j.kept_share("prebooked"),
        "od_served": int(((req.kind == "on_demand") & (req.status == "served")).sum()),
        "od_broken": int((~j.kept[od]).sum()),
        "served": kpis["served"],
        "objective": kpis["objective_eur"],
        "audit": "passed (strict)" if report.strict_ok else ("integrity ok" if report.ok else "FAILED"),
    }


def markdown(r: dict[str, object]) -> str:
    kept = r["pb_kept"]
    cells = [
        r["run"],
        r["planner"],
        r["times"],
        f"{r['prebookings']:,}",
        f"{r['accepted']:,}",
        f"{r['pb_picked']:,}",
        r["pb_late"],
        r["pb_detour"],
        "–" if kept is None else f"{100 * float(kept):.1f} %",  # type: ignore[arg-type]
        f"{r['od_served']:,}",
        r["od_broken"],
        f"{r['served']:,}",
        f"{float(r['objective']):,.0f}",  # type: ignore[arg-type]
        r["audit"],
    ]
    return "| " + " | ".join(str(c) for c in cells) + " |"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("runs", nargs="+", type=Path, help="run folders")
    ap.add_argument("--markdown", type=Path, help="also write the table to this file")
    args = ap.parse_args()
    lines = [HEADER, "|" + "---|" * HEADER.count(" | ") + "---|"]
    lines += [markdown(row(d)) for d in args.runs]
    text = "\n".join(lines)
    print(text)
    if args.markdown:
        args.markdown.write_text(text + "\n")


if __name__ == "__main__":
    main()
