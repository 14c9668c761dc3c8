"""Study files: a base scenario x a grid of config values x seeds, validated at entry.

A study YAML (``configs/studies/*.yaml``)::

    name: demo_share                 # optional; default: the file's stem
    base: ../demo.yaml               # scenario config, relative to this file
    output: ../../output/studies/demo_share   # optional; relative to this file
    set:                             # optional fixed overrides of every run
      simulation.end: 1800
    grid:                            # cartesian product; dotted config keys
      demand.prebooking_share: [0, 0.25, 0.5]
      operator.repositioning: [false, true]
    seeds: [42]                      # the seeds of each grid point
    seed_keys: [simulation.seed]     # optional: the config keys each seed is written to;
                                     # add demand.seed to draw a request set per seed
    require:                         # optional: the grid points that belong to the study
      - operator.t_rev >= operator.t_short
    results: ../../results/demo_share  # optional: the committed record (see record.py)

A ``require`` entry compares a grid or ``set`` key with another such key or a number
(``>=``, ``>``, ``<=``, ``<``, ``==``, ``!=``); points where one fails are not part of the
study (not run, not missing), e.g. the horizon grid's pairs with T_rev < T_short, which the
config refuses.

Every key is validated at entry (:func:`load_study`); every grid point's config is then
validated before any run starts (:func:`prebook_sumo.studies.sweep.plan_runs`). The run
folder of a grid point is named from its values and seed (:func:`run_name`), so a study's
expected runs are known without running anything (:func:`expected_runs`).
"""

from __future__ import annotations

import json
import operator
import re
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from itertools import product
from pathlib import Path
from typing import Any

from prebook_sumo.errors import ConfigError
from prebook_sumo.yaml_input import parse_yaml, read_text_file

GridValue = bool | int | float | str
"""A grid or ``set`` value: a YAML scalar (a config key takes no lists or mappings)."""

STUDY_KEYS = ("name", "base", "output", "set", "grid", "seeds", "seed_keys", "require", "results")
SEED_KEYS = ("simulation.seed", "demand.seed")  # config keys a study's seeds may be written to
RESERVED_KEYS = {
    "simulation.seed": "give seeds in the study's `seeds:` list",
    "output.dir": "each run writes to <study output>/runs/<run name>",
    "output.progress": "runs in a sweep never show their own progress bar",
}


@dataclass(frozen=True)
class GridAxis:
    """One dimension of the grid: a dotted config key and its values (in file order)."""

    key: str
    values: tuple[GridValue, ...]


COMPARISONS: dict[str, Callable[[Any, Any], bool]] = {
    ">=": operator.ge,
    "<=": operator.le,
    "==": operator.eq,
    "!=": operator.ne,
    ">": operator.gt,
    "<": operator.lt,
}


@dataclass(frozen=True)
class Requirement:
    """``left op right`` over a grid point's values (``right``: a key or a number)."""

    left: str
    op: str
    right: str | float

    def holds(self, values: Mapping[str, GridValue]) -> bool:
        right = values[self.right] if isinstance(self.right, str) else self.right
        return COMPARISONS[self.op](values[self.left], right)

    def __str__(self) -> str:
        right = self.right if isinstance(self.right, str) else f"{self.right:g}"
        return f"{self.left} {self.op} {right}"


def parse_requirement(text: Any, where: str, keys: Sequence[str]) -> Requirement:
    """``"KEY OP KEY"`` or ``"KEY OP NUMBER"`` with KEY a grid or set key."""
    m = (
        re.fullmatch(r"\s*([a-z0-9_.]+)\s*(>=|<=|==|!=|>|<)\s*(\S+)\s*", text)
        if isinstance(text, str)
        else None
    )
    if m is None:
        raise ConfigError(
            f"{where}: {text!r} must be 'KEY OP KEY' or 'KEY OP NUMBER' with OP one of "
            f"{', '.join(COMPARISONS)}, e.g. 'operator.t_rev >= operator.t_short'"
        )
    left, op, raw = m.groups()
    try:
        right: str | float = float(raw)
    except ValueError:
        right = raw
    for key in (left, right) if isinstance(right, str) else (left,):
        if key not in keys:
            raise ConfigError(f"{where}: {key} in {text!r} is not a key of grid or set ({', '.join(keys)})")
    return Requirement(left, op, right)


def admitted(
    grid: Mapping[str, Sequence[GridValue]],
    fixed: Mapping[str, GridValue],
    require: Sequence[Requirement],
) -> list[tuple[GridValue, ...]]:
    """The value tuples of the grid's cartesian product (file order) that meet every
    requirement."""
    keys = list(grid)
    out = []
    for values in product(*grid.values()):
        point = {**fixed, **dict(zip(keys, values, strict=True))}
        if all(r.holds(point) for r in require):
            out.append(values)
    return out


