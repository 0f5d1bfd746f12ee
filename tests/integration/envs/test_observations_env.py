"""The env with another observation: spaces and values from the chosen class, the other kind's
observations, the rewards, the state and the traffic as they were."""

import sys
import types

import numpy as np
import pytest
from gymnasium import spaces
from pettingzoo.test import parallel_api_test

import sioux_marl

pytestmark = pytest.mark.sumo


def episode(**config):
    env = sioux_marl.parallel_env("paper_example", horizon_s=200, **config)
    obs, _ = env.reset(seed=1)
    rng = np.random.default_rng(1)
    seen, rewards, states, actions = [obs], [], [env.state()], []
    while env.agents:
        act = {a: int(rng.integers(env.action_space(a).n)) for a in env.agents}
        obs, rew, _, _, _ = env.step(act)
        seen.append(obs), rewards.append(rew), states.append(env.state()), actions.append(act)
    metrics = env.episode_metrics()
    return env, seen, rewards, states, actions, metrics


def test_sumo_rl_observation_replaces_the_signal_agents_only():
    base_env, base_obs, base_rewards, base_states, _, base_metrics = episode()
    env, seen, rewards, states, actions, metrics = episode(signal_observation="sumo_rl")
    assert (rewards, metrics) == (base_rewards, base_metrics)
    assert all(np.array_equal(a, b) for a, b in zip(states, base_states))  # state() stays the paper's
    for agent in env.possible_agents:
        if agent.startswith("route"):
            assert all(np.array_equal(o[agent], b[agent]) for o, b in zip(seen, base_obs))
            continue
        n_phases, n_lanes = env.action_space(agent).n, len(env.scenario.signals[env.possible_agents.index(agent)].approach_lanes)
        assert env.observation_space(agent).shape == (n_phases + 1 + 2 * n_lanes,)
        assert env.observation_layout[agent]["queue"].stop == n_phases + 1 + 2 * n_lanes
        assert all(env.observation_space(agent).contains(o[agent]) for o in seen)
        for o, act in zip(seen[1:], actions):  # the phase one-hot shows the phase just chosen
            assert o[agent][:n_phases].tolist() == np.eye(n_phases)[act[agent]].tolist()
    assert base_env.observation_space("signal_1") != env.observation_space("signal_1")


class Queues:
    """A user's observation, named by module: each approach lane's queue, one block."""

    def __init__(self, setup):
        self.setup = setup

    def space(self, agent):
        return spaces.Box(0.0, np.inf, (len(self.setup.signal(agent).approach_lanes),), np.float32)

    def __call__(self, view):
        return {a: view.halting[view.lane_slices[a]].astype(np.float32) for a in self.setup.agents}


def test_a_users_class_by_name_passes_the_pettingzoo_api_test(monkeypatch):
    module = types.ModuleType("queues_obs")
    module.Queues = Queues
    monkeypatch.setitem(sys.modules, "queues_obs", module)
    env = sioux_marl.parallel_env("paper_example", horizon_s=100, signal_observation="queues_obs:Queues")
    assert env.observation_layout["signal_1"] == {"obs": slice(0, env.observation_space("signal_1").shape[0])}
    parallel_api_test(env, num_cycles=20)
    parallel_api_test(sioux_marl.parallel_env("paper_example", horizon_s=100, signal_observation="sumo_rl"), num_cycles=20)
