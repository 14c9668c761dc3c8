"""User-facing errors.

Every error a user can cause with bad input (config, network, demand file, CLI flag) is
one of these. The CLI prints their message and exits non-zero without a traceback, so the
message must say *where* (file / key), *what* was wrong and *how* to fix it.
"""

from __future__ import annotations


class PrebookSumoError(Exception):
    """Base class of all errors whose message is meant for the user."""


class ConfigError(PrebookSumoError):
    """A config file or ``--set`` override is invalid."""


class NetworkError(PrebookSumoError):
    """A network file is missing, empty or unusable."""


class DemandError(PrebookSumoError):
    """A request file or trip-record file is missing or malformed."""


class SimulationError(PrebookSumoError):
    """SUMO could not be started or driven."""


class RunStopped(SimulationError):
    """A run stopped before its end (SUMO error, planner exception, full disk).

    Its outputs so far are on disk (``kpis.json`` says why in ``"stopped"``); ``result``
    holds them in memory if they could be written. ``exit_code``: 2 when the cause is the
    user's input (SUMO refused a file), 1 otherwise.
    """

    def __init__(self, message: str, *, result: object = None, exit_code: int = 1) -> None:
        super().__init__(message)
        self.result = result
        self.exit_code = exit_code


class OutputError(PrebookSumoError):
    """An output folder cannot be used: not empty, holds the run's inputs, not writable."""


class RunFolderError(PrebookSumoError):
    """A run folder given to a reader (audit, compare, report) is unfinished or damaged."""


class CheckpointError(PrebookSumoError):
    """A run folder cannot be resumed: no checkpoint, a complete run, a damaged checkpoint."""
