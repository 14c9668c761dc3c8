"""Requests: the project's request file (CSV) and a seeded synthetic generator.

Request file format (one row per request, header required):

=================  =====================================================================
column             meaning
=================  =====================================================================
id                 unique request id: letters, digits and ``_ . : -`` only
kind               ``on_demand`` or ``prebooked``
request_time       when the operator learns of the request [s of day]; 0 for pre-bookings, or
                   any time up to earliest_pickup with ``demand.prebooking_lead: file``
earliest_pickup    earliest pick-up time t_e [s of day]; = request_time for on-demand
origin_edge        SUMO edge id of the pick-up
origin_pos         offset on that edge [m]
destination_edge   SUMO edge id of the drop-off
destination_pos    offset on that edge [m]
=================  =====================================================================

Reading validates every row and names the file, line and column of the first problem; no
row is silently dropped. The file is UTF-8 (a byte-order mark is fine) or UTF-16 with a
byte-order mark; other encodings are refused with a message that says so.
"""

from __future__ import annotations

import csv
import io
import math
import random
import re
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass, replace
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


ID_PATTERN = re.compile(r"[A-Za-z0-9_.:-]{1,200}")
"""Allowed request ids: safe in every output (``;`` separates ids in the stop log, ``,``
separates CSV columns) and in SUMO's person ids."""


def decode_text(raw: bytes, where: str) -> str:
    """Text of a CSV input: UTF-8 (with or without a byte-order mark) or UTF-16 with a
    byte-order mark; anything else is refused with the encoding problem named."""
    if raw.startswith((b"\xff\xfe", b"\xfe\xff")):
        try:
            return raw.decode("utf-16")
        except UnicodeDecodeError:
            raise DemandError(
                f"{where} starts with a UTF-16 byte-order mark but is not valid UTF-16"
            ) from None
    if b"\x00" in raw[:4096]:
        raise DemandError(
            f"{where} contains NUL bytes: it looks like UTF-16 without a byte-order mark or a binary "
            "file; save it as UTF-8 CSV"
        )
    try:
        return raw.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        line = raw.count(b"\n", 0, exc.start) + 1
        raise DemandError(
            f"{where}, line {line}: byte 0x{raw[exc.start]:02x} is not UTF-8 (is the file Latin-1 / "
            "Windows-1252?); save it as UTF-8"
        ) from None


def read_requests(
    path: Path, *, edge_lengths: dict[str, float] | None = None, prebooking_times: bool = False
) -> list[Request]:
    """Read and validate a request CSV. With ``edge_lengths`` (edge id -> length) every
    edge must exist and every offset must lie on its edge. ``prebooking_times``: a
    pre-booked row may have any request time up to its earliest pick-up (else it must be 0).
    Line numbers in messages are the file's own (blank lines counted)."""
    if path.is_dir():
        raise DemandError(f"request file {path} is a folder, not a file")
    if not path.is_file():
        raise DemandError(f"request file {path} does not exist")
    try:
        raw = path.read_bytes()
    except OSError as exc:
        raise DemandError(f"request file {path} cannot be read: {exc.strerror or exc}") from None
    text = decode_text(raw, f"request file {path}")
    if not text.strip():
        raise DemandError(f"request file {path} is empty; the header must be {','.join(COLUMNS)}")
    reader = csv.reader(io.StringIO(text, newline=""))
    out: list[Request] = []
    seen: set[str] = set()
    try:
        header = [h.strip() for h in next(reader)]
        missing = [c for c in COLUMNS if c not in header]
        if missing:
            raise DemandError(
                f"request file {path}: missing column(s) {', '.join(missing)}; "
                f"the header must be {','.join(COLUMNS)}"
            )
        twice = sorted({h for h in header if header.count(h) > 1})
        if twice:
            raise DemandError(f"request file {path}: column(s) {', '.join(twice)} given twice in the header")
        for values in reader:
            line = reader.line_num
            if not values or all(not v.strip() for v in values):
                continue  # blank line
            if len(values) != len(header):
                raise DemandError(
                    f"request file {path}, line {line}: {len(values)} values but the header has "
                    f"{len(header)} columns"
                )
            row = dict(zip(header, values, strict=True))
            req = _parse_row(path, line, row, edge_lengths, prebooking_times)
            if req.id in seen:
                raise DemandError(f"request file {path}, line {line}: duplicate id {req.id!r}")
            seen.add(req.id)
            out.append(req)
    except csv.Error as exc:
        raise DemandError(f"request file {path}, line {reader.line_num}: not valid CSV ({exc})") from None
    if not out:
        raise DemandError(f"request file {path} has a header but no request rows")
    return sorted(out, key=lambda r: (r.request_time, r.earliest_pickup, r.id))


