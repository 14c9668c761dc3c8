"""The run report in a real headless browser (Chromium, driven by Playwright): the page
loads without console errors, the deck.gl map canvas is drawn (not blank), and a
screenshot is written (to ``$REPORT_SCREENSHOT_DIR`` if set, else the test's tmp folder).

Skipped, with the reason, only when no Chromium or no Playwright is installed
(``apt-get install chromium``; ``pip install playwright``; ``.ci/run`` installs both).
"""

from __future__ import annotations

import io
import os
import shutil
from pathlib import Path

import numpy as np
import pytest
from matplotlib import image as mpimg

from prebook_sumo.config import load_config
from prebook_sumo.results.report import write_run_report
from prebook_sumo.simulation.loop import run

from conftest import DEMO_CONFIG

pytestmark = pytest.mark.sumo

CHROMIUM_FLAGS = [
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
]


def _chromium() -> str:
    for name in ("chromium", "chromium-browser", "google-chrome"):
        path = shutil.which(name)
        if path:
            return path
    pytest.skip("no Chromium installed (Debian: apt-get install chromium)")


def test_report_page_renders_in_headless_chromium(tmp_path: Path) -> None:
    """No console errors, the fleet map's canvas shows the net and the fleet, screenshot taken."""
    sync_api = pytest.importorskip(
        "playwright.sync_api", reason="playwright not installed (pip install playwright)"
    )
    exe = _chromium()
    out = tmp_path / "run"
    settings = ["simulation.end=600", "output.progress=false", "output.fcd_period=5", "fleet.size=8"]
    run(load_config(DEMO_CONFIG, settings), out, progress=False)
    page_path = write_run_report(out).path
    shots = Path(os.environ.get("REPORT_SCREENSHOT_DIR", tmp_path))
    shots.mkdir(parents=True, exist_ok=True)

    problems: list[str] = []
    requests: list[str] = []
    with sync_api.sync_playwright() as pw:
        ctx = pw.chromium.launch_persistent_context(
            str(tmp_path / "profile"),  # a fresh user-data dir
            executable_path=exe,
            args=CHROMIUM_FLAGS,
            headless=True,
            viewport={"width": 1400, "height": 1000},
        )
        try:
            page = ctx.new_page()
            page.on(
                "console",
                lambda m: problems.append(f"console {m.type}: {m.text}") if m.type == "error" else None,
            )
            page.on("pageerror", lambda e: problems.append(f"page error: {e}"))
            page.on("request", lambda r: requests.append(r.url))
            page.goto(page_path.as_uri())
            page.wait_for_function("window.fleetmapReady === true", timeout=60_000)
            page.wait_for_timeout(1500)  # a few animation frames
            canvas = page.locator("#fleetmap canvas")
            assert canvas.count() == 1
            map_png = canvas.screenshot(path=str(shots / "report_map.png"))
            page.screenshot(path=str(shots / "report_page.png"), full_page=True)
            status = page.locator("#fleetmap-status").inner_text()
        finally:
            ctx.close()

    assert problems == []
    assert status == ""  # the page clears its "loading" / error line once the map is drawn
    remote = [u for u in requests if u.startswith(("http:", "https:"))]
    assert remote == []  # works offline: nothing is fetched
    pixels = mpimg.imread(io.BytesIO(map_png))[..., :3]
    background = np.array([0xFB, 0xFB, 0xFB]) / 255
    drawn = np.abs(pixels - background).max(axis=2) > 0.05
    assert drawn.mean() > 0.02  # the net (base layer) is drawn
    # and the fleet: saturated pixels (trips) besides the grey net
    saturation = pixels.max(axis=2) - pixels.min(axis=2)
    assert (saturation > 0.25).sum() > 50
    assert (shots / "report_page.png").stat().st_size > 10_000
