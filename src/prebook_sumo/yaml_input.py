"""Reading small YAML inputs (configs, study files) strictly.

Plain ``yaml.safe_load`` keeps the last of two equal keys without a word, so a config
with ``fleet:`` twice silently loses the first section's settings; and a file in another
encoding ends in a ``UnicodeDecodeError`` traceback. Both become one clear
:class:`~prebook_sumo.errors.ConfigError` here.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import yaml

from prebook_sumo.errors import ConfigError

__all__ = ["parse_yaml", "read_text_file"]


class _DuplicateKey(Exception):
    def __init__(self, key: Any, line: int) -> None:
        super().__init__(key, line)
        self.key, self.line = key, line


class _UniqueKeyLoader(yaml.SafeLoader):
    """``yaml.SafeLoader`` that refuses a key given twice in one mapping. Plain YAML keeps
    the last one, so a second ``fleet:`` section silently drops the first one's settings."""

    def construct_mapping(self, node: yaml.MappingNode, deep: bool = False) -> dict[Any, Any]:
        seen: set[Any] = set()
        for key_node, _ in node.value:
            if key_node.tag == "tag:yaml.org,2002:merge":
                continue
            key = self.construct_object(key_node, deep=True)
            try:
                dup = key in seen
            except TypeError:  # unhashable key: SafeLoader's own error says so
                break
            if dup:
                raise _DuplicateKey(key, key_node.start_mark.line + 1)
            seen.add(key)
        return super().construct_mapping(node, deep=deep)


def parse_yaml(text: str, where: str) -> Any:
    """YAML text into plain data, refusing duplicate keys; ``where`` names the source in
    the :class:`ConfigError`."""
    try:
        return yaml.load(text, Loader=_UniqueKeyLoader)
    except _DuplicateKey as exc:
        raise ConfigError(
            f"{where}, line {exc.line}: key {exc.key!r} is given twice in the same section (YAML "
            "would silently keep only the last one); merge the two"
        ) from None
    except yaml.YAMLError as exc:
        raise ConfigError(f"{where} is not valid YAML: {exc}") from None


def read_text_file(path: Path, what: str) -> str:
    """A small text input (config, study) as UTF-8, with one clear error for a missing,
    unreadable or binary file."""
    if path.is_dir():
        raise ConfigError(f"{what} {path} is a folder, not a file")
    if not path.is_file():
        raise ConfigError(f"{what} {path} does not exist")
    try:
        raw = path.read_bytes()
    except OSError as exc:
        raise ConfigError(f"{what} {path} cannot be read: {exc.strerror or exc}") from None
    try:
        return raw.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        raise ConfigError(
            f"{what} {path} is not UTF-8 text (byte 0x{raw[exc.start]:02x} at offset {exc.start}); "
            "save it as UTF-8"
        ) from None
