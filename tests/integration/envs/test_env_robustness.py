"""Robustness of the env: libsumo's one-simulation-per-process rule, typed errors on bad input,
random valid/invalid input sequences (hypothesis) and heavy demand with teleports."""

from __future__ import annotations

import gc
import math
import sys
import time

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import sioux_marl
from sioux_marl.envs.metrics import METRIC_KEYS
from sioux_marl.errors import (
    ConfigError,
    EpisodeEndedError,
    InvalidActionError,
    SimulationInUseError,
    SimulationStartError,
    SiouxMarlError,
    SumoNotFoundError,
    UnknownScenarioError,
)

SCENARIO = "paper_example"
HORIZON = 100  # 20 control steps


def make(**config):
    config.setdefault("horizon_s", HORIZON)
    return sioux_marl.parallel_env(SCENARIO, **config)


def fixed_actions(env, rng):
    return {a: int(rng.integers(env.action_space(a).n)) for a in env.agents}


def run_steps(env, n, seed=0):
    """Observations/rewards/infos of n steps with a fixed action sequence (env already reset)."""
    rng = np.random.default_rng(seed)
    out = []
    for _ in range(n):
        obs, rew, _, _, infos = env.step(fixed_actions(env, rng))
        out.append((obs, rew, infos))
    return out


def assert_same_trajectory(a, b):
    assert len(a) == len(b)
    for (oa, ra, ia), (ob, rb, ib) in zip(a, b):
        assert oa.keys() == ob.keys()
        for agent in oa:
            np.testing.assert_array_equal(oa[agent], ob[agent])
        assert ra == rb
        assert ia == ib


@pytest.fixture(autouse=True)
def _collect_dropped_envs():
    """Envs dropped by earlier tests close their simulation in __del__; collect them so that this
    test's first env really is the process's only libsumo user."""
    gc.collect()
    yield
    gc.collect()


@pytest.fixture
def live_env():
    env = make()
    env.reset(seed=0)
    yield env
    env.close()


# --------------------------------------------------------------------------- one libsumo per process


def test_second_live_env_falls_back_to_traci_and_runs_independently(capfd):
    first, second = make(info_metrics="step"), make(info_metrics="step")
    try:
        obs1, _ = first.reset(seed=3)
        started = time.perf_counter()
        obs2, _ = second.reset(seed=3)
        # TraCI connects without traci.start's "Retrying in 1 seconds" and its whole-second sleep
        assert "Retrying" not in capfd.readouterr().out and time.perf_counter() - started < 1.0
        assert first._sim.backend == "libsumo"
        assert second._sim.backend == "traci"
        for agent in first.possible_agents:
            np.testing.assert_array_equal(obs1[agent], obs2[agent])
        rng = np.random.default_rng(0)
        departed = 0.0
        for _ in range(12):  # interleaved: a shared simulation would advance twice per round
            actions = fixed_actions(first, rng)
            o1, r1, _, _, i1 = first.step(actions)
            o2, r2, _, _, i2 = second.step(actions)
            for agent in first.possible_agents:
                np.testing.assert_array_equal(o1[agent], o2[agent])
            assert r1 == r2
            assert i1 == i2
            departed = i1["signal_1"]["departed"]
        assert i1["signal_1"]["sim_time_s"] == 12 * 5 == i2["signal_1"]["sim_time_s"]
        assert departed > 0  # traffic actually moved, so the equality above means something
        first.step({a: 0 for a in first.agents})  # stepping one leaves the other's clock alone
        assert first.episode_metrics()["sim_time_s"] == 65.0
        assert second.episode_metrics()["sim_time_s"] == 60.0
        second.close()
        assert second.episode_metrics() == {}
        _, _, _, _, i1 = first.step({a: 0 for a in first.agents})  # closing the TraCI env leaves libsumo running
        assert i1["signal_1"]["sim_time_s"] == 70.0
    finally:
        first.close()
        second.close()


