"""The ``prebook-sumo`` command line: one module per command group."""

from prebook_sumo.cli.main import main

__all__ = ["main"]
