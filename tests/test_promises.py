"""One judgement of promises: kpis.json and the audit agree, with tolerances from step_length."""

from __future__ import annotations

import math

import pytest

from prebook_sumo.model import ServiceParams
from prebook_sumo.results.audit import Check, audit_run
from prebook_sumo.results.kpi import RunInfo, compute
from prebook_sumo.results.promises import PromiseRules, judge
from synthetic_runs import (
    BOARDING,
    DIRECT,
    MAX_DETOUR,
    MAX_WAIT,
    TRIPS,
    request_rows,
    stop_rows,
    with_trip,
    write_run,
)

PARAMS = ServiceParams(max_wait=MAX_WAIT, max_detour=MAX_DETOUR, boarding_time=BOARDING)


def _kpis(trips=TRIPS, step_length: float = 1.0):
    info = RunInfo(fleet_size=1, start=0.0, end=3600.0, step_length=step_length)
    return compute(request_rows(trips), stop_rows(trips), {"v0": 7000.0}, PARAMS, info)


def _broken(report) -> set[str]:
    return {f.subject for f in report.findings if not f.check.integrity}


@pytest.mark.parametrize("step_length", [1.0, 5.0])
def test_kpi_kept_share_and_audit_agree(tmp_path, step_length):
    """A detour over the limit is a broken promise in kpis.json as in the audit: the share
    kept is the share of picked-up customers the audit finds nothing against."""
    k = _kpis(step_length=step_length)
    rep = audit_run(write_run(tmp_path, step_length=step_length))
    broken = _broken(rep)
    assert "long" in broken
    assert k.promises.detour_violations == rep.count(Check.DETOUR_OVER) == 1
    assert k.promises.late_pickups == rep.count(Check.LATE_PICKUP)
    assert k.promises.kept_share == pytest.approx(1 - len(broken) / k.promises.picked_up)
    assert rep.kept_share == k.promises.kept_share
    assert rep.ok and not rep.strict_ok  # promises broken by traffic are not integrity violations


@pytest.mark.parametrize(("step_length", "late"), [(1.0, True), (5.0, False)])
def test_late_tolerance_follows_step_length(tmp_path, step_length, late):
    """6 s after the latest pick-up is late with 1-s steps (2 s of tolerance) and on time
    with 5-s steps (10 s), for the KPI and the audit alike."""
    k = _kpis(step_length=step_length)
    rep = audit_run(write_run(tmp_path, step_length=step_length))
    assert k.promises.late_pickups == int(late)
    assert ("late" in _broken(rep)) is late
    assert (k.promises.by_kind.prebooked.kept_share == 0.0) is late


@pytest.mark.parametrize("step_length", [0.1, 1.0, 2.5, 10.0])
@pytest.mark.parametrize(("beyond", "late"), [(0.0, False), (0.01, True)])
def test_tolerance_is_two_steps(tmp_path, step_length, beyond, late):
    """A pick-up exactly two steps after the latest pick-up is on time, a hundredth of a
    second more is late; a ride exactly two steps over the promised maximum likewise."""
    trips = with_trip(TRIPS, "late", pickup=1000.0 + MAX_WAIT + 2 * step_length + beyond)
    longest = (1 + MAX_DETOUR) * DIRECT + BOARDING + 2 * step_length + beyond
    trips = with_trip(trips, "long", dropoff=500.0 + longest)
    k = _kpis(trips, step_length)
    rep = audit_run(
        write_run(tmp_path, requests=request_rows(trips), stops=stop_rows(trips), step_length=step_length)
    )
    assert k.promises.late_pickups == rep.count(Check.LATE_PICKUP) == int(late)
    assert k.promises.detour_violations == rep.count(Check.DETOUR_OVER) == int(late)


def test_customer_still_on_board_is_judged_on_pickup_only():
    """A customer on board when the run ended has no ride yet: never "detour over"."""
    trips = with_trip(TRIPS, "long", dropoff=math.nan, status="unfinished")
    j = judge(request_rows(trips), PromiseRules(MAX_DETOUR, BOARDING, 1.0))
    assert len(j.picked) == 3 and not j.detour_over.any()


def test_early_pickup_breaks_the_promise():
    """A pick-up before t_e is never kept (and the audit calls it an integrity violation)."""
    trips = with_trip(TRIPS, "ok", pickup=99.0)
    j = judge(request_rows(trips), PromiseRules(MAX_DETOUR, BOARDING, 10.0))
    assert j.early.tolist() == [True, False, False]
    assert not j.kept.iloc[0]


def test_rules_refuse_nonsense():
    """Rules with a non-finite or non-positive step length are a bug, not a silent pass."""
    for bad in (0.0, math.nan, -1.0):
        with pytest.raises(ValueError, match="step_length"):
            PromiseRules(MAX_DETOUR, BOARDING, bad)
    assert PromiseRules(MAX_DETOUR, BOARDING, 0.5).tolerance == 1.0
