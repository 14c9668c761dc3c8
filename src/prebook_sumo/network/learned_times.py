"""Travel times learnt from the fleet's own drives: ``network.travel_times: learned``.

Snapshots of SUMO's edge times (``live``) miss most red-light waiting, and one global
correction cannot put the waits on the right legs. Here every edge the fleet drives
through is a measurement: the time from entering an edge to entering the next one, the
wait at the junction at its end included, minus the junction's fixed (internal-lane)
part the oracle adds anyway. From these:

* per hour of day (the previous hour counts half: the smoothing across hours), a prior
  per class of edge (ending at a traffic light, fast road, other): ``time = a · free-flow
  + b`` fitted by least squares (the wait at a signal adds seconds, it does not scale
  with the length), with the residual variance of the class;
* per edge, the mean and variance of its drives shrunk towards that prior (``PRIOR_WEIGHT``
  pseudo-drives), so an edge driven once moves a little and one driven fifty times speaks
  for itself;
* per turn (edge → next edge), the extra wait of that turn over the edge's mean (a left
  turn waits longer than the straight-on lane), shrunk towards 0.

The oracle plans on the mean plus z standard deviations of each leg (the quantile of
``network.learned_quantile``; variances summed along the path: independent edges),
and tells ETAs and measures detours on the mean (see ``SumoNetwork.set_learned_edge_times``).
Pure: no SUMO here; the co-simulation feeds road ids (``TraversalTracker``).

A run writes its sums to ``learned_times.npz`` (:func:`save_learned`) and a later run on the
same net can start from them (``network.learned_warm_start``, :func:`load_learned`): a city's
signal waits are much the same from one weekday to the next, and a run that starts knowing
them plans its first hours on them instead of on the hourly factors.
"""

from __future__ import annotations

import hashlib
import math
import zipfile
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from prebook_sumo.errors import ConfigError

PRIOR_WEIGHT = 3.0  # pseudo-drives of the class prior in each edge's (and turn's) estimate
PREVIOUS_HOUR_WEIGHT = 0.5  # the previous hour's drives count half in this hour's estimate
FAST_ROAD_SPEED = 19.0  # m/s: highways (FDR drive, Henry Hudson) form a class of their own
MIN_CLASS_DRIVES = 30  # fewer drives of a class: its prior is the fallback factor
MIN_FACTOR = 0.5  # a class prior never runs faster than half the free-flow time
LEARNED_FILE = "learned_times.npz"
_BIN_FIELDS = ("n", "s", "ss", "arc_n", "arc_s")


@dataclass(frozen=True, slots=True)
class Traversal:
    """One drive through ``edge`` (oracle index) into ``next_edge``, entered at ``t`` [s],
    lasting ``duration`` [s] until the next edge was entered."""

    edge: int
    next_edge: int
    t: float
    duration: float


@dataclass
class TraversalTracker:
    """Turns the road id of each fleet vehicle at each step into complete edge drives.

    A drive counts only if the vehicle was seen entering the edge from another one and
    did not stop to serve on it (pick-ups, drop-offs and parking add dwell, not driving
    time); junction-internal edges (``:...``) belong to the edge before them.
    """

    index: Mapping[str, int]
    _current: dict[str, tuple[int, float, bool]] = field(default_factory=dict)

    def step(self, t: float, roads: Mapping[str, str], stopped: Iterable[str] = ()) -> list[Traversal]:
        out = []
        for vid in [v for v in self._current if v not in roads]:
            del self._current[vid]  # left the simulation (or teleported away)
        for vid, road in roads.items():
            i = self.index.get(road)
            if i is None:
                continue  # on a junction: still in the drive of the edge before
            cur = self._current.get(vid)
            if cur is None:
                self._current[vid] = (i, t, False)  # first seen mid-edge: not a full drive
            elif cur[0] != i:
                if cur[2]:
                    out.append(Traversal(cur[0], i, cur[1], t - cur[1]))
                self._current[vid] = (i, t, True)
        for vid in stopped:
            cur = self._current.get(vid)
            if cur is not None:
                self._current[vid] = (cur[0], cur[1], False)
        return out


@dataclass
class _Bin:
    """Sums of one hour's drives: per edge count, sum and sum of squares of the edge time;
    per arc (turn) count and sum of the edge time of drives that took that turn."""

    n: np.ndarray
    s: np.ndarray
    ss: np.ndarray
    arc_n: np.ndarray
    arc_s: np.ndarray


