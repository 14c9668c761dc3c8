"""mkdocs hook: the config-key table of the docs, generated from the package at build time.

A page containing ``<!-- config-keys -->`` gets the table of ``prebook-sumo config-keys``
there, so the docs cannot drift from the code (mkdocs.yml: ``hooks: [tools/mkdocs_hooks.py]``).
"""

from __future__ import annotations

from typing import Any

from prebook_sumo.config import describe_keys

MARKER = "<!-- config-keys -->"


def _cell(text: str) -> str:
    return text.replace("|", "\\|").replace("\n", " ")


def config_key_table() -> str:
    rows = ["| key | default | meaning |", "|---|---|---|"]
    rows += [f"| `{key}` | {_cell(default)} | {_cell(doc)} |" for key, default, doc in describe_keys()]
    return "\n".join(rows)


def on_page_markdown(markdown: str, **kwargs: Any) -> str:
    return markdown.replace(MARKER, config_key_table()) if MARKER in markdown else markdown