def test_libsumo_backend_refuses_a_second_simulation_and_recovers_after_close():
    first = make()
    first.reset(seed=0)
    second = make(backend="libsumo")
    try:
        assert first._sim.backend == "libsumo"
        with pytest.raises(SimulationInUseError, match="one per process"):
            second.reset(seed=0)
        assert second.agents == []
        first.step({a: 0 for a in first.agents})  # the first env is untouched by the refusal
        first.close()
        obs, _ = second.reset(seed=0)
        assert second._sim.backend == "libsumo"
        assert set(obs) == set(second.possible_agents)
        second.step({a: 0 for a in second.agents})
        assert second.episode_metrics()["sim_time_s"] == 5.0
    finally:
        first.close()
        second.close()


def test_close_is_idempotent_and_reset_after_close_replays_the_episode():
    env = make()
    obs_a, infos_a = env.reset(seed=5)
    traj_a = run_steps(env, 10)
    env.close()
    env.close()
    assert env.agents == []
    with pytest.raises(EpisodeEndedError):
        env.step({a: 0 for a in env.possible_agents})
    obs_b, infos_b = env.reset(seed=5)
    try:
        for agent in env.possible_agents:
            np.testing.assert_array_equal(obs_a[agent], obs_b[agent])
        assert infos_a == infos_b
        traj_b = run_steps(env, 10)
        assert_same_trajectory(traj_a, traj_b)
    finally:
        env.close()
    env.close()


def test_failed_sumo_start_releases_libsumo():
    """Bad extra SUMO arguments make SUMO refuse to start: a typed error carrying SUMO's message, not
    a crash of the process; the env holds no simulation and the next env still gets libsumo."""
    broken = make(sumo_options=("--no-such-option", "1"))
    with pytest.raises(SimulationStartError, match="SUMO did not start.*no-such-option"):
        broken.reset(seed=0)
    assert broken.agents == [] and broken.episode_metrics() == {}
    broken.close()
    env = make(backend="libsumo")
    try:
        env.reset(seed=0)
        env.step({a: 0 for a in env.agents})
        assert env._sim.backend == "libsumo" and env.episode_metrics()["sim_time_s"] == 5.0
    finally:
        env.close()


# --------------------------------------------------------------------------- bad input: typed errors


def test_bad_action_dicts_raise_invalid_action_and_leave_env_usable(live_env):
    env = live_env
    good = {a: 0 for a in env.agents}
    n1 = env.action_space("signal_2").n
    with pytest.raises(InvalidActionError, match=r"unknown agent.*'signal_99'.*live agents"):
        env.step(good | {"signal_99": 0})
    with pytest.raises(InvalidActionError, match=r"no action for agent.*'route_2'"):
        env.step({a: 0 for a in env.agents if a != "route_2"})
    with pytest.raises(InvalidActionError, match=rf"'signal_2' is {n1}, outside \[0, {n1 - 1}\]"):
        env.step(good | {"signal_2": n1})
    with pytest.raises(InvalidActionError, match=rf"'signal_2' is -1, outside \[0, {n1 - 1}\]"):
        env.step(good | {"signal_2": -1})
    for bad in (1.0, "1", None, True, np.float32(1), np.array([1])):
        with pytest.raises(
            InvalidActionError, match=rf"action of 'route_1' must be an integer in \[0, {env.action_space('route_1').n - 1}\]"
        ):
            env.step(good | {"route_1": bad})
    for bad in ([0] * len(env.agents), None, 3, tuple(good.items())):
        with pytest.raises(InvalidActionError, match="actions must be a dict"):
            env.step(bad)
    # nothing of the rejected steps reached SUMO: the clock still stands at 0 and the next valid step works
    assert env.episode_metrics()["sim_time_s"] == 0.0
    _, rewards, _, _, infos = env.step(good | {"signal_2": np.int64(n1 - 1), "route_1": np.array(1)})
    assert set(rewards) == set(env.possible_agents)
    assert env.episode_metrics()["sim_time_s"] == 5.0


def test_actions_of_agents_outside_the_mode_are_unknown():
    env = make(mode="signal")
    try:
        env.reset(seed=0)
        assert all(a.startswith("signal_") for a in env.agents)
        with pytest.raises(InvalidActionError, match=r"unknown agent.*'route_1'"):
            env.step({a: 0 for a in env.agents} | {"route_1": 0})
        with pytest.raises(InvalidActionError, match=r"unknown agent 'route_1'.*'signal'"):
            env.action_space("route_1")
    finally:
        env.close()


