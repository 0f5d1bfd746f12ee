"""demand_scale and the other demand arguments can not make an episode allocate without bound
(issue 21 item 6): a ConfigError naming the field comes before any departure is drawn."""

from __future__ import annotations

import math
import time

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from sioux_marl import load_scenario
from sioux_marl.envs.config import MAX_DEMAND_SCALE, EnvConfig
from sioux_marl.envs.demand import departures
from sioux_marl.errors import ConfigError
from sioux_marl.scenario.od_table import MAX_EPISODE_VEHICLES


@pytest.fixture(scope="module")
def sf():
    return load_scenario("sioux_falls")


@pytest.fixture(scope="module")
def pe():
    return load_scenario("paper_example")


@pytest.mark.parametrize("scale", [1e9, 1e300, math.inf, math.nan, -1.0, "2", True, None])
def test_absurd_demand_scale_is_a_config_error(pe, scale):
    with pytest.raises(ConfigError) as err:
        departures(pe, 0, demand_scale=scale)
    assert err.value.field == "demand_scale"


def test_demand_scale_within_the_config_bound_but_over_the_episode_cap(sf):
    """Sioux Falls schedules about 3,800 vehicles at scale 1, so 900 passes EnvConfig's bound and
    is refused by departures for its 10**6-vehicle cap, at once (no per-vehicle arrays)."""
    EnvConfig(demand_scale=900)
    start = time.perf_counter()
    with pytest.raises(ConfigError, match=rf"demand_scale.*scenario 'sioux_falls' schedules .* at most {MAX_EPISODE_VEHICLES:,}"):
        departures(sf, 0, demand_scale=900, spacing="poisson")
    assert time.perf_counter() - start < 1.0


@pytest.mark.parametrize(
    ("kw", "field"),
    [
        ({"compliance": math.nan}, "compliance"),
        ({"compliance": "1"}, "compliance"),
        ({"seed": -1}, "seed"),
        ({"seed": 1.5}, "seed"),
    ],
)
def test_other_bad_arguments(pe, kw, field):
    kw = {"seed": 0} | kw
    seed = kw.pop("seed")
    with pytest.raises(ConfigError) as err:
        departures(pe, seed, **kw)
    assert err.value.field == field


@settings(max_examples=100, deadline=None, database=None)
@given(st.one_of(st.floats(allow_nan=True, allow_infinity=True), st.integers(min_value=-(10**30), max_value=10**30)))
def test_any_demand_scale_is_accepted_or_a_config_error(scale):
    """100 examples: EnvConfig either accepts a scale in [0, MAX_DEMAND_SCALE] or names the field."""
    try:
        cfg = EnvConfig(demand_scale=scale)
    except ConfigError as err:
        assert err.field == "demand_scale"
        assert not (0 <= scale <= MAX_DEMAND_SCALE)
    else:
        assert 0 <= cfg.demand_scale <= MAX_DEMAND_SCALE
