"""TLC trip records → requests: parsing, zone mapping, sampling, the empirical generator."""

from __future__ import annotations

import datetime as dt
import random
from collections import Counter
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from prebook_sumo.cli import data as cli_data
from prebook_sumo.data.demand import read_requests
from prebook_sumo.data.netbuild import build_net
from prebook_sumo.data.tlc import (
    EmpiricalOD,
    NetworkPositions,
    TaxiZones,
    generate_day,
    read_trips,
    trips_to_requests,
)
from prebook_sumo.errors import DemandError
from prebook_sumo.model import RequestKind

DATA = Path(__file__).resolve().parents[2] / "shared" / "data"
SAMPLE = DATA / "nyc_tlc" / "trips_sample_2019-03.csv"
ZONES = DATA / "nyc_tlc" / "taxi_zones"
MIDTOWN = DATA / "manhattan" / "midtown_2025-09-02.osm"
DAY = dt.date(2019, 3, 5)

HAVE_DATA = SAMPLE.is_file() and ZONES.is_dir() and MIDTOWN.is_file()
SKIP_REASON = f"shared data {DATA} absent (TLC sample, taxi zones and Midtown OSM are not shipped)"


def _need_data() -> None:
    if not HAVE_DATA:
        pytest.skip(SKIP_REASON)


@pytest.fixture(scope="module")
def zones() -> TaxiZones:
    _need_data()
    return TaxiZones(ZONES)


@pytest.fixture(scope="module")
def net_file(tmp_path_factory: pytest.TempPathFactory) -> Path:
    _need_data()
    return Path(build_net(MIDTOWN, tmp_path_factory.mktemp("nets") / "midtown").net_file)


@pytest.fixture(scope="module")
def positions(net_file: Path, zones: TaxiZones) -> NetworkPositions:
    return NetworkPositions(net_file, zones)


@pytest.fixture(scope="module")
def sample() -> pd.DataFrame:
    _need_data()
    return read_trips(SAMPLE)[0]


def test_sample_csv_is_parsed(sample: pd.DataFrame) -> None:
    """The 2019-03 sample reads fully with zones and pick-up times."""
    assert len(sample) == 6500
    assert sample["pickup"].min() == pd.Timestamp("2019-02-28 23:29:03")
    assert (sample["pu_zone"] > 0).all() and sample["pu_lon"].isna().all()


def test_manhattan_zones_are_loaded(zones: TaxiZones) -> None:
    """69 Manhattan polygons merge into 67 zone ids; a Midtown point lies in zone 161."""
    assert len(zones.ids) == 67 and 161 in zones.ids
    assert zones.locate(np.array([-73.9787]), np.array([40.7549]))[0] == 161  # Midtown Center
    assert zones.locate(np.array([0.0]), np.array([0.0]))[0] == -1


def test_pickup_column_and_parquet_variants(tmp_path: Path, sample: pd.DataFrame) -> None:
    """A `pickup` column and a green parquet file (lpep_, datetime dtype) read the same."""
    raw = pd.read_csv(SAMPLE, nrows=50)
    alt = raw.rename(columns={"tpep_pickup_datetime": "pickup"})
    alt.to_csv(tmp_path / "alt.csv", index=False)
    pq = raw.rename(columns={"tpep_pickup_datetime": "lpep_pickup_datetime"})
    pq["lpep_pickup_datetime"] = pd.to_datetime(pq["lpep_pickup_datetime"])
    pq.to_parquet(tmp_path / "green.parquet")
    for f in ("alt.csv", "green.parquet"):
        got = read_trips(tmp_path / f)[0]
        pd.testing.assert_frame_equal(got, sample.iloc[:50].reset_index(drop=True))


def test_zone_positions_lie_inside_their_zone(positions: NetworkPositions, zones: TaxiZones) -> None:
    """Every position drawn for a zone is within 30 m of that zone's polygon."""
    rng = np.random.default_rng(0)
    for z in sorted(positions.zones_with_positions):
        for p in positions.draw_points(np.full(5, z), rng):
            pos = positions.position(int(p))
            assert 0 < pos.offset < positions.edge_length[positions.edge_ids.index(pos.edge)]
            lon, lat = positions.lonlat(pos)
            assert zones.distance_m(z, lon, lat) < 30


def test_midtown_net_covers_only_some_zones(positions: NetworkPositions, zones: TaxiZones) -> None:
    """The Midtown net reaches a subset of Manhattan's zones (Midtown, not Harlem)."""
    assert 161 in positions.zones_with_positions and 116 not in positions.zones_with_positions
    assert 10 <= len(positions.zones_with_positions) < len(zones.ids)


