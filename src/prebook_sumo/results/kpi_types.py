"""Typed KPIs: one frozen dataclass per group of ``kpis.json``.

Attributes carry Python names (``kpis.by_kind.on_demand.wait.median``); each field's
``json`` metadata gives its key in ``kpis.json`` where the two differ (``wait`` →
``wait_s``). :meth:`Kpis.to_dict` walks the dataclasses in field order and gives exactly
the structure ``kpis.json`` always had (non-finite numbers become ``null``), so files
written before and after the typed KPIs compare equal. :class:`Kpis` is also a read-only
``Mapping`` over that dict, for code that still indexes KPIs by strings.
"""

from __future__ import annotations

import copy
import dataclasses
import json
import math
import types
from collections.abc import Iterator, Mapping
from dataclasses import dataclass, field
from functools import cached_property
from typing import Any, Generic, TypeVar, Union, cast, get_args, get_origin, get_type_hints

import numpy as np

T = TypeVar("T")


def _key(name: str) -> dict[str, str]:
    return {"json": name}


@dataclass(frozen=True)
class Stats:
    """Mean, median, 90th percentile and maximum (None when there is no value)."""

    mean: float | None = None
    median: float | None = None
    p90: float | None = None
    max: float | None = None


@dataclass(frozen=True)
class PerKind(Generic[T]):
    """One value per request kind (the ``by_kind`` sections)."""

    on_demand: T
    prebooked: T

    def of(self, kind: str) -> T:
        """The value of ``kind`` ("on_demand" or "prebooked")."""
        if kind not in ("on_demand", "prebooked"):
            raise KeyError(kind)
        return cast(T, getattr(self, kind))


@dataclass(frozen=True)
class KindKpis:
    """Counts, wait [s] and detour (ratio) of one kind of request."""

    requests: int
    served: int
    rejected: int
    unfinished: int
    service_rate: float | None
    wait: Stats = field(metadata=_key("wait_s"))
    detour: Stats
    # customers whose vehicle vanished from SUMO (written only when there were any)
    lost_vehicle: int | None = field(default=None, metadata={"omit_none": True})


@dataclass(frozen=True)
class FleetKm:
    """Fleet km from SUMO's odometers; empty/occupied split by the occupancy after each stop."""

    total: float
    empty: float
    occupied: float


@dataclass(frozen=True)
class KindPromises:
    picked_up: int
    kept_share: float | None


@dataclass(frozen=True)
class PromiseKpis:
    """Promises as judged by :func:`prebook_sumo.results.promises.judge` (the audit's
    judgement too). ``kept_share``: share of picked-up customers picked up in their
    window *and* (once dropped off) within their detour limit; ``lateness``: seconds
    beyond the latest pick-up of the late ones."""

    picked_up: int
    kept_share: float | None
    late_pickups: int
    lateness: Stats = field(metadata=_key("lateness_s"))
    detour_violations: int
    by_kind: PerKind[KindPromises]
    # picked-up customers whose vehicle vanished before their drop-off (only when any)
    lost_vehicle: int | None = field(default=None, metadata={"omit_none": True})


@dataclass(frozen=True)
class EtaError:
    """Realized vs planned stop arrival, relative to the planning horizon."""

    stops: int
    relative_median: float | None
    relative_abs_median: float | None
    relative_abs_p90: float | None
    seconds_median: float | None


@dataclass(frozen=True)
class FleetKpis:
    size: int
    teleports: int
    sumo_plan_refusals: int
    repositionings: int


@dataclass(frozen=True)
class WallSeconds:
    """Wall-clock times (not part of the golden comparison: they depend on the machine)."""

    total: float | None
    sumo: float | None
    operator: float | None
    per_simulated_hour: float | None
    operator_batches: int
    # batches whose solver stopped at its time limit: their result can depend on load
    suboptimal_batches: int
    # the same for the solves of the plan made before the day (FBO windows)
    suboptimal_offline_windows: int = 0


@dataclass(frozen=True)
class BusyEdge:
    edge: str
    entered: float


@dataclass(frozen=True)
class EdgeTraffic:
    """What SUMO's edgeData says about all vehicles: km driven and the busiest edges."""

    all_vehicles_km: float
    busiest_edges: tuple[BusyEdge, ...]


@dataclass(frozen=True)
class Traffic:
    """:class:`EdgeTraffic` plus the fleet's share of it."""

    all_vehicles_km: float
    busiest_edges: tuple[BusyEdge, ...]
    fleet_share_of_vkt: float | None
    # everything that is not the fleet: background traffic (0 without it)
    background_km: float


@dataclass(frozen=True)
class BackgroundTrips:
    """What the cars that are not ours did, from SUMO's tripinfo."""

    inserted: int
    arrived: int
    km: float
    mean_duration_s: float | None
    mean_time_loss_s: float | None
    mean_depart_delay_s: float | None


