"""Leg matrices: the oracle's times and distances between many positions at once.

The compiled bundle search (:mod:`prebook_sumo.planning.kernel`) needs all legs between a
batch's positions as arrays. A module of its own because it is a vectorised twin of
:meth:`SumoNetwork.free_flow_time` / :meth:`SumoNetwork.distance`: it must repeat their
floating-point operations exactly (the kernel's results are checked against the reference
search), and keeping the two side by side in one class made the oracle too long to read.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING

import numpy as np

from prebook_sumo.errors import NetworkError
from prebook_sumo.model import Position

if TYPE_CHECKING:
    from prebook_sumo.network.oracle import SumoNetwork


def leg_matrices(net: SumoNetwork, positions: Sequence[Position]) -> tuple[np.ndarray, np.ndarray]:
    """Free-flow times and distances between all ``positions`` (rows: from), each entry
    computed with the same floating-point operations as
    :meth:`~SumoNetwork.free_flow_time` / :meth:`~SumoNetwork.distance`."""
    e = np.array([net._idx(p.edge) for p in positions], dtype=np.int64)
    x = np.array([p.offset for p in positions], dtype=np.float64)
    n = len(positions)
    speed, length, edge_time = net._run_speed[e], net.length[e], net.edge_time[e]
    wait = net.edge_wait[e]
    row_t = np.empty((n, n))
    row_d = np.empty((n, n))
    src_of: dict[int, list[int]] = {}
    for k, i in enumerate(e.tolist()):
        src_of.setdefault(i, []).append(k)
    for i, ks in src_of.items():
        row = net._row(i)
        row_t[ks] = row.time[e].astype(np.float64)
        row_d[ks] = row.dist[e].astype(np.float64)
    same = e[:, None] == e[None, :]
    backward = same & (x[None, :] < x[:, None])
    for r in np.nonzero(backward.any(axis=1))[0].tolist():
        lt, ld, _ = net._loop_of(int(e[r]))
        row_t[r, backward[r]] = lt
        row_d[r, backward[r]] = ld
    rest_t = ((length - x) / speed + wait)[:, None]
    rest_d = (length - x)[:, None]
    time = rest_t + row_t - edge_time[None, :] + (x / speed)[None, :]
    dist = rest_d + row_d - length[None, :] + x[None, :]
    forward = same & ~backward
    d_on = x[None, :] - x[:, None]
    time[forward] = (d_on / speed[:, None])[forward]
    dist[forward] = d_on[forward]
    if net._spread():
        time = time + net.z * np.sqrt(np.maximum(_var_matrix(net, e, x, same, backward, forward), 0.0))
    if not np.all(np.isfinite(time)):
        raise NetworkError(f"some positions cannot reach each other in {net.net_file}")
    return time, dist


def _var_matrix(
    net: SumoNetwork,
    e: np.ndarray,
    x: np.ndarray,
    same: np.ndarray,
    backward: np.ndarray,
    forward: np.ndarray,
) -> np.ndarray:
    """The variances of :func:`leg_matrices`' times, as :meth:`SumoNetwork._var_between` computes them."""
    length, ev = net.length[e], net.edge_var[e]
    row_v = np.empty((len(e), len(e)))
    for k, i in enumerate(e.tolist()):
        row_v[k] = net._row(i).var[e].astype(np.float64)  # type: ignore[index]
    for r in np.nonzero(backward.any(axis=1))[0].tolist():
        row_v[r, backward[r]] = net._loop_var(int(e[r]))
    var = ((length - x) / length * ev)[:, None] + row_v - ev[None, :] + (x / length * ev)[None, :]
    d_on = x[None, :] - x[:, None]
    var[forward] = (d_on / length[:, None] * ev[:, None])[forward]
    return var
