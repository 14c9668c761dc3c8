"""The documentation site builds with ``mkdocs build --strict`` (no broken link, no API
reference that fails to render), and the API page's example runs."""

from __future__ import annotations

import importlib.util
import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

from prebook_sumo.config import describe_keys

from conftest import ROOT

DOC_TOOLS = ("mkdocs", "material", "mkdocstrings", "mkdocstrings_handlers")
MISSING = [m for m in DOC_TOOLS if importlib.util.find_spec(m) is None]
needs_mkdocs = pytest.mark.skipif(
    bool(MISSING), reason=f"the docs tools are not installed ({', '.join(MISSING)}): pip install '.[docs]'"
)


@pytest.fixture(scope="module")
def site(tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("site")
    env = {**os.environ, "NO_MKDOCS_2_WARNING": "1"}
    proc = subprocess.run(
        [sys.executable, "-m", "mkdocs", "build", "--strict", "--site-dir", str(out)],
        cwd=ROOT,
        env=env,
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert proc.returncode == 0, f"mkdocs build --strict failed:\n{proc.stdout}\n{proc.stderr}"
    return out


@needs_mkdocs
def test_site_builds_strictly_with_every_tutorial(site: Path) -> None:
    """The strict build writes the home page and the four tutorials."""
    for page in (
        "index.html",
        "tutorials/demo",
        "tutorials/manhattan",
        "tutorials/study",
        "tutorials/background",
    ):
        path = site / page if page.endswith(".html") else site / page / "index.html"
        assert path.is_file(), page


@needs_mkdocs
def test_api_reference_is_rendered_from_the_docstrings(site: Path) -> None:
    """The API page holds the documented objects (mkdocstrings found and rendered them)."""
    page = (site / "reference" / "api" / "index.html").read_text()
    for name in ("load_config", "CoSimulation", "SlurmEngine", "build_net", "audit_run", "PrebookSumoError"):
        assert re.search(rf'id="prebook_sumo\.[\w.]*\b{name}"', page), name  # a rendered heading
    assert "Read a YAML config" in page  # a docstring, not just the name


@needs_mkdocs
def test_config_key_table_is_generated_from_the_package(site: Path) -> None:
    """Every config key of the package is in the docs' key table."""
    page = (site / "reference" / "config" / "index.html").read_text()
    missing = [key for key, _, _ in describe_keys() if f"<code>{key}</code>" not in page]
    assert not missing


@pytest.mark.sumo
def test_api_page_example_runs(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """The first Python example of the API page runs as written (in an empty folder)."""
    text = (ROOT / "docs" / "reference" / "api.md").read_text()
    code = re.search(r"```python\n(.*?)```", text, re.S)
    assert code is not None
    monkeypatch.chdir(tmp_path)
    exec(compile(code.group(1), "docs/reference/api.md", "exec"), {})
    assert (tmp_path / "output" / "api_demo" / "kpis.json").is_file()
