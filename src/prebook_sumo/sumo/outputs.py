"""SUMO's own outputs of a resumed run, joined to those of the run before it stopped.

A SUMO resumed from a saved state writes its outputs anew from the checkpoint's time on:
``tripinfo.xml`` lists only the trips that end after it, ``edgedata*.xml.gz`` start a new
interval there. The stopped process's files (renamed ``*.before-resume``) hold the rest, and
more: what it simulated after the checkpoint, which the resumed run simulates again. So
each file is joined from its elements, by time:

* edgeData (``<interval begin end>``): the stopped run's intervals that end by the
  checkpoint, then the resumed run's. Checkpoints fall on ends of edgeData periods (see
  :class:`~prebook_sumo.simulation.checkpoint.Schedule`), so the intervals are the same as
  an uninterrupted run's; an interval of another period that spans the checkpoint (the
  hourly emissions) keeps only its part after it, and a warning says so. SUMO counts the
  vehicles it places on their lanes from the state as having ``entered`` those edges: the
  first resumed interval is corrected by the vehicles on each edge in the saved state;
* tripinfo (``<tripinfo arrival>``): the trips that arrived by the checkpoint, then the
  resumed run's (every trip still running at the checkpoint is in SUMO's state);
* FCD (``<timestep time>``): the stopped run's steps up to the checkpoint, then the resumed
  run's after it.

SUMO writes one element per line, or a block closed on its own line; the files are read
line by line, so a day of output is never held in memory.
"""

from __future__ import annotations

import gzip
import logging
import re
from collections.abc import Callable, Iterator, Mapping
from pathlib import Path
from typing import IO

log = logging.getLogger(__name__)

BEFORE_RESUME = ".before-resume"  # suffix of the stopped process's files
_ATTR = re.compile(r'(\w+)="([^"]*)"')
Keep = Callable[[dict[str, str]], bool]


def join_output(path: Path, until: float, on_edges: Mapping[str, int] | None = None) -> bool:
    """Join ``path`` (written by the resumed SUMO) with ``path`` + ``.before-resume`` (the
    stopped one's) at the checkpoint's time ``until``; whether a join was done (False:
    not a file SUMO resumes, or one of them is missing). ``on_edges``: the vehicles this
    edgeData counts on each edge in the saved state (not entered, but placed there)."""
    before = path.with_name(path.name + BEFORE_RESUME)
    if not (before.is_file() and path.is_file()):
        return False
    name = path.name
    if name.startswith("tripinfo"):
        rule: tuple[str, Keep, Keep] = ("tripinfo", lambda a: 0 <= _f(a, "arrival") <= until, _all)
    elif name.startswith("edgedata"):
        rule = ("interval", lambda a: _f(a, "end") <= until + 1e-6, lambda a: _f(a, "begin") >= until - 1e-6)
        _warn_spanning(before, until)
    elif name.startswith("fcd"):
        rule = ("timestep", lambda a: _f(a, "time") <= until + 1e-6, lambda a: _f(a, "time") > until + 1e-6)
    else:
        return False
    tag, keep_before, keep_after = rule
    tmp = path.with_name(f".{name}.joined")
    with _open(tmp, "wt") as out:
        header, footer = [], []
        for kind, lines, _ in _blocks(path, tag):
            if kind == "header":
                header = lines
            elif kind == "footer":
                footer = lines
        out.writelines(header)
        for source, keep in ((before, keep_before), (path, keep_after)):
            try:
                for kind, lines, attrs in _blocks(source, tag):
                    if kind == "block" and keep(attrs):
                        placed = (
                            source is path and tag == "interval" and abs(_f(attrs, "begin") - until) < 1e-6
                        )
                        out.writelines(_uncount(lines, on_edges) if placed and on_edges else lines)
            except (EOFError, OSError) as exc:  # killed hard: SUMO never closed the file
                log.warning("%s ends early (%s): its elements after that point are missing", source.name, exc)
        out.writelines(footer)
    tmp.replace(path)
    return True


def _blocks(path: Path, tag: str) -> Iterator[tuple[str, list[str], dict[str, str]]]:
    """("header", lines), then ("block", lines, attributes) per element ``tag``, then
    ("footer", lines): the file's parts in order."""
    opening, closing = f"<{tag} ", f"</{tag}>"
    part: list[str] = []
    attrs: dict[str, str] = {}
    in_block, seen = False, False
    with _open(path, "rt") as fh:
        for line in fh:
            text = line.lstrip()
            if not in_block and text.startswith(opening):
                if not seen:
                    yield "header", part, {}
                    seen = True
                part, attrs = [line], dict(_ATTR.findall(text.split(">", 1)[0]))
                in_block = not text.rstrip().endswith("/>")
                if not in_block:
                    yield "block", part, attrs
                    part = []
            elif in_block:
                part.append(line)
                if text.startswith(closing):
                    yield "block", part, attrs
                    part, in_block = [], False
            else:
                part.append(line)
    yield ("footer" if seen else "header"), part, {}


_ENTERED = re.compile(r'(<edge id="([^"]+)"[^>]* entered=")(\d+)"')


def _uncount(lines: list[str], on_edges: Mapping[str, int]) -> list[str]:
    def fix(m: re.Match[str]) -> str:
        n = int(m.group(3)) - on_edges.get(m.group(2), 0)
        return f'{m.group(1)}{max(n, 0)}"'

    return [_ENTERED.sub(fix, line) for line in lines]


def vehicles_on_edges(state_file: Path, vtype: str | None = None) -> dict[str, int]:
    """The vehicles (of ``vtype`` only, if given) on each edge's lanes in a saved state."""
    types: dict[str, str] = {}
    lanes: list[tuple[str, list[str]]] = []
    lane = ""
    with _open(state_file, "rt") as fh:
        for line in fh:
            text = line.lstrip()
            if text.startswith("<vehicle "):
                a = dict(_ATTR.findall(text.split(">", 1)[0]))
                types[a.get("id", "")] = a.get("type", "")
            elif text.startswith("<lane "):
                lane = dict(_ATTR.findall(text)).get("id", "")
            elif text.startswith("<vehicles ") and lane:
                lanes.append((lane, dict(_ATTR.findall(text)).get("value", "").split()))
    out: dict[str, int] = {}
    for lane_id, vehicles in lanes:
        edge = lane_id.rsplit("_", 1)[0]
        n = sum(vtype is None or types.get(v) == vtype for v in vehicles)
        if n:
            out[edge] = out.get(edge, 0) + n
    return out


def _warn_spanning(before: Path, until: float) -> None:
    for kind, _, attrs in _blocks(before, "interval"):
        if kind == "block" and _f(attrs, "begin") < until - 1e-6 < _f(attrs, "end") - 2e-6:
            log.warning(
                "%s: its interval [%s, %s) spans the checkpoint at %g; the resumed run's file has only "
                "its part after the checkpoint",
                before.name.removesuffix(BEFORE_RESUME),
                attrs["begin"],
                attrs["end"],
                until,
            )
            return


def _f(attrs: dict[str, str], key: str) -> float:
    return float(attrs.get(key, "nan"))


def _all(attrs: dict[str, str]) -> bool:
    return True


def _open(path: Path, mode: str) -> IO[str]:
    name = path.name.removesuffix(BEFORE_RESUME).removeprefix(".").removesuffix(".joined")
    if name.endswith(".gz"):
        return gzip.open(path, mode, encoding="utf-8")  # type: ignore[return-value]
    return path.open(mode, encoding="utf-8")