def test_step_before_reset_and_after_the_episode_raises_episode_ended():
    env = make(horizon_s=10)
    try:
        with pytest.raises(EpisodeEndedError, match="reset"):
            env.step({a: 0 for a in env.possible_agents})
        env.reset(seed=0)
        _, _, terms, truncs, _ = env.step({a: 0 for a in env.agents})
        assert truncs == dict.fromkeys(env.possible_agents, False)
        assert not any(terms.values())
        _, _, terms, truncs, _ = env.step({a: 0 for a in env.agents})
        assert truncs == dict.fromkeys(env.possible_agents, True)
        assert terms == dict.fromkeys(env.possible_agents, False)
        assert env.agents == []
        with pytest.raises(EpisodeEndedError, match="ended"):
            env.step({a: 0 for a in env.possible_agents})
        with pytest.raises(EpisodeEndedError):
            env.step({})
    finally:
        env.close()


@pytest.mark.parametrize(
    ("kwargs", "field", "allowed"),
    [
        ({"mode": "everything"}, "mode", "joint"),
        ({"horizon": 100}, "horizon", "horizon_s"),
        ({"compliance": 1.5}, "compliance", r"\[0.0, 1.0\]"),
        ({"compliance": -0.1}, "compliance", r"\[0.0, 1.0\]"),
        ({"demand_scale": -1}, "demand_scale", r"\[0.0, 1000.0\]"),
        ({"demand_scale": float("nan")}, "demand_scale", r"\[0.0, 1000.0\]"),
        ({"demand_scale": 1e9}, "demand_scale", r"\[0.0, 1000.0\]"),
        ({"seed": 2**70}, "seed", "<= 4294967295"),
        ({"horizon_s": 10**7}, "horizon_s", "<= 86400"),
        ({"transition_s": 6}, "transition_s", "control_step_s=5"),
        ({"horizon_s": 102}, "horizon_s", "multiple of control_step_s=5"),
        ({"horizon_s": 7200}, "horizon_s", "scenario's horizon 3600"),
        ({"control_step_s": 0}, "control_step_s", "integer >= 1"),
        ({"control_step_s": 5.0}, "control_step_s", "integer >= 1"),
        ({"departures": "uniform"}, "departures", "poisson"),
        ({"backend": "sumo"}, "backend", "libsumo"),
        ({"seed": -1}, "seed", ">= 0"),
        ({"reward_clip": (6, -6)}, "reward_clip", "low < high"),
        ({"sumo_options": "--foo"}, "sumo_options", "tuple of strings"),
    ],
)
def test_invalid_config_raises_config_error_naming_field_and_allowed(kwargs, field, allowed):
    kwargs = {"horizon_s": HORIZON} | kwargs
    mode = kwargs.pop("mode", "joint")
    with pytest.raises(ConfigError, match=rf"'{field}' = .*allowed: .*{allowed}") as info:
        sioux_marl.parallel_env(SCENARIO, mode, **kwargs)
    assert info.value.field == field


def test_invalid_render_mode_and_reset_seed():
    with pytest.raises(ConfigError, match="render_mode.*rgb_array"):
        sioux_marl.parallel_env(SCENARIO, render_mode="video", horizon_s=HORIZON)
    env = make()
    with pytest.raises(ConfigError, match=r"'seed' = -3.*\[0, 4294967295\]"):
        env.reset(seed=-3)
    with pytest.raises(ConfigError, match=r"'seed' = 1099511627776.*32-bit"):  # SUMO would refuse it at start
        env.reset(seed=2**40)
    env.close()


def test_unknown_scenario():
    with pytest.raises(UnknownScenarioError, match=r"unknown scenario 'atlantis'.*paper_example"):
        sioux_marl.parallel_env("atlantis", horizon_s=HORIZON)


