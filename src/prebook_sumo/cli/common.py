"""Helpers shared by the command groups."""

from __future__ import annotations

from pathlib import Path


def report_run(output_dir: Path, k: dict, *, label: str, audit: bool, strict: bool) -> int:
    """Print a finished run's headline and (unless skipped) its audit; the exit code."""
    from prebook_sumo.results.audit import audit_run

    print(
        f"{label}served {k['served']} / rejected {k['rejected']} / unfinished {k['unfinished']} of "
        f"{k['requests']} requests; fleet {k['fleet_km']['total']:.1f} km; outputs in {output_dir}"
    )
    if not audit:
        return 0
    report = audit_run(output_dir)
    print(report.summary(strict=strict))
    return 0 if (report.strict_ok if strict else report.ok) else 1
