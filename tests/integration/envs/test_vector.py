"""VectorEnv: workers reproduce plain envs exactly, errors cross the pipe with their type, a dead
worker raises instead of hanging, and nothing outlives close()."""

from __future__ import annotations

import multiprocessing
import os
import signal
import time
from functools import partial

import numpy as np
import pytest

import sioux_marl
from sioux_marl.envs.vector import VectorEnv
from sioux_marl.envs.worker import worker_cpus
from sioux_marl.errors import ConfigError, InvalidActionError, ScenarioError
from sioux_marl.remote import pack_error, rebuild_error

SCENARIO = "paper_example"
HORIZON = 100  # 20 control steps
MAKE = partial(sioux_marl.parallel_env, SCENARIO, mode="joint", horizon_s=HORIZON)


def action_plan(env, steps: int, seed: int) -> list[dict[str, int]]:
    rng = np.random.default_rng(seed)
    return [{a: int(rng.integers(env.action_space(a).n)) for a in env.possible_agents} for _ in range(steps)]


def fingerprint_plan(env, steps: int, seed: int) -> list[dict[str, np.ndarray]]:
    rng = np.random.default_rng(seed)
    return [{a: rng.dirichlet(np.ones(env.action_space(a).n)) for a in env.possible_agents} for _ in range(steps)]


def plain_episode(seed: int, actions, fingerprints=None) -> list:
    """reset + steps of one plain in-process env, closed afterwards (libsumo allows one at a time)."""
    env = MAKE()
    try:
        out = [env.reset(seed=seed)]
        for t, act in enumerate(actions):
            if fingerprints is not None:
                env.set_fingerprints(fingerprints[t])
            out.append(env.step(act))
        return out
    finally:
        env.close()


def vector_episodes(venv: VectorEnv, seeds, actions, fingerprints=None) -> list[list]:
    """Per env: the same records as plain_episode."""
    obs, infos = venv.reset(seeds)
    per_env = [[(obs[i], infos[i])] for i in range(venv.n_envs)]
    for t in range(len(actions[0])):
        fps = None if fingerprints is None else [fp[t] for fp in fingerprints]
        parts = venv.step([a[t] for a in actions], fps)
        for i in range(venv.n_envs):
            per_env[i].append(tuple(part[i] for part in parts))
    return per_env


def assert_same(a: list, b: list) -> None:
    assert len(a) == len(b)
    for ra, rb in zip(a, b):
        assert list(ra[0]) == list(rb[0])
        for agent in ra[0]:
            assert ra[0][agent].dtype == rb[0][agent].dtype
            np.testing.assert_array_equal(ra[0][agent], rb[0][agent])
        for pa, pb in zip(ra[1:], rb[1:]):
            assert pa == pb


@pytest.fixture(scope="module")
def venv():
    with VectorEnv(MAKE, n_envs=2) as v:
        yield v


needs_affinity = pytest.mark.skipif(not hasattr(os, "sched_setaffinity"), reason="this OS has no CPU affinity")


@needs_affinity
def test_pinned_workers_get_the_allowed_cpus_in_turn():
    allowed = sorted(os.sched_getaffinity(0))
    with VectorEnv(MAKE, n_envs=3, pin_cpus=True) as v:
        assert v.worker_cpus == [allowed[i % len(allowed)] for i in range(3)] == worker_cpus(3)
        assert [os.sched_getaffinity(pid) for pid in v.worker_pids] == [{c} for c in v.worker_cpus]
        v.reset([0, 1, 2])  # pinned workers still run their envs


@needs_affinity
def test_unpinned_workers_keep_the_parents_cpus(venv):
    assert venv.worker_cpus is None
    assert [os.sched_getaffinity(pid) for pid in venv.worker_pids] == [os.sched_getaffinity(0)] * 2


def test_exposes_probe_env(venv):
    env = MAKE()
    assert venv.n_envs == 2
    assert venv.possible_agents == env.possible_agents
    assert venv.observation_layout == env.observation_layout
    assert venv.observation_spaces == env.observation_spaces and venv.action_spaces == env.action_spaces
    assert venv.config == env.config


def test_two_workers_equal_two_plain_envs_and_seeds_differ(venv):
    steps = HORIZON // 5  # the whole episode, truncation included
    probe = MAKE()
    actions = [action_plan(probe, steps, 10), action_plan(probe, steps, 11)]
    got = vector_episodes(venv, [1, 2], actions)
    for i, seed in enumerate((1, 2)):
        assert_same(got[i], plain_episode(seed, actions[i]))
    assert all(got[0][-1][3].values())  # truncated at the horizon
    # Same actions, different seeds: different episodes.
    same = vector_episodes(venv, [1, 2], [actions[0], actions[0]])
    assert any(r0[1] != r1[1] for r0, r1 in zip(same[0][1:], same[1][1:]))


