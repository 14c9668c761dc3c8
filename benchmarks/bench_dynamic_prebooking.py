"""Dynamic pre-booking vs all pre-bookings known the day before, on the same requests.

    python benchmarks/bench_dynamic_prebooking.py [CONFIG] [--shares 0.25 0.5]
        [--leads day_before uniform lognormal uniform:900:3600] [--lead-min 900] [--lead-max 43200]
        [--set key=value ...] [--output DIR] [--markdown FILE]

For every pre-booking share, runs the scenario once per lead-time model
(``demand.prebooking_lead``; the same demand seed, so the same requests, pre-bookers and
fleet) through SUMO, audits each run and prints one row per run: requests, pre-bookings and
how many of them were made during the run, served (all and as a share of the day-before
run of the same share), pre-bookings accepted, on-demand served, whether every pre-booking
made during the run was answered in the batch it arrived in (answer time - request time in
[0, Δt)), the audit, the batches whose solver hit its time limit (their decisions depend on
the machine's load) and the wall time. Runs are kept in ``--output``.
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path

import pandas as pd

from prebook_sumo.config import load_config
from prebook_sumo.results.audit import audit_run
from prebook_sumo.simulation.loop import run

ROOT = Path(__file__).resolve().parents[1]

COLUMNS = (
    "share",
    "lead",
    "requests",
    "prebooked",
    "made_during_run",
    "served",
    "served_vs_day_before",
    "prebooked_accepted",
    "on_demand_served",
    "answered_in_batch",
    "audit",
    "suboptimal_batches",
    "wall_s",
)


def one_run(config: Path, overrides: list[str], out: Path) -> dict[str, object]:
    cfg = load_config(config, ["output.progress=false", *overrides])
    t0 = time.perf_counter()
    run(cfg, out, progress=False, overwrite=True)
    wall = time.perf_counter() - t0
    req = pd.read_csv(out / "requests.csv")
    pb = req[req.kind == "prebooked"]
    dyn = pb[pb.request_time > cfg.simulation.start]
    delay = dyn.answer_time - dyn.request_time
    report = audit_run(out)
    kpis = json.loads((out / "kpis.json").read_text())
    return {
        "requests": len(req),
        "prebooked": len(pb),
        "made_during_run": len(dyn),
        "served": int((req.status == "served").sum()),
        "prebooked_accepted": int((pb.answer_time.notna() & (pb.status != "rejected")).sum()),
        "on_demand_served": int(((req.kind == "on_demand") & (req.status == "served")).sum()),
        "answered_in_batch": bool(((delay >= 0) & (delay < cfg.operator.delta_t)).all()),
        "audit": "passed" if report.strict_ok else ("integrity ok" if report.ok else "FAILED"),
        "suboptimal_batches": kpis["wall_seconds"].get("suboptimal_batches", 0),  # load-dependent
        "wall_s": round(wall),
        "dynamic": kpis.get("dynamic_prebooking", {}),
    }


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("config", nargs="?", type=Path, default=ROOT / "configs" / "demo.yaml")
    ap.add_argument("--shares", type=float, nargs="+", default=[0.25, 0.5])
    ap.add_argument("--leads", nargs="+", default=["day_before", "uniform", "lognormal"])
    ap.add_argument("--lead-min", type=float, default=900.0)
    ap.add_argument("--lead-max", type=float, default=43_200.0)
    ap.add_argument("--set", dest="overrides", action="append", default=[])
    ap.add_argument("--output", type=Path, default=Path("output/bench_dynamic_prebooking"))
    ap.add_argument("--markdown", type=Path, default=None, help="append the table to this file")
    args = ap.parse_args()
    rows = []
    print(" | ".join(COLUMNS), flush=True)
    for share in args.shares:
        base_served = None
        for lead in args.leads:
            model, *bounds = lead.split(":")  # e.g. uniform:900:3600 overrides --lead-min/max
            low, high = (float(b) for b in bounds) if bounds else (args.lead_min, args.lead_max)
            sets = [
                f"demand.prebooking_share={share}",
                f"demand.prebooking_lead={model}",
                f"demand.prebooking_lead_min={low}",
                f"demand.prebooking_lead_max={high}",
                *args.overrides,
            ]
            name = lead if model == "day_before" else f"{model} {low / 60:g}-{high / 60:g} min"
            row = {"share": share, "lead": name}
            row |= one_run(args.config, sets, args.output / f"pb{share:g}_{lead.replace(':', '_')}")
            if model == "day_before":
                base_served = row["served"]
            ratio = row["served"] / base_served if base_served else float("nan")
            row["served_vs_day_before"] = f"{ratio:.3f}"
            rows.append(row)
            print(" | ".join(str(row[c]) for c in COLUMNS), "|", row["dynamic"], flush=True)
    if args.markdown is not None:
        lines = ["| " + " | ".join(COLUMNS) + " |", "|" + "---|" * len(COLUMNS)]
        lines += ["| " + " | ".join(str(r[c]) for c in COLUMNS) + " |" for r in rows]
        with args.markdown.open("a") as fh:
            fh.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
