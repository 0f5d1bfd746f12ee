"""The env with another local reward: the default reproduces Eq. 3 and Eq. 6 as they were, the
others change the rewards, not the traffic, and whichever is chosen is shared by Eqs. 9-12."""

import numpy as np
import pytest

import sioux_marl


def episode(**config):
    env = sioux_marl.parallel_env("paper_example", horizon_s=200, **config)
    env.reset(seed=1)
    rng = np.random.default_rng(1)
    local, shared = [], []
    while env.agents:
        _, rewards, _, _, infos = env.step({a: int(rng.integers(env.action_space(a).n)) for a in env.agents})
        local.append([infos[a]["local_reward"] for a in sorted(infos)])
        shared.append([rewards[a] for a in sorted(rewards)])
    metrics = env.episode_metrics()
    env.close()
    return np.array(local), np.array(shared), metrics


@pytest.mark.parametrize(
    "signal, route", [("queue", "paper"), ("pressure", "travel_time"), ("diff_waiting", "paper"), ("average_speed", "paper")]
)
def test_another_reward_changes_the_rewards_not_the_traffic(signal, route):
    base_local, _, base_metrics = episode()
    local, shared, metrics = episode(signal_reward=signal, route_reward=route)
    assert metrics == base_metrics  # the same actions drive the same traffic
    assert not np.array_equal(local, base_local) and np.isfinite(shared).all()
    if signal == "queue":
        assert (
            local[:, [a.startswith("signal") for a in sorted(sioux_marl.parallel_env("paper_example").possible_agents)]] <= 0
        ).all()


def test_a_per_agent_choice_and_a_callable_reach_the_agents_named():
    base, _, _ = episode()
    local, _, _ = episode(signal_reward={"signal_2": "queue"})
    agents = sorted(sioux_marl.parallel_env("paper_example").possible_agents)
    changed = [a for i, a in enumerate(agents) if not np.array_equal(local[:, i], base[:, i])]
    assert changed == ["signal_2"]
    constant, shared, _ = episode(
        signal_reward=lambda view: np.full(len(view.signal_agents), -400.0),
        route_reward=lambda view: np.zeros(len(view.route_agents)),
    )
    assert (constant[:, [a.startswith("signal") for a in agents]] == -400.0).all()
    # every SA's own -400 plus beta_ss (0.3) of each relevant SA's -400, over 400: the sharing of Eq. 9
    assert shared.max() < 0
