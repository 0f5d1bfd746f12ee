"""Observation and reward math (Eqs. 3, 4, 6, 7-12, 17) on the paper's worked example, no SUMO."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import sioux_marl
from sioux_marl.envs.cooperation import (
    Coefficients,
    Cooperation,
    down_state,
    normalise,
)
from sioux_marl.errors import ConfigError

SAS = tuple(f"signal_{i}" for i in range(1, 7))
RAS = ("route_1", "route_2", "route_3")
# Approach lanes |L_i| and phases of the example's signals, routes of its RAs (hand-counted).
LANES = {"signal_1": 6, "signal_2": 8, "signal_3": 4, "signal_4": 4, "signal_5": 6, "signal_6": 4}
PHASES = {"signal_1": 2, "signal_2": 4, "signal_3": 2, "signal_4": 2, "signal_5": 2, "signal_6": 2}
ROUTES = {"route_1": 3, "route_2": 2, "route_3": 2}
DOWN = {"route_1": 8, "route_2": 5, "route_3": 5}


@pytest.fixture(scope="module")
def scenario():
    return sioux_marl.load_scenario("paper_example")


def make(scenario, active=SAS + RAS, coefficients=None) -> Cooperation:
    return Cooperation(scenario.relevance, scenario.signals, scenario.route_agents, active, coefficients or Coefficients())


def inputs(value: float = 1.0, agents=SAS + RAS):
    """Inputs where every entry of agent k's arrays is value * (k's position + 1), to tell them apart."""
    tag = {a: value * (i + 1) for i, a in enumerate(SAS + RAS)}
    wave = {a: np.full(LANES[a], tag[a]) for a in SAS if a in agents}
    wait = {a: np.full(LANES[a], 10 * tag[a]) for a in SAS if a in agents}
    arrival = {a: np.array([tag[a]]) for a in RAS if a in agents}
    down = {a: np.full(DOWN[a], tag[a]) for a in RAS if a in agents}
    fps = {a: np.full(n, 1.0 / n) for a, n in {**PHASES, **ROUTES}.items() if a in agents}
    return wave, wait, arrival, down, fps


def test_coefficients_are_table_b3():
    c = Coefficients()
    assert (c.alpha1, c.alpha2, c.beta_ss, c.beta_sr, c.beta_rs, c.delta, c.sigma) == (1, 1000, 0.3, 0.3, 0.1, 0.5, 0.5)
    assert (c.wave_norm, c.wait_norm, c.arrival_norm, c.down_norm) == (2, 8, 16, 7)
    assert c.state_clip == (0, 2) and c.reward_clip == (-6, 6)
    assert (c.signal_reward_norm, c.route_reward_norm) == (400, 100)


def test_route_2_down_state_uses_paper_alphas(scenario):
    ra = next(r for r in scenario.route_agents if r.agent_id == "route_2")
    edges, d = zip(*ra.downstream)
    assert edges == ("2_3", "2_5", "3_6", "5_6", "6_D1") and d == (0, 0, 1, 1, 2)
    got = down_state(np.full(5, 4.0), np.array(d), 0.5)
    np.testing.assert_allclose(got, [4.0, 4.0, 2.0, 2.0, 1.0])  # sigma^0, ^0, ^1, ^1, ^2


def test_normalise_clips():
    np.testing.assert_allclose(normalise(np.array([-4.0, 2.0, 100.0]), 2.0, (0.0, 2.0)), [0.0, 1.0, 2.0])


def test_signal_2_layout(scenario):
    coop = make(scenario)
    lay = coop.layout["signal_2"]
    assert list(lay) == ["wave", "wait", "arrival", "fingerprint"]
    # wave: own 8 lanes + SA1 (6) + SA3 (4) + SA5 (6); arrival: RA1-3; fp: SAs 2+2+2, RAs 3+2+2.
    assert {k: s.stop - s.start for k, s in lay.items()} == {"wave": 24, "wait": 8, "arrival": 3, "fingerprint": 13}
    assert coop.obs_size["signal_2"] == 48
    assert coop.fingerprint_sources["signal_2"] == ("signal_1", "signal_3", "signal_5", *RAS)
    assert coop.n_actions["signal_2"] == 4 and coop.n_actions["route_1"] == 3


def test_route_2_layout(scenario):
    coop = make(scenario)
    lay = coop.layout["route_2"]
    assert list(lay) == ["arrival", "down", "wave", "fingerprint"]
    # arrival: own + RA1; down: 5 edges; wave: SA2 (8) + SA3 (4) + SA5 (6) + SA6 (4); fp: RA1 3 + SAs 4+2+2+2.
    assert {k: s.stop - s.start for k, s in lay.items()} == {"arrival": 2, "down": 5, "wave": 22, "fingerprint": 13}
    assert coop.fingerprint_sources["route_2"] == ("route_1", "signal_2", "signal_3", "signal_5", "signal_6")
    assert coop.layout["route_3"]["arrival"] == slice(0, 1)  # no RA of the same OD


@pytest.mark.parametrize("active", [SAS + RAS, SAS, RAS, ("route_2", "signal_3", "signal_2")])
def test_layout_tiles_vector(scenario, active):
    coop = make(scenario, active)
    assert coop.agents == tuple(active)
    wave, wait, arrival, down, fps = inputs()
    obs = coop.observe(wave, wait, arrival, down, fps)
    for a in coop.agents:
        end = 0
        for s in coop.layout[a].values():
            assert s.start == end and s.stop >= s.start
            end = s.stop
        assert end == coop.obs_size[a] == obs[a].shape[0]
        assert obs[a].dtype == np.float32


def test_observation_values_signal_2_and_route_2(scenario):
    coop = make(scenario)
    wave, wait, arrival, down, fps = inputs(0.1)  # tag(signal_k) = 0.1k, tag(route_k) = 0.1 (6 + k)
    fps["route_1"] = np.array([0.2, 0.3, 0.5])
    obs = coop.observe(wave, wait, arrival, down, fps)
    s2, lay = obs["signal_2"], coop.layout["signal_2"]
    expected_wave = np.concatenate([np.full(8, 0.2), np.full(6, 0.1), np.full(4, 0.3), np.full(6, 0.5)]) / 2
    np.testing.assert_allclose(s2[lay["wave"]], expected_wave, rtol=1e-6)
    np.testing.assert_allclose(s2[lay["wait"]], np.full(8, 2.0 / 8), rtol=1e-6)
    np.testing.assert_allclose(s2[lay["arrival"]], np.array([0.7, 0.8, 0.9]) / 16, rtol=1e-6)
    np.testing.assert_allclose(s2[lay["fingerprint"]], [0.5] * 6 + [0.2, 0.3, 0.5] + [0.5] * 4, rtol=1e-6)
    r2, lay = obs["route_2"], coop.layout["route_2"]
    np.testing.assert_allclose(r2[lay["arrival"]], np.array([0.8, 0.7]) / 16, rtol=1e-6)
    np.testing.assert_allclose(r2[lay["down"]], np.full(5, 0.8 / 7), rtol=1e-6)
    expected_wave = np.concatenate([np.full(8, 0.2), np.full(4, 0.3), np.full(6, 0.5), np.full(4, 0.6)]) / 2
    np.testing.assert_allclose(r2[lay["wave"]], expected_wave, rtol=1e-6)
    np.testing.assert_allclose(r2[lay["fingerprint"]], [0.2, 0.3, 0.5, 0.25, 0.25, 0.25, 0.25] + [0.5] * 6, rtol=1e-6)


def test_states_clip(scenario):
    coop = make(scenario)
    wave, wait, arrival, down, fps = inputs(1000.0)
    wave["signal_2"][0] = -3.0  # below the clip's floor
    obs = coop.observe(wave, wait, arrival, down, fps)
    s2 = obs["signal_2"][coop.layout["signal_2"]["wave"]]
    assert s2[0] == 0.0 and np.all(s2[1:] == 2.0)
    assert np.all(obs["route_1"][coop.layout["route_1"]["down"]] == 2.0)


# Raw local rewards (Eqs. 3, 6) of the paper example's agents.
LOCAL = {
    "signal_1": -400.0,
    "signal_2": -800.0,
    "signal_3": -200.0,
    "signal_4": -1200.0,  # not relevant to signal_2
    "signal_5": -400.0,
    "signal_6": -100.0,
    "route_1": 200.0,
    "route_2": 100.0,
    "route_3": 300.0,
}


def test_shared_rewards_by_hand(scenario):
    """Eqs. 9-10: raw local rewards shared, the sum divided by the receiver's factor (SA 400, RA 100)."""
    r = make(scenario).rewards(LOCAL)
    # signal_2 (Table 1: SAs 1, 3, 5 and RAs 1, 2, 3; d(RA1, SA2) = 1, d(RA2, SA2) = d(RA3, SA2) = 0):
    # (-800 + 0.3 (-400 - 200 - 400) + 0.3 (0.5 * 200 + 100 + 300)) / 400 = (-800 - 300 + 150) / 400
    assert r["signal_2"] == pytest.approx(-950 / 400)
    # route_2 (SAs 2, 3, 5, 6 at d = 0, 1, 1, 2; no RA-RA term):
    # (100 + 0.1 (-800 + 0.5 * -200 + 0.5 * -400 + 0.25 * -100)) / 100 = (100 - 112.5) / 100
    assert r["route_2"] == pytest.approx(-0.125)
    # route_3 shares the same SAs at the same distances as route_2
    assert r["route_3"] == pytest.approx((300 - 112.5) / 100)
    assert set(r) == set(SAS + RAS)


