"""Scaling the background day per hour so that its slowdown follows the city's.

The TLC factor of an hour says how much slower than free flow Manhattan's taxis drove
then (e.g. 2.45 at 7 h, 3.3 at noon). The background day of the TLC-complement trips is
adjusted per hour of departure by ``background.hourly_scale_file``, a CSV with

* ``scale``: the number of cars (seeded thinning and duplicating of the trips), and
* ``speed_factor`` (optional): their SUMO speed factor, i.e. how fast they drive relative
  to the speed limits (double parking, pedestrians, pick-ups: what SUMO does not model).

A run writes every background car's ``duration``, ``timeLoss`` and ``speedFactor`` to
``tripinfo.xml``; the hour's slowdown is ``sum(duration) / sum((duration - timeLoss) *
speedFactor)`` (realized over free-flow time at the limits, what the TLC factor
measures). Measured on the coordinated Manhattan net at 7-8 h, more cars barely move it
(1.41 x the cars: slowdown 1.74 -> 1.79; the signals, not the queues, make most of the
loss), so the calibration step changes the speed factor: ``next = speed_factor *
slowdown / factor`` (at most x2 or /2 per step), keeping the scales as they are.

``python -m prebook_sumo.data.background_scale RUN_DIR [--factors CSV] [--scales CSV]
[--output CSV]`` prints the per-hour table of a run and writes the proposed file.
"""

from __future__ import annotations

import argparse
import dataclasses
import math
import random
import sys
import xml.etree.ElementTree as ET
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

from prebook_sumo.errors import DemandError, PrebookSumoError
from prebook_sumo.model import Request
from prebook_sumo.network.factors import read_travel_time_factors

DAMPING = 0.5
MAX_STEP = 2.0  # a calibration step changes an hour's scale by at most x2 (or /2)
BACKGROUND_PREFIX = "bg_"


@dataclass(frozen=True)
class HourlyScale:
    """Per hour of day: the factor on the number of background cars and their SUMO speed
    factor (hours not listed: 1 and SUMO's default)."""

    scale: dict[int, float]
    speed_factor: dict[int, float]


def read_hourly_scale(path: Path) -> HourlyScale:
    """The :class:`HourlyScale` of a CSV with columns ``hour`` (0-23), ``scale`` (>= 0) and
    optionally ``speed_factor`` (> 0: the cars of that hour drive at this share of the
    speed limits, on average)."""
    import pandas as pd

    where = f"background.hourly_scale_file {path}"
    try:
        table = pd.read_csv(path)
    except (OSError, ValueError) as exc:
        raise DemandError(f"{where}: cannot be read ({exc})") from None
    if not {"hour", "scale"} <= set(table.columns):
        raise DemandError(f"{where}: needs columns hour (0-23) and scale, found {list(table.columns)}")
    out: dict[int, float] = {}
    speed: dict[int, float] = {}
    sfs = table["speed_factor"] if "speed_factor" in table.columns else [math.nan] * len(table)
    for h, s, sf in zip(table["hour"], table["scale"], sfs, strict=True):
        if not (float(h).is_integer() and 0 <= h <= 23) or int(h) in out:
            raise DemandError(f"{where}: hour {h!r} must be a whole number 0-23, each at most once")
        if not (math.isfinite(float(s)) and float(s) >= 0):
            raise DemandError(f"{where}: scale {s!r} of hour {int(h)} must be a number >= 0")
        out[int(h)] = float(s)
        if not math.isnan(float(sf)):
            if not (math.isfinite(float(sf)) and 0.05 <= float(sf) <= 5):
                raise DemandError(f"{where}: speed_factor {sf!r} of hour {int(h)} must be in [0.05, 5]")
            speed[int(h)] = float(sf)
    return HourlyScale(out, speed)


