"""Property tests of the two doors user input comes through: the config loader and the
request-file parser. Whatever they are given, they return a valid result or raise a
:class:`~prebook_sumo.errors.PrebookSumoError` — never another exception."""

from __future__ import annotations

import contextlib
import csv
import io
import math
import tempfile
from pathlib import Path
from typing import Any

import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from prebook_sumo.config import (
    Config,
    config_from_dict,
    config_to_dict,
    describe_keys,
    load_config,
)
from prebook_sumo.data.demand import COLUMNS, ID_PATTERN, read_requests
from prebook_sumo.errors import ConfigError, DemandError
from prebook_sumo.model import RequestKind
from prebook_sumo.yaml_input import parse_yaml

from conftest import DEMO_CONFIG

SETTINGS = settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
KEYS = [k for k, _, _ in describe_keys()]
EDGES = {"A6A7": 72.0, "C20C21": 72.0, "B1B2": 72.0}

numbers = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True),
    st.integers(min_value=-(10**12), max_value=10**12),
    st.sampled_from([0, 1, 30, 600, 3600, 0.5, 1e3, -1]),
)
scalars = st.one_of(
    numbers,
    st.booleans(),
    st.none(),
    st.text(max_size=12),
    st.sampled_from(["1e3", ".nan", "-.inf", "insertion", "fbo", "file", "synthetic", "live"]),
)
values = st.one_of(
    scalars, st.lists(scalars, max_size=3), st.dictionaries(st.text(max_size=5), scalars, max_size=2)
)


def _nested(items: list[tuple[str, Any]]) -> dict[str, Any]:
    out: dict[str, Any] = {}
    for key, value in items:
        node = out
        parts = key.split(".")
        for p in parts[:-1]:
            child = node.setdefault(p, {})
            if not isinstance(child, dict):
                break
            node = child
        else:
            node[parts[-1]] = value
    return out


def _finite_numbers(cfg: Config) -> bool:
    def walk(obj: Any) -> bool:
        if isinstance(obj, dict):
            return all(walk(v) for v in obj.values())
        return not isinstance(obj, float) or math.isfinite(obj)

    return walk(config_to_dict(cfg))


@SETTINGS
@given(st.lists(st.tuples(st.one_of(st.sampled_from(KEYS), st.text(max_size=10)), values), max_size=6))
def test_config_dict_valid_or_config_error(items: list[tuple[str, Any]]):
    """Random keys and values: a Config with finite numbers, or a ConfigError."""
    data = _nested(items)
    try:
        cfg = config_from_dict(data, source="random.yaml", base_dir=DEMO_CONFIG.parent)
    except ConfigError as exc:
        assert str(exc)
        return
    assert _finite_numbers(cfg)
    assert cfg.simulation.start < cfg.simulation.end
    assert cfg.operator.delta_t <= cfg.simulation.end - cfg.simulation.start


@SETTINGS
@given(st.sampled_from(KEYS), st.one_of(st.text(max_size=15), numbers.map(str)))
def test_set_override_valid_or_config_error(key: str, raw: str):
    """Any ``--set key=value`` on the demo config: a valid Config or a ConfigError that
    blames the --set flag, not the file."""
    try:
        cfg = load_config(DEMO_CONFIG, [f"{key}={raw}"])
    except ConfigError as exc:
        if "=" not in raw and "\n" not in raw and key in str(exc):
            assert "--set" in str(exc)
        return
    assert _finite_numbers(cfg)


@SETTINGS
@given(st.text(max_size=80))
def test_yaml_text_parses_or_config_error(text: str):
    """Arbitrary text through the YAML door: data or a ConfigError, nothing else."""
    with contextlib.suppress(ConfigError):
        parse_yaml(text, "random.yaml")


@SETTINGS
@given(st.dictionaries(st.sampled_from(["fleet", "service", "simulation"]), st.just({"size": 3}), min_size=1))
def test_a_section_given_twice_is_refused(sections: dict[str, Any]):
    """Writing one section twice is always an error naming the section."""
    name = next(iter(sections))
    text = yaml.safe_dump(sections) + yaml.safe_dump({name: {"x": 1}})
    try:
        parse_yaml(text, "twice.yaml")
    except ConfigError as exc:
        assert f"key {name!r} is given twice" in str(exc)
    else:
        raise AssertionError("a duplicate section was accepted")


cells = st.one_of(
    st.text(max_size=10),
    numbers.map(str),
    st.sampled_from(["on_demand", "prebooked", "A6A7", "C20C21", "B1B2", "0", "10", "5.5", "", "a;b"]),
)


@st.composite
def request_files(draw: st.DrawFn) -> bytes:
    header = draw(st.one_of(st.just(list(COLUMNS)), st.permutations(COLUMNS), st.lists(cells, max_size=9)))
    rows = draw(st.lists(st.lists(cells, min_size=0, max_size=10), max_size=6))
    buf = io.StringIO()
    w = csv.writer(buf)
    w.writerow(header)
    for r in rows:
        if draw(st.booleans()):
            buf.write("\n")  # blank lines between rows
        w.writerow(r)
    encoding = draw(st.sampled_from(["utf-8", "utf-8-sig", "utf-16", "latin-1", "utf-16-le"]))
    try:
        return buf.getvalue().encode(encoding)
    except UnicodeEncodeError:
        return buf.getvalue().encode("utf-8")


@SETTINGS
@given(st.one_of(request_files(), st.binary(max_size=200)))
def test_request_parser_valid_or_demand_error(content: bytes):
    """Random request files (bytes, encodings, ragged rows): valid requests or a DemandError."""
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "req.csv"
        path.write_bytes(content)
        try:
            requests = read_requests(path, edge_lengths=EDGES)
        except DemandError as exc:
            assert str(path) in str(exc)
            return
    assert requests
    assert len({r.id for r in requests}) == len(requests)
    for r in requests:
        assert ID_PATTERN.fullmatch(r.id)
        assert math.isfinite(r.request_time) and math.isfinite(r.earliest_pickup)
        assert 0 <= r.request_time <= r.earliest_pickup
        if r.kind is RequestKind.PREBOOKED:
            assert r.request_time == 0
        else:
            assert r.request_time == r.earliest_pickup
        for p in (r.origin, r.destination):
            assert p.edge in EDGES and 0 <= p.offset <= EDGES[p.edge] + 1e-6
        assert r.origin != r.destination
