"""CPython's set layout for small ints, emulated in numba for the compiled order search.

The reference search (:class:`~prebook_sumo.planning.best_order._OrderSearch`) iterates a
frozenset of stop indices, so :mod:`prebook_sumo.planning.kernel` must visit the set in the
order CPython does (see the comment below). This module is that emulation, kept apart from
the search because it models the interpreter (pinned by ``tests/test_kernel.py``), not the
problem.
"""

from __future__ import annotations

import numpy as np
from numba import njit

EMPTY, DUMMY = -1, -2
TABLE = 256
"""Slots of an emulated set table: enough for
:data:`~prebook_sumo.planning.kernel.MAX_STOPS` small ints."""


# The reference sums its lower bound over `for j in remaining`, a frozenset of stop
# indices built as frozenset(range(n)) and shrunk by `remaining - {j}`. Floating-point
# sums depend on their order, and CPython iterates a set in table-slot order, which for
# more than 8 stops is not ascending. To give bit-identical bounds the kernel keeps each
# frame's set as CPython lays it out (Objects/setobject.c: hash(i) = i, linear probing of
# 9 slots, perturbation shift 5, growth at 3/5 fill, set_difference copying sets of 8+
# entries and rebuilding smaller ones); tests check it against the running interpreter.


@njit(cache=True)
def _insert_clean(table: np.ndarray, mask: int, key: int) -> None:
    perturb = key
    i = key & mask
    while True:
        if table[i] == EMPTY:
            table[i] = key
            return
        if i + 9 <= mask:
            for k in range(1, 10):
                if table[i + k] == EMPTY:
                    table[i + k] = key
                    return
        perturb >>= 5
        i = (i * 5 + 1 + perturb) & mask


@njit(cache=True)
def _resize(table: np.ndarray, mask: int, minused: int) -> int:
    """Rehash into the smallest power-of-two table larger than ``minused``; new mask."""
    size = 8
    while size <= minused:
        size <<= 1
    old = table[: mask + 1].copy()
    table[:size] = EMPTY
    for k in range(mask + 1):
        if old[k] >= 0:
            _insert_clean(table, size - 1, old[k])
    return size - 1


@njit(cache=True)
def _add(table: np.ndarray, state: np.ndarray, key: int) -> None:
    """``set_add_entry`` into a table without dummies; ``state`` = [mask, fill, used]."""
    mask = state[0]
    perturb = key
    i = key & mask
    while True:
        probes = 9 if i + 9 <= mask else 0
        for e in range(i, i + probes + 1):
            if table[e] == EMPTY:
                table[e] = key
                state[1] += 1
                state[2] += 1
                if state[1] * 5 >= mask * 3:
                    state[0] = _resize(table, mask, state[2] * 4)
                    state[1] = state[2]
                return
        perturb >>= 5
        i = (i * 5 + 1 + perturb) & mask


@njit(cache=True)
def set_range(table: np.ndarray, state: np.ndarray, n: int) -> None:
    """``frozenset(range(n))``."""
    state[0], state[1], state[2] = 7, 0, 0
    table[:8] = EMPTY
    for key in range(n):
        _add(table, state, key)


@njit(cache=True)
def set_difference(
    src: np.ndarray, s_state: np.ndarray, j: int, dst: np.ndarray, d_state: np.ndarray
) -> None:
    """``dst = src - {j}`` (``j`` in ``src``) with CPython's resulting layout."""
    s_mask, s_fill, used = s_state[0], s_state[1], s_state[2]
    if (used >> 2) > 1:  # set_copy_and_difference
        d_mask = 7
        if used * 5 >= d_mask * 3:
            size = 8
            while size <= used * 2:
                size <<= 1
            d_mask = size - 1
        if d_mask == s_mask and s_fill == used:
            dst[: d_mask + 1] = src[: d_mask + 1]
        else:
            dst[: d_mask + 1] = EMPTY
            for k in range(s_mask + 1):
                if src[k] >= 0:
                    _insert_clean(dst, d_mask, src[k])
        for k in range(d_mask + 1):
            if dst[k] == j:
                dst[k] = DUMMY
                break
        d_state[0], d_state[1], d_state[2] = d_mask, used, used - 1
    else:
        d_state[0], d_state[1], d_state[2] = 7, 0, 0
        dst[:8] = EMPTY
        for k in range(s_mask + 1):
            key = src[k]
            if key >= 0 and key != j:
                _add(dst, d_state, key)


@njit(cache=True)
def set_layout(n: int, removed: np.ndarray) -> np.ndarray:
    """Iteration order of ``frozenset(range(n))`` after ``- {j}`` for each ``j`` of
    ``removed`` in turn (for the tests that pin the emulation to the interpreter)."""
    tables = np.empty((2, TABLE), dtype=np.int64)
    states = np.zeros((2, 3), dtype=np.int64)
    set_range(tables[0], states[0], n)
    cur = 0
    for j in removed:
        set_difference(tables[cur], states[cur], j, tables[1 - cur], states[1 - cur])
        cur = 1 - cur
    t = tables[cur][: states[cur][0] + 1]
    return t[t >= 0]
