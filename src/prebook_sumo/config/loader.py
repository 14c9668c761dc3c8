"""Loading a config: YAML (``yaml.safe_load``) into the validated, frozen dataclasses of
:mod:`prebook_sumo.config.sections`.

Validation happens here, where input enters: an unknown key, a wrong type, a value out of
range or a missing file raises :class:`~prebook_sumo.errors.ConfigError` whose message
names the file, the dotted key, the value and what is allowed.

Relative paths in a config file are resolved against that file's directory.
"""

from __future__ import annotations

import dataclasses
import math
import re
import types
import typing
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Literal

from prebook_sumo import scenarios
from prebook_sumo.config.sections import Config, DemandConfig
from prebook_sumo.errors import ConfigError
from prebook_sumo.yaml_input import parse_yaml, read_text_file


def default_config_path() -> Path:
    """The default scenario: ``configs/demo.yaml`` of the working directory, else the demo
    shipped in the package (:mod:`prebook_sumo.scenarios`)."""
    here = Path.cwd() / "configs" / "demo.yaml"
    if here.is_file():
        return here
    return scenarios.demo_config()


def load_config(path: Path | None = None, overrides: list[str] | tuple[str, ...] = ()) -> Config:
    """Read a YAML config, apply ``key.path=value`` overrides and validate everything."""
    path = Path(path) if path is not None else default_config_path()
    data = parse_yaml(read_text_file(path, "config file"), f"config file {path}")
    if data is None:
        raise ConfigError(
            f"config file {path} is empty; give at least the sections that differ from the "
            "defaults, e.g. network: {{net_file: my.net.xml}} (see configs/demo.yaml)"
        )
    if not isinstance(data, dict):
        raise ConfigError(f"config file {path}: the top level must be a mapping of sections")
    if scenarios.is_shipped(path):  # never write into the installed package: into ./output/
        output = data.setdefault("output", {})
        if isinstance(output, dict):
            output["dir"] = str(Path.cwd() / "output" / path.stem)
    keys = frozenset(_apply_override(data, item) for item in overrides)
    return config_from_dict(data, source=str(path), base_dir=path.parent, overridden=keys)


@dataclass(frozen=True)
class _Ctx:
    """Where values come from, for error messages: the file, or a --set override."""

    source: str
    base_dir: Path
    overridden: frozenset[str] = frozenset()

    def at(self, key: str) -> str:
        parts = key.split(".")
        prefixes = {".".join(parts[: i + 1]) for i in range(len(parts))}
        return f"--set {key}" if prefixes & self.overridden else f"{self.source}: {key}"


def config_from_dict(
    data: dict[str, Any],
    *,
    source: str = "<dict>",
    base_dir: Path | None = None,
    overridden: frozenset[str] = frozenset(),
) -> Config:
    ctx = _Ctx(source, base_dir or Path.cwd(), overridden)
    cfg = _build(Config, data, "", ctx)
    cfg = dataclasses.replace(cfg, source=source)
    _check_cross_fields(cfg, ctx)
    return cfg


def _apply_override(data: dict[str, Any], item: str) -> str:
    key, sep, raw = item.partition("=")
    key = key.strip()
    if not sep or not key:
        raise ConfigError(f"--set {item!r}: expected key.path=value, e.g. --set fleet.size=30")
    try:
        value = parse_yaml(raw, f"--set {key}")
    except ConfigError:
        value = raw
    node = data
    parts = key.split(".")
    if not all(parts):
        raise ConfigError(f"--set {item!r}: {key!r} is not a dotted key path, e.g. fleet.size")
    for i, part in enumerate(parts[:-1]):
        child = node.setdefault(part, {})
        if child is None:
            child = node[part] = {}
        if not isinstance(child, dict):
            raise ConfigError(f"--set {item!r}: {'.'.join(parts[: i + 1])!r} is not a section")
        node = child
    node[parts[-1]] = value
    return key


def _build(cls: type, data: Any, prefix: str, ctx: _Ctx) -> Any:
    where = prefix.rstrip(".") or "top level"
    if data is None:
        data = {}
    if not isinstance(data, dict):
        raise ConfigError(f"{ctx.at(where)} must be a mapping of keys, got {data!r}")
    hints = typing.get_type_hints(cls)
    fields = {f.name: f for f in dataclasses.fields(cls) if not f.metadata.get("internal")}
    unknown = sorted((k for k in data if k not in fields), key=str)
    if unknown:
        raise ConfigError(
            f"{ctx.at(prefix + str(unknown[0]))}: unknown key; allowed keys in {where}: {', '.join(fields)}"
        )
    kwargs = {}
    for name, f in fields.items():
        if name not in data:
            continue
        kwargs[name] = _convert(hints[name], data[name], f"{prefix}{name}", f.metadata, ctx)
    return cls(**kwargs)


# a number written without YAML 1.1's dot, e.g. 1e3 (YAML reads it as a string)
_NUMBER = re.compile(r"[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?")


