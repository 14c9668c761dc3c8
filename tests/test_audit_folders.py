"""The audit on damaged run folders (one clear line, exit code 2) and the two families of
findings: integrity violations fail the audit, promises broken by traffic only with --strict."""

from __future__ import annotations

import math
import subprocess
import sys

import pytest

from prebook_sumo.cli.main import main
from prebook_sumo.errors import PrebookSumoError, RunFolderError
from prebook_sumo.results.audit import Check, audit_run
from synthetic_runs import TRIPS, Trip, request_rows, stop_rows, with_trip, write_run

GOOD_STOPS_HEADER = "vehicle,edge,offset,arrival,departure,kind,boarded,alighted,occupancy_after,odometer"


def _damage(folder, name: str, how: str) -> None:
    path = folder / name
    text = path.read_text()
    if how == "missing":
        path.unlink()
    elif how == "empty":
        path.write_text("")
    elif how == "truncated":  # killed while writing: half of the file
        path.write_text(text[: len(text) // 2])
    elif how == "cut":  # killed while writing the last row: 20 characters of it
        path.write_text(text[: text.rindex("\n", 0, len(text) - 1) + 21])
    elif how == "binary":
        path.write_bytes(b"\xff\xfe\x00garbage\x00\x81")
    else:
        path.write_text(how)


DAMAGES = [
    ("requests.csv", "missing", "missing"),
    ("requests.csv", "empty", "empty"),
    ("requests.csv", "binary", "not a readable CSV"),
    ("requests.csv", "id,kind\nx,on_demand\n", "lacks column"),
    ("requests.csv", "cut", "line 4, column latest_pickup is empty"),
    ("vehicle_stops.csv", "missing", "missing"),
    ("vehicle_stops.csv", "empty", "empty"),
    ("vehicle_stops.csv", "cut", "line 7, column occupancy_after is empty"),
    ("vehicle_stops.csv", "a,b\n1,2\n3,4,5,6\n", "not a readable CSV"),
    (
        "vehicle_stops.csv",
        f"{GOOD_STOPS_HEADER},plan_time,planned_arrival\nv0,a,1,x,2,p,,,0,1,nan,nan\n",
        "'x'",
    ),
    ("kpis.json", "missing", "missing"),
    ("kpis.json", "empty", "empty"),
    ("kpis.json", "truncated", "not valid JSON"),
    ("kpis.json", "[1, 2]", "JSON object"),
    ("kpis.json", '{"interrupted": "maybe"}', "interrupted"),
    ("tripinfo.xml", "empty", "empty"),
    ("tripinfo.xml", "truncated", "not well-formed XML"),
    ("tripinfo.xml", '<tripinfos><tripinfo id="v0" routeLength="far"/></tripinfos>', "routeLength"),
    ("config.resolved.yaml", "missing", "missing"),
    ("config.resolved.yaml", "service: [unclosed\n", "not valid YAML"),
    ("config.resolved.yaml", "service: {max_wait: 360}\n", "lacks service.max_detour"),
    ("vehicle_odometers.csv", "vehicle,odometer\nv0,lots\n", "not a number"),
]


@pytest.mark.parametrize(("name", "how", "needle"), DAMAGES, ids=[f"{n}-{h[:12]}" for n, h, _ in DAMAGES])
def test_damaged_folder_is_one_clear_error(tmp_path, name, how, needle):
    """Each damaged file gives one RunFolderError line that names the file and the fault."""
    run = write_run(tmp_path / "run")
    _damage(run, name, how)
    with pytest.raises(RunFolderError) as err:
        audit_run(run)
    msg = str(err.value)
    assert name in msg and needle in msg and "\n" not in msg, msg


def test_cli_audit_of_damaged_folder_exits_2(tmp_path, capsys):
    """`prebook-sumo audit DIR` prints the one line and exits with 2, no traceback."""
    run = write_run(tmp_path / "run")
    _damage(run, "kpis.json", "truncated")
    assert main(["audit", str(run)]) == 2
    err = capsys.readouterr().err
    assert err.startswith("error: ") and "kpis.json" in err and "Traceback" not in err
    assert len(err.strip().splitlines()) == 1


def test_cli_audit_process_exit_code(tmp_path):
    """The installed entry point too: exit code 2 and one line on stderr."""
    run = write_run(tmp_path / "run")
    _damage(run, "requests.csv", "empty")
    proc = subprocess.run(
        [sys.executable, "-m", "prebook_sumo", "audit", str(run)], capture_output=True, text=True, check=False
    )
    assert proc.returncode == 2, proc.stderr
    assert "requests.csv" in proc.stderr and "Traceback" not in proc.stderr


def test_run_folder_error_is_a_user_error(tmp_path):
    assert issubclass(RunFolderError, PrebookSumoError)
    with pytest.raises(RunFolderError, match="no such run folder"):
        audit_run(tmp_path / "nowhere")


def _audit(tmp_path, trips=TRIPS, *, stops=None, **kw):
    stops = stop_rows(trips) if stops is None else stops
    return audit_run(write_run(tmp_path / "run", requests=request_rows(trips), stops=stops, **kw))


def test_promises_only_fail_with_strict(tmp_path, capsys):
    """Late pick-ups and long rides are promises broken by traffic: reported, exit 0;
    with --strict, exit 1."""
    run = write_run(tmp_path / "run")
    assert main(["audit", str(run)]) == 0
    out = capsys.readouterr().out
    assert "PASSED" in out and "integrity: no violation" in out
    assert "promises broken by traffic: 1 late pick-up(s), 1 detour(s) over the limit" in out
    assert "kept share 33.3%" in out
    assert main(["audit", str(run), "--strict"]) == 1
    assert "FAILED" in capsys.readouterr().out


def _ok_trips():
    return with_trip(with_trip(TRIPS, "long", dropoff=800.0), "late", pickup=1300.0, dropoff=1580.0)


def test_clean_folder_passes_strict(tmp_path):
    rep = _audit(tmp_path, _ok_trips())
    assert rep.strict_ok, rep.summary(strict=True)
    assert "every promise kept" in rep.summary()


def test_lost_customer(tmp_path):
    """A served customer missing from the stop log is lost: an integrity violation."""
    trips = _ok_trips()
    stops = stop_rows(trips)
    stops = stops[~stops["boarded"].eq("ok") & ~stops["alighted"].eq("ok")]
    rep = _audit(tmp_path, trips, stops=stops)
    assert not rep.ok and rep.count(Check.LOST) == 1
    assert "customer lost 1" in rep.summary()


def test_unfinished_customer_is_lost_unless_interrupted(tmp_path):
    trips = with_trip(_ok_trips(), "late", dropoff=math.nan, status="unfinished")
    stops = stop_rows(trips)
    stops = stops[~stops["alighted"].eq("late")]
    assert _audit(tmp_path / "a", trips, stops=stops).count(Check.LOST) == 1
    assert _audit(tmp_path / "b", trips, stops=stops, interrupted=True).ok


def test_customer_in_two_states(tmp_path):
    """A customer who boards twice, or is rejected but has a pick-up, is in two states."""
    trips = _ok_trips()
    stops = stop_rows(trips)
    stops.loc[2, "boarded"] = "long;ok"  # "ok" boards again where "long" boards
    stops["occupancy_after"] = [1, 0, 2, 1, 2, 1]
    rep = _audit(tmp_path, trips, stops=stops)
    assert any(f.check is Check.TWO_STATES and f.subject == "ok" for f in rep.findings), rep.summary()
    rejected = with_trip(trips, "ok", status="rejected")
    assert _audit(tmp_path / "r", rejected).count(Check.TWO_STATES) >= 1


def test_over_capacity(tmp_path):
    """Two customers on board of a vehicle with one seat: an occupancy violation."""
    trips = with_trip(_ok_trips(), "long", pickup=200.0, dropoff=800.0, earliest=200.0)
    stops = stop_rows(trips).sort_values("arrival").reset_index(drop=True)
    stops["occupancy_after"] = [1, 2, 1, 0, 1, 0]
    rep = _audit(tmp_path, trips, stops=stops, capacity=1)
    assert not rep.ok
    assert any("outside 0..1" in v for v in rep.violations), rep.violations


def test_served_before_earliest_pickup(tmp_path):
    trips = with_trip(_ok_trips(), "ok", pickup=90.0)
    rep = _audit(tmp_path, trips)
    assert rep.count(Check.EARLY_PICKUP) == 1 and not rep.ok
    assert "picked up before t_e 1" in rep.summary()


def test_lost_vehicle_customer_is_a_broken_promise_not_lost_data(tmp_path):
    """A customer on board a vehicle SUMO removed (status lost_vehicle, boarded, never alighted)
    is a promise broken by traffic: the audit passes, only --strict fails it."""
    trips = with_trip(_ok_trips(), "late", dropoff=math.nan, status="lost_vehicle")
    stops = stop_rows(trips)
    stops = stops[~stops["alighted"].eq("late")]
    rep = _audit(tmp_path / "a", trips, stops=stops)
    assert rep.ok and not rep.strict_ok and rep.count(Check.LOST_VEHICLE) == 1
    assert "1 customer(s) of a vehicle SUMO removed" in rep.summary()
    dropped = with_trip(trips, "late", dropoff=1580.0)  # lost with its vehicle, yet dropped off
    assert _audit(tmp_path / "b", dropped, stops=stops).count(Check.TWO_STATES) == 1


def test_a_detour_over_the_limit_says_whether_the_ride_was_shared(tmp_path):
    """``long`` rides alone (the drive itself outran the limit: traffic, not pooling); with
    another customer picked up and dropped off during its ride it was shared."""
    alone = _audit(tmp_path / "alone")
    (finding,) = [f for f in alone.findings if f.check is Check.DETOUR_OVER]
    assert finding.subject == "long" and finding.shared is False and "rode alone" in finding.message
    assert alone.detours_alone == 1
    assert "1 detour(s) over the limit (1 on rides alone)" in alone.summary()

    trips = (*TRIPS, Trip("mid", 600.0, 600.0, 700.0))
    stops = stop_rows(trips).sort_values("arrival", kind="stable").reset_index(drop=True)
    stops["occupancy_after"] = (stops["kind"] == "pickup").astype(int).cumsum() - (
        stops["kind"] == "dropoff"
    ).astype(int).cumsum()
    shared = _audit(tmp_path / "shared", trips, stops=stops)
    assert shared.ok, shared.summary()  # a consistent stop log
    (finding,) = [f for f in shared.findings if f.check is Check.DETOUR_OVER]
    assert finding.subject == "long" and finding.shared is True and "rode alone" not in finding.message
    assert shared.detours_alone == 0
    assert "1 detour(s) over the limit (0 on rides alone)" in shared.summary()
