"""Scenario configuration: YAML (``yaml.safe_load``) into validated, frozen dataclasses.

Modules by concern, re-exported here (``from prebook_sumo.config import
load_config, Config`` is the import path to use):

* :mod:`prebook_sumo.config.sections` — the schema: one frozen dataclass per YAML section,
  every key with its default, doc string and allowed range (new keys go there; the
  planners' sections in :mod:`prebook_sumo.config.planners`, the field helpers in
  :mod:`prebook_sumo.config.fields`);
* :mod:`prebook_sumo.config.loader` — reading a file, ``--set`` overrides, validation with
  messages that name the file, the dotted key, the value and what is allowed.
"""

from __future__ import annotations

from prebook_sumo.config.loader import config_from_dict, default_config_path, load_config
from prebook_sumo.config.sections import (
    DAY,
    EMISSION_CLASS,
    WEEK,
    AlonsoMoraConfig,
    BackgroundConfig,
    Config,
    DemandConfig,
    EmissionsConfig,
    FboConfig,
    FleetConfig,
    ForecastConfig,
    InsertionConfig,
    LnsConfig,
    NetworkConfig,
    OperatorConfig,
    OutputConfig,
    ServiceConfig,
    SimulationConfig,
    SyntheticDemandConfig,
    config_to_dict,
    describe_keys,
)

__all__ = [
    "DAY",
    "EMISSION_CLASS",
    "WEEK",
    "AlonsoMoraConfig",
    "BackgroundConfig",
    "Config",
    "DemandConfig",
    "EmissionsConfig",
    "FboConfig",
    "FleetConfig",
    "ForecastConfig",
    "InsertionConfig",
    "LnsConfig",
    "NetworkConfig",
    "OperatorConfig",
    "OutputConfig",
    "ServiceConfig",
    "SimulationConfig",
    "SyntheticDemandConfig",
    "config_from_dict",
    "config_to_dict",
    "default_config_path",
    "describe_keys",
    "load_config",
]