def test_source_order_normalises_before_sharing(scenario):
    """reward_norm_by="source" (sioux_marl_v0): each local reward over its own factor, then shared."""
    r = make(scenario, coefficients=Coefficients(reward_norm_by="source")).rewards(LOCAL)
    # signal_2: -2 + 0.3 (-1 - 0.5 - 1) + 0.3 (0.5 * 2 + 1 + 3): the RAs' share is 4x the paper's
    assert r["signal_2"] == pytest.approx(-1.25)
    assert r["route_2"] == pytest.approx(1 + 0.1 * (-2 - 0.25 - 0.5 - 0.0625))


def test_unknown_reward_order_is_config_error(scenario):
    with pytest.raises(ConfigError) as e:
        make(scenario, coefficients=Coefficients(reward_norm_by="sender"))
    assert e.value.field == "reward_norm_by" and "receiver" in str(e.value)


def test_rewards_clip(scenario):
    local = dict(LOCAL, route_1=100000.0, signal_4=-100000.0)
    r = make(scenario).rewards(local)
    assert r["route_1"] == 6.0 and r["signal_4"] == -6.0


def test_signal_mode_drops_route_agents(scenario):
    coop = make(scenario, SAS)
    wave, wait, arrival, down, fps = inputs(agents=SAS)  # no RA inputs at all
    obs = coop.observe(wave, wait, arrival, down, fps)
    assert set(obs) == set(SAS)
    lay = coop.layout["signal_2"]
    assert lay["arrival"].stop - lay["arrival"].start == 0
    assert lay["fingerprint"].stop - lay["fingerprint"].start == 6
    assert all(not j.startswith("route_") for f in coop.fingerprint_sources.values() for j in f)
    r = coop.rewards({a: LOCAL[a] for a in SAS})
    assert r["signal_2"] == pytest.approx(-2 - 0.75)


