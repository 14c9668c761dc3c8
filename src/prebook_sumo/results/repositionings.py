"""``repositionings.csv``: one row per repositioning move the operator sent (only written
when there were any).

The stop log records stops SUMO really performed; a repositioning drive ends in no
service stop, so without this file a report could not tell a vehicle repositioning
from one standing idle. Columns: ``vehicle``, ``time`` (the move was sent [s]),
``target_edge``, ``target_pos`` [m], ``planned_duration`` (planned driving time to the
target [s]).
"""

from __future__ import annotations

import csv
from dataclasses import astuple, dataclass, fields
from pathlib import Path

import pandas as pd

REPOSITIONINGS_FILE = "repositionings.csv"


@dataclass(frozen=True, slots=True)
class RepositionRow:
    vehicle: str
    time: float
    target_edge: str
    target_pos: float
    planned_duration: float


COLUMNS = tuple(f.name for f in fields(RepositionRow))


def write_repositionings(path: Path, rows: list[RepositionRow]) -> None:
    with Path(path).open("w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(COLUMNS)
        for r in rows:
            v, t, e, pos, dur = astuple(r)
            w.writerow([v, f"{t:g}", e, f"{pos:.2f}", f"{dur:.2f}"])


def read_repositionings(run_dir: Path) -> pd.DataFrame:
    """The run's moves (an empty table with the columns if it made none)."""
    path = Path(run_dir) / REPOSITIONINGS_FILE
    if not path.is_file():
        return pd.DataFrame(
            {
                c: pd.Series(dtype=float if c in ("time", "target_pos", "planned_duration") else str)
                for c in COLUMNS
            }
        )
    return pd.read_csv(path, dtype={"vehicle": str, "target_edge": str})
