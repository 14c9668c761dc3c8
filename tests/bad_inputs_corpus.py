"""The bad-input corpus: what a new user gets wrong, and what the CLI must answer.

Each :class:`Case` is a command line of ``prebook-sumo`` plus the files it needs. The
promise for every case: exit code 2, no traceback, and an ``error:`` line that names the
culprit (the file, key or flag; ``culprit`` is a regular expression matched against that
line). Placeholders in ``argv`` and file contents: ``{d}`` the case's own folder, ``{root}``
the checkout, ``{net}`` the demo net, ``{demo}`` the demo config, ``{run}`` a copy of a
finished demo run (made once by the test module).

Pure data and the standard library only, so the same cases can be run against any
version of the package (``tests/test_bad_inputs.py`` runs them in-process).
"""

from __future__ import annotations

import json
import shutil
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
DEMO_NET = ROOT / "sumo_net" / "demo" / "demo.net.xml"
DEMO_CONFIG = ROOT / "configs" / "demo.yaml"

HEADER = "id,kind,request_time,earliest_pickup,origin_edge,origin_pos,destination_edge,destination_pos\n"
GOOD_ROW = "a,on_demand,10,10,A6A7,5,C20C21,5\n"
FILE_DEMAND = ["--set", "demand.source=file", "--set", "demand.file={d}/req.csv"]
RUN = ["run", "--quiet", "--no-audit", "--output", "{d}/out"]


@dataclass(frozen=True)
class Case:
    id: str
    family: str
    argv: list[str]
    culprit: str
    files: dict[str, str | bytes] = field(default_factory=dict)
    setup: Callable[[Path], None] | None = None  # extra preparation of the case folder


def _req(*rows: str, header: str = HEADER) -> dict[str, str | bytes]:
    return {"req.csv": header + "".join(rows)}


def demand(cid: str, culprit: str, *rows: str, header: str = HEADER, extra: list[str] | None = None) -> Case:
    return Case(cid, "demand", [*RUN, *FILE_DEMAND, *(extra or [])], culprit, _req(*rows, header=header))


def config(cid: str, text: str | bytes, culprit: str) -> Case:
    return Case(cid, "config", [*RUN[:1], "{d}/c.yaml", *RUN[1:]], culprit, {"c.yaml": text})


def override(cid: str, culprit: str, *sets: str) -> Case:
    argv = [*RUN]
    for s in sets:
        argv += ["--set", s]
    return Case(cid, "set", argv, culprit)


NET_LINE = "network:\n  net_file: {net}\n"

# -- damaged run folders ----------------------------------------------------------------


def _copy_run(d: Path) -> Path:
    """The finished demo run (prepared by the test module in ``{d}/../base_run``)."""
    dst = d / "run"
    shutil.copytree(d.parent / "base_run", dst)
    return dst


def _damage(edit: Callable[[Path], None]) -> Callable[[Path], None]:
    def setup(d: Path) -> None:
        edit(_copy_run(d))

    return setup


def _write(name: str, text: str) -> Callable[[Path], None]:
    return lambda run: (run / name).write_text(text)


def _remove(name: str) -> Callable[[Path], None]:
    return lambda run: (run / name).unlink()


def _marker(status: str) -> Callable[[Path], None]:
    return _write(
        "run.json", json.dumps({"status": status, "started": "2026-12-14T00:00:00+00:00", "pid": 1})
    )


def _strip_service(run: Path) -> None:
    text = (run / "config.resolved.yaml").read_text()
    (run / "config.resolved.yaml").write_text(text.replace("service:", "servicio:"))


def _study_with_run(edit: Callable[[Path], None]) -> Callable[[Path], None]:
    def setup(d: Path) -> None:
        (d / "study" / "runs").mkdir(parents=True)
        run = d / "study" / "runs" / "r1"
        shutil.copytree(d.parent / "base_run", run)
        edit(run)

    return setup


def _nonempty_out(d: Path) -> None:
    (d / "out").mkdir()
    (d / "out" / "notes.txt").write_text("my notes\n")


def _out_file(d: Path) -> None:
    (d / "out").write_text("a file, not a folder\n")