def test_episode_metrics_match_last_infos():
    probe = MAKE()
    actions = [action_plan(probe, 5, 3)] * 2
    with VectorEnv(partial(MAKE, info_metrics="step"), n_envs=2) as venv:
        got = vector_episodes(venv, [4, 5], actions)
        metrics = venv.episode_metrics()
    for i in range(2):
        info = dict(got[i][-1][4][venv.possible_agents[0]])
        info.pop("local_reward")
        assert metrics[i] == info


def test_fingerprints_reach_the_observation(venv):
    probe = MAKE()
    actions, fps = [action_plan(probe, 4, 7)] * 2, [fingerprint_plan(probe, 4, 8), None]
    vec_fps = [fps[0], [None] * 4]
    got = vector_episodes(venv, [3, 3], actions, vec_fps)
    assert_same(got[0], plain_episode(3, actions[0], fps[0]))
    assert_same(got[1], plain_episode(3, actions[1]))
    lay = venv.observation_layout
    agent = next(a for a in venv.possible_agents if lay[a]["fingerprint"].stop > lay[a]["fingerprint"].start)
    block = lay[agent]["fingerprint"]
    assert not np.array_equal(got[0][-1][0][agent][block], got[1][-1][0][agent][block])


def test_fingerprints_sent_as_one_array_only_when_every_size_is_right(venv):
    probe = MAKE()
    good = action_plan(probe, 1, 0)[0]
    fps = fingerprint_plan(probe, 1, 1)[0]
    venv.reset([0, 1])
    a0, a1 = venv.possible_agents[:2]
    # one value moved from a1's fingerprint to a0's: the total length is right, the split is not
    shifted = {**fps, a0: np.r_[fps[a0], 0.0], a1: fps[a1][:-1]}
    with pytest.raises(InvalidActionError, match=f"fingerprint of '{a0}'"):
        venv.step([good, good], [shifted, None])
    obs, *_ = venv.step([good, good], [{a1: fps[a1]}, fps])  # some agents only: the rest show one-hots
    assert len(obs) == 2


def test_invalid_action_raises_typed_error_and_env_keeps_working(venv):
    probe = MAKE()
    good = action_plan(probe, 3, 0)
    venv.reset([0, 1])
    bad = dict(good[0])
    bad[venv.possible_agents[0]] = 99
    with pytest.raises(InvalidActionError, match="outside"):
        venv.step([good[0], bad])
    with pytest.raises(InvalidActionError):
        venv.step([good[0]])  # wrong number of envs
    with pytest.raises(ConfigError):
        venv.reset([0])
    obs, rewards, *_ = venv.step([good[1], good[1]])
    assert len(obs) == 2 and set(rewards[1]) == set(venv.possible_agents)


def test_env_subsets_stepped_async_in_turn_equal_plain_envs(venv):
    """The trainer's pipelined schedule: collect one env's step, start its next, then the other's."""
    steps = HORIZON // 5
    probe = MAKE()
    actions, fps = [action_plan(probe, steps, 20), action_plan(probe, steps, 21)], [fingerprint_plan(probe, steps, 22), None]
    obs, infos = venv.reset([6, 7])
    got = [[(obs[i], infos[i])] for i in range(2)]
    for t in range(steps):
        for i in range(2):
            if t:
                got[i].append(tuple(part[0] for part in venv.step_wait([i])))
            venv.step_async([actions[i][t]], None if fps[i] is None else [fps[i][t]], envs=[i])
    parts = venv.step_wait([1, 0])  # in the order asked
    got[1].append(tuple(part[0] for part in parts))
    got[0].append(tuple(part[1] for part in parts))
    assert_same(got[0], plain_episode(6, actions[0], fps[0]))
    assert_same(got[1], plain_episode(7, actions[1]))


def test_async_misuse_is_a_clear_error_and_the_env_goes_on(venv):
    probe = MAKE()
    good = action_plan(probe, 2, 0)[0]
    venv.reset([0, 1])
    with pytest.raises(RuntimeError, match=r"envs \[0\] are not stepping; call step_async first"):
        venv.step_wait([0])
    venv.step_async([good], envs=[0])
    with pytest.raises(RuntimeError, match=r"envs \[0\] are still stepping; call step_wait first"):
        venv.step_async([good], envs=[0])
    for call in (lambda: venv.reset([0, 1]), venv.episode_metrics):
        with pytest.raises(RuntimeError, match="still stepping"):
            call()
    with pytest.raises(ConfigError, match=r"distinct env indices in \[0, 1\]"):
        venv.step_async([good], envs=[2])
    with pytest.raises(ConfigError, match="envs"):
        venv.step_async([good, good], envs=[1, 1])
    with pytest.raises(InvalidActionError, match="expected 1 items"):
        venv.step_async([good, good], envs=[1])
    obs, rewards, *_ = venv.step_wait([0])
    assert len(obs) == 1 and set(rewards[0]) == set(venv.possible_agents)
    obs, *_ = venv.step([good, good])  # both idle again: the plain call works
    assert len(obs) == 2


