"""One run's ``report.html``: KPI summary, audit verdict, plots and maps on the run's own
net (see :mod:`prebook_sumo.results.report.page`)."""

from prebook_sumo.results.report.page import REPORT_FILE, RunReport, is_run_dir, write_run_report

__all__ = ["REPORT_FILE", "RunReport", "is_run_dir", "write_run_report"]