def test_day_of_trips_becomes_requests(sample: pd.DataFrame, positions: NetworkPositions) -> None:
    """One day's trips: every filter is counted, times are seconds of that day, pre-bookings
    have request time 0 and their pick-up time as earliest pick-up."""
    reqs, rep = trips_to_requests(sample, positions, date=DAY, prebooked_share=0.5, rng=random.Random(1))
    c = rep.counts
    removed = sum(v for k, v in c.items() if k.startswith("removed"))
    assert removed + c["requests written"] == len(sample)
    assert c["removed: pick-up not on 2019-03-05"] > 6000
    assert c["removed: pick-up or drop-off zone has no edge of the network"] > 0
    day = sample[(sample["pickup"].dt.date == DAY)]
    assert len(reqs) == c["requests written"] > 10 and len(reqs) < len(day)
    pre = [r for r in reqs if r.kind is RequestKind.PREBOOKED]
    assert len(pre) == round(0.5 * len(reqs)) == c["  of which pre-booked"]
    assert all(r.request_time == 0 and r.earliest_pickup > 0 for r in pre)
    assert all(r.request_time == r.earliest_pickup for r in reqs if r.kind is RequestKind.ON_DEMAND)
    assert all(0 <= r.earliest_pickup < 86_400 for r in reqs)
    assert all(r.origin != r.destination for r in reqs)


def test_sampling_is_seeded(sample: pd.DataFrame, positions: NetworkPositions) -> None:
    """Same seed, same requests; another seed, other requests; fraction keeps its share."""

    def run(seed: int) -> list:
        return trips_to_requests(sample, positions, date=DAY, fraction=0.5, rng=random.Random(seed))[0]

    a, b, c = run(7), run(7), run(8)
    assert a == b and a != c
    full = trips_to_requests(sample, positions, date=DAY, rng=random.Random(7))[0]
    assert abs(len(a) - len(full) / 2) <= 2


def test_coordinate_files_snap_to_the_nearest_edge(tmp_path: Path, positions: NetworkPositions) -> None:
    """Old files with coordinates: points near edges snap to them; 0/0 is counted out."""
    rng = np.random.default_rng(1)
    pts = positions.point_lonlat[rng.choice(len(positions.point_lonlat), size=40, replace=False)]
    rows = {
        "pickup_datetime": ["2013-05-01 08:00:00"] * 20 + ["2013-05-01 09:00:00"],
        "pickup_longitude": [*pts[:20, 0], 0.0],
        "pickup_latitude": [*pts[:20, 1], 0.0],
        "dropoff_longitude": [*pts[20:, 0], pts[0, 0]],
        "dropoff_latitude": [*pts[20:, 1], pts[0, 1]],
    }
    pd.DataFrame(rows).to_csv(tmp_path / "old.csv", index=False)
    trips, rep = read_trips(tmp_path / "old.csv")
    reqs, rep = trips_to_requests(
        trips, positions, date=dt.date(2013, 5, 1), rng=random.Random(0), report=rep
    )
    assert len(reqs) == 20 and all(r.earliest_pickup == 8 * 3600 for r in reqs)
    assert rep.counts["removed: pick-up or drop-off coordinate outside Manhattan (incl. 0/NaN)"] == 1
    snapped = {(r.origin.edge, r.origin.offset) for r in reqs}
    expect = {
        (positions.position(i).edge, positions.position(i).offset)
        for i in positions.nearest_points(pts[:20, 0], pts[:20, 1])[0]
    }
    assert snapped == expect


@pytest.mark.parametrize(
    ("content", "match"),
    [
        ("a,b\n1,2\n", "no pick-up time column"),
        ("tpep_pickup_datetime,fare\n2019-03-01 00:00:00,5\n", "needs zone ids"),
        ("tpep_pickup_datetime,PULocationID,DOLocationID\n", "no rows"),
    ],
)
def test_bad_trip_files_are_reported(tmp_path: Path, content: str, match: str) -> None:
    """Missing columns or rows raise DemandError naming the file."""
    f = tmp_path / "trips.csv"
    f.write_text(content)
    with pytest.raises(DemandError, match=match) as exc:
        read_trips(f)
    assert str(f) in str(exc.value)


def test_corrupt_parquet_and_missing_file_are_reported(tmp_path: Path) -> None:
    """A corrupt parquet file and a missing file raise DemandError."""
    bad = tmp_path / "x.parquet"
    bad.write_bytes(b"not a parquet file")
    with pytest.raises(DemandError, match="cannot be read as parquet"):
        read_trips(bad)
    with pytest.raises(DemandError, match="does not exist"):
        read_trips(tmp_path / "none.csv")


