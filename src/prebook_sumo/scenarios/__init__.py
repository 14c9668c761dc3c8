"""Scenarios shipped inside the package, so that ``prebook-sumo run`` works in any folder.

``demo/`` is laid out like a project folder (``configs/demo.yaml`` next to
``sumo_net/demo/demo.net.xml``, the config's relative paths pointing from one to the other),
so the same config works in three places: here, in a source checkout (where
``configs/demo.yaml`` and ``sumo_net/demo/demo.net.xml`` are links to these files, the single
copy) and in a folder made by ``prebook-sumo init``.
"""

from __future__ import annotations

import shutil
from importlib import resources
from pathlib import Path

from prebook_sumo.errors import ConfigError

DEMO = "demo"
DEMO_CONFIG = Path("configs") / "demo.yaml"
DEMO_FILES = (DEMO_CONFIG, Path("sumo_net") / "demo" / "demo.net.xml")


def scenario_dir(name: str = DEMO) -> Path:
    """The folder of a shipped scenario (a real folder: wheels install unpacked)."""
    root = resources.files(__name__) / name
    if not isinstance(root, Path) or not root.is_dir():
        raise ConfigError(
            f"the shipped scenario {name!r} is not on the file system ({root}); reinstall prebook-sumo "
            "from its wheel or pass a config file"
        )
    return root


def demo_config() -> Path:
    """The shipped demo config, ``.../prebook_sumo/scenarios/demo/configs/demo.yaml``."""
    return scenario_dir() / DEMO_CONFIG


def is_shipped(path: Path) -> bool:
    """Whether ``path`` is a file of the package's own scenarios (where no run may write).

    Links are not followed: a checkout's ``configs/demo.yaml`` links here but is the
    checkout's own config (its runs write to the checkout's ``output/``)."""
    try:
        path.absolute().relative_to(Path(__file__).absolute().parent)
    except ValueError:
        return False
    return True


def init_scenario(dest: Path, *, force: bool = False) -> list[Path]:
    """Copy the demo scenario (config + net) into ``dest`` for editing; the files written.

    Existing files are not overwritten unless ``force``: a user's edited config is never
    lost to a second ``init``.
    """
    src = scenario_dir()
    targets = [(src / rel, Path(dest) / rel) for rel in DEMO_FILES]
    clash = [t for _, t in targets if t.exists()]
    if clash and not force:
        raise ConfigError(
            f"init {dest}: {clash[0]} already exists; choose an empty folder or pass --force to overwrite"
        )
    for s, t in targets:
        t.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(s, t)
    return [t for _, t in targets]
