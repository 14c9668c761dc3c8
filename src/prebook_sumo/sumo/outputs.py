"""SUMO's own outputs of a resumed run, joined to those of the run before it stopped.

A SUMO resumed from a saved state writes its outputs anew from the checkpoint's time on:
``tripinfo.xml`` lists only the trips that end after it, ``edgedata*.xml.gz`` start a new
interval there. The stopped process's files hold the rest, and more: what it simulated
after the checkpoint, which the resumed run simulates again. So before the resumed SUMO
starts, :func:`cut_output` keeps their elements before the checkpoint in ``*.before-resume``
(after those an earlier resume kept there, if that resumed run was killed), and once it has
closed, :func:`join_output` puts them in front of its own:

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


def cut_output(path: Path, until: float, started: tuple[float, Mapping[str, int]] | None = None) -> None:
    """Before a resumed SUMO starts: move what the stopped process wrote into ``path`` before
    the checkpoint at ``until`` to ``path`` + ``.before-resume`` (after what an earlier
    resume kept there, if that resumed run was killed before joining). ``started``: the
    time and the vehicles on each edge of the state the stopped process itself had been
    resumed from (its first interval's ``entered`` is corrected by them)."""
    before = path.with_name(path.name + BEFORE_RESUME)
    rule = _rule(path.name, until)
    if not path.is_file():
        return
    if rule is None:  # sumo.log: kept as it is
        path.replace(before)
        return
    tag, keep_before, _ = rule
    if tag == "interval":
        _warn_spanning(path, until)
    sources: list[tuple[Path, Keep]] = [(before, _all)] if before.is_file() else []
    tmp = path.with_name(f".{path.name}.cut")
    with _open(tmp, "wt") as out:
        for source, keep in [*sources, (path, keep_before)]:
            fix = started if source is path and tag == "interval" else None
            _copy_blocks(source, tag, keep, out, fix)
    tmp.replace(before)
    path.unlink()


def join_output(path: Path, until: float, on_edges: Mapping[str, int] | None = None) -> bool:
    """After the resumed SUMO closed: ``path`` (what it wrote) joined after ``path`` +
    ``.before-resume`` (:func:`cut_output`), which is removed; whether there was a join.
    ``on_edges``: the vehicles this edgeData counts on each edge in the state the resumed
    SUMO started from at ``until`` (placed there, not entered)."""
    before = path.with_name(path.name + BEFORE_RESUME)
    rule = _rule(path.name, until)
    if rule is None or not (before.is_file() and path.is_file()):
        return False
    tag, _, keep_after = rule
    tmp = path.with_name(f".{path.name}.joined")
    with _open(tmp, "wt") as out:
        header, footer = [], []
        for kind, lines, _ in _blocks(path, tag):
            if kind == "header":
                header = lines
            elif kind == "footer":
                footer = lines
        out.writelines(header)
        _copy_blocks(before, tag, _all, out, None)
        fix = (until, on_edges) if on_edges and tag == "interval" else None
        _copy_blocks(path, tag, keep_after, out, fix)
        out.writelines(footer)
    tmp.replace(path)
    before.unlink()
    return True


def _rule(name: str, until: float) -> tuple[str, Keep, Keep] | None:
    """The element of a SUMO output, which of the stopped run's to keep, which of the resumed's."""
    if name.startswith("tripinfo"):
        return "tripinfo", lambda a: 0 <= _f(a, "arrival") <= until, _all
    if name.startswith("edgedata"):
        return "interval", lambda a: _f(a, "end") <= until + 1e-6, lambda a: _f(a, "begin") >= until - 1e-6
    if name.startswith("fcd"):
        return "timestep", lambda a: _f(a, "time") <= until + 1e-6, lambda a: _f(a, "time") > until + 1e-6
    return None


def _copy_blocks(
    source: Path, tag: str, keep: Keep, out: IO[str], placed: tuple[float, Mapping[str, int]] | None
) -> None:
    """Write the elements of ``source`` that ``keep`` accepts; the interval that begins at
    ``placed[0]`` without the vehicles SUMO placed on each edge then."""
    try:
        for kind, lines, attrs in _blocks(source, tag):
            if kind == "block" and keep(attrs):
                first = placed is not None and abs(_f(attrs, "begin") - placed[0]) < 1e-6
                out.writelines(_uncount(lines, placed[1]) if first and placed else lines)
    except (EOFError, OSError) as exc:  # killed hard: SUMO never closed the file
        log.warning("%s ends early (%s): its elements after that point are missing", source.name, exc)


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
    """Gzip for the files SUMO writes gzipped (``*.gz``, also our ``.cut``/``.joined``/
    ``.before-resume`` copies of them)."""
    name = path.name
    for suffix in (BEFORE_RESUME, ".cut", ".joined"):
        name = name.removesuffix(suffix)
    if name.endswith(".gz"):
        return gzip.open(path, mode, encoding="utf-8")  # type: ignore[return-value]
    return path.open(mode, encoding="utf-8")