def test_routing_mode_drops_signal_agents(scenario):
    coop = make(scenario, RAS)
    wave, wait, arrival, down, fps = inputs(agents=RAS)  # no SA inputs at all
    obs = coop.observe(wave, wait, arrival, down, fps)
    assert set(obs) == set(RAS)
    lay = coop.layout["route_2"]
    assert lay["wave"].stop - lay["wave"].start == 0
    assert coop.fingerprint_sources["route_2"] == ("route_1",) and coop.obs_size["route_2"] == 2 + 5 + 3
    assert coop.fingerprint_sources["route_3"] == () and coop.obs_size["route_3"] == 1 + 5
    r = coop.rewards({a: LOCAL[a] for a in RAS})
    assert r == pytest.approx({"route_1": 2.0, "route_2": 1.0, "route_3": 3.0})


def test_unknown_or_duplicate_agent_is_config_error(scenario):
    with pytest.raises(ConfigError) as e:
        make(scenario, ("signal_1", "signal_99"))
    assert e.value.field == "agents" and e.value.value == "signal_99"
    with pytest.raises(ConfigError):
        make(scenario, ("signal_1", "signal_1"))


def test_missing_or_misshaped_inputs_raise(scenario):
    coop = make(scenario)
    wave, wait, arrival, down, fps = inputs()
    with pytest.raises(ValueError, match="signal_3"):
        coop.observe({k: v for k, v in wave.items() if k != "signal_3"}, wait, arrival, down, fps)
    with pytest.raises(ValueError, match="down"):
        coop.observe(wave, wait, arrival, dict(down, route_1=np.zeros(2)), fps)
    with pytest.raises(ValueError, match="route_2"):
        coop.rewards({k: v for k, v in LOCAL.items() if k != "route_2"})


_nonneg = st.floats(min_value=0.0, max_value=1e6, allow_nan=False, allow_infinity=False)


@settings(max_examples=50, deadline=None)
@given(data=st.data())
def test_observations_finite_and_clipped(scenario, data):
    coop = make(scenario)
    arr = lambda n: np.array(data.draw(st.lists(_nonneg, min_size=n, max_size=n)))  # noqa: E731
    wave = {a: arr(LANES[a]) for a in SAS}
    wait = {a: arr(LANES[a]) for a in SAS}
    arrival = {a: arr(1) for a in RAS}
    down = {a: arr(DOWN[a]) for a in RAS}
    fps = {}
    for a, n in {**PHASES, **ROUTES}.items():
        p = arr(n) + 1e-9
        fps[a] = p / p.sum()
    lo, hi = coop.coefficients.state_clip
    for o in coop.observe(wave, wait, arrival, down, fps).values():
        assert np.all(np.isfinite(o)) and np.all(o >= lo) and np.all(o <= hi)


@pytest.mark.parametrize("agents", [SAS, RAS], ids=["signal mode", "routing mode"])
def test_reward_order_changes_nothing_with_one_agent_type(scenario, agents):
    """With one agent type every factor is the same, so sharing then normalising equals the reverse:
    the order only matters in joint mode (why the ablation runs it only there)."""
    local = {a: LOCAL[a] for a in agents}
    receiver = make(scenario, agents).rewards(local)
    source = make(scenario, agents, Coefficients(reward_norm_by="source")).rewards(local)
    assert receiver == pytest.approx(source, rel=1e-12)
