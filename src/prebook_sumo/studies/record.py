"""The committed record of a study: the small files of every finished run, kept in git.

A long study (the seed grid: 108 runs of a Manhattan day, many hours on two cores) must
survive a lost output folder and be resumable on another checkout. A study file with
``results: FOLDER`` makes :func:`~prebook_sumo.studies.sweep.sweep` copy, as each run
finishes, the run's small files into ``FOLDER/runs/<run name>/``:

=====================  =================================================================
file                   what it is
=====================  =================================================================
``point.json``         grid values, seed and the exact overrides of the run
``config.resolved.yaml``  the run's config, every default filled in
``kpis.json``          the run's KPIs
``run.json``           the run-folder marker (``complete``)
``audit.json``         the audit's verdict (:func:`write_audit`: passed, counts, summary)
``record.json``        provenance: the code's commit (``git describe --dirty``), the
                       package version and when the run was recorded
=====================  =================================================================

never the big SUMO outputs (``requests.csv``, stop log, edge data, FCD). A recorded run
counts as done for a later sweep (:func:`is_recorded`) as long as its overrides equal the
planned ones: change the study's ``set:`` or grid and the affected runs are run again.
The record folder is itself a study folder for :func:`~prebook_sumo.studies.report.make_report`
(table, findings, figures, the list of missing cells).
"""

from __future__ import annotations

import datetime as dt
import json
import shutil
import subprocess
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from prebook_sumo import __version__
from prebook_sumo.results.audit import audit_run
from prebook_sumo.results.run_dir import MARKER, RunState, read_marker

AUDIT_FILE = "audit.json"
PROVENANCE_FILE = "record.json"
RECORDED_FILES = ("point.json", "config.resolved.yaml", "kpis.json", MARKER, AUDIT_FILE)


def write_audit(run_dir: Path) -> dict[str, Any]:
    """Audit a finished run folder and write its verdict to ``audit.json``. An audit that
    cannot read the folder is a failed verdict with the reason, not an exception."""
    try:
        report = audit_run(run_dir)
    except Exception as exc:  # a damaged folder: the verdict says why
        verdict: dict[str, Any] = {"passed": False, "error": f"{type(exc).__name__}: {exc}"}
    else:
        verdict = {
            "passed": report.ok,
            "strict_passed": report.strict_ok,
            "integrity_violations": len(report.violations),
            "promise_breaks": len(report.promise_breaks),
            "kept_share": report.kept_share,
            "summary": report.summary(),
        }
    (Path(run_dir) / AUDIT_FILE).write_text(json.dumps(verdict, indent=2))
    return verdict


@dataclass(frozen=True)
class Provenance:
    """Which code a run ran on."""

    commit: str | None
    version: str

    @classmethod
    def of_checkout(cls) -> Provenance:
        """The commit of the package's checkout, ``-dirty`` if the package's own source
        differs from it (None when it is not installed from a git checkout). Only the
        package counts: a sweep rewrites its committed record (report, resolved study) as
        it goes, which made ``git describe --dirty`` flag every run after the first."""
        here = Path(__file__).resolve().parents[1]

        def git(*args: str) -> subprocess.CompletedProcess[str] | None:
            try:
                return subprocess.run(
                    ["git", *args], cwd=here, capture_output=True, text=True, timeout=10, check=False
                )
            except (OSError, subprocess.SubprocessError):
                return None

        head = git("rev-parse", "HEAD")
        if head is None or head.returncode != 0 or not head.stdout.strip():
            return cls(None, __version__)
        diff = git("diff", "--quiet", "HEAD", "--", ".")
        dirty = diff is None or diff.returncode != 0
        return cls(head.stdout.strip() + ("-dirty" if dirty else ""), __version__)


def record_run(run_dir: Path, record_dir: Path, provenance: Provenance) -> None:
    """Copy a complete run's small files into ``record_dir`` (audited first if the worker
    did not audit it), with the provenance. Copied to a temporary folder and renamed, so an
    interrupted copy never looks recorded."""
    run_dir, record_dir = Path(run_dir), Path(record_dir)
    if not (run_dir / AUDIT_FILE).is_file():
        write_audit(run_dir)
    tmp = record_dir.with_name(record_dir.name + ".partial")
    if tmp.exists():
        shutil.rmtree(tmp)
    tmp.mkdir(parents=True)
    for name in RECORDED_FILES:
        shutil.copyfile(run_dir / name, tmp / name)
    (tmp / PROVENANCE_FILE).write_text(
        json.dumps(
            {
                "commit": provenance.commit,
                "version": provenance.version,
                "recorded_utc": dt.datetime.now(dt.UTC).strftime("%Y-%m-%dT%H:%M:%SZ"),
                "run_dir": str(run_dir),
            },
            indent=2,
        )
    )
    if record_dir.exists():
        shutil.rmtree(record_dir)
    tmp.rename(record_dir)


def is_recorded(record_dir: Path, overrides: tuple[str, ...]) -> bool:
    """A recorded run of exactly these overrides, complete and not interrupted."""
    record_dir = Path(record_dir)
    if not all((record_dir / name).is_file() for name in (*RECORDED_FILES, PROVENANCE_FILE)):
        return False
    if (read_marker(record_dir) or {}).get("status") != RunState.COMPLETE:
        return False
    try:
        point = json.loads((record_dir / "point.json").read_text())
        kpis = json.loads((record_dir / "kpis.json").read_text())
    except (OSError, json.JSONDecodeError):
        return False
    if not isinstance(kpis, dict) or kpis.get("interrupted", False) or "stopped" in kpis:
        return False
    return isinstance(point, dict) and tuple(point.get("overrides", ())) == tuple(overrides)


def read_verdict(run_dir: Path) -> dict[str, Any] | None:
    """The ``audit.json`` of a run or record folder, None if absent or unreadable."""
    f = Path(run_dir) / AUDIT_FILE
    try:
        data = json.loads(f.read_text()) if f.is_file() else None
    except (OSError, json.JSONDecodeError):
        return None
    return data if isinstance(data, dict) else None