@dataclass(frozen=True)
class StudySpec:
    """A validated study file."""

    name: str
    source: Path
    base: Path
    output: Path
    fixed: tuple[tuple[str, GridValue], ...]
    grid: tuple[GridAxis, ...]
    seeds: tuple[int, ...]
    seed_keys: tuple[str, ...] = ("simulation.seed",)
    results: Path | None = None
    require: tuple[Requirement, ...] = ()

    def points(self) -> list[tuple[GridValue, ...]]:
        """The grid's value tuples that belong to the study (``require``), in sweep order."""
        return admitted({a.key: a.values for a in self.grid}, dict(self.fixed), self.require)

    @property
    def n_runs(self) -> int:
        return len(self.seeds) * len(self.points())


# -- loading and validation ---------------------------------------------------------------


def _scalar(value: Any, where: str) -> GridValue:
    if isinstance(value, bool | int | float | str):
        return value
    raise ConfigError(f"{where} = {value!r}: a config value must be a number, true/false or a string")


def _key(key: Any, where: str) -> str:
    if not isinstance(key, str) or not re.fullmatch(r"[a-z_][a-z0-9_]*(\.[a-z_][a-z0-9_]*)+", key):
        raise ConfigError(
            f"{where}: {key!r} is not a dotted config key such as fleet.size "
            "(`prebook-sumo config-keys` lists them)"
        )
    if key in RESERVED_KEYS:
        raise ConfigError(f"{where}: {key} cannot be set by a study; {RESERVED_KEYS[key]}")
    return key


def load_study(path: Path) -> StudySpec:
    """Read and validate a study YAML (structure only; see :func:`plan_runs` for the configs)."""
    path = Path(path)
    data = parse_yaml(read_text_file(path, "study file"), f"study file {path}")
    if not isinstance(data, dict):
        raise ConfigError(
            f"study file {path}: the top level must be a mapping with keys {', '.join(STUDY_KEYS)}"
        )
    unknown = sorted(set(map(str, data)) - set(STUDY_KEYS))
    if unknown:
        raise ConfigError(f"{path}: unknown key {unknown[0]!r}; allowed keys: {', '.join(STUDY_KEYS)}")
    for required in ("base", "grid", "seeds"):
        if required not in data:
            raise ConfigError(f"{path}: missing key {required!r}")

    name = data.get("name", path.stem)
    if not isinstance(name, str) or not re.fullmatch(r"[A-Za-z0-9_.-]+", name):
        raise ConfigError(f"{path}: name = {name!r} must be letters, digits, '_', '-' or '.'")
    base_raw = data["base"]
    if not isinstance(base_raw, str) or not base_raw:
        raise ConfigError(f"{path}: base = {base_raw!r} must be the path of a scenario config")
    base = (path.parent / base_raw).resolve()
    if not base.is_file():
        raise ConfigError(f"{path}: base = {base_raw} ({base}) does not exist")
    out_raw = data.get("output")
    if out_raw is None:
        output = (Path.cwd() / "output" / "studies" / name).resolve()
    elif isinstance(out_raw, str) and out_raw:
        output = (path.parent / out_raw).resolve()
    else:
        raise ConfigError(f"{path}: output = {out_raw!r} must be a folder path")

    fixed_raw = data.get("set") or {}
    if not isinstance(fixed_raw, dict):
        raise ConfigError(f"{path}: set must be a mapping of dotted config keys to values")
    fixed = tuple((_key(k, f"{path}: set"), _scalar(v, f"{path}: set.{k}")) for k, v in fixed_raw.items())

    grid_raw = data["grid"]
    if not isinstance(grid_raw, dict) or not grid_raw:
        raise ConfigError(
            f"{path}: grid must be a non-empty mapping of dotted config keys to lists of values, "
            "e.g. grid: {fleet.size: [150, 200]}"
        )
    axes = []
    for k, values in grid_raw.items():
        key = _key(k, f"{path}: grid")
        if key in dict(fixed):
            raise ConfigError(f"{path}: {key} is both in set and in grid; keep one")
        if not isinstance(values, list) or not values:
            raise ConfigError(f"{path}: grid.{key} must be a non-empty list of values, got {values!r}")
        vals = tuple(_scalar(v, f"{path}: grid.{key}") for v in values)
        if len({json.dumps(v) for v in vals}) < len(vals):
            raise ConfigError(f"{path}: grid.{key} lists a value twice: {list(vals)}")
        axes.append(GridAxis(key, vals))

    seeds_raw = data["seeds"]
    if not isinstance(seeds_raw, list) or not seeds_raw:
        raise ConfigError(f"{path}: seeds must be a non-empty list of whole numbers, e.g. seeds: [1, 2, 3]")
    for s in seeds_raw:
        if isinstance(s, bool) or not isinstance(s, int) or s < 0:
            raise ConfigError(f"{path}: seeds: {s!r} is not a whole number >= 0")
    if len(set(seeds_raw)) < len(seeds_raw):
        raise ConfigError(f"{path}: seeds lists a seed twice: {seeds_raw}")
    seed_keys = _seed_keys(data.get("seed_keys", ["simulation.seed"]), path, fixed, axes)
    res_raw = data.get("results")
    if res_raw is not None and (not isinstance(res_raw, str) or not res_raw):
        raise ConfigError(f"{path}: results = {res_raw!r} must be a folder path (the committed record)")
    results = (path.parent / res_raw).resolve() if res_raw else None
    req_raw = data.get("require") or []
    if not isinstance(req_raw, list):
        raise ConfigError(
            f"{path}: require must be a list of comparisons, e.g. ['operator.t_rev >= operator.t_short']"
        )
    keys = [*(k for k, _ in fixed), *(a.key for a in axes)]
    require = tuple(parse_requirement(r, f"{path}: require", keys) for r in req_raw)
    if results is not None and results == output:
        raise ConfigError(
            f"{path}: results and output are the same folder {results}; the record keeps only "
            "the small files of each run, apart from the runs' full outputs"
        )
    spec = StudySpec(
        name, path.resolve(), base, output, fixed, tuple(axes), tuple(seeds_raw), seed_keys, results, require
    )
    if not spec.points():
        raise ConfigError(f"{path}: no grid point meets require ({'; '.join(map(str, require))})")
    return spec


