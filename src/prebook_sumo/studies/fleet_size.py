"""Fleet calibration: the smallest fleet that serves a target share of on-demand customers.

The seed study sized its fleet so that 200 vehicles serve about 90 % of on-demand
customers without pre-booking. This searches fleet sizes of a scenario (pre-booking share
forced to 0) by bisection on the service rate, which grows with the fleet (not strictly
in a stochastic simulation, so the curve of every evaluated size is reported, not just
the answer).

A whole-day point takes many minutes, so a calibration started again into the same output
folder reuses every point whose run there is complete with exactly the config it would run
(say, after a stop, or to narrow the bounds): only new sizes are simulated.
"""

from __future__ import annotations

import csv
import json
import logging
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

from prebook_sumo.config import Config, config_to_dict, load_config
from prebook_sumo.results.run_dir import RunState, read_marker
from prebook_sumo.simulation.loop import run

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class FleetPoint:
    fleet_size: int
    on_demand_service_rate: float
    served: int
    requests: int
    run_dir: Path


def smallest_fleet(
    evaluate: Callable[[int], FleetPoint], lo: int, hi: int, target: float
) -> tuple[int | None, list[FleetPoint]]:
    """Bisection for the smallest size in [lo, hi] whose service rate reaches ``target``
    (``None`` if even ``hi`` does not). Pure in ``evaluate``, so it is tested cheaply."""
    cache: dict[int, FleetPoint] = {}

    def at(n: int) -> FleetPoint:
        if n not in cache:
            cache[n] = evaluate(n)
            log.info("fleet %d: on-demand service rate %.3f", n, cache[n].on_demand_service_rate)
        return cache[n]

    if at(hi).on_demand_service_rate < target:
        return None, sorted(cache.values(), key=lambda p: p.fleet_size)
    while lo < hi:
        mid = (lo + hi) // 2
        if at(mid).on_demand_service_rate >= target:
            hi = mid
        else:
            lo = mid + 1
    return hi, sorted(cache.values(), key=lambda p: p.fleet_size)


def finished_kpis(run_dir: Path, cfg: Config) -> dict[str, Any] | None:
    """The KPIs of a complete run in ``run_dir`` made with exactly ``cfg``, else None."""
    if (read_marker(run_dir) or {}).get("status") != RunState.COMPLETE:
        return None
    try:
        resolved = yaml.safe_load((run_dir / "config.resolved.yaml").read_text())
        kpis = json.loads((run_dir / "kpis.json").read_text())
    except (OSError, yaml.YAMLError, json.JSONDecodeError):
        return None
    current = yaml.safe_load(yaml.safe_dump(config_to_dict(cfg), sort_keys=False))
    if not _same_config(_without_output_place(resolved), _without_output_place(current)):
        return None
    if not isinstance(kpis, dict) or kpis.get("interrupted") or "stopped" in kpis:
        return None
    return kpis


def _same_config(recorded: Any, current: Any) -> bool:
    """Every key the recorded run had has the same value now. Keys added to the config since
    are not compared: a new key's default keeps the behaviour it had before (the demo's goldens
    pin that), so a run made before the key existed is a run with its default."""
    if isinstance(recorded, dict) and isinstance(current, dict):
        return all(k in current and _same_config(v, current[k]) for k, v in recorded.items())
    return bool(recorded == current)


def _without_output_place(resolved: Any) -> Any:
    """Where a run wrote, whether it drew a progress bar and where it kept the net's rows
    do not change what it did."""
    if not isinstance(resolved, dict):
        return resolved
    out = dict(resolved)
    if isinstance(out.get("output"), dict):
        out["output"] = {k: v for k, v in out["output"].items() if k not in ("dir", "progress")}
    if isinstance(out.get("network"), dict):
        out["network"] = {k: v for k, v in out["network"].items() if k != "row_cache"}
    return out


def calibrate_fleet(
    config_path: Path | None,
    overrides: list[str],
    output: Path,
    *,
    lo: int,
    hi: int,
    target: float,
) -> tuple[int | None, list[FleetPoint]]:
    def evaluate(n: int) -> FleetPoint:
        cfg: Config = load_config(config_path, [*overrides, "demand.prebooking_share=0", f"fleet.size={n}"])
        out = output / f"fleet_{n}"
        k = finished_kpis(out, cfg)
        if k is None:
            k = run(cfg, out, progress=False, overwrite=True).kpis.to_dict()
        else:
            log.info("fleet %d: reusing the complete run in %s", n, out)
        od = k["by_kind"]["on_demand"]
        return FleetPoint(n, od["service_rate"] or 0.0, od["served"], od["requests"], out)

    best, curve = smallest_fleet(evaluate, lo, hi, target)
    output.mkdir(parents=True, exist_ok=True)
    with (output / "fleet_curve.csv").open("w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["fleet_size", "on_demand_service_rate", "served", "requests", "run_dir"])
        for p in curve:
            w.writerow([p.fleet_size, f"{p.on_demand_service_rate:.4f}", p.served, p.requests, p.run_dir])
    return best, curve
