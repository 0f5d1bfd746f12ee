"""BenchMARL: the sioux_marl task runs a real MAPPO experiment iteration."""

import pickle

import pytest

pytest.importorskip("benchmarl")

from benchmarl.algorithms import IppoConfig, MappoConfig  # noqa: E402
from benchmarl.environments.common import Task, TaskClass  # noqa: E402
from benchmarl.experiment import Experiment, ExperimentConfig  # noqa: E402
from benchmarl.models.mlp import MlpConfig  # noqa: E402

from sioux_marl.integrations.torchrl import SiouxMarlTask, benchmarl_task  # noqa: E402


def tiny_config(tmp_path) -> ExperimentConfig:
    cfg = ExperimentConfig.get_from_yaml()
    cfg.max_n_iters, cfg.max_n_frames = 1, None
    cfg.on_policy_collected_frames_per_batch = 20
    cfg.on_policy_n_envs_per_worker = 1
    cfg.on_policy_n_minibatch_iters, cfg.on_policy_minibatch_size = 1, 10
    cfg.evaluation, cfg.render, cfg.loggers, cfg.create_json, cfg.checkpoint_at_end = False, False, [], False, False
    cfg.sampling_device = cfg.train_device = cfg.buffer_device = "cpu"
    cfg.save_folder = str(tmp_path)
    return cfg


def test_task_enum_and_class():
    task = SiouxMarlTask.PAPER_EXAMPLE.get_task({"horizon_s": 100})
    assert issubclass(SiouxMarlTask, Task) and isinstance(task, TaskClass)
    assert task.supports_discrete_actions() and not task.supports_continuous_actions()
    assert benchmarl_task("sioux_falls", mode="signal") == SiouxMarlTask.SIOUX_FALLS.get_task({"mode": "signal"})
    assert pickle.loads(pickle.dumps(task)) == task  # BenchMARL may ship tasks to worker processes


@pytest.mark.parametrize("algorithm", [MappoConfig, IppoConfig], ids=["mappo", "ippo"])
def test_experiment_runs_an_iteration(tmp_path, algorithm):
    task = benchmarl_task("paper_example", horizon_s=100)
    exp = Experiment(
        task=task,
        algorithm_config=algorithm.get_from_yaml(),
        model_config=MlpConfig.get_from_yaml(),
        critic_model_config=MlpConfig.get_from_yaml(),
        seed=0,
        config=tiny_config(tmp_path),
    )
    try:
        assert exp.group_map == {"signal": [f"signal_{i}" for i in range(1, 7)], "route": ["route_1", "route_2", "route_3"]}
        assert exp.max_steps == 20 and exp.action_mask_spec is not None and exp.state_spec is not None
        exp.run()
        assert exp.n_iters_performed == 1 and exp.total_frames == 20
    finally:
        exp.test_env.close()
