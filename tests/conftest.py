"""Shared fixtures: the embedded demo net and its oracle."""

from __future__ import annotations

from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
DEMO_NET = ROOT / "sumo_net" / "demo" / "demo.net.xml"
DEMO_CONFIG = ROOT / "configs" / "demo.yaml"
SHARED_DATA = ROOT.parent / "shared" / "data"


@pytest.fixture(scope="session")
def demo_network():
    from prebook_sumo.network.oracle import SumoNetwork

    return SumoNetwork(DEMO_NET, leg_overhead=0.0)