def test_bad_fingerprints_and_unknown_spaces(live_env):
    env = live_env
    n = env.action_space("signal_2").n
    with pytest.raises(InvalidActionError, match=rf"fingerprint of 'signal_2' must be {n} probabilities"):
        env.set_fingerprints({"signal_2": np.full(n + 1, 1.0 / (n + 1))})
    with pytest.raises(InvalidActionError, match=rf"fingerprint of 'signal_2' must be {n} probabilities in \[0, 1\]"):
        env.set_fingerprints({"signal_2": np.r_[-0.5, 1.5, np.zeros(n - 2)]})
    with pytest.raises(InvalidActionError, match="fingerprint of 'signal_2'"):
        env.set_fingerprints({"signal_2": np.full(n, np.nan)})
    with pytest.raises(InvalidActionError, match="fingerprint of 'signal_2'"):
        env.set_fingerprints({"signal_2": ["high"] * n})  # not numbers
    with pytest.raises(InvalidActionError, match=r"unknown agent 'route_9'"):
        env.set_fingerprints({"route_9": [0.5, 0.5]})
    # among many valid fingerprints (checked in one pass), the error names the one bad agent
    uniform = {a: np.full(env.action_space(a).n, 1.0 / env.action_space(a).n) for a in env.agents}
    bad = env.agents[-1]
    with pytest.raises(InvalidActionError, match=rf"fingerprint of '{bad}'"):
        env.set_fingerprints({**uniform, bad: np.r_[np.inf, np.zeros(env.action_space(bad).n - 1)]})
    with pytest.raises(InvalidActionError, match=r"unknown agent 'nope'.*signal_1"):
        env.observation_space("nope")
    with pytest.raises(InvalidActionError, match=r"unknown agent 'nope'"):
        env.action_space("nope")
    # a valid fingerprint after the rejected ones is shown in the next observation of a relevant agent
    env.set_fingerprints({a: np.full(env.action_space(a).n, 1.0 / env.action_space(a).n) for a in env.agents})
    obs, *_ = env.step({a: 0 for a in env.agents})
    for a in env.agents:
        assert env.observation_space(a).contains(obs[a])


def test_missing_sumo_binary_raises_sumo_not_found_with_install_hint(monkeypatch, tmp_path):
    env = make()
    try:
        with monkeypatch.context() as m:
            m.setenv("SUMO_HOME", str(tmp_path))
            m.setenv("PATH", str(tmp_path))
            m.setitem(sys.modules, "sumo", None)  # `import sumo` (the eclipse-sumo wheel) fails
            with pytest.raises(SumoNotFoundError, match=r"'sumo' not found.*pip install eclipse-sumo"):
                env.reset(seed=0)
        assert env.agents == []
        obs, _ = env.reset(seed=0)  # SUMO found again: the same env works
        assert set(obs) == set(env.possible_agents)
    finally:
        env.close()


# --------------------------------------------------------------------------- property test

TYPED_ERRORS = (InvalidActionError, EpisodeEndedError)


def _invalid(env, draw_kind, agent_pick, value_pick):
    """An invalid action dict of the given kind (never valid)."""
    agents = env.agents
    agent = agents[agent_pick % len(agents)]
    n = env.action_space(agent).n
    good = {a: 0 for a in agents}
    if draw_kind == "unknown":
        return good | {f"signal_{100 + value_pick}": 0}
    if draw_kind == "missing":
        return {a: 0 for a in agents if a != agent}
    if draw_kind == "range":
        return good | {agent: n + value_pick % 3 if value_pick % 2 else -1 - value_pick % 3}
    if draw_kind == "type":
        return good | {agent: [0.0, "0", None, False, np.float64(0), [0]][value_pick % 6]}
    return [0] * len(agents)


step_kind = st.one_of(
    st.tuples(st.just("valid"), st.integers(0, 2**32 - 1), st.just(0)),
    st.tuples(st.sampled_from(["unknown", "missing", "range", "type", "notdict"]), st.integers(0, 50), st.integers(0, 50)),
)


