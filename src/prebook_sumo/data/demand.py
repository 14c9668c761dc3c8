"""Requests: the project's request file (CSV) and a seeded synthetic generator.

Request file format (one row per request, header required):

=================  =====================================================================
column             meaning
=================  =====================================================================
id                 unique request id (string)
kind               ``on_demand`` or ``prebooked``
request_time       when the operator learns of the request [s of day]; 0 for pre-bookings
earliest_pickup    earliest pick-up time t_e [s of day]; = request_time for on-demand
origin_edge        SUMO edge id of the pick-up
origin_pos         offset on that edge [m]
destination_edge   SUMO edge id of the drop-off
destination_pos    offset on that edge [m]
=================  =====================================================================

Reading validates every row and names the file, row and column of the first problem; no
row is silently dropped.
"""

from __future__ import annotations

import csv
import math
import random
from collections.abc import Iterable, Sequence
from dataclasses import replace
from pathlib import Path

from prebook_sumo.errors import DemandError
from prebook_sumo.model import Position, Request, RequestKind

COLUMNS = (
    "id",
    "kind",
    "request_time",
    "earliest_pickup",
    "origin_edge",
    "origin_pos",
    "destination_edge",
    "destination_pos",
)


def write_requests(path: Path, requests: Iterable[Request]) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    with path.open("w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(COLUMNS)
        for r in requests:
            w.writerow(
                [
                    r.id,
                    r.kind.value,
                    f"{r.request_time:g}",
                    f"{r.earliest_pickup:g}",
                    r.origin.edge,
                    f"{r.origin.offset:.2f}",
                    r.destination.edge,
                    f"{r.destination.offset:.2f}",
                ]
            )


def read_requests(path: Path, *, edge_lengths: dict[str, float] | None = None) -> list[Request]:
    """Read and validate a request CSV. With ``edge_lengths`` (edge id -> length) every
    edge must exist and every offset must lie on its edge."""
    if not path.is_file():
        raise DemandError(f"request file {path} does not exist")
    with path.open(newline="") as fh:
        reader = csv.DictReader(fh)
        missing = [c for c in COLUMNS if c not in (reader.fieldnames or [])]
        if missing:
            raise DemandError(
                f"request file {path}: missing column(s) {', '.join(missing)}; "
                f"the header must be {','.join(COLUMNS)}"
            )
        out: list[Request] = []
        seen: set[str] = set()
        for line, row in enumerate(reader, start=2):
            req = _parse_row(path, line, row, edge_lengths)
            if req.id in seen:
                raise DemandError(f"request file {path}, line {line}: duplicate id {req.id!r}")
            seen.add(req.id)
            out.append(req)
    return sorted(out, key=lambda r: (r.request_time, r.earliest_pickup, r.id))


def _parse_row(path: Path, line: int, row: dict[str, str], edges: dict[str, float] | None) -> Request:
    where = f"request file {path}, line {line}"

    def num(col: str) -> float:
        try:
            v = float(row[col])
        except (TypeError, ValueError):
            raise DemandError(f"{where}: column {col} = {row[col]!r} is not a number") from None
        if not math.isfinite(v) or v < 0:
            raise DemandError(f"{where}: column {col} = {row[col]!r} must be a finite number >= 0")
        return v

    try:
        kind = RequestKind(row["kind"])
    except ValueError:
        raise DemandError(f"{where}: kind = {row['kind']!r}; use on_demand or prebooked") from None
    rid = (row["id"] or "").strip()
    if not rid:
        raise DemandError(f"{where}: empty id")
    t_i, t_e = num("request_time"), num("earliest_pickup")
    if t_e < t_i:
        raise DemandError(f"{where}: earliest_pickup {t_e} is before request_time {t_i}")
    if kind is RequestKind.ON_DEMAND and t_e != t_i:
        raise DemandError(f"{where}: an on_demand request needs earliest_pickup = request_time")
    positions = []
    for side in ("origin", "destination"):
        edge, off = row[f"{side}_edge"], num(f"{side}_pos")
        if edges is not None:
            if edge not in edges:
                raise DemandError(f"{where}: {side}_edge {edge!r} is not a passenger edge of the network")
            if off > edges[edge] + 1e-6:
                raise DemandError(
                    f"{where}: {side}_pos {off} is beyond the end of edge {edge!r} (length {edges[edge]:.2f})"
                )
        positions.append(Position(edge, off))
    if positions[0] == positions[1]:
        raise DemandError(f"{where}: origin and destination are the same position")
    return Request(rid, kind, t_i, t_e, positions[0], positions[1])


def synthetic_requests(
    edge_ids: Sequence[str],
    edge_lengths: Sequence[float],
    distance: object,
    *,
    start: float,
    end: float,
    rate_per_hour: float,
    min_direct_distance: float,
    rng: random.Random,
) -> list[Request]:
    """On-demand requests as a Poisson process of ``rate_per_hour`` between ``start`` and
    ``end``, origins and destinations uniform over edges (offset in the middle 80 %),
    trips shorter than ``min_direct_distance`` redrawn. ``distance(a, b)`` is the
    network oracle's distance."""
    out: list[Request] = []
    t = start
    k = 0
    while rate_per_hour > 0:
        t += rng.expovariate(rate_per_hour / 3600.0)
        if t >= end:
            break
        for _ in range(100):
            o = _random_position(edge_ids, edge_lengths, rng)
            d = _random_position(edge_ids, edge_lengths, rng)
            if o.edge != d.edge and distance(o, d) >= min_direct_distance:  # type: ignore[operator]
                break
        t_r = round(t, 1)
        out.append(Request(f"r{k:06d}", RequestKind.ON_DEMAND, t_r, t_r, o, d))
        k += 1
    return out


def _random_position(edge_ids: Sequence[str], lengths: Sequence[float], rng: random.Random) -> Position:
    i = rng.randrange(len(edge_ids))
    return Position(edge_ids[i], round(lengths[i] * rng.uniform(0.1, 0.9), 2))


def split_prebooked(requests: Sequence[Request], share: float, rng: random.Random) -> list[Request]:
    """Turn a seeded random ``share`` of requests into pre-bookings (request time 0,
    earliest pick-up unchanged)."""
    n = round(share * len(requests))
    chosen = set(rng.sample(range(len(requests)), n)) if n else set()
    return [
        replace(r, kind=RequestKind.PREBOOKED, request_time=0.0) if i in chosen else r
        for i, r in enumerate(requests)
    ]
