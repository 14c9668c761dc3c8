"""The bad-input corpus (tests/bad_inputs_corpus.py) through the real CLI.

Every case must end with exit code 2, no traceback, and an ``error:`` line naming the
culprit. The cases run in-process (``cli.main``): each fails before SUMO starts, or, for
the damaged run folders, reads a real finished demo run made once for the module.
"""

from __future__ import annotations

import re
from collections import Counter
from pathlib import Path

import pytest

from bad_inputs_corpus import CASES, DEMO_CONFIG, DEMO_NET, ROOT, Case
from prebook_sumo.cli import main
from prebook_sumo.cli.main import build_parser
from prebook_sumo.config import load_config
from prebook_sumo.simulation.loop import run


@pytest.fixture(scope="module")
def corpus_root(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A folder holding ``base_run`` (a finished 5-minute demo run) for the cases."""
    root = tmp_path_factory.mktemp("corpus")
    cfg = load_config(DEMO_CONFIG, ["simulation.end=300", "fleet.size=3", "operator.online=insertion"])
    run(cfg, root / "base_run", progress=False)
    return root


def _fill(text: str, d: Path) -> str:
    return text.format(d=d, root=ROOT, net=DEMO_NET, demo=DEMO_CONFIG)


def prepare(case: Case, root: Path) -> list[str]:
    """Write the case's files into its own folder; the command line with paths filled in."""
    d = root / case.id
    d.mkdir()
    for name, content in case.files.items():
        path = d / name
        if isinstance(content, bytes):
            path.write_bytes(content)
        else:
            path.write_text(_fill(content, d))
    if case.setup is not None:
        case.setup(d)
    return [_fill(a, d) for a in case.argv]


def test_corpus_is_broad():
    """At least 60 cases, every family represented, ids unique."""
    assert len(CASES) >= 60
    assert len({c.id for c in CASES}) == len(CASES)
    families = Counter(c.family for c in CASES)
    assert set(families) >= {"config", "set", "demand", "background", "cli", "output", "run folder"}


@pytest.mark.parametrize("case", CASES, ids=lambda c: c.id)
def test_bad_input_gives_one_clear_error(case: Case, corpus_root: Path, capsys: pytest.CaptureFixture[str]):
    """Exit code 2, no traceback, and an error line that names the culprit."""
    argv = prepare(case, corpus_root)
    try:
        code = main(argv)
    except SystemExit as exc:  # argparse's own errors
        code = exc.code
    err = capsys.readouterr().err
    assert code == 2, f"exit code {code}; stderr: {err}"
    assert "Traceback" not in err
    lines = [ln for ln in err.splitlines() if ln.startswith("error: ")]
    assert len(lines) == 1, err
    assert re.search(case.culprit, lines[0]), f"{case.culprit!r} not in {lines[0]!r}"


def test_every_help_text_renders(capsys: pytest.CaptureFixture[str]):
    """``--help`` of the main command and of every subcommand prints (a stray % broke it)."""
    parser = build_parser()
    sub = next(a for a in parser._actions if a.dest == "command")
    for argv in [["--help"], *([name, "--help"] for name in sub.choices)]:
        with pytest.raises(SystemExit) as exc:
            main(argv)
        assert exc.value.code == 0, argv
    assert "calibrate-fleet" in capsys.readouterr().out
