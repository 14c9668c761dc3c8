"""What every HiGHS solve of the planners needs (the online ILP and FBO's flow ILP).

* :func:`quiet_highs`: a ``Highs`` instance without the banner its constructor prints to the
  process's stdout (C level, so ``contextlib.redirect_stdout`` cannot catch it), which would
  interleave with the CLI's own output.
* :func:`run_highs`: ``run()`` after resetting HiGHS's global thread scheduler. HiGHS 1.16
  fixes the scheduler's thread count at the first solve of the process; a later solve with
  another ``threads`` option then fails at once with no solution (measured: threads 2, then
  1, gave ``None`` in 0.005 s), so a process that solves the online ILP and FBO with
  different ``num_workers``, or a test suite, silently lost its answers. The reset costs
  about 0.01 s per solve.

  It also keeps the MIP search independent of thread scheduling: with ``threads`` > 1,
  HiGHS 1.16 can search the branch-and-bound tree with several workers at once, and which of
  several optimal solutions such a search returns may depend on how the operating system
  schedules them. ``mip_search_simulate_concurrency`` runs the same workers one after
  another on the calling thread. (The load-dependent plans seen on the demo at 25 %
  pre-booked turned out to come from a tie-break in set order, fixed in
  :mod:`prebook_sumo.planning.bundles`; this setting removes the other possible source. No
  cost was measurable: 977 s of operator time against 1,038 s with parallel workers,
  overlapping runs on a loaded machine.)
* :func:`scale_objective`: integer costs of ~1e7 (FBO's, 1,000 units per euro) make HiGHS
  warn of "excessively large costs" and crawl: the demo's first FBO window at 25 %
  pre-booked (2,409 bundles, 82,730 edges) spent 205 s of CPU in the root's cut loop without
  an incumbent better than rounding, and needed ~380 s to its optimum; scaled by 2^-5, HiGHS
  proves the same optimum in 25 s.
"""

from __future__ import annotations

import os
import sys
from typing import Any


def quiet_highs(highspy: Any) -> Any:
    """A new ``highspy.Highs()``, its banner sent to /dev/null."""
    sys.stdout.flush()
    saved = os.dup(1)
    try:
        with open(os.devnull, "w") as null:
            os.dup2(null.fileno(), 1)
            return highspy.Highs()
    finally:
        os.dup2(saved, 1)
        os.close(saved)


def run_highs(highspy: Any, h: Any) -> Any:
    """``h.run()`` on a scheduler with the thread count of ``h``'s options, its MIP search
    deterministic (see the module docstring)."""
    h.setOptionValue("mip_search_simulate_concurrency", True)
    highspy.Highs.resetGlobalScheduler(True)
    return h.run()


TARGET_COST = 2.0**20
"""Largest absolute cost (~1e6) HiGHS is left to solve unscaled."""


def scale_objective(h: Any, cost: Any, abs_gap: float) -> int:
    """Scale the objective of ``h`` by a power of two, ``2^s`` with the smallest ``s <= 0``
    that brings the largest of ``cost`` to at most :data:`TARGET_COST` (HiGHS's own
    advice for badly scaled costs: ``user_objective_scale``), and set the absolute MIP gap
    to ``abs_gap`` in the unscaled objective (HiGHS compares gaps in the scaled one). A
    power of two changes no cost's digits, and ``abs_gap`` below one unit of integer costs
    still proves the integer optimum. Returns ``s``."""
    largest = max((abs(float(c)) for c in cost), default=0.0)
    s = 0
    while largest * 2.0**s > TARGET_COST:
        s -= 1
    if s:
        h.setOptionValue("user_objective_scale", s)
    h.setOptionValue("mip_abs_gap", abs_gap * 2.0**s)
    return s
