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

  It also makes the MIP search deterministic: with ``threads`` > 1, HiGHS 1.16 searches the
  branch-and-bound tree with several workers at once, and which of several optimal plans it
  returns then depends on how the operating system schedules them. Measured on the demo
  with 25 % pre-booked (FBO and the online ILP on HiGHS, time limits far from binding):
  on a quiet machine and on one at a load of 10 the same config gave two different plans of
  the same day, 7 EUR apart in objective. ``mip_search_simulate_concurrency`` runs the
  same workers one after another on the calling thread, so a config and seed give the same
  plans on any machine. The tree search loses its parallelism; its LP solves (HiGHS's dual
  simplex, serial by default) had none to lose.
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
