"""Dynamic pre-booking in the co-simulation: the demo through real SUMO (libsumo) with
pre-bookings made during the run (a lead-time distribution, and a file's request times)."""

from __future__ import annotations

import json
from pathlib import Path

import pandas as pd
import pytest

from prebook_sumo.config import load_config
from prebook_sumo.data.demand import write_requests
from prebook_sumo.results.audit import audit_run
from prebook_sumo.scenario import Scenario
from prebook_sumo.simulation.loop import run

from conftest import DEMO_CONFIG

pytestmark = pytest.mark.sumo

LEAD = [
    "output.progress=false",
    "demand.prebooking_share=0.25",
    "demand.prebooking_lead=uniform",
    # from inside the revealed part (T_rev = 720 s: the online step) to beyond it (the tails)
    "demand.prebooking_lead_min=300",
    "demand.prebooking_lead_max=2400",
    "operator.reoptimization_period=600",
]


def _dynamic(requests: pd.DataFrame) -> pd.DataFrame:
    return requests[(requests.kind == "prebooked") & (requests.request_time > 0)]


def _answered_in_their_batch(requests: pd.DataFrame, delta_t: float) -> None:
    """Each request's answer came in the first batch at or after its request time."""
    batches = sorted(set(requests.answer_time.dropna()))
    for r in requests.itertuples():
        first = next(b for b in batches if b >= r.request_time)
        assert r.answer_time == first, r.id
        assert 0 <= r.answer_time - r.request_time < delta_t, r.id


def test_demo_answers_dynamic_prebookings_in_their_batch(tmp_path: Path):
    """Pre-bookings made 5-40 min ahead: each answered in the batch it arrives in, the plan
    re-optimized, the audit passes with every promise kept."""
    cfg = load_config(DEMO_CONFIG, LEAD)
    out = tmp_path / "lead"
    run(cfg, out, progress=False)
    req = pd.read_csv(out / "requests.csv")
    dyn = _dynamic(req)
    lead = dyn.earliest_pickup - dyn.request_time
    assert (lead <= cfg.operator.t_rev).sum() >= 3 and (lead > cfg.operator.t_rev + 60).sum() >= 10
    _answered_in_their_batch(req[req.request_time > 0], cfg.operator.delta_t)
    assert (dyn.status != "unfinished").all()
    report = audit_run(out)
    assert report.strict_ok, report.summary(strict=True)
    kpis = json.loads((out / "kpis.json").read_text())
    section = kpis["dynamic_prebooking"]
    assert section["made_during_run"] == len(dyn)
    assert section["inserted"] >= 10 and section["reoptimizations"] >= 1
    served = dyn[dyn.status == "served"]
    assert len(served) >= 0.8 * len(dyn)


def test_request_times_from_the_file(tmp_path: Path):
    """prebooking_lead = file takes the pre-booked rows' request times; each is answered in its batch."""
    base = ["output.progress=false", "simulation.end=1200"]
    scenario = Scenario.from_config(load_config(DEMO_CONFIG, [*base, *LEAD[1:]]))
    f = tmp_path / "req.csv"
    write_requests(f, scenario.requests)
    cfg = load_config(
        DEMO_CONFIG,
        [*base, "demand.source=file", f"demand.file={f}", "demand.prebooking_lead=file"],
    )
    out = tmp_path / "file"
    run(cfg, out, progress=False)
    req = pd.read_csv(out / "requests.csv").set_index("id")
    expected = {r.id: r.request_time for r in scenario.requests}
    assert req.request_time.to_dict() == pytest.approx(expected)
    dyn = _dynamic(req.reset_index())
    assert len(dyn) >= 3
    _answered_in_their_batch(req[req.request_time > 0].reset_index(), cfg.operator.delta_t)
    assert audit_run(out).strict_ok