def _inside_out(name: str, text: str) -> Callable[[Path], None]:
    def setup(d: Path) -> None:
        (d / "out").mkdir(exist_ok=True)
        (d / "out" / name).write_text(text.format(d=d, root=ROOT, net=DEMO_NET, demo=DEMO_CONFIG))
        (d / "out" / "run.json").write_text('{"status": "complete"}')

    return setup


def _net_in_out(d: Path) -> None:
    (d / "out").mkdir()
    shutil.copy(DEMO_NET, d / "out" / "demo.net.xml")
    (d / "out" / "run.json").write_text('{"status": "complete"}')


def _stopped_with_checkpoint(manifest: str, **files: bytes) -> Callable[[Path], None]:
    """A copy of the finished run marked stopped, with a hand-made ``checkpoint/``."""

    def edit(run: Path) -> None:
        _marker("stopped")(run)
        (run / "checkpoint").mkdir()
        (run / "checkpoint" / "checkpoint.json").write_text(manifest)
        for name, content in files.items():
            (run / "checkpoint" / name.replace("__", ".")).write_bytes(content)

    return _damage(edit)


_MANIFEST = json.dumps(
    {
        "format": 1,
        "time": 600.0,
        "sumo_state": "sumo_600.xml.gz",
        "python_state": "loop_600.pkl",
        "sha256": {"sumo_600.xml.gz": "0" * 64, "loop_600.pkl": "0" * 64},
        "logs": {"vehicle_stops.csv": 10, "request_log.csv": 10},
    }
)
RESUME = ["resume", "{d}/run", "--quiet", "--no-audit", "--no-report"]

