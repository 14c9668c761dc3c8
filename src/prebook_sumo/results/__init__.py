"""What a run leaves: output files, KPIs, the audit, comparisons between runs."""
