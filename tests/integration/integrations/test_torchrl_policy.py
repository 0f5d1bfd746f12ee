"""TorchRL / BenchMARL policies through the benchmark protocol: a briefly trained MAPPO, its
checkpoint reloaded by the spec factory, and a logits-only module that prefers padded actions."""

import pytest

torch = pytest.importorskip("torch")
pytest.importorskip("benchmarl")

from benchmarl.algorithms import MappoConfig  # noqa: E402
from benchmarl.experiment import Experiment, ExperimentConfig  # noqa: E402
from benchmarl.models.mlp import MlpConfig  # noqa: E402
from tensordict.nn import TensorDictModule, TensorDictSequential  # noqa: E402

from sioux_marl.benchmark import EVAL_SEED_BASE, Policy, eval_seeds, evaluate  # noqa: E402
from sioux_marl.integrations.torchrl import benchmarl_task  # noqa: E402
from sioux_marl.integrations.torchrl_policy import ENV_VAR, from_benchmarl, from_file, from_module  # noqa: E402

ADAPTER_ENV = {"scenario": "paper_example", "mode": "joint", "horizon_s": 300}
STEPS = ADAPTER_ENV["horizon_s"] // 5  # 60 control steps an episode


def brief_mappo(tmp_path) -> Experiment:
    cfg = ExperimentConfig.get_from_yaml()
    cfg.max_n_iters, cfg.max_n_frames = None, 4 * STEPS  # 240 control steps, 2 iterations
    cfg.on_policy_collected_frames_per_batch, cfg.on_policy_n_envs_per_worker = 2 * STEPS, 1
    cfg.on_policy_n_minibatch_iters, cfg.on_policy_minibatch_size = 2, STEPS
    cfg.evaluation, cfg.render, cfg.loggers, cfg.create_json, cfg.checkpoint_at_end = False, False, [], False, True
    cfg.save_folder = str(tmp_path)
    return Experiment(
        task=benchmarl_task(**ADAPTER_ENV),
        algorithm_config=MappoConfig.get_from_yaml(),
        model_config=MlpConfig.get_from_yaml(),
        critic_model_config=MlpConfig.get_from_yaml(),
        seed=0,
        config=cfg,
    )


def test_trained_mappo_plays_held_out_episodes_and_its_checkpoint_reloads(tmp_path, checked_env, monkeypatch, one_torch_thread):
    experiment = brief_mappo(tmp_path)
    experiment.run()
    assert experiment.total_frames == 4 * STEPS
    make_env, taken = checked_env(**ADAPTER_ENV)
    policy = from_benchmarl(experiment)
    assert isinstance(policy, Policy) and policy.name == "benchmarl_mappo"
    (result,) = evaluate(policy, make_env, eval_seeds(1))
    assert result["seed"] == EVAL_SEED_BASE and result["sim_time_s"] == ADAPTER_ENV["horizon_s"] and "arrived" in result
    assert len(taken) == STEPS  # every action a real one (checked_env)
    sampled = list(taken)

    # The spec factory: the checkpoint named by the environment variable, the same weights and seed.
    (checkpoint,) = (experiment.folder_name / "checkpoints").glob("checkpoint_*.pt")
    monkeypatch.setenv(ENV_VAR, str(checkpoint))
    taken.clear()
    assert evaluate(from_file(), make_env, eval_seeds(1)) == [result] and taken == sampled

    torch.save(experiment.policy, tmp_path / "policy.pt")  # a saved module loads too; greedy takes the mode
    taken.clear()
    evaluate(from_file(tmp_path / "policy.pt", greedy=True), make_env, eval_seeds(1))
    assert len(taken) == STEPS


class PrefersPaddedActions(torch.nn.Module):
    """Logits that make the last (for most agents padded) action by far the best."""

    def __init__(self, n_actions: int):
        super().__init__()
        self.n_actions = n_actions

    def forward(self, obs):
        logits = torch.zeros(*obs.shape[:-1], self.n_actions)
        logits[..., -1] = 100.0
        return logits


def test_logits_only_module_never_sends_a_padded_action(checked_env):
    make_env, taken = checked_env(**ADAPTER_ENV)
    env = make_env()
    n = {a: int(env.action_space(a).n) for a in env.possible_agents}
    groups = {"signal": [a for a in n if a.startswith("signal")], "route": [a for a in n if a.startswith("route")]}
    module = TensorDictSequential(
        *(
            TensorDictModule(
                PrefersPaddedActions(max(n[a] for a in members)), in_keys=[(g, "observation")], out_keys=[(g, "logits")]
            )
            for g, members in groups.items()
        )
    )
    evaluate(from_module(module, greedy=True), make_env, eval_seeds(1))
    for agent, k in n.items():
        n_max = max(n[a] for a in groups[agent.split("_")[0]])
        # the best real action: the padded best if real, else the first (all real ones tie)
        assert {step[agent] for step in taken} == {n_max - 1 if k == n_max else 0}, agent