def _parse_row(
    path: Path, line: int, row: dict[str, str], edges: dict[str, float] | None, prebooking_times: bool
) -> Request:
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
        kind = RequestKind(row["kind"].strip())
    except ValueError:
        raise DemandError(f"{where}: kind = {row['kind']!r}; use on_demand or prebooked") from None
    rid = row["id"].strip()
    if not rid:
        raise DemandError(f"{where}: empty id")
    if not ID_PATTERN.fullmatch(rid):
        raise DemandError(
            f"{where}: id {rid!r} may contain only letters, digits and _ . : - (at most 200 characters)"
        )
    t_i, t_e = num("request_time"), num("earliest_pickup")
    if t_e < t_i:
        raise DemandError(
            f"{where}: earliest_pickup {t_e:g} is before request_time {t_i:g}; a request is made at "
            "or before its earliest pick-up"
        )
    if kind is RequestKind.ON_DEMAND and t_e != t_i:
        raise DemandError(f"{where}: an on_demand request needs earliest_pickup = request_time")
    if kind is RequestKind.PREBOOKED and t_i != 0 and not prebooking_times:
        raise DemandError(
            f"{where}: a prebooked request needs request_time 0, got {t_i:g}: with demand.prebooking_lead "
            "day_before every pre-booking is known before the run; set demand.prebooking_lead: file to "
            "use the file's request times"
        )
    positions = []
    for side in ("origin", "destination"):
        edge, off = row[f"{side}_edge"].strip(), num(f"{side}_pos")
        if not edge:
            raise DemandError(f"{where}: empty {side}_edge")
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


@dataclass(frozen=True)
class WindowSplit:
    """Requests of a file split by the simulated window ``[start, end)`` of earliest
    pick-ups: the ones outside are counted, so that no request goes missing unseen."""

    inside: list[Request]
    before: int
    after: int

    @property
    def outside(self) -> int:
        return self.before + self.after


def split_window(requests: Sequence[Request], start: float, end: float) -> WindowSplit:
    inside = [r for r in requests if start <= r.earliest_pickup < end]
    before = sum(r.earliest_pickup < start for r in requests)
    return WindowSplit(inside, before, len(requests) - len(inside) - before)


MAX_DRAWS = 100  # origin/destination draws per synthetic request


def synthetic_requests(
    edge_ids: Sequence[str],
    edge_lengths: Sequence[float],
    distance: Callable[[Position, Position], float],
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
        for _ in range(MAX_DRAWS):
            o = _random_position(edge_ids, edge_lengths, rng)
            d = _random_position(edge_ids, edge_lengths, rng)
            if o.edge != d.edge and distance(o, d) >= min_direct_distance:
                break
        else:  # the old behaviour kept the last, too short, draw without a word
            raise DemandError(
                f"demand.synthetic.min_direct_distance = {min_direct_distance:g} m: no trip that long "
                f"was found in {MAX_DRAWS} random draws on this net; lower it (the net may be smaller)"
            )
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


def _ranking(n: int, rng: random.Random) -> list[int]:
    """A seeded random order of ``range(n)``: the first ``k`` of it are a random ``k``-subset,
    and the subset of a smaller ``k`` lies inside that of a larger one."""
    order = list(range(n))
    rng.shuffle(order)
    return order


def sub_sample(requests: Sequence[Request], share: float, rng: random.Random) -> list[Request]:
    """A seeded random ``share`` of ``requests`` (``round(share * n)`` of them, at least one
    when there are any), in their original order. Different seeds give different request
    sets of the same size: the seed study's three 10 % sub-samples of one day."""
    if share >= 1:
        return list(requests)
    n = max(1, round(share * len(requests))) if requests else 0
    kept = set(_ranking(len(requests), rng)[:n])
    return [r for i, r in enumerate(requests) if i in kept]


def split_prebooked_nested(requests: Sequence[Request], share: float, rng: random.Random) -> list[Request]:
    """Like :func:`split_prebooked`, but from one seeded ranking of the requests, so the
    pre-bookers at a larger share include those at a smaller one (a share study then
    changes only the share, not who books)."""
    n = round(share * len(requests))
    chosen = set(_ranking(len(requests), rng)[:n])
    return [
        replace(r, kind=RequestKind.PREBOOKED, request_time=0.0) if i in chosen else r
        for i, r in enumerate(requests)
    ]
