"""RLlib on a local 2-CPU Ray: the MultiAgentEnv API, and a real PPO iteration through env runners."""

import importlib.util
import math
import subprocess
import sys
import textwrap
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("ray.rllib")
import ray  # noqa: E402
from ray.rllib.env.multi_agent_env import MultiAgentEnv  # noqa: E402

from sioux_marl.integrations.rllib import make_env, map_by_prefix, policies, ppo_config  # noqa: E402

ROOT = Path(__file__).resolve().parents[3]
TINY = {"horizon_s": 100}


@pytest.fixture(scope="module")
def local_ray():  # one local Ray for the module: starting one takes seconds
    ray.init(num_cpus=2, include_dashboard=False, log_to_driver=False)
    yield
    ray.shutdown()


def test_env_follows_the_multi_agent_api_with_heterogeneous_spaces():
    env = make_env({"scenario": "paper_example", "group_by": "agent", **TINY})
    try:
        assert isinstance(env, MultiAgentEnv) and env.possible_agents[0] == "signal_1"
        assert env.get_observation_space("signal_1").shape != env.get_observation_space("signal_2").shape  # unpadded
        obs, infos = env.reset(seed=0)
        assert set(obs) == set(env.possible_agents) and all(env.observation_spaces[a].contains(o) for a, o in obs.items())
        steps = 0
        while True:
            obs, rewards, terms, truncs, infos = env.step({a: env.action_spaces[a].sample() for a in env.agents})
            steps += 1
            if truncs["__all__"]:
                break
        assert steps == 20 and not terms["__all__"] and env.agents == []
    finally:
        env.close()
    padded = make_env({"scenario": "paper_example", **TINY})  # default group_by="prefix"
    assert padded.get_observation_space("signal_1") == padded.get_observation_space("signal_2")
    assert padded.get_action_space("route_1").n == 3 and padded.get_action_space("signal_1").n == 4
    assert [map_by_prefix(a) for a in ("signal_10", "route_3")] == ["signal", "route"]
    assert policies("sioux_falls") == ["signal", "route"] and len(policies("sioux_falls", group_by="agent")) == 29


def test_ppo_trains_one_iteration_on_env_runners(local_ray):
    config = (
        ppo_config("paper_example", num_env_runners=1, **TINY)
        .env_runners(rollout_fragment_length=20)
        .training(train_batch_size_per_learner=40, minibatch_size=20, num_epochs=1)
    )
    algo = config.build_algo()
    try:
        result = algo.train()
        runners = result["env_runners"]
        assert runners["num_env_steps_sampled"] >= 40 and math.isfinite(runners["episode_return_mean"])
        assert {"signal", "route"} <= set(result["learners"])
        module = algo.get_module("signal")
        assert module is not None and algo.get_module("route") is not None

        # the remote env runner really stepped sioux_marl (its own process, its own libsumo)
        def runner_backends(runner) -> list[str]:  # nested: pickled by value, Ray workers cannot import tests
            try:
                return [e.unwrapped.env.unwrapped._sim.backend for e in runner.env.unwrapped.envs]
            except Exception as exc:  # an error inside the actor would make Ray restart it (slow)
                return [f"probe failed: {exc!r}"]

        backends = algo.env_runner_group.foreach_env_runner(runner_backends, local_env_runner=False)
        assert backends == [["libsumo"]]
    finally:
        algo.stop()


def test_rllib_example_with_two_env_runners(local_ray):
    spec = importlib.util.spec_from_file_location("rllib_ppo_example", ROOT / "examples" / "rllib_ppo.py")
    example = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(example)
    results = example.main(
        ["--num-cpus", "2", "--num-env-runners", "2", "--iterations", "1", "--horizon-s", "100", "--train-batch-size", "40"]
    )
    assert len(results) == 1 and results[0]["env_runners"]["num_env_steps_sampled"] >= 40
    assert ray.is_initialized()  # the example leaves a Ray it did not start running
    assert np.isfinite(results[0]["env_runners"]["episode_return_mean"])


@pytest.mark.parametrize("first", ["pyarrow", "libsumo"])
def test_pyarrow_from_ray_and_libsumo_work_in_either_import_order(first, tmp_path):
    """ray[rllib] brings pyarrow; libsumo bundles its own (renamed) libarrow and only prints a version note."""
    pytest.importorskip("pyarrow")
    imports = ["import pyarrow, pyarrow.parquet, ray.rllib", "import libsumo, sioux_marl"]
    code = textwrap.dedent(f"""
        {imports[0] if first == "pyarrow" else imports[1]}
        {imports[1] if first == "pyarrow" else imports[0]}
        import pyarrow.parquet as pq
        pq.write_table(pyarrow.table({{"x": list(range(100))}}), {str(tmp_path / "t.parquet")!r})
        assert pq.read_table({str(tmp_path / "t.parquet")!r}).num_rows == 100
        env = sioux_marl.parallel_env("paper_example", horizon_s=100)
        env.reset(seed=0)
        while env.agents:
            _, _, _, _, infos = env.step(dict.fromkeys(env.agents, 0))
        assert env._sim.backend == "libsumo" and infos["signal_1"]["sim_time_s"] == 100
        print("ok")
    """)
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert out.returncode == 0 and out.stdout.strip().endswith("ok"), out.stderr
