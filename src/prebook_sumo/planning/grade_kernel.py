"""The next grade's bundles to search, compiled: bundles as bit masks over a vehicle's candidates.

:func:`~prebook_sumo.planning.bundles.grow_bundles` tries, for every bundle of one grade and
every candidate, the bundle grown by that candidate, and filters the tries by its rules
(already in the bundle, strict closure's growth order, requests or pairs proved
infeasible, the pair rule, bundles tried before, downward closure). On the demo hour at
50 % pre-booked that is 1.8 M tries a run for 0.34 M feasible bundles, and building a
``frozenset`` per try cost more than the compiled searches themselves. :func:`next_grade`
applies the same rules in the same order to bit masks (candidate ``k`` is bit ``k``) and
returns the tries in the order the Python generator yields them, so the pool, its order
and hence the ILP's columns stay the same (``tests/test_kernel.py`` compares pools with
the Python search's). Up to :data:`MAX_CANDIDATES` candidates; above, the Python path.
"""

from __future__ import annotations

import numpy as np
from numba import njit

__all__ = ["MAX_CANDIDATES", "next_grade"]

MAX_CANDIDATES = 62
"""Bit masks of int64 hold this many candidates (bit 63 is the sign)."""


@njit(cache=True)
def next_grade(
    level: np.ndarray,
    n: int,
    grade: int,
    waiting: np.int64,
    fixed_waits: bool,
    strict: int,
    never: np.ndarray,
    proven_out: np.ndarray,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The bundles of ``grade`` to search, grown from ``level`` (the masks of the previous
    grade's bundles, in pool order), each as (mask, candidate positions ascending).

    ``waiting``: mask of the candidates whose pick-up may wait; ``fixed_waits``: a fixed
    stop may wait (every bundle is lenient then); ``strict``: -1 the default rule (strict
    closure where no pick-up may wait), 1 always strict, 0 never; ``never[k]``: mask of
    the candidates ``k`` may not share a bundle with (bounds and pair rule together).
    Lenient bundles are grown from every sub-bundle and kept once (the first time);
    strict ones only from the sub-bundle without their last candidate, and only if every
    sub-bundle is in ``level``.

    ``proven_out``: masks of the previous grade proven infeasible by the monotone relaxed
    test of :mod:`~prebook_sumo.planning.bundle_bounds`; a try with such a sub-bundle
    would find no order, so it is not returned but listed in the third result (it is
    proven infeasible too, for the grade after)."""
    in_level = set()
    for m in level:
        in_level.add(m)
    out_prev = set()
    for m in proven_out:
        out_prev.add(m)
    gone = set()
    gone.add(np.int64(0))  # typed; no bundle is empty
    n_gone = 0
    lost = np.empty(level.shape[0] * n, dtype=np.int64)
    seen = set()
    seen.add(np.int64(0))  # typed; no bundle is empty
    out = np.empty(level.shape[0] * n, dtype=np.int64)
    count = 0
    one = np.int64(1)
    for sub in level:
        sub_waits = fixed_waits or (sub & waiting) != 0
        top = 63 - 1
        while top >= 0 and (sub >> top) & one == 0:
            top -= 1
        for k in range(n):
            bit = one << k
            lenient = (sub_waits or (waiting & bit) != 0) if strict < 0 else strict == 0
            if (sub & bit) != 0 or (k < top and not lenient):
                continue
            if (never[k] & sub) != 0:
                continue
            bundle = sub | bit
            if lenient and bundle in seen:
                continue
            if not lenient:
                closed = True
                rest = sub
                while rest != 0:
                    low = rest & -rest
                    rest ^= low
                    if (bundle ^ low) not in in_level:
                        closed = False
                        break
                if not closed:
                    continue
            if len(out_prev) > 0:
                doomed = False
                rest = bundle
                while rest != 0:
                    low = rest & -rest
                    rest ^= low
                    if (bundle ^ low) in out_prev:
                        doomed = True
                        break
                if doomed:
                    if bundle not in gone:
                        gone.add(bundle)
                        lost[n_gone] = bundle
                        n_gone += 1
                    continue
            seen.add(bundle)
            out[count] = bundle
            count += 1
    masks = out[:count].copy()
    ranks = np.empty((count, grade), dtype=np.int64)
    for i in range(count):
        m = masks[i]
        j = 0
        for k in range(n):
            if (m >> k) & one:
                ranks[i, j] = k
                j += 1
    return masks, ranks, lost[:n_gone].copy()
