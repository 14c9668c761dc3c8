"""Studies: sweeps of a scenario over a grid of config values and seeds, the study table,
figures and an HTML report (issue 8).

* :mod:`.sweep` — study files, run planning and validation, resumable sweeps;
* :mod:`.engine` — local worker processes or a Ray cluster, one process per run;
* :mod:`.table` — one row per run (grid values + KPIs), parquet and CSV;
* :mod:`.figures` — the seed study's figures (matplotlib, PNG);
* :mod:`.report` — one self-contained HTML page.
"""