def scale_by_hour(cars: Sequence[Request], hourly: dict[int, float], rng: random.Random) -> list[Request]:
    """Each car of hour h kept ``floor(s)`` times plus once more with probability
    ``s - floor(s)`` (copies get ids ``<id>_d<k>``); departures stay sorted."""
    out: list[Request] = []
    for car in cars:
        s = hourly.get(int(car.earliest_pickup // 3600) % 24, 1.0)
        copies = int(s) + (1 if rng.random() < s - int(s) else 0)
        for k in range(copies):
            out.append(car if k == 0 else dataclasses.replace(car, id=f"{car.id}_d{k}"))
    return out


@dataclass(frozen=True)
class HourFit:
    """One hour of a calibration run: its background cars, their slowdown (realized over
    free-flow time at the speed limits), the target factor, the hour's scale and speed
    factor, and the proposed next speed factor."""

    hour: int
    cars: int
    slowdown: float
    factor: float
    scale: float
    speed_factor: float
    proposed_speed_factor: float


def background_slowdown_by_hour(tripinfo: Path) -> dict[int, tuple[int, float]]:
    """Cars and slowdown per hour of departure of the background cars in ``tripinfo``
    (cars still driving at the end count with their time so far)."""
    dur: dict[int, float] = {}
    free: dict[int, float] = {}
    cars: dict[int, int] = {}
    for _, el in ET.iterparse(tripinfo):
        if el.tag == "tripinfo" and el.get("id", "").startswith(BACKGROUND_PREFIX):
            h = int(float(el.get("depart", "0")) // 3600) % 24
            d, loss = float(el.get("duration", "0")), float(el.get("timeLoss", "0"))
            # SUMO's timeLoss is against the car's own desired speed (its speedFactor x
            # the limit); the TLC factor is against the limits
            sf = float(el.get("speedFactor", "1"))
            if d > 0:
                dur[h] = dur.get(h, 0.0) + d
                free[h] = free.get(h, 0.0) + max((d - loss) * sf, 1e-9)
                cars[h] = cars.get(h, 0) + 1
        el.clear()
    return {h: (cars[h], dur[h] / free[h]) for h in sorted(dur)}


def propose_scales(
    measured: dict[int, tuple[int, float]], factors: Sequence[float], hourly: HourlyScale
) -> list[HourFit]:
    """The next speed factor of every measured hour (see the module docstring)."""
    out = []
    for h, (n, slow) in measured.items():
        s, sf, f = hourly.scale.get(h, 1.0), hourly.speed_factor.get(h, 1.0), factors[h]
        step = min(MAX_STEP, max(1 / MAX_STEP, slow / f))
        out.append(HourFit(h, n, slow, f, s, sf, sf * step))
    return out


def main(argv: Sequence[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m prebook_sumo.data.background_scale", description=__doc__)
    ap.add_argument("run_dir", type=Path, help="output folder of a run with background traffic")
    ap.add_argument("--factors", type=Path, help="hourly factor CSV (default: the run's factors_file)")
    ap.add_argument("--scales", type=Path, help="the hourly scale CSV the run used (default: all 1)")
    ap.add_argument("--output", type=Path, help="write the proposed scales here (CSV hour,scale)")
    args = ap.parse_args(argv)
    try:
        factors_file = args.factors or _run_factors_file(args.run_dir)
        factors = read_travel_time_factors(factors_file).hourly
        scales = read_hourly_scale(args.scales) if args.scales else HourlyScale({}, {})
        fits = propose_scales(background_slowdown_by_hour(args.run_dir / "tripinfo.xml"), factors, scales)
    except (PrebookSumoError, OSError, ET.ParseError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    print("| hour | background cars | slowdown | TLC factor | off by | scale | speed factor | proposed |")
    print("|---|---|---|---|---|---|---|---|")
    for f in fits:
        off = (f.slowdown - f.factor) / f.factor
        cells = [f.hour, f.cars, f"{f.slowdown:.2f}", f"{f.factor:.2f}", f"{off:+.0%}", f"{f.scale:.2f}"]
        cells += [f"{f.speed_factor:.2f}", f"{f.proposed_speed_factor:.2f}"]
        print("| " + " | ".join(map(str, cells)) + " |")
    if args.output:
        speed = {**scales.speed_factor, **{f.hour: f.proposed_speed_factor for f in fits}}
        hours = sorted(set(scales.scale) | set(speed))
        args.output.write_text(
            "hour,scale,speed_factor\n"
            + "".join(f"{h},{scales.scale.get(h, 1.0):.4f},{speed.get(h, 1.0):.4f}\n" for h in hours)
        )
    return 0


def _run_factors_file(run_dir: Path) -> Path:
    import yaml

    cfg = yaml.safe_load((run_dir / "config.resolved.yaml").read_text())
    path = (cfg.get("network") or {}).get("factors_file")
    if not path:
        raise DemandError(f"{run_dir}/config.resolved.yaml has no network.factors_file; pass --factors")
    return Path(path)


if __name__ == "__main__":
    sys.exit(main())
