"""PaddedParallelEnv (core, no extra): equal spaces per group, values kept, padded actions mapped."""

import pickle
from functools import partial

import numpy as np
import pytest
from pettingzoo.test import parallel_api_test

import sioux_marl
from sioux_marl.errors import ConfigError
from sioux_marl.integrations import PaddedParallelEnv, padded_parallel_env, prefix_groups

CFG = {"horizon_s": 100}


def run(env, actions, steps=6, seed=3):
    """Observations and rewards of `steps` steps with fixed actions."""
    obs, _ = env.reset(seed=seed)
    observations, rewards = [obs], []
    for _ in range(steps):
        obs, reward, *_ = env.step({a: actions[a] for a in env.agents})
        observations.append(obs)
        rewards.append(reward)
    env.close()
    return observations, rewards


def test_prefix_groups():
    assert prefix_groups(["signal_4", "signal_10", "route_1"]) == {"signal": ["signal_4", "signal_10"], "route": ["route_1"]}


@pytest.mark.parametrize("groups", ["all", "prefix"])
def test_spaces_equal_within_group_and_padded_to_the_largest(groups):
    raw = sioux_marl.parallel_env("sioux_falls")
    env = padded_parallel_env("sioux_falls", groups=groups)
    for members in env.groups.values():
        width = max(raw.observation_space(a).shape[0] for a in members)
        n = max(raw.action_space(a).n for a in members)
        assert all(env.observation_space(a) is env.observation_space(members[0]) for a in members)
        assert env.observation_space(members[0]).shape == (width,) and env.action_space(members[0]).n == n
        for a in members:
            assert env.action_mask(a).tolist() == [1] * raw.action_space(a).n + [0] * (n - raw.action_space(a).n)
    if groups == "all":
        assert env.observation_space("signal_4").shape == (116,) and env.action_space("route_1").n == 5


def test_observations_keep_their_values_and_padded_actions_map_to_a_modulo():
    raw = sioux_marl.parallel_env("paper_example", **CFG)
    env = padded_parallel_env("paper_example", **CFG)
    n = {a: raw.action_space(a).n for a in raw.possible_agents}
    valid = {a: 1 % n[a] for a in n}
    padded = {a: 1 + n[a] * (env.action_space(a).n // n[a] - 1) if env.action_space(a).n > n[a] else 1 % n[a] for a in n}
    assert any(padded[a] >= n[a] for a in n)  # some action really is a padded one
    (expected, expected_rewards), (got, got_rewards) = run(raw, valid), run(env, padded)
    for e, g in zip(expected, got):
        for a in e:
            k = e[a].shape[0]
            np.testing.assert_array_equal(g[a][:k], e[a])
            assert not g[a][k:].any() and g[a].dtype == np.float32
    assert expected_rewards == got_rewards


def test_action_mask_in_info_or_observation():
    env = padded_parallel_env("paper_example", action_mask="obs", **CFG)
    obs, infos = env.reset(seed=0)
    assert set(obs["signal_1"]) == {"observation", "action_mask"} and "action_mask" not in infos["signal_1"]
    assert env.observation_space("signal_1").contains(obs["signal_1"])
    env.close()
    env = padded_parallel_env("paper_example", **CFG)
    obs, infos = env.reset(seed=0)
    assert infos["signal_2"]["action_mask"].tolist() == [1, 1, 1, 1] and infos["signal_1"]["action_mask"].tolist() == [1, 1, 0, 0]
    assert env.state().shape == env.state_space.shape and env.episode_metrics()["sim_time_s"] == 0
    env.close()


@pytest.mark.parametrize("groups, mask", [("prefix", "info"), ("all", "obs")])
def test_pettingzoo_parallel_api(groups, mask):
    env = padded_parallel_env("paper_example", groups=groups, action_mask=mask, horizon_s=60)
    parallel_api_test(env, num_cycles=20)
    env.close()


def test_pickles_as_a_fresh_env_from_its_factory():
    env = padded_parallel_env("paper_example", groups="prefix", **CFG)
    env.reset(seed=0)
    copy = pickle.loads(pickle.dumps(env))
    env.close()
    assert copy.groups == env.groups and copy.env is not env.env and copy.agents == []
    obs, _ = copy.reset(seed=0)
    assert obs["route_1"].shape == (58,)
    copy.close()
    with pytest.raises(TypeError, match="factory"):
        pickle.dumps(PaddedParallelEnv(sioux_marl.parallel_env("paper_example")))


def test_fingerprints_fold_padded_probabilities():
    seen = {}
    env = PaddedParallelEnv(partial(sioux_marl.parallel_env, "paper_example", **CFG))
    env.env.set_fingerprints = seen.update
    env.set_fingerprints({"signal_1": np.array([0.1, 0.2, 0.3, 0.4])})
    np.testing.assert_allclose(seen["signal_1"], [0.4, 0.6])  # 0 <- 0, 2 ; 1 <- 1, 3


def test_bad_groups_are_rejected():
    with pytest.raises(ConfigError, match="groups"):
        padded_parallel_env("paper_example", groups={"a": ["signal_1"]})
    with pytest.raises(ConfigError, match="action_mask"):
        padded_parallel_env("paper_example", action_mask="bogus")


def test_values_that_are_not_padded_actions_still_reach_the_env_checks():
    from sioux_marl.errors import InvalidActionError

    env = padded_parallel_env("paper_example", **CFG)
    env.reset(seed=0)
    try:
        for bad in (-1, 1.5, True):
            with pytest.raises(InvalidActionError):
                env.step({a: (bad if a == "signal_1" else 0) for a in env.agents})
        env.step({a: np.int64(3) if a == "signal_1" else np.array(0) for a in env.agents})  # numpy scalars map too
    finally:
        env.close()


def test_pad_kind_stacks_one_kinds_observations_as_the_padded_env_pads_them():
    from sioux_marl.integrations import pad_kind

    raw = sioux_marl.parallel_env("paper_example", **CFG)
    padded = padded_parallel_env("paper_example", groups="prefix", action_mask=None, **CFG)
    obs, _ = raw.reset(seed=3)
    wide, _ = padded.reset(seed=3)
    for kind in ("signal", "route"):
        agents, array = pad_kind(raw, obs, kind)
        assert agents == padded.groups[kind] and array.dtype == np.float32
        np.testing.assert_array_equal(array, np.stack([wide[a] for a in agents]))
    agents, array = pad_kind(raw, {"route_1": obs["route_1"]}, "route")
    assert not array[1:].any() and array[0, : obs["route_1"].shape[0]].tolist() == obs["route_1"].tolist()
    with pytest.raises(ConfigError, match=r"an agent kind of this env: \['route', 'signal'\]"):
        pad_kind(raw, obs, "vehicle")
    raw.close()
    padded.close()
