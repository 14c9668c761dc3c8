"""prebook-sumo: a SUMO co-simulation of ride-pooling with on-demand and pre-booking customers.

The public API (see :mod:`prebook_sumo.api` and ``examples/quickstart.py``): ``load_config``,
``Scenario``, ``CoSimulation``, ``run`` and ``RunResult``. They are loaded on first use, so
that ``import prebook_sumo`` (and the command line's start-up) stays fast.
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

__version__ = "0.1.0"
__all__ = ["CoSimulation", "Config", "RunResult", "Scenario", "__version__", "load_config", "run"]

if TYPE_CHECKING:
    from prebook_sumo.api import Config, CoSimulation, RunResult, Scenario, load_config, run


def __getattr__(name: str) -> Any:
    if name in __all__:
        return getattr(importlib.import_module("prebook_sumo.api"), name)
    raise AttributeError(f"module 'prebook_sumo' has no attribute {name!r}")
