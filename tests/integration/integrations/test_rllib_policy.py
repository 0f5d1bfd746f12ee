"""RLlib policies through the benchmark protocol: a briefly trained PPO, live and from its checkpoint."""

import pytest

pytest.importorskip("ray.rllib")
import ray  # noqa: E402

from sioux_marl.benchmark import Policy, eval_seeds, evaluate  # noqa: E402
from sioux_marl.errors import ConfigError  # noqa: E402
from sioux_marl.integrations.rllib import ppo_config  # noqa: E402
from sioux_marl.integrations.rllib_policy import ENV_VAR, from_algorithm, from_checkpoint, from_modules  # noqa: E402

ENV = {"scenario": "paper_example", "mode": "joint", "horizon_s": 300}
STEPS = ENV["horizon_s"] // 5  # 60 control steps an episode


def test_trained_ppo_plays_held_out_episodes_live_and_from_its_checkpoint(tmp_path, checked_env, monkeypatch, one_torch_thread):
    ray.init(num_cpus=2, include_dashboard=False, log_to_driver=False)
    try:
        config = (
            ppo_config(ENV["scenario"], ENV["mode"], num_env_runners=0, horizon_s=ENV["horizon_s"])
            .env_runners(rollout_fragment_length=2 * STEPS)
            .training(train_batch_size_per_learner=2 * STEPS, minibatch_size=STEPS, num_epochs=2)
            .debugging(seed=0)
        )
        algo = config.build_algo()
        for _ in range(2):  # 240 control steps
            result = algo.train()
        assert result["env_runners"]["num_env_steps_sampled_lifetime"] >= 4 * STEPS
        algo.save_to_path(str(tmp_path / "checkpoint"))
        live = from_algorithm(algo)
        algo.stop()
    finally:
        ray.shutdown()
    make_env, taken = checked_env(**ENV)
    assert isinstance(live, Policy) and set(live.modules) == {"signal", "route"}
    (played,) = evaluate(live, make_env, eval_seeds(1))
    assert len(taken) == STEPS and played["sim_time_s"] == ENV["horizon_s"]  # every action a real one
    sampled = list(taken)

    # The spec factory, without Ray running: the checkpoint named by the environment variable.
    monkeypatch.setenv(ENV_VAR, str(tmp_path / "checkpoint"))
    taken.clear()
    assert evaluate(from_checkpoint(), make_env, eval_seeds(1)) == [played] and taken == sampled
    taken.clear()
    rl_module = tmp_path / "checkpoint" / "learner_group" / "learner" / "rl_module"
    evaluate(from_checkpoint(rl_module, greedy=True), make_env, eval_seeds(1))  # an RLModule folder loads too
    assert len(taken) == STEPS
    with pytest.raises(ConfigError, match="checkpoint"):
        from_checkpoint(tmp_path)


def test_modules_of_another_env_are_refused(checked_env):
    from gymnasium import spaces
    from ray.rllib.algorithms.ppo.torch.default_ppo_torch_rl_module import DefaultPPOTorchRLModule

    module = DefaultPPOTorchRLModule(observation_space=spaces.Box(-1, 1, (7,)), action_space=spaces.Discrete(4), model_config={})
    policy = from_modules({"signal": module, "route": module})
    make_env, _ = checked_env(**ENV)
    with pytest.raises(ConfigError, match="padded spaces"):
        policy.reset(make_env(), 0)