def test_single_env_runs_in_process_and_reproduces_plain_env():
    probe = MAKE()
    actions = action_plan(probe, 6, 5)
    fps = fingerprint_plan(probe, 6, 6)
    before = set(multiprocessing.active_children())  # the module fixture's workers
    with VectorEnv(MAKE, n_envs=1) as v:
        got = vector_episodes(v, [9], [actions], [fps])
        assert set(multiprocessing.active_children()) == before and v.worker_pids == []
    assert_same(got[0], plain_episode(9, actions, fps))


def test_killed_worker_raises_runtime_error_not_hang():
    v = VectorEnv(MAKE, n_envs=2)
    try:
        v.reset([0, 1])
        os.kill(v.worker_pids[1], signal.SIGKILL)
        start = time.monotonic()
        with pytest.raises(RuntimeError, match="worker 1 died"):
            v.step([{a: 0 for a in v.possible_agents}] * 2)
        assert time.monotonic() - start < 5
        with pytest.raises(RuntimeError, match="closed"):
            v.episode_metrics()
    finally:
        v.close()
    assert not set(v._procs) & set(multiprocessing.active_children())


def test_close_twice_leaves_no_children():
    v = VectorEnv(MAKE, n_envs=2, start_method="forkserver")
    v.reset([0, 1])
    procs = list(v._procs)
    v.close()
    v.close()
    assert not any(p.is_alive() for p in procs)
    assert not set(procs) & set(multiprocessing.active_children())


def test_error_transport_keeps_package_types():
    for exc in (ScenarioError("od.csv", "bad flow", row=3, field="flow"), ConfigError("horizon_s", -1, "> 0")):
        try:
            raise exc
        except Exception as e:
            rebuilt = rebuild_error(pack_error(e), "vector env worker 0")
        assert type(rebuilt) is type(exc) and str(rebuilt) == str(exc)
        assert {k: v for k, v in vars(rebuilt).items() if k != "__notes__"} == vars(exc)
        assert "worker 0" in rebuilt.__notes__[0] and "raise exc" in rebuilt.__notes__[0]
    try:
        raise ConfigError("x", lambda: 0, "anything picklable")  # attribute cannot be pickled
    except Exception as e:
        rebuilt = rebuild_error(pack_error(e), "vector env worker 1")
    assert type(rebuilt) is RuntimeError and str(rebuilt).startswith("ConfigError: config field 'x'")
    assert "worker 1" in rebuilt.__notes__[0]
    try:
        raise KeyError("signal_9")  # any picklable exception keeps its type
    except Exception as e:
        rebuilt = rebuild_error(pack_error(e), "task 3")
    assert type(rebuilt) is KeyError and rebuilt.args == ("signal_9",) and "task 3" in rebuilt.__notes__[0]
    with pytest.raises(ConfigError):
        VectorEnv(MAKE, n_envs=0)
    with pytest.raises(ConfigError):
        VectorEnv(MAKE, n_envs=2, start_method="threads")
    with pytest.raises(ConfigError, match="pin_cpus"):
        VectorEnv(MAKE, n_envs=2, pin_cpus="yes")


class FailInWorker:
    """make_env that works in the parent (the probe) and raises a ScenarioError in a worker."""

    def __call__(self):
        if multiprocessing.parent_process() is not None:
            raise ScenarioError("od.csv", "broken in the worker", row=2, field="flow")
        return MAKE()


def test_worker_error_with_custom_init_crosses_the_pipe_with_its_type():
    with VectorEnv(FailInWorker(), n_envs=2) as v:
        for _ in range(2):  # every call reports it; the workers stay up
            with pytest.raises(ScenarioError, match="row 2, field 'flow'") as info:
                v.reset([0, 1])
            assert info.value.row == 2 and info.value.field == "flow"


def test_workers_ignore_sigint(venv):
    for proc in venv._procs:
        os.kill(proc.pid, signal.SIGINT)
    obs, _ = venv.reset([0, 1])
    assert len(obs) == 2 and all(p.is_alive() for p in venv._procs)


def test_unpicklable_make_env_fails_at_construction():
    with pytest.raises(Exception, match="pickle"):
        VectorEnv(lambda: MAKE(), n_envs=2)
