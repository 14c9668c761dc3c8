"""Two things every HiGHS solve of the planners needs (the online ILP and FBO's flow ILP).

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