CASES: list[Case] = [
    # -- config file -------------------------------------------------------------------
    Case("cfg_missing", "config", ["run", "{d}/nowhere.yaml"], r"nowhere\.yaml does not exist"),
    config("cfg_empty", "", r"c\.yaml is empty"),
    config("cfg_comments_only", "# nothing here yet\n", r"c\.yaml is empty"),
    config("cfg_not_yaml", "simulation: [1, 2\n", r"c\.yaml is not valid YAML"),
    config("cfg_top_level_list", "- fleet\n- demand\n", r"c\.yaml: the top level must be a mapping"),
    config(
        "cfg_duplicate_section",
        NET_LINE + "fleet:\n  size: 5\nservice:\n  max_wait: 300\nfleet:\n  capacity: 2\n",
        r"c\.yaml, line 7: key 'fleet' is given twice",
    ),
    config(
        "cfg_duplicate_key",
        NET_LINE + "simulation:\n  end: 900\n  end: 1800\n",
        r"c\.yaml, line 5: key 'end'",
    ),
    config("cfg_unknown_section", NET_LINE + "flet:\n  size: 3\n", r"c\.yaml: flet: unknown key"),
    config("cfg_unknown_key", NET_LINE + "fleet:\n  sizes: 3\n", r"c\.yaml: fleet\.sizes: unknown key"),
    config("cfg_section_is_scalar", NET_LINE + "fleet: 3\n", r"c\.yaml: fleet must be a mapping"),
    config("cfg_latin1", b"# Stra\xdfe\n" + NET_LINE.encode(), r"c\.yaml is not UTF-8"),
    config(
        "cfg_nan_in_file",
        NET_LINE + "service:\n  max_detour: .nan\n",
        r"service\.max_detour = nan must be a finite",
    ),
    config(
        "cfg_inf_in_file", NET_LINE + "simulation:\n  end: .inf\n", r"simulation\.end = inf must be a finite"
    ),
    config(
        "cfg_word_for_count", NET_LINE + "fleet:\n  size: many\n", r"fleet\.size = 'many' must be a whole"
    ),
    config("cfg_bool_for_count", NET_LINE + "fleet:\n  size: true\n", r"fleet\.size = True must be a whole"),
    config(
        "cfg_list_for_number", NET_LINE + "service:\n  max_wait: [1, 2]\n", r"service\.max_wait = \[1, 2\]"
    ),
    config(
        "cfg_net_missing",
        "network:\n  net_file: nowhere.net.xml\n",
        r"network\.net_file = .*nowhere\.net\.xml",
    ),
    config("cfg_net_is_folder", "network:\n  net_file: {d}\n", r"network\.net_file = .* is a folder"),
    config("cfg_net_not_xml", "network:\n  net_file: {d}/c.yaml\n", r"c\.yaml is not a readable SUMO net"),
    config(
        "cfg_background_suffix",
        NET_LINE + "background:\n  file: {d}/c.yaml\n",
        r"background\.file = .*c\.yaml must be a request CSV",
    ),
    config(
        "cfg_factors_missing",
        NET_LINE + "  factors_file: nowhere.csv\n",
        r"network\.factors_file = .*nowhere",
    ),
    Case("cfg_is_folder", "config", ["run", "{d}"], r"config file .* is a folder"),
    # -- --set overrides -----------------------------------------------------------------
    override(
        "set_nan_detour", r"--set service\.max_detour = nan must be a finite", "service.max_detour=.nan"
    ),
    override("set_nan_wait", r"--set service\.max_wait = nan must be a finite", "service.max_wait=.nan"),
    override(
        "set_prebooking_lead_value",
        r"--set demand\.prebooking_lead = 'weekly' is not allowed; choose one of day_before, uniform",
        "demand.prebooking_lead=weekly",
    ),
    override(
        "set_prebooking_lead_max_below_min",
        r"--set demand\.prebooking_lead_max: demand\.prebooking_lead_max = 60 must be >= "
        r"demand\.prebooking_lead_min = 900",
        "demand.prebooking_lead=uniform",
        "demand.prebooking_lead_max=60",
    ),
    override(
        "set_prebooking_lead_file_synthetic",
        r"--set demand\.prebooking_lead: demand\.prebooking_lead = file .* needs demand\.source: file",
        "demand.prebooking_lead=file",
    ),
    override("set_inf_wait", r"--set service\.max_wait = inf must be a finite", "service.max_wait=.inf"),
    override("set_inf_end", r"--set simulation\.end = inf must be a finite", "simulation.end=.inf"),
    override("set_nan_end", r"--set simulation\.end = nan must be a finite", "simulation.end=.nan"),
    override("set_inf_boarding", r"--set service\.boarding_time = inf", "service.boarding_time=.inf"),
    override("set_minus_inf_start", r"--set simulation\.start = -inf", "simulation.start=-.inf"),
    override("set_huge_end", r"--set simulation\.end = 1e\+12 is out of range", "simulation.end=1e12"),
    override("set_huge_fleet", r"--set fleet\.size = 10000000 is out of range", "fleet.size=10000000"),
    override(
        "set_delta_t_longer_than_run",
        r"--set operator\.delta_t: operator\.delta_t = 7200 s is longer than",
        "operator.delta_t=7200",
    ),
    override(
        "set_end_before_start",
        r"--set simulation\.end: simulation\.end = 0 must be after",
        "simulation.end=0",
    ),
    override("set_no_equals", r"--set 'fleet': expected key\.path=value", "fleet"),
    override("set_empty_key", r"--set '=3': expected key\.path=value", "=3"),
    override("set_double_dot", r"'fleet\.\.size' is not a dotted key path", "fleet..size=3"),
    override("set_into_a_value", r"'fleet\.size' is not a section", "fleet.size.x=3"),
    override("set_unknown_key", r"--set fleet\.wheels: unknown key", "fleet.wheels=3"),
    override("set_bad_choice", r"--set operator\.online = 'bogus' is not allowed", "operator.online=bogus"),
    override(
        "set_bad_offline_times",
        r"--set operator\.offline_travel_times = 'weekly' is not allowed; choose one of hourly, constant",
        "operator.offline_travel_times=weekly",
    ),
    override(
        "set_offline_factor_without_constant",
        r"--set operator\.offline_travel_time_factor: .* is used only with operator\.offline_travel_times: "
        r"constant",
        "operator.offline_travel_time_factor=2.5",
    ),
    override(
        "set_signal_timed_etas_without_learned_times",
        r"--set network\.signal_timed_etas: .* needs network\.travel_times = learned \(it is factors\)",
        "network.signal_timed_etas=true",
    ),
    override(
        "set_offline_factor_out_of_range",
        r"--set operator\.offline_travel_time_factor = 0 is out of range",
        "operator.offline_travel_times=constant",
        "operator.offline_travel_time_factor=0",
    ),
    override(
        "set_bad_bool",
        r"--set operator\.repositioning = 'maybe' must be true",
        "operator.repositioning=maybe",
    ),
    override(
        "set_t_rev_below_t_short",
        r"--set operator\.t_rev: operator\.t_rev = 10 must be >=",
        "operator.t_rev=10",
    ),
    override("set_fleet_zero", r"--set fleet\.size = 0 is out of range", "fleet.size=0"),
    override("set_negative_seed", r"--set simulation\.seed = -1 is out of range", "simulation.seed=-1"),
    override(
        "set_demand_file_missing",
        r"--set demand\.file = .*missing\.csv does not exist",
        "demand.source=file",
        "demand.file=missing.csv",
    ),
    override(
        "set_file_source_without_file",
        r"--set demand\.source: demand\.source = file needs demand\.file",
        "demand.source=file",
    ),
    override(
        "set_min_distance_beyond_net",
        r"demand\.synthetic\.min_direct_distance = 50000 m",
        "demand.synthetic.min_direct_distance=50000",
        "simulation.end=600",
    ),
    # -- request files -------------------------------------------------------------------
    demand(
        "dem_missing_column",
        r"req\.csv: missing column\(s\) destination_pos",
        GOOD_ROW,
        header=HEADER.replace(",destination_pos", ""),
    ),
    Case("dem_empty_file", "demand", [*RUN, *FILE_DEMAND], r"req\.csv is empty", {"req.csv": ""}),
    demand("dem_header_only", r"req\.csv has a header but no request rows"),
    Case(
        "dem_utf16_without_bom",
        "demand",
        [*RUN, *FILE_DEMAND],
        r"req\.csv contains NUL bytes",
        {"req.csv": (HEADER + GOOD_ROW).encode("utf-16-le")},
    ),
    Case(
        "dem_latin1",
        "demand",
        [*RUN, *FILE_DEMAND],
        r"req\.csv, line 2: byte 0xe9 is not UTF-8",
        {"req.csv": (HEADER + "caf\xe9,on_demand,10,10,A6A7,5,C20C21,5\n").encode("latin-1")},
    ),
    demand(
        "dem_line_after_blank",
        r"req\.csv, line 4: column request_time",
        GOOD_ROW,
        "\n",
        "b,on_demand,zz,10,A6A7,5,C20C21,5\n",
    ),
    demand(
        "dem_nan_time",
        r"line 2: column request_time = 'nan' must be a finite",
        "a,on_demand,nan,nan,A6A7,5,C20C21,5\n",
    ),
    demand(
        "dem_negative_pos",
        r"line 2: column origin_pos = '-5' must be",
        "a,on_demand,10,10,A6A7,-5,C20C21,5\n",
    ),
    demand(
        "dem_bad_kind", r"line 2: kind = 'taxi'; use on_demand or prebooked", "a,taxi,10,10,A6A7,5,C20C21,5\n"
    ),
    demand("dem_empty_id", r"line 2: empty id", ",on_demand,10,10,A6A7,5,C20C21,5\n"),
    demand(
        "dem_id_with_semicolon",
        r"line 2: id 'a;b' may contain only",
        '"a;b",on_demand,10,10,A6A7,5,C20C21,5\n',
    ),
    demand(
        "dem_id_with_space", r"line 2: id 'a b' may contain only", "a b,on_demand,10,10,A6A7,5,C20C21,5\n"
    ),
    demand("dem_duplicate_id", r"line 3: duplicate id 'a'", GOOD_ROW, GOOD_ROW),
    demand(
        "dem_prebooked_request_time",
        r"line 2: a prebooked request needs request_time 0, got 400",
        "p,prebooked,400,1000,A6A7,5,C20C21,5\n",
    ),
    demand(
        "dem_on_demand_later_pickup",
        r"line 2: an on_demand request needs earliest_pickup",
        "a,on_demand,10,99,A6A7,5,C20C21,5\n",
    ),
    demand(
        "dem_pickup_before_request",
        r"line 2: earliest_pickup 5 is before request_time 10",
        "a,prebooked,10,5,A6A7,5,C20C21,5\n",
    ),
    demand(
        "dem_prebooked_request_after_pickup",
        r"req\.csv, line 2: earliest_pickup 1000 is before request_time 1200; a request is made at or before",
        "p,prebooked,1200,1000,A6A7,5,C20C21,5\n",
        extra=["--set", "demand.prebooking_lead=file"],
    ),
    demand(
        "dem_prebooked_request_time_nan",
        r"req\.csv, line 2: column request_time = 'nan' must be a finite number >= 0",
        "p,prebooked,nan,1000,A6A7,5,C20C21,5\n",
        extra=["--set", "demand.prebooking_lead=file"],
    ),
    demand(
        "dem_unknown_edge",
        r"line 2: origin_edge 'nowhere' is not a passenger edge",
        "a,on_demand,10,10,nowhere,5,C20C21,5\n",
    ),
    demand(
        "dem_pos_beyond_edge",
        r"line 2: origin_pos 500.0 is beyond the end of edge 'A6A7'",
        "a,on_demand,10,10,A6A7,500,C20C21,5\n",
    ),
    demand(
        "dem_same_od",
        r"line 2: origin and destination are the same position",
        "a,on_demand,10,10,A6A7,5,A6A7,5\n",
    ),
    demand(
        "dem_too_many_values",
        r"line 2: 9 values but the header has 8 columns",
        "a,on_demand,10,10,A6A7,5,C20C21,5,x\n",
    ),
    demand(
        "dem_too_few_values",
        r"line 2: 7 values but the header has 8 columns",
        "a,on_demand,10,10,A6A7,5,C20C21\n",
    ),
    demand(
        "dem_column_twice",
        r"req\.csv: column\(s\) id given twice",
        GOOD_ROW,
        header=HEADER.replace("\n", ",id\n"),
    ),
    Case(
        "dem_nul_byte",
        "demand",
        [*RUN, *FILE_DEMAND],
        r"req\.csv contains NUL bytes",
        {"req.csv": (HEADER + "a,on_demand,10,10,A6A7,5,C20C21,5\x00\n").encode()},
    ),
    demand(
        "dem_prebooked_split_again",
        r"req\.csv already contains pre-booked requests",
        "p,prebooked,0,100,A6A7,5,C20C21,5\n",
        extra=["--set", "demand.prebooking_share=0.25"],
    ),
    Case(
        "dem_is_folder",
        "demand",
        [*RUN, "--set", "demand.source=file", "--set", "demand.file={d}"],
        r"demand\.file = .* is a folder",
    ),
    # -- background traffic ------------------------------------------------------------------
    Case(
        "bg_csv_bad_row",
        "background",
        [*RUN, "--set", "background.file={d}/bg.csv"],
        r"bg\.csv, line 2: kind = 'car'",
        {"bg.csv": HEADER + "b1,car,10,10,A6A7,5,C20C21,5\n"},
    ),
    Case(
        "bg_xml_broken",
        "background",
        [*RUN, "--set", "background.file={d}/bg.xml"],
        r"bg\.xml is not a readable SUMO route file",
        {"bg.xml": "<routes><vehicle"},
    ),
    Case(
        "bg_xml_fleet_id",
        "background",
        [*RUN, "--set", "background.file={d}/bg.xml"],
        r"bg\.xml.*v000",
        {
            "bg.xml": '<routes>\n  <trip id="v000" depart="10" from="A6A7" to="C20C21"/>\n</routes>\n',
        },
    ),
    Case(
        "bg_warmup_before_zero",
        "background",
        [*RUN, "--set", "background.file={d}/bg.csv", "--set", "background.warmup=60"],
        r"background\.warmup = 60 s must be <= simulation\.start = 0 s",
        {"bg.csv": HEADER + GOOD_ROW},
    ),
    Case(
        "bg_missing",
        "background",
        [*RUN, "--set", "background.file={d}/none.xml"],
        r"background\.file = .*none\.xml",
    ),
    # -- CLI flags ---------------------------------------------------------------------------
    Case("cli_unknown_command", "cli", ["rn"], r"invalid choice: 'rn'"),
    Case("cli_unknown_flag", "cli", ["run", "--fast"], r"unrecognized arguments: --fast"),
    Case(
        "cli_bad_dispatcher", "cli", ["baseline", "--dispatcher", "nearest"], r"--dispatcher: invalid choice"
    ),
    Case(
        "cli_dispatch_period_word",
        "cli",
        ["baseline", "--dispatcher", "greedy", "--dispatch-period", "soon"],
        r"--dispatch-period: invalid float",
    ),
    Case(
        "cli_dispatch_period_nan",
        "cli",
        ["baseline", "--dispatcher", "greedy", "--dispatch-period", "nan", "--output", "{d}/out"],
        r"--dispatch-period nan must be",
    ),
    Case("cli_target_nan", "cli", ["calibrate-fleet", "--target", "nan"], r"--target nan"),
    Case("cli_horizon_nan", "cli", ["horizon-study", "--values", "360", "nan"], r"--values nan"),
    Case(
        "cli_workers_zero",
        "cli",
        ["sweep", "{root}/configs/studies/demo_share.yaml", "--workers", "0"],
        r"--workers 0",
    ),
    Case(
        "cli_demand_fraction_nan",
        "cli",
        [
            "demand",
            "--net",
            "{net}",
            "--trips",
            "{d}/t.csv",
            "--date",
            "2019-03-05",
            "--fraction",
            "nan",
            "-o",
            "{d}/r.csv",
        ],
        r"--fraction nan",
    ),
    # -- output folders ----------------------------------------------------------------------
    Case(
        "out_not_empty",
        "output",
        [*RUN],
        r"output folder .*out is not empty .*--overwrite",
        setup=_nonempty_out,
    ),
    Case("out_is_file", "output", [*RUN], r"output folder .*out is a file", setup=_out_file),
    Case(
        "out_not_a_run_folder",
        "output",
        [*RUN, "--overwrite"],
        r"--overwrite: .*out does not look like a run folder",
        setup=_nonempty_out,
    ),
    Case(
        "out_holds_demand_file",
        "output",
        [*RUN, "--overwrite", "--set", "demand.source=file", "--set", "demand.file={d}/out/req.csv"],
        r"contains the run's input demand\.file",
        setup=_inside_out("req.csv", HEADER + GOOD_ROW),
    ),
    Case(
        "out_holds_config",
        "output",
        ["run", "{d}/out/c.yaml", "--overwrite", "--output", "{d}/out"],
        r"contains the run's input config file",
        setup=_inside_out("c.yaml", NET_LINE),
    ),
    Case(
        "out_holds_background",
        "output",
        [*RUN, "--overwrite", "--set", "background.file={d}/out/bg.csv"],
        r"contains the run's input background\.file",
        setup=_inside_out("bg.csv", HEADER + GOOD_ROW),
    ),
    Case(
        "out_holds_net",
        "output",
        [*RUN, "--overwrite", "--set", "network.net_file={d}/out/demo.net.xml"],
        r"contains the run's input network\.net_file",
        setup=_net_in_out,
    ),
    Case(
        "out_baseline_not_empty",
        "output",
        ["baseline", "--dispatcher", "greedy", "--quiet", "--output", "{d}/out"],
        r"output folder .*out is not empty",
        setup=_nonempty_out,
    ),
    # -- damaged run folders ---------------------------------------------------------------
    Case("run_missing_folder", "run folder", ["audit", "{d}/nothing"], r"nothing is not a folder"),
    Case(
        "run_no_marker",
        "run folder",
        ["audit", "{d}/run"],
        r"run has no run\.json",
        setup=_damage(_remove("run.json")),
    ),
    Case(
        "run_marked_running",
        "run folder",
        ["audit", "{d}/run"],
        r"run is marked running",
        setup=_damage(_marker("running")),
    ),
    Case(
        "run_marker_damaged",
        "run folder",
        ["audit", "{d}/run"],
        r"run\.json is damaged",
        setup=_damage(_write("run.json", "{")),
    ),
    Case(
        "run_kpis_not_json",
        "run folder",
        ["audit", "{d}/run"],
        r"run is damaged: kpis\.json",
        setup=_damage(_write("kpis.json", '{"served": 3')),
    ),
    Case(
        "run_requests_missing",
        "run folder",
        ["audit", "{d}/run"],
        r"requests\.csv is missing",
        setup=_damage(_remove("requests.csv")),
    ),
    Case(
        "run_requests_empty",
        "run folder",
        ["audit", "{d}/run"],
        r"run is damaged: requests\.csv",
        setup=_damage(_write("requests.csv", "")),
    ),
    Case(
        "run_stops_bad_header",
        "run folder",
        ["audit", "{d}/run"],
        r"vehicle_stops\.csv cannot be read",
        setup=_damage(_write("vehicle_stops.csv", "car,where\n1,2\n")),
    ),
    Case(
        "run_config_not_yaml",
        "run folder",
        ["audit", "{d}/run"],
        r"config\.resolved\.yaml cannot be read",
        setup=_damage(_write("config.resolved.yaml", "service: [1\n")),
    ),
    Case(
        "run_config_lacks_service",
        "run folder",
        ["audit", "{d}/run"],
        r"config\.resolved\.yaml: lacks service\.max_wait",
        setup=_damage(_strip_service),
    ),
    Case(
        "run_tripinfo_broken",
        "run folder",
        ["audit", "{d}/run"],
        r"tripinfo\.xml: not well-formed XML",
        setup=_damage(_write("tripinfo.xml", "<tripinfos><tripinfo id=")),
    ),
    Case(
        "compare_no_marker",
        "run folder",
        ["compare", "{d}/run", "--no-audit", "--output", "{d}/cmp"],
        r"run has no run\.json",
        setup=_damage(_remove("run.json")),
    ),
    Case(
        "compare_stopped",
        "run folder",
        ["compare", "{d}/run", "--no-audit", "--output", "{d}/cmp"],
        r"run holds a stopped run",
        setup=_damage(_marker("stopped")),
    ),
    Case(
        "compare_kpis_damaged",
        "run folder",
        ["compare", "{d}/run", "--no-audit", "--output", "{d}/cmp"],
        r"kpis\.json cannot be read",
        setup=_damage(_write("kpis.json", "[]")),
    ),
    # -- resuming a run from its checkpoint ------------------------------------------------
    Case("resume_complete_run", "resume", RESUME, r"run holds a complete run", setup=_copy_run),
    Case(
        "resume_no_checkpoint",
        "resume",
        RESUME,
        r"run has no checkpoint \(checkpoint/checkpoint\.json is missing\)",
        setup=_damage(_marker("stopped")),
    ),
    Case(
        "resume_manifest_damaged",
        "resume",
        RESUME,
        r"checkpoint\.json is damaged",
        setup=_stopped_with_checkpoint('{"format": 1, "time": '),
    ),
    Case(
        "resume_state_missing",
        "resume",
        RESUME,
        r"checkpoint file .*sumo_600\.xml\.gz is missing",
        setup=_stopped_with_checkpoint(_MANIFEST),
    ),
    Case(
        "resume_state_damaged",
        "resume",
        RESUME,
        r"checkpoint file .*sumo_600\.xml\.gz is damaged",
        setup=_stopped_with_checkpoint(_MANIFEST, sumo_600__xml__gz=b"not gzip", loop_600__pkl=b"x"),
    ),
    Case("resume_not_a_folder", "resume", ["resume", "{d}/nothing"], r"nothing is not a folder"),
    Case("resume_not_a_run", "resume", ["resume", "{d}"], r"has no readable run\.json"),
    Case(
        "run_checkpoint_negative",
        "cli",
        [*RUN, "--checkpoint-every", "-60"],
        r"argument --checkpoint-every: '-60' is not a number of simulated seconds",
    ),
    Case("run_checkpoint_nan", "cli", [*RUN, "--checkpoint-every", "nan"], r"argument --checkpoint-every"),
    Case(
        "report_not_a_study",
        "run folder",
        ["report", "{d}"],
        r"is neither a finished run folder .* nor a study folder",
    ),
    Case(
        "study_duplicate_key",
        "config",
        ["sweep", "{d}/s.yaml", "--dry-run"],
        r"s\.yaml, line 3: key 'seeds' is given twice",
        {"s.yaml": "name: s\nseeds: [1]\nseeds: [2]\n"},
    ),
    Case(
        "study_empty", "config", ["sweep", "{d}/s.yaml", "--dry-run"], r"study file .*s\.yaml", {"s.yaml": ""}
    ),
]
