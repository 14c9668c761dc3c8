"""The oracle's edge graph: a SUMO net read into turn arcs, and shortest-time trees on it.

Split out of :mod:`prebook_sumo.network.oracle` because reading the net (which edges a
passenger car may use, what each turn costs at its junction) and computing the
shortest-time trees (scipy's Dijkstra plus distances accumulated along each tree) are
pure functions of arrays, while the oracle is the stateful part that answers queries and
swaps edge times between batches.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import sumolib
from scipy.sparse import csgraph

from prebook_sumo.errors import NetworkError

VEHICLE_CLASS = "passenger"
# SUMO's router adds this to minor links (--weights.minor-penalty), and its vehicles do
# slow down there to yield; counting it brings our times to within ~3 % of SUMO's.
MINOR_LINK_PENALTY = 1.5
MINOR_LINK_STATES = frozenset("m=sw")


@dataclass(frozen=True, slots=True)
class Row:
    """Shortest-time tree from the end of one edge: time and distance to the end of
    every edge along the fastest path, and the predecessor edge for routes."""

    time: np.ndarray
    dist: np.ndarray
    pred: np.ndarray
    var: np.ndarray | None = None  # variance of the time, only with learned spreads


def read_passenger_edges(net_file: Path) -> tuple[Any, list[Any]]:
    """The sumolib net of ``net_file`` and its edges usable by passenger cars (no
    internal or special-function edges)."""
    if not net_file.is_file():
        raise NetworkError(
            f"network file {net_file} does not exist; set network.net_file to a SUMO "
            ".net.xml (build one with `prebook-sumo build-net`)"
        )
    try:
        net = sumolib.net.readNet(str(net_file), withInternal=True)
    except Exception as exc:  # sumolib raises assorted XML/parse errors
        raise NetworkError(f"network file {net_file} is not a readable SUMO net: {exc}") from None
    edges = [e for e in net.getEdges(withInternal=False) if e.getFunction() == "" and e.allows(VEHICLE_CLASS)]
    if not edges:
        raise NetworkError(f"network file {net_file} has no edges that passenger cars may use")
    return net, edges


def turn_arcs(
    net: Any,
    edges: list[Any],
    index: dict[str, int],
    free_time: np.ndarray,
    length: np.ndarray,
    minor_link_penalty: float,
) -> dict[tuple[int, int], tuple[float, float]]:
    """The fastest connection between each pair of consecutive edges ``(i, j)``: its
    time (junction-internal lanes, minor-link penalty, free-flow time of ``j``) and its
    length (internal lanes plus ``j``)."""
    best: dict[tuple[int, int], tuple[float, float]] = {}
    for i, e in enumerate(edges):
        for target, conns in e.getOutgoing().items():
            j = index.get(target.getID())
            if j is None:
                continue
            for conn in conns:
                if not (conn.getFromLane().allows(VEHICLE_CLASS) and conn.getToLane().allows(VEHICLE_CLASS)):
                    continue
                it, il = internal_time_length(net, conn)
                if conn.getState() in MINOR_LINK_STATES:
                    it += minor_link_penalty
                cand = (it + free_time[j], il + length[j])
                if (i, j) not in best or cand[0] < best[(i, j)][0]:
                    best[(i, j)] = cand
    return best


def shortest_rows(
    g_time: Any, g_dist: Any, sources: np.ndarray, edge_var: np.ndarray | None
) -> dict[int, Row]:
    """The shortest-time tree from the end of each source edge (``edge_var``: also the
    variance of each time, summed along the tree)."""
    time, pred = csgraph.dijkstra(g_time, directed=True, indices=sources, return_predecessors=True)
    n = g_time.shape[0]
    rows: dict[int, Row] = {}
    for k, src in enumerate(sources):
        p = pred[k].astype(np.int64)
        reach = p >= 0
        step = np.zeros(n)
        step[reach] = np.asarray(g_dist[p[reach], np.nonzero(reach)[0]]).ravel()
        step[~reach & ~np.isfinite(time[k])] = np.inf
        # float32 halves the cache of a big net (a row of 12k edges: 144 kB);
        # its ~1e-7 relative error is far below SUMO's step of 1 s
        var = None
        if edge_var is not None:
            step_v = np.where(reach, edge_var, 0.0)
            var = accumulate_along_tree(step_v, p).astype(np.float32)
        rows[int(src)] = Row(
            time=time[k].astype(np.float32),
            dist=accumulate_along_tree(step, p).astype(np.float32),
            pred=p.astype(np.int32),
            var=var,
        )
    return rows


def accumulate_along_tree(step: np.ndarray, pred: np.ndarray) -> np.ndarray:
    """Distance from the tree root to every node along the tree, by pointer jumping
    (O(n log depth), vectorised) instead of a Python walk per node.

    Invariant: ``dist[j]`` is the distance from ``anc[j]`` to ``j``; roots and unreachable
    nodes point to themselves.
    """
    idx = np.arange(len(step))
    anc = np.where(pred >= 0, pred, idx)
    dist = step.copy()
    while np.any(anc != anc[anc]):
        dist = dist + np.where(anc != idx, dist[anc], 0.0)
        anc = anc[anc]
    return dist


def edge_speed(edge: object) -> float:
    lanes = edge.getLanes()  # type: ignore[attr-defined]
    return max(lane.getSpeed() for lane in lanes)


def internal_time_length(net: object, conn: object) -> tuple[float, float]:
    """Time and length of the junction-internal lanes a connection drives through."""
    t = d = 0.0
    via = conn.getViaLaneID()  # type: ignore[attr-defined]
    seen = 0
    while via and seen < 8:
        lane = net.getLane(via)  # type: ignore[attr-defined]
        t += lane.getLength() / lane.getSpeed()
        d += lane.getLength()
        nxt = [c.getViaLaneID() for c in lane.getOutgoing() if c.getViaLaneID()]
        via = nxt[0] if nxt else ""
        seen += 1
    return t, d