def _number(value: Any) -> Any:
    if isinstance(value, str) and _NUMBER.fullmatch(value.strip()):
        return float(value)
    return value


def _convert(tp: Any, value: Any, key: str, meta: Any, ctx: _Ctx) -> Any:
    origin = typing.get_origin(tp)
    if isinstance(tp, type) and dataclasses.is_dataclass(tp):
        return _build(tp, value, key + ".", ctx)
    if origin in (types.UnionType, typing.Union):
        args = [a for a in typing.get_args(tp) if a is not type(None)]
        if value is None:
            return None
        return _convert(args[0], value, key, meta, ctx)
    if origin is Literal:
        allowed = typing.get_args(tp)
        if not isinstance(value, str) or value not in allowed:
            raise ConfigError(f"{ctx.at(key)} = {value!r} is not allowed; choose one of {', '.join(allowed)}")
        return value
    if tp is bool:
        if not isinstance(value, bool):
            raise ConfigError(f"{ctx.at(key)} = {value!r} must be true or false")
        return value
    if tp is int:
        value = _number(value)
        if isinstance(value, float) and math.isfinite(value) and value.is_integer():
            value = int(value)  # 1e3 or 30.0 for a count
        if isinstance(value, bool) or not isinstance(value, int):
            raise ConfigError(f"{ctx.at(key)} = {value!r} must be a whole number")
        _check_range(value, key, meta, ctx)
        return value
    if tp is float:
        value = _number(value)
        if isinstance(value, bool) or not isinstance(value, int | float):
            raise ConfigError(f"{ctx.at(key)} = {value!r} must be a number")
        if not math.isfinite(value):
            raise ConfigError(f"{ctx.at(key)} = {value!r} must be a finite number (not NaN or infinity)")
        _check_range(float(value), key, meta, ctx)
        return float(value)
    if tp is Path:
        if not isinstance(value, str) or not value.strip() or "\0" in value:
            raise ConfigError(f"{ctx.at(key)} = {value!r} must be a file path (a string)")
        p = Path(value).expanduser()
        return p if p.is_absolute() else (ctx.base_dir / p).resolve()
    if tp is str:
        if not isinstance(value, str) or not value:
            raise ConfigError(f"{ctx.at(key)} = {value!r} must be a non-empty string")
        if meta.get("pattern") and not re.fullmatch(meta["pattern"], value):
            raise ConfigError(f"{ctx.at(key)} = {value!r} is not allowed; {meta.get('pattern_doc')}")
        return value
    raise TypeError(f"config field {key} has unsupported type {tp}")  # a bug, not user input


def _check_range(value: float, key: str, meta: Any, ctx: _Ctx) -> None:
    lo, hi, lo_open = meta.get("lo"), meta.get("hi"), meta.get("lo_open", False)
    allowed = (f"> {lo:g}" if lo_open else f">= {lo:g}") if lo is not None else ""
    if hi is not None:
        allowed += f"{' and ' if allowed else ''}<= {hi:g}"
    if (lo is not None and (value < lo or (lo_open and value == lo))) or (hi is not None and value > hi):
        shown = f"{value:g}" if isinstance(value, float) else repr(value)
        raise ConfigError(f"{ctx.at(key)} = {shown} is out of range; it must be {allowed}")


