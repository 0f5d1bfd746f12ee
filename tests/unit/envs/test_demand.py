import numpy as np
import pytest

from sioux_marl import load_scenario
from sioux_marl.envs.demand import departures, write_routes
from sioux_marl.errors import ConfigError


@pytest.fixture(scope="module")
def sf():
    return load_scenario("sioux_falls")


def test_even_departures_follow_the_profile(sf):
    deps = [d for d in departures(sf, 0) if d.od == 3]  # peak 360 veh/h, type 3
    expected = np.array(sf.profiles[3]) * 360 * 360 / 3600  # vehicles per period
    counts = np.histogram([d.depart for d in deps], bins=np.arange(0, 3601, 360))[0]
    assert np.abs(np.cumsum(counts) - np.cumsum(expected)).max() <= 1.0
    gaps = np.diff([d.depart for d in deps[: int(expected[0])]])
    assert np.allclose(gaps, 360 / expected[0], atol=0.02)  # evenly spaced within the period


def test_total_demand_and_scale(sf):
    total = sum(np.sum(sf.profiles[o.profile]) * o.peak_flow / 10 for o in sf.ods)
    assert abs(len(departures(sf, 0)) - total) <= len(sf.ods)
    assert abs(len(departures(sf, 0, demand_scale=1.5)) - 1.5 * total) <= len(sf.ods)
    assert departures(sf, 0, demand_scale=0.0) == []


def test_poisson_is_seeded_and_differs_between_seeds(sf):
    a, b = departures(sf, 1, spacing="poisson"), departures(sf, 1, spacing="poisson")
    assert a == b and a != departures(sf, 2, spacing="poisson")
    assert abs(len(a) - len(departures(sf, 0))) < 4 * np.sqrt(len(a))


def test_compliance_is_drawn_per_vehicle_and_independent_of_demand(sf):
    full = departures(sf, 0, compliance=1.0)
    half = departures(sf, 0, compliance=0.5)
    assert [d.depart for d in full] == [d.depart for d in half]
    assert all(d.compliant for d in full)
    assert 0.45 < np.mean([d.compliant for d in half]) < 0.55
    assert not any(d.compliant for d in departures(sf, 0, compliance=0.0))


def test_sorted_unique_ids_and_route_file(sf, tmp_path):
    deps = departures(sf, 0)
    assert [d.depart for d in deps] == sorted(d.depart for d in deps)
    assert len({d.vehicle for d in deps}) == len(deps)
    text = write_routes(sf, deps[:3], tmp_path / "r.rou.xml").read_text()
    assert text.count("<route ") == 38 and text.count("<vehicle ") == 3 and 'length="5"' in text


@pytest.mark.parametrize(
    ("kw", "field"),
    [({"spacing": "burst"}, "departures"), ({"demand_scale": -1}, "demand_scale"), ({"compliance": 2}, "compliance")],
)
def test_bad_arguments(sf, kw, field):
    with pytest.raises(ConfigError, match=field):
        departures(sf, 0, **kw)