@settings(max_examples=8, deadline=None, suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture])
@given(
    demand_scale=st.floats(0.0, 2.0),
    compliance=st.floats(0.0, 1.0),
    departures=st.sampled_from(["even", "poisson"]),
    mode=st.sampled_from(["joint", "signal", "routing"]),
    info_metrics=st.sampled_from(["end", "step"]),
    seed=st.integers(0, 1000),
    steps=st.lists(step_kind, min_size=1, max_size=30),
)
def test_random_valid_and_invalid_inputs(demand_scale, compliance, departures, mode, info_metrics, seed, steps):
    env = make(
        mode=mode,
        horizon_s=60,
        demand_scale=demand_scale,
        compliance=compliance,
        departures=departures,
        info_metrics=info_metrics,
    )
    try:
        obs, infos = env.reset(seed=seed)
        n_valid = 0
        for kind, a, b in steps:
            if not env.agents:  # episode over: any step is an EpisodeEndedError, then start again
                with pytest.raises(EpisodeEndedError):
                    env.step({})
                obs, infos = env.reset(seed=seed + 1)
                n_valid = 0
            if kind == "valid":
                rng = np.random.default_rng(a)
                live = list(env.agents)
                obs, rewards, terms, truncs, infos = env.step(fixed_actions(env, rng))
                n_valid += 1
                assert set(obs) == set(rewards) == set(terms) == set(truncs) == set(infos) == set(live)
                for agent in live:
                    assert env.observation_space(agent).contains(obs[agent]), (agent, obs[agent])
                    assert np.all(np.isfinite(obs[agent]))
                    assert isinstance(rewards[agent], float) and math.isfinite(rewards[agent])
                    assert not terms[agent]
                    assert truncs[agent] == (n_valid == env.config.num_steps)
                    for key, v in infos[agent].items():
                        assert isinstance(v, float) and not isinstance(v, bool) and math.isfinite(v), (agent, key, v)
                with_metrics = info_metrics == "step" or n_valid == env.config.num_steps
                assert set(infos[live[0]]) == {"local_reward", *(METRIC_KEYS if with_metrics else ())}
                metrics = env.episode_metrics()
                assert not with_metrics or {k: infos[live[0]][k] for k in METRIC_KEYS} == metrics
                assert metrics["sim_time_s"] == 5.0 * n_valid
                assert 0.0 <= metrics["completion_rate"] <= 1.0
                assert metrics["arrived"] <= metrics["departed"]
            else:
                before = env.episode_metrics()
                with pytest.raises(SiouxMarlError) as info:
                    env.step(_invalid(env, kind, a, b))
                assert isinstance(info.value, TYPED_ERRORS)
                assert env.episode_metrics() == before  # rejected before SUMO moved
        # still usable at the end: a valid step (after a reset if the episode just ended) works
        if not env.agents:
            env.reset(seed=seed)
        env.step({x: 0 for x in env.agents})
    finally:
        env.close()


# --------------------------------------------------------------------------- heavy demand


def test_heavy_demand_on_sioux_falls_teleports_and_truncates():
    env = sioux_marl.parallel_env("sioux_falls", demand_scale=2.0, time_to_teleport_s=60, horizon_s=900)
    try:
        env.reset(seed=0)
        rng = np.random.default_rng(1)
        steps, truncs = 0, {}
        while env.agents:
            live = list(env.agents)
            obs, rewards, terms, truncs, infos = env.step(fixed_actions(env, rng))
            steps += 1
            assert not any(terms.values())
            assert all(math.isfinite(r) and -6.0 <= r <= 6.0 for r in rewards.values())
            if steps < 180:
                assert not any(truncs.values())
        assert steps == 900 // 5
        assert set(truncs) == set(live) == set(env.possible_agents)
        assert all(truncs.values())
        m = infos[env.possible_agents[0]]
        assert m["sim_time_s"] == 900.0
        assert m["teleports"] > 0
        assert m["departed"] > 1000 and 0 < m["arrived"] < m["departed"]
        assert env.episode_metrics() == {k: v for k, v in m.items() if k != "local_reward"}
    finally:
        env.close()


def test_a_copied_env_is_independent_of_the_original():
    import copy
    import gc
    import pickle

    original = make()
    original.reset(seed=0)
    clone = pickle.loads(pickle.dumps(original))
    twin = copy.deepcopy(original)
    first = original.step({a: 0 for a in original.agents})[0]
    original.close()
    del original
    gc.collect()
    for env in (clone, twin):
        assert env.agents == []  # a copy is a fresh env, not a share of the running simulation
        env.reset(seed=0)
        obs = env.step({a: 0 for a in env.agents})[0]
        assert all(np.array_equal(obs[a], first[a]) for a in obs)
        env.close()
