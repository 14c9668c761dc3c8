"""Speed-factor calibration: the pure fit, and the measured result on the demo net."""

from __future__ import annotations

import pytest

from prebook_sumo.network.calibration import calibrate, fit_speed_factors
from prebook_sumo.network.oracle import SumoNetwork


def test_fit_finds_speed_factor_of_a_known_law():
    """If SUMO took free/s + 10 s, the fit returns the s where that equals f*free + 5 s."""
    grid = [0.3, 0.4, 0.5, 0.7, 1.0]
    free = [100.0, 200.0, 300.0]
    realized = {s: [ff / s + 10.0 for ff in free] for s in grid}
    cal = fit_speed_factors([2.0], grid, realized, free, leg_overhead=5.0)
    # median trip (200 s): 200/s + 10 = 405 -> s = 200/395
    assert cal.speed_factors[0] == pytest.approx(200 / 395, rel=0.03)
    assert cal.speed_factor_for(2.0) == pytest.approx(cal.speed_factors[0])


def test_fit_clamps_to_the_grid():
    grid = [0.5, 1.0]
    free = [100.0]
    realized = {0.5: [1000.0], 1.0: [900.0]}  # always too slow
    cal = fit_speed_factors([1.0], grid, realized, free, leg_overhead=0.0)
    assert cal.speed_factors == (1.0,) and cal.median_ratio_after[0] > 1


@pytest.mark.sumo
def test_demo_calibration_matches_sumo(tmp_path):
    """On the demo net the measured speed factor puts SUMO within 5 % of the plan."""
    import shutil

    from conftest import DEMO_NET

    net = tmp_path / "demo.net.xml"
    shutil.copy(DEMO_NET, net)
    cal = calibrate(SumoNetwork(net, leg_overhead=5.0))
    assert 0.8 < cal.speed_factors[0] < 1.2
    assert cal.median_ratio_after[0] == pytest.approx(1.0, abs=0.05)
    assert net.with_suffix(".calibration.json").is_file()  # cached for the next run
