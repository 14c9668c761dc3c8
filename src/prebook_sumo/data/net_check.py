"""Strong connectivity of a SUMO net's passenger edge graph: the check every build ends with.

Split out of :mod:`prebook_sumo.data.netbuild` because it is a question about any net (is
every trip possible on it?), asked by the build's pruning passes and by ``check_net`` on a
net built elsewhere, while netbuild is about running netconvert.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import scipy.sparse as sp
import sumolib
from scipy.sparse import csgraph

VEHICLE_CLASS = "passenger"


@dataclass(frozen=True)
class ComponentStats:
    """Strong connectivity of a net's passenger edge graph (turn-aware). ``outside``: the
    edges to remove (not in the largest component, or not for passenger cars)."""

    n_edges: int
    n_components: int
    largest: int
    outside: list[str]


def component_stats(net_file: Path) -> ComponentStats:
    """Strongly connected components of the passenger edges, joined by connections
    whose lanes allow passenger cars (the graph :class:`~prebook_sumo.network.oracle.SumoNetwork`
    routes on). ``outside``: all non-internal edges not in the largest component."""
    net = sumolib.net.readNet(str(net_file), withInternal=False)
    all_edges = [e for e in net.getEdges(withInternal=False) if e.getFunction() != "internal"]
    edges = [e for e in all_edges if e.getFunction() == "" and e.allows(VEHICLE_CLASS)]
    index = {e.getID(): i for i, e in enumerate(edges)}
    rows, cols = [], []
    for i, e in enumerate(edges):
        for target, conns in e.getOutgoing().items():
            j = index.get(target.getID())
            if j is not None and any(
                c.getFromLane().allows(VEHICLE_CLASS) and c.getToLane().allows(VEHICLE_CLASS) for c in conns
            ):
                rows.append(i)
                cols.append(j)
    n = len(edges)
    if n == 0:
        return ComponentStats(0, 0, 0, [e.getID() for e in all_edges])
    graph = sp.csr_matrix((np.ones(len(rows)), (rows, cols)), shape=(n, n))
    n_comp, labels = csgraph.connected_components(graph, directed=True, connection="strong")
    big = int(np.argmax(np.bincount(labels)))
    keep = {edges[i].getID() for i in np.nonzero(labels == big)[0]}
    outside = [e.getID() for e in all_edges if e.getID() not in keep]
    return ComponentStats(n, int(n_comp), len(keep), outside)


def check_net(net_file: Path) -> ComponentStats:
    """Strong-connectivity check of a built net (``n_components == 1`` when usable)."""
    return component_stats(Path(net_file))