@dataclass(frozen=True)
class LearnedEstimate:
    """What the oracle gets: per edge mean [s] and variance [s²], per arc the turn's extra
    wait [s], per edge the part of its mean spent waiting at its end (over the class's
    driving part ``a · free-flow``); and per edge class the fitted prior (for the KPIs)."""

    mean: np.ndarray
    var: np.ndarray
    turn_extra: np.ndarray
    wait: np.ndarray
    classes: dict[str, dict[str, float]]


@dataclass
class LearnedTimes:
    """Hourly statistics of the fleet's edge drives and the estimates made from them.

    ``arc_fixed`` is the oracle's fixed junction time of each arc (``arc_src[k]`` →
    ``arc_dst[k]``), subtracted from each drive so that the oracle's times of a path add
    up to the mean of its drives.
    """

    free_time: np.ndarray
    speed: np.ndarray
    signal: np.ndarray
    arc_of: Mapping[tuple[int, int], int]
    arc_fixed: np.ndarray
    arc_src: np.ndarray
    bins: dict[int, _Bin] = field(default_factory=dict)
    drives: int = 0

    def __post_init__(self) -> None:
        cls = np.where(self.speed >= FAST_ROAD_SPEED, 2, np.where(self.signal, 1, 0))
        self.edge_class = cls.astype(np.int64)

    CLASS_NAMES = ("other", "signal", "fast_road")

    def add(self, drive: Traversal) -> None:
        k = self.arc_of.get((drive.edge, drive.next_edge))
        if k is None:
            return  # not a turn of the oracle's graph (e.g. after a teleport)
        x = drive.duration - max(0.0, float(self.arc_fixed[k]))
        if not x > 0:
            return
        b = self.bin_of_hour(int(drive.t // 3600) % 24)
        i = drive.edge
        b.n[i] += 1
        b.s[i] += x
        b.ss[i] += x * x
        b.arc_n[k] += 1
        b.arc_s[k] += x
        self.drives += 1

    def estimate(self, t: float, fallback_factor: float) -> LearnedEstimate:
        """Edge means, variances and turn extras for time ``t``; classes without enough
        drives fall back to ``fallback_factor`` × free flow with a spread of 30 %."""
        h = int(t // 3600) % 24
        n, s, ss, arc_n, arc_s = self._combined(h)
        f = self.free_time
        prior = f * fallback_factor
        run = f * fallback_factor
        sigma2 = (0.3 * prior) ** 2
        classes: dict[str, dict[str, float]] = {}
        for c, name in enumerate(self.CLASS_NAMES):
            m = self.edge_class == c
            a, b, r2, drives = _fit_class(n[m], s[m], ss[m], f[m], fallback_factor)
            prior[m] = a * f[m] + b
            run[m] = a * f[m]
            if drives >= MIN_CLASS_DRIVES:
                sigma2[m] = r2
            classes[name] = {"drives": drives, "factor": a, "extra_s": b, "sd_s": math.sqrt(r2)}
        mean = (s + PRIOR_WEIGHT * prior) / (n + PRIOR_WEIGHT)
        within = np.where(n > 0, ss - s * s / np.maximum(n, 1e-12), 0.0)
        var = (np.maximum(within, 0.0) + PRIOR_WEIGHT * sigma2) / (n + PRIOR_WEIGHT)
        extra = (arc_s - arc_n * mean[self.arc_src]) / (arc_n + PRIOR_WEIGHT)
        mean = np.maximum(mean, f)
        wait = np.maximum(mean - np.maximum(run, f), 0.0)
        return LearnedEstimate(mean, var, extra, wait, classes)

    def bin_of_hour(self, h: int) -> _Bin:
        if h not in self.bins:
            ne, na = len(self.free_time), len(self.arc_fixed)
            self.bins[h] = _Bin(np.zeros(ne), np.zeros(ne), np.zeros(ne), np.zeros(na), np.zeros(na))
        return self.bins[h]

    def _combined(self, h: int) -> tuple[np.ndarray, ...]:
        ne, na = len(self.free_time), len(self.arc_fixed)
        out = [np.zeros(ne), np.zeros(ne), np.zeros(ne), np.zeros(na), np.zeros(na)]
        for hour, w in ((h, 1.0), ((h - 1) % 24, PREVIOUS_HOUR_WEIGHT)):
            b = self.bins.get(hour)
            if b is not None:
                for acc, x in zip(out, (b.n, b.s, b.ss, b.arc_n, b.arc_s), strict=True):
                    acc += w * x
        return tuple(out)


def _fit_class(
    n: np.ndarray, s: np.ndarray, ss: np.ndarray, f: np.ndarray, fallback: float
) -> tuple[float, float, float, float]:
    """Weighted least squares of edge time = a · free + b over a class's drives, from
    per-edge sums; b >= 0 and a >= MIN_FACTOR (else a ratio fit). Returns a, b, the
    residual variance per drive and the (weighted) number of drives."""
    drives = float(n.sum())
    if drives < MIN_CLASS_DRIVES:
        return fallback, 0.0, float(np.mean((0.3 * fallback * f) ** 2)) if len(f) else 0.0, drives
    sf, sff, st, sft = float((n * f).sum()), float((n * f * f).sum()), float(s.sum()), float((f * s).sum())
    det = drives * sff - sf * sf
    a, b = st / sf, 0.0
    if det > 1e-9 * drives * sff:
        a2 = (drives * sft - sf * st) / det
        b2 = (st - a2 * sf) / drives
        if a2 >= MIN_FACTOR and b2 >= 0:
            a, b = a2, b2
    a = max(a, MIN_FACTOR)
    pred = a * f + b
    r2 = float((ss - 2 * pred * s + n * pred * pred).sum()) / drives
    return a, b, max(r2, 0.0), drives


def net_fingerprint(edge_ids: Sequence[str], arc_src: np.ndarray) -> int:
    """A checksum of the oracle's edges and turns: sums learnt on one net mean nothing on another."""
    h = hashlib.sha256("\n".join(edge_ids).encode())
    h.update(np.ascontiguousarray(arc_src, dtype=np.int64).tobytes())
    return int.from_bytes(h.digest()[:7], "big")


def save_learned(path: Path, model: LearnedTimes, fingerprint: int, residuals: Sequence[float]) -> None:
    """The hourly sums of ``model`` and the fleet's standardized errors (which set z), compressed
    (hours without drives are left out)."""
    arrays: dict[str, Any] = {
        "fingerprint": np.array(fingerprint, dtype=np.int64),
        "drives": np.array(model.drives, dtype=np.int64),
        "residuals": np.asarray(residuals, dtype=np.float64),
    }
    for h, b in model.bins.items():
        for name in _BIN_FIELDS:
            arrays[f"h{h:02d}_{name}"] = getattr(b, name)
    tmp = path.with_name(path.name + ".tmp")
    with tmp.open("wb") as fh:
        np.savez_compressed(fh, **arrays)
    tmp.replace(path)


def load_learned(path: Path, model: LearnedTimes, fingerprint: int) -> list[float]:
    """Add the sums saved in ``path`` to ``model``; return the saved standardized errors.
    A file of another net, or not written by :func:`save_learned`, is a config error."""
    key = "network.learned_warm_start"
    try:
        with path.open("rb") as fh, np.load(fh, allow_pickle=False) as data:
            arrays = {k: data[k] for k in data.files}
    except (OSError, ValueError, zipfile.BadZipFile, EOFError) as exc:
        raise ConfigError(f"{key} = {path}: not a learned_times.npz written by a run ({exc})") from None
    if "fingerprint" not in arrays or "drives" not in arrays:
        raise ConfigError(f"{key} = {path}: not a learned_times.npz written by a run (no fingerprint)")
    if int(arrays["fingerprint"]) != fingerprint:
        raise ConfigError(
            f"{key} = {path} was learnt on another net (its edges and turns differ from "
            "network.net_file's): use a file written by a run on this net"
        )
    ne, na = len(model.free_time), len(model.arc_fixed)
    for h in range(24):
        parts = [arrays.get(f"h{h:02d}_{name}") for name in _BIN_FIELDS]
        if all(p is None for p in parts):
            continue
        sizes = (ne, ne, ne, na, na)
        if any(
            p is None or p.shape != (size,) or not np.isfinite(p).all()
            for p, size in zip(parts, sizes, strict=True)
        ):
            raise ConfigError(f"{key} = {path}: hour {h} is damaged (missing, mis-sized or non-finite sums)")
        b = model.bin_of_hour(h)
        for name, p in zip(_BIN_FIELDS, parts, strict=True):
            getattr(b, name)[:] += p
    model.drives += int(arrays["drives"])
    return [float(x) for x in arrays.get("residuals", np.zeros(0))]