def _check_cross_fields(cfg: Config, ctx: _Ctx) -> None:
    sim, op, dem, net = cfg.simulation, cfg.operator, cfg.demand, cfg.network
    at = ctx.at

    def blame(*keys: str) -> str:
        """A check of two keys blames the one a --set changed, else the file."""
        hit = next((k for k in keys if at(k).startswith("--set")), None)
        return f"--set {hit}: " if hit else f"{ctx.source}: "

    if sim.end <= sim.start:
        raise ConfigError(
            f"{blame('simulation.end', 'simulation.start')}simulation.end = {sim.end:g} must be after "
            f"simulation.start = {sim.start:g}"
        )
    window = sim.end - sim.start
    if op.t_rev < op.t_short:
        raise ConfigError(
            f"{blame('operator.t_rev', 'operator.t_short')}operator.t_rev = {op.t_rev:g} must be >= "
            f"operator.t_short = {op.t_short:g}"
        )
    if op.lns.max_remove < op.lns.min_remove:
        raise ConfigError(
            f"{blame('operator.lns.max_remove', 'operator.lns.min_remove')}operator.lns.max_remove = "
            f"{op.lns.max_remove} must be >= operator.lns.min_remove = {op.lns.min_remove}"
        )
    if op.delta_t < sim.step_length:
        raise ConfigError(
            f"{blame('operator.delta_t', 'simulation.step_length')}operator.delta_t = {op.delta_t:g} must "
            f"be >= simulation.step_length = {sim.step_length:g}"
        )
    if op.delta_t > window:
        raise ConfigError(
            f"{blame('operator.delta_t', 'simulation.end', 'simulation.start')}operator.delta_t = "
            f"{op.delta_t:g} s is longer than the simulated window (simulation.end - simulation.start = "
            f"{window:g} s): the operator would plan at most once"
        )
    if sim.step_length > window:
        raise ConfigError(
            f"{blame('simulation.step_length', 'simulation.end', 'simulation.start')}"
            f"simulation.step_length = {sim.step_length:g} s is longer than the simulated window "
            f"({window:g} s)"
        )
    if op.offline_travel_time_factor is not None and op.offline_travel_times != "constant":
        raise ConfigError(
            f"{blame('operator.offline_travel_time_factor', 'operator.offline_travel_times')}"
            f"operator.offline_travel_time_factor = {op.offline_travel_time_factor:g} is used only with "
            f"operator.offline_travel_times: constant (it is {op.offline_travel_times}); set both or neither"
        )
    _check_prebooking_lead(dem, blame)
    _check_input_file(net.net_file, "network.net_file", at)
    if net.factors_file is not None:
        _check_input_file(net.factors_file, "network.factors_file", at)
    if net.learned_warm_start is not None:
        _check_input_file(net.learned_warm_start, "network.learned_warm_start", at)
        if net.travel_times != "learned":
            raise ConfigError(
                f"{blame('network.learned_warm_start', 'network.travel_times')}network.learned_warm_start "
                f"needs network.travel_times = learned (it is {net.travel_times})"
            )
    if net.signal_timed_etas and net.travel_times != "learned":
        raise ConfigError(
            f"{blame('network.signal_timed_etas', 'network.travel_times')}network.signal_timed_etas "
            f"needs network.travel_times = learned (it is {net.travel_times}): only the learned times "
            "split an edge's mean into driving and the wait at its end, so the signals are not counted twice"
        )
    bg = cfg.background.file
    if bg is not None:
        _check_input_file(bg, "background.file", at)
        if bg.suffix.lower() not in (".csv", ".xml"):
            raise ConfigError(
                f"{at('background.file')} = {bg} must be a request CSV (.csv) or a SUMO route/trip "
                "file (.xml)"
            )
    warmup, start = cfg.background.warmup, cfg.simulation.start
    if warmup > start:
        raise ConfigError(
            f"{blame('background.warmup', 'simulation.start')}background.warmup = {warmup:g} s must be "
            f"<= simulation.start = {start:g} s: SUMO cannot start before 0 s"
        )
    if dem.source == "file":
        if dem.file is None:
            raise ConfigError(
                f"{blame('demand.source', 'demand.file')}demand.source = file needs demand.file "
                "(a request CSV)"
            )
        _check_input_file(dem.file, "demand.file", at)
    fc = op.forecast
    if fc.method == "ghosts":
        if fc.file is not None:
            _check_input_file(fc.file, "operator.forecast.file", at)
        elif dem.source != "synthetic":
            raise ConfigError(
                f"{blame('operator.forecast.method', 'operator.forecast.file', 'demand.source')}"
                "operator.forecast.method = ghosts with demand.source = file needs operator.forecast.file "
                "(a request CSV of another day, e.g. written by `prebook-sumo demand` with another seed)"
            )


def _check_prebooking_lead(dem: DemandConfig, blame: Callable[..., str]) -> None:
    """The lead-time model's keys fit together (see ``demand.prebooking_lead``)."""
    lead = dem.prebooking_lead
    if lead in ("uniform", "lognormal") and dem.prebooking_lead_max < dem.prebooking_lead_min:
        raise ConfigError(
            f"{blame('demand.prebooking_lead_max', 'demand.prebooking_lead_min')}"
            f"demand.prebooking_lead_max = {dem.prebooking_lead_max:g} must be >= "
            f"demand.prebooking_lead_min = {dem.prebooking_lead_min:g}"
        )
    if lead == "lognormal" and dem.prebooking_lead_min <= 0:
        raise ConfigError(
            f"{blame('demand.prebooking_lead_min', 'demand.prebooking_lead')}demand.prebooking_lead = "
            "lognormal needs demand.prebooking_lead_min > 0 (the logarithm of 0 is undefined); "
            "use uniform for lead times from 0"
        )
    if lead == "file" and (dem.source != "file" or dem.prebooking_share > 0):
        raise ConfigError(
            f"{blame('demand.prebooking_lead', 'demand.source', 'demand.prebooking_share')}"
            "demand.prebooking_lead = file takes the request_time column of the pre-booked rows of "
            "demand.file: it needs demand.source: file and demand.prebooking_share: 0 (the file's kinds)"
        )


def _check_input_file(path: Path, key: str, at: Any) -> None:
    if path.is_dir():
        raise ConfigError(f"{at(key)} = {path} is a folder, not a file")
    if not path.is_file():
        raise ConfigError(f"{at(key)} = {path} does not exist")