def _seed_keys(
    raw: Any, path: Path, fixed: tuple[tuple[str, GridValue], ...], axes: Sequence[GridAxis]
) -> tuple[str, ...]:
    """The config keys each seed is written to: simulation.seed and/or demand.seed."""
    if (
        not isinstance(raw, list)
        or not raw
        or any(k not in SEED_KEYS for k in raw)
        or len(set(raw)) < len(raw)
    ):
        raise ConfigError(
            f"{path}: seed_keys = {raw!r} must be a list of distinct keys from {', '.join(SEED_KEYS)}, "
            "e.g. [simulation.seed, demand.seed] to draw a request set per seed"
        )
    taken = {k for k, _ in fixed} | {a.key for a in axes}
    for key in raw:
        if key in taken:
            raise ConfigError(f"{path}: {key} is in seed_keys, so it cannot be in set or grid too")
    return tuple(raw)


def override_text(value: GridValue) -> str:
    """A value as override text that YAML reads back as the same value."""
    return json.dumps(value)


def _slug(value: GridValue) -> str:
    text = json.dumps(value).strip('"')
    return re.sub(r"[^A-Za-z0-9.+-]+", "-", text).strip("-") or "x"


def grid_labels(grid: Sequence[GridAxis]) -> dict[str, str]:
    """Short labels of grid keys for run names: the last part, or the full key if ambiguous."""
    last = [a.key.rsplit(".", 1)[-1] for a in grid]
    return {
        a.key: (s if last.count(s) == 1 else a.key.replace(".", "-")) for a, s in zip(grid, last, strict=True)
    }


def run_name(point: Sequence[tuple[str, GridValue]], seed: int, labels: dict[str, str]) -> str:
    """Stable folder name of a run from its grid values and seed (grid order of the file)."""
    parts = [f"{labels[k]}={_slug(v)}" for k, v in point]
    return "__".join([*parts, f"seed={seed}"])


def expected_runs(
    grid: dict[str, list[GridValue]],
    seeds: Sequence[int],
    require: Sequence[str] = (),
    fixed: Mapping[str, GridValue] | None = None,
) -> list[str]:
    """Names of every run of a grid (as in ``study.resolved.json``: its ``require`` and
    ``set`` too), in sweep order."""
    axes = [GridAxis(k, tuple(v)) for k, v in grid.items()]
    labels = grid_labels(axes)
    fixed = dict(fixed or {})
    keys = [*fixed, *grid]
    rules = [parse_requirement(r, "study.resolved.json: require", keys) for r in require]
    return [
        run_name(tuple(zip(grid, values, strict=True)), seed, labels)
        for values in admitted(grid, fixed, rules)
        for seed in seeds
    ]


Selection = Sequence[tuple[str, GridValue]]
"""``only`` of a sweep: (grid key or ``seed``, value) pairs a run must all match."""


def parse_only(items: Sequence[str], spec: StudySpec) -> tuple[tuple[str, GridValue], ...]:
    """``KEY=VALUE`` items (``--only``) as a selection; KEY is a grid key or ``seed``."""
    keys = [a.key for a in spec.grid]
    out = []
    for item in items:
        key, sep, raw = item.partition("=")
        key = key.strip()
        if not sep or key not in (*keys, "seed"):
            raise ConfigError(f"--only {item!r}: expected KEY=VALUE with KEY one of seed, {', '.join(keys)}")
        value = parse_yaml(raw, f"--only {key}")
        out.append((key, _scalar(value, f"--only {key}")))
    return tuple(out)
