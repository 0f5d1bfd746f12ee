"""Seeding: the same seed and actions give the same episode (in this process and in another one);
a different seed gives a different one. (PettingZoo's parallel_seed_test is broken in 1.27.)"""

from __future__ import annotations

import gc
import hashlib
import subprocess
import sys
import textwrap

import numpy as np
import pytest

import sioux_marl

SCENARIO = "paper_example"
STEPS = 30
HORIZON = 200  # 40 control steps, so 30 steps stay inside one episode


def episode(mode: str, reset_seed: int | None, steps: int = STEPS, **config) -> list:
    """Initial observations, then (observations, rewards, terminations, truncations, infos) of
    `steps` steps with actions from np.random.default_rng(0); the infos carry the metrics at every
    step, so they are compared too."""
    env = sioux_marl.parallel_env(SCENARIO, mode, horizon_s=HORIZON, **{"info_metrics": "step", **config})
    try:
        obs, infos = env.reset(seed=reset_seed)
        out = [(obs, infos)]
        rng = np.random.default_rng(0)
        for _ in range(steps):
            actions = {a: int(rng.integers(env.action_space(a).n)) for a in env.agents}
            out.append(env.step(actions))
        return out
    finally:
        env.close()


def digest(trajectory: list) -> str:
    """sha256 over every observation's bytes and the repr of rewards, flags and infos, in agent order."""
    h = hashlib.sha256()
    for record in trajectory:
        obs, *rest = record
        for agent in sorted(obs):
            h.update(agent.encode())
            h.update(np.ascontiguousarray(obs[agent]).tobytes())
        for part in rest:
            h.update(repr(sorted(part.items())).encode())
    return h.hexdigest()


def assert_identical(a: list, b: list) -> None:
    assert len(a) == len(b)
    for ra, rb in zip(a, b):
        oa, ob = ra[0], rb[0]
        assert oa.keys() == ob.keys()
        for agent in oa:
            assert oa[agent].dtype == ob[agent].dtype
            np.testing.assert_array_equal(oa[agent], ob[agent])
        for pa, pb in zip(ra[1:], rb[1:]):
            assert pa == pb


def observations_differ(a: list, b: list) -> bool:
    return any(not np.array_equal(ra[0][k], rb[0][k]) for ra, rb in zip(a, b) for k in ra[0])


@pytest.fixture(autouse=True)
def _collect_dropped_envs():
    gc.collect()
    yield


@pytest.mark.parametrize("departures", ["even", "poisson"])
@pytest.mark.parametrize("mode", ["joint", "signal", "routing"])
def test_same_seed_same_episode_and_other_seed_differs(mode, departures):
    a = episode(mode, 7, departures=departures)
    b = episode(mode, 7, departures=departures)
    assert_identical(a, b)
    assert digest(a) == digest(b)
    last_infos = a[-1][4]
    assert next(iter(last_infos.values()))["departed"] > 0  # vehicles ran, so equality is not vacuous

    c = episode(mode, 8, departures=departures)
    assert digest(c) != digest(a)
    # even departures fix the demand, but SUMO's seed (driver imperfection) still changes the traffic
    assert observations_differ(a, c)
    if departures == "poisson":
        da = [r[4][next(iter(r[4]))]["departed"] for r in a[1:]]
        dc = [r[4][next(iter(r[4]))]["departed"] for r in c[1:]]
        assert da != dc  # the demand itself differs


def test_default_seed_is_the_config_seed():
    assert_identical(episode("joint", 0, steps=10), episode("joint", None, steps=10, seed=0))
    assert digest(episode("joint", None, steps=10, seed=3)) == digest(episode("joint", 3, steps=10))


def test_reset_reseeds_within_one_env():
    """reset(seed) on a used env replays the episode exactly; SUMO state does not leak across resets."""
    env = sioux_marl.parallel_env(SCENARIO, horizon_s=HORIZON, departures="poisson")
    try:
        runs = {}
        for seed in (4, 5, 4):
            obs, infos = env.reset(seed=seed)
            traj = [(obs, infos)]
            rng = np.random.default_rng(0)
            for _ in range(15):
                traj.append(env.step({a: int(rng.integers(env.action_space(a).n)) for a in env.agents}))
            runs.setdefault(seed, []).append(digest(traj))
        assert runs[4][0] == runs[4][1]
        assert runs[4][0] != runs[5][0]
    finally:
        env.close()


def test_same_episode_in_a_subprocess():
    here = digest(episode("joint", 11, departures="poisson", compliance=0.6))
    code = textwrap.dedent(
        f"""
        import importlib.util, sys
        spec = importlib.util.spec_from_file_location("det", {__file__!r})
        det = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(det)
        print(det.digest(det.episode("joint", 11, departures="poisson", compliance=0.6)))
        """
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr
    there = out.stdout.strip().splitlines()[-1]
    assert len(there) == 64
    assert there == here


def test_unseeded_resets_continue_a_reproducible_seed_stream():
    def firsts(env, n):
        out = []
        for _ in range(n):
            env.reset()
            _, _, _, _, infos = env.step({a: 0 for a in env.agents})
            for _ in range(11):
                _, _, _, _, infos = env.step({a: 0 for a in env.agents})
            out.append(env.episode_metrics()["departed"])
        return out

    a = sioux_marl.parallel_env(SCENARIO, horizon_s=HORIZON, departures="poisson", seed=7)
    b = sioux_marl.parallel_env(SCENARIO, horizon_s=HORIZON, departures="poisson", seed=7)
    try:
        seq_a = firsts(a, 3)
        a.close()
        assert seq_a == firsts(b, 3)
        assert len(set(seq_a)) > 1  # later episodes are not the first one again
    finally:
        a.close()
        b.close()
