"""The request ledger: statuses only move forward, every change is an event with its time."""

from __future__ import annotations

import math

import pytest

from prebook_sumo.model import Position, Request, RequestKind, RequestStatus, TripSpec
from prebook_sumo.simulation.ledger import Ledger, LedgerError

S = RequestStatus


def _trips(*ids: str) -> list[TripSpec]:
    p = Position("e", 1.0)
    return [
        TripSpec(Request(i, RequestKind.ON_DEMAND, 5.0, 5.0, p, p), 60.0, 500.0, 365.0, 114.0) for i in ids
    ]


def test_a_served_request_leaves_one_event_per_change():
    """accept → assign → pick up → drop off: four events with their times, also in the sink."""
    seen = []
    ledger = Ledger(_trips("a"), sink=seen.append)
    ledger.accept("a", 10.0)
    ledger.assign("a", "v1", 10.0)
    ledger.assign("a", "v1", 20.0)  # unchanged: no event
    ledger.pick_up("a", "v1", arrival=50.0, pickup_time=55.0)
    ledger.drop_off("a", 200.0)
    assert [(e.time, e.status) for e in ledger.events] == [
        (10.0, S.ACCEPTED),
        (10.0, None),
        (55.0, S.ONBOARD),
        (200.0, S.SERVED),
    ]
    assert seen == ledger.events
    rec = ledger["a"]
    assert (rec.answer_time, rec.pickup_arrival, rec.pickup_time, rec.dropoff_time) == (
        10.0,
        50.0,
        55.0,
        200.0,
    )
    assert rec.vehicle == "v1" and rec.status.outcome == "served" and not ledger.has_open()


@pytest.mark.parametrize(
    "steps",
    [
        ["pick_up"],  # picked up before an answer
        ["accept", "accept"],
        ["reject", "accept"],
        ["accept", "drop_off"],
        ["accept", "reject"],
    ],
)
def test_out_of_order_changes_are_refused(steps: list[str]):
    """A status never moves back or skips a step."""
    ledger = Ledger(_trips("a"))
    calls = {
        "accept": lambda: ledger.accept("a", 1.0),
        "reject": lambda: ledger.reject("a", 1.0),
        "pick_up": lambda: ledger.pick_up("a", "v", arrival=2.0, pickup_time=2.0),
        "drop_off": lambda: ledger.drop_off("a", 3.0),
    }
    with pytest.raises(LedgerError):
        for step in steps:
            calls[step]()


def test_open_counts_and_outcomes():
    """Open = pending, accepted or on board; the table says unfinished for those."""
    ledger = Ledger(_trips("a", "b", "c"))
    ledger.reject("b", 1.0)
    ledger.accept("c", 1.0)
    assert ledger.has_open() and ledger.counts() == {"served": 0, "rejected": 1}
    assert [r.status.outcome for r in ledger] == ["unfinished", "rejected", "unfinished"]
    assert ledger.with_status(S.REJECTED) == ["b"] and math.isnan(ledger["a"].answer_time)


def test_a_trip_is_replaced_only_while_pending():
    ledger = Ledger(_trips("a"))
    new = _trips("a")[0]
    ledger.replace_trip(new)
    ledger.accept("a", 1.0)
    with pytest.raises(LedgerError):
        ledger.replace_trip(new)


def test_a_lost_vehicle_ends_its_accepted_and_onboard_customers():
    """lose_vehicle ends an accepted or on-board request as lost_vehicle (a final, closed status
    written as such to requests.csv); a pending or served one cannot lose a vehicle."""
    ledger = Ledger(_trips("a", "b", "c", "d"))
    for rid in ("a", "b", "d"):
        ledger.accept(rid, 10.0)
        ledger.assign(rid, "v1", 10.0)
    ledger.pick_up("b", "v1", arrival=50.0, pickup_time=55.0)
    ledger.pick_up("d", "v1", arrival=50.0, pickup_time=55.0)
    ledger.drop_off("d", 90.0)
    ledger.lose_vehicle("a", 100.0)
    ledger.lose_vehicle("b", 100.0)
    assert ledger.status("a") is ledger.status("b") is S.LOST_VEHICLE
    assert S.LOST_VEHICLE.outcome == "lost_vehicle" and not S.LOST_VEHICLE.is_open
    assert [e.status for e in ledger.events[-2:]] == [S.LOST_VEHICLE, S.LOST_VEHICLE]
    for rid in ("c", "d", "a"):  # pending, served, already lost
        with pytest.raises(LedgerError):
            ledger.lose_vehicle(rid, 110.0)
    assert ledger.has_open() is True  # "c" is still pending


def test_has_open_follows_every_way_a_request_closes():
    """has_open() (a count kept as statuses change) agrees with a scan of the records as
    requests are rejected, served and lost, and after a refused change."""
    ledger = Ledger(_trips("a", "b", "c", "d"))

    def scan() -> bool:
        return any(r.status.is_open for r in ledger)

    ledger.reject("a", 1.0)
    ledger.accept("b", 1.0)
    ledger.accept("c", 1.0)
    ledger.pick_up("b", "v1", arrival=5.0, pickup_time=5.0)
    with pytest.raises(LedgerError):
        ledger.reject("b", 6.0)  # refused: nothing changes
    ledger.drop_off("b", 9.0)
    ledger.lose_vehicle("c", 9.0)
    assert ledger.has_open() is scan() is True  # "d" is still pending
    ledger.accept("d", 10.0)
    ledger.pick_up("d", "v2", arrival=11.0, pickup_time=12.0)
    assert ledger.has_open() is scan() is True
    ledger.lose_vehicle("d", 13.0)
    assert ledger.has_open() is scan() is False
