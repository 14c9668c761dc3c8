"""Leg matrices: the oracle's times and distances between many positions at once.

The compiled bundle search (:mod:`prebook_sumo.planning.kernel`) needs all legs between a
batch's positions as arrays. A module of its own because it is a vectorised twin of
:meth:`SumoNetwork.free_flow_time` / :meth:`SumoNetwork.distance`: it must repeat their
floating-point operations exactly (the kernel's results are checked against the reference
search), and keeping the two side by side in one class made the oracle too long to read.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import TYPE_CHECKING

import numpy as np
from numba import njit

from prebook_sumo.errors import NetworkError
from prebook_sumo.model import Position

if TYPE_CHECKING:
    from prebook_sumo.network.oracle import SumoNetwork


def leg_matrices(net: SumoNetwork, positions: Sequence[Position]) -> tuple[np.ndarray, np.ndarray]:
    """Free-flow times and distances between all ``positions`` (rows: from), each entry
    computed with the same floating-point operations as
    :meth:`~SumoNetwork.free_flow_time` / :meth:`~SumoNetwork.distance`."""
    return leg_block(net, positions, positions)


def leg_block(
    net: SumoNetwork, sources: Sequence[Position], targets: Sequence[Position]
) -> tuple[np.ndarray, np.ndarray]:
    """Free-flow times and distances from each of ``sources`` (rows) to each of
    ``targets`` (columns), bit for bit as :meth:`~SumoNetwork.free_flow_time` /
    :meth:`~SumoNetwork.distance` compute them."""
    return LegTargets(net, targets).rows(sources)


class LegTargets:
    """Legs into a fixed set of target positions, from any sources asked later.

    Filled by one compiled pass per call (:func:`_fill`): an online batch asks for ~600 x
    600 legs, and the numpy version of the same formula (a gather per source edge, then ten
    whole-matrix temporaries) was 7 % of a Manhattan day; the offline plan asks for one row
    at a time, against the same targets, thousands of times (so the targets' arrays are
    prepared once)."""

    def __init__(self, net: SumoNetwork, targets: Sequence[Position]) -> None:
        self.net = net
        self.ec = np.array([net._idx(p.edge) for p in targets], dtype=np.int64)
        self.xc = np.array([p.offset for p in targets], dtype=np.float64)
        self._lowest: dict[int, float] = {}  # per target edge: the smallest target offset
        for i, xi in zip(self.ec.tolist(), self.xc.tolist(), strict=True):
            self._lowest[i] = min(self._lowest.get(i, xi), xi)
        # columns visited in the order of their edges: the reads of a stored row then run
        # forward through memory (2-3x faster on Manhattan's rows of 47 kB)
        self._by_edge = np.argsort(self.ec, kind="stable")
        speed = net._run_speed
        self._cols = (speed[self.ec], net.length[self.ec], net.edge_time[self.ec])

    def rows(self, sources: Sequence[Position]) -> tuple[np.ndarray, np.ndarray]:
        """(times, distances), shape (len(sources), len(targets))."""
        net, ec, xc = self.net, self.ec, self.xc
        er = np.array([net._idx(p.edge) for p in sources], dtype=np.int64)
        xr = np.array([p.offset for p in sources], dtype=np.float64)
        # the way around the block back onto the own edge, for rows that need it (a
        # target on the same edge lies behind them); NaN elsewhere, never read there
        loop_t = np.full(len(er), np.nan)
        loop_d = np.full(len(er), np.nan)
        lowest = self._lowest
        for r, (i, xi) in enumerate(zip(er.tolist(), xr.tolist(), strict=True)):
            if lowest.get(i, math.inf) < xi:
                loop_t[r], loop_d[r], _ = net._loop_of(i)
        store = net._store
        if store is not None:
            # every row comes from the store: gather straight from its maps
            t_rows, d_rows, row_of, col_of = store.time, store.dist, er, ec
        else:
            rows_of = list(dict.fromkeys(er.tolist()))
            net.warm(rows_of)  # the missing rows in one Dijkstra call, not one call each
            where = {i: k for k, i in enumerate(rows_of)}
            rows = [net._row(i) for i in rows_of]
            t_rows = np.stack([row.time[ec] for row in rows]) if rows else np.empty((0, 0))
            d_rows = np.stack([row.dist[ec] for row in rows]) if rows else np.empty((0, 0))
            row_of = np.array([where[i] for i in er.tolist()], dtype=np.int64)
            col_of = np.arange(len(ec), dtype=np.int64)
        speed = net._run_speed
        time, dist = _fill(
            t_rows, d_rows, row_of, col_of, self._by_edge, er, xr, ec, xc,
            speed[er], net.length[er], net.edge_wait[er], *self._cols, loop_t, loop_d,
        )  # fmt: skip
        if net._spread():
            time = time + net.z * np.sqrt(np.maximum(_var_block(net, er, xr, ec, xc), 0.0))
        if not np.all(np.isfinite(time)):
            raise NetworkError(f"some positions cannot reach each other in {net.net_file}")
        return time, dist


@njit(cache=True)
def _fill(
    t_rows: np.ndarray,
    d_rows: np.ndarray,
    row_of: np.ndarray,
    col_of: np.ndarray,
    by_edge: np.ndarray,
    er: np.ndarray,
    xr: np.ndarray,
    ec: np.ndarray,
    xc: np.ndarray,
    speed_r: np.ndarray,
    length_r: np.ndarray,
    wait_r: np.ndarray,
    speed_c: np.ndarray,
    length_c: np.ndarray,
    edge_time_c: np.ndarray,
    loop_t: np.ndarray,
    loop_d: np.ndarray,
) -> tuple[np.ndarray, np.ndarray]:
    """Every entry as :meth:`SumoNetwork._between_mean` computes it, operation by
    operation: on the own edge ahead a plain drive; else the rest of the own edge, the
    stored row (or the loop around the block) minus the target edge, plus the way onto
    the target position. ``t_rows[row_of[r], col_of[c]]`` is the stored row entry;
    ``by_edge`` is the order in which columns are filled."""
    n, m = er.shape[0], ec.shape[0]
    time = np.empty((n, m))
    dist = np.empty((n, m))
    into_t = xc / speed_c
    for r in range(n):
        rest_t = (length_r[r] - xr[r]) / speed_r[r] + wait_r[r]
        rest_d = length_r[r] - xr[r]
        a = row_of[r]
        for c in by_edge:
            if ec[c] == er[r]:
                if xc[c] >= xr[r]:
                    d_on = xc[c] - xr[r]
                    time[r, c] = d_on / speed_r[r]
                    dist[r, c] = d_on
                    continue
                mid_t = loop_t[r]
                mid_d = loop_d[r]
            else:
                mid_t = np.float64(t_rows[a, col_of[c]])
                mid_d = np.float64(d_rows[a, col_of[c]])
            time[r, c] = rest_t + mid_t - edge_time_c[c] + into_t[c]
            dist[r, c] = rest_d + mid_d - length_c[c] + xc[c]
    return time, dist


def _var_block(
    net: SumoNetwork, er: np.ndarray, xr: np.ndarray, ec: np.ndarray, xc: np.ndarray
) -> np.ndarray:
    """The variances of :func:`leg_block`'s times, as :meth:`SumoNetwork._var_between`
    computes them (learned times only: not on the hot path of a free-flow run)."""
    same = er[:, None] == ec[None, :]
    backward = same & (xc[None, :] < xr[:, None])
    forward = same & ~backward
    lr, evr, lc, evc = net.length[er], net.edge_var[er], net.length[ec], net.edge_var[ec]
    row_v = np.empty((len(er), len(ec)))
    for k, i in enumerate(er.tolist()):
        row_v[k] = net._row(i).var[ec].astype(np.float64)  # type: ignore[index]
    for r in np.nonzero(backward.any(axis=1))[0].tolist():
        row_v[r, backward[r]] = net._loop_var(int(er[r]))
    var = ((lr - xr) / lr * evr)[:, None] + row_v - evc[None, :] + (xc / lc * evc)[None, :]
    d_on = xc[None, :] - xr[:, None]
    var[forward] = (d_on / lr[:, None] * evr[:, None])[forward]
    return var