def test_unparseable_times_are_counted(tmp_path: Path) -> None:
    """Rows with a broken pick-up time are removed and counted, not dropped silently."""
    f = tmp_path / "t.csv"
    f.write_text(
        "tpep_pickup_datetime,PULocationID,DOLocationID\n2019-03-01 00:00:00,161,162\nnever,161,162\n"
    )
    trips, rep = read_trips(f)
    assert len(trips) == 1
    assert rep.counts["removed: pick-up time (tpep_pickup_datetime) missing or not a date-time"] == 1


def test_empirical_day_reproduces_the_hour_profile(sample: pd.DataFrame, positions: NetworkPositions) -> None:
    """20,000 drawn trips follow the sample's hour-of-day profile (total variation < 0.05)
    and use only OD pairs seen in the sample."""
    od, _ = EmpiricalOD.from_trips(sample, positions.zones_with_positions)
    reqs, rep = generate_day(od, positions, 20_000, prebooked_share=0.25, rng=random.Random(5))
    assert len(reqs) == 20_000 and rep.counts["  of which pre-booked"] == 5_000
    kept = sample[sample["pu_zone"].isin(positions.zones_with_positions)]
    kept = kept[kept["do_zone"].isin(positions.zones_with_positions)]
    want = np.bincount(kept["pickup"].dt.hour, minlength=24) / len(kept)
    got = np.bincount([int(r.earliest_pickup // 3600) for r in reqs], minlength=24) / len(reqs)
    assert 0.5 * np.abs(got - want).sum() < 0.05
    assert np.allclose(od.hour_profile(), want)


def test_empirical_generator_is_seeded(sample: pd.DataFrame, positions: NetworkPositions) -> None:
    """Same seed, same day; another seed, another day."""
    od, _ = EmpiricalOD.from_trips(sample, positions.zones_with_positions)
    a = generate_day(od, positions, 500, rng=random.Random(1))[0]
    assert a == generate_day(od, positions, 500, rng=random.Random(1))[0]
    assert a != generate_day(od, positions, 500, rng=random.Random(2))[0]


def test_cli_demand_writes_a_valid_request_file(tmp_path: Path, net_file: Path, capsys) -> None:
    """`demand --empirical` writes a request CSV that read_requests accepts on the net."""
    from prebook_sumo.network.oracle import SumoNetwork

    out = tmp_path / "req.csv"
    argv = ["demand", "--net", str(net_file), "--zones", str(ZONES), "--empirical", str(SAMPLE)]
    assert cli_data.main([*argv, "--n", "300", "--prebooked-share", "0.25", "--output", str(out)]) == 0
    assert "wrote 300 requests" in capsys.readouterr().out
    net = SumoNetwork(net_file, precompute=False)
    reqs = read_requests(out, edge_lengths=dict(zip(net.edge_ids, net.length, strict=True)))
    assert len(reqs) == 300 and sum(r.kind is RequestKind.PREBOOKED for r in reqs) == 75
    assert (
        cli_data.main(
            [
                "demand",
                "--net",
                str(net_file),
                "--zones",
                str(ZONES),
                "--trips",
                str(SAMPLE),
                "--output",
                str(out),
            ]
        )
        == 2
    )
    assert "needs --date" in capsys.readouterr().err


def test_complement_is_the_rest_of_the_sub_sample(sample: pd.DataFrame, positions: NetworkPositions) -> None:
    """Background traffic to a ride-pooling sample: the same seed and fraction with
    ``complement`` gives exactly the trips the sample did not draw (by pick-up second and
    zone pair), and together they are the whole filtered day."""

    def run(**kw) -> list:
        return trips_to_requests(sample, positions, date=DAY, rng=random.Random(3), **kw)[0]

    full, part, rest = run(), run(fraction=0.3), run(fraction=0.3, complement=True)
    # positions are drawn after the split, so the rare drop of a trip whose two random
    # positions coincide can differ by a few between the runs
    assert abs(len(part) + len(rest) - len(full)) <= 3 and len(rest) > len(part) > 0
    zone = positions.zones.locate

    def key(r) -> tuple:
        lon, lat = positions.lonlat(r.origin)
        lon2, lat2 = positions.lonlat(r.destination)
        return r.earliest_pickup, int(zone([lon], [lat])[0]), int(zone([lon2], [lat2])[0])

    both, whole = Counter(map(key, part + rest)), Counter(map(key, full))
    assert sum(((both - whole) + (whole - both)).values()) <= 3
