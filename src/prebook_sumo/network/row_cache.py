"""A net's shortest-time rows on disk, computed once and shared by every later run.

Why: on the Manhattan net (11,735 edges) a whole day asks for nearly every edge's
Dijkstra row, ~2 minutes of one core in each run, and the runs of a study (108 in the
seed grid) all ask for the same rows: free-flow rows depend only on the net and the
arc weights, never on the run (the hourly factor multiplies them afterwards). The store
holds all rows as memory-mapped ``.npy`` files (time and distance float32, predecessor
int32: 12 bytes per pair, ~1.7 GB for Manhattan), so runs in parallel share one copy in
the page cache, and a run reads only the rows it needs.

The store's folder name is a hash of the arc graph (edges, turns, their times and
lengths), so another net, another ``minor_link_penalty`` or a rebuilt net never reads a
stale store; a store being written is invisible until complete (written under a
temporary name, then renamed). Rows stored are exactly what
:func:`~prebook_sumo.network.edge_graph.shortest_rows` returns, so a run plans the same
with or without the store. Only free-flow rows are stored: live or learned edge times
replace the graph, and the oracle then computes its rows in memory again.
"""

from __future__ import annotations

import hashlib
import json
import os
import shutil
from pathlib import Path
from typing import Any

import numpy as np

from prebook_sumo.errors import NetworkError
from prebook_sumo.network.edge_graph import Row, shortest_rows

__all__ = ["RowStore", "graph_key"]

CHUNK = 512
"""Sources per Dijkstra call while the store is built."""


def graph_key(g_time: Any, g_dist: Any) -> str:
    """A hash of the arc graph the rows are computed on (structure and weights)."""
    h = hashlib.sha256()
    for g in (g_time, g_dist):
        for a in (g.indptr, g.indices, g.data):
            h.update(np.ascontiguousarray(a).tobytes())
    h.update(str(g_time.shape).encode())
    return h.hexdigest()[:20]


class RowStore:
    """All shortest-time rows of one arc graph, memory-mapped from ``folder``."""

    def __init__(self, folder: Path) -> None:
        self.folder = folder
        # plain arrays over the maps: a memmap's own indexing runs Python code per access
        self.time = np.asarray(np.load(folder / "time.npy", mmap_mode="r"))
        self.dist = np.asarray(np.load(folder / "dist.npy", mmap_mode="r"))
        self.pred = np.asarray(np.load(folder / "pred.npy", mmap_mode="r"))

    def row(self, i: int) -> Row:
        return Row(time=self.time[i], dist=self.dist[i], pred=self.pred[i], var=None)

    @classmethod
    def open_or_build(cls, cache_dir: Path, g_time: Any, g_dist: Any, *, label: str = "") -> RowStore:
        """The store of this graph under ``cache_dir``, built first if it is not there."""
        key = graph_key(g_time, g_dist)
        folder = Path(cache_dir) / f"rows-{key}"
        if not (folder / "done.json").is_file():
            _build(folder, g_time, g_dist, label)
        try:
            return cls(folder)
        except (OSError, ValueError) as exc:
            raise NetworkError(
                f"network.row_cache: {folder} is damaged ({exc}); delete that folder and run again"
            ) from None


def _build(folder: Path, g_time: Any, g_dist: Any, label: str) -> None:
    n = g_time.shape[0]
    try:
        folder.parent.mkdir(parents=True, exist_ok=True)
        tmp = folder.parent / f".{folder.name}.{os.getpid()}.tmp"
        shutil.rmtree(tmp, ignore_errors=True)
        tmp.mkdir()
    except OSError as exc:
        where = folder.parent
        raise NetworkError(f"network.row_cache: cannot write under {where} ({exc.strerror})") from None
    fmt = np.lib.format
    time = fmt.open_memmap(tmp / "time.npy", mode="w+", dtype=np.float32, shape=(n, n))
    dist = fmt.open_memmap(tmp / "dist.npy", mode="w+", dtype=np.float32, shape=(n, n))
    pred = fmt.open_memmap(tmp / "pred.npy", mode="w+", dtype=np.int32, shape=(n, n))
    for lo in range(0, n, CHUNK):
        sources = np.arange(lo, min(n, lo + CHUNK), dtype=np.int64)
        for i, row in shortest_rows(g_time, g_dist, sources, None).items():
            time[i], dist[i], pred[i] = row.time, row.dist, row.pred
    for m in (time, dist, pred):
        m.flush()
    del time, dist, pred
    (tmp / "done.json").write_text(json.dumps({"edges": n, "net": label}) + "\n")
    try:
        os.replace(tmp, folder)
    except OSError:  # another run finished the same store first: keep that one
        shutil.rmtree(tmp, ignore_errors=True)
