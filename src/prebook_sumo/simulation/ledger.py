"""The request ledger: every request's state, changed only through events.

The loop (and the baseline) own one ledger per run. Each change is a
:class:`~prebook_sumo.model.RequestEvent` with its time: it updates the request's
:class:`~prebook_sumo.model.RequestRecord`, is kept in :attr:`Ledger.events`, and goes to
``sink`` at once (the run folder's ``request_log.csv``, appended as it happens, so even a
killed run leaves every answered and boarded customer on disk).

Statuses move only forward (:data:`NEXT`); anything else is a bug and raises
:class:`LedgerError`.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable, Iterator, Mapping
from dataclasses import replace

from prebook_sumo.model import RequestEvent, RequestId, RequestRecord, RequestStatus, TripSpec, VehicleId

S = RequestStatus
NEXT: Mapping[RequestStatus, frozenset[RequestStatus]] = {
    S.PENDING: frozenset({S.ACCEPTED, S.REJECTED}),
    S.ACCEPTED: frozenset({S.ONBOARD, S.LOST_VEHICLE}),
    S.ONBOARD: frozenset({S.SERVED, S.LOST_VEHICLE}),
    S.REJECTED: frozenset(),
    S.SERVED: frozenset(),
    S.LOST_VEHICLE: frozenset(),
}

EventSink = Callable[[RequestEvent], None]


class LedgerError(RuntimeError):
    """A request changed state out of order: a bug in the loop, never a user error."""


class Ledger:
    """Requests by id, in demand order, each with its current record."""

    def __init__(self, trips: Iterable[TripSpec], sink: EventSink | None = None) -> None:
        self._records: dict[RequestId, RequestRecord] = {t.id: RequestRecord(t) for t in trips}
        self._sink = sink
        self.events: list[RequestEvent] = []
        # records with an open status: the loop asks has_open() at every step after the
        # end of the day, and a scan of a day's 20,000 records each time added up
        self._open = sum(r.status.is_open for r in self._records.values())

    # -- reading -----------------------------------------------------------------------
    def __getitem__(self, rid: RequestId) -> RequestRecord:
        return self._records[rid]

    def __contains__(self, rid: object) -> bool:
        return rid in self._records

    def __iter__(self) -> Iterator[RequestRecord]:
        return iter(self._records.values())

    def __len__(self) -> int:
        return len(self._records)

    def status(self, rid: RequestId) -> RequestStatus:
        return self._records[rid].status

    def with_status(self, status: RequestStatus) -> list[RequestId]:
        return [rid for rid, r in self._records.items() if r.status is status]

    def has_open(self) -> bool:
        """Some customer is still owed an answer, a pick-up or a drop-off."""
        return self._open > 0

    def counts(self) -> dict[str, int]:
        served = sum(r.status is S.SERVED for r in self._records.values())
        rejected = sum(r.status is S.REJECTED for r in self._records.values())
        return {"served": served, "rejected": rejected}

    # -- changes -----------------------------------------------------------------------
    def replace_trip(self, trip: TripSpec) -> None:
        """A pending request's promise, recomputed when it is asked (live travel times)."""
        rec = self._records[trip.id]
        if rec.status is not S.PENDING:
            raise LedgerError(f"request {trip.id}: its trip changed while {rec.status}")
        self._records[trip.id] = replace(rec, trip=trip)

    def accept(self, rid: RequestId, t: float) -> None:
        self._change(rid, S.ACCEPTED, t, answer_time=t)

    def reject(self, rid: RequestId, t: float) -> None:
        self._change(rid, S.REJECTED, t, answer_time=t)

    def assign(self, rid: RequestId, vehicle: VehicleId, t: float) -> None:
        """The vehicle planned to pick the customer up (logged only when it changes)."""
        rec = self._records[rid]
        if rec.vehicle == vehicle:
            return
        self._records[rid] = replace(rec, vehicle=vehicle)
        self._emit(RequestEvent(t, rid, None, vehicle))

    def pick_up(self, rid: RequestId, vehicle: VehicleId, *, arrival: float, pickup_time: float) -> None:
        self._change(
            rid, S.ONBOARD, pickup_time, vehicle=vehicle, pickup_arrival=arrival, pickup_time=pickup_time
        )

    def drop_off(self, rid: RequestId, t: float) -> None:
        self._change(rid, S.SERVED, t, dropoff_time=t)

    def lose_vehicle(self, rid: RequestId, t: float) -> None:
        """The customer's vehicle (on board or assigned) vanished from SUMO at ``t``."""
        self._change(rid, S.LOST_VEHICLE, t)

    def _change(self, rid: RequestId, status: RequestStatus, t: float, **fields: object) -> None:
        rec = self._records[rid]
        if status not in NEXT[rec.status]:
            raise LedgerError(f"request {rid}: {rec.status} → {status} is not allowed")
        new = replace(rec, status=status, **fields)  # type: ignore[arg-type]
        self._records[rid] = new
        self._open -= rec.status.is_open and not status.is_open  # no status reopens (NEXT)
        arrival = new.pickup_arrival if status is S.ONBOARD else math.nan
        self._emit(RequestEvent(t, rid, status, new.vehicle, arrival))

    def _emit(self, event: RequestEvent) -> None:
        self.events.append(event)
        if self._sink is not None:
            self._sink(event)
