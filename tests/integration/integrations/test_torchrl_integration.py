"""TorchRL: the env under PettingZooWrapper, real rollouts, and the MAPPO example for an iteration."""

import importlib.util
import math
from pathlib import Path

import pytest

torch = pytest.importorskip("torch")
pytest.importorskip("torchrl")

from torchrl.envs.libs.pettingzoo import PettingZooWrapper  # noqa: E402
from torchrl.envs.utils import check_env_specs  # noqa: E402

from sioux_marl.integrations.torchrl import group_map, torchrl_env  # noqa: E402

ROOT = Path(__file__).resolve().parents[3]
STEPS = 100 // 5  # horizon_s=100 with 5 s control steps


def test_prefix_groups_rollout_keys_and_shapes():
    env = torchrl_env("paper_example", horizon_s=100)
    try:
        assert isinstance(env, PettingZooWrapper)
        assert group_map(env) == {"signal": [f"signal_{i}" for i in range(1, 7)], "route": ["route_1", "route_2", "route_3"]}
        check_env_specs(env)  # TorchRL's own check: a short rollout matches every spec
        n = 12
        td = env.rollout(n)
        assert td.batch_size == (n,)
        for group, agents, width, n_actions in (("signal", 6, 48, 4), ("route", 3, 58, 3)):
            assert td[group, "observation"].shape == (n, agents, width)
            assert td[group, "action"].shape == (n, agents) and td[group, "action"].dtype == torch.int64
            assert td[group, "action_mask"].shape == (n, agents, n_actions)
            assert td["next", group, "reward"].shape == (n, agents, 1)
            assert td["next", group, "done"].shape == (n, agents, 1)
            assert td["next", group, "info", "local_reward"].shape == (n, agents)
            assert "sim_time_s" not in td["next", group, "info"].keys()  # no metrics per step by default: they cost
            # random actions respect the mask: a padded action is never taken
            taken = td[group, "action_mask"].gather(-1, td[group, "action"].unsqueeze(-1))
            assert taken.all()
        assert td["signal", "action_mask"][0, 0].tolist() == [True, True, False, False]  # signal_1 has 2 phases
        assert td["next", "state"].shape == (n, 85)
        with_metrics = torchrl_env("paper_example", horizon_s=100, info_metrics="step")
        assert with_metrics.rollout(n)["next", "signal", "info", "sim_time_s"][-1, 0].item() == 5 * n
        with_metrics.close()
        # the episode ends (all agents truncated) after horizon_s / control_step_s steps
        full = env.rollout(100, break_when_any_done=True)
        assert full.batch_size == (STEPS,) and full["next", "done"][-1].item() and not full["next", "done"][:-1].any()
        assert full["next", "truncated"][-1].item()
    finally:
        env.close()


def test_one_group_per_agent_has_heterogeneous_unpadded_shapes():
    env = torchrl_env("paper_example", "signal", group_by="agent", horizon_s=100)
    try:
        td = env.rollout(3)
        assert sorted(td.keys()) == sorted(
            [
                "signal_1",
                "signal_2",
                "signal_3",
                "signal_4",
                "signal_5",
                "signal_6",
                "state",
                "done",
                "terminated",
                "truncated",
                "next",
            ]
        )
        raw = env._env.unwrapped  # the sioux_marl env: each group keeps its agent's own size
        for agent in raw.possible_agents:
            assert td[agent, "observation"].shape == (3, 1, raw.observation_space(agent).shape[0])
        assert td["signal_1", "observation"].shape != td["signal_2", "observation"].shape
        assert env.full_action_spec["signal_2", "action"].space.n == 4
    finally:
        env.close()


def test_mappo_example_trains_an_iteration():
    spec = importlib.util.spec_from_file_location("torchrl_mappo_example", ROOT / "examples" / "torchrl_mappo.py")
    example = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(example)
    stats = example.main(["--iterations", "2", "--horizon-s", "100", "--frames-per-batch", "20", "--epochs", "1"])
    assert set(stats) == {"reward_signal", "reward_route", "loss"} and all(map(math.isfinite, stats.values()))
