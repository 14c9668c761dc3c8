"""A net's fixed-time signal plans, read from the net file: when each turn is green, and
a drive timed through them.

Why: under signals, averaged edge times (even learned ones, junction waits included) miss
most of a short leg: one red light is 20-40 % of a 3-minute drive, and whether a leg
meets it is decided by when the leg starts, not by chance. The coordinated Manhattan net
(``build-net --traffic-lights coordinated``) runs static plans on one cycle with fixed
offsets, so a drive that knows its start time, its route and its running speeds also
knows the phase it meets at every signal. Measured on the morning peak (every
stop-to-stop drive of the fleet timed on the oracle's route from the time it pulled out
of its stop): the |error| median falls from 11.6 % (learned mean) to 4.8 %, on the 3- to
5-minute legs from 12.4 % to 2.1 %; the p90 stays ~32 % (queues behind other cars and
jams, which a plan cannot see). See ``benchmarks/results/ride_delays.md``.

SUMO's semantics, checked against libsumo in ``tests/test_signals.py``: a plan with
``offset`` o is at position ``(t - o) mod cycle`` of its phase list at time t (a phase
ending exactly at a step still shows at that step); a link is
green in a phase whose state has ``G`` or ``g`` at the link's index (``g``: green without
priority, e.g. a permitted left turn); yellow counts as red (a car that can stop, does).
Actuated or multi-program signals are not modelled: :meth:`SignalPlans.from_net` reads the
first static program of each signal and refuses nothing, but only ``static`` plans are
timed (others count as always green, so a net with them is timed as without them).
"""

from __future__ import annotations

import bisect
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import sumolib

from prebook_sumo.errors import NetworkError
from prebook_sumo.model import Position

if TYPE_CHECKING:
    from prebook_sumo.network.oracle import SumoNetwork

__all__ = ["LOST_TIME", "SignalPlans", "SignalTimedOracle", "TurnSignal"]

LOST_TIME = 4.0
"""Seconds a car stopped at a red light loses after it turns green (reaction and
acceleration): the value that fitted the Manhattan morning peak best among 2, 4 and 6 s."""


@dataclass(frozen=True, slots=True)
class TurnSignal:
    """One signalled turn: its plan's cycle and offset, and the green intervals of its link
    within the cycle (``starts`` ascending, ``ends`` the matching ends; both in
    ``[0, cycle]``, adjacent green phases merged). A turn is green at cycle positions
    ``start < pos <= end``."""

    tls: str
    link: int
    cycle: float
    offset: float
    starts: tuple[float, ...]
    ends: tuple[float, ...]

    def green(self, t: float) -> bool:
        """Whether the turn shows green at ``t``."""
        pos = self._position(t)
        k = bisect.bisect_left(self.starts, pos) - 1
        return k >= 0 and pos <= self.ends[k]

    def wait(self, t: float) -> float:
        """Seconds from ``t`` until the turn is green (0: green now)."""
        if not self.starts:
            return 0.0  # never green in its plan: not a turn the fleet can wait for
        pos = self._position(t)
        k = bisect.bisect_left(self.starts, pos) - 1
        if k >= 0 and pos <= self.ends[k]:
            return 0.0
        if k + 1 < len(self.starts):
            return self.starts[k + 1] - pos
        return self.cycle - pos + self.starts[0]

    def _position(self, t: float) -> float:
        """Position in the cycle, in (0, cycle]: the phase shown at a step is the one that
        ran up to it (SUMO shows a switch from the step after it on)."""
        return self.cycle - (self.offset - t) % self.cycle


