"""Config loading: defaults, validation messages, overrides."""

from __future__ import annotations

from pathlib import Path

import pytest

from prebook_sumo.config import config_to_dict, describe_keys, load_config
from prebook_sumo.errors import ConfigError

from conftest import DEMO_CONFIG


def test_demo_config_has_seed_base_values():
    """Every seed-study parameter exists with its base value."""
    cfg = load_config(DEMO_CONFIG)
    op, sv = cfg.operator, cfg.service
    assert (op.delta_t, sv.max_wait, sv.max_detour, sv.c_dis, sv.c_vot, sv.penalty) == (
        60,
        360,
        0.4,
        0.25,
        16.2,
        1e4,
    )
    assert (cfg.fleet.capacity, op.t_short, op.t_rev, op.t_repo) == (4, 720, 720, 3600)
    assert (op.fbo.n_batch_c, op.fbo.n_batch_max_s, op.insertion.n_insert_max_v) == (2, 20, 25)
    assert (sv.boarding_time, cfg.simulation.step_length) == (30, 1.0)
    assert cfg.network.net_file.is_file()


def test_override_by_dotted_path():
    """--set overrides a nested key and is validated like the file."""
    cfg = load_config(DEMO_CONFIG, ["fleet.size=7", "operator.alonso_mora.max_grade=3"])
    assert cfg.fleet.size == 7 and cfg.operator.alonso_mora.max_grade == 3


@pytest.mark.parametrize(
    ("override", "needle"),
    [
        ("fleet.colour=red", "unknown key"),
        ("fleet.size=abc", "must be a whole number"),
        ("fleet.size=0", "out of range"),
        ("service.max_detour=-1", "out of range"),
        ("operator.online=magic", "choose one of alonso_mora, insertion"),
        ("operator.repositioning=maybe", "true or false"),
        ("operator.t_rev=10", "must be >= operator.t_short"),
        ("network.net_file=nowhere.net.xml", "does not exist"),
        ("demand.source=file", "needs demand.file"),
        ("fleet", "expected key.path=value"),
    ],
)
def test_bad_values_are_named(override, needle):
    """A bad value raises ConfigError naming the key and what is allowed."""
    with pytest.raises(ConfigError, match=needle) as exc:
        load_config(DEMO_CONFIG, [override])
    key = override.split("=")[0]
    if "=" in override and needle not in ("needs demand.file",):
        assert key.split(".")[-1] in str(exc.value)


def test_unknown_key_in_file(tmp_path: Path):
    """An unknown key in the file names the file and the dotted key."""
    f = tmp_path / "c.yaml"
    f.write_text("simulation:\n  ende: 10\n")
    with pytest.raises(ConfigError, match=r"c\.yaml: simulation\.ende: unknown key"):
        load_config(f)


def test_not_yaml(tmp_path: Path):
    f = tmp_path / "c.yaml"
    f.write_text("simulation: [1, 2\n")
    with pytest.raises(ConfigError, match="not valid YAML"):
        load_config(f)


def test_relative_paths_resolve_against_config_file(tmp_path: Path):
    """Relative paths in a config file are relative to that file."""
    net = tmp_path / "nets" / "x.net.xml"
    net.parent.mkdir()
    net.write_text("<net/>")
    f = tmp_path / "c.yaml"
    f.write_text("network:\n  net_file: nets/x.net.xml\n")
    assert load_config(f).network.net_file == net.resolve()


def test_roundtrip_and_key_listing():
    """The resolved config is plain data and every key is documented."""
    d = config_to_dict(load_config(DEMO_CONFIG))
    assert d["fleet"]["capacity"] == 4 and isinstance(d["network"]["net_file"], str)
    keys = describe_keys()
    assert all(doc for _, _, doc in keys)
    assert "operator.alonso_mora.solver" in {k for k, _, _ in keys}
