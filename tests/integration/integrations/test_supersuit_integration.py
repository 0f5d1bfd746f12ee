"""SuperSuit: padded env -> pettingzoo_env_to_vec_env_v1 -> concat_vec_envs_v1, one process per copy."""

import importlib.util
import os
from pathlib import Path

import numpy as np
import pytest

ss = pytest.importorskip("supersuit")

import sioux_marl  # noqa: E402
from sioux_marl.integrations import padded_parallel_env  # noqa: E402
from sioux_marl.integrations.supersuit import markov_vec_env, supersuit_padded, vec_env  # noqa: E402

ROOT = Path(__file__).resolve().parents[3]
TINY = {"horizon_s": 100}  # 20 control steps
N_AGENTS = 9  # paper_example, joint


def test_our_padding_with_supersuit_vector_constructors():
    markov = ss.pettingzoo_env_to_vec_env_v1(padded_parallel_env("paper_example", **TINY))
    venv = ss.concat_vec_envs_v1(markov, 2, num_cpus=0)  # in-process: the second copy uses TraCI
    try:
        obs, infos = venv.reset(seed=0)
        assert venv.num_envs == 2 * N_AGENTS and obs.shape == (18, 58) and obs.dtype == np.float32
        assert [i["action_mask"].sum() for i in infos[:N_AGENTS]] == [2, 4, 2, 2, 2, 2, 3, 2, 2]
        obs, rewards, terms, truncs, infos = venv.step(np.full(venv.num_envs, 3))  # 3 is padded for most agents
        assert rewards.shape == (18,) and not truncs.any() and set(infos[0]) == {"local_reward", "action_mask"}
    finally:
        venv.close()


def test_each_copy_runs_in_its_own_process_and_episodes_auto_reset():
    venv = vec_env("paper_example", num_envs=2, **TINY)
    try:
        assert len(venv.procs) == 2 and len({p.pid for p in venv.procs} | {os.getpid()}) == 3
        obs, infos = venv.reset(seed=0)
        assert obs.shape == (18, 58) and len(infos) == 18 and infos[0]["action_mask"].tolist() == [1, 1, 0, 0]
        for step in range(1, 21):
            obs, rewards, terms, truncs, infos = venv.step(np.array([venv.action_space.sample() for _ in range(18)]))
            assert truncs.all() == (step == 20) and not terms.any()
        assert "terminal_observation" in infos[0] and obs.shape == (18, 58)  # SuperSuit reset the copies
        obs, *_ = venv.step(np.zeros(18, dtype=np.int64))  # and they keep running
        assert np.isfinite(obs).all()
    finally:
        venv.close()
    assert not any(p.is_alive() for p in venv.procs)


def test_supersuit_own_padding_wrappers_work_on_the_env():
    env = supersuit_padded(sioux_marl.parallel_env("paper_example", **TINY))
    markov = ss.pettingzoo_env_to_vec_env_v1(env)
    obs, _ = markov.reset(seed=0)
    assert obs.shape == (N_AGENTS, 58) and markov.action_space.n == 4
    obs, rewards, *_ = markov.step(np.full(N_AGENTS, 3))  # SuperSuit maps invalid actions to 0
    assert rewards.shape == (N_AGENTS,)
    markov.close()
    assert markov_vec_env("paper_example", **TINY).num_envs == N_AGENTS


def test_parameter_sharing_example_runs():
    spec = importlib.util.spec_from_file_location("supersuit_example", ROOT / "examples" / "supersuit_parameter_sharing.py")
    example = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(example)
    stats = example.main(["--iterations", "2", "--horizon-s", "100", "--rollout", "10"])
    assert set(stats) == {"mean_reward", "loss"} and np.isfinite(list(stats.values())).all()