@dataclass(frozen=True, eq=True)
class Kpis(Mapping[str, Any]):
    """All KPIs of one run. ``sections``: further top-level sections the loop adds
    (``live_travel_times``, ``background_demand``) as plain JSON values, written after
    ``interrupted``; ``background_trips`` last, when the run had background traffic."""

    requests: int
    served: int
    rejected: int
    unfinished: int
    by_kind: PerKind[KindKpis]
    wait: Stats = field(metadata=_key("wait_s"))
    detour: Stats
    fleet_km: FleetKm
    direct_km_served: float
    relative_saved_distance: float | None
    objective_eur: float | None
    break_even_fare_eur_per_km: float | None
    promises: PromiseKpis
    eta_error: EtaError
    fleet: FleetKpis
    wall_seconds: WallSeconds
    traffic: Traffic | None = field(default=None, metadata={"omit_none": True})
    interrupted: bool = False
    # customers on board or assigned to a vehicle SUMO removed (written only when any)
    lost_vehicle: int | None = field(default=None, metadata={"omit_none": True})
    sections: Mapping[str, Any] = field(default_factory=dict, metadata={"flatten": True}, compare=False)
    background_trips: BackgroundTrips | None = field(default=None, metadata={"omit_none": True})

    __hash__ = None  # type: ignore[assignment]  # holds a mapping

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> Kpis:
        """The typed KPIs of a ``kpis.json`` read back (``to_dict`` inverted); top-level
        keys that are no field become ``sections``. Raises ValueError naming the first
        missing key."""
        return cast(Kpis, _decode(cls, data, "kpis"))

    def with_sections(self, **sections: Any) -> Kpis:
        """A copy with further top-level sections (JSON-ready values) appended."""
        return dataclasses.replace(self, sections={**self.sections, **sections})

    def with_background_trips(self, trips: BackgroundTrips | None) -> Kpis:
        return dataclasses.replace(self, background_trips=trips)

    def to_dict(self) -> dict[str, Any]:
        """``kpis.json`` as a dict (a fresh copy: changing it does not change the KPIs)."""
        return copy.deepcopy(self._dict)

    def to_json(self, *, indent: int | None = 2) -> str:
        """The text of ``kpis.json``."""
        return json.dumps(self._dict, indent=indent, allow_nan=False)

    @cached_property
    def _dict(self) -> dict[str, Any]:
        return cast(dict[str, Any], plain(self))

    # read-only Mapping over the dict view
    def __getitem__(self, key: str) -> Any:
        return self._dict[key]

    def __iter__(self) -> Iterator[str]:
        return iter(self._dict)

    def __len__(self) -> int:
        return len(self._dict)


def plain(obj: Any) -> Any:
    """A JSON-ready copy of ``obj``: dataclasses → dicts keyed by their ``json`` names
    (``flatten`` mappings merged into their parent, ``omit_none`` fields left out when
    None), tuples → lists, numpy scalars → Python, NaN/inf → None."""
    if dataclasses.is_dataclass(obj) and not isinstance(obj, type):
        out: dict[str, Any] = {}
        for f in dataclasses.fields(obj):
            value = getattr(obj, f.name)
            if f.metadata.get("flatten"):
                out.update({str(k): plain(v) for k, v in value.items()})
            elif value is not None or not f.metadata.get("omit_none"):
                out[f.metadata.get("json", f.name)] = plain(value)
        return out
    if isinstance(obj, Mapping):
        return {str(k): plain(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [plain(v) for v in obj]
    if isinstance(obj, np.generic):
        return plain(obj.item())
    if isinstance(obj, float) and not math.isfinite(obj):
        return None
    return obj


def _decode(tp: Any, value: Any, where: str) -> Any:
    """``value`` (plain JSON) as type ``tp``, the inverse of :func:`plain`."""
    origin = get_origin(tp)
    if value is None:
        return None
    if origin in (Union, types.UnionType):
        (inner,) = [a for a in get_args(tp) if a is not type(None)]
        return _decode(inner, value, where)
    if origin is tuple:
        return tuple(_decode(get_args(tp)[0], v, f"{where}[{i}]") for i, v in enumerate(value))
    if origin is PerKind:
        (inner,) = get_args(tp)
        return PerKind(
            *(_decode(inner, _get(value, k, where), f"{where}.{k}") for k in ("on_demand", "prebooked"))
        )
    if dataclasses.is_dataclass(tp) and isinstance(tp, type):
        return _decode_dataclass(tp, value, where)
    if tp in (float, int, bool, str):
        return tp(value)
    return value  # Any, Mapping[str, Any]


def _decode_dataclass(cls: type, value: Any, where: str) -> Any:
    if not isinstance(value, Mapping):
        raise ValueError(f"{where}: expected an object, found {type(value).__name__}")
    hints = get_type_hints(cls)
    known = {f.metadata.get("json", f.name) for f in dataclasses.fields(cls)}
    kwargs: dict[str, Any] = {}
    for f in dataclasses.fields(cls):
        key = f.metadata.get("json", f.name)
        if f.metadata.get("flatten"):
            kwargs[f.name] = {k: v for k, v in value.items() if k not in known}
        elif key in value:
            kwargs[f.name] = _decode(hints[f.name], value[key], f"{where}.{key}")
        elif not f.metadata.get("omit_none"):
            raise ValueError(f"{where}: lacks {key!r}")
    return cls(**kwargs)


def _get(value: Any, key: str, where: str) -> Any:
    if not isinstance(value, Mapping) or key not in value:
        raise ValueError(f"{where}: lacks {key!r}")
    return value[key]