@dataclass(frozen=True)
class SignalPlans:
    """The signalled turns of a net, keyed by (from edge, to edge). A turn served by
    several lanes takes the connection of its rightmost lane (lane 0 first): where the
    fleet stops and turns right; on SUMO's guessed plans all lanes of one turn share
    a signal group."""

    turns: dict[tuple[str, str], TurnSignal]
    via_length: dict[tuple[str, str], float]  # length of the turn's junction lane [m]
    lengths: dict[str, float]  # edge lengths [m]

    @classmethod
    def from_net(cls, net_file: Path) -> SignalPlans:
        try:
            net = sumolib.net.readNet(str(net_file), withInternal=True, withPrograms=True)
        except Exception as exc:  # sumolib raises whatever its XML parser raises
            raise NetworkError(f"{net_file}: cannot read the net's signal plans ({exc})") from None
        plans: dict[str, tuple[float, list[tuple[float, str]]]] = {}
        for tl in net.getTrafficLights():
            programs = tl.getPrograms()
            if not programs:
                continue
            program = programs[sorted(programs)[0]]
            if program.getType() != "static":
                continue
            phases = [(float(p.duration), p.state) for p in program.getPhases()]
            plans[tl.getID()] = (float(program.getOffset()), phases)
        turns: dict[tuple[str, str], TurnSignal] = {}
        via: dict[tuple[str, str], float] = {}
        lane_length = {
            lane.getID(): lane.getLength()
            for edge in net.getEdges(withInternal=True)
            for lane in edge.getLanes()
        }
        for edge in net.getEdges(withInternal=False):
            for lane in edge.getLanes():  # lane 0 first
                for c in lane.getOutgoing():
                    key = (edge.getID(), c.getTo().getID())
                    if key in via:
                        continue
                    via[key] = lane_length.get(c.getViaLaneID(), 0.0)
                    tls = c.getTLSID()
                    if tls and tls in plans:
                        turns[key] = _turn(tls, int(c.getTLLinkIndex()), *plans[tls])
        lengths = {e.getID(): e.getLength() for e in net.getEdges(withInternal=False)}
        return cls(turns, via, lengths)

    def wait(self, from_edge: str, to_edge: str, t: float) -> float:
        """Seconds a car reaching the end of ``from_edge`` at ``t`` waits to turn onto
        ``to_edge`` (0: green, or no signal)."""
        turn = self.turns.get((from_edge, to_edge))
        return 0.0 if turn is None else turn.wait(t)

    def drive(
        self,
        route: Sequence[str],
        start_offset: float,
        end_offset: float,
        t0: float,
        speed: Callable[[str], float],
        *,
        lost_time: float = LOST_TIME,
    ) -> float:
        """Arrival time of a drive along ``route`` from ``start_offset`` on its first edge
        (at ``t0``) to ``end_offset`` on its last: each edge at ``speed(edge)`` [m/s] (its
        running speed, the junction waits not included), each junction lane at the speed
        of the edge before it, and at each signalled turn the wait for green plus
        ``lost_time`` when it had to stop. No queue: a car behind others waits longer."""
        if not route:
            raise NetworkError("a drive needs at least one edge")
        t = t0
        last = len(route) - 1
        for k, edge in enumerate(route):
            v = speed(edge)
            start = start_offset if k == 0 else 0.0
            end = end_offset if k == last else self.lengths[edge]
            t += max(end - start, 0.0) / v
            if k < last:
                w = self.wait(edge, route[k + 1], t)
                if w > 0.0:
                    t += w + lost_time
                t += self.via_length.get((edge, route[k + 1]), 0.0) / v
        return t


def _turn(tls: str, link: int, offset: float, phases: list[tuple[float, str]]) -> TurnSignal:
    """The link's green intervals in cycle position, adjacent green phases merged."""
    cycle = sum(d for d, _ in phases)
    if cycle <= 0:
        raise NetworkError(f"signal {tls!r}: its plan's cycle is {cycle:g} s")
    starts: list[float] = []
    ends: list[float] = []
    pos = 0.0
    for duration, state in phases:
        if link < len(state) and state[link] in "Gg":
            if ends and ends[-1] == pos:
                ends[-1] = pos + duration
            else:
                starts.append(pos)
                ends.append(pos + duration)
        pos += duration
    return TurnSignal(tls, link, cycle, offset, tuple(starts), tuple(ends))


class SignalTimedOracle:
    """A :class:`~prebook_sumo.network.oracle.NetworkOracle` whose drives are timed through
    the signal plans: on the network's fastest route, each edge at its running speed
    (:meth:`SumoNetwork.running_speed`), plus the network's ``leg_overhead`` (a standing
    start and a stop); distances are the network's. For ETAs (``network.signal_timed_etas``):
    the planners keep the network's own times, so decisions do not change."""

    def __init__(self, network: SumoNetwork, plans: SignalPlans, *, lost_time: float = LOST_TIME) -> None:
        self.network, self.plans, self.lost_time = network, plans, lost_time

    def travel_time(self, a: Position, b: Position, t: float = 0.0) -> float:
        if a == b:
            return 0.0
        net = self.network
        route = net.route(a, b)
        end = self.plans.drive(
            route, a.offset, b.offset, t, lambda e: net.running_speed(e, t), lost_time=self.lost_time
        )
        return end - t + net.leg_overhead

    def distance(self, a: Position, b: Position) -> float:
        return self.network.distance(a, b)
